#include "planner/grounding/grounded_task.h"

#include <functional>
#include <initializer_list>
#include <optional>
#include <span>

#include <algorithm>

#include <absl/container/flat_hash_set.h>
#include <absl/container/inlined_vector.h>

#include "atomese/writer.h"
#include "planner/grounding/mutexes.h"
#include "query/matcher.h"

namespace atomplan::planner {
namespace {

namespace types = atomspace::types;

// Whether a closed atom's truth, as the matcher evaluates it, depends on
// what the state holds: a PresentLink, AbsentLink or plain atom does (its
// presence), EqualLink and the like do not, connectives as their members.
bool atom_reads_state(const atomspace::AtomTable& tab, Handle h) {
  switch (tab.type(h)) {
    case types::kTrueLink:
    case types::kFalseLink:
    case types::kEqualLink:
    case types::kIdenticalLink:
    case types::kGreaterThanLink: return false;
    case types::kNotLink:
    case types::kOrLink:
    case types::kAndLink: {
      auto out = tab.outgoing(h);
      return std::any_of(out.begin(), out.end(), [&](Handle o) { return atom_reads_state(tab, o); });
    }
    default: return true;
  }
}

// An evaluable check that reads only its variables' values (not the state).
bool reads_no_state(const atomspace::AtomTable& tab, const query::Pattern& p, int ti) {
  const query::Term& t = p.terms()[static_cast<std::size_t>(ti)];
  if (t.kind == query::Term::Kind::kConst) return !atom_reads_state(tab, t.atom);
  if (t.kind != query::Term::Kind::kLink) return false;  // a variable: its value's presence
  switch (t.type) {
    case types::kNotLink:
    case types::kOrLink:
    case types::kAndLink:
      return std::all_of(t.children.begin(), t.children.end(), [&](int c) { return reads_no_state(tab, p, c); });
    case types::kEqualLink:
    case types::kIdenticalLink:
    case types::kGreaterThanLink: return true;  // its members are values, not evaluated
    default: return false;
  }
}

Status supported(const Action& a, const query::Pattern& p, const char* what) {
  for (const query::Clause& c : p.clauses()) {
    if (c.alternatives.size() != 1 || c.alternatives[0] != c.term) {
      return Error{"action \"" + a.name + "\" has a ChoiceLink " + what};
    }
  }
  for (const query::Check& ch : p.checks()) {
    if (ch.kind == query::Check::Kind::kAlways) return Error{"action \"" + a.name + "\" has an AlwaysLink " + what};
  }
  return Ok{};
}

// The checks that read the state (an OrLink, NotLink or AndLink of atoms:
// a PDDL formula): the grounding's relaxation leaves them out (it would
// otherwise judge an AbsentLink inside by facts that need not hold
// together), and make_operators folds them into preconditions.
bool reads_state(const atomspace::AtomTable& tab, const query::Pattern& p, const query::Check& ch) {
  return ch.kind == query::Check::Kind::kEvaluate && !reads_no_state(tab, p, ch.term);
}

// A formula's disjunctive normal form over atoms: alternatives, each atoms
// that must hold (pos) and must not (neg). No alternative: false; one
// empty one: true.
struct Conj {
  std::vector<Handle> pos, neg;
};
using Dnf = std::vector<Conj>;
constexpr std::size_t kMaxAlternatives = 256;

// Each alternative's atoms sorted once; contradictory alternatives dropped;
// an alternative that another's atoms imply (a superset) absorbed.
void simplify(Dnf& d) {
  for (Conj& c : d) {
    for (auto* v : {&c.pos, &c.neg}) {
      std::sort(v->begin(), v->end());
      v->erase(std::unique(v->begin(), v->end()), v->end());
    }
  }
  std::erase_if(d, [](const Conj& c) {
    return std::any_of(c.pos.begin(), c.pos.end(), [&](Handle h) { return std::binary_search(c.neg.begin(), c.neg.end(), h); });
  });
  auto within = [](const Conj& small, const Conj& big) {
    return std::includes(big.pos.begin(), big.pos.end(), small.pos.begin(), small.pos.end()) &&
           std::includes(big.neg.begin(), big.neg.end(), small.neg.begin(), small.neg.end());
  };
  std::vector<char> absorbed(d.size(), 0);
  for (std::size_t i = 0; i < d.size(); ++i) {
    for (std::size_t j = 0; j < d.size() && !absorbed[i]; ++j) {
      if (j == i || !within(d[j], d[i])) continue;
      absorbed[i] = !within(d[i], d[j]) || j < i;  // of two equal ones, the first stays
    }
  }
  Dnf kept;
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (!absorbed[i]) kept.push_back(std::move(d[i]));  // moved once every comparison is done
  }
  d = std::move(kept);
}

Result<Dnf> product(const Dnf& a, const Dnf& b) {
  if (a.size() * b.size() > kMaxAlternatives) {
    return Error{"a precondition has more than " + std::to_string(kMaxAlternatives) +
                 " alternatives once the static facts are folded in"};
  }
  Dnf out;
  for (const Conj& x : a) {
    for (const Conj& y : b) {
      Conj c = x;
      c.pos.insert(c.pos.end(), y.pos.begin(), y.pos.end());
      c.neg.insert(c.neg.end(), y.neg.begin(), y.neg.end());
      out.push_back(std::move(c));
    }
  }
  simplify(out);
  return out;
}

// The DNF of the formula term `templ` of pattern `p` under `values`
// (negated when `negated`), read off the template so that nothing is
// interned: static atoms are decided by `statics`, fluents become literals,
// and an atom the table does not hold is false.
Result<Dnf> dnf(const Task& task, const query::Pattern& p, const std::vector<Handle>& values, Handle templ,
                bool negated, const absl::flat_hash_set<Handle>& statics) {
  const atomspace::AtomTable& tab = task.kb->table();
  const Dnf yes{Conj{}}, no{};
  auto literal = [&](Handle t, bool neg) -> Result<Dnf> {
    const Handle atom = task.find_instance(p, values, t);
    if (!atom) return neg ? yes : no;
    if (tab.has_variables(atom)) {
      return Error{"a formula holds " + atomese::write_compact(*task.kb, atom) + ", with a variable of its own"};
    }
    if (statics.contains(atom)) return neg ? no : yes;
    if (!task.is_fluent(atom)) return neg ? yes : no;  // an atom no state holds
    Conj c;
    (neg ? c.neg : c.pos).push_back(atom);
    return Dnf{c};
  };
  // all (an AndLink's reading) or any of `parts`, each negated when `neg`.
  auto junction = [&](std::span<const Handle> parts, bool all, bool neg, auto&& each) -> Result<Dnf> {
    const bool conjunction = all != neg;
    Dnf acc = conjunction ? yes : no;
    for (Handle part : parts) {
      Result<Dnf> d = each(part, neg);
      if (!d) return d;
      if (conjunction) {
        Result<Dnf> both = product(acc, d.value());
        if (!both) return both;
        acc = std::move(both.value());
        if (acc.empty()) break;  // false
      } else {
        acc.insert(acc.end(), d->begin(), d->end());
        simplify(acc);
        if (acc.size() > kMaxAlternatives) {
          return Error{"a precondition has more than " + std::to_string(kMaxAlternatives) +
                       " alternatives once the static facts are folded in"};
        }
        if (acc.size() == 1 && acc[0].pos.empty() && acc[0].neg.empty()) break;  // true
      }
    }
    return acc;
  };
  const std::vector<Handle> out(tab.outgoing(templ).begin(), tab.outgoing(templ).end());
  auto sub = [&](Handle x, bool neg) { return dnf(task, p, values, x, neg, statics); };
  switch (tab.type(templ)) {
    case types::kTrueLink: return negated ? no : yes;
    case types::kFalseLink: return negated ? yes : no;
    case types::kAndLink: return junction(out, true, negated, sub);
    case types::kOrLink: return junction(out, false, negated, sub);
    case types::kNotLink: return junction(out, true, !negated, sub);  // not all of them
    case types::kPresentLink: return junction(out, true, negated, literal);
    case types::kAbsentLink: return junction(out, true, !negated, literal);
    case types::kEqualLink:
    case types::kIdenticalLink: {
      std::vector<Handle> ground;
      for (Handle o : out) ground.push_back(task.find_instance(p, values, o));
      const bool same = std::all_of(ground.begin(), ground.end(), [&](Handle o) { return o && o == ground[0]; });
      return same != negated ? yes : no;
    }
    default: break;
  }
  return literal(templ, negated);
}

query::Pattern relaxed(const atomspace::AtomTable& tab, const query::Pattern& p) {
  return p.without_negative_checks().without_checks([&](const query::Check& ch) { return reads_state(tab, p, ch); });
}

Status supported(const Action& a) {
  if (Status s = supported(a, a.pattern, "precondition"); !s) return s;
  for (const ConditionalEffect& ce : a.conditional) {
    if (Status s = supported(a, ce.pattern, "effect condition"); !s) return s;
  }
  return Ok{};
}

// Binds the pattern variables in `templ` (a clause of `p`) so that it
// becomes `fact`; false if it cannot. An unordered link binds nothing and
// succeeds (the matcher then tries every order).
bool bind_from_fact(const Task& task, const query::Pattern& p, Handle templ, Handle fact,
                    std::vector<Handle>& values) {
  const atomspace::AtomTable& tab = task.kb->table();
  if (templ == fact) return true;
  if (tab.is_node(templ)) {
    if (tab.type(templ) != types::kVariableNode) return false;
    int i = p.variable_index(templ);
    if (i < 0) return false;  // an undeclared variable is a constant
    Handle& slot = values[static_cast<std::size_t>(i)];
    if (slot) return slot == fact;
    slot = fact;
    return true;
  }
  if (tab.is_node(fact) || tab.type(templ) != tab.type(fact)) return false;
  if (atomspace::TypeRegistry::instance().is_unordered(tab.type(templ))) return true;
  auto to = tab.outgoing(templ);
  auto fo = tab.outgoing(fact);
  if (to.size() != fo.size()) return false;
  for (std::size_t i = 0; i < to.size(); ++i) {
    if (!bind_from_fact(task, p, to[i], fo[i], values)) return false;
  }
  return true;
}

}  // namespace

namespace {

// The grounding's first two phases: the facts the delete-relaxed fixpoint
// reaches from the initial state, then every action's groundings over them;
// with the budget (the operator count, the memory held, the stop flag) that
// all three phases share.
class Grounder {
 public:
  Grounder(const Task& task, std::size_t max_operators, StopFlag* stop, std::size_t memory_bytes)
      : task_(task), max_operators_(max_operators), stop_(stop), memory_bytes_(memory_bytes), view_(task),
        reached_(task.initial.begin(), task.initial.end()) {
    for (const Action& a : task.actions) relaxed_.push_back(relaxed(task.kb->table(), a.pattern));
    for (const query::Pattern& p : relaxed_) matchers_.emplace_back(p);
    // The conditional effects' conditions, relaxed too (all made before any
    // matcher refers to them).
    cond_relaxed_.resize(task.actions.size());
    for (std::size_t ai = 0; ai < task.actions.size(); ++ai) {
      for (const ConditionalEffect& ce : task.actions[ai].conditional) {
        cond_relaxed_[ai].push_back(relaxed(task.kb->table(), ce.pattern));
      }
    }
    cond_matchers_.resize(task.actions.size());
    for (std::size_t ai = 0; ai < task.actions.size(); ++ai) {
      for (const query::Pattern& p : cond_relaxed_[ai]) cond_matchers_[ai].emplace_back(p);
    }
  }

  // The delete-relaxed fixpoint, semi-naive: after a first full match of
  // every action, only groundings that use a newly reached fact are looked
  // for, by matching "with parameters" from each new fact (a tower of n
  // blocks takes n rounds, each of which would otherwise match everything).
  Status reach() {
    show({});
    if (task_.has_conditional_effects) {
      // A new fact may enable an effect of a grounding already found: each
      // round matches everything again (naive), until nothing new appears.
      for (;;) {
        for (std::size_t ai = 0; ai < task_.actions.size(); ++ai) {
          if (!run(ai, {})) return limit_error(task_.actions[ai]);
        }
        if (next_.empty()) return Ok{};
        show(next_);
        next_.clear();
      }
    }
    for (std::size_t ai = 0; ai < task_.actions.size(); ++ai) {
      if (!run(ai, {})) return limit_error(task_.actions[ai]);
    }
    std::vector<Handle> prebound;
    while (!next_.empty()) {
      delta_.swap(next_);
      next_.clear();
      show(delta_);
      for (std::size_t ai = 0; ai < task_.actions.size(); ++ai) {
        const Action& a = task_.actions[ai];
        const query::Pattern& p = relaxed_[ai];
        bool whole = false;  // a new fact that is a constant clause: match the action afresh
        for (Handle f : delta_) {
          whole = whole || std::find(p.constant_clauses().begin(), p.constant_clauses().end(), f) !=
                               p.constant_clauses().end();
        }
        if (whole) {
          if (!run(ai, {})) return limit_error(a);
          continue;
        }
        for (const query::Clause& c : p.clauses()) {
          Handle templ = p.terms()[static_cast<std::size_t>(c.term)].atom;
          for (Handle f : delta_) {
            prebound.assign(p.variables().size(), Handle());
            if (!bind_from_fact(task_, p, templ, f, prebound)) continue;
            if (!run(ai, prebound)) return limit_error(a);
          }
        }
      }
    }
    return Ok{};
  }

  // The operators' groundings: one full match per action on the reached
  // facts (the order of the groundings is the matcher's).
  Status collect() {
    show({});
    groundings_.assign(task_.actions.size(), {});
    for (std::size_t ai = 0; ai < task_.actions.size(); ++ai) {
      query::GroundingSink sink = [&](const query::Grounding& gr) {
        groundings_[ai].push_back(gr.values);
        return ++total_ <= max_operators_ && !out_of_budget();
      };
      if (!matchers_[ai].run(view_, {}, sink)) {
        return limit_error(task_.actions[ai], std::to_string(groundings_[ai].size()) + "+");
      }
    }
    conditional_.assign(task_.actions.size(), {});
    for (std::size_t ai = 0; ai < task_.actions.size(); ++ai) {
      if (task_.actions[ai].conditional.empty()) continue;
      for (const auto& values : groundings_[ai]) {
        conditional_[ai].emplace_back();
        auto& out = conditional_[ai].back();
        bool ok = effects(ai, values, [&](int k, const std::vector<Handle>& v) {
          out.emplace_back(k, v);
          return ++total_ <= 4 * max_operators_ && !out_of_budget();
        });
        if (!ok) return limit_error(task_.actions[ai]);
      }
    }
    return Ok{};
  }
  const CondGroundings& conditional() const { return conditional_; }

  const absl::flat_hash_set<Handle>& reached() const { return reached_; }
  const std::vector<std::vector<std::vector<Handle>>>& groundings() const { return groundings_; }
  std::size_t total() const { return total_; }

  // Every 1024 calls: a stop request, and the memory held; ended_ says
  // which ended the grounding.
  bool out_of_budget() {
    if ((++polls_ & 1023) != 0) return false;
    if (task_.kb->table().bytes_used() + reached_.size() * 48 + total_ * 64 > memory_bytes_) {
      ended_ = StopReason::kMemory;
      if (stop_ != nullptr) stop_->request(StopReason::kMemory);
    } else if (stop_requested(stop_)) {
      ended_ = stop_->reason();
    }
    return ended_ != StopReason::kNone;
  }
  Error limit_error(const Action& a, const std::string& count = "more") const {
    if (ended_ != StopReason::kNone) {
      const char* what = ended_ == StopReason::kMemory ? "the memory limit"
                         : ended_ == StopReason::kTime ? "the time limit"
                                                       : "a stop request";
      Error e{std::string(what) + " ended the grounding (action \"" + a.name + "\", " +
              std::to_string(found_ + total_) + " groundings so far)"};
      e.limit = true;
      return e;
    }
    return Error{"the actions ground into more than " + std::to_string(max_operators_) + " operators (action \"" +
                 a.name + "\" alone has " + count + ")"};
  }

 private:
  bool run(std::size_t ai, std::span<const Handle> prebound) {
    const Action& a = task_.actions[ai];
    std::vector<std::vector<Handle>> found;  // for the conditional effects, after the action's match
    query::GroundingSink sink = [&](const query::Grounding& gr) {
      for (Handle add : a.adds) {
        Handle h = task_.instantiate(a, gr.values, add);
        if (reached_.insert(h).second) next_.push_back(h);
      }
      if (!a.conditional.empty()) found.push_back(gr.values);
      return ++found_ <= 4 * max_operators_ && !out_of_budget();
    };
    if (!matchers_[ai].run(view_, prebound, sink)) return false;
    for (const auto& values : found) {
      bool ok = effects(ai, values, [&](int k, const std::vector<Handle>& v) {
        const ConditionalEffect& ce = a.conditional[static_cast<std::size_t>(k)];
        for (Handle add : ce.adds) {
          Handle h = task_.instantiate(ce.pattern, v, add);
          if (reached_.insert(h).second) next_.push_back(h);
        }
        return ++found_ <= 4 * max_operators_ && !out_of_budget();
      });
      if (!ok) return false;
    }
    return true;
  }
  // The relaxed groundings of action ai's conditional effects for its
  // grounding `values`, each given to `f` (effect index, values); false
  // when `f` asks to stop.
  template <typename F>
  bool effects(std::size_t ai, const std::vector<Handle>& values, F&& f) {
    const Action& a = task_.actions[ai];
    std::vector<Handle> prebound;
    for (std::size_t k = 0; k < a.conditional.size(); ++k) {
      const ConditionalEffect& ce = a.conditional[k];
      prebound.assign(ce.pattern.variables().size(), Handle());
      for (std::size_t i = 0; i < ce.outer.size(); ++i) prebound[static_cast<std::size_t>(ce.outer[i])] = values[i];
      query::GroundingSink sink = [&](const query::Grounding& gr) { return f(static_cast<int>(k), gr.values); };
      if (!cond_matchers_[ai][k].run(view_, prebound, sink)) return false;
    }
    return true;
  }
  void show(const std::vector<Handle>& facts) {
    for (Handle h : facts) view_.add_structure(h);
    State current(reached_.begin(), reached_.end());
    std::sort(current.begin(), current.end());
    view_.load(current);
  }

  const Task& task_;
  std::size_t max_operators_;
  StopFlag* stop_;
  std::size_t memory_bytes_;
  std::vector<query::Pattern> relaxed_;
  std::vector<query::Matcher> matchers_;
  std::vector<std::vector<query::Pattern>> cond_relaxed_;   // per action, per conditional effect
  std::vector<std::vector<query::Matcher>> cond_matchers_;  // on cond_relaxed_
  CondGroundings conditional_;
  StateView view_;
  absl::flat_hash_set<Handle> reached_;
  std::vector<Handle> delta_, next_;
  std::vector<std::vector<std::vector<Handle>>> groundings_;
  std::size_t found_ = 0;  // groundings met in the fixpoint (with repeats), against runaway grounding
  std::size_t total_ = 0;  // the operators' groundings, kept
  std::size_t polls_ = 0;
  StopReason ended_ = StopReason::kNone;
};

}  // namespace

Result<std::unique_ptr<GroundedTask>> GroundedTask::ground(const Task& task, std::size_t max_operators,
                                                          StopFlag* stop, std::size_t memory_bytes, bool prune) {
  for (const Action& a : task.actions) {
    if (Status s = supported(a); !s) return s.error();
  }
  Grounder grounder(task, max_operators, stop, memory_bytes);
  if (Status s = grounder.reach(); !s) return s.error();
  if (Status s = grounder.collect(); !s) return s.error();
  std::unique_ptr<GroundedTask> g(new GroundedTask(task));
  g->number_facts(grounder.reached());
  const absl::flat_hash_set<Handle> statics(task.static_facts.begin(), task.static_facts.end());
  if (Status s = g->make_operators(task, grounder.groundings(), grounder.conditional(), grounder.total(), statics,
                                   [&](const Action& a) -> std::optional<Error> {
                                     if (grounder.out_of_budget()) return grounder.limit_error(a);
                                     return std::nullopt;
                                   });
      !s) {
    return s.error();
  }
  g->set_goal(task, task.goal, statics);
  if (prune && !g->conditional_) g->prune_operators(task, stop);
  g->build_index();
  g->build_masks();
  return g;
}

void GroundedTask::prune_operators(const Task& task, const StopFlag* stop) {
  // The delete relaxation reaches operators whose preconditions no state
  // ever holds together (parking: a car behind another car and at a curb);
  // h^2 finds many of them (mutexes.h), and they go: fewer operators for
  // every heuristic, and relaxed plans that do not use them. Then the
  // operators that need or add a fact from which the goal cannot be reached
  // (FactMutexes::dead_ends): no plan uses them, and a search no longer
  // evaluates the dead ends they lead to. Not with conditional effects (h^2
  // here ignores them), nor where the pairs would take more than
  // kPruneBytes or the fixpoint more than kPruneWork a round.
  const std::size_t n = facts_.size();
  if (n == 0 || n * n / 8 > kPruneBytes || ops_.size() * n > kPruneWork) return;
  const std::vector<std::uint64_t> init = pack(task.initial);
  const FactMutexes mutexes = FactMutexes::compute(*this, init.data(), kPruneWork, stop);
  if (!mutexes.computed()) return;
  auto kept = std::remove_if(ops_.begin(), ops_.end(), [&](const Operator& o) { return !mutexes.possible(o.pre); });
  pruned_ = static_cast<std::size_t>(ops_.end() - kept);
  ops_.erase(kept, ops_.end());
  if (!goal_is_ground_ || !goal_reachable_) return;
  const std::vector<std::uint32_t> dead = mutexes.dead_ends(*this, goal_pos_, init.data(), kPruneWork, stop);
  if (dead.empty()) return;
  std::vector<char> is_dead(n, 0);
  for (std::uint32_t f : dead) is_dead[f] = 1;
  auto touches = [&](const std::vector<std::uint32_t>& facts) {
    return std::any_of(facts.begin(), facts.end(), [&](std::uint32_t f) { return is_dead[f] != 0; });
  };
  kept = std::remove_if(ops_.begin(), ops_.end(), [&](const Operator& o) { return touches(o.pre) || touches(o.add); });
  dead_end_ops_ = static_cast<std::size_t>(ops_.end() - kept);
  ops_.erase(kept, ops_.end());
}

// Facts, numbered in handle order.
void GroundedTask::number_facts(const absl::flat_hash_set<Handle>& reached) {
  facts_.assign(reached.begin(), reached.end());
  std::sort(facts_.begin(), facts_.end());
  for (std::size_t i = 0; i < facts_.size(); ++i) {
    fact_id_[facts_[i]] = static_cast<std::uint32_t>(i);
    if (lifted_) lifted_->add_structure(facts_[i]);
  }
  words_ = std::max<std::size_t>(1, (facts_.size() + 63) / 64);
}

// An operator per grounding, over the numbered facts: a grounding whose
// fluent precondition was never reached, or whose absent static fact holds,
// is no operator.
Status GroundedTask::make_operators(const Task& task, const std::vector<std::vector<std::vector<Handle>>>& groundings,
                                    const CondGroundings& conditional, std::size_t total,
                                    const absl::flat_hash_set<Handle>& statics,
                                    const std::function<std::optional<Error>(const Action&)>& budget) {
  ops_.reserve(total);
  absl::flat_hash_map<Handle, bool> shape_is_fluent;  // the few static atoms recur in every operator
  auto is_fluent = [&](Handle h) {
    auto [it, fresh] = shape_is_fluent.try_emplace(h, false);
    if (fresh) it->second = task.is_fluent(h);
    return it->second;
  };
  auto fluent_id = [&](Handle h, std::vector<std::uint32_t>& into) {
    auto it = fact_id_.find(h);
    if (it == fact_id_.end()) return false;
    into.push_back(it->second);
    return true;
  };
  // A pattern's clauses under `values` as facts that must hold and must not;
  // false when no state can meet them. A numbered fact is fluent; only an
  // atom that is not one needs the (costlier) shape test: a fluent never
  // reached makes them impossible, a static one is no condition.
  auto conditions = [&](const Action& a, const query::Pattern& p, const std::vector<Handle>& values,
                        std::vector<std::uint32_t>& pre, std::vector<std::uint32_t>& neg) -> Result<bool> {
    bool possible = true;
    for (const query::Clause& c : p.clauses()) {
      Handle h = task.instantiate(p, values, p.terms()[static_cast<std::size_t>(c.term)].atom);
      if (!fluent_id(h, pre) && is_fluent(h)) possible = false;
    }
    for (Handle h : p.constant_clauses()) {
      if (!fluent_id(h, pre) && is_fluent(h)) possible = false;
    }
    for (const query::Check& ch : p.checks()) {
      if (ch.kind != query::Check::Kind::kAbsent) continue;
      Handle h = task.instantiate(p, values, p.terms()[static_cast<std::size_t>(ch.term)].atom);
      if (task.kb->table().has_variables(h)) {
        return Error{"action \"" + a.name + "\" has an AbsentLink with a variable of its own"};
      }
      // A fluent that can never hold never blocks; a static fact that holds does.
      if (!fluent_id(h, neg) && !is_fluent(h) && statics.contains(h)) possible = false;
    }
    return possible;
  };
  auto tidy = [](std::initializer_list<std::vector<std::uint32_t>*> lists) {
    for (auto* v : lists) {
      std::sort(v->begin(), v->end());
      v->erase(std::unique(v->begin(), v->end()), v->end());
    }
  };
  // The checks of `p` that read the state (PDDL's or, imply, forall, exists,
  // not of a formula), ground under `values` and folded over the static
  // facts, as alternatives: each facts that must hold and must not. None:
  // no state meets them; one empty alternative: no condition.
  auto formulas = [&](const Action& a, const query::Pattern& p, const std::vector<Handle>& values) -> Result<Dnf> {
    Dnf all{Conj{}};
    for (const query::Check& ch : p.checks()) {
      if (!reads_state(task.kb->table(), p, ch)) continue;
      Result<Dnf> d = dnf(task, p, values, p.terms()[static_cast<std::size_t>(ch.term)].atom, false, statics);
      if (!d) return Error{"action \"" + a.name + "\": " + d.error().message};
      Result<Dnf> both = product(all, d.value());
      if (!both) return Error{"action \"" + a.name + "\": " + both.error().message};
      all = std::move(both.value());
      if (all.empty()) break;
    }
    return all;
  };
  // The facts of `c` as numbered facts; false if a fact that must hold is
  // not one (it never holds: the alternative is impossible).
  auto numbered = [&](const Conj& c, std::vector<std::uint32_t>& pre, std::vector<std::uint32_t>& neg) {
    for (Handle h : c.pos) {
      if (!fluent_id(h, pre)) return false;
    }
    for (Handle h : c.neg) fluent_id(h, neg);  // a fact never reached never blocks
    return true;
  };
  auto contradicts = [](const std::vector<std::uint32_t>& pre, const std::vector<std::uint32_t>& neg) {
    return std::any_of(pre.begin(), pre.end(), [&](std::uint32_t f) { return std::find(neg.begin(), neg.end(), f) != neg.end(); });
  };
  for (std::size_t ai = 0; ai < task.actions.size(); ++ai) {
    const Action& a = task.actions[ai];
    for (std::size_t gi = 0; gi < groundings[ai].size(); ++gi) {
      const std::vector<Handle>& values = groundings[ai][gi];
      if (auto e = budget(a)) return *e;
      Operator op{static_cast<int>(ai), values, {}, {}, {}, {}, 1, {}};
      if (task.has_costs) op.cost = task.search_cost(Transition{static_cast<int>(ai), values});
      Result<bool> possible = conditions(a, a.pattern, values, op.pre, op.neg);
      if (!possible) return possible.error();
      if (!possible.value()) continue;
      Result<Dnf> alternatives = formulas(a, a.pattern, values);
      if (!alternatives) return alternatives.error();
      if (alternatives->empty()) continue;
      for (Handle add : a.adds) fluent_id(task.instantiate(a, values, add), op.add);
      for (Handle del : a.deletes) fluent_id(task.instantiate(a, values, del), op.del);
      if (!a.conditional.empty()) {
        for (const auto& [k, cv] : conditional[ai][gi]) {
          const ConditionalEffect& ce = a.conditional[static_cast<std::size_t>(k)];
          CondEffect base;
          Result<bool> can = conditions(a, ce.pattern, cv, base.pre, base.neg);
          if (!can) return can.error();
          if (!can.value()) continue;
          Result<Dnf> when = formulas(a, ce.pattern, cv);
          if (!when) return when.error();
          for (Handle add : ce.adds) fluent_id(task.instantiate(ce.pattern, cv, add), base.add);
          for (Handle del : ce.deletes) fluent_id(task.instantiate(ce.pattern, cv, del), base.del);
          if (base.add.empty() && base.del.empty()) continue;
          for (const Conj& alt : when.value()) {
            CondEffect e = base;
            if (!numbered(alt, e.pre, e.neg) || contradicts(e.pre, e.neg)) continue;
            // What the step's own preconditions already say is no condition.
            std::erase_if(e.pre, [&](std::uint32_t f) { return std::find(op.pre.begin(), op.pre.end(), f) != op.pre.end(); });
            if (e.pre.empty() && e.neg.empty()) {  // unconditional after all (a forall without when)
              op.add.insert(op.add.end(), e.add.begin(), e.add.end());
              op.del.insert(op.del.end(), e.del.begin(), e.del.end());
              break;
            }
            tidy({&e.pre, &e.neg, &e.add, &e.del});
            op.cond.push_back(std::move(e));
          }
        }
      }
      std::erase_if(op.del, [&](std::uint32_t f) { return std::find(op.add.begin(), op.add.end(), f) != op.add.end(); });
      conditional_ = conditional_ || !op.cond.empty();
      // An operator per alternative of its formulas (one, without any).
      for (std::size_t i = 0; i < alternatives->size(); ++i) {
        Operator alt = i + 1 < alternatives->size() ? op : std::move(op);
        if (!numbered((*alternatives)[i], alt.pre, alt.neg)) continue;
        tidy({&alt.pre, &alt.neg, &alt.add, &alt.del});
        if (contradicts(alt.pre, alt.neg)) continue;
        ops_.push_back(std::move(alt));
      }
    }
  }
  cost_unit_ = task.cost_scale;
  unit_costs_ = std::all_of(ops_.begin(), ops_.end(), [&](const Operator& o) { return o.cost == ops_[0].cost; });
  return Ok{};
}

std::vector<int> GroundedTask::costs(CostType type) const {
  std::vector<int> c(ops_.size());
  for (std::uint32_t o = 0; o < ops_.size(); ++o) c[o] = cost(o, type);
  return c;
}

std::string to_string(CostType t) {
  switch (t) {
    case CostType::kOne: return "one";
    case CostType::kPlusOne: return "plusone";
    case CostType::kNormal: break;
  }
  return "normal";
}

std::optional<CostType> parse_cost_type(std::string_view text) {
  for (CostType t : {CostType::kNormal, CostType::kOne, CostType::kPlusOne}) {
    if (text == to_string(t)) return t;
  }
  return std::nullopt;
}

// The achievers of each fact, and the applicability index: each operator
// under its precondition fact that fewest operators need.
void GroundedTask::build_index() {
  achievers_.assign(facts_.size(), {});
  for (std::uint32_t o = 0; o < ops_.size(); ++o) {
    for (std::uint32_t f : ops_[o].add) achievers_[f].push_back(o);
    for (const CondEffect& e : ops_[o].cond) {
      for (std::uint32_t f : e.add) {
        if (achievers_[f].empty() || achievers_[f].back() != o) achievers_[f].push_back(o);
      }
    }
  }

  // The applicability index.
  std::vector<std::uint32_t> uses(facts_.size(), 0);
  for (const Operator& op : ops_) {
    for (std::uint32_t f : op.pre) ++uses[f];
  }
  std::vector<std::uint32_t> key_of(ops_.size(), 0);
  key_begin_.assign(facts_.size() + 1, 0);
  for (std::size_t o = 0; o < ops_.size(); ++o) {
    const auto& pre = ops_[o].pre;
    if (pre.empty()) {
      keyless_.push_back(static_cast<std::uint32_t>(o));
      continue;
    }
    key_of[o] = *std::min_element(pre.begin(), pre.end(), [&](std::uint32_t a, std::uint32_t b) {
      return uses[a] < uses[b];
    });
    ++key_begin_[key_of[o] + 1];
  }
  for (std::size_t f = 0; f < facts_.size(); ++f) key_begin_[f + 1] += key_begin_[f];
  key_ops_.resize(key_begin_.back());
  {
    std::vector<std::uint32_t> fill(key_begin_.begin(), key_begin_.end() - 1);
    for (std::size_t o = 0; o < ops_.size(); ++o) {
      if (!ops_[o].pre.empty()) key_ops_[fill[key_of[o]]++] = static_cast<std::uint32_t>(o);
    }
  }
}

void GroundedTask::set_goal(const Task& task, const query::Pattern& goal, const absl::flat_hash_set<Handle>& statics) {
  // A goal without variables is a set of facts that must (not) hold; a
  // formula in it (PDDL's or, forall, exists, imply) is folded over the
  // static facts, and kept as facts when that leaves one alternative (with
  // more, the goal test is the matcher's, and only goalcount and blind apply).
  const bool closed = goal.variables().empty() && goal.clauses().empty() &&
                      std::all_of(goal.checks().begin(), goal.checks().end(), [&](const query::Check& ch) {
                        return ch.kind == query::Check::Kind::kAbsent || reads_state(task.kb->table(), goal, ch);
                      });
  if (!closed) return;
  Dnf alternatives{Conj{}};
  for (const query::Check& ch : goal.checks()) {
    if (ch.kind != query::Check::Kind::kEvaluate) continue;
    Result<Dnf> d = dnf(task, goal, {}, goal.terms()[static_cast<std::size_t>(ch.term)].atom, false, statics);
    if (!d) return;
    Result<Dnf> both = product(alternatives, d.value());
    if (!both) return;
    alternatives = std::move(both.value());
  }
  if (alternatives.size() > 1) return;
  goal_is_ground_ = true;
  if (alternatives.empty()) {
    goal_reachable_ = false;
    return;
  }
  for (Handle h : alternatives[0].pos) {
    auto it = fact_id_.find(h);
    if (it != fact_id_.end()) {
      goal_pos_.push_back(it->second);
    } else {
      goal_reachable_ = false;  // a fluent never reached (the static ones were folded)
    }
  }
  for (Handle h : alternatives[0].neg) {
    auto it = fact_id_.find(h);
    if (it != fact_id_.end()) goal_neg_.push_back(it->second);
  }
  {
    for (Handle h : goal.constant_clauses()) {
      auto it = fact_id_.find(h);
      if (it != fact_id_.end()) {
        goal_pos_.push_back(it->second);
      } else if (!statics.contains(h)) {
        goal_reachable_ = false;
      }
    }
    for (const query::Check& ch : goal.checks()) {
      if (ch.kind != query::Check::Kind::kAbsent) continue;
      Handle h = goal.terms()[static_cast<std::size_t>(ch.term)].atom;
      auto it = fact_id_.find(h);
      if (it != fact_id_.end()) {
        goal_neg_.push_back(it->second);
      } else if (statics.contains(h)) {
        goal_reachable_ = false;
      }
    }
  }
}

std::vector<std::uint64_t> GroundedTask::pack(const State& s) const {
  std::vector<std::uint64_t> bits(words_, 0);
  for (Handle h : s) {
    auto it = fact_id_.find(h);
    if (it != fact_id_.end()) bits[it->second / 64] |= std::uint64_t{1} << (it->second % 64);
  }
  return bits;
}

State GroundedTask::unpack(const std::uint64_t* bits) const {
  State s;
  for (std::uint32_t f = 0; f < facts_.size(); ++f) {
    if (holds(bits, f)) s.push_back(facts_[f]);
  }
  return s;  // facts_ is in handle order, so s is sorted
}

bool GroundedTask::applicable(const Operator& op, const std::uint64_t* bits) const {
  for (std::uint32_t f : op.pre) {
    if (!holds(bits, f)) return false;
  }
  for (std::uint32_t f : op.neg) {
    if (holds(bits, f)) return false;
  }
  return true;
}

void GroundedTask::applicable_operators(const std::uint64_t* bits, std::vector<std::uint32_t>& out) const {
  out.clear();
  for (std::uint32_t o : keyless_) {
    if (applicable(o, bits)) out.push_back(o);
  }
  for (std::size_t w = 0; w < words_; ++w) {
    for (std::uint64_t word = bits[w]; word != 0; word &= word - 1) {
      const std::size_t f = w * 64 + static_cast<std::size_t>(__builtin_ctzll(word));
      for (std::uint32_t i = key_begin_[f], end = key_begin_[f + 1]; i != end; ++i) {
        if (applicable(key_ops_[i], bits)) out.push_back(key_ops_[i]);
      }
    }
  }
  std::sort(out.begin(), out.end());
}

template <std::size_t W>
void GroundedTask::applicable_operators_fixed(const std::uint64_t* bits, std::vector<std::uint32_t>& out) const {
  out.clear();
  for (std::uint32_t o : keyless_) {
    if (applicable_fixed<W>(o, bits)) out.push_back(o);
  }
  for (std::size_t w = 0; w < W; ++w) {
    for (std::uint64_t word = bits[w] & keys_[w]; word != 0; word &= word - 1) {
      const std::size_t f = w * 64 + static_cast<std::size_t>(__builtin_ctzll(word));
      for (std::uint32_t i = key_begin_[f], end = key_begin_[f + 1]; i != end; ++i) {
        if (applicable_fixed<W>(key_ops_[i], bits)) out.push_back(key_ops_[i]);
      }
    }
  }
  // In operator order: an insertion sort, as they are few.
  for (std::size_t i = 1; i < out.size(); ++i) {
    const std::uint32_t o = out[i];
    std::size_t j = i;
    for (; j > 0 && out[j - 1] > o; --j) out[j] = out[j - 1];
    out[j] = o;
  }
}

template void GroundedTask::applicable_operators_fixed<1>(const std::uint64_t*, std::vector<std::uint32_t>&) const;
template void GroundedTask::applicable_operators_fixed<2>(const std::uint64_t*, std::vector<std::uint32_t>&) const;
template void GroundedTask::applicable_operators_fixed<3>(const std::uint64_t*, std::vector<std::uint32_t>&) const;
template void GroundedTask::applicable_operators_fixed<4>(const std::uint64_t*, std::vector<std::uint32_t>&) const;

void GroundedTask::build_masks() {
  auto add = [](std::vector<WordMask>& masks, std::size_t from, std::uint32_t f, bool second) {
    const auto word = static_cast<std::uint32_t>(f / 64);
    auto it = std::find_if(masks.begin() + static_cast<std::ptrdiff_t>(from), masks.end(),
                           [&](const WordMask& m) { return m.word == word; });
    if (it == masks.end()) it = masks.insert(masks.end(), WordMask{0, 0, word});
    (second ? it->b : it->a) |= std::uint64_t{1} << (f % 64);
  };
  pre_begin_.assign(1, 0);
  eff_begin_.assign(1, 0);
  for (const Operator& op : ops_) {
    const std::size_t p = pre_masks_.size(), e = eff_masks_.size();
    for (std::uint32_t f : op.pre) add(pre_masks_, p, f, false);
    for (std::uint32_t f : op.neg) add(pre_masks_, p, f, true);
    for (std::uint32_t f : op.add) add(eff_masks_, e, f, false);
    for (std::uint32_t f : op.del) add(eff_masks_, e, f, true);
    pre_begin_.push_back(static_cast<std::uint32_t>(pre_masks_.size()));
    eff_begin_.push_back(static_cast<std::uint32_t>(eff_masks_.size()));
  }
  keys_.assign(words_, 0);
  for (std::size_t f = 0; f + 1 < key_begin_.size(); ++f) {
    if (key_begin_[f + 1] != key_begin_[f]) keys_[f / 64] |= std::uint64_t{1} << (f % 64);
  }
  if (words_ > kDenseWords) return;
  const std::size_t w = words_;
  dense_.assign(ops_.size() * 4 * w, 0);
  for (std::size_t o = 0; o < ops_.size(); ++o) {
    std::uint64_t* m = dense_.data() + o * 4 * w;
    auto set = [&](std::size_t row, std::uint32_t f) { m[row * w + f / 64] |= std::uint64_t{1} << (f % 64); };
    for (std::uint32_t f : ops_[o].pre) set(0, f);
    for (std::uint32_t f : ops_[o].neg) set(1, f);
    for (std::uint32_t f : ops_[o].add) set(2, f);
    for (std::uint32_t f : ops_[o].del) set(3, f);
  }
}

void GroundedTask::apply(const Operator& op, const std::uint64_t* bits, std::uint64_t* out) const {
  for (std::size_t i = 0; i < words_; ++i) out[i] = bits[i];
  for (std::uint32_t f : op.del) out[f / 64] &= ~(std::uint64_t{1} << (f % 64));
  for (std::uint32_t f : op.add) out[f / 64] |= std::uint64_t{1} << (f % 64);
  apply_conditional(op, bits, out);
}

void GroundedTask::apply_conditional(const Operator& op, const std::uint64_t* bits, std::uint64_t* out) const {
  if (op.cond.empty()) return;
  auto set = [&](std::uint32_t f) { out[f / 64] |= std::uint64_t{1} << (f % 64); };
  absl::InlinedVector<const CondEffect*, 8> firing;
  for (const CondEffect& e : op.cond) {
    if (std::all_of(e.pre.begin(), e.pre.end(), [&](std::uint32_t f) { return holds(bits, f); }) &&
        std::none_of(e.neg.begin(), e.neg.end(), [&](std::uint32_t f) { return holds(bits, f); })) {
      firing.push_back(&e);
      for (std::uint32_t f : e.del) out[f / 64] &= ~(std::uint64_t{1} << (f % 64));
    }
  }
  // Adds after every delete: an add wins, the step's own too.
  for (const CondEffect* e : firing) {
    for (std::uint32_t f : e->add) set(f);
  }
  if (!firing.empty()) {
    for (std::uint32_t f : op.add) set(f);
  }
}

bool GroundedTask::is_goal(const std::uint64_t* bits) {
  if (!goal_reachable_) return false;  // a goal fact no state can hold was dropped from goal_pos_
  if (goal_is_ground_) {
    for (std::uint32_t f : goal_pos_) {
      if (!holds(bits, f)) return false;
    }
    for (std::uint32_t f : goal_neg_) {
      if (holds(bits, f)) return false;
    }
    return true;
  }
  return lifted_->is_goal(unpack(bits));
}

}  // namespace atomplan::planner

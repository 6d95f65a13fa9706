// The grounded task's facts and operators, made from the groundings
// (reachability.h): a fact a number, an operator per grounding and
// alternative of its formulas, and the goal as facts.
#include <algorithm>
#include <initializer_list>

#include "planner/grounding/formula.h"
#include "planner/grounding/grounded_task.h"

namespace atomplan::planner {
namespace {

void tidy(std::initializer_list<std::vector<std::uint32_t>*> lists) {
  for (auto* v : lists) {
    std::sort(v->begin(), v->end());
    v->erase(std::unique(v->begin(), v->end()), v->end());
  }
}

bool contradicts(const std::vector<std::uint32_t>& pre, const std::vector<std::uint32_t>& neg) {
  return std::any_of(pre.begin(), pre.end(),
                     [&](std::uint32_t f) { return std::find(neg.begin(), neg.end(), f) != neg.end(); });
}

// What one grounding's operator is made of, over the numbered facts.
class OperatorBuilder {
 public:
  OperatorBuilder(const Task& task, const absl::flat_hash_map<Handle, std::uint32_t>& fact_id,
                  const absl::flat_hash_set<Handle>& statics)
      : task_(task), fact_id_(fact_id), statics_(statics) {}

  // The operators of action `ai`'s grounding `values` (none, one, or one per
  // alternative of its formulas), appended to `out`; `conditional` are the
  // grounding's conditional effects.
  Status make(std::size_t ai, const std::vector<Handle>& values,
              const std::vector<std::pair<int, std::vector<Handle>>>& conditional, std::vector<Operator>& out) {
    const Action& a = task_.actions[ai];
    Operator op{static_cast<int>(ai), values, {}, {}, {}, {}, 1, {}};
    if (task_.has_costs) op.cost = task_.search_cost(Transition{static_cast<int>(ai), values});
    Result<bool> possible = conditions(a, a.pattern, values, op.pre, op.neg);
    if (!possible) return possible.error();
    if (!possible.value()) return Ok{};
    Result<Dnf> alternatives = formulas(a, a.pattern, values);
    if (!alternatives) return alternatives.error();
    if (alternatives->empty()) return Ok{};
    for (Handle add : a.adds) fluent_id(task_.instantiate(a, values, add), op.add);
    for (Handle del : a.deletes) fluent_id(task_.instantiate(a, values, del), op.del);
    for (const auto& [k, cv] : conditional) {
      if (Status s = conditional_effect(a, a.conditional[static_cast<std::size_t>(k)], cv, op); !s) return s;
    }
    std::erase_if(op.del, [&](std::uint32_t f) { return std::find(op.add.begin(), op.add.end(), f) != op.add.end(); });
    conditional_ = conditional_ || !op.cond.empty();
    // An operator per alternative of its formulas (one, without any).
    for (std::size_t i = 0; i < alternatives->size(); ++i) {
      Operator alt = i + 1 < alternatives->size() ? op : std::move(op);
      if (!numbered((*alternatives)[i], alt.pre, alt.neg)) continue;
      tidy({&alt.pre, &alt.neg, &alt.add, &alt.del});
      if (contradicts(alt.pre, alt.neg)) continue;
      out.push_back(std::move(alt));
    }
    return Ok{};
  }
  // Whether some grounding had conditional effects (even if no operator of it was kept).
  bool conditional() const { return conditional_; }

 private:
  // The conditional effect `ce` grounded by `cv`, into `op`: one effect per
  // alternative of its condition, or unconditional adds and deletes where
  // the step's own preconditions are the condition.
  Status conditional_effect(const Action& a, const ConditionalEffect& ce, const std::vector<Handle>& cv, Operator& op) {
    CondEffect base;
    Result<bool> can = conditions(a, ce.pattern, cv, base.pre, base.neg);
    if (!can) return can.error();
    if (!can.value()) return Ok{};
    Result<Dnf> when = formulas(a, ce.pattern, cv);
    if (!when) return when.error();
    for (Handle add : ce.adds) fluent_id(task_.instantiate(ce.pattern, cv, add), base.add);
    for (Handle del : ce.deletes) fluent_id(task_.instantiate(ce.pattern, cv, del), base.del);
    if (base.add.empty() && base.del.empty()) return Ok{};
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
    return Ok{};
  }

  bool fluent_id(Handle h, std::vector<std::uint32_t>& into) const {
    auto it = fact_id_.find(h);
    if (it == fact_id_.end()) return false;
    into.push_back(it->second);
    return true;
  }

  // The few static atoms recur in every operator: their shape test is kept.
  bool is_fluent(Handle h) {
    auto [it, fresh] = shape_is_fluent_.try_emplace(h, false);
    if (fresh) it->second = task_.is_fluent(h);
    return it->second;
  }

  // A pattern's clauses under `values` as facts that must hold and must not;
  // false when no state can meet them. A numbered fact is fluent; only an
  // atom that is not one needs the (costlier) shape test: a fluent never
  // reached makes them impossible, a static one is no condition.
  Result<bool> conditions(const Action& a, const query::Pattern& p, const std::vector<Handle>& values,
                          std::vector<std::uint32_t>& pre, std::vector<std::uint32_t>& neg) {
    bool possible = true;
    for (const query::Clause& c : p.clauses()) {
      Handle h = task_.instantiate(p, values, p.terms()[static_cast<std::size_t>(c.term)].atom);
      if (!fluent_id(h, pre) && is_fluent(h)) possible = false;
    }
    for (Handle h : p.constant_clauses()) {
      if (!fluent_id(h, pre) && is_fluent(h)) possible = false;
    }
    for (const query::Check& ch : p.checks()) {
      if (ch.kind != query::Check::Kind::kAbsent) continue;
      Handle h = task_.instantiate(p, values, p.terms()[static_cast<std::size_t>(ch.term)].atom);
      if (task_.kb->table().has_variables(h)) {
        return Error{"action \"" + a.name + "\" has an AbsentLink with a variable of its own"};
      }
      // A fluent that can never hold never blocks; a static fact that holds does.
      if (!fluent_id(h, neg) && !is_fluent(h) && statics_.contains(h)) possible = false;
    }
    return possible;
  }

  // The checks of `p` that read the state (PDDL's or, imply, forall, exists,
  // not of a formula), ground under `values` and folded over the static
  // facts, as alternatives: each facts that must hold and must not. None:
  // no state meets them; one empty alternative: no condition.
  Result<Dnf> formulas(const Action& a, const query::Pattern& p, const std::vector<Handle>& values) {
    Dnf all{Conj{}};
    for (const query::Check& ch : p.checks()) {
      if (!reads_state(task_.kb->table(), p, ch)) continue;
      Result<Dnf> d = dnf(task_, p, values, p.terms()[static_cast<std::size_t>(ch.term)].atom, false, statics_);
      if (!d) return Error{"action \"" + a.name + "\": " + d.error().message};
      Result<Dnf> both = product(all, d.value());
      if (!both) return Error{"action \"" + a.name + "\": " + both.error().message};
      all = std::move(both.value());
      if (all.empty()) break;
    }
    return all;
  }

  // The facts of `c` as numbered facts; false if a fact that must hold is
  // not one (it never holds: the alternative is impossible).
  bool numbered(const Conj& c, std::vector<std::uint32_t>& pre, std::vector<std::uint32_t>& neg) const {
    for (Handle h : c.pos) {
      if (!fluent_id(h, pre)) return false;
    }
    for (Handle h : c.neg) fluent_id(h, neg);  // a fact never reached never blocks
    return true;
  }

  const Task& task_;
  const absl::flat_hash_map<Handle, std::uint32_t>& fact_id_;
  const absl::flat_hash_set<Handle>& statics_;
  absl::flat_hash_map<Handle, bool> shape_is_fluent_;
  bool conditional_ = false;
};

}  // namespace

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
  OperatorBuilder builder(task, fact_id_, statics);
  const std::vector<std::pair<int, std::vector<Handle>>> none;
  for (std::size_t ai = 0; ai < task.actions.size(); ++ai) {
    const Action& a = task.actions[ai];
    for (std::size_t gi = 0; gi < groundings[ai].size(); ++gi) {
      if (auto e = budget(a)) return *e;
      const auto& effects = a.conditional.empty() ? none : conditional[ai][gi];
      if (Status s = builder.make(ai, groundings[ai][gi], effects, ops_); !s) return s;
    }
  }
  conditional_ = builder.conditional();
  cost_unit_ = task.cost_scale;
  unit_costs_ = std::all_of(ops_.begin(), ops_.end(), [&](const Operator& o) { return o.cost == ops_[0].cost; });
  return Ok{};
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
      unreachable_goal_.push_back(h);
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
        unreachable_goal_.push_back(h);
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

}  // namespace atomplan::planner

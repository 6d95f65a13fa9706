#include "planner/grounding/reachability.h"

#include <algorithm>

#include "planner/grounding/formula.h"

namespace atomplan::planner {
namespace {

namespace types = atomspace::types;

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

query::Pattern relaxed(const atomspace::AtomTable& tab, const query::Pattern& p) {
  return p.without_negative_checks().without_checks([&](const query::Check& ch) { return reads_state(tab, p, ch); });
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

Status grounding_supports(const Action& a) {
  if (Status s = supported(a, a.pattern, "precondition"); !s) return s;
  for (const ConditionalEffect& ce : a.conditional) {
    if (Status s = supported(a, ce.pattern, "effect condition"); !s) return s;
  }
  return Ok{};
}


Grounder::Grounder(const Task& task, std::size_t max_operators, StopFlag* stop, std::size_t memory_bytes)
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

Status Grounder::reach() {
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

Status Grounder::collect() {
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

bool Grounder::out_of_budget() {
  if ((++polls_ & 1023) != 0) return false;
  if (task_.kb->table().bytes_used() + reached_.size() * 48 + total_ * 64 > memory_bytes_) {
    ended_ = StopReason::kMemory;
    if (stop_ != nullptr) stop_->request(StopReason::kMemory);
  } else if (stop_requested(stop_)) {
    ended_ = stop_->reason();
  }
  return ended_ != StopReason::kNone;
}

Error Grounder::limit_error(const Action& a, const std::string& count) const {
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

bool Grounder::run(std::size_t ai, std::span<const Handle> prebound) {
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

bool Grounder::effects(std::size_t ai, const std::vector<Handle>& values, EffectSink f) {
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

void Grounder::show(const std::vector<Handle>& facts) {
  for (Handle h : facts) view_.add_structure(h);
  State current(reached_.begin(), reached_.end());
  std::sort(current.begin(), current.end());
  view_.load(current);
}

}  // namespace atomplan::planner

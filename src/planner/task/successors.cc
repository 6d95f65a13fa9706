#include "planner/task/successors.h"

#include <algorithm>

#include "query/matcher.h"

namespace atomplan::planner {

LiftedSuccessorGenerator::LiftedSuccessorGenerator(const Task& task) : task_(task), view_(task), goal_(task.goal) {
  for (const Action& a : task.actions) {
    actions_.emplace_back(a.pattern);
    conditional_.emplace_back();
    for (const ConditionalEffect& ce : a.conditional) conditional_.back().emplace_back(ce.pattern);
  }
}

void LiftedSuccessorGenerator::expand(const State& s, std::vector<Transition>& transitions,
                                      std::vector<State>& next) {
  view_.load(s);
  const std::size_t first = transitions.size();
  // What the expansion holds, polled every 256 successors against the limits.
  std::size_t bytes = 0;
  auto stopped = [&](std::size_t count, std::size_t each) {
    bytes += each;
    if (stop_ == nullptr || count % 256 != 0) return false;
    if (max_bytes_ > 0 && bytes > max_bytes_) stop_->request(StopReason::kMemory);
    return stop_->requested();
  };
  bool halted = false;
  for (std::size_t a = 0; a < task_.actions.size() && !halted; ++a) {
    query::GroundingSink sink = [&](const query::Grounding& g) {
      transitions.push_back(Transition{static_cast<int>(a), g.values});
      halted = stopped(transitions.size(), sizeof(Transition) + g.values.size() * sizeof(Handle));
      return !halted;
    };
    actions_[a].run(view_, {}, sink);
  }
  for (std::size_t i = first; i < transitions.size(); ++i) {
    next.push_back(apply(s, transitions[i]));
    if (!halted && stopped(i + 1, sizeof(State) + next.back().size() * sizeof(Handle))) halted = true;
    if (halted && stop_->flagged()) {
      transitions.resize(next.size());  // the successors made so far, each with its transition
      break;
    }
  }
}

bool LiftedSuccessorGenerator::is_goal(const State& s) {
  view_.load(s);
  return goal_.satisfiable(view_);
}

State LiftedSuccessorGenerator::apply(const State& s, const Transition& t) {
  const Action& act = task_.actions[static_cast<std::size_t>(t.action)];
  std::vector<Handle>& del = scratch_;
  del.clear();
  for (Handle d : act.deletes) del.push_back(task_.instantiate(act, t.values, d));
  adds_.clear();
  for (Handle add : act.adds) adds_.push_back(task_.instantiate(act, t.values, add));
  if (!act.conditional.empty()) {
    // Every condition is matched on the state before the step.
    view_.load(s);
    std::vector<Handle> prebound;
    for (std::size_t k = 0; k < act.conditional.size(); ++k) {
      const ConditionalEffect& ce = act.conditional[k];
      prebound.assign(ce.pattern.variables().size(), Handle());
      for (std::size_t i = 0; i < ce.outer.size(); ++i) prebound[static_cast<std::size_t>(ce.outer[i])] = t.values[i];
      query::GroundingSink sink = [&](const query::Grounding& g) {
        for (Handle d : ce.deletes) del.push_back(task_.instantiate(ce.pattern, g.values, d));
        for (Handle add : ce.adds) adds_.push_back(task_.instantiate(ce.pattern, g.values, add));
        return true;
      };
      conditional_[static_cast<std::size_t>(t.action)][k].run(view_, prebound, sink);
    }
  }
  std::sort(del.begin(), del.end());
  State r;
  r.reserve(s.size() + adds_.size());
  std::set_difference(s.begin(), s.end(), del.begin(), del.end(), std::back_inserter(r));
  for (Handle h : adds_) {
    view_.add_structure(h);
    r.push_back(h);
  }
  std::sort(r.begin(), r.end());
  r.erase(std::unique(r.begin(), r.end()), r.end());
  return r;
}

std::vector<std::vector<Handle>> LiftedSuccessorGenerator::groundings(const State& s, int action,
                                                                     const std::vector<Handle>& prebound) {
  view_.load(s);
  std::vector<std::vector<Handle>> r;
  query::GroundingSink sink = [&](const query::Grounding& g) {
    r.push_back(g.values);
    return true;
  };
  actions_[static_cast<std::size_t>(action)].run(view_, prebound, sink);
  return r;
}

}  // namespace atomplan::planner

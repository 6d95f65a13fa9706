#include "planner/successors.h"

#include <algorithm>

#include "query/matcher.h"

namespace atomplan::planner {

LiftedSuccessorGenerator::LiftedSuccessorGenerator(const Task& task) : task_(task), view_(task), goal_(task.goal) {
  for (const Action& a : task.actions) actions_.emplace_back(a.pattern);
}

void LiftedSuccessorGenerator::expand(const State& s, std::vector<Transition>& transitions,
                                      std::vector<State>& next) {
  view_.load(s);
  const std::size_t first = transitions.size();
  for (std::size_t a = 0; a < task_.actions.size(); ++a) {
    query::GroundingSink sink = [&](const query::Grounding& g) {
      transitions.push_back(Transition{static_cast<int>(a), g.values});
      return true;
    };
    actions_[a].run(view_, {}, sink);
  }
  for (std::size_t i = first; i < transitions.size(); ++i) next.push_back(apply(s, transitions[i]));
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
  std::sort(del.begin(), del.end());
  State r;
  r.reserve(s.size() + act.adds.size());
  std::set_difference(s.begin(), s.end(), del.begin(), del.end(), std::back_inserter(r));
  for (Handle add : act.adds) {
    Handle h = task_.instantiate(act, t.values, add);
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

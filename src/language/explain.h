// Why and why not, in the operator's words: a plan step explained by its
// causal links (what it makes true, which later step needs that, and the goal
// that step serves), for the manipulation actions (pickup, place, stack,
// unstack) whose preconditions and effects are the operator's vocabulary.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "facts/fact.h"

namespace atomplan::language {

struct PlanStep {
  std::string action;
  std::vector<std::string> args;
  // Why the step is in the plan in the task's own words, from the planner's
  // causal links (planner/task/causal_links.h): the answer for an action of
  // another domain. May be empty.
  std::string links;
};

// What a step makes true and what it needs, as facts (empty for an action
// that is not one of the four).
std::vector<facts::Fact> step_achieves(const PlanStep& step);
std::vector<facts::Fact> step_needs(const PlanStep& step);

// Why step `i` is in the plan: the goal fact it makes true ("To have SnapRing1
// on the workbench, as the goal says."), or the first later step that needs
// what it makes true and what that step is for ("To clear SnapRing2, which
// must go on BearingSleeve2.").
std::string why_step(const std::vector<PlanStep>& plan, std::size_t i, const std::vector<facts::Fact>& goal,
                     const std::function<bool(const std::string&)>& fixed);

// The step "Why did you unstack SnapRing1?" (or "Why take SnapRing2 out of
// the red bin?") asks about: the first whose action the verb names and whose
// first object the sentence names; plan.size() when none is. "Why?" alone asks
// about the first step.
std::size_t asked_step(const std::vector<PlanStep>& plan, const std::string& question);

// Whether a sentence asks why ("Why?", "Why did you ...?") or why not ("Why
// not?").
bool asks_why(const std::string& sentence);
bool asks_why_not(const std::string& sentence);

// What the robot remembers to explain itself: the last plan (empty when
// none was made or it failed), the goal it served, the facts it started
// from, and why the last sentence or plan was refused.
struct ExplanationContext {
  bool planned = false;
  std::vector<PlanStep> plan;
  std::vector<facts::Fact> goal, facts;
  std::string last_refusal;
};
// The answer to "Why?", "Why did you ...?" or "Why not?" (the shell's, the
// console's and the ROS node's); nullopt when `sentence` asks neither.
std::optional<std::string> explain(const std::string& sentence, const ExplanationContext& c);

}  // namespace atomplan::language

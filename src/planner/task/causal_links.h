// A plan's causal links, as partial-order planning names them: the step that
// makes true each fact a later step (or the goal) needs. They say what every
// step is for, in any domain: "Why (unstack c a)?" -- "It makes (clear a)
// true, which step 3, (pickup a), needs; ... (on a b), which the goal needs."
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "planner/task/task.h"

namespace atomplan::planner {

struct CausalLink {
  std::size_t producer = 0;  // the step that makes `fact` true
  Handle fact;
  std::size_t consumer = 0;  // the step that needs it, or plan.size(): the goal
  bool absent = false;       // the producer makes `fact` false, which the consumer needs
};

// The links of a valid plan, by consumer, then by the order of the
// consumer's preconditions (present ones, then absent ones). A fact is
// linked to the last step before its consumer that made it true (or, for a
// fact that must be absent, false); what the initial state gives has no
// link. Only what must hold is linked: a choice among facts or a conditional
// effect's condition is not.
std::vector<CausalLink> causal_links(const Task& task, const std::vector<Transition>& plan);

// why_step() (atomplan/planner.h) tells a step's links in the task's own
// words: facts and steps as PDDL writes them. why_steps() tells every step's
// (the links found once), the steps numbered from `first` (a plan that
// continues another).
std::vector<std::string> why_steps(const Task& task, const std::vector<Transition>& plan, std::size_t first = 1);

// A fact as PDDL writes it, "(on a b)", when it is a predicate over nodes;
// other atoms as compact Atomese. A step likewise: "(stack a b)".
std::string fact_text(const Task& task, Handle fact);
std::string step_words(const Task& task, const Transition& step);

}  // namespace atomplan::planner

// The robot's loop with a knowledge base's lessons (run_with_lessons in loop.h).
#include <optional>
#include <string>

#include "robot/loop.h"
#ifdef ATOMPLAN_HAVE_PERSIST
#include "persist/lessons.h"
#endif

namespace atomplan::robot {

#ifdef ATOMPLAN_HAVE_PERSIST
namespace {

persist::Outcome outcome_of(const CommandResult& res, bool as_expected) {
  using F = CommandResult::Fault;
  if (res.fault == F::kGraspFailed) return persist::Outcome::kGraspFailed;
  if (res.fault == F::kDropped) return persist::Outcome::kDropped;
  return res.ok && as_expected ? persist::Outcome::kDone : persist::Outcome::kFailed;
}

// What the lessons add to the options: notes, recall, the steps' outcomes.
void learn_with(persist::Lessons& lessons, LoopOptions& options) {
  if (auto trouble = lessons.troublesome(); trouble) {
    for (const std::string& t : trouble.value()) {
      options.notes.push_back("The lessons learnt say " + t +
                              "; I will look after each of its steps, as always, and you may want to check how it "
                              "is gripped.");
    }
  }
  options.planner = [&lessons](const planner::Task& task, const planner::PlanRequest& request, std::string& note) {
    std::optional<persist::Lessons::Recalled> recalled;
    planner::PlanResult r = persist::plan_with_lessons(lessons, task, request, &recalled);
    if (recalled) {
      note = "I remember a plan for this (learnt " + std::to_string(static_cast<long long>(recalled->age_seconds)) +
             " s ago by " + recalled->learnt_by + "); it still works from here.";
    }
    return r;
  };
  auto said = options.on_log;
  auto also = options.on_step;
  options.on_step = [&lessons, said, also](const Command& step, const CommandResult& res, bool as_expected) {
    if (Status s = lessons.record(step.action, step.args, outcome_of(res, as_expected), res.message); !s && said) {
      said("robot", "I could not record that step in the knowledge base: " + s.error().message);
    }
    if (also) also(step, res, as_expected);
  };
}

}  // namespace
#endif

LoopReport run_with_lessons(const perception::Scene& scene, const std::vector<Fact>& goal, Manipulator& executor,
                            Human& op, language::Interpreter& interpreter,
                            const std::function<Result<perception::Percept>()>& look,
                            const std::function<world::World()>& truth, LoopOptions options,
                            persist::Lessons* lessons) {
#ifdef ATOMPLAN_HAVE_PERSIST
  if (lessons != nullptr) learn_with(*lessons, options);
#else
  (void)lessons;
#endif
  return run_loop(scene, goal, executor, op, interpreter, look, truth, options);
}

}  // namespace atomplan::robot

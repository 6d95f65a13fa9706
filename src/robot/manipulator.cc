#include "robot/manipulator.h"

#include <algorithm>

namespace atomplan::robot {

std::string Command::to_string() const {
  std::string s = action;
  for (const std::string& a : args) s += " " + a;
  return s;
}

SimulatedManipulator::SimulatedManipulator(world::World truth, double fault_rate, unsigned seed,
                                           std::string drop_surface)
    : truth_(std::move(truth)), fault_rate_(fault_rate), rng_(seed), drop_surface_(std::move(drop_surface)) {}

CommandResult SimulatedManipulator::execute(const Command& step) {
  const std::vector<world::Fact> before_facts = truth_.facts();
  CommandResult r = act(step);
  const std::vector<world::Fact> after = truth_.facts();
  for (const auto& f : after) {
    if (std::find(before_facts.begin(), before_facts.end(), f) == before_facts.end()) r.added.push_back(f);
  }
  for (const auto& f : before_facts) {
    if (std::find(after.begin(), after.end(), f) == after.end()) r.removed.push_back(f);
  }
  return r;
}

CommandResult SimulatedManipulator::act(const Command& step) {
  std::uniform_real_distribution<double> u(0, 1);
  const bool grasp = step.action == "pickup" || step.action == "unstack";
  const bool fault = fault_rate_ > 0 && u(rng_) < fault_rate_;
  if (fault && grasp) {
    ++faults_;
    return {false, "the grasp of " + step.args[0] + " failed; it did not move", {}, {},
            CommandResult::Fault::kGraspFailed};
  }
  world::World before = truth_;
  Command real = step;
  if (grasp && step.args.size() == 2) {
    // The gripper lifts the object from whatever it really rests on.
    if (auto under = truth_.below(step.args[0])) {
      const bool surface = std::find(truth_.surfaces.begin(), truth_.surfaces.end(), *under) != truth_.surfaces.end();
      real = Command{surface ? "pickup" : "unstack", {step.args[0], *under}};
    }
  }
  if (Status s = truth_.apply(real.action, real.args); !s) {
    return {false, "cannot " + step.to_string() + ": " + s.error().message, {}, {}, CommandResult::Fault::kRefused};
  }
  if (fault && !grasp) {  // dropped on the way: it lands on the drop surface instead
    ++faults_;
    truth_ = before;
    truth_.held.reset();
    truth_.piles[drop_surface_].push_back({step.args[0]});
    return {false, step.args[0] + " slipped from the gripper and fell onto " + drop_surface_, {}, {},
            CommandResult::Fault::kDropped};
  }
  return {true, "done: " + step.to_string()};
}

}  // namespace atomplan::robot

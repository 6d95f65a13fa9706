// Acting: a Manipulator (the arm) carries out one Command (a plan step by
// names: an action and its objects) and says whether it succeeded; a real arm
// implements it as well. SimulatedManipulator does so on a true world of its own, which
// may differ from what the robot believes (the operator may have been wrong),
// with seeded faults: a grasp that fails (nothing moves) and a held object
// that drops onto the workbench while being carried.
#pragma once

#include <optional>
#include <random>
#include <string>
#include <vector>

#include "world/world.h"

namespace atomplan::robot {

// A plan step as the arm is told it: an action and the names of its objects.
struct Command {
  std::string action;
  std::vector<std::string> args;
  std::string to_string() const;  // "stack SnapRing1 SnapRing2"
};

struct CommandResult {
  bool ok = false;
  std::string message;                 // what happened, in English
  std::vector<world::Fact> added, removed;  // what changed in the world
  // Why it did not succeed, when the arm can tell.
  enum class Fault { kNone, kGraspFailed, kDropped, kRefused };
  Fault fault = Fault::kNone;
};

class Manipulator {
 public:
  virtual ~Manipulator() = default;
  virtual CommandResult execute(const Command& step) = 0;
  // What the gripper holds (its own sensor).
  virtual std::optional<std::string> holding() const = 0;
};

class SimulatedManipulator : public Manipulator {
 public:
  SimulatedManipulator(world::World truth, double fault_rate = 0, unsigned seed = 1,
                       std::string drop_surface = "workbench");
  CommandResult execute(const Command& step) override;
  std::optional<std::string> holding() const override { return truth_.held; }
  const world::World& truth() const { return truth_; }
  int faults() const { return faults_; }

 private:
  CommandResult act(const Command& step);
  world::World truth_;
  double fault_rate_;
  std::mt19937 rng_;
  std::string drop_surface_;
  int faults_ = 0;
};

}  // namespace atomplan::robot

// Sense, plan, act: the paper's whole loop. The robot looks (camera and
// perception), asks the operator about the objects it cannot see, completes
// its belief, plans, and executes the plan step by step; after each step it
// looks again and compares what it sees with what the step should have done.
// When they differ (a failed grasp, a dropped object, a wrong answer), it
// repairs its belief from what it sees and plans again from there. The run
// ends with the goal reached or with an account of why not.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "language/dialogue.h"
#include "atomplan/planner.h"
#include "perception/perception.h"
#include "robot/manipulator.h"

namespace atomplan::persist {
class Lessons;
}

namespace atomplan::robot {

using language::Fact;

// The human operator ("Human", so that "operator" names only the planner's
// grounded actions): answers the robot's questions in English.
class Human {
 public:
  virtual ~Human() = default;
  virtual std::string answer(const std::string& question) = 0;
};

// Answers from a script of sentences: for a question about X, the first
// unused sentence that names X ("I do not know." if none).
class ScriptedHuman : public Human {
 public:
  explicit ScriptedHuman(std::vector<std::string> sentences) : sentences_(std::move(sentences)) {}
  std::string answer(const std::string& question) override;

 private:
  std::vector<std::string> sentences_;
  std::vector<bool> used_;
};

// The steps of a plan from `facts` to `goal` with the actions of the Atomese
// `domain` file, planned as `request` says (by default a shortest plan by
// breadth-first search, within 30 s); the error gives every reason.
// How a task is planned: planner::plan by default; a knowledge base's
// lessons (persist/lessons.h) answer from memory. `note` may say how.
using Planner = std::function<planner::PlanResult(const planner::Task&, const planner::PlanRequest&, std::string& note)>;
Result<std::vector<Command>> plan_steps(const std::string& domain, const std::vector<Fact>& facts,
                                     const std::vector<Fact>& goal, const planner::PlanRequest& request,
                                     const Planner& planner = nullptr, std::string* note = nullptr);

struct LoopReport {
  bool reached = false;
  std::string why;                        // when not reached
  std::vector<std::string> log;           // what the robot saw, asked, heard, did
  std::vector<Command> executed;             // the steps that succeeded
  std::vector<Fact> belief;                  // what the robot believed at the end
  std::vector<world::World> frames;       // the true world first and after each step
  std::vector<std::string> frame_titles;
  int replans = 0;
};

struct LoopOptions {
  std::string domain;      // Atomese actions
  planner::PlanRequest planning = [] {
    planner::PlanRequest r;
    r.seconds = 30;
    return r;
  }();
  int max_replans = 10;
  bool insist = false;     // the operator's word beats the camera's
  Planner planner;         // null: planner::plan
  // Called after each executed step: what it was, what the arm said, and
  // whether what the camera saw afterwards was what the step should do.
  std::function<void(const Command&, const CommandResult&, bool as_expected)> on_step;
  // Called when the operator's answers changed what the robot was told,
  // before it goes on; a failure is logged and the run goes on.
  std::function<Status(const facts::Belief& before, const facts::Belief& after)> on_told;
  // What the operator told before the run (e.g. a knowledge base's facts):
  // the robot asks only about what it neither sees nor was told.
  facts::Belief told;
  // Said at the start (e.g. what the lessons learnt say of the objects).
  std::vector<std::string> notes;
  // Called with each line of the log as it is said (who: camera, robot,
  // operator), for a live view of the run.
  std::function<void(const std::string& who, const std::string& text)> on_log;
  // Asked before each step and each plan: true ends the run ("cancelled").
  std::function<bool()> cancelled;
};

// `look` renders and perceives the current true world; `truth` reads it for
// the storyboard (a real robot would have none).
LoopReport run_loop(const perception::Scene& scene, const std::vector<Fact>& goal, Manipulator& executor,
                    Human& op, language::Interpreter& interpreter,
                    const std::function<Result<perception::Percept>()>& look,
                    const std::function<world::World()>& truth, const LoopOptions& options);

// run_loop with what a knowledge base learnt (persist/lessons.h): the
// objects that often fail are named at the start, a plan remembered for the
// same task that still works from here is taken instead of planning (and a
// new plan remembered), and every executed step's outcome is recorded. The
// demo, `atomplan serve` and the ROS node all run the robot through it; with
// `lessons` null (or a build without the knowledge base) it is run_loop.
LoopReport run_with_lessons(const perception::Scene& scene, const std::vector<Fact>& goal, Manipulator& executor,
                            Human& op, language::Interpreter& interpreter,
                            const std::function<Result<perception::Percept>()>& look,
                            const std::function<world::World()>& truth, LoopOptions options,
                            persist::Lessons* lessons);

}  // namespace atomplan::robot

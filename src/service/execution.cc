// A served robot's run: the paper's loop over the front end's arm, camera
// and operator (ExecutionIO), with the lessons of its knowledge base.
#include "service/core_impl.h"

#include <algorithm>

namespace atomplan::service {
namespace {

// The arm behind the front end (a ROS action, the simulated workcell); each
// step's start and end are feedback.
class Arm final : public robot::Manipulator {
 public:
  // `fixed`: the scene's fixed objects, for the steps told in English.
  Arm(ExecutionIO& io, const perception::Scene& scene) : io_(io), holding_(io.holding()) {
    for (const facts::Fact& f : scene.kinds) {
      if (f.predicate == "is-a" && f.args.size() == 2 && f.args[1] == "fixed-object") fixed_.push_back(f.args[0]);
    }
  }
  robot::CommandResult execute(const robot::Command& step) override {
    auto fixed = [&](const std::string& n) { return std::find(fixed_.begin(), fixed_.end(), n) != fixed_.end(); };
    const StepData data{step.action, step.args, "", facts::step_sentence(step.action, step.args, fixed)};
    io_.feedback("step-start", step.to_string(), data, true);
    ExecutionIO::ArmResult a = io_.arm(step.action, step.args);
    using F = robot::CommandResult::Fault;
    robot::CommandResult r{a.ok, a.reached ? a.message : "the arm did not answer", {}, {},
                           a.fault == "grasp-failed" ? F::kGraspFailed
                           : a.fault == "dropped"    ? F::kDropped
                           : a.fault == "refused"    ? F::kRefused
                                                     : F::kNone};
    holding_ = a.holding;
    io_.feedback("step-end", r.message, data, r.ok);
    return r;
  }
  std::optional<std::string> holding() const override {
    return holding_.empty() ? std::nullopt : std::optional<std::string>(holding_);
  }

 private:
  ExecutionIO& io_;
  std::string holding_;
  std::vector<std::string> fixed_;
};

// The operator behind the front end: each question is feedback, then asked.
class Operator final : public robot::Human {
 public:
  explicit Operator(ExecutionIO& io) : io_(io) {}
  std::string answer(const std::string& question) override {
    io_.feedback("question", question, {}, true);
    std::string a = io_.ask_operator(question);
    return a.empty() ? "I do not know." : a;
  }

 private:
  ExecutionIO& io_;
};

}  // namespace

// The operator's answers during a run join the knowledge base (and the store).
Status CoreImpl::keep_answers(const facts::Belief& after) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  std::string why;
  Status s = belief_->change([&] {
    facts::Belief now = dialogue_.state();
    for (const facts::SaidFact& f : after.facts) {
      bool known = std::any_of(now.facts.begin(), now.facts.end(), [&](const auto& g) { return g.fact == f.fact; });
      if (!known) now.facts.push_back(f);
    }
    why = dialogue_.restore(now);
  });
  if (!why.empty()) return Error{"it contradicts what I was told before: " + why};
  return s;
}

// What the robot believes at the end of a run replaces what it was told:
// things moved.
void CoreImpl::keep_final_belief(const robot::LoopReport& r, ExecutionIO& io) {
  if (r.belief.empty()) return;
  facts::Belief now;
  for (const Fact& f : r.belief) now.facts.push_back({f, "what the robot saw at the end of a run"});
  now.goal = dialogue_.state().goal;
  std::string why;
  Status s = belief_->change([&] { why = dialogue_.restore(now); });
  if (!why.empty() || !s) {
    io.feedback("robot", "I could not keep what I believe now: " + (why.empty() ? s.error().message : why), {}, false);
  }
}

ExecuteData CoreImpl::execute(const std::string& goal_text, ExecutionIO& io) {
  // One run at a time, and no other request meanwhile (the loop shares the
  // interpreter): they wait.
  std::lock_guard<std::recursive_mutex> run_lock(mutex_);
  ExecuteData res;
  (void)belief_->refresh();
  auto goal = goal_of(goal_text);
  if (!goal) {
    res.why = goal.error().to_string();
    return res;
  }
  const perception::Scene scene = current_scene();
  Arm arm(io, scene);
  Operator op(io);
  auto look = [&]() -> Result<perception::Percept> {
    ImageData img;
    if (!io.image(img)) return Error{"no image came from the camera"};
    perception::GrayImage g{img.width, img.height, std::vector<std::uint8_t>(img.pixels.begin(), img.pixels.end())};
    return perception::perceive(perception::detect_tags(g, scene), scene);
  };
  robot::LoopOptions loop;
  loop.domain = o_.domain;
  loop.told = dialogue_.state();
  loop.on_log = [&](const std::string& who, const std::string& text) {
    const bool replan = text.find("plan anew") != std::string::npos;
    io.feedback(replan ? "replan" : who, text, {}, true);
  };
  loop.cancelled = [&] { return io.cancelled(); };
  loop.on_told = [&](const facts::Belief&, const facts::Belief& after) { return keep_answers(after); };
  persist::Lessons* learnt = nullptr;
#ifdef ATOMPLAN_HAVE_PERSIST
  std::optional<persist::Lessons> lessons;
  if (store_) {
    lessons.emplace(*store_, persist::agent_name(o_.agent));
    learnt = &*lessons;
  }
#endif
  // An ordered goal: each of its steps reached in turn, each run starting
  // from what the run before it left.
  for (std::size_t k = 0; k < goal->size(); ++k) {
    if (goal->size() > 1) {
      std::string list;
      for (const Fact& f : (*goal)[k]) list += (list.empty() ? "" : ", ") + f.to_string();
      io.feedback("robot", "Part " + std::to_string(k + 1) + " of " + std::to_string(goal->size()) + " of the goal: " +
                               list + ".", {}, true);
    }
    robot::LoopReport r = robot::run_with_lessons(scene, (*goal)[k], arm, op, interpreter_, look,
                                                  [] { return world::World{}; }, loop, learnt);
    keep_final_belief(r, io);
    loop.told = dialogue_.state();
    res.reached = r.reached;
    res.why = r.why;
    res.steps += static_cast<int>(r.executed.size());
    res.replans += r.replans;
    if (!r.reached) break;
  }
  return res;
}

}  // namespace atomplan::service

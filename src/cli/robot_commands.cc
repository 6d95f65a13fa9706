// `atomplan perceive`, `atomplan render` and `atomplan demo`: the sense-plan-act loop.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include "atomese/reader.h"
#include "atomese/writer.h"
#include "cli/commands.h"
#ifdef ATOMPLAN_HAVE_PERSIST
#include "persist/belief.h"
#include "persist/lessons.h"
#include "persist/store.h"
#endif
#include "language/english.h"
#include "language/link_parser.h"
#include "perception/perception.h"
#include "pictures/pictures.h"
#include "robot/manipulator.h"
#include "robot/loop.h"
#include "world/world.h"

namespace atomplan::cli {
namespace {

namespace fs = std::filesystem;
using language::Fact;

// The facts of an Atomese file.
Result<std::vector<Fact>> read_facts(const std::string& path) {
  auto file = language::read_fact_file(path);
  if (!file) return file.error();
  return file->facts;
}

// The operator at the terminal: the question has just been printed with
// the rest of the log, so only the prompt is.
class TerminalHuman : public robot::Human {
 public:
  std::string answer(const std::string&) override {
    std::cout << "> " << std::flush;
    std::string line;
    std::getline(std::cin, line);
    return line.empty() ? "I do not know." : line;
  }
};

}  // namespace

int run_perceive(const PerceiveOptions& o) {
  auto scene = perception::Scene::load(o.scene);
  if (!scene) {
    std::cerr << "atomplan: " << scene.error().to_string() << "\n";
    return kExitBadInput;
  }
  auto img = perception::read_png(o.image);
  if (!img) {
    std::cerr << "atomplan: " << img.error().message << "\n";
    return kExitBadInput;
  }
  perception::Percept p = perception::perceive(perception::detect_tags(img.value(), scene.value()), scene.value());
  for (const std::string& line : p.report()) std::cout << "; " << line << "\n";
  atomspace::AtomSpace kb;
  for (const Fact& f : p.facts()) std::cout << atomese::write_compact(kb, language::fact_atom(kb, f)) << "\n";
  return kExitOk;
}

int run_render(const RenderOptions& o) {
  auto facts = read_facts(o.state);
  if (!facts) {
    std::cerr << "atomplan: " << facts.error().to_string() << "\n";
    return kExitBadInput;
  }
  auto w = world::World::from_facts(facts.value());
  if (!w) {
    std::cerr << "atomplan: " << o.state << ": " << w.error().message << "\n";
    return kExitBadInput;
  }
  Status st = Ok{};
  if (!o.scene.empty()) {
    auto scene = perception::Scene::load(o.scene);
    if (!scene) {
      std::cerr << "atomplan: " << scene.error().to_string() << "\n";
      return kExitBadInput;
    }
    auto img = perception::render_camera(w.value(), scene.value(), {o.noise, o.rotation * 3.14159265358979 / 180, o.seed});
    if (!img) {
      std::cerr << "atomplan: " << img.error().message << "\n";
      return kExitBadInput;
    }
    st = perception::write_png(img.value(), o.output);
  } else {
    st = pictures::draw_state(w.value(), fs::path(o.state).filename().string(), o.output);
  }
  if (!st) {
    std::cerr << "atomplan: " << st.error().message << "\n";
    return kExitBadInput;
  }
  std::cout << o.output << "\n";
  return kExitOk;
}

int run_demo(const DemoOptions& options) {
  DemoOptions o = options;
  o.example = data_file(o.example);
  o.domain = data_file(o.domain);
  const fs::path ex(o.example);
  auto scene = perception::Scene::load((ex / "scene.scm").string());
  if (!scene) {
    std::cerr << "atomplan: " << scene.error().to_string() << "\n";
    return kExitBadInput;
  }
  auto truth_facts = read_facts((ex / "problem.scm").string());
  if (!truth_facts) {
    std::cerr << "atomplan: " << truth_facts.error().to_string() << "\n";
    return kExitBadInput;
  }
  auto truth = world::World::from_facts(truth_facts.value());
  if (!truth) {
    std::cerr << "atomplan: problem.scm: " << truth.error().message << "\n";
    return kExitBadInput;
  }
  std::ifstream gin(ex / "goal.txt"), ain(ex / "answers.txt");
  std::stringstream goal_text, answers_text;
  goal_text << gin.rdbuf();
  answers_text << ain.rdbuf();
  auto parser = language::LinkParser::open();
  if (!parser) {
    std::cerr << "atomplan: " << parser.error().message << "\n";
    return kExitBadInput;
  }
  language::Interpreter interpreter(*parser.value());
  std::vector<Fact> goal;
  for (const auto& in : interpreter.interpret_text(goal_text.str(), true)) {
    if (in.kind != language::SentenceKind::kGoal) {
      std::cerr << "atomplan: goal.txt: I did not understand \"" << in.sentence << "\": " << in.error << "\n";
      return kExitBadInput;
    }
    goal.insert(goal.end(), in.facts.begin(), in.facts.end());
  }
  std::error_code ec;
  fs::create_directories(o.out, ec);
  robot::SimulatedManipulator arm(truth.value(), o.fault_rate, o.seed);
  perception::CameraOptions cam{2.0, 0.15, o.seed};
  // The first image is kept for the report.
  auto first = perception::render_camera(arm.truth(), scene.value(), cam);
  if (!first || !perception::write_png(first.value(), (fs::path(o.out) / "camera.png").string())) {
    std::cerr << "atomplan: cannot render or write the camera image in " << o.out << "\n";
    return kExitBadInput;
  }
  unsigned shot = 0;
  auto look = [&]() { return perception::observe(arm.truth(), scene.value(), {cam.noise, cam.max_rotation, o.seed + ++shot}); };
  std::vector<std::string> answers = language::split_sentences(answers_text.str());
  robot::ScriptedHuman scripted(answers);
  TerminalHuman terminal;
  robot::Human& op = o.interactive && isatty(STDIN_FILENO) ? static_cast<robot::Human&>(terminal) : scripted;
  robot::LoopOptions loop;
  loop.domain = o.domain;
  loop.insist = o.insist;
#ifdef ATOMPLAN_HAVE_PERSIST
  // With a knowledge base: the operator's answers are committed as they come,
  // plans are recalled and remembered, every step's outcome is recorded, the
  // objects that often fail are reported at the start, and the belief at the
  // end replaces the stored one (where things are now).
  StorePtr store;
  std::optional<persist::Lessons> lessons;
  if (!o.kb.url.empty()) {
    store = open_kb(o.kb);
    if (!store) return kExitBadInput;
    lessons.emplace(*store, o.kb.agent_name());
    if (auto trouble = lessons->troublesome(); trouble) {
      for (const std::string& t : trouble.value()) {
        loop.notes.push_back("The lessons learnt say " + t + "; I will look after each of its steps, as always, "
                             "and you may want to check how it is gripped.");
      }
    }
    loop.planner = [&](const planner::Task& task, const planner::PlanRequest& request, std::string& note) {
      std::optional<persist::Lessons::Recalled> recalled;
      planner::PlanResult r = persist::plan_with_lessons(*lessons, task, request, &recalled);
      if (recalled) {
        note = "I remember a plan for this (learnt " + std::to_string(static_cast<long long>(recalled->age_seconds)) +
               " s ago by " + recalled->learnt_by + "); it still works from here.";
      }
      return r;
    };
    loop.on_step = [&](const robot::Command& step, const robot::CommandResult& res, bool as_expected) {
      using F = robot::CommandResult::Fault;
      persist::Outcome outcome = res.fault == F::kGraspFailed ? persist::Outcome::kGraspFailed
                                 : res.fault == F::kDropped   ? persist::Outcome::kDropped
                                 : res.ok && as_expected      ? persist::Outcome::kDone
                                                              : persist::Outcome::kFailed;
      if (Status s = lessons->record(step.action, step.args, outcome, res.message); !s) {
        std::cerr << "atomplan: cannot record the step in the knowledge base: " << s.error().message << "\n";
      }
    };
    loop.on_told = [&](const facts::Belief& before, const facts::Belief& after) {
      return persist::write_belief(*store, before, after);
    };
  }
#else
  if (!o.kb.url.empty()) return open_kb(o.kb) ? kExitOk : kExitBadInput;
#endif
  // Each line as it is said: the operator sees what the camera saw before the
  // robot's questions.
  const bool at_terminal = &op == &terminal;
  loop.on_log = [at_terminal](const std::string& who, const std::string& text) {
    if (at_terminal && who == "operator") return;  // typed at the prompt: not echoed
    std::cout << who << ": " << text << std::endl;
  };
  robot::LoopReport r =
      robot::run_loop(scene.value(), goal, arm, op, interpreter, look, [&] { return arm.truth(); }, loop);
#ifdef ATOMPLAN_HAVE_PERSIST
  if (store) {
    facts::Belief now;
    for (const Fact& f : r.belief) now.facts.push_back({f, "what the robot believed at the end of a run"});
    for (const Fact& f : goal) now.goal.push_back({f, "the goal of a run"});
    persist::Store::Transaction t(*store, true);
    auto stored = persist::read_belief(*store);
    Status s = stored ? persist::write_belief(*store, stored.value(), now) : Status(stored.error());
    if (s) s = t.commit();
    if (!s) std::cerr << "atomplan: cannot keep the final belief in the knowledge base: " << s.error().message << "\n";
  }
#endif
  // (The log was printed as it was said: see loop.on_log above.)
  const fs::path board = fs::path(o.out) / "storyboard.png";
  if (Status s = pictures::draw_storyboard(r.frames, r.frame_titles, board.string()); !s) {
    std::cerr << "atomplan: " << s.error().message << "\n";
  }
  std::ofstream md(fs::path(o.out) / "report.md");
  md << "# atomplan demo: the paper's assembly\n\n";
  md << (r.reached ? "The goal was reached" : "The goal was not reached: " + r.why) << " after " << r.executed.size()
     << " successful steps and " << r.replans << " replans (fault rate " << o.fault_rate << ", seed " << o.seed
     << ").\n\n## What the camera saw\n\n![camera](camera.png)\n\n## The run\n\n";
  for (const std::string& line : r.log) md << "- " << line << "\n";
  md << "\n## Storyboard\n\n![storyboard](storyboard.png)\n";
  std::cout << (r.reached ? "The goal was reached" : "The goal was not reached: " + r.why) << ". Pictures and report in "
            << o.out << "/ (camera.png, storyboard.png, report.md).\n";
  return r.reached ? kExitOk : kExitNotReached;
}

}  // namespace atomplan::cli

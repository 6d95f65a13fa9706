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

namespace {

// What a demo runs on: the example's scene, its true world and goal, and the
// operator's scripted answers.
struct DemoSetup {
  perception::Scene scene;
  world::World truth;
  std::vector<Fact> goal;
  std::vector<std::string> answers;
};

Result<DemoSetup> read_demo(const DemoOptions& o, language::Interpreter& interpreter) {
  const fs::path ex(o.example);
  auto scene = perception::Scene::load((ex / "scene.scm").string());
  if (!scene) return scene.error();
  auto truth_facts = read_facts((ex / "problem.scm").string());
  if (!truth_facts) return truth_facts.error();
  auto truth = world::World::from_facts(truth_facts.value());
  if (!truth) return Error{"problem.scm: " + truth.error().message};
  std::ifstream gin(ex / "goal.txt"), ain(ex / "answers.txt");
  std::stringstream goal_text, answers_text;
  goal_text << gin.rdbuf();
  answers_text << ain.rdbuf();
  std::vector<Fact> goal;
  for (const auto& in : interpreter.interpret_text(goal_text.str(), true)) {
    if (in.kind != language::SentenceKind::kGoal) {
      return Error{"goal.txt: I did not understand \"" + in.sentence + "\": " + in.error};
    }
    goal.insert(goal.end(), in.facts.begin(), in.facts.end());
  }
  return DemoSetup{std::move(scene.value()), std::move(truth.value()), std::move(goal),
                   language::split_sentences(answers_text.str())};
}

// The run's pictures and its report, in o.out.
void write_report(const DemoOptions& o, const robot::LoopReport& r) {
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
}

#ifdef ATOMPLAN_HAVE_PERSIST
// With a knowledge base, the belief at the end replaces the stored one
// (where things are now).
void keep_final_belief(persist::Store& store, const robot::LoopReport& r, const std::vector<Fact>& goal) {
  facts::Belief now;
  for (const Fact& f : r.belief) now.facts.push_back({f, "what the robot believed at the end of a run"});
  for (const Fact& f : goal) now.goal.push_back({f, "the goal of a run"});
  persist::Store::Transaction t(store, true);
  auto stored = persist::read_belief(store);
  Status s = stored ? persist::write_belief(store, stored.value(), now) : Status(stored.error());
  if (s) s = t.commit();
  if (!s) std::cerr << "atomplan: cannot keep the final belief in the knowledge base: " << s.error().message << "\n";
}
#endif

}  // namespace

int run_demo(const DemoOptions& options) {
  DemoOptions o = options;
  o.example = data_file(o.example);
  o.domain = data_file(o.domain);
  auto parser = language::LinkParser::open();
  if (!parser) {
    std::cerr << "atomplan: " << parser.error().message << "\n";
    return kExitBadInput;
  }
  language::Interpreter interpreter(*parser.value());
  auto setup = read_demo(o, interpreter);
  if (!setup) {
    std::cerr << "atomplan: " << setup.error().to_string() << "\n";
    return kExitBadInput;
  }
  std::error_code ec;
  fs::create_directories(o.out, ec);
  robot::SimulatedManipulator arm(setup->truth, o.fault_rate, o.seed);
  perception::CameraOptions cam{2.0, 0.15, o.seed};
  // The first image is kept for the report.
  auto first = perception::render_camera(arm.truth(), setup->scene, cam);
  if (!first || !perception::write_png(first.value(), (fs::path(o.out) / "camera.png").string())) {
    std::cerr << "atomplan: cannot render or write the camera image in " << o.out << "\n";
    return kExitBadInput;
  }
  unsigned shot = 0;
  auto look = [&]() {
    return perception::observe(arm.truth(), setup->scene, {cam.noise, cam.max_rotation, o.seed + ++shot});
  };
  robot::ScriptedHuman scripted(setup->answers);
  TerminalHuman terminal;
  robot::Human& op = o.interactive && isatty(STDIN_FILENO) ? static_cast<robot::Human&>(terminal) : scripted;
  robot::LoopOptions loop;
  loop.domain = o.domain;
  loop.insist = o.insist;
  // Each line as it is said: the operator sees what the camera saw before the
  // robot's questions.
  const bool at_terminal = &op == &terminal;
  loop.on_log = [at_terminal](const std::string& who, const std::string& text) {
    if (at_terminal && who == "operator") return;  // typed at the prompt: not echoed
    std::cout << who << ": " << text << std::endl;
  };
  persist::Lessons* learnt = nullptr;
#ifdef ATOMPLAN_HAVE_PERSIST
  // With a knowledge base: the operator's answers are committed as they come,
  // and the lessons are learnt and used (robot::run_with_lessons).
  StorePtr store;
  std::optional<persist::Lessons> lessons;
  if (!o.kb.url.empty()) {
    store = open_kb(o.kb);
    if (!store) return kExitBadInput;
    lessons.emplace(*store, o.kb.agent_name());
    learnt = &*lessons;
    loop.on_told = [&](const facts::Belief& before, const facts::Belief& after) {
      return persist::write_belief(*store, before, after);
    };
  }
#else
  if (!o.kb.url.empty()) return open_kb(o.kb) ? kExitOk : kExitBadInput;
#endif
  robot::LoopReport r = robot::run_with_lessons(setup->scene, setup->goal, arm, op, interpreter, look,
                                                [&] { return arm.truth(); }, loop, learnt);
#ifdef ATOMPLAN_HAVE_PERSIST
  if (store) keep_final_belief(*store, r, setup->goal);
#endif
  write_report(o, r);
  std::cout << (r.reached ? "The goal was reached" : "The goal was not reached: " + r.why) << ". Pictures and report in "
            << o.out << "/ (camera.png, storyboard.png, report.md).\n";
  return r.reached ? kExitOk : kExitNotReached;
}

}  // namespace atomplan::cli

// Sense, plan, act: perception round trips on rendered scenes (every visible
// tag found, the right facts, nothing invented), asking about and inferring
// hidden objects, conflicts between camera and operator, and execution with
// injected faults ending in the goal or in a clear failure.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <random>
#include <set>
#include <tuple>

#include "language/english.h"
#include "language/link_parser.h"
#include "perception/perception.h"
#include "robot/manipulator.h"
#include "robot/loop.h"
#include "world/world.h"

namespace atomplan {
namespace {

using language::Fact;
using world::World;

std::string src(const std::string& p) { return std::string(ATOMPLAN_SOURCE_DIR) + "/" + p; }

perception::Scene paper_scene() {
  auto s = perception::Scene::load(src("examples/paper-assembly/scene.scm"));
  EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().to_string());
  return s.value();
}

World paper_world() {
  World w;
  w.surfaces = {"BlueBin", "GreenBin", "PurpleBin", "RedBin", "YellowBin", "workbench"};
  w.piles["RedBin"] = {{"SnapRing2", "SnapRing1"}};
  w.piles["BlueBin"] = {{"BearingSleeve2", "BearingSleeve1"}};
  w.piles["GreenBin"] = {{"RecirculatingBallSleeve"}};
  return w;
}

using Top = std::tuple<std::string, std::string, int>;
std::set<Top> tops(const World& w) {
  std::set<Top> t;
  for (const auto& [s, stacks] : w.piles) {
    for (const auto& st : stacks) {
      if (!st.empty()) t.emplace(st.back(), s, static_cast<int>(st.size()) - 1);
    }
  }
  return t;
}
std::set<Top> tops(const perception::Percept& p) {
  std::set<Top> t;
  for (const auto& s : p.seen) t.emplace(s.object, s.surface, s.level);
  return t;
}

// A random world of the paper's five cubes over its six surfaces.
World random_world(unsigned seed) {
  std::mt19937 rng(seed);
  World w;
  w.surfaces = {"BlueBin", "GreenBin", "PurpleBin", "RedBin", "YellowBin", "workbench"};
  std::vector<std::string> cubes = {"SnapRing1", "SnapRing2", "BearingSleeve1", "BearingSleeve2", "RecirculatingBallSleeve"};
  std::shuffle(cubes.begin(), cubes.end(), rng);
  for (const std::string& c : cubes) {
    const std::string& s = w.surfaces[rng() % w.surfaces.size()];
    auto& stacks = w.piles[s];
    if (!stacks.empty() && rng() % 2 == 0) {
      stacks[rng() % stacks.size()].push_back(c);
    } else if (stacks.size() < 3) {
      stacks.push_back({c});
    } else {
      stacks.back().push_back(c);
    }
  }
  return w;
}

TEST(Perception, ThePaperSceneIsSeenAsThePaperDescribesIt) {
  perception::Scene scene = paper_scene();
  auto p = perception::observe(paper_world(), scene);
  ASSERT_TRUE(p.ok()) << p.error().message;
  EXPECT_EQ(tops(*p), tops(paper_world()));
  EXPECT_EQ(p->missing, (std::vector<std::string>{"SnapRing2", "BearingSleeve2"}));
  EXPECT_TRUE(p->unknown_tags.empty());
  std::vector<Fact> f = p->facts();
  EXPECT_NE(std::find(f.begin(), f.end(), Fact{"on", {"RecirculatingBallSleeve", "GreenBin"}}), f.end());
  EXPECT_NE(std::find(f.begin(), f.end(), Fact{"clear", {"SnapRing1"}}), f.end());
  // Nothing is said of what rests under the tops.
  EXPECT_EQ(std::count_if(f.begin(), f.end(), [](const Fact& x) { return x.predicate == "on"; }), 1);
}

TEST(Perception, RandomScenesRoundTripWithNoiseAndRotation) {
  perception::Scene scene = paper_scene();
  for (unsigned seed = 1; seed <= 12; ++seed) {
    World w = random_world(seed);
    perception::CameraOptions cam{seed % 2 ? 6.0 : 0.0, seed % 3 ? 0.5 : 0.0, seed};
    auto p = perception::observe(w, scene, cam);
    ASSERT_TRUE(p.ok()) << p.error().message;
    EXPECT_EQ(tops(*p), tops(w)) << "seed " << seed;
    EXPECT_TRUE(p->unknown_tags.empty()) << "seed " << seed;
    EXPECT_TRUE(p->outside.empty()) << "seed " << seed;
    const std::size_t hidden = w.objects().size() - tops(w).size();
    EXPECT_EQ(p->missing.size(), hidden) << "seed " << seed;
  }
}

TEST(Perception, TagsTheSceneDoesNotNameAreReportedNotGuessed) {
  perception::Scene scene = paper_scene();
  perception::Scene partial = scene;
  partial.tags.erase(4);  // RecirculatingBallSleeve's tag
  auto img = perception::render_camera(paper_world(), scene);
  ASSERT_TRUE(img.ok());
  perception::Percept p = perception::perceive(perception::detect_tags(img.value(), partial), partial);
  EXPECT_EQ(p.unknown_tags, std::vector<int>{4});
  for (const auto& s : p.seen) EXPECT_NE(s.object, "RecirculatingBallSleeve");
  auto lines = p.report();
  EXPECT_NE(std::find(lines.begin(), lines.end(), "I see tag 4, which the scene does not name."), lines.end());
}

TEST(Perception, PngFilesRoundTrip) {
  perception::Scene scene = paper_scene();
  auto img = perception::render_camera(paper_world(), scene, {3, 0.3, 7});
  ASSERT_TRUE(img.ok());
  const std::string path = ::testing::TempDir() + "/camera.png";
  ASSERT_TRUE(perception::write_png(img.value(), path).ok());
  auto back = perception::read_png(path);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->pixels, img->pixels);
  EXPECT_FALSE(perception::read_png(src("README.md")).ok());
  // Encoded in memory (the server sends it without a file): the same bytes as the file.
  auto png = perception::encode_png(img.value());
  ASSERT_TRUE(png.ok());
  std::ifstream in(path, std::ios::binary);
  const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(png.value(), file);
}

TEST(Belief, TheOperatorsAnswersCompleteTheHiddenStacks) {
  perception::Scene scene = paper_scene();
  auto p = perception::observe(paper_world(), scene);
  ASSERT_TRUE(p.ok());
  perception::Belief incomplete = perception::complete_belief(*p, scene, {});
  EXPECT_FALSE(incomplete.complete());
  perception::Belief b = perception::complete_belief(
      *p, scene, {{"on", {"SnapRing1", "SnapRing2"}}, {"on", {"BearingSleeve1", "BearingSleeve2"}}});
  ASSERT_TRUE(b.complete());
  EXPECT_EQ(b.world.piles, paper_world().piles);
  // Inferred: the one below a seen top is in that bin and not clear.
  std::vector<Fact> f = b.world.facts();
  EXPECT_NE(std::find(f.begin(), f.end(), Fact{"on", {"SnapRing2", "RedBin"}}), f.end());
  EXPECT_EQ(std::find(f.begin(), f.end(), Fact{"clear", {"SnapRing2"}}), f.end());
  EXPECT_NE(std::find(b.notes.begin(), b.notes.end(), "SnapRing2 is under SnapRing1, so it is in RedBin and not clear."),
            b.notes.end());
}

TEST(Belief, TheCameraWinsUnlessTheOperatorInsists) {
  perception::Scene scene = paper_scene();
  auto p = perception::observe(paper_world(), scene);
  ASSERT_TRUE(p.ok());
  std::vector<Fact> told = {{"on", {"SnapRing1", "SnapRing2"}}, {"on", {"BearingSleeve1", "BearingSleeve2"}},
                            {"on", {"RecirculatingBallSleeve", "YellowBin"}}};
  perception::Belief b = perception::complete_belief(*p, scene, told);
  EXPECT_EQ(b.world.find("RecirculatingBallSleeve")->surface, "GreenBin");
  ASSERT_FALSE(b.notes.empty());
  EXPECT_NE(b.notes.front().find("I trust the camera"), std::string::npos) << b.notes.front();
  perception::Belief insisted = perception::complete_belief(*p, scene, told, std::nullopt, true);
  EXPECT_EQ(insisted.world.find("RecirculatingBallSleeve")->surface, "YellowBin");
}

TEST(Perception, ASideViewShowsTheSurfacesAsTheCameraDoes) {
  // The paper's camera: five bins in a row at the top, the workbench below.
  World w = paper_world();
  w.surfaces.push_back("Shelf");  // a surface the camera has no region for
  std::sort(w.surfaces.begin(), w.surfaces.end());
  perception::order_as_seen(w, paper_scene());
  EXPECT_EQ(w.surfaces,
            (std::vector<std::string>{"PurpleBin", "GreenBin", "RedBin", "BlueBin", "YellowBin", "workbench", "Shelf"}));
  // Rows are read from the top whatever the scene file's order.
  perception::Scene turned = paper_scene();
  std::reverse(turned.regions.begin(), turned.regions.end());
  for (perception::Region& r : turned.regions) std::swap(r.y0, r.y1), r.y0 = 480 - r.y0, r.y1 = 480 - r.y1;
  World v = paper_world();
  perception::order_as_seen(v, turned);  // now the workbench is the top row
  EXPECT_EQ(v.surfaces.front(), "workbench");
  EXPECT_EQ(v.surfaces[1], "PurpleBin");
}

TEST(World, StepsCheckTheirPreconditionsAndFactsRoundTrip) {
  World w = paper_world();
  EXPECT_FALSE(w.apply("pickup", {"SnapRing2", "RedBin"}).ok());  // not clear
  EXPECT_FALSE(w.apply("unstack", {"SnapRing1", "BearingSleeve2"}).ok());
  ASSERT_TRUE(w.apply("unstack", {"SnapRing1", "SnapRing2"}).ok());
  EXPECT_FALSE(w.apply("pickup", {"RecirculatingBallSleeve", "GreenBin"}).ok());  // the hand is full
  ASSERT_TRUE(w.apply("place", {"SnapRing1", "workbench"}).ok());
  auto back = World::from_facts(w.facts());
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->piles, w.piles);
  EXPECT_FALSE(World::from_facts({{"is-a", {"t", "fixed-object"}}, {"on", {"a", "b"}}, {"on", {"b", "a"}}}).ok());
}

language::LinkParser& parser() {
  static std::unique_ptr<language::LinkParser> p = std::move(language::LinkParser::open().value());
  return *p;
}

robot::LoopReport run(double fault_rate, unsigned seed, std::vector<std::string> answers, std::vector<Fact> goal = {}) {
  perception::Scene scene = paper_scene();
  if (goal.empty()) {
    goal = {{"on", {"SnapRing1", "workbench"}}, {"on", {"BearingSleeve1", "SnapRing1"}},
            {"on", {"RecirculatingBallSleeve", "BearingSleeve1"}}, {"on", {"BearingSleeve2", "RecirculatingBallSleeve"}},
            {"on", {"SnapRing2", "BearingSleeve2"}}};
  }
  robot::SimulatedManipulator arm(paper_world(), fault_rate, seed);
  robot::ScriptedHuman op(std::move(answers));
  language::Interpreter interpreter(parser());
  unsigned shot = 0;
  auto look = [&]() { return perception::observe(arm.truth(), scene, {2, 0.2, seed * 100 + ++shot}); };
  robot::LoopOptions options;
  options.domain = src("domains/manipulation.scm");
  options.max_replans = 12;
  return robot::run_loop(scene, goal, arm, op, interpreter, look, [&] { return arm.truth(); }, options);
}

TEST(Manipulator, ReportsWhatChangedAndInjectsSeededFaults) {
  robot::SimulatedManipulator arm(paper_world());
  robot::CommandResult r = arm.execute({"unstack", {"SnapRing1", "SnapRing2"}});
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_NE(std::find(r.added.begin(), r.added.end(), Fact{"in-hand", {"SnapRing1"}}), r.added.end());
  EXPECT_NE(std::find(r.removed.begin(), r.removed.end(), Fact{"on", {"SnapRing1", "SnapRing2"}}), r.removed.end());
  EXPECT_FALSE(arm.execute({"stack", {"SnapRing2", "SnapRing1"}}).ok);  // it does not hold SnapRing2
  int failures = 0;
  robot::SimulatedManipulator faulty(paper_world(), 0.5, 7);
  for (int i = 0; i < 20; ++i) {
    robot::CommandResult g = faulty.execute({"pickup", {"RecirculatingBallSleeve", "GreenBin"}});
    if (!g.ok) {
      ++failures;
      EXPECT_TRUE(g.added.empty() && g.removed.empty()) << g.message;  // a failed grasp moves nothing
      continue;
    }
    faulty.execute({"place", {"RecirculatingBallSleeve", "GreenBin"}});
  }
  EXPECT_GT(failures, 0);
  EXPECT_GE(faulty.faults(), failures);  // drops on the way count too
}

TEST(Loop, ThePaperTaskIsAssembledWithTheOperatorsTwoSentences) {
  robot::LoopReport r = run(0, 1, {"SnapRing1 is on SnapRing2.", "BearingSleeve1 is on BearingSleeve2."});
  ASSERT_TRUE(r.reached) << r.why;
  EXPECT_EQ(r.executed.size(), 10u);
  EXPECT_EQ(r.replans, 0);
  EXPECT_EQ(r.frames.size(), 11u);
  EXPECT_NE(std::find(r.log.begin(), r.log.end(), "robot: Where is SnapRing2?"), r.log.end());
}

TEST(Loop, FaultsAreSeenAndRecoveredFrom) {
  int recovered = 0;
  for (unsigned seed = 1; seed <= 4; ++seed) {
    robot::LoopReport r = run(0.25, seed, {"SnapRing1 is on SnapRing2.", "BearingSleeve1 is on BearingSleeve2."});
    ASSERT_TRUE(r.reached) << "seed " << seed << ": " << r.why;
    recovered += r.replans;
  }
  EXPECT_GT(recovered, 0);  // some run met a fault, saw it, and replanned
}

TEST(Loop, AWrongAnswerIsFoundOutByLookingAndTheRunStillEndsInTheGoal) {
  // The operator swaps the hidden rings and sleeves: lifting the first top
  // shows the truth, and the robot corrects its belief.
  robot::LoopReport r = run(0, 1, {"SnapRing1 is on BearingSleeve2.", "BearingSleeve1 is on SnapRing2."});
  ASSERT_TRUE(r.reached) << r.why;
  EXPECT_GE(r.replans, 1);
  bool corrected = false;
  for (const std::string& l : r.log) corrected = corrected || l.find("not what I expected") != std::string::npos;
  EXPECT_TRUE(corrected);
}

TEST(Loop, WhatNobodyKnowsEndsTheRunWithAnAccount) {
  robot::LoopReport r = run(0, 1, {});
  EXPECT_FALSE(r.reached);
  EXPECT_NE(r.why.find("I still do not know"), std::string::npos) << r.why;
  // "I do not know." is answered with what the robot will do, not misread.
  auto said = [&](const robot::LoopReport& rep, const std::string& text) {
    return std::any_of(rep.log.begin(), rep.log.end(),
                       [&](const std::string& l) { return l.find(text) != std::string::npos; });
  };
  EXPECT_TRUE(said(r, "robot: All right: I will work out where SnapRing2 is"));
  EXPECT_FALSE(said(r, "did not understand"));
  // One answer left out is worked out from what is seen and what was said.
  robot::LoopReport one = run(0, 1, {"SnapRing1 is on SnapRing2."});
  EXPECT_TRUE(one.reached) << one.why;
  EXPECT_TRUE(said(one, "All right: I will work out where BearingSleeve2 is"));
  robot::LoopReport impossible = run(0, 1, {"SnapRing1 is on SnapRing2.", "BearingSleeve1 is on BearingSleeve2."},
                                     {{"on", {"SnapRing1", "Unicorn"}}});
  EXPECT_FALSE(impossible.reached);
  EXPECT_NE(impossible.why.find("cannot plan"), std::string::npos) << impossible.why;
}

TEST(Loop, AnAnswerTheCameraContradictsIsAnsweredAndTheQuestionAskedAgain) {
  // The first answer places SnapRing1, which the camera sees stacked in the
  // RedBin, on the workbench: the robot says so at once, goes by what it
  // sees, and asks again, since nothing then places SnapRing2.
  robot::LoopReport r = run(0, 1, {"SnapRing2 is in the RedBin. SnapRing1 is on the workbench.",
                                   "SnapRing1 is on SnapRing2.", "BearingSleeve1 is on BearingSleeve2."});
  ASSERT_TRUE(r.reached) << r.why;
  auto count = [&](const std::string& line) { return std::count(r.log.begin(), r.log.end(), line); };
  EXPECT_EQ(count("robot: I see SnapRing1 stacked in the RedBin, not on the workbench. I go by what I see."), 1)
      << testing::PrintToString(r.log);
  EXPECT_EQ(count("robot: That does not tell me where SnapRing2 is."), 1);
  EXPECT_EQ(count("robot: Where is SnapRing2?"), 2);
  EXPECT_EQ(count("robot: Where is BearingSleeve2?"), 1);  // settled by its first answer
  // An answer that does not parse is asked again too; twice unsettled, the
  // robot goes on with what it has (here enough: SnapRing2 is the one object
  // left to be under SnapRing1).
  robot::LoopReport garbled = run(0, 1, {"SnapRing2 zorp blick.", "SnapRing2 frobs.", "BearingSleeve1 is on BearingSleeve2."});
  EXPECT_EQ(std::count(garbled.log.begin(), garbled.log.end(), "robot: Where is SnapRing2?"), 2);
  EXPECT_EQ(std::count(garbled.log.begin(), garbled.log.end(), "robot: That does not tell me where SnapRing2 is."), 1);
  EXPECT_TRUE(garbled.reached) << garbled.why;
  EXPECT_NE(std::find(garbled.log.begin(), garbled.log.end(),
                      "robot: SnapRing2 is the only object I cannot account for, so it must be under SnapRing1 in RedBin."),
            garbled.log.end())
      << testing::PrintToString(garbled.log);
}

}  // namespace
}  // namespace atomplan

// PDDL out: Atomese tasks written as PDDL read back (by atomplan's own PDDL
// reader) into tasks with the same optimal plans; what PDDL cannot say is
// refused by name.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "pddl/export.h"
#include "pddl/pddl.h"
#include "planner/grounding/grounded_task.h"
#include "planner/search/anytime.h"
#include "planner/search/best_first.h"
#include "planner/search/breadth_first.h"
#include "planner/search/grounded_bfs.h"
#include "planner/search/hill_climbing.h"
#include "planner/search/packed_states.h"
#include "planner/search/paper.h"
#include "planner/search/portfolio.h"
#include "planner/search/search_algorithm.h"
#include "planner/search/state_registry.h"
#include "planner/search/state_space.h"
#include "planner/task/task.h"
#include "planner/task/validate.h"

namespace atomplan::pddl {
namespace {

std::string src(const std::string& p) { return std::string(ATOMPLAN_SOURCE_DIR) + "/" + p; }
// The benchmark files the tests use, carried in tests/data/benchmarks (free IPC data and the paper task).
std::string shared(const std::string& p) { return std::string(ATOMPLAN_SOURCE_DIR) + "/tests/data/benchmarks/" + p; }

std::shared_ptr<planner::Task> atomese_task(const std::string& d, const std::string& p) {
  auto t = planner::load_task({src(d), src(p)});
  EXPECT_TRUE(t.ok()) << (t.ok() ? "" : t.error().to_string());
  return t.ok() ? t.value() : nullptr;
}

std::shared_ptr<planner::Task> pddl_task(const std::string& d, const std::string& p) {
  auto kb = std::make_shared<atomspace::AtomSpace>();
  auto top = translate(*kb, d, p);
  EXPECT_TRUE(top.ok()) << (top.ok() ? "" : top.error().to_string());
  if (!top) return nullptr;
  auto t = planner::make_task(std::move(kb), top.value());
  EXPECT_TRUE(t.ok());
  return t.ok() ? t.value() : nullptr;
}

// Writes the export to files and reads them back as a PDDL task.
std::shared_ptr<planner::Task> round_trip(const planner::Task& task, const std::string& name) {
  auto out = export_task(task, "dom", "prob");
  EXPECT_TRUE(out.ok()) << (out.ok() ? "" : out.error().message);
  if (!out) return nullptr;
  std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / ("export-" + name);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "domain.pddl") << out->domain;
  std::ofstream(dir / "problem.pddl") << out->problem;
  return pddl_task((dir / "domain.pddl").string(), (dir / "problem.pddl").string());
}

// The optimal plan length by grounded breadth-first search; the plan is
// checked by replaying it through the matcher.
std::size_t optimum(const planner::Task& task) {
  auto g = planner::GroundedTask::ground(task);
  EXPECT_TRUE(g.ok());
  if (!g) return 0;
  planner::GroundedBreadthFirstSearch search(task, *g.value(), {});
  EXPECT_EQ(search.run(), planner::SearchStatus::kSolved);
  std::vector<planner::PlanStep> steps;
  for (const planner::Transition& t : search.plan()) {
    const planner::Action& a = task.actions[static_cast<std::size_t>(t.action)];
    steps.push_back(planner::PlanStep{a.name, task.step_args(a, t.values), 0});
  }
  planner::ValidationReport r = planner::validate_plan(task, steps);
  EXPECT_TRUE(r.valid) << r.message;
  return search.plan().size();
}

TEST(ExportPddl, ThePaperTaskReadsBackWithTheSameOptimum) {
  auto task = atomese_task("domains/manipulation.scm", "examples/paper-assembly/problem.scm");
  ASSERT_TRUE(task);
  auto out = export_task(*task, "manipulation", "paper-assembly");
  ASSERT_TRUE(out.ok());
  EXPECT_NE(out->domain.find("(define (domain manipulation)"), std::string::npos);
  EXPECT_NE(out->domain.find("(:action stack\n    :parameters (?x ?y ?robot)"), std::string::npos);
  EXPECT_NE(out->domain.find("(not (clear ?y))"), std::string::npos);
  EXPECT_NE(out->problem.find("(on SnapRing1 SnapRing2)"), std::string::npos);
  EXPECT_NE(out->problem.find("(fixed-object workbench)"), std::string::npos);
  // The planner's declarations are not facts of the problem.
  EXPECT_EQ(out->problem.find("functional"), std::string::npos);
  EXPECT_EQ(out->problem.find("follows"), std::string::npos);
  auto back = round_trip(*task, "paper");
  ASSERT_TRUE(back);
  EXPECT_EQ(optimum(*back), 10u);
  EXPECT_EQ(back->initial.size() + back->static_facts.size() > 0, true);
}

TEST(ExportPddl, IpcBlocksRoundTripKeepsTheOptimum) {
  for (const char* p : {"probBLOCKS-4-0.pddl", "probBLOCKS-5-0.pddl"}) {
    auto task = pddl_task(shared("ipc2000-blocks/domain.pddl"), shared(std::string("ipc2000-blocks/track1/") + p));
    ASSERT_TRUE(task);
    auto back = round_trip(*task, p);
    ASSERT_TRUE(back);
    EXPECT_EQ(optimum(*back), optimum(*task)) << p;
    EXPECT_EQ(back->initial.size(), task->initial.size()) << p;
  }
}

TEST(ExportPddl, NegativePreconditionsAreDeclaredAndKept) {
  auto task = atomese_task("tests/data/lights-domain.scm", "tests/data/lights-problem.scm");
  ASSERT_TRUE(task);
  auto out = export_task(*task, "lights", "p");
  ASSERT_TRUE(out.ok()) << out.error().message;
  EXPECT_NE(out->domain.find(":negative-preconditions"), std::string::npos);
  EXPECT_NE(out->domain.find("(not (lit ?r))"), std::string::npos);
  auto back = round_trip(*task, "lights");
  ASSERT_TRUE(back);
  EXPECT_EQ(optimum(*back), optimum(*task));
}

TEST(ExportPddl, GoalVariablesBecomeExistentials) {
  auto task = atomese_task("domains/manipulation.scm", "tests/data/variable-goal.scm");
  ASSERT_TRUE(task);
  auto out = export_task(*task, "manipulation", "variable-goal");
  ASSERT_TRUE(out.ok()) << out.error().message;
  EXPECT_NE(out->problem.find("(exists (?something)"), std::string::npos) << out->problem;
  EXPECT_NE(out->problem.find("(not (exists (?above) (on ?above A)))"), std::string::npos) << out->problem;
  EXPECT_NE(out->domain.find(":existential-preconditions"), std::string::npos);
}

TEST(ExportPddl, WhatStripsCannotSayIsRefusedByName) {
  auto task = atomese_task("tests/data/choice-domain.scm", "tests/data/lights-problem.scm");
  ASSERT_TRUE(task);
  auto out = export_task(*task, "choice", "p");
  ASSERT_FALSE(out.ok());
  EXPECT_NE(out.error().message.find("ChoiceLink"), std::string::npos) << out.error().message;
  EXPECT_NE(out.error().message.find("walk"), std::string::npos) << out.error().message;
}

TEST(ExportPddl, NamesAreMadeValidAndUniqueIgnoringCase) {
  std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "export-names";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "p.scm") << R"(
    (Inheritance (Concept "red bin") (Concept "fixed-object"))
    (Inheritance (Concept "Red_bin") (Concept "fixed-object"))
    (Inheritance (Concept "red_bin") (Concept "fixed-object"))
    (Inheritance (Concept "2nd") (Concept "object"))
    (Inheritance (Concept "robot") (Concept "robot"))
    (Evaluation (Predicate "hand-free") (Concept "robot"))
    (Evaluation (Predicate "on") (List (Concept "2nd") (Concept "red bin")))
    (Evaluation (Predicate "clear") (Concept "2nd"))
    (DefineLink (DefinedPredicate "goal") (Evaluation (Predicate "on") (List (Concept "2nd") (Concept "red_bin")))))";
  auto task = planner::load_task({src("domains/manipulation.scm"), (dir / "p.scm").string()});
  ASSERT_TRUE(task.ok()) << task.error().to_string();
  auto out = export_task(*task.value(), "m", "p");
  ASSERT_TRUE(out.ok());
  EXPECT_NE(out->domain.find(";; \"red bin\" is written red_bin"), std::string::npos) << out->domain;
  EXPECT_NE(out->domain.find(";; \"2nd\" is written x2nd"), std::string::npos) << out->domain;
  auto back = round_trip(*task.value(), "names");
  ASSERT_TRUE(back);
  EXPECT_EQ(optimum(*back), 2u);  // the three bins stay three objects
}

}  // namespace
}  // namespace atomplan::pddl

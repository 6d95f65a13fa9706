// Interchangeable objects in PDDL tasks: objects the goal wants alike form a
// class, objects related to each other by a fact give up as few of them as
// can be (a cover of the entanglement), and breadth-first search on states
// merged by the classes keeps its shortest lengths.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include "pddl_helpers.h"
#include "planner/grounding/grounded_task.h"
#include "atomplan/planner.h"
#include "planner/analysis/symmetry.h"
#include "planner/task/task.h"

namespace atomplan::planner {
namespace {

using test::kGripper;

// Four balls in room a; `goal` says where they are wanted.
std::string gripper_problem(const std::string& goal) {
  return "(define (problem p) (:domain gripper) (:objects rooma roomb left right b1 b2 b3 b4)"
         " (:init (room rooma) (room roomb) (gripper left) (gripper right) (free left) (free right) (at-robby rooma)"
         " (ball b1) (ball b2) (ball b3) (ball b4) (at b1 rooma) (at b2 rooma) (at b3 rooma) (at b4 rooma))"
         " (:goal (and " +
         goal + ")))";
}

// IPC-2014's childsnack, as written.
const char* const kChildsnack =
    "(define (domain child-snack) (:requirements :typing)"
    " (:types child bread-portion content-portion sandwich tray place)"
    " (:constants kitchen - place)"
    " (:predicates (at_kitchen_bread ?b - bread-portion) (at_kitchen_content ?c - content-portion)"
    "  (at_kitchen_sandwich ?s - sandwich) (no_gluten_bread ?b - bread-portion)"
    "  (no_gluten_content ?c - content-portion) (ontray ?s - sandwich ?t - tray) (no_gluten_sandwich ?s - sandwich)"
    "  (allergic_gluten ?c - child) (not_allergic_gluten ?c - child) (served ?c - child)"
    "  (waiting ?c - child ?p - place) (at ?t - tray ?p - place) (notexist ?s - sandwich))"
    " (:action make_sandwich_no_gluten :parameters (?s - sandwich ?b - bread-portion ?c - content-portion)"
    "  :precondition (and (at_kitchen_bread ?b) (at_kitchen_content ?c) (no_gluten_bread ?b) (no_gluten_content ?c)"
    "   (notexist ?s))"
    "  :effect (and (not (at_kitchen_bread ?b)) (not (at_kitchen_content ?c)) (at_kitchen_sandwich ?s)"
    "   (no_gluten_sandwich ?s) (not (notexist ?s))))"
    " (:action make_sandwich :parameters (?s - sandwich ?b - bread-portion ?c - content-portion)"
    "  :precondition (and (at_kitchen_bread ?b) (at_kitchen_content ?c) (notexist ?s))"
    "  :effect (and (not (at_kitchen_bread ?b)) (not (at_kitchen_content ?c)) (at_kitchen_sandwich ?s)"
    "   (not (notexist ?s))))"
    " (:action put_on_tray :parameters (?s - sandwich ?t - tray)"
    "  :precondition (and (at_kitchen_sandwich ?s) (at ?t kitchen))"
    "  :effect (and (not (at_kitchen_sandwich ?s)) (ontray ?s ?t)))"
    " (:action serve_sandwich_no_gluten :parameters (?s - sandwich ?c - child ?t - tray ?p - place)"
    "  :precondition (and (allergic_gluten ?c) (ontray ?s ?t) (waiting ?c ?p) (no_gluten_sandwich ?s) (at ?t ?p))"
    "  :effect (and (not (ontray ?s ?t)) (served ?c)))"
    " (:action serve_sandwich :parameters (?s - sandwich ?c - child ?t - tray ?p - place)"
    "  :precondition (and (not_allergic_gluten ?c) (waiting ?c ?p) (ontray ?s ?t) (at ?t ?p))"
    "  :effect (and (not (ontray ?s ?t)) (served ?c)))"
    " (:action move_tray :parameters (?t - tray ?p1 ?p2 - place) :precondition (at ?t ?p1)"
    "  :effect (and (not (at ?t ?p1)) (at ?t ?p2))))";

// Three children at one table (ch1 allergic), as much bread and filling as
// they need (one portion of each gluten-free), four sandwiches, two trays.
const char* const kChildsnackProblem =
    "(define (problem p) (:domain child-snack)"
    " (:objects ch1 ch2 ch3 - child b1 b2 b3 - bread-portion f1 f2 f3 - content-portion"
    "  t1 t2 - tray table1 - place s1 s2 s3 s4 - sandwich)"
    " (:init (at t1 kitchen) (at t2 kitchen) (at_kitchen_bread b1) (at_kitchen_bread b2) (at_kitchen_bread b3)"
    "  (at_kitchen_content f1) (at_kitchen_content f2) (at_kitchen_content f3) (no_gluten_bread b1)"
    "  (no_gluten_content f1) (allergic_gluten ch1) (not_allergic_gluten ch2) (not_allergic_gluten ch3)"
    "  (waiting ch1 table1) (waiting ch2 table1) (waiting ch3 table1)"
    "  (notexist s1) (notexist s2) (notexist s3) (notexist s4))"
    " (:goal (and (served ch1) (served ch2) (served ch3))))";

// The classes, each as its members' names, sorted.
std::set<std::vector<std::string>> classes_of(const Task& task, const ObjectSymmetries& sym) {
  std::set<std::vector<std::string>> out;
  for (const std::vector<Handle>& members : sym.classes()) {
    std::vector<std::string> names;
    for (Handle h : members) names.emplace_back(task.kb->name(h));
    std::sort(names.begin(), names.end());
    out.insert(names);
  }
  return out;
}

std::set<std::vector<std::string>> classes_of(const Task& task) {
  auto g = GroundedTask::ground(task);
  EXPECT_TRUE(g.ok());
  if (!g.ok()) return {};
  return classes_of(task, ObjectSymmetries::find(task, *g.value()));
}

// Breadth-first search's plan length, with the classes and without.
void expect_same_shortest_length(const Task& task, const std::string& what) {
  PlanRequest with, without;
  with.engine = without.engine = Engine::kGrounded;
  with.seconds = without.seconds = 20;
  with.improve = without.improve = false;
  without.symmetry = false;
  const PlanResult a = plan(task, with), b = plan(task, without);
  ASSERT_EQ(a.status, PlanStatus::kSolved) << what;
  ASSERT_EQ(b.status, PlanStatus::kSolved) << what;
  EXPECT_EQ(a.plan.size(), b.plan.size()) << what;
  EXPECT_FALSE(a.interchangeable.empty()) << what;
  EXPECT_LE(a.statistics.states, b.statistics.states) << what;
}

TEST(Symmetry, BallsTheGoalWantsAlikeAreInterchangeable) {
  auto task = test::load_pddl(kGripper, gripper_problem("(at b1 roomb) (at b2 roomb) (at b3 roomb) (at b4 roomb)"));
  ASSERT_TRUE(task);
  // A ball in a hand relates the two: the hands (in more such pairs) are
  // fixed, and the four balls are a class.
  EXPECT_EQ(classes_of(*task), (std::set<std::vector<std::string>>{{"b1", "b2", "b3", "b4"}}));
  expect_same_shortest_length(*task, "all four in room b");
  // One ball wanted elsewhere, one not wanted at all: b1 and b2 alone are
  // wanted alike.
  auto uneven = test::load_pddl(kGripper, gripper_problem("(at b1 roomb) (at b2 roomb) (at b3 rooma)"));
  ASSERT_TRUE(uneven);
  EXPECT_EQ(classes_of(*uneven), (std::set<std::vector<std::string>>{{"b1", "b2"}}));
  expect_same_shortest_length(*uneven, "b3 stays, b4 anywhere");
  // A goal that is not a set of facts keeps every object it names apart:
  // b3 and b4 against the two hands, a class of two either way.
  auto either = test::load_pddl(kGripper, gripper_problem("(or (at b1 roomb) (at b2 roomb))"));
  ASSERT_TRUE(either);
  const auto two = classes_of(*either);
  EXPECT_TRUE(two == (std::set<std::vector<std::string>>{{"b3", "b4"}}) ||
              two == (std::set<std::vector<std::string>>{{"left", "right"}}));
  expect_same_shortest_length(*either, "b1 or b2");
}

TEST(Symmetry, RelatedObjectsGiveUpAsFewAsCanBe) {
  // Each sandwich may be on either tray: one of the two kinds must be
  // fixed; the two trays are, and the four sandwiches are a class. The
  // children the goal wants alike (ch2 and ch3: served, not allergic, at one
  // table) are one, and the bread and fillings with gluten (two each).
  auto task = test::load_pddl(kChildsnack, kChildsnackProblem);
  ASSERT_TRUE(task);
  EXPECT_EQ(classes_of(*task), (std::set<std::vector<std::string>>{
                                   {"s1", "s2", "s3", "s4"}, {"ch2", "ch3"}, {"b2", "b3"}, {"f2", "f3"}}));
  expect_same_shortest_length(*task, "childsnack");
}

}  // namespace
}  // namespace atomplan::planner

// Helpers of the tests that plan on PDDL text: a task from a domain and a
// problem, a plan with a search and an engine, and the roads domain whose
// cheapest plan is not its shortest.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "pddl/pddl.h"
#include "atomplan/planner.h"
#include "planner/task/task.h"

namespace atomplan::test {

inline std::shared_ptr<planner::Task> load_pddl(const std::string& domain, const std::string& problem) {
  auto kb = std::make_shared<atomspace::AtomSpace>();
  auto top = pddl::translate_text(*kb, domain, problem, "domain.pddl", "problem.pddl");
  EXPECT_TRUE(top.ok()) << (top.ok() ? "" : top.error().to_string());
  if (!top) return nullptr;
  auto task = planner::make_task(kb, top.value());
  EXPECT_TRUE(task.ok()) << (task.ok() ? "" : task.error().to_string());
  return task.ok() ? task.value() : nullptr;
}

// `improve`: shorten and polish a satisficing search's plan (PlanRequest::improve).
inline planner::PlanResult plan_with(const planner::Task& task, const std::string& search,
                                     planner::Engine engine = planner::Engine::kAuto, bool improve = true) {
  planner::PlanRequest r;
  r.search = search;
  r.engine = engine;
  r.seconds = 20;
  r.improve = improve;
  return planner::plan(task, r);
}

// IPC-1998's gripper: a robot with two hands carries balls from room a to room b.
inline const char* const kGripper =
    "(define (domain gripper) (:predicates (room ?r) (ball ?b) (gripper ?g) (at-robby ?r) (at ?b ?r) (free ?g)"
    " (carry ?o ?g))"
    " (:action move :parameters (?from ?to) :precondition (and (room ?from) (room ?to) (at-robby ?from))"
    "  :effect (and (at-robby ?to) (not (at-robby ?from))))"
    " (:action pick :parameters (?obj ?room ?gripper) :precondition (and (ball ?obj) (room ?room) (gripper ?gripper)"
    "  (at ?obj ?room) (at-robby ?room) (free ?gripper))"
    "  :effect (and (carry ?obj ?gripper) (not (at ?obj ?room)) (not (free ?gripper))))"
    " (:action drop :parameters (?obj ?room ?gripper) :precondition (and (ball ?obj) (room ?room)"
    "  (gripper ?gripper) (carry ?obj ?gripper) (at-robby ?room))"
    "  :effect (and (at ?obj ?room) (free ?gripper) (not (carry ?obj ?gripper)))))";

// Three places; driving a-b-c costs 3 + 4 (a static function's values),
// flying a-c costs 100 in one step.
inline const char* const kRoadsDomain =
    "(define (domain roads) (:requirements :typing :action-costs) (:types place)"
    " (:predicates (at ?p - place) (road ?a ?b - place))"
    " (:functions (total-cost) - number (length ?a ?b - place) - number)"
    " (:action drive :parameters (?a ?b - place) :precondition (and (at ?a) (road ?a ?b))"
    "  :effect (and (at ?b) (not (at ?a)) (increase (total-cost) (length ?a ?b))))"
    " (:action fly :parameters (?a ?b - place) :precondition (at ?a)"
    "  :effect (and (at ?b) (not (at ?a)) (increase (total-cost) 100))))";
// With the metric, or without (the costs are then ignored).
inline std::string roads_problem(bool metric) {
  return std::string("(define (problem p) (:domain roads) (:objects a b c - place)"
                     " (:init (at a) (road a b) (road b c) (= (length a b) 3) (= (length b c) 4) (= (total-cost) 0))"
                     " (:goal (at c))") +
         (metric ? " (:metric minimize (total-cost)))" : ")");
}

}  // namespace atomplan::test

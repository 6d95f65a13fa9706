// Differential fuzz target: the planner against the validator and an
// exhaustive search. The bytes choose a small STRIPS task (a few objects,
// unary and binary predicates, two to four actions with preconditions,
// negative preconditions and effects, an initial state and a goal); it is
// written as PDDL, translated, and planned with grounded breadth-first
// search. A plan must replay through the matcher on the task as read; an
// "unsolvable" must agree with the lifted engine's exhaustive search; and the
// two shortest plans must have one length. Actions cost 0 to 3: A* with
// LM-cut (grounded) and blind A* (lifted) must agree on the cheapest cost
// (h_max where an action has a conditional effect, which LM-cut refuses);
// the paper's tree search agrees with bfs where it ends within its budget.
// Preconditions may hold a disjunction or a forall, effects a when. The
// satisficing searches (the fast and anytime aliases, gbfs with a type-based
// list), on states merged by symmetry: plans that replay, never cheaper than
// A*'s, none where bfs proved the task unsolvable.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "atomspace/atomspace.h"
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
#include "planner/search/registry.h"
#include "planner/analysis/symmetry.h"
#include "planner/task/diagnose.h"
#include "planner/task/successors.h"
#include "planner/task/task.h"
#include "planner/task/validate.h"

namespace {

class Bytes {
 public:
  Bytes(const std::uint8_t* d, std::size_t n) : d_(d), n_(n) {}
  unsigned next(unsigned bound) { return bound == 0 ? 0 : (i_ < n_ ? d_[i_++] : 0) % bound; }

 private:
  const std::uint8_t* d_;
  std::size_t n_, i_ = 0;
};

std::string atom(Bytes& b, int objects_or_vars, bool vars, unsigned binary_from) {
  const unsigned pred = b.next(4);  // p0, p1 unary; q0, q1 binary
  auto arg = [&] { return (vars ? "?v" : "o") + std::to_string(b.next(static_cast<unsigned>(objects_or_vars))); };
  if (pred < binary_from) return "(p" + std::to_string(pred) + " " + arg() + ")";
  return "(q" + std::to_string(pred - binary_from) + " " + arg() + " " + arg() + ")";
}

std::string task_text(Bytes& b, std::string& problem) {
  const int objects = 1 + static_cast<int>(b.next(3));
  std::string d = "(define (domain f) (:requirements :adl :action-costs)\n"
                  " (:predicates (p0 ?a) (p1 ?a) (q0 ?a ?b) (q1 ?a ?b)) (:functions (total-cost) - number)\n";
  const unsigned actions = 1 + b.next(3);
  for (unsigned a = 0; a < actions; ++a) {
    const int params = 1 + static_cast<int>(b.next(2));
    d += " (:action a" + std::to_string(a) + " :parameters (";
    for (int v = 0; v < params; ++v) d += " ?v" + std::to_string(v);
    d += ")\n  :precondition (and";
    for (unsigned k = 0, n = 1 + b.next(3); k < n; ++k) {
      std::string at = atom(b, params, true, 2);
      d += b.next(4) == 0 ? " (not " + at + ")" : " " + at;
    }
    // Sometimes a formula: a disjunction, or a universal implication over ?w.
    switch (b.next(4)) {
      case 1: d += " (or " + atom(b, params, true, 2) + " (not " + atom(b, params, true, 2) + "))"; break;
      case 2: {
        std::string lhs = atom(b, params + 1, true, 2), rhs = atom(b, params + 1, true, 2);
        for (std::string* x : {&lhs, &rhs}) {  // ?v<params> stands for the quantified ?w
          const std::string v = "?v" + std::to_string(params);
          for (std::size_t at = x->find(v); at != std::string::npos; at = x->find(v)) x->replace(at, v.size(), "?w");
        }
        d += " (forall (?w) (imply " + lhs + " " + rhs + "))";
        break;
      }
      default: break;
    }
    d += ")\n  :effect (and";
    for (unsigned k = 0, n = 1 + b.next(3); k < n; ++k) {
      std::string at = atom(b, params, true, 2);
      d += b.next(3) == 0 ? " (not " + at + ")" : " " + at;
    }
    if (b.next(3) == 0) {  // a conditional effect
      d += " (when " + atom(b, params, true, 2) + " " + (b.next(2) ? "(not " + atom(b, params, true, 2) + ")" : atom(b, params, true, 2)) + ")";
    }
    d += " (increase (total-cost) " + std::to_string(b.next(4)) + ")))\n";
  }
  d += ")\n";
  problem = "(define (problem f1) (:domain f) (:objects";
  for (int o = 0; o < objects; ++o) problem += " o" + std::to_string(o);
  problem += ")\n (:init";
  for (unsigned k = 0, n = b.next(5); k < n; ++k) problem += " " + atom(b, objects, false, 2);
  problem += ")\n (:goal (and";
  for (unsigned k = 0, n = 1 + b.next(3); k < n; ++k) {
    std::string at = atom(b, objects, false, 2);
    problem += b.next(5) == 0 ? " (not " + at + ")" : " " + at;
  }
  problem += "))\n (:metric minimize (total-cost)))\n";
  return d;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace atomplan;
  using namespace atomplan::planner;
  Bytes b(data, size);
  std::string problem;
  std::string domain = task_text(b, problem);
  auto kb = std::make_shared<atomspace::AtomSpace>();
  auto top = pddl::translate_text(*kb, domain, problem, "fuzz-domain.pddl", "fuzz-problem.pddl");
  if (!top) __builtin_trap();  // the generator writes valid PDDL
  auto made = make_task(kb, top.value());
  if (!made) return 0;
  const Task& task = *made.value();
  if (!diagnose(task).empty()) return 0;  // refused before search (and said why)

  auto g = GroundedTask::ground(task);
  if (!g) return 0;
  LiftedSuccessorGenerator lifted(task);
  SearchLimits limits{10, std::size_t{256} << 20, 200000, nullptr};
  auto spec = parse_search("bfs");
  auto grounded_bfs = make_search(spec.value(), {task, g.value().get(), &lifted, nullptr, limits, 0});
  auto lifted_bfs = make_search(spec.value(), {task, nullptr, &lifted, nullptr, limits, 0});
  if (!grounded_bfs || !lifted_bfs) __builtin_trap();
  const SearchStatus a = grounded_bfs.value()->run(), b2 = lifted_bfs.value()->run();
  if (a == SearchStatus::kSolved && !validate_transitions(task, grounded_bfs.value()->plan()).valid) __builtin_trap();
  if (b2 == SearchStatus::kSolved && !validate_transitions(task, lifted_bfs.value()->plan()).valid) __builtin_trap();
  const bool decided = (a == SearchStatus::kSolved || a == SearchStatus::kUnsolvable) &&
                       (b2 == SearchStatus::kSolved || b2 == SearchStatus::kUnsolvable);
  if (decided && a != b2) __builtin_trap();  // one says unsolvable, the other has a plan
  if (decided && a == SearchStatus::kSolved &&
      grounded_bfs.value()->plan().size() != lifted_bfs.value()->plan().size()) {
    __builtin_trap();  // both are shortest plans
  }
  // The paper's tree search (the lifted engine, a breadth-first tree): where
  // it ends within its budget it agrees with bfs, and its plans are shortest.
  {
    SearchLimits tree = limits;
    tree.max_expansions = 5000;
    auto paper = make_search(parse_search("paper").value(), {task, nullptr, &lifted, nullptr, tree, 0});
    if (!paper) __builtin_trap();
    const SearchStatus p = paper.value()->run();
    if (p == SearchStatus::kSolved) {
      if (!validate_transitions(task, paper.value()->plan()).valid) __builtin_trap();
      if (a == SearchStatus::kUnsolvable) __builtin_trap();
      if (a == SearchStatus::kSolved && paper.value()->plan().size() != grounded_bfs.value()->plan().size()) {
        __builtin_trap();
      }
    }
    if (p == SearchStatus::kUnsolvable && a == SearchStatus::kSolved) __builtin_trap();
  }
  // A* by cost: LM-cut on the grounded engine and blind search on the lifted
  // one find plans of one cost, the cheapest (so no dearer than bfs's).
  const char* optimal = g.value()->has_conditional_effects() ? "astar(hmax())" : "astar(lmcut())";
  auto lmcut = make_search(parse_search(optimal).value(), {task, g.value().get(), &lifted, nullptr, limits, 0});
  auto blind = make_search(parse_search("astar(blind())").value(), {task, nullptr, &lifted, nullptr, limits, 0});
  if (!lmcut || !blind) __builtin_trap();
  const SearchStatus c = lmcut.value()->run(), d2 = blind.value()->run();
  if (c == SearchStatus::kSolved && !validate_transitions(task, lmcut.value()->plan()).valid) __builtin_trap();
  if (d2 == SearchStatus::kSolved && !validate_transitions(task, blind.value()->plan()).valid) __builtin_trap();
  if (decided && (c == SearchStatus::kSolved || c == SearchStatus::kUnsolvable) && c != a) __builtin_trap();
  if (c == SearchStatus::kSolved && d2 == SearchStatus::kSolved) {
    const long long x = task.search_cost(lmcut.value()->plan()), y = task.search_cost(blind.value()->plan());
    if (x != y) __builtin_trap();
    if (a == SearchStatus::kSolved && x > task.search_cost(grounded_bfs.value()->plan())) __builtin_trap();
  }
  // The satisficing searches, with the task's object symmetries (re-parented
  // paths replayed): their plans replay, none is cheaper than A*'s, and none
  // exists where bfs proved there is none.
  const ObjectSymmetries symmetries = ObjectSymmetries::find(task, *g.value());
  for (const char* satisficing : {"ehc(hff(), cost=one)", "gbfs(hff(), lmcount(), types=on)", "anytime(hff(), cost=one)"}) {
    auto sat = make_search(parse_search(satisficing).value(), {task, g.value().get(), &lifted, &symmetries, limits, 0});
    if (!sat) continue;  // (landmarks need a goal without variables)
    const SearchStatus e = sat.value()->run();
    if (e != SearchStatus::kSolved) continue;
    if (!validate_transitions(task, sat.value()->plan()).valid) __builtin_trap();
    if (a == SearchStatus::kUnsolvable) __builtin_trap();
    if (c == SearchStatus::kSolved && task.search_cost(sat.value()->plan()) < task.search_cost(lmcut.value()->plan())) {
      __builtin_trap();
    }
  }
  return 0;
}

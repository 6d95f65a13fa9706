// The registry of searches: one entry a search, each defined beside its
// search (name, syntax, documentation, named properties, factory), the
// aliases, a parser for the syntax and the factory. --help, the checks,
// construction and the public list_searches() all come from the entries; no
// property is decided by a search's name.
//
// Syntax: `bfs`, `paper`, or ALGORITHM(HEURISTIC()), e.g. "astar(lmcut())",
// "gbfs(hff())", "ehc(hff())", "anytime(hff())"; a search with
// several_heuristics takes a list, "gbfs(hff(), lmcount())", and alternates
// between them. Options follow the heuristics: cost=normal|one|plusone says
// what a step counts (LAMA's cost types; the default, normal, is the
// action's cost, 1 where actions have no costs); types=on|off, for the
// searches with type_based_option.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "atomplan/planner.h"
#include "atomplan/result.h"
#include "planner/analysis/symmetry.h"
#include "planner/grounding/grounded_task.h"
#include "planner/heuristics/registry.h"
#include "planner/search/search_algorithm.h"
#include "planner/search/state_space.h"
#include "planner/task/successors.h"
#include "planner/task/task.h"

namespace atomplan::planner {

struct SearchSpec {
  std::string algorithm;                // a search_registry() name
  std::vector<std::string> heuristics;  // heuristic_registry() names; several where the search takes several
  // What the search and its heuristics count for a step (`cost=one`, ...);
  // anytime's later searches count costs, their heuristics plusone.
  CostType cost = CostType::kNormal;
  // A type-based open list beside the heuristics' (`types=on`,
  // BestFirstSearch::set_type_based); unset: the search's default.
  std::optional<bool> types;
};

// The engine a search runs on: the grounded one (states of `grounded`), or
// the lifted one (`lifted`: the matcher runs the actions' QueryLinks on each
// state) when there is no grounded task or `on_lifted` asks for it. A
// heuristic search on the lifted engine takes its heuristics from the
// grounded task where there is one, else from the goal alone (blind,
// goalcount).
struct SearchContext {
  const Task& task;
  GroundedTask* grounded;              // null: the domain could not be grounded
  LiftedSuccessorGenerator* lifted;    // needed on the lifted engine, and by lifted_only searches
  const ObjectSymmetries* symmetries;  // may be null (grounded engine only)
  SearchLimits limits;
  // bfs on the grounded engine: the depth of the goal perimeter (0: none;
  // kAutoPerimeter: grown as needed).
  int perimeter = kAutoPerimeter;
  bool on_lifted = false;  // the lifted engine even with a grounded task

  bool lifted_engine() const { return grounded == nullptr || on_lifted; }
  // Where every step costs the same, plusone is normal (LAMA's if-unit-cost).
  CostType resolve(CostType type) const;
  // The named heuristic made for this context's task and stop flag.
  Result<std::unique_ptr<Heuristic>> heuristic(const std::string& name, CostType type) const;
  Result<std::vector<std::unique_ptr<Heuristic>>> heuristics(const SearchSpec& spec) const;
  // A fresh state space of the context's engine.
  std::unique_ptr<StateSpace> space() const;
};

using MakeSearch = std::function<Result<std::unique_ptr<SearchAlgorithm>>(const SearchSpec&, const SearchContext&)>;
struct SearchEntry {
  SearchInfo info;  // name, syntax, description, properties (atomplan/planner.h)
  MakeSearch make;
};

// The entries, each defined in its search's file.
SearchEntry bfs_search();      // breadth_first.cc (lifted) and grounded_bfs.cc (grounded)
SearchEntry paper_search();    // paper.cc
SearchEntry astar_search();    // best_first.cc
SearchEntry gbfs_search();     // best_first.cc
SearchEntry ehc_search();      // hill_climbing.cc
SearchEntry anytime_search();  // anytime.cc

// Every entry, in the order --help lists them.
const std::vector<SearchEntry>& search_registry();
// The entry of a registered search (nullptr for another name).
const SearchEntry* find_search(std::string_view name);

struct AliasEntry {
  AliasInfo info;
  // What the alias runs where the actions have conditional effects, which
  // its heuristic does not take (empty: the same).
  std::string on_conditional_effects;
};
const std::vector<AliasEntry>& alias_registry();

// Reads "astar(lmcut())", "gbfs(hff(), lmcount())", "ehc(hff(), cost=one)",
// "gbfs(hff(), types=on, cost=one)" and the like: the heuristics, then
// options NAME=VALUE in any order; the error says what is expected.
Result<SearchSpec> parse_search(std::string_view text);
// The registry's checks of a parsed search: each heuristic exists, and has
// the properties the search needs (admissible where it needs_admissible;
// path-dependent ones only where it takes them). The error says what to
// write instead.
Status check_search(const SearchSpec& spec);
// What an alias stands for; an error for an unknown alias.
Result<std::string> expand_alias(std::string_view alias);

Result<std::unique_ptr<SearchAlgorithm>> make_search(const SearchSpec& spec, const SearchContext& context);

}  // namespace atomplan::planner

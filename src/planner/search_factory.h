// Search configurations by name: the registry behind `--search` and
// `--alias`, a parser for their syntax, and a factory.
//
// Syntax: `bfs`, `paper`, or ALGORITHM(HEURISTIC()), e.g. "astar(lmcut())",
// "gbfs(hff())", "ehc(hff())", "anytime(hff())"; gbfs takes a list,
// "gbfs(hff(), lmcount())", and alternates between them. A last argument
// cost=normal|one|plusone says what a step counts (LAMA's cost types; the
// default, normal, is the action's cost, 1 where actions have no costs). The registries are the one
// source of what exists; `--help` is generated from them.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "planner/grounded.h"
#include "planner/search.h"
#include "planner/successors.h"
#include "planner/symmetry.h"
#include "planner/task.h"
#include "util/result.h"

namespace atomplan::planner {

struct SearchContext;
struct SearchSpec;
// One entry a search: name, syntax, documentation, properties and factory;
// --help, the checks (check_search) and construction (make_search) all come
// from the entries.
struct SearchInfo {
  std::string name;         // "astar"
  std::string syntax;       // "astar(H())"
  std::string description;  // for --help
  bool takes_heuristic;
  bool optimal;             // its plans are shortest (astar: with an admissible heuristic)
  bool needs_admissible;    // refuses a heuristic that is not admissible (astar)
  bool anytime;             // improves its own plan until the time limit
  std::function<Result<std::unique_ptr<SearchAlgorithm>>(const SearchSpec&, const SearchContext&)> make;
};
const std::vector<SearchInfo>& search_registry();
// The entry of a registered search (parse_search() checked the name).
const SearchInfo& search_info(const std::string& name);

struct AliasInfo {
  std::string name;     // "fast"
  std::string search;   // what it stands for: "ehc(hff())"
  std::string purpose;  // for --help
};
const std::vector<AliasInfo>& search_aliases();

struct SearchSpec {
  std::string algorithm;                // a search_registry() name
  std::vector<std::string> heuristics;  // heuristic_registry() names; gbfs alone takes several
  // What the search and its heuristics count for a step (`cost=one`, ...);
  // anytime's later searches count costs, their heuristics plusone.
  CostType cost = CostType::kNormal;
  // Greedy search: a type-based open list beside the heuristics' (`types=on`,
  // BestFirstSearch::set_type_based); unset: on in ehc's and anytime's
  // fallback, off in gbfs.
  std::optional<bool> types;
};
// Reads "astar(lmcut())", "gbfs(hff(), lmcount())", "ehc(hff(), cost=one)",
// "gbfs(hff(), types=on, cost=one)" and the like: the heuristics, then
// options NAME=VALUE in any order; the error says what is expected.
Result<SearchSpec> parse_search(std::string_view text);
// The registry's checks of a parsed search: each heuristic exists, and has
// the properties the search needs (astar: admissible; only gbfs takes a
// path-dependent one). The error says what to write instead.
Status check_search(const SearchSpec& spec);
// What an alias stands for; an error for an unknown alias.
Result<std::string> expand_alias(std::string_view alias);

// The engine a search runs on: the grounded one (states of `grounded`), or
// the lifted one (`lifted`: the matcher runs the actions' QueryLinks on each
// state) when there is no grounded task or `on_lifted` asks for it. A
// heuristic search on the lifted engine takes its heuristics from the
// grounded task where there is one, else from the goal alone (blind,
// goalcount).
struct SearchContext {
  const Task& task;
  GroundedTask* grounded;              // null: the domain could not be grounded
  LiftedSuccessorGenerator* lifted;    // needed on the lifted engine, and by paper
  const ObjectSymmetries* symmetries;  // may be null (grounded engine only)
  SearchLimits limits;
  // bfs on the grounded engine: the depth of the goal perimeter (0: none;
  // GroundedBreadthFirstSearch::kAutoPerimeter: grown as needed).
  int perimeter = GroundedBreadthFirstSearch::kDefaultPerimeter;
  bool on_lifted = false;  // the lifted engine even with a grounded task
};
Result<std::unique_ptr<SearchAlgorithm>> make_search(const SearchSpec& spec, const SearchContext& context);

// The searches, heuristics and aliases, a line each, for --help.
std::string search_help();

}  // namespace atomplan::planner

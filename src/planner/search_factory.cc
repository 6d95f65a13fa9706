#include "planner/search_factory.h"

#include <algorithm>

#include "planner/heuristics.h"

namespace atomplan::planner {

const std::vector<SearchInfo>& search_registry() {
  static const std::vector<SearchInfo> r = {
      {"bfs", "bfs", "breadth-first graph search: complete, optimal in plan length (the default)", false, false},
      {"paper", "paper", "the tree search of Thiella et al. 2021, section 3, as written (lifted engine)", false, false},
      {"astar", "astar(H())", "A*: optimal with an admissible H (blind, hmax, lmcut)", true, true},
      {"gbfs", "gbfs(H())",
       "greedy best-first, lazy evaluation, preferred operators boosted on progress (as LAMA's first search)", true,
       true},
      {"ehc", "ehc(H())",
       "enforced hill-climbing over helpful operators (FF), falling back to gbfs(H()) when it gets stuck", true, true},
      {"anytime", "anytime(H())",
       "a first plan by ehc(H()), then weighted A* (w = 5, 3, 2, 1) for shorter plans until the time limit", true,
       true},
  };
  return r;
}

const std::vector<AliasInfo>& search_aliases() {
  static const std::vector<AliasInfo> r = {
      {"fast", "ehc(hff())", "a plan quickly, not necessarily the shortest"},
      {"optimal", "astar(lmcut())", "a shortest plan, with the strongest admissible heuristic"},
      {"anytime", "anytime(hff())", "a plan quickly, then shorter ones until --time-limit"},
  };
  return r;
}

Result<std::string> expand_alias(std::string_view alias) {
  for (const AliasInfo& a : search_aliases()) {
    if (a.name == alias) return a.search;
  }
  return Error{"unknown alias '" + std::string(alias) + "' (see plan --help)"};
}

Result<SearchSpec> parse_search(std::string_view text) {
  auto bad = [&](const std::string& why) {
    return Error{"unknown search '" + std::string(text) + "': " + why + " (see plan --help)"};
  };
  const std::size_t open = text.find('(');
  const std::string algo(text.substr(0, open));
  auto it = std::find_if(search_registry().begin(), search_registry().end(),
                         [&](const SearchInfo& s) { return s.name == algo; });
  if (it == search_registry().end()) {
    std::string names;
    for (const SearchInfo& s : search_registry()) names += (names.empty() ? "" : ", ") + s.syntax;
    return bad("use one of " + names);
  }
  if (!it->takes_heuristic) {
    if (open != std::string_view::npos) return bad(algo + " takes no heuristic");
    return SearchSpec{algo, ""};
  }
  // ALGO(NAME())
  if (open == std::string_view::npos || text.size() < open + 5 || text.substr(text.size() - 3) != "())") {
    return bad("write it as " + it->syntax + ", e.g. " + algo + "(hff())");
  }
  std::string h(text.substr(open + 1, text.size() - open - 4));
  if (h.empty() || h.find_first_of("() ,") != std::string::npos) return bad("write it as " + it->syntax);
  return SearchSpec{algo, h};
}

Result<std::unique_ptr<SearchAlgorithm>> make_search(const SearchSpec& spec, const SearchContext& c) {
  using Ptr = std::unique_ptr<SearchAlgorithm>;
  if (spec.algorithm == "paper") return Ptr(std::make_unique<PaperSearch>(c.task, c.lifted, c.limits));
  if (spec.algorithm == "bfs") {
    if (c.grounded) return Ptr(std::make_unique<GroundedBreadthFirstSearch>(c.task, *c.grounded, c.limits, c.symmetries));
    return Ptr(std::make_unique<BreadthFirstSearch>(c.task, c.lifted, c.limits));
  }
  if (!c.grounded) return Error{spec.algorithm + " runs on the grounded engine only"};
  auto heuristic = [&]() { return make_heuristic(spec.heuristic, *c.grounded); };
  auto h = heuristic();
  if (!h) return h.error();
  using Kind = GroundedBestFirstSearch::Kind;
  if (spec.algorithm == "astar" || spec.algorithm == "gbfs") {
    Kind kind = spec.algorithm == "astar" ? Kind::kAStar : Kind::kGreedy;
    return Ptr(std::make_unique<GroundedBestFirstSearch>(c.task, *c.grounded, c.limits, kind, std::move(h.value()),
                                                         c.symmetries));
  }
  auto ehc = std::make_unique<GroundedHillClimbing>(c.task, *c.grounded, c.limits, std::move(h.value()),
                                                    std::move(heuristic().value()), c.symmetries);
  if (spec.algorithm == "ehc") return Ptr(std::move(ehc));
  if (spec.algorithm == "anytime") {
    GroundedTask* g = c.grounded;
    std::string name = spec.heuristic;
    return Ptr(std::make_unique<AnytimeSearch>(
        c.task, *g, c.limits, std::move(ehc), [g, name]() { return std::move(make_heuristic(name, *g).value()); },
        c.symmetries));
  }
  return Error{"unknown search '" + spec.algorithm + "'"};
}

std::string search_help() {
  std::string s = "Searches:";
  for (const SearchInfo& i : search_registry()) s += "\n  " + i.syntax + ": " + i.description;
  s += "\nHeuristics H:";
  for (const HeuristicInfo& h : heuristic_registry()) s += "\n  " + h.name + "(): " + h.description;
  s += "\nAliases (--alias):";
  for (const AliasInfo& a : search_aliases()) s += "\n  " + a.name + " = " + a.search + ": " + a.purpose;
  return s;
}

}  // namespace atomplan::planner

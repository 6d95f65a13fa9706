#include "planner/search_factory.h"

#include <algorithm>
#include <optional>

#include "planner/goal_agenda.h"
#include "planner/heuristics.h"
#include "planner/landmarks.h"
#include "planner/search/plan_neighbourhood.h"
#include "planner/search/portfolio.h"

namespace atomplan::planner {

namespace {

using Ptr = std::unique_ptr<SearchAlgorithm>;
using Made = Result<Ptr>;
using Heuristics = std::vector<std::unique_ptr<Heuristic>>;

bool lifted_engine(const SearchContext& c) { return c.grounded == nullptr || c.on_lifted; }

// Where every step costs the same, plusone is normal (LAMA's if-unit-cost):
// a heuristic counting twice what g counts would double a search's weight.
CostType resolve(CostType type, const SearchContext& c) {
  const bool unit = c.grounded ? c.grounded->unit_costs() : !c.task.has_costs;
  return unit && type == CostType::kPlusOne ? CostType::kNormal : type;
}

// The heuristics a search names, made for its task (the grounded task, or
// the goal alone without one), its cost type and its stop flag.
Result<std::unique_ptr<Heuristic>> heuristic_of(const std::string& name, const SearchContext& c, CostType type) {
  type = resolve(type, c);
  auto h = c.grounded ? make_heuristic(name, *c.grounded, type)
                      : make_heuristic(name, LiftedSpace::goal_facts(c.task), c.task.goal.is_ground(),
                                       least_step_cost(c.task, type));
  if (!h) return h.error();
  h.value()->set_stop(c.limits.stop);
  return std::move(h.value());
}

Result<Heuristics> heuristics_of(const SearchSpec& spec, const SearchContext& c) {
  Heuristics hs;
  for (const std::string& name : spec.heuristics) {
    auto h = heuristic_of(name, c, spec.cost);
    if (!h) return h.error();
    hs.push_back(std::move(h.value()));
  }
  return hs;
}

// A fresh state space of the context's engine.
std::unique_ptr<StateSpace> space_of(const SearchContext& c) {
  if (lifted_engine(c)) return std::make_unique<LiftedSpace>(c.task, *c.lifted, c.grounded);
  return std::make_unique<GroundedSpace>(c.task, *c.grounded, c.symmetries);
}

Made make_paper(const SearchSpec&, const SearchContext& c) {
  if (c.lifted == nullptr) return Error{"paper runs on the lifted engine"};
  return Ptr(std::make_unique<PaperSearch>(c.task, *c.lifted, c.limits));
}

Made make_bfs(const SearchSpec&, const SearchContext& c) {
  if (!lifted_engine(c)) {
    return Ptr(std::make_unique<GroundedBreadthFirstSearch>(c.task, *c.grounded, c.limits, c.symmetries, c.perimeter));
  }
  return Ptr(std::make_unique<BreadthFirstSearch>(c.task, *c.lifted, c.limits));
}

Made make_best_first(const SearchSpec& spec, const SearchContext& c, BestFirstSearch::Kind kind) {
  auto hs = heuristics_of(spec, c);
  if (!hs) return hs.error();
  auto search = std::make_unique<BestFirstSearch>(c.task, space_of(c), c.limits, kind, std::move(hs.value()[0]));
  search->set_cost_type(resolve(spec.cost, c));
  if (kind == BestFirstSearch::Kind::kGreedy) search->set_type_based(spec.types.value_or(false));
  for (std::size_t i = 1; i < hs.value().size(); ++i) search->add_heuristic(std::move(hs.value()[i]));
  return Ptr(std::move(search));
}

// FF's hill-climbing over the goal agenda, falling back on gbfs with h and
// landmarks, as LAMA (the agenda and the landmarks: with a grounded task).
Result<std::unique_ptr<HillClimbing>> make_climbing(const SearchSpec& spec, const SearchContext& c) {
  GroundedTask* g = c.grounded;
  auto hs = heuristics_of(spec, c);
  if (!hs) return hs.error();
  using Kind = BestFirstSearch::Kind;
  const bool landmarks = g != nullptr && g->goal_is_ground();
  // The landmarks, found once, for the agenda and each greedy search.
  std::unique_ptr<LandmarkCount> found;
  const std::vector<std::uint64_t> init = g != nullptr ? g->pack(c.task.initial) : std::vector<std::uint64_t>{};
  if (landmarks) {
    found = std::make_unique<LandmarkCount>(*g, resolve(spec.cost, c));
    found->set_stop(c.limits.stop);
    found->prepare(init.data());
  }
  // A greedy search with h and landmarks, from the start, with its own copies.
  auto greedy = [&](bool types) -> Result<std::unique_ptr<SearchAlgorithm>> {
    auto again = heuristics_of(spec, c);
    if (!again) return again.error();
    auto s = std::make_unique<BestFirstSearch>(c.task, space_of(c), c.limits, Kind::kGreedy, std::move(again.value()[0]));
    s->set_cost_type(resolve(spec.cost, c));
    s->set_type_based(types);
    if (landmarks) s->add_heuristic(std::make_unique<LandmarkCount>(*found));
    return std::unique_ptr<SearchAlgorithm>(std::move(s));
  };
  // The complete search runs where the climb got stuck. A type-based list
  // keeps it exploring elsewhere too, which rescues it where h_FF misleads
  // (nomystery's fuel) and ruins it where dead ends abound that h_FF cannot
  // see (childsnack's gluten-free bread spent on others): unless types= says
  // which, both run side by side (PortfolioSearch), the first plan wins.
  std::unique_ptr<SearchAlgorithm> fallback;
  if (spec.types) {
    auto one = greedy(*spec.types);
    if (!one) return one.error();
    fallback = std::move(one.value());
  } else {
    std::vector<std::unique_ptr<SearchAlgorithm>> members;
    for (bool types : {false, true}) {
      auto one = greedy(types);
      if (!one) return one.error();
      members.push_back(std::move(one.value()));
    }
    fallback = std::make_unique<PortfolioSearch>(c.task, c.limits, std::move(members));
  }
  auto ehc = std::make_unique<HillClimbing>(c.task, space_of(c), c.limits, std::move(hs.value()[0]), std::move(fallback));
  if (landmarks) ehc->set_agenda(landmark_agenda(*g, found->graph(), init.data()));
  return ehc;
}

Made make_ehc(const SearchSpec& spec, const SearchContext& c) {
  auto ehc = make_climbing(spec, c);
  if (!ehc) return ehc.error();
  return Ptr(std::move(ehc.value()));
}

Made make_anytime(const SearchSpec& spec, const SearchContext& c) {
  auto ehc = make_climbing(spec, c);
  if (!ehc) return ehc.error();
  const std::string first = spec.heuristics[0];
  // What the later searches are made of: copies of the context's pointers.
  SearchContext later = c;
  auto make_h = [later, first]() { return std::move(heuristic_of(first, later, CostType::kPlusOne).value()); };
  auto make_space = [later]() { return space_of(later); };
  auto anytime = std::make_unique<AnytimeSearch>(c.task, c.grounded, c.limits, std::move(ehc.value()), make_h, make_space);
  if (!lifted_engine(c)) {
    // Each plan found is first improved around itself, for at most a fifth of the time.
    anytime->set_improver([later](const std::vector<Transition>& plan) {
      SearchLimits limits = later.limits;
      limits.seconds /= 5;
      return std::make_unique<PlanNeighbourhoodSearch>(later.task, *later.grounded, limits, plan, later.symmetries);
    });
  }
  return Ptr(std::move(anytime));
}

}  // namespace

const std::vector<SearchInfo>& search_registry() {
  using Kind = BestFirstSearch::Kind;
  static const std::vector<SearchInfo> r = {
      {"bfs", "bfs", "breadth-first graph search: complete, optimal in plan length (the default)", false, true, false,
       false, make_bfs},
      {"paper", "paper", "the tree search of Thiella et al. 2021, section 3, as written (lifted engine)", false, true,
       false, false, make_paper},
      {"astar", "astar(H())", "A*: cheapest plans (shortest without action costs), with an admissible H (blind, hmax, lmcut)", true, true, true, false, [](const SearchSpec& s, const SearchContext& c) { return make_best_first(s, c, Kind::kAStar); }},
      {"gbfs", "gbfs(H())",
       "greedy best-first, lazy evaluation, preferred operators boosted on progress (as LAMA's first search)", true,
       false, false, false,
       [](const SearchSpec& s, const SearchContext& c) { return make_best_first(s, c, Kind::kGreedy); }},
      {"ehc", "ehc(H())",
       "enforced hill-climbing over helpful operators to each entry of the goal agenda in turn (FF), with the landmarks that must be reached before an entry's goals, falling back, when it gets stuck, to gbfs(H(), lmcount()) with and without types=on side by side (or as types= says)",
       true, false, false, false, make_ehc},
      {"anytime", "anytime(H())",
       "a first plan by ehc(H()), then cheaper plans until the time limit: each plan found improved in its neighbourhood graph (grounded engine), then weighted A* (w = 5, 3, 2, 1; g the plan's cost, H with cost=plusone)", true,
       false, false, true, make_anytime},
  };
  return r;
}

const std::vector<AliasInfo>& search_aliases() {
  static const std::vector<AliasInfo> r = {
      {"fast", "ehc(hff(), cost=one)", "a plan quickly, not necessarily the shortest or cheapest"},
      {"optimal", "astar(lmcut())", "a cheapest plan (a shortest where actions have no costs), with the strongest admissible heuristic"},
      {"anytime", "anytime(hff(), cost=one)", "a plan quickly, then cheaper ones until --time-limit"},
  };
  return r;
}

const SearchInfo& search_info(const std::string& name) {
  for (const SearchInfo& s : search_registry()) {
    if (s.name == name) return s;
  }
  return search_registry().front();  // not reached: parse_search() checks names
}

Status check_search(const SearchSpec& spec) {
  const SearchInfo& info = search_info(spec.algorithm);
  for (const std::string& name : spec.heuristics) {
    const HeuristicInfo* h = find_heuristic(name);
    if (h == nullptr) {
      std::string names;
      for (const HeuristicInfo& i : heuristic_registry()) names += (names.empty() ? "" : ", ") + i.name + "()";
      return Error{"unknown heuristic '" + name + "': use one of " + names};
    }
    if (info.needs_admissible && !h->admissible) {
      return Error{spec.algorithm + " finds shortest plans only with an admissible heuristic, and " + name +
                   "() is not one: use " + spec.algorithm + "(lmcut()) or " + spec.algorithm +
                   "(hmax()), or gbfs(" + name + "()) for a plan that need not be shortest"};
    }
    if (h->path_dependent && spec.algorithm != "gbfs") {
      return Error{name + "() depends on the path to a state: use it with gbfs"};
    }
  }
  return Ok{};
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
    return SearchSpec{algo, {}};
  }
  // ALGO(NAME(), NAME(), ...)
  if (open == std::string_view::npos || text.back() != ')') {
    return bad("write it as " + it->syntax + ", e.g. " + algo + "(hff())");
  }
  std::string_view inner = text.substr(open + 1, text.size() - open - 2);
  SearchSpec spec{algo, {}};
  bool options = false;  // an option was read: no heuristic may follow
  while (!inner.empty()) {
    while (!inner.empty() && inner.front() == ' ') inner.remove_prefix(1);
    const std::size_t end = inner.find("()");
    if (const std::size_t eq = inner.find('='); eq != std::string_view::npos && eq < inner.find_first_of("(,")) {
      // An option, after the heuristics: NAME=VALUE.
      const std::string_view key = inner.substr(0, eq);
      const std::size_t stop = inner.find(',', eq);
      std::string_view word = inner.substr(eq + 1, stop == std::string_view::npos ? std::string_view::npos : stop - eq - 1);
      while (!word.empty() && word.back() == ' ') word.remove_suffix(1);
      if (spec.heuristics.empty()) return bad(std::string(key) + "= comes after the heuristics");
      if (key == "cost") {
        std::optional<CostType> type = parse_cost_type(word);
        if (!type) return bad("cost= takes normal, one or plusone");
        spec.cost = *type;
      } else if (key == "types") {
        if (word != "on" && word != "off") return bad("types= takes on or off");
        if (algo != "gbfs" && algo != "ehc" && algo != "anytime") return bad("types= is for gbfs, ehc and anytime");
        spec.types = word == "on";
      } else {
        return bad("the options are cost= and types=");
      }
      if (stop == std::string_view::npos) break;
      inner.remove_prefix(stop + 1);
      if (inner.find_first_not_of(' ') == std::string_view::npos) return bad("an option is missing after ','");
      options = true;
      continue;
    }
    if (options) return bad("the heuristics come before the options (cost=, types=)");
    if (end == std::string_view::npos || end == 0) return bad("write each heuristic as NAME(), e.g. hff()");
    std::string name(inner.substr(0, end));
    if (name.find_first_of("(), ") != std::string::npos) return bad("write each heuristic as NAME(), e.g. hff()");
    spec.heuristics.push_back(name);
    inner.remove_prefix(end + 2);
    while (!inner.empty() && inner.front() == ' ') inner.remove_prefix(1);
    if (!inner.empty()) {
      if (inner.front() != ',') return bad("separate heuristics with commas");
      inner.remove_prefix(1);
      if (inner.find_first_not_of(' ') == std::string_view::npos) return bad("a heuristic is missing after ','");
    }
  }
  if (spec.heuristics.empty()) return bad("write it as " + it->syntax + ", e.g. " + algo + "(hff())");
  if (spec.heuristics.size() > 1 && algo != "gbfs") return bad(algo + " takes one heuristic; gbfs takes several");
  return spec;
}

Result<std::unique_ptr<SearchAlgorithm>> make_search(const SearchSpec& spec, const SearchContext& c) {
  if (Status checked = check_search(spec); !checked) return checked.error();
  if (c.lifted == nullptr && (c.grounded == nullptr || c.on_lifted || spec.algorithm == "paper")) {
    return Error{spec.algorithm + " on the lifted engine needs its successor generator"};
  }
  return search_info(spec.algorithm).make(spec, c);
}

std::string search_help() {
  std::string s = "Searches:";
  for (const SearchInfo& i : search_registry()) s += "\n  " + i.syntax + ": " + i.description;
  s += "\nHeuristics H:";
  for (const HeuristicInfo& h : heuristic_registry()) s += "\n  " + h.name + "(): " + h.description;
  s += "\nOptions, after the heuristics, e.g. gbfs(hff(), lmcount(), types=on, cost=one):";
  s += "\n  cost=normal|one|plusone: what a step counts for the search and its heuristics (LAMA's cost types)";
  s += "\n  types=on|off: gbfs, ehc, anytime: a type-based open list (by h and g, drawn at random: Xie, Muller & "
       "Holte 2014) beside the heuristics' (default: off in gbfs; ehc's and anytime's fallback runs with and without side by side)";
  s += "\nAliases (--alias):";
  for (const AliasInfo& a : search_aliases()) s += "\n  " + a.name + " = " + a.search + ": " + a.purpose;
  return s;
}

}  // namespace atomplan::planner

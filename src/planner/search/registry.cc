#include "planner/search/registry.h"

#include <algorithm>
#include <optional>

#include "planner/heuristics/registry.h"
#include "planner/search/state_space.h"

namespace atomplan::planner {

CostType SearchContext::resolve(CostType type) const {
  // A heuristic counting twice what g counts would double a search's weight.
  const bool unit = grounded ? grounded->unit_costs() : !task.has_costs;
  return unit && type == CostType::kPlusOne ? CostType::kNormal : type;
}

Result<std::unique_ptr<Heuristic>> SearchContext::heuristic(const std::string& name, CostType type) const {
  type = resolve(type);
  auto h = grounded ? make_heuristic(name, *grounded, type)
                    : make_heuristic(name, LiftedSpace::goal_facts(task), task.goal.is_ground(),
                                     least_step_cost(task, type));
  if (!h) return h.error();
  h.value()->set_stop(limits.stop);
  return std::move(h.value());
}

Result<std::vector<std::unique_ptr<Heuristic>>> SearchContext::heuristics(const SearchSpec& spec) const {
  std::vector<std::unique_ptr<Heuristic>> hs;
  for (const std::string& name : spec.heuristics) {
    auto h = heuristic(name, spec.cost);
    if (!h) return h.error();
    hs.push_back(std::move(h.value()));
  }
  return hs;
}

std::unique_ptr<StateSpace> SearchContext::space() const {
  if (lifted_engine()) return std::make_unique<LiftedSpace>(task, *lifted, grounded);
  return std::make_unique<GroundedSpace>(task, *grounded, symmetries);
}

const std::vector<SearchEntry>& search_registry() {
  static const std::vector<SearchEntry> r = {bfs_search(), paper_search(), astar_search(),
                                             gbfs_search(), ehc_search(), anytime_search()};
  return r;
}

const SearchEntry* find_search(std::string_view name) {
  for (const SearchEntry& s : search_registry()) {
    if (s.info.name == name) return &s;
  }
  return nullptr;
}

const std::vector<AliasEntry>& alias_registry() {
  static const std::vector<AliasEntry> r = {
      {{"fast", "ehc(hff(), cost=one)", "a plan quickly, not necessarily the shortest or cheapest"}, ""},
      {{"optimal", "astar(lmcut())",
        "a cheapest plan (a shortest where actions have no costs), with the strongest admissible heuristic"},
       "astar(hmax())"},
      {{"anytime", "anytime(hff(), cost=one)", "a plan quickly, then cheaper ones until --time-limit"}, ""},
  };
  return r;
}

std::vector<SearchInfo> list_searches() {
  std::vector<SearchInfo> out;
  for (const SearchEntry& e : search_registry()) out.push_back(e.info);
  return out;
}

std::vector<AliasInfo> list_aliases() {
  std::vector<AliasInfo> out;
  for (const AliasEntry& a : alias_registry()) out.push_back(a.info);
  return out;
}

bool is_alias(std::string_view name) {
  return std::any_of(alias_registry().begin(), alias_registry().end(),
                     [&](const AliasEntry& a) { return a.info.name == name; });
}

namespace {
// The searches with a property, for messages: "gbfs, ehc and anytime".
std::string names_of(bool (*has)(const SearchProperties&)) {
  std::vector<std::string> names;
  for (const SearchEntry& s : search_registry()) {
    if (has(s.info.properties)) names.push_back(s.info.name);
  }
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    out += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
  }
  return out;
}
}  // namespace

Status check_search(const SearchSpec& spec) {
  const SearchEntry* entry = find_search(spec.algorithm);
  if (entry == nullptr) return Error{"unknown search '" + spec.algorithm + "'"};
  const SearchProperties& sp = entry->info.properties;
  for (const std::string& name : spec.heuristics) {
    const HeuristicEntry* h = find_heuristic(name);
    if (h == nullptr) {
      std::string names;
      for (const HeuristicEntry& i : heuristic_registry()) names += (names.empty() ? "" : ", ") + i.info.name + "()";
      return Error{"unknown heuristic '" + name + "': use one of " + names};
    }
    if (sp.needs_admissible && !h->info.properties.admissible) {
      return Error{spec.algorithm + " finds shortest plans only with an admissible heuristic, and " + name +
                   "() is not one: use " + spec.algorithm + "(lmcut()) or " + spec.algorithm +
                   "(hmax()), or gbfs(" + name + "()) for a plan that need not be shortest"};
    }
    if (h->info.properties.path_dependent && !sp.path_dependent_heuristics) {
      return Error{name + "() depends on the path to a state: use it with " +
                   names_of([](const SearchProperties& p) { return p.path_dependent_heuristics; })};
    }
  }
  return Ok{};
}

Result<std::string> expand_alias(std::string_view alias) {
  for (const AliasEntry& a : alias_registry()) {
    if (a.info.name == alias) return a.info.search;
  }
  return Error{"unknown alias '" + std::string(alias) + "' (see plan --help)"};
}

Result<SearchSpec> parse_search(std::string_view text) {
  auto bad = [&](const std::string& why) {
    return Error{"unknown search '" + std::string(text) + "': " + why + " (see plan --help)"};
  };
  const std::size_t open = text.find('(');
  const std::string algo(text.substr(0, open));
  const SearchEntry* it = find_search(algo);
  if (it == nullptr) {
    std::string names;
    for (const SearchEntry& s : search_registry()) names += (names.empty() ? "" : ", ") + s.info.syntax;
    return bad("use one of " + names);
  }
  const SearchProperties& properties = it->info.properties;
  if (!properties.takes_heuristic) {
    if (open != std::string_view::npos) return bad(algo + " takes no heuristic");
    return SearchSpec{algo, {}};
  }
  // ALGO(NAME(), NAME(), ...)
  if (open == std::string_view::npos || text.back() != ')') {
    return bad("write it as " + it->info.syntax + ", e.g. " + algo + "(hff())");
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
        if (!properties.type_based_option) {
          return bad("types= is for " + names_of([](const SearchProperties& p) { return p.type_based_option; }));
        }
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
  if (spec.heuristics.empty()) return bad("write it as " + it->info.syntax + ", e.g. " + algo + "(hff())");
  if (spec.heuristics.size() > 1 && !properties.several_heuristics) {
    return bad(algo + " takes one heuristic; " +
               names_of([](const SearchProperties& p) { return p.several_heuristics; }) + " takes several");
  }
  return spec;
}

Result<std::unique_ptr<SearchAlgorithm>> make_search(const SearchSpec& spec, const SearchContext& c) {
  if (Status checked = check_search(spec); !checked) return checked.error();
  const SearchEntry& entry = *find_search(spec.algorithm);
  if (c.lifted == nullptr && (c.lifted_engine() || entry.info.properties.lifted_only)) {
    return Error{spec.algorithm + " on the lifted engine needs its successor generator"};
  }
  return entry.make(spec, c);
}

}  // namespace atomplan::planner

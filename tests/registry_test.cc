// The registries of searches, heuristics and aliases: every entry parses and
// is listed by the public interface and --help's text, and what a search
// takes is decided by its named properties, not by its name.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "atomplan/planner.h"
#include "planner/heuristics/registry.h"
#include "planner/search/registry.h"

namespace atomplan::planner {
namespace {

std::string written(const SearchInfo& s, const std::string& heuristics) {
  return s.properties.takes_heuristic ? s.name + "(" + heuristics + ")" : s.name;
}

TEST(SearchRegistry, ParsesEveryRegisteredSearchAndRefusesOthers) {
  for (const SearchEntry& s : search_registry()) {
    auto spec = parse_search(written(s.info, "hff()"));
    ASSERT_TRUE(spec.ok()) << s.info.name;
    EXPECT_EQ(spec->algorithm, s.info.name);
  }
  EXPECT_EQ(parse_search("astar(lmcut())")->heuristics, std::vector<std::string>{"lmcut"});
  EXPECT_EQ(parse_search("gbfs(hff(), lmcount())")->heuristics, (std::vector<std::string>{"hff", "lmcount"}));
  EXPECT_FALSE(parse_search("astar(hff(), lmcut())").ok());
  EXPECT_FALSE(parse_search("gbfs(hff(),)").ok());
  EXPECT_FALSE(parse_search("gbfs()").ok());
  EXPECT_FALSE(parse_search("astar").ok());
  EXPECT_FALSE(parse_search("astar(lmcut(").ok());
  EXPECT_FALSE(parse_search("bfs(hff())").ok());
  EXPECT_FALSE(parse_search("dfs").ok());
  for (const AliasInfo& a : list_aliases()) {
    EXPECT_TRUE(parse_search(expand_alias(a.name).value()).ok()) << a.name;
    EXPECT_TRUE(is_alias(a.name));
  }
  EXPECT_FALSE(expand_alias("slow").ok());
  EXPECT_FALSE(is_alias("bfs"));
}

// The public lists are the registries, in their order.
TEST(SearchRegistry, PublicListsAreTheRegistries) {
  std::vector<std::string> searches, heuristics;
  for (const SearchInfo& s : list_searches()) searches.push_back(s.name);
  for (const HeuristicInfo& h : list_heuristics()) heuristics.push_back(h.name);
  ASSERT_EQ(searches.size(), search_registry().size());
  ASSERT_EQ(heuristics.size(), heuristic_registry().size());
  for (std::size_t i = 0; i < searches.size(); ++i) EXPECT_EQ(searches[i], search_registry()[i].info.name);
  for (std::size_t i = 0; i < heuristics.size(); ++i) EXPECT_EQ(heuristics[i], heuristic_registry()[i].info.name);
  EXPECT_EQ(searches, (std::vector<std::string>{"bfs", "paper", "astar", "gbfs", "ehc", "anytime"}));
}

// Each property decides what the parser and the checks accept, for every
// entry that has it and every one that has not.
TEST(SearchRegistry, PropertiesDecideWhatASearchTakes) {
  for (const SearchInfo& s : list_searches()) {
    if (!s.properties.takes_heuristic) continue;
    SCOPED_TRACE(s.name);
    EXPECT_EQ(parse_search(s.name + "(hff(), goalcount())").ok(), s.properties.several_heuristics);
    EXPECT_EQ(parse_search(s.name + "(hff(), types=on)").ok(), s.properties.type_based_option);
    auto lm = parse_search(s.name + "(lmcount())");
    ASSERT_TRUE(lm.ok());
    EXPECT_EQ(check_search(lm.value()).ok(), s.properties.path_dependent_heuristics && !s.properties.needs_admissible);
    auto ff = parse_search(s.name + "(hff())");
    ASSERT_TRUE(ff.ok());
    EXPECT_EQ(check_search(ff.value()).ok(), !s.properties.needs_admissible);
  }
  for (const HeuristicInfo& h : list_heuristics()) {
    SCOPED_TRACE(h.name);
    auto spec = parse_search("astar(" + h.name + "())");
    ASSERT_TRUE(spec.ok());
    EXPECT_EQ(check_search(spec.value()).ok(), h.properties.admissible);
    // A heuristic that needs no grounding is made from the goal alone.
    auto from_goal = make_heuristic(h.name, GoalFacts{{0}, {}}, true);
    EXPECT_EQ(from_goal.ok(), !h.properties.needs_grounding);
  }
}

// The optimal alias runs what it names where the actions have conditional
// effects, which its heuristic (LM-cut) does not take.
TEST(SearchRegistry, AliasesNameTheirConditionalEffectsSearch) {
  const auto& aliases = alias_registry();
  auto optimal = std::find_if(aliases.begin(), aliases.end(), [](const AliasEntry& a) { return a.info.name == "optimal"; });
  ASSERT_NE(optimal, aliases.end());
  EXPECT_EQ(optimal->on_conditional_effects, "astar(hmax())");
  auto heuristic = find_heuristic(parse_search(optimal->info.search)->heuristics[0]);
  ASSERT_NE(heuristic, nullptr);
  EXPECT_FALSE(heuristic->info.properties.conditional_effects);
  for (const AliasEntry& a : aliases) {
    if (!a.on_conditional_effects.empty()) {
      EXPECT_TRUE(parse_search(a.on_conditional_effects).ok()) << a.info.name;
    }
  }
}

}  // namespace
}  // namespace atomplan::planner

#include "planner/search/portfolio.h"

#include <algorithm>

namespace atomplan::planner {

PortfolioSearch::PortfolioSearch(const Task& task, SearchLimits limits,
                                 std::vector<std::unique_ptr<SearchAlgorithm>> members)
    : SearchAlgorithm(task, limits), members_(std::move(members)) {}

SearchStatus PortfolioSearch::step() {
  if (members_.empty()) return SearchStatus::kUnsolvable;
  const std::size_t i = next_;
  next_ = (next_ + 1) % members_.size();
  const SearchStatus s = members_[i]->advance();
  SearchStatistics sum;  // best_h: the least any member has seen (-1: none yet)
  for (const auto& m : members_) {
    const SearchStatistics& st = m->statistics();
    sum.expanded += st.expanded;
    sum.generated += st.generated;
    sum.states += st.states;
    sum.evaluated += st.evaluated;
    if (st.best_h >= 0 && (sum.best_h < 0 || st.best_h < sum.best_h)) sum.best_h = st.best_h;
  }
  combine_statistics(SearchStatistics{}, sum);
  if (s == SearchStatus::kInProgress) return s;
  winner_ = static_cast<int>(i);
  if (s == SearchStatus::kSolved) plan_ = members_[i]->plan();
  return s;
}

std::size_t PortfolioSearch::memory_bytes() const {
  std::size_t b = 0;
  for (const auto& m : members_) b += m->memory();
  return b;
}

}  // namespace atomplan::planner

// PortfolioSearch: complete searches run side by side, a step of each in
// turn, until one of them ends.
#pragma once

#include <memory>
#include <vector>

#include "planner/search/search_algorithm.h"

namespace atomplan::planner {

// Where no one configuration suits every domain (a type-based open list
// rescues greedy search where h_FF misleads, as nomystery's fuel, and sends
// it into dead ends where h_FF cannot see them, as childsnack's gluten-free
// bread), the members run interleaved, one step each in turn: the first plan
// found is the answer, so the portfolio solves what any member solves, in at
// most as many steps as that member needs times the number of members. A
// member that proves the task unsolvable (it must be complete) ends the
// portfolio too. The members' statistics are summed; the limits are the
// portfolio's (each member's own are not looked at).
class PortfolioSearch : public SearchAlgorithm {
 public:
  PortfolioSearch(const Task& task, SearchLimits limits, std::vector<std::unique_ptr<SearchAlgorithm>> members);
  // The member whose plan (or proof) ended the search, or -1.
  int winner() const { return winner_; }

 protected:
  SearchStatus step() override;
  std::size_t memory_bytes() const override;

 private:
  std::vector<std::unique_ptr<SearchAlgorithm>> members_;
  std::size_t next_ = 0;
  int winner_ = -1;
};

}  // namespace atomplan::planner

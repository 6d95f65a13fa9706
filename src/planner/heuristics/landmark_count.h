// LandmarkCount: LAMA's landmark-count heuristic (Richter & Westphal 2010)
// over the landmarks of landmarks/landmark_graph.h.
//
// lmcount(): a state's landmarks are "accepted" along the path that reached
// it (true once, after all their predecessors, and after the goals that the
// goal orderings of goal_agenda.h put before a goal: LAMA's reasonable
// orderings, which build towers from the bottom); h = the landmarks not yet
// accepted + the accepted ones needed again (false goals, or false
// predecessors of an unaccepted landmark). Preferred operators: the
// applicable ones that achieve a next landmark (unaccepted, predecessors
// accepted). Not admissible; path-dependent.
#pragma once

#include <cstdint>
#include <vector>

#include "planner/grounding/grounded_task.h"
#include "planner/heuristics/heuristic.h"
#include "planner/landmarks/landmark_graph.h"

namespace atomplan::planner {

class LandmarkCount : public Heuristic {
 public:
  // Each landmark not yet reached counts its cheapest achiever's cost
  // under `type` (1 each under kOne: the count).
  explicit LandmarkCount(const GroundedTask& task, CostType type = CostType::kOne);
  bool admissible() const override { return false; }
  bool path_dependent() const override { return true; }
  int compute(const std::uint64_t* state) override;  // as if only the state's true landmarks were accepted
  void on_initial(std::uint32_t id, const std::uint64_t* bits) override;
  void on_reach(std::uint32_t parent, std::uint32_t child, bool fresh, const std::uint64_t* child_bits) override;
  int compute_for(std::uint32_t id, const std::uint64_t* bits) override;
  void set_stop(const StopFlag* stop) override { stop_ = stop; }
  std::size_t size() const { return graph_.facts.size(); }
  // The landmarks are found from the first state the heuristic sees, or
  // from `init` here, once: a copy made before any state is evaluated shares
  // none of its states and needs no search of its own (searches side by
  // side, the goal agenda).
  void prepare(const std::uint64_t* init);
  const LandmarkGraph& graph() const { return graph_; }

 private:
  int count(const std::uint64_t* accepted, const std::uint64_t* bits);
  std::uint64_t* accepted(std::uint32_t id);
  bool holds(const std::uint64_t* bits, std::uint32_t fact) const { return (bits[fact / 64] >> (fact % 64)) & 1U; }

  const GroundedTask& task_;
  CostType cost_type_;
  std::vector<int> weight_;  // per landmark: what it counts
  const StopFlag* stop_ = nullptr;
  bool prepared_ = false;
  LandmarkGraph graph_;
  std::vector<std::vector<std::uint32_t>> children_;  // landmarks ordered after i
  std::vector<std::vector<std::uint32_t>> reasonable_;  // goal landmarks to accept before i
  bool ready(const std::uint64_t* accepted, std::uint32_t i) const;
  std::size_t words_ = 1;                       // per accepted set
  std::vector<std::uint64_t> accepted_;         // words_ per state id
  std::vector<char> known_;                     // per state id: accepted set filled
  std::vector<std::uint64_t> scratch_;
};

}  // namespace atomplan::planner

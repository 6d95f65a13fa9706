#include "planner/search/hill_climbing.h"

#include <algorithm>
#include <chrono>

namespace atomplan::planner {

using Clock = std::chrono::steady_clock;


GroundedHillClimbing::GroundedHillClimbing(const Task& task, GroundedTask& grounded, SearchLimits limits,
                                           std::unique_ptr<Heuristic> h, std::unique_ptr<SearchAlgorithm> fallback,
                                           const ObjectSymmetries* symmetries)
    : SearchAlgorithm(task, limits),
      gt_(grounded),
      h_(std::move(h)),
      symmetries_(symmetries),
      fallback_(std::move(fallback)) {}

std::size_t GroundedHillClimbing::memory_bytes() const {
  if (falling_back_) return fallback_->memory();
  std::size_t b = phase_ ? phase_->bytes() : 0;
  for (const auto& v : helpful_) b += v.capacity() * sizeof(std::uint32_t) + sizeof(v);
  return b;
}

void GroundedHillClimbing::set_agenda(std::vector<std::vector<std::uint32_t>> agenda) {
  Agenda a;
  a.landmarks.resize(agenda.size());
  a.goals = std::move(agenda);
  set_agenda(std::move(a));
}

void GroundedHillClimbing::set_agenda(Agenda agenda) {
  agenda_.clear();
  agenda_landmarks_.clear();
  pending_.clear();
  if (agenda.goals.size() <= 1) return;
  std::vector<std::uint32_t> first = agenda.goals[0];
  first.insert(first.end(), agenda.landmarks[0].begin(), agenda.landmarks[0].end());
  if (!h_->set_goal(first)) return;
  agenda_ = std::move(agenda.goals);
  agenda_landmarks_ = std::move(agenda.landmarks);
  entry_ = 0;
  subgoal_ = agenda_[0];
  pending_ = agenda_landmarks_[0];
}

bool GroundedHillClimbing::at_current_goal(const std::uint64_t* bits) {
  if (!pending_.empty()) return false;
  if (agenda_.empty() || entry_ + 1 == agenda_.size()) return gt_.is_goal(bits);
  return std::all_of(subgoal_.begin(), subgoal_.end(),
                     [&](std::uint32_t f) { return GroundedTask::holds(bits, f); });
}

void GroundedHillClimbing::note_reached(std::uint32_t sid) {
  reached_.resize(gt_.words(), 0);
  for (std::uint32_t s = sid;; s = phase_->parent(s)) {
    const std::uint64_t* b = phase_->bits(s);
    for (std::size_t w = 0; w < reached_.size(); ++w) reached_[w] |= b[w];
    if (s == 0) break;
  }
}

bool GroundedHillClimbing::reaches_pending(const std::uint64_t* bits) const {
  return std::any_of(pending_.begin(), pending_.end(), [&](std::uint32_t f) { return GroundedTask::holds(bits, f); });
}

void GroundedHillClimbing::aim() {
  std::vector<std::uint32_t> goal = subgoal_;
  goal.insert(goal.end(), pending_.begin(), pending_.end());
  h_->set_goal(goal);
}

bool GroundedHillClimbing::advance_agenda(const std::uint64_t* bits) {
  auto holds = [&](std::uint32_t f) { return GroundedTask::holds(bits, f); };
  if (reaches_pending(bits)) {  // reached once: no longer aimed at
    pending_.erase(std::remove_if(pending_.begin(), pending_.end(), holds), pending_.end());
    aim();
  }
  while (at_current_goal(bits)) {
    if (agenda_.empty() || entry_ + 1 == agenda_.size()) return true;
    ++entry_;
    subgoal_.insert(subgoal_.end(), agenda_[entry_].begin(), agenda_[entry_].end());
    pending_ = agenda_landmarks_[entry_];  // less those reached on the way here
    pending_.erase(std::remove_if(pending_.begin(), pending_.end(),
                                  [&](std::uint32_t f) { return holds(f) || GroundedTask::holds(reached_.data(), f); }),
                   pending_.end());
    aim();
  }
  return false;
}

void GroundedHillClimbing::start_phase(const std::uint64_t* root) {
  std::vector<std::uint64_t> copy(root, root + gt_.words());
  phase_ = std::make_unique<PackedStates>(gt_.words(), symmetries_);
  std::copy(copy.begin(), copy.end(), phase_->scratch());
  phase_->insert(0, 0);
  helpful_.assign(1, h_->preferred());
  phase_h_.assign(1, best_h_);
  plateau_ = {};
  on_plateau_ = false;
  plateau_expanded_ = 0;
  next_ = 0;
}

SearchStatus GroundedHillClimbing::step() {
  if (falling_back_) {
    SearchStatus s = fallback_->advance();
    combine_statistics(before_fallback_, fallback_->statistics());
    if (s == SearchStatus::kSolved) plan_ = fallback_->plan();
    return s;
  }
  auto fall_back = [&]() {
    falling_back_ = true;
    before_fallback_ = stats_;
    plan_.clear();
    phase_.reset();
    helpful_.clear();
    return SearchStatus::kInProgress;
  };
  if (!started_) {
    started_ = true;
    std::vector<std::uint64_t> init = gt_.pack(task_.initial);
    if (!gt_.goal_reachable()) return SearchStatus::kUnsolvable;
    reached_ = init;
    if (advance_agenda(init.data())) return SearchStatus::kSolved;
    best_h_ = h_->compute(init.data());
    if (best_h_ == Heuristic::kInfinity) return SearchStatus::kUnsolvable;
    stats_.best_h = best_h_;
    stats_.states = 1;
    start_phase(init.data());
  }
  if (next_ > kPhaseBudget && !on_plateau_) {  // a wide plateau: best-first from here
    on_plateau_ = true;
    plateau_started_ = stats_.seconds;
    for (std::size_t i = next_; i < phase_->size(); ++i) {
      if (phase_h_[i] != Heuristic::kInfinity) plateau_.emplace(phase_h_[i], static_cast<std::uint32_t>(i));
    }
  }
  if (on_plateau_ ? plateau_expanded_ > kPlateauBudget || plateau_.empty() ||
                        stats_.seconds - plateau_started_ > limits_.seconds * 2 / 3
                  : next_ > kPhaseBudget) {
    return fall_back();
  }
  if (!on_plateau_ && next_ >= phase_->size()) {
    if (all_operators_) return fall_back();  // stuck: no better state reachable from here
    all_operators_ = true;                   // retry the phase with every operator
    std::vector<std::uint64_t> root(phase_->bits(0), phase_->bits(0) + gt_.words());
    h_->compute(root.data());
    start_phase(root.data());
  }
  std::uint32_t id = 0;
  if (on_plateau_) {
    id = plateau_.top().second;
    plateau_.pop();
    ++plateau_expanded_;
  } else {
    id = static_cast<std::uint32_t>(next_++);
  }
  ++stats_.expanded;
  gt_.applicable_operators(phase_->bits(id), applicable_);
  std::vector<std::uint32_t> ops;
  if (all_operators_) {
    ops = applicable_;
  } else {
    std::vector<std::uint32_t> helpful = helpful_[id];
    std::sort(helpful.begin(), helpful.end());
    for (std::uint32_t o : applicable_) {
      if (std::binary_search(helpful.begin(), helpful.end(), o)) ops.push_back(o);
    }
  }
  for (std::uint32_t o : ops) {
    ++stats_.generated;
    gt_.apply(o, phase_->bits(id), phase_->scratch());
    auto [sid, fresh] = phase_->insert(id, o);
    if (!fresh) continue;
    ++stats_.states;
    const std::uint64_t* bits = phase_->bits(sid);
    const bool goal = reaches_pending(bits) || at_current_goal(bits);  // the aim, or a step of it
    int h = goal ? 0 : h_->compute(bits);
    helpful_.push_back(h_->preferred());
    phase_h_.push_back(h);
    if (h == Heuristic::kInfinity) continue;
    if (on_plateau_) plateau_.emplace(h, sid);
    if (goal || h < best_h_) {  // better: the path joins the plan and a new phase starts here
      std::vector<Transition> path = phase_->path(sid, gt_);
      plan_.insert(plan_.end(), path.begin(), path.end());
      note_reached(sid);
      if (goal) {
        if (advance_agenda(bits)) return SearchStatus::kSolved;
        h = h_->compute(bits);  // towards the agenda's next entry
        if (h == Heuristic::kInfinity) return fall_back();
      }
      best_h_ = h;
      stats_.best_h = h;
      all_operators_ = false;
      std::vector<std::uint64_t> root(bits, bits + gt_.words());
      start_phase(root.data());
      return SearchStatus::kInProgress;
    }
  }
  return SearchStatus::kInProgress;
}

}  // namespace atomplan::planner

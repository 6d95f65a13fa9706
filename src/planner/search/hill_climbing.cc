#include "planner/search/hill_climbing.h"
#include "planner/search/registry.h"
#include "planner/search/portfolio.h"
#include "planner/search/best_first.h"
#include "planner/heuristics/landmark_count.h"

#include <algorithm>
#include <chrono>

namespace atomplan::planner {

using Clock = std::chrono::steady_clock;


HillClimbing::HillClimbing(const Task& task, std::unique_ptr<StateSpace> space, SearchLimits limits,
                           std::unique_ptr<Heuristic> h, std::unique_ptr<SearchAlgorithm> fallback)
    : SearchAlgorithm(task, limits), start_(std::move(space)), h_(std::move(h)), fallback_(std::move(fallback)) {}

HillClimbing::HillClimbing(const Task& task, GroundedTask& grounded, SearchLimits limits, std::unique_ptr<Heuristic> h,
                           std::unique_ptr<SearchAlgorithm> fallback, const ObjectSymmetries* symmetries)
    : HillClimbing(task, std::make_unique<GroundedSpace>(task, grounded, symmetries), limits, std::move(h),
                   std::move(fallback)) {}

std::size_t HillClimbing::memory_bytes() const {
  if (falling_back_) return fallback_->memory();
  std::size_t b = phase_ ? phase_->bytes() : 0;
  for (const auto& v : helpful_) b += v.capacity() * sizeof(std::uint32_t) + sizeof(v);
  return b;
}

void HillClimbing::set_agenda(std::vector<std::vector<std::uint32_t>> agenda) {
  Agenda a;
  a.landmarks.resize(agenda.size());
  a.goals = std::move(agenda);
  set_agenda(std::move(a));
}

void HillClimbing::set_agenda(Agenda agenda) {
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

bool HillClimbing::at_current_goal(std::uint32_t id) {
  if (!pending_.empty()) return false;
  if (agenda_.empty() || entry_ + 1 == agenda_.size()) return phase_->is_goal(id);
  const std::uint64_t* bits = phase_->facts(id);
  return std::all_of(subgoal_.begin(), subgoal_.end(),
                     [&](std::uint32_t f) { return GroundedTask::holds(bits, f); });
}

void HillClimbing::note_reached(std::uint32_t sid) {
  reached_.resize(phase_->words(), 0);
  for (std::uint32_t s = sid;; s = phase_->parent(s)) {
    const std::uint64_t* b = phase_->facts(s);
    for (std::size_t w = 0; w < reached_.size(); ++w) reached_[w] |= b[w];
    if (s == 0) break;
  }
}

bool HillClimbing::reaches_pending(const std::uint64_t* bits) const {
  return std::any_of(pending_.begin(), pending_.end(), [&](std::uint32_t f) { return GroundedTask::holds(bits, f); });
}

void HillClimbing::aim() {
  std::vector<std::uint32_t> goal = subgoal_;
  goal.insert(goal.end(), pending_.begin(), pending_.end());
  h_->set_goal(goal);
}

bool HillClimbing::advance_agenda(std::uint32_t id) {
  const std::uint64_t* bits = phase_->facts(id);
  auto holds = [&](std::uint32_t f) { return GroundedTask::holds(bits, f); };
  if (reaches_pending(bits)) {  // reached once: no longer aimed at
    pending_.erase(std::remove_if(pending_.begin(), pending_.end(), holds), pending_.end());
    aim();
  }
  while (at_current_goal(id)) {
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

void HillClimbing::start_phase(StateSpace& from, std::uint32_t root) {
  std::unique_ptr<StateSpace> next = from.fork(root);
  next->start();
  phase_ = std::move(next);
  helpful_.assign(1, h_->preferred());
  phase_h_.assign(1, best_h_);
  plateau_ = {};
  on_plateau_ = false;
  plateau_expanded_ = 0;
  next_ = 0;
}

SearchStatus HillClimbing::fall_back() {
  falling_back_ = true;
  before_fallback_ = stats_;
  plan_.clear();
  phase_.reset();
  helpful_.clear();
  return SearchStatus::kInProgress;
}

std::optional<SearchStatus> HillClimbing::start_climb() {
  started_ = true;
  start_->start();
  if (!start_->goal_reachable()) return SearchStatus::kUnsolvable;
  start_phase(*start_, 0);
  const std::uint64_t* init = phase_->facts(0);
  reached_.assign(init, init + phase_->words());
  if (advance_agenda(0)) return SearchStatus::kSolved;
  best_h_ = h_->compute(phase_->facts(0));
  if (best_h_ == Heuristic::kInfinity) return SearchStatus::kUnsolvable;
  stats_.best_h = best_h_;
  stats_.states = 1;
  helpful_.assign(1, h_->preferred());
  phase_h_.assign(1, best_h_);
  return std::nullopt;
}

bool HillClimbing::out_of_budget() {
  // The climb may take a third of the time limit; the fallback, complete,
  // gets the rest (on parking the phases' evaluations, a millisecond each,
  // used all 30 s that greedy search needs half of).
  if (stats_.seconds > limits_.seconds * caps_.climb_share) return true;
  if (next_ > kPhaseBudget && !on_plateau_) {  // a wide plateau: best-first from here
    on_plateau_ = true;
    plateau_started_ = stats_.seconds;
    for (std::size_t i = next_; i < phase_->size(); ++i) {
      if (phase_h_[i] != Heuristic::kInfinity) plateau_.emplace(phase_h_[i], static_cast<std::uint32_t>(i));
    }
  }
  return on_plateau_ ? plateau_expanded_ > kPlateauBudget || plateau_.empty() ||
                           stats_.seconds - plateau_started_ > std::min(limits_.seconds * 2 / 3, caps_.plateau_seconds)
                     : next_ > kPhaseBudget;
}

std::uint32_t HillClimbing::next_state() {
  if (on_plateau_) {
    const std::uint32_t id = plateau_.top().second;
    plateau_.pop();
    ++plateau_expanded_;
    return id;
  }
  return static_cast<std::uint32_t>(next_++);
}

std::vector<std::uint32_t> HillClimbing::phase_operators(std::uint32_t id) {
  phase_->applicable(id, applicable_);
  if (all_operators_) return applicable_;
  std::vector<std::uint32_t> ops;
  std::vector<std::uint32_t> helpful = helpful_[id];
  std::sort(helpful.begin(), helpful.end());
  for (std::uint32_t o : applicable_) {
    if (std::binary_search(helpful.begin(), helpful.end(), o)) ops.push_back(o);
  }
  return ops;
}

std::optional<SearchStatus> HillClimbing::try_successor(std::uint32_t id, std::uint32_t o) {
  ++stats_.generated;
  phase_->generate(id, o);
  auto [sid, fresh] = phase_->insert_pending(id, o);
  if (!fresh) return std::nullopt;
  ++stats_.states;
  const std::uint64_t* bits = phase_->facts(sid);
  const bool goal = reaches_pending(bits) || at_current_goal(sid);  // the aim, or a step of it
  int h = goal ? 0 : h_->compute(bits);
  helpful_.push_back(h_->preferred());
  phase_h_.push_back(h);
  if (h == Heuristic::kInfinity) return std::nullopt;
  if (on_plateau_) plateau_.emplace(h, sid);
  if (!goal && h >= best_h_) return std::nullopt;
  // Better: the path joins the plan and a new phase starts here.
  std::vector<Transition> path = phase_->path(sid);
  plan_.insert(plan_.end(), path.begin(), path.end());
  note_reached(sid);
  if (goal) {
    if (advance_agenda(sid)) return SearchStatus::kSolved;
    h = h_->compute(bits);  // towards the agenda's next entry
    if (h == Heuristic::kInfinity) return fall_back();
  }
  best_h_ = h;
  stats_.best_h = h;
  all_operators_ = false;
  start_phase(*phase_, sid);
  return SearchStatus::kInProgress;
}

SearchStatus HillClimbing::step() {
  if (falling_back_) {
    SearchStatus s = fallback_->advance();
    combine_statistics(before_fallback_, fallback_->statistics());
    if (s == SearchStatus::kSolved) plan_ = fallback_->plan();
    return s;
  }
  if (!started_) {
    if (auto s = start_climb()) return *s;
  }
  if (out_of_budget()) return fall_back();
  if (!on_plateau_ && next_ >= phase_->size()) {
    if (all_operators_) return fall_back();  // stuck: no better state reachable from here
    all_operators_ = true;                   // retry the phase with every operator
    h_->compute(phase_->facts(0));
    start_phase(*phase_, 0);
  }
  const std::uint32_t id = next_state();
  ++stats_.expanded;
  for (std::uint32_t o : phase_operators(id)) {
    if (auto s = try_successor(id, o)) return *s;
  }
  return SearchStatus::kInProgress;
}

// FF's hill-climbing over the goal agenda, falling back on gbfs with h and
// landmarks, as LAMA (the agenda and the landmarks: with a grounded task).
Result<std::unique_ptr<HillClimbing>> make_climbing(const SearchSpec& spec, const SearchContext& c) {
  GroundedTask* g = c.grounded;
  auto hs = c.heuristics(spec);
  if (!hs) return hs.error();
  using Kind = BestFirstSearch::Kind;
  const bool landmarks = g != nullptr && g->goal_is_ground();
  // The landmarks, found once, for the agenda and each greedy search.
  std::unique_ptr<LandmarkCount> found;
  const std::vector<std::uint64_t> init = g != nullptr ? g->pack(c.task.initial) : std::vector<std::uint64_t>{};
  if (landmarks) {
    found = std::make_unique<LandmarkCount>(*g, c.resolve(spec.cost));
    found->set_stop(c.limits.stop);
    found->prepare(init.data());
  }
  // A greedy search with h and landmarks, from the start, with its own copies.
  auto greedy = [&](bool types) -> Result<std::unique_ptr<SearchAlgorithm>> {
    auto again = c.heuristics(spec);
    if (!again) return again.error();
    auto s = std::make_unique<BestFirstSearch>(c.task, c.space(), c.limits, Kind::kGreedy, std::move(again.value()[0]));
    s->set_cost_type(c.resolve(spec.cost));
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
  auto ehc = std::make_unique<HillClimbing>(c.task, c.space(), c.limits, std::move(hs.value()[0]), std::move(fallback));
  if (landmarks) ehc->set_agenda(landmark_agenda(*g, found->graph(), init.data()));
  return ehc;
}

SearchEntry ehc_search() {
  return {{.name = "ehc",
           .syntax = "ehc(H())",
           .description = "enforced hill-climbing over helpful operators to each entry of the goal agenda in turn "
                          "(FF), with the landmarks that must be reached before an entry's goals, falling back, when "
                          "it gets stuck, to gbfs(H(), lmcount()) with and without types=on side by side (or as "
                          "types= says)",
           .properties = {.takes_heuristic = true, .type_based_option = true}},
          [](const SearchSpec& spec, const SearchContext& c) -> Result<std::unique_ptr<SearchAlgorithm>> {
            auto ehc = make_climbing(spec, c);
            if (!ehc) return ehc.error();
            return std::unique_ptr<SearchAlgorithm>(std::move(ehc.value()));
          }};
}

}  // namespace atomplan::planner

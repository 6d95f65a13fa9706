#include "atomplan/planner.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <mutex>
#include <optional>

#include "atomese/writer.h"
#include "planner/grounding/grounded_task.h"
#include "planner/search/plan_shortening.h"
#include "planner/search/registry.h"
#include "planner/analysis/symmetry.h"
#include "planner/task/diagnose.h"
#include "planner/task/validate.h"

namespace atomplan::planner {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

PlanStatus status_of(SearchStatus s) {
  switch (s) {
    case SearchStatus::kSolved: return PlanStatus::kSolved;
    case SearchStatus::kUnsolvable: return PlanStatus::kUnsolvable;
    case SearchStatus::kTimeLimit: return PlanStatus::kTimeLimit;
    case SearchStatus::kMemoryLimit: return PlanStatus::kMemoryLimit;
    case SearchStatus::kExpansionLimit: return PlanStatus::kExpansionLimit;
    case SearchStatus::kInterrupted: return PlanStatus::kInterrupted;
    case SearchStatus::kInProgress: break;
  }
  return PlanStatus::kInternalError;
}

PlanStatus status_of(StopReason r) {
  switch (r) {
    case StopReason::kTime: return PlanStatus::kTimeLimit;
    case StopReason::kMemory: return PlanStatus::kMemoryLimit;
    default: return PlanStatus::kInterrupted;
  }
}

std::string stop_text(StopReason r) {
  switch (r) {
    case StopReason::kTime: return "the time limit";
    case StopReason::kMemory: return "the memory limit";
    case StopReason::kSignal: return "a signal";
    default: return "the caller";
  }
}

PlanResult refused(PlanStatus status, Reason::Kind kind, std::string message, std::string search = "") {
  PlanResult r;
  r.status = status;
  r.search = std::move(search);
  r.reasons.push_back({kind, std::move(message)});
  return r;
}

}  // namespace

std::string to_string(Engine e) {
  switch (e) {
    case Engine::kAuto: return "auto";
    case Engine::kLifted: return "lifted";
    case Engine::kGrounded: return "grounded";
  }
  return "?";
}

std::string to_string(Reason::Kind kind) {
  using K = Reason::Kind;
  switch (kind) {
    case K::kContradictoryFacts: return "contradictory-facts";
    case K::kStaticGoalFalse: return "static-goal-false";
    case K::kUnknownObject: return "unknown-object";
    case K::kGoalNeverAdded: return "goal-never-added";
    case K::kGoalUnreachable: return "goal-unreachable";
    case K::kSearchExhausted: return "search-exhausted";
    case K::kLimit: return "limit";
    case K::kBadRequest: return "bad-request";
    case K::kReplayFailed: return "replay-failed";
    case K::kUnsupported: return "unsupported";
  }
  return "bad-request";
}

std::string to_string(PlanStatus s) {
  switch (s) {
    case PlanStatus::kSolved: return "solved";
    case PlanStatus::kUnsolvable: return "unsolvable";
    case PlanStatus::kBadInput: return "bad input";
    case PlanStatus::kBadRequest: return "bad request";
    case PlanStatus::kTimeLimit: return "time limit";
    case PlanStatus::kMemoryLimit: return "memory limit";
    case PlanStatus::kExpansionLimit: return "expansion limit";
    case PlanStatus::kInterrupted: return "interrupted";
    case PlanStatus::kInternalError: return "internal error";
    case PlanStatus::kUnsupported: return "not supported by this search";
  }
  return "?";
}

namespace {

// One call of plan(), phase by phase: the search chosen and checked, the
// call's turn on the knowledge base, what can be told without searching,
// the grounding and the symmetries, the search, the plan's improvement and
// its replay. Each phase that ends the call returns its result.
class PlanCall {
 public:
  PlanCall(const Task& task, const PlanRequest& request) : task_(task), request_(request), start_(Clock::now()) {
    // One flag for the whole call: its deadline (every phase counts), the
    // grounding's memory, and the caller's cancel flag.
    stop_.set_deadline(request.seconds);
    stop_.follow(request.cancel);
  }

  PlanResult run() {
    if (std::optional<PlanResult> r = choose_search()) return *r;
    result_.search = search_text_;
    // The call interns atoms into the task's table (the lifted engine's
    // states, the grounding's facts, the replay): one call at a time on a
    // table, waiting within the call's limits.
    std::unique_lock<std::recursive_timed_mutex> hold(task_.kb->table().calls(), std::defer_lock);
    while (!hold.try_lock_for(std::chrono::milliseconds(2))) {
      if (stop_.requested()) return stopped("while another call planned on this task's knowledge base");
    }
    if (std::optional<PlanResult> r = what_diagnose_tells()) return *r;
    if (std::optional<PlanResult> r = ground()) return *r;
    find_symmetries();
    result_.grounding_seconds = seconds_since(start_);
    if (stop_.requested()) return stopped("before the search");
    return search();
  }

 private:
  void note(const std::string& text) const {
    if (request_.on_note) request_.on_note(text);
  }

  PlanResult stopped(const std::string& during) {
    const StopReason why_stop = stop_.reason();
    result_.status = status_of(why_stop);
    result_.reasons.push_back({Reason::Kind::kLimit, "stopped by " + stop_text(why_stop) + " " + during});
    return result_;
  }

  // The search: an alias, or the registry's syntax, parsed and checked.
  std::optional<PlanResult> choose_search() {
    // A time limit is a number of seconds, at least 0 (infinity: none).
    if (!(request_.seconds >= 0)) {
      return refused(PlanStatus::kBadRequest, Reason::Kind::kBadRequest,
                     "the time limit must be a number of seconds, at least 0 (it is " +
                         std::to_string(request_.seconds) + ")");
    }
    search_text_ = request_.search;
    if (!request_.alias.empty()) {
      Result<std::string> expanded = expand_alias(request_.alias);
      if (!expanded) return refused(PlanStatus::kBadRequest, Reason::Kind::kBadRequest, expanded.error().message);
      search_text_ = expanded.value();
    }
    Result<SearchSpec> spec = parse_search(search_text_);
    if (!spec) return refused(PlanStatus::kBadRequest, Reason::Kind::kBadRequest, spec.error().message, search_text_);
    if (Status checked = check_search(spec.value()); !checked) {
      return refused(PlanStatus::kBadRequest, Reason::Kind::kBadRequest, checked.error().message, search_text_);
    }
    spec_ = std::move(spec.value());
    info_ = find_search(spec_.algorithm)->info.properties;
    if (task_.has_costs && (!info_.takes_heuristic || spec_.cost == CostType::kOne)) {
      note("the actions have costs: " +
           (info_.takes_heuristic ? spec_.algorithm + " with cost=one" : spec_.algorithm) +
           " counts steps, not costs (--alias optimal finds a cheapest plan, --alias anytime cheaper ones over time)");
    }
    return std::nullopt;
  }

  std::optional<PlanResult> what_diagnose_tells() const {
    std::vector<Reason> why = diagnose(task_);
    if (why.empty()) return std::nullopt;
    PlanResult r;
    r.status = std::any_of(why.begin(), why.end(), is_contradiction) ? PlanStatus::kBadInput : PlanStatus::kUnsolvable;
    r.search = search_text_;
    r.reasons = std::move(why);
    return r;
  }

  // The engine: grounded where the domain allows it (and the search is not
  // one that runs the QueryLinks itself), else lifted. A heuristic search on
  // the lifted engine still grounds, for its heuristics, where it can.
  std::optional<PlanResult> ground() {
    lifted_engine_ = info_.lifted_only || request_.engine == Engine::kLifted;
    if (!lifted_engine_ || (info_.takes_heuristic && !info_.lifted_only)) {
      auto g = GroundedTask::ground(task_, GroundedTask::kDefaultMaxOperators, &stop_, request_.memory_bytes);
      if (g) {
        grounded_ = std::move(g.value());
      } else if (g.error().limit) {
        return stopped("while grounding: " + g.error().message);
      } else if (request_.engine == Engine::kGrounded) {
        return refused(PlanStatus::kBadRequest, Reason::Kind::kBadRequest,
                       "the grounded engine cannot run this domain: " + g.error().message, search_text_);
      } else if (lifted_engine_) {
        note("the heuristics have no grounded task: " + g.error().message);
      } else {
        note("using the lifted engine: " + g.error().message);
      }
    }
    // An alias whose heuristic does not take conditional effects runs what it
    // names for them (the optimal alias: h_max, admissible on them).
    if (!request_.alias.empty() && grounded_ && grounded_->has_conditional_effects()) {
      for (const AliasEntry& a : alias_registry()) {
        if (a.info.name != request_.alias || a.on_conditional_effects.empty()) continue;
        search_text_ = a.on_conditional_effects;
        spec_ = parse_search(search_text_).value();
        result_.search = search_text_;
        note("the actions have conditional effects, which the heuristic of " + a.info.search +
             " does not take: --alias " + a.info.name + " runs " + search_text_);
      }
    }
    result_.engine = grounded_ && !lifted_engine_ ? Engine::kGrounded : Engine::kLifted;
    return std::nullopt;
  }

  void find_symmetries() {
    if (!grounded_) return;
    result_.operators = grounded_->operators().size();
    result_.inapplicable_operators = grounded_->pruned_operators();
    result_.dead_end_operators = grounded_->dead_end_operators();
    result_.facts = grounded_->num_facts();
    if (!request_.symmetry) return;
    symmetries_ = ObjectSymmetries::find(task_, *grounded_, true, &stop_);
    if (stop_.requested()) note("symmetry detection stopped: none used");
    for (const auto& cls : symmetries_.classes()) result_.interchangeable.push_back(cls.size());
  }

  // The search, within what is left of the time; the lifted engine only
  // where it runs (a StateView and a matcher an action).
  PlanResult search() {
    const bool on_lifted = result_.engine == Engine::kLifted;
    std::unique_ptr<LiftedSuccessorGenerator> lifted;
    if (on_lifted) {
      lifted = std::make_unique<LiftedSuccessorGenerator>(task_);
      lifted->set_limits(&stop_, request_.memory_bytes);
    }
    SearchLimits limits{std::max(0.0, request_.seconds - seconds_since(start_)), request_.memory_bytes,
                        request_.max_expansions, &stop_};
    const SearchContext context{task_, grounded_.get(), lifted.get(), &symmetries_, limits, request_.perimeter, on_lifted};
    auto made = make_search(spec_, context);
    if (!made && !request_.alias.empty()) {
      // An alias runs a search that can: the cheapest plans stay cheapest.
      const std::string fallback = info_.optimal ? "astar(blind())" : "bfs";
      note("--alias " + request_.alias + " (" + search_text_ + ") cannot run this task: " + made.error().message +
           "; it runs " + fallback);
      search_text_ = fallback;
      result_.search = fallback;
      spec_ = parse_search(fallback).value();
      info_ = find_search(spec_.algorithm)->info.properties;
      made = make_search(spec_, context);
    }
    if (!made) return refused(PlanStatus::kUnsupported, Reason::Kind::kUnsupported, made.error().message, search_text_);
    std::unique_ptr<SearchAlgorithm> search = std::move(made.value());
    if (request_.on_plan) search->set_on_plan(request_.on_plan);
    if (request_.on_progress) search->set_progress(request_.on_progress);
    const SearchStatus status = search->run();
    result_.statistics = search->statistics();
    if (status != SearchStatus::kSolved) return no_plan(status);
    // A stop that came during the search leaves an anytime search's best plan.
    result_.best_so_far = search->ended_at_limit();
    std::vector<Transition> plan = search->plan();
    result_.found_length = plan.size();
    improve(plan);
    return replayed(std::move(plan));
  }

  PlanResult no_plan(SearchStatus status) {
    result_.status = status_of(status);
    if (status == SearchStatus::kUnsolvable) {
      if (grounded_ && !grounded_->goal_reachable()) {
        std::string facts;
        for (Handle h : grounded_->unreachable_goal()) {
          facts += (facts.empty() ? " " : ", ") + atomese::write_compact(*task_.kb, h);
        }
        result_.reasons.push_back({Reason::Kind::kGoalUnreachable,
                                   "a goal fact can never hold" + facts +
                                       ": no action sequence from the initial state makes it true, even with "
                                       "deletes ignored"});
      } else {
        result_.reasons.push_back({Reason::Kind::kSearchExhausted, "the search space is exhausted: " +
                                                                       std::to_string(result_.statistics.states) +
                                                                       " reachable states, none satisfies the goal"});
      }
    } else {
      result_.reasons.push_back({Reason::Kind::kLimit, to_string(status) + " reached after " +
                                                           std::to_string(result_.statistics.expanded) +
                                                           " expansions"});
    }
    return result_;
  }

  // A satisficing search's plan loses its loops and redundant actions, then
  // a brief bounded A* looks for a shortest one: half as long again as
  // everything so far (at least 0.5 ms, at most 1 s, within the time left).
  void improve(std::vector<Transition>& plan) {
    if (!grounded_ || !request_.improve || info_.optimal || info_.anytime || stop_.requested()) return;
    plan = shorten_plan(*grounded_, task_, plan);
    if (plan.size() < result_.found_length) {
      note("plan shortened from " + std::to_string(result_.found_length) + " to " + std::to_string(plan.size()) +
           " steps (loops and redundant actions removed)");
    }
    const double so_far = seconds_since(start_);
    const double budget = std::min({std::max(0.0005, so_far / 2), 1.0, request_.seconds - so_far});
    if (budget <= 0 || stop_.requested()) return;
    Polished p = polish_plan(*grounded_, task_, plan, budget, &symmetries_, -1, &stop_);
    const std::string what = task_.has_costs ? "cheapest" : "shortest";
    if (task_.search_cost(p.plan) < task_.search_cost(plan)) {
      note("a " + what + " plan: " + std::to_string(p.plan.size()) + " steps" +
           (task_.has_costs ? ", cost " + cost_text(task_.cost(p.plan)) : std::string()) +
           " (bounded A* with LM-cut, " + std::to_string(p.expanded) + " expansions)");
    } else if (p.optimal) {
      note("the plan is a " + what + " one (bounded A* with LM-cut found none " +
           (task_.has_costs ? "cheaper" : "shorter") + ")");
    }
    plan = std::move(p.plan);
  }

  // Right or refused: the plan is replayed through the matcher on the task
  // as it was read.
  PlanResult replayed(std::vector<Transition> plan) {
    if (ValidationReport replay = validate_transitions(task_, plan); !replay.valid) {
      result_.status = PlanStatus::kInternalError;
      result_.reasons.push_back({Reason::Kind::kReplayFailed, "the plan " + search_text_ +
                                                                  " found does not replay on the task (" +
                                                                  replay.message + ")"});
      return result_;
    }
    result_.plan = std::move(plan);
    result_.status = PlanStatus::kSolved;
    if (result_.best_so_far && request_.cancel != nullptr && request_.cancel->flagged()) {
      result_.status = PlanStatus::kInterrupted;  // the caller stopped it: the best plan so far
    }
    return result_;
  }

  const Task& task_;
  const PlanRequest& request_;
  const Clock::time_point start_;
  StopFlag stop_;
  PlanResult result_;
  std::string search_text_;
  SearchSpec spec_;
  SearchProperties info_;
  bool lifted_engine_ = false;
  std::unique_ptr<GroundedTask> grounded_;
  ObjectSymmetries symmetries_;
};

}  // namespace

PlanResult plan(const Task& task, const PlanRequest& request) { return PlanCall(task, request).run(); }

}  // namespace atomplan::planner

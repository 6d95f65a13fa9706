#include "atomplan/planner.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <mutex>

#include "planner/grounding/grounded_task.h"
#include "planner/search/plan_shortening.h"
#include "planner/search/registry.h"
#include "planner/analysis/symmetry.h"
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
  }
  return "?";
}

PlanResult plan(const Task& task, const PlanRequest& request) {
  const auto t_start = Clock::now();
  auto note = [&](const std::string& text) {
    if (request.on_note) request.on_note(text);
  };

  // The search: an alias, or the registry's syntax.
  std::string search_text = request.search;
  if (!request.alias.empty()) {
    Result<std::string> expanded = expand_alias(request.alias);
    if (!expanded) return refused(PlanStatus::kBadRequest, Reason::Kind::kBadRequest, expanded.error().message);
    search_text = expanded.value();
  }
  Result<SearchSpec> spec = parse_search(search_text);
  if (!spec) return refused(PlanStatus::kBadRequest, Reason::Kind::kBadRequest, spec.error().message, search_text);
  if (Status checked = check_search(spec.value()); !checked) {
    return refused(PlanStatus::kBadRequest, Reason::Kind::kBadRequest, checked.error().message, search_text);
  }
  const SearchProperties& info = find_search(spec->algorithm)->info.properties;

  if (task.has_costs && (!info.takes_heuristic || spec->cost == CostType::kOne)) {
    note("the actions have costs: " + (info.takes_heuristic ? spec->algorithm + " with cost=one" : spec->algorithm) +
         " counts steps, not costs (--alias optimal finds a cheapest plan, --alias anytime cheaper ones over time)");
  }

  // One flag for the whole call: its deadline (every phase counts), the
  // grounding's memory, and the caller's cancel flag.
  StopFlag stop;
  stop.set_deadline(request.seconds);
  stop.follow(request.cancel);
  PlanResult result;
  result.search = search_text;
  auto stopped = [&](std::string during) {
    const StopReason why_stop = stop.reason();
    result.status = status_of(why_stop);
    result.reasons.push_back({Reason::Kind::kLimit, "stopped by " + stop_text(why_stop) + " " + during});
    return result;
  };

  // The call interns atoms into the task's table (the lifted engine's
  // states, the grounding's facts, the replay): one call at a time on a
  // table, waiting within the call's limits.
  std::unique_lock<std::recursive_timed_mutex> hold(task.kb->table().calls(), std::defer_lock);
  while (!hold.try_lock_for(std::chrono::milliseconds(2))) {
    if (stop.requested()) return stopped("while another call planned on this task's knowledge base");
  }

  // What can be told without searching.
  std::vector<Reason> why = diagnose(task);
  if (!why.empty()) {
    PlanResult r;
    r.status = std::any_of(why.begin(), why.end(), is_contradiction) ? PlanStatus::kBadInput : PlanStatus::kUnsolvable;
    r.search = search_text;
    r.reasons = std::move(why);
    return r;
  }

  // The engine: grounded where the domain allows it (and the search is not
  // the paper's, which runs the QueryLinks), else lifted. A heuristic search
  // on the lifted engine still grounds, for its heuristics, where it can.
  const bool lifted_engine = info.lifted_only || request.engine == Engine::kLifted;
  std::unique_ptr<GroundedTask> grounded;
  if (!lifted_engine || (info.takes_heuristic && !info.lifted_only)) {
    auto g = GroundedTask::ground(task, GroundedTask::kDefaultMaxOperators, &stop, request.memory_bytes);
    if (g) {
      grounded = std::move(g.value());
    } else if (g.error().limit) {
      return stopped("while grounding: " + g.error().message);
    } else if (request.engine == Engine::kGrounded) {
      return refused(PlanStatus::kBadRequest, Reason::Kind::kBadRequest,
                     "the grounded engine cannot run this domain: " + g.error().message, search_text);
    } else if (lifted_engine) {
      note("the heuristics have no grounded task: " + g.error().message);
    } else {
      note("using the lifted engine: " + g.error().message);
    }
  }
  // An alias whose heuristic does not take conditional effects runs what it
  // names for them (the optimal alias: h_max, admissible on them).
  if (!request.alias.empty() && grounded && grounded->has_conditional_effects()) {
    for (const AliasEntry& a : alias_registry()) {
      if (a.info.name != request.alias || a.on_conditional_effects.empty()) continue;
      search_text = a.on_conditional_effects;
      spec = parse_search(search_text);
      result.search = search_text;
      note("the actions have conditional effects, which the heuristic of " + a.info.search +
           " does not take: --alias " + a.info.name + " runs " + search_text);
    }
  }
  result.engine = grounded && !lifted_engine ? Engine::kGrounded : Engine::kLifted;
  ObjectSymmetries symmetries;
  if (grounded) {
    result.operators = grounded->operators().size();
    result.inapplicable_operators = grounded->pruned_operators();
    result.dead_end_operators = grounded->dead_end_operators();
    result.facts = grounded->num_facts();
    if (request.symmetry) {
      symmetries = ObjectSymmetries::find(task, *grounded, true, &stop);
      if (stop.requested()) note("symmetry detection stopped: none used");
      for (const auto& cls : symmetries.classes()) result.interchangeable.push_back(cls.size());
    }
  }
  result.grounding_seconds = seconds_since(t_start);
  if (stop.requested()) return stopped("before the search");

  // The search, within what is left of the time.
  // The lifted engine only where it runs (a StateView and a matcher an action).
  const bool on_lifted = result.engine == Engine::kLifted;
  std::unique_ptr<LiftedSuccessorGenerator> lifted;
  if (on_lifted) lifted = std::make_unique<LiftedSuccessorGenerator>(task);
  SearchLimits limits{std::max(0.0, request.seconds - seconds_since(t_start)), request.memory_bytes,
                      request.max_expansions, &stop};
  auto made = make_search(spec.value(),
                          {task, grounded.get(), lifted.get(), &symmetries, limits, request.perimeter, on_lifted});
  if (!made) return refused(PlanStatus::kBadRequest, Reason::Kind::kBadRequest, made.error().message, search_text);
  std::unique_ptr<SearchAlgorithm> search = std::move(made.value());
  if (request.on_plan) search->set_on_plan(request.on_plan);
  if (request.on_progress) search->set_progress(request.on_progress);
  const SearchStatus status = search->run();
  result.statistics = search->statistics();
  if (status != SearchStatus::kSolved) {
    result.status = status_of(status);
    if (status == SearchStatus::kUnsolvable) {
      if (grounded && !grounded->goal_reachable()) {
        result.reasons.push_back({Reason::Kind::kGoalUnreachable,
                                  "a goal fact can never hold: no action sequence from the initial state makes it "
                                  "true, even with deletes ignored"});
      } else {
        result.reasons.push_back({Reason::Kind::kSearchExhausted, "the search space is exhausted: " +
                                                                      std::to_string(result.statistics.states) +
                                                                      " reachable states, none satisfies the goal"});
      }
    } else {
      result.reasons.push_back({Reason::Kind::kLimit, to_string(status) + " reached after " +
                                                          std::to_string(result.statistics.expanded) + " expansions"});
    }
    return result;
  }
  // A stop that came during the search leaves an anytime search's best plan.
  result.best_so_far = search->ended_at_limit();
  std::vector<Transition> plan = search->plan();
  result.found_length = plan.size();

  // A satisficing search's plan loses its loops and redundant actions, then
  // a brief bounded A* looks for a shortest one: half as long again as
  // everything so far (at least 0.5 ms, at most 1 s, within the time left).
  if (grounded && request.improve && !info.optimal && !info.anytime && !stop.requested()) {
    plan = shorten_plan(*grounded, task, plan);
    if (plan.size() < result.found_length) {
      note("plan shortened from " + std::to_string(result.found_length) + " to " + std::to_string(plan.size()) +
           " steps (loops and redundant actions removed)");
    }
    const double so_far = seconds_since(t_start);
    const double budget = std::min({std::max(0.0005, so_far / 2), 1.0, request.seconds - so_far});
    if (budget > 0 && !stop.requested()) {
      Polished p = polish_plan(*grounded, task, plan, budget, &symmetries, -1, &stop);
      const std::string what = task.has_costs ? "cheapest" : "shortest";
      if (task.search_cost(p.plan) < task.search_cost(plan)) {
        note("a " + what + " plan: " + std::to_string(p.plan.size()) + " steps" +
             (task.has_costs ? ", cost " + cost_text(task.cost(p.plan)) : std::string()) + " (bounded A* with LM-cut, " +
             std::to_string(p.expanded) + " expansions)");
      } else if (p.optimal) {
        note("the plan is a " + what + " one (bounded A* with LM-cut found none " +
             (task.has_costs ? "cheaper" : "shorter") + ")");
      }
      plan = std::move(p.plan);
    }
  }
  // Right or refused: the plan is replayed through the matcher on the task
  // as it was read.
  if (ValidationReport replay = validate_transitions(task, plan); !replay.valid) {
    result.status = PlanStatus::kInternalError;
    result.reasons.push_back({Reason::Kind::kReplayFailed, "the plan " + search_text +
                                                               " found does not replay on the task (" +
                                                               replay.message + ")"});
    return result;
  }
  result.plan = std::move(plan);
  result.status = PlanStatus::kSolved;
  if (result.best_so_far && request.cancel != nullptr && request.cancel->flagged()) {
    result.status = PlanStatus::kInterrupted;  // the caller stopped it: the best plan so far
  }
  return result;
}

}  // namespace atomplan::planner

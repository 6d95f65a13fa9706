// `atomplan plan` and `atomplan validate`.
#include <chrono>
#include <cmath>
#include <csignal>
#include <fstream>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "atomese/reader.h"
#include "atomese/writer.h"
#include "atomplan/planner.h"
#include "cli/commands.h"
#include "facts/fact.h"
#include "pddl/pddl.h"
#include "planner/task/causal_links.h"
#include "planner/task/task.h"
#include "planner/task/validate.h"
#ifdef ATOMPLAN_HAVE_PERSIST
#include "persist/lessons.h"
#include "persist/store.h"
#endif

namespace atomplan::cli {

namespace {
// Whether the search that ran (`text`, its syntax) counts iterations as its
// expansions (the paper's).
bool counts_iterations(const std::string& text) {
  const std::string name = text.substr(0, text.find('('));
  for (const planner::SearchInfo& i : planner::list_searches()) {
    if (i.name == name) return i.properties.counts_iterations;
  }
  return false;
}
}  // namespace


namespace {

// SIGINT and SIGTERM request a stop of the planning call under way: the
// search ends within milliseconds, and the best plan it has is printed.
StopFlag* g_signal_stop = nullptr;
extern "C" void on_stop_signal(int) {
  if (g_signal_stop != nullptr) g_signal_stop->request(StopReason::kSignal);
}
struct SignalStop {
  explicit SignalStop(StopFlag& flag) {
    g_signal_stop = &flag;
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int);
    sigaction(SIGTERM, &sa, &old_term);
  }
  ~SignalStop() {
    sigaction(SIGINT, &old_int, nullptr);
    sigaction(SIGTERM, &old_term, nullptr);
    g_signal_stop = nullptr;
  }
  struct sigaction old_int {
  }, old_term{};
};

}  // namespace

// A plan step: the paper's format for Atomese tasks, FF's for PDDL ones.
std::string step_line(const planner::Task& task, const planner::Transition& t, bool pddl_style) {
  const planner::Action& a = task.actions[static_cast<std::size_t>(t.action)];
  if (!pddl_style) return task.step_text(a, t.values);
  std::string s = "(" + a.name;
  for (atomspace::Handle h : task.step_args(a, t.values)) s += " " + std::string(task.kb->name(h));
  return s + ")";
}

namespace {

// The planning request the options describe; SIGINT and SIGTERM (through
// `cancel`) end it with the best plan so far.
planner::PlanRequest request_of(const PlanOptions& o, const StopFlag& cancel) {
  planner::PlanRequest request;
  request.search = o.search;
  request.alias = o.alias;
  request.engine = o.engine == "lifted"     ? planner::Engine::kLifted
                   : o.engine == "grounded" ? planner::Engine::kGrounded
                                            : planner::Engine::kAuto;
  request.symmetry = !o.no_symmetry;
  request.perimeter = o.perimeter == "auto" ? planner::kAutoPerimeter : std::stoi(o.perimeter);  // checked: 0-64
  request.seconds = o.time_limit;
  request.memory_bytes = static_cast<std::size_t>(o.memory_limit_mb * 1024 * 1024);
  request.max_expansions = o.max_expansions;
  request.cancel = &cancel;
  if (!o.quiet) {
    request.on_note = [](const std::string& text) { std::cerr << text << "\n"; };
    request.on_plan = [](const std::vector<planner::Transition>& plan, const planner::SearchStatistics& s) {
      std::cerr << "[" << s.seconds << " s] a plan of " << plan.size() << " steps (expanded " << s.expanded << ")\n";
    };
    request.on_progress = [](const planner::SearchStatistics& s) {
      std::cerr << "[" << s.seconds << " s] expanded " << s.expanded << ", generated " << s.generated << ", states "
                << s.states;
      if (s.best_h >= 0) std::cerr << ", best h " << s.best_h;
      std::cerr << ", memory " << s.peak_bytes / (1024 * 1024) << " MB\n";
    };
  }
  return request;
}

// The plan: with a knowledge base, a plan remembered for this task (by this
// robot or another) answers if it replays on the task as it is now; `memory`
// then says whose it was. Null when the knowledge base cannot be opened.
std::optional<planner::PlanResult> plan_with_memory(const planner::Task& task, const planner::PlanRequest& request,
                                                    const PlanOptions& o, nlohmann::json& memory) {
  StorePtr own_store;
  persist::Store* store = o.store;
  if (store == nullptr && !o.kb.url.empty()) {
    own_store = open_kb(o.kb);
    if (!own_store) return std::nullopt;
    store = own_store.get();
  }
#ifdef ATOMPLAN_HAVE_PERSIST
  std::optional<persist::Lessons::Recalled> recalled;
  std::optional<persist::Lessons> lessons;
  if (store != nullptr) lessons.emplace(*store, o.kb.agent_name());
  planner::PlanResult r =
      lessons ? persist::plan_with_lessons(*lessons, task, request, &recalled) : planner::plan(task, request);
  if (recalled) {
    memory = {{"age_seconds", recalled->age_seconds}, {"learnt_by", recalled->learnt_by}, {"uses", recalled->uses}};
    if (o.memory_note) {
      std::cout << "From memory: a plan learnt " << static_cast<long long>(recalled->age_seconds) << " s ago by "
                << recalled->learnt_by << ", checked on what I know now.\n";
    } else if (!o.quiet) {
      std::cerr << "from memory: a plan learnt " << static_cast<long long>(recalled->age_seconds) << " s ago by "
                << recalled->learnt_by << " (reused " << recalled->uses
                << " times before), replayed on this task: it reaches the goal\n";
    }
  }
  return r;
#else
  (void)memory;
  return planner::plan(task, request);
#endif
}

// The statistics line on stderr, once a search ran.
void print_statistics(const planner::PlanResult& r, double load_ms) {
  const planner::SearchStatistics& st = r.statistics;
  const bool searched = st.expanded > 0 || st.generated > 0 || r.solved();
  if (!searched) return;
  {  // one write (std::cerr writes every piece at once)
    std::ostringstream line;
    line << "search " << r.search << " (" << planner::to_string(r.engine);
    if (r.engine == planner::Engine::kGrounded) {
      line << ", " << r.operators << " operators";
      if (r.inapplicable_operators + r.dead_end_operators > 0) {
        line << " (dropped: " << r.inapplicable_operators << " never applicable, " << r.dead_end_operators
             << " leading to dead ends)";
      }
      line << ", " << r.facts << " facts";
    }
    for (std::size_t n : r.interchangeable) line << ", " << n << " interchangeable objects";
    if (st.perimeter > 0) line << ", perimeter " << st.perimeter << " (" << st.perimeter_states << " partial states)";
    line << "): " << planner::to_string(r.status) << "; "
         << (counts_iterations(r.search) ? "iterations (expanded) " : "expanded ") << st.expanded << ", generated "
         << st.generated << ", states " << st.states;
    if (st.evaluated > 0) line << ", evaluated " << st.evaluated;
    line << ", " << st.seconds * 1000 << " ms, peak " << st.peak_bytes / 1024 << " KB (load " << load_ms
         << " ms, grounding " << r.grounding_seconds * 1000 << " ms)\n";
    std::cerr << line.str();
  }
}

// The plan as JSON (`--json`).
nlohmann::json plan_json(const planner::Task& task, const planner::PlanResult& r, const nlohmann::json& memory,
                         bool explain) {
  const planner::SearchStatistics& st = r.statistics;
  nlohmann::json steps = nlohmann::json::array();
  const std::vector<std::string> why = explain ? planner::why_steps(task, r.plan) : std::vector<std::string>{};
  for (std::size_t i = 0; i < r.plan.size(); ++i) {
    const planner::Transition& t = r.plan[i];
    steps.push_back({{"action", planner::action_name(task, t)}, {"args", planner::step_arguments(task, t)}});
    if (explain) steps.back()["why"] = why[i];
  }
  const double cost = task.cost(r.plan);
  nlohmann::json j{
      {"solved", true},
      {"plan", steps},
      {"length", r.plan.size()},
      {"cost",
       cost == std::floor(cost) && cost < 1e15 ? nlohmann::json(static_cast<long long>(cost)) : nlohmann::json(cost)},
      {"expanded", st.expanded},
      {"generated", st.generated},
      {"states", st.states},
      {"evaluated", st.evaluated},
      {"seconds", st.seconds},
      {"grounding_seconds", r.grounding_seconds},
      {"peak_bytes", st.peak_bytes},
      {"search", r.search},
      {"engine", planner::to_string(r.engine)},
      {"operators", r.operators},
      {"dropped_operators", {{"never_applicable", r.inapplicable_operators}, {"dead_ends", r.dead_end_operators}}},
      {"facts", r.facts},
      {"interchangeable", r.interchangeable},
      {"perimeter", st.perimeter},
      {"perimeter_states", st.perimeter_states},
      {"found_length", r.found_length}};
  if (!memory.is_null()) j["from_memory"] = memory;
  // The best plan so far, not necessarily the search's last word.
  if (r.status == planner::PlanStatus::kInterrupted) j["interrupted"] = true;
  return j;
}

// No plan: why, on stderr (and as JSON), and the exit code.
int no_plan(const planner::PlanResult& r, const PlanOptions& o) {
  std::vector<std::string> reasons;
  for (const planner::Reason& why : r.reasons) reasons.push_back(why.message);
  if (o.json) {
    nlohmann::json j{{"solved", false},
                     {"status", planner::to_string(r.status)},
                     {"reasons", reasons},
                     {"plan", nlohmann::json::array()},
                     {"expanded", r.statistics.expanded},
                     {"generated", r.statistics.generated},
                     {"seconds", r.statistics.seconds}};
    std::cout << j.dump() << "\n";
  }
  std::cerr << "atomplan: no plan: " << planner::to_string(r.status) << "\n";
  for (const std::string& why : reasons) std::cerr << "  " << why << "\n";
  return exit_code(r.status);
}

}  // namespace

int plan_task(const planner::Task& task, const PlanOptions& o, bool pddl_style, double load_ms) {
  StopFlag cancel;
  SignalStop signals(cancel);
  const planner::PlanRequest request = request_of(o, cancel);
  nlohmann::json memory;
  std::optional<planner::PlanResult> planned = plan_with_memory(task, request, o, memory);
  if (!planned) return kExitBadInput;
  const planner::PlanResult& r = *planned;
  if (o.outcome != nullptr) {
    *o.outcome = PlanOutcome{};
    o.outcome->solved = r.solved();
    for (const planner::Reason& why : r.reasons) o.outcome->reasons.push_back(why.message);
    for (const planner::Transition& t : r.plan) {
      const planner::Action& a = task.actions[static_cast<std::size_t>(t.action)];
      std::vector<std::string> args;
      for (atomspace::Handle h : task.step_args(a, t.values)) args.emplace_back(task.kb->name(h));
      o.outcome->steps.emplace_back(a.name, std::move(args));
    }
    o.outcome->plan = r.plan;
    if (r.solved()) o.outcome->why = planner::why_steps(task, r.plan, o.first_step);
  }
  if (!o.quiet) print_statistics(r, load_ms);
  if (r.status == planner::PlanStatus::kBadRequest || r.status == planner::PlanStatus::kUnsupported) {
    for (const planner::Reason& why : r.reasons) std::cerr << "atomplan: " << why.message << "\n";
    return exit_code(r.status);
  }
  if (r.status == planner::PlanStatus::kInternalError) {
    for (const planner::Reason& why : r.reasons) {
      std::cerr << "atomplan: internal error: " << why.message << "; it is not printed\n";
    }
    return kExitInternal;
  }
  if (r.plan.empty() && !r.solved()) return no_plan(r, o);
  std::string text;
  for (const planner::Transition& t : r.plan) text += step_line(task, t, pddl_style) + "\n";
  // With action costs, the plan's cost closes it, as Fast Downward writes it.
  if (task.has_costs) text += "; cost = " + planner::cost_text(task.cost(r.plan)) + " (general cost)\n";
  if (o.json) {
    std::cout << plan_json(task, r, memory, o.explain).dump() << "\n";
  } else if (o.english) {
    // Numbered, in English, each beside its Atomese (the plan file keeps the Atomese alone).
    const auto fixed = facts::fixed_objects_in(*task.kb);
    for (std::size_t i = 0; i < r.plan.size(); ++i) {
      const planner::Action& a = task.actions[static_cast<std::size_t>(r.plan[i].action)];
      std::vector<std::string> args;
      for (atomspace::Handle h : task.step_args(a, r.plan[i].values)) args.emplace_back(task.kb->name(h));
      std::cout << o.first_step + i << ". " << facts::step_sentence(a.name, args, fixed) << "   "
                << step_line(task, r.plan[i], pddl_style) << "\n";
    }
    if (task.has_costs) std::cout << "; cost = " << planner::cost_text(task.cost(r.plan)) << " (general cost)\n";
  } else {
    std::cout << text;
  }
  if (o.explain && !o.json) {
    const std::vector<std::string> why = planner::why_steps(task, r.plan);
    for (std::size_t i = 0; i < r.plan.size(); ++i) {
      std::cout << "; why " << i + 1 << ", " << planner::step_words(task, r.plan[i]) << ": " << why[i] << "\n";
    }
  }
  if (!o.plan_file.empty()) {
    std::ofstream out(o.plan_file);
    out << text;
    if (!out) {
      std::cerr << "atomplan: cannot write " << o.plan_file << "\n";
      return kExitBadInput;
    }
  }
  if (r.status == planner::PlanStatus::kInterrupted) {
    std::cerr << "atomplan: interrupted: the best plan found so far (" << r.plan.size() << " steps) is printed\n";
  }
  return exit_code(r.status);
}

int run_plan(const PlanOptions& o, const Components& components) {
  using Clock = std::chrono::steady_clock;
  const auto t_load = Clock::now();
  Result<std::shared_ptr<planner::Task>> loaded = Error{""};
  if (!o.facts.empty() || !o.goal.empty()) {
    if (!o.problem.empty()) {
      std::cerr << "atomplan: give a PROBLEM file or --facts and --goal, not both\n";
      return kExitBadInput;
    }
    if (o.facts.empty() || o.goal.empty()) {
      std::cerr << "atomplan: English problems need both --facts and --goal\n";
      return kExitBadInput;
    }
    if (components.english_task == nullptr) {
      std::cerr << "atomplan: English problems need the English component, which is not available";
      if (!components.missing_why.empty()) std::cerr << ": " << components.missing_why;
      std::cerr << " (built with ATOMPLAN_WITH_LANGUAGE=ON?)\n";
      return kExitBadInput;
    }
    int code = kExitOk;
    loaded = components.english_task(o.domain, o.facts, o.goal, code);
    if (!loaded) return code;
  } else {
    if (o.problem.empty()) {
      std::cerr << "atomplan: plan needs a PROBLEM file (or --facts and --goal); see plan --help\n";
      return kExitBadInput;
    }
    // Reading holds the time limit too (PDDL's quantifiers may expand for long).
    StopFlag reading;
    reading.set_deadline(o.time_limit);
    loaded = planner::read_task(o.domain, o.problem, &reading);
    if (!loaded) {
      std::cerr << "atomplan: " << loaded.error().to_string() << "\n";
      return loaded.error().limit ? kExitLimit : kExitBadInput;
    }
  }
  const double load_ms = std::chrono::duration<double, std::milli>(Clock::now() - t_load).count();
  return plan_task(*loaded.value(), o, pddl::is_pddl_file(o.domain), load_ms);
}

int run_validate(const ValidateOptions& o) {
  auto loaded = planner::read_task(o.domain, o.problem);
  if (!loaded) {
    std::cerr << "atomplan: " << loaded.error().to_string() << "\n";
    return kExitBadInput;
  }
  planner::Task& task = *loaded.value();
  Result<std::string> text = atomese::read_file(o.plan);
  if (!text) {
    std::cerr << "atomplan: " << text.error().to_string() << "\n";
    return kExitBadInput;
  }
  auto plan = planner::parse_plan(task, text.value(), o.plan);
  if (!plan) {
    std::cerr << "atomplan: " << plan.error().to_string() << "\n";
    return kExitBadInput;
  }
  planner::ValidationReport r = planner::validate_plan(task, plan.value());
  (r.valid ? std::cout : std::cerr) << (r.valid ? "valid: " : "invalid: ") << r.message << "\n";
  return r.valid ? kExitOk : kExitInvalidPlan;
}

}  // namespace atomplan::cli

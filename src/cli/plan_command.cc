// `atomplan plan` and `atomplan validate`.
#include <chrono>
#include <csignal>
#include <fstream>
#include <limits>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "atomese/reader.h"
#include "atomese/writer.h"
#include "cli/commands.h"
#include "pddl/pddl.h"
#include "planner/heuristics.h"
#include "planner/search.h"
#include "planner/plan_shortening.h"
#include "planner/search_factory.h"
#include "planner/successors.h"
#include "planner/symmetry.h"
#include "planner/task.h"
#include "planner/validate.h"

namespace atomplan::cli {

CLI::App* add_plan_command(CLI::App& app, PlanOptions& o) {
  CLI::App* c = app.add_subcommand("plan", "Find a plan: the shortest sequence of actions from the facts to the goal");
  c->add_option("domain", o.domain,
                "Atomese domain (.scm): actions as (DefineLink (DefinedSchemaNode ...) (QueryLink ...)); or a PDDL "
                "domain (.pddl)")
      ->required()
      ->check(CLI::ExistingFile);
  c->add_option("problem", o.problem,
                "Atomese problem: facts, and (DefineLink (DefinedPredicateNode \"goal\") ...); or a PDDL problem")
      ->check(CLI::ExistingFile);
  c->add_option("--facts", o.facts, "The facts in English instead of a PROBLEM file: a text file (- for stdin)");
  c->add_option("--goal", o.goal, "The goal in English: a text file, or the sentences themselves");
  c->add_option("--search", o.search, "The search: bfs (default), paper, or ALGORITHM(H()); listed below")
      ->capture_default_str();
  std::vector<std::string> aliases;
  for (const auto& a : planner::search_aliases()) aliases.push_back(a.name);
  c->add_option("--alias", o.alias, "A named configuration, listed below; overrides --search")
      ->check(CLI::IsMember(aliases));
  c->add_option("--engine", o.engine,
                "Successor generation for bfs: lifted (the matcher runs the QueryLinks on each state), grounded "
                "(operators ground once, packed states), auto (grounded where the domain allows it)")
      ->check(CLI::IsMember({"auto", "lifted", "grounded"}))
      ->capture_default_str();
  c->add_flag("--no-symmetry", o.no_symmetry,
              "Grounded bfs: do not merge states that differ only by interchangeable objects (e.g. empty bins)");
  c->add_option("--perimeter", o.perimeter,
                "Grounded bfs: test new states against partial states found by regressing the goal (perimeter "
                "search; the same shortest plans): auto grows it a level whenever its deepest level is smaller "
                "than the layer of states about to be expanded (bidirectional search); K: K levels from the start; "
                "0: the goal alone, a plain breadth-first search")
      ->check(CLI::IsMember({"auto"}) | CLI::Range(0, 64))
      ->capture_default_str();
  c->add_flag("--json", o.json, "Print one JSON object: solved, plan, length, expanded, generated, seconds");
  c->add_option("--plan-file", o.plan_file, "Also write the plan to this file");
  c->add_option("--time-limit", o.time_limit,
                "Seconds the whole call may take (loading aside): grounding, symmetries, search, shortening")
      ->check(finite_range(0.001, 1e6))
      ->capture_default_str();
  c->add_option("--memory-limit", o.memory_limit_mb, "Megabytes of memory grounding and search may use")
      ->check(finite_range(1, 1e7))
      ->capture_default_str();
  c->add_option("--max-expansions", o.max_expansions, "Expansions before the search gives up (-1: no limit)")
      ->check(CLI::Range(-1LL, std::numeric_limits<long long>::max()))
      ->capture_default_str();
  c->add_flag("-q,--quiet", o.quiet, "No statistics or progress on stderr");
  // Written only when help is asked for (the registries' listing is long).
  c->footer([] {
    return planner::search_help() +
           "\nExit codes: 0 plan found, 2 bad input (incl. contradictory facts), 3 proven unsolvable, "
           "4 a limit was reached without a plan, 70 internal error (a plan found did not replay).";
  });
  return c;
}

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
  struct sigaction old_int {}, old_term {};
};

int exit_code(planner::SearchStatus s) {
  switch (s) {
    case planner::SearchStatus::kSolved: return kExitOk;
    case planner::SearchStatus::kUnsolvable: return kExitUnsolvable;
    default: return kExitLimit;
  }
}

}  // namespace

// Atomese or PDDL, by the files' extension.
Result<std::shared_ptr<planner::Task>> load_any_task(const std::string& domain, const std::string& problem) {
  if (!pddl::is_pddl_file(domain) && !pddl::is_pddl_file(problem)) return planner::load_task({domain, problem});
  auto kb = std::make_shared<atomspace::AtomSpace>();
  auto top = pddl::translate(*kb, domain, problem);
  if (!top) return top.error();
  return planner::make_task(std::move(kb), top.value());
}

// A plan step: the paper's format for Atomese tasks, FF's for PDDL ones.
std::string step_line(const planner::Task& task, const planner::Transition& t, bool pddl_style) {
  const planner::Action& a = task.actions[static_cast<std::size_t>(t.action)];
  if (!pddl_style) return task.step_text(a, t.values);
  std::string s = "(" + a.name;
  for (atomspace::Handle h : task.step_args(a, t.values)) s += " " + std::string(task.kb->name(h));
  return s + ")";
}

int plan_task(const planner::Task& task, const PlanOptions& o, bool pddl_style, double load_ms) {
  // The search: a registered configuration, or an alias for one.
  std::string search_text = o.search;
  if (!o.alias.empty()) {
    auto expanded = planner::expand_alias(o.alias);
    if (!expanded) {
      std::cerr << "atomplan: " << expanded.error().message << "\n";
      return kExitBadInput;
    }
    search_text = expanded.value();
  }
  auto spec = planner::parse_search(search_text);
  if (!spec) {
    std::cerr << "atomplan: " << spec.error().message << "\n";
    return kExitBadInput;
  }
  const std::string& search_name = spec->algorithm;
  using Clock = std::chrono::steady_clock;
  auto ms_since = [](Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); };
  std::vector<std::string> why = planner::diagnose(task);
  bool contradiction = false;
  for (const std::string& w : why) contradiction = contradiction || w.rfind("contradictory", 0) == 0;
  auto report_no_plan = [&](const std::string& status, const std::vector<std::string>& reasons,
                            const planner::SearchStatistics& st) {
    if (o.json) {
      nlohmann::json j{{"solved", false},   {"status", status},         {"reasons", reasons},
                       {"plan", nlohmann::json::array()}, {"expanded", st.expanded}, {"generated", st.generated},
                       {"seconds", st.seconds}};
      std::cout << j.dump() << "\n";
    }
    std::cerr << "atomplan: no plan: " << status << "\n";
    for (const std::string& r : reasons) std::cerr << "  " << r << "\n";
  };
  if (!why.empty()) {
    report_no_plan(contradiction ? "bad input" : "unsolvable", why, {});
    return contradiction ? kExitBadInput : kExitUnsolvable;
  }

  // One stop flag for the whole call: the deadline (every phase counts),
  // SIGINT/SIGTERM, the grounding's memory.
  const auto t_start = Clock::now();
  StopFlag stop;
  SignalStop signals(stop);
  stop.set_deadline(o.time_limit);
  const auto memory_bytes = static_cast<std::size_t>(o.memory_limit_mb * 1024 * 1024);
  planner::SearchLimits limits{o.time_limit, memory_bytes, o.max_expansions, &stop};
  auto remaining = [&] { return o.time_limit - std::chrono::duration<double>(Clock::now() - t_start).count(); };
  const auto t_ground = Clock::now();
  planner::LiftedSuccessorGenerator gen(task);
  std::unique_ptr<planner::GroundedTask> grounded;
  std::string engine = "lifted";
  const bool heuristic_search = !spec->heuristics.empty();
  if (heuristic_search && o.engine == "lifted") {
    std::cerr << "atomplan: " << search_name << " runs on the grounded engine only\n";
    return kExitBadInput;
  }
  if (search_name != "paper" && o.engine != "lifted") {
    auto g = planner::GroundedTask::ground(task, planner::GroundedTask::kDefaultMaxOperators, &stop, memory_bytes);
    if (g) {
      grounded = std::move(g.value());
      engine = "grounded";
    } else if (g.error().limit) {
      const StopReason reason = stop.reason();
      report_no_plan(reason == StopReason::kSignal ? "interrupted" : reason == StopReason::kTime ? "time limit" : "memory limit",
                     {g.error().message}, {});
      return kExitLimit;
    } else if (o.engine == "grounded" || heuristic_search) {
      std::cerr << "atomplan: the grounded engine cannot run this domain: " << g.error().message << "\n";
      return kExitBadInput;
    } else if (!o.quiet) {
      std::cerr << "atomplan: using the lifted engine: " << g.error().message << "\n";
    }
  }
  planner::ObjectSymmetries symmetries;
  if (grounded && !o.no_symmetry) {
    symmetries = planner::ObjectSymmetries::find(task, *grounded, true, &stop);
    if (stop.requested() && !o.quiet) std::cerr << "atomplan: symmetry detection stopped: none used\n";
  }
  const int perimeter = o.perimeter == "auto" ? planner::GroundedBreadthFirstSearch::kAutoPerimeter
                                              : std::stoi(o.perimeter);  // checked: 0-64
  auto made = planner::make_search(spec.value(), {task, grounded.get(), gen, &symmetries, limits, perimeter});
  if (!made) {
    std::cerr << "atomplan: " << made.error().message << "\n";
    return kExitBadInput;
  }
  std::unique_ptr<planner::SearchAlgorithm> search = std::move(made.value());
  if (auto* anytime = dynamic_cast<planner::AnytimeSearch*>(search.get()); anytime && !o.quiet) {
    anytime->set_on_plan([](const std::vector<planner::Transition>& plan, const planner::SearchStatistics& s) {
      std::cerr << "[" << s.seconds << " s] a plan of " << plan.size() << " steps (expanded " << s.expanded << ")\n";
    });
  }
  if (!o.quiet) {
    search->set_progress([](const planner::SearchStatistics& s) {
      std::cerr << "[" << s.seconds << " s] expanded " << s.expanded << ", generated " << s.generated << ", states "
                << s.states;
      if (s.best_h >= 0) std::cerr << ", best h " << s.best_h;
      std::cerr << ", memory " << s.peak_bytes / (1024 * 1024) << " MB\n";
    });
  }
  const double ground_ms = ms_since(t_ground);
  planner::SearchStatus status = search->run();
  // A signal ends the call with exit 4 whatever the search had: its best
  // plan, if any, is still replayed, printed and written.
  const bool interrupted = stop.reason() == StopReason::kSignal;
  const planner::SearchStatistics& st = search->statistics();
  if (!o.quiet) {  // one write (std::cerr writes every piece at once)
    std::ostringstream line;
    line << "search " << search_text << " (" << engine;
    if (grounded) line << ", " << grounded->operators().size() << " operators, " << grounded->num_facts() << " facts";
    for (const auto& cls : symmetries.classes()) line << ", " << cls.size() << " interchangeable objects";
    if (st.perimeter > 0) line << ", perimeter " << st.perimeter << " (" << st.perimeter_states << " partial states)";
    line << "): " << planner::to_string(status) << "; " << (search_name == "paper" ? "iterations (expanded) " : "expanded ")
         << st.expanded << ", generated " << st.generated << ", states " << st.states;
    if (st.evaluated > 0) line << ", evaluated " << st.evaluated;
    line << ", " << st.seconds * 1000
         << " ms, peak " << st.peak_bytes / 1024 << " KB (load " << load_ms << " ms, grounding " << ground_ms
         << " ms)\n";
    std::cerr << line.str();
  }
  if (status != planner::SearchStatus::kSolved) {
    std::string reason = status == planner::SearchStatus::kUnsolvable
                             ? (grounded && !grounded->goal_reachable()
                                    ? std::string("a goal fact can never hold: no action sequence from the initial "
                                                  "state makes it true, even with deletes ignored")
                                    : "the search space is exhausted: " + std::to_string(st.states) +
                                          " reachable states, none satisfies the goal")
                             : status == planner::SearchStatus::kInterrupted
                                   ? "interrupted by a signal after " + std::to_string(st.expanded) + " expansions"
                                   : planner::to_string(status) + " reached after " + std::to_string(st.expanded) +
                                         " expansions";
    report_no_plan(planner::to_string(status), {reason}, st);
    return exit_code(status);
  }
  // A satisficing search's plan loses its loops and redundant actions.
  std::vector<planner::Transition> plan = search->plan();
  if (grounded && (search_name == "gbfs" || search_name == "ehc") && !stop.requested()) {
    plan = planner::shorten_plan(*grounded, task, plan);
    if (!o.quiet && plan.size() < search->plan().size()) {
      std::cerr << "plan shortened from " << search->plan().size() << " to " << plan.size()
                << " steps (loops and redundant actions removed)\n";
    }
    // Then a brief bounded A* for a shortest plan: half as long again as
    // everything so far (at least 0.5 ms, at most 1 s, within the time limit).
    const double so_far = (load_ms + ground_ms) / 1000 + st.seconds;
    const double budget = std::min({std::max(0.0005, so_far / 2), 1.0, remaining()});
    if (budget > 0) {
      planner::Polished p = planner::polish_plan(*grounded, task, plan, budget, &symmetries);
      if (!o.quiet) {
        if (p.plan.size() < plan.size()) {
          std::cerr << "a shortest plan: " << p.plan.size() << " steps (bounded A* with LM-cut, " << p.expanded
                    << " expansions)\n";
        } else if (p.optimal) {
          std::cerr << "the plan is a shortest one (bounded A* with LM-cut found none shorter)\n";
        }
      }
      plan = std::move(p.plan);
    }
  }
  // Right or refused: the plan is replayed through the matcher on the task as
  // it was read before anything of it is printed or written.
  if (planner::ValidationReport replay = planner::validate_transitions(task, plan); !replay.valid) {
    std::cerr << "atomplan: internal error: the plan " << search_text << " found does not replay on the task ("
              << replay.message << "); it is not printed\n";
    return kExitInternal;
  }
  std::string text;
  nlohmann::json steps = nlohmann::json::array();
  for (const planner::Transition& t : plan) {
    const planner::Action& a = task.actions[static_cast<std::size_t>(t.action)];
    text += step_line(task, t, pddl_style) + "\n";
    nlohmann::json args = nlohmann::json::array();
    for (atomspace::Handle h : task.step_args(a, t.values)) args.push_back(std::string(task.kb->name(h)));
    steps.push_back({{"action", a.name}, {"args", args}});
  }
  if (o.json) {
    nlohmann::json j{{"solved", true},
                     {"plan", steps},
                     {"length", plan.size()},
                     {"expanded", st.expanded},
                     {"generated", st.generated},
                     {"seconds", st.seconds},
                     {"search", search_text},
                     {"engine", engine}};
    if (interrupted) j["interrupted"] = true;  // the best plan so far, not necessarily the search's last word
    std::cout << j.dump() << "\n";
  } else {
    std::cout << text;
  }
  if (!o.plan_file.empty()) {
    std::ofstream out(o.plan_file);
    out << text;
    if (!out) {
      std::cerr << "atomplan: cannot write " << o.plan_file << "\n";
      return kExitBadInput;
    }
  }
  if (interrupted) {
    std::cerr << "atomplan: interrupted: the best plan found so far (" << plan.size() << " steps) is printed\n";
    return kExitLimit;
  }
  return kExitOk;
}

int run_plan(const PlanOptions& o, const Extras* extras) {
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
    if (!extras) {
      std::cerr << "atomplan: English problems need atomplan-extras (installed beside atomplan)\n";
      return kExitBadInput;
    }
    int code = kExitOk;
    loaded = extras->english_task(o.domain, o.facts, o.goal, code);
    if (!loaded) return code;
  } else {
    if (o.problem.empty()) {
      std::cerr << "atomplan: plan needs a PROBLEM file (or --facts and --goal); see plan --help\n";
      return kExitBadInput;
    }
    loaded = load_any_task(o.domain, o.problem);
    if (!loaded) {
      std::cerr << "atomplan: " << loaded.error().to_string() << "\n";
      return kExitBadInput;
    }
  }
  const double load_ms = std::chrono::duration<double, std::milli>(Clock::now() - t_load).count();
  return plan_task(*loaded.value(), o, pddl::is_pddl_file(o.domain), load_ms);
}

CLI::App* add_validate_command(CLI::App& app, ValidateOptions& o) {
  CLI::App* c = app.add_subcommand("validate", "Replay a plan through the matcher and say whether it reaches the goal");
  c->add_option("domain", o.domain, "Atomese domain")->required()->check(CLI::ExistingFile);
  c->add_option("problem", o.problem, "Atomese problem")->required()->check(CLI::ExistingFile);
  c->add_option("plan", o.plan, "The plan, a step a line: (stack (ConceptNode \"a\") (ConceptNode \"b\"))")
      ->required()
      ->check(CLI::ExistingFile);
  c->footer("Exit codes: 0 the plan is valid, 2 bad input, 5 the plan fails (the message says where).");
  return c;
}

int run_validate(const ValidateOptions& o) {
  auto loaded = load_any_task(o.domain, o.problem);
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

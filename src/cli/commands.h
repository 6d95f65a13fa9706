// The subcommands of the atomplan program, and the exit-code contract.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "atomese/reader.h"
#include "util/data_file.h"
#include "atomplan/planner.h"
#include "planner/task/task.h"

namespace CLI {
class App;
}

namespace atomplan::persist {
class Store;
}

namespace atomplan::cli {

// --kb URL and --agent NAME: the persistent knowledge base of a command
// (persist/store.h) and the name this process records lessons under.
struct KbOptions {
  std::string url;
  std::string agent;  // default: the host's name
  std::string agent_name() const;
};
void add_kb_options(CLI::App* c, KbOptions& o);
// An open store (its type is complete only where the build has it).
struct StoreDeleter {
  void operator()(persist::Store* s) const;
};
using StorePtr = std::unique_ptr<persist::Store, StoreDeleter>;
// Opens o.url (a message and null on failure, or in a build without the
// persistent knowledge base).
StorePtr open_kb(const KbOptions& o);


// Exit codes (README.md, docs/command-line.md).
inline constexpr int kExitOk = 0;                 // success / plan found / plan valid
inline constexpr int kExitBadInput = 2;           // malformed input or usage
inline constexpr int kExitUnsolvable = 3;         // proven: no plan exists
inline constexpr int kExitLimit = 4;              // a time/memory/expansion limit ended the search
inline constexpr int kExitInvalidPlan = 5;        // validate: the plan does not reach the goal
inline constexpr int kExitNotUnderstood = 1;      // parse: some sentence was not understood
inline constexpr int kExitNotReached = 6;         // demo: the run ended without reaching the goal
inline constexpr int kExitUnsupported = 7;       // the search cannot run this valid task (the message names one that can)
inline constexpr int kExitInternal = 70;          // internal error (EX_SOFTWARE): e.g. a plan that does not replay

// The exit code of a planning call, from its status alone.
inline int exit_code(planner::PlanStatus s) {
  switch (s) {
    case planner::PlanStatus::kSolved: return kExitOk;
    case planner::PlanStatus::kUnsolvable: return kExitUnsolvable;
    case planner::PlanStatus::kBadInput:
    case planner::PlanStatus::kBadRequest: return kExitBadInput;
    case planner::PlanStatus::kUnsupported: return kExitUnsupported;
    case planner::PlanStatus::kInternalError: return kExitInternal;
    case planner::PlanStatus::kTimeLimit:
    case planner::PlanStatus::kMemoryLimit:
    case planner::PlanStatus::kExpansionLimit:
    case planner::PlanStatus::kInterrupted: return kExitLimit;
  }
  return kExitInternal;
}


// What a planning call gave, for a caller that explains it (the shell's
// "Why?"): the steps by name, or the reasons there is no plan.
struct PlanOutcome {
  bool solved = false;
  std::vector<std::pair<std::string, std::vector<std::string>>> steps;  // action, objects
  std::vector<std::string> reasons;
  std::vector<planner::Transition> plan;  // the steps as the task's transitions
  std::vector<std::string> why;  // each step's causal links to the goal (planner::why_steps)
};

struct PlanOptions {
  std::string domain;
  std::string problem;
  std::string search = "bfs";
  std::string alias;
  std::string engine = "auto";
  bool no_symmetry = false;
  std::string perimeter = "auto";  // or a depth, 0-64
  bool json = false;
  bool explain = false;  // why each step is in the plan (its causal links)
  std::string plan_file;
  double time_limit = 60;
  double memory_limit_mb = 4096;
  long long max_expansions = -1;
  bool quiet = false;
  std::string facts;  // English problem input
  std::string goal;
  KbOptions kb;                      // plans are remembered and recalled (persist/lessons.h)
  persist::Store* store = nullptr;   // an open store to use instead of opening kb.url
  bool memory_note = false;          // say on stdout, even when quiet, that the plan came from memory
  bool english = false;              // each step numbered and in English beside its Atomese (the shell)
  std::size_t first_step = 1;        // with `english`: the first step's number
  PlanOutcome* outcome = nullptr;    // filled with what the call gave
};
CLI::App* add_plan_command(CLI::App& app, PlanOptions& o);
struct Components;
int run_plan(const PlanOptions& o, const Components& components);
// Plans a loaded task and prints the plan (the second half of run_plan).
int plan_task(const planner::Task& task, const PlanOptions& o, bool pddl_style, double load_ms);
// A task from an Atomese domain and English facts and goal (files, or the
// goal's sentences themselves); on failure, the message is printed and
// `exit_code` says why.
Result<std::shared_ptr<planner::Task>> english_task(const std::string& domain, const std::string& facts,
                                                    const std::string& goal, int& exit_code);

struct ParseOptions {
  std::string text;
  bool json = false;
};
CLI::App* add_parse_command(CLI::App& app, ParseOptions& o);
int run_parse(const ParseOptions& o);

struct ShellOptions {
  std::string domain = "domains/manipulation.scm";
  KbOptions kb;
};
CLI::App* add_shell_command(CLI::App& app, ShellOptions& o);
int run_shell(const ShellOptions& o);

struct ValidateOptions {
  std::string domain;
  std::string problem;
  std::string plan;
};
CLI::App* add_validate_command(CLI::App& app, ValidateOptions& o);
int run_validate(const ValidateOptions& o);

struct ExportOptions {
  std::string domain;
  std::string problem;
  std::string outdir;
};
CLI::App* add_export_command(CLI::App& app, ExportOptions& o);
int run_export(const ExportOptions& o);

struct PerceiveOptions {
  std::string image, scene;
};
CLI::App* add_perceive_command(CLI::App& app, PerceiveOptions& o);
int run_perceive(const PerceiveOptions& o);

struct RenderOptions {
  std::string state, output, scene;
  double noise = 0, rotation = 0;
  unsigned seed = 1;
};
CLI::App* add_render_command(CLI::App& app, RenderOptions& o);
int run_render(const RenderOptions& o);

struct DemoOptions {
  std::string example = "examples/paper-assembly";
  std::string domain = "domains/manipulation.scm";
  std::string out = "demo-output";
  double fault_rate = 0;
  unsigned seed = 1;
  bool interactive = false;
  bool insist = false;
  KbOptions kb;
};
CLI::App* add_demo_command(CLI::App& app, DemoOptions& o);
int run_demo(const DemoOptions& o);

struct ServeOptions {
  std::string listen = "127.0.0.1:8080";
  std::string domain = "domains/manipulation.scm";
  std::string example = "examples/paper-assembly";  // the simulated workcell: scene.scm, problem.scm
  std::string web = "web";                          // the page's files
  double fault_rate = 0;
  unsigned seed = 1;
  KbOptions kb;
};
CLI::App* add_serve_command(CLI::App& app, ServeOptions& o);
int run_serve(const ServeOptions& o);

struct LessonsOptions {
  KbOptions kb;
  bool json = false;
};
CLI::App* add_lessons_command(CLI::App& app, LessonsOptions& o);
int run_lessons(const LessonsOptions& o);

// The subcommands of the optional components (CMake's ATOMPLAN_WITH_LANGUAGE
// and ATOMPLAN_WITH_PERCEPTION), from their modules (main.cc): null where
// the build leaves one out or its module cannot be loaded.
struct Components {
  // English (Link Grammar)
  int (*parse)(const ParseOptions&) = nullptr;
  int (*shell)(const ShellOptions&) = nullptr;
  Result<std::shared_ptr<planner::Task>> (*english_task)(const std::string&, const std::string&, const std::string&,
                                                         int&) = nullptr;
  // Perception and acting (apriltag, cairo)
  int (*perceive)(const PerceiveOptions&) = nullptr;
  int (*render)(const RenderOptions&) = nullptr;
  int (*demo)(const DemoOptions&) = nullptr;
  int (*serve)(const ServeOptions&) = nullptr;
  std::string missing_why;  // why a module was not loaded, if one was wanted
};
// The command line.
int run_app(int argc, char** argv, const Components& components);
// The subcommand named on the command line (its first argument that is not
// an option), or empty.
std::string_view command_named(int argc, char** argv);


}  // namespace atomplan::cli

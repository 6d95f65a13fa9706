// File: atomplan/planner.h
//
// atomplan's public interface: a planning task in, a plan out. This header,
// with the three it includes (result.h, stop.h, handle.h), is what an
// installed atomplan offers a program; link atomplan::atomplan_core.
//
//   #include <atomplan/planner.h>
//   namespace ap = atomplan::planner;
//
//   auto task = ap::read_task("domain.pddl", "problem.pddl");  // or Atomese .scm files
//   if (!task) { std::cerr << task.error().to_string() << "\n"; return 2; }
//   ap::PlanRequest request;
//   request.alias = "fast";       // or request.search = "astar(lmcut())"
//   request.seconds = 5;          // every phase: grounding, search, polishing
//   ap::PlanResult r = ap::plan(**task, request);
//   if (r.solved()) {
//     for (const ap::Transition& step : r.plan) std::cout << ap::step_text(**task, step) << "\n";
//   }
//
// A Task is opaque here: it is made by load_task, read_task, parse_task or a
// TaskBuilder (a task built in code), shared (std::shared_ptr) and read only
// through the functions below. Making one reads and compiles the domain (its
// cost grows with the domain's size); planning with it any number of times
// costs nothing more.
//
// plan() does what `atomplan plan` does: it refuses what it can tell without
// searching (typed reasons), picks the engine (grounded where the domain
// allows it, else lifted, or as asked), finds the interchangeable objects,
// builds the search from the registry (list_searches()), runs it within the
// limits, shortens and polishes a satisficing search's plan in the time left,
// and replays the plan through the matcher on the task as read: a plan in a
// result always reaches the goal (a failed replay is kInternalError, with no
// plan).
//
// Cancellation: set PlanRequest::cancel to a StopFlag the caller owns;
// flag->request(StopReason::kCaller) from any thread (or a signal handler)
// ends the call within milliseconds, whatever phase it is in, with the best
// plan found so far (if any; best_so_far is then set).
//
// Threads: plan() keeps no state between calls and touches no global
// mutable state. Calls on Tasks of different knowledge bases run at once in
// different threads. A Task (or Tasks of one knowledge base) may be shared
// between threads too: its calls take turns, since each interns atoms into
// the knowledge base's table (the lifted engine's states, the grounding's
// facts, the replay); a call waiting for its turn still ends at its limits
// and its cancel flag. Results own everything they hold but the
// Transitions' handles, which name atoms of the Task's knowledge base: read
// them with step_text(), action_name() and step_arguments() on that Task.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "atomplan/handle.h"
#include "atomplan/result.h"
#include "atomplan/stop.h"

namespace atomplan::planner {

// A planning problem: the actions (QueryLinks), the initial facts and the
// goal, in one knowledge base. Complete in atomplan's own headers only.
struct Task;

// A plan step: an action of the task and the values of its query's variables.
struct Transition {
  int action = -1;
  std::vector<atomspace::Handle> values;
  bool operator==(const Transition&) const = default;
};

// ----------------------------------------------------------------- tasks

// Atomese files (domain, then problem, ...), loaded in order into one
// knowledge base.
Result<std::shared_ptr<Task>> load_task(const std::vector<std::string>& atomese_files);
// A domain and a problem file, each Atomese or PDDL by its extension
// (.pddl: PDDL; anything else: Atomese). `stop` (optional) ends PDDL's
// quantifier expansion with an error whose `limit` is set.
Result<std::shared_ptr<Task>> read_task(const std::string& domain_file, const std::string& problem_file,
                                        const StopFlag* stop = nullptr);

enum class Syntax { kAtomese, kPddl };
// The same from texts; `domain_name` and `problem_name` name them in errors
// (file:line:column).
Result<std::shared_ptr<Task>> parse_task(std::string_view domain, std::string_view problem, Syntax syntax,
                                         const std::string& domain_name = "domain",
                                         const std::string& problem_name = "problem");

// An atom written in code, as Atomese writes it: a node (a type and a name)
// or a link (a type and its members). Types are OpenCog's names, with or
// without the suffix: "Concept" is "ConceptNode".
struct Atom {
  std::string type;
  std::string name;            // a node's
  std::vector<Atom> outgoing;  // a link's
  bool is_link = false;
  static Atom node(std::string type, std::string name) { return {std::move(type), std::move(name), {}, false}; }
  static Atom link(std::string type, std::vector<Atom> outgoing) {
    return {std::move(type), {}, std::move(outgoing), true};
  }
};

// A task built in code: an Atomese domain (a file or a text), then facts and
// goal atoms one by one. The same checks apply as to a task read from files.
//
//   ap::TaskBuilder b;
//   b.domain_file("domains/manipulation.scm");
//   b.fact(ap::TaskBuilder::predicate("on", {"Cube1", "Cube2"}));
//   b.goal(ap::TaskBuilder::predicate("on", {"Cube2", "Cube1"}));
//   auto task = b.build();
class TaskBuilder {
 public:
  TaskBuilder& domain_file(std::string path);
  TaskBuilder& domain_text(std::string atomese, std::string name = "domain");
  // A fact of the initial state, or any other top-level atom (a declaration).
  TaskBuilder& fact(Atom atom);
  // A fact the goal wants; the goal is every one of them.
  TaskBuilder& goal(Atom atom);
  Result<std::shared_ptr<Task>> build() const;

  // (Evaluation (Predicate p) (List (Concept a) (Concept b) ...)), with one
  // argument (Evaluation (Predicate p) (Concept a)): the facts of the
  // manipulation domain. PDDL's translation writes every argument list as a
  // ListLink; build such facts with Atom::link.
  static Atom predicate(const std::string& predicate, const std::vector<std::string>& args);
  // (Inheritance (Concept x) (Concept kind)).
  static Atom is_a(const std::string& x, const std::string& kind);

 private:
  std::string domain_path_, domain_text_, domain_name_;
  std::vector<Atom> facts_, goal_;
};

// What a task's steps say.
// (stack (ConceptNode "A") (ConceptNode "B")): the step as the Atomese
// front end prints it.
std::string step_text(const Task& task, const Transition& step);
std::string action_name(const Task& task, const Transition& step);
// The names of the step's arguments ("A", "B"), as a PDDL plan lists them.
std::vector<std::string> step_arguments(const Task& task, const Transition& step);
// What the plan costs (its length where the actions declare no costs).
double plan_cost(const Task& task, const std::vector<Transition>& plan);
// Why step `i` (from 0) of a valid plan is in it, from the plan's causal
// links: the facts it makes true and the later steps, up to the goal, that
// need them ("It makes (clear a) true, which step 3, (pickup a), needs; step
// 3 makes (holding a) true, which step 4, (stack a b), needs; step 4 makes
// (on a b) true, which the goal needs."). A fact the step makes false is
// linked to a later step or goal that needs it absent.
std::string why_step(const Task& task, const std::vector<Transition>& plan, std::size_t i);

// ----------------------------------------------------------------- planning

// Why a task has no plan, by kind.
struct Reason {
  enum class Kind {
    kContradictoryFacts,  // facts the domain declares exclusive contradict
    kStaticGoalFalse,     // a goal check no action can change is false, e.g. (Equal o1 o2)
    kUnknownObject,       // the goal names an object no fact or action mentions
    kGoalNeverAdded,      // no action adds a goal fact and the initial state lacks it
    kGoalUnreachable,     // a goal fact never holds, even with deletes ignored
    kSearchExhausted,     // every reachable state was searched
    kLimit,               // a limit or the cancel flag ended the call
    kBadRequest,          // the request: the message says what to change
    kUnsupported,         // the search cannot run this task: the message says which can
    kReplayFailed,        // internal: the plan found does not replay
  };
  Kind kind;
  std::string message;
};
// Whether the reasons make the task bad input (contradictory facts) rather
// than unsolvable.
inline bool is_contradiction(const Reason& r) { return r.kind == Reason::Kind::kContradictoryFacts; }
// "contradictory-facts", "goal-never-added", ...: the kind as the JSON
// front ends name it.
std::string to_string(Reason::Kind kind);

struct SearchStatistics {
  int best_h = -1;  // heuristic searches: the best h seen so far
  long long expanded = 0;
  long long generated = 0;
  long long states = 0;     // distinct states stored (BFS) / nodes stored (paper)
  long long evaluated = 0;  // best-first searches: states whose h was computed
  double seconds = 0;
  std::size_t peak_bytes = 0;        // the search's own data structures
  int perimeter = 0;                 // grounded BFS: the goal perimeter's depth ...
  std::size_t perimeter_states = 0;  // ... and its partial states
};

// Grounded breadth-first search: a goal perimeter grown as needed.
inline constexpr int kAutoPerimeter = -1;

enum class Engine { kAuto, kLifted, kGrounded };
std::string to_string(Engine e);

struct PlanRequest {
  // The search, in the registry's syntax ("bfs", "astar(lmcut())", ...), or
  // an alias ("fast", "optimal", "anytime"), which overrides it.
  std::string search = "bfs";
  std::string alias;
  Engine engine = Engine::kAuto;
  bool symmetry = true;            // grounded engine: merge states that differ by interchangeable objects
  int perimeter = kAutoPerimeter;  // grounded bfs: the goal perimeter's depth (0: none)
  bool improve = true;             // shorten and polish a satisficing search's plan, in the time left

  // Limits of this call. `seconds` counts every phase; `memory_bytes` what the
  // grounding and the search hold (their own structures and the atoms they
  // add), not the process's resident set.
  double seconds = 60;  // at least 0; infinity (or a year and more): no limit
  std::size_t memory_bytes = std::size_t{4} << 30;
  long long max_expansions = -1;  // negative: none
  const StopFlag* cancel = nullptr;

  // Called on the planning thread: progress about once a second, each
  // improvement of an anytime search, and notes a person may want to read
  // ("using the lifted engine: ...", "plan shortened from 12 to 10 steps").
  std::function<void(const SearchStatistics&)> on_progress;
  std::function<void(const std::vector<Transition>&, const SearchStatistics&)> on_plan;
  std::function<void(const std::string&)> on_note;
};

enum class PlanStatus {
  kSolved,         // a plan (replayed: it reaches the goal)
  kUnsolvable,     // proven: no plan exists
  kBadInput,       // the task contradicts itself (e.g. contradictory facts)
  kBadRequest,     // the request cannot run: unknown search, engine that cannot read the domain
  kTimeLimit,
  kMemoryLimit,
  kExpansionLimit,
  kInterrupted,    // the caller's cancel flag (or a signal through it)
  kInternalError,  // a plan was found that does not replay: a bug, never a plan
  kUnsupported,    // a valid task this search cannot run (its heuristic needs a ground goal or a
                   // grounded task): the reason names a search that can; an alias runs one itself
};
std::string to_string(PlanStatus s);

struct PlanResult {
  PlanStatus status = PlanStatus::kInternalError;
  std::vector<Transition> plan;  // with kSolved, and with a limit when best_so_far
  bool best_so_far = false;      // a limit or the cancel flag ended the search; `plan` is its best
  std::vector<Reason> reasons;   // why there is no plan
  std::string search;            // the search that ran (an alias expanded)
  Engine engine = Engine::kLifted;  // the engine used
  SearchStatistics statistics;
  double grounding_seconds = 0;  // grounding and symmetry detection
  std::size_t operators = 0, facts = 0;  // grounded engine: the grounded task's size
  // Grounded engine: operators the grounding dropped as never applicable, and
  // as leading only to dead ends.
  std::size_t inapplicable_operators = 0, dead_end_operators = 0;
  std::vector<std::size_t> interchangeable;  // sizes of the classes of interchangeable objects
  std::size_t found_length = 0;  // the search's plan, before shortening and polishing

  bool solved() const { return status == PlanStatus::kSolved; }
};

PlanResult plan(const Task& task, const PlanRequest& request);

// ----------------------------------------------------------------- the registry

// What a search guarantees and takes (Fast Downward's documented properties).
struct SearchProperties {
  bool takes_heuristic = false;      // ALGORITHM(H()); else the name alone
  bool several_heuristics = false;   // ALGORITHM(H1(), H2(), ...), alternating between them
  bool optimal = false;              // its plans are cheapest (with an admissible heuristic where it takes one)
  bool needs_admissible = false;     // refuses a heuristic that is not admissible
  bool anytime = false;              // improves its own plan until the time limit
  bool path_dependent_heuristics = false;  // takes a path-dependent heuristic (lmcount)
  bool type_based_option = false;    // takes types=on|off
  bool lifted_only = false;          // runs the QueryLinks on the lifted engine, never grounded operators
  bool counts_iterations = false;    // its "expanded" counts iterations of its loop, not states
};
struct SearchInfo {
  std::string name;         // "astar"
  std::string syntax;       // "astar(H())"
  std::string description;  // for --help
  SearchProperties properties;
};
struct HeuristicProperties {
  bool admissible = false;
  bool path_dependent = false;         // its value depends on the path to a state (gbfs only)
  bool needs_ground_goal = false;      // a goal without variables or alternatives
  bool needs_grounding = false;        // a grounded task (without one, on the lifted engine: refused)
  bool conditional_effects = true;     // takes actions with conditional effects
};
struct HeuristicInfo {
  std::string name;  // as written in a search, e.g. "hmax"
  std::string description;
  HeuristicProperties properties;
};
struct AliasInfo {
  std::string name;     // "fast"
  std::string search;   // what it stands for: "ehc(hff(), cost=one)"
  std::string purpose;  // for --help
};
// In the order --help lists them.
std::vector<SearchInfo> list_searches();
std::vector<HeuristicInfo> list_heuristics();
std::vector<AliasInfo> list_aliases();
// Whether `name` is an alias (then PlanRequest::alias takes it) or not
// (PlanRequest::search).
bool is_alias(std::string_view name);

}  // namespace atomplan::planner

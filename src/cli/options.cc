// Every subcommand's options, in one place: the components' (English,
// perception, acting) are defined here without their libraries, so that a
// build without a component still lists them in --help and says what it
// lacks; the others' help lists the planner's registry.
#include <limits>

#include "atomplan/planner.h"
#include "cli/options.h"

namespace atomplan::cli {

namespace {
// The searches, heuristics and aliases, a line each, from the registry.
std::string registry_help() {
  std::string s = "Searches:";
  std::string typed;
  for (const planner::SearchInfo& i : planner::list_searches()) {
    s += "\n  " + i.syntax + ": " + i.description;
    if (i.properties.type_based_option) typed += (typed.empty() ? "" : ", ") + i.name;
  }
  s += "\nHeuristics H:";
  for (const planner::HeuristicInfo& h : planner::list_heuristics()) s += "\n  " + h.name + "(): " + h.description;
  s += "\nOptions, after the heuristics, e.g. gbfs(hff(), lmcount(), types=on, cost=one):";
  s += "\n  cost=normal|one|plusone: what a step counts for the search and its heuristics (LAMA's cost types)";
  s += "\n  types=on|off: " + typed +
       ": a type-based open list (by h and g, drawn at random: Xie, Muller & Holte 2014) beside the heuristics' "
       "(default: off in gbfs; ehc's and anytime's fallback runs with and without side by side)";
  s += "\nAliases (--alias):";
  for (const planner::AliasInfo& a : planner::list_aliases())
    s += "\n  " + a.name + " = " + a.search + ": " + a.purpose;
  return s;
}

}  // namespace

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
  for (const planner::AliasInfo& a : planner::list_aliases()) aliases.push_back(a.name);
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
  c->add_flag("--explain", o.explain,
              "After the plan, why each step is in it, from the plan's causal links (comment lines '; why N: ...'; "
              "with --json, each step's \"why\")");
  c->add_option("--plan-file", o.plan_file, "Also write the plan to this file");
  c->add_option("--time-limit", o.time_limit,
                "Seconds the whole call may take: grounding, symmetries, search, shortening (reading PDDL, whose quantifiers may expand for long, has the same limit of its own)")
      ->check(finite_range(0.001, 1e6))
      ->capture_default_str();
  c->add_option("--memory-limit", o.memory_limit_mb, "Megabytes of memory grounding and search may use")
      ->check(finite_range(1, 1e7))
      ->capture_default_str();
  c->add_option("--max-expansions", o.max_expansions, "Expansions before the search gives up (-1: no limit)")
      ->check(CLI::Range(-1LL, std::numeric_limits<long long>::max()))
      ->capture_default_str();
  c->add_flag("-q,--quiet", o.quiet, "No statistics or progress on stderr");
  add_kb_options(c, o.kb);
  // Written only when help is asked for (the registries' listing is long).
  c->footer([] {
    return registry_help() +
           "\nExit codes: 0 plan found, 2 bad input (incl. contradictory facts), 3 proven unsolvable, "
           "4 a limit was reached without a plan, 7 the search cannot run this task (the message names one that "
           "can; an alias runs one itself), 70 internal error (a plan found did not replay).";
  });
  return c;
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

CLI::App* add_export_command(CLI::App& app, ExportOptions& o) {
  CLI::App* c = app.add_subcommand(
      "export-pddl", "Write an Atomese domain and problem as PDDL (domain.pddl, problem.pddl), for FF, Fast Downward or VAL");
  c->add_option("domain", o.domain, "Atomese domain (.scm), or PDDL (.pddl: written back as atomplan reads it)")->required()->check(CLI::ExistingFile);
  c->add_option("problem", o.problem, "Atomese problem (.scm), or PDDL (.pddl)")->required()->check(CLI::ExistingFile);
  c->add_option("outdir", o.outdir, "Folder to write domain.pddl and problem.pddl into (created if missing)")
      ->required();
  c->footer("Exit codes: 0 written, 2 bad input or a construct PDDL cannot express (the message names it).");
  return c;
}

void add_kb_options(CLI::App* c, KbOptions& o) {
  c->add_option("--kb", o.url,
                "A persistent knowledge base: sqlite:///path/kb.db (created if absent) or postgresql://host/db "
                "(shared by several robots)");
  c->add_option("--agent", o.agent, "The name this process records its lessons under (default: the host's name)");
}

CLI::App* add_lessons_command(CLI::App& app, LessonsOptions& o) {
  CLI::App* c = app.add_subcommand("lessons", "List what a knowledge base learnt: tasks and their plans, and the "
                                              "outcomes of executed steps per action and object");
  add_kb_options(c, o.kb);
  c->get_option("--kb")->required();
  c->add_flag("--json", o.json, "One JSON object: plans, outcomes, troublesome");
  c->footer("Exit codes: 0 listed, 2 bad input (a knowledge base that cannot be opened or read).");
  return c;
}

CLI::App* add_parse_command(CLI::App& app, ParseOptions& o) {
  CLI::App* c = app.add_subcommand("parse", "Interpret English sentences (Link Grammar) as facts, goals and questions");
  c->add_option("text", o.text, "The sentences, or - to read them from stdin")->required();
  c->add_flag("--json", o.json,
              "One JSON object a sentence: sentence, kind, facts ([\"on\", \"X\", \"Y\"], ...), atoms, error");
  c->footer(
      "Kinds: fact, goal (a command), question, retraction (\"X is not on Y\"), unknown.\n"
      "Exit codes: 0 every sentence understood, 1 some sentence not understood, 2 bad input.");
  return c;
}

CLI::App* add_shell_command(CLI::App& app, ShellOptions& o) {
  CLI::App* c = app.add_subcommand(
      "shell", "Talk to the planner in English: tell facts, set goals, ask questions, plan (reads stdin when piped)");
  c->add_option("domain", o.domain, "Atomese domain whose actions `plan` uses")
      ->check(CLI::ExistingFile)
      ->capture_default_str();
  add_kb_options(c, o.kb);
  c->footer(
      "Lines are English sentences, or commands: plan, show, goal, undo, save FILE, load FILE, help, quit.\n"
      "With --kb, the facts and goal live in the knowledge base: each accepted sentence is committed before the\n"
      "answer, another shell on the same knowledge base sees it, and plan recalls and remembers plans.\n"
      "Exit codes: 0 at the end of input or after quit, 2 bad input (the domain, a knowledge base that cannot be\n"
      "opened or read).");
  return c;
}

CLI::App* add_perceive_command(CLI::App& app, PerceiveOptions& o) {
  CLI::App* c = app.add_subcommand("perceive", "Detect the AprilTags in a camera image and print the facts perceived");
  c->add_option("image", o.image, "The camera image (PNG)")->required()->check(CLI::ExistingFile);
  c->add_option("--scene", o.scene, "Atomese scene file: tags, surface regions, camera, sizes")
      ->required()
      ->check(CLI::ExistingFile);
  c->footer("Exit codes: 0 perceived, 2 bad input (an unreadable image or scene).");
  return c;
}

CLI::App* add_render_command(CLI::App& app, RenderOptions& o) {
  CLI::App* c = app.add_subcommand("render", "Draw a state: a side view, or with --camera the camera's image");
  c->add_option("state", o.state, "Atomese facts: on, in-hand, is-a (a problem file will do)")
      ->required()
      ->check(CLI::ExistingFile);
  c->add_option("-o,--output", o.output, "The PNG to write")->required();
  c->add_option("--camera", o.scene, "Render the top-down camera image for this scene file instead")
      ->check(CLI::ExistingFile);
  c->add_option("--noise", o.noise, "Camera: pixel noise (standard deviation, grey levels)")->capture_default_str();
  c->add_option("--rotation", o.rotation, "Camera: markers turned by up to this many degrees")->capture_default_str();
  c->add_option("--seed", o.seed, "Camera: the seed of noise and rotation")->capture_default_str();
  c->footer("Exit codes: 0 written, 2 bad input (facts that are not stacks, an unwritable file).");
  return c;
}

CLI::App* add_demo_command(CLI::App& app, DemoOptions& o) {
  CLI::App* c = app.add_subcommand(
      "demo", "The paper's assembly end to end: camera, operator, plan, execution with monitoring, pictures");
  c->add_option("--example", o.example, "Folder with scene.scm, problem.scm (the true world), goal.txt, answers.txt")
      ->capture_default_str();
  c->add_option("--domain", o.domain, "Atomese domain")->capture_default_str();
  c->add_option("--out", o.out, "Folder for camera.png, storyboard.png and report.md")->capture_default_str();
  c->add_option("--fault-rate", o.fault_rate, "Probability that a grasp fails or a held object drops")
      ->check(finite_range(0.0, 0.9))
      ->capture_default_str();
  c->add_option("--seed", o.seed, "Seed of the faults and the camera noise")->capture_default_str();
  c->add_flag("--interactive", o.interactive, "Ask the operator's questions on the terminal");
  c->add_flag("--insist", o.insist, "The operator's word beats the camera's where they disagree");
  add_kb_options(c, o.kb);
  c->footer("Exit codes: 0 the goal was reached, 2 bad input, 6 the run ended without reaching the goal.");
  return c;
}

CLI::App* add_serve_command(CLI::App& app, ServeOptions& o) {
  CLI::App* c = app.add_subcommand(
      "serve", "The operator's console in the browser and a JSON API over HTTP, on the simulated workcell");
  c->add_option("--listen", o.listen, "HOST:PORT to listen on (loopback by default)")->capture_default_str();
  c->add_option("--domain", o.domain, "Atomese domain")->capture_default_str();
  c->add_option("--example", o.example, "The workcell: a folder with scene.scm and problem.scm (the true world)")
      ->capture_default_str();
  c->add_option("--web", o.web, "The folder of the page's files")->capture_default_str();
  c->add_option("--fault-rate", o.fault_rate, "Probability that a grasp fails or a held object drops")
      ->check(finite_range(0.0, 0.9))
      ->capture_default_str();
  c->add_option("--seed", o.seed, "Seed of the faults and the camera noise")->capture_default_str();
  add_kb_options(c, o.kb);
  c->footer("The API is under /api/ (docs/console.md).\n"
            "Exit codes: 0 stopped by SIGINT or SIGTERM, 2 bad input (an address in use, a missing file).");
  return c;
}

}  // namespace atomplan::cli

// The atomplan command line: every subcommand, parsed with CLI11. Each is a
// thin layer over the library; exit codes are a contract (README.md, docs/command-line.md).
#include <algorithm>
#include <cstdio>
#include <iterator>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

#include "atomese/reader.h"
#include "atomese/writer.h"
#include "atomspace/atomspace.h"
#include "cli/options.h"
#include "query/alpha.h"
#include "query/executor.h"
#ifdef ATOMPLAN_HAVE_PERSIST
#include "persist/verbs.h"
#endif

namespace atomplan::cli {

int run_files(const std::vector<std::string>& files) {
  atomspace::AtomSpace space;
  atomese::Evaluator eval(space, query::cog_execute());
  eval.set_canonicalizer(query::alpha_representatives());
#ifdef ATOMPLAN_HAVE_PERSIST
  auto storage = persist::install_storage_verbs(eval);  // cog-open, store-atom, load-atomspace, ...
#endif
  bool first = true;
  eval.set_result_sink([&](const atomspace::Value& v) {
    if (!first) std::cout << "\n";
    first = false;
    std::cout << atomese::write_value(space, v, &space) << "\n";
  });
  for (const std::string& f : files) {
    Status s = eval.load_file(f);
    if (!s) {
      std::cout.flush();
      std::cerr << "atomplan: " << s.error().to_string() << "\n";
      return kExitBadInput;
    }
  }
  return kExitOk;
}

std::string_view command_named(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (argv[i][0] != '-') return argv[i];  // global options come first
  }
  return {};
}

int run_app(int argc, char** argv, const Components& components) {
  CLI::App app{"atomplan: a robot task planner whose world model is an AtomSpace-style knowledge base"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("atomplan ") + ATOMPLAN_VERSION);

  // Only the subcommand named on the command line is built (its options, with
  // their help, cost more than planning a small task); all of them when none
  // is named, for the overview and for CLI11's own message about a misspelt one.
  static constexpr std::string_view kCommands[] = {"run",      "plan",   "validate", "export-pddl", "parse", "shell",
                                                   "perceive", "render", "demo",     "lessons", "serve"};
  std::string_view named = command_named(argc, argv);
  if (std::find(std::begin(kCommands), std::end(kCommands), named) == std::end(kCommands)) named = {};
  auto want = [&](std::string_view c) { return named.empty() || named == c; };

  std::vector<std::string> run_inputs;
  CLI::App* run = nullptr;
  if (want("run")) {
    run = app.add_subcommand(
        "run", "Load Atomese files into one space, in order, and print the result of every (cog-execute! ...)");
    run->add_option("files", run_inputs, "Atomese (.scm) files")->required()->check(CLI::ExistingFile);
  }
  PlanOptions plan_opts;
  CLI::App* plan = want("plan") ? add_plan_command(app, plan_opts) : nullptr;
  ValidateOptions val_opts;
  CLI::App* validate = want("validate") ? add_validate_command(app, val_opts) : nullptr;
  ExportOptions export_opts;
  CLI::App* export_pddl = want("export-pddl") ? add_export_command(app, export_opts) : nullptr;
  ParseOptions parse_opts;
  CLI::App* parse = want("parse") ? add_parse_command(app, parse_opts) : nullptr;
  ShellOptions shell_opts;
  CLI::App* shell = want("shell") ? add_shell_command(app, shell_opts) : nullptr;
  PerceiveOptions perceive_opts;
  CLI::App* perceive = want("perceive") ? add_perceive_command(app, perceive_opts) : nullptr;
  RenderOptions render_opts;
  CLI::App* render = want("render") ? add_render_command(app, render_opts) : nullptr;
  DemoOptions demo_opts;
  CLI::App* demo = want("demo") ? add_demo_command(app, demo_opts) : nullptr;

  ServeOptions serve_opts;
  CLI::App* serve = want("serve") ? add_serve_command(app, serve_opts) : nullptr;
  LessonsOptions lessons_opts;
  CLI::App* lessons = want("lessons") ? add_lessons_command(app, lessons_opts) : nullptr;

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }
  auto parsed = [](const CLI::App* c) { return c != nullptr && c->parsed(); };
  if (parsed(run)) return run_files(run_inputs);
  if (parsed(plan)) return run_plan(plan_opts, components);
  if (parsed(validate)) return run_validate(val_opts);
  if (parsed(export_pddl)) return run_export(export_opts);
  if (parsed(lessons)) return run_lessons(lessons_opts);
  auto missing = [&](const char* command, const char* component, const char* option) {
    std::cerr << "atomplan: " << command << " needs the " << component << " component, which is not available";
    if (!components.missing_why.empty()) std::cerr << ": " << components.missing_why;
    std::cerr << " (built with " << option << "=ON?)\n";
    return kExitBadInput;
  };
  const Components& c = components;
  if (parsed(parse)) return c.parse ? c.parse(parse_opts) : missing("parse", "English", "ATOMPLAN_WITH_LANGUAGE");
  if (parsed(shell)) return c.shell ? c.shell(shell_opts) : missing("shell", "English", "ATOMPLAN_WITH_LANGUAGE");
  if (parsed(perceive)) {
    return c.perceive ? c.perceive(perceive_opts) : missing("perceive", "perception", "ATOMPLAN_WITH_PERCEPTION");
  }
  if (parsed(render)) return c.render ? c.render(render_opts) : missing("render", "perception", "ATOMPLAN_WITH_PERCEPTION");
  if (parsed(demo)) return c.demo ? c.demo(demo_opts) : missing("demo", "perception", "ATOMPLAN_WITH_PERCEPTION");
  if (parsed(serve)) return c.serve ? c.serve(serve_opts) : missing("serve", "perception", "ATOMPLAN_WITH_PERCEPTION");
  return kExitBadInput;
}

}  // namespace atomplan::cli

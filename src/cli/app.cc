// The atomplan command line: every subcommand, parsed with CLI11. Each is a
// thin layer over the library; exit codes are a contract (README "Exit codes").
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "atomese/reader.h"
#include "atomese/writer.h"
#include "atomspace/atomspace.h"
#include "cli/commands.h"
#include "query/executor.h"

namespace atomplan::cli {

atomese::Evaluator::Executor matcher_executor() {
  return [](atomspace::AtomSpace& space, atomspace::Handle h, bool evaluate) {
    return evaluate ? query::evaluate(space, h) : query::execute(space, h);
  };
}

int run_files(const std::vector<std::string>& files) {
  atomspace::AtomSpace space;
  atomese::Evaluator eval(space, matcher_executor());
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

int run_app(int argc, char** argv, const Extras* extras) {
  CLI::App app{"atomplan: a robot task planner whose world model is an AtomSpace-style knowledge base"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("atomplan 0.1"));

  std::vector<std::string> run_inputs;
  CLI::App* run = app.add_subcommand(
      "run", "Load Atomese files into one space, in order, and print the result of every (cog-execute! ...)");
  run->add_option("files", run_inputs, "Atomese (.scm) files")->required()->check(CLI::ExistingFile);


  PlanOptions plan_opts;
  CLI::App* plan = add_plan_command(app, plan_opts);
  ValidateOptions val_opts;
  CLI::App* validate = add_validate_command(app, val_opts);
  ExportOptions export_opts;
  CLI::App* export_pddl = add_export_command(app, export_opts);
  ParseOptions parse_opts;
  CLI::App* parse = add_parse_command(app, parse_opts);
  ShellOptions shell_opts;
  CLI::App* shell = add_shell_command(app, shell_opts);
  PerceiveOptions perceive_opts;
  CLI::App* perceive = add_perceive_command(app, perceive_opts);
  RenderOptions render_opts;
  CLI::App* render = add_render_command(app, render_opts);
  DemoOptions demo_opts;
  CLI::App* demo = add_demo_command(app, demo_opts);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }
  if (run->parsed()) return run_files(run_inputs);
  if (plan->parsed()) return run_plan(plan_opts, extras);
  if (validate->parsed()) return run_validate(val_opts);
  if (export_pddl->parsed()) return run_export(export_opts);
  const bool extra = parse->parsed() || shell->parsed() || perceive->parsed() || render->parsed() || demo->parsed();
  if (extra && !extras) {
    std::cerr << "atomplan: this command needs atomplan-extras (installed beside atomplan)\n";
    return kExitBadInput;
  }
  if (parse->parsed()) return extras->parse(parse_opts);
  if (shell->parsed()) return extras->shell(shell_opts);
  if (perceive->parsed()) return extras->perceive(perceive_opts);
  if (render->parsed()) return extras->render(render_opts);
  if (demo->parsed()) return extras->demo(demo_opts);
  return kExitBadInput;
}

}  // namespace atomplan::cli

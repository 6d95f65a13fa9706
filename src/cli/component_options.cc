// The options of the optional components' subcommands (English, perception,
// acting): defined here, without their libraries, so that a build without a
// component still lists them in --help and says what it lacks.
#include "cli/commands.h"

namespace atomplan::cli {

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
  c->footer("The API is under /api/ (README \"The console in the browser\").\n"
            "Exit codes: 0 stopped by SIGINT or SIGTERM, 2 bad input (an address in use, a missing file).");
  return c;
}

}  // namespace atomplan::cli

// atomplan-extras: the whole command line, with the subcommands that need
// Link Grammar, apriltag and cairo; atomplan runs it for those (main.cc).
#include "cli/commands.h"
#include "util/memory.h"

int main(int argc, char** argv) {
  atomplan::use_huge_pages_for_the_heap();
  using namespace atomplan::cli;
  static const Extras extras{run_parse, run_shell, run_perceive, run_render, run_demo, english_task};
  return run_app(argc, argv, &extras);
}

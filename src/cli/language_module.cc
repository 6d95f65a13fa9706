// The English component's module (atomplan-language.so): its subcommands,
// handed to the program that loads it (main.cc).
#include "cli/commands.h"

extern "C" void atomplan_add_language(atomplan::cli::Components* c) {
  c->parse = atomplan::cli::run_parse;
  c->shell = atomplan::cli::run_shell;
  c->english_task = atomplan::cli::english_task;
}

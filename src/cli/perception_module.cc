// The perception and acting component's module (atomplan-perception.so):
// its subcommands, handed to the program that loads it (main.cc).
#include "cli/commands.h"

extern "C" void atomplan_add_perception(atomplan::cli::Components* c) {
  c->perceive = atomplan::cli::run_perceive;
  c->render = atomplan::cli::run_render;
  c->demo = atomplan::cli::run_demo;
  c->serve = atomplan::cli::run_serve;
}

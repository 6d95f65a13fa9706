// atomplan: the program. Planning, Atomese and PDDL run here; the subcommands
// that need Link Grammar, apriltag and cairo (parse, shell, plan --facts /
// --goal, perceive, render, demo) are carried out by atomplan-extras, the
// same command line linked with those libraries, installed beside this
// program and executed in its place, so that planning starts without loading
// some thirty shared libraries (as git runs its git-* helpers).
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string_view>

#include "cli/commands.h"
#include "util/memory.h"

namespace {

bool needs_extras(int argc, char** argv) {
  int first = 1;
  while (first < argc && argv[first][0] == '-') ++first;  // global options come first
  if (first >= argc) return false;
  const std::string_view cmd = argv[first];
  if (cmd == "parse" || cmd == "shell" || cmd == "perceive" || cmd == "render" || cmd == "demo") return true;
  if (cmd != "plan") return false;
  for (int i = first + 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    if (a == "--facts" || a == "--goal" || a.rfind("--facts=", 0) == 0 || a.rfind("--goal=", 0) == 0) return true;
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  atomplan::use_huge_pages_for_the_heap();
  if (!needs_extras(argc, argv)) return atomplan::cli::run_app(argc, argv, nullptr);
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  const std::string helper = (self.parent_path() / "atomplan-extras").string();
  execv(helper.c_str(), argv);
  std::cerr << "atomplan: cannot run " << helper << ": " << std::strerror(errno) << "\n";
  return atomplan::cli::kExitBadInput;
}

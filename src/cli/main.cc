// atomplan: the program. Planning, Atomese and PDDL are here; the
// subcommands of the optional components (English: parse, shell, plan
// --facts/--goal; perception and acting: perceive, render, demo) are in
// modules beside it, loaded by the commands that need them.
#include <dlfcn.h>

#include <filesystem>
#include <string>
#include <string_view>
#include <system_error>

#include "cli/commands.h"

namespace {

namespace fs = std::filesystem;
using atomplan::cli::Components;

// Whether the command line plans in English (plan --facts/--goal).
bool plans_in_english(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    if (a == "--facts" || a == "--goal" || a.starts_with("--facts=") || a.starts_with("--goal=")) return true;
  }
  return false;
}

// Loads a component's module from beside the program (the build tree) or
// from PREFIX/lib/atomplan; records why not in `why`.
void load(const char* module, const char* entry, Components& c, std::string& why) {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  const fs::path places[] = {self.parent_path() / module, self.parent_path().parent_path() / ATOMPLAN_MODULE_DIR / module};
  for (const fs::path& p : places) {
    if (!fs::exists(p, ec)) continue;
    void* lib = dlopen(p.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (lib == nullptr) {
      why = dlerror();
      return;
    }
    auto add = reinterpret_cast<void (*)(Components*)>(dlsym(lib, entry));
    if (add == nullptr) {
      why = std::string(p) + " has no " + entry;
      return;
    }
    add(&c);
    return;
  }
  why = std::string(module) + " is not installed beside the program";
}

}  // namespace

int main(int argc, char** argv) {
  const std::string_view cmd = atomplan::cli::command_named(argc, argv);
  Components components;
  if ((cmd == "plan" && plans_in_english(argc, argv)) || cmd == "parse" || cmd == "shell") {
    load("atomplan-language.so", "atomplan_add_language", components, components.missing_why);
  }
  if (cmd == "perceive" || cmd == "render" || cmd == "demo" || cmd == "serve") {
    load("atomplan-perception.so", "atomplan_add_perception", components, components.missing_why);
  }
  return atomplan::cli::run_app(argc, argv, components);
}

// `atomplan export-pddl`: an Atomese task written as PDDL.
#include <filesystem>
#include <fstream>
#include <iostream>

#include "cli/commands.h"
#include "pddl/export.h"
#include "planner/task/task.h"

namespace atomplan::cli {

int run_export(const ExportOptions& o) {
  auto task = planner::read_task(o.domain, o.problem);
  if (!task) {
    std::cerr << "atomplan: " << task.error().to_string() << "\n";
    return kExitBadInput;
  }
  // Names from the files: manipulation.scm -> manipulation; a problem file
  // called problem.scm is named after its folder.
  namespace fs = std::filesystem;
  std::string problem_name = fs::path(o.problem).stem().string();
  if (problem_name == "problem") problem_name = fs::absolute(o.problem).parent_path().filename().string();
  auto out = pddl::export_task(*task.value(), fs::path(o.domain).stem().string(), problem_name);
  if (!out) {
    std::cerr << "atomplan: cannot export to PDDL: " << out.error().message << "\n";
    return kExitBadInput;
  }
  std::error_code ec;
  std::filesystem::create_directories(o.outdir, ec);
  for (auto [file, text] : {std::pair{"domain.pddl", &out->domain}, std::pair{"problem.pddl", &out->problem}}) {
    std::filesystem::path p = std::filesystem::path(o.outdir) / file;
    std::ofstream f(p);
    f << *text;
    f.close();
    if (!f) {
      std::cerr << "atomplan: cannot write " << p.string() << "\n";
      return kExitBadInput;
    }
    std::cout << p.string() << "\n";
  }
  return kExitOk;
}

}  // namespace atomplan::cli

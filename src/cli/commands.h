// The subcommands of the atomplan program, and the exit-code contract.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "atomese/reader.h"

namespace atomplan::cli {

// Exit codes (README "Exit codes").
inline constexpr int kExitOk = 0;                 // success / plan found / plan valid
inline constexpr int kExitBadInput = 2;           // malformed input or usage
inline constexpr int kExitUnsolvable = 3;         // proven: no plan exists
inline constexpr int kExitLimit = 4;              // a time/memory/expansion limit ended the search
inline constexpr int kExitInvalidPlan = 5;        // validate: the plan does not reach the goal

atomese::Evaluator::Executor matcher_executor();

struct PlanOptions {
  std::string domain;
  std::string problem;
  std::string search = "bfs";
  std::string alias;
  std::string engine = "auto";
  bool no_symmetry = false;
  bool json = false;
  std::string plan_file;
  double time_limit = 60;
  double memory_limit_mb = 4096;
  long long max_expansions = -1;
  bool quiet = false;
};
CLI::App* add_plan_command(CLI::App& app, PlanOptions& o);
int run_plan(const PlanOptions& o);

struct ValidateOptions {
  std::string domain;
  std::string problem;
  std::string plan;
};
CLI::App* add_validate_command(CLI::App& app, ValidateOptions& o);
int run_validate(const ValidateOptions& o);

struct ExportOptions {
  std::string domain;
  std::string problem;
  std::string outdir;
};
CLI::App* add_export_command(CLI::App& app, ExportOptions& o);
int run_export(const ExportOptions& o);

}  // namespace atomplan::cli

// The ROS nodes' side of atomplan, behind an interface in plain C++17: ROS 1's
// message headers need C++17 (they use std::allocator<void>::rebind, gone in
// C++20), atomplan needs C++20, so the ROS layer (atomplan_node.cc, C++17)
// only converts messages, and this core (node_core.cc, C++20) does the work.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace atomplan::rosnode {

struct FactData {
  std::string predicate;
  std::vector<std::string> args;
};
struct StepData {
  std::string action;
  std::vector<std::string> args;
  std::string atomese;
};
struct TellData {
  bool understood = false;
  std::vector<std::string> replies;
  std::vector<FactData> facts, goal;
  std::string error;
};
struct AskData {
  bool understood = false;
  std::string answer, error;
};
struct PlanData {
  bool solved = false;
  std::string status;
  std::vector<StepData> steps;
  std::vector<std::string> reasons;
  bool from_memory = false;
  double seconds = 0;
};
struct StateData {
  std::string atomese;
  std::vector<FactData> facts, goal;
};
struct SetStateData {
  bool ok = false;
  std::string error;
};

struct Config {
  std::string domain = "domains/manipulation.scm";
  std::string kb;     // a knowledge base URL, or empty
  std::string agent;  // the name lessons are recorded under
};

// The knowledge base, the conversation and the planner of atomplan_node.
// Calls are served one at a time (a mutex): the services may come from
// several threads.
class Core {
 public:
  // Null, with `error` set, when the domain, Link Grammar or the knowledge
  // base cannot be opened.
  static std::unique_ptr<Core> create(const Config& config, std::string& error);
  virtual ~Core() = default;

  virtual TellData tell(const std::string& text) = 0;
  virtual AskData ask(const std::string& question) = 0;
  // `goal`: English, Atomese, or empty for the stored goal; `search`: an alias
  // or a search as on the command line; `seconds` <= 0: 30.
  virtual PlanData plan(const std::string& goal, const std::string& search, double seconds) = 0;
  virtual StateData state() = 0;
  virtual SetStateData set_state(const std::string& atomese) = 0;
  // What it believes, in Atomese (the `belief` topic).
  virtual std::string belief() = 0;
};

}  // namespace atomplan::rosnode

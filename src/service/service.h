// The robot as a service: the knowledge base, the conversation, the planner
// and the sense-plan-act loop behind one object, for the front ends that serve
// them (the ROS nodes, ros/; the HTTP server, `atomplan serve`). The interface
// is plain C++17: ROS 1's message headers need C++17 (they use
// std::allocator<void>::rebind, gone in C++20), so the ROS layers only convert
// messages and call this, compiled as C++20 with the rest of atomplan.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace atomplan::service {

struct FactData {
  std::string predicate;
  std::vector<std::string> args;
};
struct StepData {
  std::string action;
  std::vector<std::string> args;
  std::string atomese;
  std::string english;  // "Take SnapRing1 off SnapRing2." (facts::step_sentence)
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
  std::vector<std::string> reason_kinds, reasons;
  bool from_memory = false;
  double seconds = 0;
};
struct StateData {
  std::string atomese;
  std::vector<FactData> facts, goal;
};
// An AprilTag the camera sees: its id, the object the scene names by it (or
// empty), its centre and its apparent size, in pixels.
struct TagData {
  int id = -1;
  std::string name;
  double x = 0, y = 0, size = 0;
};
struct SetStateData {
  bool ok = false;
  std::string error;
};

// A search, heuristic or alias of the planner's registry (atomplan/planner.h's
// list_searches, list_heuristics, list_aliases): its name, what it is written
// as (a search's syntax, what an alias stands for) and what it does.
struct RegistryEntry {
  std::string name, written, description;
};
std::vector<RegistryEntry> searches();
std::vector<RegistryEntry> heuristics();
std::vector<RegistryEntry> aliases();

// An image from the camera topic: 8-bit grey, row-major.
struct ImageData {
  int width = 0, height = 0;
  std::vector<unsigned char> pixels;
};

// Why a camera image of these fields cannot be taken (empty when it can):
// sides the detector takes, a row step of at least the width, every row
// inside the `bytes` of data. Checked before a byte is read.
std::string image_refusal(std::uint32_t width, std::uint32_t height, std::uint32_t step, std::size_t bytes);

// The longest time limit a plan request may ask for, in seconds (HTTP, ROS).
inline constexpr double kMaxPlanSeconds = 600;

// What the ROS layer gives the robot's loop during an execution: the arm (an
// action client), the camera (a subscription), the operator (a topic), the
// feedback (the action's), and whether the goal was cancelled.
class ExecutionIO {
 public:
  virtual ~ExecutionIO() = default;
  struct ArmResult {
    bool ok = false;
    std::string message;
    std::string fault;    // none, grasp-failed, dropped, refused
    std::string holding;  // what the gripper holds after the step, or empty
    bool reached = true;  // false: the arm did not answer
  };
  virtual ArmResult arm(const std::string& action, const std::vector<std::string>& args) = 0;
  virtual std::string holding() = 0;
  // The first image taken after the last step (waits for it); false if none comes.
  virtual bool image(ImageData& out) = 0;
  virtual std::string ask_operator(const std::string& question) = 0;
  // One event: step-start, step-end, camera, robot, operator, question, replan.
  virtual void feedback(const std::string& event, const std::string& text, const StepData& step, bool ok) = 0;
  virtual bool cancelled() = 0;
};

struct ExecuteData {
  bool reached = false;
  std::string why;
  int steps = 0, replans = 0;
};

struct Config {
  std::string scene = "examples/paper-assembly/scene.scm";  // what the camera sees (execute)
  std::string domain = "domains/manipulation.scm";
  std::string kb;     // a knowledge base URL, or empty
  std::string agent;  // the name lessons are recorded under
};

// The knowledge base, the conversation and the planner of a served robot.
// Calls are served one at a time (a mutex): the services may come from
// several threads, and a request made during an execution waits for its end.
class Core {
 public:
  // Null, with `error` set, when the domain, Link Grammar or the knowledge
  // base cannot be opened.
  static std::unique_ptr<Core> create(const Config& config, std::string& error);
  virtual ~Core() = default;

  virtual TellData tell(const std::string& text) = 0;
  // Sentences that state the goal ("SnapRing1 is on the workbench." or "Put
  // ..."): they replace the goal; the goal is unchanged when one is not understood.
  virtual TellData set_goal(const std::string& text) = 0;
  // The last change taken back; false (and `why`) when there is none.
  virtual bool undo(std::string& why) = 0;
  // Forgets every fact and the goal.
  virtual void reset() = 0;
  virtual AskData ask(const std::string& question) = 0;
  // `goal`: English, Atomese, or empty for the stored goal; `search`: an alias
  // or a search as on the command line; `seconds`: 0 for 30, at most
  // kMaxPlanSeconds (NaN, negative or more: status "bad request").
  virtual PlanData plan(const std::string& goal, const std::string& search, double seconds) = 0;
  // During an execution: the state as last read before it (no wait).
  virtual StateData state() = 0;
  virtual SetStateData set_state(const std::string& atomese) = 0;
  // What it believes, in Atomese (the `belief` topic).
  virtual std::string belief() = 0;
  // The belief as a side view (8-bit RGB, row-major): false when the facts do
  // not make a world of stacks yet (e.g. an object's place is not known), and
  // during an execution.
  virtual bool side_view(int& width, int& height, std::vector<unsigned char>& rgb) = 0;
  // The camera's calibration (from camera_info): used instead of the scene
  // file's intrinsics from now on.
  virtual void set_camera(double fx, double fy, double cx, double cy) = 0;
  // What an image shows (AprilTags to facts, as `atomplan perceive`): the
  // facts and a line per finding. Safe during an execution.
  virtual std::vector<FactData> perceive(const ImageData& image, std::vector<std::string>& report) = 0;
  // The tags in an image, for drawing them on it.
  virtual std::vector<TagData> tags(const ImageData& image) = 0;
  // Sense, plan, act toward `goal` (as plan's; empty: the stored one): the
  // paper's loop over `io`. What the operator answers joins the knowledge base.
  virtual ExecuteData execute(const std::string& goal, ExecutionIO& io) = 0;
};

// The simulated workcell (atomplan_sim_node, atomplan serve): the true world of an example
// (problem.scm), the simulated arm with seeded faults, the simulated camera.
class Workcell {
 public:
  // Null, with `error` set, when the example cannot be read.
  static std::unique_ptr<Workcell> create(const std::string& example, double fault_rate, unsigned seed,
                                          std::string& error);
  virtual ~Workcell() = default;
  virtual ExecutionIO::ArmResult execute(const std::string& action, const std::vector<std::string>& args) = 0;
  virtual std::string holding() = 0;
  // The camera's image of the world as it is now (noise and rotation seeded).
  virtual ImageData image() = 0;
  // The camera's intrinsics (the scene file's), for camera_info.
  virtual void intrinsics(double& fx, double& fy, double& cx, double& cy) = 0;
  // The world as Atomese facts (for tests and for watching).
  virtual std::string truth() = 0;
};

}  // namespace atomplan::service

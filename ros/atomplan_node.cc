// atomplan_node: the knowledge base and the planner behind ROS 1 interfaces
// (atomplan_msgs): services tell, ask, plan, get_state and set_state, the
// action execute (the paper's loop over the arm's action, the camera's topic
// and the operator's topics), and a latched topic `belief` (in Atomese). docs/ros.md has the
// table of interfaces. This file only converts messages (C++17, as ROS 1's
// headers need); src/service/service.h does the work.
//
//   atomplan_node [--domain D] [--scene S] [--kb URL] [--agent NAME]
//   (or the private parameters ~domain, ~scene, ~kb, ~agent, ~answer_timeout)
//
// A bad request (a sentence that does not parse, an unknown object, an
// unreachable goal, malformed Atomese) gets an error reply; the node keeps
// serving.
#include <actionlib/client/simple_action_client.h>
#include <actionlib/server/simple_action_server.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include <malloc.h>

#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <string>

#include <atomplan_msgs/Ask.h>
#include <atomplan_msgs/Belief.h>
#include <atomplan_msgs/ExecuteAction.h>
#include <atomplan_msgs/ManipulateAction.h>
#include <atomplan_msgs/GetState.h>
#include <atomplan_msgs/Plan.h>
#include <atomplan_msgs/SetState.h>
#include <atomplan_msgs/Tell.h>
#include <std_msgs/String.h>

#include "service/service.h"

namespace {

using namespace atomplan::service;

std::vector<atomplan_msgs::Fact> to_msgs(const std::vector<FactData>& facts) {
  std::vector<atomplan_msgs::Fact> r;
  for (const FactData& f : facts) {
    atomplan_msgs::Fact m;
    m.predicate = f.predicate;
    m.args = f.args;
    r.push_back(m);
  }
  return r;
}

atomplan_msgs::Step to_msg(const StepData& s) {
  atomplan_msgs::Step m;
  m.action = s.action;
  m.args = s.args;
  m.atomese = s.atomese;
  m.english = s.english;
  return m;
}

// The execution's world over ROS: the arm's action server (`arm`), the
// camera (`camera/image`), the operator (`question` and `answer`), and the
// execute action's feedback and preemption.
class RosExecution final : public ExecutionIO {
 public:
  using Server = actionlib::SimpleActionServer<atomplan_msgs::ExecuteAction>;
  RosExecution(ros::NodeHandle& nh, Core& core, double answer_timeout)
      : core_(core), arm_("arm", false), answer_timeout_(answer_timeout) {
    image_sub_ = nh.subscribe("camera/image", 2, &RosExecution::on_image, this);
    info_sub_ = nh.subscribe("camera/camera_info", 2, &RosExecution::on_info, this);
    seen_pub_ = nh.advertise<atomplan_msgs::Belief>("camera/facts", 1, true);
    answer_sub_ = nh.subscribe("answer", 10, &RosExecution::on_answer, this);
    question_pub_ = nh.advertise<std_msgs::String>("question", 10);
  }
  void begin(Server* server) {
    server_ = server;
    std::lock_guard<std::mutex> lock(m_);
    answers_.clear();
    // At the start of a run the latest image shows the world as it is.
    if (images_ > 0) seen_before_step_ = images_ - 1;
  }

  ArmResult arm(const std::string& action, const std::vector<std::string>& args) override {
    ArmResult r;
    if (!arm_.waitForServer(ros::Duration(10))) {
      r.reached = false;
      return r;
    }
    atomplan_msgs::ManipulateGoal g;
    g.action = action;
    g.args = args;
    {
      std::lock_guard<std::mutex> lock(m_);
      seen_before_step_ = images_;
    }
    arm_.sendGoal(g);
    if (!arm_.waitForResult(ros::Duration(60))) {
      arm_.cancelGoal();
      r.reached = false;
      return r;
    }
    auto res = arm_.getResult();
    r.ok = res->ok;
    r.message = res->message;
    r.fault = res->fault;
    r.holding = res->holding;
    holding_ = res->holding;
    return r;
  }
  std::string holding() override { return holding_; }
  bool image(ImageData& out) override {
    std::unique_lock<std::mutex> lock(m_);
    // The first image after the last step (at the start: the latest one).
    bool got = cv_.wait_for(lock, std::chrono::seconds(10), [&] { return images_ > seen_before_step_ || !ros::ok(); });
    if (!got || images_ == 0) return false;
    out = last_;
    seen_before_step_ = images_;
    return true;
  }
  std::string ask_operator(const std::string& question) override {
    std_msgs::String q;
    q.data = question;
    question_pub_.publish(q);
    std::unique_lock<std::mutex> lock(m_);
    // In slices: a preempt request notifies nothing, so it is polled.
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(answer_timeout_);
    while (answers_.empty() && ros::ok() && !cancelled() && std::chrono::steady_clock::now() < until) {
      cv_.wait_for(lock, std::chrono::milliseconds(50));
    }
    if (answers_.empty()) return "";
    std::string a = answers_.front();
    answers_.erase(answers_.begin());
    return a;
  }
  void feedback(const std::string& event, const std::string& text, const StepData& step, bool ok) override {
    if (server_ == nullptr) return;
    atomplan_msgs::ExecuteFeedback f;
    f.event = event;
    f.text = text;
    f.step = to_msg(step);
    f.ok = ok;
    server_->publishFeedback(f);
  }
  bool cancelled() override { return server_ != nullptr && (server_->isPreemptRequested() || !ros::ok()); }

 private:
  void on_image(const sensor_msgs::ImageConstPtr& msg) {
    if (msg->encoding != "mono8") {
      ROS_WARN_THROTTLE(10, "atomplan_node: camera/image must be mono8, not %s", msg->encoding.c_str());
      return;
    }
    // The image's fields checked against its bytes before one is read (any
    // node on the graph may publish).
    if (const std::string why = image_refusal(msg->width, msg->height, msg->step, msg->data.size()); !why.empty()) {
      ROS_WARN_THROTTLE(10, "atomplan_node: camera/image refused: %s", why.c_str());
      return;
    }
    ImageData img;
    img.width = static_cast<int>(msg->width);
    img.height = static_cast<int>(msg->height);
    img.pixels.resize(static_cast<std::size_t>(msg->width) * msg->height);
    for (std::uint32_t y = 0; y < msg->height; ++y) {
      std::copy_n(msg->data.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(y) * msg->step), msg->width,
                  img.pixels.begin() + static_cast<std::ptrdiff_t>(y * msg->width));
    }
    // What the image shows, as facts (as `atomplan perceive`).
    std::vector<std::string> report;
    atomplan_msgs::Belief seen;
    seen.facts = to_msgs(core_.perceive(img, report));
    seen_pub_.publish(seen);
    std::lock_guard<std::mutex> lock(m_);
    last_ = std::move(img);
    ++images_;
    cv_.notify_all();
  }
  void on_info(const sensor_msgs::CameraInfoConstPtr& msg) {
    if (msg->K[0] > 0 && msg->K[4] > 0) core_.set_camera(msg->K[0], msg->K[4], msg->K[2], msg->K[5]);
  }
  void on_answer(const std_msgs::StringConstPtr& msg) {
    std::lock_guard<std::mutex> lock(m_);
    answers_.push_back(msg->data);
    cv_.notify_all();
  }

  Core& core_;
  actionlib::SimpleActionClient<atomplan_msgs::ManipulateAction> arm_;
  double answer_timeout_;
  ros::Subscriber image_sub_, info_sub_, answer_sub_;
  ros::Publisher question_pub_, seen_pub_;
  Server* server_ = nullptr;
  std::mutex m_;
  std::condition_variable cv_;
  ImageData last_;
  unsigned long images_ = 0, seen_before_step_ = 0;
  std::vector<std::string> answers_;
  std::string holding_;
};

class RosNode {
 public:
  RosNode(ros::NodeHandle& nh, Core& core, double answer_timeout)
      : core_(core),
        execution_(nh, core, answer_timeout),
        execute_(nh, "execute", [this](const atomplan_msgs::ExecuteGoalConstPtr& g) { execute(g); }, false) {
    execute_.start();
    belief_ = nh.advertise<std_msgs::String>("belief", 1, true);
    belief_facts_ = nh.advertise<atomplan_msgs::Belief>("belief/facts", 1, true);
    side_view_ = nh.advertise<sensor_msgs::Image>("belief/side_view", 1, true);
    services_.push_back(nh.advertiseService("tell", &RosNode::tell, this));
    services_.push_back(nh.advertiseService("ask", &RosNode::ask, this));
    services_.push_back(nh.advertiseService("plan", &RosNode::plan, this));
    services_.push_back(nh.advertiseService("get_state", &RosNode::get_state, this));
    services_.push_back(nh.advertiseService("set_state", &RosNode::set_state, this));
    publish_belief();
  }

 private:
  void publish_belief() {
    std_msgs::String m;
    m.data = core_.belief();
    belief_.publish(m);
    StateData d = core_.state();
    atomplan_msgs::Belief b;
    b.facts = to_msgs(d.facts);
    b.goal = to_msgs(d.goal);
    belief_facts_.publish(b);
    sensor_msgs::Image img;
    int w = 0, h = 0;
    std::vector<unsigned char> rgb;
    if (core_.side_view(w, h, rgb)) {
      img.header.stamp = ros::Time::now();
      img.header.frame_id = "atomplan_side_view";
      img.width = static_cast<std::uint32_t>(w);
      img.height = static_cast<std::uint32_t>(h);
      img.encoding = "rgb8";
      img.step = img.width * 3;
      img.data = std::move(rgb);
      side_view_.publish(img);
    }
  }
  bool tell(atomplan_msgs::Tell::Request& req, atomplan_msgs::Tell::Response& res) {
    TellData d = core_.tell(req.text);
    res.understood = d.understood;
    res.replies = d.replies;
    res.facts = to_msgs(d.facts);
    res.goal = to_msgs(d.goal);
    res.error = d.error;
    publish_belief();
    return true;
  }
  bool ask(atomplan_msgs::Ask::Request& req, atomplan_msgs::Ask::Response& res) {
    AskData d = core_.ask(req.question);
    res.understood = d.understood;
    res.answer = d.answer;
    res.error = d.error;
    return true;
  }
  bool plan(atomplan_msgs::Plan::Request& req, atomplan_msgs::Plan::Response& res) {
    PlanData d = core_.plan(req.goal, req.search, req.time_limit);
    res.solved = d.solved;
    res.status = d.status;
    for (const StepData& s : d.steps) res.steps.push_back(to_msg(s));
    res.reason_kinds = d.reason_kinds;
    res.reasons = d.reasons;
    res.from_memory = d.from_memory;
    res.seconds = d.seconds;
    return true;
  }
  bool get_state(atomplan_msgs::GetState::Request&, atomplan_msgs::GetState::Response& res) {
    StateData d = core_.state();
    res.atomese = d.atomese;
    res.facts = to_msgs(d.facts);
    res.goal = to_msgs(d.goal);
    return true;
  }
  bool set_state(atomplan_msgs::SetState::Request& req, atomplan_msgs::SetState::Response& res) {
    SetStateData d = core_.set_state(req.atomese);
    res.ok = d.ok;
    res.error = d.error;
    publish_belief();
    return true;
  }

  void execute(const atomplan_msgs::ExecuteGoalConstPtr& goal) {
    execution_.begin(&execute_);
    ExecuteData d = core_.execute(goal->goal, execution_);
    publish_belief();
    atomplan_msgs::ExecuteResult r;
    r.reached = d.reached;
    r.why = d.why;
    r.steps = d.steps;
    r.replans = d.replans;
    if (d.why == "cancelled") {
      execute_.setPreempted(r);
    } else if (d.reached) {
      execute_.setSucceeded(r);
    } else {
      execute_.setAborted(r, d.why);
    }
  }

  Core& core_;
  RosExecution execution_;
  actionlib::SimpleActionServer<atomplan_msgs::ExecuteAction> execute_;
  ros::Publisher belief_, belief_facts_, side_view_;
  std::vector<ros::ServiceServer> services_;
};

}  // namespace

int main(int argc, char** argv) {
  // One malloc arena: requests are served one at a time anyway, and glibc's
  // per-thread arenas (one per spinner thread) would otherwise grow the
  // resident memory for many thousands of calls before it levels off.
  mallopt(M_ARENA_MAX, 1);
  ros::init(argc, argv, "atomplan");  // takes the ROS remappings out of argv
  Config config;
  ros::NodeHandle pnh("~");
  pnh.param<std::string>("domain", config.domain, config.domain);
  pnh.param<std::string>("kb", config.kb, config.kb);
  pnh.param<std::string>("agent", config.agent, config.agent);
  pnh.param<std::string>("scene", config.scene, config.scene);
  double answer_timeout = 60;
  pnh.param<double>("answer_timeout", answer_timeout, answer_timeout);
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto value = [&](std::string& into) {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "atomplan_node: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      into = argv[++i];
    };
    if (a == "--domain") {
      value(config.domain);
    } else if (a == "--kb") {
      value(config.kb);
    } else if (a == "--agent") {
      value(config.agent);
    } else if (a == "--scene") {
      value(config.scene);
    } else if (a == "--help" || a == "-h") {
      std::printf(
          "atomplan_node [--domain D] [--scene S] [--kb URL] [--agent NAME]: the knowledge base and the planner\n"
          "as ROS services (tell, ask, plan, get_state, set_state), the action `execute` (sense, plan, act over\n"
          "the `arm` action, `camera/image` and the operator's `question`/`answer` topics) and a latched topic\n"
          "`belief`; the options are also the private parameters ~domain, ~scene, ~kb, ~agent (and\n"
          "~answer_timeout, seconds). docs/ros.md lists the interfaces.\n");
      return 0;
    } else {
      std::fprintf(stderr, "atomplan_node: unknown option '%s' (see --help)\n", a.c_str());
      return 2;
    }
  }
  std::string error;
  auto core = Core::create(config, error);
  if (!core) {
    std::fprintf(stderr, "atomplan_node: %s\n", error.c_str());
    return 2;
  }
  ros::NodeHandle nh;
  // What the plan service's `search` may name (the planner's registry), as
  // private parameters: ~searches (their syntax), ~heuristics, ~aliases.
  auto written = [](const std::vector<RegistryEntry>& entries) {
    std::vector<std::string> out;
    for (const RegistryEntry& e : entries) out.push_back(e.written);
    return out;
  };
  pnh.setParam("searches", written(searches()));
  pnh.setParam("heuristics", written(heuristics()));
  std::vector<std::string> alias_names;
  for (const RegistryEntry& a : aliases()) alias_names.push_back(a.name);
  pnh.setParam("aliases", alias_names);
  RosNode node(nh, *core, answer_timeout);
  ROS_INFO("atomplan_node: serving");
  // Several threads: a service call waiting for an execution must not stop
  // the arm's results and the camera's images from coming in.
  ros::AsyncSpinner spinner(4);
  spinner.start();
  ros::waitForShutdown();
  return 0;
}

// atomplan_node: the knowledge base and the planner behind ROS 1 interfaces
// (atomplan_msgs): services tell, ask, plan, get_state and set_state, and a
// latched topic `belief` (what it believes, in Atomese). README "ROS" has the
// table of interfaces. This file only converts messages (C++17, as ROS 1's
// headers need); node_core.cc does the work.
//
//   atomplan_node [--domain D] [--kb URL] [--agent NAME]
//   (or the private parameters ~domain, ~kb, ~agent)
//
// A bad request (a sentence that does not parse, an unknown object, an
// unreachable goal, malformed Atomese) gets an error reply; the node keeps
// serving.
#include <ros/ros.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include <atomplan_msgs/Ask.h>
#include <atomplan_msgs/GetState.h>
#include <atomplan_msgs/Plan.h>
#include <atomplan_msgs/SetState.h>
#include <atomplan_msgs/Tell.h>
#include <std_msgs/String.h>

#include "node_core.h"

namespace {

using namespace atomplan::rosnode;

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

class RosNode {
 public:
  RosNode(ros::NodeHandle& nh, Core& core) : core_(core) {
    belief_ = nh.advertise<std_msgs::String>("belief", 1, true);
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
    for (const StepData& s : d.steps) {
      atomplan_msgs::Step m;
      m.action = s.action;
      m.args = s.args;
      m.atomese = s.atomese;
      res.steps.push_back(m);
    }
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

  Core& core_;
  ros::Publisher belief_;
  std::vector<ros::ServiceServer> services_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "atomplan");  // takes the ROS remappings out of argv
  Config config;
  ros::NodeHandle pnh("~");
  pnh.param<std::string>("domain", config.domain, config.domain);
  pnh.param<std::string>("kb", config.kb, config.kb);
  pnh.param<std::string>("agent", config.agent, config.agent);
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
    } else if (a == "--help" || a == "-h") {
      std::printf(
          "atomplan_node [--domain D] [--kb URL] [--agent NAME]: the knowledge base and the planner as ROS\n"
          "services (tell, ask, plan, get_state, set_state) and a latched topic `belief`; the options are also\n"
          "the private parameters ~domain, ~kb and ~agent. README \"ROS\" lists the interfaces.\n");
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
  RosNode node(nh, *core);
  ROS_INFO("atomplan_node: serving");
  ros::spin();
  return 0;
}

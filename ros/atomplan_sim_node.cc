// atomplan_sim_node: the simulated workcell as ROS 1 (atomplan_msgs): the
// arm as an action server `arm` (pickup, place, stack, unstack, with seeded
// faults), the camera publishing `camera/image` (mono8) and
// `camera/camera_info` at the start and after every step, and the true world
// on `truth` (Atomese facts; a real workcell has none). A real arm and camera
// replace this node without changing atomplan_node. C++17 (ROS 1's headers);
// src/service/service.h's Workcell does the work.
//
//   atomplan_sim_node [--example DIR] [--fault-rate R] [--seed S]
#include <actionlib/server/simple_action_server.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <std_msgs/String.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include <atomplan_msgs/ManipulateAction.h>

#include "service/service.h"

namespace {

using atomplan::service::ImageData;
using atomplan::service::Workcell;

class SimNode {
 public:
  SimNode(ros::NodeHandle& nh, Workcell& cell)
      : cell_(cell), arm_(nh, "arm", [this](const atomplan_msgs::ManipulateGoalConstPtr& g) { act(g); }, false) {
    image_ = nh.advertise<sensor_msgs::Image>("camera/image", 1, true);
    info_ = nh.advertise<sensor_msgs::CameraInfo>("camera/camera_info", 1, true);
    truth_ = nh.advertise<std_msgs::String>("truth", 1, true);
    publish();
    arm_.start();
  }

 private:
  void publish() {
    ImageData d = cell_.image();
    sensor_msgs::Image img;
    img.header.stamp = ros::Time::now();
    img.header.seq = ++seq_;
    img.header.frame_id = "camera";
    img.width = static_cast<std::uint32_t>(d.width);
    img.height = static_cast<std::uint32_t>(d.height);
    img.encoding = "mono8";
    img.step = img.width;
    img.data.assign(d.pixels.begin(), d.pixels.end());
    sensor_msgs::CameraInfo info;
    info.header = img.header;
    info.width = img.width;
    info.height = img.height;
    double fx = 0, fy = 0, cx = 0, cy = 0;
    cell_.intrinsics(fx, fy, cx, cy);
    info.distortion_model = "plumb_bob";
    info.D.assign(5, 0.0);
    info.K = {fx, 0, cx, 0, fy, cy, 0, 0, 1};
    info.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    info.P = {fx, 0, cx, 0, 0, fy, cy, 0, 0, 0, 1, 0};
    std_msgs::String t;
    t.data = cell_.truth();
    truth_.publish(t);
    info_.publish(info);
    image_.publish(img);
  }
  void act(const atomplan_msgs::ManipulateGoalConstPtr& goal) {
    auto r = cell_.execute(goal->action, goal->args);
    publish();  // the image of the world after the step, before the result
    atomplan_msgs::ManipulateResult res;
    res.ok = r.ok;
    res.message = r.message;
    res.fault = r.fault;
    res.holding = r.holding;
    arm_.setSucceeded(res);
  }

  Workcell& cell_;
  actionlib::SimpleActionServer<atomplan_msgs::ManipulateAction> arm_;
  ros::Publisher image_, info_, truth_;
  std::uint32_t seq_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "atomplan_sim");
  std::string example = "examples/paper-assembly";
  double fault_rate = 0;
  int seed = 1;
  ros::NodeHandle pnh("~");
  pnh.param<std::string>("example", example, example);
  pnh.param<double>("fault_rate", fault_rate, fault_rate);
  pnh.param<int>("seed", seed, seed);
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "atomplan_sim_node: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--example") {
      example = value();
    } else if (a == "--fault-rate") {
      fault_rate = std::atof(value().c_str());
    } else if (a == "--seed") {
      seed = std::atoi(value().c_str());
    } else if (a == "--help" || a == "-h") {
      std::printf(
          "atomplan_sim_node [--example DIR] [--fault-rate R] [--seed S]: the simulated workcell of an example\n"
          "(scene.scm, problem.scm): the action server `arm`, the topics camera/image, camera/camera_info and\n"
          "truth; also the private parameters ~example, ~fault_rate, ~seed.\n");
      return 0;
    } else {
      std::fprintf(stderr, "atomplan_sim_node: unknown option '%s' (see --help)\n", a.c_str());
      return 2;
    }
  }
  if (!(fault_rate >= 0 && fault_rate <= 0.9)) {
    std::fprintf(stderr, "atomplan_sim_node: --fault-rate must be from 0 to 0.9\n");
    return 2;
  }
  std::string error;
  auto cell = Workcell::create(example, fault_rate, static_cast<unsigned>(seed), error);
  if (!cell) {
    std::fprintf(stderr, "atomplan_sim_node: %s\n", error.c_str());
    return 2;
  }
  ros::NodeHandle nh;
  SimNode node(nh, *cell);
  ROS_INFO("atomplan_sim_node: the workcell is ready");
  ros::spin();
  return 0;
}

// The served robot's core (service.h's Core), internal to the service: its
// conversation and knowledge base (core.cc) and its sense-plan-act runs
// (execution.cc).
#pragma once

#include "service/service.h"

#include <chrono>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "atomese/reader.h"
#include "atomese/writer.h"
#include "language/shared_belief.h"
#include "util/data_file.h"
#include "facts/fact.h"
#include "language/dialogue.h"
#include "language/explain.h"
#include "language/english.h"
#include "language/link_parser.h"
#include "pictures/pictures.h"
#include "atomplan/planner.h"
#include "perception/camera.h"
#include "perception/perception.h"
#include "perception/scene.h"
#include "robot/loop.h"
#include "robot/manipulator.h"
#include "world/world.h"
#ifdef ATOMPLAN_HAVE_PERSIST
#include "persist/lessons.h"
#include "persist/store.h"
#endif


namespace atomplan::service {

using facts::Fact;

std::vector<FactData> to_data(const std::vector<Fact>& facts);

class CoreImpl final : public Core {
 public:
  CoreImpl(Config o, std::unique_ptr<language::LinkParser> parser)
      : o_(std::move(o)), parser_(std::move(parser)), interpreter_(*parser_), dialogue_(interpreter_) {}
  // Reads the scene, opens the knowledge base, takes its belief.
  Status start();

  // The conversation and the knowledge base (core.cc).
  TellData tell(const std::string& text) override;
  TellData set_goal(const std::string& text) override;
  bool undo(std::string& why) override;
  void reset() override;
  AskData ask(const std::string& question) override;
  PlanData plan(const std::string& goal_text, const std::string& search, double seconds) override;
  StateData state() override;
  SetStateData set_state(const std::string& atomese) override;
  std::string belief() override { return state().atomese; }
  // The camera (core.cc).
  bool side_view(int& width, int& height, std::vector<unsigned char>& rgb) override;
  void set_camera(double fx, double fy, double cx, double cy) override;
  std::vector<FactData> perceive(const ImageData& img, std::vector<std::string>& report) override;
  std::vector<TagData> tags(const ImageData& img) override;
  // A run (execution.cc).
  ExecuteData execute(const std::string& goal_text, ExecutionIO& io) override;

 private:
  // The domain's names, which sentences may use besides the facts' own.
  std::vector<std::string> domain_names();
  // The goal of a plan request: English, Atomese, or the stored one.
  // The goals to reach in turn (one unless the goal was given in order).
  Result<std::vector<std::vector<Fact>>> goal_of(const std::string& text);
  // The scene with the camera's calibration, if one came.
  perception::Scene current_scene();
  // During a run (execution.cc): the operator's answers kept, and at its
  // end what the robot believes.
  Status keep_answers(const facts::Belief& after);
  void keep_final_belief(const robot::LoopReport& r, ExecutionIO& io);
  struct Intrinsics {
    double fx, fy, cx, cy;
  };

  Config o_;
  perception::Scene scene_;
  std::mutex snapshot_mutex_;
  StateData snapshot_;
  std::mutex camera_mutex_;
  std::optional<Intrinsics> camera_;
  std::unique_ptr<language::LinkParser> parser_;
  language::Interpreter interpreter_;
  language::Dialogue dialogue_;
#ifdef ATOMPLAN_HAVE_PERSIST
  std::unique_ptr<persist::Store> store_;
#endif
  std::optional<language::SharedBelief> belief_;
  std::vector<std::string> names_;
  language::ExplanationContext explained_;  // the last plan and refusal, for "Why?" and "Why not?"
  std::recursive_mutex mutex_;  // execute holds it for the run; its on_told takes it again
};


}  // namespace atomplan::service

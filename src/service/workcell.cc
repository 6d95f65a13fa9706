// The simulated workcell (service.h's Workcell): the true world of an
// example, the simulated arm with seeded faults, the simulated camera.
#include "service/core_impl.h"

namespace atomplan::service {

std::string image_refusal(std::uint32_t width, std::uint32_t height, std::uint32_t step, std::size_t bytes) {
  using perception::kMaxImageSide;
  using perception::kMinImageSide;
  if (width < kMinImageSide || height < kMinImageSide || width > kMaxImageSide || height > kMaxImageSide) {
    return "an image of " + std::to_string(width) + "x" + std::to_string(height) + " (each side from " +
           std::to_string(kMinImageSide) + " to " + std::to_string(kMaxImageSide) + ")";
  }
  if (step < width) return "a row step of " + std::to_string(step) + " bytes, under the width " + std::to_string(width);
  if (bytes < static_cast<std::size_t>(step) * height) {
    const std::size_t wanted = static_cast<std::size_t>(step) * height;
    return std::to_string(bytes) + " bytes of data, not the " + std::to_string(wanted) + " its step and height say";
  }
  return "";
}

class WorkcellImpl final : public Workcell {
 public:
  WorkcellImpl(perception::Scene scene, world::World truth, double fault_rate, unsigned seed)
      : scene_(std::move(scene)), arm_(std::move(truth), fault_rate, seed), seed_(seed) {}
  ExecutionIO::ArmResult execute(const std::string& action, const std::vector<std::string>& args) override {
    robot::CommandResult r = arm_.execute(robot::Command{action, args});
    using F = robot::CommandResult::Fault;
    ExecutionIO::ArmResult a;
    a.ok = r.ok;
    a.message = r.message;
    a.fault = r.fault == F::kGraspFailed ? "grasp-failed"
              : r.fault == F::kDropped   ? "dropped"
              : r.fault == F::kRefused   ? "refused"
                                         : "none";
    a.holding = holding();
    return a;
  }
  std::string holding() override { return arm_.holding().value_or(""); }
  ImageData image() override {
    auto img = perception::render_camera(arm_.truth(), scene_, {2.0, 0.15, seed_ + ++shots_});
    ImageData d;
    if (!img) return d;
    d.width = img->width;
    d.height = img->height;
    d.pixels.assign(img->pixels.begin(), img->pixels.end());
    return d;
  }
  void intrinsics(double& fx, double& fy, double& cx, double& cy) override {
    fx = scene_.fx;
    fy = scene_.fy;
    cx = scene_.cx;
    cy = scene_.cy;
  }
  std::string truth() override {
    atomspace::AtomSpace kb;
    std::string s;
    for (const Fact& f : arm_.truth().facts()) s += atomese::write_compact(kb, facts::fact_atom(kb, f)) + "\n";
    return s;
  }

 private:
  perception::Scene scene_;
  robot::SimulatedManipulator arm_;
  unsigned seed_;
  unsigned shots_ = 0;
};

std::unique_ptr<Workcell> Workcell::create(const std::string& example, double fault_rate, unsigned seed,
                                           std::string& error) {
  const std::string dir = data_file(example);
  auto scene = perception::Scene::load(dir + "/scene.scm");
  if (!scene) {
    error = scene.error().to_string();
    return nullptr;
  }
  auto file = facts::read_fact_file(dir + "/problem.scm");
  if (!file) {
    error = file.error().to_string();
    return nullptr;
  }
  auto truth = world::World::from_facts(file->facts);
  if (!truth) {
    error = dir + "/problem.scm: " + truth.error().message;
    return nullptr;
  }
  return std::make_unique<WorkcellImpl>(std::move(scene.value()), std::move(truth.value()), fault_rate, seed);
}

}  // namespace atomplan::service

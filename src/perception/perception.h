// Seeing the workcell: AprilTag detection (the apriltag library, tag36h11)
// and what the detections mean for the planner.
//
// A camera looking down sees only the top cube of each stack. From each
// detection: which object (the scene's tag table; unknown tags are reported,
// never guessed), which surface (the image region holding the tag's centre),
// and how high the stack is (the tag's distance: the top face
// of a stack of n cubes is n cube sizes nearer the camera). A top cube on
// level 0 rests on its surface; one higher rests on something the camera
// cannot see, and the objects nobody saw are missing.
//
// complete_belief() fills what the camera cannot see from what the operator
// said: the object under a seen top is the one the operator names, and the
// bottom of a stack rests on the stack's surface. What the operator says
// against the camera is reported, and the camera wins unless the operator
// insists.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "facts/fact.h"
#include "perception/camera.h"
#include "perception/scene.h"
#include "world/world.h"

namespace atomplan::perception {

using facts::Fact;

struct Detection {
  int id = -1;
  double x = 0, y = 0;     // centre, pixels
  double distance = 0;     // metres, from the tag's pose
  int hamming = 0;         // corrected bits
};
// Safe to call from several threads (the detections themselves run one at a time).
std::vector<Detection> detect_tags(const GrayImage& image, const Scene& scene);

struct Sighting {
  std::string object, surface;
  int level = 0;  // 0: on the surface
  int tag = -1;
  double x = 0;
};

struct Percept {
  std::vector<Sighting> seen;          // left to right within each surface
  std::vector<int> unknown_tags;       // seen, but not in the scene file
  std::vector<std::string> outside;    // objects seen outside every surface
  std::vector<std::string> missing;    // the scene's objects nobody saw
  std::vector<Fact> facts() const;     // what the image shows: on(X, S) at level 0, clear(X)
  std::vector<std::string> report() const;  // a line per finding
};
Percept perceive(const std::vector<Detection>& detections, const Scene& scene);
// Camera and perception in one: render `world`, detect, perceive.
Result<Percept> observe(const world::World& world, const Scene& scene, const CameraOptions& options = {});

struct Belief {
  world::World world;
  std::vector<std::string> notes;      // inferences and conflicts, in English
  std::vector<std::string> unplaced;   // objects still nowhere
  bool complete() const { return unplaced.empty(); }
};
// The surfaces of `world` in the camera's reading order: the scene's regions
// row by row from the top (regions whose heights overlap are a row), left to
// right in a row; surfaces without a region keep their order after them.
// A side view drawn from the world then shows them as the camera does.
void order_as_seen(world::World& world, const Scene& scene);

// What the camera shows against a told fact on(X, Y) about an object it
// sees: "I see X on S, not on Y." (or "stacked in S"), as complete_belief
// decides it; nothing when they agree or the camera does not see X.
std::optional<std::string> seen_otherwise(const Percept& p, const Scene& scene, const Fact& told);

// The state the robot believes in: the percept, completed with the
// operator's facts (`told`); `held` is what the gripper reports holding.
Belief complete_belief(const Percept& p, const Scene& scene, const std::vector<Fact>& told,
                       const std::optional<std::string>& held = std::nullopt, bool insist = false);

}  // namespace atomplan::perception

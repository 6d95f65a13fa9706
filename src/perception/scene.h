// What the robot knows about its workcell before it looks: which AprilTag
// (tag36h11 id) is on which object, where each fixed surface lies in the
// camera image, the camera's intrinsics and height above the surfaces, the
// sizes of tags and cubes, and the kinds of things. Read from Atomese:
//
//   (Evaluation (Predicate "tag") (List (Number 0) (Concept "SnapRing1")))
//   (Evaluation (Predicate "region") (List (Concept "RedBin") (Number x0) (Number y0) (Number x1) (Number y1)))
//   (Evaluation (Predicate "camera") (List (Number fx) (Number fy) (Number cx) (Number cy) (Number height_m)))
//   (Evaluation (Predicate "image-size") (List (Number width) (Number height)))
//   (Evaluation (Predicate "tag-size") (Number 0.03))     ; the tag's black square, metres
//   (Evaluation (Predicate "cube-size") (Number 0.05))    ; metres
//   (Inheritance (Concept "RedBin") (Concept "fixed-object")) ...
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "facts/fact.h"
#include "atomplan/result.h"

namespace atomplan::perception {

struct Region {
  std::string surface;
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // pixels
  bool contains(double x, double y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
};

// The largest id of the tag36h11 family (587 codes).
inline constexpr int kMaxTagId = 586;

struct Scene {
  std::map<int, std::string> tags;  // tag id -> object
  std::vector<Region> regions;
  double fx = 900, fy = 900, cx = 640, cy = 240, camera_height = 1.0;
  int width = 1280, height = 480;
  double tag_size = 0.03, cube_size = 0.05;
  std::vector<facts::Fact> kinds;  // is-a facts

  static Result<Scene> load(const std::string& path);
  // The same from the file's text; `path` names it in messages.
  static Result<Scene> parse(std::string_view text, const std::string& path);
  int tag_of(const std::string& object) const;  // -1 if none
  const Region* region_of(const std::string& surface) const;
};

}  // namespace atomplan::perception

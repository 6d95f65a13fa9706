// Pictures a person reads at a glance: a side view of a world of stacks
// (each surface a shelf, each object a labelled box, the gripper above with
// what it holds) and a storyboard of a plan, one frame per step. PNG via
// cairo.
#pragma once

#include <string>
#include <vector>

#include "atomplan/result.h"
#include "world/world.h"

namespace atomplan::pictures {

Status draw_state(const world::World& world, const std::string& title, const std::string& path);
// The same side view in memory: 8-bit RGB, row-major (e.g. a ROS image).
struct RgbImage {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
};
Result<RgbImage> render_state(const world::World& world, const std::string& title);
Status write_png(const RgbImage& image, const std::string& path);
// The same PNG in memory (no file: a server sends it as it is).
Result<std::string> encode_png(const RgbImage& image);
// Frames in a grid, `columns` wide, each with its title.
Status draw_storyboard(const std::vector<world::World>& frames, const std::vector<std::string>& titles,
                       const std::string& path, int columns = 3);

}  // namespace atomplan::pictures

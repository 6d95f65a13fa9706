// Pictures a person reads at a glance: a side view of a world of stacks
// (each surface a shelf, each object a labelled box, the gripper above with
// what it holds) and a storyboard of a plan, one frame per step. PNG via
// cairo.
#pragma once

#include <string>
#include <vector>

#include "util/result.h"
#include "world/world.h"

namespace atomplan::pictures {

Status draw_state(const world::World& world, const std::string& title, const std::string& path);
// Frames in a grid, `columns` wide, each with its title.
Status draw_storyboard(const std::vector<world::World>& frames, const std::vector<std::string>& titles,
                       const std::string& path, int columns = 3);

}  // namespace atomplan::pictures

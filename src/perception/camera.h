// The simulated camera: a world of stacks rendered top-down, as a camera
// above the workcell sees it. Each surface is its image region; each stack
// shows only its top cube, with the cube's real tag36h11 marker drawn from
// the family's code bits; a higher stack is nearer the camera and looks
// larger (a pinhole camera). Optional rotation of the markers and pixel noise,
// from a seed, make the images less ideal. Grey images, PNG via cairo.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "perception/scene.h"
#include "atomplan/result.h"
#include "world/world.h"

namespace atomplan::perception {

struct GrayImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;  // row-major
};

struct CameraOptions {
  double noise = 0;        // standard deviation of the pixel noise, grey levels
  double max_rotation = 0;  // radians: each marker is turned by up to this much
  unsigned seed = 1;
};

// Renders `world`; an error if an object has no tag or a surface no region.
Result<GrayImage> render_camera(const world::World& world, const Scene& scene, const CameraOptions& options = {});
Status write_png(const GrayImage& image, const std::string& path);
// The same PNG in memory (no file: a server sends it as it is).
Result<std::string> encode_png(const GrayImage& image);
// Images the detector takes: apriltag needs some pixels to work on, and a
// camera frame larger than this is refused rather than decoded.
inline constexpr std::uint32_t kMinImageSide = 16;
inline constexpr std::uint32_t kMaxImageSide = 8192;
Result<GrayImage> read_png(const std::string& path);

}  // namespace atomplan::perception

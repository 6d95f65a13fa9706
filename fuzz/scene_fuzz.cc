// Fuzz target: the scene reader (tags, regions, camera, sizes): a scene is
// read with every field checked, or refused naming the field.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "perception/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace atomplan::perception;
  auto scene = Scene::parse(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz-scene.scm");
  if (!scene) return 0;
  const Scene& s = scene.value();
  if (!(s.cube_size > 0) || !(s.tag_size > 0) || !(s.camera_height > 0) || !std::isfinite(s.fx)) __builtin_trap();
  return 0;
}

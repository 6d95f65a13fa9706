// Fuzz target: the perception path, from PNG bytes to facts: decoding (with
// the size read from the header first), AprilTag detection and the scene's
// interpretation of what is seen.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "perception/camera.h"
#include "perception/perception.h"
#include "perception/scene.h"

#ifndef ATOMPLAN_SOURCE_DIR
#error "ATOMPLAN_SOURCE_DIR must name the project's folder"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace atomplan::perception;
  static const Scene scene = [] {
    auto s = Scene::load(std::string(ATOMPLAN_SOURCE_DIR) + "/examples/paper-assembly/scene.scm");
    if (!s) __builtin_trap();
    return s.value();
  }();
  static const std::string path = "/tmp/atomplan-png-fuzz-" + std::to_string(getpid()) + ".png";
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  auto image = read_png(path);
  if (image) (void)detect_tags(image.value(), scene);
  return 0;
}

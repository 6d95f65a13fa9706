#include "perception/scene.h"

#include <cmath>
#include <cstdlib>

#include "atomese/reader.h"
#include "atomese/writer.h"
#include "perception/camera.h"
#include "query/executor.h"

namespace atomplan::perception {
namespace {
namespace types = atomspace::types;
}

Result<Scene> Scene::load(const std::string& path) {
  Result<std::string> text = atomese::read_file(path);
  if (!text) return text.error();
  return parse(text.value(), path);
}

Result<Scene> Scene::parse(std::string_view text, const std::string& path) {
  atomspace::AtomSpace kb;
  atomese::Evaluator eval(kb, query::cog_execute());
  std::vector<atomspace::Handle> top;
  eval.set_top_level_sink([&](atomspace::Handle h) { top.push_back(h); });
  if (Status st = eval.load_string(text, path); !st) return st.error();
  Scene s;
  s.regions.clear();
  auto number = [&](atomspace::Handle h, double& out) {
    if (kb.type(h) != types::kNumberNode) return false;
    out = std::strtod(std::string(kb.name(h)).c_str(), nullptr);
    return true;
  };
  for (atomspace::Handle h : top) {
    if (auto f = facts::atom_fact(kb, h); f && f->predicate == "is-a") {
      s.kinds.push_back(*f);
      continue;
    }
    if (kb.type(h) != types::kEvaluationLink || kb.outgoing(h).size() != 2) continue;
    const std::string pred(kb.name(kb.outgoing(h)[0]));
    atomspace::Handle arg = kb.outgoing(h)[1];
    std::vector<atomspace::Handle> args;
    if (kb.type(arg) == types::kListLink) {
      args.assign(kb.outgoing(arg).begin(), kb.outgoing(arg).end());
    } else {
      args.push_back(arg);
    }
    std::vector<double> nums;
    for (atomspace::Handle a : args) {
      double d = 0;
      if (number(a, d)) nums.push_back(d);
    }
    auto bad = [&](const std::string& what) { return Error{path + ": " + pred + " needs " + what}; };
    // Every number is finite; sizes are positive (a 0 or NaN size gives wrong facts, not an error, downstream).
    for (double d : nums) {
      if (!std::isfinite(d)) return bad("finite numbers (" + pred + " holds a NaN or an infinity)");
    }
    auto positive = [&](double d) { return d > 0 && d < 1e6; };
    if (pred == "tag") {
      if (args.size() != 2 || nums.size() != 1 || kb.type(args[1]) != types::kConceptNode) return bad("(List (Number id) (Concept name))");
      if (nums[0] < 0 || nums[0] > kMaxTagId || nums[0] != std::floor(nums[0])) {
        return bad("a tag id from 0 to " + std::to_string(kMaxTagId) + " (tag36h11), not " + atomese::format_number(nums[0]));
      }
      const std::string name(kb.name(args[1]));
      if (auto [it, fresh] = s.tags.try_emplace(static_cast<int>(nums[0]), name); !fresh) {
        return bad("one object per tag id: id " + atomese::format_number(nums[0]) + " is both " + it->second + " and " + name);
      }
    } else if (pred == "region") {
      if (args.size() != 5 || nums.size() != 4) return bad("(List (Concept surface) x0 y0 x1 y1)");
      s.regions.push_back(Region{std::string(kb.name(args[0])), nums[0], nums[1], nums[2], nums[3]});
    } else if (pred == "camera") {
      if (nums.size() != 5) return bad("five numbers: fx fy cx cy height");
      if (!positive(nums[0]) || !positive(nums[1]) || !positive(nums[4])) {
        return bad("a positive focal length (fx, fy) and a positive height");
      }
      s.fx = nums[0], s.fy = nums[1], s.cx = nums[2], s.cy = nums[3], s.camera_height = nums[4];
    } else if (pred == "image-size") {
      if (nums.size() != 2) return bad("two numbers: width height");
      for (double d : nums) {
        if (d < kMinImageSide || d > kMaxImageSide || d != std::floor(d)) {
          return bad("a width and a height in whole pixels from " + std::to_string(kMinImageSide) + " to " +
                     std::to_string(kMaxImageSide));
        }
      }
      s.width = static_cast<int>(nums[0]), s.height = static_cast<int>(nums[1]);
    } else if (pred == "tag-size") {
      if (nums.size() != 1 || !positive(nums[0])) return bad("a positive number");
      s.tag_size = nums[0];
    } else if (pred == "cube-size") {
      if (nums.size() != 1 || !positive(nums[0])) return bad("a positive number");
      s.cube_size = nums[0];
    }
  }
  if (s.tags.empty()) return Error{path + ": no (Evaluation (Predicate \"tag\") ...): which tag is which object?"};
  if (s.regions.empty()) return Error{path + ": no (Evaluation (Predicate \"region\") ...): where are the surfaces?"};
  return s;
}

int Scene::tag_of(const std::string& object) const {
  for (const auto& [id, name] : tags) {
    if (name == object) return id;
  }
  return -1;
}

const Region* Scene::region_of(const std::string& surface) const {
  for (const Region& r : regions) {
    if (r.surface == surface) return &r;
  }
  return nullptr;
}

}  // namespace atomplan::perception

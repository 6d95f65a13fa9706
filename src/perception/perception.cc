#include "perception/perception.h"

#include <algorithm>
#include <mutex>
#include <cmath>
#include <map>
#include <set>

extern "C" {
#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>
}

namespace atomplan::perception {

namespace {
// The detector, made once: adding the family builds its decoding table,
// which costs far more than a detection.
struct Detector {
  apriltag_family_t* fam = tag36h11_create();
  apriltag_detector_t* td = apriltag_detector_create();
  Detector() {
    apriltag_detector_add_family(td, fam);
    td->quad_decimate = 2.0;  // 4x fewer pixels for the quad search; corners are refined at full resolution
    td->refine_edges = true;
    td->nthreads = 1;
  }
  ~Detector() {
    apriltag_detector_destroy(td);
    tag36h11_destroy(fam);
  }
};
}  // namespace

std::vector<Detection> detect_tags(const GrayImage& image, const Scene& scene) {
  static Detector detector;
  apriltag_detector_t* td = detector.td;
  image_u8_t* im = image_u8_create(static_cast<unsigned>(image.width), static_cast<unsigned>(image.height));
  for (int y = 0; y < image.height; ++y) {
    std::copy_n(image.pixels.data() + static_cast<std::size_t>(y * image.width), image.width, im->buf + y * im->stride);
  }
  // One detection at a time: the detector is shared, and apriltag's is not
  // safe to use from two threads at once.
  static std::mutex detecting;
  zarray_t* found = nullptr;
  {
    std::lock_guard<std::mutex> lock(detecting);
    found = apriltag_detector_detect(td, im);
  }
  std::vector<Detection> out;
  for (int i = 0; i < zarray_size(found); ++i) {
    apriltag_detection_t* det = nullptr;
    zarray_get(found, i, &det);
    Detection d;
    d.id = det->id;
    d.x = det->c[0];
    d.y = det->c[1];
    d.hamming = det->hamming;
    // The tag's distance from its corners: the camera looks straight down,
    // so the black square of side tag_size at distance z appears
    // f * tag_size / z pixels wide (a pinhole camera).
    double side = 0;
    for (int k = 0; k < 4; ++k) {
      const double* a = det->p[k];
      const double* b = det->p[(k + 1) % 4];
      side += std::hypot(a[0] - b[0], a[1] - b[1]) / 4;
    }
    d.distance = side > 0 ? 0.5 * (scene.fx + scene.fy) * scene.tag_size / side : 0;
    out.push_back(d);
  }
  apriltag_detections_destroy(found);
  image_u8_destroy(im);
  std::sort(out.begin(), out.end(), [](const Detection& a, const Detection& b) { return a.x < b.x; });
  return out;
}

Percept perceive(const std::vector<Detection>& detections, const Scene& scene) {
  Percept p;
  std::set<std::string> seen;
  for (const Detection& d : detections) {
    auto it = scene.tags.find(d.id);
    if (it == scene.tags.end()) {
      p.unknown_tags.push_back(d.id);
      continue;
    }
    const Region* region = nullptr;
    for (const Region& r : scene.regions) {
      if (r.contains(d.x, d.y)) region = &r;
    }
    seen.insert(it->second);
    if (!region) {
      p.outside.push_back(it->second);
      continue;
    }
    // The top face of n cubes is n cube sizes nearer than the surface.
    const double cubes = (scene.camera_height - d.distance) / scene.cube_size;
    const int level = std::max(0, static_cast<int>(std::lround(cubes)) - 1);
    p.seen.push_back(Sighting{it->second, region->surface, level, d.id, d.x});
  }
  for (const auto& [id, name] : scene.tags) {
    if (!seen.contains(name)) p.missing.push_back(name);
  }
  return p;
}

std::vector<Fact> Percept::facts() const {
  std::vector<Fact> f;
  for (const Sighting& s : seen) {
    if (s.level == 0) f.push_back({"on", {s.object, s.surface}});
    f.push_back({"clear", {s.object}});
  }
  return f;
}

std::vector<std::string> Percept::report() const {
  std::vector<std::string> lines;
  for (const Sighting& s : seen) {
    if (s.level == 0) {
      lines.push_back("I see " + s.object + " on " + s.surface + ".");
    } else {
      lines.push_back("I see " + s.object + " in " + s.surface + ", on top of " + std::to_string(s.level) +
                      (s.level == 1 ? " object I cannot see." : " objects I cannot see."));
    }
  }
  for (int id : unknown_tags) lines.push_back("I see tag " + std::to_string(id) + ", which the scene does not name.");
  for (const std::string& o : outside) lines.push_back("I see " + o + " outside every surface.");
  for (const std::string& m : missing) lines.push_back("I do not see " + m + ".");
  return lines;
}

Result<Percept> observe(const world::World& world, const Scene& scene, const CameraOptions& options) {
  auto img = render_camera(world, scene, options);
  if (!img) return img.error();
  return perceive(detect_tags(img.value(), scene), scene);
}

namespace {

// The scene's surfaces: its fixed objects and the surfaces of its regions, sorted.
std::vector<std::string> surfaces_of(const Scene& scene) {
  std::vector<std::string> out;
  for (const Fact& k : scene.kinds) {
    if (k.predicate == "is-a" && k.args[1] == "fixed-object") out.push_back(k.args[0]);
  }
  for (const Region& r : scene.regions) {
    if (std::find(out.begin(), out.end(), r.surface) == out.end()) out.push_back(r.surface);
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Whether a sighting contradicts "it is on `said`": seen on a surface other
// than the one said, or seen on a stack when said to be on a surface.
bool contradicts(const Sighting& s, const std::string& said, const std::vector<std::string>& surfaces) {
  const bool said_surface = std::binary_search(surfaces.begin(), surfaces.end(), said);
  return (s.level == 0 && said != s.surface) || (s.level > 0 && said_surface);
}

std::string where_seen(const Sighting& s) { return s.level == 0 ? "on " + s.surface : "stacked in " + s.surface; }

}  // namespace

void order_as_seen(world::World& world, const Scene& scene) {
  std::vector<const Region*> regions;
  for (const Region& r : scene.regions) regions.push_back(&r);
  std::stable_sort(regions.begin(), regions.end(), [](const Region* a, const Region* b) { return a->y0 < b->y0; });
  std::map<std::string, std::pair<int, double>> place;  // surface -> (row, left edge)
  int row = -1;
  double row_bottom = 0;
  for (const Region* r : regions) {
    if (row < 0 || r->y0 >= row_bottom) {
      ++row;
      row_bottom = r->y1;
    } else {
      row_bottom = std::max(row_bottom, r->y1);
    }
    place.try_emplace(r->surface, row, r->x0);
  }
  std::stable_sort(world.surfaces.begin(), world.surfaces.end(), [&](const std::string& a, const std::string& b) {
    auto ia = place.find(a), ib = place.find(b);
    if (ia == place.end() || ib == place.end()) return ia != place.end() && ib == place.end();
    return ia->second < ib->second;
  });
}

std::optional<std::string> seen_otherwise(const Percept& p, const Scene& scene, const Fact& told) {
  if (told.predicate != "on" || told.args.size() != 2) return std::nullopt;
  const std::vector<std::string> surfaces = surfaces_of(scene);
  // In a sentence a surface takes "the" ("the RedBin"), an object does not.
  auto named = [&](const std::string& o) {
    return std::binary_search(surfaces.begin(), surfaces.end(), o) ? "the " + o : o;
  };
  for (const Sighting& s : p.seen) {
    if (s.object == told.args[0] && contradicts(s, told.args[1], surfaces)) {
      return "I see " + s.object + " " + (s.level == 0 ? "on " : "stacked in ") + named(s.surface) + ", not on " +
             named(told.args[1]) + ".";
    }
  }
  return std::nullopt;
}

Belief complete_belief(const Percept& p, const Scene& scene, const std::vector<Fact>& told,
                       const std::optional<std::string>& held, bool insist) {
  Belief b;
  b.world.surfaces = surfaces_of(scene);
  b.world.held = held;
  std::map<std::string, std::string> under;  // what the operator says each object rests on
  for (const Fact& f : told) {
    if (f.predicate == "on") under[f.args[0]] = f.args[1];
  }
  std::set<std::string> placed;
  if (held) placed.insert(*held);
  struct Gap {
    std::string surface;
    std::vector<std::string> known;  // from the seen top down
    std::size_t height = 0;          // the stack's height, seen
  };
  std::vector<Gap> gaps;
  auto is_surface = [&](const std::string& s) {
    return std::find(b.world.surfaces.begin(), b.world.surfaces.end(), s) != b.world.surfaces.end();
  };
  for (const Sighting& s : p.seen) {
    // Conflicts between what is seen and what is said.
    if (auto it = under.find(s.object); it != under.end()) {
      const bool said_surface = is_surface(it->second);
      if (contradicts(s, it->second, b.world.surfaces)) {
        b.notes.push_back(s.object + " was said to be on " + it->second + ", but I see it " + where_seen(s) +
                          (insist ? "; the operator insists, so I believe it." : "; I trust the camera."));
        if (!insist) {
          under.erase(it);
        } else if (s.level == 0 && said_surface) {  // believed where the operator says
          placed.insert(s.object);
          b.world.piles[it->second].push_back({s.object});
          continue;
        }
      }
    }
    std::vector<std::string> stack{s.object};
    std::string cur = s.object;
    bool ok = true;
    for (int level = s.level; level > 0; --level) {
      auto it = under.find(cur);
      if (it == under.end() || is_surface(it->second) || placed.contains(it->second)) {
        ok = false;
        break;
      }
      cur = it->second;
      stack.push_back(cur);
      b.notes.push_back(cur + " is under " + stack[stack.size() - 2] + ", so it is in " + s.surface + " and not clear.");
    }
    if (!ok) {
      gaps.push_back(Gap{s.surface, std::move(stack), static_cast<std::size_t>(s.level + 1)});
      continue;
    }
    std::reverse(stack.begin(), stack.end());
    for (const std::string& o : stack) placed.insert(o);
    b.world.piles[s.surface].push_back(std::move(stack));
  }
  // A stack with one object unknown under it, and one object unaccounted
  // for: that object must be there.
  std::vector<std::string> unaccounted;
  for (const auto& [id, name] : scene.tags) {
    if (!placed.contains(name)) {
      bool in_gap = false;
      for (const Gap& g : gaps) in_gap = in_gap || std::find(g.known.begin(), g.known.end(), name) != g.known.end();
      if (!in_gap) unaccounted.push_back(name);
    }
  }
  for (Gap& g : gaps) {
    const std::size_t need = g.height - g.known.size();
    if (need == 1 && unaccounted.size() == 1 && gaps.size() == 1) {
      b.notes.push_back(unaccounted[0] + " is the only object I cannot account for, so it must be under " +
                        g.known.back() + " in " + g.surface + ".");
      g.known.push_back(unaccounted[0]);
      unaccounted.clear();
      std::reverse(g.known.begin(), g.known.end());
      for (const std::string& o : g.known) placed.insert(o);
      b.world.piles[g.surface].push_back(g.known);
      continue;
    }
    b.notes.push_back("I do not know what is under " + g.known.back() + " in " + g.surface + ".");
    b.unplaced.push_back("what is under " + g.known.back());
  }
  for (const std::string& m : unaccounted) {
    if (!placed.contains(m)) b.unplaced.push_back(m);
  }
  return b;
}

}  // namespace atomplan::perception

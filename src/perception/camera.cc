#include "perception/camera.h"

#include <algorithm>
#include <fstream>

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <random>

extern "C" {
#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>
}

namespace atomplan::perception {
namespace {

struct Family {
  apriltag_family_t* f = tag36h11_create();
  ~Family() { tag36h11_destroy(f); }
};

// Draws tag `id` centred at (x, y), its black square `side` pixels wide.
void draw_tag(cairo_t* cr, const Family& fam, int id, double x, double y, double side, double angle) {
  image_u8_t* im = apriltag_to_image(fam.f, id);
  const double module = side / fam.f->width_at_border;
  const int n = static_cast<int>(im->width);
  cairo_save(cr);
  cairo_translate(cr, x, y);
  cairo_rotate(cr, angle);
  // A white margin around the whole marker (the cube's face).
  const double face = module * (n + 2);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_rectangle(cr, -face / 2, -face / 2, face, face);
  cairo_fill(cr);
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      double v = im->buf[r * im->stride + c] / 255.0;
      cairo_set_source_rgb(cr, v, v, v);
      // Slightly overlapping modules leave no seams.
      cairo_rectangle(cr, (c - n / 2.0) * module - 0.25, (r - n / 2.0) * module - 0.25, module + 0.5, module + 0.5);
      cairo_fill(cr);
    }
  }
  cairo_restore(cr);
  image_u8_destroy(im);
}

}  // namespace

Result<GrayImage> render_camera(const world::World& world, const Scene& scene, const CameraOptions& options) {
  static const Family fam;
  cairo_surface_t* surf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, scene.width, scene.height);
  cairo_t* cr = cairo_create(surf);
  cairo_set_antialias(cr, CAIRO_ANTIALIAS_NONE);
  cairo_set_source_rgb(cr, 0.55, 0.55, 0.55);
  cairo_paint(cr);
  std::mt19937 rng(options.seed);
  std::uniform_real_distribution<double> turn(-options.max_rotation, options.max_rotation);
  std::string error;
  for (const Region& r : scene.regions) {
    cairo_set_source_rgb(cr, 0.72, 0.72, 0.72);
    cairo_rectangle(cr, r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0);
    cairo_fill(cr);
  }
  for (const auto& [surface, stacks] : world.piles) {
    const Region* r = scene.region_of(surface);
    if (!r) {
      if (!stacks.empty()) error = "no image region for " + surface;
      continue;
    }
    const std::size_t n = stacks.size();
    for (std::size_t i = 0; i < n; ++i) {
      if (stacks[i].empty()) continue;
      const std::string& top = stacks[i].back();
      int id = scene.tag_of(top);
      if (id < 0) {
        error = "no tag for " + top;
        continue;
      }
      // The top face is (height) cubes above the surface: nearer, larger.
      const double h = static_cast<double>(stacks[i].size()) * scene.cube_size;
      const double side = scene.fx * scene.tag_size / (scene.camera_height - h);
      const double x = r->x0 + (static_cast<double>(i) + 0.5) * (r->x1 - r->x0) / static_cast<double>(n);
      const double y = (r->y0 + r->y1) / 2;
      draw_tag(cr, fam, id, x, y, side, turn(rng));
    }
  }
  cairo_destroy(cr);
  cairo_surface_flush(surf);
  GrayImage img{scene.width, scene.height, std::vector<std::uint8_t>(static_cast<std::size_t>(scene.width * scene.height))};
  const unsigned char* data = cairo_image_surface_get_data(surf);
  const int stride = cairo_image_surface_get_stride(surf);
  std::normal_distribution<double> noise(0, options.noise > 0 ? options.noise : 1);
  for (int y = 0; y < scene.height; ++y) {
    for (int x = 0; x < scene.width; ++x) {
      const unsigned char* p = data + y * stride + x * 4;
      double g = (p[0] + p[1] + p[2]) / 3.0;
      if (options.noise > 0) g += noise(rng);
      img.pixels[static_cast<std::size_t>(y * scene.width + x)] = static_cast<std::uint8_t>(std::clamp(g, 0.0, 255.0));
    }
  }
  cairo_surface_destroy(surf);
  if (!error.empty()) return Error{error};
  return img;
}

namespace {

cairo_surface_t* surface_of(const GrayImage& image) {
  cairo_surface_t* surf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, image.width, image.height);
  cairo_surface_flush(surf);
  unsigned char* data = cairo_image_surface_get_data(surf);
  const int stride = cairo_image_surface_get_stride(surf);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      unsigned char g = image.pixels[static_cast<std::size_t>(y * image.width + x)];
      unsigned char* p = data + y * stride + x * 4;
      p[0] = p[1] = p[2] = g;
      p[3] = 255;
    }
  }
  cairo_surface_mark_dirty(surf);
  return surf;
}

cairo_status_t append_bytes(void* out, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(out)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

Status write_png(const GrayImage& image, const std::string& path) {
  cairo_surface_t* surf = surface_of(image);
  cairo_status_t st = cairo_surface_write_to_png(surf, path.c_str());
  cairo_surface_destroy(surf);
  if (st != CAIRO_STATUS_SUCCESS) return Error{"cannot write " + path + ": " + cairo_status_to_string(st)};
  return Ok{};
}

Result<std::string> encode_png(const GrayImage& image) {
  cairo_surface_t* surf = surface_of(image);
  std::string out;
  cairo_status_t st = cairo_surface_write_to_png_stream(surf, append_bytes, &out);
  cairo_surface_destroy(surf);
  if (st != CAIRO_STATUS_SUCCESS) return Error{std::string("cannot encode the image: ") + cairo_status_to_string(st)};
  return out;
}

namespace {
// The size a PNG file declares (its IHDR chunk), read before decoding, so
// that an image too small for the detector or too large to decode in bounded
// time and memory is refused at once.
Status check_png_size(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char h[24] = {};
  if (!in.read(reinterpret_cast<char*>(h), sizeof h)) return Error{"cannot read " + path + " as PNG: too short"};
  static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (!std::equal(std::begin(kSignature), std::end(kSignature), h) || std::string(h + 12, h + 16) != "IHDR") {
    return Error{"cannot read " + path + " as PNG: not a PNG file"};
  }
  auto be32 = [&](int at) {
    return (std::uint32_t{h[at]} << 24) | (std::uint32_t{h[at + 1]} << 16) | (std::uint32_t{h[at + 2]} << 8) | h[at + 3];
  };
  const std::uint32_t w = be32(16), ht = be32(20);
  if (w < kMinImageSide || ht < kMinImageSide) {
    return Error{path + ": image too small (" + std::to_string(w) + "x" + std::to_string(ht) + "; at least " +
                 std::to_string(kMinImageSide) + " pixels a side)"};
  }
  if (w > kMaxImageSide || ht > kMaxImageSide) {
    return Error{path + ": image too large (" + std::to_string(w) + "x" + std::to_string(ht) + "; at most " +
                 std::to_string(kMaxImageSide) + " pixels a side)"};
  }
  return Ok{};
}
}  // namespace

Result<GrayImage> read_png(const std::string& path) {
  if (Status s = check_png_size(path); !s) return s.error();
  cairo_surface_t* surf = cairo_image_surface_create_from_png(path.c_str());
  if (cairo_surface_status(surf) != CAIRO_STATUS_SUCCESS) {
    std::string why = cairo_status_to_string(cairo_surface_status(surf));
    cairo_surface_destroy(surf);
    return Error{"cannot read " + path + " as PNG: " + why};
  }
  cairo_surface_flush(surf);
  GrayImage img;
  img.width = cairo_image_surface_get_width(surf);
  img.height = cairo_image_surface_get_height(surf);
  img.pixels.resize(static_cast<std::size_t>(img.width * img.height));
  const unsigned char* data = cairo_image_surface_get_data(surf);
  const int stride = cairo_image_surface_get_stride(surf);
  const cairo_format_t fmt = cairo_image_surface_get_format(surf);
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      std::uint8_t g = 0;
      if (fmt == CAIRO_FORMAT_A8) {
        g = data[y * stride + x];
      } else {
        const unsigned char* p = data + y * stride + x * 4;
        g = static_cast<std::uint8_t>((p[0] + p[1] + p[2]) / 3);
      }
      img.pixels[static_cast<std::size_t>(y * img.width + x)] = g;
    }
  }
  cairo_surface_destroy(surf);
  return img;
}

}  // namespace atomplan::perception

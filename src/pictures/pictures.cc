#include "pictures/pictures.h"

#include <cairo.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <functional>

namespace atomplan::pictures {
namespace {

constexpr double kBox = 34, kGap = 10, kFrameH = 300;

// A colour per object, stable across frames.
void colour(cairo_t* cr, const std::string& name) {
  std::size_t h = std::hash<std::string>{}(name);
  const double r = 0.45 + 0.45 * static_cast<double>(h % 97) / 97.0;
  const double g = 0.45 + 0.45 * static_cast<double>((h / 97) % 89) / 89.0;
  const double b = 0.45 + 0.45 * static_cast<double>((h / 8633) % 83) / 83.0;
  cairo_set_source_rgb(cr, r, g, b);
}

double frame_width(const world::World& w) {
  double width = kGap;
  for (const std::string& s : w.surfaces) {
    auto it = w.piles.find(s);
    const std::size_t n = it == w.piles.end() ? 0 : it->second.size();
    width += std::max<double>(1, static_cast<double>(n)) * (kBox * 3.6 + kGap) + kGap;
  }
  return std::max(width, 360.0);
}

void label(cairo_t* cr, const std::string& text, double x, double y, double size, bool centre) {
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  cairo_move_to(cr, centre ? x - e.width / 2 - e.x_bearing : x, y);
  cairo_show_text(cr, text.c_str());
}

// A surface's colour: a bin named by its colour (RedBin, the blue bin) is
// drawn in it; any other surface as wood.
void surface_colour(cairo_t* cr, const std::string& name) {
  std::string n;
  for (char c : name) n += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  struct Named {
    const char* word;
    double r, g, b;
  };
  for (const Named& c : {Named{"red", 0.8, 0.15, 0.15}, Named{"green", 0.15, 0.6, 0.2}, Named{"blue", 0.15, 0.3, 0.8},
                         Named{"yellow", 0.9, 0.75, 0.1}, Named{"purple", 0.5, 0.2, 0.6}, Named{"orange", 0.95, 0.5, 0.1},
                         Named{"black", 0.1, 0.1, 0.1}, Named{"white", 0.85, 0.85, 0.85}}) {
    if (n.find(c.word) != std::string::npos) {
      cairo_set_source_rgb(cr, c.r, c.g, c.b);
      return;
    }
  }
  cairo_set_source_rgb(cr, 0.35, 0.3, 0.25);
}

// Draws one frame with its top-left corner at (ox, oy).
void draw_frame(cairo_t* cr, const world::World& w, const std::string& title, double ox, double oy) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  label(cr, title, ox + kGap, oy + 20, 14, false);
  const double floor = oy + kFrameH - 40;
  double x = ox + kGap;
  for (const std::string& s : w.surfaces) {
    auto it = w.piles.find(s);
    const std::vector<std::vector<std::string>> none;
    const auto& stacks = it == w.piles.end() ? none : it->second;
    const double width = std::max<double>(1, static_cast<double>(stacks.size())) * (kBox * 3.6 + kGap);
    surface_colour(cr, s);
    cairo_rectangle(cr, x, floor, width, 6);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    label(cr, s, x + width / 2, floor + 24, 11, true);
    for (std::size_t i = 0; i < stacks.size(); ++i) {
      const double cx = x + (static_cast<double>(i) + 0.5) * (kBox * 3.6 + kGap);
      for (std::size_t l = 0; l < stacks[i].size(); ++l) {
        const double y = floor - static_cast<double>(l + 1) * kBox;
        colour(cr, stacks[i][l]);
        cairo_rectangle(cr, cx - kBox * 1.8, y, kBox * 3.6, kBox - 2);
        cairo_fill_preserve(cr);
        cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
        cairo_set_line_width(cr, 1);
        cairo_stroke(cr);
        label(cr, stacks[i][l], cx, y + kBox / 2 + 3, 9, true);
      }
    }
    x += width + kGap;
  }
  // The gripper, top right, with what it holds.
  const double gx = ox + frame_width(w) - kBox * 3.6 - kGap, gy = oy + 34;
  cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
  cairo_rectangle(cr, gx, gy, kBox * 3.6, 6);
  cairo_fill(cr);
  if (w.held) {
    colour(cr, *w.held);
    cairo_rectangle(cr, gx, gy + 8, kBox * 3.6, kBox - 2);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    label(cr, *w.held, gx + kBox * 1.8, gy + 8 + kBox / 2 + 3, 9, true);
  } else {
    cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
    label(cr, "gripper empty", gx + kBox * 1.8, gy + 24, 9, true);
  }
}

Status write(cairo_surface_t* surf, const std::string& path) {
  cairo_status_t st = cairo_surface_write_to_png(surf, path.c_str());
  cairo_surface_destroy(surf);
  if (st != CAIRO_STATUS_SUCCESS) return Error{"cannot write " + path + ": " + cairo_status_to_string(st)};
  return Ok{};
}

}  // namespace

Status draw_state(const world::World& world, const std::string& title, const std::string& path) {
  return draw_storyboard({world}, {title}, path, 1);
}

namespace {
cairo_surface_t* render(const std::vector<world::World>& frames, const std::vector<std::string>& titles, int columns);
}  // namespace

Result<RgbImage> render_state(const world::World& world, const std::string& title) {
  cairo_surface_t* surf = render({world}, {title}, 1);
  cairo_surface_flush(surf);
  RgbImage img;
  img.width = cairo_image_surface_get_width(surf);
  img.height = cairo_image_surface_get_height(surf);
  const int stride = cairo_image_surface_get_stride(surf);
  const unsigned char* data = cairo_image_surface_get_data(surf);
  img.rgb.resize(static_cast<std::size_t>(img.width) * img.height * 3);
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      std::uint32_t px;
      std::memcpy(&px, data + static_cast<std::ptrdiff_t>(y) * stride + x * 4, 4);  // xRGB, native order
      unsigned char* out = img.rgb.data() + (static_cast<std::size_t>(y) * img.width + x) * 3;
      out[0] = static_cast<unsigned char>(px >> 16);
      out[1] = static_cast<unsigned char>(px >> 8);
      out[2] = static_cast<unsigned char>(px);
    }
  }
  cairo_surface_destroy(surf);
  return img;
}

namespace {

// The image on a cairo surface (null when it is not an RGB image).
cairo_surface_t* surface_of(const RgbImage& img) {
  if (img.width <= 0 || img.height <= 0 || img.rgb.size() != static_cast<std::size_t>(img.width) * img.height * 3) {
    return nullptr;
  }
  cairo_surface_t* surf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, img.width, img.height);
  cairo_surface_flush(surf);
  unsigned char* data = cairo_image_surface_get_data(surf);
  const int stride = cairo_image_surface_get_stride(surf);
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const unsigned char* in = img.rgb.data() + (static_cast<std::size_t>(y) * img.width + x) * 3;
      const std::uint32_t px = (std::uint32_t{in[0]} << 16) | (std::uint32_t{in[1]} << 8) | in[2];
      std::memcpy(data + static_cast<std::ptrdiff_t>(y) * stride + x * 4, &px, 4);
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

Status write_png(const RgbImage& img, const std::string& path) {
  cairo_surface_t* surf = surface_of(img);
  if (surf == nullptr) return Error{"not an RGB image"};
  return write(surf, path);
}

Result<std::string> encode_png(const RgbImage& img) {
  cairo_surface_t* surf = surface_of(img);
  if (surf == nullptr) return Error{"not an RGB image"};
  std::string out;
  cairo_status_t st = cairo_surface_write_to_png_stream(surf, append_bytes, &out);
  cairo_surface_destroy(surf);
  if (st != CAIRO_STATUS_SUCCESS) return Error{std::string("cannot encode the image: ") + cairo_status_to_string(st)};
  return out;
}

Status draw_storyboard(const std::vector<world::World>& frames, const std::vector<std::string>& titles,
                       const std::string& path, int columns) {
  if (frames.empty()) return Error{"no frames to draw"};
  return write(render(frames, titles, columns), path);
}

namespace {
cairo_surface_t* render(const std::vector<world::World>& frames, const std::vector<std::string>& titles, int columns) {
  double fw = 0;
  for (const auto& f : frames) fw = std::max(fw, frame_width(f));
  const int cols = std::max(1, std::min<int>(columns, static_cast<int>(frames.size())));
  const int rows = (static_cast<int>(frames.size()) + cols - 1) / cols;
  cairo_surface_t* surf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, static_cast<int>(fw * cols),
                                                     static_cast<int>(kFrameH * rows));
  cairo_t* cr = cairo_create(surf);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const double ox = static_cast<double>(static_cast<int>(i) % cols) * fw;
    const double oy = static_cast<double>(static_cast<int>(i) / cols) * kFrameH;
    cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
    cairo_rectangle(cr, ox + 0.5, oy + 0.5, fw - 1, kFrameH - 1);
    cairo_set_line_width(cr, 1);
    cairo_stroke(cr);
    draw_frame(cr, frames[i], i < titles.size() ? titles[i] : "", ox, oy);
  }
  cairo_destroy(cr);
  return surf;
}
}  // namespace

}  // namespace atomplan::pictures

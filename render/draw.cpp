#include "render/draw.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

#include <stb_easy_font.h>

namespace vomcts::render {

View::View(const Bounds& map, int width_px, int height_px, int header_px, int margin_px)
    : map_(map) {
  VOMCTS_CHECK(map.width() > 0.0 && map.height() > 0.0, "render: empty map bounds (", map.min.x(), ", ", map.min.y(),
               ") to (", map.max.x(), ", ", map.max.y(), ")");
  const double avail_w = width_px - 2.0 * margin_px;
  const double avail_h = height_px - header_px - 2.0 * margin_px;
  VOMCTS_CHECK(avail_w >= 16.0 && avail_h >= 16.0, "render: image ", width_px, "x", height_px,
               " too small for a header of ", header_px, " px and a margin of ", margin_px,
               " px");
  scale_ = std::min(avail_w / map.width(), avail_h / map.height());
  // Centre the map in the area below the header, so the image is symmetric
  // about its vertical mid-line (a mirrored scene then gives a mirrored image).
  const double used_w = map.width() * scale_;
  const double used_h = map.height() * scale_;
  origin_px_ = {(width_px - used_w) / 2.0, header_px + (height_px - header_px + used_h) / 2.0};
}

Draw::Draw(int width_px, int height_px) : width_(width_px), height_(height_px) {
  VOMCTS_CHECK(width_px >= 16 && height_px >= 16 && width_px <= 8192 && height_px <= 8192,
               "render: image size ", width_px, "x", height_px, " outside 16..8192 px");
  view_ = View(Bounds{}, width_px, height_px, 0, 0);
}

void Draw::clear(Color color) {
  batch_.clear();
  colors_.clear();
  fill_all(color);
}

void Draw::emit(Color color) {
  batch_.insert(batch_.end(), scratch_.begin(), scratch_.end());
  for (std::size_t i = 0; i < scratch_.size(); i += 2) {
    colors_.push_back(color.r);
    colors_.push_back(color.g);
    colors_.push_back(color.b);
  }
  // Bound the batch's memory on scenes with very many shapes.
  if (batch_.size() > (1u << 20)) flush();
}

void Draw::flush() {
  if (!batch_.empty()) fill_triangles(batch_, colors_);
  batch_.clear();
  colors_.clear();
}

namespace {

/// Segments for a circle of `r_px` pixels: enough that a chord's midpoint is
/// at most a quarter pixel inside the circle (finer buys nothing without
/// anti-aliasing, and llvmpipe's cost is per triangle), and a multiple of 4
/// so the polygon is symmetric about both axes.
int circle_segments(double r_px) {
  constexpr double kSagitta = 0.25;  // px
  const double half_angle = r_px > kSagitta ? std::acos(1.0 - kSagitta / r_px) : kPi / 2;
  const int n = static_cast<int>(std::ceil(kPi / half_angle));
  return std::clamp((n + 3) / 4 * 4, 12, 256);
}

void push(std::vector<float>& out, const Vec2& p) {
  out.push_back(static_cast<float>(p.x()));
  out.push_back(static_cast<float>(p.y()));
}

/// Pixel-space direction of a world angle (the y axis flips).
Vec2 pixel_dir(double angle) { return {std::cos(angle), -std::sin(angle)}; }

}  // namespace

void Draw::draw_disc(const Vec2& centre, double radius, Color color) {
  draw_wedge(centre, radius, 0.0, kTwoPi, color);
}

void Draw::draw_wedge(const Vec2& centre, double radius, double from, double to, Color color) {
  const Vec2 c = view_.to_pixel(centre);
  const double r = view_.to_pixels(radius);
  if (r <= 0.0 || to <= from) return;
  const double sweep = std::min(to - from, kTwoPi);
  const int n = std::max(1, static_cast<int>(std::ceil(circle_segments(r) * sweep / kTwoPi)));
  scratch_.clear();
  for (int i = 0; i < n; ++i) {
    push(scratch_, c);
    push(scratch_, c + r * pixel_dir(from + sweep * i / n));
    push(scratch_, c + r * pixel_dir(from + sweep * (i + 1) / n));
  }
  emit(color);
}

void Draw::ring(const Vec2& c, double r_in, double r_out, double from, double to, Color color) {
  if (r_out <= 0.0 || to <= from) return;
  r_in = std::max(r_in, 0.0);
  const double sweep = std::min(to - from, kTwoPi);
  const int n = std::max(1, static_cast<int>(std::ceil(circle_segments(r_out) * sweep / kTwoPi)));
  scratch_.clear();
  for (int i = 0; i < n; ++i) {
    const Vec2 d0 = pixel_dir(from + sweep * i / n);
    const Vec2 d1 = pixel_dir(from + sweep * (i + 1) / n);
    push(scratch_, c + r_in * d0);
    push(scratch_, c + r_out * d0);
    push(scratch_, c + r_out * d1);
    push(scratch_, c + r_in * d0);
    push(scratch_, c + r_out * d1);
    push(scratch_, c + r_in * d1);
  }
  emit(color);
}

void Draw::draw_circle(const Vec2& centre, double radius, double width_px, Color color) {
  draw_arc(centre, radius, 0.0, kTwoPi, width_px, color);
}

void Draw::draw_arc(const Vec2& centre, double radius, double from, double to, double width_px,
                    Color color) {
  const double r = view_.to_pixels(radius);
  ring(view_.to_pixel(centre), r - width_px / 2.0, r + width_px / 2.0, from, to, color);
}

void Draw::quad_px(const Vec2& a, const Vec2& b, double half_width, double extend, Color color) {
  Vec2 d = b - a;
  const double len = d.norm();
  if (len <= 1e-9) {
    d = Vec2(1.0, 0.0);
  } else {
    d /= len;
  }
  const Vec2 n(-d.y(), d.x());
  const Vec2 p0 = a - extend * d;
  const Vec2 p1 = b + extend * d;
  scratch_.clear();
  push(scratch_, p0 + half_width * n);
  push(scratch_, p0 - half_width * n);
  push(scratch_, p1 - half_width * n);
  push(scratch_, p0 + half_width * n);
  push(scratch_, p1 - half_width * n);
  push(scratch_, p1 + half_width * n);
  emit(color);
}

void Draw::draw_segment(const Vec2& a, const Vec2& b, double width_px, Color color) {
  quad_px(view_.to_pixel(a), view_.to_pixel(b), width_px / 2.0, width_px / 2.0, color);
}

void Draw::draw_cross(const Vec2& centre, double half, double width_px, Color color) {
  draw_segment(centre - Vec2(half, half), centre + Vec2(half, half), width_px, color);
  draw_segment(centre - Vec2(half, -half), centre + Vec2(half, -half), width_px, color);
}

void Draw::draw_polyline(std::span<const Vec2> points, double width_px, Color color) {
  if (points.size() < 2) return;
  const double half = width_px / 2.0;
  for (std::size_t i = 1; i < points.size(); ++i)
    quad_px(view_.to_pixel(points[i - 1]), view_.to_pixel(points[i]), half, 0.0, color);
  // Round joins: below 3 px the gap at a bend is under a pixel and not worth the triangles.
  if (width_px >= 3.0)
    for (std::size_t i = 1; i + 1 < points.size(); ++i)
      ring(view_.to_pixel(points[i]), 0.0, half, 0.0, kTwoPi, color);
}

void Draw::fill_rect_px(double x, double y, double w, double h, Color color) {
  scratch_.clear();
  push(scratch_, {x, y});
  push(scratch_, {x + w, y});
  push(scratch_, {x + w, y + h});
  push(scratch_, {x, y});
  push(scratch_, {x + w, y + h});
  push(scratch_, {x, y + h});
  emit(color);
}

namespace {
/// stb_easy_font's vertex: x, y, z floats and an RGBA colour.
struct FontVertex {
  float x, y, z;
  unsigned char rgba[4];
};
static_assert(sizeof(FontVertex) == 16);
}  // namespace

void Draw::draw_text_px(double x, double y, const std::string& text, int scale, Color color) {
  if (text.empty()) return;
  std::string copy = text;  // stb_easy_font takes char*
  // The font uses about 270 bytes (17 vertices) per character; leave room.
  std::vector<FontVertex> vertices(copy.size() * 40 + 64);
  const int quads = stb_easy_font_print(0.0f, 0.0f, copy.data(), nullptr, vertices.data(),
                                        static_cast<int>(vertices.size() * sizeof(FontVertex)));
  scratch_.clear();
  const auto at = [&](const FontVertex& v) {
    return Vec2(x + static_cast<double>(v.x) * scale, y + static_cast<double>(v.y) * scale);
  };
  for (int q = 0; q < quads; ++q) {
    const FontVertex* v = &vertices[static_cast<std::size_t>(q) * 4];
    for (int k : {0, 1, 2, 0, 2, 3}) push(scratch_, at(v[k]));
  }
  emit(color);
}

int Draw::text_width_px(const std::string& text, int scale) {
  std::string copy = text;
  return stb_easy_font_width(copy.data()) * scale;
}

}  // namespace vomcts::render

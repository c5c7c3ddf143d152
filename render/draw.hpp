#pragma once
// A small drawing interface in the spirit of Box2D's b2Draw: shapes in world
// coordinates (metres, y up), text and rectangles in pixels (y down), opaque
// colours only. Shapes are tessellated here into pixel-space triangles, so a
// backend implements just `clear` and `fill_triangles`.
//
// Anti-aliasing is deliberately absent here: every pixel is exactly one of the
// colours drawn, which keeps GIF palettes exact and pixel tests sharp. A
// backend may supersample (OsmesaCanvas) when smooth edges are asked for.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/geometry.hpp"

namespace vomcts::render {

/// An opaque 8-bit sRGB colour.
struct Color {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;
  friend bool operator==(const Color&, const Color&) = default;
};

/// Maps world coordinates (metres, y up) to pixel coordinates (x right, y
/// down; pixel (i, j) covers [i, i+1) x [j, j+1)). The map is fitted with a
/// uniform scale into the image below a header strip, inside a margin, centred.
class View {
 public:
  View() = default;
  /// `header_px` rows at the top are kept for text; `margin_px` surrounds the map.
  View(const Bounds& map, int width_px, int height_px, int header_px, int margin_px);

  /// Continuous pixel coordinates of a world point.
  Vec2 to_pixel(const Vec2& world) const {
    return {origin_px_.x() + (world.x() - map_.min.x()) * scale_,
            origin_px_.y() - (world.y() - map_.min.y()) * scale_};
  }
  /// A world length in pixels.
  double to_pixels(double metres) const { return metres * scale_; }
  /// Pixels per metre.
  double scale() const { return scale_; }
  const Bounds& map() const { return map_; }

 private:
  Bounds map_;
  double scale_ = 1.0;                 ///< px/m
  Vec2 origin_px_ = Vec2::Zero();      ///< pixel position of (map.min.x, map.min.y)
};

/// The drawing interface. Widths of lines are in pixels so overlays stay
/// legible at any map size; radii and positions are in metres.
class Draw {
 public:
  Draw(int width_px, int height_px);
  virtual ~Draw() = default;
  Draw(const Draw&) = delete;
  Draw& operator=(const Draw&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  void set_view(const View& view) { view_ = view; }
  const View& view() const { return view_; }

  /// Fills the whole image (dropping anything not yet flushed).
  void clear(Color color);
  /// Hands the batched triangles to the backend. Backends call it before
  /// reading pixels. Shapes are batched with a colour per vertex, because a
  /// backend call per shape (or per colour change) dominated the frame time.
  void flush();

  // World-space shapes.
  void draw_disc(const Vec2& centre, double radius, Color color);
  void draw_circle(const Vec2& centre, double radius, double width_px, Color color);
  /// Arc from angle `from` counter-clockwise to `to` (rad, to >= from).
  void draw_arc(const Vec2& centre, double radius, double from, double to, double width_px,
                Color color);
  /// Filled circular sector from `from` counter-clockwise to `to` (rad).
  void draw_wedge(const Vec2& centre, double radius, double from, double to, Color color);
  /// Segment with square caps (half the width past each end), so walls meet.
  void draw_segment(const Vec2& a, const Vec2& b, double width_px, Color color);
  /// Open polyline with round joins.
  void draw_polyline(std::span<const Vec2> points, double width_px, Color color);
  /// An axis-aligned cross of half-size `half` (m), `width_px` thick.
  void draw_cross(const Vec2& centre, double half, double width_px, Color color);

  // Screen-space drawing (pixels, y down).
  void fill_rect_px(double x, double y, double w, double h, Color color);
  /// Text with its top-left corner at (x, y); `scale` magnifies the built-in
  /// bitmap font (about 7 px tall at scale 1). ASCII only.
  void draw_text_px(double x, double y, const std::string& text, int scale, Color color);
  static int text_width_px(const std::string& text, int scale);

 protected:
  /// Fills the whole image.
  virtual void fill_all(Color color) = 0;
  /// Fills triangles given as consecutive (x, y) pixel coordinates, three
  /// vertices per triangle, in order (later ones paint over earlier ones),
  /// each vertex with an RGB colour in `rgb` (the three of a triangle agree).
  /// Pixel centres inside a triangle are filled.
  virtual void fill_triangles(const std::vector<float>& xy, const std::vector<std::uint8_t>& rgb) = 0;

 private:
  /// Appends the triangles in scratch_ to the batch in `color`.
  void emit(Color color);
  void ring(const Vec2& centre_px, double r_inner, double r_outer, double from, double to,
            Color color);
  void quad_px(const Vec2& a, const Vec2& b, double half_width, double extend, Color color);

  int width_;
  int height_;
  View view_;
  std::vector<float> scratch_;  ///< the shape being built
  std::vector<float> batch_;           ///< triangles not yet drawn
  std::vector<std::uint8_t> colors_;   ///< their vertices' colours, RGB
};

}  // namespace vomcts::render

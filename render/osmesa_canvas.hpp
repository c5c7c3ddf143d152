#pragma once
// The OSMesa backend of Draw: an off-screen legacy OpenGL context rendered by
// Mesa's software rasteriser (llvmpipe). Needs no display, no GPU and no X.
#include <memory>

#include "render/draw.hpp"
#include "render/image.hpp"

namespace vomcts::render {

class OsmesaCanvas final : public Draw {
 public:
  /// Creates the context; throws vomcts::Error when OSMesa cannot.
  /// `supersample` > 1 anti-aliases: the scene is rasterised at that many
  /// times the size per axis (same pixel coordinates, a larger viewport) and
  /// read() averages each supersample x supersample block into one pixel.
  /// 1 (the default) draws only the exact colours given.
  OsmesaCanvas(int width_px, int height_px, int supersample = 1);
  ~OsmesaCanvas() override;

  /// The pixels drawn so far, top row first (flushes and finishes pending GL
  /// work), into `out`, reusing its storage; width() x height() px whatever
  /// the supersampling.
  void read(Image& out);
  Image read() {
    Image out;
    read(out);
    return out;
  }

 protected:
  void fill_all(Color color) override;
  void fill_triangles(const std::vector<float>& xy, const std::vector<std::uint8_t>& rgb) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vomcts::render

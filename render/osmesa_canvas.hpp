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
  OsmesaCanvas(int width_px, int height_px);
  ~OsmesaCanvas() override;

  /// The pixels drawn so far, top row first (flushes and finishes pending GL
  /// work), into `out`, reusing its storage.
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

#pragma once
// A plain 8-bit RGB image, rows top to bottom: what the renderer produces and
// what the PNG and GIF writers take.
#include <cstdint>
#include <vector>

#include "render/draw.hpp"

namespace vomcts::render {

struct Image {
  int width = 0;                    ///< px
  int height = 0;                   ///< px
  std::vector<std::uint8_t> rgb;    ///< width * height * 3 bytes, top row first

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * 3, 0) {}

  Color at(int x, int y) const {
    const std::uint8_t* p = &rgb[(static_cast<std::size_t>(y) * width + x) * 3];
    return {p[0], p[1], p[2]};
  }
  void set(int x, int y, Color c) {
    std::uint8_t* p = &rgb[(static_cast<std::size_t>(y) * width + x) * 3];
    p[0] = c.r;
    p[1] = c.g;
    p[2] = c.b;
  }
  friend bool operator==(const Image&, const Image&) = default;
};

}  // namespace vomcts::render

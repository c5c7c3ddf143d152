#include "render/osmesa_canvas.hpp"

#include <GL/osmesa.h>

#include <algorithm>

#include "core/error.hpp"

namespace vomcts::render {

struct OsmesaCanvas::Impl {
  OSMesaContext context = nullptr;
  std::vector<std::uint8_t> rgba;  ///< the colour buffer OSMesa renders into
  int width = 0;                   ///< px of the image read()
  int height = 0;                  ///< px of the image read()
  int supersample = 1;             ///< buffer px per image px, per axis
  int buffer_width() const { return width * supersample; }
  int buffer_height() const { return height * supersample; }

  /// OSMesa has one current context per thread; several canvases may share
  /// a thread, so every entry point makes its own context current first.
  void make_current() {
    if (OSMesaGetCurrentContext() == context) return;
    VOMCTS_CHECK(OSMesaMakeCurrent(context, rgba.data(), GL_UNSIGNED_BYTE, buffer_width(),
                                   buffer_height()),
                 "render: OSMesaMakeCurrent failed");
    // Row 0 of our buffer is the top of the image.
    OSMesaPixelStore(OSMESA_Y_UP, 0);
  }
};

OsmesaCanvas::OsmesaCanvas(int width_px, int height_px, int supersample)
    : Draw(width_px, height_px), impl_(std::make_unique<Impl>()) {
  VOMCTS_CHECK(supersample >= 1, "render: supersampling factor ", supersample, " < 1");
  impl_->width = width_px;
  impl_->height = height_px;
  impl_->supersample = supersample;
  impl_->rgba.assign(
      static_cast<std::size_t>(impl_->buffer_width()) * impl_->buffer_height() * 4, 0);
  // Colour only: no depth, stencil or accumulation buffers; painter's order decides.
  impl_->context = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
  VOMCTS_CHECK(impl_->context, "render: OSMesa could not create a context (is libOSMesa the "
                               "gallium build with llvmpipe or softpipe?)");
  impl_->make_current();
  // The viewport covers the whole (possibly supersampled) buffer, while the
  // projection stays in image pixels: a supersampled buffer pixel is then
  // 1/supersample of an image pixel and Draw's coordinates need no scaling.
  glViewport(0, 0, impl_->buffer_width(), impl_->buffer_height());
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  // Pixel coordinates with y down: (0, 0) is the top-left corner of the image.
  glOrtho(0.0, width_px, height_px, 0.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  // Exact colours: no smoothing, no dithering, no blending. Anti-aliasing is
  // only the supersampling above, averaged on read-back with integers, so it
  // is the same on every machine (GL's own smoothing is implementation-defined).
  glDisable(GL_DITHER);
  glDisable(GL_BLEND);
  glDisable(GL_POLYGON_SMOOTH);
  glDisable(GL_LINE_SMOOTH);
  glDisable(GL_MULTISAMPLE);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  // Flat shading: a triangle takes its (provoking) vertex's colour exactly,
  // with no interpolation rounding.
  glShadeModel(GL_FLAT);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
}

OsmesaCanvas::~OsmesaCanvas() {
  if (OSMesaGetCurrentContext() == impl_->context) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(impl_->context);
}

void OsmesaCanvas::fill_all(Color c) {
  impl_->make_current();
  glClearColor(c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
}

void OsmesaCanvas::fill_triangles(const std::vector<float>& xy,
                                  const std::vector<std::uint8_t>& rgb) {
  if (xy.size() < 6) return;
  impl_->make_current();
  glVertexPointer(2, GL_FLOAT, 0, xy.data());
  glColorPointer(3, GL_UNSIGNED_BYTE, 0, rgb.data());
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(xy.size() / 2));
}

void OsmesaCanvas::read(Image& out) {
  flush();
  impl_->make_current();
  glFinish();
  out.width = impl_->width;
  out.height = impl_->height;
  out.rgb.resize(static_cast<std::size_t>(out.width) * out.height * 3);
  const std::uint8_t* src = impl_->rgba.data();
  std::uint8_t* dst = out.rgb.data();
  const int s = impl_->supersample;
  if (s == 1) {
    const std::size_t n = static_cast<std::size_t>(impl_->width) * impl_->height;
    for (std::size_t i = 0; i < n; ++i) {
      dst[3 * i] = src[4 * i];
      dst[3 * i + 1] = src[4 * i + 1];
      dst[3 * i + 2] = src[4 * i + 2];
    }
    return;
  }
  // Box filter: each image pixel is the mean of its s x s buffer pixels,
  // rounded half up in integers (exact and the same everywhere).
  const std::size_t row = static_cast<std::size_t>(impl_->buffer_width()) * 4;
  const unsigned area = static_cast<unsigned>(s * s);
  std::vector<unsigned> sums(static_cast<std::size_t>(impl_->width) * 3);
  for (int y = 0; y < impl_->height; ++y) {
    std::fill(sums.begin(), sums.end(), 0u);
    for (int j = 0; j < s; ++j) {
      const std::uint8_t* p = src + (static_cast<std::size_t>(y) * s + j) * row;
      for (int x = 0; x < impl_->width; ++x)
        for (int i = 0; i < s; ++i, p += 4) {
          sums[3 * x] += p[0];
          sums[3 * x + 1] += p[1];
          sums[3 * x + 2] += p[2];
        }
    }
    std::uint8_t* out_row = dst + static_cast<std::size_t>(y) * impl_->width * 3;
    for (std::size_t c = 0; c < sums.size(); ++c)
      out_row[c] = static_cast<std::uint8_t>((sums[c] + area / 2) / area);
  }
}

}  // namespace vomcts::render

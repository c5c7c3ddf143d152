#include "render/gif.hpp"

#include <gif_lib.h>

#include <algorithm>
#include <array>
#include <cstring>

#include "core/error.hpp"

namespace vomcts::render {

namespace {

std::uint32_t pack(const std::uint8_t* p) {
  return (std::uint32_t{p[0]} << 16) | (std::uint32_t{p[1]} << 8) | p[2];
}

/// Colour -> palette index, filled in order of first appearance, refusing
/// more than `limit` colours. Open addressing over a power-of-two table;
/// frames are flat-coloured, so a one-entry cache of the last colour answers
/// most lookups.
class PaletteBuilder {
 public:
  explicit PaletteBuilder(int limit) : limit_(limit) { keys_.fill(kEmpty); }

  /// Index of `c`, adding it when new; -1 once the limit would be exceeded.
  int index(std::uint32_t c) {
    if (c == last_key_) return last_index_;
    std::size_t h = (c * 2654435761u) & (kSize - 1);
    while (keys_[h] != kEmpty && keys_[h] != c) h = (h + 1) & (kSize - 1);
    if (keys_[h] == kEmpty) {
      if (count() >= limit_) return -1;
      keys_[h] = c;
      values_[h] = static_cast<std::uint8_t>(colors_.size());
      colors_.push_back(c);
    }
    last_key_ = c;
    last_index_ = values_[h];
    return last_index_;
  }
  int count() const { return static_cast<int>(colors_.size()); }
  const std::vector<std::uint32_t>& colors() const { return colors_; }

 private:
  static constexpr std::size_t kSize = 1024;  // > 2 * 256 keeps probes short
  static constexpr std::uint32_t kEmpty = 0xffffffffu;
  int limit_;
  std::array<std::uint32_t, kSize> keys_;
  std::array<std::uint8_t, kSize> values_{};
  std::vector<std::uint32_t> colors_;
  std::uint32_t last_key_ = kEmpty;
  int last_index_ = 0;
};

/// A giflib colour map padded to a power of two (GIF requires it), >= 2 entries.
struct ColorMap {
  ColorMapObject* map = nullptr;
  explicit ColorMap(const std::vector<GifColorType>& colors) {
    int size = 2;
    while (size < static_cast<int>(colors.size())) size *= 2;
    std::vector<GifColorType> padded(static_cast<std::size_t>(size), GifColorType{0, 0, 0});
    std::copy(colors.begin(), colors.end(), padded.begin());
    map = GifMakeMapObject(size, padded.data());
    VOMCTS_CHECK(map, "render: GIF colour map allocation failed");
  }
  ~ColorMap() { GifFreeMapObject(map); }
  ColorMap(const ColorMap&) = delete;
  ColorMap& operator=(const ColorMap&) = delete;
};

int append_bytes(GifFileType* gif, const GifByteType* data, int length) {
  static_cast<std::string*>(gif->UserData)->append(reinterpret_cast<const char*>(data),
                                                   static_cast<std::size_t>(length));
  return length;
}

struct Rect {
  int x = 0, y = 0, w = 0, h = 0;
};

}  // namespace

struct GifEncoder::Impl {
  GifFileType* gif = nullptr;
  std::string bytes;
  int width = 0;
  int height = 0;
  int frames = 0;
  int quantised = 0;
  Image shown;  ///< what a decoder displays after the frames so far
  std::vector<GifByteType> indices;  ///< reused between frames, as is `keep`
  std::vector<std::uint8_t> keep;    ///< 1 where a pixel is left transparent

  void check(int status, const char* what) const {
    VOMCTS_CHECK(status == GIF_OK, "render: GIF ", what, " failed: ", GifErrorString(gif->Error));
  }

  /// The bounding box of pixels that differ from `shown`; empty when none.
  Rect changed(const Image& frame) const {
    const std::size_t row = static_cast<std::size_t>(width) * 3;
    int y0 = height, y1 = -1, x0 = width, x1 = -1;
    for (int y = 0; y < height; ++y) {
      const std::uint8_t* a = &frame.rgb[y * row];
      const std::uint8_t* b = &shown.rgb[y * row];
      if (std::memcmp(a, b, row) == 0) continue;
      y0 = std::min(y0, y);
      y1 = y;
      int l = 0;
      while (std::memcmp(a + 3 * l, b + 3 * l, 3) == 0) ++l;
      int r = width - 1;
      while (std::memcmp(a + 3 * r, b + 3 * r, 3) == 0) --r;
      x0 = std::min(x0, l);
      x1 = std::max(x1, r);
    }
    if (y1 < 0) return {};
    return {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
  }

  /// Indices for `box` with an exact palette. With `transparent`, pixels equal
  /// to `shown` take the extra index past the palette. False when the colours
  /// do not fit.
  bool exact(const Image& frame, const Rect& box, bool transparent,
             std::vector<GifColorType>& palette, int& transparent_index) {
    PaletteBuilder builder(transparent ? 255 : 256);
    indices.resize(static_cast<std::size_t>(box.w) * box.h);
    keep.assign(transparent ? indices.size() : 0, 0);
    std::size_t k = 0;
    for (int y = box.y; y < box.y + box.h; ++y) {
      const std::uint8_t* p = &frame.rgb[(static_cast<std::size_t>(y) * width + box.x) * 3];
      const std::uint8_t* q = &shown.rgb[(static_cast<std::size_t>(y) * width + box.x) * 3];
      for (int x = 0; x < box.w; ++x, p += 3, q += 3, ++k) {
        if (transparent && std::memcmp(p, q, 3) == 0) {
          keep[k] = 1;
          continue;
        }
        const int i = builder.index(pack(p));
        if (i < 0) return false;
        indices[k] = static_cast<GifByteType>(i);
      }
    }
    palette.clear();
    for (std::uint32_t c : builder.colors())
      palette.push_back({static_cast<GifByteType>(c >> 16), static_cast<GifByteType>(c >> 8),
                         static_cast<GifByteType>(c)});
    transparent_index = -1;
    if (transparent) {
      transparent_index = builder.count();
      palette.push_back({0, 0, 0});
      for (k = 0; k < indices.size(); ++k)
        if (keep[k]) indices[k] = static_cast<GifByteType>(transparent_index);
    }
    return true;
  }

  /// Median-cut palette of 256 colours for `box`.
  void quantise(const Image& frame, const Rect& box, std::vector<GifColorType>& palette) {
    const std::size_t n = static_cast<std::size_t>(box.w) * box.h;
    std::vector<GifByteType> r(n), g(n), b(n);
    std::size_t k = 0;
    for (int y = box.y; y < box.y + box.h; ++y)
      for (int x = box.x; x < box.x + box.w; ++x, ++k) {
        const Color c = frame.at(x, y);
        r[k] = c.r;
        g[k] = c.g;
        b[k] = c.b;
      }
    int size = 256;
    palette.assign(256, GifColorType{0, 0, 0});
    indices.resize(n);
    VOMCTS_CHECK(GifQuantizeBuffer(static_cast<unsigned>(box.w), static_cast<unsigned>(box.h),
                                   &size, r.data(), g.data(), b.data(), indices.data(),
                                   palette.data()) == GIF_OK,
                 "render: GIF colour quantisation failed");
    palette.resize(static_cast<std::size_t>(size));
  }
};

GifEncoder::GifEncoder(int width_px, int height_px) : impl_(std::make_unique<Impl>()) {
  VOMCTS_CHECK(width_px > 0 && height_px > 0 && width_px <= 65535 && height_px <= 65535,
               "render: GIF size ", width_px, "x", height_px, " out of range");
  Impl& m = *impl_;
  m.width = width_px;
  m.height = height_px;
  m.shown = Image(width_px, height_px);
  int error = 0;
  m.gif = EGifOpen(&m.bytes, append_bytes, &error);
  VOMCTS_CHECK(m.gif, "render: GIF stream open failed: ", GifErrorString(error));
  EGifSetGifVersion(m.gif, true);
  m.check(EGifPutScreenDesc(m.gif, width_px, height_px, 8, 0, nullptr), "screen descriptor");
  // NETSCAPE2.0 application extension: loop count 0 = forever.
  const char app[] = "NETSCAPE2.0";
  const GifByteType loop[3] = {1, 0, 0};
  m.check(EGifPutExtensionLeader(m.gif, APPLICATION_EXT_FUNC_CODE), "loop extension");
  m.check(EGifPutExtensionBlock(m.gif, 11, app), "loop extension");
  m.check(EGifPutExtensionBlock(m.gif, 3, loop), "loop extension");
  m.check(EGifPutExtensionTrailer(m.gif), "loop extension");
}

GifEncoder::~GifEncoder() {
  if (impl_->gif) EGifCloseFile(impl_->gif, nullptr);
}

int GifEncoder::frame_count() const { return impl_->frames; }
int GifEncoder::quantised_frame_count() const { return impl_->quantised; }

void GifEncoder::add_frame(const Image& frame, int delay_cs) {
  Impl& m = *impl_;
  VOMCTS_CHECK(m.gif, "render: GIF frame added after finish()");
  VOMCTS_CHECK(frame.width == m.width && frame.height == m.height, "render: GIF frame of ",
               frame.width, "x", frame.height, " in a ", m.width, "x", m.height, " GIF");
  VOMCTS_CHECK(delay_cs >= 0 && delay_cs <= 65535, "render: GIF delay ", delay_cs,
               " cs out of 0..65535");
  Rect box{0, 0, m.width, m.height};
  bool transparent = false;
  if (m.frames > 0) {
    box = m.changed(frame);
    // Nothing changed: one unchanged pixel still makes a frame (and its delay).
    if (box.w == 0) box = {0, 0, 1, 1};
    transparent = true;
  }
  std::vector<GifColorType> palette;
  int transparent_index = -1;
  bool quantised = false;
  if (!(transparent && m.exact(frame, box, true, palette, transparent_index)) &&
      !m.exact(frame, box, false, palette, transparent_index)) {
    m.quantise(frame, box, palette);
    quantised = true;
  }
  GraphicsControlBlock gcb;
  gcb.DisposalMode = DISPOSE_DO_NOT;
  gcb.UserInputFlag = false;
  gcb.DelayTime = delay_cs;
  gcb.TransparentColor = transparent_index;
  GifByteType ext[4];
  const std::size_t ext_len = EGifGCBToExtension(&gcb, ext);
  m.check(EGifPutExtension(m.gif, GRAPHICS_EXT_FUNC_CODE, static_cast<int>(ext_len), ext),
          "graphics control");
  const ColorMap map(palette);
  m.check(EGifPutImageDesc(m.gif, box.x, box.y, box.w, box.h, false, map.map), "image descriptor");
  for (int y = 0; y < box.h; ++y)
    m.check(EGifPutLine(m.gif, &m.indices[static_cast<std::size_t>(y) * box.w], box.w),
            "image data");
  // Track what is now on screen (the palette colour, which differs from the
  // source only in quantised frames).
  std::size_t k = 0;
  for (int y = box.y; y < box.y + box.h; ++y)
    for (int x = box.x; x < box.x + box.w; ++x, ++k) {
      const int i = m.indices[k];
      if (i == transparent_index) continue;
      m.shown.set(x, y, {palette[i].Red, palette[i].Green, palette[i].Blue});
    }
  ++m.frames;
  if (quantised) ++m.quantised;
}

std::string GifEncoder::finish() {
  Impl& m = *impl_;
  VOMCTS_CHECK(m.gif, "render: GIF finished twice");
  VOMCTS_CHECK(m.frames > 0, "render: a GIF needs at least one frame");
  int error = 0;
  const int status = EGifCloseFile(m.gif, &error);
  m.gif = nullptr;
  VOMCTS_CHECK(status == GIF_OK, "render: GIF close failed: ", GifErrorString(error));
  return std::move(m.bytes);
}

namespace {

struct Reader {
  const std::string* bytes;
  std::size_t pos = 0;
};

int read_bytes(GifFileType* gif, GifByteType* out, int length) {
  auto* r = static_cast<Reader*>(gif->UserData);
  const std::size_t n = std::min<std::size_t>(static_cast<std::size_t>(length),
                                              r->bytes->size() - r->pos);
  std::memcpy(out, r->bytes->data() + r->pos, n);
  r->pos += n;
  return static_cast<int>(n);
}

int loop_count_of(const SavedImage& first) {
  for (int i = 0; i + 1 < first.ExtensionBlockCount; ++i) {
    const ExtensionBlock& app = first.ExtensionBlocks[i];
    const ExtensionBlock& sub = first.ExtensionBlocks[i + 1];
    if (app.Function == APPLICATION_EXT_FUNC_CODE && app.ByteCount == 11 &&
        std::memcmp(app.Bytes, "NETSCAPE2.0", 11) == 0 && sub.Function == CONTINUE_EXT_FUNC_CODE &&
        sub.ByteCount == 3 && sub.Bytes[0] == 1)
      return sub.Bytes[1] | (sub.Bytes[2] << 8);
  }
  return -1;
}

}  // namespace

DecodedGif decode_gif(const std::string& bytes) {
  Reader reader{&bytes};
  int error = 0;
  GifFileType* gif = DGifOpen(&reader, read_bytes, &error);
  VOMCTS_CHECK(gif, "not a GIF: ", GifErrorString(error));
  struct Closer {
    GifFileType* g;
    ~Closer() { DGifCloseFile(g, nullptr); }
  } closer{gif};
  VOMCTS_CHECK(DGifSlurp(gif) == GIF_OK, "not a GIF: ", GifErrorString(gif->Error));
  DecodedGif out;
  out.width = gif->SWidth;
  out.height = gif->SHeight;
  if (gif->ImageCount > 0) out.loop_count = loop_count_of(gif->SavedImages[0]);
  Image canvas(out.width, out.height);
  Color background{0, 0, 0};
  if (gif->SColorMap && gif->SBackGroundColor < gif->SColorMap->ColorCount) {
    const GifColorType& c = gif->SColorMap->Colors[gif->SBackGroundColor];
    background = {c.Red, c.Green, c.Blue};
  }
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) canvas.set(x, y, background);
  for (int f = 0; f < gif->ImageCount; ++f) {
    const SavedImage& im = gif->SavedImages[f];
    const GifImageDesc& d = im.ImageDesc;
    const ColorMapObject* map = d.ColorMap ? d.ColorMap : gif->SColorMap;
    VOMCTS_CHECK(map, "not a GIF: frame ", f, " has no colour map");
    GraphicsControlBlock gcb{DISPOSAL_UNSPECIFIED, false, 0, NO_TRANSPARENT_COLOR};
    DGifSavedExtensionToGCB(gif, f, &gcb);
    VOMCTS_CHECK(!d.Interlace, "GIF: interlaced frames are not supported");
    const Image before = canvas;
    for (int y = 0; y < d.Height; ++y)
      for (int x = 0; x < d.Width; ++x) {
        const int i = im.RasterBits[static_cast<std::size_t>(y) * d.Width + x];
        const int cx = d.Left + x, cy = d.Top + y;
        if (i == gcb.TransparentColor || cx >= out.width || cy >= out.height) continue;
        VOMCTS_CHECK(i < map->ColorCount, "not a GIF: colour index out of the map");
        canvas.set(cx, cy, {map->Colors[i].Red, map->Colors[i].Green, map->Colors[i].Blue});
      }
    out.frames.push_back(canvas);
    out.delays_cs.push_back(gcb.DelayTime);
    if (gcb.DisposalMode == DISPOSE_BACKGROUND) {
      for (int y = d.Top; y < std::min(out.height, d.Top + d.Height); ++y)
        for (int x = d.Left; x < std::min(out.width, d.Left + d.Width); ++x)
          canvas.set(x, y, background);
    } else if (gcb.DisposalMode == DISPOSE_PREVIOUS) {
      canvas = before;
    }
  }
  return out;
}

}  // namespace vomcts::render

#pragma once
// Animated GIF encoding in memory (giflib), and a decoder that composites the
// frames back to full images (for tests and for comparing replays).
//
// Each frame gets its own exact palette when its colours fit in one (at most
// 256), otherwise a quantised one (giflib's median cut). After the first frame
// only the rectangle that changed is stored, with unchanged pixels inside it
// transparent, which is what keeps a 100-frame 640x640 replay small.
#include <memory>
#include <string>
#include <vector>

#include "render/image.hpp"

namespace vomcts::render {

class GifEncoder {
 public:
  /// Starts a GIF89a stream of `width` x `height` px that loops forever.
  GifEncoder(int width_px, int height_px);
  ~GifEncoder();
  GifEncoder(const GifEncoder&) = delete;
  GifEncoder& operator=(const GifEncoder&) = delete;

  /// Appends a frame shown for `delay_cs` hundredths of a second.
  void add_frame(const Image& frame, int delay_cs);
  /// Ends the stream and returns the whole file. No frame may follow.
  std::string finish();

  int frame_count() const;
  /// Frames whose colours did not fit an exact palette and were quantised.
  int quantised_frame_count() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// A decoded GIF: every frame composited to the full logical screen.
struct DecodedGif {
  int width = 0;                  ///< px
  int height = 0;                 ///< px
  int loop_count = -1;            ///< NETSCAPE2.0 loop count (0 = forever), -1 when absent
  std::vector<Image> frames;
  std::vector<int> delays_cs;     ///< per frame, 1/100 s
};

/// Decodes GIF bytes; throws vomcts::Error when they are not a GIF.
DecodedGif decode_gif(const std::string& bytes);

}  // namespace vomcts::render

#pragma once
// PNG encoding and decoding in memory (libpng's simplified API), so files are
// written whole through write_file_atomically.
#include <string>

#include "render/image.hpp"

namespace vomcts::render {

/// 8-bit RGB PNG bytes of `image`.
std::string encode_png(const Image& image);
/// Decodes PNG bytes to 8-bit RGB; throws vomcts::Error when they are not a PNG.
Image decode_png(const std::string& bytes);

/// Encodes and writes atomically; throws vomcts::Error naming the path.
void write_png(const Image& image, const std::string& path);

}  // namespace vomcts::render

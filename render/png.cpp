#include "render/png.hpp"

#include <png.h>

#include <cstring>

#include "core/error.hpp"
#include "sim/atomic_file.hpp"

namespace vomcts::render {

std::string encode_png(const Image& image) {
  png_image desc;
  std::memset(&desc, 0, sizeof desc);
  desc.version = PNG_IMAGE_VERSION;
  desc.width = static_cast<png_uint_32>(image.width);
  desc.height = static_cast<png_uint_32>(image.height);
  desc.format = PNG_FORMAT_RGB;
  // Flat-coloured frames compress well even at zlib's fast settings.
  desc.flags = PNG_IMAGE_FLAG_FAST;
  png_alloc_size_t size = 0;
  // First call sizes the output, second writes it.
  VOMCTS_CHECK(png_image_write_to_memory(&desc, nullptr, &size, 0, image.rgb.data(), 0, nullptr),
               "render: PNG encoding failed: ", desc.message);
  std::string out(size, '\0');
  VOMCTS_CHECK(png_image_write_to_memory(&desc, out.data(), &size, 0, image.rgb.data(), 0,
                                         nullptr),
               "render: PNG encoding failed: ", desc.message);
  out.resize(size);
  return out;
}

Image decode_png(const std::string& bytes) {
  png_image desc;
  std::memset(&desc, 0, sizeof desc);
  desc.version = PNG_IMAGE_VERSION;
  VOMCTS_CHECK(png_image_begin_read_from_memory(&desc, bytes.data(), bytes.size()),
               "not a PNG: ", desc.message);
  desc.format = PNG_FORMAT_RGB;
  Image out(static_cast<int>(desc.width), static_cast<int>(desc.height));
  const bool ok = png_image_finish_read(&desc, nullptr, out.rgb.data(), 0, nullptr);
  const std::string message = desc.message;
  png_image_free(&desc);
  VOMCTS_CHECK(ok, "not a PNG: ", message);
  return out;
}

void write_png(const Image& image, const std::string& path) {
  write_file_atomically(path, encode_png(image));
}

}  // namespace vomcts::render

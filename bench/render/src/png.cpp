// A small PNG writer: 8-bit RGB, filter "Up" on every row, one zlib stream in one IDAT chunk.
#include <zlib.h>

#include <cstdint>

#include "ikb/core/atomic_file.hpp"
#include "ikb/core/error.hpp"
#include "ikb/render/render.hpp"

namespace ikb::render {
namespace {

void put_u32(std::string& out, std::uint32_t v) {
  out += static_cast<char>((v >> 24) & 0xff);
  out += static_cast<char>((v >> 16) & 0xff);
  out += static_cast<char>((v >> 8) & 0xff);
  out += static_cast<char>(v & 0xff);
}

void put_chunk(std::string& out, const char type[5], const std::string& data) {
  put_u32(out, static_cast<std::uint32_t>(data.size()));
  const std::string body = std::string(type, 4) + data;
  out += body;
  const auto crc = crc32(0L, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size()));
  put_u32(out, static_cast<std::uint32_t>(crc));
}

}  // namespace

std::string encode_png(const Image& image, int level) {
  const auto w = static_cast<std::size_t>(image.width), h = static_cast<std::size_t>(image.height);
  const std::size_t stride = 3 * w;
  std::string raw;
  raw.resize((stride + 1) * h);
  for (std::size_t y = 0; y < h; ++y) {
    unsigned char* dst = reinterpret_cast<unsigned char*>(raw.data()) + y * (stride + 1);
    const unsigned char* row = image.rgb.data() + y * stride;
    if (y == 0) {
      dst[0] = 0;  // None
      for (std::size_t i = 0; i < stride; ++i) dst[1 + i] = row[i];
    } else {
      dst[0] = 2;  // Up
      const unsigned char* prev = row - stride;
      for (std::size_t i = 0; i < stride; ++i) dst[1 + i] = static_cast<unsigned char>(row[i] - prev[i]);
    }
  }
  uLongf zlen = compressBound(static_cast<uLong>(raw.size()));
  std::string z(zlen, '\0');
  if (compress2(reinterpret_cast<Bytef*>(z.data()), &zlen, reinterpret_cast<const Bytef*>(raw.data()),
                static_cast<uLong>(raw.size()), level) != Z_OK)
    throw std::runtime_error("png: zlib compression failed");
  z.resize(zlen);

  std::string out = "\x89PNG\r\n\x1a\n";
  std::string ihdr;
  put_u32(ihdr, static_cast<std::uint32_t>(w));
  put_u32(ihdr, static_cast<std::uint32_t>(h));
  ihdr += '\x08';  // bit depth
  ihdr += '\x02';  // colour type: RGB
  ihdr += '\x00';  // compression
  ihdr += '\x00';  // filter method
  ihdr += '\x00';  // no interlace
  put_chunk(out, "IHDR", ihdr);
  put_chunk(out, "IDAT", z);
  put_chunk(out, "IEND", "");
  return out;
}

void write_png(const std::filesystem::path& file, const Image& image, int level) {
  write_file_atomic(file, encode_png(image, level));
}

}  // namespace ikb::render

// A tiny independent PNG encoder for the tests (stored deflate blocks, no compression), so
// synthetic images do not go through the library under test.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace wmrnav::test {

inline std::uint32_t crc32(const std::string& s) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (unsigned char b : s) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return ~c;
}

inline void put32(std::string& s, std::uint32_t v) {
  for (int k = 3; k >= 0; --k) s += static_cast<char>((v >> (8 * k)) & 0xFF);
}

inline void chunk(std::string& out, const std::string& type, const std::string& data) {
  put32(out, static_cast<std::uint32_t>(data.size()));
  const std::string td = type + data;
  out += td;
  put32(out, crc32(td));
}

/// samples: row-major, `channels` per pixel, each < 2^bitDepth; bitDepth 8 or 16.
/// colourType: 0 grey, 2 RGB, 4 grey+alpha, 6 RGBA.
inline std::string encodePng(int w, int h, int bitDepth, int colourType,
                             const std::vector<std::uint16_t>& samples) {
  const int channels = colourType == 0 ? 1 : colourType == 2 ? 3 : colourType == 4 ? 2 : 4;
  std::string raw;
  std::size_t i = 0;
  for (int y = 0; y < h; ++y) {
    raw += '\0';  // filter type none
    for (int x = 0; x < w * channels; ++x, ++i) {
      if (bitDepth == 16) raw += static_cast<char>(samples[i] >> 8);
      raw += static_cast<char>(samples[i] & 0xFF);
    }
  }
  std::string z = "\x78\x01";
  for (std::size_t pos = 0; pos < raw.size() || pos == 0;) {
    const std::size_t n = std::min<std::size_t>(65535, raw.size() - pos);
    const bool last = pos + n >= raw.size();
    z += static_cast<char>(last ? 1 : 0);
    z += static_cast<char>(n & 0xFF);
    z += static_cast<char>(n >> 8);
    z += static_cast<char>(~n & 0xFF);
    z += static_cast<char>((~n >> 8) & 0xFF);
    z += raw.substr(pos, n);
    pos += n;
    if (last) break;
  }
  std::uint32_t a = 1, b = 0;
  for (unsigned char c : raw) {
    a = (a + c) % 65521;
    b = (b + a) % 65521;
  }
  put32(z, (b << 16) | a);
  std::string png = "\x89PNG\r\n\x1a\n";
  std::string ihdr;
  put32(ihdr, static_cast<std::uint32_t>(w));
  put32(ihdr, static_cast<std::uint32_t>(h));
  ihdr += static_cast<char>(bitDepth);
  ihdr += static_cast<char>(colourType);
  ihdr += std::string(3, '\0');
  chunk(png, "IHDR", ihdr);
  chunk(png, "IDAT", z);
  chunk(png, "IEND", "");
  return png;
}

}  // namespace wmrnav::test

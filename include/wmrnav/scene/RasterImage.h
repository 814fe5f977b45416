// Reading map images: PGM (P2 ascii / P5 binary, maxval 1..65535) by our own strict reader,
// PNG (8/16-bit, grey/RGB/RGBA) through stb_image.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace wmrnav {

/// An image as stored: row 0 is the top row, `channels` interleaved samples per pixel.
struct RasterImage {
  int width = 0, height = 0;
  int channels = 0;                    ///< 1 grey, 2 grey+alpha, 3 RGB, 4 RGBA
  int maxValue = 255;                  ///< largest sample value (PGM maxval; 255 for PNG after stb)
  std::vector<std::uint16_t> samples;  ///< width * height * channels, row-major from the top

  std::uint16_t at(int col, int row, int ch = 0) const {
    return samples[(static_cast<std::size_t>(row) * width + col) * channels + ch];
  }
};

/// Reads a PGM (P2/P5). Throws ParseError naming the file and the line/byte of the problem,
/// including a pixel payload shorter than the header promises.
RasterImage readPgm(const std::string& path);

/// Reads a PGM (by extension .pgm) or anything stb_image decodes (PNG, ...) with its own
/// channels; stb reduces 16-bit samples to 8 bits (v >> 8). Throws ParseError when undecodable.
RasterImage readImage(const std::string& path);

/// Reads a PNG forced to one channel with stb's luma ((77 R + 150 G + 29 B) >> 8), exactly as
/// Bench-MR does, or a PGM as is (grey scaled to 0..255 when maxval != 255).
RasterImage readLuma(const std::string& path);

}  // namespace wmrnav

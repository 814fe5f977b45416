#include "wmrnav/scene/RasterImage.h"

#include <stb/stb_image.h>

#include <array>
#include <cctype>
#include <cstdint>
#include <memory>

#include "TextUtil.h"
#include "wmrnav/core/Error.h"

namespace wmrnav {
namespace {

/// 2^31 pixels (2 GB at one byte a pixel; the occupancy grid needs as much again).
constexpr std::uint64_t kMaxImagePixels = 1ULL << 31;
/// Most pixels one byte of a non-PNG image stb decodes can hold: GIF's LZW peaks near 2730 per
/// byte, the RLE formats (BMP, TGA, PSD, HDR) at 128, JPEG near 256, raw PNM at 1 (only
/// Softimage PIC's 16-bit runs go beyond, a format no map uses). A header promising more is
/// forged or truncated; stb would allocate (and PNM fill) the whole raster first (fuzz_png: an
/// 84-byte P5 file claiming 604307 x 255 pixels took 0.5 GB and 13 s).
constexpr std::uint64_t kMaxPixelsPerByte = 4096;

/// Tokeniser for the PGM header (and the P2 payload): whitespace and '#' comments, line count.
class PnmScanner {
 public:
  PnmScanner(const std::string& file, const std::string& data, std::size_t pos)
      : file_(file), d_(data), pos_(pos) {}

  void skipSpaceAndComments() {
    while (pos_ < d_.size()) {
      const char c = d_[pos_];
      if (c == '#') {
        while (pos_ < d_.size() && d_[pos_] != '\n') ++pos_;
      } else if (std::isspace(static_cast<unsigned char>(c))) {
        if (c == '\n') ++line_;
        ++pos_;
      } else {
        break;
      }
    }
  }
  /// Next unsigned integer; `what` names it in errors. Returns false at end of data.
  bool next(const char* what, long long& v) {
    skipSpaceAndComments();
    if (pos_ >= d_.size()) return false;
    const std::size_t start = pos_;
    tokenLine_ = line_;
    while (pos_ < d_.size() && !std::isspace(static_cast<unsigned char>(d_[pos_])) &&
           d_[pos_] != '#')
      ++pos_;
    const std::string_view tok(d_.data() + start, pos_ - start);
    long long x = 0;
    if (!detail::parseInt(tok, x) || x < 0 || tok.front() == '-' || tok.front() == '+')
      throw ParseError(file_, line_,
                       std::string("bad ") + what + " '" + std::string(tok.substr(0, 20)) +
                           "' (expected a non-negative integer)");
    v = x;
    return true;
  }
  int line() const { return line_; }
  /// Line of the last token read (where "file ends after ..." is best reported).
  int tokenLine() const { return tokenLine_; }
  std::size_t pos() const { return pos_; }

 private:
  const std::string& file_;
  const std::string& d_;
  std::size_t pos_;
  int line_ = 1;
  int tokenLine_ = 1;
};

struct StbFree {
  void operator()(unsigned char* p) const { stbi_image_free(p); }
};

std::uint32_t be32(const std::string& d, std::size_t at) {
  return (std::uint32_t(std::uint8_t(d[at])) << 24) |
         (std::uint32_t(std::uint8_t(d[at + 1])) << 16) |
         (std::uint32_t(std::uint8_t(d[at + 2])) << 8) | std::uint32_t(std::uint8_t(d[at + 3]));
}

std::uint32_t crc32(const char* p, std::size_t n) {
  static const auto table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < n; ++i) c = table[(c ^ std::uint8_t(p[i])) & 0xFF] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

// stb_image does not verify PNG chunk CRCs, so a corrupted map would load as a different map.
// We check every chunk's CRC (and the size in IHDR against a pixel ceiling) before decoding.
void checkPng(const std::string& path, const std::string& d) {
  std::size_t at = 8;
  bool first = true;
  while (true) {
    if (at + 12 > d.size())
      throw ParseError(path, "byte " + std::to_string(at),
                       "cannot decode image: truncated PNG (no IEND chunk)");
    const std::uint32_t len = be32(d, at);
    const std::string type = d.substr(at + 4, 4);
    if (len > d.size() - at - 12)
      throw ParseError(
          path, "byte " + std::to_string(at),
          "cannot decode image: PNG chunk '" + type + "' runs past the end of the file");
    const std::uint32_t stored = be32(d, at + 8 + len);
    if (crc32(d.data() + at + 4, len + 4) != stored)
      throw ParseError(
          path, "byte " + std::to_string(at),
          "cannot decode image: PNG chunk '" + type + "' has a bad CRC (corrupt file)");
    if (first) {
      if (type != "IHDR" || len < 8)
        throw ParseError(path, "byte 8",
                         "cannot decode image: PNG does not start with an IHDR chunk");
      const std::uint64_t w = be32(d, at + 8), h = be32(d, at + 12);
      if (w == 0 || h == 0 || w * h > kMaxImagePixels)
        throw ParseError(path, "IHDR",
                         "PNG size " + std::to_string(w) + " x " + std::to_string(h) +
                             " is zero or above the limit of " + std::to_string(kMaxImagePixels) +
                             " pixels");
      first = false;
    }
    if (type == "IEND") return;
    at += 12 + std::size_t(len);
  }
}

RasterImage decodeStb(const std::string& path, int forceChannels) {
  const std::string data = detail::readFile(path);
  if (data.empty()) throw ParseError(path, "", "empty image file");
  const bool png = data.size() >= 8 && data.compare(0, 8, "\x89PNG\r\n\x1a\n", 8) == 0;
  if (png) checkPng(path, data);
  int w = 0, h = 0, comp = 0;
  // Sizes before decoding (PNG: checkPng, whose deflate can legitimately exceed the ratio).
  if (!png && stbi_info_from_memory(reinterpret_cast<const stbi_uc*>(data.data()),
                                    static_cast<int>(data.size()), &w, &h, &comp)) {
    const std::uint64_t px = std::uint64_t(w) * std::uint64_t(h);
    // Raw PNM (P5 / P6) stores every pixel: a file shorter than its raster is truncated
    // (fuzz_png: a 55 KB P5 file claiming 604307 x 255 pixels, under the generic ratio, made stb
    // allocate and fill 154 M pixels, 0.5 GB, 13 s under ASan). ASCII PNM needs >= 1 byte a pixel.
    const bool pnm = data.size() >= 2 && data[0] == 'P' && data[1] >= '1' && data[1] <= '6';
    const std::uint64_t perByte = pnm ? 1 : kMaxPixelsPerByte;
    if (px > kMaxImagePixels || px > perByte * data.size())
      throw ParseError(path, "header",
                       "image size " + std::to_string(w) + " x " + std::to_string(h) +
                           " cannot come from a file of " + std::to_string(data.size()) +
                           " bytes (above " + std::to_string(perByte) + " pixels a byte or " +
                           std::to_string(kMaxImagePixels) +
                           " pixels: truncated or forged header)");
  }
  std::unique_ptr<unsigned char, StbFree> pix(
      stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(data.data()),
                            static_cast<int>(data.size()), &w, &h, &comp, forceChannels));
  if (!pix) {
    const char* why = stbi_failure_reason();
    throw ParseError(
        path, "",
        std::string("cannot decode image: ") + (why ? why : "unknown error") +
            (data.size() >= 8 && data.compare(0, 4, "\x89PNG") == 0 ? " (corrupt or truncated PNG)"
                                                                    : ""));
  }
  RasterImage img;
  img.width = w;
  img.height = h;
  img.channels = forceChannels > 0 ? forceChannels : comp;
  img.maxValue = 255;
  const std::size_t n = static_cast<std::size_t>(w) * h * img.channels;
  img.samples.assign(pix.get(), pix.get() + n);
  return img;
}

}  // namespace

RasterImage readPgm(const std::string& path) {
  const std::string data = detail::readFile(path);
  if (data.size() < 2 || data[0] != 'P' || (data[1] != '2' && data[1] != '5'))
    throw ParseError(path, 1, "not a PGM file (expected magic P2 or P5)");
  const bool binary = data[1] == '5';
  PnmScanner sc(path, data, 2);
  long long w = 0, h = 0, maxval = 0;
  if (!sc.next("width", w) || !sc.next("height", h))
    throw ParseError(path, sc.line(), "truncated PGM header (expected width and height)");
  const int sizeLine = sc.line();
  if (!sc.next("maxval", maxval))
    throw ParseError(path, sc.line(), "truncated PGM header (expected maxval)");
  if (w <= 0 || h <= 0 || w > 1000000 || h > 1000000)
    throw ParseError(path, sizeLine,
                     "bad PGM size " + std::to_string(w) + " x " + std::to_string(h));
  if (maxval < 1 || maxval > 65535)
    throw ParseError(path, sc.line(),
                     "bad PGM maxval " + std::to_string(maxval) + " (expected 1..65535)");
  const std::size_t npix = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);

  RasterImage img;
  img.width = static_cast<int>(w);
  img.height = static_cast<int>(h);
  img.channels = 1;
  img.maxValue = static_cast<int>(maxval);
  if (binary) {
    // Exactly one whitespace byte separates maxval from the raster.
    std::size_t p = sc.pos();
    if (p >= data.size() || !std::isspace(static_cast<unsigned char>(data[p])))
      throw ParseError(path, sc.line(), "missing whitespace after PGM maxval");
    ++p;
    const std::size_t bps = maxval < 256 ? 1 : 2;
    const std::size_t have = data.size() - p;
    if (have < npix * bps)
      throw ParseError(path, sizeLine,
                       "header promises " + std::to_string(w) + " x " + std::to_string(h) +
                           " pixels (" + std::to_string(npix * bps) + " bytes) but only " +
                           std::to_string(have) + " bytes follow");
    img.samples.resize(npix);
    const auto* src = reinterpret_cast<const unsigned char*>(data.data() + p);
    for (std::size_t i = 0; i < npix; ++i) {
      const unsigned v = bps == 1 ? src[i] : (unsigned(src[2 * i]) << 8) | src[2 * i + 1];
      if (v > static_cast<unsigned>(maxval))
        throw ParseError(
            path, "byte " + std::to_string(p + i * bps),
            "pixel value " + std::to_string(v) + " exceeds maxval " + std::to_string(maxval));
      img.samples[i] = static_cast<std::uint16_t>(v);
    }
  } else {
    // Each ascii sample takes at least two bytes; refuse absurd headers before allocating.
    if (npix > data.size())
      throw ParseError(path, sizeLine,
                       "header promises " + std::to_string(w) + " x " + std::to_string(h) +
                           " pixels but the file is only " + std::to_string(data.size()) +
                           " bytes");
    img.samples.resize(npix);
    for (std::size_t i = 0; i < npix; ++i) {
      long long v = 0;
      if (!sc.next("pixel value", v))
        throw ParseError(path, sc.tokenLine(),
                         "header promises " + std::to_string(npix) + " pixels, file ends after " +
                             std::to_string(i));
      if (v > maxval)
        throw ParseError(
            path, sc.line(),
            "pixel value " + std::to_string(v) + " exceeds maxval " + std::to_string(maxval));
      img.samples[i] = static_cast<std::uint16_t>(v);
    }
  }
  return img;
}

RasterImage readImage(const std::string& path) {
  if (detail::extensionOf(path) == ".pgm") return readPgm(path);
  return decodeStb(path, 0);
}

RasterImage readLuma(const std::string& path) {
  if (detail::extensionOf(path) == ".pgm") return readPgm(path);
  return decodeStb(path, 1);
}

}  // namespace wmrnav

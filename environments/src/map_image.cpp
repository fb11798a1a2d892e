#include "map_image.hpp"

#include <cctype>
#include <cstring>
#include <string_view>

#include <fmt/format.h>
#include <png.h>

#include "rtplan/framework/errors.hpp"
#include "rtplan/framework/file_io.hpp"

namespace rtplan::environments::detail {
namespace {

/// A 20000 x 20000 P2 file with 3-digit values is 1.6 GB; binary maps of that size are
/// 400 MB. Larger files are refused before they are read.
constexpr std::size_t kMaxImageFileBytes = std::size_t{512} << 20;

[[noreturn]] void fail(const std::string& path, std::string_view problem) {
  throw ConfigError(fmt::format("{}: {}", path, problem));
}

void checkSize(const std::string& path, long long width, long long height) {
  if (width <= 0 || height <= 0 || width > kMaxMapSide || height > kMaxMapSide ||
      static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height) > kMaxMapPixels) {
    fail(path, fmt::format("image size {} x {} is outside 1..{} per side and {} pixels", width,
                           height, kMaxMapSide, kMaxMapPixels));
  }
}

/// The PGM header and P2 body: whitespace-separated decimal numbers, '#' comments to the end
/// of a line wherever whitespace may be.
class PgmTokens {
 public:
  PgmTokens(const std::string& bytes, const std::string& path) : bytes_(bytes), path_(path) {}

  /// The next number; `what` names it in messages ("width", "maxval", "pixel" with its index
  /// when `index` >= 0; formatted only on failure, as P2 bodies have millions of numbers).
  long long number(std::string_view what, long long index = -1) {
    skipSpace();
    if (pos_ >= bytes_.size()) {
      fail(path_, fmt::format("truncated PGM: the file ends before the {}", name(what, index)));
    }
    if (!std::isdigit(static_cast<unsigned char>(bytes_[pos_]))) {
      fail(path_, fmt::format("bad PGM {}: expected a decimal number at byte {}, found '{}'", what,
                              pos_, printable(bytes_[pos_])));
    }
    long long value = 0;
    while (pos_ < bytes_.size() && std::isdigit(static_cast<unsigned char>(bytes_[pos_]))) {
      value = value * 10 + (bytes_[pos_] - '0');
      if (value > 1000000000LL) {
        fail(path_,
             fmt::format("bad PGM {}: number too large at byte {}", name(what, index), pos_));
      }
      ++pos_;
    }
    return value;
  }
  /// After maxval: exactly one whitespace byte, then the P5 raster.
  std::size_t rasterStart() {
    if (pos_ >= bytes_.size() || !std::isspace(static_cast<unsigned char>(bytes_[pos_]))) {
      fail(path_, "truncated PGM: no whitespace byte after maxval");
    }
    return pos_ + 1;
  }
  /// Only whitespace and comments may follow the last value.
  void expectEnd() {
    skipSpace();
    if (pos_ < bytes_.size()) {
      fail(path_, fmt::format("PGM has data after the last pixel, at byte {}", pos_));
    }
  }

 private:
  static std::string name(std::string_view what, long long index) {
    return index < 0 ? std::string(what) : fmt::format("{} {}", what, index);
  }
  static std::string printable(char c) {
    return std::isprint(static_cast<unsigned char>(c)) ? std::string(1, c)
                                                       : fmt::format("\\x{:02x}", c & 0xff);
  }
  void skipSpace() {
    while (pos_ < bytes_.size()) {
      if (bytes_[pos_] == '#') {
        while (pos_ < bytes_.size() && bytes_[pos_] != '\n' && bytes_[pos_] != '\r') {
          ++pos_;
        }
      } else if (std::isspace(static_cast<unsigned char>(bytes_[pos_]))) {
        ++pos_;
      } else {
        return;
      }
    }
  }

  const std::string& bytes_;
  const std::string& path_;
  std::size_t pos_ = 2;  // after the magic number ("P2" or "P5")
};

/// A value 0..maxval stretched to 0..255 (rounded), as an 8-bit reader sees it.
std::uint8_t to8Bit(long long value, long long maxval) {
  return static_cast<std::uint8_t>((value * 255 + maxval / 2) / maxval);
}

MapImage decodePgm(const std::string& bytes, const std::string& path) {
  const bool ascii = bytes[1] == '2';
  PgmTokens tokens(bytes, path);
  const long long width = tokens.number("width");
  const long long height = tokens.number("height");
  checkSize(path, width, height);
  const long long maxval = tokens.number("maxval");
  if (maxval < 1 || maxval > 255) {
    fail(path, fmt::format("bad PGM maxval {}: rtplan reads 8-bit maps (maxval 1..255)", maxval));
  }
  MapImage image;
  image.width = static_cast<int>(width);
  image.height = static_cast<int>(height);
  const auto pixels = static_cast<std::size_t>(width * height);
  image.gray.resize(pixels);
  if (ascii) {
    for (std::size_t i = 0; i < pixels; ++i) {
      const long long value = tokens.number("pixel", static_cast<long long>(i));
      if (value > maxval) {
        fail(path, fmt::format("PGM pixel {} is {}, above maxval {}", i, value, maxval));
      }
      image.gray[i] = to8Bit(value, maxval);
    }
    tokens.expectEnd();
    return image;
  }
  const std::size_t start = tokens.rasterStart();
  const std::size_t available = bytes.size() - std::min(start, bytes.size());
  if (available < pixels) {
    fail(path, fmt::format("truncated PGM: {} x {} needs {} pixel bytes, found {}", width, height,
                           pixels, available));
  }
  if (available > pixels) {
    fail(path, fmt::format("PGM has {} bytes after the last pixel", available - pixels));
  }
  for (std::size_t i = 0; i < pixels; ++i) {
    const auto value = static_cast<unsigned char>(bytes[start + i]);
    if (value > maxval) {
      fail(path, fmt::format("PGM pixel {} is {}, above maxval {}", i, value, maxval));
    }
    image.gray[i] = to8Bit(value, maxval);
  }
  return image;
}

/// libpng's simplified API: no setjmp in our code, errors come back in image.message.
MapImage decodePng(const std::string& bytes, const std::string& path) {
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&png, bytes.data(), bytes.size())) {
    fail(path, fmt::format("bad PNG: {}", png.message));
  }
  if ((png.format & PNG_FORMAT_FLAG_LINEAR) != 0) {
    png_image_free(&png);
    fail(path, "16-bit PNG: rtplan reads 8-bit maps (save the map with 8 bits per channel)");
  }
  checkSize(path, png.width, png.height);
  // Keep the file's own channels (gray or colour, with or without alpha), so libpng makes no
  // colour conversion; a palette is expanded to them.
  const bool color = (png.format & PNG_FORMAT_FLAG_COLOR) != 0;
  const bool hasAlpha = (png.format & PNG_FORMAT_FLAG_ALPHA) != 0;
  png.format = (color ? PNG_FORMAT_RGB : PNG_FORMAT_GRAY) | (hasAlpha ? PNG_FORMAT_FLAG_ALPHA : 0);
  const std::size_t channels = PNG_IMAGE_PIXEL_CHANNELS(png.format);
  std::vector<std::uint8_t> raster(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, raster.data(), 0, nullptr)) {
    const std::string message = png.message;
    png_image_free(&png);
    fail(path, fmt::format("bad PNG: {}", message));
  }
  MapImage image;
  image.width = static_cast<int>(png.width);
  image.height = static_cast<int>(png.height);
  const std::size_t pixels = std::size_t{png.width} * std::size_t{png.height};
  const std::size_t colorChannels = color ? 3 : 1;
  image.gray.resize(pixels);
  if (hasAlpha) {
    image.alpha.resize(pixels);
  }
  for (std::size_t i = 0; i < pixels; ++i) {
    const std::uint8_t* px = &raster[i * channels];
    unsigned sum = 0;
    for (std::size_t c = 0; c < colorChannels; ++c) {
      sum += px[c];
    }
    image.gray[i] = static_cast<std::uint8_t>(sum / colorChannels);  // integer, as ROS
    if (hasAlpha) {
      image.alpha[i] = px[colorChannels];
    }
  }
  return image;
}

}  // namespace

MapImage decodeMapImage(const std::string& bytes, const std::string& path) {
  if (bytes.size() >= 2 && bytes[0] == 'P' && (bytes[1] == '2' || bytes[1] == '5')) {
    return decodePgm(bytes, path);
  }
  if (bytes.size() >= 8 &&
      png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8) == 0) {
    return decodePng(bytes, path);
  }
  fail(path, "not a PGM (P2 or P5) or PNG image");
}

MapImage readMapImage(const std::string& path) {
  return decodeMapImage(readRegularFile(path, "the map image", kMaxImageFileBytes), path);
}

}  // namespace rtplan::environments::detail

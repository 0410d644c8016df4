// SPDX-License-Identifier: MIT
#include "planner/map/image_pixels.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <sstream>

#include "planner/core/input_error.h"
#include "planner/map/map_limits.h"

namespace bd::imageio {

namespace {

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(path + ": cannot open image (" + std::strerror(errno) + ")");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

// Binary PGM (P5), the ROS map format, is decoded here rather than by OpenCV so that a file cut
// short is reported precisely (expected and found byte counts) instead of as "unreadable".
bool isBinaryPgm(const std::string& bytes) {
  return bytes.size() >= 2 && bytes[0] == 'P' && bytes[1] == '5';
}

ImagePixels decodeP5(const std::string& bytes, const std::string& path) {
  std::size_t pos = 2;
  auto fail = [&](const std::string& what) {
    throw InputError(path + ": not a valid PGM image: " + what);
  };
  auto nextNumber = [&](const char* name) -> long {
    for (;;) {
      while (pos < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[pos])))
        ++pos;
      if (pos < bytes.size() && bytes[pos] == '#') {
        while (pos < bytes.size() && bytes[pos] != '\n')
          ++pos;
        continue;
      }
      break;
    }
    if (pos >= bytes.size() || !std::isdigit(static_cast<unsigned char>(bytes[pos]))) {
      fail(std::string("missing or non-numeric ") + name + " in the header");
    }
    long value = 0;
    while (pos < bytes.size() && std::isdigit(static_cast<unsigned char>(bytes[pos]))) {
      value = value * 10 + (bytes[pos] - '0');
      if (value > kMaxMapPixels)
        fail(std::string(name) + " is larger than the map limit of " + mapLimitText());
      ++pos;
    }
    return value;
  };
  const long width = nextNumber("width");
  const long height = nextNumber("height");
  const long maxval = nextNumber("maximum grey value");
  checkMapSize(width, height, path);
  if (maxval <= 0 || maxval > 65535)
    fail("maximum grey value must be 1..65535");
  if (pos >= bytes.size() || !std::isspace(static_cast<unsigned char>(bytes[pos]))) {
    fail("header not followed by a whitespace");
  }
  ++pos;
  const std::size_t bytesPerSample = maxval < 256 ? 1 : 2;
  const std::size_t needed = static_cast<std::size_t>(width) * height * bytesPerSample;
  if (bytes.size() - pos < needed) {
    fail("truncated: expected " + std::to_string(needed) + " bytes of pixel data for " +
         std::to_string(width) + "x" + std::to_string(height) + ", found " +
         std::to_string(bytes.size() - pos));
  }
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data() + pos);
  cv::Mat mat;
  if (bytesPerSample == 1) {
    mat = cv::Mat(static_cast<int>(height), static_cast<int>(width), CV_8UC1);
    std::memcpy(mat.data, data, needed);
  } else {
    mat = cv::Mat(static_cast<int>(height), static_cast<int>(width), CV_16UC1);
    auto* out = reinterpret_cast<unsigned short*>(mat.data);
    for (std::size_t i = 0; i < needed / 2; ++i) {
      out[i] = static_cast<unsigned short>(data[2 * i] << 8 | data[2 * i + 1]);
    }
  }
  if (maxval != 255 && maxval != 65535) {
    // Rescale to the full range, so that grey() divides by 255 or 65535 (saturating above maxval).
    mat.convertTo(mat, mat.depth(), (bytesPerSample == 1 ? 255.0 : 65535.0) / maxval);
  }
  return ImagePixels(mat);
}

std::uint32_t bigEndian(const std::string& b, std::size_t at, int bytes) {
  std::uint32_t v = 0;
  for (int k = 0; k < bytes; ++k)
    v = v << 8 | static_cast<unsigned char>(b[at + k]);
  return v;
}

std::int64_t littleEndianSigned32(const std::string& b, std::size_t at) {
  std::uint32_t v = 0;
  for (int k = 3; k >= 0; --k)
    v = v << 8 | static_cast<unsigned char>(b[at + k]);
  return static_cast<std::int32_t>(v);
}

struct HeaderSize {
  long long width = 0, height = 0;
};

// JPEG: the first start-of-frame marker (SOF0..SOF15 except DHT, JPG and DAC) holds the size.
std::optional<HeaderSize> jpegSize(const std::string& b) {
  std::size_t pos = 2;
  while (pos + 9 < b.size()) {
    if (static_cast<unsigned char>(b[pos]) != 0xFF)
      return std::nullopt;
    const unsigned marker = static_cast<unsigned char>(b[pos + 1]);
    if (marker == 0xFF) {  // fill byte
      ++pos;
      continue;
    }
    if (marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC)
      return HeaderSize{bigEndian(b, pos + 7, 2), bigEndian(b, pos + 5, 2)};
    pos += 2 + bigEndian(b, pos + 2, 2);
  }
  return std::nullopt;
}

// The size the file's header claims, read without decoding (PNG, BMP, JPEG; PGM/PNM is parsed in
// full above or by OpenCV after a header check of its own). Nothing for other formats: OpenCV's
// decoders then apply their own limit (2^30 pixels) and the size is checked after decoding.
std::optional<HeaderSize> claimedSize(const std::string& b) {
  static const char kPng[] = "\x89PNG\r\n\x1a\n";
  if (b.size() >= 24 && b.compare(0, 8, kPng, 8) == 0 && b.compare(12, 4, "IHDR") == 0)
    return HeaderSize{bigEndian(b, 16, 4), bigEndian(b, 20, 4)};
  if (b.size() >= 26 && b[0] == 'B' && b[1] == 'M') {
    const std::int64_t h = littleEndianSigned32(b, 22);
    return HeaderSize{littleEndianSigned32(b, 18), h < 0 ? -h : h};
  }
  if (b.size() >= 4 && static_cast<unsigned char>(b[0]) == 0xFF &&
      static_cast<unsigned char>(b[1]) == 0xD8)
    return jpegSize(b);
  if (b.size() >= 2 && b[0] == 'P' && b[1] >= '1' && b[1] <= '7' && b[1] != '5') {
    std::istringstream header(b.substr(2, 64));
    long long w = 0, h = 0;
    if (header >> w >> h)
      return HeaderSize{w, h};
  }
  return std::nullopt;
}

}  // namespace

ImagePixels::ImagePixels(cv::Mat image)
    : m_image(std::move(image)), m_scale(m_image.depth() == CV_16U ? 65535.0 : 255.0) {}

double ImagePixels::channel(int col, int row, int k) const {
  const int n = m_image.channels();
  if (m_image.depth() == CV_16U)
    return m_image.ptr<unsigned short>(row)[col * n + k] / m_scale;
  return m_image.ptr<unsigned char>(row)[col * n + k] / m_scale;
}

double ImagePixels::grey(int col, int row) const {
  const int colours = hasAlpha() ? m_image.channels() - 1 : m_image.channels();
  double sum = 0.0;
  for (int k = 0; k < colours; ++k)
    sum += channel(col, row, k);
  return sum / colours;
}

double ImagePixels::alpha(int col, int row) const {
  return hasAlpha() ? channel(col, row, m_image.channels() - 1) : 1.0;
}

ImagePixels readImagePixels(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw InputError(path + ": image file does not exist");
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(path + ": is a directory, not an image");
  }
  const std::string bytes = readAll(path);
  if (bytes.empty())
    throw InputError(path + ": image file is empty");
  if (isBinaryPgm(bytes))
    return decodeP5(bytes, path);
  // Refuse a header that claims too large an image before OpenCV allocates its pixels.
  if (const auto size = claimedSize(bytes))
    checkMapSize(size->width, size->height, path);

  cv::Mat mat;
  try {
    const cv::Mat buffer(1, static_cast<int>(bytes.size()), CV_8U, const_cast<char*>(bytes.data()));
    mat = cv::imdecode(buffer, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throw InputError(path + ": cannot decode image (" + e.what() + ")");
  }
  if (mat.empty() || mat.dims != 2 || mat.rows <= 0 || mat.cols <= 0) {
    throw InputError(path + ": not a readable image (unknown format, corrupt or truncated)");
  }
  if (mat.depth() != CV_8U && mat.depth() != CV_16U) {
    throw InputError(path + ": unsupported pixel depth (use 8 or 16 bit per channel)");
  }
  checkMapSize(mat.cols, mat.rows, path);
  return ImagePixels(mat);
}

std::string encodePgm(int width, int height, const std::vector<unsigned char>& pixels) {
  std::string out = "P5\n" + std::to_string(width) + " " + std::to_string(height) + "\n255\n";
  out.append(reinterpret_cast<const char*>(pixels.data()), pixels.size());
  return out;
}

}  // namespace bd::imageio

// SPDX-License-Identifier: MIT
#include "planner/map/image_pixels.h"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <sstream>

#include "planner/core/input_error.h"
#include "planner/map/map_limits.h"

namespace bd::imageio {

namespace {

// libpng and libjpeg report a bad file on stderr themselves, which would make a second line next to
// the product's one message. While an image is decoded, file descriptor 2 goes to a temporary file
// (decodes are serialised for that); what was written is handed back: the caller puts it into its
// message when the decode failed, and writes it to stderr after all when the decode succeeded (so
// another thread's output in that moment is not lost).
// Not in sanitizer builds: a crash report inside the decoder must reach the real stderr.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define BD_CAPTURE_DECODER_STDERR 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(undefined_behavior_sanitizer)
#define BD_CAPTURE_DECODER_STDERR 0
#endif
#endif
#ifndef BD_CAPTURE_DECODER_STDERR
#define BD_CAPTURE_DECODER_STDERR 1
#endif

class StderrCapture {
 public:
  StderrCapture() : m_lock(mutex()) {
    if (!BD_CAPTURE_DECODER_STDERR)
      return;
    std::fflush(stderr);
    m_file = std::tmpfile();
    m_saved = m_file ? ::dup(2) : -1;
    if (m_saved >= 0 && ::dup2(::fileno(m_file), 2) < 0) {
      ::close(m_saved);
      m_saved = -1;
    }
  }
  ~StderrCapture() { finish(); }
  StderrCapture(const StderrCapture&) = delete;
  StderrCapture& operator=(const StderrCapture&) = delete;

  // Restores stderr and returns what was written to it meanwhile.
  std::string finish() {
    std::string text;
    if (m_saved >= 0) {
      std::fflush(stderr);
      ::dup2(m_saved, 2);
      ::close(m_saved);
      m_saved = -1;
      std::rewind(m_file);
      char buffer[512];
      std::size_t n = 0;
      while ((n = std::fread(buffer, 1, sizeof buffer, m_file)) > 0 && text.size() < 4096)
        text.append(buffer, n);
    }
    if (m_file) {
      std::fclose(m_file);
      m_file = nullptr;
    }
    return text;
  }

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> m_lock;
  std::FILE* m_file = nullptr;
  int m_saved = -1;
};

// "libpng error: X\nlibpng error: Y\n" -> "libpng error: X; libpng error: Y".
std::string oneLine(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r'))
    text.pop_back();
  for (std::size_t i = 0; (i = text.find('\n', i)) != std::string::npos;)
    text.replace(i, 1, "; ");
  return text;
}

std::uint32_t crc32(const char* data, std::size_t size, std::uint32_t crc = 0) {
  static const auto table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t n = 0; n < 256; ++n) {
      std::uint32_t c = n;
      for (int k = 0; k < 8; ++k)
        c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  crc = ~crc;
  for (std::size_t i = 0; i < size; ++i)
    crc = table[(crc ^ static_cast<unsigned char>(data[i])) & 0xFF] ^ (crc >> 8);
  return ~crc;
}

std::uint32_t bigEndian(const std::string& b, std::size_t at, int bytes);

// A PNG's chunk structure, checked before libpng sees it (libpng reports a cut or damaged file on
// stderr itself): every chunk complete with a matching CRC, up to IEND. Empty when it is sound.
std::string pngStructureProblem(const std::string& b) {
  std::size_t pos = 8;
  while (pos + 12 <= b.size()) {
    const std::uint32_t length = bigEndian(b, pos, 4);
    const std::string type = b.substr(pos + 4, 4);
    if (length > b.size() - pos - 12)
      return "truncated: the file ends inside its " + type + " chunk";
    if (crc32(b.data() + pos + 4, length + 4) != bigEndian(b, pos + 8 + length, 4))
      return "corrupt: the CRC of its " + type + " chunk does not match";
    if (type == "IEND")
      return {};
    pos += 12 + length;
  }
  return "truncated: no IEND chunk";
}

// The first `limit` bytes: enough for every header claimedSize reads.
std::string readHead(const std::string& path, std::size_t limit) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(path + ": cannot open image (" + std::strerror(errno) + ")");
  std::string head(limit, '\0');
  in.read(head.data(), static_cast<std::streamsize>(limit));
  head.resize(static_cast<std::size_t>(in.gcount()));
  return head;
}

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

// The size the file's header claims, read from its first bytes without decoding (PNG, BMP, JPEG,
// PGM/PPM/PBM without comments in the header; decodeP5 checks the rest again). Nothing for other
// formats: OpenCV's decoders then apply their own limit (2^30 pixels) and the size is checked
// after decoding.
bool isPng(const std::string& b) {
  return b.size() >= 8 && b.compare(0, 8, "\x89PNG\r\n\x1a\n", 8) == 0;
}

std::optional<HeaderSize> claimedSize(const std::string& b) {
  if (b.size() >= 24 && isPng(b) && b.compare(12, 4, "IHDR") == 0)
    return HeaderSize{bigEndian(b, 16, 4), bigEndian(b, 20, 4)};
  if (b.size() >= 26 && b[0] == 'B' && b[1] == 'M') {
    const std::int64_t h = littleEndianSigned32(b, 22);
    return HeaderSize{littleEndianSigned32(b, 18), h < 0 ? -h : h};
  }
  if (b.size() >= 4 && static_cast<unsigned char>(b[0]) == 0xFF &&
      static_cast<unsigned char>(b[1]) == 0xD8)
    return jpegSize(b);
  if (b.size() >= 2 && b[0] == 'P' && b[1] >= '1' && b[1] <= '7') {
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
  // Refuse a header that claims too large an image before the file is read whole or OpenCV
  // allocates its pixels.
  const std::string head = readHead(path, 1 << 16);
  if (head.empty())
    throw InputError(path + ": image file is empty");
  if (const auto size = claimedSize(head))
    checkMapSize(size->width, size->height, path);
  const std::string bytes = readAll(path);
  if (bytes.empty())
    throw InputError(path + ": image file is empty");
  if (isBinaryPgm(bytes))
    return decodeP5(bytes, path);

  if (isPng(bytes)) {
    if (const std::string problem = pngStructureProblem(bytes); !problem.empty())
      throw InputError(path + ": not a readable PNG image (" + problem + ")");
  }
  cv::Mat mat;
  std::string decoderSaid;
  {
    StderrCapture capture;
    try {
      const cv::Mat buffer(1, static_cast<int>(bytes.size()), CV_8U,
                           const_cast<char*>(bytes.data()));
      mat = cv::imdecode(buffer, cv::IMREAD_UNCHANGED);
    } catch (const cv::Exception& e) {
      decoderSaid = oneLine(capture.finish());
      throw InputError(path + ": cannot decode image (" + oneLine(e.what()) + ")");
    }
    decoderSaid = oneLine(capture.finish());
  }
  if (mat.empty() || mat.dims != 2 || mat.rows <= 0 || mat.cols <= 0) {
    throw InputError(path + ": not a readable image (unknown format, corrupt or truncated" +
                     (decoderSaid.empty() ? std::string() : ": " + decoderSaid) + ")");
  }
  if (!decoderSaid.empty())
    std::fprintf(stderr, "%s\n", decoderSaid.c_str());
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

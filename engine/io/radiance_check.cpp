// Luster engine: the Radiance header parse and scanline walk of radiance_check.h. The header rules
// are stb_image's (stbi__hdr_load), so a file this accepts is one stb reads the same way; the
// scanline rules are stricter where stb's would hang, over-allocate or restart the image.
#include "io/radiance_check.h"

#include <cstring>

namespace luster::engine {

namespace {

/// stb_image's line buffer (STBI__HDR_BUFLEN 1024, one byte for the terminator): a longer header
/// line is cut there by stb, and refused here rather than parsed differently.
constexpr size_t kMaxHeaderLine = 1023;
/// stb_image's STBI_MAX_DIMENSIONS.
constexpr uint64_t kMaxSide = uint64_t(1) << 24;

/// One header line from `pos` (without its '\n'); false at the end of the bytes with no line left.
bool nextLine(const uint8_t* bytes, size_t size, size_t& pos, std::string& line, bool& ended) {
  if (pos >= size) return false;
  const size_t start = pos;
  while (pos < size && bytes[pos] != '\n') ++pos;
  line.assign(reinterpret_cast<const char*>(bytes + start), pos - start);
  ended = pos < size;  // a '\n' closed it
  if (ended) ++pos;
  return true;
}

/// A decimal count from `s` at `i` (digits only, no sign), at most kMaxSide.
bool parseSide(const std::string& s, size_t& i, uint64_t& v) {
  const size_t start = i;
  v = 0;
  while (i < s.size() && s[i] >= '0' && s[i] <= '9') {
    v = v * 10 + uint64_t(s[i] - '0');
    if (v > kMaxSide) return false;
    ++i;
  }
  return i > start;
}

std::string at(size_t offset) { return " at byte " + std::to_string(offset); }

}  // namespace

bool hasRadianceSignature(const uint8_t* bytes, size_t size) {
  auto starts = [&](const char* s) {
    return bytes && size >= std::strlen(s) && std::memcmp(bytes, s, std::strlen(s)) == 0;
  };
  return starts("#?RADIANCE\n") || starts("#?RGBE\n");
}

bool checkRadianceFile(const uint8_t* bytes, size_t size, RadianceHeader& header, std::string& why) {
  if (!hasRadianceSignature(bytes, size)) {
    why = "does not begin with the Radiance signature line \"#?RADIANCE\" (or \"#?RGBE\")";
    return false;
  }
  size_t pos = 0;
  std::string line;
  bool ended = false;
  nextLine(bytes, size, pos, line, ended);  // the signature
  bool format = false;
  for (int n = 2;; ++n) {
    const size_t lineStart = pos;
    if (!nextLine(bytes, size, pos, line, ended)) {
      why = "ends inside its header (no empty line before the resolution line)";
      return false;
    }
    if (line.size() > kMaxHeaderLine) {
      why = "header line " + std::to_string(n) + at(lineStart) + " is " + std::to_string(line.size()) +
            " characters long, more than the 1023 a Radiance reader keeps";
      return false;
    }
    if (line.empty()) break;
    format = format || line == "FORMAT=32-bit_rle_rgbe";
  }
  if (!format) {
    why = "has no \"FORMAT=32-bit_rle_rgbe\" header line (the only Radiance pixel format read here)";
    return false;
  }
  const size_t resolutionAt = pos;
  std::string resolution;
  if (!nextLine(bytes, size, pos, resolution, ended) || !ended) {
    why = "ends before its resolution line is complete" + at(resolutionAt);
    return false;
  }
  uint64_t w = 0, h = 0;
  // Spaces as stb's strtol skips them; a sign or any other character is refused.
  size_t i = 3;
  auto spaces = [&]() {
    while (i < resolution.size() && resolution[i] == ' ') ++i;
  };
  bool ok = resolution.compare(0, 3, "-Y ") == 0;
  spaces();
  ok = ok && parseSide(resolution, i, h);
  spaces();
  ok = ok && resolution.compare(i, 3, "+X ") == 0;
  i += 3;
  spaces();
  ok = ok && parseSide(resolution, i, w);
  spaces();
  ok = ok && i == resolution.size();
  if (!ok) {
    why = "has the resolution line \"" + resolution.substr(0, 64) + "\"" + at(resolutionAt) +
          ", expected \"-Y <height> +X <width>\" (rows top to bottom, at most 16777216 each)";
    return false;
  }
  if (w == 0 || h == 0) {
    why = "declares an empty image (" + std::to_string(w) + "x" + std::to_string(h) + ")";
    return false;
  }
  header = {uint32_t(w), uint32_t(h), pos};
  const size_t data = size - pos;
  auto flat = [&]() {
    // Flat RGBE: 4 bytes a pixel, compared without multiplying into a wrap (w, h <= 2^24).
    if (uint64_t(data) / 4 / w < h) {
      why = "holds " + std::to_string(data) + " bytes of flat RGBE pixels after its header, but " + std::to_string(w) +
            "x" + std::to_string(h) + " pixels need " + std::to_string(4 * w * h) + ": the file is cut off";
      return false;
    }
    return true;
  };
  // stb reads run-length scanlines only for 8 <= width < 32768, as the format defines them.
  if (w < 8 || w >= 32768) return flat();
  for (uint64_t row = 0; row < h; ++row) {
    const size_t rowAt = pos;
    // Messages are built only on failure: this loop runs once per code of the file.
    auto scanline = [row]() { return "scanline " + std::to_string(row); };
    if (size - pos < 4) {
      why = scanline() + at(rowAt) + " is cut off: " + std::to_string(h) + " scanlines declared";
      return false;
    }
    const uint8_t* p = bytes + pos;
    if (p[0] != 2 || p[1] != 2 || (p[2] & 0x80) != 0) {
      if (row == 0) return flat();  // a flat file: its first pixel is not a scanline marker
      why = scanline() + at(rowAt) + " is not run-length encoded while the scanlines before it are";
      return false;
    }
    const uint64_t length = (uint64_t(p[2]) << 8) | p[3];
    if (length != w) {
      why = scanline() + at(rowAt) + " declares " + std::to_string(length) + " pixels, the image is " +
            std::to_string(w) + " wide";
      return false;
    }
    pos += 4;
    for (int channel = 0; channel < 4; ++channel) {
      uint64_t filled = 0;
      while (filled < w) {
        const size_t codeAt = pos;
        auto where = [&]() { return scanline() + " channel " + std::to_string(channel) + at(codeAt); };
        if (pos >= size) {
          why = scanline() + " ends after " + std::to_string(filled) + " of " + std::to_string(w) +
                " pixels of channel " + std::to_string(channel) + at(codeAt) + ": the file is cut off";
          return false;
        }
        const uint64_t code = bytes[pos++];
        // A code above 128 repeats the next byte code - 128 times; otherwise code bytes follow.
        const bool run = code > 128;
        const uint64_t count = run ? code - 128 : code;
        const uint64_t payload = run ? 1 : count;
        if (count == 0) {
          why = where() + " has a run-length code of 0 (no pixel: a decoder would not advance)";
          return false;
        }
        if (count > w - filled) {
          why = where() + " has a " + (run ? "run" : "dump") + " of " + std::to_string(count) + " pixels, but only " +
                std::to_string(w - filled) + " are left in the scanline";
          return false;
        }
        if (size - pos < payload) {
          why = scanline() + " ends inside a " + (run ? "run" : "dump") + " of channel " + std::to_string(channel) +
                at(codeAt) + ": the file is cut off";
          return false;
        }
        pos += size_t(payload);
        filled += count;
      }
    }
  }
  return true;
}

}  // namespace luster::engine

// Luster engine: image files (PNG, EXR) and decoding of G-buffer readbacks.
//
// Every write is atomic: the file is written as `<path>.tmp-<pid>` and renamed over `path`,
// so a reader (or a crashed run) never sees a half-written image. Functions return false and
// fill `error` with a sentence naming the file on failure.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>
#include <vector>

namespace luster::engine {

/// A float image, top row first, `channels` interleaved floats per pixel (1 to 4).
struct FloatImage {
  uint32_t width = 0, height = 0, channels = 4;
  std::vector<float> pixels;
  float at(uint32_t x, uint32_t y, uint32_t c) const { return pixels[(size_t(y) * width + x) * channels + c]; }
};

/// The red-cyan anaglyph of two linear eye images (channels >= 3) as the library's TonemappedSrgb
/// Anaglyph output makes it: tonemap each eye, Dubois (luster/display.h), sRGB-encode. The result
/// is display-referred RGB in [0, 1] (for writePngDirect). Both images must have the same size.
FloatImage anaglyphSrgb(const FloatImage& left, const FloatImage& right, float exposure);

/// Linear radiance to a display PNG: x * exposure, then luster_tonemap (ACES fit) and
/// luster_srgb_encode per channel, 8-bit RGB. Uses the first 3 channels (1 channel: grey).
bool writePngTonemapped(const std::string& path, const FloatImage& image, float exposure, std::string& error);
/// Values already in [0,1] (display-referred, e.g. a normal visualisation), sRGB-encoded as given.
bool writePngDirect(const std::string& path, const FloatImage& image, std::string& error);
/// Linear float EXR with 1 (Y), 2 (R,G), 3 (R,G,B) or 4 (R,G,B,A) channels, 32-bit float, ZIP.
bool writeExr(const std::string& path, const FloatImage& image, std::string& error);
/// A single-channel float map (depth, weights) as EXR channel Y.
bool writeExrMap(const std::string& path, uint32_t width, uint32_t height, const std::vector<float>& values,
                 std::string& error);

/// Writes a text file (a report, a summary) atomically: temporary file, then rename.
bool writeTextAtomic(const std::string& path, const std::string& text, std::string& error);
/// Writes `size` bytes (an encoded file: JPEG, MPO) atomically, as writeTextAtomic.
bool writeBytesAtomic(const std::string& path, const void* data, size_t size, std::string& error);
/// The temporary every atomic write of `path` goes through (`<path>.tmp-<pid>`), for writers that
/// produce the file themselves (e.g. through a library); finish with commitAtomic.
std::string atomicTempPath(const std::string& path);
/// Renames the finished temporary `tmp` over `path`; removes the temporary on failure.
bool commitAtomic(const std::string& tmp, const std::string& path, std::string& error);

/// Reads an EXR (any of the layouts writeExr makes; channels as stored: Y / RG / RGB / RGBA).
bool readExr(const std::string& path, FloatImage& image, std::string& error);
/// Reads a PNG as floats in [0,1] (encoded values, no sRGB decoding), 1 to 4 channels as stored.
bool readPng(const std::string& path, FloatImage& image, std::string& error);

/// Decodes tightly packed readback bytes of a G-buffer format to RGBA floats:
///   B10G11R11_UFLOAT_PACK32 -> (r, g, b, 1); R16G16B16A16_SFLOAT -> rgba;
///   R16G16_SNORM            -> the octahedral-decoded unit normal (x, y, z, 0) (sky decodes to (0,0,1));
///   D32_SFLOAT / R32_SFLOAT -> (d, 0, 0, 0); R8G8B8A8_* -> rgba / 255.
/// Returns false for any other format or a byte count that does not match.
bool decodeToRgba(VkFormat format, uint32_t width, uint32_t height, const std::vector<uint8_t>& bytes, FloatImage& out,
                  std::string& error);

/// Unpacks one B10G11R11_UFLOAT_PACK32 texel (R in bits 0-10, G 11-21, B 22-31).
void unpackB10G11R11(uint32_t packed, float rgb[3]);
float halfToFloat(uint16_t h);

}  // namespace luster::engine

// luster-convert: JPEG through libjpeg-turbo (Debian's libjpeg62-turbo), and the two stereo JPEG
// containers built on it: MPO (CIPA DC-007 multi-picture format) and JPS (side-by-side JPEG).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace luster::convert {

/// Encodes 8-bit RGB (width * height * 3 bytes, top row first) as a baseline JFIF JPEG.
bool encodeJpeg(uint32_t width, uint32_t height, const std::vector<uint8_t>& rgb, int quality,
                std::vector<uint8_t>& out, std::string& error);
/// Decodes a JPEG to 8-bit RGB (for the tests and for checking what was written).
bool decodeJpeg(const uint8_t* data, size_t size, uint32_t& width, uint32_t& height, std::vector<uint8_t>& rgb,
                std::string& error);

/// A two-image MPO (CIPA DC-007, "Multi-Frame Image: Disparity", the stereo type): the left JPEG
/// with an APP2 "MPF" segment holding the MP Index IFD (two MP entries whose offsets and sizes point
/// at the images, the first flagged as the representative image) and its MP Attribute IFD
/// (MPIndividualNum 1: the leftmost viewpoint; BaseViewpointNum 1), then the right JPEG with its
/// own APP2 MP Attribute IFD (MPIndividualNum 2). Both inputs are complete JPEG streams (SOI..EOI).
std::vector<uint8_t> buildMpo(const std::vector<uint8_t>& leftJpeg, const std::vector<uint8_t>& rightJpeg);

/// One image of a parsed MPO.
struct MpoImage {
  size_t offset = 0, size = 0;  ///< in the file, SOI to EOI inclusive
  uint32_t attribute = 0;       ///< the MP entry's individual image attribute
  uint32_t individualNum = 0;   ///< MPIndividualNum from the image's MP Attribute IFD (0: absent)
};
/// Parses an MPO back: the MP Index IFD of the first image's APP2, each entry's image (which must
/// start with SOI and end with EOI where the entry says), and each image's MPIndividualNum.
/// false + `error` on any inconsistency. Used by the tests; no assumption about who wrote the file.
bool parseMpo(const std::vector<uint8_t>& file, std::vector<MpoImage>& images, std::string& error);

/// Writes `bytes` to `path` atomically (`path.tmp-<pid>`, then rename).
bool writeFileAtomic(const std::string& path, const std::vector<uint8_t>& bytes, std::string& error);

}  // namespace luster::convert

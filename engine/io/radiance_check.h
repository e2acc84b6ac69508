// Luster engine: a Radiance .hdr (RGBE) file's header and scanlines checked against the bytes
// actually present, before stb_image decodes it. stb allocates width * height * 3 floats from the
// header alone (a 56-byte file declaring 16384 x 8192 pixels asks for 1.5 GiB), and its run-length decoder (Debian's
// 2022-09-08 stb) never advances on a zero count: a file cut off inside a run-length scanline,
// where stb reads zeros past the end, made it loop forever. After this check the decoder sees
// only files whose every scanline decodes to exactly the declared width.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace luster::engine {

/// What checkRadianceFile found: the declared size and where the pixel data begins.
struct RadianceHeader {
  uint32_t width = 0;
  uint32_t height = 0;
  size_t dataOffset = 0;
};

/// Whether `bytes` starts like a Radiance file ("#?RADIANCE" or "#?RGBE" and a newline).
bool hasRadianceSignature(const uint8_t* bytes, size_t size);

/// Parses the header the way stb_image does (signature line, lines up to an empty one, one of
/// them "FORMAT=32-bit_rle_rgbe", then "-Y <height> +X <width>") and walks the pixel data: either
/// every scanline run-length encoded (2, 2, width as 16 bits, then four channels of runs and dumps
/// that add up to exactly the width) or, for a file whose first scanline is not, flat RGBE at 4
/// bytes a pixel. On failure `why` names the line or the scanline and its byte offset, e.g.
/// "scanline 3 at byte 412 ends after 57 of 64 pixels of channel 1: the file is cut off".
/// Bytes past the last scanline are allowed (stb ignores them). Decodes no pixel.
bool checkRadianceFile(const uint8_t* bytes, size_t size, RadianceHeader& header, std::string& why);

}  // namespace luster::engine

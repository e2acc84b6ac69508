// Luster engine: an OpenEXR header's declared pixels checked against the size of its file, before
// tinyexr allocates them. tinyexr sizes its planes from the header's dataWindow alone: a 417-byte
// file declaring 8388607 x 16 pixels made engine::readExr allocate 3 GB and return them (seen
// with /usr/bin/time while writing the environment fuzz target). After this check the pixels any
// EXR reader allocates are bounded by the file's size times the densest compression's ratio.
#pragma once

#include <cstdint>
#include <string>

namespace luster::engine {

/// The most bytes of stored pixel data one byte of file can decode to, over EXR's lossless
/// compressions: PXR24 (zlib at deflate's 1032:1 over floats stored as 24 bits: x 4/3) is the
/// densest; ZIP and ZIPS 1032, PIZ about 454 (Huffman: up to 255 repeats of a 16-bit value from
/// a code of 1 bit or more and an 8-bit count), RLE 64 (a count byte and a value byte give 128
/// bytes), none 1. tinyexr reads none, RLE, ZIPS, ZIP and PIZ (not PXR24, nor the lossy B44 and
/// DWA), so for it the bound has a 4/3 margin: its densest file, a constant float image in ZIP,
/// measures 953:1 (tests/engine/test_exr_check.cpp).
constexpr uint64_t kExrMaxRatio = 1376;

/// Whether the pixels an EXR header declares can come from the file at `path`: its data window
/// (`minX`..`maxX` by `minY`..`maxY`, inclusive, as OpenEXR stores it) of `channels` channels whose
/// OpenEXR pixel types (0 uint, 1 half, 2 float: 4, 2 and 4 stored bytes) are `pixelTypes`, at
/// kExrMaxRatio. On failure `why` is a predicate for the file, e.g. "declares 8388607x16 pixels of
/// 12 bytes (1610612544 bytes), more than its 417 bytes can hold at 1376:1, the densest EXR
/// compression"; an empty or inverted window, or a file whose size cannot be read, is refused too.
bool exrPixelsFitTheFile(const std::string& path, int minX, int minY, int maxX, int maxY, const int* pixelTypes,
                         int channels, std::string& why);

}  // namespace luster::engine

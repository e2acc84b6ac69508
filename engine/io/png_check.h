// Luster engine: a PNG's chunk structure checked against the bytes actually present, before
// stb_image sees the file. stb trusts each chunk's declared length when it grows its buffer
// for the compressed data: a 75-byte file whose second IDAT claims 2^30 + 1 bytes made it allocate
// 2 GiB before finding the data missing (found by fuzz_images). After this check every allocation
// stb makes for the compressed stream is bounded by twice the file's size, and the image's
// own buffers by what the compressed data can inflate to.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace luster::engine {

/// Deflate's greatest compression ratio (a 258-byte match coded in about 2 bits): no valid
/// zlib stream of n bytes inflates to more than n * kDeflateMaxRatio bytes.
constexpr uint64_t kDeflateMaxRatio = 1032;

/// Whether `bytes` starts with the 8-byte PNG signature.
bool hasPngSignature(const uint8_t* bytes, size_t size);

/// The width and height of the IHDR chunk at its fixed place after the signature (bytes 16 to 23);
/// false when the file is too short or that chunk is not IHDR. Nothing else is checked.
bool pngHeaderSize(const uint8_t* bytes, size_t size, uint32_t& width, uint32_t& height);

/// Walks the chunks of the PNG in `bytes` (signature included): every chunk's declared length
/// must fit in the bytes left (and in 2^31 - 1, the PNG limit), IHDR must come first, and the
/// IDAT chunks together must be able to inflate to the image IHDR declares. On failure `why`
/// names the chunk, its byte offset and the numbers (e.g. "chunk IDAT at byte 33 declares
/// 1073741825 bytes of data, but only 60 bytes follow its header"). Does not check CRCs or
/// decode anything.
bool checkPngChunks(const uint8_t* bytes, size_t size, std::string& why);

}  // namespace luster::engine

// Luster engine: a whole image file read into memory for stb_image's from-memory decoders, so the
// checks of png_check.h and radiance_check.h see exactly the bytes stb then decodes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace luster::engine {

/// The whole file at `path` (stb's from-memory decoders take an int size). On failure `why` is a
/// predicate for the file: "cannot be opened" or "is over 2 GiB, more than stb_image can read"
/// (the size is checked before anything is read).
bool readImageBytes(const std::string& path, std::vector<uint8_t>& bytes, std::string& why);

}  // namespace luster::engine

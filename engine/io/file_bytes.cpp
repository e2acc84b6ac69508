// Luster engine: readImageBytes (file_bytes.h).
#include "io/file_bytes.h"

#include <fstream>
#include <iterator>
#include <limits>

namespace luster::engine {

bool readImageBytes(const std::string& path, std::vector<uint8_t>& bytes, std::string& why) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) {
    why = "cannot be opened";
    return false;
  }
  const std::streamoff size = in.tellg();
  if (size < 0 || uint64_t(size) > uint64_t(std::numeric_limits<int>::max())) {
    why = "is over 2 GiB, more than stb_image can read";
    return false;
  }
  in.seekg(0);
  bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return true;
}

}  // namespace luster::engine

#include "jpeg.h"

#include "io/image_io.h"

#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <cstring>
// jpeglib.h needs size_t and FILE declared first.
#include <jpeglib.h>

namespace luster::convert {

namespace {

/// libjpeg reports errors by calling error_exit, which by default exits the process: jump back.
struct ErrorManager {
  jpeg_error_mgr base;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

void onError(j_common_ptr cinfo) {
  auto* e = reinterpret_cast<ErrorManager*>(cinfo->err);
  (*cinfo->err->format_message)(cinfo, e->message);
  std::longjmp(e->jump, 1);
}

void put16(std::vector<uint8_t>& b, uint32_t v) {
  b.push_back(uint8_t(v >> 8));
  b.push_back(uint8_t(v));
}
void put32(std::vector<uint8_t>& b, uint32_t v) {
  put16(b, v >> 16);
  put16(b, v & 0xffffu);
}
uint32_t get16(const uint8_t* p) { return (uint32_t(p[0]) << 8) | p[1]; }

/// One 12-byte IFD entry (big-endian, the "MM" byte order written below).
void entry(std::vector<uint8_t>& b, uint32_t tag, uint32_t type, uint32_t count, uint32_t value) {
  put16(b, tag);
  put16(b, type);
  put32(b, count);
  put32(b, value);
}

constexpr uint32_t kLong = 4, kUndefined = 7;
constexpr uint32_t kVersion0100 = 0x30313030u;  // "0100", stored in the value field
/// MP entry attribute: representative image flag | JPEG | type 0x020002 (multi-frame, disparity).
constexpr uint32_t kRepresentative = 0x20000000u, kDisparityType = 0x020002u;

/// The MP Attribute IFD of one view (three entries), starting at `at` (relative to the MP header).
void attributeIfd(std::vector<uint8_t>& b, uint32_t individual) {
  put16(b, 3);
  entry(b, 0xB000, kUndefined, 4, kVersion0100);  // MPFVersion
  entry(b, 0xB101, kLong, 1, individual);         // MPIndividualNum: 1 = leftmost viewpoint
  entry(b, 0xB204, kLong, 1, 1);                  // BaseViewpointNum: the left view is the base
  put32(b, 0);                                    // no further IFD
}

/// APP2 "MPF" segment: marker, length, identifier, then the MP header (TIFF-style) and `ifds`.
std::vector<uint8_t> app2(const std::vector<uint8_t>& tiff) {
  std::vector<uint8_t> seg = {0xFF, 0xE2};
  put16(seg, uint32_t(2 + 4 + tiff.size()));
  seg.insert(seg.end(), {'M', 'P', 'F', 0});
  seg.insert(seg.end(), tiff.begin(), tiff.end());
  return seg;
}

/// Where a JPEG stream's APP2 should go: after SOI and an APP0 (JFIF) / APP1 (Exif) segment.
size_t insertionPoint(const std::vector<uint8_t>& jpeg) {
  size_t at = 2;
  while (at + 4 <= jpeg.size() && jpeg[at] == 0xFF && (jpeg[at + 1] == 0xE0 || jpeg[at + 1] == 0xE1))
    at += 2 + get16(&jpeg[at + 2]);
  return at;
}

}  // namespace

bool encodeJpeg(uint32_t width, uint32_t height, const std::vector<uint8_t>& rgb, int quality,
                std::vector<uint8_t>& out, std::string& error) {
  if (rgb.size() != size_t(width) * height * 3 || width == 0 || height == 0 || width > 65500 || height > 65500) {
    error = "JPEG: " + std::to_string(width) + "x" + std::to_string(height) + " is not an encodable RGB image.";
    return false;
  }
  jpeg_compress_struct cinfo{};
  ErrorManager err{};
  cinfo.err = jpeg_std_error(&err.base);
  err.base.error_exit = onError;
  unsigned char* buffer = nullptr;
  unsigned long size = 0;
  if (setjmp(err.jump)) {
    jpeg_destroy_compress(&cinfo);
    std::free(buffer);
    error = std::string("JPEG encoding failed: ") + err.message;
    return false;
  }
  jpeg_create_compress(&cinfo);
  jpeg_mem_dest(&cinfo, &buffer, &size);
  cinfo.image_width = width;
  cinfo.image_height = height;
  cinfo.input_components = 3;
  cinfo.in_color_space = JCS_RGB;
  jpeg_set_defaults(&cinfo);
  jpeg_set_quality(&cinfo, quality, TRUE);
  jpeg_start_compress(&cinfo, TRUE);
  while (cinfo.next_scanline < cinfo.image_height) {
    JSAMPROW row = const_cast<JSAMPROW>(&rgb[size_t(cinfo.next_scanline) * width * 3]);
    jpeg_write_scanlines(&cinfo, &row, 1);
  }
  jpeg_finish_compress(&cinfo);
  out.assign(buffer, buffer + size);
  jpeg_destroy_compress(&cinfo);
  std::free(buffer);
  return true;
}

bool decodeJpeg(const uint8_t* data, size_t size, uint32_t& width, uint32_t& height, std::vector<uint8_t>& rgb,
                std::string& error) {
  jpeg_decompress_struct cinfo{};
  ErrorManager err{};
  cinfo.err = jpeg_std_error(&err.base);
  err.base.error_exit = onError;
  if (setjmp(err.jump)) {
    jpeg_destroy_decompress(&cinfo);
    error = std::string("JPEG decoding failed: ") + err.message;
    return false;
  }
  jpeg_create_decompress(&cinfo);
  jpeg_mem_src(&cinfo, data, static_cast<unsigned long>(size));
  jpeg_read_header(&cinfo, TRUE);
  cinfo.out_color_space = JCS_RGB;
  jpeg_start_decompress(&cinfo);
  width = cinfo.output_width;
  height = cinfo.output_height;
  rgb.assign(size_t(width) * height * 3, 0);
  while (cinfo.output_scanline < cinfo.output_height) {
    JSAMPROW row = &rgb[size_t(cinfo.output_scanline) * width * 3];
    jpeg_read_scanlines(&cinfo, &row, 1);
  }
  jpeg_finish_decompress(&cinfo);
  jpeg_destroy_decompress(&cinfo);
  return true;
}

std::vector<uint8_t> buildMpo(const std::vector<uint8_t>& leftJpeg, const std::vector<uint8_t>& rightJpeg) {
  // First image's MP header: "MM", 42, offset 8 to the MP Index IFD (3 entries), the two 16-byte MP
  // entries right after it (offset 50), then the first image's MP Attribute IFD (offset 82).
  constexpr uint32_t kIndexIfd = 8, kEntries = kIndexIfd + 2 + 3 * 12 + 4, kAttrIfd = kEntries + 32;
  const size_t leftAt = insertionPoint(leftJpeg), rightAt = insertionPoint(rightJpeg);
  const size_t app2Left = 2 + 2 + 4 + kAttrIfd + (2 + 3 * 12 + 4);  // marker + length + "MPF\0" + MP header
  std::vector<uint8_t> tiffRight = {'M', 'M', 0, 42};
  put32(tiffRight, 8);
  attributeIfd(tiffRight, 2);
  const std::vector<uint8_t> segRight = app2(tiffRight);
  const size_t leftSize = leftJpeg.size() + app2Left, rightSize = rightJpeg.size() + segRight.size();
  // Offsets in the MP entries are relative to the MP header (just after "MPF\0") of the first image.
  const size_t mpHeader = leftAt + 2 + 2 + 4;
  std::vector<uint8_t> tiff = {'M', 'M', 0, 42};
  put32(tiff, kIndexIfd);
  put16(tiff, 3);
  entry(tiff, 0xB000, kUndefined, 4, kVersion0100);  // MPFVersion
  entry(tiff, 0xB001, kLong, 1, 2);                  // NumberOfImages
  entry(tiff, 0xB002, kUndefined, 32, kEntries);     // MPEntry, 16 bytes per image
  put32(tiff, kAttrIfd);                             // next IFD: the first image's MP Attribute IFD
  put32(tiff, kRepresentative | kDisparityType);     // left: representative, JPEG, disparity
  put32(tiff, uint32_t(leftSize));
  put32(tiff, 0);  // the first image's offset is 0 by definition
  put32(tiff, 0);  // no dependent images
  put32(tiff, kDisparityType);
  put32(tiff, uint32_t(rightSize));
  put32(tiff, uint32_t(leftSize - mpHeader));
  put32(tiff, 0);
  attributeIfd(tiff, 1);
  const std::vector<uint8_t> segLeft = app2(tiff);
  std::vector<uint8_t> file(leftJpeg.begin(), leftJpeg.begin() + long(leftAt));
  file.insert(file.end(), segLeft.begin(), segLeft.end());
  file.insert(file.end(), leftJpeg.begin() + long(leftAt), leftJpeg.end());
  file.insert(file.end(), rightJpeg.begin(), rightJpeg.begin() + long(rightAt));
  file.insert(file.end(), segRight.begin(), segRight.end());
  file.insert(file.end(), rightJpeg.begin() + long(rightAt), rightJpeg.end());
  return file;
}

namespace {

/// The MP header (offset in the file) of the APP2 "MPF" segment of the JPEG at `start`, or 0.
size_t findMpHeader(const std::vector<uint8_t>& f, size_t start) {
  if (start + 4 > f.size() || f[start] != 0xFF || f[start + 1] != 0xD8) return 0;
  size_t at = start + 2;
  while (at + 4 <= f.size() && f[at] == 0xFF && f[at + 1] != 0xDA) {
    const size_t len = get16(&f[at + 2]);
    if (f[at + 1] == 0xE2 && len >= 8 && at + 2 + len <= f.size() && std::memcmp(&f[at + 4], "MPF\0", 4) == 0)
      return at + 8;
    at += 2 + len;
  }
  return 0;
}

struct Tiff {
  const std::vector<uint8_t>& f;
  size_t base;
  bool little;
  uint32_t u16(size_t off) const {
    const uint8_t* p = &f[base + off];
    return little ? (uint32_t(p[1]) << 8 | p[0]) : get16(p);
  }
  uint32_t u32(size_t off) const { return little ? (u16(off + 2) << 16 | u16(off)) : (u16(off) << 16 | u16(off + 2)); }
  bool has(size_t off, size_t n) const { return base + off + n <= f.size(); }
};

/// Finds `tag` in the IFD at `ifd`; false when absent or out of bounds.
bool findTag(const Tiff& t, size_t ifd, uint32_t tag, uint32_t& count, uint32_t& value) {
  if (!t.has(ifd, 2)) return false;
  const uint32_t n = t.u16(ifd);
  if (!t.has(ifd + 2, size_t(n) * 12 + 4)) return false;
  for (uint32_t k = 0; k < n; ++k) {
    const size_t e = ifd + 2 + size_t(k) * 12;
    if (t.u16(e) == tag) {
      count = t.u32(e + 4);
      value = t.u32(e + 8);
      return true;
    }
  }
  return false;
}

uint32_t nextIfd(const Tiff& t, size_t ifd) { return t.has(ifd, 2) ? t.u32(ifd + 2 + size_t(t.u16(ifd)) * 12) : 0; }

}  // namespace

bool parseMpo(const std::vector<uint8_t>& file, std::vector<MpoImage>& images, std::string& error) {
  images.clear();
  const size_t header = findMpHeader(file, 0);
  if (header == 0 || header + 8 > file.size()) {
    error = "MPO: the first image has no APP2 \"MPF\" segment.";
    return false;
  }
  const bool little = file[header] == 'I';
  const Tiff t{file, header, little};
  if (!(file[header] == file[header + 1] && (little || file[header] == 'M')) || t.u16(2) != 42) {
    error = "MPO: the MP header is not a TIFF-style header (II/MM, 42).";
    return false;
  }
  const uint32_t index = t.u32(4);
  uint32_t count = 0, n = 0, entriesAt = 0;
  if (!findTag(t, index, 0xB001, count, n) || !findTag(t, index, 0xB002, count, entriesAt) || count != 16 * n ||
      !t.has(entriesAt, size_t(count))) {
    error = "MPO: the MP Index IFD lacks NumberOfImages / MPEntry, or they disagree.";
    return false;
  }
  for (uint32_t k = 0; k < n; ++k) {
    const size_t e = entriesAt + size_t(k) * 16;
    MpoImage im;
    im.attribute = t.u32(e);
    im.size = t.u32(e + 4);
    im.offset = k == 0 ? 0 : header + t.u32(e + 8);
    if (k == 0 && t.u32(e + 8) != 0) {
      error = "MPO: the first MP entry's offset is not 0.";
      return false;
    }
    if (im.size < 4 || im.offset + im.size > file.size() || file[im.offset] != 0xFF || file[im.offset + 1] != 0xD8 ||
        file[im.offset + im.size - 2] != 0xFF || file[im.offset + im.size - 1] != 0xD9) {
      error = "MPO: MP entry " + std::to_string(k + 1) + " (offset " + std::to_string(im.offset) + ", size " +
              std::to_string(im.size) + ") does not span a JPEG from SOI to EOI.";
      return false;
    }
    // The image's MP Attribute IFD: after the index IFD for the first, the first IFD for the others.
    const size_t h = k == 0 ? header : findMpHeader(file, im.offset);
    if (h != 0) {
      const Tiff ti{file, h, file[h] == 'I'};
      const uint32_t attr = k == 0 ? nextIfd(ti, index) : ti.u32(4);
      uint32_t c = 0, v = 0;
      if (attr != 0 && findTag(ti, attr, 0xB101, c, v)) im.individualNum = v;
    }
    images.push_back(im);
  }
  return true;
}

bool writeFileAtomic(const std::string& path, const std::vector<uint8_t>& bytes, std::string& error) {
  return engine::writeBytesAtomic(path, bytes.data(), bytes.size(), error);
}

}  // namespace luster::convert

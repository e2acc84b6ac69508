// Limits with clear errors: counts, sizes and nesting that a hostile or broken file can
// push past, in every reader of the engine and of luster-convert. Each case checks the message
// names the limit. Deeply nested JSON (100 000 levels) must be refused or loaded, never overflow
// the stack. CPU only.
#include "inputs.h"
#include "layers.h"
#include "options.h"
#include "scene/gltf_loader.h"
#include "scene/scene_description.h"
#include "test_files.h"

#include <io/image_io.h>

#include <gtest/gtest.h>
#include <stb/stb_image_write.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using luster::test::writeBytes;
using luster::test::writeText;

fs::path freshDir() { return luster::test::freshTestDir("luster_robustness"); }

/// A one-triangle glTF with its buffer as a data URI (3 float3 positions + 3 uint16 indices).
json tinyGltf() {
  return json::parse(
      R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
      "meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],
      "buffers":[{"byteLength":44,"uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAABAAIAAAA="}],
      "bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":6}],
      "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},
                   {"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}]})");
}

/// tinyGltf with one material whose base colour texture is the image file `uri`.
json texturedGltf(const std::string& uri) {
  json g = tinyGltf();
  g["images"] = {{{"uri", uri}}};
  g["textures"] = {{{"source", 0}}};
  g["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
  g["meshes"][0]["primitives"][0]["material"] = 0;
  return g;
}

std::string gltfError(const fs::path& path) {
  luster::engine::Scene scene;
  std::string err;
  if (luster::engine::loadGltf(path.string(), scene, err)) return "(loaded)";
  return err;
}

/// A PNG that is only a signature, an IHDR chunk and IEND (CRCs not checked by stb's header read).
std::vector<uint8_t> pngHeader(uint32_t w, uint32_t h, uint8_t bitDepth = 8, uint8_t colorType = 6) {
  std::vector<uint8_t> b = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R'};
  for (uint32_t v : {w, h})
    for (int s = 24; s >= 0; s -= 8) b.push_back(uint8_t(v >> s));
  b.insert(b.end(), {bitDepth, colorType, 0, 0, 0, 0, 0, 0, 0});
  b.insert(b.end(), {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xae, 0x42, 0x60, 0x82});
  return b;
}

/// pngHeader's IHDR followed by one IDAT chunk that declares `declared` bytes but holds `present`
/// (zeros, no CRC), then IEND when the chunk is complete. The IDAT chunk starts at byte 33.
std::vector<uint8_t> pngWithIdat(uint32_t w, uint32_t h, uint32_t declared, uint32_t present) {
  std::vector<uint8_t> b = pngHeader(w, h);
  b.resize(b.size() - 12);  // drop IEND
  for (int s = 24; s >= 0; s -= 8) b.push_back(uint8_t(declared >> s));
  b.insert(b.end(), {'I', 'D', 'A', 'T'});
  b.insert(b.end(), present, 0);
  if (present == declared) b.insert(b.end(), {0, 0, 0, 0, 0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xae, 0x42, 0x60, 0x82});
  return b;
}

std::string nested(size_t depth) { return std::string(depth, '[') + std::string(depth, ']'); }

/// A GLB holding `text` as its only (JSON) chunk, padded with spaces to 4 bytes.
std::vector<uint8_t> glbWithJson(std::string text) {
  while (text.size() % 4) text.push_back(' ');
  std::vector<uint8_t> out;
  auto u32 = [&out](uint32_t v) {
    for (int s = 0; s < 32; s += 8) out.push_back(uint8_t(v >> s));
  };
  u32(0x46546C67u);  // "glTF"
  u32(2);
  u32(uint32_t(12 + 8 + text.size()));
  u32(uint32_t(text.size()));
  u32(0x4E4F534Au);  // "JSON"
  out.insert(out.end(), text.begin(), text.end());
  return out;
}

// ---------------------------------------------------------------- glTF

TEST(RobustnessLimits, GltfNodeCount) {
  const fs::path dir = freshDir();
  json g = tinyGltf();
  g["nodes"] = json::array();
  for (size_t i = 0; i <= luster::engine::GltfLimits::kMaxNodes; ++i) g["nodes"].push_back(json::object());
  g["nodes"][0] = {{"mesh", 0}};
  writeText(dir / "nodes.gltf", g.dump());
  const std::string err = gltfError(dir / "nodes.gltf");
  EXPECT_NE(err.find("100001 nodes, over the limit of 100000"), std::string::npos) << err;
}

TEST(RobustnessLimits, GltfAccessorCount) {
  // An accessor without a bufferView is all zeros: no data is needed to claim 2^26 + 1 elements.
  const fs::path dir = freshDir();
  json g = tinyGltf();
  g["accessors"][0] = {{"componentType", 5126}, {"count", (1u << 26) + 1}, {"type", "VEC3"}};
  writeText(dir / "count.gltf", g.dump());
  const std::string err = gltfError(dir / "count.gltf");
  EXPECT_NE(err.find("exceeds the limit"), std::string::npos) << err;
}

TEST(RobustnessLimits, GltfTextureSize) {
  const fs::path dir = freshDir();
  const std::vector<uint8_t> png = pngHeader(luster::engine::GltfLimits::kMaxTextureSize + 1, 1);
  writeBytes(dir / "big.png", png.data(), png.size());
  writeText(dir / "tex.gltf", texturedGltf("big.png").dump());
  const std::string err = gltfError(dir / "tex.gltf");
  EXPECT_NE(err.find("8193x1, over the 8192x8192 limit"), std::string::npos) << err;
}

TEST(RobustnessLimits, GltfDeeplyNestedJsonDoesNotOverflowTheStack) {
  const fs::path dir = freshDir();
  std::string text = tinyGltf().dump();
  text.insert(text.size() - 1, ",\"extras\":" + nested(100000));
  writeText(dir / "deep.gltf", text);
  // tinygltf converts extras recursively (a stack overflow at this depth before the limit).
  const std::string err = gltfError(dir / "deep.gltf");
  EXPECT_NE(err.find("nesting is deeper than 256 levels (limit)"), std::string::npos) << err;
  // The same in a GLB's JSON chunk, and a modest depth inside the limit still loads (both forms).
  const std::vector<uint8_t> glb = glbWithJson(text);
  writeBytes(dir / "deep.glb", glb.data(), glb.size());
  const std::string glbErr = gltfError(dir / "deep.glb");
  EXPECT_NE(glbErr.find("nesting is deeper than 256 levels (limit)"), std::string::npos) << glbErr;
  std::string ok = tinyGltf().dump();
  ok.insert(ok.size() - 1, ",\"extras\":" + nested(200));
  writeText(dir / "ok.gltf", ok);
  EXPECT_EQ(gltfError(dir / "ok.gltf"), "(loaded)");
  const std::vector<uint8_t> okGlb = glbWithJson(ok);
  writeBytes(dir / "ok.glb", okGlb.data(), okGlb.size());
  EXPECT_EQ(gltfError(dir / "ok.glb"), "(loaded)");
}

// ---------------------------------------------------------------- scene descriptions

std::string describe(const fs::path& dir, const json& j) {
  writeText(dir / "d.json", j.dump());
  luster::engine::Scene scene;
  luster::engine::CameraPath walk;
  std::string err;
  if (luster::engine::loadSceneDescription((dir / "d.json").string(), scene, &walk, err)) return "(loaded)";
  return err;
}

TEST(RobustnessLimits, SceneDescriptionCounts) {
  const fs::path dir = freshDir();
  json items = json::array();
  for (int i = 0; i < 257; ++i) items.push_back({{"builtin", "default"}});
  EXPECT_NE(describe(dir, {{"items", items}}).find("1 to 256 items"), std::string::npos);

  json lights = json::array();
  for (int i = 0; i < 1025; ++i) lights.push_back({{"type", "point"}, {"position", {0, 1, 0}}, {"intensity", 1}});
  const std::string e2 = describe(dir, {{"items", {{{"builtin", "default"}}}}, {"lights", lights}});
  EXPECT_NE(e2.find("at most 1024 lights"), std::string::npos) << e2;

  json keys = json::array();
  for (int i = 0; i < 1025; ++i) keys.push_back({{"position", {0, 1, 5}}, {"target", {0, 0, 0}}});
  const std::string e3 = describe(dir, {{"items", {{{"builtin", "default"}}}}, {"walkthrough", {{"keys", keys}}}});
  EXPECT_NE(e3.find("1 to 1024 poses"), std::string::npos) << e3;
}

TEST(RobustnessLimits, SceneDescriptionDeeplyNestedJson) {
  const fs::path dir = freshDir();
  writeText(dir / "deep.json", "{\"items\": " + nested(100000) + "}");
  luster::engine::Scene scene;
  luster::engine::CameraPath walk;
  std::string err;
  EXPECT_FALSE(luster::engine::loadSceneDescription((dir / "deep.json").string(), scene, &walk, err));
  EXPECT_FALSE(err.empty());
}

// ---------------------------------------------------------------- luster-convert

std::string constraintsError(const fs::path& path) {
  std::vector<luster::Constraint> out;
  std::string err;
  if (luster::convert::loadConstraints(path.string(), out, err)) return "(loaded)";
  return err;
}

TEST(RobustnessLimits, ConstraintCountAndRanges) {
  const fs::path dir = freshDir();
  json list = json::array();
  for (uint32_t i = 0; i <= luster::kMaxConstraints; ++i) list.push_back({{"x", 1}, {"y", 1}, {"h", 1}});
  writeText(dir / "many.json", json{{"constraints", list}}.dump());
  EXPECT_NE(constraintsError(dir / "many.json").find("257 constraints; at most 256"), std::string::npos);

  writeText(dir / "h.json", R"({"constraints":[{"x":1,"y":1,"h":17}]})");
  EXPECT_NE(constraintsError(dir / "h.json").find("constraint 0"), std::string::npos);
  writeText(dir / "hugeh.json", R"({"constraints":[{"x":1,"y":1,"h":1e300}]})");
  EXPECT_NE(constraintsError(dir / "hugeh.json").find("constraint 0"), std::string::npos);
  writeText(dir / "eps.json", R"({"constraints":[{"x":1,"y":1,"h":1,"eps":0}]})");
  EXPECT_NE(constraintsError(dir / "eps.json").find("constraint 0"), std::string::npos);
  writeText(dir / "x.json", R"({"constraints":[{"x":1e39,"y":1,"h":1}]})");
  EXPECT_NE(constraintsError(dir / "x.json").find("constraint 0"), std::string::npos);
  writeText(dir / "deep.json", "{\"constraints\": " + nested(100000) + "}");
  EXPECT_NE(constraintsError(dir / "deep.json").find("constraint 0"), std::string::npos);
}

std::string imageError(const fs::path& path) {
  luster::convert::LoadedImage im;
  std::string err;
  if (luster::convert::readImageFile("depth", path.string(), im, err)) return "(loaded)";
  return err;
}

TEST(RobustnessLimits, ConvertPngSizeFromTheHeader) {
  const fs::path dir = freshDir();
  struct Case {
    uint32_t w, h;
    const char* expect;
  } cases[] = {
      {16385, 1, "over the limit of 16384 px per side"},
      {16384, 4097, "over the limit"},  // 16384 per side is fine, but over 64 Mpx
      {0, 5, "zero-size"},
      {0xffffffffu, 0xffffffffu, "over the limit"},
  };
  for (const Case& c : cases) {
    const std::vector<uint8_t> png = pngHeader(c.w, c.h, 16, 0);
    writeBytes(dir / "d.png", png.data(), png.size());
    const std::string err = imageError(dir / "d.png");
    EXPECT_NE(err.find(c.expect), std::string::npos) << c.w << "x" << c.h << ": " << err;
  }
}

TEST(RobustnessLimits, ConvertExrSizeFromTheHeader) {
  const fs::path dir = freshDir();
  luster::engine::FloatImage im;
  im.width = im.height = 1;
  im.channels = 1;
  im.pixels = {0.5f};
  std::string err;
  ASSERT_TRUE(luster::engine::writeExr((dir / "d.exr").string(), im, err)) << err;
  std::ifstream in(dir / "d.exr", std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const char key[] = "dataWindow\0box2i";
  auto it = std::search(bytes.begin(), bytes.end(), key, key + sizeof(key));
  ASSERT_NE(it, bytes.end());
  const size_t at = size_t(it - bytes.begin()) + sizeof(key) + 4;  // + int32 attribute size
  for (int32_t maxX : {16384, 100000, -5}) {                       // 16385 px wide, far over, and an inverted window
    std::vector<char> b = bytes;
    std::memcpy(b.data() + at + 8, &maxX, 4);  // box2i: xMin, yMin, xMax, yMax
    writeBytes(dir / "p.exr", b.data(), b.size());
    const std::string e = imageError(dir / "p.exr");
    EXPECT_TRUE(e.find("over the limit") != std::string::npos || e.find("zero-size") != std::string::npos ||
                e.find("could not be decoded") != std::string::npos)
        << maxX << ": " << e;
  }
}

TEST(RobustnessLimits, ConvertExrChannelCountBeforeThePixels) {
  // An EXR of five channels is refused from its header, before tinyexr allocates a plane for each.
  const fs::path dir = freshDir();
  std::vector<luster::convert::NamedChannel> channels;
  for (const char* name : {"A", "B", "G", "R", "Z"}) channels.push_back({name, std::vector<float>(4, 0.5f)});
  std::string err;
  ASSERT_TRUE(luster::convert::writeLayersExr((dir / "five.exr").string(), 2, 2, channels, nullptr, err)) << err;
  const std::string e = imageError(dir / "five.exr");
  EXPECT_NE(e.find("5 channels (1 to 4 supported)"), std::string::npos) << e;
  // The same file cut short inside its pixel data: the header alone decides, so the message is the
  // same (reading the pixels first would report the truncation instead).
  fs::resize_file(dir / "five.exr", fs::file_size(dir / "five.exr") - 16);
  const std::string cut = imageError(dir / "five.exr");
  EXPECT_NE(cut.find("5 channels (1 to 4 supported)"), std::string::npos) << cut;
}

TEST(RobustnessLimits, PngChunkLengthsAreCheckedAgainstTheFileBeforeDecoding) {
  // stb_image grows its compressed-data buffer to a chunk's declared length before reading it:
  // 100 bytes declaring a 2^30 + 1 byte IDAT made it allocate 2 GiB (fuzz_images). Every PNG
  // reader (luster-convert, the engine's readPng, glTF textures) now refuses such a file by name.
  const fs::path dir = freshDir();
  const std::vector<uint8_t> bomb = pngWithIdat(16, 16, (1u << 30) + 1, 60);
  writeBytes(dir / "long.png", bomb.data(), bomb.size());
  const char* expect = "chunk IDAT at byte 33 declares 1073741825 bytes of data, but only 60 bytes follow its header";
  const std::string convertErr = imageError(dir / "long.png");
  EXPECT_NE(convertErr.find(expect), std::string::npos) << convertErr;
  luster::engine::FloatImage im;
  std::string engineErr;
  EXPECT_FALSE(luster::engine::readPng((dir / "long.png").string(), im, engineErr));
  EXPECT_NE(engineErr.find(expect), std::string::npos) << engineErr;
  writeText(dir / "tex.gltf", texturedGltf("long.png").dump());
  const std::string gltfErr = gltfError(dir / "tex.gltf");
  EXPECT_NE(gltfErr.find(expect), std::string::npos) << gltfErr;

  // Complete chunks whose data cannot inflate to the declared image: 4096x4096 RGBA8 needs
  // 64 MiB, which 16 bytes of deflate (at most 1032:1) cannot make.
  const std::vector<uint8_t> shortData = pngWithIdat(4096, 4096, 16, 16);
  writeBytes(dir / "short.png", shortData.data(), shortData.size());
  const std::string shortErr = imageError(dir / "short.png");
  EXPECT_NE(shortErr.find("16 bytes of IDAT data cannot inflate to the 67108864 bytes"), std::string::npos) << shortErr;
  // A size whose pixel bits overflow 64 bits (2^31 square, RGBA, 16-bit: 2^68) must not wrap to a
  // small number that the data could reach (the engine's reader has no size limit of its own).
  std::vector<uint8_t> huge = pngWithIdat(0x80000000u, 0x80000000u, 16, 16);
  huge[24] = 16;  // bit depth
  writeBytes(dir / "huge.png", huge.data(), huge.size());
  std::string hugeErr;
  EXPECT_FALSE(luster::engine::readPng((dir / "huge.png").string(), im, hugeErr));
  EXPECT_NE(hugeErr.find("16 bytes of IDAT data cannot inflate"), std::string::npos) << hugeErr;
  // A chunk header cut off, and a file that ends inside a chunk's data.
  std::vector<uint8_t> cut = pngHeader(16, 16);
  cut.resize(cut.size() - 6);
  writeBytes(dir / "cut.png", cut.data(), cut.size());
  const std::string cutErr = imageError(dir / "cut.png");
  EXPECT_NE(cutErr.find("ends inside the chunk header at byte 33"), std::string::npos) << cutErr;
}

}  // namespace

TEST(RobustnessLimits, ExrPixelsAreCheckedAgainstTheFileBeforeDecoding) {
  // tinyexr allocates the planes the dataWindow declares before reading a pixel: a 417-byte file
  // declaring 8388607 x 16 pixels made engine::readExr allocate 3 GB and succeed. Every EXR reader
  // (engine::readExr: the environment loader, luster-convert's inputs; luster-convert --layers)
  // now refuses a window more than 1376:1 (the densest compression) beyond its file.
  const fs::path dir = freshDir();
  std::vector<luster::convert::NamedChannel> channels;
  for (const char* name : {"B", "G", "R"}) channels.push_back({name, std::vector<float>(16 * 8, 0.5f)});
  std::string err;
  const std::string good = (dir / "sky.exr").string();
  ASSERT_TRUE(luster::convert::writeLayersExr(good, 16, 8, channels, nullptr, err)) << err;
  std::ifstream in(good, std::ios::binary);
  std::vector<uint8_t> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const std::string key("dataWindow\0box2i\0", 17);
  const auto at = std::search(bytes.begin(), bytes.end(), key.begin(), key.end());
  ASSERT_NE(at, bytes.end());
  const size_t window = size_t(at - bytes.begin()) + key.size() + 4;  // after the attribute's size
  auto declare = [&](int32_t maxX, int32_t maxY, const fs::path& path) {
    std::vector<uint8_t> b = bytes;
    std::memcpy(&b[window + 8], &maxX, 4);
    std::memcpy(&b[window + 12], &maxY, 4);
    writeBytes(path, b.data(), b.size());
  };
  // Within luster-convert's 16384-per-side limit, but far beyond what the file can hold.
  declare(16383, 4095, dir / "wide.exr");
  const std::string size = std::to_string(bytes.size());
  const std::string expect = "declares 16384x4096 pixels of 12 bytes (805306368 bytes), more than its " + size +
                             " bytes can hold at 1376:1, the densest EXR compression";
  luster::engine::FloatImage im;
  std::string engineErr;
  EXPECT_FALSE(luster::engine::readExr((dir / "wide.exr").string(), im, engineErr));
  EXPECT_NE(engineErr.find(expect), std::string::npos) << engineErr;
  const std::string convertErr = imageError(dir / "wide.exr");
  EXPECT_NE(convertErr.find(expect), std::string::npos) << convertErr;
  luster::convert::LayerInputs layers;
  std::string layersErr;
  EXPECT_FALSE(luster::convert::readLayersExr((dir / "wide.exr").string(), layers, layersErr));
  EXPECT_NE(layersErr.find(expect), std::string::npos) << layersErr;
  // The engine reader has no size limit of its own: 2^31 - 1 per side must not wrap the product.
  declare(0x7ffffffe, 0x7ffffffe, dir / "huge.exr");
  EXPECT_FALSE(luster::engine::readExr((dir / "huge.exr").string(), im, engineErr));
  EXPECT_NE(engineErr.find("declares 2147483647x2147483647 pixels"), std::string::npos) << engineErr;
  // An inverted window.
  declare(-5, 7, dir / "inverted.exr");
  EXPECT_FALSE(luster::engine::readExr((dir / "inverted.exr").string(), im, engineErr));
  EXPECT_NE(engineErr.find("empty or inverted data window"), std::string::npos) << engineErr;
  // The unpatched file still reads.
  ASSERT_TRUE(luster::engine::readExr(good, im, engineErr)) << engineErr;
  EXPECT_EQ(im.width, 16u);
}

TEST(RobustnessLimits, GltfImageThatIsACutOffHdrIsRefused) {
  // glTF 2.0 images are PNG or JPEG, but tinygltf hands any bytes to its image decoder. stb_image's
  // Radiance decoder loops forever on a .hdr cut off inside a run-length scanline (the environment
  // loader checks those first: radiance_check.h); Debian's tinygltf refuses the format instead.
  // This pins that down: a cut-off .hdr texture is refused naming the image (a hang would stop
  // the test at ctest's timeout), and so is a bare BMP header.
  const fs::path dir = freshDir();
  std::vector<float> rgb(64 * 32 * 3, 0.5f);
  ASSERT_NE(stbi_write_hdr((dir / "sky.hdr").string().c_str(), 64, 32, 3, rgb.data()), 0);
  fs::resize_file(dir / "sky.hdr", fs::file_size(dir / "sky.hdr") / 2);
  writeText(dir / "hdr.gltf", texturedGltf("sky.hdr").dump());
  const std::string hdrErr = gltfError(dir / "hdr.gltf");
  EXPECT_NE(hdrErr.find("image[0]"), std::string::npos) << hdrErr;
  std::vector<uint8_t> bmp = {'B', 'M'};
  bmp.resize(64, 0);
  writeBytes(dir / "t.bmp", bmp.data(), bmp.size());
  writeText(dir / "bmp.gltf", texturedGltf("t.bmp").dump());
  const std::string bmpErr = gltfError(dir / "bmp.gltf");
  EXPECT_NE(bmpErr.find("image[0]"), std::string::npos) << bmpErr;
}

// luster-convert: diffuse + specular layers and a depth map to a stereo pair with highlight
// microdisparity. Flags: options.h / --help; behaviour: docs/convert.md.
#include "convert.h"
#include "example.h"
#include "jpeg.h"
#include "options.h"

#include <cstdio>

namespace {

/// --mpo-info FILE: the MP index of an MPO as parseMpo reads it (the docs show it).
int printMpoInfo(const std::string& path) {
  std::vector<uint8_t> bytes;
  if (FILE* f = std::fopen(path.c_str(), "rb")) {
    for (int c; (c = std::fgetc(f)) != EOF;) bytes.push_back(uint8_t(c));
    std::fclose(f);
  }
  std::vector<luster::convert::MpoImage> images;
  std::string error;
  if (!luster::convert::parseMpo(bytes, images, error)) {
    std::fprintf(stderr, "luster-convert: error: %s: %s\n", path.c_str(), error.c_str());
    return 1;
  }
  std::printf("%s: %zu bytes, %zu images in the MP index\n", path.c_str(), bytes.size(), images.size());
  for (size_t k = 0; k < images.size(); ++k)
    std::printf("  image %zu: offset %zu, %zu bytes, attribute 0x%08x, MPIndividualNum %u\n", k + 1, images[k].offset,
                images[k].size, images[k].attribute, images[k].individualNum);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace luster::convert;
  Options o;
  std::string error;
  if (!parseOptions(std::vector<std::string>(argv + 1, argv + argc), o, error)) {
    std::fprintf(stderr, "luster-convert: error: %s\nTry 'luster-convert --help'.\n", error.c_str());
    return 2;
  }
  if (o.help) {
    std::fputs(usage().c_str(), stdout);
    return 0;
  }
  if (!o.makeExample.empty()) {
    if (!writeExample(o.makeExample, error)) {
      std::fprintf(stderr, "luster-convert: error: %s\n", error.c_str());
      return 1;
    }
    std::printf("luster-convert: wrote the example inputs to %s\n", o.makeExample.c_str());
    return 0;
  }
  if (!o.mpoInfo.empty()) return printMpoInfo(o.mpoInfo);
  std::vector<luster::Constraint> constraints;
  if (!o.constraintsFile.empty() && !loadConstraints(o.constraintsFile, constraints, error)) {
    std::fprintf(stderr, "luster-convert: error: %s\n", error.c_str());
    return 1;
  }
  Runner runner(o.cpu);
  return o.batch.empty() ? runSingle(o, constraints, runner) : runBatch(o, constraints, runner);
}

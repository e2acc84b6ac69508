// luster-convert: diffuse + specular layers and a depth map to a stereo pair with highlight
// microdisparity. Flags: options.h / --help; behaviour: docs/convert.md.
#include "convert.h"
#include "example.h"
#include "options.h"

#include <cstdio>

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
  std::vector<luster::Constraint> constraints;
  if (!o.constraintsFile.empty() && !loadConstraints(o.constraintsFile, constraints, error)) {
    std::fprintf(stderr, "luster-convert: error: %s\n", error.c_str());
    return 1;
  }
  Runner runner(o.cpu);
  return o.batch.empty() ? runSingle(o, constraints, runner) : runBatch(o, constraints, runner);
}

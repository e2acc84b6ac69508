// Compiles against the public header only and links luster::passes: the packaging smoke test.
#include <luster/passes.h>

#include <cstdio>
#include <cstring>

int main() {
  luster::ContextDesc desc;
  desc.maxInputWidth = 1920;
  desc.maxInputHeight = 1080;
  desc.normalEncoding = luster::NormalEncoding::Octahedral;
  luster::DispatchDesc dispatch;
  dispatch.supersample = 2;
  const char* name = luster::toString(luster::Result::Success);
  if (name == nullptr || std::strcmp(name, "Success") != 0) {
    std::fprintf(stderr, "toString(Success) returned '%s'\n", name ? name : "(null)");
    return 1;
  }
  // Without a device createContext must fail cleanly, not crash.
  luster::Context* context = nullptr;
  const luster::Result r = luster::createContext(desc, &context);
  if (r != luster::Result::InvalidArgument || context != nullptr) {
    std::fprintf(stderr, "createContext without a device returned %s\n", luster::toString(r));
    return 1;
  }
  std::printf("luster consumer OK: %s, debug maps %llu bytes\n", name,
              static_cast<unsigned long long>(luster::debugMapsSize(desc.maxInputWidth, desc.maxInputHeight)));
  return dispatch.supersample == 2 ? 0 : 1;
}

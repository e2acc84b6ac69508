# Image error metrics (CPU only): PSNR / SSIM on tonemapped sRGB, highlight masks, hole and
# shift statistics, error heat maps. Uses only the FloatImage type and the shared display
# transforms; no Vulkan calls.
add_library(luster_metrics STATIC
  metrics.cpp
  ssim.cpp
  heatmap.cpp
  regions.cpp
)
target_include_directories(luster_metrics PUBLIC ${PROJECT_SOURCE_DIR}/engine ${PROJECT_SOURCE_DIR}/shaders
                           ${PROJECT_SOURCE_DIR}/passes/include)
target_link_libraries(luster_metrics PUBLIC luster_image_io)
target_compile_features(luster_metrics PUBLIC cxx_std_17)
# No FMA contraction: ssim() promises exactly 1 for identical images and ssim(a, b) == ssim(b, a)
# bit for bit, which relies on x*x + y*y rounding the same way as 2*x*y when x == y. Compilers
# that contract by default (GCC on aarch64, -mfma builds) would break that by ~1 ulp.
target_compile_options(luster_metrics PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-ffp-contract=off>)
luster_target_warnings(luster_metrics)

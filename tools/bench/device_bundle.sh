#!/usr/bin/env bash
# Prepares the GPU check of the passes for a machine that has a GPU but no build tools, packages or
# network (the project's lent device machine): builds here, then gathers into build/device-bundle
# (ignored by git, carried to the device) what tools/bench/device_check.sh runs there:
#   bin/     luster-passes-bench and every GPU test binary of the pass library, stripped
#   lib/     the shared libraries they need beyond the C and C++ runtimes (ldd, from this machine)
#   layers/  the Khronos validation layer and its manifest (every GPU test runs with it on)
#   debs/    the Vulkan loader and GL dispatch packages, for a machine that has none installed
# Usage: tools/bench/device_bundle.sh        (then docs/passes.md, "Timing it on a GPU, prepared")
set -euo pipefail
cd "$(dirname "$0")/../.."
./luster build >/dev/null
BUILD=build/release
BUNDLE=build/device-bundle
rm -rf "$BUNDLE"
mkdir -p "$BUNDLE/bin" "$BUNDLE/lib" "$BUNDLE/layers" "$BUNDLE/debs"

bins=("$BUILD/tools/bench/luster-passes-bench")
for t in "$BUILD"/tests/passes/passes_*_tests; do bins+=("$t"); done
for b in "${bins[@]}"; do strip -o "$BUNDLE/bin/$(basename "$b")" "$b"; done

# The libraries ldd resolves outside glibc, the C++ runtime, zlib and the Vulkan loader (the loader
# comes from debs/; the others are the device's own: an older copy first on LD_LIBRARY_PATH could
# break the GPU driver, which loads them too).
for b in "${bins[@]}"; do
  ldd "$b" | awk '$3 ~ /^\// {print $1, $3}'
done | sort -u | while read -r name path; do
  case $name in
    libc.so.* | libm.so.* | libdl.so.* | libpthread.so.* | librt.so.* | libstdc++.so.* | libgcc_s.so.* | libz.so.* | libvulkan.so.*) ;;
    *) cp -L "$path" "$BUNDLE/lib/$name" ;;
  esac
done

layer=/usr/share/vulkan/explicit_layer.d/VkLayer_khronos_validation.json
cp "$layer" "$BUNDLE/layers/"
cp -L /usr/lib/x86_64-linux-gnu/libVkLayer_khronos_validation.so "$BUNDLE/layers/"

# The packages the device's README names for headless Vulkan there (its loader and GL dispatch).
lists=/tmp/luster-device-apt-lists
mkdir -p "$lists/partial"
apt_opts=(-oAPT::Architecture=amd64 -oAPT::Architectures=amd64 "-oDir::State::Lists=$lists" -oAPT::Sandbox::User=root)
apt-get "${apt_opts[@]}" update -qq
(cd "$BUNDLE/debs" && apt-get "${apt_opts[@]}" download -qq libvulkan1 libegl1 libglvnd0 libopengl0 libgl1 libglx0 libgles2)

du -sh "$BUNDLE" | awk '{print "[device-bundle] " $1 " in " $2}'
ls "$BUNDLE"/bin | tr '\n' ' ' | sed 's/^/[device-bundle] bin: /'
echo

#!/usr/bin/env bash
# The GPU check of the passes, run on the device machine from the repository root with
# build/device-bundle carried (made here by tools/bench/device_bundle.sh):
#   1. every GPU test of the pass library (GPU against the CPU reference, hard cases, silhouettes,
#      validation...), with the Khronos validation layer on as ctest runs them;
#   2. luster-passes-bench on the GPU at 1920x1080 (issue 11's mark: both eyes under 0.1 ms on an
#      H100) and at 1280x720, the pass timestamps of every variant.
# Writes into $OUT (at most 8 files come back): device.txt, tests.log, summary.txt,
# passes_bench_1080p.txt, passes_bench_720p.txt. Each step has its own timeout, so a step that
# hangs cannot take the whole call (on lavapipe the full check takes about a minute).
# LUSTER_CHECK_DEVICE=cpu runs the same steps on lavapipe (to try the bundle on a machine without a
# GPU; LUSTER_CHECK_REPEATS=N fewer repeats there); the default is gpu.
set -uo pipefail
cd "$(dirname "$0")/../.."
BUNDLE=$PWD/build/device-bundle
OUT=${OUT:-$PWD/out/device-check}
DEVICE=${LUSTER_CHECK_DEVICE:-gpu}
REPEATS=${LUSTER_CHECK_REPEATS:-20}  # timed dispatches per frame and variant
mkdir -p "$OUT"
if [[ ! -x $BUNDLE/bin/luster-passes-bench ]]; then
  echo "device_check: $BUNDLE/bin/luster-passes-bench is missing: run tools/bench/device_bundle.sh and carry build/device-bundle" >&2
  exit 2
fi

# A machine without a Vulkan loader gets the bundle's (the device README's recipe).
if ! ldconfig -p | grep libvulkan.so.1 >/dev/null; then
  for f in "$BUNDLE"/debs/*.deb; do dpkg -x "$f" /; done
  ldconfig
fi
nvidia_icd=/usr/local/nvidia/share/vulkan/icd.d/nvidia_icd.json
if [[ $DEVICE == gpu && -f $nvidia_icd && -z ${VK_DRIVER_FILES:-} ]]; then export VK_DRIVER_FILES=$nvidia_icd; fi
export LD_LIBRARY_PATH=$BUNDLE/lib:$BUNDLE/layers${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}
export VK_LAYER_PATH=$BUNDLE/layers
export LUSTER_DEVICE=$DEVICE
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-/tmp}

{
  date -u
  uname -a
  command -v nvidia-smi >/dev/null && nvidia-smi -L
  echo "VK_DRIVER_FILES=${VK_DRIVER_FILES:-}"
  echo "LUSTER_DEVICE=$LUSTER_DEVICE"
  for lib in "$BUNDLE"/bin/*; do ldd "$lib" | grep "not found" | sed "s|^|$(basename "$lib"): |"; done
} >"$OUT/device.txt" 2>&1

: >"$OUT/tests.log"
: >"$OUT/summary.txt"
for t in "$BUNDLE"/bin/passes_*_tests; do
  name=$(basename "$t")
  echo "===== $name" >>"$OUT/tests.log"
  timeout 120 "$t" --gtest_brief=1 >>"$OUT/tests.log" 2>&1
  echo "$name rc=$?" >>"$OUT/summary.txt"
done

bench=$BUNDLE/bin/luster-passes-bench
timeout 150 "$bench" --device "$DEVICE" --size 1920x1080 --frames 3 --repeats "$REPEATS" >"$OUT/passes_bench_1080p.txt" 2>&1
echo "luster-passes-bench 1920x1080 rc=$?" >>"$OUT/summary.txt"
timeout 90 "$bench" --device "$DEVICE" --size 1280x720 --frames 3 --repeats "$REPEATS" >"$OUT/passes_bench_720p.txt" 2>&1
echo "luster-passes-bench 1280x720 rc=$?" >>"$OUT/summary.txt"
cat "$OUT/summary.txt"
! grep -qv "rc=0$" "$OUT/summary.txt"

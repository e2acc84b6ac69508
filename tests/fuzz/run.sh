#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, -fsanitize=fuzzer,address,undefined; every library
# compiled with fuzzer-no-link coverage) and runs each for a bounded time.
#
#   tests/fuzz/run.sh [seconds-per-target]     default 30
#
# Environment: LUSTER_FUZZ_BUILD_DIR (default build/fuzz), LUSTER_FUZZ_TARGETS (default: all),
# LUSTER_FUZZ_JOBS (build parallelism, default nproc), LUSTER_ASSETS_DIR (default ../shared/assets:
# its scenes are extra read-only seed folders for the glTF target, read in place, never copied).
# Prints the executions of each target; exits 1 if any target found a crash, leak, timeout or
# out-of-memory (the input is left in <build>/fuzz-artifacts/<target>/: commit it under
# tests/fuzz/regressions/<target>/ with the fix, and the ctest test fuzz_replay.<target> replays it).
set -euo pipefail
cd "$(dirname "$0")/../.."
ROOT=$PWD
SECS=${1:-30}
B=${LUSTER_FUZZ_BUILD_DIR:-$ROOT/build/fuzz}
[[ $B = /* ]] || B=$ROOT/$B
TARGETS=(${LUSTER_FUZZ_TARGETS:-gltf scene_description constraints images layers camera_json environment dispatch})
ASSETS=${LUSTER_ASSETS_DIR:-$ROOT/../shared/assets}
say() { printf '[fuzz] %s\n' "$*"; }

command -v clang++ >/dev/null || { echo "fuzz: clang++ is missing (apt-get install clang libclang-rt-14-dev)" >&2; exit 2; }
SAN="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
if [[ ! -f $B/build.ninja ]]; then
  say "configuring $B (clang, LUSTER_FUZZ=ON)"
  cmake -S "$ROOT" -B "$B" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_COMPILER=clang++ -DLUSTER_FUZZ=ON \
    -DCMAKE_CXX_FLAGS="-O1 $SAN -Wno-error=unused-const-variable" \
    -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
fi
say "building the fuzz targets"
cmake --build "$B" --target luster_fuzz_all -j "${LUSTER_FUZZ_JOBS:-$(nproc)}" >/dev/null

# Vulkan (the dispatch target makes a lavapipe device): the loader wants a runtime dir, and the
# sanitizer run's leak setup (tests/sanitizers) keeps Mesa's own leaks out of the report.
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-/tmp/luster-runtime-$(id -u)}
mkdir -p "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"
clang -shared -fPIC -O1 -o "$B/keep_modules.so" "$ROOT/tests/sanitizers/keep_modules.c"
export LSAN_OPTIONS=suppressions=$ROOT/tests/sanitizers/lsan.supp
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1

status=0
summary=()
for t in "${TARGETS[@]}"; do
  work=$B/fuzz-corpus/$t art=$B/fuzz-artifacts/$t/
  mkdir -p "$work" "$art"
  dirs=("$work" "$ROOT/tests/fuzz/corpus/$t")
  [[ -d $ROOT/tests/fuzz/regressions/$t ]] && dirs+=("$ROOT/tests/fuzz/regressions/$t")
  maxlen=65536
  if [[ $t == gltf && -d $ASSETS ]]; then dirs+=("$ASSETS"); maxlen=1048576; fi
  say "$t: ${SECS}s, seeds: ${dirs[*]:1}"
  log=$B/fuzz-$t.log
  set +e
  # images, layers, environment (EXR): full unwinding so lsan.supp can match tinyexr's LoadEXRImageFromMemory leak by name.
  unwind=""; [[ $t == images || $t == layers || $t == environment ]] && unwind=fast_unwind_on_malloc=0
  ASAN_OPTIONS=$unwind LD_PRELOAD=$B/keep_modules.so timeout $((SECS + 120)) "$B/tests/fuzz/fuzz_$t" -max_total_time="$SECS" \
    -timeout=10 -rss_limit_mb=2048 -max_len=$maxlen -print_final_stats=1 -artifact_prefix="$art" \
    "${dirs[@]}" >"$log" 2>&1
  rc=$?
  set -e
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' | tail -1)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*')
  found=$(find "$art" -type f | wc -l)
  if ((rc != 0 || found > 0)); then
    status=1
    summary+=("$t: FAILED (exit $rc, $found artifact(s) in $art; log $log)")
    grep -m3 -E 'ERROR|==[0-9]+==|invariant|Test unit written' "$log" | sed 's/^/    /' || true
  else
    summary+=("$t: ${execs:-?} executions in ${SECS}s, coverage ${cov:-?} edges, no crash")
  fi
done
say "summary"
for s in "${summary[@]}"; do say "  $s"; done
exit $status

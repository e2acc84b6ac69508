#!/usr/bin/env bash
# The sanitizer test run (docs/robustness.md): configures the asan preset (clang, LUSTER_SANITIZE=ON:
# AddressSanitizer + UndefinedBehaviorSanitizer, UB fatal), builds, and runs ctest.
#
#   tests/sanitizers/run.sh [extra ctest flags]
#
# Environment: LUSTER_ASAN_BUILD_DIR (default build/asan, the preset's), LUSTER_ASAN_JOBS
# (default nproc), LUSTER_ASAN_EXCLUDE (ctest -LE regex, default "gpu|packaging": everything
# that needs no Vulkan device *by label*; the engine and convert suites, which do create lavapipe
# devices, run too and pass). LUSTER_ASAN_EXCLUDE=packaging adds the gpu-labelled suites
# (lavapipe under ASan works; see docs/robustness.md for the time it takes).
# "packaging" is excluded because its consumer projects are built with the system compiler
# without sanitizer flags and cannot link an instrumented libluster_passes.a.
#
# Leak checking: the Vulkan loader dlclose()s the layer and driver at vkDestroyInstance, which
# hides their allocations from LeakSanitizer as "<unknown module>"; keep_modules.so (preloaded)
# makes dlclose a no-op so lsan.supp can name those modules. Luster's own code is not suppressed.
set -euo pipefail
cd "$(dirname "$0")/../.."
ROOT=$PWD
B=${LUSTER_ASAN_BUILD_DIR:-$ROOT/build/asan}
[[ $B = /* ]] || B=$ROOT/$B
say() { printf '[asan] %s\n' "$*"; }
start=$(date +%s)

command -v clang++ >/dev/null && ls /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.asan-x86_64.a >/dev/null 2>&1 || {
  echo "asan: clang and its sanitizer runtimes are missing (apt-get install clang libclang-rt-14-dev)" >&2
  exit 2
}
if [[ ! -f $B/build.ninja ]]; then
  say "configuring the asan preset in $B"
  cmake --preset asan -B "$B" >/dev/null
fi
say "building in $B"
# -k 0: a target that fails to build (e.g. the demo) must not hide the test results; the run
# still fails at the end.
build_rc=0
cmake --build "$B" -j "${LUSTER_ASAN_JOBS:-$(nproc)}" -- -k 0 || build_rc=$?
built=$(date +%s)
((build_rc == 0)) || say "BUILD FAILED (exit $build_rc); running the tests that were built"

clang -shared -fPIC -O1 -o "$B/keep_modules.so" "$ROOT/tests/sanitizers/keep_modules.c"
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-/tmp/luster-runtime-$(id -u)}
mkdir -p "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"
export ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1:check_initialization_order=1:detect_stack_use_after_return=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS=suppressions=$ROOT/tests/sanitizers/lsan.supp:print_suppressions=0
export LD_PRELOAD=$B/keep_modules.so${LD_PRELOAD:+:$LD_PRELOAD}
exclude=${LUSTER_ASAN_EXCLUDE-gpu|packaging}
say "running ctest -LE '$exclude'"
set +e
ctest --test-dir "$B" --output-on-failure -j "${LUSTER_ASAN_JOBS:-$(nproc)}" ${exclude:+-LE "$exclude"} "$@"
rc=$?
set -e
end=$(date +%s)
say "build $((built - start)) s, tests $((end - built)) s, total $((end - start)) s; build exit $build_rc, ctest exit $rc"
((build_rc == 0)) || exit $build_rc
exit $rc

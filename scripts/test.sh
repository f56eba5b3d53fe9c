#!/usr/bin/env bash
# Installs what BTView needs, builds it, and runs every test:
#  1. a Release build with all tests (ctest, every label);
#  2. an AddressSanitizer + UndefinedBehaviorSanitizer build of the engine unit tests, run on the
#     unit and third-party tests and on the import tests over the real data;
#  3. a ThreadSanitizer build of the workstation, running its QtTests (label "app");
#  4. the libFuzzer targets for the DICOM and header paths, 60 s each (scripts/fuzz.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/deps.sh
jobs=$(nproc)
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  # Paths below the checkout hash as relative ones: another clone of the same sources (CI's)
  # reuses this one's objects.
  export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1
fi

cmake --preset release "${launcher[@]}" >/dev/null
cmake --build --preset release -j "$jobs"
ctest --preset release -j "$jobs"

cmake --preset asan "${launcher[@]}" >/dev/null
cmake --build --preset asan -j "$jobs" --target btv_unit_tests
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --preset asan -j "$jobs"
# The import tests on the real data sets, under the sanitizers too.
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build/asan -L data -R "Dicom|Manifest" -j "$jobs" --output-on-failure

# The workstation's QtTests under ThreadSanitizer: the GUI thread, the render workers and the
# background conversions, DICOM searches and mesh exports.
cmake --preset tsan "${launcher[@]}" >/dev/null
cmake --build --preset tsan -j "$jobs" --target btv_app_tests btview
ctest --preset tsan -j "$jobs"

# libFuzzer targets (clang, ASan + UBSan), each run for FUZZ_SECONDS (default 60).
./scripts/fuzz.sh

#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, AddressSanitizer + UBSan) and runs each one for
# FUZZ_SECONDS (default 60) on a seed corpus of real files. Fails when a fuzzer finds a crash.
#   FUZZ_SECONDS=600 ./scripts/fuzz.sh     # a longer run
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${FUZZ_SECONDS:-60}
build=build/fuzz
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
CC=clang CXX=clang++ cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DBTV_BUILD_TESTS=OFF -DBTV_BUILD_BENCHMARKS=OFF -DBTV_SANITIZE=ON -DBTV_BUILD_FUZZERS=ON \
  "${launcher[@]}" >/dev/null
cmake --build "$build" -j "$(nproc)" --target btv_fuzz_dicom btv_fuzz_headers

shared=../shared/data
seeds_dicom=$build/seeds-dicom
seeds_headers=$build/seeds-headers
rm -rf "$seeds_dicom" "$seeds_headers"
mkdir -p "$seeds_dicom" "$seeds_headers" "$build/corpus-dicom" "$build/corpus-headers"

# DICOM seeds: the transfer-syntax set and the first file of every shared series, plus the
# third-party files when the pydicom test set has been fetched.
if [ -d "$shared" ]; then
  cp "$shared"/mr-transfer-syntaxes-dcmqa/*.dcm "$seeds_dicom"/ 2>/dev/null || true
  for d in "$shared"/*dcmqa "$shared"/fnndsc-* "$shared"/lidc-*; do
    [ -d "$d" ] || continue
    f=$(find "$d" -type f ! -name '*.md' ! -name '*.nrrd' | sort | sed -n 1p)
    [ -n "$f" ] && cp "$f" "$seeds_dicom/$(basename "$d")-$(basename "$f")"
  done
fi
pyd=build/release/thirdparty/pydicom/usr/lib/python3/dist-packages/pydicom/data/test_files
[ -d "$pyd" ] && find "$pyd" -maxdepth 1 -type f -size -200k -exec cp {} "$seeds_dicom"/ \;

# Header seeds: the first byte picks the reader (see tests/fuzz/FuzzHeaders.cpp).
seed() {
  [ -f "$2" ] || return 0
  { printf "\\x$(printf %02x "$1")"; cat "$2"; } >"$seeds_headers/$3"
}
seed 0 tests/data/vtk-headsq/quarter.nhdr headsq.nhdr
if [ -d "$shared" ]; then
  seed 0 "$shared"/stanford-CThead/CThead.nhdr cthead.nhdr
  seed 1 "$shared"/voreen-nucleon/nucleon.nrrd nucleon.nrrd
  seed 1 "$shared"/fnndsc-mr-avf-nrrd/avf_float_32.nrrd avf.nrrd
  seed 2 "$shared"/vtk-HeadMRVolume/HeadMRVolume.mhd headmr.mhd
  seed 5 "$shared"/vtk-neghip-slc/neghip.slc neghip.slc
  seed 6 "$shared"/cuda-bucky/Bucky.raw bucky.raw
fi
for f in tests/data/fuzz-headers/*; do [ -f "$f" ] && cp "$f" "$seeds_headers"/; done
for f in tests/data/fuzz-dicom/*; do [ -f "$f" ] && cp "$f" "$seeds_dicom"/; done

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:allocator_may_return_null=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
run() {
  local name=$1 corpus=$2 seeds=$3
  echo "== fuzzing $name for ${seconds}s"
  # -malloc_limit_mb: DCMTK reserves an element's declared length before reading it (a deflated
  # file can declare 3.5 GB in 2 KB); the pages are never touched and the read then fails
  # cleanly. What must not happen is memory actually used, which -rss_limit_mb catches.
  "$build/tests/fuzz/btv_fuzz_$name" -max_total_time="$seconds" -max_len=65536 -timeout=25 \
    -rss_limit_mb=3072 -malloc_limit_mb=16384 -print_final_stats=1 -artifact_prefix="$build/crash-$name-" \
    "$corpus" "$seeds" 2>"$build/fuzz-$name.log" || { tail -n 60 "$build/fuzz-$name.log"; exit 1; }
  grep -E "^Done|stat::number_of_executed_units|stat::peak_rss_mb" "$build/fuzz-$name.log" || true
}
run dicom "$build/corpus-dicom" "$seeds_dicom"
run headers "$build/corpus-headers" "$seeds_headers"

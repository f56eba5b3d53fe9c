#!/usr/bin/env bash
# Builds BTView and opens the bundled sample scan (VTK's quarter-resolution head CT).
# Until the workstation lands, this converts the sample to a BT volume with btvol and prints
# the path of the result.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/deps.sh
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake --preset release "${launcher[@]}" >/dev/null
cmake --build --preset release -j "$(nproc)" --target btvol
out="${BTV_OUTPUT_DIR:-$PWD/build/sample}"
mkdir -p "$out"
./build/release/app/btvol/btvol convert tests/data/vtk-headsq/quarter.nhdr -o "$out/headsq.btv" \
  --filter bspline --partition face-centered --continuity c0
./build/release/app/btvol/btvol info "$out/headsq.btv"
echo "$out/headsq.btv"

#!/usr/bin/env bash
# Builds BTView and shows the bundled sample scan (VTK's quarter-resolution head CT): converts it
# to a BT volume with btvol, renders skin (30% opaque) over bone headless to a PNG, and prints the
# PNG's path. Where a display exists (and BTV_HEADLESS is unset) it then opens the same sample in
# the workstation, btview.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/deps.sh >&2
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake --preset release "${launcher[@]}" >/dev/null
cmake --build --preset release -j "$(nproc)" --target btvol >&2
out="${BTV_OUTPUT_DIR:-$PWD/build/sample}"
mkdir -p "$out"
btvol=./build/release/app/btvol/btvol
$btvol convert tests/data/vtk-headsq/quarter-lps.nhdr -o "$out/headsq.btv" \
  --filter bspline --partition face-centered --continuity c0 --fp16 >&2
$btvol render "$out/headsq.btv" -o "$out/headsq.png" --size 512x512 \
  --iso 500:skin:0.3 --iso 1150:bone --view anterior --azimuth 30 --elevation 10 >/dev/null
echo "$out/headsq.png"
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] && [ -z "${BTV_HEADLESS:-}" ]; then
  if cmake --build --preset release -j "$(nproc)" --target btview >&2; then
    exec ./build/release/app/btview/btview --sample
  fi
fi

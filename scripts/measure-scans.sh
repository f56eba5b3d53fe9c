#!/usr/bin/env bash
# Opens eight real scans of ../shared/data one after another in one btview window (under Xvfb)
# and prints, per scan, the partition and precision chosen, the time to its conversion and to its
# first image (the preview, on a slow view) and exact frame, the frames per second of a 2 s drag
# and the exact frame after it, and the resident memory; then the peak. Fails if any frame of
# another scan was drawn after a scan was named, or if memory grew beyond the cache budget plus
# two scans. Then opens the whole chest CT (512×512×275) with the window's defaults, converted on
# demand, and moves its bone isovalue: times, bricks, GPU and resident memory. BTV_STREAM_BRICKS=1
# (or 0) in the environment measures the chest with its bricks streamed to the view (or not)
# whatever the GPU.
# Needs a release build (cmake --preset release && cmake --build --preset release).
set -uo pipefail
cd "$(dirname "$0")/.."
# Eight scans with a drag each take longer than QtTest's five minutes per function.
out=$(BTV_SHARED_SCANS=1 QTEST_FUNCTION_TIMEOUT=3600000 QT_QPA_PLATFORM=xcb sh tests/app/run-under-xvfb.sh \
  build/release/tests/app/btv_app_tests MainWindowTest sharedScansInTurn fullChestCtOnDemand 2>&1)
# The suite's cleanupTestCase checks what the whole suite leaves behind; only these functions'
# verdicts count here.
printf '%s\n' "$out" | grep -E "sharedScansInTurn|fullChestCtOnDemand|QWARN|Loc:"
printf '%s\n' "$out" | grep -q "^PASS   : .*sharedScansInTurn()" &&
  printf '%s\n' "$out" | grep -q "^PASS   : .*fullChestCtOnDemand()"

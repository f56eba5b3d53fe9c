#!/usr/bin/env bash
# Opens eight real scans of ../shared/data one after another in one btview window (under Xvfb)
# and prints, per scan, the partition and precision chosen, the time to its conversion and to its
# first frame, and the resident memory; then the peak. Fails if any frame of another scan was
# drawn after a scan was named, or if memory grew beyond the cache budget plus one scan.
# Needs a release build (cmake --preset release && cmake --build --preset release).
set -euo pipefail
cd "$(dirname "$0")/.."
BTV_SHARED_SCANS=1 QT_QPA_PLATFORM=xcb exec sh tests/app/run-under-xvfb.sh \
  build/release/tests/app/btv_app_tests MainWindowTest initTestCase sharedScansInTurn

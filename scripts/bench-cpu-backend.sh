#!/usr/bin/env bash
# The CPU backend (btvol render --backend cpu) against the GL backend and VTK's flying edges, in
# one run on this machine: the full chest CT (skin -500 at 30 % over bone 300, on demand) and
# CThead (skin 600 at 40 % over bone 1300), at 640x480 and 1600x1200. For each: the CPU frame
# with 2 and 1 threads, its first partial image, the isovalue change bone 300 -> 400 (CThead:
# 1300 -> 1400) to its exact image, the planner's defaults on the CPU (face-centred asked) and
# the GL backend's partition for a like-for-like frame; VTK's extraction, frame and the same
# re-extraction; then a drag paced as in the window (btv_bench_drag). Prints each run's --stats
# lines and its wall time and peak RSS.
set -u
cd "$(dirname "$0")/.."
btvol=build/release/app/btvol/btvol
shared=../shared/data
run() {
  echo "== $*"
  /usr/bin/time -f "wall %e s, peak RSS %M KiB" "$btvol" "$@" 2>&1 |
    grep -E '^(plan|backend|bricks|convolution|first partial|frame|cull|peak|brick ranges|isovalue change|wall|btvol: plan)'
}
chest="$shared/lidc-0314-chest-ct-full"
ct="$shared/stanford-CThead/CThead.nhdr"
for scan in "$chest" "$ct"; do
  [ -e "$scan" ] || { echo "$scan is absent"; continue; }
  if [ "$scan" = "$chest" ]; then
    isos=(--iso -500:skin:0.3 --iso 300:bone); part=freudenthal; bone=(300 400)
  else
    isos=(--iso 600:skin:0.4 --iso 1300:bone); part=face-divided; bone=(1300 1400)
  fi
  for size in 640x480 1600x1200; do
    for threads in 2 1; do
      OMP_NUM_THREADS=$threads run render "$scan" -o /tmp/bench-cpu-$size.png "${isos[@]}" \
        --partition $part --size $size --stats --backend cpu --then-iso 1:${bone[1]}
      [ "$size" = 1600x1200 ] && break
    done
    # The planner's defaults on the CPU backend (the partition it keeps).
    run render "$scan" -o /tmp/bench-cpu-default-$size.png "${isos[@]}" --size $size --stats \
      --backend cpu --then-iso 1:${bone[1]}
    run render "$scan" -o /tmp/bench-gl-$size.png "${isos[@]}" --partition $part --size $size \
      --stats --backend gl
  done
  # VTK: extraction of the bone, frames at 640x480 and 1600x1200, re-extraction at the new value.
  xvfb-run -a -s "-screen 0 1920x1280x24" /usr/bin/time -f "wall %e s, peak RSS %M KiB" \
    "$btvol" bench mc "$scan" --iso "${bone[0]}" --iso "${bone[1]}" --frames 3 2>&1 | tail -4
done
# A drag paced as in the window (FramePacing), on the CPU backend.
if [ -x build/release/bench/btv_bench_drag ]; then
  build/release/bench/btv_bench_drag
fi

#!/usr/bin/env bash
# The CPU backend (btvol render --backend cpu) against the GL backend and VTK's flying edges, in
# one run on this machine: the full chest CT (skin -500 at 30 % over bone 300, on demand) and
# CThead (skin 600 at 40 % over bone 1300), at 640x480 and 1600x1200; the CPU frame with 1 and 2
# threads. Prints each run's --stats lines and its wall time and peak RSS.
set -u
cd "$(dirname "$0")/.."
btvol=build/release/app/btvol/btvol
shared=../shared/data
run() {
  echo "== $*"
  /usr/bin/time -f "wall %e s, peak RSS %M KiB" "$btvol" "$@" 2>&1 |
    grep -E '^(backend|bricks|convolution|frame|cull|peak|brick ranges|wall)'
}
chest="$shared/lidc-0314-chest-ct-full"
ct="$shared/stanford-CThead/CThead.nhdr"
for scan in "$chest" "$ct"; do
  [ -e "$scan" ] || { echo "$scan is absent"; continue; }
  if [ "$scan" = "$chest" ]; then
    isos=(--iso -500:skin:0.3 --iso 300:bone); part=freudenthal; mc=(--iso -500 --iso 300)
  else
    isos=(--iso 600:skin:0.4 --iso 1300:bone); part=face-divided; mc=(--iso 600 --iso 1300)
  fi
  for size in 640x480 1600x1200; do
    for threads in 2 1; do
      OMP_NUM_THREADS=$threads run render "$scan" -o /tmp/bench-cpu-$size.png "${isos[@]}" \
        --partition $part --size $size --stats --backend cpu
      [ "$size" = 1600x1200 ] && break
    done
    run render "$scan" -o /tmp/bench-gl-$size.png "${isos[@]}" --partition $part --size $size \
      --stats --backend gl
  done
  xvfb-run -a -s "-screen 0 1920x1280x24" /usr/bin/time -f "wall %e s, peak RSS %M KiB" \
    "$btvol" bench mc "$scan" "${mc[@]}" --frames 3 2>&1 | tail -4
done

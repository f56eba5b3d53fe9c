#!/bin/sh
# On-demand conversion beside VTK's flying edges, on the whole chest CT and a 512³ sphere, and the
# dense and on-demand paths side by side on CThead (issue: full-size scans). Minutes on software
# GL. Each btvol command runs under /usr/bin/time for its wall time and peak RSS.
set -u
cd "$(dirname "$0")/.."
btvol=build/release/app/btvol/btvol
shared=../shared/data
chest="$shared/lidc-0314-chest-ct-full"
run() {
  echo "== $*"
  /usr/bin/time -f "wall %e s, peak RSS %M KiB" "$btvol" "$@" 2>&1 | grep -v '^btvol: OpenGL'
}
[ -d "$chest" ] || { echo "$chest is absent"; exit 0; }
for size in 640x480 1600x1200; do
  run render "$chest" -o /tmp/bench-chest-$size.png --iso -500:skin --iso 300:bone \
    --partition freudenthal --size $size --stats
done
run render "$chest" -o /tmp/bench-chest-400.png --iso -500:skin --iso 400:bone \
  --partition freudenthal --size 640x480 --stats
xvfb-run -a -s "-screen 0 1920x1280x24" /usr/bin/time -f "wall %e s, peak RSS %M KiB" \
  "$btvol" bench mc "$chest" --iso -500 --iso 300 --frames 3 2>&1 | tail -4
for size in 640x480 1600x1200; do
  run render sphere:512 -o /tmp/bench-sphere-$size.png --iso 200 --partition freudenthal \
    --size $size --stats
done
xvfb-run -a -s "-screen 0 1920x1280x24" /usr/bin/time -f "wall %e s, peak RSS %M KiB" \
  "$btvol" bench mc sphere:512 --iso 200 --frames 3 2>&1 | tail -4
ct="$shared/stanford-CThead/CThead.nhdr"
for mode in --dense ""; do
  run render "$ct" -o /tmp/bench-cthead.png --iso 600:skin:0.4 --iso 1300:bone \
    --partition face-divided --size 640x480 --stats $mode
done

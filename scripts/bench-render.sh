#!/usr/bin/env bash
# Reproduces the renderer benchmark table (thesis Table 5.2 on our data): converts each data set
# with the B-spline filter on the face-centred partition (C0) and runs `btvol bench render`, then
# the VTK marching-cubes baseline (`btvol bench mc`) at the same sizes and camera. Needs
# ../shared/data (the sets are skipped when absent) and a release build. Not a test.
#   scripts/bench-render.sh [FRAMES]
set -euo pipefail
cd "$(dirname "$0")/.."
frames=${1:-5}
btvol=build/release/app/btvol/btvol
data=../shared/data
out=build/bench
mkdir -p "$out"
cat > "$out/cthead.nhdr" <<NHDR
NRRD0004
type: short
dimension: 3
sizes: 256 256 113
spacings: 1 1 2
endian: big
encoding: raw
data file: $(realpath -m "$data/stanford-CThead")/CThead.%d 1 113 1
NHDR
# name | input | extra convert options | isovalues (the first is drawn; the others give the
# isovalue-change latency) | frames per measurement (default: the argument)
sets=(
  "bucky|$data/cuda-bucky/Bucky.raw|--dims 32 32 32 --type uint8|100 80"
  "nucleon|$data/voreen-nucleon/nucleon.nrrd||100 60"
  "ml41|ml:41||0.5 0.4"
  "neghip|$data/vtk-neghip-slc/neghip.slc||60 40"
  "headsq|tests/data/vtk-headsq/quarter.nhdr||500 1150"
  "cthead|$out/cthead.nhdr||600 1200|1"
  "cthead-freudenthal|$out/cthead.nhdr|--partition freudenthal|600 1200|1"
)
mc=0
"$btvol" bench mc --help >/dev/null 2>&1 && mc=1
xrun=()
[ -z "${DISPLAY:-}" ] && command -v xvfb-run >/dev/null && xrun=(xvfb-run -a -s "-screen 0 1920x1280x24")
for s in "${sets[@]}"; do
  IFS='|' read -r name input opts isos setFrames <<<"$s"
  n=${setFrames:-$frames}
  if [[ "$input" != ml:* && ! -e "$input" && "$name" != cthead* ]] ||
     [[ "$name" == cthead* && ! -e "$data/stanford-CThead/CThead.1" ]]; then
    echo "== $name: $input is absent, skipped"
    continue
  fi
  echo "== $name"
  # shellcheck disable=SC2086
  part=(--partition face-centered)
  [[ "$opts" == *--partition* ]] && part=()
  "$btvol" convert "$input" "${part[@]}" $opts -o "$out/$name.btv" >/dev/null
  isoArgs=()
  for v in $isos; do isoArgs+=(--iso "$v"); done
  "$btvol" bench render "$out/$name.btv" "${isoArgs[@]}" --frames "$n"
  if [ "$mc" = 1 ]; then
    # shellcheck disable=SC2086
    mcOpts=${opts//--partition freudenthal/}
    "${xrun[@]}" "$btvol" bench mc "$input" $mcOpts "${isoArgs[@]}" --frames "$n"
  fi
done
echo "== quality: Marschner-Lobb 41^3 at 0.5 against the analytic surface"
"$btvol" bench quality --size 256

# Contract tests for the btvol command line: exit codes, messages, and the documented
cmake_policy(VERSION 3.25)
# input/output formats. Run by ctest with -DBTVOL=... -DWORK=... -DSOURCE=...
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(failures 0)

# run(<expected exit code> <name> args...): runs btvol, stores stdout in OUT and stderr in ERR.
macro(run expected name)
  execute_process(COMMAND "${BTVOL}" ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE OUT ERROR_VARIABLE ERR)
  if(NOT rc EQUAL ${expected})
    message(SEND_ERROR "${name}: exit status ${rc}, expected ${expected}\nstdout: ${OUT}\nstderr: ${ERR}")
    math(EXPR failures "${failures} + 1")
  endif()
endmacro()
function(expect_match name regex text)
  if(NOT "${text}" MATCHES "${regex}")
    message(SEND_ERROR "${name}: output does not match '${regex}':\n${text}")
    math(EXPR f "${failures} + 1")
    set(failures ${f} PARENT_SCOPE)
  endif()
endfunction()

# --help on every subcommand; bad arguments exit 2.
foreach(sub "" filters fit convert info probe scan slice)
  if(sub STREQUAL "")
    run(0 "help" --help)
  else()
    run(0 "help ${sub}" ${sub} --help)
  endif()
  expect_match("help ${sub}" "Usage:" "${OUT}")
endforeach()
run(0 "version" --version)
expect_match("version" "btvol [0-9]+\\.[0-9]+" "${OUT}")
run(2 "no subcommand")
run(2 "unknown subcommand" frobnicate)
run(2 "bad filter" convert x.nhdr -o y.btv --filter box)
expect_match("bad filter" "box" "${ERR}")
run(2 "bad partition" filters --export --partition cubic -o f.btv)
run(2 "missing output" convert x.nhdr)
run(2 "bad pad" convert "${SOURCE}/tests/data/vtk-headsq/quarter.nhdr" -o "${WORK}/p.btv" --pad sideways)

# Failures name the file and exit 1.
run(1 "missing input" convert "${WORK}/nope.nhdr" -o "${WORK}/x.btv")
expect_match("missing input" "nope.nhdr" "${ERR}")
run(1 "missing btv" info "${WORK}/nope.btv")
expect_match("missing btv" "nope.btv" "${ERR}")
file(WRITE "${WORK}/garbage.btv" "not a bt volume at all")
run(1 "garbage btv" info "${WORK}/garbage.btv")
expect_match("garbage btv" "garbage.btv.*not a .btv file" "${ERR}")

# The library listing: 45 lines naming filter, partition and continuity.
run(0 "filters" filters)
string(REGEX MATCHALL "\n(bspline|catmull-rom|gauss0\\.[567]) +(freudenthal|face-divided|face-centered) +(c0|c1|c1-soft) " lines "\n${OUT}")
list(LENGTH lines n)
if(NOT n EQUAL 45)
  message(SEND_ERROR "filters: ${n} library lines, expected 45\n${OUT}")
  math(EXPR failures "${failures} + 1")
endif()

# Export a filter and probe it at lattice points: the kernel's value at x.
run(0 "export" filters --export --filter bspline --partition freudenthal --continuity c0 -o "${WORK}/bs.btv")
file(WRITE "${WORK}/pts.txt" "0 0 0\n1 0 0\n0 0 -4\n")
run(0 "probe filter" probe "${WORK}/bs.btv" --points "${WORK}/pts.txt")
string(REPLACE "\n" ";" plines "${OUT}")
list(GET plines 0 l0)
list(GET plines 1 l1)
list(GET plines 2 l2)
# B-spline kernel: (4/6)³ = 0.2963 at the origin, (1/6)(4/6)² = 0.0741 one sample away.
expect_match("probe origin" "^0\\.29[5-7]" "${l0}")
expect_match("probe neighbour" "^0\\.07[3-5]" "${l1}")
expect_match("probe outside" "^nan nan nan nan" "${l2}")
run(0 "export unusable" filters --export --filter bspline --partition freudenthal --continuity c1 -o "${WORK}/z.btv")
expect_match("export unusable warns" "zero function" "${ERR}")

# Convert: NRRD with detached slices, and the same samples as raw.
run(0 "convert nrrd" convert "${SOURCE}/tests/data/vtk-headsq/quarter.nhdr" -o "${WORK}/head.btv"
    --filter bspline --partition freudenthal --continuity c0)
expect_match("convert prints time" "time:" "${OUT}")
expect_match("convert prints weights" "weights: [0-9]+" "${OUT}")
run(0 "info" info "${WORK}/head.btv")
expect_match("info dims" "dims: +63 63 92" "${OUT}")
expect_match("info partition" "partition: +freudenthal" "${OUT}")
run(1 "convert exact c1 freudenthal" convert "${SOURCE}/tests/data/vtk-headsq/quarter.nhdr"
    -o "${WORK}/c1.btv" --partition freudenthal --continuity c1)
expect_match("exact c1 refused" "unusable" "${ERR}")

# Raw input, 4x3x2 int16 big-endian (bytes 01 01), with --fp16; probe at a lattice point of a constant scan.
string(ASCII 1 one)
string(REPEAT "${one}" 48 bytes)
file(WRITE "${WORK}/const.raw" "${bytes}")
run(0 "convert raw" convert "${WORK}/const.raw" -o "${WORK}/const.btv" --dims 4 3 2 --type int16
    --endian big --spacing 0.5 0.5 2 --fp16 --filter bspline --partition face-divided --continuity c0)
run(0 "probe raw" probe "${WORK}/const.btv" --points "${WORK}/pts.txt")
# 0x0101 big-endian = 257 everywhere; edge padding keeps it 257 (to fit accuracy).
expect_match("probe constant" "^25[67]([.][0-9]+)? " "${OUT}")
run(1 "raw size mismatch" convert "${WORK}/const.raw" -o "${WORK}/x.btv" --dims 5 3 2 --type int16)
expect_match("raw size mismatch names file" "const.raw" "${ERR}")
run(2 "raw without type" convert "${WORK}/const.raw" -o "${WORK}/x.btv" --dims 4 3 2)

# Synthetic signals work wherever a file does.
run(0 "info ml" info ml:41)
expect_match("info ml dims" "dims: +41 41 41 samples" "${OUT}")
expect_match("info ml orientation" "orientation: +x: R→L  y: A→P  z: I→S" "${OUT}")
expect_match("info ml range" "values: +[0-9.e-]+ [.][.] 1\n" "${OUT}")
# --crop keeps a box of samples, for every command that reads a scan.
run(0 "info cropped" info ml:41 --crop 2:,5:20,:11)
expect_match("info cropped dims" "dims: +39 16 12 samples" "${OUT}")
run(2 "info crop malformed" info ml:41 --crop 1:2)
expect_match("info crop malformed message" "three ranges are needed" "${ERR}")
run(1 "info crop outside" info ml:41 --crop 0:41,:,:)
expect_match("info crop outside message" "ml:41: the crop 0:41,0:40,0:40 reaches beyond" "${ERR}")
run(0 "scan sphere" scan sphere:16)
expect_match("scan sphere" "format: +synthetic" "${OUT}")
run(1 "bad signal" info ml:1)
expect_match("bad signal" "ml:1" "${ERR}")
run(0 "convert sphere" convert sphere:12 -o "${WORK}/sphere.btv" --partition freudenthal)
run(0 "info btv orientation" info "${WORK}/sphere.btv")
expect_match("info btv orientation" "orientation: +x: R→L" "${OUT}")

# Headless rendering (when built with the renderer).
run(0 "help render probe" --help)
if(OUT MATCHES "render")
  run(0 "render" render "${WORK}/sphere.btv" -o "${WORK}/sphere.png" --size 64x48
      --iso 3:red:0.4 --iso "2:#3366ff" --depth "${WORK}/sphere.pfm" --view left --azimuth 20)
  expect_match("render prints the png" "sphere.png" "${OUT}")
  file(READ "${WORK}/sphere.png" png LIMIT 8 HEX)
  expect_match("png signature" "^89504e470d0a1a0a" "${png}")
  file(READ "${WORK}/sphere.pfm" pfm LIMIT 12)
  expect_match("pfm header" "^Pf\n64 48\n" "${pfm}")
  run(2 "render bad size" render "${WORK}/sphere.btv" -o "${WORK}/x.png" --size 64by48)
  run(2 "render bad iso" render "${WORK}/sphere.btv" -o "${WORK}/x.png" --iso 3:mauve)
  expect_match("render bad iso" "mauve" "${ERR}")
  run(2 "render bad view" render "${WORK}/sphere.btv" -o "${WORK}/x.png" --view sideways)
  run(1 "render missing" render "${WORK}/nope.btv" -o "${WORK}/x.png")
  expect_match("render missing" "nope.btv" "${ERR}")
  # A scan renders directly: converted on the way, the same image as from its .btv file (the
  # depth images are compared: the PNGs' text names their different inputs).
  run(0 "render btv" render "${WORK}/sphere.btv" -o "${WORK}/from-btv.png" --size 48x40 --iso 4
      --backend gl --depth "${WORK}/from-btv.pfm")
  # The GPU's passes (--backend gl): their statistics and draw parts.
  run(0 "render scan" render sphere:12 -o "${WORK}/from-scan.png" --size 48x40 --iso 4
      --partition freudenthal --stats --backend gl --depth "${WORK}/from-scan.pfm")
  file(SHA256 "${WORK}/from-btv.pfm" fromBtv)
  file(SHA256 "${WORK}/from-scan.pfm" fromScan)
  if(NOT fromBtv STREQUAL fromScan)
    message(SEND_ERROR "render scan: the image differs from the one of its converted .btv")
  endif()
  expect_match("render stats bricks" "bricks: [1-9][0-9]* of [1-9][0-9]* converted\n" "${OUT}")
  string(REGEX MATCH "bricks: ([0-9]+) of ([0-9]+)" bricks "${OUT}")
  if(CMAKE_MATCH_1 GREATER CMAKE_MATCH_2)
    message(SEND_ERROR "render stats: more bricks converted than there are: ${bricks}")
  endif()
  expect_match("render stats needed" "bricks needed: [1-9][0-9]* of [1-9][0-9]* [(]bound" "${OUT}")
  expect_match("render stats convolution" "convolution: [0-9]+[.][0-9]+ s\n" "${OUT}")
  expect_match("render stats cpu" "peak CPU: [1-9][0-9]*[.][0-9] MiB\n" "${OUT}")
  expect_match("render stats gpu" "GPU: [0-9]+[.][0-9] MiB\n" "${OUT}")
  expect_match("render stats survivors" "survivors: [1-9][0-9]*\n" "${OUT}")
  expect_match("render stats frame" "frame: [0-9]+[.][0-9] ms\n" "${OUT}")
  # On demand (the default) converts only the bricks the isovalue meets; --dense converts all,
  # for the same image; convert --iso writes such a volume (format version 2), which renders the
  # same and refuses other isovalues.
  run(0 "render scan on demand" render sphere:40 -o "${WORK}/od.png" --size 48x40 --iso 9
      --partition freudenthal --stats --backend gl --depth "${WORK}/od.pfm")
  string(REGEX MATCH "bricks: ([0-9]+) of ([0-9]+)" bricks "${OUT}")
  if(NOT CMAKE_MATCH_1 LESS CMAKE_MATCH_2)
    message(SEND_ERROR "render on demand: every brick was converted: ${bricks}")
  endif()
  run(0 "render scan dense" render sphere:40 -o "${WORK}/dense.png" --size 48x40 --iso 9
      --partition freudenthal --stats --backend gl --dense)
  string(REGEX MATCH "bricks: ([0-9]+) of ([0-9]+)" bricks "${OUT}")
  if(NOT CMAKE_MATCH_1 STREQUAL CMAKE_MATCH_2)
    message(SEND_ERROR "render --dense: not every brick was converted: ${bricks}")
  endif()
  run(0 "convert on demand" convert sphere:40 --partition freudenthal --iso 9 -o "${WORK}/od.btv")
  expect_match("convert on demand bricks" "bricks: +[1-9][0-9]* of [1-9][0-9]* converted" "${OUT}")
  run(0 "render on-demand btv" render "${WORK}/od.btv" -o "${WORK}/od-btv.png" --size 48x40
      --iso 9 --backend gl --depth "${WORK}/od-btv.pfm")
  # The same scan: the same PNG, text included. The .btv: the same depth image.
  file(SHA256 "${WORK}/od.png" onDemand)
  file(SHA256 "${WORK}/dense.png" dense)
  file(SHA256 "${WORK}/od.pfm" onDemandDepth)
  file(SHA256 "${WORK}/od-btv.pfm" onDemandBtv)
  if(NOT onDemand STREQUAL dense OR NOT onDemandBtv STREQUAL onDemandDepth)
    message(SEND_ERROR "render on demand: the image differs from the dense conversion's")
  endif()
  # Ray-cast in draws of 7 tetrahedra: the same PNG and depths as the renderer's own choice.
  run(0 "render ray draw parts" render sphere:40 -o "${WORK}/parts.png" --size 48x40 --iso 9
      --partition freudenthal --backend gl --ray-draw-part 7 --depth "${WORK}/parts.pfm")
  set(probed "${ERR}") # "btvol: <GL renderer>; 48x40; ..."
  file(SHA256 "${WORK}/parts.png" parts)
  file(SHA256 "${WORK}/parts.pfm" partsDepth)
  if(NOT parts STREQUAL onDemand OR NOT partsDepth STREQUAL onDemandDepth)
    message(SEND_ERROR "render --ray-draw-part: the image differs from one drawn without parts")
  endif()
  # The CPU backend renders the same scan without the GPU's passes and says so.
  run(0 "render cpu backend" render sphere:40 -o "${WORK}/cpu.png" --size 48x40 --iso 9
      --partition freudenthal --backend cpu --stats --depth "${WORK}/cpu.pfm")
  expect_match("render cpu backend" "backend: cpu" "${OUT}")
  expect_match("render cpu backend" "CPU backend" "${ERR}")
  if(NOT EXISTS "${WORK}/cpu.png" OR NOT EXISTS "${WORK}/cpu.pfm")
    message(SEND_ERROR "render --backend cpu: no PNG or depth file")
  endif()
  file(SIZE "${WORK}/cpu.pfm" cpuDepthSize)
  file(SIZE "${WORK}/parts.pfm" glDepthSize)
  if(NOT cpuDepthSize EQUAL glDepthSize)
    message(SEND_ERROR "render --backend cpu: a depth file of ${cpuDepthSize} bytes, not ${glDepthSize}")
  endif()
  run(2 "render bad backend" render sphere:12 -o "${WORK}/x.png" --backend vulkan)
  run(1 "render on-demand btv other iso" render "${WORK}/od.btv" -o "${WORK}/x.png" --iso 15
      --backend gl)
  expect_match("render on-demand other iso" "not one the upload holds" "${ERR}")
  # The CPU backend refuses it too: the bricks of that isovalue were never converted.
  run(1 "render on-demand btv other iso cpu" render "${WORK}/od.btv" -o "${WORK}/x.png"
      --iso 15 --backend cpu)
  expect_match("render on-demand other iso cpu" "not one the volume's converted bricks cover"
               "${ERR}")
  # An isovalue change on the CPU backend converts the bricks the new value adds and draws it:
  # the same depths as a render at that value from the start.
  run(0 "render then iso" render sphere:40 -o "${WORK}/then.png" --size 48x40 --iso 9 --iso 12
      --partition freudenthal --backend cpu --stats --then-iso 0:18 --depth "${WORK}/then.pfm")
  expect_match("render then iso" "isovalue change: [0-9.]+ ms [(][1-9][0-9]* bricks added" "${OUT}")
  run(0 "render at the new iso" render sphere:40 -o "${WORK}/direct.png" --size 48x40 --iso 18
      --iso 12 --partition freudenthal --backend cpu --depth "${WORK}/direct.pfm")
  file(SHA256 "${WORK}/then.pfm" thenDepth)
  file(SHA256 "${WORK}/direct.pfm" directDepth)
  if(NOT thenDepth STREQUAL directDepth)
    message(SEND_ERROR "render --then-iso: the depths differ from a render at the new isovalue")
  endif()
  run(2 "render then iso on gl" render sphere:12 -o "${WORK}/x.png" --backend gl --then-iso 0:3)
  # The default backend is auto: the CPU ray caster where the GL context is a software
  # renderer (the GL backend's line names it), the GPU's passes otherwise; --stats says which drew.
  run(0 "render auto" render sphere:40 -o "${WORK}/auto.png" --size 48x40 --iso 9 --stats)
  if(probed MATCHES "llvmpipe|softpipe|swrast|Software")
    expect_match("render auto on software GL" "backend: cpu" "${OUT}")
  else()
    expect_match("render auto on a GPU" "backend: gl" "${OUT}")
  endif()
  # One planner: a partition not named gives way to one that fits (the plan says why), a named
  # one is kept or refused with the numbers.
  expect_match("render auto plans" "btvol: plan: .*sphere:40.*converting bspline" "${ERR}")
  run(2 "render scan bad filter" render sphere:12 -o "${WORK}/x.png" --filter cubic)
  run(1 "render scan missing" render "${WORK}/no-such-scan.nrrd" -o "${WORK}/x.png")
  expect_match("render scan missing" "no-such-scan.nrrd" "${ERR}")
endif()

# DICOM from ../shared/data when it is there: scan blocks, info letters, convert keeps LPS.
set(shared "${SOURCE}/../shared/data")
if(EXISTS "${shared}/mr-head-t1-sag-HFP-dcmqa")
  run(0 "scan dicom" scan "${shared}/mr-head-t1-sag-HFP-dcmqa")
  expect_match("scan block" "series 1 of 1" "${OUT}")
  expect_match("scan modality" "modality: +MR" "${OUT}")
  expect_match("scan slices" "slices: +35" "${OUT}")
  expect_match("scan dims" "dims: +256 x 256 x 35" "${OUT}")
  expect_match("scan spacing" "spacing: +1.01562 x 1.01562 x 4.8 mm" "${OUT}")
  expect_match("scan position" "position: +HFP" "${OUT}")
  run(0 "info dicom" info "${shared}/mr-head-t1-sag-HFP-dcmqa")
  expect_match("info letters" "orientation: +x: A→P  y: S→I  z: L→R" "${OUT}")
  expect_match("info range" "values: +0 [.][.] 1839\n" "${OUT}")
  run(0 "convert dicom" convert "${shared}/mr-head-t1-sag-HFP-dcmqa" --series 1
      -o "${WORK}/hfp.btv" --partition freudenthal --fp16)
  run(0 "info converted" info "${WORK}/hfp.btv")
  expect_match("converted letters" "orientation: +x: A→P  y: S→I  z: L→R" "${OUT}")
  expect_match("converted modality" "modality: +MR" "${OUT}")
  run(1 "convert missing series" convert "${shared}/mr-head-t1-sag-HFP-dcmqa" --series 2
      -o "${WORK}/x.btv")
  expect_match("missing series" "no series '2'" "${ERR}")
  run(0 "info tilt warns" info "${shared}/ct-head-ge-tilt-dcmqa")
  expect_match("tilt warning" "warning: +gantry tilt of 18.5" "${OUT}")
  run(1 "info j2k" info "${shared}/mr-transfer-syntaxes-dcmqa/9.dcm")
else()
  message(STATUS "../shared/data not available: skipping the DICOM command-line checks")
endif()

# Clipping: the surfaces end at the planes, in both backends; bad planes exit 2.
run(0 "render unclipped" render sphere:40 -o "${WORK}/unclipped.png" --size 48x48 --iso 12)
run(0 "render clip plane" render sphere:40 -o "${WORK}/clipped.png" --size 48x48 --iso 12
    --clip-plane 0 -1 0 -20 --clip-box 0 40 0 40 0 30)
file(SHA256 "${WORK}/unclipped.png" unclipped)
file(SHA256 "${WORK}/clipped.png" clipped)
if(unclipped STREQUAL clipped)
  message(SEND_ERROR "render --clip-plane: the image did not change")
  math(EXPR failures "${failures} + 1")
endif()
run(0 "render clip plane gl" render sphere:40 -o "${WORK}/clipped-gl.png" --size 48x48 --iso 12
    --clip-plane 0 -1 0 -20 --backend gl)
# --caps: the cut's faces show the scan's values (sphere:40 holds distances: its solid is the
# outside of the sphere, which the plane opens), under the window asked for; a .btv has no scan.
run(0 "render caps" render sphere:40 -o "${WORK}/capped.png" --size 48x48 --iso 12
    --clip-plane 0 -1 0 -20 --clip-box 0 40 0 40 0 30 --caps --cap-window 40/20)
file(SHA256 "${WORK}/capped.png" capped)
if(capped STREQUAL clipped)
  message(SEND_ERROR "render --caps: the image did not change")
endif()
run(2 "render caps bad window" render sphere:40 -o "${WORK}/x.png" --clip-plane 0 -1 0 -20
    --caps --cap-window wide)
expect_match("render caps bad window says so" "--cap-window" "${ERR}")
run(2 "render caps btv" render "${WORK}/sphere.btv" -o "${WORK}/x.png" --clip-plane 0 -1 0 -20
    --caps)
expect_match("render caps btv says so" "does not hold" "${ERR}")
run(2 "render clip plane zero" render sphere:40 -o "${WORK}/x.png" --clip-plane 0 0 0 1)
expect_match("render clip plane zero says so" "the normal is zero" "${ERR}")
run(2 "render clip box empty" render sphere:40 -o "${WORK}/x.png" --clip-box 0 40 5 5 0 30)
expect_match("render clip box empty says so" "the box is empty along axis y" "${ERR}")

# btvol slice: the plane in patient orientation, its letters, the window, and contours whose
# every point is on the exact surface (sphere:24 holds distances: the 7 mm sphere).
run(0 "slice sphere" slice sphere:24 --axis coronal --index 11 -o "${WORK}/slice.png" --iso 7
    --iso 4:red --stats)
expect_match("slice names the plane" "slice: +coronal 11 of 24" "${OUT}")
expect_match("slice letters" "letters: +left R, right L, top S, bottom I \\(known\\)" "${OUT}")
expect_match("slice window from the histogram" "window: .*\\(histogram\\)" "${OUT}")
expect_match("slice contour" "contour: +7: [1-9][0-9]+ segments, max \\|f - iso\\| / \\|grad\\| [0-9.e-]+ voxel" "${OUT}")
if(NOT OUT MATCHES "7: [0-9]+ segments, max [^\n]* ([0-9.]+e-0[5-9]|[0-9.]+e-[1-9][0-9]|0) voxel")
  message(SEND_ERROR "slice: the contour's points are not on the surface to 1e-5 voxel:\n${OUT}")
  math(EXPR failures "${failures} + 1")
endif()
if(NOT EXISTS "${WORK}/slice.png")
  message(SEND_ERROR "slice: no PNG written")
  math(EXPR failures "${failures} + 1")
endif()
run(0 "slice shows the filter" slice sphere:24 --axis sagittal -o "${WORK}/slice-bt.png"
    --show filter --window 20/10 --stats)
expect_match("slice sagittal letters" "letters: +left A, right P, top S, bottom I" "${OUT}")
expect_match("slice given window" "window: +20/10" "${OUT}")
expect_match("slice shows the filter" "shows: +filter bspline:face-centered:c0" "${OUT}")
run(2 "slice index beyond" slice sphere:24 --index 24 -o "${WORK}/x.png")
expect_match("slice index beyond says so" "beyond the 24 axial slices of sphere:24" "${ERR}")
run(2 "slice bad window" slice sphere:24 -o "${WORK}/x.png" --window wide)
expect_match("slice bad window names it" "window 'wide' is not WIDTH/LEVEL" "${ERR}")
run(2 "slice bad axis" slice sphere:24 -o "${WORK}/x.png" --axis oblique)
# A NRRD whose space is not anatomical ("3D-left-handed"): its letters are a guess, and the warning names the file.
run(0 "slice assumed orientation" slice "${SOURCE}/tests/data/vtk-headsq/quarter.nhdr"
    -o "${WORK}/assumed.png" --stats)
expect_match("slice letters assumed" "letters: .*\\(assumed\\)" "${OUT}")
expect_match("slice warns of the guess" "warning: .*quarter.nhdr gives no patient orientation" "${ERR}")
# --orientation flips such a scan's axes: its coronal slice turns upside down.
run(0 "slice coronal as read" slice "${SOURCE}/tests/data/vtk-headsq/quarter.nhdr" --axis coronal
    -o "${WORK}/as-read.png")
run(0 "slice coronal flipped" slice "${SOURCE}/tests/data/vtk-headsq/quarter.nhdr" --axis coronal
    --orientation LPI -o "${WORK}/flipped.png")
file(SHA256 "${WORK}/as-read.png" asRead)
file(SHA256 "${WORK}/flipped.png" flipped)
if(asRead STREQUAL flipped)
  message(SEND_ERROR "slice --orientation LPI: the coronal slice did not change")
  math(EXPR failures "${failures} + 1")
endif()
run(2 "slice bad orientation" slice sphere:24 -o "${WORK}/x.png" --orientation LPL)
expect_match("slice bad orientation says so" "orientation 'LPL' is not three letters" "${ERR}")

# pacs: a node that is not AET@HOST:PORT is a bad argument (2); nothing listening is a failure
# (1) that says so. (The exchanges with a real server are tests/net.)
run(2 "pacs bad node" pacs echo ORTHANC-localhost)
expect_match("pacs bad node says how" "write it as AET@HOST:PORT" "${ERR}")
run(2 "pacs bad port" pacs find ORTHANC@localhost:99999)
expect_match("pacs bad port says so" "port must be a number from 1 to 65535" "${ERR}")
run(2 "pacs bad date" pacs find ORTHANC@127.0.0.1:9 --date 2024)
expect_match("pacs bad date says so" "--date takes YYYYMMDD-YYYYMMDD" "${ERR}")
run(1 "pacs nothing listening" pacs echo ORTHANC@127.0.0.1:9 --timeout 5)
expect_match("pacs nothing listening says so" "nothing listens at 127.0.0.1:9" "${ERR}")
run(2 "pacs store missing file" pacs store ORTHANC@127.0.0.1:9 "${WORK}/no-such.dcm")
expect_match("pacs store missing file names it" "no-such.dcm does not exist" "${ERR}")

if(failures GREATER 0)
  message(FATAL_ERROR "${failures} btvol contract checks failed")
endif()
message(STATUS "all btvol contract checks passed")

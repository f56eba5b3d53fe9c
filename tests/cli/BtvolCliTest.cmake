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
foreach(sub "" filters fit convert info probe)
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

if(failures GREATER 0)
  message(FATAL_ERROR "${failures} btvol contract checks failed")
endif()
message(STATUS "all btvol contract checks passed")

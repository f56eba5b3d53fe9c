# libFuzzer targets (clang only): configure with -DBTV_BUILD_FUZZERS=ON and CXX=clang++.
# scripts/fuzz.sh builds them and runs each for a bounded time on a seed corpus of real files.
foreach(target dicom headers)
  if(target STREQUAL "dicom")
    set(src FuzzDicom.cpp)
  else()
    set(src FuzzHeaders.cpp)
  endif()
  add_executable(btv_fuzz_${target} ${src})
  target_link_libraries(btv_fuzz_${target} PRIVATE btv_io)
  target_compile_options(btv_fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(btv_fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()

cmake_minimum_required(VERSION 3.25)
project(BTView
  VERSION 0.1.0
  DESCRIPTION "High-quality isosurface workstation for CT and MR volumes (Bezier-tetrahedron volumes)"
  HOMEPAGE_URL "https://btview.example.org"
  LANGUAGES CXX ASM)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BTV_BUILD_TESTS "Build the unit tests" ON)
option(BTV_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(BTV_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

if(BTV_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(ZLIB REQUIRED)
find_package(CLI11 REQUIRED)

add_subdirectory(engine)
add_subdirectory(app)

if(BTV_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(BTV_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

message(STATUS "")
message(STATUS "BTView ${PROJECT_VERSION} configuration")
message(STATUS "  build type        : ${CMAKE_BUILD_TYPE}")
message(STATUS "  tests             : ${BTV_BUILD_TESTS}")
message(STATUS "  benchmarks        : ${BTV_BUILD_BENCHMARKS}")
message(STATUS "  sanitizers        : ${BTV_SANITIZE}")
message(STATUS "  Eigen             : ${Eigen3_VERSION}")
message(STATUS "  OpenMP            : ${OpenMP_CXX_VERSION}")
message(STATUS "")

include(GoogleTest)

# Unit tests: engine mathematics and I/O, no GL context (label "unit"; tests that read
# ../shared/data also carry "data" and skip when it is absent).
add_executable(btv_unit_tests
  unit/PartitionTest.cpp
  unit/BezierTetTest.cpp
  unit/BTVolumeTest.cpp
  unit/C1Test.cpp
  unit/FitTest.cpp
  unit/ConvolveTest.cpp
  unit/BtvFileTest.cpp
  unit/FilterLibraryTest.cpp
  unit/RawReaderTest.cpp
  unit/NrrdReaderTest.cpp
  unit/MetaImageReaderTest.cpp
  unit/NiftiReaderTest.cpp
  unit/SlcReaderTest.cpp
  unit/SyntheticTest.cpp
  unit/DicomTest.cpp
  unit/ImportSharedDataTest.cpp
  unit/ThirdPartyDicomTest.cpp
  unit/BricksTest.cpp
  unit/PipelineTest.cpp
  unit/PlannerTest.cpp
  unit/RegionTest.cpp
  unit/CpuRayCastTest.cpp
  unit/SliceTest.cpp
  unit/SecondaryCaptureTest.cpp
)
target_link_libraries(btv_unit_tests PRIVATE btv_scene btv_cpu GTest::gtest_main
  DCMTK::dcmdata DCMTK::dcmjpeg DCMTK::dcmjpls)
target_compile_definitions(btv_unit_tests PRIVATE BTV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BTV_BINARY_DIR="${PROJECT_BINARY_DIR}")
# Tests with SharedData in their name read ../shared/data (and skip when it is absent): label
# "data". ThirdParty* tests read the pydicom test files that the fixture below fetches: label
# "thirdparty".
gtest_discover_tests(btv_unit_tests
  TEST_FILTER "-*SharedData*:ThirdParty*"
  PROPERTIES LABELS unit
  DISCOVERY_TIMEOUT 60)
gtest_discover_tests(btv_unit_tests
  TEST_FILTER "*SharedData*"
  PROPERTIES LABELS data
  DISCOVERY_TIMEOUT 60)
add_test(NAME fetch_pydicom_files
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/thirdparty/fetch-pydicom.sh
          ${PROJECT_BINARY_DIR}/thirdparty/pydicom)
set_tests_properties(fetch_pydicom_files PROPERTIES LABELS thirdparty FIXTURES_SETUP pydicom)
gtest_discover_tests(btv_unit_tests
  TEST_FILTER "ThirdParty*"
  PROPERTIES LABELS thirdparty FIXTURES_REQUIRED pydicom
  DISCOVERY_TIMEOUT 60)

# DICOM networking against a real Orthanc that the tests start on loopback (label "net"): one
# process, so that the server starts once for the suite.
add_executable(btv_net_tests net/PacsTest.cpp)
target_link_libraries(btv_net_tests PRIVATE btv_net btv_io GTest::gtest_main)
target_compile_definitions(btv_net_tests PRIVATE BTV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BTV_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_test(NAME pacs COMMAND btv_net_tests)
# pydicom's dicomdirtests tree (2 patients, 6 studies, 13 series) is a multi-patient test set.
set_tests_properties(pacs PROPERTIES LABELS net TIMEOUT 900 FIXTURES_REQUIRED pydicom)

# Command-line contract tests for btvol (label "cli").
add_test(NAME btvol_cli
  COMMAND ${CMAKE_COMMAND} -DBTVOL=$<TARGET_FILE:btvol> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli
          -DSOURCE=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/BtvolCliTest.cmake)
set_tests_properties(btvol_cli PROPERTIES LABELS cli)

# Renderer tests against CPU references (label "gl"; headless EGL, Mesa llvmpipe in CI).
if(BTV_HAVE_GL)
  add_executable(btv_gl_tests gl/CameraTest.cpp gl/RendererTest.cpp gl/RendererMatrixTest.cpp
    gl/PassTest.cpp gl/PruningTest.cpp gl/ResidencyTest.cpp gl/OnDemandTest.cpp gl/StreamTest.cpp gl/ViewStateTest.cpp gl/CompositorTest.cpp
    gl/ImageBaselineTest.cpp gl/ImageCompare.cpp)
  find_package(PNG REQUIRED)
  target_link_libraries(btv_gl_tests PRIVATE btv_view btv_render btv_scene btv_filters GTest::gtest_main PNG::PNG)
  target_compile_definitions(btv_gl_tests PRIVATE BTV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BTV_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(btv_gl_tests PROPERTIES LABELS gl DISCOVERY_TIMEOUT 60)
endif()

# The Debian package: build, lintian, unpack, run the installed programs (label "package").
add_test(NAME package COMMAND ${PROJECT_SOURCE_DIR}/packaging/test-package.sh ${PROJECT_BINARY_DIR})
set_tests_properties(package PROPERTIES LABELS package TIMEOUT 900 RUN_SERIAL ON)
# The workstation's QtTests (label "app"): they drive the real window under Xvfb.
if(TARGET btview_lib)
  add_subdirectory(app)
endif()

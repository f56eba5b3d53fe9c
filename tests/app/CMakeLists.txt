# QtTests of the btview workstation (label "app"). One executable; its first argument names the
# test class, so that each class is one ctest entry. Window tests run under Xvfb (xvfb-run) on
# the xcb platform, with Mesa's llvmpipe behind GLX; they skip (exit code 77) when neither
# xvfb-run nor a display is available.
set(CMAKE_AUTOMOC ON)
add_executable(btv_app_tests
  AppTestMain.cpp
  CommandLineTest.cpp
  ModelSliceTest.cpp
  ModelTest.cpp
  MainWindowBatchTest.cpp
  MainWindowSessionTest.cpp
  MainWindowSlicesTest.cpp
  MainWindowStreamTest.cpp
  MainWindowTest.cpp
  MainWindowViewsTest.cpp
  WorkstationModelTest.cpp
)
target_link_libraries(btv_app_tests PRIVATE btview_lib Qt6::Test
  DCMTK::dcmdata DCMTK::dcmjpeg DCMTK::dcmjpls)
# The synthetic DICOM writer of the import tests.
target_include_directories(btv_app_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit)
target_compile_definitions(btv_app_tests PRIVATE BTV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BTVIEW_EXE="$<TARGET_FILE:btview>" BTVOL_EXE="$<TARGET_FILE:btvol>")
add_dependencies(btv_app_tests btview btvol)

set(_xvfb ${CMAKE_CURRENT_SOURCE_DIR}/run-under-xvfb.sh)
set(_launch)
if(BTV_SANITIZE_THREAD)
  set(_launch sh ${CMAKE_CURRENT_SOURCE_DIR}/run-tsan.sh)
endif()
add_test(NAME app_CommandLine COMMAND ${_launch} $<TARGET_FILE:btv_app_tests> CommandLineTest)
add_test(NAME app_Model COMMAND ${_launch} $<TARGET_FILE:btv_app_tests> ModelTest)
add_test(NAME app_WorkstationModel
  COMMAND ${_launch} $<TARGET_FILE:btv_app_tests> WorkstationModelTest)
add_test(NAME app_MainWindow
  COMMAND ${_launch} sh ${_xvfb} $<TARGET_FILE:btv_app_tests> MainWindowTest)
set_tests_properties(app_CommandLine app_Model app_WorkstationModel PROPERTIES LABELS app
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
set_tests_properties(app_MainWindow PROPERTIES LABELS app SKIP_RETURN_CODE 77 TIMEOUT 900
  ENVIRONMENT "QT_QPA_PLATFORM=xcb")

# Under ThreadSanitizer (preset "tsan"): Qt, Mesa, VTK and DCMTK are not instrumented, so what
# they do inside themselves is ignored (ignore_noninstrumented_modules) and our hand-overs are
# made visible (Threads.h). OpenMP loops run on one thread: libgomp is not instrumented either,
# and its barriers would read as races; the threads checked are the GUI's, the render workers'
# and the pool's. Any report fails the test (exit code 66). QProcess forks to start btview.
# run-tsan.sh turns address-space randomisation off where it can (see there).
if(BTV_SANITIZE_THREAD)
  set_property(TEST app_CommandLine app_Model app_WorkstationModel app_MainWindow APPEND PROPERTY ENVIRONMENT
    "TSAN_OPTIONS=ignore_noninstrumented_modules=1 second_deadlock_stack=1 die_after_fork=0 exitcode=66"
    "OMP_NUM_THREADS=1")
  set_tests_properties(app_MainWindow PROPERTIES TIMEOUT 2400)
endif()

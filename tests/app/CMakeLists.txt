# QtTests of the btview workstation (label "app"). One executable; its first argument names the
# test class, so that each class is one ctest entry. Window tests run under Xvfb (xvfb-run) on
# the xcb platform, with Mesa's llvmpipe behind GLX; they skip (exit code 77) when neither
# xvfb-run nor a display is available.
set(CMAKE_AUTOMOC ON)
add_executable(btv_app_tests
  AppTestMain.cpp
  CommandLineTest.cpp
  ModelTest.cpp
  MainWindowTest.cpp
)
target_link_libraries(btv_app_tests PRIVATE btview_lib Qt6::Test
  DCMTK::dcmdata DCMTK::dcmjpeg DCMTK::dcmjpls)
# The synthetic DICOM writer of the import tests.
target_include_directories(btv_app_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit)
target_compile_definitions(btv_app_tests PRIVATE BTV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BTVIEW_EXE="$<TARGET_FILE:btview>")
add_dependencies(btv_app_tests btview)

set(_xvfb ${CMAKE_CURRENT_SOURCE_DIR}/run-under-xvfb.sh)
add_test(NAME app_CommandLine COMMAND btv_app_tests CommandLineTest)
add_test(NAME app_Model COMMAND btv_app_tests ModelTest)
add_test(NAME app_MainWindow COMMAND sh ${_xvfb} $<TARGET_FILE:btv_app_tests> MainWindowTest)
set_tests_properties(app_CommandLine app_Model PROPERTIES LABELS app
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
set_tests_properties(app_MainWindow PROPERTIES LABELS app SKIP_RETURN_CODE 77 TIMEOUT 900
  ENVIRONMENT "QT_QPA_PLATFORM=xcb")

# btview_lib: the workstation's classes, in a library so that the QtTests drive the same code as
# the executable. main.cpp stays a thin front end.
set(CMAKE_AUTOMOC ON)

add_library(btview_lib STATIC
  AboutDialog.cpp
  BatchMode.cpp
  CommandLine.cpp
  Compositor.cpp
  ControlPanel.cpp
  Converter.cpp
  FilterChoice.cpp
  FilterPlan.cpp
  HistogramWidget.cpp
  MainWindow.cpp
  MainWindowActions.cpp
  MainWindowConversion.cpp
  MainWindowRegion.cpp
  MarchingCubes.cpp
  MeshExport.cpp
  RawDialog.cpp
  RegionDialog.cpp
  RenderWorker.cpp
  SampleScan.cpp
  SceneRender.cpp
  Session.cpp
  ScreenshotDialog.cpp
  SeriesDialog.cpp
  SurfacePresets.cpp
  Threads.cpp
  ViewWidget.cpp
)
target_include_directories(btview_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(btview_lib PUBLIC btv_view btv_render btv_scene btv_mesh
  Qt6::Widgets
  Qt6::OpenGL
  Qt6::OpenGLWidgets
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::IOGeometry VTK::IOPLY)
target_compile_definitions(btview_lib PUBLIC BTV_VERSION="${PROJECT_VERSION}"
  PRIVATE DCMTK_VERSION_TEXT="${DCMTK_VERSION}" VTK_VERSION_TEXT="${VTK_VERSION}")
target_compile_options(btview_lib PRIVATE -Wall -Wextra)

# The bundled sample scan (VTK's quarter-resolution head, 94 small files), so that an installed
# btview opens it without the source tree.
set(_sample_dir ${PROJECT_SOURCE_DIR}/tests/data/vtk-headsq)
set(_sample_files ${_sample_dir}/quarter-lps.nhdr)
foreach(i RANGE 1 93)
  list(APPEND _sample_files ${_sample_dir}/quarter.${i})
endforeach()
qt_add_resources(btview_lib btview_sample PREFIX /sample BASE ${_sample_dir}
  FILES ${_sample_files})

# The user guide, compiled in for Help > User Guide.
qt_add_resources(btview_lib btview_docs PREFIX /docs BASE ${PROJECT_SOURCE_DIR}/docs
  FILES ${PROJECT_SOURCE_DIR}/docs/user-guide.md)

# Translations, compiled in (":/i18n/btview_de.qm" and ":/i18n/btview_fr.qm").
qt_add_translations(btview_lib
  TS_FILES ${PROJECT_SOURCE_DIR}/i18n/btview_de.ts ${PROJECT_SOURCE_DIR}/i18n/btview_fr.ts
  RESOURCE_PREFIX /i18n
  LUPDATE_OPTIONS -no-obsolete)

add_executable(btview main.cpp)
target_link_libraries(btview PRIVATE btview_lib)
target_compile_options(btview PRIVATE -Wall -Wextra)
install(TARGETS btview RUNTIME DESTINATION bin)

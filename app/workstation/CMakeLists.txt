# btv_workstation: the workstation's model, threads and batch mode, with no widget. It links Qt's
# Core and Gui (QImage, QPainter, QOpenGLContext for the render thread) but not Qt Widgets, so
# nothing here can depend on a window: the widgets in app/btview show and edit what it holds.
set(CMAKE_AUTOMOC ON)

add_library(btv_workstation STATIC
  BatchMode.cpp
  CommandLine.cpp
  Compositor.cpp
  Converter.cpp
  FilterChoice.cpp
  FilterPlan.cpp
  FramePacing.cpp
  Layout.cpp
  PacsLink.cpp
  MarchingCubes.cpp
  Measurement.cpp
  MeshExport.cpp
  RenderEngine.cpp
  RenderWorker.cpp
  SampleScan.cpp
  SceneOverlay.cpp
  SceneRender.cpp
  Session.cpp
  SessionFile.cpp
  SliceRender.cpp
  WorkstationModel.cpp
  SurfacePresets.cpp
  Threads.cpp
)
target_include_directories(btv_workstation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(btv_workstation PUBLIC btv_view btv_render btv_scene btv_mesh btv_net
  Qt6::Core
  Qt6::Gui
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::IOGeometry VTK::IOPLY)
target_compile_definitions(btv_workstation PUBLIC BTV_VERSION="${PROJECT_VERSION}")
target_compile_options(btv_workstation PRIVATE -Wall -Wextra)

# The bundled sample scan (VTK's quarter-resolution head, 94 small files), so that an installed
# btview opens it without the source tree (SampleScan).
set(_sample_dir ${PROJECT_SOURCE_DIR}/tests/data/vtk-headsq)
set(_sample_files ${_sample_dir}/quarter-lps.nhdr)
foreach(i RANGE 1 93)
  list(APPEND _sample_files ${_sample_dir}/quarter.${i})
endforeach()
qt_add_resources(btv_workstation btview_sample PREFIX /sample BASE ${_sample_dir}
  FILES ${_sample_files})

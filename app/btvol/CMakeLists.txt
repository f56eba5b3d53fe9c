add_executable(btvol
  main.cpp
  Common.cpp
  CmdFilters.cpp
  CmdFit.cpp
  CmdConvert.cpp
  CmdInfo.cpp
  CmdProbe.cpp
  CmdScan.cpp
  CmdSlice.cpp
  CmdPacs.cpp
  Png.cpp
)
find_package(PNG REQUIRED)
target_link_libraries(btvol PRIVATE btv_scene btv_net CLI11::CLI11 PNG::PNG)
if(BTV_HAVE_GL)
  target_sources(btvol PRIVATE CmdRender.cpp CmdBench.cpp)
  target_link_libraries(btvol PRIVATE btv_view btv_render)
  target_compile_definitions(btvol PRIVATE BTV_HAVE_GL=1)
  # The VTK baselines of the renderer benchmark (marching cubes, mesh rendering); VTK is found
  # in the top-level CMakeLists.txt.
  if(VTK_FOUND)
    target_sources(btvol PRIVATE CmdBenchVtk.cpp)
    target_link_libraries(btvol PRIVATE btv_mesh ${VTK_LIBRARIES})
    target_compile_definitions(btvol PRIVATE BTV_HAVE_VTK=1)
    vtk_module_autoinit(TARGETS btvol MODULES ${VTK_LIBRARIES})
  endif()
endif()
target_compile_definitions(btvol PRIVATE BTV_VERSION="${PROJECT_VERSION}")
target_compile_options(btvol PRIVATE -Wall -Wextra)
install(TARGETS btvol RUNTIME DESTINATION bin)

add_subdirectory(btvol)

# The Qt workstation needs the renderer (libepoxy), Qt 6 and VTK (mesh export).
if(BTV_HAVE_GL)
  find_package(Qt6 6.4 COMPONENTS Widgets OpenGLWidgets Concurrent LinguistTools Test)
  find_package(VTK COMPONENTS CommonCore CommonDataModel FiltersCore IOGeometry IOPLY)
  if(Qt6_FOUND AND VTK_FOUND)
    add_subdirectory(btview)
    set(BTV_HAVE_BTVIEW ON PARENT_SCOPE)
  else()
    message(STATUS "btview: Qt 6 or VTK not found, the workstation is not built")
  endif()
endif()

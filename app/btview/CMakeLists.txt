# btview_lib: the workstation's widgets (the window, its views, panels and dialogs), in a library
# so that the QtTests drive the same code as the executable. What they show and edit, with no
# widget, is btv_workstation (app/workstation). main.cpp stays a thin front end.
set(CMAKE_AUTOMOC ON)

add_library(btview_lib STATIC
  AboutDialog.cpp
  ControlPanel.cpp
  HistogramWidget.cpp
  MainWindow.cpp
  MainWindowActions.cpp
  MainWindowConversion.cpp
  MainWindowCursor.cpp
  MainWindowMessages.cpp
  MainWindowPacs.cpp
  MainWindowRegion.cpp
  MainWindowSession.cpp
  RawDialog.cpp
  RegionDialog.cpp
  ScreenshotDialog.cpp
  PacsDialog.cpp
  SeriesDialog.cpp
  ClipDialog.cpp
  SliceWidget.cpp
  ViewWidget.cpp
)
target_include_directories(btview_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(btview_lib PUBLIC btv_workstation
  Qt6::Widgets
  Qt6::OpenGL
  Qt6::OpenGLWidgets)
target_compile_definitions(btview_lib PRIVATE DCMTK_VERSION_TEXT="${DCMTK_VERSION}" VTK_VERSION_TEXT="${VTK_VERSION}")
target_compile_options(btview_lib PRIVATE -Wall -Wextra)

# The user guide, compiled in for Help > User Guide.
qt_add_resources(btview_lib btview_docs PREFIX /docs BASE ${PROJECT_SOURCE_DIR}/docs
  FILES ${PROJECT_SOURCE_DIR}/docs/user-guide.md)

# Translations, compiled in (":/i18n/btview_de.qm" and ":/i18n/btview_fr.qm").
# lupdate reads the strings of both libraries: the widgets' and btv_workstation's.
get_target_property(_own_sources btview_lib SOURCES)
get_target_property(_workstation_sources btv_workstation SOURCES)
get_target_property(_workstation_dir btv_workstation SOURCE_DIR)
list(FILTER _workstation_sources INCLUDE REGEX "\\.(cpp|h)$")
list(TRANSFORM _workstation_sources PREPEND ${_workstation_dir}/)
list(FILTER _own_sources INCLUDE REGEX "\\.(cpp|h)$")
qt_add_translations(btview_lib
  SOURCES ${_own_sources} ${_workstation_sources}
  INCLUDE_DIRECTORIES ${CMAKE_CURRENT_SOURCE_DIR} ${_workstation_dir}
  TS_FILES ${PROJECT_SOURCE_DIR}/i18n/btview_de.ts ${PROJECT_SOURCE_DIR}/i18n/btview_fr.ts
  RESOURCE_PREFIX /i18n
  LUPDATE_OPTIONS -no-obsolete)

add_executable(btview main.cpp)
target_link_libraries(btview PRIVATE btview_lib)
target_compile_options(btview PRIVATE -Wall -Wextra)
install(TARGETS btview RUNTIME DESTINATION bin)

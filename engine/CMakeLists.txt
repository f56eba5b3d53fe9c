# btv_core: the BT volume mathematics. Depends on Eigen and the standard library only
# (OpenMP for parallel loops).
add_library(btv_core STATIC
  core/Partition.cpp
  core/BezierTet.cpp
  core/BTVolume.cpp
  core/ScalarVolume.cpp
  core/C1Conditions.cpp
  core/Kernels.cpp
  core/Fit.cpp
  core/Convolve.cpp
  core/Orientation.cpp
  core/Bricks.cpp
  core/Region.cpp
)
target_include_directories(btv_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(btv_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)

# btv_io: file formats (.btv, raw, NRRD).
add_library(btv_io STATIC
  io/BtvFile.cpp
  io/RawReader.cpp
  io/NrrdReader.cpp
  io/NrrdHeader.cpp
  io/MetaImageReader.cpp
  io/NiftiReader.cpp
  io/SlcReader.cpp
  io/Synthetic.cpp
  io/ByteSource.cpp
  io/ReaderSupport.cpp
  io/LoadScan.cpp
  io/Dicom.cpp
  io/DicomGeometry.cpp
  io/DicomPixels.cpp
  io/DicomVolumes.cpp
  io/SecondaryCapture.cpp
)
target_link_libraries(btv_io PUBLIC btv_core ZLIB::ZLIB
  PRIVATE DCMTK::dcmdata DCMTK::dcmjpeg DCMTK::dcmjpls)

# btv_net: DICOM networking with a PACS (echo, find, get, store); DCMTK's dcmnet is private to
# it.
add_library(btv_net STATIC net/Pacs.cpp net/PacsFolders.cpp net/PacsLog.cpp)
target_include_directories(btv_net PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(btv_net PUBLIC btv_core PRIVATE DCMTK::dcmnet DCMTK::dcmdata DCMTK::oflog)
target_compile_options(btv_net PRIVATE -Wall -Wextra -Wpedantic)
set_target_properties(btv_net PROPERTIES POSITION_INDEPENDENT_CODE ON)

# btv_filters: the prefit filter library, embedded from resources/filters/*.btv.
file(GLOB BTV_FILTER_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/resources/filters/*.btv)
list(SORT BTV_FILTER_FILES)
list(LENGTH BTV_FILTER_FILES BTV_FILTER_COUNT)
set(BTV_EMBED_CPP ${CMAKE_CURRENT_BINARY_DIR}/EmbeddedFiltersData.cpp)
string(REPLACE ";" "|" _btv_files_arg "${BTV_FILTER_FILES}")
add_custom_command(
  OUTPUT ${BTV_EMBED_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${BTV_EMBED_CPP} "-DFILES=${_btv_files_arg}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/filters/EmbedFilters.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/filters/EmbedFilters.cmake
  COMMENT "Embedding ${BTV_FILTER_COUNT} prefit filters"
  VERBATIM)
set_source_files_properties(${BTV_EMBED_CPP} PROPERTIES OBJECT_DEPENDS "${BTV_FILTER_FILES}")
add_library(btv_filters STATIC filters/FilterLibrary.cpp ${BTV_EMBED_CPP})
target_link_libraries(btv_filters PUBLIC btv_io)
set(BTV_FILTER_COUNT ${BTV_FILTER_COUNT} PARENT_SCOPE)

# btv_scene: what is shown, below both programs. Qt-free. Pipeline: scan -> BT volume.
add_library(btv_scene STATIC scene/Pipeline.cpp scene/Planner.cpp scene/IsoSpec.cpp
  scene/ScanStats.cpp scene/BrickStream.cpp scene/Slice.cpp
  scene/VolumeCache.cpp)
target_link_libraries(btv_scene PUBLIC btv_filters)

# btv_mesh: the scan in VTK and VTK's flying edges (the marching-cubes reference, mesh export,
# the VTK benchmark baselines).
if(VTK_FOUND)
  add_library(btv_mesh STATIC mesh/VtkSurface.cpp)
  target_link_libraries(btv_mesh PUBLIC btv_core VTK::CommonCore VTK::CommonDataModel
                        VTK::FiltersCore)
  target_compile_options(btv_mesh PRIVATE -Wall -Wextra)
  set_target_properties(btv_mesh PROPERTIES POSITION_INDEPENDENT_CODE ON)
endif()

foreach(t btv_core btv_io btv_filters btv_scene)
  target_compile_options(${t} PRIVATE -Wall -Wextra -Wpedantic)
  set_target_properties(${t} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endforeach()

# btv_cpu: what needs no GL: the camera and its view matrices, and the CPU ray caster of BT
# volumes (render/CpuRayCaster), the backend where there is no GPU.
add_library(btv_cpu STATIC render/Camera.cpp render/Caps.cpp render/CpuRayCaster.cpp render/Frame.cpp)
target_link_libraries(btv_cpu PUBLIC btv_core glm::glm)
target_compile_options(btv_cpu PRIVATE -Wall -Wextra -Wpedantic)
set_target_properties(btv_cpu PROPERTIES POSITION_INDEPENDENT_CODE ON)

# btv_render: the OpenGL renderer (headless through EGL). Built when libepoxy and EGL are found.
if(BTV_HAVE_GL)
  file(GLOB BTV_SHADER_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.glsl
       ${PROJECT_SOURCE_DIR}/shaders/*.vert ${PROJECT_SOURCE_DIR}/shaders/*.geom
       ${PROJECT_SOURCE_DIR}/shaders/*.frag)
  set(BTV_SHADER_CPP ${CMAKE_CURRENT_BINARY_DIR}/ShaderSourcesData.cpp)
  add_custom_command(
    OUTPUT ${BTV_SHADER_CPP}
    COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${PROJECT_SOURCE_DIR}/shaders -DOUTPUT=${BTV_SHADER_CPP}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/render/EmbedShaders.cmake
    DEPENDS ${BTV_SHADER_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/render/EmbedShaders.cmake
    COMMENT "Embedding shaders"
    VERBATIM)
  add_library(btv_render STATIC render/HeadlessContext.cpp render/Renderer.cpp render/RendererCull.cpp
    render/RendererStream.cpp
    render/RendererUpload.cpp
    render/MeshRenderer.cpp render/Residency.cpp render/FramePresenter.cpp
    render/GBuffer.cpp render/GlProgram.cpp
    ${BTV_SHADER_CPP})
  target_link_libraries(btv_render PUBLIC btv_cpu PkgConfig::EPOXY)
  target_compile_options(btv_render PRIVATE -Wall -Wextra -Wpedantic)
  set_target_properties(btv_render PROPERTIES POSITION_INDEPENDENT_CODE ON)

  # btv_view: what one view shows (scene/ViewState: settings, camera and manipulators) and a
  # view or layout to an image (scene/Compositor).
  add_library(btv_view STATIC scene/ViewState.cpp scene/Compositor.cpp scene/SurfacePresets.cpp)
  target_link_libraries(btv_view PUBLIC btv_scene btv_render)
  target_compile_options(btv_view PRIVATE -Wall -Wextra -Wpedantic)
  set_target_properties(btv_view PROPERTIES POSITION_INDEPENDENT_CODE ON)
endif()

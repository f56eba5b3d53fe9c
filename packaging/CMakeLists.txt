# Install rules for the desktop integration and documentation, and the CPack configuration of
# the Debian package (cpack -G DEB in the build tree; see packaging/README.md).
include(GNUInstallDirs)

set(BTV_APP_ID org.btview.BTView)
set(BTV_DEB_RELEASE 1)
set(_gen ${CMAKE_CURRENT_BINARY_DIR})

# Desktop entry, MIME type (.btv opens in BTView), AppStream metadata, icons.
install(FILES ${BTV_APP_ID}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${BTV_APP_ID}.mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages
        RENAME ${BTV_APP_ID}.xml)
configure_file(${BTV_APP_ID}.metainfo.xml ${_gen}/${BTV_APP_ID}.metainfo.xml @ONLY)
install(FILES ${_gen}/${BTV_APP_ID}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
foreach(size 48 128 256)
  install(FILES icons/${BTV_APP_ID}-${size}.png
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps
          RENAME ${BTV_APP_ID}.png)
endforeach()
install(FILES icons/${BTV_APP_ID}.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)

# Man pages and Debian documentation, compressed as Debian policy asks (gzip -n: reproducible).
find_program(GZIP_EXECUTABLE gzip REQUIRED)
foreach(page btview btvol)
  configure_file(man/${page}.1 ${_gen}/${page}.1 @ONLY)
  list(APPEND _compress_in ${_gen}/${page}.1)
  list(APPEND _compress_out ${_gen}/${page}.1.gz)
endforeach()
configure_file(changelog.Debian.in ${_gen}/changelog.Debian @ONLY)
configure_file(${PROJECT_SOURCE_DIR}/CHANGELOG.md ${_gen}/changelog COPYONLY)
list(APPEND _compress_in ${_gen}/changelog.Debian ${_gen}/changelog)
list(APPEND _compress_out ${_gen}/changelog.Debian.gz ${_gen}/changelog.gz)
foreach(in out IN ZIP_LISTS _compress_in _compress_out)
  add_custom_command(OUTPUT ${out}
    COMMAND ${GZIP_EXECUTABLE} -9 -n -c ${in} > ${out}
    DEPENDS ${in} VERBATIM)
endforeach()
add_custom_target(btv_package_docs ALL DEPENDS ${_compress_out})
install(FILES ${_gen}/btview.1.gz ${_gen}/btvol.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES ${_gen}/changelog.Debian.gz ${_gen}/changelog.gz copyright
        DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/btview)

# --- CPack: DEB -------------------------------------------------------------------------------
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME btview)
set(CPACK_PACKAGE_VENDOR "The BTView developers")
set(CPACK_PACKAGE_CONTACT "The BTView developers <maintainers@btview.example.org>")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "workstation for high-quality isosurfaces of CT and MR scans")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_RELEASE ${BTV_DEB_RELEASE})
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "The BTView developers <maintainers@btview.example.org>")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE ${PROJECT_HOMEPAGE_URL})
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The GL driver is loaded at run time through libglvnd, so shlibdeps cannot see it.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libgl1-mesa-dri, libegl-mesa0, qt6-translations-l10n")
# CPack puts the summary first as the synopsis and indents these lines; an empty line becomes
# the " ." paragraph separator.
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "BTView opens CT and MR scans (DICOM folders, including JPEG, JPEG-LS and RLE
compressed ones, NRRD, MetaImage, NIfTI, VolVis SLC and raw files) and draws
smooth isosurfaces of skin and bone. The scan is reconstructed with a cubic
filter (B-spline, Catmull-Rom or Gaussian) represented exactly as Bezier
tetrahedra, and every view ray is intersected with the cubic on the GPU.

The package holds the btview workstation (side-by-side filter comparison,
screenshots and mesh export, English, German and French) and the btvol
command-line tool (conversion, headless rendering and benchmarks).")
include(CPack)

# Install rules and the Debian package (docs/development.md "Install and package").
# cmake --install puts the programs in bin, the examples in share/railflex/examples (where railflex-gui looks
# for its bundled example), the documentation in share/doc/railflex and the desktop integration (entry,
# icons, AppStream metainfo, MIME types of scenario and .rfmodal files) in the freedesktop.org places.
include(GNUInstallDirs)

install(TARGETS railflex RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(RAILFLEX_GUI)
  install(TARGETS railflex-gui RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

set(RAILFLEX_SHARE ${CMAKE_INSTALL_DATADIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/ DESTINATION ${RAILFLEX_SHARE}/railflex/examples
        PATTERN "results" EXCLUDE)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${RAILFLEX_SHARE}/doc/railflex)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${RAILFLEX_SHARE}/doc/railflex)

set(RAILFLEX_RESOURCES ${PROJECT_SOURCE_DIR}/resources)
install(FILES ${RAILFLEX_RESOURCES}/railflex.desktop DESTINATION ${RAILFLEX_SHARE}/applications)
install(FILES ${RAILFLEX_RESOURCES}/org.railflex.RailFlex.metainfo.xml DESTINATION ${RAILFLEX_SHARE}/metainfo)
install(FILES ${RAILFLEX_RESOURCES}/railflex-mime.xml DESTINATION ${RAILFLEX_SHARE}/mime/packages RENAME railflex.xml)
install(FILES ${RAILFLEX_RESOURCES}/icons/railflex.svg DESTINATION ${RAILFLEX_SHARE}/icons/hicolor/scalable/apps)
foreach(size 16 32 48 64 128 256)
  install(FILES ${RAILFLEX_RESOURCES}/icons/railflex-${size}.png
          DESTINATION ${RAILFLEX_SHARE}/icons/hicolor/${size}x${size}/apps RENAME railflex.png)
endforeach()

# cpack -G DEB: the runtime dependencies are found by dpkg-shlibdeps from the linked shared libraries, so the
# package asks for exactly the Debian runtime packages the binaries need.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME railflex)
set(CPACK_PACKAGE_VENDOR "RailFlex")
set(CPACK_PACKAGE_CONTACT "RailFlex developers <railflex@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Railway vehicles with elastic wheelsets on elastic track")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Not a linked library but needed at run time: Qt's platform plugins (xcb, offscreen) for railflex-gui.
if(RAILFLEX_GUI)
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "qt6-qpa-plugins")
endif()
set(CPACK_STRIP_FILES ON)
include(CPack)

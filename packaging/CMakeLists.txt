# Installation layout and a Debian package: `cmake --build --preset release --target package`.
include(GNUInstallDirs)
install(TARGETS tvm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(TVM_BUILD_GUI)
  install(TARGETS tvm-studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
install(FILES tvm-studio.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES tvm-studio.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/tvm-studio.svg
  DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME tvm-studio)
set(CPACK_PACKAGE_CONTACT "TVM Studio developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Track and edit time-varying mesh sequences")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
include(CPack)

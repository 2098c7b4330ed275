# Installation layout and a Debian package: `cmake --build --preset release --target package`,
# or, building only what the package holds, packaging/check-install.sh.
include(GNUInstallDirs)

# Who answers for the package (Debian's Maintainer field needs a name and an address);
# a distributor building its own package sets its own.
set(TVM_PACKAGE_MAINTAINER "TVM Studio developers <maintainers@tvmstudio.org>"
  CACHE STRING "Maintainer field of the Debian package: Name <address>")

# Built files the package holds besides the programs: the man pages and the changelog,
# stamped with the build's version (from git, tvm_version.cmake) and gzipped as Debian's
# policy wants (-9n: no name or time stamp, so the same commit gives the same bytes).
set(TVM_PACKAGE_DOCS_DIR ${CMAKE_CURRENT_BINARY_DIR}/docs)
set(TVM_PACKAGE_DOCS
  ${TVM_PACKAGE_DOCS_DIR}/tvm.1.gz ${TVM_PACKAGE_DOCS_DIR}/tvm-studio.1.gz
  ${TVM_PACKAGE_DOCS_DIR}/changelog.gz)
add_custom_command(
  OUTPUT ${TVM_PACKAGE_DOCS}
  COMMAND ${CMAKE_COMMAND} -DVERSION_FILE=${TVM_GENERATED_DIR}/tvm_version.cmake
          -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DOUTPUT_DIR=${TVM_PACKAGE_DOCS_DIR}
          -DMAINTAINER=${TVM_PACKAGE_MAINTAINER}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/package_docs.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/package_docs.cmake ${CMAKE_CURRENT_SOURCE_DIR}/changelog
          ${CMAKE_CURRENT_SOURCE_DIR}/man/tvm.1 ${CMAKE_CURRENT_SOURCE_DIR}/man/tvm-studio.1
          ${TVM_GENERATED_DIR}/tvm_version.cmake
  COMMENT "Man pages and changelog for the package"
  VERBATIM)
add_custom_target(tvm_package_docs ALL DEPENDS ${TVM_PACKAGE_DOCS})
add_dependencies(tvm_package_docs tvm_version_files)

# A small generated sample the man pages point at (`tvm info`, `tvm-studio` on it): 24 frames
# of ~2000 vertices with 150 tracked centers and ground truth, about 3 MB. `tvm synth` gives
# the same bytes for the same arguments, so the package stays reproducible.
set(TVM_PACKAGE_SAMPLE ${CMAKE_CURRENT_BINARY_DIR}/sample/humanoid-wave)
add_custom_command(
  OUTPUT ${TVM_PACKAGE_SAMPLE}/settings.xml
  COMMAND $<TARGET_FILE:tvm> synth ${TVM_PACKAGE_SAMPLE} --force --clip wave --frames 24
          --vertices 2000 --centers 150 --seed 1
  DEPENDS tvm
  COMMENT "The package's sample sequence (tvm synth)"
  VERBATIM)
add_custom_target(tvm_package_sample ALL DEPENDS ${TVM_PACKAGE_SAMPLE}/settings.xml)

# Folders as Debian expects them whatever the builder's umask.
set(CMAKE_INSTALL_DEFAULT_DIRECTORY_PERMISSIONS
  OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)

install(TARGETS tvm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(TVM_BUILD_GUI)
  install(TARGETS tvm-studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
install(FILES tvm-studio.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES tvm-studio.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/tvm-studio.svg
  DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(FILES ${TVM_PACKAGE_DOCS_DIR}/tvm.1.gz ${TVM_PACKAGE_DOCS_DIR}/tvm-studio.1.gz
  DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
# A native package (no Debian revision): its changelog is changelog.gz, not changelog.Debian.gz.
install(FILES copyright ${TVM_PACKAGE_DOCS_DIR}/changelog.gz
  DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/tvm-studio)
install(DIRECTORY ${TVM_PACKAGE_SAMPLE} DESTINATION ${CMAKE_INSTALL_DATADIR}/tvm-studio/samples)
# The farm's job script templates (tvm farm submit --templates), to copy and adapt; tvm has
# the same ones built in.
install(FILES farm/slurm/common.sh DESTINATION ${CMAKE_INSTALL_DATADIR}/tvm-studio/farm/slurm)
install(PROGRAMS farm/slurm/track.sbatch farm/slurm/segment.sbatch farm/slurm/stitch.sbatch
  farm/slurm/qa.sbatch farm/slurm/summary.sbatch
  DESTINATION ${CMAKE_INSTALL_DATADIR}/tvm-studio/farm/slurm)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME tvm-studio)
set(CPACK_PACKAGE_CONTACT "${TVM_PACKAGE_MAINTAINER}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "track and edit time-varying mesh sequences")
# Lines of at most 79 characters (Debian's policy, for 80-column terminals).
set(CPACK_PACKAGE_DESCRIPTION
  "TVM Studio is a desktop workstation for 3D-scanned animations in which
every frame is its own triangle mesh, with its own vertex count and
connectivity. It tracks volume elements (centers) through a sequence, so
that a center means the same piece of the body in every frame, and carries
an edit of one frame into every other frame.

The package holds the workstation (tvm-studio) and the command-line tool
(tvm: info, synth, track, edit, inspect) with a small generated sample
sequence.")
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
# Depends: the libraries the programs link, found by dpkg-shlibdeps. What Qt loads at run time
# that no linker sees, the X11 platform plugin and its GLX integration, is in libqt6gui6 on
# Debian 12 (qt6-qpa-plugins holds only VNC and TUIO); check-install.sh runs the workstation
# on a root with the Depends alone (and Xvfb and Mesa). Recommends: an OpenGL driver (Mesa,
# its software renderer where the machine has no other).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libgl1-mesa-dri")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_STRIP_FILES ON)
# The version is the build's (project version + git), read when cpack runs, so a package made
# after a new commit and build carries that commit's version. The archive's file times are
# the commit's (SOURCE_DATE_EPOCH, unless the caller set one), not the build's, so the same
# commit gives the same package.
set(CPACK_PROJECT_CONFIG_FILE ${CMAKE_CURRENT_BINARY_DIR}/cpack_version.cmake)
file(WRITE ${CPACK_PROJECT_CONFIG_FILE}
  "include(\"${TVM_GENERATED_DIR}/tvm_version.cmake\")\n"
  "set(CPACK_PACKAGE_VERSION \"\${TVM_VERSION}\")\n"
  "set(CPACK_DEBIAN_PACKAGE_VERSION \"\${TVM_VERSION}\")\n"
  "if(NOT DEFINED ENV{SOURCE_DATE_EPOCH} AND TVM_VERSION_EPOCH)\n"
  "  set(ENV{SOURCE_DATE_EPOCH} \"\${TVM_VERSION_EPOCH}\")\n"
  "endif()\n")
include(CPack)

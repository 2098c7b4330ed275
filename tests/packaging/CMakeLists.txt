# The package's own files pass the validators Debian and the desktops use; each test is
# there when its validator is installed (packaging/install-deps.sh installs them all).
set(TVM_PACKAGING_DIR ${PROJECT_SOURCE_DIR}/packaging)

find_program(DESKTOP_FILE_VALIDATE desktop-file-validate)
if(DESKTOP_FILE_VALIDATE)
  add_test(NAME packaging.desktop_file_valid
    COMMAND ${DESKTOP_FILE_VALIDATE} ${TVM_PACKAGING_DIR}/tvm-studio.desktop)
endif()

find_program(APPSTREAMCLI appstreamcli)
if(APPSTREAMCLI)
  # --no-net: no URL checks (no network here); warnings fail the test, infos do not.
  add_test(NAME packaging.metainfo_valid
    COMMAND ${APPSTREAMCLI} validate --no-net --explain ${TVM_PACKAGING_DIR}/tvm-studio.metainfo.xml)
endif()

# The installed (built, gzipped) man pages format without a warning from groff, the way
# lintian's groff-message check runs man.
find_program(MAN_PROGRAM man)
if(MAN_PROGRAM)
  foreach(page tvm tvm-studio)
    add_test(NAME packaging.man_page_${page}_formats
      COMMAND sh -c "warnings=$(LC_ALL=C.UTF-8 MANROFFSEQ='' MANWIDTH=80 '${MAN_PROGRAM}' --warnings -E UTF-8 -l -Tutf8 -Z \"$1\" 2>&1 >/dev/null); [ -z \"$warnings\" ] || { echo \"$1: groff warnings:\"; echo \"$warnings\"; exit 1; }"
              sh ${PROJECT_BINARY_DIR}/packaging/docs/${page}.1.gz)
  endforeach()
endif()

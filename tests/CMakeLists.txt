include(GoogleTest)

# Real sequences beside the checkout (../shared/data); tests skip with a message without them.
set(TVM_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data")

# tvm_test_binary(name dir [GUI]): every test of tests/<dir> in one binary.
function(tvm_test_binary name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.h)
  add_executable(${name} ${sources} ${CMAKE_CURRENT_SOURCE_DIR}/support/test_paths.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/support/run_command.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/support/crash_reproducers.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/support/textured_sequence.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    TVM_SHARED_DATA="${TVM_SHARED_DATA}"
    TVM_BINARY_DIR="${PROJECT_BINARY_DIR}"
    TVM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  tvm_warnings(${name})
  tvm_precompiled_headers(${name} TESTS ${ARGN})
endfunction()

tvm_test_binary(tvm_pipeline_tests pipeline)
target_link_libraries(tvm_pipeline_tests PRIVATE tvm_pipeline tvm_synth GTest::gtest_main GTest::gmock)
target_sources(tvm_pipeline_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support/tsan_serial_tbb.cpp)
# PRE_TEST: discover when ctest runs (under xvfb-run), not at build time without a display.
# The label selects them for the tsan preset, which builds only this binary.
gtest_discover_tests(tvm_pipeline_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS pipeline)
# The parity test's float32 re-implementation of the reference: no fused operations either.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/pipeline/track_parity_reference_test.cpp
  PROPERTIES COMPILE_OPTIONS -ffp-contract=off)

if(TVM_BUILD_GUI)
  tvm_test_binary(tvm_widgets_tests widgets GUI)
  target_link_libraries(tvm_widgets_tests PRIVATE tvm_gui tvm_synth Qt6::Test GTest::gtest GTest::gmock)
  set_target_properties(tvm_widgets_tests PROPERTIES AUTOMOC ON)
  gtest_discover_tests(tvm_widgets_tests DISCOVERY_MODE PRE_TEST)
endif()

# The workstation's own classes (src/app/gui) in real windows; the widgets tests' window
# helpers and main are shared.
tvm_test_binary(tvm_gui_tests app/gui)
target_sources(tvm_gui_tests PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/widgets/pixel_checks.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/widgets/sample_sequence.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/widgets/widgets_test_main.cpp)
target_link_libraries(tvm_gui_tests PRIVATE tvm_gui tvm_synth Qt6::Test GTest::gtest GTest::gmock)
# The Track dialog's folders are compared with those `tvm track` writes.
target_compile_definitions(tvm_gui_tests PRIVATE TVM_CLI="$<TARGET_FILE:tvm>")
add_dependencies(tvm_gui_tests tvm)
set_target_properties(tvm_gui_tests PROPERTIES AUTOMOC ON)
gtest_discover_tests(tvm_gui_tests DISCOVERY_MODE PRE_TEST)

tvm_test_binary(tvm_app_tests app)
target_link_libraries(tvm_app_tests PRIVATE tvm_pipeline tvm_farm tvm_version GTest::gtest_main GTest::gmock)
target_compile_definitions(tvm_app_tests PRIVATE TVM_CLI="$<TARGET_FILE:tvm>"
  TVM_PROJECT_VERSION="${PROJECT_VERSION}")
add_dependencies(tvm_app_tests tvm tvm_test_autosave_writer)
# The workstation's autosave as a process the kill harness can kill.
add_executable(tvm_test_autosave_writer ${CMAKE_CURRENT_SOURCE_DIR}/tools/autosave_writer.cpp)
target_link_libraries(tvm_test_autosave_writer PRIVATE tvm_pipeline)
tvm_warnings(tvm_test_autosave_writer)
target_compile_definitions(tvm_app_tests PRIVATE
  TVM_AUTOSAVE_WRITER="$<TARGET_FILE:tvm_test_autosave_writer>")
if(TVM_BUILD_GUI)
  target_compile_definitions(tvm_app_tests PRIVATE TVM_STUDIO="$<TARGET_FILE:tvm-studio>")
  add_dependencies(tvm_app_tests tvm-studio)
endif()
gtest_discover_tests(tvm_app_tests DISCOVERY_MODE PRE_TEST)

# The layer rule of DESIGN.md: nothing in src/pipeline includes a Qt or VTK header.
add_test(NAME layering.pipeline_has_no_qt_or_vtk
  COMMAND sh -c "! grep -rnE '#[[:space:]]*include[[:space:]]*[<\"](Q[A-Za-z]+|qt[A-Za-z]*/|vtk)' '${PROJECT_SOURCE_DIR}/src/pipeline'")

# The pipeline's modules include one another one way (tests/pipeline_layers.cmake).
add_test(NAME layering.pipeline_modules_one_way
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/pipeline_layers.cmake)

# Issue 17 item 7: no shell is ever invoked. Programs are run by execv with an argument list
# (tests/support/run_command.cpp and src/app/farm/child_process.cpp, the only execs; the
# farm's job scripts are files the scheduler runs); nothing calls system(), popen() or exec*p.
add_test(NAME security.no_shell
  COMMAND sh -c "! grep -rnE '(^|[^A-Za-z0-9_:.])(std::|::)?(system|popen|execlp|execvp|execvpe|posix_spawnp|wordexp)[[:space:]]*\\(|QProcess|/bin/sh' '${PROJECT_SOURCE_DIR}/src'")

# One style for the project: every C++ file is as clang-format writes it.
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
  add_test(NAME style.clang_format
    COMMAND sh -c "cd '${PROJECT_SOURCE_DIR}' && find src tests bench fuzz -name '*.cpp' -o -name '*.h' | xargs '${CLANG_FORMAT}' --dry-run -Werror")
endif()

# The package's files: desktop entry, AppStream metadata, man pages (packaging/).
add_subdirectory(packaging)

if(TVM_BUILD_GUI)
  # Qt code includes the pipeline's headers after Qt's own, so no pipeline header may use a
  # name Qt defines as a keyword macro (slots, signals, emit): every one of them is compiled
  # after <QObject> into the widgets tests (nothing to run; the build is the check).
  file(GLOB_RECURSE pipeline_headers CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/src
    ${PROJECT_SOURCE_DIR}/src/pipeline/*.h)
  set(pipeline_headers_after_qt
    "// Generated by tests/CMakeLists.txt: every pipeline header after Qt's keyword macros.\n#include <QObject>\n")
  foreach(header ${pipeline_headers})
    string(APPEND pipeline_headers_after_qt "#include \"${header}\"\n")
  endforeach()
  file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/pipeline_headers_after_qt.cpp
    CONTENT "${pipeline_headers_after_qt}" @ONLY)
  target_sources(tvm_widgets_tests PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/pipeline_headers_after_qt.cpp)
endif()

if(TVM_BUILD_GUI)
  # VR mode (src/widgets/xr): its math and lifecycle, and the presenter end to end through the
  # real OpenXR loader against the test runtime in tests/xr_runtime (under the core validation
  # layer). Real windows, so the widgets tests' main.
  find_package(OpenXR REQUIRED)
  add_subdirectory(xr_runtime)
  tvm_test_binary(tvm_xr_tests widgets/xr GUI)
  target_sources(tvm_xr_tests PRIVATE
    ${CMAKE_CURRENT_SOURCE_DIR}/widgets/pixel_checks.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/widgets/sample_sequence.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/widgets/widgets_test_main.cpp)
  target_link_libraries(tvm_xr_tests PRIVATE tvm_xr tvm_gui tvm_synth Qt6::Test GTest::gtest
    GTest::gmock)
  set_target_properties(tvm_xr_tests PROPERTIES AUTOMOC ON)
  # The workstation's VR mode end to end is compared with `tvm edit`, and `tvm-studio --vr` is
  # run as a process.
  target_compile_definitions(tvm_xr_tests PRIVATE
    TVM_XR_TEST_RUNTIME_JSON="$<TARGET_FILE_DIR:tvm_test_xr_runtime>/tvm_test_xr_runtime.json"
    TVM_CLI="$<TARGET_FILE:tvm>" TVM_STUDIO="$<TARGET_FILE:tvm-studio>")
  add_dependencies(tvm_xr_tests tvm_test_xr_runtime tvm tvm-studio)
  gtest_discover_tests(tvm_xr_tests DISCOVERY_MODE PRE_TEST)
endif()

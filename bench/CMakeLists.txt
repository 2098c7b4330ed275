# One Google Benchmark program per bench/*.cpp, named after the file. Each prints its figures
# and the ratio to a baseline measured in the same run.
set(TVM_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data")

file(GLOB TVM_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# bench_xr drives VR mode through the test runtime of tests/xr_runtime: only with the tests.
if(NOT TARGET tvm_test_xr_runtime OR NOT TVM_BUILD_GUI)
  list(FILTER TVM_BENCH_SOURCES EXCLUDE REGEX "bench_xr\\.cpp$")
endif()
foreach(source ${TVM_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE tvm_pipeline benchmark::benchmark)
  # Programs that include the sample generator (src/synth, needs VTK) link it as well.
  file(STRINGS ${source} uses_synth REGEX "#include [<\"]synth/")
  if(uses_synth)
    target_link_libraries(${name} PRIVATE tvm_synth)
  endif()
  # So do programs that measure a piece of the workstation (src/app/gui).
  file(STRINGS ${source} uses_gui REGEX "#include [<\"]app/gui/")
  if(uses_gui)
    target_link_libraries(${name} PRIVATE tvm_gui)
  endif()
  target_compile_definitions(${name} PRIVATE TVM_SHARED_DATA="${TVM_SHARED_DATA}")
  tvm_warnings(${name})
endforeach()

if(TARGET bench_xr)
  target_compile_definitions(bench_xr PRIVATE
    TVM_XR_TEST_RUNTIME_JSON="$<TARGET_FILE_DIR:tvm_test_xr_runtime>/tvm_test_xr_runtime.json")
  add_dependencies(bench_xr tvm_test_xr_runtime)
endif()

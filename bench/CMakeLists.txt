# One Google Benchmark program per bench/*.cpp, named after the file. Each prints its figures
# and the ratio to a baseline measured in the same run.
set(TVM_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data")

file(GLOB TVM_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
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

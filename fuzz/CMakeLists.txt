# libFuzzer targets, one per reader (README "Sanitizers and fuzzing"). Built by the fuzz preset
# (coverage-guided, for long runs) and the asan preset (the same targets for CI's short
# runs); both compile with clang, whose flags (the sanitizers, coverage) come from the preset.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "TVM_BUILD_FUZZ needs clang's libFuzzer: use the fuzz or asan preset")
endif()

add_library(tvm_fuzz_support STATIC
  support/heap_bound.cpp support/scratch_file.cpp support/tiny_sequence.cpp
  support/edit_replay.cpp support/mesh_round_trip.cpp)
target_include_directories(tvm_fuzz_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tvm_fuzz_support PUBLIC tvm_pipeline)
tvm_warnings(tvm_fuzz_support)

add_custom_target(tvm_fuzzers)

# fuzz_<name> from targets/fuzz_<name>.cpp; extra arguments are more sources or libraries.
function(tvm_fuzz_target name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(fuzz_${name} targets/fuzz_${name}.cpp ${F_SOURCES})
  target_link_libraries(fuzz_${name} PRIVATE tvm_fuzz_support ${F_LIBRARIES})
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  tvm_warnings(fuzz_${name})
  add_dependencies(tvm_fuzzers fuzz_${name})
endfunction()

foreach(reader obj ply off centers_bin centers_xyz tracker_transforms settings_xml edit_log
        autosave mask tracking_json tracking_checkpoint reference_edit ground_truth
        material_library review_json center_metrics_cache voxel_grids_cache)
  tvm_fuzz_target(${reader})
endforeach()

# The preset store is the workstation's (Qt files, the pipeline's brush JSON): its one source,
# without the rest of the widgets library (no VTK, no window).
tvm_fuzz_target(brush_presets
  SOURCES ${PROJECT_SOURCE_DIR}/src/widgets/brush_preset_store.cpp
  LIBRARIES Qt6::Core)
target_include_directories(fuzz_brush_presets PRIVATE ${PROJECT_SOURCE_DIR}/src)

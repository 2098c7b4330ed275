# The sample generator: a skinned humanoid iso-surfaced per frame with VTK's flying edges.
# Its skeleton and ground-truth mapping live in the pipeline (pipeline/synth); only the
# iso-surfacing needs VTK, which is why this is a library of its own.
file(GLOB TVM_SYNTH_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(tvm_synth STATIC ${TVM_SYNTH_SOURCES})
target_include_directories(tvm_synth PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tvm_synth PUBLIC tvm_pipeline PRIVATE
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::ImagingCore)
tvm_warnings(tvm_synth)
tvm_precompiled_headers(tvm_synth)

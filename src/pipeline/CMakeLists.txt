# The method, usable headless: no Qt, no VTK (tests/CMakeLists.txt checks that with grep).
file(GLOB_RECURSE TVM_PIPELINE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(tvm_pipeline STATIC ${TVM_PIPELINE_SOURCES})
target_include_directories(tvm_pipeline PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tvm_pipeline
  PUBLIC Eigen3::Eigen TBB::tbb nanoflann::nanoflann nlohmann_json::nlohmann_json
  PRIVATE pugixml Threads::Threads)
target_include_directories(tvm_pipeline SYSTEM PRIVATE ${DLIB_INCLUDE_DIR})
tvm_warnings(tvm_pipeline)
tvm_precompiled_headers(tvm_pipeline)
# The parity voxelizer reproduces the reference tracker's float32 arithmetic operation by
# operation: no fused multiply-add, even on a target that has one.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/track/parity_voxelizer.cpp
  PROPERTIES COMPILE_OPTIONS -ffp-contract=off)

# The test runtime: a small OpenXR runtime the real loader loads through its manifest
# (XR_RUNTIME_JSON=<build>/tests/xr_runtime/tvm_test_xr_runtime.json). Scripted views, poses
# and inputs (runtime_script.h); every submitted eye image read back to files.
find_package(OpenGL REQUIRED COMPONENTS OpenGL GLX)
file(GLOB TVM_XR_RUNTIME_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(tvm_test_xr_runtime MODULE ${TVM_XR_RUNTIME_SOURCES})
# Only xrNegotiateLoaderRuntimeInterface is exported; everything else goes through it.
set_target_properties(tvm_test_xr_runtime PROPERTIES CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(tvm_test_xr_runtime PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tvm_test_xr_runtime PRIVATE OpenXR::headers Eigen3::Eigen OpenGL::GL
  OpenGL::GLX)
tvm_warnings(tvm_test_xr_runtime)
file(GENERATE OUTPUT $<TARGET_FILE_DIR:tvm_test_xr_runtime>/tvm_test_xr_runtime.json CONTENT
"{
  \"file_format_version\": \"1.0.0\",
  \"runtime\": {
    \"name\": \"TVM Studio test runtime\",
    \"library_path\": \"./$<TARGET_FILE_NAME:tvm_test_xr_runtime>\"
  }
}
")

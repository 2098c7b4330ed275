# VR mode: the XR presenter and its math (VTK + the OpenXR loader; knows the widgets, not the
# app). Debian's VTK 9.1 has no OpenXR module, so this talks to the loader directly.
find_package(OpenXR REQUIRED)
find_package(X11 REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL GLX)
file(GLOB TVM_XR_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(tvm_xr STATIC ${TVM_XR_SOURCES})
set_target_properties(tvm_xr PROPERTIES AUTOMOC ON)
target_include_directories(tvm_xr PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tvm_xr PUBLIC tvm_widgets OpenXR::openxr_loader
  PRIVATE X11::X11 OpenGL::GLX OpenGL::OpenGL)
tvm_warnings(tvm_xr)
vtk_module_autoinit(TARGETS tvm_xr MODULES VTK::RenderingOpenGL2)

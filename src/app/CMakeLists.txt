# Entry points. Thin: the GUI wires widgets to a session; the CLI wires arguments to the
# pipeline.
file(GLOB TVM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.h)
add_executable(tvm ${TVM_CLI_SOURCES})
target_link_libraries(tvm PRIVATE tvm_pipeline tvm_synth tvm_version CLI11::CLI11)
tvm_warnings(tvm)
tvm_precompiled_headers(tvm)

if(NOT TVM_BUILD_GUI)
  return()
endif()

file(GLOB TVM_GUI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.h ${CMAKE_CURRENT_SOURCE_DIR}/gui/inspect/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gui/inspect/*.h)
add_library(tvm_gui STATIC ${TVM_GUI_SOURCES})
set_target_properties(tvm_gui PROPERTIES AUTOMOC ON)
target_include_directories(tvm_gui PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tvm_gui PUBLIC tvm_widgets tvm_xr tvm_version)
tvm_warnings(tvm_gui)
tvm_precompiled_headers(tvm_gui GUI)

add_executable(tvm-studio ${CMAKE_CURRENT_SOURCE_DIR}/studio_main.cpp)
target_link_libraries(tvm-studio PRIVATE tvm_gui tvm_version)
tvm_warnings(tvm-studio)

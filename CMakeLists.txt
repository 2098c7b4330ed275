cmake_minimum_required(VERSION 3.25)
# VTK's package configuration needs the C language enabled as well.
project(tvm_studio VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(TVM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TVM_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(TVM_WARNINGS_AS_ERRORS "Treat warnings in the project's own code as errors" OFF)
# Off in the sanitizer builds, which test the pipeline and the CLI only (the GUI's Qt and VTK
# code would double their build time; its tests run in the release build).
option(TVM_BUILD_GUI "Build the workstation (src/widgets, src/app/gui, tvm-studio)" ON)
# libFuzzer targets for every reader (fuzz/); needs clang (the fuzz and asan presets).
option(TVM_BUILD_FUZZ "Build the libFuzzer targets" OFF)

# Warnings for the project's own targets only (third-party headers are included as SYSTEM).
function(tvm_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(TVM_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

include(cmake/precompiled_headers.cmake)

# The build's version (project version + git commit), regenerated at every build so that a new
# commit is seen without reconfiguring; `tvm_version` gives its header (tvm_version.h).
set(TVM_GENERATED_DIR ${PROJECT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${TVM_GENERATED_DIR})
add_custom_target(tvm_version_files ALL
  COMMAND ${CMAKE_COMMAND} -DBASE_VERSION=${PROJECT_VERSION} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUTPUT_DIR=${TVM_GENERATED_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/git_version.cmake
  BYPRODUCTS ${TVM_GENERATED_DIR}/tvm_version.h ${TVM_GENERATED_DIR}/tvm_version.cmake
  COMMENT "Version from the project version and git"
  VERBATIM)
add_library(tvm_version INTERFACE)
target_include_directories(tvm_version INTERFACE ${TVM_GENERATED_DIR})
add_dependencies(tvm_version tvm_version_files)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(nanoflann REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(pugixml REQUIRED)
find_package(CLI11 REQUIRED)
# dlib's Hungarian method (max_cost_assignment), header-only: stitching tracked segments.
find_path(DLIB_INCLUDE_DIR dlib/optimization/max_cost_assignment.h REQUIRED)
find_package(Threads REQUIRED)
find_package(Qt6 6.2 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Charts Test)
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonTransforms
  FiltersCore FiltersSources FiltersGeneral FiltersModeling
  ImagingCore
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation
  InteractionStyle InteractionWidgets
  IOImage)

add_subdirectory(src/pipeline)
add_subdirectory(src/synth)
if(TVM_BUILD_GUI)
  add_subdirectory(src/widgets)
endif()
add_subdirectory(src/app)
add_subdirectory(packaging)
if(TVM_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()

if(TVM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(TVM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

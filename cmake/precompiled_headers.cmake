# Precompiled headers. The standard library, Eigen, oneTBB and nlohmann take ~5 s of CPU to
# parse in every file, GoogleTest and Qt/VTK as much again: compiled once per target instead,
# they stop dominating the build.
# Only headers nearly every file of a target includes anyway; a file still includes what it
# uses (the precompiled set is an optimisation, never a substitute for an #include).
option(TVM_PRECOMPILED_HEADERS "Precompile the heavy third-party headers of each target" ON)

set(TVM_PCH_CORE
  <algorithm> <cmath> <cstdint> <filesystem> <functional> <memory> <optional> <string>
  <string_view> <vector> <Eigen/Core> <Eigen/Geometry> <nlohmann/json.hpp> <tbb/parallel_for.h>)
set(TVM_PCH_TESTS <gtest/gtest.h> <gmock/gmock.h>)
set(TVM_PCH_GUI
  <QObject> <QString> <QWidget> <QLabel> <QSignalBlocker> <QTimer> <QSettings>
  <vtkSmartPointer.h> <vtkRenderer.h> <vtkCamera.h>)
set(TVM_PCH_GUI_TESTS <QTest> <QSignalSpy>)

# tvm_precompiled_headers(target [TESTS] [GUI]): the core set, plus GoogleTest's and/or the
# GUI's.
function(tvm_precompiled_headers target)
  if(NOT TVM_PRECOMPILED_HEADERS)
    return()
  endif()
  cmake_parse_arguments(P "TESTS;GUI" "" "" ${ARGN})
  set(headers ${TVM_PCH_CORE})
  if(P_TESTS)
    list(APPEND headers ${TVM_PCH_TESTS})
  endif()
  if(P_GUI)
    list(APPEND headers ${TVM_PCH_GUI})
  endif()
  if(P_TESTS AND P_GUI)
    list(APPEND headers ${TVM_PCH_GUI_TESTS})
  endif()
  target_precompile_headers(${target} PRIVATE ${headers})
endfunction()

# The pipeline's modules include one another one way only (cmake -P, from tests/CMakeLists.txt):
# each folder of src/pipeline may include the folders listed for it and no others, so there
# is no cycle and a module's tests need only what is below it. A new folder must be added.
#
#   model ← geometry, formats ← synth (writes and reads its ground-truth files) ← edit, track
#   ← quality (reads tracking's output)
#   segments (splitting a sequence into overlapping segments and stitching their trackings:
#   needs only centers) ← runs
#   ← runs (a tracking run's folder: tracks, measures, writes tracking.json)
#   ← report (the QA report: HTML with its own SVG plots, from quality's tables)
cmake_minimum_required(VERSION 3.25)
set(allowed_model "")
set(allowed_geometry model)
set(allowed_formats model)
set(allowed_synth model geometry formats)
set(allowed_edit model geometry formats)
set(allowed_track model geometry formats)
set(allowed_quality model geometry formats synth track)
set(allowed_segments model geometry)
set(allowed_runs model geometry formats synth track quality segments)
set(allowed_report model geometry formats synth track quality runs)

file(GLOB_RECURSE files "${SOURCE_DIR}/src/pipeline/*.h" "${SOURCE_DIR}/src/pipeline/*.cpp")
set(problems 0)
foreach(file IN LISTS files)
  file(RELATIVE_PATH relative "${SOURCE_DIR}/src/pipeline" "${file}")
  string(REGEX MATCH "^[a-z_]+" module "${relative}")
  if(NOT DEFINED allowed_${module})
    message(SEND_ERROR "src/pipeline/${relative}: the folder '${module}' has no rule in "
                       "tests/pipeline_layers.cmake (say which folders it may include)")
    math(EXPR problems "${problems} + 1")
    continue()
  endif()
  file(STRINGS "${file}" includes REGEX "^[ \t]*#[ \t]*include[ \t]*\"pipeline/[a-z_]+/")
  foreach(line IN LISTS includes)
    string(REGEX REPLACE ".*\"pipeline/([a-z_]+)/.*" "\\1" target "${line}")
    if(NOT target STREQUAL module AND NOT target IN_LIST allowed_${module})
      string(REPLACE ";" ", " list "${allowed_${module}}")
      message(SEND_ERROR "src/pipeline/${relative}: ${line} (${module}/ may include only "
                         "${list})")
      math(EXPR problems "${problems} + 1")
    endif()
  endforeach()
endforeach()
if(problems GREATER 0)
  message(FATAL_ERROR "${problems} include(s) against the pipeline's layering")
endif()

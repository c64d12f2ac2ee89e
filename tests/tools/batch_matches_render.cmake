# `vkphong batch` writes each job's output byte for byte as `vkphong render` does for the same
# settings (tests/data/batch/jobs.json; the render arguments of each job are listed below). The
# jobs reuse a model (quad/lit then quad/normals), change the shininess override on it (quad/shiny:
# the model is loaded again), change size and model between jobs, and change the sample count
# (default/msaa4: a new session, then back to one sample); double/behind is shaded with PBR under an environment.
#
#   cmake -DVKPHONG_EXE=<vkphong> -DSOURCE_DIR=<repo> -DWORK_DIR=<dir> -P tests/tools/batch_matches_render.cmake
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/render_checked.cmake)

set(data ${SOURCE_DIR}/tests/data)
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${VKPHONG_EXE} batch ${data}/batch/jobs.json --output-dir ${WORK_DIR}/batch --validation
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code STREQUAL "0" OR NOT out MATCHES "\n9 jobs: 9 ok, 0 failed, 0 skipped, ")
  message(FATAL_ERROR "batch failed (exit ${code})\n${out}${err}")
endif()
fail_on_validation_messages("${out}${err}" "batch")

# "OUTPUT|render arguments", one entry per job of jobs.json (a sequence: OUTPUT is the pattern).
set(jobs
  "default/t0.png|--size 96x54"
  "default/t2.png|--size 96x54 --time 2"
  "default/seq_%02d.png|--size 96x54 --frames 3 --fps 5 --shading blinn"
  "quad/lit.png|${data}/golden_models/mr_normal_quad.gltf --size 96x54"
  "quad/normals.png|${data}/golden_models/mr_normal_quad.gltf --debug normals --size 64x64"
  "quad/shiny.png|${data}/golden_models/mr_normal_quad.gltf --scene ${data}/batch/shiny.scene.json --size 96x54"
  "double/behind.png|${data}/golden_models/double_sided.gltf --scene ${data}/golden_models/behind.scene.json --size 96x54 --shading pbr --environment ${data}/environments/sky.hdr"
  "default/msaa4.png|--size 96x54 --samples 4 --shadows off"
  "default/lights.png|--size 96x54 --lights dir,spot")
foreach(job IN LISTS jobs)
  string(FIND "${job}" "|" bar)
  string(SUBSTRING "${job}" 0 ${bar} output)
  math(EXPR bar "${bar} + 1")
  string(SUBSTRING "${job}" ${bar} -1 arguments)
  separate_arguments(parts UNIX_COMMAND "${arguments}")
  get_filename_component(folder ${output} DIRECTORY)
  file(MAKE_DIRECTORY ${WORK_DIR}/render/${folder})
  render_checked(${output} ${WORK_DIR}/render/${output} render ${parts} --validation)
endforeach()
file(GLOB_RECURSE rendered RELATIVE ${WORK_DIR}/render ${WORK_DIR}/render/*.png)
file(GLOB_RECURSE batched RELATIVE ${WORK_DIR}/batch ${WORK_DIR}/batch/*.png)
list(SORT rendered)
list(SORT batched)
if(NOT rendered STREQUAL batched)
  message(FATAL_ERROR "batch wrote ${batched}\nrender wrote ${rendered}")
endif()
foreach(file IN LISTS rendered)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK_DIR}/render/${file} ${WORK_DIR}/batch/${file}
                  RESULT_VARIABLE different)
  if(different)
    message(FATAL_ERROR "${file}: batch and render wrote different bytes")
  endif()
endforeach()
list(LENGTH rendered count)
message(STATUS "PASS: ${count} files, batch and render byte-identical")

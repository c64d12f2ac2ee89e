# Runs `vkphong bench` on the built-in scene with validation on and checks its JSON report: every
# field the benchmark contract names is there, with values that fit the run (frame counts equal
# --bench-frames, the scene's own triangle and draw counts, stage times that are real numbers).
#
#   cmake -DVKPHONG=<exe> -DMODE=headless|window -P bench_check.cmake
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/validation_messages.cmake)

set(args bench --validation --size 96x64 --bench-frames 4 --warmup 2)
if(MODE STREQUAL "window")
  set(command xvfb-run -a "${VKPHONG}" ${args} --window)
else()
  set(command "${VKPHONG}" ${args})
endif()
execute_process(COMMAND ${command} RESULT_VARIABLE code OUTPUT_VARIABLE report ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "bench exited ${code}:\n${err}")
endif()
fail_on_validation_messages("${report}${err}" "bench")

# expect_number(VALUE_NAME MIN JSON_PATH...): the field exists, is a number and is >= MIN.
function(expect_number min)
  string(JSON value ERROR_VARIABLE error GET "${report}" ${ARGN})
  string(JSON type ERROR_VARIABLE type_error TYPE "${report}" ${ARGN})
  if(error OR NOT type STREQUAL "NUMBER")
    message(FATAL_ERROR "bench report: ${ARGN} is not a number (${error})\n${report}")
  endif()
  if(value LESS min)
    message(FATAL_ERROR "bench report: ${ARGN} = ${value}, expected >= ${min}\n${report}")
  endif()
endfunction()
function(expect_equal expected)
  string(JSON value ERROR_VARIABLE error GET "${report}" ${ARGN})
  if(error OR NOT value STREQUAL "${expected}")
    message(FATAL_ERROR "bench report: ${ARGN} = '${value}', expected '${expected}' ${error}\n${report}")
  endif()
endfunction()

expect_equal("${MODE}" mode)
expect_equal(96x64 size)
expect_equal(26 triangles) # the built-in scene: two crates and a floor
expect_number(1 load_ms total)
foreach(stage parse mesh_decode validate tangents image_decode)
  expect_number(0 load_ms ${stage})
endforeach()
expect_number(1 peak_rss_mib)
expect_equal(4 frame_ms wall count)
foreach(statistic median p95 min)
  expect_number(0 frame_ms wall ${statistic})
endforeach()
string(JSON device GET "${report}" device)
string(JSON driver GET "${report}" driver)
if(device STREQUAL "" OR driver STREQUAL "")
  message(FATAL_ERROR "bench report names no device or driver\n${report}")
endif()

# lavapipe has timestamp queries, so every measured frame also has a GPU time.
expect_equal(4 frame_ms gpu count)
expect_number(0 frame_ms gpu median)
if(MODE STREQUAL "headless")
  expect_equal(4 draw_calls) # three lit draws and the point light's cube
  foreach(field upload_ms first_frame_ms readback_ms png_encode_ms device_setup_ms)
    expect_number(0 ${field})
  endforeach()
  foreach(field cold with_cache at_startup)
    expect_number(0 pipelines_ms ${field})
  endforeach()
  # The start-up stages (issue 19): the device is made while the model loads.
  foreach(stage load device session first_frame)
    foreach(field start end wall cpu)
      expect_number(0 stages ${stage} ${field})
    endforeach()
  endforeach()
  expect_number(0 stages overlap_load_device)
  # lavapipe has pipeline statistics: the frame rasterises triangles and shades fragments.
  expect_number(1 pipeline_statistics rasterised_triangles)
  expect_number(1 pipeline_statistics fragment_invocations)
  expect_number(0.01 pipeline_statistics fragment_invocations_per_target_pixel)
endif()

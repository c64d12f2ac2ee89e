# Runs `vkphong bench` on the built-in scene with validation on and checks its JSON report: every
# field the benchmark contract names is there, with values that fit the run (frame counts equal
# --bench-frames, the scene's own triangle and draw counts, stage times that are real numbers).
#
# PANEL=ON (with MODE window): --panel, whose own GPU and CPU times are reported as panel_gpu_ms
# and panel_cpu_ms.
#
#   cmake -DVKPHONG=<exe> -DMODE=headless|window [-DPANEL=ON] -P bench_check.cmake
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/validation_messages.cmake)

set(args bench --validation --size 96x64 --bench-frames 4 --warmup 2)
if(MODE STREQUAL "window")
  set(command xvfb-run -a "${VKPHONG}" ${args} --window)
  if(PANEL)
    list(APPEND command --panel)
  endif()
else()
  set(command "${VKPHONG}" ${args})
endif()
run_checked(bench report ${command})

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
string(JSON panel_gpu ERROR_VARIABLE no_panel_gpu GET "${report}" panel_gpu_ms)
if(PANEL)
  expect_equal(4 panel_gpu_ms count)
  expect_number(0 panel_gpu_ms median)
  # Building an ImGui frame takes some CPU time, however fast the machine: more than a microsecond.
  expect_equal(4 panel_cpu_ms count)
  expect_number(0.001 panel_cpu_ms median)
elseif(NOT no_panel_gpu)
  message(FATAL_ERROR "bench without --panel reported panel_gpu_ms\n${report}")
endif()
if(MODE STREQUAL "headless")
  expect_equal(4 draw_calls) # three lit draws and the point light's cube
  foreach(field upload_ms first_frame_ms readback_ms png_encode_ms device_setup_ms)
    expect_number(0 ${field})
  endforeach()
  foreach(field cold with_cache at_startup)
    expect_number(0 pipelines_ms ${field})
  endforeach()
  # The start-up stages: the device is made while the model loads.
  foreach(stage load device session first_frame)
    foreach(field start end wall cpu)
      expect_number(0 stages ${stage} ${field})
    endforeach()
  endforeach()
  expect_number(0 stages overlap_load_device)
  # How the heap got its pages (base/heap.h): the kernel's mode, then the settings.
  string(JSON heap_pages GET "${report}" heap_pages)
  if(NOT heap_pages MATCHES "^kernel transparent huge pages ([[][a-z]+[]]|unavailable), glibc[.]malloc[.]hugetlb=")
    message(FATAL_ERROR "heap_pages: unexpected '${heap_pages}'")
  endif()
  foreach(part fill copy)
    foreach(field wall cpu)
      expect_number(0 upload_images_ms ${part} ${field})
    endforeach()
  endforeach()
  # Pipeline statistics are reported where the device has the query (lavapipe does, SwiftShader
  # does not): the frame rasterises triangles and shades fragments.
  string(JSON device GET "${report}" device)
  string(JSON statistics ERROR_VARIABLE no_statistics GET "${report}" pipeline_statistics)
  if(no_statistics AND NOT device MATCHES "^llvmpipe")
    return()
  endif()
  expect_number(1 pipeline_statistics rasterised_triangles)
  expect_number(1 pipeline_statistics fragment_invocations)
  expect_number(0.01 pipeline_statistics fragment_invocations_per_target_pixel)
endif()

# `bench` reports the peak memory of the command it measures: its peak_rss_mib must be within 2 %
# of the peak of `render` (MODE headless) or of `view` (MODE window: the viewer as bench runs it,
# panel off, present mode immediate, time frozen, as many frames), both on the built-in scene at
# the same size with validation on. `render` and `view` report their peak (VmHWM) after every frame
# with VKPHONG_MEMORY_REPORT=1; the last report is compared.
#   cmake -DVKPHONG=<exe> -DMODE=headless|window -DOUT=<prefix> -P bench_memory_check.cmake
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/validation_messages.cmake)

set(size 320x180)
set(warmup 2)
set(frames 4)
set(bench_args bench --validation --size ${size} --bench-frames ${frames} --warmup ${warmup})
if(MODE STREQUAL "window")
  math(EXPR presents "${warmup} + ${frames} + 1") # as bench --window runs the viewer
  set(bench_command xvfb-run -a "${VKPHONG}" ${bench_args} --window)
  set(peer_command xvfb-run -a "${VKPHONG}" view --validation --size ${size} --panel off --present-mode immediate
                   --time 0 --frames ${presents})
else()
  set(bench_command "${VKPHONG}" ${bench_args})
  set(peer_command "${VKPHONG}" render --validation --size ${size} -o "${OUT}_render.png")
endif()

run_checked(bench report ${bench_command})
string(JSON bench_mib GET "${report}" peak_rss_mib)
# MiB with a fraction, as bench prints it, to whole KiB (CMake's arithmetic has integers only).
if(NOT bench_mib MATCHES "^([0-9]+)([.]([0-9]*))?")
  message(FATAL_ERROR "peak_rss_mib is not a number: ${bench_mib}")
endif()
string(SUBSTRING "${CMAKE_MATCH_3}0000" 0 4 fraction)
math(EXPR bench_kib "${CMAKE_MATCH_1} * 1024 + (1${fraction} - 10000) * 1024 / 10000")

execute_process(COMMAND ${CMAKE_COMMAND} -E env VKPHONG_MEMORY_REPORT=1 ${peer_command}
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "${peer_command} exited ${code}:\n${out}${err}")
endif()
fail_on_validation_messages("${out}${err}" "${MODE} peer")
string(REGEX MATCHALL "peak_kib [0-9]+" peaks "${err}")
list(POP_BACK peaks last)
if(NOT last MATCHES "peak_kib ([0-9]+)")
  message(FATAL_ERROR "no memory report from the peer run:\n${err}")
endif()
set(peer_kib ${CMAKE_MATCH_1})

math(EXPR difference "${bench_kib} - ${peer_kib}")
if(difference LESS 0)
  math(EXPR difference "-(${difference})")
endif()
math(EXPR bound "${peer_kib} * 2 / 100")
message(STATUS "bench ${bench_kib} KiB, ${MODE} peer ${peer_kib} KiB: ${difference} KiB apart (at most ${bound})")
if(difference GREATER bound)
  message(FATAL_ERROR "bench's peak (${bench_kib} KiB) is not within 2 % of the peer's (${peer_kib} KiB):\n${report}")
endif()

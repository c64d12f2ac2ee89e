# vkphong render onto paths that are not plain files, end to end:
#   CASE=devices  -o /dev/full: exit 2, one error line (ENOSPC); -o /dev/null: exit 0; both stay devices
#   CASE=fifo     a FIFO with a reader gets exactly the PNG of the same render to a file; a reader
#                 that quits after one byte makes it exit 2 with "Broken pipe"
#   CASE=sigterm, CASE=sigint   the signal mid-sequence: exit 143 / 130 with one error line; every
#                 frame it reports is a complete PNG and no temporary file is left
#   CASE=long_frame  SIGTERM during a frame that would take minutes (tests/tools/long_frame_model.py)
#                 ends it a second later: exit 143, one error line, no output or temporary file
#   cmake -DVKPHONG=<exe> -DOUT=<scratch dir> -DCASE=<case> -P output_paths.cmake
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/validation_messages.cmake)
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})

# run(CODE STDERR_REGEX SHELL_SCRIPT): runs the script with sh in OUT ($V is vkphong); it must exit
# CODE, and its stderr must match STDERR_REGEX in full.
function(run code stderr_regex script)
  execute_process(COMMAND sh -c "${script}" WORKING_DIRECTORY ${OUT}
                  RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(report "script: ${script}\nexit code: ${result}\nstdout:\n${out}\nstderr:\n${err}")
  if(NOT result STREQUAL "${code}")
    message(FATAL_ERROR "expected exit code ${code}\n${report}")
  endif()
  if(NOT err MATCHES "^${stderr_regex}$")
    message(FATAL_ERROR "stderr does not match '^${stderr_regex}$'\n${report}")
  endif()
  fail_on_validation_messages("${out}${err}" "${script}")
  set(err "${err}" PARENT_SCOPE)
endfunction()
set(V "V='${VKPHONG}'; ")

if(CASE STREQUAL "devices")
  run(2 "error: /dev/full: cannot write file \\(No space left on device\\)\n"
      "${V}exec \"$V\" render --validation --size 32x32 -o /dev/full")
  run(0 "" "${V}exec \"$V\" render --validation --size 32x32 -o /dev/null")
  run(0 "" "test -c /dev/full && test -c /dev/null")
elseif(CASE STREQUAL "fifo")
  run(0 "" "${V}\"$V\" render --size 64x64 -o ref.png && mkfifo pipe || exit 1
      cat pipe > got.png & \"$V\" render --size 64x64 -o pipe; code=$?; wait; exit $code")
  file(SHA256 ${OUT}/ref.png expected)
  file(SHA256 ${OUT}/got.png got)
  if(NOT got STREQUAL expected)
    message(FATAL_ERROR "the FIFO's reader did not get the PNG bytes ${OUT}/ref.png has")
  endif()
  # 1280x720 makes a PNG well over a pipe's 64 KiB, so the writer is still writing when the reader goes.
  run(2 "error: pipe: cannot write file \\(Broken pipe\\)\n"
      "${V}head -c 1 pipe > /dev/null & \"$V\" render --size 1280x720 -o pipe; code=$?; wait; exit $code")
elseif(CASE STREQUAL "sigterm" OR CASE STREQUAL "sigint")
  if(CASE STREQUAL "sigterm")
    set(signal TERM)
    set(code 143)
  else()
    set(signal INT)
    set(code 130)
  endif()
  # env --default-signal: a background job of a non-interactive shell starts with SIGINT ignored,
  # which vkphong (like any program) keeps.
  file(MAKE_DIRECTORY ${OUT}/frames)
  run(${code} "error: stopped by SIG${signal} after ([0-9]+) of 100000 frames\n"
      "${V}env --default-signal=INT \"$V\" render --size 32x32 --frames 100000 -o frames/f_%06d.png > stdout.txt 2> stderr.txt &
       pid=$!; i=0
       while [ ! -e frames/f_000005.png ] && [ $i -lt 1000 ]; do sleep 0.02; i=$((i + 1)); done
       kill -${signal} $pid; wait $pid; code=$?; cat stderr.txt >&2; exit $code")
  string(REGEX MATCH "after ([0-9]+) of" _ "${err}")
  set(frames ${CMAKE_MATCH_1})
  file(STRINGS ${OUT}/stdout.txt wrote REGEX "^wrote frames/f_[0-9]+\\.png$")
  list(LENGTH wrote reported)
  file(GLOB left RELATIVE ${OUT}/frames ${OUT}/frames/*)
  list(LENGTH left count)
  if(NOT reported EQUAL frames OR NOT count EQUAL frames OR frames LESS 6)
    message(FATAL_ERROR "stopped after ${frames} frames, reported ${reported}, left ${count} files: ${left}")
  endif()
  foreach(name IN LISTS left)
    if(NOT name MATCHES "^f_[0-9]+\\.png$")
      message(FATAL_ERROR "left behind: frames/${name}")
    endif()
  endforeach()
  # Every frame it wrote is a complete PNG.
  run(0 "" "${V}for f in frames/*.png; do \"$V\" diff \"$f\" \"$f\" > /dev/null || exit 1; done")
elseif(CASE STREQUAL "long_frame")
  # The signal must come after loading (a signal then ends the process with no message, as the
  # docs say), so it is sent later on each try until the error line shows it came during the frame
  # (the shell's own "Terminated" for an earlier try goes to /dev/null).
  run(143 "error: stopped by SIGTERM while drawing a frame \\(not finished 1 s after the signal\\)\n"
      "${V}python3 '${CMAKE_CURRENT_LIST_DIR}/long_frame_model.py' long.gltf || exit 1
       for delay in 2 4 8 16 32; do
         \"$V\" render --validation long.gltf --size 256x256 -o long.png 2> stderr.txt &
         pid=$!; sleep $delay; kill -TERM $pid; wait $pid 2> /dev/null; code=$?
         [ -s stderr.txt ] && break
       done
       cat stderr.txt >&2; rm stderr.txt long.gltf; [ -z \"$(ls -A)\" ] || { ls -A >&2; exit 1; }; exit $code")
else()
  message(FATAL_ERROR "output_paths.cmake: unknown CASE '${CASE}'")
endif()

# A frame of an animated --frames sequence is the frame of the same --time rendered alone, byte
# for byte (the pose depends on the time only).
#
#   cmake -DVKPHONG=<exe> -DMODEL=<animated model> -DOUT=<prefix> -P animation_sequence.cmake
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/validation_messages.cmake)

# Frames at 0.5, 0.75 and 1.0 s; the last is compared with --time 1.0 alone.
foreach(args "--time;0.5;--frames;3;--fps;4;-o;${OUT}_%d.png" "--time;1.0;-o;${OUT}_alone.png")
  execute_process(COMMAND "${VKPHONG}" render "${MODEL}" --validation --size 96x64 ${args}
                  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "render ${args} exited ${code}:\n${out}${err}")
  endif()
  fail_on_validation_messages("${out}${err}" "render ${args}")
endforeach()
execute_process(COMMAND "${CMAKE_COMMAND}" -E compare_files "${OUT}_2.png" "${OUT}_alone.png" RESULT_VARIABLE same)
if(NOT same EQUAL 0)
  message(FATAL_ERROR "frame 2 of the sequence differs from --time 1.0 alone: ${OUT}_2.png ${OUT}_alone.png")
endif()
execute_process(COMMAND "${CMAKE_COMMAND}" -E compare_files "${OUT}_0.png" "${OUT}_2.png" RESULT_VARIABLE same)
if(same EQUAL 0)
  message(FATAL_ERROR "frames 0 and 2 are the same: the model did not move")
endif()

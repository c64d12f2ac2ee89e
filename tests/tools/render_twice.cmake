# Renders the same frame twice with validation on and checks the contract of a headless render:
# exit 0 and no validation message in the output, a PNG of the requested size, and the same bytes
# both times (headless output is deterministic).
#
#   cmake -DVKPHONG=<exe> -DOUT=<prefix> -DWIDTH=W -DHEIGHT=H -P render_twice.cmake
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/validation_messages.cmake)

foreach(run a b)
  set(png "${OUT}_${run}.png")
  file(REMOVE "${png}")
  execute_process(COMMAND "${VKPHONG}" render --validation --size ${WIDTH}x${HEIGHT} --time 1.5 -o "${png}"
                  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "render exited ${code}:\n${out}${err}")
  endif()
  fail_on_validation_messages("${out}${err}" "render ${run}")
  # IHDR: width and height are the big-endian words at byte 16 and 20.
  file(READ "${png}" header LIMIT 24 HEX)
  string(SUBSTRING "${header}" 32 8 width_hex)
  string(SUBSTRING "${header}" 40 8 height_hex)
  math(EXPR width "0x${width_hex}")
  math(EXPR height "0x${height_hex}")
  if(NOT width EQUAL WIDTH OR NOT height EQUAL HEIGHT)
    message(FATAL_ERROR "${png} is ${width}x${height}, expected ${WIDTH}x${HEIGHT}")
  endif()
endforeach()
execute_process(COMMAND "${CMAKE_COMMAND}" -E compare_files "${OUT}_a.png" "${OUT}_b.png" RESULT_VARIABLE same)
if(NOT same EQUAL 0)
  message(FATAL_ERROR "two renders of the same frame differ: ${OUT}_a.png ${OUT}_b.png")
endif()

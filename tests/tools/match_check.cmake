# Renders a compressed model and its uncompressed original at the same settings and requires the
# two images to match within what quantisation may move (tests/cmake/corpus_ext.cmake's table).
#
#   cmake -DVKPHONG_EXE=<vkphong> -DNAME=<case> -DCOMPRESSED=<file> -DORIGINAL=<file> -DWORK_DIR=<dir>
#         -P tests/tools/match_check.cmake
#
# Both renders and the heatmap stay in WORK_DIR when the images differ (their paths are printed)
# and are deleted when they match.
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/render_checked.cmake)

foreach(required VKPHONG_EXE NAME COMPRESSED ORIGINAL WORK_DIR)
  if(NOT DEFINED ${required})
    message(FATAL_ERROR "match_check.cmake: -D${required}=... is required")
  endif()
endforeach()

# The settings of the helmet's golden (tests/scenes/damaged_helmet.json): the camera fitted to
# the model, all three light kinds. Quantised vertices move the silhouette by a fraction of a
# pixel, which costs edge pixels but not PSNR or SSIM (the Draco files reach >= 42 dB, 0.997).
set(render_args render --size 256x256 --time 2 --validation)
set(thresholds --min-psnr 40 --min-ssim 0.99)

file(MAKE_DIRECTORY "${WORK_DIR}")
set(compressed_png "${WORK_DIR}/${NAME}.png")
set(original_png "${WORK_DIR}/${NAME}.original.png")
set(heatmap "${WORK_DIR}/${NAME}.heatmap.png")
render_checked("${NAME}" "${compressed_png}" ${render_args} "${COMPRESSED}")
render_checked("${NAME} (original)" "${original_png}" ${render_args} "${ORIGINAL}")
execute_process(COMMAND "${VKPHONG_EXE}" diff "${compressed_png}" "${original_png}" --heatmap "${heatmap}"
                        ${thresholds}
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${NAME}: ${COMPRESSED} against ${ORIGINAL}\n${out}${err}")
if(code STREQUAL "0")
  file(REMOVE "${compressed_png}" "${original_png}" "${heatmap}")
elseif(code STREQUAL "1")
  message(FATAL_ERROR "${NAME}: the compressed model does not render like its original\n"
                      "  compressed: ${compressed_png}\n  original:   ${original_png}\n  heatmap:    ${heatmap}")
else()
  message(FATAL_ERROR "${NAME}: diff could not compare (exit ${code})")
endif()

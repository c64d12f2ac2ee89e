# Renders one golden case (a tests/scenes/*.json descriptor) and compares it with its golden PNG.
# One script does it for CTest (tests/cmake/golden.cmake) and for tools/update-goldens.sh, so the
# command line a descriptor stands for and the thresholds are written down once.
#
#   cmake -DVKPHONG_EXE=<vkphong> -DSOURCE_DIR=<repo root> -DDESCRIPTOR=<tests/scenes/NAME.json>
#         -DWORK_DIR=<dir> [-DMODE=check|render|compare|repeat] [-DACTUAL=<png>]
#         [-DCORPUS_DIR=<corpus folder>] [-DCROSS_DRIVER=ON] -P tests/tools/golden_check.cmake
#
# MODE check (default): render into WORK_DIR/NAME.png, compare with the golden; on success both
#   it and the heatmap are deleted, on failure they stay and their paths are printed.
# MODE render: only render, into ACTUAL (default WORK_DIR/NAME.png).
# MODE compare: compare ACTUAL with the golden, heatmap in WORK_DIR/NAME.heatmap.png; never
#   fails on a difference, only reports it (update-goldens.sh shows what a new golden changes).
# MODE repeat: render twice and require identical bytes (rendering is deterministic on one
#   Mesa build; the thresholds below exist for other builds, not for noise within one).
#
# Descriptor keys (all optional but size): model (relative to the repo root, where a corpus model
# is "../shared/corpus/..." and stands for CORPUS_DIR/... when CORPUS_DIR is given; none: the
# built-in scene), size "WxH", time, scene (scene file, relative to the repo root), lights, shading,
# debug, samples (MSAA, default 1), shadows ("on", "off" or light kinds such as "dir,spot"),
# recompute_tangents (bool); cross_driver_bad_share (the largest share of pixels more than 8 levels
# off when another driver than the goldens' renders the case: the render is then made with
# CROSS_DRIVER=ON, and the bound comes from tools/cross_driver.py's table, docs/drivers.md); and
# for cross-checks compare_with (the golden of another case,
# instead of NAME's own) and expect ("match", the default, or "differ": the diff must
# exit 1, so a change the thresholds must catch is proven caught).
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/render_checked.cmake)

# Measured on lavapipe (README, golden images): moving --time by 1e-5 s, the size of the float
# noise another Mesa/LLVM could add, leaves at most 1 pixel in 50000 over 8 levels and PSNR
# >= 74 dB; even 1e-3 s (visible sub-pixel motion) stays under 0.09% bad pixels, PSNR >= 41.8 dB,
# SSIM >= 0.9986. The weakest real change the negative tests make (Blinn instead of Phong)
# has 1.3% bad pixels; a missing light 10% or more. No --max-channel: one pixel whose edge
# coverage flips changes by up to 255, so it measures luck, not correctness.
set(GOLDEN_THRESHOLDS --threshold 8 --max-bad-share 0.005 --min-psnr 36 --min-ssim 0.99)

foreach(required VKPHONG_EXE SOURCE_DIR DESCRIPTOR WORK_DIR)
  if(NOT DEFINED ${required})
    message(FATAL_ERROR "golden_check.cmake: -D${required}=... is required")
  endif()
endforeach()
if(NOT DEFINED MODE)
  set(MODE check)
endif()

get_filename_component(name "${DESCRIPTOR}" NAME_WE)
file(READ "${DESCRIPTOR}" json)
string(JSON kind ERROR_VARIABLE json_error TYPE "${json}")
if(json_error OR NOT kind STREQUAL "OBJECT")
  message(FATAL_ERROR "${DESCRIPTOR}: not a JSON object ${json_error}")
endif()

# Unknown keys are an error, as in scene files: a typo must not silently render the default.
set(known model size time scene lights shading debug samples shadows recompute_tangents cross_driver_bad_share
          compare_with expect)
string(JSON count LENGTH "${json}")
math(EXPR last "${count} - 1")
foreach(i RANGE ${last})
  string(JSON key MEMBER "${json}" ${i})
  if(NOT key IN_LIST known)
    message(FATAL_ERROR "${DESCRIPTOR}: unknown key '${key}' (known: ${known})")
  endif()
endforeach()

# get(VAR KEY): the string value of KEY, or empty when the descriptor lacks it.
macro(get var key)
  string(JSON ${var} ERROR_VARIABLE missing GET "${json}" ${key})
  if(missing)
    set(${var} "")
  endif()
endmacro()

get(model model)
get(size size)
get(time time)
get(scene scene)
get(lights lights)
get(shading shading)
get(debug debug)
get(samples samples)
get(shadows shadows)
get(recompute recompute_tangents)
get(compare_with compare_with)
get(expect expect)
get(cross_driver_bad_share cross_driver_bad_share)
if(NOT size)
  message(FATAL_ERROR "${DESCRIPTOR}: 'size' is required (keep it small, e.g. 320x180)")
endif()
if(NOT expect)
  set(expect match)
elseif(NOT expect MATCHES "^(match|differ)$")
  message(FATAL_ERROR "${DESCRIPTOR}: expect must be \"match\" or \"differ\", not \"${expect}\"")
endif()
if(expect STREQUAL "differ" AND NOT compare_with)
  message(FATAL_ERROR "${DESCRIPTOR}: expect \"differ\" needs compare_with (a case cannot differ from itself)")
endif()
if(NOT compare_with)
  set(compare_with "${name}")
endif()
# Another driver than the goldens': the case's own measured bound on bad pixels, the rest as
# above. A differ case keeps the same-driver thresholds, which its change must still exceed.
if(CROSS_DRIVER AND expect STREQUAL "match")
  if(cross_driver_bad_share STREQUAL "")
    message(FATAL_ERROR "${DESCRIPTOR}: no cross_driver_bad_share for a render by another driver; "
                        "measure it with tools/cross_driver.py")
  endif()
  set(GOLDEN_THRESHOLDS --threshold 8 --max-bad-share ${cross_driver_bad_share} --min-psnr 36 --min-ssim 0.99)
endif()
set(golden "${SOURCE_DIR}/tests/golden/${compare_with}.png")

set(render_args render)
if(model MATCHES "^\\.\\./shared/corpus/(.*)" AND CORPUS_DIR)
  list(APPEND render_args "${CORPUS_DIR}/${CMAKE_MATCH_1}")
elseif(model)
  list(APPEND render_args "${SOURCE_DIR}/${model}")
endif()
list(APPEND render_args --size ${size})
if(NOT time STREQUAL "")
  list(APPEND render_args --time ${time})
endif()
if(scene)
  list(APPEND render_args --scene "${SOURCE_DIR}/${scene}")
endif()
foreach(option lights shading debug samples shadows)
  if(NOT "${${option}}" STREQUAL "") # not if(${option}): "off" is a value here, not CMake's false
    list(APPEND render_args --${option} ${${option}})
  endif()
endforeach()
if(recompute)
  list(APPEND render_args --recompute-tangents)
endif()
# Goldens are only worth having from a clean run: exit 3 on a validation message the layer counts,
# and any message line in the output fails the render too.
list(APPEND render_args --validation)

if(NOT DEFINED ACTUAL)
  set(ACTUAL "${WORK_DIR}/${name}.png")
endif()
set(heatmap "${WORK_DIR}/${name}.heatmap.png")
file(MAKE_DIRECTORY "${WORK_DIR}")

function(render output)
  render_checked("${name}" "${output}" ${render_args})
endfunction()

# compare(CODE_VAR OUTPUT_VAR): vkphong diff of ACTUAL against the golden, with the heatmap.
function(compare code_var output_var)
  if(NOT EXISTS "${golden}")
    message(FATAL_ERROR "${name}: no golden ${golden}; create it with tools/update-goldens.sh "
                        "and look at it before committing")
  endif()
  execute_process(COMMAND "${VKPHONG_EXE}" diff "${ACTUAL}" "${golden}" --heatmap "${heatmap}"
                          ${GOLDEN_THRESHOLDS}
                  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(${code_var} "${code}" PARENT_SCOPE)
  set(${output_var} "${out}${err}" PARENT_SCOPE)
endfunction()

if(MODE STREQUAL "render")
  render("${ACTUAL}")
elseif(MODE STREQUAL "compare")
  compare(code out)
  if(code STREQUAL "2")
    message(FATAL_ERROR "${name}: diff could not compare:\n${out}")
  endif()
  message("${out}heatmap: ${heatmap}")
elseif(MODE STREQUAL "repeat")
  render("${WORK_DIR}/${name}.first.png")
  render("${WORK_DIR}/${name}.second.png")
  execute_process(COMMAND "${CMAKE_COMMAND}" -E compare_files "${WORK_DIR}/${name}.first.png"
                          "${WORK_DIR}/${name}.second.png" RESULT_VARIABLE code)
  if(NOT code STREQUAL "0")
    message(FATAL_ERROR "${name}: two renders of the same scene differ: ${WORK_DIR}/${name}.first.png "
                        "vs ${WORK_DIR}/${name}.second.png (rendering is meant to be deterministic)")
  endif()
  file(REMOVE "${WORK_DIR}/${name}.first.png" "${WORK_DIR}/${name}.second.png")
  message("${name}: two renders are byte-identical")
elseif(MODE STREQUAL "check")
  render("${ACTUAL}")
  compare(code out)
  message("${name}: against ${golden}, expected to ${expect}\n${out}")
  if(code STREQUAL "0" AND expect STREQUAL "match")
    file(REMOVE "${ACTUAL}" "${heatmap}")
  elseif(code STREQUAL "1" AND expect STREQUAL "differ")
    file(REMOVE "${ACTUAL}" "${heatmap}")
    message("${name}: differs from ${compare_with} as it must")
  elseif(code STREQUAL "1")
    message(FATAL_ERROR "${name}: differs from the golden beyond the thresholds\n"
                        "  actual:  ${ACTUAL}\n  heatmap: ${heatmap}\n  golden:  ${golden}\n"
                        "If the change is intended, run tools/update-goldens.sh ${name} and look at the heatmap.")
  elseif(code STREQUAL "0")
    message(FATAL_ERROR "${name}: expected to differ from ${compare_with} but passed the thresholds, "
                        "so they would not catch this change\n  actual:  ${ACTUAL}\n  heatmap: ${heatmap}")
  else()
    message(FATAL_ERROR "${name}: diff could not compare (exit ${code})")
  endif()
else()
  message(FATAL_ERROR "golden_check.cmake: MODE must be check, render, compare or repeat, not '${MODE}'")
endif()

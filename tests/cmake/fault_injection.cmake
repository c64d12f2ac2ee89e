# Each Vulkan call of a whole headless render and of a whole viewer run (start, frames, a
# screenshot, shutdown) is made to fail in turn; every run must fail cleanly with nothing left
# alive (tests/tools/fault_injection.cmake). Each sweep is split into FAULT_SHARDS tests that
# CTest runs in parallel (fault_injection.render.0 has calls 4, 8, ...). The Release build fails
# every call; sanitizer builds, where a run costs four times as much, fail a quarter of them
# (SAMPLE 4: the calls N with N mod 16 below 4, runs of neighbouring calls) with LeakSanitizer on
# (VKPHONG_LSAN_VULKAN_ENVIRONMENT in tests/CMakeLists.txt): the error paths are the Release
# sweep's to prove, the sample is for memory errors and leaks on them.
set(FAULT_OUT ${CMAKE_CURRENT_BINARY_DIR}/fault_injection)
set(FAULT_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/tools/fault_injection.cmake)
set(FAULT_SHARDS 4)
set(FAULT_SAMPLE 1)
if(VKPHONG_SANITIZE)
  set(FAULT_SAMPLE 4)
endif()
math(EXPR last_shard "${FAULT_SHARDS} - 1")
set(display 80)
# Every other driver sweeps a quarter too (SAMPLE 4, as DRIVER.fault_injection.*): the error paths
# are vkphong's and lavapipe's full sweep proves them; the sample shows that another driver's
# objects are also all released after a failure.
foreach(driver "" ${VKPHONG_TWIN_DRIVERS})
  set(prefix "")
  set(sample ${FAULT_SAMPLE})
  if(driver)
    set(prefix ${driver}.)
    set(sample 4)
  endif()
  foreach(shard RANGE ${last_shard})
    set(out ${FAULT_OUT}/${prefix}${shard})
    file(MAKE_DIRECTORY ${out})
    set(sweep -DSHARDS=${FAULT_SHARDS} -DSHARD=${shard} -DSAMPLE=${sample})
    set(render ${prefix}fault_injection.render.${shard})
    set(view ${prefix}fault_injection.view.${shard})
    add_test(NAME ${render}
      COMMAND ${CMAKE_COMMAND} -DOUTPUT=${out}/render.png ${sweep} -P ${FAULT_SCRIPT}
              -- ${VKPHONG_EXE} render --validation --size 32x32 -o ${out}/render.png)
    # One X server per shard for its whole sweep (xvfb-run per run would cost a second each), on a
    # display number of its own: xvfb-run -a probes for a free one, which races when two start at
    # once (the other viewer tests hold RESOURCE_LOCK xvfb instead).
    add_test(NAME ${view}
      COMMAND xvfb-run -n ${display} ${CMAKE_COMMAND} -DOUTPUT=${out}/view.png ${sweep} -P ${FAULT_SCRIPT}
              -- ${VKPHONG_EXE} view --validation --size 64x48 --frames 3 --screenshot ${out}/view.png)
    math(EXPR display "${display} + 1")
    set_tests_properties(${render} ${view} PROPERTIES TIMEOUT 1500)
    if(VKPHONG_SANITIZE)
      set_tests_properties(${render} ${view} PROPERTIES ENVIRONMENT "${VKPHONG_LSAN_VULKAN_ENVIRONMENT}")
    endif()
    vkphong_on_driver("${driver}" ${render} ${view})
  endforeach()
endforeach()

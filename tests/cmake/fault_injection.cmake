# Each Vulkan call of a whole headless render and of a whole viewer run (start, frames, a
# screenshot, shutdown) is made to fail in turn; every run must fail cleanly with nothing left
# alive (tests/tools/fault_injection.cmake). In sanitizer builds LeakSanitizer is on
# (VKPHONG_LSAN_VULKAN_ENVIRONMENT in tests/CMakeLists.txt).
set(FAULT_OUT ${CMAKE_CURRENT_BINARY_DIR}/fault_injection)
file(MAKE_DIRECTORY ${FAULT_OUT})
set(FAULT_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/tools/fault_injection.cmake)

add_test(NAME fault_injection.render
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${FAULT_OUT}/render.png -P ${FAULT_SCRIPT}
          -- ${VKPHONG_EXE} render --validation --size 32x32 -o ${FAULT_OUT}/render.png)
# One X server for the whole sweep (xvfb-run per run would cost a second each).
add_test(NAME fault_injection.view
  COMMAND xvfb-run -a ${CMAKE_COMMAND} -DOUTPUT=${FAULT_OUT}/view.png -P ${FAULT_SCRIPT}
          -- ${VKPHONG_EXE} view --validation --size 64x48 --frames 3 --screenshot ${FAULT_OUT}/view.png)
set_tests_properties(fault_injection.view PROPERTIES RESOURCE_LOCK xvfb)
set_tests_properties(fault_injection.render fault_injection.view PROPERTIES TIMEOUT 1500)
if(VKPHONG_SANITIZE)
  set_tests_properties(fault_injection.render fault_injection.view PROPERTIES ENVIRONMENT
    "${VKPHONG_LSAN_VULKAN_ENVIRONMENT}")
endif()

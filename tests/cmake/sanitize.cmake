# Sanitizer builds only: one headless render under LeakSanitizer. lavapipe and the validation
# layer are preloaded so that the loader's dlclose at vkDestroyInstance does not turn their
# one-time allocations into "<unknown module>" leaks; tests/sanitizers/lsan.supp names the one
# the validation layer keeps.
if(VKPHONG_SANITIZE)
  set(driver_dir /usr/lib/x86_64-linux-gnu)
  add_test(NAME sanitize.render_without_leaks
    COMMAND ${VKPHONG_EXE} render --validation --size 160x90 -o ${CMAKE_CURRENT_BINARY_DIR}/sanitize_render.png)
  set_tests_properties(sanitize.render_without_leaks PROPERTIES ENVIRONMENT
    "LD_PRELOAD=${driver_dir}/libvulkan_lvp.so ${driver_dir}/libVkLayer_khronos_validation.so;ASAN_OPTIONS=detect_leaks=1:verify_asan_link_order=0;LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/sanitizers/lsan.supp")
endif()

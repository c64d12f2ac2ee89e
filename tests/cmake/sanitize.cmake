# Sanitizer builds only: one headless render under LeakSanitizer
# (VKPHONG_LSAN_VULKAN_ENVIRONMENT in tests/CMakeLists.txt).
if(VKPHONG_SANITIZE)
  add_test(NAME sanitize.render_without_leaks
    COMMAND ${VKPHONG_EXE} render --validation --size 160x90 -o ${CMAKE_CURRENT_BINARY_DIR}/sanitize_render.png)
  set_tests_properties(sanitize.render_without_leaks PROPERTIES ENVIRONMENT "${VKPHONG_LSAN_VULKAN_ENVIRONMENT}")
endif()

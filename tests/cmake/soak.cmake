# Short soaks: a few hundred frames with VKPHONG_MEMORY_REPORT=1; the peak memory after
# the last frame may exceed that after frame 100 by less than 5 MiB (tests/tools/memory_growth.cmake).
# Not timed. The long runs are tools/soak.sh (figures in BENCHMARKS.md).
set(SOAK_OUT ${CMAKE_CURRENT_BINARY_DIR}/soak)
file(MAKE_DIRECTORY ${SOAK_OUT})
set(SOAK_CHECK ${CMAKE_CURRENT_SOURCE_DIR}/tools/memory_growth.cmake)
# Under ASan the soaks run for the sanitizers' checks only: its quarantine keeps freed memory
# (hundreds of MiB), so the peak grows whatever the code does.
set(SOAK_LIMIT 5120)
if(VKPHONG_SANITIZE)
  set(SOAK_LIMIT none)
endif()

add_test(NAME soak.headless
  COMMAND ${CMAKE_COMMAND} -DNAME=soak.headless -DEXPECT_CODE=0 -DLIMIT_KIB=${SOAK_LIMIT} -P ${SOAK_CHECK}
          -- ${VKPHONG_EXE} render --validation --size 64x64 --frames 400 -o ${SOAK_OUT}/headless_%03d.png)
vkphong_needs_corpus(soak.helmet)
if(VKPHONG_CORPUS_DIR)
  add_test(NAME soak.helmet
    COMMAND ${CMAKE_COMMAND} -DNAME=soak.helmet -DEXPECT_CODE=0 -DLIMIT_KIB=${SOAK_LIMIT} -P ${SOAK_CHECK}
            -- ${VKPHONG_EXE} render --validation --size 640x360 --frames 200 -o ${SOAK_OUT}/helmet_%03d.png
               ${VKPHONG_CORPUS_DIR}/valid/gdlynx_DamagedHelmet_gltf/DamagedHelmet.gltf)
endif()
# Every 10 frames the next of resize, minimise, scene reload (R), shader reload (Ctrl+R) and a
# screenshot (P, into the working folder): six rounds of the cycle.
add_test(NAME soak.viewer
  COMMAND ${CMAKE_COMMAND} -DNAME=soak.viewer -DEXPECT_CODE=0 -DLIMIT_KIB=${SOAK_LIMIT} -DWORK_DIR=${SOAK_OUT} -P ${SOAK_CHECK}
          "-DEXPECT_OUTPUT=\nreloaded\n;\nshaders reloaded from;wrote vkphong-screenshot-290.png"
          -- xvfb-run -a ${VKPHONG_EXE} view --validation --size 320x180 --frames 300 --cycle-every 10
             --shader-dir ${CMAKE_SOURCE_DIR}/shaders_glsl)
set_tests_properties(soak.viewer PROPERTIES RESOURCE_LOCK xvfb TIMEOUT 300)

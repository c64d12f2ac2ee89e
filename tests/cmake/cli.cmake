# The command-line contract of docs/command-line.md: headless render output, exit codes and messages.
set(CLI_OUT ${CMAKE_CURRENT_BINARY_DIR}/cli)
file(MAKE_DIRECTORY ${CLI_OUT})

add_test(NAME cli.render_deterministic
  COMMAND ${CMAKE_COMMAND} -DVKPHONG=${VKPHONG_EXE} -DOUT=${CLI_OUT}/default -DWIDTH=320 -DHEIGHT=200
          -P ${CMAKE_CURRENT_SOURCE_DIR}/tools/render_twice.cmake)

# vkphong_cli_failure(NAME CODE STDERR_TEXT ARGS...): the command must exit CODE, print the text on
# stderr and write no PNG.
function(vkphong_cli_failure name code text)
  add_test(NAME cli.${name}
    COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=${code} "-DEXPECT_STDERR_TEXT=${text}"
            -DEXPECT_NO_FILE=${CLI_OUT}/${name}.png -P ${VKPHONG_EXPECT} -- ${ARGN})
endfunction()

vkphong_cli_failure(no_device 4 "apt-get install mesa-vulkan-drivers"
  ${CMAKE_COMMAND} -E env VK_ICD_FILENAMES=${CLI_OUT}/missing_icd.json -- ${VKPHONG_EXE} render -o ${CLI_OUT}/no_device.png)
vkphong_cli_failure(no_such_device 4 "--device no-such-gpu: no usable device matches"
  ${VKPHONG_EXE} render --device no-such-gpu -o ${CLI_OUT}/no_such_device.png)
# Out of device memory (an artificial budget far below the helmet's textures) is a Vulkan failure:
# exit 4 with a message, nothing written, and no object leaked (validation is on).
vkphong_needs_corpus(cli.out_of_device_memory)
if(VKPHONG_CORPUS_DIR)
  vkphong_cli_failure(out_of_device_memory 4 "out of device memory"
    ${VKPHONG_EXE} render --validation --memory-budget 32
    ${VKPHONG_CORPUS_DIR}/valid/gdlynx_DamagedHelmet_gltf/DamagedHelmet.gltf -o ${CLI_OUT}/out_of_device_memory.png)
  vkphong_twin(cli.out_of_device_memory)
endif()
vkphong_cli_failure(unknown_option 2 "error: The following argument was not expected: --bogus"
  ${VKPHONG_EXE} render --bogus -o ${CLI_OUT}/unknown_option.png)
vkphong_cli_failure(no_subcommand 2 "error: A subcommand is required" ${VKPHONG_EXE})
vkphong_cli_failure(bad_size 2 "error: --size: expected WxH such as 1280x720, got 'big'"
  ${VKPHONG_EXE} render --size big -o ${CLI_OUT}/bad_size.png)
vkphong_cli_failure(zero_size 2 "error: --size: 0x0 is out of range" ${VKPHONG_EXE} render --size 0x0 -o ${CLI_OUT}/zero_size.png)
vkphong_cli_failure(bad_shading 2 "--shading: toon not in {phong,blinn,pbr}"
  ${VKPHONG_EXE} render --shading toon -o ${CLI_OUT}/bad_shading.png)
vkphong_cli_failure(missing_environment 2 "error: ${CLI_OUT}/missing.hdr: cannot read file"
  ${VKPHONG_EXE} render --shading pbr --environment ${CLI_OUT}/missing.hdr -o ${CLI_OUT}/missing_environment.png)
# A 40-byte header claiming 16384x8192: refused before stb_image allocates 2 GiB for it.
file(WRITE ${CLI_OUT}/huge.hdr "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 8192 +X 16384\n")
vkphong_cli_failure(huge_environment 2
  "error: ${CLI_OUT}/huge.hdr: image too large (16384x8192; at most 16384 a side and 33554432 pixels)"
  ${VKPHONG_EXE} render --shading pbr --environment ${CLI_OUT}/huge.hdr -o ${CLI_OUT}/huge_environment.png)
# A 1 KB Draco box whose texture-coordinate orientation count says 2^31 - 1: libdraco's request
# for the table is refused (before, it filled 256 MiB bit by bit: seconds from a kilobyte).
vkphong_cli_failure(draco_orientation_count 2
  "KHR_draco_mesh_compression: a count in the Draco data exceeds what it holds: libdraco asked for 268435456 bytes, past the 16804096 that 840 decoded bytes allow"
  ${VKPHONG_EXE} render ${CMAKE_CURRENT_SOURCE_DIR}/fuzz-regressions/gltf_glb/draco_texcoord_orientations.glb
  -o ${CLI_OUT}/draco_orientation_count.png)
vkphong_cli_failure(png_environment 2 "environments/sky.scene.json: not a Radiance HDR image (no #?RADIANCE or #?RGBE header)"
  ${VKPHONG_EXE} render --shading pbr --environment ${CMAKE_CURRENT_SOURCE_DIR}/data/environments/sky.scene.json
  -o ${CLI_OUT}/png_environment.png)
vkphong_cli_failure(bad_shading_bench 2 "--shading: foo not in {phong,blinn,pbr}"
  ${VKPHONG_EXE} bench --shading foo)
vkphong_cli_failure(bad_shading_view 2 "--shading: foo not in {phong,blinn,pbr}"
  ${VKPHONG_EXE} view --shading foo)
vkphong_cli_failure(bad_debug 2 "error: --debug: unknown view 'depth'"
  ${VKPHONG_EXE} render --debug depth -o ${CLI_OUT}/bad_debug.png)
vkphong_cli_failure(bad_lights 2 "error: --lights: unknown light kind 'sun'"
  ${VKPHONG_EXE} render --lights dir,sun -o ${CLI_OUT}/bad_lights.png)
vkphong_cli_failure(bad_shadows 2 "error: --shadows: unknown light kind 'sun' (expected dir, point, spot)"
  ${VKPHONG_EXE} render --shadows dir,sun -o ${CLI_OUT}/bad_shadows.png)
vkphong_cli_failure(frames_without_pattern 2 "error: --output: with --frames 3 the path needs one %d-style frame number"
  ${VKPHONG_EXE} render --frames 3 -o ${CLI_OUT}/frames_without_pattern.png)
vkphong_cli_failure(missing_model 2 "missing.gltf"
  ${VKPHONG_EXE} render ${CLI_OUT}/missing.gltf -o ${CLI_OUT}/missing_model.png)
# The device is made while the model loads; when both fail, the model's error is the one
# reported, as when the load came first.
vkphong_cli_failure(missing_model_and_device 2 "missing.gltf"
  ${VKPHONG_EXE} render ${CLI_OUT}/missing.gltf --device no-such-gpu -o ${CLI_OUT}/missing_model_and_device.png)
vkphong_twin(cli.missing_model)
# -v: the device listing after the load, then each start-up stage with its wall and CPU time and
# the overlap of load and device.
add_test(NAME cli.verbose_stages
  COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=0
          "-DEXPECT_STDERR=^Vulkan devices:\n.*using .*\nstage load: 0[.][0-9] to [0-9.]+ ms [(]wall [0-9.]+ ms, CPU [0-9.]+ ms[)]\n.*stage device: .*stage session: .*stage first_frame: .*stages load and device overlapped [0-9.]+ ms\nupload images: fill staging [0-9.]+ ms [(]CPU [0-9.]+ ms[)], buffer-to-image copies [0-9.]+ ms [(]CPU [0-9.]+ ms[)]\nheap pages: [^\n]+\n$"
          -P ${VKPHONG_EXPECT} -- ${VKPHONG_EXE} render --size 64x64 -v --validation -o ${CLI_OUT}/verbose_stages.png)

# How the heap gets its pages (base/heap.h), as -v's last line says: the kernel's THP mode, the
# user's glibc.malloc.hugetlb (never set by vkphong), the arena count and who chose it (one unless
# the environment says otherwise), and whether large buffers are advised for huge pages.
# Sanitizer builds use their own allocator, and the line says so.
set(thp_modes "")
if(EXISTS /sys/kernel/mm/transparent_hugepage/enabled)
  file(READ /sys/kernel/mm/transparent_hugepage/enabled thp_modes LIMIT 200)
endif()
string(REGEX MATCH "\\[([a-z]+)\\]" thp_mode "${thp_modes}")
set(thp_mode "${CMAKE_MATCH_1}")
if(thp_mode)
  set(heap_kernel "[${thp_mode}]")
else()
  set(heap_kernel "unavailable")
endif()
set(heap_advice "")
if(thp_mode STREQUAL "madvise" OR thp_mode STREQUAL "always")
  set(heap_advice ", large buffers MADV_HUGEPAGE")
endif()
# heap_pages_test(NAME HUGETLB ARENAS ENV...): -v's line when the command runs with ENV.
function(heap_pages_test name hugetlb arenas)
  if(VKPHONG_SANITIZE)
    set(line "glibc.malloc.hugetlb=${hugetlb} (not glibc's allocator)")
  else()
    set(line "glibc.malloc.hugetlb=${hugetlb}, arenas ${arenas}${heap_advice}")
  endif()
  add_test(NAME cli.${name}
    COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=0
            "-DEXPECT_STDERR_TEXT=\nheap pages: kernel transparent huge pages ${heap_kernel}, ${line}\n"
            -P ${VKPHONG_EXPECT} -- ${CMAKE_COMMAND} -E env --unset=GLIBC_TUNABLES --unset=MALLOC_ARENA_MAX
            ${ARGN} ${VKPHONG_EXE} render --size 32x32 -v -o ${CLI_OUT}/${name}.png)
endfunction()
heap_pages_test(heap_pages_default unset "1 (vkphong)")
heap_pages_test(heap_pages_tunables 1 "2 (glibc.malloc.arena_max)"
                GLIBC_TUNABLES=glibc.malloc.hugetlb=1:glibc.malloc.arena_max=2)
heap_pages_test(heap_pages_arena_variable unset "3 (MALLOC_ARENA_MAX)" MALLOC_ARENA_MAX=3)

# A copy whose group id differs from the caller's starts in glibc's secure mode (AT_SECURE), which
# drops environment variables at exec: the program must start once and run as any other.
add_test(NAME cli.secure_mode_copy
  COMMAND ${CMAKE_COMMAND} -DVKPHONG=${VKPHONG_EXE} -DWORK_DIR=${CLI_OUT}/secure_mode_copy
          -P ${CMAKE_CURRENT_SOURCE_DIR}/tools/secure_mode_check.cmake)
set_tests_properties(cli.secure_mode_copy PROPERTIES TIMEOUT 30 SKIP_RETURN_CODE 77)

# valgrind runs the program (its own loader cannot follow an exec of /proc/self/exe). Sanitizer
# builds are left out: ASan's shadow memory and valgrind do not run together.
find_program(VALGRIND valgrind)
if(VALGRIND AND NOT VKPHONG_SANITIZE)
  add_test(NAME cli.valgrind_version
    COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=0 "-DEXPECT_STDOUT=^vkphong [0-9]+\\.[0-9]+\\.[0-9]+ \\(git ([0-9a-f]+(-dirty)?|unknown)\\)\n$"
            -P ${VKPHONG_EXPECT} -- ${VALGRIND} --error-exitcode=9 -q ${VKPHONG_EXE} --version)
  set_tests_properties(cli.valgrind_version PROPERTIES TIMEOUT 120)
elseif(NOT VALGRIND)
  message(NOTICE "No valgrind (tools/setup.sh installs it), so cli.valgrind_version is left out")
endif()

add_test(NAME cli.version
  COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=0 "-DEXPECT_STDOUT=^vkphong [0-9]+\\.[0-9]+\\.[0-9]+ \\(git ([0-9a-f]+(-dirty)?|unknown)\\)\n$"
          -P ${VKPHONG_EXPECT} -- ${VKPHONG_EXE} --version)
# -v adds what the program runs with: the loader, the device it would use with its driver, glslang.
add_test(NAME cli.version_verbose
  COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=0
          "-DEXPECT_STDOUT=^vkphong [^\n]+\nVulkan loader 1\\.[0-9]+\\.[0-9]+\nVulkan devices:\n.*\nusing llvmpipe [^\n]+Mesa [^\n]+\ndevice Vulkan 1\\.3\\.[0-9]+\nglslang [0-9]+\\.[0-9]+\\.[0-9]+ [^\n]+\n$"
          -P ${VKPHONG_EXPECT} -- ${VKPHONG_EXE} --version -v)
add_test(NAME cli.help
  COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=0 -DEXPECT_STDOUT_TEXT=--recompute-tangents
          -P ${VKPHONG_EXPECT} -- ${VKPHONG_EXE} render --help)

# A sequence: --frames N writes N numbered files and names the last one.
add_test(NAME cli.frame_sequence
  COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=0 -DEXPECT_STDOUT_TEXT=seq_02.png
          "-DEXPECT_FILES=${CLI_OUT}/seq_00.png;${CLI_OUT}/seq_01.png;${CLI_OUT}/seq_02.png"
          -DEXPECT_NO_FILE=${CLI_OUT}/seq_03.png -P ${VKPHONG_EXPECT}
          -- ${VKPHONG_EXE} render --validation --size 64x36 --frames 3 --fps 10 -o ${CLI_OUT}/seq_%02d.png)

# A wide conversion gives every digit (a name cut short would make every frame one file), and a pattern of
# 15,000 characters is read without recursion: the name is then too long to write, exit 2.
add_test(NAME cli.frame_sequence_wide
  COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=0
          "-DEXPECT_FILES=${CLI_OUT}/wide_0000000000000000000000000000000000000000.png;${CLI_OUT}/wide_0000000000000000000000000000000000000001.png"
          -P ${VKPHONG_EXPECT} -- ${VKPHONG_EXE} render --size 16x16 --frames 2 -o ${CLI_OUT}/wide_%040d.png)
string(REPEAT "a" 15000 long_name)
add_test(NAME cli.frame_sequence_long_pattern
  COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=2 "-DEXPECT_STDERR_TEXT=0.png: cannot write file (File name too long)"
          -P ${VKPHONG_EXPECT} -- ${VKPHONG_EXE} render --size 16x16 --frames 2 -o ${CLI_OUT}/${long_name}%d.png)

# `vkphong bench`: the JSON report, headless and through the viewer's swapchain under Xvfb.
foreach(mode headless window)
  add_test(NAME bench.report_${mode}
    COMMAND ${CMAKE_COMMAND} -DVKPHONG=${VKPHONG_EXE} -DMODE=${mode}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/tools/bench_check.cmake)
endforeach()
add_test(NAME bench.report_window_panel
  COMMAND ${CMAKE_COMMAND} -DVKPHONG=${VKPHONG_EXE} -DMODE=window -DPANEL=ON
          -P ${CMAKE_CURRENT_SOURCE_DIR}/tools/bench_check.cmake)
# Its peak memory is that of one load: within 2 % of `render`'s (headless) and `view`'s (window).
foreach(mode headless window)
  add_test(NAME bench.peak_memory_${mode}
    COMMAND ${CMAKE_COMMAND} -DVKPHONG=${VKPHONG_EXE} -DMODE=${mode} -DOUT=${CLI_OUT}/bench_memory_${mode}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/tools/bench_memory_check.cmake)
endforeach()
set_tests_properties(bench.report_window bench.report_window_panel bench.peak_memory_window
                     PROPERTIES RESOURCE_LOCK xvfb TIMEOUT 120)

# MSAA counts: one outside 1/2/4/8 is refused by the parser; one the device lacks (lavapipe offers
# 1 and 4) names the counts it has.
vkphong_cli_failure(samples_not_a_count 2 "--samples: 3 not in {1,2,4,8}"
  ${VKPHONG_EXE} render --samples 3 --size 32x32 -o ${CLI_OUT}/samples_not_a_count.png)
vkphong_cli_failure(samples_unsupported 2 "error: --samples 8: llvmpipe"
  ${VKPHONG_EXE} render --samples 8 --size 32x32 -o ${CLI_OUT}/samples_unsupported.png)

# On every driver: the commands that draw. cli.version_verbose and cli.samples_unsupported name
# lavapipe (its device line, its sample counts), so they are lavapipe's alone.
vkphong_twin(cli.render_deterministic cli.no_such_device cli.verbose_stages cli.frame_sequence
             cli.frame_sequence_wide bench.report_headless bench.report_window bench.report_window_panel)

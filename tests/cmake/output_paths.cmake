# Output paths that are not plain files, and signals during a sequence (the rules are in
# docs/command-line.md, "Output files"). The cases on their own, without vkphong, are
# tests/unit/base/test_output_file.cpp.
set(OUTPUT_PATHS_OUT ${CMAKE_CURRENT_BINARY_DIR}/output_paths)
foreach(case devices fifo sigterm sigint long_frame)
  add_test(NAME output_paths.${case}
    COMMAND ${CMAKE_COMMAND} -DVKPHONG=${VKPHONG_EXE} -DOUT=${OUTPUT_PATHS_OUT}/${case} -DCASE=${case}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/tools/output_paths.cmake)
endforeach()
# A link to a regular file, a dangling link, a read-only file: vkphong's messages for them.
set(out ${OUTPUT_PATHS_OUT}/messages)
file(MAKE_DIRECTORY ${out})
file(CREATE_LINK missing.png ${out}/dangling.png SYMBOLIC)
add_test(NAME output_paths.dangling_link
  COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=2
          "-DEXPECT_STDERR=^error: ${out}/dangling.png: cannot write file \\(it is a symbolic link to 'missing.png', which does not exist\\)\n$"
          -P ${VKPHONG_EXPECT} -- ${VKPHONG_EXE} render --size 16x16 -o ${out}/dangling.png)
add_test(NAME output_paths.directory
  COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=2
          "-DEXPECT_STDERR=^error: ${out}: cannot write file \\(it is a directory\\)\n$"
          -P ${VKPHONG_EXPECT} -- ${VKPHONG_EXE} render --size 16x16 -o ${out})
set_tests_properties(output_paths.sigterm output_paths.sigint output_paths.long_frame PROPERTIES TIMEOUT 120)
vkphong_twin(output_paths.devices output_paths.fifo output_paths.sigterm output_paths.sigint
             output_paths.long_frame output_paths.dangling_link output_paths.directory)

# `vkphong diff EXPECTED_DIR ACTUAL_DIR`: folders paired by relative path, JUnit and JSON, and the
# HTML report checked in headless Chromium (tests/tools/report_in_browser.py; Debian's chromium
# package, which tools/setup.sh installs).
set(DIFF_FOLDERS ${CMAKE_CURRENT_BINARY_DIR}/diff_folders)
set(DIFF_FOLDER_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/data/diff)

# Two folders made from the pair-mode test images: same.png passes, sub/changed.png fails,
# gone.png is only expected, new.png only actual, bad.png cannot be read on the actual side.
file(MAKE_DIRECTORY ${DIFF_FOLDERS}/expected/sub ${DIFF_FOLDERS}/actual/sub ${DIFF_FOLDERS}/same_a ${DIFF_FOLDERS}/same_b)
configure_file(${DIFF_FOLDER_SOURCES}/reference.png ${DIFF_FOLDERS}/expected/same.png COPYONLY)
configure_file(${DIFF_FOLDER_SOURCES}/reference_rgb.png ${DIFF_FOLDERS}/actual/same.png COPYONLY)
configure_file(${DIFF_FOLDER_SOURCES}/reference.png ${DIFF_FOLDERS}/expected/sub/changed.png COPYONLY)
configure_file(${DIFF_FOLDER_SOURCES}/off_by_ten.png ${DIFF_FOLDERS}/actual/sub/changed.png COPYONLY)
configure_file(${DIFF_FOLDER_SOURCES}/reference.png ${DIFF_FOLDERS}/expected/gone.png COPYONLY)
configure_file(${DIFF_FOLDER_SOURCES}/reference.png ${DIFF_FOLDERS}/actual/new.png COPYONLY)
configure_file(${DIFF_FOLDER_SOURCES}/reference.png ${DIFF_FOLDERS}/same_a/one.png COPYONLY)
configure_file(${DIFF_FOLDER_SOURCES}/reference_rgb.png ${DIFF_FOLDERS}/same_b/one.png COPYONLY)

vkphong_diff_test(folders_identical_pass 0 "^1 images: 1 passed, 0 failed, 0 missing, 0 extra, 0 unreadable\nPASS\n$"
  ${DIFF_FOLDERS}/same_a ${DIFF_FOLDERS}/same_b)
# Links back up the tree (two to ".", one to the parent) are followed into each folder once, so the
# walk ends and every image is compared once.
file(MAKE_DIRECTORY ${DIFF_FOLDERS}/loops/sub)
configure_file(${DIFF_FOLDER_SOURCES}/reference.png ${DIFF_FOLDERS}/loops/one.png COPYONLY)
foreach(link here again)
  file(REMOVE ${DIFF_FOLDERS}/loops/${link})
  file(CREATE_LINK . ${DIFF_FOLDERS}/loops/${link} SYMBOLIC)
endforeach()
file(REMOVE ${DIFF_FOLDERS}/loops/sub/up)
file(CREATE_LINK .. ${DIFF_FOLDERS}/loops/sub/up SYMBOLIC)
vkphong_diff_test(folders_links_back_up 0 "^1 images: 1 passed, 0 failed, 0 missing, 0 extra, 0 unreadable\nPASS\n$"
  ${DIFF_FOLDERS}/loops ${DIFF_FOLDERS}/same_b)
vkphong_diff_test(folders_list_each_failure 1
  "^MISSING gone.png: not in the actual folder\nEXTRA new.png: not in the expected folder\nFAIL sub/changed.png: max-channel: 10 > 0\n4 images: 1 passed, 1 failed, 1 missing, 1 extra, 0 unreadable\nFAIL\n$"
  ${DIFF_FOLDERS}/expected ${DIFF_FOLDERS}/actual)
# The pair-mode thresholds apply to each pair.
vkphong_diff_test(folders_thresholds_apply 1 "^MISSING gone.png[^\n]*\nEXTRA new.png[^\n]*\n4 images: 2 passed, 0 failed"
  ${DIFF_FOLDERS}/expected ${DIFF_FOLDERS}/actual --min-psnr 40)
vkphong_diff_test(folders_json 1
  "\"images\": \\[\n    {\n      \"failed\": \\[\n        \"not in the actual folder\"\n      \\],\n      \"metrics\": null,\n      \"path\": \"gone.png\",.*\"status\": \"missing\".*\"bad_pixels\": 4,.*\"path\": \"sub/changed.png\",.*\"pass\": false,.*\"summary\": {\n    \"errors\": 0,\n    \"extra\": 1,\n    \"failed\": 1,\n    \"missing\": 1,\n    \"passed\": 1,\n    \"total\": 4\n  },\n  \"thresholds\": {\n    \"max_bad_pixels\": null,\n    \"max_bad_share\": null,\n    \"max_channel\": 0,"
  ${DIFF_FOLDERS}/expected ${DIFF_FOLDERS}/actual --json)
add_test(NAME diff.folders_junit
         COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=1 -DEXPECT_FILES=${DIFF_FOLDERS}/results.xml -P ${VKPHONG_EXPECT}
                 -- ${VKPHONG_EXE} diff ${DIFF_FOLDERS}/expected ${DIFF_FOLDERS}/actual --junit ${DIFF_FOLDERS}/results.xml)
add_test(NAME diff.folders_junit_content
         COMMAND ${CMAKE_COMMAND} -DFILE=${DIFF_FOLDERS}/results.xml
                 "-DREGEX=<testsuites tests=\"4\" failures=\"3\" errors=\"0\" time=\"[0-9.e-]+\">\n<testsuite name=\"vkphong diff [^\"]*\" tests=\"4\"[^\n]*>\n  <testcase classname=\"vkphong.diff\" name=\"gone.png\" time=\"[0-9.e-]+\">\n    <failure message=\"not in the actual folder\" type=\"missing\">.*<testcase classname=\"vkphong.diff\" name=\"same.png\" time=\"[0-9.e-]+\"/>\n  <testcase classname=\"vkphong.diff\" name=\"sub/changed.png\" time=\"[0-9.e-]+\">\n    <failure message=\"max-channel: 10 &gt; 0\" type=\"fail\">size 16x12, max channel diff 10, max alpha diff 0, bad pixels 4 \\(2.08333%\\), RMSE [0-9.]+, PSNR 49.7144 dB, SSIM [0-9.]+</failure>"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/tools/file_matches.cmake)
set_tests_properties(diff.folders_junit PROPERTIES FIXTURES_SETUP diff_junit)
set_tests_properties(diff.folders_junit_content PROPERTIES FIXTURES_REQUIRED diff_junit)
# An unreadable image is what pair mode calls bad input: exit 2, after the others are compared.
file(WRITE ${DIFF_FOLDERS}/broken/bad.png "not a png")
configure_file(${DIFF_FOLDER_SOURCES}/reference.png ${DIFF_FOLDERS}/broken_expected/bad.png COPYONLY)
vkphong_diff_test(folders_unreadable_image 2 "^error: [^\n]*broken/bad.png: not a PNG file \\(1 of 1 unreadable images\\)\n$"
  ${DIFF_FOLDERS}/broken_expected ${DIFF_FOLDERS}/broken)
# The pair-only and folder-only options refuse the other mode.
vkphong_diff_test(folders_refuse_heatmap 2 "^error: --heatmap: only for a pair of images; with folders, --report shows the heatmaps\n$"
  ${DIFF_FOLDERS}/same_a ${DIFF_FOLDERS}/same_b --heatmap ${DIFF_FOLDERS}/heat.png)
vkphong_diff_test(pair_refuses_report 2 "^error: --report: only for two folders \\(EXPECTED_DIR ACTUAL_DIR\\)\n$"
  ${DIFF_FOLDER_SOURCES}/reference.png ${DIFF_FOLDER_SOURCES}/reference.png --report ${DIFF_FOLDERS}/r.html)

find_package(Python3 COMPONENTS Interpreter)
find_program(CHROMIUM NAMES chromium chromium-browser)
if(Python3_Interpreter_FOUND AND CHROMIUM)
  add_test(NAME diff.report_in_browser
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/report_in_browser.py ${VKPHONG_EXE}
                   ${CHROMIUM} ${DIFF_FOLDERS}/browser)
  set_tests_properties(diff.report_in_browser PROPERTIES PASS_REGULAR_EXPRESSION "PASS: report checked" TIMEOUT 300)
else()
  message(NOTICE "No chromium or python3 (tools/setup.sh installs them): diff.report_in_browser is left out")
endif()

# Several actual folders (a batch's shards where they are): their union against the expected
# folder; an image in two of them, and a folder that is absent or holds no PNG, are bad input.
file(MAKE_DIRECTORY ${DIFF_FOLDERS}/shards/0/sub ${DIFF_FOLDERS}/shards/1 ${DIFF_FOLDERS}/shards/twice ${DIFF_FOLDERS}/shards/empty)
configure_file(${DIFF_FOLDER_SOURCES}/reference.png ${DIFF_FOLDERS}/shards/0/same.png COPYONLY)
configure_file(${DIFF_FOLDER_SOURCES}/off_by_ten.png ${DIFF_FOLDERS}/shards/0/sub/changed.png COPYONLY)
configure_file(${DIFF_FOLDER_SOURCES}/reference.png ${DIFF_FOLDERS}/shards/1/gone.png COPYONLY)
configure_file(${DIFF_FOLDER_SOURCES}/reference.png ${DIFF_FOLDERS}/shards/twice/same.png COPYONLY)
vkphong_diff_test(shard_folders_union 1
  "^FAIL sub/changed.png: max-channel: 10 > 0\n3 images: 2 passed, 1 failed, 0 missing, 0 extra, 0 unreadable\nFAIL\n$"
  ${DIFF_FOLDERS}/expected ${DIFF_FOLDERS}/shards/0 ${DIFF_FOLDERS}/shards/1)
vkphong_diff_test(shard_folders_missing 1
  "^MISSING gone.png: not in any of the 2 actual folders\n"
  ${DIFF_FOLDERS}/expected ${DIFF_FOLDERS}/shards/0 ${DIFF_FOLDERS}/same_b)
vkphong_diff_test(shard_folders_twice 2
  "^error: same.png: in two actual folders, ${DIFF_FOLDERS}/shards/0 and ${DIFF_FOLDERS}/shards/twice\n$"
  ${DIFF_FOLDERS}/expected ${DIFF_FOLDERS}/shards/0 ${DIFF_FOLDERS}/shards/1 ${DIFF_FOLDERS}/shards/twice)
vkphong_diff_test(shard_folders_absent 2
  "^error: ${DIFF_FOLDERS}/shards/3: no such folder \\(one of the 3 actual folders\\)\n$"
  ${DIFF_FOLDERS}/expected ${DIFF_FOLDERS}/shards/0 ${DIFF_FOLDERS}/shards/1 ${DIFF_FOLDERS}/shards/3)
vkphong_diff_test(shard_folders_empty 2
  "^error: ${DIFF_FOLDERS}/shards/empty: no PNG in this folder \\(one of the 2 actual folders\\)\n$"
  ${DIFF_FOLDERS}/expected ${DIFF_FOLDERS}/shards/0 ${DIFF_FOLDERS}/shards/empty)
vkphong_diff_test(shard_folders_need_expected_folder 2
  "^error: ${DIFF_FOLDER_SOURCES}/reference.png: not a folder \\(with several actual folders the first argument is the folder of expected images\\)\n$"
  ${DIFF_FOLDER_SOURCES}/reference.png ${DIFF_FOLDERS}/shards/0 ${DIFF_FOLDERS}/shards/1)

# File and material names with a newline, a control byte or invalid UTF-8: every report stays
# well-formed and no name can forge a line of the text summary.
add_test(NAME diff.odd_names
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/odd_names_check.sh ${VKPHONG_EXE}
                 ${CMAKE_CURRENT_BINARY_DIR}/diff_odd_names)
set_tests_properties(diff.odd_names PROPERTIES PASS_REGULAR_EXPRESSION "PASS: ")
add_test(NAME diff.report_copy_read_only
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/report_output_check.sh ${VKPHONG_EXE}
                 ${CMAKE_CURRENT_BINARY_DIR}/diff_report_copy)
set_tests_properties(diff.report_copy_read_only PROPERTIES PASS_REGULAR_EXPRESSION "PASS: ")

# `vkphong diff`: exit codes, text and JSON output, heatmap. Inputs are the tiny PNGs in
# tests/data/diff/ (made by make_images.py there, with another encoder than vkphong's).
set(DIFF_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data/diff)
set(DIFF_OUT ${CMAKE_CURRENT_BINARY_DIR}/diff)
file(MAKE_DIRECTORY ${DIFF_OUT})


# diff.NAME checks the exit code, and for exit 2 that stderr matches `regex`. expect_failure.cmake
# does not look at stdout, so for exit 0 and 1 a second run, diff.NAME.output, matches `regex`
# against what diff prints there.
function(vkphong_diff_test name expected_code regex)
  set(stderr_check)
  if(expected_code EQUAL 2)
    set(stderr_check "-DEXPECT_STDERR=${regex}")
  endif()
  add_test(NAME diff.${name}
           COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=${expected_code} ${stderr_check} -P ${VKPHONG_EXPECT_FAILURE}
                   -- ${VKPHONG_EXE} diff ${ARGN})
  if(NOT expected_code EQUAL 2)
    add_test(NAME diff.${name}.output COMMAND ${VKPHONG_EXE} diff ${ARGN})
    set_tests_properties(diff.${name}.output PROPERTIES PASS_REGULAR_EXPRESSION "${regex}")
  endif()
endfunction()

vkphong_diff_test(identical_pixels_pass 0 "SSIM: 1\nPASS\n"
  ${DIFF_DATA}/reference.png ${DIFF_DATA}/reference_rgb.png)
vkphong_diff_test(one_level_off_fails_by_default 1 "max channel diff \\(RGB\\): 1\n.*FAIL: max-channel: 1 > 0\n"
  ${DIFF_DATA}/reference.png ${DIFF_DATA}/off_by_one.png)
vkphong_diff_test(one_level_off_within_max_channel 0 "\nPASS\n"
  ${DIFF_DATA}/reference.png ${DIFF_DATA}/off_by_one.png --max-channel 1)
vkphong_diff_test(bad_pixels_over_limit 1 "bad pixels \\(diff > 3\\): 4 .*FAIL: max-bad-pixels: 4 > 3\n"
  ${DIFF_DATA}/reference.png ${DIFF_DATA}/off_by_ten.png --max-bad-pixels 3 --min-ssim 0.99)
vkphong_diff_test(statistical_thresholds_pass 0 "\nPASS\n"
  ${DIFF_DATA}/reference.png ${DIFF_DATA}/off_by_ten.png --min-psnr 40 --min-ssim 0.999 --max-bad-share 0.05)
vkphong_diff_test(several_failures_listed 1 "FAIL: max-channel: 10 > 5, min-psnr: 49.7144 < 60\n"
  ${DIFF_DATA}/reference.png ${DIFF_DATA}/off_by_ten.png --max-channel 5 --min-psnr 60)
vkphong_diff_test(json_identical 0 "\"pass\": true.*\"psnr_db\": null.*\"ssim\": 1.0"
  ${DIFF_DATA}/reference.png ${DIFF_DATA}/reference.png --json)
vkphong_diff_test(json_different 1
  "\"bad_pixel_threshold\": 9,\n  \"bad_pixels\": 4,.*\"max_channel_diff\": 10,.*\"pass\": false,.*\"max_channel\": 0,"
  ${DIFF_DATA}/reference.png ${DIFF_DATA}/off_by_ten.png --json --threshold 9)
vkphong_diff_test(sizes_differ 2 "error: [^\n]*reference.png and [^\n]*wider.png differ in size: 16x12 vs 20x12\n"
  ${DIFF_DATA}/reference.png ${DIFF_DATA}/wider.png)
vkphong_diff_test(not_a_png 2 "error: [^\n]*not_a_png.png: not a PNG file\n"
  ${DIFF_DATA}/reference.png ${DIFF_DATA}/not_a_png.png)
vkphong_diff_test(truncated_png 2 "error: [^\n]*truncated.png: corrupt PNG \\("
  ${DIFF_DATA}/truncated.png ${DIFF_DATA}/reference.png)
vkphong_diff_test(missing_file 2 "error: [^\n]*missing.png: cannot read file\n"
  ${DIFF_DATA}/reference.png ${DIFF_DATA}/missing.png)

# The heatmap is written even though the images differ, then compared with the expected one
# (diff.heatmap_written.output rewrites the same bytes; write_png's rename keeps readers safe).
vkphong_diff_test(heatmap_written 1 "FAIL: max-channel: 10 > 0\n"
  ${DIFF_DATA}/reference.png ${DIFF_DATA}/off_by_ten.png --heatmap ${DIFF_OUT}/heatmap.png)
vkphong_diff_test(heatmap_matches_expected 0 "\nPASS\n"
  ${DIFF_OUT}/heatmap.png ${DIFF_DATA}/heatmap_off_by_ten.png)
set_tests_properties(diff.heatmap_written PROPERTIES FIXTURES_SETUP diff_heatmap)
set_tests_properties(diff.heatmap_matches_expected diff.heatmap_matches_expected.output
                     PROPERTIES FIXTURES_REQUIRED diff_heatmap)

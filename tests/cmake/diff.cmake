# `vkphong diff`: exit codes, text and JSON output, heatmap. Inputs are the tiny PNGs in
# tests/data/diff/ (made by make_images.py there, with another encoder than vkphong's).
set(DIFF_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data/diff)
set(DIFF_OUT ${CMAKE_CURRENT_BINARY_DIR}/diff)
file(MAKE_DIRECTORY ${DIFF_OUT})


# diff.NAME checks the exit code and that `regex` matches what diff prints where the contract puts
# it: the report on stdout (exit 0 and 1), the one error line on stderr (exit 2).
function(vkphong_diff_test name expected_code regex)
  if(expected_code EQUAL 2)
    set(output_check "-DEXPECT_STDERR=${regex}")
  else()
    set(output_check "-DEXPECT_STDOUT=${regex}")
  endif()
  add_test(NAME diff.${name}
           COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=${expected_code} ${output_check} -P ${VKPHONG_EXPECT}
                   -- ${VKPHONG_EXE} diff ${ARGN})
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
# Inputs that are not regular files are refused at the open (base::InputFile): a folder beside an
# image, and a device that would read without end.
vkphong_diff_test(folder_and_image 2 "^error: [^\n]*/data/diff: cannot read file\n$"
  ${DIFF_DATA} ${DIFF_DATA}/reference.png)
vkphong_diff_test(device_input 2 "^error: /dev/zero: cannot read file\n$" /dev/zero ${DIFF_DATA}/reference.png)

# A heatmap that names one of its inputs (here through a second path) is refused, and the input
# stays as it was.
configure_file(${DIFF_DATA}/reference.png ${DIFF_OUT}/own_input.png COPYONLY)
add_test(NAME diff.heatmap_over_input
         COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=2
                 "-DEXPECT_STDERR_LINE=error: --heatmap: ${DIFF_OUT}/./own_input.png is ${DIFF_OUT}/own_input.png, one of the images compared"
                 -P ${VKPHONG_EXPECT} -- ${VKPHONG_EXE} diff ${DIFF_OUT}/own_input.png ${DIFF_DATA}/off_by_ten.png
                    --heatmap ${DIFF_OUT}/./own_input.png)
add_test(NAME diff.heatmap_over_input_unchanged
         COMMAND ${CMAKE_COMMAND} -E compare_files ${DIFF_OUT}/own_input.png ${DIFF_DATA}/reference.png)
set_tests_properties(diff.heatmap_over_input PROPERTIES FIXTURES_SETUP heatmap_over_input)
set_tests_properties(diff.heatmap_over_input_unchanged PROPERTIES FIXTURES_REQUIRED heatmap_over_input)
# The heatmap is written even though the images differ, then compared with the expected one.
vkphong_diff_test(heatmap_written 1 "FAIL: max-channel: 10 > 0\n"
  ${DIFF_DATA}/reference.png ${DIFF_DATA}/off_by_ten.png --heatmap ${DIFF_OUT}/heatmap.png)
vkphong_diff_test(heatmap_matches_expected 0 "\nPASS\n"
  ${DIFF_OUT}/heatmap.png ${DIFF_DATA}/heatmap_off_by_ten.png)
set_tests_properties(diff.heatmap_written PROPERTIES FIXTURES_SETUP diff_heatmap)
set_tests_properties(diff.heatmap_matches_expected PROPERTIES FIXTURES_REQUIRED diff_heatmap)

# The rules of the glTF 2.0 specification the loader enforces or is lenient about (README, "What
# the loader enforces"): one generated file per rule (tests/data/spec_rules/make_cases.py), and
# cases.tsv says what `vkphong info FILE` must do with it: the exit code and the one exact line
# on stderr (an `error:` for exit 2, a `warning:` for a lenient rule, nothing for a valid file).
set(SPEC_RULES_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data/spec_rules)
file(STRINGS ${SPEC_RULES_DATA}/cases.tsv spec_rule_rows REGEX "^[^#]")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${SPEC_RULES_DATA}/cases.tsv)
foreach(row IN LISTS spec_rule_rows)
  # file \t exit code \t line; the line has no tab and no ';' (make_cases.py's messages).
  string(REGEX MATCH "^([^\t]+)\t([0-9]+)\t(.*)$" fields "${row}")
  if(NOT fields)
    message(FATAL_ERROR "spec_rules/cases.tsv: malformed row '${row}'")
  endif()
  set(file ${CMAKE_MATCH_1})
  set(code ${CMAKE_MATCH_2})
  set(line "${CMAKE_MATCH_3}")
  string(REGEX REPLACE "\\.gl(tf|b)$" "" name ${file})
  add_test(NAME spec_rules.${name}
    COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=${code} "-DEXPECT_STDERR_LINE=${line}" -P ${VKPHONG_EXPECT}
            -- ${VKPHONG_EXE} info ${SPEC_RULES_DATA}/${file})
  set_tests_properties(spec_rules.${name} PROPERTIES TIMEOUT 30)
endforeach()

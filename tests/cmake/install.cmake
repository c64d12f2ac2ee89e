# Installing like a tool: a moved `cmake --install` prefix and the unpacked .deb render the build's
# bytes from their own assets (tools/install_check.cmake); lintian passes the .deb; the man page and
# the bash completion agree with --help (tools/cli_docs_check.sh).
add_test(NAME install.prefix
  COMMAND ${CMAKE_COMMAND} -DMODE=install -DBUILD=${CMAKE_BINARY_DIR} -DWORK_DIR=${CLI_OUT}/install_prefix
          -P ${CMAKE_CURRENT_SOURCE_DIR}/tools/install_check.cmake)
add_test(NAME install.cli_docs
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/cli_docs_check.sh ${VKPHONG_EXE}
          ${CMAKE_BINARY_DIR}/generated/vkphong.1.gz ${CMAKE_BINARY_DIR}/generated/vkphong.bash
          ${CMAKE_SOURCE_DIR}/docs/command-line.md)

# The package of a sanitizer build would depend on the sanitizers' runtimes: only plain builds pack.
if(NOT VKPHONG_SANITIZE)
  find_program(LINTIAN lintian)
  add_test(NAME install.deb
    COMMAND ${CMAKE_COMMAND} -DMODE=deb -DBUILD=${CMAKE_BINARY_DIR} -DWORK_DIR=${CLI_OUT}/install_deb
            -DLINTIAN=${LINTIAN} -DDOCKERFILE=${CMAKE_SOURCE_DIR}/packaging/Dockerfile
            -P ${CMAKE_CURRENT_SOURCE_DIR}/tools/install_check.cmake)
  set_tests_properties(install.deb PROPERTIES TIMEOUT 300)
endif()

# What `cmake --install` puts under a prefix and what the Debian package holds: the executable,
# the default scene it finds relative to itself, the GLSL sources for the viewer's shader reload,
# the man page and bash completion (both written by the program from its option definitions), and
# the docs. `cmake --build build --target package` makes build/vkphong_VERSION_ARCH.deb.

# The man page and completion come from the built executable; gzip -n keeps no name or time, so
# the same binary gives the same bytes.
add_custom_command(OUTPUT ${VKPHONG_GENERATED}/vkphong.1.gz ${VKPHONG_GENERATED}/vkphong.bash
  COMMAND vkphong --print-man-page > ${VKPHONG_GENERATED}/vkphong.1
  COMMAND gzip -9nf ${VKPHONG_GENERATED}/vkphong.1
  COMMAND vkphong --print-bash-completion > ${VKPHONG_GENERATED}/vkphong.bash
  DEPENDS vkphong
  VERBATIM)
add_custom_command(OUTPUT ${VKPHONG_GENERATED}/changelog.gz
  COMMAND gzip -9nc ${VKPHONG_GENERATED}/changelog > ${VKPHONG_GENERATED}/changelog.gz
  DEPENDS ${VKPHONG_GENERATED}/changelog
  VERBATIM)
add_custom_target(vkphong_install_files ALL
  DEPENDS ${VKPHONG_GENERATED}/vkphong.1.gz ${VKPHONG_GENERATED}/vkphong.bash ${VKPHONG_GENERATED}/changelog.gz)

install(TARGETS vkphong RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY assets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/vkphong/assets PATTERN README.md EXCLUDE)
install(DIRECTORY shaders_glsl/ DESTINATION ${CMAKE_INSTALL_DATADIR}/vkphong/shaders_glsl)
install(FILES ${VKPHONG_GENERATED}/vkphong.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES ${VKPHONG_GENERATED}/vkphong.bash DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME vkphong)
install(FILES README.md BENCHMARKS.md docs/batch-file.md docs/command-line.md docs/lighting.md
              docs/morph-targets.md docs/scene-file.md packaging/copyright ${VKPHONG_GENERATED}/changelog.gz
        DESTINATION ${CMAKE_INSTALL_DOCDIR})

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME vkphong)
set(CPACK_PACKAGE_CONTACT "${VKPHONG_MAINTAINER}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Phong renderer for glTF 2.0 models on Vulkan, headless or windowed")
# The extended description; cpack puts the summary above it and indents each line.
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "vkphong loads a glTF 2.0 model (plain, Draco, meshopt or WebP compressed)
or a Wavefront OBJ model and draws it with Phong lighting: a directional
light, point lights and a flashlight, with diffuse, specular and normal maps
and shadows. It renders PNG frames headless (Mesa's lavapipe needs no GPU),
runs as a windowed viewer, compares images and folders of them for CI (JUnit
XML, HTML reports) and renders batches split across a scheduler's tasks.")
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Loaded at run time, so dpkg-shlibdeps cannot see them: a Vulkan driver (lavapipe where there is
# no GPU), and the validation layer that --validation needs.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "mesa-vulkan-drivers | vulkan-icd")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "vulkan-validationlayers")
set(CPACK_STRIP_FILES ON)
# The version is read when cpack runs, from the file the last build wrote (cmake/write_revision.cmake).
set(VKPHONG_PACKAGE_VERSION_FILE ${VKPHONG_GENERATED}/package_version.txt)
configure_file(cmake/cpack_version.cmake ${CMAKE_CURRENT_BINARY_DIR}/cpack_version.cmake @ONLY)
set(CPACK_PROJECT_CONFIG_FILE ${CMAKE_CURRENT_BINARY_DIR}/cpack_version.cmake)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
include(CPack)

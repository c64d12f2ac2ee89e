# An installed vkphong works on its own and draws what the build draws:
# - MODE=install: `cmake --install` into WORK_DIR/staged, then the prefix is moved to WORK_DIR/moved
#   (so nothing can depend on where it was installed);
# - MODE=deb: cpack makes the .deb into WORK_DIR/package, `dpkg-deb -x` unpacks it (nothing is
#   installed into the system), and its control fields are checked.
# Then: the tree has the man page, completion, docs and shader sources; from another working
# directory the installed executable finds the default scene inside its own prefix (not the source
# checkout it was built from) and renders it byte-identical to the build's executable.
#   cmake -DMODE=install|deb -DBUILD=<build dir> -DWORK_DIR=<dir> -P install_check.cmake
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}/elsewhere")

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err
                  WORKING_DIRECTORY "${WORK_DIR}/elsewhere")
  if(NOT code EQUAL 0)
    list(JOIN ARGN " " command)
    message(FATAL_ERROR "${command} failed (${code}):\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

if(MODE STREQUAL "install")
  run("${CMAKE_COMMAND}" --install "${BUILD}" --prefix "${WORK_DIR}/staged")
  file(RENAME "${WORK_DIR}/staged" "${WORK_DIR}/moved")
  set(prefix "${WORK_DIR}/moved")
elseif(MODE STREQUAL "deb")
  run(cpack --config "${BUILD}/CPackConfig.cmake" -B "${WORK_DIR}/package")
  file(GLOB debs "${WORK_DIR}/package/*.deb")
  list(LENGTH debs count)
  if(NOT count EQUAL 1)
    message(FATAL_ERROR "cpack made ${count} .deb files: ${debs}")
  endif()
  file(READ "${BUILD}/generated/package_version.txt" version)
  get_filename_component(name "${debs}" NAME)
  string(FIND "${name}" "vkphong_${version}_" at)
  if(NOT at EQUAL 0 OR NOT name MATCHES "_[a-z0-9]+\\.deb$")
    message(FATAL_ERROR "package ${name} is not vkphong_${version}_ARCH.deb")
  endif()
  run(dpkg-deb -f "${debs}" Depends)
  # dpkg-shlibdeps' libraries, and the driver that nothing links.
  foreach(dependency libvulkan1 libglfw3 libturbojpeg0 libc6 "mesa-vulkan-drivers | vulkan-icd")
    string(FIND "${out}" "${dependency}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "Depends lacks ${dependency}: ${out}")
    endif()
  endforeach()
  run(dpkg-deb -f "${debs}" Recommends)
  if(NOT out MATCHES "vulkan-validationlayers")
    message(FATAL_ERROR "Recommends lacks vulkan-validationlayers: ${out}")
  endif()
  # lintian: no error or warning (it says why for each tag it prints).
  if(NOT LINTIAN)
    message(FATAL_ERROR "no lintian (tools/setup.sh installs it)")
  endif()
  run(${LINTIAN} --fail-on error,warning --info "${debs}")
  run(dpkg-deb -x "${debs}" "${WORK_DIR}/unpacked")
  set(prefix "${WORK_DIR}/unpacked/usr")
  # The container recipe: every package it installs is one apt knows, and its smoke test (the RUN
  # line that starts with "vkphong") is run below on the unpacked tree.
  file(STRINGS "${DOCKERFILE}" install_line REGEX "apt-get install")
  string(REGEX REPLACE ".*--no-install-recommends ([^\\\\]*).*" "\\1" packages "${install_line}")
  separate_arguments(packages UNIX_COMMAND "${packages}")
  foreach(package ${packages})
    if(NOT package MATCHES "^/tmp/vkphong_")
      run(apt-cache show --no-all-versions ${package})
    endif()
  endforeach()
  file(STRINGS "${DOCKERFILE}" smoke REGEX "^RUN vkphong ")
  string(REGEX REPLACE "^RUN " "" smoke "${smoke}")
  string(REPLACE " && " ";" smoke "${smoke}")
  foreach(command ${smoke})
    separate_arguments(command UNIX_COMMAND "${command}")
    list(POP_FRONT command program)
    if(program STREQUAL "vkphong")
      run("${prefix}/bin/vkphong" ${command})
    else()
      run(${program} ${command})
    endif()
  endforeach()
  if(NOT smoke MATCHES "vkphong render")
    message(FATAL_ERROR "${DOCKERFILE} has no smoke test that renders")
  endif()
else()
  message(FATAL_ERROR "MODE must be install or deb, not '${MODE}'")
endif()

foreach(file bin/vkphong share/vkphong/assets/default_scene/default_scene.gltf
             share/vkphong/assets/default_scene/default_scene.json share/vkphong/shaders_glsl/phong.frag
             share/man/man1/vkphong.1.gz share/bash-completion/completions/vkphong
             share/doc/vkphong/README.md share/doc/vkphong/command-line.md share/doc/vkphong/copyright
             share/doc/vkphong/changelog.gz)
  if(NOT EXISTS "${prefix}/${file}")
    message(FATAL_ERROR "the installed tree lacks ${file}")
  endif()
endforeach()

run("${prefix}/bin/vkphong" info)
if(NOT out MATCHES "^model: ${prefix}/bin/")
  message(FATAL_ERROR "the installed vkphong does not read its own default scene:\n${out}")
endif()
run("${prefix}/bin/vkphong" render --size 160x90 -o installed.png)
run("${BUILD}/vkphong" render --size 160x90 -o built.png)
file(SHA256 "${WORK_DIR}/elsewhere/installed.png" installed)
file(SHA256 "${WORK_DIR}/elsewhere/built.png" built)
if(NOT installed STREQUAL built)
  message(FATAL_ERROR "the installed vkphong renders other bytes than the build's")
endif()
message(STATUS "installed tree under ${prefix} renders the build's bytes")

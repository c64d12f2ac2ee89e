# Writes, from the git checkout at SOURCE_DIR, into OUTPUT_DIR:
# - vkphong_revision.h: VKPHONG_REVISION, the commit's first 12 hex digits, "-dirty" when tracked
#   files differ from it, "unknown" outside git;
# - package_version.txt: the Debian package version, VERSION+gitCOUNT.REVISION (".dirty" after it);
# - changelog: the package's one-entry Debian changelog, dated by the commit.
# Each file is rewritten only when it changes, so a build without a new commit compiles nothing.
set(revision unknown)
set(count 0)
string(TIMESTAMP date "%a, %d %b %Y %H:%M:%S +0000" UTC)
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env TZ=UTC ${GIT_EXECUTABLE} -C ${SOURCE_DIR} log -1 --format=%h%n%ad
                          --abbrev=12 --date=format-local:%a,\ %d\ %b\ %Y\ %H:%M:%S\ +0000
                  OUTPUT_VARIABLE head RESULT_VARIABLE failed OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(NOT failed AND head)
    string(REPLACE "\n" ";" head "${head}")
    list(GET head 0 revision)
    list(GET head 1 date)
    execute_process(COMMAND ${GIT_EXECUTABLE} -C ${SOURCE_DIR} rev-list --count HEAD
                    OUTPUT_VARIABLE count OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    execute_process(COMMAND ${GIT_EXECUTABLE} -C ${SOURCE_DIR} status --porcelain --untracked-files=no
                    OUTPUT_VARIABLE changes OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  endif()
endif()

function(write_if_changed path content)
  if(EXISTS ${path})
    file(READ ${path} old)
  endif()
  if(NOT old STREQUAL content)
    file(WRITE ${path} "${content}")
  endif()
endfunction()

set(package_version ${VERSION}+git${count}.${revision})
if(changes)
  string(APPEND revision -dirty)
  string(APPEND package_version .dirty)
endif()
write_if_changed(${OUTPUT_DIR}/vkphong_revision.h "#pragma once\n#define VKPHONG_REVISION \"${revision}\"\n")
write_if_changed(${OUTPUT_DIR}/package_version.txt "${package_version}")
write_if_changed(${OUTPUT_DIR}/changelog
  "vkphong (${package_version}) unstable; urgency=medium\n\n  * Built from git revision ${revision}.\n\n -- ${MAINTAINER}  ${date}\n")

# Checks that a layer's code sees exactly the headers of the layers it may use: with the layer
# library's include directories, a one-line file including a header of each VISIBLE layer must
# preprocess, and one including a header of each HIDDEN layer must fail because the header is not
# found (and for no other reason).
#
#   cmake -DCXX=<compiler> -DSOURCE_DIR=<repository> -DWORK_DIR=<scratch folder>
#         -DINCLUDES=<include dirs> -DIMPLICIT=<the compiler's own include dirs>
#         -DVISIBLE=<layers> -DHIDDEN=<layers> -P check_layer_includes.cmake
cmake_minimum_required(VERSION 3.25)

# As in the build, the compiler's own directories are not passed again (-I/usr/include would
# change where #include_next looks).
list(REMOVE_ITEM INCLUDES ${IMPLICIT})
set(flags)
foreach(dir ${INCLUDES})
  list(APPEND flags -I${dir})
endforeach()
file(MAKE_DIRECTORY ${WORK_DIR})

# Preprocesses a file that includes one header of `layer`; sets `code` and `errors` in the caller.
function(include_from layer)
  file(GLOB headers RELATIVE ${SOURCE_DIR}/src ${SOURCE_DIR}/src/${layer}/*.h)
  list(SORT headers)
  list(GET headers 0 header)
  set(probe ${WORK_DIR}/include_${layer}.cpp)
  file(WRITE ${probe} "#include \"${header}\"\n")
  execute_process(COMMAND ${CXX} -std=c++20 -E -o /dev/null ${flags} ${probe}
                  RESULT_VARIABLE result ERROR_VARIABLE stderr)
  set(header ${header} PARENT_SCOPE)
  set(code ${result} PARENT_SCOPE)
  set(errors "${stderr}" PARENT_SCOPE)
endfunction()

set(failures)
foreach(layer ${VISIBLE})
  include_from(${layer})
  if(NOT code EQUAL 0)
    string(APPEND failures "${header} should be visible but does not preprocess:\n${errors}\n")
  endif()
endforeach()
foreach(layer ${HIDDEN})
  include_from(${layer})
  if(code EQUAL 0)
    string(APPEND failures "${header} should be hidden but was found\n")
  elseif(NOT errors MATCHES "${header}: No such file|'${header}' file not found")
    string(APPEND failures "${header} failed for another reason than not being found:\n${errors}\n")
  endif()
endforeach()
if(failures)
  message(FATAL_ERROR "${failures}")
endif()
message(STATUS "visible: ${VISIBLE}; hidden: ${HIDDEN}")

# Installs the build into a fresh prefix and checks the tree and the installed programs, run from
# outside the source and build trees on a copy of a bundled record (nothing may come from the source tree).
#   cmake -DBUILD_DIR=... -DPREFIX=... -DRECORD=.../f60_mixed.csv -DVERSION=x.y.z [-DGUI=ON] -P InstallTree.cmake
cmake_minimum_required(VERSION 3.21)  # script mode: policies such as IN_LIST
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX} RESULT_VARIABLE rc
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc}):\n${out}\n${err}")
endif()

set(id io.github.deltamatch.DeltaMatch)
set(expected bin/deltamatch-cli share/man/man1/deltamatch-cli.1 share/doc/deltamatch/copyright)
if(GUI)
  list(APPEND expected bin/deltamatch share/applications/${id}.desktop share/metainfo/${id}.metainfo.xml
       share/mime/packages/${id}.xml share/icons/hicolor/scalable/apps/${id}.svg share/man/man1/deltamatch.1)
  foreach(size 16 22 24 32 48 64 128 256)
    list(APPEND expected share/icons/hicolor/${size}x${size}/apps/${id}.png)
  endforeach()
endif()
foreach(f IN LISTS expected)
  if(NOT EXISTS ${PREFIX}/${f})
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
# Nothing else: no tests, benchmarks or static libraries.
file(GLOB_RECURSE installed RELATIVE ${PREFIX} ${PREFIX}/*)
foreach(f IN LISTS installed)
  if(NOT f IN_LIST expected)
    message(FATAL_ERROR "installed but not expected: ${f}")
  endif()
endforeach()

# The installed CLI from an empty folder, on a copy of the record.
set(work ${PREFIX}/../install_tree_work)
file(REMOVE_RECURSE ${work})
file(MAKE_DIRECTORY ${work})
file(COPY ${RECORD} DESTINATION ${work})
get_filename_component(record_name ${RECORD} NAME)
execute_process(COMMAND ${PREFIX}/bin/deltamatch-cli --version WORKING_DIRECTORY ${work} RESULT_VARIABLE rc
                OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0 OR NOT out MATCHES "^deltamatch-cli ${VERSION}")
  message(FATAL_ERROR "installed deltamatch-cli --version: ${rc} '${out}'")
endif()
execute_process(COMMAND ${PREFIX}/bin/deltamatch-cli info ${record_name} WORKING_DIRECTORY ${work}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "installed deltamatch-cli info: ${rc}\n${out}\n${err}")
endif()
if(GUI)
  set(ENV{QT_QPA_PLATFORM} offscreen)
  execute_process(COMMAND ${PREFIX}/bin/deltamatch ${record_name} --screenshot shot.png --size 800x600
                  WORKING_DIRECTORY ${work} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT EXISTS ${work}/shot.png)
    message(FATAL_ERROR "installed deltamatch --screenshot: ${rc}\n${out}\n${err}")
  endif()
endif()
message(STATUS "installed tree in ${PREFIX} is complete; the installed programs run from ${work}")

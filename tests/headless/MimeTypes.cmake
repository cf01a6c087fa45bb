# The shared-mime-info types of resources/deltamatch-mime.xml in a private MIME database: a project
# (*.dmproj) is application/x-deltamatch-project; a deltamatch-record is recognised by its first line
# ("# deltamatch-record") where no glob decides (GIO takes a unique glob match, so a .csv record stays
# text/csv, its parent type); another text file is not a record.
#   cmake -DMIME_XML=... -DRECORD=... -DWORK=... -DUPDATE_MIME_DATABASE=... -DGIO=... -P MimeTypes.cmake
cmake_minimum_required(VERSION 3.21)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/share/mime/packages ${WORK}/files)
configure_file(${MIME_XML} ${WORK}/share/mime/packages/io.github.deltamatch.DeltaMatch.xml COPYONLY)
execute_process(COMMAND ${UPDATE_MIME_DATABASE} ${WORK}/share/mime RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "update-mime-database: ${rc} ${err}")
endif()
file(WRITE ${WORK}/files/job.dmproj "{\"schema\": 3}\n")
configure_file(${RECORD} ${WORK}/files/blow-record COPYONLY)
file(WRITE ${WORK}/files/other-table "a,b\n1,2\n")
set(ENV{XDG_DATA_DIRS} "${WORK}/share:/usr/share")
foreach(pair "job.dmproj=application/x-deltamatch-project" "blow-record=text/x-deltamatch-record"
             "other-table=text/plain")
  string(REPLACE "=" ";" pair "${pair}")
  list(GET pair 0 name)
  list(GET pair 1 type)
  execute_process(COMMAND ${GIO} info -a standard::content-type ${WORK}/files/${name} OUTPUT_VARIABLE out
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0 OR NOT out MATCHES "content-type: ${type}\n")
    message(FATAL_ERROR "${name}: expected ${type}, gio says:\n${out}")
  endif()
endforeach()

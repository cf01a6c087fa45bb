# Runs one program the way a headless machine does (no XDG_RUNTIME_DIR, no DISPLAY, no platform chosen
# unless PLATFORM is given) and fails when its standard error holds a Qt warning: QStandardPaths (the
# runtime directory), a "qt." logging category, QWidget, QFont/fontconfig or propagateSizeHints lines.
#   cmake "-DCOMMAND=prog|arg|..." [-DPLATFORM=offscreen] [-DWORKDIR=dir] -P QuietStderr.cmake
# (arguments separated by '|', which survives add_test where ';' would not).
cmake_minimum_required(VERSION 3.21)
if(NOT COMMAND)
  message(FATAL_ERROR "QuietStderr.cmake: -DCOMMAND=... is required")
endif()
string(REPLACE "|" ";" COMMAND "${COMMAND}")
unset(ENV{XDG_RUNTIME_DIR})
unset(ENV{DISPLAY})
unset(ENV{WAYLAND_DISPLAY})
unset(ENV{QT_QPA_PLATFORM})
if(PLATFORM)
  set(ENV{QT_QPA_PLATFORM} ${PLATFORM})
endif()
if(NOT WORKDIR)
  set(WORKDIR ${CMAKE_CURRENT_BINARY_DIR})
endif()
execute_process(COMMAND ${COMMAND} WORKING_DIRECTORY ${WORKDIR} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "exit code ${rc}\nstdout:\n${out}\nstderr:\n${err}")
endif()
string(REGEX MATCHALL "[^\n]*(QStandardPaths|XDG_RUNTIME_DIR|[^A-Za-z]qt\\.[a-z]|QWidget|QFont|Fontconfig|propagateSizeHints|QPainter|QPixmap)[^\n]*"
       warnings "\n${err}")
if(warnings)
  string(REPLACE ";" "\n" warnings "${warnings}")
  message(FATAL_ERROR "Qt warnings on stderr:\n${warnings}\n(full stderr:\n${err})")
endif()
message(STATUS "stderr clean (${rc}):\n${err}")

# Include-what-you-use check for Qwt: every Qwt class or namespace that a source file names must be
# declared by a Qwt header that the file includes itself or through one of this project's own headers
# (followed transitively). What Qwt's headers happen to include does not count: Qwt 6.1.4 pulls
# qwt_text.h and qwt_interval.h into many of its headers, Qwt 6.2 forward-declares them, so code that
# relied on the indirect includes compiled on Qt 5 + Qwt 6.1 and failed on Qt 6 + Qwt 6.2.
#
# The class -> header map is read from the installed Qwt headers (class and namespace definitions,
# not forward declarations), so it is right for the Qwt the build uses. A header that defines a class
# also provides its base classes (QwtPlotCurve's header brings QwtPlotItem in every Qwt version). A header that only
# forward-declares a Qwt class (`class QwtText;`) needs no include for it.
#
# Usage: cmake -DDM_SOURCE_DIR=<repo> "-DDM_QWT_INCLUDE_DIRS=<dir;dir>" -P check_qwt_includes.cmake
# Scans widgets/, app/ and tests/ (.h and .cpp). Exits non-zero and lists the offenders on failure.
cmake_minimum_required(VERSION 3.21)

if(NOT DM_SOURCE_DIR OR NOT DM_QWT_INCLUDE_DIRS)
  message(FATAL_ERROR "check_qwt_includes: pass -DDM_SOURCE_DIR=... and -DDM_QWT_INCLUDE_DIRS=...")
endif()

# --- class/namespace -> Qwt header, from the installed headers -------------------------------------
set(_qwt_headers "")
foreach(dir IN LISTS DM_QWT_INCLUDE_DIRS)
  file(GLOB _h "${dir}/qwt*.h")
  list(APPEND _qwt_headers ${_h})
endforeach()
if(NOT _qwt_headers)
  message(FATAL_ERROR "check_qwt_includes: no qwt*.h in ${DM_QWT_INCLUDE_DIRS}")
endif()

set(_known "")
foreach(header IN LISTS _qwt_headers)
  get_filename_component(name "${header}" NAME)
  file(READ "${header}" text)
  # Definitions: `class [QWT_EXPORT] QwtName [QWT_FINAL] {` or `... : public Base`, and
  # `namespace QwtName {`. A forward declaration ends in `;` and does not match.
  string(REGEX MATCHALL "(class|struct)[ \t]+(QWT_EXPORT[ \t]+)?Qwt[A-Za-z0-9_]+([ \t]+QWT_FINAL)?[ \t\r\n]*[:{]"
         defs "${text}")
  string(REGEX MATCHALL "namespace[ \t]+Qwt[A-Za-z0-9_]+[ \t\r\n]*{" nss "${text}")
  foreach(def IN LISTS defs nss)
    string(REGEX MATCH "Qwt[A-Za-z0-9_]+" cls "${def}")
    if(NOT DEFINED _hdr_${cls})
      set(_hdr_${cls} "${name}")
      list(APPEND _known "${cls}")
    endif()
  endforeach()
  # Base classes: a header that defines QwtPlotCurve includes its bases' headers in every version.
  string(REGEX MATCHALL "class[ \t]+(QWT_EXPORT[ \t]+)?Qwt[A-Za-z0-9_]+([ \t]+QWT_FINAL)?[ \t\r\n]*:[^{;]*{"
         derived "${text}")
  foreach(def IN LISTS derived)
    string(REGEX MATCHALL "Qwt[A-Za-z0-9_]+" names "${def}")
    list(POP_FRONT names cls)
    list(APPEND _bases_${cls} ${names})
  endforeach()
endforeach()

# The classes a Qwt header provides: its own and, transitively, their base classes.
foreach(cls IN LISTS _known)
  set(h "${_hdr_${cls}}")
  set(queue "${cls}")
  set(done "")
  while(queue)
    list(POP_FRONT queue c)
    if(c IN_LIST done)
      continue()
    endif()
    list(APPEND done "${c}")
    list(APPEND _provides_${h} "${c}")
    list(APPEND queue ${_bases_${c}})
  endwhile()
endforeach()

# --- Qwt methods whose result needs a complete Qwt class ------------------------------------------
# `QwtInterval interval() const;` in qwt_plot_zoneitem.h: a call to interval() needs QwtInterval
# complete even when the file never spells the name (Qwt 6.2 only forward-declares it there). Per
# Qwt header: by-value returns (any call), references (`name(...).member`) and pointers
# (`name(...)->member`). Only methods of the Qwt headers a file sees (with Qwt's own includes) count.
foreach(header IN LISTS _qwt_headers)
  get_filename_component(name "${header}" NAME)
  file(STRINGS "${header}" decls
       REGEX "^[ \t]*(virtual[ \t]+|static[ \t]+|inline[ \t]+|const[ \t]+)*Qwt[A-Za-z0-9_]+[ \t]*[&*]?[ \t]*[a-z][A-Za-z0-9_]*[ \t]*\\(")
  file(STRINGS "${header}" incs REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]qwt[A-Za-z0-9_]*\\.h[>\"]")
  set(_qinc_${name} "")
  foreach(line IN LISTS incs)
    string(REGEX MATCH "qwt[A-Za-z0-9_]*\\.h" inc "${line}")
    list(APPEND _qinc_${name} "${inc}")
  endforeach()
  set(_meth_${name} "")
  foreach(line IN LISTS decls)
    if(line MATCHES "(Qwt[A-Za-z0-9_]+)[ \t]*([&*]?)[ \t]*([a-z][A-Za-z0-9_]*)[ \t]*\\(")
      set(cls "${CMAKE_MATCH_1}")
      set(kind "${CMAKE_MATCH_2}")
      set(meth "${CMAKE_MATCH_3}")
      if(kind STREQUAL "&")
        set(kind "ref")
      elseif(kind STREQUAL "*")
        set(kind "ptr")
      else()
        set(kind "val")
      endif()
      if(DEFINED _hdr_${cls} AND NOT _hdr_${cls} STREQUAL name)
        list(APPEND _meth_${name} "${meth}:${kind}:${cls}")
      endif()
    endif()
  endforeach()
endforeach()

# --- the project's files ---------------------------------------------------------------------------
file(GLOB_RECURSE _sources
     "${DM_SOURCE_DIR}/widgets/*.h" "${DM_SOURCE_DIR}/widgets/*.cpp"
     "${DM_SOURCE_DIR}/app/*.h" "${DM_SOURCE_DIR}/app/*.cpp"
     "${DM_SOURCE_DIR}/tests/*.h" "${DM_SOURCE_DIR}/tests/*.cpp")

# Reads a file's direct includes into <prefix>_qwt (Qwt header names) and <prefix>_own (absolute
# paths of this project's headers, resolved against the repository root and the file's folder).
function(dm_read_includes file prefix)
  file(STRINGS "${file}" lines REGEX "^[ \t]*#[ \t]*include")
  get_filename_component(here "${file}" DIRECTORY)
  set(qwt "")
  set(own "")
  foreach(line IN LISTS lines)
    if(line MATCHES "include[ \t]*[<\"](qwt[A-Za-z0-9_]*\\.h)[>\"]")
      list(APPEND qwt "${CMAKE_MATCH_1}")
    elseif(line MATCHES "include[ \t]*[<\"]([^>\"]+\\.h)[>\"]")
      set(inc "${CMAKE_MATCH_1}")
      foreach(base IN ITEMS "${DM_SOURCE_DIR}" "${here}" "${DM_SOURCE_DIR}/tests/support")
        if(EXISTS "${base}/${inc}")
          get_filename_component(abs "${base}/${inc}" ABSOLUTE)
          list(APPEND own "${abs}")
          break()
        endif()
      endforeach()
    endif()
  endforeach()
  set(${prefix}_qwt "${qwt}" PARENT_SCOPE)
  set(${prefix}_own "${own}" PARENT_SCOPE)
endfunction()

# The Qwt headers a file sees through its own includes and this project's headers (transitively).
function(dm_visible_qwt file out)
  set(seen "")
  set(queue "${file}")
  set(result "")
  while(queue)
    list(POP_FRONT queue f)
    if(f IN_LIST seen)
      continue()
    endif()
    list(APPEND seen "${f}")
    dm_read_includes("${f}" inc)
    list(APPEND result ${inc_qwt})
    list(APPEND queue ${inc_own})
  endwhile()
  list(REMOVE_DUPLICATES result)
  set(${out} "${result}" PARENT_SCOPE)
endfunction()

set(_failures 0)
set(_checked 0)
foreach(src IN LISTS _sources)
  file(READ "${src}" text)
  if(NOT text MATCHES "Qwt[A-Z]")
    continue()
  endif()
  math(EXPR _checked "${_checked} + 1")
  # Drop line comments and string literals, so prose like "QwtPlot's hint" does not count.
  string(REGEX REPLACE "//[^\n]*" "" code "${text}")
  string(REGEX REPLACE "\"([^\"\\\\\n]|\\\\.)*\"" "\"\"" code "${code}")
  string(REGEX MATCHALL "Qwt[A-Z][A-Za-z0-9_]*" used "${code}")
  list(REMOVE_DUPLICATES used)
  foreach(cls IN LISTS _known)
    unset(_via_${cls})
  endforeach()
  dm_visible_qwt("${src}" visible)
  file(RELATIVE_PATH rel "${DM_SOURCE_DIR}" "${src}")
  # Qwt headers seen with Qwt's own includes: their methods are the ones this file can call.
  set(seen "")
  set(queue ${visible})
  while(queue)
    list(POP_FRONT queue h)
    if(h IN_LIST seen)
      continue()
    endif()
    list(APPEND seen "${h}")
    list(APPEND queue ${_qinc_${h}})
  endwhile()
  foreach(h IN LISTS seen)
    foreach(entry IN LISTS _meth_${h})
      string(REPLACE ":" ";" parts "${entry}")
      list(GET parts 0 meth)
      list(GET parts 1 kind)
      list(GET parts 2 cls)
      if(cls IN_LIST used)
        continue()
      endif()
      # QAction::icon(), QWidget::windowIcon() and friends return QIcon: a call to icon() tells nothing
      # about QwtGraphic (QwtLegendData::icon) without the type of its object.
      if(meth STREQUAL "icon")
        continue()
      endif()
      if(kind STREQUAL "val")
        set(pattern "[.>:][ \t]*${meth}[ \t]*\\(|[^A-Za-z0-9_.>:]${meth}[ \t]*\\(")
      elseif(kind STREQUAL "ref")
        set(pattern "[^A-Za-z0-9_]${meth}[ \t]*\\([^()]*\\)[ \t]*\\.")
      else()
        set(pattern "[^A-Za-z0-9_]${meth}[ \t]*\\([^()]*\\)[ \t]*->")
      endif()
      if(code MATCHES "${pattern}")
        list(APPEND used "${cls}")
        set(_via_${cls} " (through ${meth}())")
      endif()
    endforeach()
  endforeach()
  foreach(cls IN LISTS used)
    if(NOT DEFINED _hdr_${cls})
      continue()  # a macro, enum value or a class of another Qwt version
    endif()
    set(need "${_hdr_${cls}}")
    set(provided FALSE)
    foreach(h IN LISTS visible)
      if(cls IN_LIST _provides_${h})
        set(provided TRUE)
        break()
      endif()
    endforeach()
    if(provided)
      continue()
    endif()
    if(src MATCHES "\\.h$" AND code MATCHES "class[ \t]+${cls}[ \t]*;")
      continue()  # forward-declared in a header
    endif()
    message(STATUS "${rel}: uses ${cls}${_via_${cls}} but does not include <${need}> "
                   "(itself or through a project header)")
    math(EXPR _failures "${_failures} + 1")
  endforeach()
endforeach()

list(LENGTH _known _nknown)
if(_failures)
  message(FATAL_ERROR "check_qwt_includes: ${_failures} missing Qwt include(s) in ${_checked} files "
                      "(${_nknown} Qwt classes known)")
endif()
message(STATUS "check_qwt_includes: ${_checked} files using Qwt include what they use (${_nknown} Qwt classes known)")

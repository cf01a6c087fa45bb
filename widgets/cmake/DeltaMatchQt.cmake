# Pick the Qt major version that has a matching Qwt: Qt 6 when a Qwt >= 6.2 built for Qt 6 is
# found (pkg-config module Qt6Qwt6), otherwise Qt 5.15 with Debian's libqwt-qt5-dev (Qt5Qwt6).
# CMAKE_PREFIX_PATH and PKG_CONFIG_PATH are honoured, so a Qwt in a non-system prefix is found.
find_package(PkgConfig REQUIRED)
set(PKG_CONFIG_USE_CMAKE_PREFIX_PATH ON)

set(DM_QT_MAJOR "" CACHE STRING "Force the Qt major version (5 or 6); empty picks automatically")
set(_dm_qt_found FALSE)
if(NOT DM_QT_MAJOR STREQUAL "5")
  find_package(Qt6 QUIET COMPONENTS Core Gui Widgets Svg PrintSupport Concurrent Test)
  if(Qt6_FOUND)
    pkg_check_modules(QWT QUIET IMPORTED_TARGET Qt6Qwt6>=6.2)
    if(QWT_FOUND)
      set(QT_VERSION_MAJOR 6)
      set(_dm_qt_found TRUE)
    endif()
  endif()
endif()
if(NOT _dm_qt_found AND DM_QT_MAJOR STREQUAL "6")
  message(FATAL_ERROR "DM_QT_MAJOR=6, but Qt 6 (Core Gui Widgets Svg PrintSupport Concurrent Test) or the "
                      "pkg-config module Qt6Qwt6>=6.2 was not found: put the Qwt prefix in CMAKE_PREFIX_PATH and "
                      "its lib/pkgconfig in PKG_CONFIG_PATH (README: Building against Qt 6)")
endif()
if(NOT _dm_qt_found)
  find_package(Qt5 5.15 QUIET COMPONENTS Core Gui Widgets Svg PrintSupport Concurrent Test)
  if(NOT Qt5_FOUND)
    message(FATAL_ERROR "DeltaMatch needs Qt 5.15 (Core, Gui, Widgets, Svg, PrintSupport, Concurrent, Test): "
                        "install the Debian packages qtbase5-dev and libqt5svg5-dev (bash .ci/install-deps.sh)")
  endif()
  pkg_check_modules(QWT QUIET IMPORTED_TARGET Qt5Qwt6)
  if(NOT QWT_FOUND)
    # Name the Debian package of every module pkg-config misses (Debian's Qt5Qwt6.pc requires Qt5OpenGL).
    execute_process(COMMAND ${PKG_CONFIG_EXECUTABLE} --print-errors --exists Qt5Qwt6 ERROR_VARIABLE _dm_pc_error
                    OUTPUT_QUIET)
    set(_dm_missing "")
    foreach(_dm_pair Qt5Qwt6=libqwt-qt5-dev Qt5OpenGL=libqt5opengl5-dev Qt5Svg=libqt5svg5-dev
                     Qt5Widgets=qtbase5-dev Qt5Gui=qtbase5-dev Qt5Core=qtbase5-dev Qt5PrintSupport=qtbase5-dev
                     Qt5Concurrent=qtbase5-dev)
      string(REPLACE "=" ";" _dm_kv "${_dm_pair}")
      list(GET _dm_kv 0 _dm_module)
      list(GET _dm_kv 1 _dm_deb)
      if(_dm_pc_error MATCHES "Package '?${_dm_module}'?[ ,]")
        list(APPEND _dm_missing "${_dm_module} (Debian package ${_dm_deb})")
      endif()
    endforeach()
    string(REPLACE ";" ", " _dm_missing "${_dm_missing}")
    message(FATAL_ERROR "pkg-config module Qt5Qwt6 is not usable; missing: ${_dm_missing}\n${_dm_pc_error}"
                        "Install them with bash .ci/install-deps.sh.")
  endif()
  set(QT_VERSION_MAJOR 5)
endif()
set(QT_VERSION_MAJOR ${QT_VERSION_MAJOR} CACHE INTERNAL "Qt major version in use")
set(DM_QT_VERSION ${Qt${QT_VERSION_MAJOR}Core_VERSION})
message(STATUS "DeltaMatch GUI: Qt ${DM_QT_VERSION} with Qwt ${QWT_VERSION} (pkg-config Qt${QT_VERSION_MAJOR}Qwt6)")

set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)
set(CMAKE_AUTOUIC OFF)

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
  find_package(Qt5 5.15 REQUIRED COMPONENTS Core Gui Widgets Svg PrintSupport Concurrent Test)
  pkg_check_modules(QWT REQUIRED IMPORTED_TARGET Qt5Qwt6)
  set(QT_VERSION_MAJOR 5)
endif()
set(QT_VERSION_MAJOR ${QT_VERSION_MAJOR} CACHE INTERNAL "Qt major version in use")
set(DM_QT_VERSION ${Qt${QT_VERSION_MAJOR}Core_VERSION})
message(STATUS "DeltaMatch GUI: Qt ${DM_QT_VERSION} with Qwt ${QWT_VERSION} (pkg-config Qt${QT_VERSION_MAJOR}Qwt6)")

set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)
set(CMAKE_AUTOUIC OFF)

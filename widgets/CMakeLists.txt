# DeltaMatch::widgets: Qt + Qwt views over the engine (PlotView and the views built on it).
# Qt 5.15 or Qt 6 is chosen in cmake/DeltaMatchQt.cmake; this code uses only API present in both
# (and in Qwt 6.1 and 6.2).
file(GLOB DM_WIDGETS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB DM_WIDGETS_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h)

add_library(dm_widgets STATIC ${DM_WIDGETS_SOURCES} ${DM_WIDGETS_HEADERS})
add_library(DeltaMatch::widgets ALIAS dm_widgets)
set_target_properties(dm_widgets PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
# Include root is the repository root, so users write `#include "widgets/PlotView.h"`.
target_include_directories(dm_widgets PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dm_widgets
  PUBLIC DeltaMatch::core
         Qt${QT_VERSION_MAJOR}::Widgets Qt${QT_VERSION_MAJOR}::Gui Qt${QT_VERSION_MAJOR}::Svg
         Qt${QT_VERSION_MAJOR}::PrintSupport Qt${QT_VERSION_MAJOR}::Concurrent
         PkgConfig::QWT
  PRIVATE dm_warnings)
# Fail the build on API deprecated before Qt 5.15, so the same code keeps compiling on Qt 6.
target_compile_definitions(dm_widgets PUBLIC QT_DISABLE_DEPRECATED_BEFORE=0x050F00)
# No `signals`/`slots`/`emit` macros: engine headers (e.g. SynthResult::signals) are included next to Qt
# (the CLI, tests), and the force-included Qwt header below brings Qt into every translation unit.
target_compile_definitions(dm_widgets PUBLIC QT_NO_KEYWORDS)
target_compile_features(dm_widgets PUBLIC cxx_std_20)

# Qwt 6.1.x declares `explicit QwtSeriesStore<T>();` and `~QwtSeriesStore<T>();`, which C++20
# rejects (template-id constructor/destructor, CWG 2237; GCC >= 11 errors on the destructor, Clang
# on both). When the installed header has them, every user of the widgets is compiled with a copy
# that declares `QwtSeriesStore()` and `~QwtSeriesStore()`: the copy is force-included and its
# include guard stops the original from being parsed. A fixed Qwt needs nothing.
find_file(DM_QWT_SERIES_STORE_H qwt_series_store.h PATHS ${QWT_INCLUDE_DIRS} NO_DEFAULT_PATH NO_CACHE)
if(DM_QWT_SERIES_STORE_H)
  file(READ ${DM_QWT_SERIES_STORE_H} _dm_store)
  set(_dm_bad_decl "(explicit |~)QwtSeriesStore<T>\\(\\)")
  string(REGEX MATCH "${_dm_bad_decl}" _dm_bad "${_dm_store}")
  if(_dm_bad)
    string(REGEX REPLACE "${_dm_bad_decl}" "\\1QwtSeriesStore()" _dm_store "${_dm_store}")
    set(_dm_fix_dir ${CMAKE_CURRENT_BINARY_DIR}/qwt_cxx20)
    file(WRITE ${_dm_fix_dir}/qwt_series_store.h.in "${_dm_store}")
    # COPYONLY rewrites only on change, so reconfiguring does not rebuild everything.
    configure_file(${_dm_fix_dir}/qwt_series_store.h.in ${_dm_fix_dir}/qwt_series_store.h COPYONLY)
    target_compile_options(dm_widgets PUBLIC "SHELL:-include ${_dm_fix_dir}/qwt_series_store.h")
    message(STATUS "DeltaMatch GUI: using a C++20-fixed copy of ${DM_QWT_SERIES_STORE_H}")
  endif()
endif()

set_target_properties(dm_widgets PROPERTIES AUTOMOC ON POSITION_INDEPENDENT_CODE ON)

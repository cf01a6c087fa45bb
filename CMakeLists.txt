cmake_minimum_required(VERSION 3.21)
# The one place the version is set: DeltaMatchVersion.h (GUI, CLI), the metainfo and the package use it.
project(DeltaMatch VERSION 0.1.0 LANGUAGES CXX)
include(GNUInstallDirs)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DM_WERROR "Treat warnings as errors" OFF)
option(DM_BUILD_GUI "Build the Qt/Qwt widgets and the GUI" ON)
option(DM_BUILD_TESTS "Build the GoogleTest suites" ON)
option(DM_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(DM_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(DM_TSAN "Build with ThreadSanitizer (the threaded code's tests: dm_thread_tests)" OFF)
option(DM_BUILD_FUZZ "Build the libFuzzer harnesses (clang only; instruments the whole build)" OFF)

# Common warning set, applied per target through this interface library.
add_library(dm_warnings INTERFACE)
target_compile_options(dm_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                             -Wno-sign-conversion $<$<BOOL:${DM_WERROR}>:-Werror>)
# GCC 12 reports false -Wrestrict positives inside libstdc++ string concatenation at -O2/-O3 (GCC PR 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(dm_warnings INTERFACE -Wno-restrict)
endif()
if(DM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(DM_TSAN)
  if(DM_SANITIZE)
    message(FATAL_ERROR "DM_TSAN and DM_SANITIZE exclude each other (ThreadSanitizer cannot run with ASan)")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

if(DM_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "DM_BUILD_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# A missing dependency stops the configure step naming the Debian package that provides it (the one
# way we catch an incomplete install list; .ci/install-deps.sh installs them all, and tests/fresh-machine.sh
# shows on a fresh Debian root that the list is complete). A macro, so the package's variables stay visible.
macro(dm_require_package name debian)
  find_package(${name} ${ARGN} QUIET)
  if(NOT ${name}_FOUND)
    message(FATAL_ERROR "DeltaMatch needs the CMake package ${name}: install the Debian package ${debian} "
                        "(bash .ci/install-deps.sh installs every package the build needs)")
  endif()
endmacro()
dm_require_package(Eigen3 libeigen3-dev 3.4 NO_MODULE)
dm_require_package(nlohmann_json nlohmann-json3-dev 3.10)

add_subdirectory(core)
if(DM_BUILD_GUI)
  include(widgets/cmake/DeltaMatchQt.cmake)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)
add_subdirectory(resources)

if(DM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DM_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
include(resources/Packaging.cmake)  # cpack -G DEB

message(STATUS "DeltaMatch ${PROJECT_VERSION}: build type ${CMAKE_BUILD_TYPE}, Eigen ${Eigen3_VERSION}, "
               "GUI ${DM_BUILD_GUI}, tests ${DM_BUILD_TESTS}, bench ${DM_BUILD_BENCH}, werror ${DM_WERROR}, "
               "sanitize ${DM_SANITIZE}, tsan ${DM_TSAN}, fuzz ${DM_BUILD_FUZZ}")

# DeltaMatch::core: the engine. C++20 + Eigen (+ header-only nlohmann-json, libcsv for tokenizing).
# No Qt here, ever: the before-stop hook and CI check it.
file(GLOB_RECURSE DM_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB_RECURSE DM_CORE_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h)

find_path(CSV_INCLUDE_DIR csv.h REQUIRED)
find_library(CSV_LIBRARY csv REQUIRED)
# The site database (core/site): the sqlite3 C API.
dm_require_package(SQLite3 libsqlite3-dev)

add_library(dm_core STATIC ${DM_CORE_SOURCES} ${DM_CORE_HEADERS})
add_library(DeltaMatch::core ALIAS dm_core)
set_target_properties(dm_core PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
target_include_directories(dm_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${CSV_INCLUDE_DIR})
target_link_libraries(dm_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE ${CSV_LIBRARY} SQLite::SQLite3 dm_warnings)
target_compile_features(dm_core PUBLIC cxx_std_20)
set_target_properties(dm_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The characteristics solver's skin-node loop is written as selects so that it vectorizes. GCC will only
# if-convert it when FP operations may be assumed not to trap: -fno-trapping-math (Clang's default) changes no
# value, rounding or NaN/Inf result (unlike -ffast-math, which is not used), only the FP exception flags.
# -ffp-contract=off: the loop's AVX2 build must round exactly as the baseline one (no fused multiply-adds).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/solver/CharacteristicsSolver.cpp PROPERTIES
                              COMPILE_OPTIONS "-fno-trapping-math;-ffp-contract=off")
elseif(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/solver/CharacteristicsSolver.cpp PROPERTIES
                              COMPILE_OPTIONS -ffp-contract=off)
endif()

dm_require_package(GTest libgtest-dev)
include(GoogleTest)

# Test data root, so tests find data/ and tests/data/ from any build directory.
set(DM_SOURCE_DIR_DEFINE DM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The CLI end-to-end tests (core/Cli*Test.cpp: each runs deltamatch-cli as a process) are dm_cli_tests, below;
# ThreadsCli stays in core/ThreadsTest.cpp, which is dm_thread_tests as well (ThreadSanitizer).
file(GLOB DM_CORE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
file(GLOB DM_CLI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/Cli*Test.cpp)
list(REMOVE_ITEM DM_CORE_TEST_SOURCES ${DM_CLI_TEST_SOURCES})
add_executable(dm_core_tests ${DM_CORE_TEST_SOURCES})
target_include_directories(dm_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(dm_core_tests PRIVATE DeltaMatch::core GTest::gtest_main dm_warnings)
target_compile_definitions(dm_core_tests PRIVATE ${DM_SOURCE_DIR_DEFINE}
                           DM_CLI_PATH="$<TARGET_FILE:deltamatch-cli>")
add_dependencies(dm_core_tests deltamatch-cli)
if(DM_BUILD_GUI)
  target_compile_definitions(dm_core_tests PRIVATE DM_CLI_HAS_FIGURES=1)
endif()
gtest_discover_tests(dm_core_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)

# The CLI end to end: deltamatch-cli run as a process (DM_CLI_PATH) on the bundled data, labelled cli.
add_executable(dm_cli_tests ${DM_CLI_TEST_SOURCES})
target_include_directories(dm_cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(dm_cli_tests PRIVATE DeltaMatch::core GTest::gtest_main dm_warnings)
target_compile_definitions(dm_cli_tests PRIVATE ${DM_SOURCE_DIR_DEFINE} DM_CLI_PATH="$<TARGET_FILE:deltamatch-cli>")
add_dependencies(dm_cli_tests deltamatch-cli)
if(DM_BUILD_GUI)
  target_compile_definitions(dm_cli_tests PRIVATE DM_CLI_HAS_FIGURES=1)
endif()
gtest_discover_tests(dm_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli)

# The threaded code's tests on their own (also part of dm_core_tests): the ThreadSanitizer job builds and runs
# only this (tests/run-sanitizers.sh), labelled threads.
add_executable(dm_thread_tests ${CMAKE_CURRENT_SOURCE_DIR}/core/ThreadsTest.cpp)
target_include_directories(dm_thread_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(dm_thread_tests PRIVATE DeltaMatch::core GTest::gtest_main dm_warnings)
target_compile_definitions(dm_thread_tests PRIVATE ${DM_SOURCE_DIR_DEFINE} DM_CLI_PATH="$<TARGET_FILE:deltamatch-cli>")
add_dependencies(dm_thread_tests deltamatch-cli)
if(DM_TSAN)
  gtest_discover_tests(dm_thread_tests DISCOVERY_TIMEOUT 60 TEST_PREFIX "tsan." PROPERTIES LABELS threads)
endif()

if(DM_BUILD_GUI)
  file(GLOB DM_WIDGET_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/widgets/*.cpp)
  if(DM_WIDGET_TEST_SOURCES)
    add_executable(dm_widget_tests ${DM_WIDGET_TEST_SOURCES})
    target_include_directories(dm_widget_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
    target_link_libraries(dm_widget_tests PRIVATE DeltaMatch::widgets GTest::gtest_main dm_warnings)
    target_compile_definitions(dm_widget_tests PRIVATE ${DM_SOURCE_DIR_DEFINE})
    gtest_discover_tests(dm_widget_tests DISCOVERY_TIMEOUT 60
                         PROPERTIES LABELS widgets ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
  endif()
endif()

if(DM_BUILD_GUI)
  # Include what you use, for Qwt: each Qwt class a file names (or gets from a Qwt call) must come from a
  # Qwt header the file includes, itself or through a project header, never only through Qwt's own
  # includes (Qwt 6.1 pulls in qwt_text.h and qwt_interval.h where 6.2 forward-declares them).
  add_test(NAME qwt_includes
           COMMAND ${CMAKE_COMMAND} -DDM_SOURCE_DIR=${PROJECT_SOURCE_DIR} "-DDM_QWT_INCLUDE_DIRS=${QWT_INCLUDE_DIRS}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_qwt_includes.cmake)
  set_tests_properties(qwt_includes PROPERTIES LABELS "lint;widgets")

  # The main window driven in-process (offscreen): projects, blow navigator, match all, solutions, units.
  file(GLOB DM_GUI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.cpp)
  if(DM_GUI_TEST_SOURCES)
    add_executable(dm_gui_tests ${DM_GUI_TEST_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/widgets/QtTestEnvironment.cpp)
    target_include_directories(dm_gui_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
    target_link_libraries(dm_gui_tests PRIVATE dm_gui Qt${QT_VERSION_MAJOR}::Test GTest::gtest_main dm_warnings)
    target_compile_definitions(dm_gui_tests PRIVATE ${DM_SOURCE_DIR_DEFINE})
    gtest_discover_tests(dm_gui_tests DISCOVERY_TIMEOUT 60
                         PROPERTIES LABELS widgets ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
  endif()

  # The GUI end to end, off-screen: open a record, match it on the worker, correlate with a load test,
  # export the PDF report and grab the window once the result is shown (exit 0 only if both were written).
  add_test(NAME gui_match_screenshot
           COMMAND deltamatch ${PROJECT_SOURCE_DIR}/data/f60_mixed.csv --match thesis
                   --load-test ${PROJECT_SOURCE_DIR}/data/loadtests/f60_field.csv
                   --export-report ${CMAKE_CURRENT_BINARY_DIR}/gui_match_report.pdf
                   --screenshot ${CMAKE_CURRENT_BINARY_DIR}/gui_match_screenshot.png --size 1400x900)
  set_tests_properties(gui_match_screenshot PROPERTIES LABELS widgets ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
                       TIMEOUT 120)
  # --export-report alone (issue #20): the report is written and the GUI exits, no screenshot needed.
  add_test(NAME gui_report_only
           COMMAND deltamatch ${PROJECT_SOURCE_DIR}/data/f60_mixed.csv --match thesis
                   --export-report ${CMAKE_CURRENT_BINARY_DIR}/gui_report_only.pdf)
  add_test(NAME gui_report_only_written COMMAND ${CMAKE_COMMAND} -E md5sum ${CMAKE_CURRENT_BINARY_DIR}/gui_report_only.pdf)
  set_tests_properties(gui_report_only PROPERTIES LABELS widgets ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
                       TIMEOUT 120 FIXTURES_SETUP gui_report)
  set_tests_properties(gui_report_only_written PROPERTIES LABELS widgets FIXTURES_REQUIRED gui_report)
  # Projects through the GUI: match and save a project, then reopen it (the record, markers and the
  # solution come back from the file).
  add_test(NAME gui_project_save
           COMMAND deltamatch ${PROJECT_SOURCE_DIR}/data/f60_mixed.csv --match thesis
                   --save-project ${CMAKE_CURRENT_BINARY_DIR}/gui_project.dmproj
                   --screenshot ${CMAKE_CURRENT_BINARY_DIR}/gui_project_save.png)
  add_test(NAME gui_project_open
           COMMAND deltamatch ${CMAKE_CURRENT_BINARY_DIR}/gui_project.dmproj
                   --screenshot ${CMAKE_CURRENT_BINARY_DIR}/gui_project_open.png)
  set_tests_properties(gui_project_save PROPERTIES LABELS widgets ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
                       TIMEOUT 120 FIXTURES_SETUP gui_project)
  set_tests_properties(gui_project_open PROPERTIES LABELS widgets ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
                       TIMEOUT 120 FIXTURES_REQUIRED gui_project)
endif()

# The version of project() reaches the CLI.
add_test(NAME cli_version COMMAND deltamatch-cli --version)
string(REPLACE "." "\\." _dm_version_re "${PROJECT_VERSION}")
set_tests_properties(cli_version PROPERTIES LABELS packaging PASS_REGULAR_EXPRESSION "^deltamatch-cli ${_dm_version_re}\n?$")

# Desktop integration files as installed: AppStream metainfo, desktop entry, MIME types.
find_program(DM_APPSTREAMCLI appstreamcli)
find_program(DM_DESKTOP_FILE_VALIDATE desktop-file-validate)
if(DM_APPSTREAMCLI)
  add_test(NAME packaging_metainfo_valid COMMAND ${DM_APPSTREAMCLI} validate --no-net ${DM_METAINFO})
  set_tests_properties(packaging_metainfo_valid PROPERTIES LABELS packaging)
else()
  message(WARNING "appstreamcli not found (Debian: appstream): packaging_metainfo_valid is not run")
endif()
if(DM_DESKTOP_FILE_VALIDATE)
  add_test(NAME packaging_desktop_file_valid COMMAND ${DM_DESKTOP_FILE_VALIDATE} ${DM_DESKTOP_FILE})
  # desktop-file-validate exits 0 on hints too; any "error:" or "warning:" line fails.
  set_tests_properties(packaging_desktop_file_valid PROPERTIES LABELS packaging FAIL_REGULAR_EXPRESSION "error:;warning:")
else()
  message(WARNING "desktop-file-validate not found (Debian: desktop-file-utils): packaging_desktop_file_valid is not run")
endif()

# cmake --install into a fresh prefix: exactly the programs, desktop files, icons and man pages, and
# the installed programs run outside the source tree.
add_test(NAME packaging_install_tree
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/install_tree/usr
                 -DRECORD=${PROJECT_SOURCE_DIR}/data/f60_mixed.csv -DVERSION=${PROJECT_VERSION} -DGUI=${DM_BUILD_GUI}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/headless/InstallTree.cmake)
set_tests_properties(packaging_install_tree PROPERTIES LABELS packaging TIMEOUT 120)

find_program(DM_UPDATE_MIME_DATABASE update-mime-database)
find_program(DM_GIO gio)
if(DM_UPDATE_MIME_DATABASE AND DM_GIO)
  add_test(NAME packaging_mime_types
           COMMAND ${CMAKE_COMMAND} -DMIME_XML=${PROJECT_SOURCE_DIR}/resources/deltamatch-mime.xml
                   -DRECORD=${PROJECT_SOURCE_DIR}/data/f60_mixed.csv -DWORK=${CMAKE_CURRENT_BINARY_DIR}/mime_types
                   -DUPDATE_MIME_DATABASE=${DM_UPDATE_MIME_DATABASE} -DGIO=${DM_GIO}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/headless/MimeTypes.cmake)
  set_tests_properties(packaging_mime_types PROPERTIES LABELS packaging)
else()
  message(WARNING "update-mime-database or gio not found (Debian: shared-mime-info, libglib2.0-bin): packaging_mime_types is not run")
endif()

# Headless runs print no Qt warnings, with XDG_RUNTIME_DIR unset: the CLI report (no display, no
# platform chosen) and the GUI's off-screen screenshot.
if(DM_BUILD_GUI)
  add_test(NAME headless_cli_report_quiet
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:deltamatch-cli>|report|${PROJECT_SOURCE_DIR}/data/f60_mixed.csv|--out|${CMAKE_CURRENT_BINARY_DIR}/headless_report|--format|png|--method|thesis"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/headless/QuietStderr.cmake)
  add_test(NAME headless_gui_screenshot_quiet
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:deltamatch>|${PROJECT_SOURCE_DIR}/data/f60_mixed.csv|--match|thesis|--screenshot|${CMAKE_CURRENT_BINARY_DIR}/headless_gui.png|--size|1600x1000"
                   -DPLATFORM=offscreen -P ${CMAKE_CURRENT_SOURCE_DIR}/headless/QuietStderr.cmake)
  set_tests_properties(headless_cli_report_quiet headless_gui_screenshot_quiet PROPERTIES LABELS "packaging;widgets"
                       TIMEOUT 300)
endif()

if(DM_BUILD_BENCH)
  add_subdirectory(bench)
endif()

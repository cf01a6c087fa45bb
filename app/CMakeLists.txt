# deltamatch-cli: headless; CLI11 for the command line. deltamatch: the Qt GUI.
# With the GUI enabled the CLI also renders figures through the widgets (off-screen); without it the
# figure options report that they are unavailable.
dm_require_package(CLI11 libcli11-dev)

# The version of project() as a generated header (DM_VERSION_STRING), for both programs.
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/DeltaMatchVersion.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/DeltaMatchVersion.h
               @ONLY)
add_library(dm_version INTERFACE)
target_include_directories(dm_version INTERFACE ${CMAKE_CURRENT_BINARY_DIR}/generated)

file(GLOB DM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
if(DM_BUILD_GUI)
  file(GLOB DM_CLI_FIGURE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/figures/*.cpp)
else()
  file(GLOB DM_CLI_FIGURE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/nofigures/*.cpp)
endif()
add_executable(deltamatch-cli ${DM_CLI_SOURCES} ${DM_CLI_FIGURE_SOURCES})
target_link_libraries(deltamatch-cli PRIVATE DeltaMatch::core CLI11::CLI11 dm_version dm_warnings)
# CLI11 2.1 (Debian 12) is header-only and costs about 7 s of compile time per translation unit, mostly its
# namespace-scope validator objects built in each one; batches of 8 sources compile it 5 times instead of 40
# (about 4 minutes of CI time over the main and the two sanitizer builds).
set_target_properties(deltamatch-cli PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
install(TARGETS deltamatch-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(DM_BUILD_GUI)
  target_link_libraries(deltamatch-cli PRIVATE DeltaMatch::widgets)
endif()

if(DM_BUILD_GUI)
  # The window and its controllers are a library, so that dm_gui_tests can drive the whole window.
  file(GLOB DM_GUI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.h)
  list(FILTER DM_GUI_SOURCES EXCLUDE REGEX "/gui/main\\.cpp$")
  # The window icon and the toolbar icons (resources/deltamatch.qrc), compiled into the library.
  add_library(dm_gui STATIC ${DM_GUI_SOURCES} ${PROJECT_SOURCE_DIR}/resources/deltamatch.qrc)
  target_include_directories(dm_gui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/gui)
  target_link_libraries(dm_gui PUBLIC DeltaMatch::widgets dm_version PRIVATE dm_warnings)
  set_target_properties(dm_gui PROPERTIES AUTOMOC ON AUTORCC ON)
  add_executable(deltamatch ${CMAKE_CURRENT_SOURCE_DIR}/gui/main.cpp)
  target_link_libraries(deltamatch PRIVATE dm_gui dm_warnings)
  install(TARGETS deltamatch RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# Desktop integration and manual pages: what `cmake --install` puts under share/ (GNUInstallDirs).
# The application icon's PNGs are rendered from the SVG at build time with rsvg-convert (librsvg2-bin).
set(DM_APP_ID io.github.deltamatch.DeltaMatch)
set(DM_ICON_SIZES 16 22 24 32 48 64 128 256)

# The metainfo carries the version of project().
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/${DM_APP_ID}.metainfo.xml ${CMAKE_CURRENT_BINARY_DIR}/${DM_APP_ID}.metainfo.xml
               @ONLY)
set(DM_METAINFO ${CMAKE_CURRENT_BINARY_DIR}/${DM_APP_ID}.metainfo.xml PARENT_SCOPE)
set(DM_DESKTOP_FILE ${CMAKE_CURRENT_SOURCE_DIR}/${DM_APP_ID}.desktop PARENT_SCOPE)

# So do the manual pages.
foreach(page deltamatch deltamatch-cli)
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/man/${page}.1 ${CMAKE_CURRENT_BINARY_DIR}/man/${page}.1 @ONLY)
endforeach()
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/man/deltamatch-cli.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
# The licence where Debian looks for it.
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/deltamatch RENAME copyright)

if(DM_BUILD_GUI)
  find_program(DM_RSVG_CONVERT rsvg-convert REQUIRED)
  set(_dm_svg ${CMAKE_CURRENT_SOURCE_DIR}/${DM_APP_ID}.svg)
  set(_dm_pngs)
  foreach(size IN LISTS DM_ICON_SIZES)
    set(_dm_png ${CMAKE_CURRENT_BINARY_DIR}/icons/${size}x${size}/${DM_APP_ID}.png)
    add_custom_command(OUTPUT ${_dm_png}
                       COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/icons/${size}x${size}
                       COMMAND ${DM_RSVG_CONVERT} --width ${size} --height ${size} --output ${_dm_png} ${_dm_svg}
                       DEPENDS ${_dm_svg}
                       COMMENT "Rendering the ${size}x${size} application icon" VERBATIM)
    list(APPEND _dm_pngs ${_dm_png})
    install(FILES ${_dm_png} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps)
  endforeach()
  add_custom_target(dm_icons ALL DEPENDS ${_dm_pngs})

  install(FILES ${_dm_svg} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
  install(FILES ${DM_APP_ID}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/${DM_APP_ID}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
  install(FILES deltamatch-mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages RENAME ${DM_APP_ID}.xml)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/man/deltamatch.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endif()

# The console's place on the desktop (issue 17): its menu entry and its icon, drawn for the
# project as capek-console.svg and rendered here to the hicolor theme's PNG sizes. The same PNGs
# are the console window's icon (:/icons/SIZE/capek-console.png), so the console needs no SVG
# image plugin (libqt5svg5) at run time.
if(NOT CAPEK_BUILD_CONSOLE)
  return()
endif()
find_program(RSVG_CONVERT rsvg-convert)
if(NOT RSVG_CONVERT)
  message(FATAL_ERROR "rsvg-convert not found: it renders the console's icon (Debian librsvg2-bin; "
                      "scripts/install-deps.sh installs it)")
endif()

set(_svg ${CMAKE_CURRENT_SOURCE_DIR}/capek-console.svg)
set(_pngs)
foreach(size 16 22 24 32 48 64 128 256)
  set(_png ${CMAKE_CURRENT_BINARY_DIR}/icons/${size}/capek-console.png)
  add_custom_command(
    OUTPUT ${_png}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/icons/${size}
    COMMAND ${RSVG_CONVERT} --width ${size} --height ${size} --output ${_png} ${_svg}
    DEPENDS ${_svg}
    COMMENT "Rendering the icon at ${size} px")
  list(APPEND _pngs icons/${size}/capek-console.png)
  install(FILES ${_png} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps)
endforeach()
install(FILES ${_svg} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(FILES capek-console.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)

# The window icon, embedded (:/icons/SIZE/capek-console.png).
capek_embed_qt_resources(capek_icons capek_icons / ${_pngs})
target_link_libraries(capek-console PRIVATE capek_icons)

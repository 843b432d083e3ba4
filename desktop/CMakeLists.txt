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
set(_qrc_files)
foreach(size 16 22 24 32 48 64 128 256)
  set(_png ${CMAKE_CURRENT_BINARY_DIR}/icons/${size}/capek-console.png)
  add_custom_command(
    OUTPUT ${_png}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/icons/${size}
    COMMAND ${RSVG_CONVERT} --width ${size} --height ${size} --output ${_png} ${_svg}
    DEPENDS ${_svg}
    COMMENT "Rendering the icon at ${size} px")
  list(APPEND _pngs ${_png})
  string(APPEND _qrc_files "<file>icons/${size}/capek-console.png</file>\n")
  install(FILES ${_png} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps)
endforeach()
install(FILES ${_svg} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(FILES capek-console.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)

# The window icon, embedded. rcc by hand, as translations/ does: qt5_add_resources scans the qrc
# at configure time, before the PNGs exist.
set(_qrc ${CMAKE_CURRENT_BINARY_DIR}/capek_icons.qrc)
# file(CONFIGURE) writes only when the text changes: a re-configure does not rebuild the console.
file(CONFIGURE OUTPUT ${_qrc} CONTENT "<RCC><qresource prefix=\"/\">\n${_qrc_files}</qresource></RCC>\n")
set(_qrc_cpp ${CMAKE_CURRENT_BINARY_DIR}/qrc_capek_icons.cpp)
add_custom_command(
  OUTPUT ${_qrc_cpp}
  COMMAND Qt5::rcc --name capek_icons --output ${_qrc_cpp} ${_qrc}
  DEPENDS ${_qrc} ${_pngs}
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  COMMENT "Embedding the window icon")
# An OBJECT library linked into capek-console: its objects go straight into the program, so
# the resource registers itself without Q_INIT_RESOURCE.
add_library(capek_icons OBJECT ${_qrc_cpp})
target_link_libraries(capek_icons PRIVATE Qt5::Core)
target_link_libraries(capek-console PRIVATE capek_icons)

# The man pages (issue 17), generated at build time from each program's own --help and
# --version by help_to_man.sh, so that they cannot drift from them; NAME.sections adds what
# --help does not say (the files, see also). gzip -9n: as Debian installs them (no name or
# time stamp inside: the same page from the same program).
find_program(GZIP gzip REQUIRED)

set(_pages)
# capek_man_page(TARGET SUMMARY): TARGET.1.gz, the NAME line "TARGET - SUMMARY".
function(capek_man_page target summary)
  set(_page ${CMAKE_CURRENT_BINARY_DIR}/${target}.1)
  set(_sections ${CMAKE_CURRENT_SOURCE_DIR}/${target}.sections)
  # No display and no leak check: --help and --version need neither (a sanitizer build's
  # LeakSanitizer would otherwise judge these runs).
  add_custom_command(
    OUTPUT ${_page}.gz
    COMMAND ${CMAKE_COMMAND} -E env DISPLAY= WAYLAND_DISPLAY= QT_QPA_PLATFORM= ASAN_OPTIONS=detect_leaks=0
            bash ${CMAKE_CURRENT_SOURCE_DIR}/help_to_man.sh $<TARGET_FILE:${target}> ${target} "${summary}"
            ${_sections} ${CAPEK_VERSION_DAY} ${_page}
    COMMAND ${GZIP} -9nf ${_page}
    DEPENDS ${target} ${_sections} ${CMAKE_CURRENT_SOURCE_DIR}/help_to_man.sh
    COMMENT "Man page ${target}(1) from ${target} --help"
    VERBATIM)
  set(_pages ${_pages} ${_page}.gz PARENT_SCOPE)
  install(FILES ${_page}.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endfunction()

capek_man_page(capek "headless command line of Capek Console (KUKA LBR iiwa 7 shoe-cleaning cell)")
capek_man_page(capek-sim "the simulated cell served over KUKA FRI")
if(CAPEK_BUILD_CONSOLE)
  capek_man_page(capek-console "operator console of the KUKA LBR iiwa 7 shoe-cleaning cell")
endif()
add_custom_target(capek_man_pages ALL DEPENDS ${_pages})

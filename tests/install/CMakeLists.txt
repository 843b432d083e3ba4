# Issue 17: the program as a lab PC gets it, `cmake --install` into a temporary prefix and the
# Debian package from cpack, each checked from the installed files alone (label "install").
# The two trees live under this folder of the build; each fixture's first test makes its own.
set(_here ${CMAKE_CURRENT_SOURCE_DIR})
set(_prefix ${CMAKE_CURRENT_BINARY_DIR}/prefix)
set(_debs ${CMAKE_CURRENT_BINARY_DIR}/deb)
if(CAPEK_BUILD_CONSOLE)
  set(_console 1)
else()
  set(_console 0)
endif()

function(capek_install_test name fixture script)
  add_test(NAME install.${name} COMMAND bash ${_here}/${script} ${ARGN})
  # No display, as on a terminal or over ssh: --help and --version need none.
  set_tests_properties(install.${name} PROPERTIES LABELS install TIMEOUT 300
                                       ENVIRONMENT "DISPLAY=;WAYLAND_DISPLAY=;QT_QPA_PLATFORM=")
  if(fixture MATCHES "^setup:(.*)")
    set_tests_properties(install.${name} PROPERTIES FIXTURES_SETUP ${CMAKE_MATCH_1})
  else()
    set_tests_properties(install.${name} PROPERTIES FIXTURES_REQUIRED "${fixture}")
  endif()
endfunction()

capek_install_test(tree setup:capek_installed install_tree.sh ${PROJECT_BINARY_DIR} ${_prefix} ${_console})
# The install and cpack both run the build's install script, which writes install_manifest.txt
# in the build folder: never both at once (ctest -j).
set_tests_properties(install.tree PROPERTIES RESOURCE_LOCK capek_build_install)
capek_install_test(programs capek_installed installed_programs.sh ${_prefix}/bin $<TARGET_FILE:capek> ${CAPEK_VERSION}
                   ${_console})
capek_install_test(man_pages capek_installed man_pages.sh ${_prefix} ${_console})
if(CAPEK_BUILD_CONSOLE)
  capek_install_test(desktop_entry capek_installed desktop_entry.sh ${_prefix})
endif()

# The package is made from a Release build: a sanitizer build's programs need the sanitizers'
# run-time libraries and are no product (its install tests above still run).
if(CAPEK_SANITIZE)
  return()
endif()
capek_install_test(deb setup:capek_deb deb_build.sh ${PROJECT_BINARY_DIR} ${_debs} ${CAPEK_VERSION})
set_tests_properties(install.deb PROPERTIES RESOURCE_LOCK capek_build_install)
capek_install_test(deb_contents "capek_deb;capek_installed" deb_contents.sh ${_debs} ${CAPEK_VERSION} ${_prefix}
                   ${_console})
# Lintian, Debian's package checker: no error and no warning (its informational tags and why
# they stay: README, Install).
find_program(LINTIAN lintian)
if(LINTIAN)
  capek_install_test(lintian capek_deb lintian.sh ${_debs} ${CAPEK_VERSION})
else()
  message(STATUS "lintian not found: the package's lintian test is not registered (scripts/install-deps.sh installs it)")
endif()

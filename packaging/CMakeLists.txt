# The Debian package (issue 17): `cpack -G DEB` in the build folder makes capek_VERSION_ARCH.deb
# from what `cmake --install` installs, under /usr. Its Depends are dpkg-shlibdeps' reading of
# the programs' shared libraries, so installing it brings in the run-time libraries the programs
# link and nothing of the build (no -dev package, no KDL, no gtest).
set(CAPEK_MAINTAINER "Capek Console maintainers <maintainers@users.noreply.capekconsole.example>"
    CACHE STRING "The Debian package's Maintainer (and its changelog's signer)")

# /usr/share/doc/capek: the copyright file and the changelog Debian policy asks of every package.
# A package whose version has no Debian revision ("-1") is native: its changelog is changelog.gz.
set(_doc ${CMAKE_INSTALL_DATADIR}/doc/capek)
if(CAPEK_VERSION_DATE)
  set(CAPEK_CHANGELOG_DATE "${CAPEK_VERSION_DATE}")  # the commit's: the same package from the same commit
else()
  string(TIMESTAMP CAPEK_CHANGELOG_DATE "%a, %d %b %Y %H:%M:%S +0000" UTC)
endif()
configure_file(changelog.in ${CMAKE_CURRENT_BINARY_DIR}/changelog @ONLY)
find_program(GZIP gzip REQUIRED)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/changelog.gz
  COMMAND ${GZIP} -9nkf ${CMAKE_CURRENT_BINARY_DIR}/changelog
  DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/changelog
  COMMENT "Debian changelog.gz")
add_custom_target(capek_changelog ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/changelog.gz)
install(FILES copyright ${CMAKE_CURRENT_BINARY_DIR}/changelog.gz DESTINATION ${_doc})

execute_process(COMMAND dpkg --print-architecture OUTPUT_VARIABLE _arch OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE _rc ERROR_QUIET)
if(NOT _rc EQUAL 0)
  set(_arch amd64)
endif()

# Lintian's hardening-no-bindnow: the installed programs resolve every symbol at start, so
# that their GOT is read-only (relro + now); a link option only, no object is rebuilt for it.
set_property(TARGET capek capek-sim APPEND PROPERTY LINK_OPTIONS -Wl,-z,relro -Wl,-z,now)
if(TARGET capek-console)
  set_property(TARGET capek-console APPEND PROPERTY LINK_OPTIONS -Wl,-z,relro -Wl,-z,now)
endif()

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME capek)
set(CPACK_PACKAGE_VERSION "${CAPEK_VERSION}")
set(CPACK_PACKAGE_VENDOR "Capek Console")
set(CPACK_PACKAGE_CONTACT "${CAPEK_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${CAPEK_MAINTAINER}")
set(CPACK_DEBIAN_FILE_NAME "capek_${CAPEK_VERSION}_${_arch}.deb")
set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE "${_arch}")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# Debian's Description: CPack writes the summary as its synopsis line, then the long text.
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "operator console for a KUKA LBR iiwa 7 shoe-cleaning cell")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "Capek Console drives a KUKA LBR iiwa 7 robot that cleans shoes with a
rotating brush pressed on the shoe through force compliance (admittance
control over KUKA FRI).
.
Three programs: capek-console, the operator console (Qt 5) with live force
plots, the stiffness and gain editor, safety and I/O box, experiments, a 3D
view and recording; capek, its command line for scripts (kinematics, the
simulated cell, the thesis experiments, payload calibration, cleaning, the
first check of a robot); and capek-sim, a simulated cell speaking FRI over
UDP. Everything runs on a simulated cell (MuJoCo) without a robot.")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Qt's own dialogs (file dialog, message boxes) in the console's language; English without it.
if(CAPEK_BUILD_CONSOLE)
  set(CPACK_DEBIAN_PACKAGE_RECOMMENDS qttranslations5-l10n)
endif()
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS OFF)  # programs only, no library for others
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_DEBIAN_COMPRESSION_TYPE xz)
# The whole build folder is not the package's source: cpack -G DEB packs what is installed only.
set(CPACK_SOURCE_GENERATOR "")
include(CPack)

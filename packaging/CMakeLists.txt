# The Debian package (CPack, DEB): `cmake --build build --target package` or `cd build && cpack`
# writes bulldozer-studio_<version>-<release>_<arch>.deb. Its Depends come from dpkg-shlibdeps
# (dpkg-dev) on the installed executables, i.e. Debian's real package names.
include(GNUInstallDirs)
set(BULLDOZER_DEB_RELEASE 1 CACHE STRING "The Debian revision of the package")
set(BULLDOZER_DEB_MAINTAINER "Bulldozer Studio maintainers <maintainers@bulldozer-studio.example.org>"
    CACHE STRING "The package's Maintainer field")

# /usr/share/doc/bulldozer-studio: the copyright file and the compressed Debian changelog.
set(BULLDOZER_DOC_DIR ${CMAKE_INSTALL_DATADIR}/doc/bulldozer-studio)
configure_file(debian/changelog.in ${CMAKE_CURRENT_BINARY_DIR}/changelog @ONLY)
execute_process(COMMAND gzip -9nc ${CMAKE_CURRENT_BINARY_DIR}/changelog
                OUTPUT_FILE ${CMAKE_CURRENT_BINARY_DIR}/changelog.Debian.gz COMMAND_ERROR_IS_FATAL ANY)
install(FILES debian/copyright ${CMAKE_CURRENT_BINARY_DIR}/changelog.Debian.gz
        DESTINATION ${BULLDOZER_DOC_DIR})

# The manual pages, compressed as Debian wants them.
foreach(page bulldozer bulldozer-studio bulldozer-robot-sim)
  execute_process(COMMAND gzip -9nc ${CMAKE_CURRENT_SOURCE_DIR}/man/${page}.1
                  OUTPUT_FILE ${CMAKE_CURRENT_BINARY_DIR}/${page}.1.gz COMMAND_ERROR_IS_FATAL ANY)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/${page}.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  debian/changelog.in man/bulldozer.1 man/bulldozer-studio.1 man/bulldozer-robot-sim.1)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME bulldozer-studio)
set(CPACK_PACKAGE_VENDOR "Bulldozer Studio contributors")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "mobile-robot path planner with the Bulldozer potential-field technique")
set(CPACK_PACKAGE_DESCRIPTION
    "Bulldozer Studio plans paths for mobile robots with the Bulldozer technique:
an artificial potential field over the whole map, cut into blocks, whose local
minima are backfilled until no trap remains, then a path planned block by
block.

The package holds the application bulldozer-studio (draw and edit maps, plan,
step through the fill, simulate tracking, send the path to a robot), the
command line bulldozer (fill, plan, benchmark against baseline planners) and
the robot simulator bulldozer-robot-sim, with example maps.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_RELEASE ${BULLDOZER_DEB_RELEASE})
set(CPACK_DEBIAN_PACKAGE_MAINTAINER ${BULLDOZER_DEB_MAINTAINER})
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Qt's own translations (the standard dialogs' buttons follow the chosen language).
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "qt6-translations-l10n")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
include(CPack)

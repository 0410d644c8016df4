# Desktop integration, installed with GNUInstallDirs: the icons (hicolor PNG sizes and the SVG),
# the desktop entry, the AppStream metainfo and the MIME types of the scenario and Moving AI files.
include(GNUInstallDirs)
set(BULLDOZER_APP_ID io.github.bulldozerstudio.BulldozerStudio)
foreach(size 16 24 32 48 64 128 256)
  install(FILES icons/hicolor/${size}x${size}/apps/bulldozer-studio.png
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps)
endforeach()
install(FILES icons/bulldozer-studio.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(FILES ${BULLDOZER_APP_ID}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${BULLDOZER_APP_ID}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES bulldozer-studio-mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages
        RENAME bulldozer-studio.xml)

# The hooks bulldozer-studio's command line reaches for its screenshots (--screenshot, --dock,
# --tab, --step, --connect), its measurements (--measure-replans, --measure-strokes) and the
# recovery tests (--autosave-seconds, --paint-obstacle, --restore-recovery-to): a library of their
# own, so that the application's main stays the application's.
file(GLOB HARNESS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(bulldozer_studio_harness STATIC ${HARNESS_SOURCES})
target_link_libraries(bulldozer_studio_harness PUBLIC bulldozer_widgets)

# Qt widgets of Bulldozer Studio: a library the application and the offscreen tests link.
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)
file(GLOB_RECURSE WIDGET_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
if(NOT WIDGET_SOURCES)
  return()
endif()
add_library(bulldozer_widgets STATIC ${WIDGET_SOURCES})
target_include_directories(bulldozer_widgets PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bulldozer_widgets PUBLIC bulldozer_planner bulldozer_transport bulldozer_version Qt6::Widgets
                                               Qt6::Gui Qt6::Svg)
# QCustomPlot built for Qt 6 (the tracking plots); it needs Qt6::PrintSupport found first.
find_package(Qt6 REQUIRED COMPONENTS PrintSupport)
find_package(QCustomPlotQt6 REQUIRED)
target_link_libraries(bulldozer_widgets PRIVATE QCustomPlotQt6::QCustomPlotQt6 Qt6::PrintSupport)
# Where the shipped maps are: the installed share directory, then the source tree for an executable
# inside its build tree (read at run time from bulldozer-build-tree.txt, cmake/BuildTreePaths.cmake).
# The configured install prefix's share directory is the one path compiled in, into one file.
include(GNUInstallDirs)
set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/mainwindow/default_paths.cpp APPEND PROPERTY
  COMPILE_DEFINITIONS BULLDOZER_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/bulldozer-studio")
# The Fill dock's animations (widgets/export/animation_writer.h): animated GIFs through giflib
# (Debian libgif-dev, CMake's FindGIF), MP4 through OpenCV's video writer (FFmpeg).
find_package(GIF REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core videoio)
target_link_libraries(bulldozer_widgets PRIVATE GIF::GIF opencv_videoio)
# Qt Data Visualization (the field views' 3-D surface).
find_package(Qt6 REQUIRED COMPONENTS DataVisualization)
target_link_libraries(bulldozer_widgets PRIVATE Qt6::DataVisualization)
# The translations (Qt 6 LinguistTools, in qt6-tools-dev): translations/*.ts compiled to .qm and
# embedded under :/i18n (setLanguage in widgets/mainwindow/translation.h loads them).
find_package(Qt6 REQUIRED COMPONENTS LinguistTools)
# translations/update-translations.sh regenerates the .ts files; tests/i18n checks them.
qt_add_translations(bulldozer_widgets
  TS_FILES ${PROJECT_SOURCE_DIR}/translations/bulldozer-studio_ar.ts
           ${PROJECT_SOURCE_DIR}/translations/bulldozer-studio_de.ts
  LUPDATE_OPTIONS -no-obsolete)
# The application icon (the PNG sizes scripts/render-icons.sh renders from
# resources/icons/bulldozer-studio.svg: Qt's SVG renderer lacks clip paths) and the tool icons,
# embedded under :/icons (widgets/mainwindow/app_icons.h).
file(GLOB BULLDOZER_TOOL_ICONS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/resources/icons/tools/*.svg)
file(GLOB BULLDOZER_APP_ICONS CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/resources/icons/hicolor/*/apps/bulldozer-studio.png)
qt_add_resources(bulldozer_widgets "bulldozer_icons"
  PREFIX "/icons"
  BASE ${PROJECT_SOURCE_DIR}/resources/icons
  FILES ${BULLDOZER_TOOL_ICONS} ${BULLDOZER_APP_ICONS})

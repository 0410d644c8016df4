# The robot link's Qt side: serial and UDP transports and the link session that drives the planner
# library's MAVLink codec and mission state machines (Qt Core, Serial Port, Network; no widgets).
# The command line, the robot simulator and the application link it.
set(CMAKE_AUTOMOC ON)
file(GLOB_RECURSE TRANSPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
if(NOT TRANSPORT_SOURCES MATCHES "\\.cpp")
  # Nothing compiled yet: an interface library, so that the targets that link it still configure.
  add_library(bulldozer_transport INTERFACE)
  target_link_libraries(bulldozer_transport INTERFACE bulldozer_link bulldozer_vehicle_sim Qt6::Core Qt6::SerialPort Qt6::Network)
  return()
endif()
add_library(bulldozer_transport STATIC ${TRANSPORT_SOURCES})
target_include_directories(bulldozer_transport PUBLIC ${PROJECT_SOURCE_DIR})
# openpty() (the pseudo-terminal pairs the tests and the simulator's --pty make) is in libutil.
target_link_libraries(bulldozer_transport PUBLIC bulldozer_link bulldozer_vehicle_sim Qt6::Core Qt6::SerialPort Qt6::Network util)

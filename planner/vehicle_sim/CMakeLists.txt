# The vehicle side of the link: a simulated robot that speaks MAVLink as our simulator, ArduPilot or PX4.
bulldozer_planner_library(vehicle_sim DEPENDS core link tracking)

# The robot link, Qt-free: MAVLink 2 codec, signing, mission protocol state machines, mission files.
find_package(OpenSSL REQUIRED)  # SHA-256 and random keys for MAVLink 2 signing.
bulldozer_planner_library(link DEPENDS core map tracking PRIVATE_LIBS OpenSSL::Crypto nlohmann_json::nlohmann_json)

# picket-probe: the command line's eyes: checks a scenario and a robot config before a fleet starts, and
# reads sim/truth of a running fleet (health checks, the truth record the fault invariants are checked on)
add_executable(picket-probe main.cpp)
target_link_libraries(picket-probe PRIVATE picket_wire picket_world picket_policy CLI11::CLI11
  nlohmann_json::nlohmann_json spdlog::spdlog)
picket_add_flags(picket-probe)

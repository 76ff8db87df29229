# picket-sim: the DDS server over the world; the pure server logic is its own library (unit-tested)
add_library(picket_server_logic STATIC src/fleet_registry.cpp src/command_gate.cpp src/spawn_planner.cpp
  src/contact_onsets.cpp src/answer_ledger.cpp src/pacing.cpp src/sensor_faults.cpp src/server_options.cpp
  src/run_report.cpp src/presence_desk.cpp)
target_include_directories(picket_server_logic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(picket_server_logic PUBLIC picket_scenario)
picket_add_flags(picket_server_logic)

if(NOT TARGET picket_sensors)
  message(WARNING "picket_sensors is not part of this build: picket-sim is left out")
  return()
endif()
add_library(picket_server STATIC src/sim_server.cpp src/wire_convert.cpp src/robot_link.cpp src/truth_assembly.cpp
  src/snapshot.cpp src/presence_intake.cpp)
target_include_directories(picket_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(picket_server PUBLIC picket_server_logic picket_sensors picket_world picket_wire
  picket_scenario PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
target_include_directories(picket_server PRIVATE ${OpenCV_INCLUDE_DIRS})
picket_add_flags(picket_server)

add_executable(picket-sim main.cpp)
target_link_libraries(picket-sim PRIVATE picket_server CLI11::CLI11)
picket_add_flags(picket-sim)

add_executable(picket-responder responder.cpp responder_convert.cpp)
target_link_libraries(picket-responder PRIVATE picket_wire CLI11::CLI11)
picket_add_flags(picket-responder)

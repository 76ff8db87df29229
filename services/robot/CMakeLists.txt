# the friendly robot's brain as pure libraries, one per folder (no DDS, no ODE, no clock):
# navigation (Algorithm 1 and the local planner), perception (Algorithm 2 and blobs), tracking
# (Algorithm 3), coordination (claims, tracks, assignment), policy (the main loops)
add_subdirectory(navigation)
add_subdirectory(perception)
add_subdirectory(tracking)
add_subdirectory(coordination)
add_subdirectory(policy)

# ---------------------------------------------------------------------------------------------
# picket-robot executable (services/robot/main.cpp + services/robot/node/): added here by the lead
# ---------------------------------------------------------------------------------------------
add_library(picket_robot_node STATIC node/src/robot_node.cpp node/src/robot_wire.cpp node/src/frame_source.cpp)
target_include_directories(picket_robot_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/node/include)
target_link_libraries(picket_robot_node PUBLIC picket_policy picket_wire picket_scenario picket_common_dds)
picket_add_flags(picket_robot_node)

add_executable(picket-robot main.cpp)
target_link_libraries(picket-robot PRIVATE picket_robot_node CLI11::CLI11)
picket_add_flags(picket-robot)

# decentralised coordination: the teammates' claims as plain values, world tracks of intruders,
# and the deterministic assignment rule; depends on nothing
add_library(picket_coordination STATIC src/assignment.cpp src/claim_cadence.cpp src/far_blob.cpp src/fleet_view.cpp
            src/footsteps.cpp src/target_board.cpp)
target_include_directories(picket_coordination PUBLIC include)
picket_add_flags(picket_coordination)

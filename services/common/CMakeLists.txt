# rules more than one service applies, pure (no DDS, no clock): who may speak for a robot
add_library(picket_common STATIC src/claim_ownership.cpp)
target_include_directories(picket_common PUBLIC include)
picket_add_flags(picket_common)
# the same rule over DDS: presence intake and the claims reader's filter (monitor and robots)
add_library(picket_common_dds STATIC src/claim_gate.cpp)
target_link_libraries(picket_common_dds PUBLIC picket_common picket_wire)
picket_add_flags(picket_common_dds)

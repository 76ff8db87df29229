# rules more than one service applies, pure (no DDS, no clock): who may speak for a robot
add_library(picket_common STATIC src/claim_ownership.cpp)
target_include_directories(picket_common PUBLIC include)
picket_add_flags(picket_common)

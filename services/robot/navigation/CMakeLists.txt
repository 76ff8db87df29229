# Algorithm 1: arithmetic-mean navigation on raw sonar values; depends on nothing
add_library(picket_navigation STATIC src/arithmetic_mean_navigation.cpp)
target_include_directories(picket_navigation PUBLIC include)
picket_add_flags(picket_navigation)

# Algorithm 1 (arithmetic-mean navigation on raw sonar values) and the picket policy's local
# planner, wedge escape and explorer; depends on the thesis's constants only
add_library(picket_navigation STATIC src/arithmetic_mean_navigation.cpp src/explorer.cpp src/local_planner.cpp
  src/mover_watch.cpp src/wedge_escape.cpp)
target_include_directories(picket_navigation PUBLIC include)
target_link_libraries(picket_navigation PUBLIC picket_thesis)
picket_add_flags(picket_navigation)

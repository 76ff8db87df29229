# picket_world: the ODE world built from a scenario (floor, walls, obstacles, robots, intruders)
add_library(picket_world STATIC
  src/ode_handles.cpp
  src/motion.cpp
  src/world.cpp)
target_include_directories(picket_world PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(picket_world PUBLIC PkgConfig::ODE picket_scenario)
target_compile_features(picket_world PUBLIC cxx_std_20)
# the same inputs give the same bits: no fused multiply-add contraction in our own arithmetic
target_compile_options(picket_world PRIVATE -ffp-contract=off)
picket_add_flags(picket_world)

# picket_sensors: the robots' sonar rings (ODE rays) and RGB-D cameras (picket_render) over a world
add_library(picket_sensors STATIC
  src/sonar.cpp
  src/camera_rig.cpp
  src/sensors.cpp)
target_include_directories(picket_sensors PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(picket_sensors PUBLIC picket_world picket_render)
target_compile_options(picket_sensors PRIVATE -ffp-contract=off)
picket_add_flags(picket_sensors)

# bench_sonar: microseconds per robot scan, 64 robots in a cluttered arena
add_executable(bench_sonar bench/bench_sonar.cpp)
target_link_libraries(bench_sonar PRIVATE picket_sensors)
picket_add_flags(bench_sonar)

# picket_sensors: the robots' sonar rings (ODE rays) and RGB-D cameras (picket_render) over a world
add_library(picket_sensors STATIC
  src/sonar.cpp
  src/camera_rig.cpp
  src/sensors.cpp
  src/sensor_pool.cpp)
target_include_directories(picket_sensors PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(picket_sensors PUBLIC picket_world picket_render Threads::Threads)
target_compile_options(picket_sensors PRIVATE -ffp-contract=off)
picket_add_flags(picket_sensors)

# bench_sonar: microseconds per robot scan, 64 robots in a cluttered arena
add_executable(bench_sonar bench/bench_sonar.cpp)
target_link_libraries(bench_sonar PRIVATE picket_sensors)
picket_add_flags(bench_sonar)

# bench_shm: RGB-D frames through loopback UDP or iceoryx shared memory (scripts/bench_shm)
idlc_generate(TARGET picket_bench_frames_idl FILES bench/bench_frames.idl DEFAULT_EXTENSIBILITY final)
add_executable(bench_shm bench/bench_shm.cpp)
target_link_libraries(bench_shm PRIVATE picket_bench_frames_idl picket_wire CycloneDDS::ddsc)
picket_add_flags(bench_shm)

# bench_discovery_node: one robot-shaped participant for scripts/bench_discovery
add_executable(bench_discovery_node bench/bench_discovery_node.cpp)
target_link_libraries(bench_discovery_node PRIVATE picket_bench_frames_idl CycloneDDS::ddsc)
picket_add_flags(bench_discovery_node)

# bench_sensor_pool: one frame's sensors for 64 robots, serial and on the pool
add_executable(bench_sensor_pool bench/bench_sensor_pool.cpp)
target_link_libraries(bench_sensor_pool PRIVATE picket_sensors)
picket_add_flags(bench_sensor_pool)

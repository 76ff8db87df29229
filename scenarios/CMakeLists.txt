# picket_thesis: the thesis's constants, header-only, for every layer
add_library(picket_thesis INTERFACE)
target_include_directories(picket_thesis INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(picket_thesis INTERFACE cxx_std_20)

# picket_config: the strict YAML reader shared by the scenario loader and the robot's policy config
add_library(picket_config STATIC src/config/error.cpp src/config/reader.cpp)
target_include_directories(picket_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# reader.hpp hands out YAML nodes, so yaml-cpp is part of the interface
target_link_libraries(picket_config PUBLIC yaml-cpp)
picket_add_flags(picket_config)

# picket_scenario: YAML world files, their loader with strict validation, the floor geometry and the
# random stream every layer shares
add_library(picket_scenario STATIC
  src/settings.cpp
  src/values.cpp
  src/footprint.cpp
  src/clutter.cpp
  src/loader.cpp)
target_include_directories(picket_scenario PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(picket_scenario PUBLIC picket_config picket_thesis)
# seeded clutter must give the same world on every machine: no fused multiply-add contraction
target_compile_options(picket_scenario PRIVATE -ffp-contract=off)
picket_add_flags(picket_scenario)

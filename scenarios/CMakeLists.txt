# the scenario: YAML world files and their loader with strict validation
add_library(picket_scenario STATIC
  src/scenario_error.cpp
  src/yaml_reader.cpp
  src/geometry.cpp
  src/clutter.cpp
  src/loader.cpp)
target_include_directories(picket_scenario PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# the public header does not expose yaml-cpp; a static library still carries it to whoever links
target_link_libraries(picket_scenario PRIVATE yaml-cpp)
# seeded clutter must give the same world on every machine: no fused multiply-add contraction
target_compile_options(picket_scenario PRIVATE -ffp-contract=off)
picket_add_flags(picket_scenario)

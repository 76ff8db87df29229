# test support shared by unit and integration tests: child processes, DDS isolation, temp dirs, JSON files
add_library(picket_test_support STATIC process.cpp json_file.cpp)
target_include_directories(picket_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(picket_test_support PUBLIC nlohmann_json::nlohmann_json)
picket_add_flags(picket_test_support)
target_compile_definitions(picket_test_support PRIVATE PICKET_DEFAULT_BIN_DIR="${PROJECT_BINARY_DIR}/bin")

# the worlds unit tests build in code (world, sensors, server)
if(TARGET picket_world)
  add_library(picket_test_world STATIC world_builders.cpp)
  target_include_directories(picket_test_world PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(picket_test_world PUBLIC picket_world Catch2::Catch2)
  picket_add_flags(picket_test_world)
endif()

# scripts/picket as the end-to-end tests drive it (fleet CLI, secure CLI)
add_library(picket_test_cli STATIC fleet_cli.cpp)
target_include_directories(picket_test_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(picket_test_cli PUBLIC picket_test_support nlohmann_json::nlohmann_json Catch2::Catch2)
target_compile_definitions(picket_test_cli PRIVATE PICKET_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PICKET_BINARY_DIR="${PROJECT_BINARY_DIR}")
picket_add_flags(picket_test_cli)

# test support shared by unit and integration tests: child processes, DDS isolation, temp dirs
add_library(picket_test_support STATIC process.cpp)
target_include_directories(picket_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
picket_add_flags(picket_test_support)
target_compile_definitions(picket_test_support PRIVATE PICKET_DEFAULT_BIN_DIR="${PROJECT_BINARY_DIR}/bin")

# the worlds unit tests build in code (world, sensors, server)
if(TARGET picket_world)
  add_library(picket_test_world STATIC world_builders.cpp)
  target_include_directories(picket_test_world PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(picket_test_world PUBLIC picket_world Catch2::Catch2)
  picket_add_flags(picket_test_world)
endif()

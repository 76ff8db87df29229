# test support shared by unit and integration tests: child processes, DDS isolation, temp dirs
add_library(picket_test_support STATIC process.cpp)
target_include_directories(picket_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
picket_add_flags(picket_test_support)
target_compile_definitions(picket_test_support PRIVATE PICKET_DEFAULT_BIN_DIR="${PROJECT_BINARY_DIR}/bin")

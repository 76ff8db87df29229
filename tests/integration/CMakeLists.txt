# integration tests: real processes over real DDS on loopback
add_executable(picket-wire-probe wire_probe.cpp)
target_link_libraries(picket-wire-probe PRIVATE picket_wire)
target_include_directories(picket-wire-probe PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
picket_add_flags(picket-wire-probe)

picket_add_test(NAME test_wire_processes SOURCES test_wire_processes.cpp
  LIBS picket_wire picket_test_support LABELS integration)
target_include_directories(test_wire_processes PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(test_wire_processes picket-wire-probe)

picket_add_parts(sim robot fleet monitor)
add_subdirectory(evaluate)

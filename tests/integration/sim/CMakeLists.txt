# picket-sim as a real process, driven by the test over DDS
if(NOT TARGET picket-sim)
  return()
endif()
picket_add_test(NAME test_sim_fleet SOURCES test_sim_fleet.cpp sim_harness.cpp
  LIBS picket_wire picket_test_support LABELS integration)
target_include_directories(test_sim_fleet PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(test_sim_fleet picket-sim picket-responder picket-teleop)

# picket-truth-hash: the truth hash of a lockstep run, to check that a refactor keeps behaviour
add_executable(picket-truth-hash truth_hash.cpp sim_harness.cpp)
target_link_libraries(picket-truth-hash PRIVATE picket_wire picket_test_support)
target_include_directories(picket-truth-hash PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
picket_add_flags(picket-truth-hash)
add_dependencies(picket-truth-hash picket-sim picket-responder)

# faults: the invariants' and checks' pure logic (unit), and real fleets in network namespaces (label
# fault; needs root: where the kernel refuses a namespace a test exits 77 and ctest reports it skipped,
# naming what was refused). Every fault test removes its namespaces and processes whatever happens.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
foreach(t test_invariants test_checks test_health)
  add_test(NAME fault_${t} COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/${t}.py)
  set_tests_properties(fault_${t} PROPERTIES LABELS unit TIMEOUT 60)
endforeach()

if(NOT TARGET picket-sim OR NOT TARGET picket-robot OR NOT TARGET picket-monitor OR NOT TARGET picket-probe)
  return()
endif()
add_test(NAME fault_netns_loss_partition_heal
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/fault_netns ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
set_tests_properties(fault_netns_loss_partition_heal PROPERTIES
  LABELS fault RUN_SERIAL TRUE TIMEOUT 120 SKIP_RETURN_CODE 77)
# picket fault on a fleet in namespaces: every fault of the list, its invariant, heal; a nemesis run; 30 %
# loss on every link against the lossless run (coverage, collisions)
foreach(t test_fault_cli test_nemesis test_loss_coverage test_disk_full test_cleanup)
  add_test(NAME fault_${t} COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/${t}.py)
  set_tests_properties(fault_${t} PROPERTIES LABELS fault RUN_SERIAL TRUE TIMEOUT 600 SKIP_RETURN_CODE 77
    ENVIRONMENT "PICKET_BUILD_DIR=${PROJECT_BINARY_DIR};CYCLONEDDS_URI=file://${PICKET_DDS_CONFIG}")
endforeach()
set_tests_properties(fault_test_loss_coverage PROPERTIES TIMEOUT 300)
# a full disk (a tmpfs the test mounts for the runs folder): no namespaces, a few minutes at most
set_tests_properties(fault_test_disk_full PROPERTIES TIMEOUT 240)
set_tests_properties(fault_test_cleanup PROPERTIES TIMEOUT 240)

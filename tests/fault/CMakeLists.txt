# network fault injection between the project's own namespaces (scripts/fault_netns); needs root: where
# namespaces cannot be made the script exits 77 and ctest reports the test as skipped, not passed
if(NOT TARGET picket-sim OR NOT TARGET picket-robot)
  return()
endif()
add_test(NAME fault_netns_loss_partition_heal
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/fault_netns ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
set_tests_properties(fault_netns_loss_partition_heal PROPERTIES
  LABELS fault RUN_SERIAL TRUE TIMEOUT 120 SKIP_RETURN_CODE 77)

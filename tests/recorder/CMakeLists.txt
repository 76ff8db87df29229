# the recorder: the MCAP writer read back by our reader (unit), and recordings of real runs read by the
# monitor's replay and by an MCAP reader we did not write (integration)
picket_add_test(NAME test_mcap SOURCES test_mcap.cpp LIBS picket_mcap picket_test_support)
picket_add_test(NAME test_cdr_decode SOURCES test_cdr_decode.cpp LIBS picket_record_catalog)
picket_add_test(NAME test_ros2_topics SOURCES test_ros2_topics.cpp LIBS picket_record_ros2)

if(NOT TARGET picket-sim OR NOT TARGET picket-robot OR NOT TARGET picket-monitor OR NOT TARGET picket-record)
  return()
endif()
# needs Debian's nodejs for the upstream reader (scripts/setup installs it): without it the test fails
picket_add_test(NAME test_record_runs SOURCES test_record_runs.cpp ../integration/sim/sim_harness.cpp
  LIBS picket_mcap picket_wire picket_test_support nlohmann_json::nlohmann_json LABELS integration SERIAL)
target_include_directories(test_record_runs PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../integration/sim)
add_dependencies(test_record_runs picket-sim picket-robot picket-monitor picket-record)
# gcc 12 at -O3: the same libstdc++ vector::insert false positive as services/recorder (GCC bug 106199)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  set_source_files_properties(test_cdr_decode.cpp PROPERTIES COMPILE_OPTIONS
                              "-Wno-stringop-overflow;-Wno-stringop-overread;-Wno-array-bounds")
endif()

picket_add_test(NAME test_server_logic
  SOURCES server_logic_test.cpp run_report_test.cpp server_options_test.cpp fault_file_test.cpp
    presence_desk_test.cpp
  LIBS picket_server_logic)
# the server's own units over world types (its private headers)
if(TARGET picket_server)
  picket_add_test(NAME test_server SOURCES truth_assembly_test.cpp LIBS picket_server)
  target_include_directories(test_server PRIVATE ${PROJECT_SOURCE_DIR}/simulator/server/src)
endif()

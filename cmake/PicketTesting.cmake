# picket_add_test(NAME name SOURCES ... LIBS ... [LABELS ...]): one Catch2 executable, its cases
# registered with ctest one by one; every case runs with the project's loopback DDS config (one variable
# only: catch_discover_tests splits a list at its semicolons; binaries are found through PICKET_BINARY_DIR)
set(PICKET_DDS_CONFIG ${PROJECT_SOURCE_DIR}/idl/cyclonedds-loopback.xml)
add_library(picket_catch_main STATIC ${PROJECT_SOURCE_DIR}/tests/catch_main.cpp)
target_link_libraries(picket_catch_main PUBLIC Catch2::Catch2)

function(picket_add_test)
  cmake_parse_arguments(T "SERIAL" "NAME" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE picket_catch_main ${T_LIBS})
  picket_add_flags(${T_NAME})
  target_compile_definitions(${T_NAME} PRIVATE
    PICKET_SOURCE_DIR="${PROJECT_SOURCE_DIR}" PICKET_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  # SERIAL: whole fleets of processes with timing checks run alone, not beside another test
  set(serial FALSE)
  if(T_SERIAL)
    set(serial TRUE)
  endif()
  catch_discover_tests(${T_NAME}
    PROPERTIES LABELS "${T_LABELS}" RUN_SERIAL ${serial}
    ENVIRONMENT "CYCLONEDDS_URI=file://${PICKET_DDS_CONFIG}")
endfunction()

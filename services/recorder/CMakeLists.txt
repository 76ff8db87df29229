# the recorder: every picket topic of a running fleet into an MCAP file (docs/RECORDING.md)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)

# the MCAP container, written and read by code of our own from the specification: pure, no DDS
add_library(picket_mcap STATIC mcap/src/crc32.cpp mcap/src/mcap_writer.cpp mcap/src/mcap_reader.cpp)
target_include_directories(picket_mcap PUBLIC mcap/include)
target_link_libraries(picket_mcap PUBLIC PkgConfig::ZSTD)
picket_add_flags(picket_mcap)

# the IDL text of every picket type, embedded at build time as the MCAP schemas (omgidl)
set(_idl ${PROJECT_SOURCE_DIR}/idl/types)
file(READ ${_idl}/control.idl CONTROL_IDL)
file(READ ${_idl}/fleet.idl FLEET_IDL)
file(READ ${_idl}/sensors.idl SENSORS_IDL)
file(READ ${_idl}/sim.idl SIM_IDL)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${_idl}/control.idl ${_idl}/fleet.idl ${_idl}/sensors.idl ${_idl}/sim.idl)
configure_file(src/picket_idl_schemas.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/picket_idl_schemas.hpp @ONLY)

# the recorded topics and their types (DDS descriptors, embedded IDL): shared by picket-record and replay
add_library(picket_record_catalog STATIC src/topic_catalog.cpp src/cdr_decode.cpp)
target_include_directories(picket_record_catalog PUBLIC src ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(picket_record_catalog PUBLIC picket_wire)
picket_add_flags(picket_record_catalog)

# the ROS-typed channels (--ros2): picket samples converted as the ROS 2 bridge converts them, ros2msg schemas
add_library(picket_record_ros2 STATIC src/ros2_topics.cpp)
target_link_libraries(picket_record_ros2 PUBLIC picket_record_catalog picket_ros2_messages picket_ros2_convert
  picket_ros2_types picket_scenario)
picket_add_flags(picket_record_ros2)

add_executable(picket-record src/main.cpp src/recorder.cpp)
target_link_libraries(picket-record PRIVATE picket_record_catalog picket_record_ros2 picket_mcap picket_wire CLI11::CLI11 spdlog::spdlog)
picket_add_flags(picket-record)
# gcc 12 at -O3 flags vector<uint8_t>::insert of a byte span inside libstdc++ (memmove "into a region of
# size 0": GCC bug 106199, a false positive); Release builds with -Werror, so off for this file on gcc 12
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  set_source_files_properties(mcap/src/mcap_writer.cpp PROPERTIES COMPILE_OPTIONS
                              "-Wno-stringop-overflow;-Wno-stringop-overread;-Wno-array-bounds")
endif()

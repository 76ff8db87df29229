# the recorder: every picket topic of a running fleet into an MCAP file (docs/RECORDING.md)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)

# the MCAP container, written and read by code of our own from the specification: pure, no DDS
add_library(picket_mcap STATIC mcap/src/crc32.cpp mcap/src/mcap_writer.cpp mcap/src/mcap_reader.cpp)
target_include_directories(picket_mcap PUBLIC mcap/include)
target_link_libraries(picket_mcap PUBLIC PkgConfig::ZSTD)
picket_add_flags(picket_mcap)

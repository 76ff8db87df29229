# picket-teleop: a person drives an intruder from the keyboard (intruder/<name>/wheels)
add_executable(picket-teleop main.cpp)
target_link_libraries(picket-teleop PRIVATE picket_wire CLI11::CLI11)
picket_add_flags(picket-teleop)

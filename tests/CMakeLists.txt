# unit tests mirror the source tree under unit/; integration/ runs real processes; fault/ uses netns
include(PicketTesting)
add_subdirectory(support)
picket_add_parts(unit integration fault security ros2 recorder)

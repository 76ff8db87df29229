# Algorithm 3: probability of danger (target choice) and pixel-balance following
add_library(picket_tracking STATIC src/danger_selector.cpp src/pixel_balance_following.cpp)
target_include_directories(picket_tracking PUBLIC include)
target_link_libraries(picket_tracking PUBLIC picket_perception picket_navigation)
picket_add_flags(picket_tracking)

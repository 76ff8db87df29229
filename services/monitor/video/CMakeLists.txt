# the top-down video: arena, bodies, sonar rays, camera cones, claims; a camera/mask mosaic
add_library(picket_video STATIC src/top_down.cpp src/mosaic.cpp src/robot_masks.cpp src/video_recorder.cpp)
target_include_directories(picket_video PUBLIC include)
# OpenCV 4.6's headers warn under C++20 (-Wdeprecated-enum-enum-conversion): include them as system
target_include_directories(picket_video SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(picket_video PUBLIC picket_metrics picket_policy opencv_core opencv_imgproc opencv_imgcodecs
  opencv_videoio PRIVATE spdlog::spdlog)
picket_add_flags(picket_video)

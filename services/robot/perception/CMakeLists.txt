# Algorithm 2: colour segmentation of the RGB-D image; the only robot library that needs OpenCV
add_library(picket_perception STATIC src/blob_detector.cpp src/colour_class.cpp src/colour_segmenter.cpp
  src/depth_obstacles.cpp
  src/image_view.cpp)
target_include_directories(picket_perception PUBLIC include)
# OpenCV 4.6's headers warn under C++20 (-Wdeprecated-enum-enum-conversion): include them as system
target_include_directories(picket_perception SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(picket_perception PUBLIC opencv_core opencv_imgproc)
picket_add_flags(picket_perception)

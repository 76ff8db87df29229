// a non-owning view of one RGB-D frame as the robot receives it
#pragma once

#include <cstdint>

namespace picket::robot {

// row-major, row 0 at the top, column 0 on the left of the image; both buffers width*height
struct ImageView {
  int width_px{0};                         // columns
  int height_px{0};                        // rows
  const std::uint8_t* rgb{nullptr};        // width*height*3 bytes, R G B
  const std::uint16_t* depth_mm{nullptr};  // width*height, millimetres, 0 = no reading; may be null
  double fx_px{0.0};                       // focal length in pixels (0 = unknown: no bearings)
  double cx_px{0.0};                       // principal point column

  // true when the colour buffer and size are usable
  bool valid() const { return rgb != nullptr && width_px > 0 && height_px > 0; }
  // pixel count of the frame
  long pixel_count() const { return static_cast<long>(width_px) * height_px; }
  // true when bearings can be computed from columns
  bool has_intrinsics() const { return fx_px > 0.0; }
  // bearing of a column's centre in the camera's frame, radians, + = left (the camera looks along +x)
  double bearing_of_column(double column_px) const;
};

}  // namespace picket::robot

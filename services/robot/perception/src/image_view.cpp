// bearings from image columns (pinhole model)
#include "picket/robot/image_view.hpp"

#include <cmath>
#include <limits>

namespace picket::robot {

double ImageView::bearing_of_column(double column_px) const {
  if (!has_intrinsics()) return std::numeric_limits<double>::quiet_NaN();
  // column c's centre is at c + 0.5; left of the principal point is a positive (leftward) bearing
  return std::atan2(cx_px - (column_px + 0.5), fx_px);
}

}  // namespace picket::robot

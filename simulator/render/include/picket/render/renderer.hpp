// a deterministic CPU renderer for the robots' RGB-D cameras: every body in picket's worlds is a
// vertical prism (box or cylinder) standing on a flat floor, and the camera is level, so each image
// column is one exact ray cast in the floor plane (see docs/DECISIONS.md)
#pragma once

#include <cstdint>
#include <vector>

#include "picket/thesis/constants.hpp"

namespace picket::render {

// colour of a surface before lighting, 8-bit sRGB
struct Rgb8 {
  std::uint8_t r{0};  // red
  std::uint8_t g{0};  // green
  std::uint8_t b{0};  // blue
};

// what a pixel shows when its ray meets nothing (above the horizon, past every body): a neutral
// dark grey, unlit, with depth 0 and object id 0
inline constexpr Rgb8 kBackgroundColor{48, 48, 48};

enum class PrismShape : std::uint8_t { kBox, kCylinder };

// one body: a box (centre, yaw, half extents) or a cylinder (centre, radius), from z=0 to height_m
struct Prism {
  PrismShape shape{PrismShape::kBox};  // footprint shape
  double x_m{0.0};                     // footprint centre x
  double y_m{0.0};                     // footprint centre y
  double yaw_rad{0.0};                 // box orientation (ignored for cylinders)
  double half_x_m{0.5};                // box half extent along its own x
  double half_y_m{0.5};                // box half extent along its own y
  double radius_m{0.5};                // cylinder radius
  double z_min_m{0.0};                 // bottom of the prism above the floor
  double z_max_m{1.0};                 // top of the prism above the floor
  Rgb8 color;                          // painted colour
  std::uint16_t object_id{0};          // written to the id buffer; 0 is reserved for the floor / nothing
};

// A box prism centred at (`x_m`, `y_m`), turned by `yaw_rad`, `half_x_m` by `half_y_m`, from `z_min_m` up
// to `z_max_m` (the one builder of scenes written in code: tests and benches).
inline Prism box_prism(double x_m, double y_m, double yaw_rad, double half_x_m, double half_y_m, double z_min_m,
                       double z_max_m, Rgb8 color, std::uint16_t object_id) {
  Prism p;
  p.shape = PrismShape::kBox;
  p.x_m = x_m;
  p.y_m = y_m;
  p.yaw_rad = yaw_rad;
  p.half_x_m = half_x_m;
  p.half_y_m = half_y_m;
  p.z_min_m = z_min_m;
  p.z_max_m = z_max_m;
  p.color = color;
  p.object_id = object_id;
  return p;
}

// A cylinder prism of `radius_m` centred at (`x_m`, `y_m`), from `z_min_m` up to `z_max_m` (its half extents
// are its bounding box's; the renderer reads them for boxes only).
inline Prism cylinder_prism(double x_m, double y_m, double radius_m, double z_min_m, double z_max_m, Rgb8 color,
                            std::uint16_t object_id) {
  Prism p = box_prism(x_m, y_m, 0.0, radius_m, radius_m, z_min_m, z_max_m, color, object_id);
  p.shape = PrismShape::kCylinder;
  p.radius_m = radius_m;
  return p;
}

// light: ambient plus one directional light (unit vector pointing *towards* the light)
struct Light {
  double ambient{0.45};             // ambient intensity
  double intensity{0.65};           // directional intensity
  double color_r{1.0};              // directional colour, 0..1 per channel
  double color_g{1.0};              // directional colour
  double color_b{1.0};              // directional colour
  double dir_x{-0.45};              // towards-light direction (normalised by the renderer)
  double dir_y{-0.45};              // towards-light direction
  double dir_z{0.77};               // towards-light direction
};

// the whole scene a camera can see
struct Scene {
  std::vector<Prism> prisms;          // every body, walls included
  Rgb8 floor_color{110, 110, 110};    // the floor (z = 0), infinite
  Light light;                        // lighting
};

// a pinhole camera, level with the floor, looking along yaw_rad
struct CameraModel {
  int width_px{160};          // image width
  int height_px{120};         // image height
  double hfov_deg{57.0};      // horizontal field of view
  double vfov_deg{43.0};      // vertical field of view
  double min_range_m{0.4};    // nearer depth reads 0
  double max_range_m{thesis::kRangeFinderMax_m};  // farther depth reads 0 (the thesis's range finder)
  double fx() const;          // focal length along x, pixels
  double fy() const;          // focal length along y, pixels
  double cx() const;          // principal point x, pixels
  double cy() const;          // principal point y, pixels
};

// where the camera is: optical centre and heading
struct CameraPose {
  double x_m{0.0};      // optical centre x
  double y_m{0.0};      // optical centre y
  double z_m{0.32};     // optical centre height
  double yaw_rad{0.0};  // viewing direction in the floor plane
};

// the rendered frame: row-major, row 0 at the top, column 0 on the left of the image
struct Frame {
  int width_px{0};                       // width
  int height_px{0};                      // height
  std::vector<std::uint8_t> rgb;         // width*height*3, R G B
  std::vector<std::uint16_t> depth_mm;   // depth along the optical axis, 0 = no reading
  std::vector<std::uint16_t> object_id;  // which prism each pixel shows (0 = floor / nothing)
};

// Renders `scene` from `pose` into `out` (resized as needed; reusing a frame avoids allocation).
// `skip_object_id` (if non-zero) is not drawn: the camera's own robot body.
void render(const Scene& scene, const CameraModel& camera, const CameraPose& pose, Frame& out,
            std::uint16_t skip_object_id = 0);

// The same image, with every prism of the scene tested in every column (render() first leaves out the
// prisms outside the horizontal field of view). The reference the tests hold render() to, bit for bit.
void render_every_prism(const Scene& scene, const CameraModel& camera, const CameraPose& pose, Frame& out,
                        std::uint16_t skip_object_id = 0);

}  // namespace picket::render

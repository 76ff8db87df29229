// column ray casting for a level camera in a world of vertical prisms.
//
// every body is a prism (oriented box or cylinder) spanning [z_min, z_max] over a flat floor z = 0,
// and the camera has no pitch or roll. so all pixels of image column u lie in one vertical plane,
// and their rays share the horizontal direction d_u = forward + a_u * left, a_u = -(u+0.5-cx)/fx.
// a point c + s*d_u has depth s along the optical axis, so s *is* the depth reading.
//   1. per column: intersect the 2D ray with every footprint (slab test in the box's frame, stable
//      quadratic for the circle), keep [s_in, s_out] with s_out > 0, sort by s_in.
//   2. per row: the ray climbs z(s) = cam_z + s*k_v, k_v = -(v+0.5-cy)/fy. walk the intervals in
//      order: a side is hit at s_in if z(s_in) is within [z_min, z_max]; else a top (descending
//      ray) or bottom (ascending ray) is hit where z crosses it, if that is before s_out. the floor
//      is a candidate at s = -cam_z/k_v. stop as soon as the next interval starts beyond the best
//      hit.
// every face is flat-shaded with a constant normal per (prism, face), or per column for a cylinder
// side, so lambert shading is done once per interval, never per pixel.
//
// determinism: one thread, every output pixel written each call, -ffp-contract=off on this target,
// and sin/cos/tan are computed here from fdlibm's polynomials so no libm version can change a bit.
#include "picket/render/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace picket::render {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;
constexpr double kHalf = 0.5;            // pixel centres and half extents
constexpr double kMmPerM = 1000.0;       // depth unit
constexpr double kMaxDepthMm = 65535.0;  // what a uint16 depth can hold
constexpr double kMaxChannel = 255.0;    // 8-bit colour
constexpr int kRgbChannels = 3;          // bytes per pixel in Frame::rgb
constexpr double kInf = std::numeric_limits<double>::infinity();

// ---- deterministic trigonometry (fdlibm kernels, valid on [-pi/4, pi/4])
// -------------------------

// pi/2 split so that q * kPio2Hi is exact for |q| < 2^20 (cody-waite reduction, as in fdlibm)
constexpr double kTwoOverPi = 6.36619772367581382433e-01;
constexpr double kPio2Hi = 1.57079632673412561417e+00;
constexpr double kPio2Lo = 6.07710050650619224932e-11;
constexpr int kQuadrants = 4;

constexpr double kS1 = -1.66666666666666324348e-01;
constexpr double kS2 = 8.33333333332248946124e-03;
constexpr double kS3 = -1.98412698298579493134e-04;
constexpr double kS4 = 2.75573137070700676789e-06;
constexpr double kS5 = -2.50507602534068634195e-08;
constexpr double kS6 = 1.58969099521155010221e-10;

constexpr double kC1 = 4.16666666666666019037e-02;
constexpr double kC2 = -1.38888888887411159140e-03;
constexpr double kC3 = 2.48015872894767294178e-05;
constexpr double kC4 = -2.75573143513906633035e-07;
constexpr double kC5 = 2.08757232129817482790e-09;
constexpr double kC6 = -1.13596475577881948265e-11;

double kernel_sin(double x) {
  const double z = x * x;
  const double r = kS2 + z * (kS3 + z * (kS4 + z * (kS5 + z * kS6)));
  return x + z * x * (kS1 + z * r);
}

double kernel_cos(double x) {
  const double z = x * x;
  const double r = z * (kC1 + z * (kC2 + z * (kC3 + z * (kC4 + z * (kC5 + z * kC6)))));
  return 1.0 - (kHalf * z - z * r);
}

struct SinCos {
  double sin{0.0};  // sine
  double cos{1.0};  // cosine
};

// sin and cos from basic ieee operations only, so every machine gets the same bits
SinCos sin_cos(double x) {
  if (!std::isfinite(x)) {
    return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  }
  const double q = std::floor(x * kTwoOverPi + kHalf);
  const double r = (x - q * kPio2Hi) - q * kPio2Lo;
  const double s = kernel_sin(r);
  const double c = kernel_cos(r);
  // the quadrant of q, also for negative q
  const double quadrant = q - kQuadrants * std::floor(q / kQuadrants);
  switch (static_cast<int>(quadrant)) {
    case 1:
      return {c, -s};
    case 2:
      return {-s, -c};
    case 3:
      return {-c, s};
    default:
      return {s, c};
  }
}

double deterministic_tan(double x) {
  const SinCos sc = sin_cos(x);
  return sc.sin / sc.cos;
}

// ---- lighting
// -------------------------------------------------------------------------------------

struct LightTerms {
  double ambient{0.0};    // ambient intensity
  double diffuse_r{0.0};  // intensity * light colour, per channel
  double diffuse_g{0.0};  // intensity * light colour
  double diffuse_b{0.0};  // intensity * light colour
  double dir_x{0.0};      // unit towards-light direction (0 if the light had no direction)
  double dir_y{0.0};      // unit towards-light direction
  double dir_z{0.0};      // unit towards-light direction
};

LightTerms make_light_terms(const Light& light) {
  LightTerms t;
  t.ambient = light.ambient;
  t.diffuse_r = light.intensity * light.color_r;
  t.diffuse_g = light.intensity * light.color_g;
  t.diffuse_b = light.intensity * light.color_b;
  const double len =
      std::sqrt(light.dir_x * light.dir_x + light.dir_y * light.dir_y + light.dir_z * light.dir_z);
  if (len > 0.0 && std::isfinite(len)) {
    t.dir_x = light.dir_x / len;
    t.dir_y = light.dir_y / len;
    t.dir_z = light.dir_z / len;
  }
  return t;
}

std::uint8_t shade_channel(std::uint8_t albedo, double factor) {
  const double value = std::floor(static_cast<double>(albedo) * factor + kHalf);
  // written so a nan factor lands on 0
  if (!(value > 0.0)) {
    return 0;
  }
  return static_cast<std::uint8_t>(std::min(value, kMaxChannel));
}

// lambert: albedo * (ambient + intensity * max(0, n.l) * light colour), clamped
Rgb8 shade(Rgb8 albedo, const LightTerms& light, double n_dot_l) {
  const double lambert = std::max(0.0, n_dot_l);
  return {shade_channel(albedo.r, light.ambient + light.diffuse_r * lambert),
          shade_channel(albedo.g, light.ambient + light.diffuse_g * lambert),
          shade_channel(albedo.b, light.ambient + light.diffuse_b * lambert)};
}

// ---- per-call and per-column state
// ----------------------------------------------------------------

constexpr int kBoxFaces = 4;  // -x, +x, -y, +y in the box's own frame

// one prism seen from this camera pose: everything that does not depend on the column
struct PreparedPrism {
  bool is_box{true};      // box or cylinder
  double origin_x{0.0};   // camera centre relative to the prism centre (box frame for a box)
  double origin_y{0.0};   // camera centre relative to the prism centre
  double forward_x{0.0};  // camera forward axis (box frame for a box)
  double forward_y{0.0};  // camera forward axis
  double left_x{0.0};     // camera left axis (box frame for a box)
  double left_y{0.0};     // camera left axis
  double half_x{0.0};     // box half extent along its x
  double half_y{0.0};     // box half extent along its y
  double radius{0.0};     // cylinder radius
  double c_term{0.0};     // cylinder: |origin|^2 - r^2
  double z_min{0.0};      // bottom
  double z_max{0.0};      // top
  Rgb8 face[kBoxFaces];   // shaded box sides
  Rgb8 top;               // shaded top (normal +z)
  Rgb8 bottom;            // shaded bottom (normal -z)
  Rgb8 albedo;            // for cylinder sides, shaded per column
  std::uint16_t id{0};    // object id
};

// one prism's footprint crossed by one column's ray
struct Interval {
  double s_in{0.0};          // entry depth (may be negative: camera inside the footprint)
  double s_out{0.0};         // exit depth, > 0
  double z_min{0.0};         // bottom
  double z_max{0.0};         // top
  Rgb8 side;                 // shaded side at the entry
  Rgb8 top;                  // shaded top
  Rgb8 bottom;               // shaded bottom
  bool side_visible{false};  // entry is in front of the camera
  std::uint16_t id{0};       // object id
};

struct RowTerms {
  double k{0.0};              // dz/ds of this row's rays
  double inv_k{0.0};          // 1/k (0 when k is 0; never used then)
  double floor_s{kInf};       // depth at which the ray meets the floor, inf if never
  std::uint16_t floor_mm{0};  // depth reading of that floor hit
};

// scratch reused across calls so a steady frame size allocates nothing
struct Scratch {
  std::vector<PreparedPrism> prisms;
  std::vector<Interval> intervals;
  std::vector<RowTerms> rows;
};

Scratch& scratch() {
  thread_local Scratch s;
  return s;
}

std::uint16_t depth_reading_mm(double s, double min_range, double max_range) {
  if (!(s >= min_range && s <= max_range)) {
    return 0;
  }
  return static_cast<std::uint16_t>(std::min(std::floor(s * kMmPerM + kHalf), kMaxDepthMm));
}

PreparedPrism prepare(const Prism& p, const CameraPose& pose, const SinCos& cam,
                      const LightTerms& light) {
  PreparedPrism out;
  out.is_box = p.shape == PrismShape::kBox;
  out.z_min = p.z_min_m;
  out.z_max = p.z_max_m;
  out.id = p.object_id;
  out.albedo = p.color;
  out.top = shade(p.color, light, light.dir_z);
  out.bottom = shade(p.color, light, -light.dir_z);
  const double rel_x = pose.x_m - p.x_m;
  const double rel_y = pose.y_m - p.y_m;
  const double fwd_x = cam.cos;
  const double fwd_y = cam.sin;
  const double left_x = -cam.sin;
  const double left_y = cam.cos;
  if (out.is_box) {
    // express the camera in the box frame: v_local = R(-yaw) v
    const SinCos box = sin_cos(p.yaw_rad);
    out.origin_x = box.cos * rel_x + box.sin * rel_y;
    out.origin_y = -box.sin * rel_x + box.cos * rel_y;
    out.forward_x = box.cos * fwd_x + box.sin * fwd_y;
    out.forward_y = -box.sin * fwd_x + box.cos * fwd_y;
    out.left_x = box.cos * left_x + box.sin * left_y;
    out.left_y = -box.sin * left_x + box.cos * left_y;
    out.half_x = p.half_x_m;
    out.half_y = p.half_y_m;
    // world normals of the local faces -x, +x, -y, +y
    const double nx[kBoxFaces] = {-box.cos, box.cos, box.sin, -box.sin};
    const double ny[kBoxFaces] = {-box.sin, box.sin, -box.cos, box.cos};
    for (int f = 0; f < kBoxFaces; ++f) {
      out.face[f] = shade(p.color, light, nx[f] * light.dir_x + ny[f] * light.dir_y);
    }
  } else {
    out.origin_x = rel_x;
    out.origin_y = rel_y;
    out.forward_x = fwd_x;
    out.forward_y = fwd_y;
    out.left_x = left_x;
    out.left_y = left_y;
    out.radius = p.radius_m;
    out.c_term = rel_x * rel_x + rel_y * rel_y - p.radius_m * p.radius_m;
  }
  return out;
}

// the 2D slab test in the box frame; the entry face index tells which side normal is seen
bool intersect_box(const PreparedPrism& b, double dx, double dy, double& s_in, double& s_out,
                   int& face) {
  double t_near = -kInf;
  double t_far = kInf;
  int near_face = 0;
  if (dx == 0.0) {
    if (std::abs(b.origin_x) > b.half_x) {
      return false;
    }
  } else {
    const double t_lo = (-b.half_x - b.origin_x) / dx;
    const double t_hi = (b.half_x - b.origin_x) / dx;
    // a ray going +x enters through the -x face
    t_near = dx > 0.0 ? t_lo : t_hi;
    t_far = dx > 0.0 ? t_hi : t_lo;
    near_face = dx > 0.0 ? 0 : 1;
  }
  if (dy == 0.0) {
    if (std::abs(b.origin_y) > b.half_y) {
      return false;
    }
  } else {
    const double t_lo = (-b.half_y - b.origin_y) / dy;
    const double t_hi = (b.half_y - b.origin_y) / dy;
    const double enter = dy > 0.0 ? t_lo : t_hi;
    const double leave = dy > 0.0 ? t_hi : t_lo;
    if (enter > t_near) {
      t_near = enter;
      near_face = dy > 0.0 ? 2 : 3;
    }
    t_far = std::min(t_far, leave);
  }
  if (!(t_near < t_far)) {
    return false;
  }
  s_in = t_near;
  s_out = t_far;
  face = near_face;
  return true;
}

// the ray against the circle, with the cancellation-free form of the quadratic's roots
bool intersect_cylinder(const PreparedPrism& c, double dx, double dy, double& s_in, double& s_out) {
  const double a = dx * dx + dy * dy;
  const double b = dx * c.origin_x + dy * c.origin_y;
  const double disc = b * b - a * c.c_term;
  if (!(disc > 0.0) || !(a > 0.0)) {
    return false;
  }
  const double root = std::sqrt(disc);
  const double q = b < 0.0 ? -b + root : -b - root;
  const double r0 = q / a;
  const double r1 = c.c_term / q;
  s_in = std::min(r0, r1);
  s_out = std::max(r0, r1);
  return s_in < s_out;
}

// collects and sorts the intervals of one column; returns how many
std::size_t column_intervals(const std::vector<PreparedPrism>& prisms, double a,
                             const LightTerms& light, std::vector<Interval>& out) {
  std::size_t n = 0;
  for (const PreparedPrism& p : prisms) {
    const double dx = p.forward_x + a * p.left_x;
    const double dy = p.forward_y + a * p.left_y;
    double s_in = 0.0;
    double s_out = 0.0;
    Rgb8 side;
    if (p.is_box) {
      int face = 0;
      if (!intersect_box(p, dx, dy, s_in, s_out, face)) {
        continue;
      }
      side = p.face[face];
    } else {
      if (!intersect_cylinder(p, dx, dy, s_in, s_out)) {
        continue;
      }
      if (s_in > 0.0) {
        // radial normal at the entry point (world frame: cylinders are not rotated)
        const double hx = p.origin_x + s_in * dx;
        const double hy = p.origin_y + s_in * dy;
        side = shade(p.albedo, light, (hx * light.dir_x + hy * light.dir_y) / p.radius);
      }
    }
    if (!(s_out > 0.0)) {
      continue;
    }
    Interval& iv = out[n];
    iv.s_in = s_in;
    iv.s_out = s_out;
    iv.z_min = p.z_min;
    iv.z_max = p.z_max;
    iv.side = side;
    iv.top = p.top;
    iv.bottom = p.bottom;
    iv.side_visible = s_in > 0.0;
    iv.id = p.id;
    ++n;
  }
  // insertion sort: few intervals per column, and stable so ties keep scene order
  for (std::size_t i = 1; i < n; ++i) {
    const Interval key = out[i];
    std::size_t j = i;
    while (j > 0 && out[j - 1].s_in > key.s_in) {
      out[j] = out[j - 1];
      --j;
    }
    out[j] = key;
  }
  return n;
}

void write_pixel(Frame& out, std::size_t index, Rgb8 color, std::uint16_t depth, std::uint16_t id) {
  std::uint8_t* rgb = out.rgb.data() + index * kRgbChannels;
  rgb[0] = color.r;
  rgb[1] = color.g;
  rgb[2] = color.b;
  out.depth_mm[index] = depth;
  out.object_id[index] = id;
}

}  // namespace

double CameraModel::fx() const {
  return (kHalf * width_px) / deterministic_tan(kHalf * hfov_deg * kDegToRad);
}

double CameraModel::fy() const {
  return (kHalf * height_px) / deterministic_tan(kHalf * vfov_deg * kDegToRad);
}

double CameraModel::cx() const { return kHalf * width_px; }

double CameraModel::cy() const { return kHalf * height_px; }

namespace {

enum class Culling : std::uint8_t { kView, kNone };

// distance from the point (f, l) of the camera's floor frame to the ray from the camera along (1, a)
double distance_to_ray(double f, double l, double a) {
  const double norm = std::hypot(1.0, a);
  const double t = (f + l * a) / norm;  // along the ray
  if (t <= 0.0) {
    return std::hypot(f, l);
  }
  return std::fabs(l - a * f) / norm;  // across it
}

// whether any ray of the horizontal view wedge {s (1, a): s >= 0, a_lo <= a <= a_hi} can meet the prism's
// footprint: its bounding circle must reach the wedge. Conservative (the margin keeps every prism a
// rounding error away from the edge), so culling by it never removes a prism a column could hit.
bool may_be_seen(const Prism& p, const CameraPose& pose, const SinCos& cam, double a_lo, double a_hi) {
  const double wx = p.x_m - pose.x_m;
  const double wy = p.y_m - pose.y_m;
  const double f = cam.cos * wx + cam.sin * wy;   // ahead of the camera
  const double l = -cam.sin * wx + cam.cos * wy;  // to its left
  const double r = p.shape == PrismShape::kBox ? std::hypot(p.half_x_m, p.half_y_m) : p.radius_m;
  constexpr double kMargin_m = 1e-6;
  if (!(std::isfinite(f) && std::isfinite(l) && std::isfinite(r))) {
    return true;  // leave the odd case to the exact tests
  }
  if (f > 0.0 && l >= a_lo * f && l <= a_hi * f) {
    return true;  // the centre is inside the wedge
  }
  const double d = std::min(distance_to_ray(f, l, a_lo), distance_to_ray(f, l, a_hi));
  return d <= r + kMargin_m * (1.0 + r);
}

void render_with(const Scene& scene, const CameraModel& camera, const CameraPose& pose, Frame& out,
                 std::uint16_t skip_object_id, Culling cull) {
  const int width = std::max(camera.width_px, 0);
  const int height = std::max(camera.height_px, 0);
  const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  out.width_px = width;
  out.height_px = height;
  // resize keeps capacity, so a steady frame size never allocates
  out.rgb.resize(pixels * kRgbChannels);
  out.depth_mm.resize(pixels);
  out.object_id.resize(pixels);
  if (pixels == 0) {
    return;
  }

  Scratch& work = scratch();
  const LightTerms light = make_light_terms(scene.light);
  const SinCos cam = sin_cos(pose.yaw_rad);
  // the outermost columns' rays bound the view: a prism no column can see is left out, which changes no
  // pixel (column_intervals would find no interval in front of the camera for it in any column)
  const double a_left = -(kHalf - camera.cx()) / camera.fx();
  const double a_right = -((width - kHalf) - camera.cx()) / camera.fx();
  work.prisms.clear();
  for (const Prism& p : scene.prisms) {
    if (skip_object_id != 0 && p.object_id == skip_object_id) {
      continue;
    }
    if (cull == Culling::kView && !may_be_seen(p, pose, cam, a_right, a_left)) {
      continue;
    }
    work.prisms.push_back(prepare(p, pose, cam, light));
  }
  if (work.intervals.size() < work.prisms.size()) {
    work.intervals.resize(work.prisms.size());
  }

  const double cam_z = pose.z_m;
  const double min_range = camera.min_range_m;
  const double max_range = camera.max_range_m;
  const double fx = camera.fx();
  const double fy = camera.fy();
  const double cx = camera.cx();
  const double cy = camera.cy();
  const Rgb8 floor_color = shade(scene.floor_color, light, light.dir_z);

  work.rows.resize(static_cast<std::size_t>(height));
  for (int v = 0; v < height; ++v) {
    RowTerms& row = work.rows[static_cast<std::size_t>(v)];
    row.k = -((v + kHalf) - cy) / fy;
    row.inv_k = row.k != 0.0 ? 1.0 / row.k : 0.0;
    row.floor_s = kInf;
    row.floor_mm = 0;
    // only a descending ray from above the floor meets it
    if (row.k < 0.0 && cam_z > 0.0) {
      row.floor_s = -cam_z / row.k;
      row.floor_mm = depth_reading_mm(row.floor_s, min_range, max_range);
    }
  }

  const std::size_t stride = static_cast<std::size_t>(width);
  for (int u = 0; u < width; ++u) {
    const double a = -((u + kHalf) - cx) / fx;
    const std::size_t count = column_intervals(work.prisms, a, light, work.intervals);
    const Interval* first = work.intervals.data();
    const Interval* last = first + count;
    for (int v = 0; v < height; ++v) {
      const RowTerms& row = work.rows[static_cast<std::size_t>(v)];
      const std::size_t index = static_cast<std::size_t>(v) * stride + static_cast<std::size_t>(u);
      double best_s = row.floor_s;
      const Interval* hit = nullptr;
      Rgb8 hit_color;
      for (const Interval* iv = first; iv != last; ++iv) {
        // every hit inside an interval is at s >= s_in
        if (iv->s_in >= best_s) {
          break;
        }
        const double z_in = cam_z + std::max(iv->s_in, 0.0) * row.k;
        if (z_in > iv->z_max) {
          if (row.k < 0.0) {
            const double s = (iv->z_max - cam_z) * row.inv_k;
            if (s <= iv->s_out && s < best_s) {
              best_s = s;
              hit = iv;
              hit_color = iv->top;
            }
          }
        } else if (z_in < iv->z_min) {
          if (row.k > 0.0) {
            const double s = (iv->z_min - cam_z) * row.inv_k;
            if (s <= iv->s_out && s < best_s) {
              best_s = s;
              hit = iv;
              hit_color = iv->bottom;
            }
          }
        } else if (iv->side_visible) {
          // nearest possible hit in this interval, and later ones start farther
          best_s = iv->s_in;
          hit = iv;
          hit_color = iv->side;
          break;
        }
      }
      if (hit != nullptr) {
        write_pixel(out, index, hit_color, depth_reading_mm(best_s, min_range, max_range), hit->id);
      } else if (best_s < kInf) {
        write_pixel(out, index, floor_color, row.floor_mm, 0);
      } else {
        write_pixel(out, index, kBackgroundColor, 0, 0);
      }
    }
  }
}

}  // namespace

void render(const Scene& scene, const CameraModel& camera, const CameraPose& pose, Frame& out,
            std::uint16_t skip_object_id) {
  render_with(scene, camera, pose, out, skip_object_id, Culling::kView);
}

void render_every_prism(const Scene& scene, const CameraModel& camera, const CameraPose& pose, Frame& out,
                        std::uint16_t skip_object_id) {
  render_with(scene, camera, pose, out, skip_object_id, Culling::kNone);
}

}  // namespace picket::render

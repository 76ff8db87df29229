// picket_render against an independent 3D ray cast (3D slabs, finite cylinder, floor plane) and
// against what a camera must show: position, size, side, lighting, occlusion, range, determinism
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "picket/render/renderer.hpp"

namespace {

using picket::render::CameraModel;
using picket::render::CameraPose;
using picket::render::Frame;
using picket::render::kBackgroundColor;
using picket::render::Light;
using picket::render::box_prism;
using picket::render::cylinder_prism;
using picket::render::Prism;
using picket::render::PrismShape;
using picket::render::Rgb8;
using picket::render::Scene;

constexpr double kPi = 3.14159265358979323846;
constexpr double kEps = 1e-12;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPassFraction = 0.99;  // the brief: 99 % of pixels must agree

CameraModel make_camera(int w, int h) {
  CameraModel c;
  c.width_px = w;
  c.height_px = h;
  return c;
}

Light flat_light() {
  Light l;
  l.ambient = 1.0;
  l.intensity = 0.0;
  return l;
}

bool same_color(const Frame& f, std::size_t i, Rgb8 c) {
  return f.rgb[3 * i] == c.r && f.rgb[3 * i + 1] == c.g && f.rgb[3 * i + 2] == c.b;
}

std::size_t count_id(const Frame& f, std::uint16_t id) {
  return static_cast<std::size_t>(std::count(f.object_id.begin(), f.object_id.end(), id));
}

// ---- the independent reference: a full 3D ray per pixel, euclidean distance, then depth ----

struct Vec3 {
  double x{0}, y{0}, z{0};
};
Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

struct RefHit {
  double t{kInf};       // euclidean distance along the unit ray
  Vec3 normal;          // outward normal of the face hit
  Rgb8 albedo;          // colour of what was hit
  std::uint16_t id{0};  // object id
  bool any{false};      // anything at all (floor included)
};

// ray vs oriented box: three slabs (the box's x and y axes, and world z)
std::optional<std::pair<double, Vec3>> ref_box(const Prism& p, Vec3 o, Vec3 d) {
  const Vec3 axes[3] = {{std::cos(p.yaw_rad), std::sin(p.yaw_rad), 0},
                        {-std::sin(p.yaw_rad), std::cos(p.yaw_rad), 0},
                        {0, 0, 1}};
  const Vec3 centre{p.x_m, p.y_m, 0.5 * (p.z_min_m + p.z_max_m)};
  const double half[3] = {p.half_x_m, p.half_y_m, 0.5 * (p.z_max_m - p.z_min_m)};
  double t_near = -kInf, t_far = kInf;
  Vec3 n_near;
  for (int a = 0; a < 3; ++a) {
    const double oa = dot(o - centre, axes[a]);
    const double da = dot(d, axes[a]);
    if (std::abs(da) < kEps) {
      if (std::abs(oa) > half[a]) return std::nullopt;
      continue;
    }
    double t1 = (-half[a] - oa) / da, t2 = (half[a] - oa) / da;
    Vec3 n1 = -1.0 * axes[a];
    if (t1 > t2) {
      std::swap(t1, t2);
      n1 = axes[a];
    }
    if (t1 > t_near) {
      t_near = t1;
      n_near = n1;
    }
    t_far = std::min(t_far, t2);
  }
  if (t_near > t_far || t_near <= 0.0) return std::nullopt;
  return std::make_pair(t_near, n_near);
}

// ray vs finite cylinder: the lateral surface, then both caps
std::optional<std::pair<double, Vec3>> ref_cylinder(const Prism& p, Vec3 o, Vec3 d) {
  double best = kInf;
  Vec3 n;
  const double ox = o.x - p.x_m, oy = o.y - p.y_m;
  const double a = d.x * d.x + d.y * d.y;
  const double b = 2 * (ox * d.x + oy * d.y);
  const double c = ox * ox + oy * oy - p.radius_m * p.radius_m;
  const double disc = b * b - 4 * a * c;
  if (a > kEps && disc >= 0) {
    const double t = (-b - std::sqrt(disc)) / (2 * a);
    const double z = o.z + t * d.z;
    if (t > 0 && z >= p.z_min_m && z <= p.z_max_m) {
      best = t;
      n = {(ox + t * d.x) / p.radius_m, (oy + t * d.y) / p.radius_m, 0};
    }
  }
  if (std::abs(d.z) > kEps) {
    for (const double zc : {p.z_min_m, p.z_max_m}) {
      const double t = (zc - o.z) / d.z;
      const double hx = ox + t * d.x, hy = oy + t * d.y;
      if (t > 0 && t < best && hx * hx + hy * hy <= p.radius_m * p.radius_m) {
        best = t;
        n = {0, 0, zc == p.z_max_m ? 1.0 : -1.0};
      }
    }
  }
  if (best == kInf) return std::nullopt;
  return std::make_pair(best, n);
}

std::uint8_t ref_channel(std::uint8_t albedo, double amb, double inten, double lc, double ndl) {
  const double v = std::round(albedo * (amb + inten * std::max(0.0, ndl) * lc));
  return static_cast<std::uint8_t>(std::clamp(v, 0.0, 255.0));
}

struct RefFrame {
  std::vector<std::uint16_t> depth_mm;
  std::vector<std::uint16_t> id;
  std::vector<Rgb8> rgb;
};

RefFrame reference_render(const Scene& scene, const CameraModel& cam, const CameraPose& pose,
                          std::uint16_t skip = 0) {
  const double fx = 0.5 * cam.width_px / std::tan(0.5 * cam.hfov_deg * kPi / 180.0);
  const double fy = 0.5 * cam.height_px / std::tan(0.5 * cam.vfov_deg * kPi / 180.0);
  const Vec3 fwd{std::cos(pose.yaw_rad), std::sin(pose.yaw_rad), 0};
  const Vec3 left{-std::sin(pose.yaw_rad), std::cos(pose.yaw_rad), 0};
  const Vec3 up{0, 0, 1};
  const Vec3 o{pose.x_m, pose.y_m, pose.z_m};
  const Light& L = scene.light;
  const double ll = std::sqrt(L.dir_x * L.dir_x + L.dir_y * L.dir_y + L.dir_z * L.dir_z);
  const Vec3 ldir{L.dir_x / ll, L.dir_y / ll, L.dir_z / ll};
  RefFrame out;
  const std::size_t n = static_cast<std::size_t>(cam.width_px * cam.height_px);
  out.depth_mm.resize(n);
  out.id.resize(n);
  out.rgb.resize(n);
  for (int v = 0; v < cam.height_px; ++v) {
    for (int u = 0; u < cam.width_px; ++u) {
      const double cl = -(u + 0.5 - 0.5 * cam.width_px) / fx;
      const double cu = -(v + 0.5 - 0.5 * cam.height_px) / fy;
      Vec3 d = fwd + cl * left + cu * up;
      d = (1.0 / std::sqrt(dot(d, d))) * d;
      RefHit hit;
      if (d.z < -kEps && o.z > 0) {
        hit = {-o.z / d.z, up, scene.floor_color, 0, true};
      }
      for (const Prism& p : scene.prisms) {
        if (skip != 0 && p.object_id == skip) continue;
        const auto h = p.shape == PrismShape::kBox ? ref_box(p, o, d) : ref_cylinder(p, o, d);
        if (h && h->first < hit.t) hit = {h->first, h->second, p.color, p.object_id, true};
      }
      const std::size_t i = static_cast<std::size_t>(v * cam.width_px + u);
      if (!hit.any) {
        out.rgb[i] = kBackgroundColor;
        continue;
      }
      const double depth = hit.t * dot(d, fwd);
      const bool in_range = depth >= cam.min_range_m && depth <= cam.max_range_m;
      out.depth_mm[i] = in_range ? static_cast<std::uint16_t>(std::lround(depth * 1000.0)) : 0;
      out.id[i] = hit.id;
      const double ndl = dot(hit.normal, ldir);
      out.rgb[i] = {ref_channel(hit.albedo.r, L.ambient, L.intensity, L.color_r, ndl),
                    ref_channel(hit.albedo.g, L.ambient, L.intensity, L.color_g, ndl),
                    ref_channel(hit.albedo.b, L.ambient, L.intensity, L.color_b, ndl)};
    }
  }
  return out;
}

// a cluttered test world: yawed boxes, cylinders, a floating box and cylinder, low and tall bodies
Scene cluttered_scene() {
  Scene s;
  s.prisms.push_back(box_prism(4.0, 0.5, 0.4, 0.5, 0.3, 0.0, 0.6, {200, 60, 60}, 1));
  s.prisms.push_back(box_prism(6.0, -1.5, -0.9, 0.8, 0.2, 0.0, 1.5, {60, 200, 60}, 2));
  s.prisms.push_back(cylinder_prism(3.0, -0.8, 0.3, 0.0, 0.9, {60, 60, 200}, 3));
  s.prisms.push_back(box_prism(2.5, 1.2, 0.0, 0.3, 0.3, 0.45, 0.8, {200, 200, 60}, 4));  // floating
  s.prisms.push_back(cylinder_prism(5.0, 1.8, 0.4, 0.5, 1.1, {60, 200, 200}, 5));        // floating
  s.prisms.push_back(box_prism(8.0, 0.0, 0.2, 0.4, 2.5, 0.0, 2.0, {150, 150, 150}, 6));  // back wall
  s.prisms.push_back(box_prism(1.5, -0.2, 1.1, 0.15, 0.15, 0.0, 0.15, {220, 120, 40}, 7));  // low
  s.prisms.push_back(cylinder_prism(0.0, 0.0, 0.2, 0.0, 0.1, {90, 40, 160}, 8));  // under the camera
  s.prisms.push_back(box_prism(12.0, 3.0, 0.0, 1.0, 1.0, 0.0, 3.0, {100, 50, 20}, 9));  // > 10 m
  s.prisms.push_back(cylinder_prism(7.8, -1.0, 0.5, 0.3, 2.4, {180, 90, 200}, 10));     // overlaps 6
  return s;
}

std::uint64_t fnv1a(const Frame& f) {
  std::uint64_t h = 1469598103934665603ULL;
  const auto mix = [&h](std::uint8_t b) { h = (h ^ b) * 1099511628211ULL; };
  for (const std::uint8_t b : f.rgb) mix(b);
  for (const std::uint16_t d : f.depth_mm) {
    mix(static_cast<std::uint8_t>(d));
    mix(static_cast<std::uint8_t>(d >> 8));
  }
  for (const std::uint16_t d : f.object_id) {
    mix(static_cast<std::uint8_t>(d));
    mix(static_cast<std::uint8_t>(d >> 8));
  }
  return h;
}

}  // namespace

TEST_CASE("camera intrinsics follow the field of view", "[render]") {
  const CameraModel cam = make_camera(160, 120);
  CHECK(cam.fx() == Approx(80.0 / std::tan(28.5 * kPi / 180.0)).epsilon(1e-14));
  CHECK(cam.fy() == Approx(60.0 / std::tan(21.5 * kPi / 180.0)).epsilon(1e-14));
  CHECK(cam.cx() == 80.0);
  CHECK(cam.cy() == 60.0);
}

TEST_CASE("depth, ids and shading match an independent 3D ray cast", "[render]") {
  Scene scene = cluttered_scene();
  const std::vector<CameraPose> poses = {
      {0.0, 0.0, 0.32, 0.0},   // level, the default kinect height
      {0.5, 0.3, 1.4, 0.15},   // high: sees tops
      {-1.0, -2.0, 0.6, 0.5},  // from the side
      {1.5, -0.2, 0.5, 0.3},   // above the low box: its footprint contains the camera
      {11.0, -3.0, 0.8, 2.4},  // from beyond the back wall, looking back
      {3.0, 3.0, 0.32, -1.4},  // looking across
  };
  for (const auto& size : {std::pair{160, 120}, std::pair{320, 240}}) {
    const CameraModel cam = make_camera(size.first, size.second);
    for (const CameraPose& pose : poses) {
      Frame f;
      picket::render::render(scene, cam, pose, f);
      const RefFrame ref = reference_render(scene, cam, pose);
      REQUIRE(f.width_px == cam.width_px);
      REQUIRE(f.height_px == cam.height_px);
      const std::size_t n = f.depth_mm.size();
      REQUIRE(n == ref.depth_mm.size());
      std::size_t depth_ok = 0, id_ok = 0, color_ok = 0, seen_ids = 0;
      for (std::size_t i = 0; i < n; ++i) {
        depth_ok += std::abs(int{f.depth_mm[i]} - int{ref.depth_mm[i]}) <= 1;
        id_ok += f.object_id[i] == ref.id[i];
        seen_ids += f.object_id[i] != 0;
        const Rgb8 c = ref.rgb[i];
        color_ok += std::abs(int{f.rgb[3 * i]} - int{c.r}) <= 1 &&
                    std::abs(int{f.rgb[3 * i + 1]} - int{c.g}) <= 1 &&
                    std::abs(int{f.rgb[3 * i + 2]} - int{c.b}) <= 1;
      }
      INFO("pose " << pose.x_m << "," << pose.y_m << "," << pose.z_m << " yaw " << pose.yaw_rad
                   << " size " << cam.width_px << "x" << cam.height_px);
      CHECK(seen_ids > n / 10);  // the test is about something
      CHECK(depth_ok >= kPassFraction * n);
      CHECK(id_ok >= kPassFraction * n);
      CHECK(color_ok >= kPassFraction * n);
    }
  }
}

TEST_CASE("a box straight ahead is centred with the projected size", "[render]") {
  constexpr double kDistance = 3.0, kWidth = 1.0, kHeight = 1.0, kDepth = 0.4;
  const Rgb8 color{210, 30, 90};
  Scene scene;
  scene.light = flat_light();
  scene.prisms.push_back(box_prism(kDistance + 0.5 * kDepth, 0.0, 0.0, 0.5 * kDepth, 0.5 * kWidth,
                                  0.0, kHeight, color, 7));
  const CameraModel cam = make_camera(160, 120);
  const CameraPose pose{0.0, 0.0, 0.32, 0.0};
  Frame f;
  picket::render::render(scene, cam, pose, f);

  int u_min = cam.width_px, u_max = -1, v_min = cam.height_px, v_max = -1;
  std::size_t count = 0;
  double sum_u = 0, sum_v = 0;
  for (int v = 0; v < cam.height_px; ++v) {
    for (int u = 0; u < cam.width_px; ++u) {
      const std::size_t i = static_cast<std::size_t>(v * cam.width_px + u);
      if (f.object_id[i] != 7) continue;
      CHECK(same_color(f, i, color));  // flat light: exactly the albedo
      u_min = std::min(u_min, u), u_max = std::max(u_max, u);
      v_min = std::min(v_min, v), v_max = std::max(v_max, v);
      sum_u += u + 0.5, sum_v += v + 0.5;
      ++count;
    }
  }
  const double expect_w = cam.fx() * kWidth / kDistance;
  const double expect_h = cam.fy() * kHeight / kDistance;
  const double expect_v_centre = cam.cy() - cam.fy() * (0.5 * kHeight - pose.z_m) / kDistance;
  REQUIRE(count > 0);
  CHECK(std::abs((u_max - u_min + 1) - expect_w) <= 2.0);
  CHECK(std::abs((v_max - v_min + 1) - expect_h) <= 2.0);
  CHECK(std::abs(static_cast<double>(count) - expect_w * expect_h) <= 2.0 * (expect_w + expect_h));
  CHECK(std::abs(sum_u / count - cam.cx()) <= 1.0);
  CHECK(std::abs(sum_v / count - expect_v_centre) <= 1.0);
  // a full rectangle: every pixel inside the bounding box is the box
  CHECK(count == static_cast<std::size_t>((u_max - u_min + 1) * (v_max - v_min + 1)));
  const std::size_t centre = static_cast<std::size_t>(60 * cam.width_px + 80);
  CHECK(f.depth_mm[centre] == 3000);
}

TEST_CASE("an object on the camera's left is in the left half of the image", "[render]") {
  const CameraModel cam = make_camera(160, 120);
  const CameraPose pose{1.0, 2.0, 0.32, 0.7};
  const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
  for (const double side : {1.0, -1.0}) {
    constexpr double kAhead = 4.0, kLateral = 1.2;
    Scene scene;
    scene.prisms.push_back(cylinder_prism(pose.x_m + kAhead * c - side * kLateral * s,
                                         pose.y_m + kAhead * s + side * kLateral * c, 0.3, 0.0, 1.0,
                                         {200, 200, 0}, 3));
    Frame f;
    picket::render::render(scene, cam, pose, f);
    std::size_t left = 0, right = 0;
    for (int v = 0; v < cam.height_px; ++v) {
      for (int u = 0; u < cam.width_px; ++u) {
        if (f.object_id[static_cast<std::size_t>(v * cam.width_px + u)] == 3) {
          (u < cam.width_px / 2 ? left : right) += 1;
        }
      }
    }
    INFO("side " << side);
    if (side > 0) {
      CHECK(left > 0);
      CHECK(right == 0);
    } else {
      CHECK(right > 0);
      CHECK(left == 0);
    }
  }
}

TEST_CASE("dimmer light darkens every lit pixel, a red light tints it", "[render]") {
  Scene scene = cluttered_scene();
  for (Prism& p : scene.prisms) p.color = {150, 150, 150};  // grey, no clamping at 255
  const CameraModel cam = make_camera(160, 120);
  const CameraPose pose{0.0, 0.0, 0.32, 0.0};
  Frame bright, dim, red;
  picket::render::render(scene, cam, pose, bright);
  Scene dim_scene = scene;
  dim_scene.light.ambient *= 0.5;
  dim_scene.light.intensity *= 0.5;
  picket::render::render(dim_scene, cam, pose, dim);
  Scene red_scene = scene;
  red_scene.light.color_g = 0.2;
  red_scene.light.color_b = 0.2;
  picket::render::render(red_scene, cam, pose, red);

  double sum_bright = 0, sum_dim = 0, white_r = 0, white_b = 0, red_r = 0, red_b = 0;
  std::size_t lit = 0, darker = 0;
  for (std::size_t i = 0; i < bright.object_id.size(); ++i) {
    if (same_color(bright, i, kBackgroundColor)) continue;
    ++lit;
    const int b = bright.rgb[3 * i] + bright.rgb[3 * i + 1] + bright.rgb[3 * i + 2];
    const int d = dim.rgb[3 * i] + dim.rgb[3 * i + 1] + dim.rgb[3 * i + 2];
    darker += d < b;
    sum_bright += b, sum_dim += d;
    white_r += bright.rgb[3 * i], white_b += bright.rgb[3 * i + 2];
    red_r += red.rgb[3 * i], red_b += red.rgb[3 * i + 2];
  }
  REQUIRE(lit > bright.object_id.size() / 2);
  CHECK(darker == lit);
  CHECK(sum_dim / sum_bright == Approx(0.5).margin(0.02));
  CHECK(red_r / red_b > 1.2 * (white_r / white_b));
}

TEST_CASE("hidden objects have no pixels, visible ones as many as their colour", "[render]") {
  Scene scene;
  scene.light = flat_light();
  const Rgb8 unique{17, 233, 101};
  scene.prisms.push_back(box_prism(3.0, 0.0, 0.0, 0.2, 1.0, 0.0, 2.0, {120, 120, 120}, 1));
  scene.prisms.push_back(
      box_prism(6.0, 0.0, 0.3, 0.25, 0.25, 0.0, 0.5, {250, 10, 10}, 2));        // hidden
  scene.prisms.push_back(cylinder_prism(5.0, -2.0, 0.3, 0.0, 0.8, unique, 3));  // seen
  const CameraModel cam = make_camera(320, 240);
  Frame f;
  picket::render::render(scene, cam, {0.0, 0.0, 0.32, 0.0}, f);
  CHECK(count_id(f, 2) == 0);
  std::size_t colour_pixels = 0;
  for (std::size_t i = 0; i < f.object_id.size(); ++i) colour_pixels += same_color(f, i, unique);
  CHECK(count_id(f, 3) > 100);
  CHECK(count_id(f, 3) == colour_pixels);
  // take the wall away and the hidden box shows
  scene.prisms.erase(scene.prisms.begin());
  picket::render::render(scene, cam, {0.0, 0.0, 0.32, 0.0}, f);
  CHECK(count_id(f, 2) > 0);
}

TEST_CASE("depth reads 0 nearer than 0.4 m and farther than 10 m", "[render]") {
  const CameraModel cam = make_camera(160, 120);
  const CameraPose pose{0.0, 0.0, 0.32, 0.0};
  for (const double distance : {0.3, 5.0, 12.0}) {
    Scene scene;
    scene.prisms.push_back(
        box_prism(distance + 1.0, 0.0, 0.0, 1.0, 0.3, 0.0, 1.0, {90, 90, 200}, 4));
    Frame f;
    picket::render::render(scene, cam, pose, f);
    REQUIRE(count_id(f, 4) > 0);
    for (std::size_t i = 0; i < f.object_id.size(); ++i) {
      // every reading is 0 or inside the range
      CHECK((f.depth_mm[i] == 0 || (f.depth_mm[i] >= 400 && f.depth_mm[i] <= 10000)));
      if (f.object_id[i] != 4) continue;
      INFO("distance " << distance);
      if (distance < cam.min_range_m || distance > cam.max_range_m) {
        CHECK(f.depth_mm[i] == 0);
      } else {
        CHECK(f.depth_mm[i] == 5000);
      }
    }
  }
}

TEST_CASE("renders are byte-identical, also into a reused frame", "[render]") {
  const Scene scene = cluttered_scene();
  const CameraModel cam = make_camera(320, 240);
  const CameraPose pose{0.5, 0.3, 0.9, 0.15};
  Frame a, b;
  picket::render::render(scene, cam, pose, a);
  picket::render::render(scene, cam, pose, b);
  CHECK(a.rgb == b.rgb);
  CHECK(a.depth_mm == b.depth_mm);
  CHECK(a.object_id == b.object_id);
  // dirty the reused frame with another size and pose, then render the same view again
  picket::render::render(scene, make_camera(160, 120), {2.0, 1.0, 0.3, 2.0}, b);
  picket::render::render(scene, cam, pose, b);
  CHECK(a.rgb == b.rgb);
  CHECK(a.depth_mm == b.depth_mm);
  CHECK(a.object_id == b.object_id);
  // the same size again does not reallocate
  const std::uint8_t* rgb = b.rgb.data();
  const std::uint16_t* depth = b.depth_mm.data();
  const std::uint16_t* ids = b.object_id.data();
  picket::render::render(scene, cam, {1.0, 0.0, 0.3, 0.0}, b);
  CHECK(b.rgb.data() == rgb);
  CHECK(b.depth_mm.data() == depth);
  CHECK(b.object_id.data() == ids);
}

TEST_CASE("a fixed view hashes to the same bits on every machine", "[render]") {
  // the renderer uses only ieee arithmetic (own sin/cos, no fma contraction): if this changes
  // without a change to the renderer, the build or the machine broke determinism. a deliberate
  // change to the renderer updates the constant.
  constexpr std::uint64_t kGoldenHash = 0xa1626169afa21da0;
  const Scene scene = cluttered_scene();
  Frame f;
  picket::render::render(scene, make_camera(160, 120), {0.5, 0.3, 0.9, 0.15}, f, 8);
  CHECK(fnv1a(f) == kGoldenHash);
}

TEST_CASE("skip_object_id hides the camera's own body", "[render]") {
  Scene scene;
  // the robot under its camera, and something behind where it stands
  scene.prisms.push_back(box_prism(0.0, 0.0, 0.0, 0.225, 0.19, 0.0, 0.24, {200, 40, 40}, 11));
  scene.prisms.push_back(box_prism(3.0, 0.0, 0.0, 0.3, 0.3, 0.0, 0.5, {40, 40, 200}, 12));
  const CameraModel cam = make_camera(160, 120);
  const CameraPose pose{-0.1, 0.0, 0.32, 0.0};  // behind the body centre: it sees its own top
  Frame with, without;
  picket::render::render(scene, cam, pose, with);
  picket::render::render(scene, cam, pose, without, 11);
  CHECK(count_id(with, 11) > 0);  // it looks down on its own top
  CHECK(count_id(without, 11) == 0);
  CHECK(count_id(without, 12) == count_id(with, 12));
  // hiding it matches a scene without it
  Scene alone = scene;
  alone.prisms.erase(alone.prisms.begin());
  Frame reference;
  picket::render::render(alone, cam, pose, reference);
  CHECK(without.rgb == reference.rgb);
  CHECK(without.depth_mm == reference.depth_mm);
  CHECK(without.object_id == reference.object_id);
}

TEST_CASE("leaving out the prisms outside the view changes no pixel", "[render]") {
  // random crowds of boxes and cylinders (turned, overlapping, some around the camera) seen from random
  // poses, wide and narrow fields of view: render() culls by the view wedge, render_every_prism() does not
  std::uint64_t state = 0x9e3779b97f4a7c15ULL;
  auto uniform = [&state](double lo, double hi) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  std::size_t culled_views = 0;
  for (int trial = 0; trial < 60; ++trial) {
    Scene scene;
    const int n = 20 + trial;
    for (int i = 0; i < n; ++i) {
      const Rgb8 c{static_cast<std::uint8_t>(40 + i * 7 % 200), static_cast<std::uint8_t>(30 + i * 13 % 200), 90};
      const auto id = static_cast<std::uint16_t>(i + 1);
      if (i % 3 == 0) {
        scene.prisms.push_back(cylinder_prism(uniform(-8, 8), uniform(-8, 8), uniform(0.05, 1.5), 0.0,
                                              uniform(0.1, 2.0), c, id));
      } else {
        scene.prisms.push_back(box_prism(uniform(-8, 8), uniform(-8, 8), uniform(-kPi, kPi), uniform(0.02, 3.0),
                                         uniform(0.02, 0.6), uniform(0.0, 0.3), uniform(0.4, 2.0), c, id));
      }
    }
    CameraModel cam = make_camera(trial % 2 == 0 ? 160 : 97, trial % 2 == 0 ? 120 : 61);
    cam.hfov_deg = trial % 5 == 0 ? 120.0 : 57.0;
    const CameraPose pose{uniform(-6, 6), uniform(-6, 6), uniform(0.1, 1.2), uniform(-4.0, 4.0)};
    Frame culled, every;
    picket::render::render(scene, cam, pose, culled, 0);
    picket::render::render_every_prism(scene, cam, pose, every, 0);
    REQUIRE(culled.rgb == every.rgb);
    REQUIRE(culled.depth_mm == every.depth_mm);
    REQUIRE(culled.object_id == every.object_id);
    // the test means something only if the views show some prisms and leave others out
    std::vector<bool> seen(static_cast<std::size_t>(n) + 1, false);
    for (std::uint16_t id : every.object_id) seen[id] = true;
    const auto shown = static_cast<std::size_t>(std::count(seen.begin() + 1, seen.end(), true));
    if (shown > 0 && shown < static_cast<std::size_t>(n)) ++culled_views;
  }
  CHECK(culled_views > 40);
}

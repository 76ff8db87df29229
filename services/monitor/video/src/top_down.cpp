#include "picket/monitor/top_down.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace picket::monitor {
namespace {

// the vehicle footprint's centre sits behind the origin (mid-axle), as in the sim's VehicleLayout
constexpr double kFootprintCentreX_m = -0.055;
// how far the camera cone is drawn (the camera itself sees 10 m; this keeps the picture readable)
constexpr double kConeDrawLength_m = 3.0;
// height of the text line above the arena
constexpr int kTextBar_px = 22;
const cv::Scalar kBackground{40, 40, 40};
const cv::Scalar kRobotFill{235, 235, 235};
const cv::Scalar kRobotOffline{120, 120, 120};
const cv::Scalar kEdge{20, 20, 20};
const cv::Scalar kSonarEcho{0, 200, 255};
const cv::Scalar kSonarNone{90, 90, 90};
const cv::Scalar kCone{200, 200, 120};
const cv::Scalar kText{255, 255, 255};

double deg(double d) { return d * std::numbers::pi / 180.0; }

}  // namespace

cv::Scalar to_bgr(const scenario::Color& c) {
  return {static_cast<double>(c.b), static_cast<double>(c.g), static_cast<double>(c.r)};
}

TopDownRenderer::TopDownRenderer(const scenario::Scenario& sc, cv::Rect area)
    : scenario_(sc), floor_(make_floor_map(sc)), area_(area) {
  const double sx = std::max(sc.arena.size_x_m, 1e-3);
  const double sy = std::max(sc.arena.size_y_m, 1e-3);
  // a text bar on top, the arena fitted below it
  const int map_top = area.y + kTextBar_px;
  const int map_height = std::max(area.height - kTextBar_px, 1);
  scale_ = std::min(area.width / sx, map_height / sy);
  const int w = static_cast<int>(std::lround(sx * scale_));
  const int h = static_cast<int>(std::lround(sy * scale_));
  origin_ = {area.x + (area.width - w) / 2, map_top + (map_height - h) / 2};
}

cv::Point TopDownRenderer::to_pixel(double x_m, double y_m) const {
  return {origin_.x + static_cast<int>(std::lround(x_m * scale_)),
          origin_.y + static_cast<int>(std::lround((scenario_.arena.size_y_m - y_m) * scale_))};
}

void TopDownRenderer::draw_footprint(cv::Mat& canvas, const Footprint& f, const cv::Scalar& bgr) const {
  if (f.shape == FootprintShape::kCircle) {
    const int r = std::max(1, static_cast<int>(std::lround(f.radius_m * scale_)));
    cv::circle(canvas, to_pixel(f.x_m, f.y_m), r, bgr, cv::FILLED, cv::LINE_AA);
    return;
  }
  const double c = std::cos(f.yaw_rad);
  const double s = std::sin(f.yaw_rad);
  std::vector<cv::Point> poly;
  for (const auto& [u, v] : {std::pair{1.0, 1.0}, {-1.0, 1.0}, {-1.0, -1.0}, {1.0, -1.0}}) {
    const double lx = u * f.half_x_m;
    const double ly = v * f.half_y_m;
    poly.push_back(to_pixel(f.x_m + c * lx - s * ly, f.y_m + s * lx + c * ly));
  }
  cv::fillConvexPoly(canvas, poly, bgr, cv::LINE_AA);
}

void TopDownRenderer::draw_vehicle(cv::Mat& canvas, double x_m, double y_m, double yaw_rad, double length_m,
                                   double width_m, const cv::Scalar& fill, const cv::Scalar& edge) const {
  Footprint f;
  f.shape = FootprintShape::kBox;
  f.x_m = x_m + kFootprintCentreX_m * std::cos(yaw_rad);
  f.y_m = y_m + kFootprintCentreX_m * std::sin(yaw_rad);
  f.yaw_rad = yaw_rad;
  f.half_x_m = 0.5 * length_m;
  f.half_y_m = 0.5 * width_m;
  draw_footprint(canvas, f, fill);
  // the nose: a line from the origin forward shows the heading
  const double nose = 0.5 * length_m + kFootprintCentreX_m + 0.12;
  cv::line(canvas, to_pixel(x_m, y_m), to_pixel(x_m + nose * std::cos(yaw_rad), y_m + nose * std::sin(yaw_rad)), edge,
           2, cv::LINE_AA);
}

void TopDownRenderer::draw(const TopDownInput& in, cv::Mat& canvas) const {
  cv::rectangle(canvas, area_, kBackground, cv::FILLED);
  cv::rectangle(canvas, to_pixel(0.0, scenario_.arena.size_y_m), to_pixel(scenario_.arena.size_x_m, 0.0),
                to_bgr(scenario_.arena.floor_color), cv::FILLED);
  for (const auto& f : floor_.static_bodies) {
    const scenario::Color* colour = &scenario_.arena.wall_color;
    for (const auto& o : scenario_.obstacles) {
      if (o.name == f.name) colour = &o.color;
    }
    draw_footprint(canvas, f, to_bgr(*colour));
  }
  if (in.truth == nullptr) return;
  const TruthFrame& t = *in.truth;

  // moving obstacles where the truth puts them
  for (const auto& f : floor_.moving_bodies) {
    for (const auto& b : t.bodies) {
      if (b.name != f.name) continue;
      Footprint now = f;
      now.x_m = b.x_m;
      now.y_m = b.y_m;
      now.yaw_rad = b.yaw_rad;
      scenario::Color colour;
      for (const auto& o : scenario_.obstacles) {
        if (o.name == f.name) colour = o.color;
      }
      draw_footprint(canvas, now, to_bgr(colour));
    }
  }

  std::map<std::string, const BodySample*> intruders;
  for (const auto& b : t.bodies) {
    if (b.kind == BodyKind::kIntruder) intruders[b.name] = &b;
  }
  std::map<std::uint32_t, bool> online;
  for (const auto& r : t.robots) online[r.robot_id] = r.online;

  const double half_fov = deg(scenario_.camera.hfov_deg) / 2.0;
  for (const auto& b : t.bodies) {
    if (b.kind != BodyKind::kRobot) continue;
    const double c = std::cos(b.yaw_rad);
    const double s = std::sin(b.yaw_rad);
    // camera cone
    const double cam_x = b.x_m + scenario_.camera.mount_forward_m * c;
    const double cam_y = b.y_m + scenario_.camera.mount_forward_m * s;
    const cv::Point cam = to_pixel(cam_x, cam_y);
    for (const double side : {-1.0, 1.0}) {
      const double a = b.yaw_rad + side * half_fov;
      cv::line(canvas, cam, to_pixel(cam_x + kConeDrawLength_m * std::cos(a), cam_y + kConeDrawLength_m * std::sin(a)),
               kCone, 1, cv::LINE_AA);
    }
    // sonar rays from their mounts
    if (const auto sonar = in.sonar_m.find(b.robot_id); sonar != in.sonar_m.end()) {
      for (std::size_t i = 0; i < kPioneerSonars.size(); ++i) {
        const SonarMount& mnt = kPioneerSonars[i];
        const double mx = b.x_m + c * mnt.x_m - s * mnt.y_m;
        const double my = b.y_m + s * mnt.x_m + c * mnt.y_m;
        const double a = b.yaw_rad + deg(mnt.angle_deg);
        const float range = sonar->second[i];
        const bool echo = std::isfinite(range) && range > 0.0F;
        const double len = echo ? static_cast<double>(range) : scenario_.sonar.max_range_m;
        cv::line(canvas, to_pixel(mx, my), to_pixel(mx + len * std::cos(a), my + len * std::sin(a)),
                 echo ? kSonarEcho : kSonarNone, 1, cv::LINE_AA);
      }
    }
    // the line to the intruder it follows
    if (const auto f = in.following.find(b.robot_id); f != in.following.end()) {
      if (const auto it = intruders.find(f->second); it != intruders.end()) {
        scenario::Color colour{255, 255, 255};
        for (const auto& i : scenario_.intruders) {
          if (i.name == f->second) colour = i.color;
        }
        cv::line(canvas, to_pixel(b.x_m, b.y_m), to_pixel(it->second->x_m, it->second->y_m), to_bgr(colour), 2,
                 cv::LINE_AA);
      }
    }
  }

  for (const auto& i : scenario_.intruders) {
    const auto it = intruders.find(i.name);
    if (it == intruders.end()) continue;
    draw_vehicle(canvas, it->second->x_m, it->second->y_m, it->second->yaw_rad, i.length_m, i.width_m, to_bgr(i.color),
                 kEdge);
  }
  for (const auto& b : t.bodies) {
    if (b.kind != BodyKind::kRobot) continue;
    const auto on = online.find(b.robot_id);
    const bool is_online = on == online.end() || on->second;
    draw_vehicle(canvas, b.x_m, b.y_m, b.yaw_rad, scenario::kPioneerLength_m, scenario::kPioneerWidth_m,
                 is_online ? kRobotFill : kRobotOffline, kEdge);
    cv::putText(canvas, std::to_string(b.robot_id), to_pixel(b.x_m + 0.3, b.y_m + 0.45), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                kText, 1, cv::LINE_AA);
  }

  char text[160];
  std::snprintf(text, sizeof text, "%s  t = %.1f s  frame %llu  coverage %s  rtf %.2f", scenario_.name.c_str(), t.t_s,
                static_cast<unsigned long long>(t.frame),
                std::isfinite(in.coverage) ? (std::to_string(std::lround(100.0 * in.coverage)) + "%").c_str() : "-",
                std::isfinite(t.rtf) ? t.rtf : 0.0);
  cv::putText(canvas, text, {area_.x + 8, area_.y + 16}, cv::FONT_HERSHEY_SIMPLEX, 0.5, kText, 1, cv::LINE_AA);
}

}  // namespace picket::monitor

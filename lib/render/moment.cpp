#include "render/moment.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace gs::render {

Moment capture(const visibility::ContaminationReplay& replay, const Tracks& tracks, double t) {
  Moment m;
  m.t = t;
  const Grid<uint8_t>& dirty = replay.contaminated();
  const Grid<uint8_t>& e = replay.sets().terrain().reachable;
  m.contaminated = cv::Mat(dirty.rows, dirty.cols, CV_8U, cv::Scalar(0));
  m.cleared = m.contaminated.clone();
  for (int r = 0; r < dirty.rows; ++r)
    for (int c = 0; c < dirty.cols; ++c) {
      if (dirty.at(c, r))
        m.contaminated.at<uint8_t>(r, c) = 255;
      else if (e.at(c, r))
        m.cleared.at<uint8_t>(r, c) = 255;
    }
  m.contaminated_cells = replay.contaminated_cells();
  m.free_cells = replay.free_cells();
  for (size_t i = 0; i < tracks.paths.size(); ++i) {
    m.footprints.push_back(replay.samples() > 0 ? &replay.footprint(i) : nullptr);
    m.positions.push_back(visibility::position_at(tracks.paths[i], t));
  }
  return m;
}

namespace {

// The path from time a to time b, ends interpolated.
std::vector<Point2> trail(const visibility::Trajectory& path, double a, double b) {
  std::vector<Point2> out;
  if (b < path.front().t) return out;
  out.push_back(visibility::position_at(path, a));
  for (const auto& p : path)
    if (p.t > a && p.t < b) out.emplace_back(p.x, p.y);
  out.push_back(visibility::position_at(path, b));
  return out;
}

}  // namespace

void draw_moment(cv::Mat& image, const View& view, const Moment& m, const Tracks& tracks, double trail_from,
                 int marker_radius) {
  tint_cells(image, view, m.contaminated, colour::contaminated, 0.4);
  tint_cells(image, view, m.cleared, colour::cleared, 0.4);
  cv::Mat mask(view.rows, view.cols, CV_8U, cv::Scalar(0));
  for (size_t i = 0; i < m.footprints.size(); ++i) {
    if (!m.footprints[i]) continue;
    m.footprints[i]->for_each([&](Cell c) { mask.at<uint8_t>(c.row, c.col) = 255; });
    tint_cells(image, view, mask, palette(tracks.uav[i]), 0.12, 2);
    m.footprints[i]->for_each([&](Cell c) { mask.at<uint8_t>(c.row, c.col) = 0; });
  }
  for (size_t i = 0; i < tracks.paths.size(); ++i)
    draw_polyline(image, view, trail(tracks.paths[i], std::min(trail_from, m.t), m.t), palette(tracks.uav[i]), 2);
  for (size_t i = 0; i < m.positions.size(); ++i)
    draw_marker(image, view, m.positions[i].x(), m.positions[i].y(), Marker::disc, palette(tracks.uav[i]),
                marker_radius);
}

std::string format_time(double s) {
  char buf[64];
  if (!std::isfinite(s)) return "?";
  if (s < 100)
    std::snprintf(buf, sizeof buf, "%.1f s", s);
  else if (s < 3600)
    std::snprintf(buf, sizeof buf, "%d min %02d s", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
  else
    std::snprintf(buf, sizeof buf, "%d h %02d min", static_cast<int>(s) / 3600, (static_cast<int>(s) % 3600) / 60);
  return buf;
}

}  // namespace gs::render

#include "render/sweep_regions.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace gs::render {

namespace {

std::vector<cv::Point> fixed_points(const View& v, const std::vector<Point2>& pts) {
  std::vector<cv::Point> out;
  out.reserve(pts.size());
  for (const Point2& p : pts) out.push_back(v.fixed(p));
  return out;
}

}  // namespace

SweepRegions::SweepRegions(const Scene& scene, double delta) : sweep_(scene.sweep) {
  const Terrain25D& t = *scene.terrain;
  cells_.geo = t.geo;
  cells_.cols = t.height.cols;
  cells_.rows = t.height.rows;
  cells_.scale = 1;
  cells_.rect = cv::Rect(0, 0, cells_.cols, cells_.rows);
  if (!sweep_) return;
  domain_ = cv::Mat(cells_.rows, cells_.cols, CV_8U, cv::Scalar(0));
  walls_ = domain_.clone();
  const PolygonWithHoles* poly = scene.simple ? &scene.simple->simplified : scene.polygon;
  if (poly && poly->outer.size() >= 3) {
    domain_name_ = scene.simple ? "the simplified polygon" : "the polygon";
    cv::fillPoly(domain_, std::vector<std::vector<cv::Point>>{fixed_points(cells_, poly->outer)}, cv::Scalar(255),
                 cv::LINE_8, View::kShift);
    for (const Ring& h : poly->holes)
      if (h.size() >= 3)
        cv::fillPoly(domain_, std::vector<std::vector<cv::Point>>{fixed_points(cells_, h)}, cv::Scalar(0), cv::LINE_8,
                     View::kShift);
  } else {
    domain_name_ = "E";
    for (int r = 0; r < cells_.rows; ++r)
      for (int c = 0; c < cells_.cols; ++c)
        if (t.reachable.inside(c, r) && t.reachable.at(c, r)) domain_.at<uint8_t>(r, c) = 255;
  }
  if (scene.simple)
    for (const Bridge& b : scene.simple->bridges) draw_line(walls_, {b.from, b.to}, 1, false);
  available_ = cv::countNonZero(domain_) > 0;
  swept_ = cv::Mat(cells_.rows, cells_.cols, CV_8U, cv::Scalar(0));
  brush_ = 2 * static_cast<int>(std::ceil(delta / t.geo.resolution) + 1) + 1;
}

void SweepRegions::draw_line(cv::Mat& mask, const Polyline& line, int thickness, bool extend) const {
  if (line.empty()) return;
  std::vector<cv::Point2d> pts;
  for (const Point2& p : line) pts.push_back(cells_.pixel(p) - cv::Point2d(0.5, 0.5));
  if (extend && pts.size() >= 2) {
    // Two cells past each end along the end segments, so the line meets the domain's boundary.
    auto push_out = [](cv::Point2d end, cv::Point2d inner) {
      const cv::Point2d d = end - inner;
      const double len = std::hypot(d.x, d.y);
      return len > 1e-9 ? end + d * (2.0 / len) : end;
    };
    pts.front() = push_out(pts.front(), pts[1]);
    pts.back() = push_out(pts.back(), pts[pts.size() - 2]);
  }
  constexpr double one = 1 << View::kShift;
  std::vector<cv::Point> fx;
  for (const cv::Point2d& p : pts) fx.emplace_back(static_cast<int>(std::lround(p.x * one)), static_cast<int>(std::lround(p.y * one)));
  if (fx.size() == 1)
    cv::circle(mask, fx[0], (thickness / 2) << View::kShift, cv::Scalar(255), cv::FILLED, cv::LINE_8, View::kShift);
  else
    cv::polylines(mask, fx, false, cv::Scalar(255), thickness, cv::LINE_8, View::kShift);
}

SweepRegions::State SweepRegions::at(int step) {
  State out;
  if (!available_ || step < 0 || step >= static_cast<int>(sweep_->steps.size())) return out;
  if (step < swept_upto_) {
    swept_.setTo(0);
    swept_upto_ = 0;
  }
  for (; swept_upto_ < step; ++swept_upto_)
    for (const SweepLine& l : sweep_->steps[static_cast<size_t>(swept_upto_)].lines)
      draw_line(swept_, l.points, brush_, false);

  cv::Mat barrier = walls_.clone();
  for (const SweepLine& l : sweep_->steps[static_cast<size_t>(step)].lines) draw_line(barrier, l.points, 1, true);

  const int cols = cells_.cols, rows = cells_.rows;
  out.contaminated = cv::Mat(rows, cols, CV_8U, cv::Scalar(0));
  auto open = [&](int c, int r) { return domain_.at<uint8_t>(r, c) && !barrier.at<uint8_t>(r, c); };
  std::vector<cv::Point> frontier;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c)
      if (open(c, r) && !swept_.at<uint8_t>(r, c)) {
        out.contaminated.at<uint8_t>(r, c) = 255;
        frontier.emplace_back(c, r);
      }
  while (!frontier.empty()) {
    const cv::Point p = frontier.back();
    frontier.pop_back();
    static constexpr int dc[4] = {1, -1, 0, 0}, dr[4] = {0, 0, 1, -1};
    for (int k = 0; k < 4; ++k) {
      const int c = p.x + dc[k], r = p.y + dr[k];
      if (c < 0 || r < 0 || c >= cols || r >= rows || !open(c, r) || out.contaminated.at<uint8_t>(r, c)) continue;
      out.contaminated.at<uint8_t>(r, c) = 255;
      frontier.emplace_back(c, r);
    }
  }
  out.cleared = cv::Mat(rows, cols, CV_8U, cv::Scalar(0));
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c)
      if (open(c, r) && !out.contaminated.at<uint8_t>(r, c)) out.cleared.at<uint8_t>(r, c) = 255;
  // Barrier cells of the domain (the lines and bridges themselves) are cleared when they touch
  // cleared space, else contaminated, so the shading has no gaps.
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      if (!domain_.at<uint8_t>(r, c) || !barrier.at<uint8_t>(r, c)) continue;
      bool next_to_cleared = false;
      for (int k = 0; k < 4; ++k) {
        static constexpr int dc[4] = {1, -1, 0, 0}, dr[4] = {0, 0, 1, -1};
        const int cc = c + dc[k], rr = r + dr[k];
        if (cc >= 0 && rr >= 0 && cc < cols && rr < rows && out.cleared.at<uint8_t>(rr, cc) &&
            !barrier.at<uint8_t>(rr, cc))
          next_to_cleared = true;
      }
      (next_to_cleared ? out.cleared : out.contaminated).at<uint8_t>(r, c) = 255;
    }
  return out;
}

}  // namespace gs::render

#pragma once
// One instant of the mission as contamination.png and flight.gif draw it: contaminated and
// cleared free space from the contamination replay, the UAVs, their footprints and trails.
#include <vector>

#include <opencv2/core.hpp>

#include "render/tracks.h"

namespace gs::render {

struct Moment {
  double t = 0;
  cv::Mat contaminated;  // rows × cols CV_8U, 255 where contaminated
  cv::Mat cleared;       // 255 on the cells of E that are clear
  std::vector<const visibility::DetectionSet*> footprints;  // per path of the tracks
  std::vector<Point2> positions;                            // per path, at time t
  size_t contaminated_cells = 0, free_cells = 0;
  double cleared_fraction() const {
    return free_cells ? 1.0 - static_cast<double>(contaminated_cells) / static_cast<double>(free_cells) : 0.0;
  }
};

// The replay's state at time t (the footprints stay owned by the replay's DetectionSets).
Moment capture(const visibility::ContaminationReplay& replay, const Tracks& tracks, double t);

// Draws the moment over the panel (which shows the map already): tints, footprints, the trails
// from `trail_from` seconds up to the moment, and a marker of `marker_radius` pixels per UAV.
void draw_moment(cv::Mat& image, const View& view, const Moment& moment, const Tracks& tracks, double trail_from,
                 int marker_radius);

// "12.3 s", "4 min 05 s", "1 h 02 min".
std::string format_time(double seconds);

}  // namespace gs::render

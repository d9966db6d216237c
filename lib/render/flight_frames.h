#pragma once
// The frames of the flight animation, shared by flight.gif and flight.mp4: the still parts
// (title, faded map, legend) drawn once, and one instant of the mission drawn over them.
#include <string>

#include <opencv2/core.hpp>

#include "render/render.h"
#include "render/tracks.h"

namespace gs::render {

struct FlightFrames {
  Tracks tracks;
  cv::Mat background;  // CV_8UC3: everything that does not move
  View view;           // the map panel
  cv::Rect clock;      // where the time, the cleared share and the pace go
  int radius = 4;      // UAV marker radius, pixels
  std::string pace;    // e.g. "2 min of mission per second", or empty
};

// `max_side` bounds the frame's longest side; `pace`, when not empty, is shown under the clock.
FlightFrames make_flight_frames(const Scene& scene, const RenderOptions& options, int max_side,
                                const std::string& pace);

// The frame of the mission at `time`, the replay being in its state at that time.
cv::Mat draw_flight_frame(const FlightFrames& frames, const visibility::ContaminationReplay& replay, double time,
                          const RenderOptions& options);

}  // namespace gs::render

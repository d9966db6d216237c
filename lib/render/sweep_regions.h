#pragma once
// Cleared and contaminated space of the 2D sweep at a step, derived from the lines alone, for the
// shading of sweep.png (a picture aid, not a proof: gs-verify is that).
//
// On the grid of the sweep's domain (cells whose centre is inside the simplified polygon, else the
// polygon, else E), the lines of L(t), each lengthened by two cells at both ends, and the bridges
// are barriers. A cell counts as "swept over" once it lies within δ + 1 cells of a line of an
// earlier step (consecutive lines are within δ of each other, so the swept band has no gaps).
// Contaminated = every domain cell 4-connected, around the barriers, to a cell not yet swept over;
// cleared = the rest of the domain; a barrier cell of the domain is cleared when a 4-neighbour
// off the barriers is, else contaminated.
#include <opencv2/core.hpp>

#include "render/render.h"

namespace gs::render {

class SweepRegions {
 public:
  SweepRegions(const Scene& scene, double delta);

  bool available() const { return available_; }
  const char* domain_name() const { return domain_name_; }

  struct State {
    cv::Mat cleared;       // rows × cols CV_8U, 255 where cleared; empty when not available
    cv::Mat contaminated;  // likewise
  };
  // Regions at `step` (0-based). Cheapest when asked in increasing order of steps.
  State at(int step);

 private:
  void draw_line(cv::Mat& mask, const Polyline& line, int thickness, bool extend) const;

  const SweepPlan* sweep_ = nullptr;
  bool available_ = false;
  const char* domain_name_ = "";
  View cells_;               // one pixel per cell
  cv::Mat domain_, walls_;   // domain cells; bridges
  cv::Mat swept_;            // cells within the brush of the lines of steps < swept_upto_
  int swept_upto_ = 0;
  int brush_ = 1;            // thickness in cells of the swept band
};

}  // namespace gs::render

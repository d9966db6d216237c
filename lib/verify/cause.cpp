#include "verify/cause.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/error.h"

namespace gs::verify {

namespace {

struct Nearest {
  int uav = 0;
  double d2 = std::numeric_limits<double>::infinity();  // squared distance in cells
  int dc = 0, dr = 0;                                    // offset from the entry cell
};

std::string metres(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

}  // namespace

Recontamination describe_recontamination(const visibility::ContaminationReplay& engine, double gap_distance) {
  const auto& leaks = engine.leaks();
  if (leaks.empty()) throw Error("verify: internal: no recontamination to describe");
  const Terrain25D& terrain = engine.sets().terrain();
  const double res = terrain.geo.resolution;
  const int cols = terrain.height.cols, rows = terrain.height.rows;

  // The entry cell: the seed of the largest leak (first on ties).
  const visibility::Leak* leak = &leaks.front();
  for (const auto& l : leaks)
    if (l.cells > leak->cells) leak = &l;
  const Cell s = leak->seed;

  Recontamination out;
  out.t = engine.time();
  out.sample = engine.samples() - 1;
  out.cell = s;
  out.position = terrain.geo.cell_centre(s);
  out.cells = engine.newly_contaminated().size();

  // Cells recontaminated at this step.
  Grid<uint8_t> fresh(cols, rows, 0);
  for (uint32_t k : engine.newly_contaminated()) fresh.data[k] = 1;

  // The source: a cell next to the entry that was contaminated before this sample (a seed only
  // touches old contamination: a flood earlier in the same sample would have taken the seed too).
  Cell q = s;
  for (int dr = -1; dr <= 1 && q == s; ++dr)
    for (int dc = -1; dc <= 1; ++dc) {
      const int nc = s.col + dc, nr = s.row + dr;
      if ((dc || dr) && fresh.inside(nc, nr) && engine.contaminated().at(nc, nr) && !fresh.at(nc, nr)) {
        q = Cell{nc, nr};
        break;
      }
    }

  // Per UAV, its footprint cell nearest to the source.
  std::vector<Nearest> nearest;
  for (size_t i = 0; i < engine.uavs(); ++i) {
    Nearest b{static_cast<int>(i)};
    engine.footprint(i).for_each([&](Cell c) {
      const int dc = c.col - q.col, dr = c.row - q.row;
      const double d2 = static_cast<double>(dc) * dc + static_cast<double>(dr) * dr;
      if (d2 < b.d2) b = {static_cast<int>(i), d2, dc, dr};
    });
    if (std::isfinite(b.d2)) nearest.push_back(b);
    if (engine.sets().at(engine.previous_uav_cells()[i]).contains(s)) out.left_by.push_back(static_cast<int>(i));
  }
  std::sort(nearest.begin(), nearest.end(), [](const Nearest& a, const Nearest& b) {
    return a.d2 != b.d2 ? a.d2 < b.d2 : a.uav < b.uav;
  });

  const double gap_cells2 = std::pow(gap_distance / res, 2);
  if (nearest.empty() || nearest.front().d2 > gap_cells2) {
    out.kind = "unguarded";
    if (nearest.empty()) {
      out.cause = "unguarded: no UAV sees any cell";
      return out;
    }
    out.uavs = {nearest.front().uav};
    out.distance = std::sqrt(nearest.front().d2) * res;
    out.cause = "unguarded: nearest UAV " + std::to_string(nearest.front().uav) + " at " + metres(out.distance) + " m";
    return out;
  }
  const Nearest& a = nearest.front();
  out.distance = std::sqrt(a.d2) * res;
  for (size_t j = 1; j < nearest.size(); ++j) {
    const Nearest& b = nearest[j];
    if (b.d2 > gap_cells2) break;
    const long dot = static_cast<long>(a.dc) * b.dc + static_cast<long>(a.dr) * b.dr;
    if (dot <= 0) {
      out.kind = "gap";
      out.uavs = {std::min(a.uav, b.uav), std::max(a.uav, b.uav)};
      out.cause = "gap between UAV " + std::to_string(out.uavs[0]) + " and UAV " + std::to_string(out.uavs[1]);
      return out;
    }
  }
  out.uavs = {a.uav};
  const bool left = std::find(out.left_by.begin(), out.left_by.end(), a.uav) != out.left_by.end();
  out.kind = left ? "behind" : "beside";
  out.cause = out.kind + " UAV " + std::to_string(a.uav);
  return out;
}

}  // namespace gs::verify

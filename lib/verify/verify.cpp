#include "verify/verify.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/error.h"
#include "core/flight_log.h"
#include "core/number.h"
#include "core/terrain.h"
#include "verify/cause.h"

namespace gs::verify {

using visibility::Trajectory;
using visibility::TrajectoryPoint;

namespace {

// 8-connected regions of the final contamination, largest first.
std::vector<ContaminatedRegion> contaminated_regions(const Grid<uint8_t>& contaminated, const GeoTransform& geo,
                                                     size_t& count) {
  const int cols = contaminated.cols, rows = contaminated.rows;
  Grid<uint8_t> seen(cols, rows, 0);
  std::vector<ContaminatedRegion> regions;
  std::vector<uint32_t> stack, members;
  count = 0;
  for (size_t start = 0; start < contaminated.size(); ++start) {
    if (!contaminated.data[start] || seen.data[start]) continue;
    ++count;
    members.clear();
    stack.assign(1, static_cast<uint32_t>(start));
    seen.data[start] = 1;
    while (!stack.empty()) {
      const uint32_t k = stack.back();
      stack.pop_back();
      members.push_back(k);
      const int c = static_cast<int>(k % cols), r = static_cast<int>(k / cols);
      for (int dr = -1; dr <= 1; ++dr)
        for (int dc = -1; dc <= 1; ++dc) {
          const int nc = c + dc, nr = r + dr;
          if (!contaminated.inside(nc, nr)) continue;
          const size_t n = contaminated.index(nc, nr);
          if (contaminated.data[n] && !seen.data[n]) {
            seen.data[n] = 1;
            stack.push_back(static_cast<uint32_t>(n));
          }
        }
    }
    ContaminatedRegion reg;
    reg.cells = members.size();
    reg.area = static_cast<double>(members.size()) * geo.resolution * geo.resolution;
    double sc = 0, sr = 0;
    int c0 = cols, c1 = -1, r0 = rows, r1 = -1;
    for (uint32_t k : members) {
      const int c = static_cast<int>(k % cols), r = static_cast<int>(k / cols);
      sc += c;
      sr += r;
      c0 = std::min(c0, c), c1 = std::max(c1, c), r0 = std::min(r0, r), r1 = std::max(r1, r);
    }
    sc /= static_cast<double>(members.size());
    sr /= static_cast<double>(members.size());
    double best = std::numeric_limits<double>::infinity();
    for (uint32_t k : members) {
      const int c = static_cast<int>(k % cols), r = static_cast<int>(k / cols);
      const double d = (c - sc) * (c - sc) + (r - sr) * (r - sr);
      if (d < best) best = d, reg.cell = Cell{c, r};
    }
    reg.position = geo.cell_centre(reg.cell);
    const Point2 a = geo.cell_centre(c0, r1), b = geo.cell_centre(c1, r0);  // rows grow southwards
    reg.min = Point2(std::min(a.x(), b.x()), std::min(a.y(), b.y()));
    reg.max = Point2(std::max(a.x(), b.x()), std::max(a.y(), b.y()));
    regions.push_back(reg);
  }
  std::stable_sort(regions.begin(), regions.end(),
                   [](const ContaminatedRegion& a, const ContaminatedRegion& b) { return a.cells > b.cells; });
  return regions;
}

// The first and last samples exactly; in between, the samples split into equal buckets, each
// represented by its least-cleared sample (so the curve never shows more cleared than was).
std::vector<FractionPoint> subsample(const visibility::ReplayResult& r, size_t max_points) {
  const size_t n = r.times.size();
  const double e = static_cast<double>(std::max<size_t>(r.free_cells, 1));
  auto point = [&](size_t k) { return FractionPoint{r.times[k], 1.0 - r.contaminated[k] / e}; };
  std::vector<FractionPoint> out;
  if (n == 0) return out;
  max_points = std::max<size_t>(max_points, 2);
  if (n <= max_points) {
    for (size_t k = 0; k < n; ++k) out.push_back(point(k));
    return out;
  }
  out.push_back(point(0));
  const size_t inner = n - 2, buckets = max_points - 2;
  for (size_t b = 0; b < buckets; ++b) {
    const size_t lo = 1 + b * inner / buckets, hi = 1 + (b + 1) * inner / buckets;
    size_t worst = lo;
    for (size_t k = lo; k < hi; ++k)
      if (r.contaminated[k] > r.contaminated[worst]) worst = k;
    if (hi > lo) out.push_back(point(worst));
  }
  out.push_back(point(n - 1));
  return out;
}

}  // namespace

VerifyReport verify_trajectories(const Terrain25D& terrain, const Mission& mission,
                                 const std::vector<Trajectory>& trajectories, const VerifyOptions& options) {
  if (terrain.reachable.cols != terrain.height.cols || terrain.reachable.rows != terrain.height.rows ||
      terrain.reachable.size() == 0)
    throw Error("verify: the terrain has no reachable free space E");
  // Every sample on the map, named as the input gives it (the replay would only see the first
  // interpolated point beyond the edge).
  for (size_t i = 0; i < trajectories.size(); ++i)
    for (const auto& p : trajectories[i]) {
      char when[80];
      std::snprintf(when, sizeof when, "UAV %zu at t = %.10g s", i, p.t);
      require_on_raster(terrain, p.x, p.y, when);
    }
  visibility::DetectionSets sets(terrain, mission);
  const double gap = options.gap_distance > 0 ? options.gap_distance : 2 * mission.sensor_range;
  VerifyReport report;
  report.source = "trajectories";
  // Per cell, the last sample at which it turned contaminated again (kNever: not since t = 0).
  constexpr uint32_t kNever = std::numeric_limits<uint32_t>::max();
  std::vector<uint32_t> turned(terrain.height.size(), kNever);
  visibility::ReplayOptions ro;
  ro.threads = options.threads;
  ro.progress = options.progress;
  ro.on_sample = [&](const visibility::ContaminationReplay& engine) {
    if (!engine.newly_contaminated().empty()) {
      ++report.recontamination_events;
      report.recontaminated_cells += engine.newly_contaminated().size();
      if (!report.first_recontamination) report.first_recontamination = describe_recontamination(engine, gap);
      const auto sample = static_cast<uint32_t>(engine.samples() - 1);
      for (uint32_t k : engine.newly_contaminated()) turned[k] = sample;
    }
    if (!report.all_clear_time && engine.contaminated_cells() == 0) report.all_clear_time = engine.time();
    if (options.on_sample) options.on_sample(engine);
  };
  visibility::ReplayResult r = visibility::replay_contamination(sets, trajectories, ro);
  report.uavs = static_cast<int>(trajectories.size());
  report.free_cells = r.free_cells;
  report.cell_area = terrain.geo.resolution * terrain.geo.resolution;
  report.samples = r.times.size();
  report.start_time = r.times.front();
  report.end_time = r.times.back();
  report.contaminated_cells = r.contaminated.back();
  report.guarantee = report.contaminated_cells == 0;
  report.regions = contaminated_regions(r.final_contaminated, terrain.geo, report.region_count);
  if (report.regions.size() > options.max_regions) report.regions.resize(options.max_regions);
  report.cleared_fraction = subsample(r, options.max_fraction_points);
  report.detection_sets = sets.cached();
  if (!report.guarantee) {
    uint32_t lasting = kNever;
    for (size_t k = 0; k < turned.size(); ++k)
      if (r.final_contaminated.data[k]) lasting = std::min(lasting, turned[k]);
    if (lasting != kNever) {
      // Replayed again to describe that sample: the engine holds one sample's state at a time,
      // and describing every recontamination on the way would cost more than a second pass.
      visibility::ReplayOptions again;
      again.threads = options.threads;
      again.on_sample = [&](const visibility::ContaminationReplay& engine) {
        if (engine.samples() - 1 == lasting) report.lasting_recontamination = describe_recontamination(engine, gap);
      };
      visibility::replay_contamination(sets, trajectories, again);
      if (!report.lasting_recontamination) throw Error("verify: internal: the second replay differs from the first");
    }
  }
  return report;
}

std::vector<Trajectory> flight_log_trajectories(const std::vector<FlightSample>& samples) {
  if (samples.empty()) throw Error("flight log: no samples");
  for (const auto& s : samples)
    if (s.uav < 0) throw Error("flight log: negative UAV id " + std::to_string(s.uav));
  std::vector<std::vector<FlightSample>> per_uav = gs::trajectories(samples);
  std::vector<Trajectory> out(per_uav.size());
  for (size_t i = 0; i < per_uav.size(); ++i) {
    auto& rows = per_uav[i];
    if (rows.empty())
      throw Error("flight log: UAV " + std::to_string(i) + " has no samples (ids must run from 0 to " +
                  std::to_string(per_uav.size() - 1) + ")");
    std::stable_sort(rows.begin(), rows.end(), [](const FlightSample& a, const FlightSample& b) { return a.t < b.t; });
    for (const auto& s : rows) {
      TrajectoryPoint p{s.t, s.position.x, s.position.y};
      if (!out[i].empty() && out[i].back().t == p.t) {
        if (out[i].back().x == p.x && out[i].back().y == p.y) continue;  // a repeated row
        throw Error("flight log: UAV " + std::to_string(i) + " is at two places at t=" + shortest(p.t) + " s");
      }
      out[i].push_back(p);
    }
  }
  return out;
}

VerifyReport verify_flight_log(const Terrain25D& terrain, const Mission& mission,
                               const std::vector<FlightSample>& samples, const VerifyOptions& options) {
  VerifyReport r = verify_trajectories(terrain, mission, flight_log_trajectories(samples), options);
  r.source = "flight-log";
  return r;
}

std::vector<Trajectory> plan_trajectories(const Plan& plan) {
  const size_t n = plan.uavs.size();
  if (n == 0) throw Error("plan: no UAVs");
  const size_t steps = plan.uavs.front().waypoints.size();
  if (steps == 0) throw Error("plan: no steps");
  for (size_t i = 0; i < n; ++i) {
    const UavPlan& u = plan.uavs[i];
    if (u.waypoints.size() != steps || u.planned_arrival.size() != steps ||
        (!u.phase.empty() && u.phase.size() != steps))
      throw Error("plan: UAV " + std::to_string(i) +
                  ": waypoints, planned arrivals and phases must have one entry per step");
    for (int p : u.phase)
      if (p < kFreePhase || p > static_cast<int>(n)) throw Error("plan: UAV " + std::to_string(i) + ": bad phase");
    for (double a : u.planned_arrival)
      if (!std::isfinite(a) || a < 0) throw Error("plan: UAV " + std::to_string(i) + ": bad planned arrival");
  }
  if (!plan.launch.empty() && plan.launch.size() != n)
    throw Error("plan: " + std::to_string(plan.launch.size()) + " launch positions for " + std::to_string(n) + " UAVs");

  std::vector<Trajectory> out(n);
  auto visit = [&](size_t i, double t, const Point3& p, size_t step) {
    Trajectory& tr = out[i];
    if (!tr.empty() && t <= tr.back().t) {
      if (tr.back().x == p.x && tr.back().y == p.y) return;  // still there
      throw Error("plan: UAV " + std::to_string(i) + ", step " + std::to_string(step) +
                  ": must move to its waypoint in no time (planned arrival " + shortest(t) +
                  " s, step starts at " + shortest(tr.back().t) + " s)");
    }
    tr.push_back({t, p.x, p.y});
  };
  double start = 0;  // T(k-1): when the last UAV reached its previous waypoint
  for (size_t i = 0; i < n; ++i) visit(i, 0, plan.launch.empty() ? plan.uavs[i].waypoints[0] : plan.launch[i], 0);
  auto phase_of = [&](size_t i, size_t k) { return plan.uavs[i].phase.empty() ? 0 : plan.uavs[i].phase[k]; };
  auto free = [&](size_t i, size_t k) { return phase_of(i, k) == kFreePhase; };
  for (size_t k = 0; k < steps; ++k) {
    int phases = 0;
    for (size_t i = 0; i < n; ++i) phases = std::max(phases, phase_of(i, k) + 1);
    // A free flight (core/formats.h) leaves as its first step starts; the step after its last
    // starts once it has arrived.
    for (size_t i = 0; i < n; ++i) {
      const UavPlan& u = plan.uavs[i];
      if (k > 0 && free(i, k - 1) && !free(i, k)) start = std::max(start, u.planned_arrival[k - 1]);
    }
    for (size_t i = 0; i < n; ++i) {
      if (!free(i, k)) continue;
      const UavPlan& u = plan.uavs[i];
      if (k == 0 || !free(i, k - 1))
        visit(i, start, k == 0 ? (plan.launch.empty() ? u.waypoints[0] : plan.launch[i]) : u.waypoints[k - 1], k);
      visit(i, std::max(u.planned_arrival[k], start), u.waypoints[k], k);
    }
    // Phase p leaves once every UAV of a lower phase has arrived.
    double departure = start, end = start;
    for (int p = 0; p < phases; ++p) {
      double phase_end = departure;
      for (size_t i = 0; i < n; ++i) {
        if (phase_of(i, k) != p) continue;
        const UavPlan& u = plan.uavs[i];
        const Point3& from = k == 0 ? (plan.launch.empty() ? u.waypoints[0] : plan.launch[i]) : u.waypoints[k - 1];
        visit(i, departure, from, k);
        const double arrive = std::max(u.planned_arrival[k], departure);
        visit(i, arrive, u.waypoints[k], k);
        phase_end = std::max(phase_end, arrive);
      }
      departure = phase_end;
      end = std::max(end, phase_end);
    }
    start = end;
  }
  for (size_t i = 0; i < n; ++i) visit(i, start, plan.uavs[i].waypoints.back(), steps - 1);
  return out;
}

VerifyReport verify_plan(const Terrain25D& terrain, const Mission& mission, const Plan& plan,
                         const VerifyOptions& options) {
  VerifyReport r = verify_trajectories(terrain, mission, plan_trajectories(plan), options);
  r.source = "plan";
  return r;
}

std::string failure_summary(const VerifyReport& r) {
  if (r.guarantee) return "guarantee held";
  char buf[512];
  std::string s = "guarantee violated: " + std::to_string(r.contaminated_cells) + " cells contaminated at the end";
  const Recontamination* lasting = r.lasting_recontamination ? &*r.lasting_recontamination : nullptr;
  if (r.first_recontamination) {
    const Recontamination& f = *r.first_recontamination;
    std::snprintf(buf, sizeof buf, "; first recontamination at t=%.1f s, cell (%d, %d), %s%s", f.t, f.cell.col,
                  f.cell.row, f.cause.c_str(), lasting && lasting->sample == f.sample ? " (and it stayed)" : "");
    s += buf;
    if (lasting && lasting->sample != f.sample) {
      std::snprintf(buf, sizeof buf, "; the contamination that stayed entered at t=%.1f s, cell (%d, %d), %s",
                    lasting->t, lasting->cell.col, lasting->cell.row, lasting->cause.c_str());
      s += buf;
    }
  } else if (!r.regions.empty()) {
    const ContaminatedRegion& g = r.regions.front();
    std::snprintf(buf, sizeof buf,
                  "; never recontaminated: those cells were never covered (largest region %zu cells around cell "
                  "(%d, %d))",
                  g.cells, g.cell.col, g.cell.row);
    s += buf;
  }
  return s;
}

}  // namespace gs::verify

#include "sweep/sweep.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "sweep/choice_set.h"
#include "sweep/costs.h"
#include "sweep/evaluate.h"
#include "sweep/exact.h"
#include "sweep/geodesic.h"
#include "sweep/motion.h"

namespace gs::sweep {
namespace {

// World coordinates are ~6e5 m; predicates stay exact on the shifted copy because subtracting a
// nearby integer is exact (Sterbenz), and the constructions lose far less precision near 0.
Point2 frame_origin(const std::vector<Point2>& v) {
  double x = v[0].x(), y = v[0].y();
  for (const auto& p : v) {
    x = std::min(x, p.x());
    y = std::min(y, p.y());
  }
  return Point2(std::floor(x), std::floor(y));
}

// Costs accumulate in doubles; only the team size is an integer, and a sum such as
// 10.000000000000002 is a rounding artefact of 10, not a need for an 11th UAV.
int team_size(double cost) { return static_cast<int>(std::ceil(cost - 1e-9)); }

}  // namespace

SweepPlan plan_sweep(const BridgedPolygon& polygon, const SweepOptions& options) {
  check_polygon(polygon);
  if (!(options.sensor_range > 0)) throw Error("sensor range must be positive");
  if (!(options.delta > 0)) throw Error("line step delta must be positive");
  if (options.schedule != "sequential" && options.schedule != "parallel")
    throw Error("unknown schedule '" + options.schedule + "' (sequential or parallel)");
  if (!(options.parallel_budget >= 0) || !std::isfinite(options.parallel_budget))
    throw Error("parallel budget must be a finite number of UAVs, 0 or more");
  if (options.method != "choice-set" && options.method != "exact" && options.method != "given")
    throw Error("unknown sweep method '" + options.method + "' (choice-set, exact or given)");
  const Point2 origin = frame_origin(polygon.vertices);
  std::vector<Point2> local;
  local.reserve(polygon.size());
  for (const auto& p : polygon.vertices) local.emplace_back(p.x() - origin.x(), p.y() - origin.y());
  Geodesic geo(std::move(local));
  CostModel costs(geo, options.sensor_range);
  auto bridges = find_bridges(geo, polygon.artificial, options.sensor_range);

  // On Freiburg the choice sets take three quarters of the time, the lines' motion the rest.
  const double search_share = options.motion ? 0.75 : 1.0;
  const ProgressSink search_progress = progress_part(options.progress, 0, search_share);
  SweepPlan plan;
  plan.method = options.method;
  if (options.method == "exact") {
    if (polygon.size() > options.exact_max_edges)
      throw Error("exact method handles at most " + std::to_string(options.exact_max_edges) +
                  " edges, polygon has " + std::to_string(polygon.size()) + "; use --method choice-set");
    OrderResult r = solve_exact(costs, options.exact_max_edges, search_progress);
    plan.root = r.root;
    plan.order = r.order;
  } else if (options.method == "choice-set") {
    ChoiceSetResult r = solve_choice_sets(costs, search_progress);
    plan.root = r.best.root;
    plan.order = r.best.order;
    plan.profile_stats = r.stats;
  } else {
    check_order(geo.size(), options.given_root, options.given_order);
    plan.root = options.given_root;
    plan.order = options.given_order;
  }
  // Whatever produced the order, the reported figures come from the evaluator.
  Evaluation ev = evaluate(costs, bridges, plan.root, plan.order);
  plan.events = ev.events;
  for (auto& e : plan.events) e.split_point = Point2(e.split_point.x() + origin.x(), e.split_point.y() + origin.y());
  plan.cost_2d = ev.cost_2d;
  plan.cost_adapted = ev.cost_adapted;
  plan.team_estimate_2d = team_size(ev.cost_2d);
  plan.team_estimate_adapted = team_size(ev.cost_adapted);
  plan.schedule = options.schedule;
  MotionSchedule schedule;
  if (options.schedule == "parallel") {
    schedule.parallel = true;
    schedule.budget = options.parallel_budget > 0 ? options.parallel_budget : ev.cost_adapted;
    plan.schedule_budget = schedule.budget;
  }
  if (options.motion) {
    plan.steps = sweep_motion(costs, bridges, plan.root, ev.events, options.delta, schedule,
                              progress_part(options.progress, search_share, 1), &plan.jumps);
    for (const auto& step : plan.steps) {
      double c = 0;
      for (const auto& line : step.lines) c += line.cost;
      plan.peak_line_cost = std::max(plan.peak_line_cost, c);
    }
    for (auto& step : plan.steps)
      for (auto& line : step.lines)
        for (auto& p : line.points) p = Point2(p.x() + origin.x(), p.y() + origin.y());
  }
  report_progress(options.progress, 1, 1);
  return plan;
}

}  // namespace gs::sweep

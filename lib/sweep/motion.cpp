#include "sweep/motion.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <string>

#include "core/error.h"
#include "core/number.h"
#include "sweep/hausdorff.h"

namespace gs::sweep {
namespace {

// What a user can change when the geodesics of the bridged polygon are inconsistent somewhere
// (an internal failure: it names the parameter, as every failure must).
constexpr const char* kSimplifyHint =
    "; a larger epsilon or min_hole_area simplifies the polygon there (gs-simplify), which usually avoids it";

Polyline reversed(Polyline l) {
  std::reverse(l.begin(), l.end());
  return l;
}

// `first` followed by `second` walked backwards (both end at the same point).
Polyline join(Polyline first, const Polyline& second_reversed) {
  for (auto it = second_reversed.rbegin(); it != second_reversed.rend(); ++it)
    if (first.empty() || *it != first.back()) first.push_back(*it);
  return first;
}

// The point at arc length s along l.
Point2 along(const Polyline& l, double s) {
  for (size_t i = 0; i + 1 < l.size(); ++i) {
    const double len = distance_between(l[i], l[i + 1]);
    if (s <= len) return lerp(l[i], l[i + 1], len > 0 ? s / len : 0);
    s -= len;
  }
  return l.back();
}

// A continuous family of configurations (the lines that move in one phase, always the same
// number, the i-th line of one configuration following the i-th of the next).
using Family = std::function<std::vector<Polyline>(double)>;

double step_distance(const std::vector<Polyline>& a, const std::vector<Polyline>& b, double tolerance) {
  double worst = 0;
  for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, hausdorff_bound(a[i], b[i], tolerance).upper);
  return worst;
}

// Corresponding points of two polylines: each at the same fraction of its own length, at every
// vertex of either. Between two of them both polylines are straight, so a pointwise blend of the
// two is determined by these pairs, and so is the largest distance between corresponding points.
std::vector<std::pair<Point2, Point2>> correspondence(const Polyline& a, const Polyline& b) {
  auto fractions = [](const Polyline& l) {
    std::vector<double> f{0.0};
    const double total = polyline_length(l);
    double s = 0;
    for (size_t i = 0; i + 1 < l.size(); ++i) {
      s += distance_between(l[i], l[i + 1]);
      if (total > 0) f.push_back(s / total);
    }
    return f;
  };
  std::vector<double> all = fractions(a), fb = fractions(b);
  all.insert(all.end(), fb.begin(), fb.end());
  all.push_back(1.0);
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  const double la = polyline_length(a), lb = polyline_length(b);
  std::vector<std::pair<Point2, Point2>> pairs;
  for (double f : all) pairs.emplace_back(along(a, f * la), along(b, f * lb));
  return pairs;
}

// Carries the lines across a discontinuity of their family: k steps of the pointwise blend
// (1 − s) from + s to over the correspondence above, s = 1/k … 1. Corresponding points move by
// at most D/k per step (D their largest distance), which bounds the Hausdorff distance between
// consecutive configurations, so k = ⌈D / target⌉ steps keep every step within the line step.
// The blend has the same ends as the two configurations when they share them; in between it may
// cross what the polygon excludes (a hole, a wall), which blocks contamination as the line would.
std::vector<std::vector<Polyline>> blend_across(const std::vector<Polyline>& from, const std::vector<Polyline>& to,
                                                double target) {
  std::vector<std::vector<std::pair<Point2, Point2>>> pairs;
  double widest = 0;
  for (size_t i = 0; i < from.size(); ++i) {
    pairs.push_back(correspondence(from[i], to[i]));
    for (const auto& [p, q] : pairs.back()) widest = std::max(widest, distance_between(p, q));
  }
  const int k = std::max(1, static_cast<int>(std::ceil(widest / target)));
  std::vector<std::vector<Polyline>> out;
  for (int j = 1; j < k; ++j) {
    const double s = static_cast<double>(j) / k;
    std::vector<Polyline> lines;
    for (const auto& line_pairs : pairs) {
      Polyline l;
      for (const auto& [p, q] : line_pairs) {
        const Point2 x = lerp(p, q, s);
        if (l.empty() || x != l.back()) l.push_back(x);
      }
      lines.push_back(std::move(l));
    }
    out.push_back(std::move(lines));
  }
  out.push_back(to);
  return out;
}

// Samples the family at 0 = t_0 < t_1 < … < t_m = 1 so that the *certified* Hausdorff distance
// between corresponding lines of neighbours is at most delta (which bounds the distance between
// whole configurations: lines that do not move are shared). The step length adapts to the
// distance actually measured, so a line that moves by D metres takes about D / (0.75 delta)
// steps. Where the family is not continuous the step shrinks below 1e-12 without the distance
// falling: the lines are then blended across the jump (blend_across) and the jump recorded in
// `jumps`, instead of emitting it.
std::vector<std::vector<Polyline>> discretise(const Family& family, double delta, const MotionJump& place,
                                              std::vector<MotionJump>& jumps) {
  std::vector<std::vector<Polyline>> out{family(0)};
  const double tolerance = 0.02 * delta, target = 0.75 * delta;
  double t = 0, dt = 1;
  while (t < 1) {
    const double next = std::min(1.0, t + dt);
    std::vector<Polyline> lines = family(next);
    const double h = step_distance(out.back(), lines, tolerance);
    if (h > delta) {
      if (next - t >= 1e-12) {
        dt = (next - t) * std::clamp(target / h, 0.05, 0.5);
        continue;
      }
      auto across = blend_across(out.back(), lines, target);
      // The blend's bound is exact for corresponding points; check the certified distance too.
      for (size_t k = 0; k < across.size(); ++k)
        if (step_distance(k == 0 ? out.back() : across[k - 1], across[k], tolerance) > delta)
          throw Error("sweep motion: split " + std::to_string(place.split) + " (edge " + std::to_string(place.edge) +
                      "): the lines jump by " + shortest(h) + " m at t = " + shortest(t) +
                      " and a blend across the jump does not keep line_step " + shortest(delta) +
                      " m; give a larger epsilon to simplify the polygon there");
      jumps.push_back({place.split, place.edge, h, static_cast<int>(across.size())});
      for (auto& c : across) out.push_back(std::move(c));
      t = next;
      dt = 1e-6;
      continue;
    }
    out.push_back(std::move(lines));
    const double taken = next - t;
    t = next;
    dt = taken * (h > 0 ? std::clamp(target / h, 0.5, 4.0) : 4.0);
  }
  return out;
}

}  // namespace

double polyline_length(const Polyline& l) {
  double s = 0;
  for (size_t i = 0; i + 1 < l.size(); ++i) s += distance_between(l[i], l[i + 1]);
  return s;
}

namespace {
double snap_to_corner(double t) {
  constexpr double kCornerTolerance = 1e-5;  // of the edge's length
  return t < kCornerTolerance ? 0.0 : t > 1 - kCornerTolerance ? 1.0 : t;
}
}  // namespace

namespace {

double line_cost(const CostModel& costs, const Polyline& l) { return costs.cost_of_length(polyline_length(l)); }

// One split event's motion, which does not depend on the schedule: it starts from the line of its
// gap (the line the event that made the gap left there) and its configurations are the same
// whether the event runs alone or beside others.
struct EventMotion {
  int gap = 0;         // key of the gap's waiting line: the gap's first edge a
  int parent = -1;     // event whose completion left that line (-1: the root's)
  int edge = 0;        // e_o
  double start_cost = 0;
  double peak_extra = 0;  // max over its configurations of their cost, minus start_cost
  std::vector<std::vector<Polyline>> configurations;  // emitted ones, in order
  std::vector<std::pair<int, Polyline>> result;       // waiting lines it leaves (gap key, line)
};

// Lays the events' configurations out as steps. An event may start once the event that left its
// gap's line has ended; sequentially it waits for every event before it instead. A step shows
// the waiting lines of the gaps no event is working on, one configuration of every running event
// (all advance together, one configuration per step), and the bridges that are open before or
// after one of the running events (evaluate.h's rule, taken over the running events: a door that
// opens while several events run opens after one of them alone, see docs/sweep.md).
std::vector<SweepStep> schedule_motion(const std::vector<EventMotion>& motions, const std::vector<BridgeGuard>& bridges,
                                       const Polyline& root_line, int root, const CostModel& costs,
                                       const MotionSchedule& schedule) {
  const Geodesic& geo = costs.geodesic();
  std::vector<SweepStep> steps;
  SweepStep first;
  first.event = -1;
  first.lines.push_back({root_line, 0.0});
  steps.push_back(std::move(first));
  std::map<int, Polyline> waiting;
  std::vector<char> reached(geo.size(), 0);
  reached[root] = 1;
  enum : char { kPending, kRunning, kDone };
  const size_t n = motions.size();
  std::vector<char> state(n, kPending);
  std::vector<size_t> position(n, 0);
  std::vector<int> running;  // ascending
  auto open_guards = [&](const std::vector<int>& events) {
    std::vector<SweepLine> open;
    for (const auto& g : bridges) {
      bool is_open = bridge_open(g, reached);
      for (int e : events) is_open = is_open || bridge_open_during(g, reached, motions[e].edge);
      if (is_open) open.push_back({{geo.vertex(g.side_a), geo.vertex(g.side_a + 1)}, g.cost, true});
    }
    return open;
  };
  // The most cost the steps can reach while `events` run: each at its own peak.
  auto bound = [&](const std::vector<int>& events) {
    double c = 0;
    for (const auto& [gap, l] : waiting) {
      bool taken = false;
      for (int e : events) taken = taken || (motions[e].gap == gap && state[e] == kPending);
      if (!taken) c += line_cost(costs, l);
    }
    for (int e : events) c += motions[e].start_cost + motions[e].peak_extra;
    for (const auto& g : open_guards(events)) c += g.cost;
    return c;
  };
  auto complete = [&](int e) {
    state[e] = kDone;
    for (const auto& [gap, line] : motions[e].result) waiting[gap] = line;
    reached[motions[e].edge] = 1;
  };
  for (;;) {
    for (bool started = true; started;) {
      started = false;
      for (size_t e = 0; e < n && !(started && !schedule.parallel); ++e) {
        const int parent = motions[e].parent;
        if (state[e] != kPending || (parent >= 0 && state[parent] != kDone)) continue;
        if (!running.empty()) {
          if (!schedule.parallel) break;
          std::vector<int> with = running;
          with.push_back(static_cast<int>(e));
          if (bound(with) > schedule.budget * (1 + 1e-12)) continue;
        }
        started = true;
        waiting.erase(motions[e].gap);
        if (motions[e].configurations.empty()) {
          complete(static_cast<int>(e));
        } else {
          state[e] = kRunning;
          running.insert(std::upper_bound(running.begin(), running.end(), static_cast<int>(e)), static_cast<int>(e));
        }
      }
    }
    if (running.empty()) break;
    SweepStep s;
    s.event = running.front();
    s.concurrent.assign(running.begin() + 1, running.end());
    for (const auto& [gap, l] : waiting) s.lines.push_back({l, line_cost(costs, l)});
    for (int e : running)
      for (const auto& l : motions[e].configurations[position[e]]) s.lines.push_back({l, line_cost(costs, l)});
    const auto guards = open_guards(running);
    s.lines.insert(s.lines.end(), guards.begin(), guards.end());
    steps.push_back(std::move(s));
    std::vector<int> still;
    for (int e : running)
      if (++position[e] == motions[e].configurations.size())
        complete(e);
      else
        still.push_back(e);
    running = std::move(still);
  }
  if (std::count(state.begin(), state.end(), kDone) != static_cast<long>(n))
    throw Error("sweep motion: an event waits for an event that never ends (internal)");
  SweepStep last;
  for (const auto& [gap, l] : waiting) last.lines.push_back({l, line_cost(costs, l)});
  steps.push_back(std::move(last));
  return steps;
}

}  // namespace

std::vector<SweepStep> sweep_motion(const CostModel& costs, const std::vector<BridgeGuard>& bridges, int root,
                                    const std::vector<SplitEvent>& events, double delta, const MotionSchedule& schedule,
                                    const ProgressSink& progress, std::vector<MotionJump>* jumps) {
  std::vector<MotionJump> unrecorded;
  std::vector<MotionJump>& jumped = jumps ? *jumps : unrecorded;
  const Geodesic& geo = costs.geodesic();
  // Waiting lines, one per gap that has a line, keyed by the gap's first edge, and the event that
  // left each one.
  std::map<int, Polyline> waiting;
  std::map<int, int> left_by;
  std::vector<EventMotion> motions(events.size());
  Polyline root_line;
  auto path = [&](int from, const Site& s, const char* what) {
    Polyline l = geo.path_to(from, s);
    if (l.empty())
      throw Error(std::string("sweep motion: no path from edge ") + std::to_string(from) + " to " + what + kSimplifyHint);
    return l;
  };
  for (size_t ei = 0; ei < events.size(); ++ei) {
    report_progress(progress, ei, events.size());
    const SplitEvent& e = events[ei];
    const int a = e.left, b = e.right, o = e.edge;
    EventMotion& m = motions[ei];
    m.gap = a;
    m.edge = o;
    // A phase in which nothing moves (p already on the old line, halves already shortest) adds no
    // configuration.
    auto keep = [&m](const std::vector<std::vector<Polyline>>& configurations) {
      if (configurations.size() == 2 && configurations[0] == configurations[1]) return;
      m.configurations.insert(m.configurations.end(), configurations.begin() + 1, configurations.end());
    };
    const std::string where = "split " + std::to_string(ei) + " (edge " + std::to_string(o) + ")";
    const MotionJump place{static_cast<int>(ei), o, 0.0, 0};
    // A split point within rounding of a corner of e_o is that corner: as a point of the edge it
    // would only be checked against the edge's half-plane, and next to a bridged corner the other
    // face's wedge lies inside that half-plane (Freiburg, split 112: 3 µm from the corner, the
    // line left through the hole's other side).
    const double tp = snap_to_corner(geo.foot(o, e.split_point));
    const Site ps = geo.edge_site(o, tp);
    Polyline start;
    if (ei == 0) {
      // L(1): the root's zero-length line, where the geodesic to the split point leaves e_root.
      start = {path(root, ps, "the first split point").front()};
      root_line = start;
      waiting.clear();
    } else {
      start = waiting.at(a);
      m.parent = left_by.at(a);
      waiting.erase(a);
    }
    m.start_cost = line_cost(costs, start);
    // Push: q runs along a track from a point q0 of the old line to p. Any geodesic from a point
    // of a geodesic line meets that line only at its start (geodesics are unique), so the track
    // stays on the contaminated side. q0 is the nearest inner point of the line that sees p (a
    // straight track), else the line's middle with the geodesic to p; a one-point line is q0.
    Polyline track;
    {
      Point2 best = start.front();
      double bd = kInfinity;
      const int samples = 32;
      for (size_t i = 0; i + 1 < start.size(); ++i) {
        const Point2 &u = start[i], &w = start[i + 1];
        for (int k = i == 0 ? 1 : 0; k <= (i + 2 == start.size() ? samples - 1 : samples); ++k) {
          const Point2 q = lerp(u, w, static_cast<double>(k) / samples);
          const double d = distance_between(q, ps.p);
          if (d < bd && geo.visible(geo.locate(q), ps)) {
            bd = d;
            best = q;
          }
        }
      }
      if (bd < kInfinity) {
        track = {best, ps.p};
      } else {
        const Point2 q0 = start.size() == 1 ? start[0] : along(start, 0.5 * polyline_length(start));
        track = geo.path_between_points(geo.locate(q0), ps);
        if (track.empty()) throw Error("sweep motion: " + where + ": the split point is not reachable" + kSimplifyHint);
      }
    }
    const double track_len = polyline_length(track);
    const bool doubled = a == b;  // the root's line runs out along the geodesic and back
    auto through = [&](const Site& q) {
      Polyline la = path(a, q, "a point of the moving line");
      return join(la, doubled ? la : path(b, q, "a point of the moving line"));
    };
    // (With p on the old line the track is a point; the family then only checks that the line
    // through p is the old line.)
    Family pushing = [&](double t) -> std::vector<Polyline> {
      if (t <= 0) return {start};
      if (t >= 1 || track_len == 0) return {through(ps)};
      return {through(geo.locate(along(track, t * track_len)))};
    };
    keep(discretise(pushing, delta, place, jumped));
    // Relax: the two halves slide their ends along e_o from p to where shortest(e_a, e_o) and
    // shortest(e_o, e_b) touch it. A half whose gap is empty (e_a next to e_o) shrinks into the
    // shared corner and is then dropped: a zero-length line guards nothing.
    auto target = [&](int from) { return snap_to_corner(geo.foot(o, geo.path_between(from, o).back())); };
    const double ta = target(a), tb = target(b);
    Family relaxing = [&](double t) -> std::vector<Polyline> {
      const double sa = t >= 1 ? ta : tp + t * (ta - tp), sb = t >= 1 ? tb : tp + t * (tb - tp);
      return {path(a, geo.edge_site(o, sa), "the split edge"), reversed(path(b, geo.edge_site(o, sb), "the split edge"))};
    };
    auto relax = discretise(relaxing, delta, place, jumped);
    keep(relax);
    const bool left_gap = geo.wrap(a + 1) != o, right_gap = geo.wrap(o + 1) != b;
    const Polyline &la = relax.back()[0], &lb = relax.back()[1];
    for (const auto* l : {&la, &lb})
      if ((l == &la ? !left_gap : !right_gap) && polyline_length(*l) > 1e-9 * (1 + polyline_length(start)))
        throw Error("sweep motion: " + where + ": a line of an empty gap does not vanish" + kSimplifyHint);
    if (left_gap) m.result.emplace_back(a, la);
    if (right_gap) m.result.emplace_back(o, lb);
    for (const auto& [gap, line] : m.result) {
      waiting[gap] = line;
      left_by[gap] = static_cast<int>(ei);
    }
    for (const auto& configuration : m.configurations) {
      double c = 0;
      for (const auto& l : configuration) c += line_cost(costs, l);
      m.peak_extra = std::max(m.peak_extra, c - m.start_cost);
    }
  }
  return schedule_motion(motions, bridges, root_line, root, costs, schedule);
}

}  // namespace gs::sweep

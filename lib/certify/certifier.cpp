// The incremental engine of the certificate (certificate.h) and the whole-plan check.
#include <algorithm>
#include <cmath>

#include "certify/certificate.h"
#include "certify/internal.h"
#include "core/number.h"
#include "core/error.h"

namespace gs::certify {
namespace engine {

// Contamination bounded through waves of guaranteed cover (see the header): the cover counts, the
// contaminated cells of one state, and the flood that keeps the state closed, i.e. every uncovered
// cell of E next to a contaminated one is contaminated.
class BoundState {
 public:
  BoundState(const Grid<uint8_t>& reachable) : reachable_(reachable), cover_(reachable.cols, reachable.rows, 0) {}

  const Grid<uint16_t>& cover() const { return cover_; }
  bool covered(uint32_t i) const { return cover_.data[i] > 0; }

  void add(const std::vector<uint32_t>& cells) {
    for (uint32_t i : cells) ++cover_.data[i];
  }
  // Lowers the count of `cells`, noting those that reach zero in `lost` (they may be covered
  // again before the next flood: flood() looks again).
  void remove(const std::vector<uint32_t>& cells, std::vector<uint32_t>& lost) {
    for (uint32_t i : cells)
      if (--cover_.data[i] == 0) lost.push_back(i);
  }
  // Every covered cell is clear.
  static void clear_covered(Grid<uint8_t>& contaminated, const std::vector<uint32_t>& cells) {
    for (uint32_t i : cells) contaminated.data[i] = 0;
  }
  // Contamination flows from `contaminated` into every uncovered cell of E connected to it through
  // uncovered cells of E. Before the call the state was closed except at `lost`, the cells that
  // have just lost their cover, so the flood starts there. Calls reached(i, from) for each new
  // cell, `from` being the contaminated neighbour it was reached from.
  static constexpr uint32_t kSeed = UINT32_MAX;
  template <class F>
  void flood(Grid<uint8_t>& contaminated, const std::vector<uint32_t>& lost, F&& reached) {
    const int cols = reachable_.cols, rows = reachable_.rows;
    auto open = [&](uint32_t i) { return reachable_.data[i] && cover_.data[i] == 0 && !contaminated.data[i]; };
    stack_.clear();
    for (uint32_t i : lost) {
      uint32_t source = kSeed;
      if (!open(i) || !detail::any_neighbour(i, cols, rows, [&](uint32_t j) {
            source = j;
            return contaminated.data[j] != 0;
          }))
        continue;
      contaminated.data[i] = 1;
      reached(i, source);
      stack_.push_back(i);
    }
    while (!stack_.empty()) {
      const uint32_t i = stack_.back();
      stack_.pop_back();
      detail::any_neighbour(i, cols, rows, [&](uint32_t j) {
        if (open(j)) {
          contaminated.data[j] = 1;
          reached(j, i);
          stack_.push_back(j);
        }
        return false;
      });
    }
  }

 private:
  const Grid<uint8_t>& reachable_;
  Grid<uint16_t> cover_;
  std::vector<uint32_t> stack_;
};

}  // namespace engine

using detail::point_segment_distance;
using engine::BoundState;

namespace {

Point2 horizontal(const Point3& p) { return {p.x, p.y}; }

}  // namespace

struct Certifier::State {
  const visibility::DetectionSets& sets;
  CertifyOptions options;
  const Terrain25D& terrain;
  int cols, rows;
  double longest_useful;
  BoundState cover;
  Grid<uint8_t> ideal, bound;
  Grid<int32_t> reached_check;
  Grid<uint8_t> reached_wave;
  Grid<uint32_t> reached_order;  // valid where reached_check is this check's id
  Grid<uint32_t> reached_from;   // the contaminated cell it was reached from; likewise
  int32_t checks = 0;
  int waves = 0;
  std::vector<Point2> where;
  // rest[i]: what UAV i guarantees hovering at where[i]; it is in the cover only while present[i]
  // (a free UAV, phase kFreePhase, is absent: the certificate counts nothing it sees).
  std::vector<std::vector<uint32_t>> rest;
  std::vector<char> present;
  // The footprints of the transition last checked: to `prepared_for`, present as `present_after`.
  std::vector<Point2> prepared_for;
  std::vector<char> prepared_presence, present_after;
  std::vector<size_t> changed;  // UAVs that move or whose presence changes
  std::vector<std::vector<uint32_t>> along, rest_after;
  std::vector<uint32_t> lost;

  State(const visibility::DetectionSets& s, const CertifyOptions& o)
      : sets(s),
        options(o),
        terrain(s.terrain()),
        cols(terrain.height.cols),
        rows(terrain.height.rows),
        longest_useful(2 * (s.sensor().sensor_range + o.tolerance)),
        cover(terrain.reachable),
        reached_check(cols, rows, -1),
        reached_wave(cols, rows, 0),
        reached_order(cols, rows, 0),
        reached_from(cols, rows, BoundState::kSeed) {}

  std::vector<uint32_t> rest_at(const Point2& p) const {
    return seen_from_all(sets, tube_cells(terrain.geo, cols, rows, p, p, options.tolerance));
  }

  bool moves(size_t i) const { return prepared_for[i] != where[i]; }

  void prepare(const std::vector<Point2>& targets, const std::vector<int>& phases) {
    if (targets.size() != where.size())
      throw Error("certify", std::to_string(targets.size()) + " waypoints for " + std::to_string(where.size()) + " UAVs");
    if (phases.size() != where.size()) throw Error("certify", "one departure phase per UAV is needed");
    std::vector<char> presence(where.size());
    for (size_t i = 0; i < where.size(); ++i) presence[i] = phases[i] != kFreePhase;
    if (targets == prepared_for && presence == prepared_presence) return;
    for (size_t i = 0; i < targets.size(); ++i)
      if (!terrain.height.inside(terrain.geo.cell_of(targets[i])))
        throw Error("certify", "UAV " + std::to_string(i) + ": waypoint (" + shortest(targets[i].x()) + ", " +
                                   shortest(targets[i].y()) + ") is off the map");
    changed.clear();
    for (size_t i = 0; i < where.size(); ++i)
      if (targets[i] != where[i] || presence[i] != present[i]) changed.push_back(i);
    along.resize(where.size());
    rest_after.resize(where.size());
    parallel_for(changed.size(), options.threads, [&](size_t k) {
      const size_t i = changed[k];
      rest_after[i] = targets[i] != where[i] ? rest_at(targets[i]) : rest[i];
      along[i].clear();
      if (presence[i] && targets[i] != where[i] &&
          std::hypot(targets[i].x() - where[i].x(), targets[i].y() - where[i].y()) <= longest_useful)
        along[i] = seen_from_all(sets, tube_cells(terrain.geo, cols, rows, where[i], targets[i], options.tolerance));
    });
    prepared_for = targets;
    prepared_presence = presence;
    present_after = std::move(presence);
  }
};

Certifier::Certifier(const visibility::DetectionSets& sets, const std::vector<Point2>& start,
                     const CertifyOptions& options) {
  const Terrain25D& terrain = sets.terrain();
  const Grid<uint8_t>& reachable = terrain.reachable;
  if (reachable.cols != terrain.height.cols || reachable.rows != terrain.height.rows || reachable.size() == 0)
    throw Error("certify", "the terrain has no reachable free space E");
  if (!(options.tolerance >= 0) || !std::isfinite(options.tolerance))
    throw Error("certify", "tolerance must be a non-negative number of metres");
  state_ = std::make_unique<State>(sets, options);
  State& s = *state_;
  for (size_t i = 0; i < start.size(); ++i)
    if (!terrain.height.inside(terrain.geo.cell_of(start[i])))
      throw Error("certify", "UAV " + std::to_string(i) + ": start (" + shortest(start[i].x()) + ", " +
                                 shortest(start[i].y()) + ") is off the map");
  s.where = start;
  s.present.assign(start.size(), 1);
  s.rest.resize(start.size());
  parallel_for(start.size(), options.threads, [&](size_t i) { s.rest[i] = s.rest_at(start[i]); });
  for (const auto& r : s.rest) s.cover.add(r);
  s.ideal = Grid<uint8_t>(s.cols, s.rows, 0);
  for (size_t i = 0; i < s.ideal.size(); ++i)
    s.ideal.data[i] = reachable.data[i] && !s.cover.covered(static_cast<uint32_t>(i));
}

Certifier::~Certifier() = default;

std::optional<TransitionFailure> Certifier::check(const std::vector<Point2>& targets, const std::vector<int>& phases,
                                                  int step) {
  State& s = *state_;
  s.prepare(targets, phases);
  if (s.changed.empty()) return std::nullopt;
  // Flying in its wave: present before and after, and moving. A UAV that becomes free leaves as
  // the transition starts; one that stops being free hovers at its waypoint from the start (the
  // protocol: the step starts once it has arrived there), and flies from there in its wave.
  auto flies = [&](size_t i) { return s.present_after[i] && s.moves(i); };
  int last_phase = 0;
  for (size_t i : s.changed)
    if (flies(i)) last_phase = std::max(last_phase, phases[i]);
  const int32_t id = ++s.checks;
  s.bound = s.ideal;
  uint32_t order = 0;  // the floods' reach order within this check (reached_order)
  uint8_t wave = 0;
  auto stamp = [&](uint32_t c, uint32_t from) {
    s.reached_check.data[c] = id;
    s.reached_wave.data[c] = wave;
    s.reached_order.data[c] = ++order;
    s.reached_from.data[c] = from;
  };
  s.lost.clear();
  for (size_t i : s.changed) {
    if (s.present[i] && !s.present_after[i]) s.cover.remove(s.rest[i], s.lost);
    if (!s.present[i] && s.present_after[i]) {
      s.cover.add(s.rest[i]);
      BoundState::clear_covered(s.bound, s.rest[i]);
    }
  }
  s.cover.flood(s.bound, s.lost, stamp);
  for (int p = 0; p <= last_phase; ++p) {
    bool any = false;
    // During the wave its UAVs guarantee only what they see from everywhere along their tubes.
    s.lost.clear();
    for (size_t i : s.changed)
      if (flies(i) && phases[i] == p) {
        any = true;
        s.cover.remove(s.rest[i], s.lost);
        s.cover.add(s.along[i]);
      }
    if (!any) continue;
    ++s.waves;
    wave = static_cast<uint8_t>(std::min(p, 255));
    s.cover.flood(s.bound, s.lost, stamp);
    // At its end they hover at their new waypoints.
    s.lost.clear();
    for (size_t i : s.changed)
      if (flies(i) && phases[i] == p) {
        s.cover.remove(s.along[i], s.lost);
        s.cover.add(s.rest_after[i]);
        BoundState::clear_covered(s.bound, s.rest_after[i]);
      }
    s.cover.flood(s.bound, s.lost, stamp);
  }
  // The ideal state after the jump, compared on a copy; then the cover is put back as it was.
  Grid<uint8_t> jumped = s.ideal;
  s.lost.clear();
  for (size_t i : s.changed) {
    if (s.present[i])
      for (uint32_t c : s.rest[i])
        if (!s.cover.covered(c)) s.lost.push_back(c);
    if (s.present_after[i]) BoundState::clear_covered(jumped, s.rest_after[i]);
  }
  s.cover.flood(jumped, s.lost, [](uint32_t, uint32_t) {});
  std::vector<uint32_t> ignored;
  for (size_t i : s.changed) {
    if (s.present_after[i]) s.cover.remove(s.rest_after[i], ignored);
    if (s.present[i]) s.cover.add(s.rest[i]);
  }
  size_t leaked = 0, first = 0;
  auto allowed = [&](size_t c) { return jumped.data[c] != 0; };  // the next ideal state
  for (size_t c = 0; c < jumped.size(); ++c)
    if (s.bound.data[c] && !allowed(c) && leaked++ == 0) first = c;
  if (leaked == 0) return std::nullopt;
  TransitionFailure f;
  f.step = step;
  f.cells = leaked;
  f.cell = {static_cast<int>(first % s.cols), static_cast<int>(first / s.cols)};
  f.position = s.terrain.geo.cell_centre(f.cell);
  // Every leaked cell was reached during this check (none was in the ideal state: those the jump
  // leaves contaminated are in it, those it clears are covered at the end and cleared in the
  // bound too). The way in: from the first of them the floods reached, back along the cells the
  // floods came from to the first that lost its cover next to the ideal state's contamination.
  size_t entry = first;
  for (size_t c = 0; c < jumped.size(); ++c)
    if (s.bound.data[c] && !allowed(c) && s.reached_check.data[c] == id &&
        s.reached_order.data[c] < s.reached_order.data[entry])
      entry = c;
  size_t door = entry;
  for (uint32_t from = s.reached_from.data[door]; from != BoundState::kSeed && s.reached_check.data[from] == id;
       from = s.reached_from.data[door])
    door = from;
  f.door = {static_cast<int>(door % s.cols), static_cast<int>(door / s.cols)};
  f.door_position = s.terrain.geo.cell_centre(f.door);
  f.wave = s.reached_check.data[first] == id ? s.reached_wave.data[first] : 0;
  std::vector<std::pair<double, int>> near;
  for (size_t i : s.changed)
    if (flies(i) && phases[i] == f.wave)
      near.push_back({point_segment_distance(f.position, s.where[i], targets[i]), static_cast<int>(i)});
  std::sort(near.begin(), near.end());
  for (size_t k = 0; k < near.size() && k < 2; ++k) f.uavs.push_back(near[k].second);
  return f;
}

void Certifier::advance(const std::vector<Point2>& targets, const std::vector<int>& phases) {
  State& s = *state_;
  s.prepare(targets, phases);
  s.lost.clear();
  for (size_t i : s.changed) {
    if (s.present[i]) s.cover.remove(s.rest[i], s.lost);
    if (s.present_after[i]) s.cover.add(s.rest_after[i]);
  }
  for (size_t i : s.changed)
    if (s.present_after[i]) BoundState::clear_covered(s.ideal, s.rest_after[i]);
  s.cover.flood(s.ideal, s.lost, [](uint32_t, uint32_t) {});
  for (size_t i : s.changed) {
    s.rest[i] = std::move(s.rest_after[i]);
    s.where[i] = targets[i];
    s.present[i] = s.present_after[i];
  }
  s.prepared_for.clear();
  s.prepared_presence.clear();
}

namespace {
bool holds(const std::vector<uint32_t>& sorted, Cell c, int cols) {
  return std::binary_search(sorted.begin(), sorted.end(), static_cast<uint32_t>(c.row) * cols + c.col);
}
}  // namespace

bool Certifier::sees_now(size_t uav, Cell cell) const {
  const State& s = *state_;
  return uav < s.rest.size() && s.present[uav] && holds(s.rest[uav], cell, s.cols);
}

bool Certifier::sees_after(size_t uav, Cell cell) const {
  const State& s = *state_;
  if (uav >= s.rest_after.size() || s.prepared_for.empty() || !s.present_after[uav]) return false;
  if (s.prepared_for[uav] == s.where[uav]) return holds(s.rest[uav], cell, s.cols);
  return holds(s.rest_after[uav], cell, s.cols);
}

bool Certifier::present(size_t uav) const { return uav < state_->present.size() && state_->present[uav]; }

void Certifier::relocate(size_t uav, const Point2& to) {
  State& s = *state_;
  if (uav >= s.where.size() || s.present[uav]) throw Error("certify", "only a free UAV may be relocated");
  if (!s.terrain.height.inside(s.terrain.geo.cell_of(to)))
    throw Error("certify", "UAV " + std::to_string(uav) + ": relocated off the map");
  if (to == s.where[uav]) return;
  s.where[uav] = to;
  s.rest[uav] = s.rest_at(to);
  s.prepared_for.clear();
  s.prepared_presence.clear();
}

size_t Certifier::free_cells() const {
  size_t n = 0;
  for (uint8_t v : state_->terrain.reachable.data) n += v != 0;
  return n;
}

size_t Certifier::ideal_cells(std::optional<Cell>* first) const {
  const State& s = *state_;
  size_t n = 0;
  for (size_t c = 0; c < s.ideal.size(); ++c)
    if (s.ideal.data[c] && n++ == 0 && first)
      *first = Cell{static_cast<int>(c % s.cols), static_cast<int>(c / s.cols)};
  return n;
}

int Certifier::waves_checked() const { return state_->waves; }

CertificateReport certify_plan(const visibility::DetectionSets& sets, const Plan& plan, const CertifyOptions& options) {
  const size_t n = plan.uavs.size();
  if (n == 0) throw Error("certify", "the plan has no UAV");
  const size_t steps = plan.uavs.front().waypoints.size();
  for (size_t i = 0; i < n; ++i) {
    const UavPlan& u = plan.uavs[i];
    if (u.waypoints.size() != steps || (!u.phase.empty() && u.phase.size() != steps))
      throw Error("certify", "UAV " + std::to_string(i) + " has " + std::to_string(u.waypoints.size()) +
                                 " waypoints where UAV 0 has " + std::to_string(steps));
  }
  if (!plan.launch.empty() && plan.launch.size() != n)
    throw Error("certify", "the plan has " + std::to_string(plan.launch.size()) + " launch positions for " +
                               std::to_string(n) + " UAVs");
  const bool launched = !plan.launch.empty();
  auto waypoints_of = [&](size_t t) {
    std::vector<Point2> w(n);
    for (size_t i = 0; i < n; ++i) w[i] = horizontal(plan.uavs[i].waypoints[t]);
    return w;
  };
  std::vector<Point2> start(n);
  for (size_t i = 0; i < n; ++i) start[i] = launched ? horizontal(plan.launch[i]) : horizontal(plan.uavs[i].waypoints[0]);
  Certifier certifier(sets, start, options);

  CertificateReport report;
  report.tolerance = options.tolerance;
  report.uavs = static_cast<int>(n);
  report.steps = static_cast<int>(steps);
  report.free_cells = certifier.free_cells();
  std::vector<int> phases(n);
  std::vector<Point2> previous = start;
  std::vector<char> free(n, 0), was_free(n, 0);
  for (size_t t = launched ? 0 : 1; t < steps; ++t) {
    report_progress(options.progress, t, steps);
    std::vector<Point2> targets = waypoints_of(t);
    for (size_t i = 0; i < n; ++i) {
      phases[i] = plan.uavs[i].phase.empty() ? 0 : plan.uavs[i].phase[t];
      free[i] = phases[i] == kFreePhase;
    }
    if (targets == previous && free == was_free) continue;  // nobody moves: nothing to certify
    was_free = free;
    ++report.transitions;
    if (std::optional<TransitionFailure> f = certifier.check(targets, phases, static_cast<int>(t))) {
      ++report.failure_count;
      report.failed_cells += f->cells;
      if (report.failures.size() < options.max_failures) report.failures.push_back(std::move(*f));
    } else {
      ++report.certified;
    }
    certifier.advance(targets, phases);
    previous = std::move(targets);
  }
  report.waves = certifier.waves_checked();
  report.ideal_final_cells = certifier.ideal_cells(&report.ideal_final_cell);
  report.certificate = report.failure_count == 0 && report.ideal_final_cells == 0;
  report_progress(options.progress, steps, steps);
  return report;
}

}  // namespace gs::certify

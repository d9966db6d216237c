#pragma once
// The in-memory form of every file the stages exchange. Each struct mirrors one JSON Schema in
// schemas/<kind>.schema.json; reading and writing live in formats_io.{h,cpp}. Stages take and
// return these structs, so a test can call a stage without touching a file.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry.h"

namespace gs {

// ---- gs-polygon/1 (gs-polygonize) and gs-simple/1 (gs-simplify) -------------------------------

// Free space as an outer ring (counter-clockwise) and holes (clockwise), world metres.
struct PolygonWithHoles {
  Ring outer;
  std::vector<Ring> holes;
};

// A bridge joins a hole to the boundary built so far: from a point of that boundary to a point of
// the hole. In the bridged polygon it appears as two coincident edges of opposite direction.
struct Bridge {
  int hole = 0;  // index into SimplePolygon::kept_holes
  Point2 from, to;
};

// The weakly simple polygon the sweep runs on. Edge i runs from vertices[i] to vertices[i+1]
// (cyclic); artificial[i] marks the edges that are bridges rather than real boundary.
struct BridgedPolygon {
  std::vector<Point2> vertices;
  std::vector<bool> artificial;
  size_t size() const { return vertices.size(); }
};

struct SimplePolygon {
  PolygonWithHoles simplified;  // after Douglas–Peucker, small holes dropped
  std::vector<Bridge> bridges;  // in the order they were made; bridges[k].hole == k
  BridgedPolygon bridged;
};

// ---- gs-sweep/1 (gs-sweep) --------------------------------------------------------------------

// One step of an obstacle sequence: edge `edge` reached between its neighbours `left`, `right`
// (edge indices of the bridged polygon) at `split_point`.
struct SplitEvent {
  int edge = 0;
  int left = 0, right = 0;
  Point2 split_point;
  double step_cost = 0;      // μ: UAV cost while the split happens (2D)
  double blocking_after = 0; // B(S ∪ {o}) after the step (2D)
  double adapted_step_cost = 0;  // μ plus the guards of half-reached bridges
};

struct SweepLine {
  Polyline points;  // world metres
  double cost = 0;  // |l| / (2 s_range)
  // A bridge with one side reached and the other not: not a moving line but a door into
  // contaminated space that must be watched while the split events around it happen.
  bool guard = false;
};

// L(t): the lines present at one time step.
struct SweepStep {
  std::vector<SweepLine> lines;
  int event = -1;  // index of the split event this step belongs to (-1: initial/final)
  // Other split events running in the same step (a parallel schedule, gs-sweep --schedule), ascending,
  // all above `event`; empty in a sequential schedule.
  std::vector<int> concurrent;
};

struct ChoiceSetStats {
  int subset_size = 0;   // k
  size_t choice_sets = 0;
  size_t max_profiles = 0;
  double mean_profiles = 0;
};

// A place where the lines' family is not continuous (a discontinuity of the geodesics that no finer
// step removes, docs/sweep.md, "Jumps"): the lines were carried across it by `steps` steps of a
// pointwise blend of the two configurations instead of failing.
struct MotionJump {
  int split = 0;    // index into SweepPlan::events
  int edge = 0;     // the split's edge
  double size = 0;  // metres: certified Hausdorff distance across the discontinuity
  int steps = 0;    // blended steps emitted across it
};

struct SweepPlan {
  std::string method;      // "choice-set" | "exact" | "given"
  int root = 0;
  std::vector<int> order;  // edges in the order they are reached, root excluded
  std::vector<SplitEvent> events;
  double cost_2d = 0;      // max μ
  double cost_adapted = 0; // max μ with bridge guards
  int team_estimate_2d = 0;       // ceil(cost_2d)
  int team_estimate_adapted = 0;  // ceil(cost_adapted)
  std::vector<ChoiceSetStats> profile_stats;  // empty unless method == "choice-set"
  std::vector<SweepStep> steps;               // L(1..T)
  std::vector<MotionJump> jumps;              // discontinuities the motion blended across
  // How the events follow each other in `steps` (docs/sweep.md, "Parallel splits"): "sequential"
  // or "parallel", with the most cost the parallel schedule was allowed at once (UAVs) and the
  // most the steps' lines come to (UAVs, guards included; either schedule).
  std::string schedule = "sequential";
  double schedule_budget = 0;  // 0 in a sequential schedule
  double peak_line_cost = 0;
};

// ---- gs-poses/1 (gs-cover) --------------------------------------------------------------------

struct Pose {
  Point3 position;  // z = terrain height + flight height above ground
  int line = 0;     // index into SweepStep::lines of the same step
  // Which rule of gs-cover placed it (docs/cover.md, "Which rule placed each pose"): "line",
  // "beside", "swept", "unseen" or "door"; empty when not recorded (a file of an older version).
  std::string rule;
};

struct PoseStep {
  std::vector<Pose> poses;
};

// One way gs-cover placed the poses, with the team it needs and the cells of E its discrete plan
// leaves contaminated at the end (docs/cover.md, "Two covers").
struct CoverCandidate {
  std::string method;  // "invariant" | "passes", either with "-exact" (exact set covers)
  int team_size = 0;
  size_t cells_left = 0;
  // What its set covers came to (cover/set_cover.h), summed over their instances (all zero when
  // not recorded: a file of an older version).
  struct SetCovers {
    size_t instances = 0;     // set-cover problems solved (each line's rest, each step's doors, ...)
    size_t optimal = 0;       // of them, proven minimum
    size_t greedy_poses = 0;  // poses the greedy covers of the same instances take
    size_t poses = 0;         // poses taken
  } set_cover;
  std::vector<PoseStep> steps;  // its poses; empty for the one PoseSet::steps holds
};

struct PoseSet {
  std::vector<PoseStep> steps;
  int team_size = 0;  // max over steps of poses.size()
  std::string method;                      // the candidate `steps` holds ("" when not recorded)
  std::vector<CoverCandidate> candidates;  // every candidate placed, that one included
  // How the set covers were solved: "greedy" or "exact" with its node limit per instance ("" when
  // not recorded).
  std::string set_cover;
  size_t set_cover_node_limit = 0;
};

// `poses` with the candidate named `method` as its steps (gs-assign keeps the candidate whose plan
// the certificate prefers, and plan.json names it). Throws gs::Error when there is no such
// candidate; an empty `method` or the one already held changes nothing.
PoseSet select_cover(const PoseSet& poses, const std::string& method);

// ---- gs-plan/1 (gs-assign) --------------------------------------------------------------------

struct UavPlan {
  std::vector<Point3> waypoints;       // one per step
  std::vector<double> planned_arrival; // seconds from mission start, one per step
  std::vector<int> pose;               // index into PoseStep::poses, -1 when holding
  // Departure phase in each step: 0 leaves when the step starts; p > 0 leaves once every UAV with
  // a lower phase in that step has arrived (make before break: it waits for its replacement);
  // kFreePhase: the UAV is free in that step (a free flight, below).
  std::vector<int> phase;
};

// A UAV free in steps f..g (phase kFreePhase; it has no pose there) flies from its step-(f−1)
// waypoint to its step-g waypoint on its own clock: it may leave once step f starts, it is outside
// the protocol's waves and its tolerance, and the certificate counts nothing it sees. Step g+1
// starts only once it has arrived (docs/certificate.md, "Free flights").
inline constexpr int kFreePhase = -1;

// Whether a UAV flies its transfer into a step in lockstep with the other UAVs of its departure
// phase (core/motion.h: GroupTiming): it holds a pose of the lines both before and after, i.e. it
// is part of the barrier. UAVs that park or fly ahead to a later pose fly on their own.
inline bool flies_in_lockstep(int pose_before, int pose_after) { return pose_before >= 0 && pose_after >= 0; }

// What gs-assign proved of the plan (docs/certificate.md): of `transitions` steps entered by a
// move, `certified` were certified for every timing the protocol admits with this tolerance, after
// `repaired` of them had their departure phases split or guards sent (`guards`: idle UAVs sent to
// hover above the door of a leak for one step); `failed_steps` lists the others.
struct PlanCertificate {
  double tolerance = 0;  // metres
  int transitions = 0;
  int certified = 0;
  int repaired = 0;
  int guards = 0;
  std::vector<int> failed_steps;
  size_t ideal_final_cells = 0;  // cells the discrete plan leaves contaminated
};

// How the plan is to be flown (core/trajectory.h): "stop-and-go" (every UAV stops at every
// waypoint) or "smooth" (through the waypoints where the protocol needs no hold); with the counts
// of step boundaries the smooth trajectory flies through, slowed down at, or had to stop at
// although they need no hold.
struct PlanTrajectory {
  std::string mode = "stop-and-go";
  size_t flown_through = 0;
  size_t slowed = 0;
  size_t stopped = 0;
  double stop_and_go_time = 0;  // s: the planned mission time had it been flown stop-and-go
};

struct Plan {
  int team_size = 0;
  std::vector<UavPlan> uavs;
  // Where each UAV is at mission start (t = 0), one per UAV; empty when every UAV starts at its
  // step-1 waypoint (the default of gs-assign).
  std::vector<Point3> launch;
  double planned_mission_time = 0;  // seconds
  double planned_total_distance = 0;  // metres, all UAVs
  std::optional<PlanCertificate> certificate;  // absent when gs-assign did not certify
  std::string cover;  // the poses' candidate it was planned from (PoseSet::method); "" if not recorded
  PlanTrajectory trajectory;  // absent in the file: stop-and-go
  // How UAVs without a pose fly to their next one (assign.h: AssignOptions::fly_ahead):
  // "direct", "spread" or "free"; "" if not recorded.
  std::string fly_ahead;
};

// ---- gs-flight/1 (gs-fly) ---------------------------------------------------------------------

struct FlightSample {
  double t = 0;
  int uav = 0;
  int step = 0;
  Point3 position;
  Point3 velocity;
  double roll = 0, pitch = 0, yaw = 0;
  bool waiting = false;
};

struct UavStatistics {
  double total_distance = 0;  // metres
  double total_waiting = 0;   // seconds
  double average_velocity = 0;  // m/s, distance / time moving
};

struct FlightSummary {
  double mission_time = 0;  // seconds
  std::vector<UavStatistics> uavs;
  double min_terrain_clearance = 0;  // metres
  double min_separation = 0;         // metres between any two UAVs
  // Largest horizontal distance of a UAV from its reference segment (the protocol's tolerance,
  // docs/certificate.md), metres.
  double max_reference_deviation = 0;
  // The flown state's extremes over every physics step (3D; acceleration without gravity), to hold
  // against the mission's max_speed and max_acceleration: m/s and m/s².
  double max_flown_speed = 0;
  double max_flown_acceleration = 0;
};

}  // namespace gs

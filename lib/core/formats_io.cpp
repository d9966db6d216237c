#include "core/formats_io.h"

#include <cmath>
#include <limits>

#include "core/error.h"

namespace gs {
namespace {

Json ring_json(const Ring& ring) {
  Json a = Json::array();
  for (const auto& p : ring) a.push_back(to_json(p));
  return a;
}

Ring read_ring(const JsonView& v, size_t min_size) {
  size_t n = v.array_size();
  if (n < min_size) v.fail("must have at least " + std::to_string(min_size) + (min_size == 1 ? " point" : " points"));
  Ring ring;
  ring.reserve(n);
  for (size_t i = 0; i < n; ++i) ring.push_back(v[i].point2());
  return ring;
}

Json polyline_json(const Polyline& line) { return ring_json(line); }

template <class T, class F>
std::vector<T> read_array(const JsonView& v, F&& read_one) {
  size_t n = v.array_size();
  std::vector<T> out;
  out.reserve(n);
  for (size_t i = 0; i < n; ++i) out.push_back(read_one(v[i]));
  return out;
}

int read_index(const JsonView& v, long long limit) {
  return static_cast<int>(v.integer_in(0, limit - 1));
}

}  // namespace

void append_body(Json& doc, const Json& body) {
  for (auto it = body.begin(); it != body.end(); ++it) doc[it.key()] = it.value();
}

// ---- polygon ------------------------------------------------------------------------------------

Json polygon_body(const PolygonWithHoles& p) {
  Json holes = Json::array();
  for (const auto& h : p.holes) holes.push_back(ring_json(h));
  return {{"outer", ring_json(p.outer)}, {"holes", holes}};
}

PolygonWithHoles read_polygon_body(const JsonView& root) {
  PolygonWithHoles p;
  p.outer = read_ring(root["outer"], 3);
  p.holes = read_array<Ring>(root["holes"], [](const JsonView& h) { return read_ring(h, 3); });
  return p;
}

// ---- simple -------------------------------------------------------------------------------------

Json simple_body(const SimplePolygon& s) {
  Json bridges = Json::array();
  for (const auto& b : s.bridges)
    bridges.push_back({{"hole", b.hole}, {"from", to_json(b.from)}, {"to", to_json(b.to)}});
  Json vertices = Json::array(), artificial = Json::array();
  for (size_t i = 0; i < s.bridged.size(); ++i) {
    vertices.push_back(to_json(s.bridged.vertices[i]));
    if (s.bridged.artificial[i]) artificial.push_back(i);
  }
  Json body = polygon_body(s.simplified);
  body["bridges"] = bridges;
  body["bridged"] = {{"vertices", vertices}, {"artificial_edges", artificial}};
  return body;
}

SimplePolygon read_simple_body(const JsonView& root) {
  SimplePolygon s;
  s.simplified = read_polygon_body(root);
  auto bridges = root["bridges"];
  for (size_t i = 0; i < bridges.array_size(); ++i) {
    auto b = bridges[i];
    b.only_keys({"hole", "from", "to"});
    Bridge bridge{read_index(b["hole"], static_cast<long long>(s.simplified.holes.size())),
                  b["from"].point2(), b["to"].point2()};
    s.bridges.push_back(bridge);
  }
  auto bridged = root["bridged"];
  bridged.only_keys({"vertices", "artificial_edges"});
  s.bridged.vertices = read_ring(bridged["vertices"], 3);
  s.bridged.artificial.assign(s.bridged.vertices.size(), false);
  auto art = bridged["artificial_edges"];
  for (size_t i = 0; i < art.array_size(); ++i) {
    int e = read_index(art[i], static_cast<long long>(s.bridged.size()));
    if (s.bridged.artificial[e]) art[i].fail("edge listed twice");
    s.bridged.artificial[e] = true;
  }
  if (art.array_size() != 2 * s.bridges.size())
    art.fail("must list two edges per bridge (" + std::to_string(2 * s.bridges.size()) + ")");
  return s;
}

// ---- sweep --------------------------------------------------------------------------------------

Json sweep_body(const SweepPlan& s) {
  Json events = Json::array();
  for (const auto& e : s.events)
    events.push_back({{"edge", e.edge},
                      {"left", e.left},
                      {"right", e.right},
                      {"split_point", to_json(e.split_point)},
                      {"step_cost", e.step_cost},
                      {"blocking_after", e.blocking_after},
                      {"adapted_step_cost", e.adapted_step_cost}});
  Json stats = Json::array();
  for (const auto& st : s.profile_stats)
    stats.push_back({{"subset_size", st.subset_size},
                     {"choice_sets", st.choice_sets},
                     {"max_profiles", st.max_profiles},
                     {"mean_profiles", st.mean_profiles}});
  Json steps = Json::array();
  for (const auto& step : s.steps) {
    Json lines = Json::array();
    for (const auto& l : step.lines) {
      Json line = {{"points", polyline_json(l.points)}, {"cost", l.cost}};
      if (l.guard) line["guard"] = true;
      lines.push_back(std::move(line));
    }
    Json entry = {{"event", step.event}, {"lines", lines}};
    if (!step.concurrent.empty()) entry["concurrent"] = step.concurrent;
    steps.push_back(std::move(entry));
  }
  Json jumps = Json::array();
  for (const auto& j : s.jumps)
    jumps.push_back({{"split", j.split}, {"edge", j.edge}, {"size", j.size}, {"steps", j.steps}});
  return {{"method", s.method},
          {"root", s.root},
          {"order", s.order},
          {"cost_2d", s.cost_2d},
          {"cost_adapted", s.cost_adapted},
          {"team_estimate_2d", s.team_estimate_2d},
          {"team_estimate_adapted", s.team_estimate_adapted},
          {"schedule", s.schedule},
          {"schedule_budget", s.schedule_budget},
          {"peak_line_cost", s.peak_line_cost},
          {"events", events},
          {"profile_stats", stats},
          {"steps", steps},
          {"jumps", jumps}};
}

SweepPlan read_sweep_body(const JsonView& root) {
  SweepPlan s;
  s.method = root["method"].string();
  s.root = static_cast<int>(root["root"].integer_in(0, 1 << 30));
  s.order = read_array<int>(root["order"], [](const JsonView& v) { return static_cast<int>(v.integer_in(0, 1 << 30)); });
  s.cost_2d = root["cost_2d"].non_negative();
  s.cost_adapted = root["cost_adapted"].non_negative();
  s.team_estimate_2d = static_cast<int>(root["team_estimate_2d"].integer_in(0, 1 << 30));
  s.team_estimate_adapted = static_cast<int>(root["team_estimate_adapted"].integer_in(0, 1 << 30));
  // Written since splits can run in parallel; an older file is sequential.
  if (const auto schedule = root.optional("schedule")) {
    s.schedule = schedule->string();
    if (s.schedule != "sequential" && s.schedule != "parallel") schedule->fail("must be sequential or parallel");
    s.schedule_budget = root["schedule_budget"].non_negative();
    s.peak_line_cost = root["peak_line_cost"].non_negative();
  }
  s.events = read_array<SplitEvent>(root["events"], [](const JsonView& v) {
    v.only_keys({"edge", "left", "right", "split_point", "step_cost", "blocking_after", "adapted_step_cost"});
    SplitEvent e;
    e.edge = static_cast<int>(v["edge"].integer_in(0, 1 << 30));
    e.left = static_cast<int>(v["left"].integer_in(0, 1 << 30));
    e.right = static_cast<int>(v["right"].integer_in(0, 1 << 30));
    e.split_point = v["split_point"].point2();
    e.step_cost = v["step_cost"].non_negative();
    e.blocking_after = v["blocking_after"].non_negative();
    e.adapted_step_cost = v["adapted_step_cost"].non_negative();
    return e;
  });
  s.profile_stats = read_array<ChoiceSetStats>(root["profile_stats"], [](const JsonView& v) {
    v.only_keys({"subset_size", "choice_sets", "max_profiles", "mean_profiles"});
    return ChoiceSetStats{static_cast<int>(v["subset_size"].integer_in(0, 1 << 30)),
                          static_cast<size_t>(v["choice_sets"].integer_in(0, 1LL << 40)),
                          static_cast<size_t>(v["max_profiles"].integer_in(0, 1LL << 40)),
                          v["mean_profiles"].non_negative()};
  });
  size_t events = s.events.size();
  s.steps = read_array<SweepStep>(root["steps"], [events](const JsonView& v) {
    v.only_keys({"event", "concurrent", "lines"});
    SweepStep step;
    step.event = static_cast<int>(v["event"].integer_in(-1, static_cast<long long>(events) - 1));
    if (const auto concurrent = v.optional("concurrent")) {
      if (step.event < 0) concurrent->fail("a step without an event runs no other event");
      int previous = step.event;
      step.concurrent = read_array<int>(*concurrent, [&](const JsonView& c) {
        const int e = static_cast<int>(c.integer_in(0, static_cast<long long>(events) - 1));
        if (e <= previous) c.fail("must be above the step's event and ascending");
        previous = e;
        return e;
      });
    }
    step.lines = read_array<SweepLine>(v["lines"], [](const JsonView& l) {
      l.only_keys({"points", "cost", "guard"});
      const auto guard = l.optional("guard");
      return SweepLine{read_ring(l["points"], 1), l["cost"].non_negative(), guard && guard->boolean()};
    });
    return step;
  });
  if (s.steps.empty()) root["steps"].fail("must have at least one step");
  // Written since the motion blends across jumps; an older file has none recorded.
  if (const auto jumps = root.optional("jumps"))
    s.jumps = read_array<MotionJump>(*jumps, [events](const JsonView& v) {
      v.only_keys({"split", "edge", "size", "steps"});
      return MotionJump{static_cast<int>(v["split"].integer_in(0, static_cast<long long>(events) - 1)),
                        static_cast<int>(v["edge"].integer_in(0, 1 << 30)), v["size"].non_negative(),
                        static_cast<int>(v["steps"].integer_in(1, 1 << 30))};
    });
  return s;
}

// ---- poses --------------------------------------------------------------------------------------

namespace {

Json steps_json(const std::vector<PoseStep>& pose_steps) {
  Json steps = Json::array();
  for (const auto& step : pose_steps) {
    Json poses = Json::array();
    for (const auto& pose : step.poses) {
      Json q = {{"position", to_json(pose.position)}, {"line", pose.line}};
      if (!pose.rule.empty()) q["rule"] = pose.rule;
      poses.push_back(std::move(q));
    }
    steps.push_back({{"poses", poses}});
  }
  return steps;
}

std::vector<PoseStep> read_pose_steps(const JsonView& steps) {
  return read_array<PoseStep>(steps, [](const JsonView& v) {
    v.only_keys({"poses"});
    PoseStep step;
    step.poses = read_array<Pose>(v["poses"], [](const JsonView& q) {
      q.only_keys({"position", "line", "rule"});
      Pose pose{q["position"].point3(), static_cast<int>(q["line"].integer_in(0, 1 << 30)), {}};
      if (const auto rule = q.optional("rule")) {
        pose.rule = rule->string();
        if (pose.rule != "line" && pose.rule != "beside" && pose.rule != "swept" && pose.rule != "unseen" &&
            pose.rule != "door")
          rule->fail("must be one of line, beside, swept, unseen, door");
      }
      return pose;
    });
    return step;
  });
}

int most_poses(const std::vector<PoseStep>& steps) {
  size_t most = 0;
  for (const auto& s : steps) most = std::max(most, s.poses.size());
  return static_cast<int>(most);
}

}  // namespace

PoseSet select_cover(const PoseSet& poses, const std::string& method) {
  if (method.empty() || method == poses.method) return poses;
  for (const CoverCandidate& c : poses.candidates)
    if (c.method == method && !c.steps.empty()) {
      PoseSet out = poses;
      out.steps = c.steps;
      out.team_size = most_poses(c.steps);
      out.method = method;
      return out;
    }
  throw Error("the plan was made from the poses' \"" + method + "\" cover, which the poses file does not hold");
}

Json poses_body(const PoseSet& p) {
  Json body = {{"team_size", p.team_size}, {"steps", steps_json(p.steps)}};
  if (!p.method.empty()) {
    Json candidates = Json::array();
    for (const auto& c : p.candidates) {
      Json candidate = {{"method", c.method}, {"team_size", c.team_size}, {"cells_left", c.cells_left}};
      if (!p.set_cover.empty())
        candidate["set_cover"] = {{"instances", c.set_cover.instances},
                                  {"optimal", c.set_cover.optimal},
                                  {"greedy_poses", c.set_cover.greedy_poses},
                                  {"poses", c.set_cover.poses}};
      if (!c.steps.empty()) candidate["steps"] = steps_json(c.steps);
      candidates.push_back(candidate);
    }
    body["cover"] = {{"method", p.method}, {"candidates", candidates}};
    if (!p.set_cover.empty()) {
      Json solver = {{"method", p.set_cover}};
      if (p.set_cover == "exact") solver["node_limit"] = p.set_cover_node_limit;
      body["cover"]["set_cover"] = solver;
    }
  }
  return body;
}

PoseSet read_poses_body(const JsonView& root) {
  PoseSet p;
  p.team_size = static_cast<int>(root["team_size"].integer_in(0, 1 << 20));
  p.steps = read_pose_steps(root["steps"]);
  if (auto cover = root.optional("cover")) {
    cover->only_keys({"method", "candidates", "set_cover"});
    p.method = (*cover)["method"].string();
    if (auto solver = cover->optional("set_cover")) {
      solver->only_keys({"method", "node_limit"});
      p.set_cover = (*solver)["method"].string();
      if (p.set_cover == "exact")
        p.set_cover_node_limit = static_cast<size_t>((*solver)["node_limit"].integer_in(0, int64_t{1} << 40));
      else if (p.set_cover != "greedy")
        (*solver)["method"].fail("must be greedy or exact");
    }
    p.candidates = read_array<CoverCandidate>((*cover)["candidates"], [](const JsonView& c) {
      c.only_keys({"method", "team_size", "cells_left", "set_cover", "steps"});
      CoverCandidate candidate{c["method"].string(), static_cast<int>(c["team_size"].integer_in(0, 1 << 20)),
                               static_cast<size_t>(c["cells_left"].integer_in(0, int64_t{1} << 40)), {}, {}};
      if (auto tally = c.optional("set_cover")) {
        tally->only_keys({"instances", "optimal", "greedy_poses", "poses"});
        auto count = [&](const char* key) {
          return static_cast<size_t>((*tally)[key].integer_in(0, int64_t{1} << 40));
        };
        candidate.set_cover = {count("instances"), count("optimal"), count("greedy_poses"), count("poses")};
        if (candidate.set_cover.optimal > candidate.set_cover.instances)
          (*tally)["optimal"].fail("is more than the instances");
      }
      if (auto steps = c.optional("steps")) {
        candidate.steps = read_pose_steps(*steps);
        if (most_poses(candidate.steps) != candidate.team_size)
          c["team_size"].fail("is not the largest number of poses in a step of its steps");
      }
      return candidate;
    });
  }
  size_t most = 0;
  for (const auto& s : p.steps) most = std::max(most, s.poses.size());
  if (static_cast<size_t>(p.team_size) != most)
    root["team_size"].fail("must equal the largest number of poses in a step (" + std::to_string(most) + ")");
  if (p.steps.empty()) root["steps"].fail("must have at least one step");
  return p;
}

// ---- plan ---------------------------------------------------------------------------------------

Json plan_body(const Plan& p) {
  Json uavs = Json::array();
  for (const auto& u : p.uavs) {
    Json waypoints = Json::array();
    for (const auto& w : u.waypoints) waypoints.push_back(to_json(w));
    uavs.push_back({{"waypoints", waypoints},
                    {"planned_arrival", u.planned_arrival},
                    {"pose", u.pose},
                    {"phase", u.phase.empty() ? std::vector<int>(u.pose.size(), 0) : u.phase}});
  }
  Json body = {{"team_size", p.team_size},
               {"planned_mission_time", p.planned_mission_time},
               {"planned_total_distance", p.planned_total_distance}};
  if (!p.launch.empty()) {
    Json launch = Json::array();
    for (const auto& l : p.launch) launch.push_back(to_json(l));
    body["launch"] = launch;
  }
  body["uavs"] = uavs;
  if (p.certificate) {
    const PlanCertificate& c = *p.certificate;
    body["certificate"] = {{"tolerance", c.tolerance},
                           {"transitions", c.transitions},
                           {"certified", c.certified},
                           {"repaired", c.repaired},
                           {"guards", c.guards},
                           {"failed_steps", c.failed_steps},
                           {"ideal_final_cells", c.ideal_final_cells}};
  }
  if (!p.cover.empty()) body["cover"] = p.cover;
  if (!p.fly_ahead.empty()) body["fly_ahead"] = p.fly_ahead;
  body["trajectory"] = {{"mode", p.trajectory.mode},
                        {"flown_through", p.trajectory.flown_through},
                        {"slowed", p.trajectory.slowed},
                        {"stopped", p.trajectory.stopped},
                        {"stop_and_go_time", p.trajectory.stop_and_go_time}};
  return body;
}

Plan read_plan_body(const JsonView& root) {
  Plan p;
  if (auto c = root.optional("certificate")) {
    c->only_keys({"tolerance", "transitions", "certified", "repaired", "guards", "failed_steps", "ideal_final_cells"});
    PlanCertificate pc;
    pc.tolerance = (*c)["tolerance"].non_negative();
    pc.transitions = static_cast<int>((*c)["transitions"].integer_in(0, 1 << 30));
    pc.certified = static_cast<int>((*c)["certified"].integer_in(0, pc.transitions));
    pc.repaired = static_cast<int>((*c)["repaired"].integer_in(0, pc.transitions));
    if (auto g = c->optional("guards")) pc.guards = static_cast<int>(g->integer_in(0, 1 << 30));
    pc.failed_steps = read_array<int>((*c)["failed_steps"], [](const JsonView& v) { return static_cast<int>(v.integer_in(0, 1 << 30)); });
    pc.ideal_final_cells = static_cast<size_t>((*c)["ideal_final_cells"].integer_in(0, 1LL << 40));
    p.certificate = pc;
  }
  if (auto cover = root.optional("cover")) p.cover = cover->string();
  if (auto f = root.optional("fly_ahead")) {
    p.fly_ahead = f->string();
    if (p.fly_ahead != "direct" && p.fly_ahead != "spread" && p.fly_ahead != "free")
      f->fail("must be \"direct\", \"spread\" or \"free\"");
  }
  if (auto t = root.optional("trajectory")) {
    t->only_keys({"mode", "flown_through", "slowed", "stopped", "stop_and_go_time"});
    p.trajectory.mode = (*t)["mode"].string();
    if (p.trajectory.mode != "smooth" && p.trajectory.mode != "stop-and-go")
      (*t)["mode"].fail("must be \"smooth\" or \"stop-and-go\"");
    p.trajectory.flown_through = static_cast<size_t>((*t)["flown_through"].integer_in(0, 1LL << 40));
    p.trajectory.slowed = static_cast<size_t>((*t)["slowed"].integer_in(0, 1LL << 40));
    p.trajectory.stopped = static_cast<size_t>((*t)["stopped"].integer_in(0, 1LL << 40));
    p.trajectory.stop_and_go_time = (*t)["stop_and_go_time"].non_negative();
  }
  p.team_size = static_cast<int>(root["team_size"].integer_in(1, 1 << 20));
  p.planned_mission_time = root["planned_mission_time"].non_negative();
  p.planned_total_distance = root["planned_total_distance"].non_negative();
  if (auto launch = root.optional("launch")) {
    p.launch = read_array<Point3>(*launch, [](const JsonView& v) { return v.point3(); });
    if (p.launch.size() != static_cast<size_t>(p.team_size))
      launch->fail("must have team_size (" + std::to_string(p.team_size) + ") entries");
  }
  auto uavs = root["uavs"];
  if (uavs.array_size() != static_cast<size_t>(p.team_size))
    uavs.fail("must have team_size (" + std::to_string(p.team_size) + ") entries");
  size_t steps = 0;
  for (size_t i = 0; i < uavs.array_size(); ++i) {
    auto u = uavs[i];
    u.only_keys({"waypoints", "planned_arrival", "pose", "phase"});
    UavPlan plan;
    plan.waypoints = read_array<Point3>(u["waypoints"], [](const JsonView& v) { return v.point3(); });
    plan.planned_arrival = read_array<double>(u["planned_arrival"], [](const JsonView& v) { return v.non_negative(); });
    plan.pose = read_array<int>(u["pose"], [](const JsonView& v) { return static_cast<int>(v.integer_in(-1, 1 << 30)); });
    if (auto phase = u.optional("phase"))
      plan.phase = read_array<int>(*phase, [](const JsonView& v) { return static_cast<int>(v.integer_in(kFreePhase, 1 << 20)); });
    else
      plan.phase.assign(plan.waypoints.size(), 0);
    if (i == 0) steps = plan.waypoints.size();
    if (plan.waypoints.size() != steps || plan.planned_arrival.size() != steps || plan.pose.size() != steps ||
        plan.phase.size() != steps)
      u.fail("waypoints, planned_arrival, pose and phase must all have one entry per step (" + std::to_string(steps) + ")");
    if (steps == 0) u["waypoints"].fail("must have at least one step");
    p.uavs.push_back(std::move(plan));
  }
  return p;
}

// ---- flight -------------------------------------------------------------------------------------

Json flight_body(const FlightSummary& f) {
  Json uavs = Json::array();
  for (size_t i = 0; i < f.uavs.size(); ++i)
    uavs.push_back({{"uav", i},
                    {"total_distance", f.uavs[i].total_distance},
                    {"total_waiting", f.uavs[i].total_waiting},
                    {"average_velocity", f.uavs[i].average_velocity}});
  return {{"team_size", f.uavs.size()},
          {"mission_time", f.mission_time},
          {"min_terrain_clearance", f.min_terrain_clearance},
          // One UAV has no one to keep apart from: null rather than infinity, which JSON lacks.
          {"min_separation", std::isfinite(f.min_separation) ? Json(f.min_separation) : Json(nullptr)},
          {"max_reference_deviation", f.max_reference_deviation},
          {"max_flown_speed", f.max_flown_speed},
          {"max_flown_acceleration", f.max_flown_acceleration},
          {"uavs", uavs}};
}

FlightSummary read_flight_body(const JsonView& root) {
  FlightSummary f;
  f.mission_time = root["mission_time"].non_negative();
  f.min_terrain_clearance = root["min_terrain_clearance"].number();
  // null for a team of one (flight_body): nobody to keep apart from.
  const JsonView sep = root["min_separation"];
  f.min_separation = sep.raw().is_null() ? std::numeric_limits<double>::infinity() : sep.non_negative();
  f.max_reference_deviation = root["max_reference_deviation"].non_negative();
  // A flight file of an older gs-fly lacks the flown extremes: say what to do, not only what is missing.
  if (!root.optional("max_flown_speed") || !root.optional("max_flown_acceleration"))
    root.fail("no max_flown_speed and max_flown_acceleration: written by an older gs-fly; fly the plan again");
  f.max_flown_speed = root["max_flown_speed"].non_negative();
  f.max_flown_acceleration = root["max_flown_acceleration"].non_negative();
  auto uavs = root["uavs"];
  const long long team = root["team_size"].integer_in(1, 1 << 20);
  if (uavs.array_size() != static_cast<size_t>(team))
    uavs.fail("must have team_size (" + std::to_string(team) + ") entries");
  for (size_t i = 0; i < uavs.array_size(); ++i) {
    auto u = uavs[i];
    u.only_keys({"uav", "total_distance", "total_waiting", "average_velocity"});
    if (u["uav"].integer_in(0, 1 << 20) != static_cast<long long>(i)) u["uav"].fail("must be " + std::to_string(i));
    f.uavs.push_back({u["total_distance"].non_negative(), u["total_waiting"].non_negative(),
                      u["average_velocity"].non_negative()});
  }
  return f;
}

Json read_document(const std::string& path, const std::string& kind) {
  Json doc = read_json_file(path);
  open_document(doc, path, kind);
  return doc;
}

// ---- whole files --------------------------------------------------------------------------------

namespace {
template <class F>
auto read_file_of_kind(const std::string& path, const char* kind, F&& body) {
  Json doc = read_json_file(path);
  JsonView root = open_document(doc, path, kind);
  return body(root);
}
}  // namespace

PolygonWithHoles read_polygon_file(const std::string& path) {
  return read_file_of_kind(path, "polygon", [](const JsonView& r) {
    r.only_keys({GS_ENVELOPE_KEYS, "outer", "holes", "stats"});
    return read_polygon_body(r);
  });
}
SimplePolygon read_simple_file(const std::string& path) {
  return read_file_of_kind(path, "simple", [](const JsonView& r) {
    r.only_keys({GS_ENVELOPE_KEYS, "outer", "holes", "bridges", "bridged", "stats"});
    return read_simple_body(r);
  });
}
SweepPlan read_sweep_file(const std::string& path) {
  return read_file_of_kind(path, "sweep", [](const JsonView& r) {
    r.only_keys({GS_ENVELOPE_KEYS, "method", "root", "order", "cost_2d", "cost_adapted", "team_estimate_2d",
                 "team_estimate_adapted", "schedule", "schedule_budget", "peak_line_cost", "events", "profile_stats", "steps",
                 "jumps", "stats"});
    return read_sweep_body(r);
  });
}
PoseSet read_poses_file(const std::string& path) {
  return read_file_of_kind(path, "poses", [](const JsonView& r) {
    r.only_keys({GS_ENVELOPE_KEYS, "team_size", "steps", "cover", "stats"});
    return read_poses_body(r);
  });
}
Plan read_plan_file(const std::string& path) {
  return read_file_of_kind(path, "plan", [](const JsonView& r) {
    r.only_keys({GS_ENVELOPE_KEYS, "team_size", "planned_mission_time", "planned_total_distance", "launch", "uavs",
                 "certificate", "cover", "fly_ahead", "trajectory", "stats"});
    return read_plan_body(r);
  });
}

FlightSummary read_flight_file(const std::string& path) {
  return read_file_of_kind(path, "flight", [](const JsonView& r) {
    r.only_keys({GS_ENVELOPE_KEYS, "team_size", "mission_time", "min_terrain_clearance", "min_separation",
                 "max_reference_deviation", "max_flown_speed", "max_flown_acceleration", "uavs", "log",
                 "stats"});
    return read_flight_body(r);
  });
}

StageOutputs read_stage_outputs(const StageOutputPaths& paths) {
  StageOutputs out;
  if (!paths.polygon.empty()) out.polygon = read_polygon_file(paths.polygon);
  if (!paths.simple.empty()) out.simple = read_simple_file(paths.simple);
  if (!paths.sweep.empty()) out.sweep = read_sweep_file(paths.sweep);
  if (!paths.poses.empty()) out.poses = read_poses_file(paths.poses);
  if (!paths.plan.empty()) out.plan = read_plan_file(paths.plan);
  if (out.poses && out.plan) {
    try {
      out.poses = select_cover(*out.poses, out.plan->cover);
    } catch (const Error& e) {
      throw Error(paths.plan + ": " + e.what() + " (" + paths.poses + ")");
    }
  }
  return out;
}

}  // namespace gs

#pragma once
// gs-assign: which UAV flies to which pose, step by step (DESIGN §6). See docs/flight.md.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "assign/hungarian.h"
#include "certify/certificate.h"
#include "core/formats.h"
#include "core/mission.h"
#include "core/motion.h"
#include "core/raster.h"
#include "core/trajectory.h"

namespace gs::assign {

enum class FlyAhead { direct, spread, free };
const char* fly_ahead_name(FlyAhead mode);  // "direct", "spread", "free"

struct AssignOptions {
  // Where the UAVs are at mission start, one per UAV of the team (size must equal the team size).
  // Empty (the default): UAV i starts at pose i of the first step, and the UAVs beyond that step's
  // pose count start at its first pose (they hold there until a later step needs them). With
  // explicit launch positions the first step is assigned like every other step and the positions
  // are recorded in Plan::launch.
  std::vector<Point3> launch;
  // Certify every transition (docs/certificate.md) and split the departure phases of those that
  // leak until they are certified (certified_phases.h); the result is in Plan::certificate. Needs
  // the terrain's reachable free space E.
  bool certify = true;
  certify::CertifyOptions certificate;
  // How the plan is timed and to be flown (core/trajectory.h): smooth runs through the waypoints
  // of single-wave steps, or a stop at every waypoint.
  TrajectoryMode trajectory = TrajectoryMode::smooth;
  // How a UAV without a pose flies ahead to its next one (recorded in Plan::fly_ahead): in the
  // step after it left the lines (direct); spread over the steps before the pose is needed, each
  // piece no longer than the lines' own longest move where there are steps enough (spread); or
  // free: on its own clock, outside the protocol's waves (phase kFreePhase, core/formats.h), so
  // that no step waits for it but the one that needs its pose; the certificate then counts nothing
  // it sees on the way.
  FlyAhead fly_ahead = FlyAhead::direct;
  // assign_best_cover only: plan the kept cover with every way of flying ahead and keep the best
  // (true), or plan every cover with `fly_ahead` alone (false).
  bool compare_fly_ahead = true;
  // assign_best_cover only: the candidate plans planned at once (0: one per core; each is
  // independent, so the result does not depend on it). The certificate's own threads are
  // certificate.threads.
  int threads = 0;
  // Told the steps assigned and timed so far (core/progress.h); no effect on the plan.
  ProgressSink progress;
};

// Travel times (seconds) from each position to each pose under the shared motion model
// (core/motion.h): rows = positions, columns = poses.
Eigen::MatrixXd travel_time_matrix(const std::vector<Point3>& from, const std::vector<Pose>& to,
                                   const Terrain25D& terrain, const MotionLimits& limits);

// Assigns the team to the poses of every step. Team size n = max over steps of |P(t)|. Between
// steps t and t+1 the UAVs are matched to P(t+1) by minimum total travel time (hungarian(), n × |P|
// rectangular; a UAV left without a pose holds where it is and gets pose index -1). Execution is
// synchronised: step t+1 starts when every UAV has reached its step-t waypoint, so the planned
// arrival at step t+1 is that start plus the UAV's travel time. With options.certify each step's
// departure phases are then checked by the transition certificate and split where it fails.
// Throws gs::Error on an empty pose
// set, a team_size that contradicts the steps, wrong launch count, or invalid motion limits.
Plan assign_plan(const PoseSet& poses, const Terrain25D& terrain, const Mission& mission,
                 const AssignOptions& options = {});

// Retimes a stop-and-go `plan` for smooth runs (core/trajectory.h) and records it in
// Plan::trajectory, its stop-and-go time kept.
void time_smooth(Plan& plan, const Terrain25D& terrain, const MotionLimits& limits);

// The plan of the cover candidate the certificate prefers (PoseSet::candidates; docs/cover.md,
// "Two covers"). Every candidate is planned by assign_plan, and the first by this order is kept:
// certified (every transition, and the discrete plan clears E); then a discrete plan that clears
// E, idle UAVs included; then fewer failed transitions (safety before cost: among plans the
// certificate refuses, the one closest to a proof); then fewer UAVs; then the file's order, its
// own steps first. Plan::cover names the candidate. The kept candidate is then planned once more
// with its flights ahead spread and once with them free (AssignOptions::fly_ahead; unless
// compare_fly_ahead is false: then every candidate is planned with options.fly_ahead only), and
// the plan the same order ranks first is kept, the shortest mission among equals (direct first on
// a tie). Without certification, without
// candidates, or with launch positions (made for one team), the file's steps are planned.
// `tried`, when given, receives one line per candidate planned ("passes: 34 UAVs, 733 of 755
// transitions certified, 0 cells left"), in the order planned.
Plan assign_best_cover(const PoseSet& poses, const Terrain25D& terrain, const Mission& mission,
                       const AssignOptions& options = {}, std::vector<std::string>* tried = nullptr);

}  // namespace gs::assign

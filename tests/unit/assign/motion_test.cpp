// The shared motion model (core/motion.h) that gs-assign plans with and gs-fly follows.
#include "core/motion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/error.h"
#include "testing/flight_terrain.h"

namespace {

using gs::Point3;

TEST(Trapezoid, LongDistanceReachesMaxSpeed) {
  const auto p = gs::trapezoid(10.0, 2.0, 1.0);
  EXPECT_DOUBLE_EQ(p.peak_speed, 2.0);
  EXPECT_DOUBLE_EQ(p.accel_time, 2.0);
  // 10 m: 2 m accelerating, 2 m braking, 6 m at 2 m/s → 2 + 3 + 2 s.
  EXPECT_DOUBLE_EQ(p.duration(), 7.0);
  EXPECT_DOUBLE_EQ(gs::trapezoid_time(10.0, 2.0, 1.0), 7.0);
  EXPECT_DOUBLE_EQ(p.position(p.duration()), 10.0);
  EXPECT_DOUBLE_EQ(p.position(2.0), 2.0);
  EXPECT_DOUBLE_EQ(p.position(3.5), 5.0);
}

TEST(Trapezoid, ShortDistanceIsATriangle) {
  const auto p = gs::trapezoid(1.0, 2.0, 1.0);
  EXPECT_DOUBLE_EQ(p.peak_speed, 1.0);
  EXPECT_DOUBLE_EQ(p.duration(), 2.0);
  EXPECT_DOUBLE_EQ(p.cruise_time, 0.0);
  EXPECT_DOUBLE_EQ(p.position(1.0), 0.5);
}

TEST(Trapezoid, ZeroDistanceTakesNoTime) {
  const auto p = gs::trapezoid(0.0, 1.0, 1.0);
  EXPECT_EQ(p.duration(), 0.0);
  EXPECT_EQ(p.position(5.0), 0.0);
  EXPECT_EQ(p.speed(0.0), 0.0);
}

TEST(Trapezoid, ProfileIsConsistentAndWithinLimits) {
  for (double d : {0.3, 1.0, 4.0, 25.0}) {
    const auto p = gs::trapezoid(d, 1.5, 0.8);
    const int n = 20000;
    const double dt = p.duration() / n;
    double integrated = 0, prev_pos = 0;
    for (int i = 0; i < n; ++i) {
      const double t = (i + 0.5) * dt;
      EXPECT_LE(p.speed(t), 1.5 + 1e-12);
      EXPECT_LE(std::abs(p.acceleration(t)), 0.8 + 1e-12);
      integrated += p.speed(t) * dt;
      const double pos = p.position((i + 1) * dt);
      EXPECT_GE(pos, prev_pos - 1e-12);  // monotone
      prev_pos = pos;
    }
    EXPECT_NEAR(integrated, d, 1e-6 * d + 1e-9);
    EXPECT_NEAR(p.position(p.duration()), d, 1e-12);
  }
}

// The smoothed profile (the trapezoid averaged over rise_time): the same distance, within both
// limits, rise_time longer, continuous in acceleration (jerk ≤ 2 a / rise_time), and its position,
// speed and acceleration derivatives of one another; windows longer than the trapezoid too.
TEST(Trapezoid, SmoothedProfileKeepsTheLimitsAndTheDistance) {
  for (double rise : {0.15, 0.5, 3.0})
    for (double d : {0.3, 1.0, 4.0, 25.0}) {
      const auto plain = gs::trapezoid(d, 1.5, 0.8);
      const auto p = gs::trapezoid(d, 1.5, 0.8, rise);
      EXPECT_NEAR(p.duration(), plain.duration() + rise, 1e-12);
      const int n = 20000;
      const double dt = p.duration() / n;
      double integrated = 0, prev_pos = 0, prev_acc = 0;
      for (int i = 0; i < n; ++i) {
        const double t = (i + 0.5) * dt;
        EXPECT_LE(p.speed(t), 1.5 + 1e-12);
        EXPECT_GE(p.speed(t), 0.0);
        EXPECT_LE(std::abs(p.acceleration(t)), 0.8 + 1e-12);
        integrated += p.speed(t) * dt;
        const double pos = p.position((i + 1) * dt);
        EXPECT_GE(pos, prev_pos - 1e-12);
        prev_pos = pos;
        // Derivatives, by central differences.
        const double h = 1e-5;
        EXPECT_NEAR((p.position(t + h) - p.position(t - h)) / (2 * h), p.speed(t), 1e-6);
        EXPECT_NEAR((p.speed(t + h) - p.speed(t - h)) / (2 * h), p.acceleration(t), 1e-4);
        // Continuous acceleration: the jerk is at most 2 a / rise_time (a / rise_time where the
        // trapezoid cruises between accelerating and braking).
        EXPECT_LE(std::abs(p.acceleration(t) - prev_acc), 2 * 0.8 / rise * dt + 1e-9);
        prev_acc = p.acceleration(t);
      }
      EXPECT_NEAR(integrated, d, 1e-6 * d + 1e-9);
      EXPECT_NEAR(p.position(p.duration()), d, 1e-9);
      EXPECT_EQ(p.position(p.duration() + 1), d);
      EXPECT_EQ(p.speed(p.duration() + 1), 0.0);
    }
  EXPECT_EQ(gs::trapezoid(0.0, 1, 1, 0.15).duration(), 0.0);  // a leg of no length takes no time
  EXPECT_THROW(gs::trapezoid(1.0, 1.0, 1.0, -0.1), gs::Error);
}

TEST(Trapezoid, RejectsInvalidLimits) {
  EXPECT_THROW(gs::trapezoid(1.0, 0.0, 1.0), gs::Error);
  EXPECT_THROW(gs::trapezoid(1.0, 1.0, -1.0), gs::Error);
  EXPECT_THROW(gs::trapezoid(-1.0, 1.0, 1.0), gs::Error);
  EXPECT_THROW(gs::trapezoid(std::nan(""), 1.0, 1.0), gs::Error);
}

// Reference: every cell whose square the segment crosses, by clipping the segment to each cell.
double brute_force_max(const gs::Terrain25D& t, double ax, double ay, double bx, double by) {
  double best = -1e300;
  const double r = t.geo.resolution;
  for (int row = 0; row < t.height.rows; ++row)
    for (int col = 0; col < t.height.cols; ++col) {
      const double x0 = t.geo.origin_x + col * r, x1 = x0 + r;
      const double y1 = t.geo.origin_y - row * r, y0 = y1 - r;
      // Liang–Barsky clip of the segment against the cell.
      double lo = 0, hi = 1;
      const double dx = bx - ax, dy = by - ay;
      auto clip = [&](double p, double q) {
        if (p == 0) return q >= 0;
        const double s = q / p;
        if (p < 0) lo = std::max(lo, s);
        else hi = std::min(hi, s);
        return lo <= hi;
      };
      if (clip(-dx, ax - x0) && clip(dx, x1 - ax) && clip(-dy, ay - y0) && clip(dy, y1 - ay))
        best = std::max(best, static_cast<double>(t.height.at(col, row)));
    }
  return best;
}

TEST(Terrain, MaxAlongSegmentMatchesCellClipping) {
  auto t = gs::testing::flat_terrain(30, 20, 0.5);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> h(0.0f, 10.0f);
  for (auto& v : t.height.data) v = h(rng);
  std::uniform_real_distribution<double> x(0.01, 14.99), y(0.01, 9.99);
  for (int i = 0; i < 500; ++i) {
    const double ax = x(rng), ay = y(rng), bx = x(rng), by = y(rng);
    EXPECT_DOUBLE_EQ(gs::max_terrain_along(t, ax, ay, bx, by), brute_force_max(t, ax, ay, bx, by))
        << ax << "," << ay << " → " << bx << "," << by;
  }
  // Axis-parallel and degenerate segments.
  EXPECT_DOUBLE_EQ(gs::max_terrain_along(t, 1.1, 3.3, 9.7, 3.3), brute_force_max(t, 1.1, 3.3, 9.7, 3.3));
  EXPECT_DOUBLE_EQ(gs::max_terrain_along(t, 4.2, 0.3, 4.2, 9.1), brute_force_max(t, 4.2, 0.3, 4.2, 9.1));
  EXPECT_DOUBLE_EQ(gs::max_terrain_along(t, 4.2, 0.3, 4.2, 0.3), gs::terrain_height_at(t, 4.2, 0.3));
}

TEST(Terrain, HeightAtUsesTheGeoTransformAndClampsOutside) {
  auto t = gs::testing::flat_terrain(4, 3, 2.0);
  t.height.at(3, 0) = 7;  // north-east corner cell: x ∈ [6, 8], y ∈ [4, 6]
  EXPECT_EQ(gs::terrain_height_at(t, 7.0, 5.0), 7.0);
  EXPECT_EQ(gs::terrain_height_at(t, 1.0, 1.0), 0.0);
  EXPECT_EQ(gs::terrain_height_at(t, 100.0, 100.0), 7.0);  // clamped to the corner cell
}

TEST(Transfer, FlatTerrainIsHorizontalPlusHeightChange) {
  const auto t = gs::testing::flat_terrain(40, 40, 0.5);
  const gs::MotionLimits lim{1.0, 1.0, 1.0};
  const auto tr = gs::plan_transfer(Point3{2, 2, 6}, Point3{12, 2, 7}, t, lim);
  EXPECT_DOUBLE_EQ(tr.cruise_z, 7.0);
  EXPECT_DOUBLE_EQ(tr.climb.distance, 1.0);
  EXPECT_DOUBLE_EQ(tr.descend.distance, 0.0);
  EXPECT_DOUBLE_EQ(tr.distance(), 11.0);
  EXPECT_DOUBLE_EQ(tr.duration(), gs::trapezoid_time(1, 1, 1, lim.rise_time) + gs::trapezoid_time(10, 1, 1, lim.rise_time));
  EXPECT_DOUBLE_EQ(tr.duration(), gs::trapezoid_time(1, 1, 1) + gs::trapezoid_time(10, 1, 1) + 2 * gs::kAccelerationRiseTime);
}

TEST(Transfer, ClimbsOverAnObstacleWithClearance) {
  auto t = gs::testing::flat_terrain(40, 40, 0.5);
  gs::testing::raise_block(t, 6, 0, 8, 20, 9.0);
  const gs::MotionLimits lim{1.0, 0.5, 1.5};
  const Point3 a{2, 5, 6}, b{15, 5, 6};
  const auto tr = gs::plan_transfer(a, b, t, lim);
  EXPECT_DOUBLE_EQ(tr.cruise_z, 10.5);
  EXPECT_DOUBLE_EQ(tr.distance(), 13.0 + 2 * 4.5);
  // The reference never goes below terrain + clearance while over the obstacle, is continuous and
  // respects the limits.
  const double T = tr.duration();
  auto prev = tr.at(0);
  for (int i = 1; i <= 4000; ++i) {
    const double time = T * i / 4000;
    const auto s = tr.at(time);
    const double ground = gs::terrain_height_at(t, s.position.x(), s.position.y());
    if (s.position.x() > 5.5 && s.position.x() < 8.5) {
      EXPECT_GE(s.position.z(), ground + 1.5 - 1e-9);
    }
    EXPECT_LE(s.velocity.norm(), 1.0 + 1e-9);
    EXPECT_LE(s.acceleration.norm(), 0.5 + 1e-9);
    EXPECT_LT((s.position - prev.position).norm(), 0.01);
    prev = s;
  }
  EXPECT_EQ(tr.at(T + 1).position, Eigen::Vector3d(15, 5, 6));
  EXPECT_EQ(tr.at(-1).position, Eigen::Vector3d(2, 5, 6));
  EXPECT_EQ(tr.at(T + 1).velocity, Eigen::Vector3d::Zero());
  // The same pair without the obstacle is quicker.
  const auto flat = gs::plan_transfer(a, b, gs::testing::flat_terrain(40, 40, 0.5), lim);
  EXPECT_LT(flat.duration(), tr.duration());
}

TEST(Transfer, SamePointTakesNoTime) {
  const auto t = gs::testing::flat_terrain(10, 10, 1.0);
  const auto tr = gs::plan_transfer(Point3{3, 3, 6}, Point3{3, 3, 6}, t, gs::MotionLimits{});
  EXPECT_EQ(tr.duration(), 0.0);
  EXPECT_EQ(tr.distance(), 0.0);
  EXPECT_EQ(tr.at(0.0).position, Eigen::Vector3d(3, 3, 6));
}

TEST(Transfer, RejectsNonFiniteInput) {
  const auto t = gs::testing::flat_terrain(10, 10, 1.0);
  EXPECT_THROW(gs::plan_transfer(Point3{std::nan(""), 0, 0}, Point3{1, 1, 1}, t, gs::MotionLimits{}),
               gs::Error);
  EXPECT_THROW(gs::plan_transfer(Point3{0, 0, 0}, Point3{1, 1, 1}, t, gs::MotionLimits{0, 1, 1}),
               gs::Error);
}

// Lockstep groups (GroupTiming): seeded random groups over a terrain with a ridge, so climbs,
// legs and descents all differ.
TEST(GroupTiming, KeepsTheGroupOnOneBlendAndWithinTheLimits) {
  auto t = gs::testing::flat_terrain(60, 60, 0.5);
  gs::testing::raise_block(t, 12, 0, 15, 30, 7.0);
  const gs::MotionLimits lim{1.2, 0.7, 1.0};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> xy(1.0, 29.0), z(5.5, 7.5);
  for (int trial = 0; trial < 40; ++trial) {
    const size_t n = 2 + static_cast<size_t>(trial % 5);
    std::vector<gs::Transfer> tr(n);
    std::vector<const gs::Transfer*> group;
    auto off_ridge = [&] {  // waypoints beside the ridge, not on it
      double x = xy(rng);
      while (x > 11.0 && x < 16.0) x = xy(rng);
      return Point3{x, xy(rng), z(rng)};
    };
    for (size_t i = 0; i < n; ++i) {
      const Point3 a = off_ridge();
      // Some hold where they are: a zero-length transfer in the group.
      const Point3 b = (trial + i) % 4 == 0 ? a : off_ridge();
      tr[i] = gs::plan_transfer(a, b, t, lim);
      group.push_back(&tr[i]);
    }
    const gs::GroupTiming g = gs::group_timing(group);
    double longest = 0;
    for (const auto& x : tr) longest = std::max(longest, x.duration());
    EXPECT_GE(g.duration(), longest - 1e-12) << "nobody arrives later than the group";
    auto flat = [](const Eigen::Vector3d& v) { return Eigen::Vector2d(v.x(), v.y()); };
    const double T = g.duration();
    for (int k = 0; k <= 600; ++k) {
      const double time = T * k / 600;
      double fraction = -1;
      for (size_t i = 0; i < n; ++i) {
        const auto s = tr[i].at(time, g);
        EXPECT_LE(s.velocity.norm(), lim.max_speed + 1e-9);
        EXPECT_LE(s.acceleration.norm(), lim.max_acceleration + 1e-9);
        const Eigen::Vector2d a(tr[i].from.x, tr[i].from.y), b(tr[i].to.x, tr[i].to.y);
        if ((b - a).norm() < 1e-9) {
          EXPECT_LT((flat(s.position) - a).norm(), 1e-12);
          continue;
        }
        // Every UAV with a horizontal leg is at the same fraction of it.
        const double f = (flat(s.position) - a).norm() / (b - a).norm();
        if (fraction < 0) fraction = f;
        EXPECT_NEAR(f, fraction, 1e-9) << "trial " << trial << " uav " << i << " t " << time;
        if (s.position.x() > 11.5 && s.position.x() < 15.5 && s.position.y() < 30) {
          EXPECT_GE(s.position.z(), 8.0 - 1e-9) << "over the ridge with clearance";
        }
      }
      // Hence no two UAVs are ever farther apart than at the start or at the end.
      for (size_t i = 0; i < n; ++i)
        for (size_t j = i + 1; j < n; ++j) {
          const double d = (flat(tr[i].at(time, g).position) - flat(tr[j].at(time, g).position)).norm();
          const double before = std::hypot(tr[i].from.x - tr[j].from.x, tr[i].from.y - tr[j].from.y);
          const double after = std::hypot(tr[i].to.x - tr[j].to.x, tr[i].to.y - tr[j].to.y);
          EXPECT_LE(d, std::max(before, after) + 1e-9);
        }
    }
    for (size_t i = 0; i < n; ++i) {
      const auto end = tr[i].at(T, g);
      EXPECT_EQ(end.position, Eigen::Vector3d(tr[i].to.x, tr[i].to.y, tr[i].to.z));
      EXPECT_EQ(end.velocity, Eigen::Vector3d::Zero());
      EXPECT_EQ(tr[i].duration(g), tr[i].distance() > 0 ? T : 0.0);
    }
  }
}

TEST(StepTimings, GroupsTheBarrierByPhaseAndLetsTheOthersFlyAlone) {
  const auto t = gs::testing::flat_terrain(60, 60, 0.5);
  const gs::MotionLimits lim{1.0, 1.0, 1.0};
  std::vector<gs::Transfer> tr{
      gs::plan_transfer(Point3{2, 2, 6}, Point3{4, 2, 6}, t, lim),    // barrier, phase 0, short
      gs::plan_transfer(Point3{2, 6, 6}, Point3{12, 6, 6}, t, lim),   // barrier, phase 0, long
      gs::plan_transfer(Point3{2, 9, 6}, Point3{3, 9, 6}, t, lim),    // barrier, phase 1
      gs::plan_transfer(Point3{2, 12, 6}, Point3{25, 12, 6}, t, lim), // flies ahead alone
  };
  const auto timing = gs::step_timings(tr, {0, 0, 1, 0}, {1, 1, 1, 0});
  EXPECT_DOUBLE_EQ(tr[0].duration(timing[0]), tr[1].duration());
  EXPECT_DOUBLE_EQ(tr[1].duration(timing[1]), tr[1].duration());
  EXPECT_DOUBLE_EQ(tr[2].duration(timing[2]), tr[2].duration());
  EXPECT_DOUBLE_EQ(tr[3].duration(timing[3]), tr[3].duration());
  EXPECT_THROW(gs::step_timings(tr, {0, 0}, {1, 1, 1, 0}), gs::Error);
}

}  // namespace

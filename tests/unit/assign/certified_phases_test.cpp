// certified_phases (lib/assign/certified_phases.h): a transition that leaks for some timing is
// repaired by splitting its wave, one that no order of departures can save is reported, and an idle
// UAV sent to guard the leak's door saves it (certified_with_guards).
#include <gtest/gtest.h>

#include <algorithm>

#include "assign/certified_phases.h"
#include "core/error.h"

#include <memory>

#include "testing/verify_scenes.h"
#include "visibility/detection.h"

namespace gs::assign {
namespace {

// Two UAVs hold a barrier across a corridor (x = 4) after sweeping it from the west end; a third
// waits behind the barrier.
struct Barrier {
  Terrain25D terrain = testing::verify_corridor(120, 30, 0.15);
  visibility::SensorModel sensor{2.0, 1.5, 0.2};
};

std::unique_ptr<certify::Certifier> swept_to_barrier(const visibility::DetectionSets& sets) {
  // The sweep so far, certified step by step from the west end.
  auto c = std::make_unique<certify::Certifier>(
      sets, std::vector<Point2>{{0.3, 1.275}, {0.3, 3.525}, {0.6, 2.4}}, certify::CertifyOptions{});
  for (double x = 0.6; x <= 4.0 + 1e-9; x += 0.3) {
    const std::vector<Point2> to = {{x, 1.275}, {x, 3.525}, {0.6, 2.4}};
    EXPECT_FALSE(c->check(to, {0, 0, 0})) << "x = " << x;
    c->advance(to, {0, 0, 0});
  }
  return c;
}

TEST(CertifiedPhases, ReplacementArrivesBeforeTheUavItReplacesLeaves) {
  Barrier b;
  visibility::DetectionSets sets(b.terrain, b.sensor);
  auto certifier = swept_to_barrier(sets);
  // UAV 1 leaves the barrier for the waiting place; UAV 2 takes its place. Leaving together,
  // UAV 1 may be gone before UAV 2 arrives.
  const std::vector<Point2> from = {{4.2, 1.275}, {4.2, 3.525}, {0.6, 2.4}};
  certifier->check(from, {0, 0, 0});
  certifier->advance(from, {0, 0, 0});
  const std::vector<Point2> to = {{4.2, 1.275}, {0.6, 2.4}, {4.2, 3.525}};
  ASSERT_TRUE(certifier->check(to, {0, 0, 0}, 7));
  const PhaseRepair r = certified_phases(*certifier, from, to, {0, 0, 0}, 7);
  EXPECT_FALSE(r.failure);
  EXPECT_TRUE(r.repaired);
  EXPECT_LT(r.phases[2], r.phases[1]) << "the replacement must arrive first";
}

TEST(CertifiedPhases, ASwapThatNoOrderSavesIsReported) {
  Barrier b;
  visibility::DetectionSets sets(b.terrain, b.sensor);
  auto certifier = swept_to_barrier(sets);
  // The two barrier UAVs swap sides: whichever goes first, its side is open while it crosses.
  const std::vector<Point2> from = {{4.0, 1.275}, {4.0, 3.525}, {0.6, 2.4}};
  const std::vector<Point2> to = {{4.0, 3.525}, {4.0, 1.275}, {0.6, 2.4}};
  const PhaseRepair r = certified_phases(*certifier, from, to, {0, 0, 0}, 9);
  ASSERT_TRUE(r.failure);
  EXPECT_EQ(r.failure->step, 9);
  EXPECT_FALSE(r.repaired);
  EXPECT_EQ(r.phases, (std::vector<int>{0, 0, 0}));
}

TEST(CertifiedPhases, AnIdleUavGuardsTheDoorOfASwap) {
  Barrier b;
  visibility::DetectionSets sets(b.terrain, b.sensor);
  auto certifier = swept_to_barrier(sets);
  const std::vector<Point2> from = {{4.0, 1.275}, {4.0, 3.525}, {0.6, 2.4}};
  const std::vector<Point2> to = {{4.0, 3.525}, {4.0, 1.275}, {0.6, 2.4}};
  // Without an idle UAV the swap stays uncertified, as above.
  const GuardedRepair alone = certified_with_guards(*certifier, from, to, {0, 0, 0}, {0, 0, 0}, 9);
  ASSERT_TRUE(alone.phases.failure);
  EXPECT_TRUE(alone.guards.empty());
  EXPECT_EQ(alone.to, to);
  // UAV 2, waiting behind the barrier, holds one side while the other two cross.
  const GuardedRepair r = certified_with_guards(*certifier, from, to, {0, 0, 0}, {0, 0, 1}, 9);
  EXPECT_FALSE(r.phases.failure);
  EXPECT_TRUE(r.phases.repaired);
  ASSERT_EQ(r.guards, (std::vector<size_t>{2}));
  EXPECT_NEAR(r.to[2].x(), 4.0, 1.0) << "the guard hovers at the barrier";
  EXPECT_EQ(r.to[0], to[0]);
  EXPECT_EQ(r.to[1], to[1]);
  EXPECT_LT(r.phases.phases[2], std::min(r.phases.phases[0], r.phases.phases[1])) << "the guard is in place first";
  // The same transition, checked on its own, is certified: nothing rests on the repair's search.
  EXPECT_FALSE(certifier->check(r.to, r.phases.phases, 9));
}

// A free UAV (kFreePhase) sent as the guard does not fly in first: its free flight ends at its
// place, where it hovers from the start of the step, and the swap is certified with it there.
TEST(CertifiedPhases, AFreeGuardIsInPlaceBeforeTheStep) {
  Barrier b;
  visibility::DetectionSets sets(b.terrain, b.sensor);
  auto certifier = swept_to_barrier(sets);
  const std::vector<Point2> from = {{4.0, 1.275}, {4.0, 3.525}, {0.6, 2.4}};
  certifier->advance(from, {0, 0, kFreePhase});  // UAV 2 is free from now on
  EXPECT_FALSE(certifier->present(2));
  const std::vector<Point2> to = {{4.0, 3.525}, {4.0, 1.275}, {0.6, 2.4}};
  const GuardedRepair r = certified_with_guards(*certifier, from, to, {0, 0, kFreePhase}, {0, 0, 1}, 9);
  EXPECT_FALSE(r.phases.failure);
  ASSERT_EQ(r.relocated, (std::vector<size_t>{2}));
  EXPECT_EQ(r.from[2], r.to[2]) << "it does not move in the step";
  EXPECT_NEAR(r.to[2].x(), 4.0, 1.0);
  EXPECT_GE(r.phases.phases[2], 0) << "a guard is in the step's waves";
  EXPECT_FALSE(certifier->check(r.to, r.phases.phases, 9));
  EXPECT_THROW(certifier->relocate(0, {1.0, 1.0}), gs::Error) << "only a free UAV may be relocated";
}

// A barrier UAV that is to fly ahead (free from this step) leaves as the step starts, before its
// replacement has arrived: no order of the waves closes that, and no other UAV is idle. It holds
// where it is instead, for one step more, and the transition is certified.
TEST(CertifiedPhases, AUavThatWasToFlyAheadHoldsUntilItsReplacementArrives) {
  Barrier b;
  visibility::DetectionSets sets(b.terrain, b.sensor);
  auto certifier = swept_to_barrier(sets);
  const std::vector<Point2> from = {{4.0, 1.275}, {0.6, 2.4}, {4.0, 3.525}};
  certifier->check(from, {0, 0, 0});
  certifier->advance(from, {0, 0, 0});
  const std::vector<Point2> to = {{4.0, 1.275}, {4.0, 3.525}, {14.0, 2.4}};
  const std::vector<int> phases = {0, 0, kFreePhase};
  ASSERT_TRUE(certifier->check(to, phases, 5)) << "leaving at the start opens the barrier";
  ASSERT_TRUE(certified_phases(*certifier, from, to, phases, 5).failure) << "no order of the waves helps";
  const GuardedRepair r = certified_with_guards(*certifier, from, to, phases, {0, 0, 1}, 5);
  ASSERT_FALSE(r.phases.failure);
  ASSERT_EQ(r.guards, (std::vector<size_t>{2}));
  EXPECT_TRUE(r.relocated.empty()) << "it was in the cover: it holds, it is not relocated";
  EXPECT_GE(r.phases.phases[2], 0) << "it is in the step's waves, no longer free";
  EXPECT_FALSE(certifier->check(r.to, r.phases.phases, 5));
}

TEST(CertifiedPhases, CompactPhasesKeepsTheOrderAndTheFreeUavs) {
  EXPECT_EQ(compact_phases({3, kFreePhase, 1, 3, 7}), (std::vector<int>{1, kFreePhase, 0, 1, 2}));
  EXPECT_EQ(compact_phases({kFreePhase, kFreePhase}), (std::vector<int>{kFreePhase, kFreePhase}));
}

// Waves that the certificate does not need are merged; those it needs stay.
TEST(CertifiedPhases, MergedWavesKeepOnlyTheWavesTheCertificateNeeds) {
  Barrier b;
  visibility::DetectionSets sets(b.terrain, b.sensor);
  auto certifier = swept_to_barrier(sets);
  // The barrier steps on east: nothing needs an order.
  const std::vector<Point2> on = {{4.3, 1.275}, {4.3, 3.525}, {0.6, 2.4}};
  EXPECT_EQ(merged_waves(*certifier, on, {2, 0, 1}, 3), (std::vector<int>{0, 0, 0}));
  // A replacement must arrive before the UAV it replaces leaves: two waves stay.
  const std::vector<Point2> from = {{4.2, 1.275}, {4.2, 3.525}, {0.6, 2.4}};
  certifier->check(from, {0, 0, 0});
  certifier->advance(from, {0, 0, 0});
  const std::vector<Point2> to = {{4.2, 1.275}, {0.6, 2.4}, {4.2, 3.525}};
  const std::vector<int> merged = merged_waves(*certifier, to, {0, 2, 1}, 7);
  EXPECT_LT(merged[2], merged[1]);
  EXPECT_FALSE(certifier->check(to, merged, 7));
  EXPECT_EQ(*std::max_element(merged.begin(), merged.end()), 1) << "the empty wave and the one not needed went";
}

}  // namespace
}  // namespace gs::assign

// The traffic models beyond the paper's: ping-pong, random phases, pedestrians, and the
// explicit update rate of the authors' random walk.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "rtplan/framework/geometry.hpp"
#include "rtplan/framework/obstacles.hpp"
#include "test_support.hpp"

namespace rtplan {
namespace {

using testing::discObstacle;
using testing::openSquare;

TEST(PingPong, ShuttlesBetweenItsEndsAndTurnsRoundAtEach) {
  const StaticWorld world = openSquare(50.0);
  PingPongMotion m;
  m.speed = 1.0;
  m.a = {0.0, 0.0};
  m.b = {4.0, 0.0};
  DynamicObstacle obstacle(discObstacle(m.a, m), 1, world);
  double minX = 0.0;
  double maxX = 0.0;
  int reversals = 0;
  double lastVx = 1.0;
  // 20 s at 1 m/s on a 4 m shuttle: 8 legs, so 5 ends reached after the start.
  for (int tick = 0; tick < 1000; ++tick) {
    obstacle.advance(0.02, world);
    minX = std::min(minX, obstacle.position().x());
    maxX = std::max(maxX, obstacle.position().x());
    EXPECT_NEAR(obstacle.position().y(), 0.0, 1e-12);
    EXPECT_NEAR(obstacle.velocity().norm(), 1.0, 1e-9) << "tick " << tick;
    if (obstacle.velocity().x() * lastVx < 0.0) {
      ++reversals;
    }
    lastVx = obstacle.velocity().x();
  }
  EXPECT_NEAR(minX, 0.0, 1e-9);
  EXPECT_NEAR(maxX, 4.0, 1e-9);
  EXPECT_EQ(reversals, 4);  // at b (4 s), a (8 s), b (12 s), a (16 s); 20 s is b again
  EXPECT_NEAR(obstacle.position().x(), 4.0, 1e-6);
}

TEST(PingPong, RandomPhaseStartsAnywhereOnTheShuttleAndDependsOnTheSeed) {
  const StaticWorld world = openSquare(50.0);
  PingPongMotion m;
  m.a = {-2.0, 1.0};
  m.b = {6.0, 1.0};
  m.randomPhase = true;
  std::vector<double> starts;
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    const DynamicObstacle obstacle(discObstacle(m.a, m), seed, world);
    EXPECT_NEAR(obstacle.position().y(), 1.0, 1e-12);
    EXPECT_GE(obstacle.position().x(), -2.0);
    EXPECT_LE(obstacle.position().x(), 6.0);
    starts.push_back(obstacle.position().x());
  }
  // Uniform on [-2, 6]: the mean of 50 draws lies within 4 standard errors of 2.
  double mean = 0.0;
  for (const double x : starts) {
    mean += x / static_cast<double>(starts.size());
  }
  EXPECT_NEAR(mean, 2.0, 4.0 * (8.0 / std::sqrt(12.0)) / std::sqrt(50.0));
  // The same seed gives the same phase.
  EXPECT_EQ(DynamicObstacle(discObstacle(m.a, m), 7, world).position(),
            DynamicObstacle(discObstacle(m.a, m), 7, world).position());
}

TEST(Waypoints, RandomPhaseOnALoopLiesOnTheLoopAndKeepsGoingRound) {
  const StaticWorld world = openSquare(50.0);
  WaypointMotion m;
  m.speed = 2.0;
  m.points = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  m.randomPhase = true;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    DynamicObstacle obstacle(discObstacle({100, 100}, m), seed, world);
    for (int tick = 0; tick < 200; ++tick) {
      const Vec2& p = obstacle.position();
      // On the square's perimeter.
      const double toEdge = std::min(
          {std::abs(p.x()), std::abs(p.x() - 10.0), std::abs(p.y()), std::abs(p.y() - 10.0)});
      ASSERT_NEAR(toEdge, 0.0, 1e-9) << "seed " << seed << " tick " << tick;
      obstacle.advance(0.02, world);
    }
  }
}

TEST(Waypoints, OneWayRandomPhaseStopsAtTheLastPoint) {
  const StaticWorld world = openSquare(50.0);
  WaypointMotion m;
  m.speed = 1.0;
  m.points = {{5, 0}, {5, 5}};
  m.loop = false;
  m.randomPhase = true;
  DynamicObstacle obstacle(discObstacle({0, 0}, m), 3, world);
  for (int tick = 0; tick < 1000; ++tick) {
    obstacle.advance(0.02, world);
  }
  EXPECT_NEAR((obstacle.position() - Vec2(5, 5)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(obstacle.velocity().norm(), 0.0, 1e-12);
}

/// Mean of cos(heading(t) - heading(0)) over many walkers, for a time step dt.
double headingCorrelation(double dt, double t, double tau) {
  const StaticWorld world = openSquare(1e6);
  PedestrianMotion m;
  m.speed = 1.0;
  m.timeConstantS = tau;
  double sum = 0.0;
  constexpr int kWalkers = 2000;
  const int steps = static_cast<int>(std::lround(t / dt));
  for (int w = 0; w < kWalkers; ++w) {
    DynamicObstacle walker(discObstacle({0, 0}, m), static_cast<std::uint64_t>(w + 1), world);
    walker.advance(dt, world);
    const Vec2 first = walker.velocity();
    for (int i = 1; i < steps; ++i) {
      walker.advance(dt, world);
    }
    sum += first.dot(walker.velocity());  // unit speed: the cosine of the turn
  }
  return sum / kWalkers;
}

TEST(Pedestrian, HeadingDecorrelatesWithItsTimeConstantWhateverTheTimeStep) {
  // E[cos] = exp(-t / tau) = 0.368 at t = tau; 2000 walkers give a standard error near 0.016.
  const double tau = 2.0;
  const double coarse = headingCorrelation(0.05, tau, tau);
  const double fine = headingCorrelation(0.01, tau, tau);
  EXPECT_NEAR(coarse, std::exp(-1.0), 0.06);
  EXPECT_NEAR(fine, std::exp(-1.0), 0.06);
}

TEST(Pedestrian, WalksAtItsSpeedAndTurnsRoundInACorner) {
  const StaticWorld world(Box{Vec2(-3, -3), Vec2(3, 3)}, {}, {});
  PedestrianMotion m;
  m.speed = 1.5;
  DynamicObstacle walker(discObstacle({0, 0}, m), 11, world);
  for (int tick = 0; tick < 3000; ++tick) {
    walker.advance(0.02, world);
    ASSERT_GT(world.clearance(walker.position()), 0.5 - 1e-9) << "tick " << tick;
    ASSERT_LE(walker.velocity().norm(), 1.5 + 1e-9);
  }
}

TEST(RandomWalkRate, FiftyHertzAtFiftyTicksPerSecondIsTheDefaultWalk) {
  const StaticWorld world = openSquare(50.0);
  RandomWalkMotion perTick;
  RandomWalkMotion fifty;
  fifty.rateHz = 50.0;
  DynamicObstacle a(discObstacle({0, 0}, perTick), 5, world);
  DynamicObstacle b(discObstacle({0, 0}, fifty), 5, world);
  for (int tick = 0; tick < 500; ++tick) {
    a.advance(0.02, world);
    b.advance(0.02, world);
    ASSERT_EQ(a.position(), b.position()) << "tick " << tick;
  }
}

TEST(RandomWalkRate, AFasterWalkTurnsMoreOftenButCoversTheSamePathLength) {
  const StaticWorld world = openSquare(50.0);
  RandomWalkMotion fast;
  fast.rateHz = 500.0;
  DynamicObstacle walker(discObstacle({0, 0}, fast), 5, world);
  double pathLength = 0.0;
  double netAfter = 0.0;
  for (int tick = 0; tick < 500; ++tick) {
    const Vec2 before = walker.position();
    walker.advance(0.02, world);
    pathLength += (walker.position() - before).norm();
  }
  netAfter = walker.position().norm();
  // Ten updates per tick, each 2 mm at 1 m/s: the tick's chord is at most its 2 cm of path.
  EXPECT_LE(pathLength, 10.0 + 1e-9);
  EXPECT_GT(pathLength, 5.0);
  // Smoothing 0.6 at 500 Hz decorrelates within a few milliseconds: 10 s of walking ends
  // much nearer the start than the 10 m of a straight line.
  EXPECT_LT(netAfter, 3.0);
}

TEST(RandomWalkRate, ARateBelowTheTickRateCoastsBetweenUpdates) {
  const StaticWorld world = openSquare(50.0);
  RandomWalkMotion slow;
  slow.rateHz = 10.0;  // one update every 5 ticks of 0.02 s
  DynamicObstacle walker(discObstacle({0, 0}, slow), 9, world);
  std::vector<Vec2> velocities;
  for (int tick = 0; tick < 20; ++tick) {
    walker.advance(0.02, world);
    velocities.push_back(walker.velocity());
  }
  // Updates at 0.1, 0.2, ... s: ticks 4, 9, 14, 19 (0-based) change the velocity.
  for (int tick = 1; tick < 20; ++tick) {
    const bool updated = tick % 5 == 4;
    if (!updated) {
      EXPECT_EQ(velocities[static_cast<std::size_t>(tick)],
                velocities[static_cast<std::size_t>(tick - 1)])
          << "tick " << tick;
    }
  }
  EXPECT_NE(velocities[4], velocities[3]);
}

}  // namespace
}  // namespace rtplan

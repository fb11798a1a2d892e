#pragma once

// The scene as OMPL sees it: a 2-D real vector space over the world's bounds whose samplers
// draw from the trial's seed, a StateValidityChecker and a MotionValidator that are the
// scene's exact swept-disc tests (StaticWorld::isDiscFree / isSegmentFree) plus the sensed
// dynamic obstacles, and the counters of the checks made.

#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "rtplan/framework/obstacles.hpp"
#include "rtplan/framework/planner.hpp"

namespace rtplan::ompl_bridge {

Vec2 toVec(const ompl::base::State* state);
void fromVec(const Vec2& p, ompl::base::State* state);

/// The disc of `radius` at p overlaps the obstacle (touching counts, as for static geometry).
bool overlaps(const Vec2& p, double radius, const ObstacleObservation& obstacle);
/// The disc swept from a to b overlaps the obstacle where it was sensed.
bool sweepOverlaps(const Vec2& a, const Vec2& b, double radius,
                   const ObstacleObservation& obstacle);

/// What the checkers test against: the static world, the robot radius and the dynamic
/// obstacles of one solve (set before each solve; a solve plans for a frozen snapshot).
class SceneChecks {
 public:
  explicit SceneChecks(const PlanningProblem& problem) : problem_(problem) {}
  void setObstacles(std::vector<ObstacleObservation> obstacles) {
    obstacles_ = std::move(obstacles);
  }
  const std::vector<ObstacleObservation>& obstacles() const { return obstacles_; }
  bool stateFree(const Vec2& p) const;
  bool motionFree(const Vec2& a, const Vec2& b) const;

  std::uint64_t stateChecks() const { return stateChecks_; }
  std::uint64_t motionChecks() const { return motionChecks_; }

 private:
  PlanningProblem problem_;
  std::vector<ObstacleObservation> obstacles_;
  // Counted from OMPL's calls; a threaded planner (PRM's solution thread) may call them too.
  mutable std::atomic<std::uint64_t> stateChecks_{0};
  mutable std::atomic<std::uint64_t> motionChecks_{0};
};

class SceneValidityChecker final : public ompl::base::StateValidityChecker {
 public:
  SceneValidityChecker(const ompl::base::SpaceInformationPtr& si,
                       std::shared_ptr<const SceneChecks> checks);
  bool isValid(const ompl::base::State* state) const override;

 private:
  std::shared_ptr<const SceneChecks> checks_;
};

/// The exact swept-disc test, not OMPL's discretised DiscreteMotionValidator.
class SceneMotionValidator final : public ompl::base::MotionValidator {
 public:
  SceneMotionValidator(const ompl::base::SpaceInformationPtr& si,
                       std::shared_ptr<const SceneChecks> checks);
  bool checkMotion(const ompl::base::State* a, const ompl::base::State* b) const override;
  /// On failure reports the start as the last valid state (time 0): the exact test says
  /// whether the sweep is free, not where it first hits.
  bool checkMotion(const ompl::base::State* a, const ompl::base::State* b,
                   std::pair<ompl::base::State*, double>& lastValid) const override;

 private:
  std::shared_ptr<const SceneChecks> checks_;
};

/// A 2-D real vector space whose every sampler (allocStateSampler and allocDefaultStateSampler,
/// which informed samplers call) draws from its own ompl::RNG seeded from the trial's seed and
/// the sampler's allocation index, not from OMPL's process-wide seed generator.
class SeededPlane final : public ompl::base::RealVectorStateSpace {
 public:
  SeededPlane(const Box& bounds, std::uint32_t seed);
  ompl::base::StateSamplerPtr allocDefaultStateSampler() const override;
  /// The default projection is the plane itself (PlaneProjection below): OMPL 1.5's identity
  /// projection trips an Eigen assertion in Debian's build (its KPIECE, SBL, ProjEST, PDST
  /// abort there), and ours has fixed cell sizes instead of sampled ones.
  void registerProjections() override;
  std::uint32_t samplersAllocated() const { return next_.load(); }

 private:
  std::uint32_t seed_;
  mutable std::atomic<std::uint32_t> next_{0};
};

/// A seed for stream `index` derived from `seed` (splitmix64, folded to OMPL's nonzero 32 bits).
std::uint32_t deriveSeed(std::uint64_t seed, std::uint64_t index);

/// The space information of one trial: the seeded plane, the scene's checkers, set up.
ompl::base::SpaceInformationPtr makeSpaceInformation(const Box& bounds, std::uint32_t seed,
                                                     std::shared_ptr<const SceneChecks> checks);

}  // namespace rtplan::ompl_bridge

#include "ompl_world.hpp"

#include <algorithm>
#include <utility>
#include <variant>

#include <ompl/base/ProjectionEvaluator.h>

namespace rtplan::ompl_bridge {
namespace ob = ompl::base;

Vec2 toVec(const ob::State* state) {
  const auto* s = state->as<ob::RealVectorStateSpace::StateType>();
  return {s->values[0], s->values[1]};
}

void fromVec(const Vec2& p, ob::State* state) {
  auto* s = state->as<ob::RealVectorStateSpace::StateType>();
  s->values[0] = p.x();
  s->values[1] = p.y();
}

bool overlaps(const Vec2& p, double radius, const ObstacleObservation& obstacle) {
  return sweepOverlaps(p, p, radius, obstacle);
}

bool sweepOverlaps(const Vec2& a, const Vec2& b, double radius,
                   const ObstacleObservation& obstacle) {
  if (const auto* box = std::get_if<BoxShape>(&obstacle.shape)) {
    return distanceSegmentToBox(a, b, Box::fromCenter(obstacle.center, box->size)) <= radius;
  }
  const double surface =
      distanceToSegment(obstacle.center, a, b) - std::get<DiscShape>(obstacle.shape).radius;
  return surface <= radius;
}

bool SceneChecks::stateFree(const Vec2& p) const {
  ++stateChecks_;
  if (!problem_.world->isDiscFree(p, problem_.robotRadius)) {
    return false;
  }
  return std::none_of(obstacles_.begin(), obstacles_.end(), [&](const ObstacleObservation& o) {
    return overlaps(p, problem_.robotRadius, o);
  });
}

bool SceneChecks::motionFree(const Vec2& a, const Vec2& b) const {
  ++motionChecks_;
  if (!problem_.world->isSegmentFree(a, b, problem_.robotRadius)) {
    return false;
  }
  return std::none_of(obstacles_.begin(), obstacles_.end(), [&](const ObstacleObservation& o) {
    return sweepOverlaps(a, b, problem_.robotRadius, o);
  });
}

SceneValidityChecker::SceneValidityChecker(const ob::SpaceInformationPtr& si,
                                           std::shared_ptr<const SceneChecks> checks)
    : ob::StateValidityChecker(si), checks_(std::move(checks)) {}

bool SceneValidityChecker::isValid(const ob::State* state) const {
  return checks_->stateFree(toVec(state));
}

SceneMotionValidator::SceneMotionValidator(const ob::SpaceInformationPtr& si,
                                           std::shared_ptr<const SceneChecks> checks)
    : ob::MotionValidator(si), checks_(std::move(checks)) {}

bool SceneMotionValidator::checkMotion(const ob::State* a, const ob::State* b) const {
  const bool free = checks_->motionFree(toVec(a), toVec(b));
  free ? ++valid_ : ++invalid_;
  return free;
}

bool SceneMotionValidator::checkMotion(const ob::State* a, const ob::State* b,
                                       std::pair<ob::State*, double>& lastValid) const {
  const bool free = checkMotion(a, b);
  if (!free) {
    if (lastValid.first != nullptr) {
      si_->copyState(lastValid.first, a);
    }
    lastValid.second = 0.0;
  }
  return free;
}

namespace {
/// The plane's sampler: OMPL's uniform real-vector sampler with a local seed.
class SeededSampler final : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint32_t seed)
      : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};
}  // namespace

namespace {
/// (x, y) itself, in cells of 1/20 of the bounds' extent per axis (OMPL's rule for real
/// vector projections).
class PlaneProjection final : public ob::ProjectionEvaluator {
 public:
  explicit PlaneProjection(const ob::RealVectorStateSpace* space)
      : ob::ProjectionEvaluator(space), plane_(space->getBounds()) {
    setBounds(plane_);  // known: OMPL would otherwise estimate them by sampling
  }
  unsigned int getDimension() const override { return 2; }
  void defaultCellSizes() override {
    cellSizes_ = {(plane_.high[0] - plane_.low[0]) / 20.0, (plane_.high[1] - plane_.low[1]) / 20.0};
  }
  void project(const ob::State* state, Eigen::Ref<Eigen::VectorXd> projection) const override {
    const auto* s = state->as<ob::RealVectorStateSpace::StateType>();
    projection(0) = s->values[0];
    projection(1) = s->values[1];
  }

 private:
  ob::RealVectorBounds plane_;
};
}  // namespace

void SeededPlane::registerProjections() {
  registerDefaultProjection(std::make_shared<PlaneProjection>(this));
}

std::uint32_t deriveSeed(std::uint64_t seed, std::uint64_t index) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (index + 1);
  z = (z ^ (z >> 30U)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27U)) * 0x94D049BB133111EBULL;
  z ^= z >> 31U;
  const auto folded = static_cast<std::uint32_t>(z ^ (z >> 32U));
  return folded == 0 ? 1U : folded;
}

SeededPlane::SeededPlane(const Box& bounds, std::uint32_t seed)
    : ob::RealVectorStateSpace(2), seed_(seed) {
  ob::RealVectorBounds b(2);
  b.setLow(0, bounds.min.x());
  b.setLow(1, bounds.min.y());
  b.setHigh(0, bounds.max.x());
  b.setHigh(1, bounds.max.y());
  setBounds(b);
}

ob::StateSamplerPtr SeededPlane::allocDefaultStateSampler() const {
  return std::make_shared<SeededSampler>(this, deriveSeed(seed_, next_++));
}

ob::SpaceInformationPtr makeSpaceInformation(const Box& bounds, std::uint32_t seed,
                                             std::shared_ptr<const SceneChecks> checks) {
  auto space = std::make_shared<SeededPlane>(bounds, seed);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<SceneValidityChecker>(si, checks));
  si->setMotionValidator(std::make_shared<SceneMotionValidator>(si, std::move(checks)));
  si->setup();
  return si;
}

}  // namespace rtplan::ompl_bridge

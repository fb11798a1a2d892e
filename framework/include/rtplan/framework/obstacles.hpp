#pragma once

#include <string>
#include <variant>
#include <vector>

#include "rtplan/framework/geometry.hpp"
#include "rtplan/framework/rng.hpp"
#include "rtplan/framework/world.hpp"

namespace rtplan {

/// Shape of a dynamic obstacle, centred at its position.
struct DiscShape {
  double radius = 0.5;
};
struct BoxShape {
  Vec2 size{1.0, 1.0};
};
using ObstacleShape = std::variant<DiscShape, BoxShape>;

/// The maze's RandomMotion: per tick u = ((n_x - 1000)/1000, (n_z - 1000)/1000) with integers
/// n drawn from [0, 1999], v = (1 - s) u + s v, renormalised to `speed` (scenes.md 6.1). The
/// reference advanced it once per rendered frame (several hundred per second in the authors'
/// runs); by default we advance it once per tick, which at dt = 0.02 s makes the obstacles
/// more mobile than the authors' (docs/scenario-format.md, "Walk rate").
struct RandomWalkMotion {
  double speed = 1.0;
  double smoothing = 0.6;
  /// Updates of the walk per second; 0 = one per tick (the default). With a rate, a tick
  /// holds the updates whose instants k / rateHz fall in it, each moving the obstacle for
  /// its share of the tick; a tick without one keeps the last velocity.
  double rateHz = 0.0;
};
/// The mine trucks' linearMotion: constant velocity, never reversing (scenes.md 6.2). With
/// `crossCenter` the sign along `direction` is chosen so that the obstacle moves toward the
/// far half of the world: +direction when it starts below the world centre, else -direction.
struct StraightLineMotion {
  double speed = 2.0;
  Vec2 direction{0.0, 1.0};
  bool crossCenter = false;
};
/// horizontalMotion of the example scene: constant speed along `direction`, reversing at every
/// contact with static geometry (scenes.md 6.3).
struct BackAndForthMotion {
  double speed = 2.0;
  Vec2 direction{1.0, 0.0};
  /// Start toward -direction when the start lies on the positive side of the world centre.
  bool towardCenter = true;
};
/// Visits `points` in order at constant speed; then loops back to the first point, or, without
/// `loop` (one way), stays at the last one.
struct WaypointMotion {
  double speed = 1.0;
  std::vector<Vec2> points;
  bool loop = true;
  /// Each trial starts at a point drawn uniformly along the route (by arc length, from the
  /// obstacle's own stream) instead of at the obstacle's `start`: on the closed loop through
  /// `points`, or, one way, on the polyline start -> points.
  bool randomPhase = false;
};
/// Shuttles between `a` and `b` at constant speed, turning round at each end; it starts at
/// `a` (heading for `b`), or with `randomPhase` anywhere on the shuttle's cycle.
struct PingPongMotion {
  double speed = 1.0;
  Vec2 a{0.0, 0.0};
  Vec2 b{1.0, 0.0};
  bool randomPhase = false;
};
/// A pedestrian: constant walking speed, with a heading that diffuses like a Brownian motion
/// so that the direction correlation decays as exp(-t / timeConstantS), whatever dt is. The
/// initial heading is uniform; a wall that stops the walker turns it round.
struct PedestrianMotion {
  double speed = 1.2;
  double timeConstantS = 2.0;
};
using MotionModel = std::variant<RandomWalkMotion, StraightLineMotion, BackAndForthMotion,
                                 WaypointMotion, PingPongMotion, PedestrianMotion>;
/// The motion model's name in the scenario format ("random_walk", "ping_pong", ...).
std::string_view motionModelName(const MotionModel& motion);
/// "disc" or "box".
std::string_view shapeName(const ObstacleShape& shape);

/// A dynamic obstacle as a scenario declares it.
struct DynamicObstacleSpec {
  std::string name;
  ObstacleShape shape = DiscShape{};
  Vec2 start{0.0, 0.0};
  /// When not empty, one of these replaces `start` at the beginning of each trial, drawn from
  /// the obstacle's own random stream (the trucks' start rows).
  std::vector<Vec2> startChoices;
  MotionModel motion = RandomWalkMotion{};
  /// Mixed into the obstacle's stream seed (the scenes' per-sphere seeds 1..4).
  std::uint64_t seed = 0;
  /// Whether static geometry stops it (Unity physics); a stopped obstacle slides along walls.
  bool collidesWithStatic = true;
};

/// What a planner is told about an obstacle it senses.
struct ObstacleObservation {
  Vec2 center;
  Vec2 velocity;
  ObstacleShape shape;
};

/// A dynamic obstacle during a trial: its state and its own random stream.
class DynamicObstacle {
 public:
  DynamicObstacle(const DynamicObstacleSpec& spec, std::uint64_t streamSeed,
                  const StaticWorld& world);

  /// Moves the obstacle by one tick of length dt.
  void advance(double dt, const StaticWorld& world);
  /// The motion model as the scenario declares it.
  const MotionModel& motion() const { return spec_.motion; }

  const Vec2& position() const { return position_; }
  const Vec2& velocity() const { return velocity_; }
  const ObstacleShape& shape() const { return spec_.shape; }
  const std::string& name() const { return spec_.name; }
  /// Distance from p to the obstacle's surface (negative inside).
  double surfaceDistance(const Vec2& p) const;
  ObstacleObservation observe() const { return {position_, velocity_, spec_.shape}; }

 private:
  /// The velocity the model chooses for a step of dt; a random walk without `redraw` keeps
  /// its last velocity (a tick between two updates of a rated walk).
  Vec2 desiredVelocity(double dt, bool redraw = true);
  Vec2 followRoute(double speed, double dt);
  void placeOnRoute(bool closed);
  bool fits(const Vec2& center, const StaticWorld& world) const;
  /// Moves by one step of length h with the velocity the motion model chooses.
  void move(double h, const StaticWorld& world, bool redraw = true);

  DynamicObstacleSpec spec_;
  Rng rng_;
  Vec2 position_;
  Vec2 velocity_{0.0, 0.0};
  Vec2 memory_{0.0, 0.0};    // RandomWalk's smoothed velocity
  double sign_ = 1.0;        // StraightLine / BackAndForth direction sign
  std::vector<Vec2> route_;  // Waypoint and PingPong: the points visited in turn
  bool routeLoops_ = true;
  std::size_t nextWaypoint_ = 0;
  double heading_ = 0.0;   // Pedestrian [rad]
  std::int64_t tick_ = 0;  // RandomWalk with a rate: ticks advanced so far
};

}  // namespace rtplan

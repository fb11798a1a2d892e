// time_check (ours, docs/rt-fmt-safe.md "Time check"): before the robot follows a plan, follow it
// in time. The robot drives the path at robot_speed; every sensed obstacle moves on at its
// observed velocity. Blocking asks where an obstacle is (or, with prediction, may soon be);
// this asks whether it will be there when the robot is, so that the robot waits for a truck
// to cross instead of driving into its path or around it.
//
// The check is exact for straight motion: while the robot drives from a to b during
// [t0, t1], its position relative to an obstacle moving at velocity u is a - u t0 -> b - u t1,
// a straight segment, so the closest approach is one segment-to-footprint distance.
#include <algorithm>
#include <cmath>

#include "rt_fmt/rt_fmt.hpp"
#include "rt_fmt/rt_fmt_blocking.hpp"
#include "rtplan/framework/robot_motion.hpp"

namespace rtplan::planners {

namespace {
/// Observations of one obstacle in consecutive contexts are closer than this [m]: an obstacle
/// would need 50 m/s to move farther in a 0.02 s tick.
constexpr double kTrackGate = 1.0;
}  // namespace

void RtFmt::trackObstacles(const std::vector<ObstacleObservation>& observed) {
  // The planner is told where obstacles are, not which is which: each observation continues
  // the nearest unclaimed track of the last context within kTrackGate (in observation order,
  // so deterministic). A track's steady run goes on while its velocity stays within
  // predictable_tolerance of the velocity the run began with.
  nextTracks_.clear();
  const double weight = 1.0 / static_cast<double>(params_.mobilityContexts);
  trackTaken_.assign(tracks_.size(), 0);
  for (const ObstacleObservation& o : observed) {
    std::size_t best = tracks_.size();
    double bestDistance = kTrackGate;
    for (std::size_t j = 0; j < tracks_.size(); ++j) {
      const double d = (tracks_[j].center - o.center).norm();
      if (trackTaken_[j] == 0 && d < bestDistance) {
        bestDistance = d;
        best = j;
      }
    }
    ObstacleTrack track{o.center, o.velocity, 1, o.velocity};
    if (best < tracks_.size()) {
      trackTaken_[best] = 1;
      const ObstacleTrack& before = tracks_[best];
      track.meanVelocity = before.meanVelocity + (o.velocity - before.meanVelocity) * weight;
      if ((o.velocity - before.runVelocity).norm() <= params_.predictableTolerance) {
        track.runVelocity = before.runVelocity;
        track.runLength = before.runLength + 1;
      }
      track.everPredictable = before.everPredictable;
    }
    track.everPredictable = track.everPredictable || track.runLength >= params_.predictableAfter;
    nextTracks_.push_back(track);
  }
  tracks_.swap(nextTracks_);
}

bool RtFmt::predictable(std::size_t obstacle) const {
  return params_.predictableAfter == 0 || tracks_[obstacle].runLength >= params_.predictableAfter;
}

double RtFmt::blockingRadiusOf(std::size_t obstacle) const {
  // blocking_radius_rule=obstacle: contact distance plus a margin, the wider erratic_margin
  // for an obstacle time_check cannot predict. Nodes outside r_b can still be joined by an
  // edge (at most r_n long) that passes closer to the centre, by up to its half-length across:
  // r_b = sqrt(clear^2 + (r_n / 2)^2) keeps every such edge at least `clear` from it.
  if (params_.blockingRadiusRule == BlockingRadiusRule::kScene) {
    return params_.blockingRadius;
  }
  const bool erratic = params_.timeCheck == TimeCheck::kOn && !predictable(obstacle);
  const double margin = erratic ? params_.erraticMargin +
                                      params_.erraticReachS * tracks_[obstacle].meanVelocity.norm()
                                : params_.blockingMargin;
  const double clear =
      problem_.robotRadius + circumradius(sensedObstacles_[obstacle].shape) + margin;
  return std::hypot(clear, 0.5 * radius_);
}

double RtFmt::edgeClearanceOf(std::size_t obstacle) const {
  const double rb = blockingRadiusOf(obstacle);
  const double halfEdge = 0.5 * radius_;
  return rb > halfEdge ? std::sqrt(rb * rb - halfEdge * halfEdge) : 0.0;
}

void RtFmt::blockingCentresOf(std::size_t obstacle, std::vector<Vec2>& centres) const {
  blockingCentres(sensedObstacles_[obstacle], params_, blockingRadiusOf(obstacle),
                  params_.predictiveBlocking == PredictiveBlocking::kOn, centres);
}

std::size_t RtFmt::predictableSensed() const {
  std::size_t n = 0;
  for (std::size_t i = 0; i < sensedObstacles_.size(); ++i) {
    n += predictable(i) ? 1U : 0U;
  }
  return n;
}

bool RtFmt::predictableMoverSensed() const {
  for (std::size_t i = 0; i < sensedObstacles_.size(); ++i) {
    if (predictable(i) && sensedObstacles_[i].velocity.norm() > params_.predictableTolerance) {
      return true;
    }
  }
  return false;
}

bool RtFmt::legClear(const Vec2& a, const Vec2& b, double t0, double t1) const {
  // Only the predictable obstacles: the prediction of one that keeps turning says little
  // (measured: trusting the maze's random walkers, predictable_after=0, costs +54.9 % over
  // Experiment 2 instead of +8.2 %), and blocking, the edge guard and evasion look after it.
  const double keep = problem_.robotRadius + params_.timeCheckMargin;
  for (std::size_t i = 0; i < sensedObstacles_.size(); ++i) {
    const ObstacleObservation& o = sensedObstacles_[i];
    if (predictable(i) && segmentDistanceToFootprint(a - o.velocity * t0, b - o.velocity * t1,
                                                     o.center, o.shape) < keep) {
      return false;
    }
  }
  return true;
}

bool RtFmt::timedClear(const std::vector<Vec2>& points, double standUntil) const {
  const double horizon = params_.timeCheckHorizonS;
  const double speed = params_.robotSpeed;
  double t = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) {
    const Vec2& a = points[i - 1];
    const Vec2& b = points[i];
    const double t1 = t + (b - a).norm() / speed;
    if (t1 >= horizon) {
      // The horizon ends on this leg: check it up to where the robot is then.
      const Vec2 end = a + (b - a) * ((horizon - t) / (t1 - t));
      return legClear(a, end, t, horizon);
    }
    if (!legClear(a, b, t, t1)) {
      return false;
    }
    t = t1;
  }
  const Vec2& last = points.back();
  return standsClear(points.size() >= 2 ? points[points.size() - 2] : last, last, t,
                     std::max(horizon, standUntil));
}

bool RtFmt::standsClear(const Vec2& from, const Vec2& node, double t0, double t1) const {
  // Where the robot stops on its way from `from`, and at the node itself.
  const Vec2 stop = stopPoint(from, node);
  return legClear(stop, stop, t0, t1) && (stop == node || legClear(node, node, t0, t1));
}

Vec2 RtFmt::stopPoint(const Vec2& from, const Vec2& to) const {
  // The motion model stops the robot once it is within steerStopDistance of the point it
  // steers to, so it stands that far short of `to` on the way from `from` (or at `from`, if
  // that is already within the distance). A robot standing 0.72 m short of a refuge that was
  // clear by 0.04 m stood in a truck's lane and was hit (mine Exp 3, 4500 samples, seed
  // 3488345251780908779): the check had tested the refuge node, not where the robot stood.
  const Vec2 offset = from - to;
  const double distance = offset.norm();
  const double stop = steerStopDistance(problem_.robotRadius);
  return distance <= stop ? from : Vec2(to + offset * (stop / distance));
}

const std::vector<Vec2>& RtFmt::wayAhead(std::size_t first) {
  // From where the robot is through path_[first], path_[first + 1], ... up to the first node
  // beyond the horizon's reach (the rest lies beyond the horizon).
  const double reach = params_.robotSpeed * params_.timeCheckHorizonS;
  timedPoints_.assign(1, robot_);
  double length = 0.0;
  for (std::size_t i = first; i < path_.size() && length <= reach; ++i) {
    length += (position_[path_[i]] - timedPoints_.back()).norm();
    timedPoints_.push_back(position_[path_[i]]);
  }
  return timedPoints_;
}

RtFmt::TimeCheckResult RtFmt::applyTimeCheck() {
  if (timedClear(wayAhead(0), params_.timeCheckHorizonS)) {
    return TimeCheckResult::kClear;
  }
  // A conflict ahead: wait at the root if the root stays clear, else go to a refuge.
  timedPoints_.assign({robot_, position_[root_]});
  if (timedClear(timedPoints_, params_.timeCheckStandS)) {
    path_.resize(1);
    ++timeCheckWaits_;
    return TimeCheckResult::kChanged;
  }
  const std::int32_t refuge = findRefuge();
  if (refuge == kNone) {
    path_.resize(1);  // not into the conflict: evasion steps away if it can
    return TimeCheckResult::kNoAnswer;
  }
  path_ = pathToRoot(static_cast<Id>(refuge));
  ++refugeMoves_;
  return TimeCheckResult::kChanged;
}

std::int32_t RtFmt::findRefuge() {
  // Best-first over the tree from the root by arrival time (the robot first reaches the
  // root), along edges it drives clear of every obstacle: the first node it can also stand
  // at, clear until the horizon, is the nearest refuge. Dynamic blocking is ignored here, as
  // the timed clearance is the sharper test; the tree's edges are free of static obstacles.
  // At most refuge_search_nodes nodes are expanded: bounded work, whatever the tree's size.
  const double horizon = params_.timeCheckHorizonS;
  const double speed = params_.robotSpeed;
  const double atRoot = (position_[root_] - robot_).norm() / speed;
  if (atRoot >= horizon || !legClear(robot_, position_[root_], 0.0, atRoot)) {
    return kNone;
  }
  const auto later = [&](const RefugeItem& a, const RefugeItem& b) {
    return a.time != b.time ? a.time > b.time : drawBefore(b.node, a.node);  // ties by draw id
  };
  refugeHeap_.assign(1, RefugeItem{atRoot, root_});
  for (std::int64_t visited = 0; !refugeHeap_.empty() && visited < params_.refugeSearchNodes;
       ++visited) {
    std::pop_heap(refugeHeap_.begin(), refugeHeap_.end(), later);
    const RefugeItem item = refugeHeap_.back();
    refugeHeap_.pop_back();
    const Vec2& here = position_[item.node];
    if (item.node != root_ && standsClear(position_[static_cast<Id>(parent_[item.node])], here,
                                          item.time, std::max(horizon, params_.timeCheckStandS))) {
      return static_cast<std::int32_t>(item.node);
    }
    for (Id c : children_.of(item.node)) {
      const double arrival = item.time + edge(item.node, c) / speed;
      if (arrival < horizon && legClear(here, position_[c], item.time, arrival)) {
        refugeHeap_.push_back({arrival, c});
        std::push_heap(refugeHeap_.begin(), refugeHeap_.end(), later);
      }
    }
  }
  return kNone;
}

}  // namespace rtplan::planners

#include "rtplan/metrics/trial_replay.hpp"

#include <cmath>
#include <variant>

#include "replay_page_assets.hpp"
#include "rtplan/framework/record_json.hpp"

namespace rtplan::metrics {
namespace {

using Json = nlohmann::json;

std::int64_t fixed(double metres, double scale = kReplayScale) {
  return static_cast<std::int64_t>(std::llround(metres * scale));
}

Json point(const Vec2& p) { return Json::array({fixed(p.x()), fixed(p.y())}); }

/// Ids whose order does not matter (flag flips, removals), sorted and written as gaps: the
/// first id, then each id minus the one before. Small numbers are short: in the 4500-sample
/// maze Experiment 3 trial of rt_fmt this halves the blocked-flag changes, most of the file.
Json gapCoded(std::vector<std::int64_t> ids) {
  std::sort(ids.begin(), ids.end());
  Json out = Json::array();
  std::int64_t previous = 0;
  for (const std::int64_t id : ids) {
    out.push_back(id - previous);
    previous = id;
  }
  return out;
}

std::string_view obstacleShapeName(const ObstacleShape& shape) {
  return std::holds_alternative<BoxShape>(shape) ? "box" : "disc";
}

/// The scene as drawn: bounds, boxes, circles, start, goals, robot, the dynamic obstacles.
Json sceneJson(const Scenario& scenario) {
  const StaticWorld& world = *scenario.world;
  Json boxes = Json::array();
  for (const Box& box : world.boxes()) {
    boxes.push_back(
        {fixed(box.min.x()), fixed(box.min.y()), fixed(box.max.x()), fixed(box.max.y())});
  }
  Json circles = Json::array();
  for (const Circle& circle : world.circles()) {
    circles.push_back({fixed(circle.center.x()), fixed(circle.center.y()), fixed(circle.radius)});
  }
  Json goals = Json::array();
  for (const GoalStop& stop : goalSequence(scenario)) {
    goals.push_back(point(stop.position));
  }
  Json obstacles = Json::array();
  for (const DynamicObstacleSpec& spec : scenario.dynamicObstacles) {
    Json o = {{"name", spec.name}, {"shape", obstacleShapeName(spec.shape)}};
    if (const auto* box = std::get_if<BoxShape>(&spec.shape)) {
      o["size"] = {fixed(box->size.x()), fixed(box->size.y())};
    } else {
      o["radius"] = fixed(std::get<DiscShape>(spec.shape).radius);
    }
    obstacles.push_back(o);
  }
  const Box& b = world.bounds();
  return {{"name", scenario.name},
          {"bounds", {fixed(b.min.x()), fixed(b.min.y()), fixed(b.max.x()), fixed(b.max.y())}},
          {"boxes", boxes},
          {"circles", circles},
          {"start", point(scenario.start)},
          {"goals", goals},
          {"robot_radius", fixed(scenario.robot.radius)},
          {"goal_tolerance", fixed(scenario.goalTolerance)},
          {"sensing_range", fixed(scenario.sensingRange)},
          {"obstacles", obstacles}};
}

}  // namespace

ReplayRecorder::ReplayRecorder(const Scenario& scenario)
    : scenario_(scenario), robotBefore_(scenario.start) {
  for (const char* key : {"cpu_us", "status", "tree_size", "obstacles", "sensed", "path", "tree"}) {
    frames_[key] = Json::array();
  }
}

void ReplayRecorder::observe(const TrialSimulation& simulation) {
  const Planner& planner = simulation.planner();
  const Plan& plan = planner.currentPlan();
  robot_.push_back(fixed(simulation.robot().x(), kReplayRobotScale));
  robot_.push_back(fixed(simulation.robot().y(), kReplayRobotScale));
  frames_["cpu_us"].push_back(std::llround(1e6 * simulation.lastTickCpuS()));
  frames_["status"].push_back(static_cast<int>(plan.status));
  frames_["tree_size"].push_back(planner.treeSize());
  // The obstacles the planner was told about this tick: centre within r_o of the robot as it
  // stood when the tick began (TrialSimulation::step).
  Json positions = Json::array();
  Json sensed = Json::array();
  const std::vector<DynamicObstacle>& obstacles = simulation.obstacles();
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    positions.push_back(fixed(obstacles[i].position().x()));
    positions.push_back(fixed(obstacles[i].position().y()));
    if ((obstacles[i].position() - robotBefore_).norm() < scenario_.sensingRange) {
      sensed.push_back(i);
    }
  }
  frames_["obstacles"].push_back(std::move(positions));
  frames_["sensed"].push_back(std::move(sensed));
  frames_["path"].push_back(pathFrame(plan.driveBegin(), plan.driveEnd()));
  Json events = Json::object();
  observeTree(planner, events);
  frames_["tree"].push_back(std::move(events));
  robotBefore_ = simulation.robot();
}

Json ReplayRecorder::pathFrame(const Vec2* begin, const Vec2* end) {
  // The waypoints the robot drives through (from Plan::steerTo). 0: as the tick before;
  // k > 0: the tick before's without its first k waypoints (the root moved on); else the
  // whole path.
  std::vector<std::int64_t> path;
  path.reserve(2 * static_cast<std::size_t>(end - begin));
  for (const Vec2* w = begin; w != end; ++w) {
    path.push_back(fixed(w->x()));
    path.push_back(fixed(w->y()));
  }
  Json frame;
  if (path.size() <= previousPath_.size() &&
      std::equal(path.begin(), path.end(),
                 previousPath_.end() - static_cast<std::ptrdiff_t>(path.size()))) {
    frame = (previousPath_.size() - path.size()) / 2;
  } else {
    frame = path;
  }
  previousPath_ = std::move(path);
  return frame;
}

void ReplayRecorder::observeTree(const Planner& planner, Json& events) {
  const TreeObservable* observable = treeObservable(planner);
  if (observable == nullptr) {
    return;
  }
  hasTree_ = true;
  if (&planner != planner_) {
    replayId_.clear();  // a planner set up afresh: its nodes are new ones
    planner_ = &planner;
  }
  observed_.clear();
  observable->observeTree(observed_);
  ++stamp_;
  // First every newcomer gets its replay id (in observation order), so that a parent added
  // in the same tick is known when its children are written.
  const auto newId = static_cast<std::int64_t>(nodes_.size());
  for (const ObservedNode& node : observed_) {
    if (node.id >= replayId_.size()) {
      replayId_.resize(node.id + std::size_t{1}, -1);
    }
    std::int64_t& id = replayId_[node.id];
    if (id < 0 || !nodes_[static_cast<std::size_t>(id)].present) {
      id = static_cast<std::int64_t>(nodes_.size());  // a node that left and came back is new
      nodes_.push_back({-2, node.blocked, true});
      seenStamp_.push_back(0);
    }
    seenStamp_[static_cast<std::size_t>(id)] = stamp_;
  }
  const auto parentOf = [this](std::int64_t plannerParent) -> std::int64_t {
    if (plannerParent < 0 || static_cast<std::size_t>(plannerParent) >= replayId_.size()) {
      return -1;
    }
    const std::int64_t id = replayId_[static_cast<std::size_t>(plannerParent)];
    return id >= 0 && seenStamp_[static_cast<std::size_t>(id)] == stamp_ ? id : -1;
  };
  Json added = Json::array();
  Json reparented = Json::array();
  std::vector<std::int64_t> flipped;
  for (const ObservedNode& node : observed_) {
    const std::int64_t id = replayId_[node.id];
    Node& state = nodes_[static_cast<std::size_t>(id)];
    const std::int64_t parent = parentOf(node.parent);
    if (id >= newId) {
      added.push_back(fixed(node.position.x()));
      added.push_back(fixed(node.position.y()));
      added.push_back(parent);
      added.push_back(node.blocked ? 1 : 0);
    } else {
      if (parent != state.parent) {
        reparented.push_back(id);
        reparented.push_back(parent);
      }
      if (node.blocked != state.blocked) {
        flipped.push_back(id);
      }
    }
    state.parent = parent;
    state.blocked = node.blocked;
  }
  std::vector<std::int64_t> removed;
  for (std::size_t id = 0; id < nodes_.size(); ++id) {
    if (nodes_[id].present && seenStamp_[id] != stamp_) {
      nodes_[id].present = false;
      removed.push_back(static_cast<std::int64_t>(id));
    }
  }
  // Short keys: a 4500-node tree over thousands of ticks (docs/replay.md, sizes).
  if (!added.empty()) {
    events["a"] = std::move(added);
  }
  if (!reparented.empty()) {
    events["p"] = std::move(reparented);
  }
  if (!flipped.empty()) {
    events["b"] = gapCoded(std::move(flipped));
  }
  if (!removed.empty()) {
    events["r"] = gapCoded(std::move(removed));
  }
}

Json ReplayRecorder::data(const TrialResult& result) const {
  Json frames = frames_;
  frames["robot"] = robot_;
  Json record = toJson(result.record);
  // Seeds exceed 2^53, which JavaScript numbers do not hold: the page shows these strings.
  Json seeds = {{"seed", std::to_string(result.record.seed)},
                {"planner_seed", std::to_string(result.record.plannerSeed)}};
  double blockingRadius = 0.0;
  if (const auto it = result.record.params.find("blocking_radius");
      it != result.record.params.end() && std::holds_alternative<double>(it->second)) {
    blockingRadius = std::get<double>(it->second);
  }
  return {{"format", "rtplan-replay/1"},
          {"scale", kReplayScale},
          {"robot_scale", kReplayRobotScale},
          {"dt", result.record.dt},
          {"statuses", {"planning", "local_path", "global_path", "solved", "failed"}},
          {"has_tree", hasTree_},
          {"blocking_radius", fixed(blockingRadius)},
          {"scene", sceneJson(scenario_)},
          {"record", record},
          {"seeds", seeds},
          {"frames", frames}};
}

std::string renderReplayPage(const Json& data) {
  std::string json = data.dump(-1, ' ', false, Json::error_handler_t::replace);
  // Inside <script>, "</" could end the element early; "<\/" reads as the same JSON string.
  std::string safe;
  safe.reserve(json.size());
  for (std::size_t i = 0; i < json.size(); ++i) {
    safe += json[i];
    if (json[i] == '<' && i + 1 < json.size() && json[i + 1] == '/') {
      safe += '\\';
    }
  }
  std::string page = detail::replayPageHtml();
  const auto replace = [&page](std::string_view marker, const std::string& text) {
    for (std::size_t at = page.find(marker); at != std::string::npos;
         at = page.find(marker, at + text.size())) {
      page.replace(at, marker.size(), text);
    }
  };
  const std::string title = data["record"].value("planner", "") + " on " +
                            data["record"].value("scenario", "") + ", seed " +
                            data["seeds"].value("seed", "");
  std::string escapedTitle;
  for (const char c : title) {
    escapedTitle += c == '<'   ? std::string("&lt;")
                    : c == '&' ? std::string("&amp;")
                               : std::string(1, c);
  }
  replace("@TITLE@", escapedTitle);
  replace("@STYLE@", detail::replayPageCss());
  replace("@SCRIPT@", detail::replayPageJs());
  replace("@DATA@", safe);
  return page;
}

ReplayedTrial runTrialWithReplay(const Scenario& scenario, const PlannerEntry& planner,
                                 const TrialConfig& config) {
  TrialSimulation simulation(scenario, planner, config);
  ReplayRecorder recorder(scenario);
  while (!simulation.finished()) {
    simulation.step();
    recorder.observe(simulation);
  }
  ReplayedTrial out;
  out.result = simulation.result();
  out.page = renderReplayPage(recorder.data(out.result));
  return out;
}

}  // namespace rtplan::metrics

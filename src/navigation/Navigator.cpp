#include "wmrnav/navigation/Navigator.h"

#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <random>

#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/control/ControllerFactory.h"
#include "wmrnav/core/Angle.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/navigation/DStarLite.h"
#include "wmrnav/navigation/KnownMap.h"
#include "wmrnav/navigation/MovingObstacles.h"
#include "wmrnav/navigation/SafetyLayer.h"
#include "wmrnav/navigation/SpeedGovernor.h"
#include "wmrnav/robot/DiffDrive.h"

namespace wmrnav {
namespace {

using Vec = Eigen::Vector2d;

double cpuNow() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double cross(const Vec& a, const Vec& b, const Vec& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

bool segmentsCross(const Vec& a, const Vec& b, const Vec& c, const Vec& d) {
  const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
  return ((d1 > 0) != (d2 > 0) || d1 == 0 || d2 == 0) &&
         ((d3 > 0) != (d4 > 0) || d3 == 0 || d4 == 0) &&
         std::min(a.x(), b.x()) <= std::max(c.x(), d.x()) &&
         std::min(c.x(), d.x()) <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= std::max(c.y(), d.y()) &&
         std::min(c.y(), d.y()) <= std::max(a.y(), b.y());
}

/// Distance between two simple polygons, 0 when they touch or overlap. For disjoint polygons
/// the minimum is attained at a vertex of one of them.
double polygonDistance(const Polygon& a, const Polygon& b) {
  const auto& A = a.vertices();
  const auto& B = b.vertices();
  for (std::size_t i = 0; i < A.size(); ++i)
    for (std::size_t j = 0; j < B.size(); ++j)
      if (segmentsCross(A[i], A[(i + 1) % A.size()], B[j], B[(j + 1) % B.size()])) return 0.0;
  if (b.contains(A[0]) || a.contains(B[0])) return 0.0;
  double d = std::numeric_limits<double>::infinity();
  for (const Vec& p : A) d = std::min(d, b.boundaryDistance(p));
  for (const Vec& p : B) d = std::min(d, a.boundaryDistance(p));
  return d;
}

double bearingOk(const Pose2& robot, const Vec& p, double fov) {
  if (fov >= 2.0 * kPi - 1e-3) return true;
  const double b = std::atan2(p.y() - robot.y, p.x() - robot.x);
  return std::abs(angleDiff(b, robot.yaw)) <= 0.5 * fov;
}

class Loop {
 public:
  Loop(const DynamicScenario& sc, const NavigatorOptions& o)
      : sc_(sc),
        o_(o),
        trueWorld_(sc.trueStaticScene()),
        map_(sc.scene, o.resolution,
             (sc.scene.robot.isPoint() ? 0.0 : sc.scene.robot.footprint.circumscribedRadius()) +
                 o.safetyMargin),
        dstar_(map_.width(), map_.height(), map_.blocked()),
        obstacles_(sc.moving, o.seed),
        tracker_(trackerParams(sc)),
        governor_(o.governorFll),
        drive_(sc.scene.robot),
        rng_(o.seed * 7919 + 3),
        revealed_(sc.unknown.size(), false),
        safety_(
            o, drive_, tracker_, [this](const Track& tr) { return planningTrack(tr); },
            [this](const std::string& what, double t) { fallback(what, t); }) {
    controller_ = makeController(o.controller, sc.scene.robot);
    TrackerOptions to = controller_->trackerOptions();
    to.alignFinalYaw = false;  // the navigation goal is a position (goalTolerance)
    controller_->setTrackerOptions(to);
    vnom_ = o.nominalSpeed > 0.0 ? o.nominalSpeed : controller_->nominalSpeed();
    rr_ = sc.scene.robot.isPoint() ? 0.0 : sc.scene.robot.footprint.circumscribedRadius();
    safety_.setRobot(vnom_, rr_);
  }

  NavResult run();

 private:
  static TrackerParams trackerParams(const DynamicScenario& sc) {
    TrackerParams p;
    p.measurementNoise = std::max(sc.sensor.noise, 1e-3);
    p.maxCoast = std::max(1.0, 3.0 / sc.sensor.rate);
    return p;
  }
  void sense(double t, const Pose2& pose);
  bool replan(double t, const Pose2& pose);
  bool solveWith(const std::vector<std::pair<Vec, double>>& discs);
  void applyChanges(const std::vector<DStarLite::Cell>& changed) {
    for (const auto& c : changed) dstar_.setBlocked(c.x, c.y, map_.isBlocked(c.x, c.y));
  }
  std::vector<Vec> pull(const std::vector<DStarLite::Cell>& cells, const Vec& from) const;
  void governor(double t, const Pose2& pose, double& gap, double& closing) const;
  void record(double t, const Pose2& pose, double scale);
  void rebuildKnownWorld();
  /// The plan and the governor use confirmed tracks updated within the tracker's maxCoast;
  /// tracks coasting out of the sensor's view are for the safety layer only (their growing
  /// uncertainty would close passages far from the robot).
  bool planningTrack(const Track& tr) const {
    return tr.confirmed && tracker_.time() - tr.lastUpdate <= tracker_.params().maxCoast + 1e-9;
  }
  void sideBias(int id, const Vec& p, const Vec& m, double rad,
                const std::function<bool(const Vec&, double)>& allowed,
                std::vector<std::pair<Vec, double>>* bias) const;
  double cellsLength(const std::vector<DStarLite::Cell>& cells, const Vec& from) const {
    double l = 0.0;
    Vec prev = from;
    for (const auto& c : cells) {
      const Vec q = map_.centre(c.x, c.y);
      l += (q - prev).norm();
      prev = q;
    }
    return l;
  }
  void commitSides(const Vec& p, const std::map<int, std::pair<Vec, Vec>>& conflicts);
  std::map<int, double> side_;  ///< track id -> side (+1 left, -1 right) the plan passes it on
  /// Side commitment: wall length [m]; the committed side is kept unless kSideLonger [m]
  /// longer; minimum closing speed [m/s] and cos of the angle
  /// between the obstacle's velocity and the line of sight for a head-on encounter.
  static constexpr double kSideWall = 3.0, kSideLonger = 0.5, kCommitClosing = 0.3,
                          kCommitAlign = 0.87;
  /// ... and no observed manoeuvre beyond this [m/s^2] (a steady approach).
  static constexpr double kCommitManoeuvre = 0.1;
  /// Final approach: distance to the goal [m] and heading error [rad] beyond which the robot
  /// turns towards the goal on the spot instead of following the tracker.
  static constexpr double kTurnToGoalDistance = 1.0, kTurnToGoalAngle = 0.8;
  DStarLite::Cell startCell(const Vec& p, const std::vector<std::pair<Vec, double>>& discs);

  const DynamicScenario& sc_;
  NavigatorOptions o_;
  CollisionWorld trueWorld_;
  KnownMap map_;
  DStarLite dstar_;
  MovingObstacles obstacles_;
  ObstacleTracker tracker_;
  SpeedGovernor governor_;
  DiffDrive drive_;
  std::mt19937_64 rng_;
  std::unique_ptr<Controller> controller_;
  std::shared_ptr<const ReferencePath> path_;
  std::vector<Vec> plan_;
  std::vector<bool> revealed_;
  /// Counts a fall-back (reported in NavResult::notes at the end: nothing falls back silently).
  void fallback(const std::string& what, double t) {
    auto& f = fallbacks_[what];
    if (f.first++ == 0) f.second = t;
  }
  std::map<std::string, std::pair<int, double>> fallbacks_;  // what -> (count, first time)
  double now_ = 0.0;
  std::vector<DStarLite::Cell> pendingChanges_;
  bool mapChanged_ = false, initialised_ = false;
  double vnom_ = 0.5, rr_ = 0.0;
  NavResult r_;
  SafetyLayer safety_;  // after tracker_, drive_, vnom_, rr_ (its constructor uses them)
  bool knownDirty_ = true;
};

void Loop::sense(double t, const Pose2& pose) {
  const Vec p = pose.position();
  std::normal_distribution<double> noise(0.0, sc_.sensor.noise);
  std::vector<SensorReturn> scan;
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    const Polygon poly = obstacles_.polygon(i);
    const Vec c = obstacles_.pose(i).position();
    const double d = poly.contains(p) ? 0.0 : poly.boundaryDistance(p);
    if (d > sc_.sensor.range || !bearingOk(pose, c, sc_.sensor.fov)) continue;
    SensorReturn s;
    s.position = c + Vec(noise(rng_), noise(rng_));
    s.radius = obstacles_.spec(i).radius;
    s.truth = static_cast<int>(i);
    scan.push_back(s);
  }
  // Where the sensor could have seen a tracked obstacle (its centre within range and the
  // field of view): tracks elsewhere coast on their prediction (ObstacleTracker).
  // Tracks coasting near the robot are kept whatever their age: dropping an obstacle that is
  // about to reach a robot which has turned away from it is how a limited field of view hits.
  tracker_.update(
      t, scan,
      [&](const Vec& c) {
        return (c - p).norm() <= sc_.sensor.range && bearingOk(pose, c, sc_.sensor.fov);
      },
      [&](const Vec& c) { return (c - p).norm() < o_.coastKeepDistance + rr_; });
  for (std::size_t k = 0; k < sc_.unknown.size(); ++k) {
    if (revealed_[k]) continue;
    const Polygon& u = sc_.unknown[k];
    const double d = u.contains(p) ? 0.0 : u.boundaryDistance(p);
    if (d > sc_.sensor.range) continue;
    bool seen = bearingOk(pose, u.centroid(), sc_.sensor.fov);
    for (const Vec& v : u.vertices()) seen = seen || bearingOk(pose, v, sc_.sensor.fov);
    if (!seen) continue;
    revealed_[k] = true;
    knownDirty_ = true;
    ++r_.revealed;
    const auto changed = map_.addObstacle(u);
    if (!changed.empty()) mapChanged_ = true;
    pendingChanges_.insert(pendingChanges_.end(), changed.begin(), changed.end());
  }
}

DStarLite::Cell Loop::startCell(const Vec& p, const std::vector<std::pair<Vec, double>>& discs) {
  applyChanges(map_.setTemporaryDiscs(discs));
  const DStarLite::Cell c = map_.cellOf(p);
  if (!map_.isBlocked(c.x, c.y)) return c;
  fallback("robot in a blocked cell of the known map: planned from the nearest free cell", now_);
  // The robot stands in the inflation zone (tracking error, a revealed obstacle, a predicted
  // disc): plan from the nearest free cell within 2 m.
  const int reach = static_cast<int>(std::ceil(2.0 / map_.resolution()));
  DStarLite::Cell best = c;
  double bestD = std::numeric_limits<double>::infinity();
  for (int dy = -reach; dy <= reach; ++dy)
    for (int dx = -reach; dx <= reach; ++dx) {
      const int x = c.x + dx, y = c.y + dy;
      if (map_.isBlocked(x, y)) continue;
      const double d = (map_.centre(x, y) - p).norm();
      if (d < bestD) bestD = d, best = {x, y};
    }
  return best;
}

bool Loop::solveWith(const std::vector<std::pair<Vec, double>>& discs) {
  applyChanges(map_.setTemporaryDiscs(discs));
  const bool ok = dstar_.computeShortestPath();
  r_.replanExpansions += dstar_.lastExpansions();
  return ok;
}

std::vector<Vec> Loop::pull(const std::vector<DStarLite::Cell>& cells, const Vec& from) const {
  // String pulling on the bitmap: from each anchor, jump to the farthest cell (<= 80 ahead)
  // that a straight free segment reaches.
  std::vector<Vec> pts{from};
  std::size_t i = 0;
  Vec anchor = map_.centre(cells[0].x, cells[0].y);
  if ((anchor - from).norm() > 1e-9 && !map_.segmentFree(from, anchor))
    pts.push_back(anchor);
  else
    anchor = from;
  while (i + 1 < cells.size()) {
    std::size_t j = std::min(cells.size() - 1, i + 80);
    for (; j > i + 1; --j)
      if (map_.segmentFree(anchor, map_.centre(cells[j].x, cells[j].y))) break;
    anchor = map_.centre(cells[j].x, cells[j].y);
    pts.push_back(anchor);
    i = j;
  }
  const Vec goal = sc_.scene.goal->position();
  if ((pts.back() - goal).norm() > 1e-9) pts.push_back(goal);
  return pts;
}

bool Loop::replan(double t, const Pose2& pose) {
  const double c0 = cpuNow();
  now_ = t;
  ++r_.replans;
  const Vec p = pose.position();
  if (!initialised_) {
    dstar_.reset(map_.cellOf(p), map_.cellOf(sc_.scene.goal->position()));
    initialised_ = true;
  }
  applyChanges(pendingChanges_);
  pendingChanges_.clear();
  mapChanged_ = false;

  const Vec goal = sc_.scene.goal->position();
  const double infl = map_.inflation();
  auto allowed = [&](const Vec& c, double rad) {
    // A disc over the goal would only cut the plan; the governor handles that case. A disc over
    // the robot is fine: the plan then starts from the nearest free cell (it steps aside).
    return (c - goal).norm() > rad + infl;
  };
  std::vector<std::pair<Vec, double>> discs;
  const double margin = o_.safetyMargin;
  if (!o_.usePrediction) {
    for (const Track& tr : tracker_.tracks())
      if (planningTrack(tr) && allowed(tr.position(), tr.radius + margin))
        discs.emplace_back(tr.position(), tr.radius + margin);
  }
  auto solve = [&](const std::vector<std::pair<Vec, double>>& d) {
    dstar_.moveStart(startCell(p, d));
    return solveWith(d);
  };
  bool ok = solve(discs);
  if (!ok && !discs.empty()) {
    discs.clear();
    ok = solve(discs);
  }
  std::vector<DStarLite::Cell> cells = ok ? dstar_.path() : std::vector<DStarLite::Cell>{};
  std::map<int, std::pair<Vec, Vec>> conflicts;  // track id -> (disc centre, velocity)
  if (o_.usePrediction && ok) {
    // Space-time check: where will each predicted obstacle be when the robot gets to a path
    // cell (driving at the nominal speed from its current position)?
    const double lag = t - tracker_.time();
    for (int it = 0; it < o_.maxSpaceTimeIterations; ++it) {
      std::vector<std::pair<Vec, double>> add, bias;
      for (const Track& tr : tracker_.tracks()) {
        if (!planningTrack(tr)) continue;
        double sAlong = 0.0;
        Vec prev = p;
        for (std::size_t k = 0; k < cells.size(); ++k) {
          const Vec c = map_.centre(cells[k].x, cells[k].y);
          sAlong += (c - prev).norm();
          prev = c;
          const double tau = sAlong / vnom_;
          if (tau > o_.horizon) break;
          const Prediction pr = tracker_.predict(tr, tau + lag);
          const double rad =
              tr.radius + margin + std::min(o_.maxSigmaInflation, o_.sigmaScale * pr.sigma());
          if ((c - pr.mean).norm() < rad + infl) {
            if (allowed(pr.mean, rad)) {
              add.emplace_back(pr.mean, rad);
              if (tr.accel <= kCommitManoeuvre) conflicts[tr.id] = {pr.mean, tr.velocity()};
              sideBias(tr.id, p, pr.mean, rad, allowed, &bias);
            }
            break;
          }
        }
      }
      if (add.empty()) break;
      std::vector<std::pair<Vec, double>> more = discs;
      more.insert(more.end(), add.begin(), add.end());
      bool solved = solve(more);
      if (solved && !bias.empty()) {
        // Keep to the committed side unless the other one is clearly shorter (by more than
        // max(kSideLonger, 10 %)).
        const double lu = cellsLength(dstar_.path(), p);
        std::vector<std::pair<Vec, double>> biased = more;
        biased.insert(biased.end(), bias.begin(), bias.end());
        if (solve(biased) &&
            cellsLength(dstar_.path(), p) <= lu + std::max(kSideLonger, 0.1 * lu)) {
          more.swap(biased);
        } else {
          fallback("side commitment released: the other side of the obstacle is shorter", t);
          solved = solve(more);
        }
      }
      if (!solved) {
        // No way around these predicted discs: keep the last plan that avoided the earlier
        // ones; the governor slows or stops where it still conflicts.
        fallback(
            "no plan avoids every predicted obstacle: plan avoiding the earlier ones, the "
            "governor takes over",
            t);
        ok = solve(discs);
        cells = ok ? dstar_.path() : std::vector<DStarLite::Cell>{};
        break;
      }
      discs.swap(more);
      cells = dstar_.path();
    }
  }
  if (!ok && !discs.empty()) {
    // Even the earlier discs leave no way (the robot is hemmed in): the known map alone.
    fallback("no plan around the obstacles' discs: planned on the known map alone", t);
    discs.clear();
    ok = solve(discs);
    cells = ok ? dstar_.path() : std::vector<DStarLite::Cell>{};
  }
  if (ok && !cells.empty()) {
    plan_ = pull(cells, p);
    commitSides(p, conflicts);
    if (plan_.size() < 2 || (plan_.front() - plan_.back()).norm() < 1e-6)
      plan_ = {p, goal + Vec(1e-3, 0)};
    path_ = std::make_shared<const ReferencePath>(
        ReferencePath::fromPoints(plan_, sc_.scene.goal->yaw));
    controller_->setPath(path_);
  } else {
    plan_.clear();
    path_.reset();
    side_.clear();
  }
  r_.replanTime += cpuNow() - c0;
  return static_cast<bool>(path_);
}

void Loop::sideBias(int id, const Vec& p, const Vec& m, double rad,
                    const std::function<bool(const Vec&, double)>& allowed,
                    std::vector<std::pair<Vec, double>>* bias) const {
  // Side commitment: a track the current plan passes on one side gets a wall of discs across
  // the other side (rad apart, kSideWall long, none over the robot), so that the repaired
  // plan keeps to the side the robot is already moving to.
  const auto it = side_.find(id);
  const double n = (m - p).norm();
  if (it == side_.end() || n < 1e-6) return;
  const Vec dir = (m - p) / n, perp(-dir.y(), dir.x());
  const double step = std::max(rad, map_.resolution());
  const double infl = map_.inflation();
  for (double off = step; off <= kSideWall + 1e-9; off += step) {
    const Vec c = m - it->second * off * perp;
    if ((c - p).norm() < rad + infl + map_.resolution() || !allowed(c, rad)) continue;
    bias->emplace_back(c, rad);
  }
}

void Loop::commitSides(const Vec& p, const std::map<int, std::pair<Vec, Vec>>& conflicts) {
  side_.clear();
  for (const auto& [id, mv] : conflicts) {
    const Vec& m = mv.first;
    const double n = (m - p).norm();
    if (n < 1e-6) continue;
    const Vec dir = (m - p) / n;
    // Only head-on encounters: an obstacle coming at the robot, along the line of sight (the
    // symmetric case whose cheaper side flips). Wanderers (a crowd) turn; committing to a side
    // of them measured worse (crowd, pure pursuit: 36/40 vs 38/40 goals, seeds 1..40).
    const double closing = -mv.second.dot(dir), speed = mv.second.norm();
    if (closing < kCommitClosing || closing < kCommitAlign * speed) continue;
    // The plan's point nearest to the disc says on which side it passes.
    Vec q = plan_.front();
    for (std::size_t i = 0; i + 1 < plan_.size(); ++i) {
      const Vec a = plan_[i], d = plan_[i + 1] - a;
      const double l2 = d.squaredNorm();
      const Vec f = a + (l2 > 0.0 ? std::clamp((m - a).dot(d) / l2, 0.0, 1.0) : 0.0) * d;
      if ((f - m).norm() < (q - m).norm()) q = f;
    }
    const double c = dir.x() * (q - m).y() - dir.y() * (q - m).x();
    if (std::abs(c) > map_.resolution()) side_[id] = c > 0.0 ? 1.0 : -1.0;
  }
}

void Loop::governor(double t, const Pose2& pose, double& gap, double& closing) const {
  gap = std::numeric_limits<double>::infinity();
  closing = 0.0;
  const Vec p = pose.position();
  const double lag = t - tracker_.time();
  const Vec vr = vnom_ * Vec(std::cos(pose.yaw), std::sin(pose.yaw));
  const double s0 = path_ ? controller_->lastProjection().s : 0.0;
  for (const Track& tr : tracker_.tracks()) {
    if (!planningTrack(tr)) continue;
    const Vec o = tracker_.predict(tr, lag).mean;
    if (!o_.usePrediction) {
      // Current picture: obstacles in front (or touching distance) only.
      const double g = (o - p).norm() - rr_ - tr.radius;
      if ((o - p).dot(vr) > 0.0 || g < 0.1) gap = std::min(gap, g);
      continue;
    }
    double gmin = std::numeric_limits<double>::infinity();
    double gstay = std::numeric_limits<double>::infinity();
    for (double tau = 0.0; tau <= o_.governorHorizon + 1e-9; tau += 0.25) {
      const Vec rp = path_ ? path_->sample(s0 + vnom_ * tau).position() : p;
      const Vec op = tracker_.predict(tr, lag + tau).mean;
      gmin = std::min(gmin, (rp - op).norm() - rr_ - tr.radius);
      gstay = std::min(gstay, (p - op).norm() - rr_ - tr.radius);
    }
    // Slow down only where waiting helps: an obstacle that would come closer to the robot
    // standing still than to the robot driving its (evasive) plan is left to the plan.
    if (gstay < gmin - 0.05) continue;
    if (gmin < gap) {
      gap = gmin;
      const Vec d = p - o;
      const double n = d.norm();
      closing = n > 1e-9 ? std::max(0.0, -d.dot(vr - tr.velocity()) / n) : 0.0;
    }
  }
}

void Loop::rebuildKnownWorld() {
  Scene known = sc_.scene;
  for (std::size_t k = 0; k < sc_.unknown.size(); ++k)
    if (revealed_[k]) known.obstacles.push_back(sc_.unknown[k]);
  safety_.setKnownWorld(known);
  knownDirty_ = false;
}

void Loop::record(double t, const Pose2& pose, double scale) {
  NavFrame f;
  f.t = t;
  f.robot = pose;
  for (std::size_t i = 0; i < obstacles_.size(); ++i) f.obstacles.push_back(obstacles_.polygon(i));
  f.revealed = revealed_;
  const double lag = t - tracker_.time();
  for (const Track& tr : tracker_.tracks()) {
    if (!tr.confirmed) continue;
    NavFrame::TrackView v;
    const Prediction now = tracker_.predict(tr, lag);
    v.position = now.mean;
    v.velocity = tr.velocity();
    v.radius = tr.radius;
    for (double tau : {1.0, 2.0, 3.0}) v.predictions.push_back(tracker_.predict(tr, lag + tau));
    f.tracks.push_back(v);
  }
  f.plan = plan_;
  f.speedScale = scale;
  r_.frames.push_back(std::move(f));
}

NavResult Loop::run() {
  const double dt = 1.0 / o_.rate;
  const double timeout = o_.timeout > 0.0 ? o_.timeout : sc_.timeout;
  Pose2 pose = *sc_.scene.start;
  const Vec goal = sc_.scene.goal->position();
  const DStarLite::Cell gc = map_.cellOf(goal);
  if (map_.isBlocked(gc.x, gc.y)) {
    r_.reason = "blocked";
    r_.notes.push_back("goal cell is blocked in the known map (inflated footprint)");
    return r_;
  }
  // The inflated bitmap is sound for the footprint at any heading only if the margin covers
  // the distance from a free cell centre to the plan between centres (docs/results/navigation.md).
  const double needMargin = o_.resolution * (1.0 / std::sqrt(2.0) + 0.125);
  if (o_.safetyMargin < needMargin) {
    char buf[200];
    std::snprintf(
        buf, sizeof buf,
        "safety margin %.3f m < %.3f m (resolution x (1/sqrt 2 + 1/8)): the plan may pass "
        "closer than the footprint's circumscribed radius to an obstacle",
        o_.safetyMargin, needMargin);
    r_.notes.push_back(buf);
  }
  const double scanPeriod = 1.0 / sc_.sensor.rate;
  double nextScan = 0.0, nextReplan = 0.0, nextFrame = 0.0;
  WheelSpeeds applied;
  double stoppedSince = -1.0;
  const int maxSteps = static_cast<int>(std::ceil(timeout / dt));
  int step = 0;
  for (; step < maxSteps; ++step) {
    const double t = step * dt;
    if (t >= nextScan - 1e-9) {
      sense(t, pose);
      nextScan += scanPeriod;
    }
    if (!path_ || mapChanged_ || t >= nextReplan - 1e-9) {
      replan(t, pose);
      nextReplan = t + o_.replanPeriod;
    }
    double scale = 1.0;
    WheelSpeeds cmd;
    if (path_) {
      cmd = controller_->computeCommand(pose, t);
      // Final approach: within kTurnToGoalDistance of the goal, a robot facing more than
      // kTurnToGoalAngle away from it turns towards it on the spot. The trackers cap their speed
      // near the end of a plan and scale the turn rate with it, so a robot that reaches the
      // last metre sideways (after a detour round a walker) crept at mm/s and timed out 0.24 m
      // from the goal (crowd, fuzzy, seed 29). The command still goes through the governor and
      // the safety layer.
      const Vec toGoal = goal - pose.position();
      const double dGoal = toGoal.norm();
      if (dGoal <= kTurnToGoalDistance && dGoal > o_.goalTolerance) {
        const double e = angleDiff(std::atan2(toGoal.y(), toGoal.x()), pose.yaw);
        if (std::abs(e) > kTurnToGoalAngle)
          cmd = drive_.toWheelsSaturated(Twist{0.0, std::clamp(2.0 * e, -1.0, 1.0)});
      }
      double gap, closing;
      governor(t, pose, gap, closing);
      if (std::isfinite(gap)) scale = governor_.scale(gap, closing);
      if (scale < 0.05) {
        if (stoppedSince < 0) stoppedSince = t;
      } else {
        stoppedSince = -1.0;
      }
    } else {
      ++r_.blockedSteps;
    }
    if (o_.frameInterval > 0.0 && t >= nextFrame - 1e-9) {
      record(t, pose, scale);
      nextFrame += o_.frameInterval;
    }
    if (o_.recordTrace) {
      r_.traceTime.push_back(t);
      r_.traceRobot.push_back(pose);
      std::vector<Pose2> ob;
      for (std::size_t i = 0; i < obstacles_.size(); ++i) ob.push_back(obstacles_.pose(i));
      r_.traceObstacles.push_back(std::move(ob));
    }
    WheelSpeeds w = drive_.saturate(WheelSpeeds{scale * cmd.uR, scale * cmd.uL});
    if (o_.safetyLayer) {
      if (knownDirty_) rebuildKnownWorld();
      // Where the plan wants the robot after the layer's horizon (so that a robot it has
      // stopped, e.g. nose to a wall, backs out instead of waiting).
      Vec ahead = pose.position();
      if (path_)
        ahead =
            path_->sample(controller_->lastProjection().s + vnom_ * o_.safetyHorizon).position();
      w = safety_.filter(t, pose, applied, w, path_ ? &ahead : nullptr);
    }
    w = drive_.limitAcceleration(applied, w, dt);
    applied = w;
    const Pose2 next = drive_.step(pose, w, dt);
    obstacles_.step(dt, next.position());
    r_.pathLength += (next.position() - pose.position()).norm();
    // Truth: footprint against the true static world (swept, exact) and the moving obstacles.
    const bool hitStatic = trueWorld_.motionInCollision(pose, next);
    pose = next;
    const double cs = trueWorld_.clearance(pose, 5.0);
    r_.minStaticDistance = std::min(r_.minStaticDistance, cs);
    const Polygon fp = sc_.scene.robot.isPoint() ? Polygon::rectangle(1e-6, 1e-6).transformed(pose)
                                                 : sc_.scene.robot.footprint.transformed(pose);
    bool hitMoving = false;
    for (std::size_t i = 0; i < obstacles_.size(); ++i) {
      const double far = (obstacles_.pose(i).position() - pose.position()).norm() - rr_ -
                         obstacles_.spec(i).radius;
      if (far > r_.minMovingDistance && far > 0.0) continue;
      const double d = polygonDistance(fp, obstacles_.polygon(i));
      r_.minMovingDistance = std::min(r_.minMovingDistance, d);
      if (d <= 0.0) hitMoving = true;
    }
    if (hitStatic || hitMoving) {
      r_.collided = true;
      r_.reason = "collision";
      r_.notes.push_back(std::string("collision with a ") + (hitStatic ? "static" : "moving") +
                         " obstacle at t=" + std::to_string(t + dt));
      ++step;
      break;
    }
    if ((pose.position() - goal).norm() <= o_.goalTolerance) {
      r_.success = true;
      r_.timeToGoal = t + dt;
      ++step;
      break;
    }
  }
  (void)stoppedSince;
  for (const auto& [what, f] : fallbacks_) {
    char buf[64];
    std::snprintf(buf, sizeof buf, ": %d time(s), first at t = %.2f s", f.first, f.second);
    r_.notes.push_back(what + buf);
  }
  r_.safetyInterventions = safety_.interventions();
  r_.steps = step;
  r_.time = step * dt;
  r_.minObstacleDistance = std::min(r_.minStaticDistance, r_.minMovingDistance);
  if (!r_.success && !r_.collided) r_.reason = path_ ? "time-out" : "blocked";
  return r_;
}

}  // namespace

NavResult navigate(const DynamicScenario& scenario, const NavigatorOptions& options) {
  if (!scenario.scene.start || !scenario.scene.goal)
    throw InvalidArgument("navigate: the scenario needs a start and a goal");
  if (!(options.rate > 0.0) || !(options.resolution > 0.0) || !(options.safetyMargin >= 0.0) ||
      !(options.replanPeriod > 0.0) || !(options.horizon >= 0.0) || !(options.goalTolerance > 0.0))
    throw InvalidArgument(
        "navigate: need rate, resolution, replan period, goal tolerance > 0 and margin, "
        "horizon >= 0");
  Loop loop(scenario, options);
  return loop.run();
}

}  // namespace wmrnav

#include "wmrnav/ompl/LatticePlanner.h"

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/geometric/PathGeometric.h>

#include <cmath>
#include <cstdio>

#include "wmrnav/core/Angle.h"
#include "wmrnav/ompl/FootprintValidityChecker.h"
#include "wmrnav/ompl/SimpleSetupFactory.h"
#include "wmrnav/ompl/StateConversion.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace wmrnav {
namespace {
using Vec2 = Eigen::Vector2d;
bool segmentsCross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  auto orient = [](const Vec2& p, const Vec2& q, const Vec2& r) {
    return (q.x() - p.x()) * (r.y() - p.y()) - (q.y() - p.y()) * (r.x() - p.x());
  };
  const double d1 = orient(c, d, a), d2 = orient(c, d, b), d3 = orient(a, b, c),
               d4 = orient(a, b, d);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}
bool polygonsOverlap(const Polygon& a, const Polygon& b) {
  for (std::size_t i = 0; i < a.size(); ++i)
    if (b.contains(a[i])) return true;
  for (std::size_t i = 0; i < b.size(); ++i)
    if (a.contains(b[i])) return true;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j)
      if (segmentsCross(a[i], a[(i + 1) % a.size()], b[j], b[(j + 1) % b.size()])) return true;
  return false;
}
}  // namespace

void appendLatticePose(std::vector<Pose2>& poses, const Pose2& q, bool se2) {
  if (!poses.empty()) {
    const Pose2& b = poses.back();
    if (std::abs(b.x - q.x) < 1e-12 && std::abs(b.y - q.y) < 1e-12 &&
        (!se2 || std::abs(angleDiff(q.yaw, b.yaw)) < 1e-12))
      return;
    if (se2 && std::abs(angleDiff(q.yaw, b.yaw)) > 0.75 * kPi + 1e-9 &&
        std::abs(b.x - q.x) < 1e-12 && std::abs(b.y - q.y) < 1e-12) {
      const double half = 0.5 * angleDiff(q.yaw, b.yaw);
      poses.push_back(Pose2(b.x, b.y, wrapAngle(b.yaw + half)));
    }
  }
  poses.push_back(q);
}

std::vector<Pose2> mergeStraightRuns(const std::vector<Pose2>& poses, bool se2, double res) {
  std::vector<Pose2> merged;
  for (const Pose2& q : poses) {
    if (merged.size() >= 2) {
      const Pose2& a = merged[merged.size() - 2];
      const Pose2& b = merged.back();
      const double ux = b.x - a.x, uy = b.y - a.y, vx = q.x - b.x, vy = q.y - b.y;
      const bool translating = std::hypot(ux, uy) > 1e-12 && std::hypot(vx, vy) > 1e-12;
      const bool sameYaw = !se2 || (std::abs(angleDiff(a.yaw, b.yaw)) < 1e-12 &&
                                    std::abs(angleDiff(b.yaw, q.yaw)) < 1e-12);
      if (translating && sameYaw && std::abs(ux * vy - uy * vx) < 1e-12 * res * res &&
          ux * vx + uy * vy > 0.0) {
        merged.back() = q;
        continue;
      }
    }
    merged.push_back(q);
  }
  return merged;
}

LatticePlanner::LatticePlanner(const ob::SpaceInformationPtr& si, const std::string& name)
    : ob::Planner(si, name) {}

LatticePlanner::~LatticePlanner() {
  for (ob::State* s : scratch_) si_->freeState(s);
}

ob::State* LatticePlanner::scratch(int i) {
  while (static_cast<int>(scratch_.size()) <= i) scratch_.push_back(si_->allocState());
  return scratch_[i];
}

void LatticePlanner::clear() {
  ob::Planner::clear();
  lastBackward_ = 0;
  lastLength_ = 0.0;
  lastFailure_.clear();
}

ob::PlannerStatus LatticePlanner::fail(ob::PlannerStatus status, const std::string& why) {
  lastFailure_ = why;
  if (status == ob::PlannerStatus::TIMEOUT || status == ob::PlannerStatus::ABORT)
    OMPL_INFORM("%s: %s", getName().c_str(), why.c_str());
  else
    OMPL_ERROR("%s: %s", getName().c_str(), why.c_str());
  return status;
}

std::string LatticePlanner::invalidReason(const ob::State* s) const {
  const Pose2 p = stateToPose(*si_->getStateSpace(), s);
  char at[96];
  std::snprintf(at, sizeof at, "(%.3f, %.3f, %.3f)", p.x, p.y, p.yaw);
  if (!si_->satisfiesBounds(s)) return std::string(at) + " is out of the state space's bounds";
  if (const FootprintValidityChecker* fc = footprintChecker(*si_)) {
    const Scene& sc = fc->scene();
    const Polygon fp = sc.robot.isPoint() ? Polygon() : fc->world().footprint().transformed(p);
    for (std::size_t i = 0; i < sc.obstacles.size(); ++i) {
      const bool hit = fp.empty() ? sc.obstacles[i].contains(Vec2(p.x, p.y))
                                  : polygonsOverlap(fp, sc.obstacles[i]);
      if (hit) return std::string("the footprint at ") + at + " hits obstacle " + std::to_string(i);
    }
    if (sc.grid) return std::string("the footprint at ") + at + " hits occupied map cells";
    return std::string("the footprint at ") + at + " is in collision";
  }
  return std::string(at) + " is rejected by the state validity checker";
}

bool LatticePlanner::readQuery(std::vector<Pose2>& starts, std::vector<Pose2>& goals,
                               const ob::GoalRegion*& region, ob::PlannerStatus& status) {
  const ob::StateSpace& space = *si_->getStateSpace();
  const ob::GoalPtr& goal = pdef_->getGoal();
  if (!goal || !goal->hasType(ob::GOAL_REGION)) {
    status = fail(ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE,
                  "the goal must be a GoalRegion (GoalState, GoalStates, ...)");
    return false;
  }
  region = goal->as<ob::GoalRegion>();
  goals.clear();
  if (goal->hasType(ob::GOAL_SAMPLEABLE_REGION)) {
    const auto* gs = goal->as<ob::GoalSampleableRegion>();
    const unsigned cap = std::min(16u, gs->maxSampleCount());
    unsigned tried = 0;
    std::string why;
    for (unsigned i = 0; i < cap; ++i) {
      gs->sampleGoal(scratch(0));
      ++tried;
      if (si_->satisfiesBounds(scratch(0)) && si_->isValid(scratch(0)))
        goals.push_back(stateToPose(space, scratch(0)));
      else if (why.empty())
        why = invalidReason(scratch(0));
    }
    if (tried > 0 && goals.empty()) {
      status = fail(ob::PlannerStatus::INVALID_GOAL, "invalid goal: " + why);
      return false;
    }
  }
  starts.clear();
  std::string startWhy;  // built only on failure (a solve allocates no message)
  for (unsigned i = 0; i < pdef_->getStartStateCount(); ++i) {
    const ob::State* s = pdef_->getStartState(i);
    if (si_->satisfiesBounds(s) && si_->isValid(s))
      starts.push_back(stateToPose(space, s));
    else
      startWhy = invalidReason(s);
  }
  if (starts.empty()) {
    if (startWhy.empty()) startWhy = "no start state given";
    status = fail(ob::PlannerStatus::INVALID_START, "invalid start: " + startWhy);
    return false;
  }
  return true;
}

ob::PlannerStatus LatticePlanner::submitPath(
    const std::vector<Pose2>& poses, const std::vector<Pose2>& merged, bool exact,
    double difference, const std::function<bool(const Pose2&, const Pose2&)>& checked) {
  // Independent verification with the SpaceInformation (the same checks any user would run).
  auto verified = [&](og::PathGeometric& path) {
    const auto& states = path.getStates();
    for (std::size_t i = 0; i < states.size(); ++i) {
      if (!si_->isValid(states[i])) return false;
      if (i > 0 && !si_->checkMotion(states[i - 1], states[i])) return false;
    }
    return true;
  };
  // Built in place (PathGeometric has no move constructor: a returned path is copied state by
  // state).
  auto pathOf = [this](const std::vector<Pose2>& ps) {
    auto path = std::make_shared<og::PathGeometric>(si_);
    path->getStates().reserve(ps.size());
    for (const Pose2& p : ps) {
      poseToState(*si_->getStateSpace(), p, scratch(0));
      path->append(scratch(0));  // append copies the state
    }
    return path;
  };
  if (checked) {
    // Every motion of `poses` that `checked` accepted was si->checkMotion on these very states.
    auto path = pathOf(poses);
    const auto& states = path->getStates();
    bool ok = true;
    for (std::size_t i = 0; i < states.size() && ok; ++i) {
      ok = si_->isValid(states[i]);
      if (ok && i > 0 && !checked(poses[i - 1], poses[i]))
        ok = si_->checkMotion(states[i - 1], states[i]);
    }
    if (!ok) {
      return fail(ob::PlannerStatus::ABORT,
                  "internal error: the lattice path failed verification with si->checkMotion; "
                  "no path returned");
    }
    return addPath(path, poses, exact, difference);
  }
  auto path = pathOf(merged);
  if (!verified(*path)) {
    // A validator that samples may judge merged segments differently.
    path = pathOf(poses);
    if (!verified(*path)) {
      return fail(ob::PlannerStatus::ABORT,
                  "internal error: the lattice path failed verification with si->checkMotion; "
                  "no path returned");
    }
  }
  return addPath(path, merged, exact, difference);
}

ob::PlannerStatus LatticePlanner::addPath(const std::shared_ptr<og::PathGeometric>& path,
                                          const std::vector<Pose2>& merged, bool exact,
                                          double difference) {
  lastLength_ = 0.0;
  lastBackward_ = 0;
  for (std::size_t i = 1; i < merged.size(); ++i) {
    const double dx = merged[i].x - merged[i - 1].x, dy = merged[i].y - merged[i - 1].y;
    lastLength_ += std::hypot(dx, dy);
    if (std::cos(merged[i - 1].yaw) * dx + std::sin(merged[i - 1].yaw) * dy < -1e-12)
      ++lastBackward_;
  }
  if (exact) {
    lastFailure_.clear();
    pdef_->addSolutionPath(path, false, 0.0, getName());
    return ob::PlannerStatus::EXACT_SOLUTION;
  }
  pdef_->addSolutionPath(path, true, difference, getName());
  OMPL_INFORM("%s: approximate solution, %g m from the goal", getName().c_str(), difference);
  return ob::PlannerStatus::APPROXIMATE_SOLUTION;
}

std::vector<unsigned> LatticePlanner::addStartVertices(ob::PlannerData& data,
                                                       const std::vector<Pose2>& starts,
                                                       std::vector<ob::State*>& owned) const {
  std::vector<unsigned> idx;
  for (const Pose2& s : starts) {
    ob::State* st = si_->allocState();
    poseToState(*si_->getStateSpace(), s, st);
    owned.push_back(st);
    idx.push_back(data.addStartVertex(ob::PlannerDataVertex(st)));
  }
  return idx;
}

unsigned LatticePlanner::addVertex(ob::PlannerData& data, const Pose2& p,
                                   std::vector<ob::State*>& owned) const {
  ob::State* st = si_->allocState();
  poseToState(*si_->getStateSpace(), p, st);
  owned.push_back(st);
  return data.addVertex(ob::PlannerDataVertex(st));
}

}  // namespace wmrnav

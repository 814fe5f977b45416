// The shared base of wmrnav's lattice planners (wmrnav::AStar): what every OMPL planner that
// searches a lattice between continuous start and goal poses needs, independent of the search:
// reading the query (start states and goal samples, with the reason when they are invalid),
// submitting a lattice path (merged straight runs, re-verified with si->isValid /
// si->checkMotion before it is added to the problem definition), the failure message of the
// last solve, and the start vertices of the planner data.
#pragma once

#include <ompl/base/Planner.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/geometric/PathGeometric.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "wmrnav/scene/Pose2.h"

namespace wmrnav {

/// Appends q unless it repeats the last pose; on SE2 splits half turns in place so every
/// interpolation agrees on the turning direction (CCW).
void appendLatticePose(std::vector<Pose2>& poses, const Pose2& q, bool se2);
/// Merges straight runs (same yaw, collinear, same direction of travel) into one segment.
std::vector<Pose2> mergeStraightRuns(const std::vector<Pose2>& poses, bool se2, double res);

class LatticePlanner : public ompl::base::Planner {
 public:
  LatticePlanner(const ompl::base::SpaceInformationPtr& si, const std::string& name);
  ~LatticePlanner() override;

  /// Why the last solve returned no exact solution, one line ("" after an exact solution).
  const std::string& lastFailure() const { return lastFailure_; }
  /// Euclidean (x, y) length of the last solution [m], 0 if none.
  double lastPathLength() const { return lastLength_; }
  /// Backward moves in the last solution.
  std::size_t lastBackwardMoves() const { return lastBackward_; }

  void clear() override;

 protected:
  /// The valid start poses and (GoalSampleableRegion: up to 16) valid goal samples of pdef_.
  /// Returns false after fail() with INVALID_START / INVALID_GOAL / UNRECOGNIZED_GOAL_TYPE in
  /// `status`.
  bool readQuery(std::vector<Pose2>& starts, std::vector<Pose2>& goals,
                 const ompl::base::GoalRegion*& region, ompl::base::PlannerStatus& status);
  /// Why state s is invalid (bounds, the footprint's obstacle, the checker).
  std::string invalidReason(const ompl::base::State* s) const;
  /// Records `why` as lastFailure() and logs it; returns status.
  ompl::base::PlannerStatus fail(ompl::base::PlannerStatus status, const std::string& why);
  /// Builds the solution from the lattice poses (`merged`: straight runs joined), re-verifies it
  /// with the SpaceInformation (falling back to the unmerged poses) and adds it to pdef_.
  /// With `checked` (the generic path, whose every lattice motion was a si->checkMotion call on
  /// the same states): the unmerged poses are submitted, and only motions `checked` did not
  /// accept are checked again (states are always re-checked with si->isValid).
  ompl::base::PlannerStatus submitPath(
      const std::vector<Pose2>& poses, const std::vector<Pose2>& merged, bool exact,
      double difference, const std::function<bool(const Pose2&, const Pose2&)>& checked = {});
  /// Adds a verified path to pdef_ (length and backward moves from its poses).
  ompl::base::PlannerStatus addPath(const std::shared_ptr<ompl::geometric::PathGeometric>& path,
                                    const std::vector<Pose2>& poses, bool exact, double difference);
  /// Adds the poses as start vertices (states owned by `owned`, freed by the caller after
  /// data.decoupleFromPlanner()); returns their vertex indices.
  std::vector<unsigned> addStartVertices(ompl::base::PlannerData& data,
                                         const std::vector<Pose2>& starts,
                                         std::vector<ompl::base::State*>& owned) const;
  /// A vertex at pose p (state owned by `owned`).
  unsigned addVertex(ompl::base::PlannerData& data, const Pose2& p,
                     std::vector<ompl::base::State*>& owned) const;
  /// A temporary state of this planner (0..1).
  ompl::base::State* scratch(int i);

  std::string lastFailure_;
  double lastLength_ = 0.0;
  std::size_t lastBackward_ = 0;

 private:
  std::vector<ompl::base::State*> scratch_;
};

}  // namespace wmrnav

// OMPL motion validity for the robot's real footprint: the swept footprint between two states,
// checked exactly by CollisionWorld::motionInCollision (conservative advancement, so no obstacle
// between samples can be missed — unlike OMPL's DiscreteMotionValidator at a fixed resolution).
#pragma once

#include <memory>
#include <ompl/base/MotionValidator.h>

#include "wmrnav/collision/CollisionWorld.h"

namespace wmrnav {

class FootprintMotionValidator : public ompl::base::MotionValidator {
 public:
  FootprintMotionValidator(const ompl::base::SpaceInformationPtr& si,
                           std::shared_ptr<const CollisionWorld> world);

  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  /// On failure reports the last valid state and its interpolation fraction, found by bisection
  /// on the exact swept test.
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& lastValid) const override;

 private:
  std::shared_ptr<const CollisionWorld> world_;
};

}  // namespace wmrnav

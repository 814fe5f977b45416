// LatticeValidity::motion runs OMPL's DiscreteMotionValidator subdivision itself when that is
// the SpaceInformation's motion validator: it must give exactly si->checkMotion's verdict, on
// random motions of OMPL's circles harness (plain StateValidityChecker), and with endValid only
// skip the end state's check.
#include <gtest/gtest.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cmath>

#include "OmplHarnessEnvs.h"
#include "wmrnav/ompl/LatticeValidity.h"

namespace ob = ompl::base;
using namespace wmrnav;
using namespace wmrnav::test::harness;

namespace {
class Counting : public CirclesChecker {
 public:
  using CirclesChecker::CirclesChecker;
  bool isValid(const ob::State* s) const override {
    ++calls;
    return CirclesChecker::isValid(s);
  }
  mutable long calls = 0;
};
}  // namespace

TEST(LatticeMotion, DiscreteSubdivisionMatchesCheckMotion) {
  const auto si = circlesSpace();
  auto checker = std::make_shared<Counting>(si);
  si->setStateValidityChecker(checker);
  si->setup();
  const Lattice lattice = Lattice::over(Bounds(0.0, 0.0, 30.0, 30.0), 1.0);
  const auto v = LatticeValidity::make(si, lattice, false, 0);
  ASSERT_FALSE(v->fast());
  ompl::RNG rng(5);
  int valid = 0, invalid = 0;
  ob::ScopedState<> a(si), b(si);
  for (int i = 0; i < 20000; ++i) {
    const Pose2 pa(rng.uniformReal(0, 30), rng.uniformReal(0, 30), 0.0);
    const double len = rng.uniformReal(0.0, 8.0), dir = rng.uniformReal(-3.14159, 3.14159);
    const Pose2 pb(std::clamp(pa.x + len * std::cos(dir), 0.0, 30.0),
                   std::clamp(pa.y + len * std::sin(dir), 0.0, 30.0), 0.0);
    a[0] = pa.x;
    a[1] = pa.y;
    b[0] = pb.x;
    b[1] = pb.y;
    if (!si->isValid(a.get())) continue;
    const bool expected = si->checkMotion(a.get(), b.get());
    const long before = checker->calls;
    ASSERT_EQ(v->motion(pa, pb), expected) << "motion " << i;
    const long full = checker->calls - before;
    (expected ? valid : invalid)++;
    if (si->isValid(b.get())) {
      const long before2 = checker->calls;
      ASSERT_EQ(v->motion(pa, pb, true), expected) << "motion " << i << " (end known valid)";
      EXPECT_EQ(checker->calls - before2, full - 1) << "endValid skips exactly the end state";
    }
  }
  EXPECT_GT(valid, 2000);
  EXPECT_GT(invalid, 2000);
}

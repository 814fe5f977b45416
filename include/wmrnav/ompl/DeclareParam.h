#pragma once
// Planner parameters declared without OMPL's per-parameter allocations.
//
// ompl::base::Planner::declareParam binds a (planner, member pointer) pair into each setter and
// getter. That closure (24 bytes) does not fit std::function's in-place buffer, and ParamSet
// copies both functions again, so a parameter costs about eight allocations; for wmrnav::AStar's
// 17 parameters that was a fifth of a cold solve on OMPL's small test problems (a planner is
// constructed per run there). With the member pointers as template arguments the closures hold
// one pointer and are stored in place. The ParamSet entry is the same SpecificParam<T>.
#include <ompl/base/GenericParam.h>

#include <memory>
#include <string>

namespace wmrnav {

template <class T, auto Set, auto Get, class Owner>
void declareMemberParam(ompl::base::ParamSet& params, Owner* self, const char* name,
                        const char* range = "") {
  auto p = std::make_shared<ompl::base::SpecificParam<T>>(
      name, [self](T v) { (self->*Set)(v); }, [self]() -> T { return (self->*Get)(); });
  if (*range) p->setRangeSuggestion(range);
  params.add(p);
}

}  // namespace wmrnav

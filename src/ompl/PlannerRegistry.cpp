#include "wmrnav/ompl/PlannerRegistry.h"

#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/est/ProjEST.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/pdst/PDST.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/prm/SPARS.h>
#include <ompl/geometric/planners/prm/SPARStwo.h>
#include <ompl/geometric/planners/rlrt/BiRLRT.h>
#include <ompl/geometric/planners/rlrt/RLRT.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTXstatic.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/SORRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/sst/SST.h>
#include <ompl/geometric/planners/stride/STRIDE.h>

#include <sstream>

#include "wmrnav/core/Error.h"
#include "wmrnav/core/PluginLoader.h"
#include "wmrnav/ompl/AStar.h"
#include "wmrnav/ompl/SmoothedPlanner.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace wmrnav {

namespace {
std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s.empty() ? "(none)" : s;
}

void checkName(const std::string& name) {
  if (name.empty() || name.find_first_of("()") != std::string::npos)
    throw InvalidArgument("planner registry: invalid name '" + name +
                          "' (non-empty, no parentheses)");
}

// "Wrapper(inner)" -> {"Wrapper", "inner"}; plain names -> {name, ""}. Nesting is allowed.
std::pair<std::string, std::string> splitWrapped(const std::string& name) {
  const auto open = name.find('(');
  if (open == std::string::npos || name.back() != ')') return {name, ""};
  return {name.substr(0, open), name.substr(open + 1, name.size() - open - 2)};
}

template <class T>
PlannerFactory make() {
  return
      [](const ob::SpaceInformationPtr& si) -> ob::PlannerPtr { return std::make_shared<T>(si); };
}

/// OMPL 1.5.2's BIT* / ABIT* progress properties "current free states", "current graph vertices"
/// and "number of segments in solution path" walk the planner's graph and solution from
/// ompl::tools::Benchmark's progress thread while solve() rewires them, unsynchronised: `wmrnav
/// bench` died with SIGSEGV in NearestNeighborsGNAT::list (exp1, kBITstar, default.yaml). These
/// three are dropped; the counters (best cost, collision checks, nearest-neighbour calls) stay.
template <class T>
class WithoutGraphWalkingProgress : public T {
 public:
  explicit WithoutGraphWalkingProgress(const ob::SpaceInformationPtr& si) : T(si) {
    for (const char* k : {"current free states INTEGER", "current graph vertices INTEGER",
                          "number of segments in solution path INTEGER"})
      this->plannerProgressProperties_.erase(k);
  }
};
}  // namespace

PlannerRegistry& PlannerRegistry::instance() {
  // Never destroyed: plugin factories live in libraries that are never unloaded either.
  static PlannerRegistry* r = [] {
    auto* p = new PlannerRegistry();
    p->addStockPlanners();
    p->addWmrnavPlanners();
    return p;
  }();
  return *r;
}

bool PlannerRegistry::admitLocked(const std::string& name, bool hasFactory) const {
  checkName(name);
  if (!hasFactory) throw InvalidArgument("planner registry: null factory for '" + name + "'");
  if (!planners_.count(name) && !wrappers_.count(name)) return true;
  // A built-in name, or a second plugin copy later on the search path: the first one wins.
  if (loadingPlugins_) return false;
  throw InvalidArgument("planner registry: '" + name + "' is already registered");
}

void PlannerRegistry::add(const std::string& name, PlannerFactory factory,
                          const std::string& description) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  if (admitLocked(name, static_cast<bool>(factory)))
    planners_[name] = {std::move(factory), description};
}

void PlannerRegistry::addWrapper(const std::string& name, PlannerWrapperFactory factory,
                                 const std::string& description) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  if (admitLocked(name, static_cast<bool>(factory)))
    wrappers_[name] = {std::move(factory), description};
}

void PlannerRegistry::addWmrnavPlanners() {
  add("wmrnav::AStar", make<AStar>(),
      "A* on a lattice over the bounds (paper section 3.1); footprint fast path with "
      "makeSimpleSetup");
  addWrapper(
      "wmrnav::Simplified",
      [](const ob::SpaceInformationPtr& si, ob::PlannerPtr inner) -> ob::PlannerPtr {
        return std::make_shared<SmoothedPlanner>(si, std::move(inner),
                                                 SmoothedPlanner::Options{true, false});
      },
      "inner planner + OMPL PathSimplifier::simplifyMax");
  addWrapper(
      "wmrnav::Smoothed",
      [](const ob::SpaceInformationPtr& si, ob::PlannerPtr inner) -> ob::PlannerPtr {
        return std::make_shared<SmoothedPlanner>(si, std::move(inner),
                                                 SmoothedPlanner::Options{false, true});
      },
      "inner planner + wmrnav B-spline smoother (footprint-verified; needs makeSimpleSetup)");
}

void PlannerRegistry::addStockPlanners() {
  const std::string o = "OMPL stock planner";
  add("geometric::RRT", make<og::RRT>(), o);
  add("geometric::RRTConnect", make<og::RRTConnect>(), o);
  add("geometric::RRTstar", make<og::RRTstar>(), o + " (asymptotically optimal)");
  add("geometric::InformedRRTstar", make<og::InformedRRTstar>(), o + " (asymptotically optimal)");
  add("geometric::SORRTstar", make<og::SORRTstar>(), o + " (asymptotically optimal)");
  add("geometric::RRTsharp", make<og::RRTsharp>(), o + " (asymptotically optimal)");
  add("geometric::RRTXstatic", make<og::RRTXstatic>(), o + " (asymptotically optimal)");
  add("geometric::LBTRRT", make<og::LBTRRT>(), o + " (asymptotically near-optimal)");
  // Not geometric::LazyLBTRRT: Debian OMPL 1.5.2 aborts on an assertion in LPAstarOnGraph.
  add("geometric::TRRT", make<og::TRRT>(), o);
  add("geometric::BiTRRT", make<og::BiTRRT>(), o);
  add("geometric::LazyRRT", make<og::LazyRRT>(), o);
  add("geometric::BITstar", make<WithoutGraphWalkingProgress<og::BITstar>>(),
      o + " (asymptotically optimal)");
  add("geometric::ABITstar", make<WithoutGraphWalkingProgress<og::ABITstar>>(),
      o + " (asymptotically optimal)");
  add("geometric::AITstar", make<og::AITstar>(), o + " (asymptotically optimal)");
  add("geometric::PRM", make<og::PRM>(), o);
  add("geometric::PRMstar", make<og::PRMstar>(), o + " (asymptotically optimal)");
  add("geometric::LazyPRM", make<og::LazyPRM>(), o);
  add("geometric::LazyPRMstar", make<og::LazyPRMstar>(), o + " (asymptotically optimal)");
  add("geometric::SPARS", make<og::SPARS>(), o + " (sparse roadmap spanner)");
  add("geometric::SPARStwo", make<og::SPARStwo>(), o + " (sparse roadmap spanner)");
  add("geometric::KPIECE1", make<og::KPIECE1>(), o);
  add("geometric::BKPIECE1", make<og::BKPIECE1>(), o);
  add("geometric::LBKPIECE1", make<og::LBKPIECE1>(), o);
  add("geometric::FMT", make<og::FMT>(), o + " (asymptotically optimal, batch)");
  add("geometric::BFMT", make<og::BFMT>(), o + " (asymptotically optimal, batch)");
  add("geometric::EST", make<og::EST>(), o);
  add("geometric::BiEST", make<og::BiEST>(), o);
  add("geometric::ProjEST", make<og::ProjEST>(), o);
  add("geometric::SBL", make<og::SBL>(), o);
  add("geometric::STRIDE", make<og::STRIDE>(), o);
  add("geometric::PDST", make<og::PDST>(), o);
  add("geometric::SST", make<og::SST>(), o + " (asymptotically near-optimal)");
  add("geometric::RLRT", make<og::RLRT>(), o);
  add("geometric::BiRLRT", make<og::BiRLRT>(), o);
}

bool PlannerRegistry::containsLocked(const std::string& name) const {
  const auto [outer, inner] = splitWrapped(name);
  if (inner.empty()) return planners_.count(outer) > 0;
  return wrappers_.count(outer) > 0 && containsLocked(inner);
}

bool PlannerRegistry::contains(const std::string& name) const {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  return containsLocked(name);
}

std::vector<std::string> PlannerRegistry::names() const {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  std::vector<std::string> v;
  for (const auto& [k, e] : planners_) v.push_back(k);
  return v;
}

std::vector<std::string> PlannerRegistry::wrapperNames() const {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  std::vector<std::string> v;
  for (const auto& [k, e] : wrappers_) v.push_back(k);
  return v;
}

std::string PlannerRegistry::description(const std::string& name) const {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  if (auto it = planners_.find(name); it != planners_.end()) return it->second.description;
  if (auto it = wrappers_.find(name); it != wrappers_.end()) return it->second.description;
  throw InvalidArgument(unknownMessage(name));
}

std::string PlannerRegistry::unknownMessage(const std::string& name) const {
  std::vector<std::string> w;
  for (const auto& [k, e] : wrappers_) w.push_back(k + "(<planner>)");
  std::string msg = "unknown planner '" + name + "'; known planners: " + joined(names());
  if (!w.empty()) msg += "; wrappers: " + joined(w);
  return msg;
}

ob::PlannerPtr PlannerRegistry::createLocked(const std::string& name,
                                             const ob::SpaceInformationPtr& si) const {
  const auto [outer, inner] = splitWrapped(name);
  if (inner.empty()) return planners_.at(outer).factory(si);
  return wrappers_.at(outer).factory(si, createLocked(inner, si));
}

ob::PlannerPtr PlannerRegistry::create(const std::string& name, const ob::SpaceInformationPtr& si,
                                       const PlannerParams& params) {
  if (!si) throw InvalidArgument("planner registry: null SpaceInformation for '" + name + "'");
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  if (!containsLocked(name) && this == &instance() && !pluginsTried_) loadPlugins();
  if (!containsLocked(name)) throw InvalidArgument(unknownMessage(name));
  ob::PlannerPtr planner = createLocked(name, si);
  if (!planner) throw InvalidArgument("planner registry: factory for '" + name + "' returned null");
  setParams(*planner, params);
  return planner;
}

void PlannerRegistry::setParams(ob::Planner& planner, const PlannerParams& params) {
  auto& ps = planner.params();
  for (const auto& [key, value] : params) {
    if (!ps.hasParam(key)) {
      std::vector<std::string> known;
      ps.getParamNames(known);
      throw InvalidArgument("planner '" + planner.getName() + "': unknown parameter '" + key +
                            "'; its parameters: " + joined(known));
    }
    bool ok = false;
    try {
      ok = ps.setParam(key, value);
    } catch (const std::exception&) {
      ok = false;  // OMPL throws on values its lexical cast cannot read
    }
    if (!ok) {
      const std::string range = ps[key].getRangeSuggestion();
      throw InvalidArgument("planner '" + planner.getName() + "': parameter '" + key +
                            "' rejected value '" + value + "'" +
                            (range.empty() ? "" : " (suggested range " + range + ")"));
    }
  }
}

std::size_t PlannerRegistry::loadPlugins() {
  using Entry = void (*)(PlannerRegistry&);
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  pluginsTried_ = true;
  const std::size_t before = planners_.size() + wrappers_.size();
  PluginLoader::instance().registerAll(this, "wmrnav_register_planners", loadingPlugins_,
                                       [this](void* fn) { reinterpret_cast<Entry>(fn)(*this); });
  return planners_.size() + wrappers_.size() - before;
}

}  // namespace wmrnav

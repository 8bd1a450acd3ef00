// PathPlanner on OMPL 1.5 (the only file that includes OMPL). Every source of randomness a
// listed planner uses is seeded from swarmplan::Rng here:
// - the state space's sampler allocator hands out RealVectorStateSamplers with their own seeds
//   (the uniform valid-state sampler and every planner sample through it);
// - the planner's own generator (`rng_`: goal bias, tree and cell selection) is seeded through a
//   subclass;
// - the path simplifier's generator likewise.
// Planners whose randomness cannot be reached are not offered: KPIECE1, BKPIECE1 and LBKPIECE1
// keep a private generator in their grid; informed planners (InformedRRTstar, SORRTstar,
// BITstar, ABITstar, AITstar) sample through informed samplers with their own generators;
// SPARS, SPARStwo, pRRT, pSBL and CForest run threads; STRIDE (its tree's pivots) and LBTRRT
// gave different results for one seed in the determinism test, and LazyLBTRRT fails an assertion
// inside OMPL 1.5.2 here. PRM and PRMstar check for a solution in
// a second thread and switch between growing and expanding the roadmap on the wall clock, so
// they run here through a single-threaded solve() that grows the roadmap and checks it at
// fixed points.
#include "swarmplan/planners/path/PathPlanner.hpp"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/Planner.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/est/ProjEST.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/pdst/PDST.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rlrt/BiRLRT.h>
#include <ompl/geometric/planners/rlrt/RLRT.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTXstatic.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/sst/SST.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <utility>

#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/Random.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace swarmplan {

std::string_view toString(PathOutcome outcome) {
  switch (outcome) {
    case PathOutcome::Exact:
      return "exact";
    case PathOutcome::Approximate:
      return "approximate";
    case PathOutcome::Timeout:
      return "timeout";
    case PathOutcome::InvalidStart:
      return "invalid-start";
    case PathOutcome::InvalidGoal:
      return "invalid-goal";
  }
  return "unknown";
}

double polylineLength(std::span<const Vec2> points) {
  double length = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  return length;
}

namespace {

// OMPL's logger is global; every outcome it would print is returned as a value instead.
void quietOmpl() {
  static std::once_flag once;
  std::call_once(once, [] { ompl::msg::setLogLevel(ompl::msg::LOG_ERROR); });
}

/// Work spent by one plan() call, shared by the checkers and the termination condition.
struct WorkMeter {
  long spent = 0;
  long budget = 0;
  const std::function<bool()>* cancel = nullptr;
  bool cancelled = false;
  bool exhausted() {
    ++spent;  // a poll is work too: lazy planners poll without checking anything
    if (cancel != nullptr && *cancel && (*cancel)()) cancelled = true;
    return cancelled || spent >= budget;
  }
};

/// A 32-bit seed for an OMPL generator (std::mt19937 keeps 32 bits of it).
std::uint_fast32_t nextSeed(Rng& rng) {
  return static_cast<std::uint_fast32_t>(rng.next() >> 32);
}

Vec2 toVec(const ob::State* s) {
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  return {v->values[0], v->values[1]};
}
void setState(ob::State* s, const Vec2& p) {
  auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  v->values[0] = p.x();
  v->values[1] = p.y();
}

class SeededRealVectorSampler final : public ob::RealVectorStateSampler {
 public:
  SeededRealVectorSampler(const ob::StateSpace* space, std::uint_fast32_t seed)
      : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

/// The position itself, for the planners that grid a projection of the space (ProjEST, SBL,
/// PDST); cells of a twentieth of the field's larger side.
class PositionProjection final : public ob::ProjectionEvaluator {
 public:
  PositionProjection(const ob::StateSpace* space, double cell)
      : ob::ProjectionEvaluator(space), cell_(cell) {}
  unsigned int getDimension() const override { return 2; }
  void defaultCellSizes() override { cellSizes_ = {cell_, cell_}; }
  void project(const ob::State* state, Eigen::Ref<Eigen::VectorXd> projection) const override {
    const auto* v = state->as<ob::RealVectorStateSpace::StateType>();
    projection(0) = v->values[0];
    projection(1) = v->values[1];
  }

 private:
  double cell_;
};

class FreeSpaceValidityChecker final : public ob::StateValidityChecker {
 public:
  FreeSpaceValidityChecker(const ob::SpaceInformationPtr& si, const FreeSpace& space,
                           WorkMeter& meter)
      : ob::StateValidityChecker(si), space_(space), meter_(meter) {}
  bool isValid(const ob::State* state) const override {
    ++meter_.spent;
    return space_.isFree(toVec(state));
  }

 private:
  const FreeSpace& space_;
  WorkMeter& meter_;
};

/// Exact motion checks: the whole segment keeps the clearance (FreeSpace::isFree(a, b)).
class FreeSpaceMotionValidator final : public ob::MotionValidator {
 public:
  FreeSpaceMotionValidator(const ob::SpaceInformationPtr& si, const FreeSpace& space,
                           WorkMeter& meter)
      : ob::MotionValidator(si), space_(space), meter_(meter) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    ++meter_.spent;
    const bool ok = space_.isFree(toVec(s1), toVec(s2));
    ok ? ++valid_ : ++invalid_;
    return ok;
  }

  // The last valid state by bisection on the exact segment test (a fixed number of halvings,
  // so the result is deterministic).
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& lastValid) const override {
    ++meter_.spent;
    const Vec2 a = toVec(s1), b = toVec(s2);
    if (space_.isFree(a, b)) {
      ++valid_;
      return true;
    }
    double lo = 0.0, hi = 1.0;
    if (!space_.isFree(a)) {
      hi = 0.0;
    } else {
      for (int k = 0; k < 40; ++k) {
        const double mid = 0.5 * (lo + hi);
        (space_.isFree(a, a + mid * (b - a)) ? lo : hi) = mid;
      }
    }
    lastValid.second = lo;
    if (lastValid.first != nullptr) setState(lastValid.first, a + lo * (b - a));
    ++invalid_;
    return false;
  }

 private:
  const FreeSpace& space_;
  WorkMeter& meter_;
};

/// A planner whose own generator (`rng_`) is seeded.
template <class P, class... Args>
ob::PlannerPtr makeSeeded(const ob::SpaceInformationPtr& si, std::uint_fast32_t seed,
                          Args... args) {
  struct Seeded final : P {
    Seeded(const ob::SpaceInformationPtr& s, std::uint_fast32_t seed_, Args... a) : P(s, a...) {
      this->rng_.setLocalSeed(seed_);
    }
  };
  return std::make_shared<Seeded>(si, seed, args...);
}
/// A planner that draws every random number through the space's samplers.
template <class P>
ob::PlannerPtr makeUnseeded(const ob::SpaceInformationPtr& si, std::uint_fast32_t) {
  return std::make_shared<P>(si);
}

/// PRM and PRM* in one thread: grow the roadmap one milestone at a time (PRM's own sampling
/// and connection strategy) and look for a start-goal connection every `kCheckEvery`
/// milestones; PRM stops at the first path, PRM* keeps the best until the budget runs out.
class SingleThreadPRM final : public og::PRM {
 public:
  SingleThreadPRM(const ob::SpaceInformationPtr& si, bool star, std::uint_fast32_t seed)
      : og::PRM(si, star) {
    rng_.setLocalSeed(seed);
  }

  ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
    checkValidity();
    auto* goal = dynamic_cast<ob::GoalSampleableRegion*>(pdef_->getGoal().get());
    if (goal == nullptr) return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
    while (const ob::State* st = pis_.nextStart())
      startM_.push_back(addMilestone(si_->cloneState(st)));
    if (startM_.empty()) return ob::PlannerStatus::INVALID_START;
    if (const ob::State* st = pis_.nextGoal(ptc))
      goalM_.push_back(addMilestone(si_->cloneState(st)));
    if (goalM_.empty()) return ob::PlannerStatus::INVALID_GOAL;
    if (!sampler_) sampler_ = si_->allocValidStateSampler();

    ob::PathPtr best;
    ob::Cost bestCost = opt_->infiniteCost();
    auto check = [&] {
      if (!sameComponent(startM_.front(), goalM_.front())) return false;
      ob::PathPtr p = constructSolution(startM_.front(), goalM_.front());
      if (!p) return false;
      const ob::Cost c = p->cost(opt_);
      if (!best || opt_->isCostBetterThan(c, bestCost)) {
        best = p;
        bestCost = c;
      }
      return true;
    };
    ob::State* work = si_->allocState();
    int sinceCheck = 0;
    bool done = check();
    while (!done && !ptc) {
      if (!sampler_->sample(work)) continue;
      addMilestone(si_->cloneState(work));
      if (++sinceCheck < kCheckEvery) continue;
      sinceCheck = 0;
      done = check() && !starStrategy_;
    }
    if (!done) check();
    si_->freeState(work);
    if (!best) return ob::PlannerStatus::TIMEOUT;
    ob::PlannerSolution solution(best);
    solution.setPlannerName(getName());
    pdef_->addSolutionPath(solution);
    return ob::PlannerStatus::EXACT_SOLUTION;
  }

 private:
  static constexpr int kCheckEvery = 10;
};

using PlannerFactory = ob::PlannerPtr (*)(const ob::SpaceInformationPtr&, std::uint_fast32_t);

struct PlannerKind {
  const char* name;
  PlannerFactory make;
};

const std::vector<PlannerKind>& plannerKinds() {
  static const std::vector<PlannerKind> kinds = {
      {"RRTConnect", [](const ob::SpaceInformationPtr& si,
                        std::uint_fast32_t s) { return makeSeeded<og::RRTConnect>(si, s, false); }},
      {"RRT", [](const ob::SpaceInformationPtr& si,
                 std::uint_fast32_t s) { return makeSeeded<og::RRT>(si, s, false); }},
      {"RRTstar", &makeSeeded<og::RRTstar>},
      {"RRTsharp", &makeSeeded<og::RRTsharp>},
      {"RRTXstatic", &makeSeeded<og::RRTXstatic>},
      {"LazyRRT", &makeSeeded<og::LazyRRT>},
      {"TRRT", &makeSeeded<og::TRRT>},
      {"BiTRRT", &makeUnseeded<og::BiTRRT>},
      {"SST", &makeSeeded<og::SST>},
      {"EST", &makeSeeded<og::EST>},
      {"BiEST", &makeSeeded<og::BiEST>},
      {"ProjEST", &makeSeeded<og::ProjEST>},
      {"SBL", &makeSeeded<og::SBL>},
      {"PDST", &makeSeeded<og::PDST>},
      {"RLRT", &makeSeeded<og::RLRT>},
      {"BiRLRT", &makeSeeded<og::BiRLRT>},
      {"PRM",
       [](const ob::SpaceInformationPtr& si, std::uint_fast32_t s) -> ob::PlannerPtr {
         return std::make_shared<SingleThreadPRM>(si, false, s);
       }},
      {"PRMstar",
       [](const ob::SpaceInformationPtr& si, std::uint_fast32_t s) -> ob::PlannerPtr {
         auto p = std::make_shared<SingleThreadPRM>(si, true, s);
         p->setName("PRMstar");
         return p;
       }},
      {"LazyPRM", &makeUnseeded<og::LazyPRM>},
      {"LazyPRMstar", &makeUnseeded<og::LazyPRMstar>},
      {"FMT", &makeUnseeded<og::FMT>},
      {"BFMT", &makeUnseeded<og::BFMT>},
  };
  return kinds;
}

class SeededSimplifier final : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, std::uint_fast32_t seed)
      : og::PathSimplifier(si) {
    rng_.setLocalSeed(seed);
  }
};

// Points every `step` metres along the polyline (its vertices included).
std::vector<Vec2> densify(const std::vector<Vec2>& points, double step) {
  std::vector<Vec2> out;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const Vec2 d = points[i + 1] - points[i];
    const int n = std::max(1, static_cast<int>(std::ceil(d.norm() / step)));
    for (int k = 0; k < n; ++k) out.push_back(points[i] + (static_cast<double>(k) / n) * d);
  }
  out.push_back(points.back());
  return out;
}

// Greedy shortcut: from each kept waypoint, jump to the farthest later one in plain view.
std::vector<Vec2> shortcut(const std::vector<Vec2>& points, const FreeSpace& space) {
  if (points.size() <= 2) return points;
  std::vector<Vec2> out{points.front()};
  std::size_t i = 0;
  while (i + 1 < points.size()) {
    std::size_t j = points.size() - 1;
    while (j > i + 1 && !space.isFree(points[i], points[j])) --j;
    out.push_back(points[j]);
    i = j;
  }
  return out;
}

}  // namespace

struct PathPlanner::Impl {
  Impl(const Field& field, const PathPlannerOptions& o, std::uint64_t s)
      : options(o), seed(s), space(field, o.clearance) {}
  PathPlannerOptions options;
  std::uint64_t seed;
  FreeSpace space;
  PlannerFactory make = nullptr;
};

PathPlanner::PathPlanner(const Field& field, const PathPlannerOptions& options,
                         std::uint64_t seed) {
  if (options.workBudget < 1)
    throw InputError("path planner: work budget " + std::to_string(options.workBudget) +
                     " must be at least 1");
  if (!std::isfinite(options.range) || options.range < 0.0)
    throw InputError("path planner: range must be a finite distance >= 0 m");
  if (!std::isfinite(options.goalTolerance) || options.goalTolerance <= 0.0)
    throw InputError("path planner: goal tolerance must be a finite distance > 0 m");
  impl_ = std::make_unique<Impl>(field, options, seed);
  for (const PlannerKind& k : plannerKinds())
    if (options.planner == k.name) impl_->make = k.make;
  if (impl_->make == nullptr) {
    std::string names;
    for (const std::string& n : plannerNames()) names += (names.empty() ? "" : ", ") + n;
    throw UnknownNameError("path planner '" + options.planner + "' is not one of: " + names);
  }
  quietOmpl();
}

PathPlanner::~PathPlanner() = default;
PathPlanner::PathPlanner(PathPlanner&&) noexcept = default;
PathPlanner& PathPlanner::operator=(PathPlanner&&) noexcept = default;

void PathPlanner::setObstacles(std::span<const Vec2> points) {
  impl_->space.setObstaclePoints(points);
}

void PathPlanner::setObstacles(const SharedMapView& map) {
  std::vector<Vec2> points;
  map.obstacles(points);
  impl_->space.setObstaclePoints(points);
}

const PathPlannerOptions& PathPlanner::options() const {
  return impl_->options;
}
const FreeSpace& PathPlanner::freeSpace() const {
  return impl_->space;
}

const std::vector<std::string>& PathPlanner::plannerNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const PlannerKind& k : plannerKinds()) n.emplace_back(k.name);
    return n;
  }();
  return names;
}

PathResult PathPlanner::plan(const Pose2& from, const Vec2& to, std::uint64_t attempt,
                             const std::function<bool()>& cancel) const {
  const Impl& m = *impl_;
  const Vec2 start = from.position;
  if (!std::isfinite(start.x()) || !std::isfinite(start.y()) || !std::isfinite(to.x()) ||
      !std::isfinite(to.y()))
    throw InputError("path planner: start and goal coordinates must be finite");
  PathResult result;
  if (!m.space.isFree(start)) {
    result.outcome = PathOutcome::InvalidStart;
    return result;
  }
  if (!m.space.isFree(to)) {
    result.outcome = PathOutcome::InvalidGoal;
    return result;
  }
  if (m.space.isFree(start, to)) {
    result.outcome = PathOutcome::Exact;
    result.waypoints = {start, to};
    result.length = (to - start).norm();
    result.work = 1;
    return result;
  }

  Rng streams(m.seed, RngCategory::Planner, attempt);
  auto samplerSeeds = std::make_shared<Rng>(streams.next());
  const std::uint_fast32_t plannerSeed = nextSeed(streams);
  const std::uint_fast32_t simplifierSeed = nextSeed(streams);

  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  const Box2& box = m.space.field().bounds();
  bounds.setLow(0, box.min.x());
  bounds.setLow(1, box.min.y());
  bounds.setHigh(0, box.max.x());
  bounds.setHigh(1, box.max.y());
  space->setBounds(bounds);
  space->setStateSamplerAllocator([samplerSeeds](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    return std::make_shared<SeededRealVectorSampler>(s, nextSeed(*samplerSeeds));
  });

  WorkMeter meter;
  meter.budget = m.options.workBudget;
  meter.cancel = &cancel;
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<FreeSpaceValidityChecker>(si, m.space, meter));
  si->setMotionValidator(std::make_shared<FreeSpaceMotionValidator>(si, m.space, meter));
  si->setup();
  // After setup(), which registers OMPL's own default projection for the space.
  space->registerDefaultProjection(std::make_shared<PositionProjection>(
      space.get(), std::max(box.size().maxCoeff(), 1e-3) / 20));

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  {
    ob::ScopedState<ob::RealVectorStateSpace> s(space), g(space);
    s[0] = start.x();
    s[1] = start.y();
    g[0] = to.x();
    g[1] = to.y();
    pdef->setStartAndGoalStates(s, g, m.options.goalTolerance);
  }

  ob::PlannerPtr planner = m.make(si, plannerSeed);
  planner->setProblemDefinition(pdef);
  if (m.options.range > 0.0 && planner->params().hasParam("range"))
    planner->params().setParam("range", std::to_string(m.options.range));
  planner->setup();
  const ob::PlannerTerminationCondition ptc([&meter] { return meter.exhausted(); });
  const ob::PlannerStatus status = planner->solve(ptc);
  result.work = meter.spent;
  result.cancelled = meter.cancelled;

  const bool exact = status == ob::PlannerStatus::EXACT_SOLUTION && pdef->hasExactSolution();
  const bool approximate =
      !exact && pdef->hasSolution() && status == ob::PlannerStatus::APPROXIMATE_SOLUTION;
  if (!exact && !approximate) {
    result.outcome = PathOutcome::Timeout;
    return result;
  }
  auto path = std::static_pointer_cast<og::PathGeometric>(pdef->getSolutionPath());
  og::PathGeometric simplified(*path);
  if (m.options.simplify && simplified.getStateCount() > 2) {
    SeededSimplifier simplifier(si, simplifierSeed);
    simplifier.reduceVertices(simplified);
    simplifier.shortcutPath(simplified);
  }
  std::vector<Vec2> points;
  points.reserve(simplified.getStateCount() + 2);
  points.push_back(start);
  for (std::size_t i = 0; i < simplified.getStateCount(); ++i) {
    const Vec2 p = toVec(simplified.getState(i));
    if ((p - points.back()).norm() > 1e-12) points.push_back(p);
  }
  // An exact path ends on the goal itself (the planner stops within the goal tolerance).
  if (exact && (points.back() - to).norm() > 1e-12) {
    if (m.space.isFree(points.back(), to)) {
      points.push_back(to);
    }
  }
  // String pulling: shortcut over points spread along the path, twice, pulls the path taut
  // around the obstacles it bends at (deterministic: no random numbers).
  if (m.options.simplify) {
    points = shortcut(points, m.space);
    const double step = std::max(0.1, 0.5 * m.options.clearance);
    for (int round = 0; round < 2 && points.size() > 2; ++round)
      points = shortcut(densify(points, step), m.space);
  }
  result.outcome = exact ? PathOutcome::Exact : PathOutcome::Approximate;
  result.waypoints = std::move(points);
  result.length = polylineLength(result.waypoints);
  result.goalDistance = (result.waypoints.back() - to).norm();
  return result;
}

}  // namespace swarmplan

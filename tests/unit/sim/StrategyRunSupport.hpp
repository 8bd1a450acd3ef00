#pragma once
// Runs a scenario the way runSimulation does, but keeps the World (and so the controllers and
// their strategies) for the test to look into; and measures the share of a region that the
// rovers' true tracks swept with a given swath.

#include <functional>
#include <memory>
#include <vector>

#include "swarmplan/planners/strategies/StrategyRegistry.hpp"
#include "swarmplan/scenario/RoverAssembly.hpp"
#include "swarmplan/scenario/Scenario.hpp"
#include "swarmplan/sim/CubeLayout.hpp"
#include "swarmplan/sim/World.hpp"
#include "swarmplan/swarm/BehaviourController.hpp"

namespace swarmplan::testing {

/// A scenario's world with BehaviourControllers, and true tracks sampled every tick.
class StrategyRun final : public WorldObserver {
 public:
  StrategyRun(const Scenario& s, const StrategyRegistry& registry)
      : field_(s.buildField()),
        known_(Field::create(field_.name(), PolygonWithHoles{field_.outer(), {}}, field_.zone(),
                             field_.name())) {
    const std::vector<Pose2> starts = s.resolvedStartPoses();
    const CubeLayout layout =
        placeCubes(field_, parseDistribution(s.distribution), s.world.cubes, starts, s.seed);
    world_ = std::make_unique<World>(field_, s.world, starts, layout.cubes, s.seed);
    world_->setControllers(
        buildControllers(s, registry, starts, SwarmEnvironment{&known_, nullptr, nullptr}));
    world_->setFailures(s.failures);
    world_->addObserver(this);
    tracks_.assign(starts.size(), {});
    afterTick(*world_);
  }

  void afterTick(const World& w) override {
    for (std::size_t i = 0; i < w.rovers().size(); ++i) {
      const Vec2 p = w.rovers()[i].pose.position;
      if (tracks_[i].empty() || (tracks_[i].back() - p).norm() > 0.05) tracks_[i].push_back(p);
    }
  }

  World& world() { return *world_; }
  const Field& knownField() const { return known_; }
  template <class S>
  const S& strategy(int rover) const {
    const auto& c = dynamic_cast<const BehaviourController&>(world_->controller(RoverId{rover}));
    return dynamic_cast<const S&>(c.strategy());
  }
  /// True positions, a point each time a rover has moved 5 cm.
  const std::vector<std::vector<Vec2>>& tracks() const { return tracks_; }

 private:
  Field field_;
  Field known_;
  std::unique_ptr<World> world_;
  std::vector<std::vector<Vec2>> tracks_;
};

/// A grid of points (`step` apart) over `box` where `inside` holds; marks those within
/// `radius` of any segment of `paths`.
class SweepGrid {
 public:
  SweepGrid(const Box2& box, double step, const std::function<bool(const Vec2&)>& inside)
      : box_(box), step_(step) {
    nx_ = static_cast<int>(std::floor(box.size().x() / step)) + 1;
    ny_ = static_cast<int>(std::floor(box.size().y() / step)) + 1;
    in_.assign(static_cast<std::size_t>(nx_ * ny_), 0);
    swept_.assign(in_.size(), 0);
    for (int j = 0; j < ny_; ++j)
      for (int i = 0; i < nx_; ++i) in_[index(i, j)] = inside(point(i, j)) ? 1 : 0;
  }
  [[nodiscard]] Vec2 point(int i, int j) const {
    return box_.min + Vec2(i * step_ + 0.5 * step_, j * step_ + 0.5 * step_);
  }
  void sweep(const std::vector<Vec2>& path, double radius) {
    for (std::size_t k = 0; k + 1 < path.size() || (path.size() == 1 && k == 0); ++k) {
      const Vec2& a = path[k];
      const Vec2& b = path.size() == 1 ? path[k] : path[k + 1];
      const Vec2 lo = a.cwiseMin(b) - Vec2(radius, radius) - box_.min;
      const Vec2 hi = a.cwiseMax(b) + Vec2(radius, radius) - box_.min;
      const int i0 = std::max(0, static_cast<int>(std::floor(lo.x() / step_)));
      const int j0 = std::max(0, static_cast<int>(std::floor(lo.y() / step_)));
      const int i1 = std::min(nx_ - 1, static_cast<int>(std::ceil(hi.x() / step_)));
      const int j1 = std::min(ny_ - 1, static_cast<int>(std::ceil(hi.y() / step_)));
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i)
          if (distanceToSegment(point(i, j), a, b) <= radius) swept_[index(i, j)] = 1;
    }
  }
  /// Share of the inside points that are swept and also pass `filter`.
  [[nodiscard]] double sweptShare(const std::function<bool(const Vec2&)>& filter = {}) const {
    long in = 0, swept = 0;
    for (int j = 0; j < ny_; ++j)
      for (int i = 0; i < nx_; ++i) {
        if (!in_[index(i, j)] || (filter && !filter(point(i, j)))) continue;
        ++in;
        swept += swept_[index(i, j)];
      }
    return in > 0 ? static_cast<double>(swept) / static_cast<double>(in) : 0.0;
  }
  [[nodiscard]] long insideCount() const {
    long in = 0;
    for (auto v : in_) in += v;
    return in;
  }
  [[nodiscard]] bool swept(const Vec2& p) const {
    const int i = static_cast<int>(std::floor((p.x() - box_.min.x()) / step_));
    const int j = static_cast<int>(std::floor((p.y() - box_.min.y()) / step_));
    return i >= 0 && j >= 0 && i < nx_ && j < ny_ && swept_[index(i, j)] != 0;
  }

 private:
  [[nodiscard]] std::size_t index(int i, int j) const {
    return static_cast<std::size_t>(j * nx_ + i);
  }
  Box2 box_;
  double step_;
  int nx_ = 0, ny_ = 0;
  std::vector<std::uint8_t> in_, swept_;
};

}  // namespace swarmplan::testing

#include "swarmplan/sim/ReplayRecorder.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <iterator>
#include <limits>
#include <utility>

namespace swarmplan {

namespace {

/// Heat level of a coverage count: 0 unseen, then 1 + floor(log2(count)), at most 15.
std::uint8_t heatLevel(std::uint32_t count) {
  if (count == 0) return 0;
  return static_cast<std::uint8_t>(std::min<int>(15, std::bit_width(count)));
}

ReplayLog::CubeCode codeOf(CubeState s) {
  switch (s) {
    case CubeState::Carried:
      return ReplayLog::CubeCode::Carried;
    case CubeState::Collected:
      return ReplayLog::CubeCode::Collected;
    case CubeState::Field:
      break;
  }
  return ReplayLog::CubeCode::Field;
}

}  // namespace

void ReplayRecorder::start(const World& world) {
  started_ = true;
  const WorldParams& p = world.params();
  log_.tick = p.tick;
  interval_ = p.traceInterval < 0.0 ? 0.0 : p.traceInterval;
  for (const CubeTruth& c : world.cubes()) {
    log_.initialCubes.push_back(c.position);
    cubes_.push_back({codeOf(c.state), c.position, c.carrier, c.state == CubeState::Carried});
  }
  counters_.assign(world.rovers().size(), {});
  for (std::size_t i = 0; i < counters_.size(); ++i) counters_[i].rover = static_cast<int>(i);

  double resolution = p.coverage.resolution;
  coverage_.emplace(world.field(), resolution);
  const double cells = static_cast<double>(coverage_->cols()) * coverage_->rows();
  if (cells > static_cast<double>(kMaxCoverageCells)) {
    resolution *= std::ceil(std::sqrt(cells / static_cast<double>(kMaxCoverageCells)));
    coverage_.emplace(world.field(), resolution);
  }
  log_.coverageOrigin = coverage_->origin();
  log_.coverageResolution = coverage_->resolution();
  log_.coverageCols = coverage_->cols();
  log_.coverageRows = coverage_->rows();
  levels_.assign(static_cast<std::size_t>(coverage_->cols()) * coverage_->rows(), 0);
}

void ReplayRecorder::afterTick(const World& world) {
  if (!started_) start(world);
  const double res = coverage_->resolution();
  const Vec2& origin = coverage_->origin();
  for (const CameraCapture& c : world.captures()) {
    coverage_->markSeen(c.footprint[0], c.footprint[1], c.footprint[2], c.footprint[3]);
    double x0 = c.footprint[0].x(), x1 = x0, y0 = c.footprint[0].y(), y1 = y0;
    for (const Vec2& q : c.footprint) {
      x0 = std::min(x0, q.x());
      x1 = std::max(x1, q.x());
      y0 = std::min(y0, q.y());
      y1 = std::max(y1, q.y());
    }
    auto cell = [&](double v, double o, int n) {
      return std::clamp(static_cast<int>(std::floor((v - o) / res)), 0, n - 1);
    };
    dirty_.push_back(
        {cell(x0, origin.x(), coverage_->cols()), cell(y0, origin.y(), coverage_->rows()),
         cell(x1, origin.x(), coverage_->cols()), cell(y1, origin.y(), coverage_->rows())});
  }
  const double t = world.now().seconds;
  if (interval_ > 0.0 && t + 1e-9 < static_cast<double>(samples_) * interval_) return;
  sample(world, t);
  if (interval_ > 0.0)
    while (static_cast<double>(samples_) * interval_ <= t + 1e-9) ++samples_;
}

void ReplayRecorder::sample(const World& world, double t) {
  log_.frames.push_back(t);
  // Cubes: a new state, carrier or a move of more than 5 mm.
  const auto& cubes = world.cubes();
  for (std::size_t i = 0; i < cubes.size(); ++i) {
    const CubeTruth& c = cubes[i];
    CubeSeen& seen = cubes_[i];
    if (c.state == CubeState::Carried) seen.everCarried = true;
    ReplayLog::CubeCode code = codeOf(c.state);
    if (code == ReplayLog::CubeCode::Field && !seen.everCarried &&
        (seen.state == ReplayLog::CubeCode::Pushed ||
         (c.position - log_.initialCubes[i]).norm() > 0.005))
      code = ReplayLog::CubeCode::Pushed;
    const bool moved = (c.position - seen.position).norm() > 0.005;
    if (code == seen.state && c.carrier == seen.carrier &&
        (!moved || code == ReplayLog::CubeCode::Carried))
      continue;
    seen.state = code;
    seen.position = c.position;
    seen.carrier = c.carrier;
    log_.cubes.push_back({t, static_cast<int>(i), code, c.position, c.carrier});
  }
  // Counters.
  const auto& rovers = world.rovers();
  for (std::size_t i = 0; i < rovers.size(); ++i) {
    ReplayLog::CounterEvent& last = counters_[i];
    const RoverTruth& r = rovers[i];
    if (r.pickups == last.pickups && r.failedGrabs == last.failedGrabs &&
        r.dropoffs == last.dropoffs)
      continue;
    last.t = t;
    last.pickups = r.pickups;
    last.failedGrabs = r.failedGrabs;
    last.dropoffs = r.dropoffs;
    log_.counters.push_back(last);
  }
  // Coverage: the cells under the footprints since the last sample whose level changed.
  const int cols = coverage_->cols();
  for (const CellBox& b : dirty_) {
    for (int row = b.row0; row <= b.row1; ++row) {
      for (int col = b.col0; col <= b.col1; ++col) {
        const std::size_t k = static_cast<std::size_t>(row) * static_cast<std::size_t>(cols) +
                              static_cast<std::size_t>(col);
        const std::uint8_t level = heatLevel(coverage_->count(col, row));
        if (level == levels_[k]) continue;
        levels_[k] = level;
        log_.coverage.push_back({t, 2, col, row, level});
      }
    }
  }
  dirty_.clear();
}

void ReplayRecorder::addMapUpdates(const std::vector<MapUpdate>& updates, const SharedMap& map) {
  // The updates are applied again, batch by batch, to a map of the same kind, and its layers
  // compared at every frame: whatever SharedMap makes of an update (a cell marked, an
  // obstacle cleared), the log follows it.
  const double res = map.resolution();
  log_.mapResolution = res;
  SharedMap replay(res);
  using Cells = std::vector<std::pair<int, int>>;
  Cells layers[2];
  std::vector<Vec2> centres;
  auto cellsOf = [&](int layer) {
    centres.clear();
    if (layer == 0)
      replay.visited(centres);
    else
      replay.obstacles(centres);
    Cells out;
    out.reserve(centres.size());
    for (const Vec2& c : centres)
      out.emplace_back(static_cast<int>(std::floor(c.x() / res)),
                       static_cast<int>(std::floor(c.y() / res)));
    std::sort(out.begin(), out.end());
    return out;
  };
  auto compare = [&](double t) {
    for (int layer = 0; layer < 2; ++layer) {
      Cells now = cellsOf(layer);
      Cells added, removed;
      std::set_difference(now.begin(), now.end(), layers[layer].begin(), layers[layer].end(),
                          std::back_inserter(added));
      std::set_difference(layers[layer].begin(), layers[layer].end(), now.begin(), now.end(),
                          std::back_inserter(removed));
      for (const auto& [col, row] : added) log_.mapCells.push_back({t, layer, col, row, 1});
      for (const auto& [col, row] : removed) log_.mapCells.push_back({t, layer, col, row, 0});
      layers[layer] = std::move(now);
    }
  };
  std::size_t frame = 0;
  bool pending = false;
  for (std::size_t i = 0; i < updates.size();) {
    const std::uint64_t batch = updates[i].batch;
    const double t = static_cast<double>(batch) * log_.tick;
    // Frames before this batch see what was applied so far.
    while (frame < log_.frames.size() && log_.frames[frame] + 1e-9 < t) {
      if (pending) compare(log_.frames[frame]);
      pending = false;
      ++frame;
    }
    for (; i < updates.size() && updates[i].batch == batch; ++i) {
      const MapUpdate& u = updates[i];
      switch (u.kind) {
        case MapUpdate::Kind::Obstacle:
          replay.queueObstacle(u.from, u.point);
          break;
        case MapUpdate::Kind::Visited:
          replay.queueVisited(u.from, u.point);
          break;
        case MapUpdate::Kind::Free:
          replay.queueFree(u.from, u.point, u.radius);
          break;
        case MapUpdate::Kind::Expired:
          // The map removed these after the batch's queue: last in rover-id order, and only
          // the cell itself (its centre, at distance 0).
          replay.queueFree(RoverId{std::numeric_limits<int>::max()}, u.point, 0.0);
          break;
      }
    }
    replay.apply();
    pending = true;
  }
  if (pending)
    compare(frame < log_.frames.size() ? log_.frames[frame]
                                       : static_cast<double>(updates.back().batch) * log_.tick);
}

ReplayLog ReplayRecorder::take() {
  ReplayLog out = std::move(log_);
  log_ = {};
  return out;
}

}  // namespace swarmplan

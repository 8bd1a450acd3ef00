#include "swarmplan/swarm/MapWriter.hpp"

#include <algorithm>
#include <cmath>
#include <variant>

#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/Parameters.hpp"

namespace swarmplan {

void MapWriterParams::describe(ParameterTable& t, const std::string& p) {
  t.add(p + "peer_radius", &peerRadius, "m",
        "a sonar echo this close to another rover's broadcast position is that rover, not an "
        "obstacle",
        0.0, 100.0);
  t.add(p + "peer_speed", &peerSpeed, "m/s",
        "how fast a rover may have moved between its broadcast pose and an echo", 0.0, 100.0);
  t.add(p + "peer_max_age", &peerMaxAge, "s",
        "a broadcast pose further in time from an echo than this explains nothing", 0.0, 3600.0);
  t.add(p + "hold", &hold, "s", "an echo waits this long for the poses other rovers sent after it",
        0.0, 3600.0);
  t.add(p + "clear_radius", &clearRadius, "m",
        "a broadcast pose clears the obstacle cells within this radius (the rover stands there)",
        0.0, 100.0);
  t.add(p + "wall_margin", &wallMargin, "m",
        "an echo outside the known field or this close to its walls and known rocks is them", 0.0,
        100.0);
  t.add(p + "obstacle_lifetime", &obstacleLifetime, "s",
        "an obstacle cell no echo confirms for this long is forgotten (0: never)", 0.0, 1e9);
}

MapWriter::MapWriter(SharedMap& map, const MapWriterParams& params, const Field* knownField)
    : map_(map), params_(params), knownField_(knownField) {
  for (const double v : {params.peerRadius, params.peerSpeed, params.peerMaxAge, params.hold,
                         params.clearRadius, params.wallMargin})
    if (!(v >= 0.0) || !std::isfinite(v))
      throw InputError(
          "map writer: peer_radius, peer_speed, peer_max_age, hold, clear_radius "
          "and wall_margin must be finite and >= 0");
  map_.setObstacleLifetime(params.obstacleLifetime);
  cell_ = std::max(1e-3, params.peerRadius + params.peerSpeed * params.peerMaxAge);
}

void MapWriter::hear(const Envelope& e) {
  if (const auto* v = std::get_if<VisitedMessage>(&e.message)) {
    map_.queueVisited(e.from, v->point);
  } else if (const auto* o = std::get_if<ObstacleMessage>(&e.message)) {
    ++counts_.echoes;
    held_.push_back(Echo{e.from, o->point, e.sent.seconds});
  } else if (const auto* p = std::get_if<PoseMessage>(&e.message)) {
    ++counts_.poses;
    if (e.from.value < 0) return;
    if (peers_.size() <= e.from.index()) peers_.resize(e.from.index() + 1);
    std::deque<PoseSample>& samples = peers_[e.from.index()].samples;
    samples.push_back(PoseSample{p->pose.position, e.sent.seconds});
    indexStale_ = true;
    // Older samples than any held echo can still need are forgotten.
    const double keep = params_.peerMaxAge + params_.hold;
    while (samples.size() > 1 && samples.front().sent < e.sent.seconds - keep) samples.pop_front();
    if (params_.clearRadius > 0.0) map_.queueFree(e.from, p->pose.position, params_.clearRadius);
  }
}

std::int64_t MapWriter::cellOf(const Vec2& p) const {
  // Cells of a 2^20-wide grid about the origin: far beyond any field the map can hold.
  const auto k = [&](double v) {
    return static_cast<std::int64_t>(std::clamp(std::floor(v / cell_), -524288.0, 524287.0));
  };
  return (k(p.x()) + 524288) * 1048576 + (k(p.y()) + 524288);
}

void MapWriter::indexSamples() {
  index_.clear();
  for (std::size_t id = 0; id < peers_.size(); ++id)
    for (const PoseSample& s : peers_[id].samples)
      if (std::isfinite(s.position.x()) && std::isfinite(s.position.y()))
        index_.push_back(IndexedSample{cellOf(s.position), id, s});
  std::sort(index_.begin(), index_.end(),
            [](const IndexedSample& a, const IndexedSample& b) { return a.cell < b.cell; });
  indexStale_ = false;
}

bool MapWriter::explainedByPeer(const Echo& echo) const {
  if (!std::isfinite(echo.point.x()) || !std::isfinite(echo.point.y())) return false;
  const std::int64_t centre = cellOf(echo.point);
  for (const std::int64_t dx : {-1048576, 0, 1048576})
    for (const std::int64_t dy : {-1, 0, 1}) {
      const std::int64_t cell = centre + dx + dy;
      auto it = std::lower_bound(index_.begin(), index_.end(), cell,
                                 [](const IndexedSample& a, std::int64_t c) { return a.cell < c; });
      for (; it != index_.end() && it->cell == cell; ++it) {
        if (it->peer == echo.from.index()) continue;
        const double dt = std::abs(it->sample.sent - echo.sent);
        if (dt > params_.peerMaxAge) continue;
        const double reach = params_.peerRadius + params_.peerSpeed * dt;
        if ((it->sample.position - echo.point).squaredNorm() <= reach * reach) return true;
      }
    }
  return false;
}

bool MapWriter::explainedByWall(const Vec2& point) const {
  if (knownField_ == nullptr) return false;
  if (!knownField_->contains(point)) return true;
  return knownField_->clearance(point) < params_.wallMargin;
}

std::size_t MapWriter::update(SimTime now) {
  while (!held_.empty() && held_.front().sent + params_.hold <= now.seconds + 1e-9) {
    if (indexStale_) indexSamples();
    const Echo echo = held_.front();
    held_.pop_front();
    if (explainedByPeer(echo)) {
      ++counts_.peerEchoes;
    } else if (explainedByWall(echo.point)) {
      ++counts_.wallEchoes;
    } else {
      ++counts_.recorded;
      map_.queueObstacle(echo.from, echo.point);
    }
  }
  return map_.apply(now.seconds);
}

}  // namespace swarmplan

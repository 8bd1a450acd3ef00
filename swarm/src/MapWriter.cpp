#include "swarmplan/swarm/MapWriter.hpp"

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
  t.add(p + "hold", &hold, "s",
        "an echo waits this long for the poses other rovers sent after it", 0.0, 3600.0);
  t.add(p + "clear_radius", &clearRadius, "m",
        "a broadcast pose clears the obstacle cells within this radius (the rover stands there)",
        0.0, 100.0);
  t.add(p + "wall_margin", &wallMargin, "m",
        "an echo outside the known field or this close to its walls and known rocks is them",
        0.0, 100.0);
  t.add(p + "obstacle_lifetime", &obstacleLifetime, "s",
        "an obstacle cell no echo confirms for this long is forgotten (0: never)", 0.0, 1e9);
}

MapWriter::MapWriter(SharedMap& map, const MapWriterParams& params, const Field* knownField)
    : map_(map), params_(params), knownField_(knownField) {
  for (const double v : {params.peerRadius, params.peerSpeed, params.peerMaxAge, params.hold,
                         params.clearRadius, params.wallMargin})
    if (!(v >= 0.0) || !std::isfinite(v))
      throw InputError("map writer: peer_radius, peer_speed, peer_max_age, hold, clear_radius "
                       "and wall_margin must be finite and >= 0");
  map_.setObstacleLifetime(params.obstacleLifetime);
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
    // Older samples than any held echo can still need are forgotten.
    const double keep = params_.peerMaxAge + params_.hold;
    while (samples.size() > 1 && samples.front().sent < e.sent.seconds - keep) samples.pop_front();
    if (params_.clearRadius > 0.0) map_.queueFree(e.from, p->pose.position, params_.clearRadius);
  }
}

bool MapWriter::explainedByPeer(const Echo& echo) const {
  for (std::size_t id = 0; id < peers_.size(); ++id) {
    if (id == echo.from.index()) continue;
    for (const PoseSample& s : peers_[id].samples) {
      const double dt = std::abs(s.sent - echo.sent);
      if (dt > params_.peerMaxAge) continue;
      const double reach = params_.peerRadius + params_.peerSpeed * dt;
      if ((s.position - echo.point).squaredNorm() <= reach * reach) return true;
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

#pragma once
// MapWriter: the one writer of a SharedMap. It hears the swarm's messages (from a bus
// listener, with the bus's latency and loss) and decides what the map records:
// - VisitedMessage: the point is visited, at once;
// - PoseMessage: the rover stood there, so nothing blocks a disc of `clear_radius` about it:
//   its obstacle cells are cleared (a rover that drove through a ghost removes it);
// - ObstacleMessage: held for `hold` seconds after it was sent, so that the poses other rovers
//   broadcast just before and just after have arrived; then it is dropped when another rover
//   explains it (a pose of another rover, sent within `peer_max_age` of the report, lies within
//   `peer_radius` plus `peer_speed` times the time between the two), or when it lies outside
//   the known field or within `wall_margin` of its walls and known rocks (already known to
//   every planner); otherwise it becomes an obstacle cell.
// Obstacle cells no report confirms for `obstacle_lifetime` seconds expire (SharedMap). A
// rover that fails falls silent, so after peer_max_age its sonar echoes are obstacles again.
// Deterministic: decisions depend only on what was heard and when; held reports are queued in
// the order heard, the map applies them in rover-id order. Used by the simulator's map feeder
// and by anything else that keeps a swarm map from a Bus. Not thread-safe.

#include <cstddef>
#include <cstdint>
#include <deque>
#include <span>
#include <string>
#include <vector>

#include "swarmplan/maps/Field.hpp"
#include "swarmplan/maps/SharedMap.hpp"
#include "swarmplan/maps/SimTime.hpp"
#include "swarmplan/swarm/Messages.hpp"

namespace swarmplan {

class ParameterTable;

struct MapWriterParams {
  /// m: a sonar echo this close to another rover's broadcast position is that rover. The
  /// echo's point is the reporter's estimate plus the range along the cone's axis, so it can
  /// be off the other rover's centre by its radius (0.2 m), the cone's half-width at the range
  /// (0.25 m) and both pose estimates' errors: under the swarmathon noise an estimate strays
  /// over 1 m from the truth (wall echoes land up to 1.6 m inside the walls; none with ideal
  /// sensors), so two estimates can disagree by more.
  double peerRadius = 1.5;
  double peerSpeed = 0.46;  ///< m/s a peer may have moved between its pose and the echo
  double peerMaxAge = 2.5;  ///< s: poses further from the echo's time than this explain nothing
  double hold = 1.2;        ///< s an echo waits for the poses sent after it (pose period + latency)
  double clearRadius = 0.2;  ///< m about a broadcast pose that holds no obstacle (0: none)
  /// m from the known walls and rocks within which an echo is them: the cone's reach along
  /// its axis plus the pose estimate's error (above)
  double wallMargin = 1.2;
  double obstacleLifetime = 300.0;  ///< s an unconfirmed obstacle cell lives (0: for ever)

  void describe(ParameterTable& t, const std::string& prefix);
};

/// What the writer decided, counted over its life.
struct MapWriterCounts {
  std::size_t echoes = 0;      ///< ObstacleMessages heard
  std::size_t peerEchoes = 0;  ///< of which another rover explained
  std::size_t wallEchoes = 0;  ///< of which the known walls or rocks explained
  std::size_t recorded = 0;    ///< of which became obstacle reports
  std::size_t poses = 0;       ///< PoseMessages heard
};

class MapWriter {
 public:
  /// `knownField` (optional, may be null: no wall test) must outlive the writer, as must `map`.
  /// Sets the map's obstacle lifetime. InputError for parameters out of range.
  MapWriter(SharedMap& map, const MapWriterParams& params, const Field* knownField);

  /// Hears one message (in delivery order); other kinds than pose, visited and obstacle are
  /// ignored.
  void hear(const Envelope& e);
  void hear(std::span<const Envelope> inbox) {
    for (const Envelope& e : inbox) hear(e);
  }
  /// Decides the echoes whose hold ended by `now`, queues the tick's updates and applies them
  /// (SharedMap::apply(now)). Call once per tick, after hearing the tick's messages.
  std::size_t update(SimTime now);

  [[nodiscard]] const MapWriterCounts& counts() const { return counts_; }
  [[nodiscard]] const MapWriterParams& params() const { return params_; }

 private:
  struct PoseSample {
    Vec2 position;
    double sent = 0.0;
  };
  struct Peer {
    std::deque<PoseSample> samples;  ///< oldest first, none older than needed
  };
  struct Echo {
    RoverId from;
    Vec2 point;
    double sent = 0.0;
  };
  /// One pose sample in the index of every peer's samples: its cell first (sort key).
  struct IndexedSample {
    std::int64_t cell = 0;
    std::size_t peer = 0;
    PoseSample sample;
  };
  [[nodiscard]] std::int64_t cellOf(const Vec2& p) const;
  void indexSamples();
  [[nodiscard]] bool explainedByPeer(const Echo& echo) const;
  [[nodiscard]] bool explainedByWall(const Vec2& point) const;

  SharedMap& map_;
  MapWriterParams params_;
  const Field* knownField_;
  std::vector<Peer> peers_;  ///< by rover id
  /// Every peer's samples sorted by cells of side `cell_` (the farthest a sample can explain an
  /// echo from), rebuilt when a pose arrived since: an echo asks the 3 x 3 cells around it.
  std::vector<IndexedSample> index_;
  double cell_ = 1.0;
  bool indexStale_ = true;
  std::deque<Echo> held_;  ///< in the order heard
  MapWriterCounts counts_;
};

}  // namespace swarmplan

#include "swarmplan/planners/partition/PartitionMemo.hpp"

#include <algorithm>
#include <bit>
#include <utility>

namespace swarmplan {

namespace {

/// Every input of repartition() as 64-bit words: doubles by their bits (so -0 and +0, or two
/// NaNs, are told apart as the computation might), each list preceded by its length.
class KeyWriter {
 public:
  void word(std::uint64_t w) { key_.push_back(w); }
  void number(double v) { key_.push_back(std::bit_cast<std::uint64_t>(v)); }
  void point(const Vec2& p) {
    number(p.x());
    number(p.y());
  }
  void ring(const Ring& r) {
    word(r.size());
    for (const Vec2& p : r) point(p);
  }
  void polygon(const PolygonWithHoles& p) {
    ring(p.outer);
    word(p.holes.size());
    for (const Ring& h : p.holes) ring(h);
  }
  void pose(const Pose2& p) {
    point(p.position);
    number(p.yaw);
  }
  std::vector<std::uint64_t> take() { return std::move(key_); }

 private:
  std::vector<std::uint64_t> key_;
};

std::vector<std::uint64_t> keyOf(const Field& field, const SweptArea& swept,
                                 const std::vector<Pose2>& rovers,
                                 const PartitionOptions& options) {
  KeyWriter k;
  k.word(reinterpret_cast<std::uintptr_t>(&field));
  k.word(swept.polygons.size());
  for (const PolygonWithHoles& p : swept.polygons) k.polygon(p);
  k.word(swept.paths.size());
  for (const std::vector<Vec2>& path : swept.paths) k.ring(path);
  k.number(swept.pathWidth);
  k.word(rovers.size());
  for (const Pose2& p : rovers) k.pose(p);
  k.word(static_cast<std::uint64_t>(options.method));
  k.word(options.heading.has_value() ? 1 : 0);
  k.number(options.heading.value_or(0.0));
  k.number(options.swathWidth);
  k.word(options.starts.size());
  for (const Pose2& p : options.starts) k.pose(p);
  return k.take();
}

}  // namespace

PartitionMemo::PartitionMemo(std::size_t capacity)
    : capacity_(std::max<std::size_t>(1, capacity)) {}

template <class Result, class Compute>
Result PartitionMemo::lookup(std::vector<Entry<Result>>& entries, std::vector<std::uint64_t> key,
                             Compute&& compute) {
  for (const Entry<Result>& e : entries)
    if (e.key == key) {
      ++reused_;
      return e.result;
    }
  Result result = compute();
  ++computed_;
  if (entries.size() == capacity_) entries.erase(entries.begin());
  entries.push_back(Entry<Result>{std::move(key), result});
  return result;
}

PartitionPlan PartitionMemo::repartition(const Field& field, const SweptArea& swept,
                                         const std::vector<Pose2>& freeRovers,
                                         const PartitionOptions& options) {
  return lookup(plans_, keyOf(field, swept, freeRovers, options),
                [&] { return swarmplan::repartition(field, swept, freeRovers, options); });
}

RelayLayout PartitionMemo::relayLayout(const Field& field, int n, const RelayOptions& options) {
  KeyWriter k;
  k.word(reinterpret_cast<std::uintptr_t>(&field));
  k.word(static_cast<std::uint64_t>(static_cast<std::int64_t>(n)));
  k.number(options.bandFraction);
  k.word(static_cast<std::uint64_t>(static_cast<std::int64_t>(options.dropoffRovers)));
  k.word(options.starts.size());
  for (const Pose2& p : options.starts) k.pose(p);
  return lookup(layouts_, k.take(), [&] { return swarmplan::relayLayout(field, n, options); });
}

std::vector<Part> PartitionMemo::splitBand(const Field& field, const PolygonWithHoles& band,
                                           int dropoffRovers) {
  KeyWriter k;
  k.word(reinterpret_cast<std::uintptr_t>(&field));
  k.polygon(band);
  k.word(static_cast<std::uint64_t>(static_cast<std::int64_t>(dropoffRovers)));
  return lookup(bands_, k.take(), [&] { return swarmplan::splitBand(field, band, dropoffRovers); });
}

}  // namespace swarmplan

#include "swarmplan/maps/SharedMap.hpp"

#include <octomap/AbstractOcTree.h>
#include <octomap/OcTree.h>

#include <unistd.h>  // dup, dup2: OctoMap's stderr is captured while it reads and writes

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <deque>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <unordered_map>
#include <utility>

#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/FieldIO.hpp"
#include "swarmplan/maps/WorkLimits.hpp"

namespace swarmplan {

namespace {

// OctoMap's key space: 16 bits per axis, key 32768 is the cell that starts at coordinate 0.
constexpr int kKeyCentre = 32768;
constexpr int kKeyMax = 65535;
// The two slices of the 2-D map (see the header): visited cells at z in [0, res), obstacles
// in [res, 2 res).
constexpr octomap::key_type kVisitedZ = kKeyCentre;
constexpr octomap::key_type kObstacleZ = kKeyCentre + 1;

/// OctoMap reports problems (and, in Debian's build, progress) on stderr, by fprintf and by
/// std::cerr. While a file is read or written, file descriptor 2 goes to a temporary file, so
/// that the command line's error stays one line and names the file; what OctoMap said becomes
/// part of that line.
class StderrCapture {
 public:
  StderrCapture() {
    std::fflush(stderr);
    std::cerr.flush();
    file_ = std::tmpfile();
    if (file_ == nullptr) return;
    saved_ = ::dup(2);
    if (saved_ < 0 || ::dup2(::fileno(file_), 2) < 0) {
      if (saved_ >= 0) ::close(saved_);
      saved_ = -1;
    }
  }
  ~StderrCapture() { restore(); }
  StderrCapture(const StderrCapture&) = delete;
  StderrCapture& operator=(const StderrCapture&) = delete;

  /// Restores stderr and returns the first ERROR or WARNING line OctoMap printed, without
  /// its prefix (empty if none).
  std::string finish() {
    restore();
    std::string line, found;
    if (file_ == nullptr) return found;
    std::rewind(file_);
    char buf[512];
    while (found.empty() && std::fgets(buf, sizeof buf, file_) != nullptr) {
      line = buf;
      for (const char* prefix : {"ERROR: ", "WARNING: "}) {
        const std::size_t at = line.find(prefix);
        if (at != std::string::npos) found = line.substr(at + std::strlen(prefix));
      }
    }
    while (!found.empty() && (found.back() == '\n' || found.back() == '\r')) found.pop_back();
    std::fclose(file_);
    file_ = nullptr;
    return found;
  }

 private:
  void restore() {
    if (saved_ < 0) return;
    std::fflush(stderr);
    std::cerr.flush();
    ::dup2(saved_, 2);
    ::close(saved_);
    saved_ = -1;
  }
  std::FILE* file_ = nullptr;
  int saved_ = -1;
};

/// A set of (x, y) cell keys as bit masks of 8 x 8 cells, for radius and box queries.
class CellIndex {
 public:
  /// True when the cell was not in the set before.
  bool insert(int kx, int ky) {
    std::uint64_t& mask = chunks_[chunkId(kx >> 3, ky >> 3)];
    const std::uint64_t bit = std::uint64_t{1} << bitIndex(kx, ky);
    if ((mask & bit) != 0) return false;
    mask |= bit;
    ++count_;
    return true;
  }
  /// True when the cell was in the set.
  bool erase(int kx, int ky) {
    const auto it = chunks_.find(chunkId(kx >> 3, ky >> 3));
    if (it == chunks_.end()) return false;
    const std::uint64_t bit = std::uint64_t{1} << bitIndex(kx, ky);
    if ((it->second & bit) == 0) return false;
    it->second &= ~bit;
    if (it->second == 0) chunks_.erase(it);
    --count_;
    return true;
  }
  [[nodiscard]] std::size_t size() const { return count_; }
  [[nodiscard]] bool empty() const { return count_ == 0; }

  /// Calls g(cx, cy, mask) for every non-empty chunk overlapping the key box [lo, hi]
  /// (inclusive), in (cx, cy) order, until g returns true; returns whether it did. A box wider
  /// than the set walks the stored chunks instead of the box, so a huge radius stays cheap.
  template <class G>
  bool chunksInKeyBox(int kxLo, int kyLo, int kxHi, int kyHi, G&& g) const {
    if (count_ == 0) return false;
    const int cx0 = kxLo >> 3, cx1 = kxHi >> 3, cy0 = kyLo >> 3, cy1 = kyHi >> 3;
    const long long boxChunks = static_cast<long long>(cx1 - cx0 + 1) * (cy1 - cy0 + 1);
    if (boxChunks <= static_cast<long long>(chunks_.size())) {
      for (int cx = cx0; cx <= cx1; ++cx)
        for (int cy = cy0; cy <= cy1; ++cy) {
          const auto it = chunks_.find(chunkId(cx, cy));
          if (it != chunks_.end() && g(cx, cy, it->second)) return true;
        }
      return false;
    }
    std::vector<std::pair<std::uint32_t, std::uint64_t>> inBox;
    for (const auto& [id, mask] : chunks_) {
      const int cx = static_cast<int>(id >> 13), cy = static_cast<int>(id & 0x1fff);
      if (cx >= cx0 && cx <= cx1 && cy >= cy0 && cy <= cy1) inBox.emplace_back(id, mask);
    }
    std::sort(inBox.begin(), inBox.end());  // chunk ids sort by (cx, cy)
    for (const auto& [id, mask] : inBox)
      if (g(static_cast<int>(id >> 13), static_cast<int>(id & 0x1fff), mask)) return true;
    return false;
  }
  /// Calls f(kx, ky) for every cell of the chunks that overlap the key box, chunk by chunk in
  /// (cx, cy) order; f filters the exact shape. Returns early (true) when f returns true.
  template <class F>
  bool anyInKeyBox(int kxLo, int kyLo, int kxHi, int kyHi, F&& f) const {
    return chunksInKeyBox(kxLo, kyLo, kxHi, kyHi, [&](int cx, int cy, std::uint64_t mask) {
      for (std::uint64_t m = mask; m != 0; m &= m - 1) {
        const int b = std::countr_zero(m);
        if (f((cx << 3) + (b >> 3), (cy << 3) + (b & 7))) return true;
      }
      return false;
    });
  }
  /// Every cell, ordered by (kx, ky).
  [[nodiscard]] std::vector<std::pair<int, int>> sortedKeys() const {
    std::vector<std::pair<int, int>> keys;
    keys.reserve(count_);
    for (const auto& [id, mask] : chunks_) {
      const int cx = static_cast<int>(id >> 13), cy = static_cast<int>(id & 0x1fff);
      for (std::uint64_t m = mask; m != 0; m &= m - 1) {
        const int b = std::countr_zero(m);
        keys.emplace_back((cx << 3) + (b >> 3), (cy << 3) + (b & 7));
      }
    }
    std::sort(keys.begin(), keys.end());
    return keys;
  }

 private:
  static std::uint32_t chunkId(int cx, int cy) {
    return (static_cast<std::uint32_t>(cx) << 13) | static_cast<std::uint32_t>(cy);
  }
  static int bitIndex(int kx, int ky) { return ((kx & 7) << 3) | (ky & 7); }

  std::unordered_map<std::uint32_t, std::uint64_t> chunks_;
  std::size_t count_ = 0;
};

enum class FileKind { Binary, Full };

FileKind fileKind(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".bt") return FileKind::Binary;
  if (ext == ".ot") return FileKind::Full;
  throw InputError("map file '" + path + "': the name must end in .bt (OctoMap binary) or .ot " +
                   "(OctoMap full)");
}

/// Why OctoMap's reader must not see `content`, or "" when it may. OctoMap reads the nodes
/// recursively with no depth limit, and past the end of a truncated stream it keeps a stale
/// child mask: a 115-byte .ot overflowed the stack (found by tests/fuzz). The node stream is
/// walked here first, without recursion: every node whole, no tree deeper than 16 levels.
std::string treeShapeProblem(const std::string& content, FileKind kind) {
  constexpr int kMaxDepth = 16;  // OctoMap's key range (OcTreeKey: 16 bits a coordinate)
  // The header exactly as OctoMap writes it: its first line, comment lines, then "id OcTree",
  // "size N", "res R" and "data", one a line. OctoMap itself reads the header token by token
  // and would take other layouts (a second "id", keys split over lines), where this walk
  // could not tell where the nodes start; those are refused.
  const char* first =
      kind == FileKind::Binary ? "# Octomap OcTree binary file" : "# Octomap OcTree file";
  const std::string usual = std::string("its header is not OctoMap's (") + first +
                            ", comments, id OcTree, size, res, data)";
  std::size_t at = 0;
  auto nextLine = [&](std::string& line) {
    const std::size_t end = content.find('\n', at);
    if (end == std::string::npos) return false;
    line = content.substr(at, end - at);
    at = end + 1;
    return true;
  };
  std::string line;
  if (!nextLine(line) || line != first) return usual;
  while (nextLine(line) && line.rfind('#', 0) == 0) {
  }
  if (line != "id OcTree") return usual;
  if (!nextLine(line) || line.rfind("size ", 0) != 0 ||
      line.find_first_not_of("0123456789", 5) != std::string::npos || line.size() == 5)
    return usual;
  const bool empty = line == "size 0";
  if (!nextLine(line) || line.rfind("res ", 0) != 0) return usual;
  if (!nextLine(line) || line != "data") return usual;
  if (empty) return "";
  const std::size_t nodeBytes = kind == FileKind::Binary ? 2 : sizeof(float) + 1;
  std::vector<int> pending{0};  // depths of the nodes still to read, in reading order
  while (!pending.empty()) {
    const int depth = pending.back();
    pending.pop_back();
    if (content.size() - at < nodeBytes) return "its node data ends in the middle of the tree";
    std::vector<int> children;
    if (kind == FileKind::Binary) {
      // Two bits a child (bytes for children 1-4 and 5-8): 11 is an inner node.
      for (int i = 0; i < 8; ++i) {
        const auto bits = static_cast<unsigned char>(content[at + static_cast<std::size_t>(i / 4)]);
        if (((bits >> (2 * (i % 4))) & 3U) == 3U) children.push_back(depth + 1);
      }
    } else {
      const auto mask = static_cast<unsigned char>(content[at + sizeof(float)]);
      for (int i = 0; i < 8; ++i)
        if ((mask >> i) & 1U) children.push_back(depth + 1);
    }
    at += nodeBytes;
    if (!children.empty() && depth + 1 > kMaxDepth) return "its tree is deeper than 16 levels";
    pending.insert(pending.end(), children.rbegin(), children.rend());
  }
  return "";
}

}  // namespace

struct SharedMap::Impl {
  explicit Impl(double res) : tree(res), resolution(res), inverse(1.0 / res) {}

  /// Empty: OctoMap's key arithmetic only. The layers live in the index below; save() builds
  /// the octree from them (OctoMap 1.9's deleteNode cannot remove a single leaf safely).
  octomap::OcTree tree;
  double resolution;
  double inverse;
  CellIndex visited, obstacles;
  std::vector<MapUpdate> queue, applied;
  std::size_t dropped = 0;
  std::uint64_t batches = 0;
  std::uint64_t obstacleVersion = 0;
  double now = 0.0;       ///< of the latest apply(now)
  double lifetime = 0.0;  ///< s an obstacle cell lives unconfirmed (0: for ever)
  /// Per obstacle cell, when a report last confirmed it; and the confirmations in time order
  /// (stale entries, superseded by a later confirmation, are skipped when they come up).
  std::unordered_map<std::uint32_t, double> confirmed;
  std::deque<std::pair<double, std::uint32_t>> confirmations;

  static std::uint32_t cellId(int kx, int ky) {
    return (static_cast<std::uint32_t>(kx) << 16) | static_cast<std::uint32_t>(ky);
  }

  /// OctoMap's coordToKey: floor(coordinate / resolution) + 32768, clamped to the key range.
  [[nodiscard]] int key(double coordinate) const {
    const double k = std::floor(coordinate * inverse) + kKeyCentre;
    return static_cast<int>(std::clamp(k, 0.0, static_cast<double>(kKeyMax)));
  }
  [[nodiscard]] double centre(int k) const {
    return (static_cast<double>(k - kKeyCentre) + 0.5) * resolution;
  }
  [[nodiscard]] Vec2 centre(int kx, int ky) const { return {centre(kx), centre(ky)}; }

  void enqueue(RoverId from, MapUpdate::Kind kind, const Vec2& point) {
    queue.push_back(MapUpdate{from, kind, point, 0.0, 0});
  }

  /// Adds a cell to a layer; false when it was there already.
  bool mark(int kx, int ky, MapUpdate::Kind kind) {
    CellIndex& index = kind == MapUpdate::Kind::Obstacle ? obstacles : visited;
    return index.insert(kx, ky);
  }

  /// The two layers as one octree: visited cells free, obstacle cells occupied, both at the
  /// clamping bounds of the log-odds, so that a cell is certainly free or certainly occupied
  /// and .bt keeps exactly that. Built in key order, so the same layers give the same tree.
  [[nodiscard]] std::unique_ptr<octomap::OcTree> buildTree() const {
    auto out = std::make_unique<octomap::OcTree>(resolution);
    for (const bool isObstacle : {false, true}) {
      const float value =
          isObstacle ? out->getClampingThresMaxLog() : out->getClampingThresMinLog();
      for (const auto& [kx, ky] : (isObstacle ? obstacles : visited).sortedKeys())
        out->setNodeValue(octomap::OcTreeKey(static_cast<octomap::key_type>(kx),
                                             static_cast<octomap::key_type>(ky),
                                             isObstacle ? kObstacleZ : kVisitedZ),
                          value);
    }
    return out;
  }

  /// Records that a report confirmed the obstacle cell at `now`.
  void confirm(int kx, int ky) {
    if (lifetime <= 0.0) return;
    const std::uint32_t id = cellId(kx, ky);
    confirmed[id] = now;
    confirmations.emplace_back(now, id);
  }

  /// Removes an obstacle cell; false when it was not there.
  bool unmark(int kx, int ky) {
    if (!obstacles.erase(kx, ky)) return false;
    confirmed.erase(cellId(kx, ky));
    return true;
  }

  /// Clears the obstacle cells whose centres lie within `radius` of `c`; true if any was.
  bool clearDisc(const Vec2& c, double radius) {
    if (obstacles.empty() || !(radius >= 0.0)) return false;
    const double r2 = radius * radius;
    std::vector<std::pair<int, int>> hit;
    obstacles.anyInKeyBox(key(c.x() - radius), key(c.y() - radius), key(c.x() + radius),
                          key(c.y() + radius), [&](int kx, int ky) {
                            if ((centre(kx, ky) - c).squaredNorm() <= r2) hit.emplace_back(kx, ky);
                            return false;
                          });
    for (const auto& [kx, ky] : hit) unmark(kx, ky);
    return !hit.empty();
  }

  /// Removes the cells no report confirmed within the lifetime, logging each as Expired.
  bool expire() {
    bool any = false;
    while (lifetime > 0.0 && !confirmations.empty() &&
           now - confirmations.front().first >= lifetime) {
      const auto [when, id] = confirmations.front();
      confirmations.pop_front();
      const auto it = confirmed.find(id);
      if (it == confirmed.end() || it->second != when) continue;  // confirmed again since
      const int kx = static_cast<int>(id >> 16), ky = static_cast<int>(id & 0xffff);
      unmark(kx, ky);
      applied.push_back(
          MapUpdate{RoverId{-1}, MapUpdate::Kind::Expired, centre(kx, ky), 0.0, batches});
      any = true;
    }
    return any;
  }

  /// Builds the index from a loaded tree's leaves.
  /// Throws InputError naming `path` when the tree's layers hold more than
  /// limits::kMaxMapCells cells, before any is indexed.
  void indexTree(const octomap::OcTree& tree, const std::string& path) {
    // A pruned leaf near the root spans up to 2^32 cells: a file of 40 bytes could ask for
    // hours of insertions and all the memory.
    double cells = 0.0;
    for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
      const double span = std::ldexp(1.0, static_cast<int>(tree.getTreeDepth() - it.getDepth()));
      cells += span * span;
    }
    if (cells > limits::kMaxMapCells)
      throw InputError("map file '" + path + "': its leaves span " + formatNumber(cells) +
                       " cells; a map has at most " + formatNumber(limits::kMaxMapCells));
    for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
      const bool occupied = tree.isNodeOccupied(*it);
      // A leaf of a foreign (pruned) map may span many cells and both slices.
      const int span = 1 << (tree.getTreeDepth() - it.getDepth());
      const octomap::OcTreeKey k = it.getIndexKey();
      const int z0 = k[2], z1 = k[2] + span - 1;
      const octomap::key_type slice = occupied ? kObstacleZ : kVisitedZ;
      if (slice < z0 || slice > z1) continue;
      CellIndex& index = occupied ? obstacles : visited;
      for (int dx = 0; dx < span; ++dx)
        for (int dy = 0; dy < span; ++dy) index.insert(k[0] + dx, k[1] + dy);
    }
  }
};

SharedMap::SharedMap(double resolution) {
  if (!(resolution >= 0.001 && resolution <= 100.0))
    throw InputError("map.resolution: must be in [0.001, 100] m, got " +
                     std::to_string(resolution));
  impl_ = std::make_unique<Impl>(resolution);
}
SharedMap::~SharedMap() = default;
SharedMap::SharedMap(SharedMap&&) noexcept = default;
SharedMap& SharedMap::operator=(SharedMap&&) noexcept = default;

void SharedMap::queueVisited(RoverId from, const Vec2& point) {
  impl_->enqueue(from, MapUpdate::Kind::Visited, point);
}
void SharedMap::queueObstacle(RoverId from, const Vec2& point) {
  impl_->enqueue(from, MapUpdate::Kind::Obstacle, point);
}
void SharedMap::queueFree(RoverId from, const Vec2& point, double radius) {
  if (!(radius >= 0.0) || !std::isfinite(radius))
    throw InputError("shared map: a free disc's radius must be >= 0, got " +
                     std::to_string(radius));
  impl_->queue.push_back(MapUpdate{from, MapUpdate::Kind::Free, point, radius, 0});
}

void SharedMap::setObstacleLifetime(double seconds) {
  if (!(seconds >= 0.0) || !std::isfinite(seconds))
    throw InputError("map.obstacle_lifetime: must be >= 0 s, got " + std::to_string(seconds));
  impl_->lifetime = seconds;
}

std::size_t SharedMap::apply() {
  return apply(impl_->now);
}

std::size_t SharedMap::apply(double now) {
  Impl& d = *impl_;
  if (std::isfinite(now) && now > d.now) d.now = now;
  ++d.batches;
  std::stable_sort(d.queue.begin(), d.queue.end(),
                   [](const MapUpdate& a, const MapUpdate& b) { return a.from < b.from; });
  d.applied.clear();
  bool obstaclesChanged = false;
  for (MapUpdate& u : d.queue) {
    octomap::OcTreeKey k;
    if (!std::isfinite(u.point.x()) || !std::isfinite(u.point.y()) ||
        !d.tree.coordToKeyChecked(u.point.x(), u.point.y(), 0.0, k)) {
      ++d.dropped;
      continue;
    }
    u.batch = d.batches;
    switch (u.kind) {
      case MapUpdate::Kind::Visited:
        d.mark(k[0], k[1], u.kind);
        break;
      case MapUpdate::Kind::Obstacle:
        if (d.mark(k[0], k[1], u.kind)) obstaclesChanged = true;
        d.confirm(k[0], k[1]);
        break;
      case MapUpdate::Kind::Free:
        if (d.clearDisc(u.point, u.radius)) obstaclesChanged = true;
        break;
      case MapUpdate::Kind::Expired:
        break;  // never queued
    }
    d.applied.push_back(u);
  }
  d.queue.clear();
  const std::size_t count = d.applied.size();
  if (d.expire()) obstaclesChanged = true;
  if (obstaclesChanged) ++d.obstacleVersion;
  return count;
}

const std::vector<MapUpdate>& SharedMap::lastApplied() const {
  return impl_->applied;
}
std::size_t SharedMap::pending() const {
  return impl_->queue.size();
}
std::size_t SharedMap::dropped() const {
  return impl_->dropped;
}
std::uint64_t SharedMap::batches() const {
  return impl_->batches;
}

void SharedMap::visitedWithin(const Vec2& c, double radius, std::vector<Vec2>& out) const {
  const Impl& d = *impl_;
  if (!(radius >= 0.0)) return;
  const double r2 = radius * radius;
  d.visited.anyInKeyBox(d.key(c.x() - radius), d.key(c.y() - radius), d.key(c.x() + radius),
                        d.key(c.y() + radius), [&](int kx, int ky) {
                          const Vec2 p = d.centre(kx, ky);
                          if ((p - c).squaredNorm() <= r2) out.push_back(p);
                          return false;
                        });
}

std::size_t SharedMap::visitedCount(const Vec2& c, double radius) const {
  const Impl& d = *impl_;
  if (!(radius >= 0.0)) return 0;
  const double r2 = radius * radius;
  std::size_t n = 0;
  d.visited.chunksInKeyBox(
      d.key(c.x() - radius), d.key(c.y() - radius), d.key(c.x() + radius), d.key(c.y() + radius),
      [&](int cx, int cy, std::uint64_t mask) {
        // A chunk whose every cell centre is inside the circle counts with one popcount.
        const Vec2 lo = d.centre(cx << 3, cy << 3), hi = d.centre((cx << 3) + 7, (cy << 3) + 7);
        const Vec2 far(std::max(std::abs(lo.x() - c.x()), std::abs(hi.x() - c.x())),
                       std::max(std::abs(lo.y() - c.y()), std::abs(hi.y() - c.y())));
        if (far.squaredNorm() <= r2) {
          n += static_cast<std::size_t>(std::popcount(mask));
          return false;
        }
        for (std::uint64_t m = mask; m != 0; m &= m - 1) {
          const int b = std::countr_zero(m);
          if ((d.centre((cx << 3) + (b >> 3), (cy << 3) + (b & 7)) - c).squaredNorm() <= r2) ++n;
        }
        return false;
      });
  return n;
}

bool SharedMap::obstacleAlong(const Vec2& a, const Vec2& b, double clearance) const {
  const Impl& d = *impl_;
  if (d.obstacles.empty()) return false;
  const double pad = std::max(0.0, clearance);
  const Vec2 lo = a.cwiseMin(b) - Vec2(pad, pad), hi = a.cwiseMax(b) + Vec2(pad, pad);
  return d.obstacles.anyInKeyBox(
      d.key(lo.x()), d.key(lo.y()), d.key(hi.x()), d.key(hi.y()),
      [&](int kx, int ky) { return distanceToSegment(d.centre(kx, ky), a, b) <= pad; });
}

void SharedMap::obstacles(std::vector<Vec2>& out) const {
  for (const auto& [kx, ky] : impl_->obstacles.sortedKeys()) out.push_back(impl_->centre(kx, ky));
}
void SharedMap::visited(std::vector<Vec2>& out) const {
  for (const auto& [kx, ky] : impl_->visited.sortedKeys()) out.push_back(impl_->centre(kx, ky));
}
std::uint64_t SharedMap::obstacleVersion() const {
  return impl_->obstacleVersion;
}
double SharedMap::resolution() const {
  return impl_->resolution;
}
std::size_t SharedMap::visitedCells() const {
  return impl_->visited.size();
}
std::size_t SharedMap::obstacleCells() const {
  return impl_->obstacles.size();
}
Vec2 SharedMap::cellCentre(const Vec2& p) const {
  return impl_->centre(impl_->key(p.x()), impl_->key(p.y()));
}

void SharedMap::save(const std::string& path) const {
  const FileKind kind = fileKind(path);
  std::ostringstream os(std::ios::binary);
  bool ok = false;
  std::string why;
  {
    StderrCapture capture;
    const std::unique_ptr<octomap::OcTree> tree = impl_->buildTree();
    ok = kind == FileKind::Binary ? tree->writeBinaryConst(os) : tree->write(os);
    why = capture.finish();
  }
  if (!ok) throw InputError("map file '" + path + "': OctoMap could not write the tree: " + why);
  writeFileAtomic(path, os.str());
}

SharedMap SharedMap::load(const std::string& path) {
  (void)fileKind(path);  // a wrong extension is named before the file is read
  return parse(readTextFile(path), path);
}

SharedMap SharedMap::parse(std::string content, const std::string& path) {
  const FileKind kind = fileKind(path);
  const char* what =
      kind == FileKind::Binary ? "an OctoMap binary (.bt) file" : "an OctoMap full (.ot) file";
  if (const std::string problem = treeShapeProblem(content, kind); !problem.empty())
    throw InputError("map file '" + path + "': not " + what + ": " + problem);
  std::istringstream in(std::move(content), std::ios::binary);
  std::string why;
  std::unique_ptr<octomap::OcTree> tree;
  {
    StderrCapture capture;
    if (kind == FileKind::Binary) {
      tree = std::make_unique<octomap::OcTree>(0.1);
      if (!tree->readBinary(in)) tree.reset();
    } else {
      std::unique_ptr<octomap::AbstractOcTree> any(octomap::AbstractOcTree::read(in));
      if (auto* t = dynamic_cast<octomap::OcTree*>(any.get())) {
        any.release();
        tree.reset(t);
      }
    }
    why = capture.finish();
  }
  if (!tree)
    throw InputError("map file '" + path + "': not " + what + (why.empty() ? "" : ": " + why));
  const double res = tree->getResolution();
  if (!(res >= 0.001 && res <= 100.0))
    throw InputError("map file '" + path + "': resolution " + std::to_string(res) +
                     " m is outside [0.001, 100]");
  SharedMap map(res);
  map.impl_->indexTree(*tree, path);
  return map;
}

}  // namespace swarmplan

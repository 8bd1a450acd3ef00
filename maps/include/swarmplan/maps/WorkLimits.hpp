#pragma once
// WorkLimits: the one table of how much work a user may ask for, on the CLI or in a file.
// Every count or size that drives an allocation or a loop is checked against one of these
// before that allocation or loop, so that a refusal comes at once (an InputError, exit 2)
// rather than after minutes of work or an exhausted memory. The figures are for the project's
// machine (2 cores, 24 GiB; docs/PERFORMANCE.md) and say in their comment what they protect.
// Header only, constants only: no state, usable from every module.

#include <cstdint>

namespace swarmplan::limits {

/// Rovers in one simulated swarm (`sim --rovers`, `sweep --rovers`, scenario `rovers:`). Each
/// rover has a controller, a start pose and per-tick contact checks; 10,000 rovers already run
/// slower than real time (1,000 run at ~70 x real time).
inline constexpr int kMaxRovers = 10'000;

/// Parts of one plan (`partition --rovers`). The CGAL partition grows faster than linearly:
/// 3,000 parts of a 10 km square take 4 s, 10,000 take 76 s.
inline constexpr int kMaxPlanParts = 4'096;

/// Vertices of one field, all rings together (GeoJSON, KML, YAML, GIS files, arenas with rocks).
/// The simplicity and containment checks and the partition are quadratic in them: a circle of
/// 3,000 vertices plans in 4.5 s, one of 10,000 in 38 s.
inline constexpr int kMaxFieldVertices = 5'000;

/// Swath lines of one coverage path (across a part) and of one plan (all parts): each line is
/// clipped against the part and becomes waypoints held in memory.
inline constexpr double kMaxSweepLines = 2e5;

/// Cells of a shared map read from a .bt/.ot file (each a hash-table entry, ~40 bytes): a
/// pruned leaf of a foreign map spans many cells, one near the root 2^32 of them.
inline constexpr double kMaxMapCells = 1e7;

/// Cells of one camera coverage grid (a 4-byte count and a 1-byte flag each: 250 MB at the
/// limit).
inline constexpr double kMaxCoverageCells = 5e7;

/// Simulated rover-steps of one round (rovers x round length / tick). The simulator does
/// 0.7-1 M rover-steps per CPU second, so the limit is about 5 CPU minutes.
inline constexpr double kMaxRoverSteps = 3e8;

/// Rows of one round's trace.csv (rovers x round length / trace interval), held in memory
/// until the round ends: ~45 bytes a row, ~1 GB at the limit.
inline constexpr double kMaxTraceRows = 2e7;

/// Length of a round in minutes (`--minutes`, scenario `minutes:`); the rover-step limit above
/// is what usually binds.
inline constexpr double kMaxMinutes = 1e6;

/// Cubes placed in one round (`cubes.count`); placement checks each cube against the others.
inline constexpr int kMaxCubes = 100'000;

/// Rocks placed by seed in an arena (`arena.rocks`): each is tried up to 10,000 times against
/// every rock placed before it, and all their vertices count towards kMaxFieldVertices.
inline constexpr int kMaxRocks = 1'000;

/// Runs in one sweep (scenarios x strategies x distributions x sizes x seeds): each is a row of
/// runs.csv and a record in memory for the summary.
inline constexpr std::uint64_t kMaxSweepRuns = 1'000'000;

/// Bytes of one input file read whole into memory (fields, scenarios, plan.json, runs.csv,
/// .bt/.ot maps, replays): a runs.csv of kMaxSweepRuns rows is ~200 MB.
inline constexpr std::uint64_t kMaxInputFileBytes = 256ull << 20;

/// Width in pixels of a picture (`map --width`): a 10,000 x 10,000 RGBA surface is 400 MB.
inline constexpr int kMinPictureWidth = 200;
inline constexpr int kMaxPictureWidth = 10'000;

}  // namespace swarmplan::limits

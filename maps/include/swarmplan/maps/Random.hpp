#pragma once
// Deterministic random streams (xoshiro256**, seeded through splitmix64). Each stream is derived
// from (run seed, category, index) so that adding a rover or a sensor never shifts another
// stream. The distributions are implemented here, not taken from <random>, so that a trace is
// the same with every standard library. Not thread-safe: one stream per user.

#include <cmath>
#include <cstdint>

#include "swarmplan/maps/ZigguratTables.hpp"

namespace swarmplan {

/// Stream categories: one per consumer kind, so streams never collide.
enum class RngCategory : std::uint64_t {
  Layout = 1,    ///< cube and rock placement
  Sensors = 2,   ///< per-rover sensor noise
  Gripper = 3,   ///< per-rover grab outcomes
  Strategy = 4,  ///< per-rover search decisions
  Planner = 5,   ///< path planner samplers
  Bus = 6,       ///< message loss
  Hazards = 7,   ///< per-rover world hazards (riding up onto a pile)
};

class Rng {
 public:
  explicit Rng(std::uint64_t seed) { reseed(seed); }
  Rng(std::uint64_t seed, RngCategory category, std::uint64_t index) {
    reseed(mix(mix(seed) ^ (static_cast<std::uint64_t>(category) * 0x9E3779B97F4A7C15ULL)) ^
           (index + 1) * 0xD1B54A32D192ED03ULL);
  }

  void reseed(std::uint64_t seed) {
    std::uint64_t x = seed;
    for (auto& s : state_) s = splitmix(x);
  }

  std::uint64_t next() {
    const std::uint64_t result = rotl(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }

  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform integer in [0, n).
  std::uint64_t below(std::uint64_t n) { return n == 0 ? 0 : next() % n; }
  bool bernoulli(double p) { return uniform() < p; }
  /// Gaussian by the ziggurat method (Marsaglia and Tsang 2000; 128 layers, ZigguratTables.hpp):
  /// one draw gives the layer (its low 7 bits) and the abscissa (its top 53 bits, independent
  /// of the layer's, after Doornik 2005). 98.8 % of draws land inside a layer's rectangle and
  /// cost a multiply; the rest test the curve's edge or draw from the tail (normalEdge).
  double normal(double mean = 0.0, double sigma = 1.0) {
    for (;;) {
      const std::uint64_t bits = next();
      const unsigned layer = static_cast<unsigned>(bits & 127U);
      const double u = static_cast<double>(bits >> 11) * 0x1.0p-52 - 1.0;  // [-1, 1)
      if (std::abs(u) < detail::kZigRatio[layer]) return mean + sigma * (u * detail::kZigX[layer]);
      const double z = normalEdge(layer, u);
      if (!std::isnan(z)) return mean + sigma * z;
    }
  }
  /// Exponential with rate lambda.
  double exponential(double lambda) { return -std::log(1.0 - uniform()) / lambda; }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  static std::uint64_t splitmix(std::uint64_t& x) {
    std::uint64_t z = (x += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  static std::uint64_t mix(std::uint64_t x) { return splitmix(x); }

  /// The ziggurat's rare cases: u * kZigX[layer] if it lies under the curve, else NaN (the
  /// draw is rejected); layer 0 beyond the tail's start draws from the tail.
  double normalEdge(unsigned layer, double u);

  std::uint64_t state_[4]{};
};

}  // namespace swarmplan

// the one random stream of picket: SplitMix64 with fixed formulas for uniform, exponential and
// Gaussian draws, so a seed gives the same numbers with every compiler and standard library
// (std::uniform_*_distribution does not). Clutter placement, intruder wander and sensor noise use it.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>

namespace picket::scenario {

// the SplitMix64 output function (Steele, Lea and Flood, "Fast splittable pseudorandom number
// generators", 2014) applied to `z`
constexpr std::uint64_t split_mix64_mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// the SplitMix64 increment (the golden ratio in 64 bits)
inline constexpr std::uint64_t kSplitMix64Gamma = 0x9e3779b97f4a7c15ULL;

// Mixes a seed and a stream number (robot id, intruder index...) into an independent seed.
constexpr std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream) {
  return split_mix64_mix(seed + kSplitMix64Gamma * (stream + 1));
}

// SplitMix64: passes BigCrush, one 64-bit word of state
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed = 1) : state_(seed) {}

  // The next 64 random bits.
  std::uint64_t next() { return split_mix64_mix(state_ += kSplitMix64Gamma); }
  // The next 64 random bits (the name the sensors use).
  std::uint64_t next_u64() { return next(); }

  // A double in [0, 1) from the top 53 bits: exact, so identical everywhere.
  double unit() { return static_cast<double>(next() >> kDropBits) * kUnitScale; }
  // A double in (0, 1]: never 0, so it is safe under log().
  double uniform_open0() { return static_cast<double>((next() >> kDropBits) + 1) * kUnitScale; }
  // A double in [lower, upper).
  double uniform(double lower, double upper) { return lower + (upper - lower) * unit(); }
  // An integer in [0, count); the modulo bias is below 2^-50 for the small counts used here.
  std::uint64_t below(std::uint64_t count) { return next() % count; }
  // Exponential with the given mean (> 0).
  double exponential(double mean) { return -mean * std::log(uniform_open0()); }
  // Standard normal by Box-Muller; the second value of each pair is kept for the next call.
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double radius = std::sqrt(-2.0 * std::log(uniform_open0()));
    const double angle = 2.0 * std::numbers::pi * unit();
    spare_ = radius * std::sin(angle);
    has_spare_ = true;
    return radius * std::cos(angle);
  }

 private:
  static constexpr int kDropBits = 11;                             // 64 - 53 mantissa bits
  static constexpr double kUnitScale = 1.0 / 9007199254740992.0;  // 2^-53
  std::uint64_t state_;
  double spare_{0.0};
  bool has_spare_{false};
};

}  // namespace picket::scenario

// a portable random stream: splitmix64 and our own mapping to doubles, so a seed gives the same
// numbers with every compiler and standard library (std::uniform_*_distribution does not)
#pragma once

#include <cstdint>

namespace picket::scenario {

class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}

  // The next 64 random bits.
  std::uint64_t next() {
    // constants from Steele, Lea and Flood, "Fast splittable pseudorandom number generators" (2014)
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }

  // A double in [0, 1) from the top 53 bits: exact, so identical everywhere.
  double unit() { return static_cast<double>(next() >> kDropBits) * kUnitScale; }

  // A double in [lower, upper).
  double uniform(double lower, double upper) { return lower + (upper - lower) * unit(); }

  // An integer in [0, count); the modulo bias is below 2^-50 for the small counts used here.
  std::uint64_t below(std::uint64_t count) { return next() % count; }

 private:
  static constexpr int kDropBits = 11;                              // 64 - 53 mantissa bits
  static constexpr double kUnitScale = 1.0 / 9007199254740992.0;   // 2^-53
  std::uint64_t state_;
};

}  // namespace picket::scenario

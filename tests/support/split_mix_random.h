#pragma once
// Deterministic uniform numbers in [0, 1) (SplitMix64), independent of the standard library's
// distribution algorithms, for the randomised sweeps of the verification tests.

#include <algorithm>
#include <cstdint>

namespace seaway::test_support {

class SplitMixRandom {
 public:
  explicit SplitMixRandom(std::uint64_t seed) : state_(seed) {}
  double Uniform() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * 0x1.0p-53;
  }
  double In(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  int Index(int n) { return std::min(n - 1, static_cast<int>(Uniform() * n)); }

 private:
  std::uint64_t state_;
};

}  // namespace seaway::test_support

#pragma once
// The seeded random numbers of the sea-state discretisation, the same on every machine and
// compiler: std::mt19937_64's output sequence for a given seed is fixed by the C++ standard
// ([rand.eng.mers], [rand.predef]: the 10000th output of a default-constructed engine is
// 9981545732273789042), and its 64-bit output x is mapped to [0, 1) here as (x >> 11) * 2^-53,
// an exact operation in IEEE double. std::uniform_real_distribution is NOT used: its algorithm
// is implementation-defined and differs between standard libraries.

#include <cstdint>
#include <random>

namespace seaway::waves {

class UniformStream {
 public:
  explicit UniformStream(std::uint64_t seed) : engine_(seed) {}
  // The next number, in [0, 1) on the grid of 2^-53.
  double Next() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

 private:
  std::mt19937_64 engine_;
};

}  // namespace seaway::waves

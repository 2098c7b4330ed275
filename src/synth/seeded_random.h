#pragma once
// Portable seeded random numbers for the generator: the standard distributions differ
// between library vendors, so the same seed would not give the same files everywhere.
#include <cmath>
#include <cstdint>

namespace tvm::synth {

// A well-mixed 64-bit hash (splitmix64), for deriving per-frame seeds.
inline uint64_t mixSeed(uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

class Random {
 public:
  explicit Random(uint64_t seed) : state_(seed) {}
  uint64_t next() { return mixSeed(state_++); }
  double uniform() { return double(next() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // An index in [0, n), n > 0.
  int64_t index(int64_t n) { return static_cast<int64_t>(next() % uint64_t(n)); }
  double normal() {  // Box–Muller
    const double u = 1.0 - uniform(), v = uniform();
    return std::sqrt(-2.0 * std::log(u)) * std::cos(6.283185307179586 * v);
  }

 private:
  uint64_t state_;
};

}  // namespace tvm::synth

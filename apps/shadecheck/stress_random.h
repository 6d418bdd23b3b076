// The random numbers of one stress scene: std::mt19937_64, whose output the C++ standard
// fixes, seeded from the run's seed and the scene's index alone, mapped to ranges by this
// file's own arithmetic (std::uniform_*_distribution differ between standard libraries), so
// a scene is the same on every machine and compiler.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

namespace shadecheck {

class SceneRandom {
  public:
    SceneRandom(std::uint64_t seed, std::uint64_t index)
        : engine_(mix(mix(seed) ^ (index * 0x9E3779B97F4A7C15ull + 0x632BE59BD9B4E019ull))) {}

    // In [0, 1), 53 random bits.
    double unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
    // In [lo, hi], inclusive (hi - lo + 1 at most 2^32: the bias of the modulo is below 2^-32).
    int integer(int lo, int hi) {
        const std::uint64_t n = static_cast<std::uint64_t>(hi - lo) + 1;
        return lo + static_cast<int>(engine_() % n);
    }
    // lo + k step for a k with lo + k step in [lo, hi]: with lo a multiple of a power of two
    // step, every value is an exact double with a short decimal.
    double grid(double lo, double hi, double step) {
        const int steps = static_cast<int>((hi - lo) / step);
        return lo + step * integer(0, steps);
    }
    bool chance(double p) { return unit() < p; }
    template <class T>
    const T& pick(const std::vector<T>& from) {
        return from[static_cast<std::size_t>(integer(0, static_cast<int>(from.size()) - 1))];
    }

  private:
    // SplitMix64's finalizer: nearby seeds and indices give unrelated engine states.
    static std::uint64_t mix(std::uint64_t z) {
        z += 0x9E3779B97F4A7C15ull;
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    std::mt19937_64 engine_;
};

}  // namespace shadecheck

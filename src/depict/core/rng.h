#pragma once
//! \file Seeded random numbers. depict never draws from a global or time-seeded source:
//! a generator is passed in explicitly, so the same inputs and seed give the same bytes.
//! The generator is PCG32 (O'Neill 2014), whose output sequence is fixed by its definition,
//! unlike std::uniform_*_distribution whose results differ between standard libraries.

#include <cmath>
#include <cstdint>

namespace depict {

class Rng {
  public:
    explicit Rng(std::uint64_t seed = 0, std::uint64_t stream = 0x853c49e6748fea9bULL) {
        inc_ = (stream << 1u) | 1u;
        state_ = 0;
        next_u32();
        state_ += seed;
        next_u32();
    }

    //! \brief Next 32 uniformly distributed bits.
    std::uint32_t next_u32() {
        std::uint64_t old = state_;
        state_ = old * 6364136223846793005ULL + inc_;
        auto xorshifted = static_cast<std::uint32_t>(((old >> 18u) ^ old) >> 27u);
        auto rot = static_cast<std::uint32_t>(old >> 59u);
        return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
    }
    //! \brief Uniform double in [0, 1) with 53 random bits.
    double uniform() {
        std::uint64_t hi = next_u32() >> 5, lo = next_u32() >> 6;
        return (static_cast<double>(hi) * 67108864.0 + static_cast<double>(lo)) *
               (1.0 / 9007199254740992.0);
    }
    //! \brief Uniform double in [a, b).
    double uniform(double a, double b) { return a + (b - a) * uniform(); }
    //! \brief Uniform integer in [0, n) without modulo bias; n > 0.
    std::uint32_t below(std::uint32_t n) {
        std::uint32_t threshold = (0u - n) % n;
        for (;;) {
            std::uint32_t r = next_u32();
            if (r >= threshold) return r % n;
        }
    }
    //! \brief Standard normal deviate (Box-Muller, one value per call).
    double normal() {
        double u1 = uniform(), u2 = uniform();
        if (u1 < 1e-300) u1 = 1e-300;
        return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
    }

  private:
    std::uint64_t state_ = 0, inc_ = 0;
};

}  // namespace depict

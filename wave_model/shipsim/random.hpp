// Seeded, portable random numbers for sea realisations: SplitMix64 (Steele, Lea & Flood 2014)
// expands the seed into the state of xoshiro256** (Blackman & Vigna 2018, prng.di.unimi.it).
// Integer arithmetic and exact conversions to double only, so a seed gives the same numbers bit for
// bit with any compiler and standard library; std::*_distribution are implementation-defined, so
// the standard library's distributions are deliberately not used.
#pragma once

#include <array>
#include <cstdint>

namespace shipsim::wave {

class SplitMix64 {
 public:
  explicit constexpr SplitMix64(std::uint64_t seed) : state_(seed) {}
  constexpr std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }

 private:
  std::uint64_t state_;
};

class Xoshiro256ss {
 public:
  using State = std::array<std::uint64_t, 4>;

  // Four SplitMix64 outputs: the state is never all zero, so every seed (0 included) is usable.
  explicit constexpr Xoshiro256ss(std::uint64_t seed) : s_{} {
    SplitMix64 sm(seed);
    for (auto& w : s_) w = sm.next();
  }
  static constexpr Xoshiro256ss from_state(const State& s) {
    Xoshiro256ss r(0);
    r.s_ = s;
    return r;
  }

  constexpr std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  // Advances by 2^128 outputs: independent, non-overlapping streams from one seed.
  constexpr void jump() {
    constexpr std::uint64_t kJump[] = {0x180ec6d33cfd0abaULL, 0xd5a61266f0c9392cULL,
                                       0xa9582618e03fc9aaULL, 0x39abdc4529b1661cULL};
    State t{};
    for (const std::uint64_t j : kJump) {
      for (int b = 0; b < 64; ++b) {
        if (j & (std::uint64_t{1} << b)) {
          for (int i = 0; i < 4; ++i) t[i] ^= s_[i];
        }
        next();
      }
    }
    s_ = t;
  }

  // Uniform on [0, 1): the top 53 bits times 2^-53, exact in binary64.
  constexpr double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

  // Uniform integer in [0, n), n > 0, unbiased: draws in the incomplete last block are rejected.
  constexpr std::uint64_t below(std::uint64_t n) {
    const std::uint64_t reject_under = (0 - n) % n;  // 2^64 mod n
    for (;;) {
      const std::uint64_t x = next();
      if (x >= reject_under) return x % n;
    }
  }

  constexpr const State& state() const { return s_; }

 private:
  static constexpr std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  State s_;
};

}  // namespace shipsim::wave

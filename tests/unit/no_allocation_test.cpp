// No stepper allocates on the heap inside a step: the global operator new is counted while a
// warmed-up integrator takes steps.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "shipsim/integrator.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

// The replacements pair malloc with free, which GCC's -Wmismatched-new-delete cannot see through.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

using namespace shipsim::ode;

namespace {
struct Oscillator final : Problem {
  int size() const override { return 4; }
  void rhs(int n, const double* t, const Eigen::Ref<const Mat>& Y, Eigen::Ref<Mat> F) override {
    for (int i = 0; i < n; ++i) {
      F(0, i) = Y(1, i);
      F(1, i) = -Y(0, i) - 0.1 * Y(1, i) * Y(1, i) * Y(1, i) + std::sin(t[i]);
      F(2, i) = Y(3, i);
      F(3, i) = -4 * Y(2, i);
    }
  }
};
}  // namespace

TEST(NoAllocation, InsideSteps) {
  for (const auto& name : method_names()) {
    for (bool adaptive : {false, true}) {
      Oscillator p;
      auto integ = make_integrator(name);
      if (adaptive && !integ->supports_error_estimation()) continue;
      if (adaptive) integ->set_adaptive(1e-6, 1e-8, 0.01); else integ->set_fixed_step(0.01);
      Vec y = Vec::Ones(4);
      integ->initialize(p, 0.0, y);
      integ->advance_to(0.1);  // warm up
      const long before = g_allocations.load();
      for (int k = 2; k <= 50; ++k) integ->advance_to(0.1 * k);
      EXPECT_EQ(g_allocations.load() - before, 0) << name << (adaptive ? " adaptive" : " fixed");
    }
  }
}

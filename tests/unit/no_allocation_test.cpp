// No stepper allocates on the heap inside a step: operator new and malloc (Eigen allocates its
// dynamic temporaries with malloc) are counted while a warmed-up integrator takes steps.
#include <gtest/gtest.h>

#include "allocation_counter.hpp"
#include "shipsim/integrator.hpp"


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
  if (!shipsim::testing::counts_malloc()) GTEST_SKIP() << "malloc is the sanitizer's in this build";
  for (const auto& name : method_names()) {
    for (bool adaptive : {false, true}) {
      Oscillator p;
      auto integ = make_integrator(name);
      if (adaptive && !integ->supports_error_estimation()) continue;
      if (!adaptive && !integ->supports_fixed_step()) continue;
      if (adaptive) integ->set_adaptive(1e-6, 1e-8, 0.01); else integ->set_fixed_step(0.01);
      Vec y = Vec::Ones(4);
      integ->initialize(p, 0.0, y);
      integ->advance_to(0.1);  // warm up
      const long before = shipsim::testing::allocation_count();
      for (int k = 2; k <= 50; ++k) integ->advance_to(0.1 * k);
      EXPECT_EQ(shipsim::testing::allocation_count() - before, 0) << name << (adaptive ? " adaptive" : " fixed");
    }
  }
}

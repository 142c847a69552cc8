// Picks the pressure kernels for this CPU, once per process.
#include <algorithm>
#include <cstdlib>
#include <cstring>

#include "pressure_kernel.hpp"

namespace shipsim::hull::kernel {
namespace {

const Table& choose() {
#if defined(SHIPSIM_KERNEL_X86)
  // Levels: 0 baseline, 1 x86-64-v3, 2 x86-64-v4; the highest the CPU has, or lower if asked.
  __builtin_cpu_init();
#if defined(__clang__)  // no level names in clang 14: the main features of each level
  const bool v3 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
                  __builtin_cpu_supports("bmi") && __builtin_cpu_supports("bmi2");
  const bool v4 = v3 && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
                  __builtin_cpu_supports("avx512cd") && __builtin_cpu_supports("avx512dq") &&
                  __builtin_cpu_supports("avx512vl");
#else
  const bool v3 = __builtin_cpu_supports("x86-64-v3"), v4 = __builtin_cpu_supports("x86-64-v4");
#endif
  int level = v4 ? 2 : v3 ? 1 : 0;
  if (const char* asked = std::getenv("SHIPSIM_KERNEL_ISA")) {
    if (std::strcmp(asked, baseline::table.name) == 0) level = 0;
    if (std::strcmp(asked, x86_64_v3::table.name) == 0) level = std::min(level, 1);
  }
  if (level == 2) return x86_64_v4::table;
  if (level == 1) return x86_64_v3::table;
#endif
  return baseline::table;
}

}  // namespace

const Table& table() {
  static const Table& t = choose();
  return t;
}

}  // namespace shipsim::hull::kernel

// The pressure kernels with the build's default flags (every CPU the build targets runs them).
#if defined(__x86_64__)
#define SHIPSIM_KERNEL_NAME "x86-64"
#else
#define SHIPSIM_KERNEL_NAME "generic"
#endif
#define SHIPSIM_KERNEL_ISA baseline
#define SHIPSIM_KERNEL_WIDTH 2  // SSE2 on x86-64
#include "pressure_kernel_impl.hpp"

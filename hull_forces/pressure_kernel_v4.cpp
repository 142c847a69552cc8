// The pressure kernels for x86-64-v4 (compiled with -march=x86-64-v4; pressure_kernel.cpp calls
// them only on a CPU that has it).
#define SHIPSIM_KERNEL_ISA x86_64_v4
#define SHIPSIM_KERNEL_NAME "x86-64-v4"
#define SHIPSIM_KERNEL_WIDTH 8
#include "pressure_kernel_impl.hpp"

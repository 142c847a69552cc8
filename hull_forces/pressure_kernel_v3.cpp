// The pressure kernels for x86-64-v3 (compiled with -march=x86-64-v3; pressure_kernel.cpp calls
// them only on a CPU that has it).
#define SHIPSIM_KERNEL_ISA x86_64_v3
#define SHIPSIM_KERNEL_NAME "x86-64-v3"
#define SHIPSIM_KERNEL_WIDTH 4
#include "pressure_kernel_impl.hpp"

// Counts heap allocations of the test process: operator new (plain and aligned) and, outside the
// sanitizer builds, malloc/calloc/realloc (Eigen allocates its dynamic temporaries with malloc).
#pragma once

namespace shipsim::testing {
long allocation_count();
bool counts_malloc();  // false under AddressSanitizer/ThreadSanitizer, which own malloc
}  // namespace shipsim::testing

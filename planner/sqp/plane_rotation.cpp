#include "planner/sqp/plane_rotation.hpp"

// GCC and Clang on x86-64 with ifunc support: one clone per ISA. "avx2" enables AVX and AVX2 only, not FMA,
// so no multiply-add is contracted and the clones stay bit-identical.
#if defined(__x86_64__) && defined(__ELF__) && (defined(__GNUC__) || defined(__clang__))
#define KNOTSPAN_ROTATION_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define KNOTSPAN_ROTATION_CLONES
#endif

namespace knotspan::sqp {

KNOTSPAN_ROTATION_CLONES
void rotate_pair(double* __restrict x, double* __restrict y, int n, double c, double s) {
  for (int r = 0; r < n; ++r) {
    const double a = x[r], b = y[r];
    x[r] = c * a + s * b;
    y[r] = c * b - s * a;
  }
}

}  // namespace knotspan::sqp

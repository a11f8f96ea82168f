/* sinf, cosf and sincosf for the host reference, correctly rounded: the float nearest to the
 * exact value, via the double functions (whose error is far below a float's half ulp).
 *
 * Why: the target's newlib and the host's glibc compute sinf/cosf with different algorithms,
 * each within one ulp but neither correctly rounded everywhere. Near a halfway point they
 * differ: glibc 2.36 gives sinf(0x3d75a9bc) = 0x3d75840a, 0.505 ulp from the exact value,
 * where newlib gives the nearest, 0x3d758409; the paper's move samples y = 0x3d75a9bc at
 * t = 0.916 s. Linked into the host program,
 * these take the place of glibc's for every call, including those the compiler merges into
 * sincosf; the comparison then holds the target's whole float computation, sin and cos
 * included, against one rounding rule instead of against another library. */
#define _GNU_SOURCE
#include <math.h>

float sinf(float x) { return (float)sin((double)x); }
float cosf(float x) { return (float)cos((double)x); }
void sincosf(float x, float* s, float* c) {
  *s = (float)sin((double)x);
  *c = (float)cos((double)x);
}

/* DO NOT EDIT: golden file of generated C, checked by
   tests/golden/test_codegen_golden.py.
   Generator: symrv.numeric.codegen.emit._block_source (symrv's block-vectorised grid C).
   Content: the map criterion 'static' (symrv.maps), specialised: V, p varying along the grid, the other inputs fixed.
   Regenerate: pytest tests/golden/test_codegen_golden.py --update-golden
   (written with CasADi 3.8.2; only the text below the header is
   compared). */
/* ---- end of golden-file header; the generated code follows unchanged ---- */
/* symrv block-vectorised grid library (generated; do not edit).
   Inputs varying along the grid in this variant: inputs 14, 17. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#if defined(__GNUC__)
#define SYMRV_EXPORT __attribute__((visibility("default")))
#else
#define SYMRV_EXPORT
#endif

#if defined(SYMRV_TARGET_CLONES)
#define SYMRV_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define SYMRV_CLONES
#endif

#define SYMRV_B 32

/* One work array per live varying value; distinct members of one object, so
   the compiler knows they do not overlap. */
typedef struct { double v[5][SYMRV_B]; } symrv_work;

SYMRV_EXPORT int symrv_grid_openmp(void) {
#ifdef _OPENMP
  return 1;
#else
  return 0;
#endif
}

/* 2: the AVX2 clone of the block kernel runs here; 1: the baseline clone;
   0: built without clones. */
SYMRV_EXPORT int symrv_grid_simd(void) {
#if defined(SYMRV_TARGET_CLONES)
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") ? 2 : 1;
#else
  return 0;
#endif
}

/* The copies in and out of the work arrays are not inlined: inlined, with
   their vectorised loops and epilogues, they multiply the compile time of a
   kernel with many inputs, and a call per block costs nothing measurable.
   A variant need not call all three (symrv_fill only writes outputs fixed
   for the call or structurally zero): marked unused, they compile without
   -Wunused-function. */
#if defined(__GNUC__)
#define SYMRV_NOINLINE __attribute__((noinline))
#define SYMRV_MAYBE_UNUSED __attribute__((unused))
#else
#define SYMRV_NOINLINE
#define SYMRV_MAYBE_UNUSED
#endif

/* Points k0 .. k0 + count - 1 of input `src` into a full block; the tail of a
   short block repeats the block's first point (computed, never stored). */
static SYMRV_NOINLINE SYMRV_MAYBE_UNUSED void symrv_load(
    double* restrict dst, const double* restrict src, long long stride, long long k0,
    long long count) {
  long long j;
  if (stride == 0) {
    const double x = src[0];
    for (j = 0; j < SYMRV_B; ++j) dst[j] = x;
    return;
  }
  src += k0 * stride;
  if (stride == 1 && count == SYMRV_B) {
    memcpy(dst, src, sizeof(double) * SYMRV_B);
    return;
  }
  for (j = 0; j < count; ++j) dst[j] = src[j * stride];
  for (; j < SYMRV_B; ++j) dst[j] = src[0];
}

static SYMRV_NOINLINE SYMRV_MAYBE_UNUSED void symrv_store(
    double* restrict dst, const double* restrict src, long long count) {
  memcpy(dst, src, sizeof(double) * (size_t) count);
}

static SYMRV_NOINLINE SYMRV_MAYBE_UNUSED void symrv_fill(
    double* restrict dst, double x, long long count) {
  long long j;
  for (j = 0; j < count; ++j) dst[j] = x;
}

/* The kernel, in parts of bounded size (compile time grows faster than
   linearly with the size of a function); each evaluates its operations at
   points k0 .. k0 + count - 1 (count <= SYMRV_B). */
SYMRV_CLONES
static void symrv_part0(symrv_work* restrict w, const double* const* in, const long long* stride,
    double* const* out, long long k0, long long count, const double* restrict s) {
  long long j;
  (void) w; (void) in; (void) stride; (void) out; (void) k0; (void) count; (void) s;
  const double c8 = s[0];
  const double c17 = s[1];
  const double c24 = s[2];
  const double c25 = s[3];
  const double c39 = s[4];
  const double c45 = s[5];
  const double c46 = s[6];
  const double c49 = s[7];
  const double c51 = s[8];
  const double c57 = s[9];
  const double c62 = s[10];
  const double c101 = s[11];
  const double c104 = s[12];
  const double c108 = s[13];
  const double c117 = s[14];
  const double c126 = s[15];
  const double c132 = s[16];
  const double c134 = s[17];
  const double c136 = s[18];
  const double c140 = s[19];
  const double c148 = s[20];
  symrv_load(w->v[0], in[17], stride[17], k0, count);
  for (j = 0; j < SYMRV_B; ++j) {
    const double t1 = (w->v[0][j] * w->v[0][j]);
    w->v[1][j] = t1;
    const double t2 = (t1 * t1);
    const double t9 = (t2 / c8);
    const double t18 = (t9 * c17);
    w->v[2][j] = t18;
    const double t26 = (t1 * c25);
    w->v[3][j] = t26;
  }
  symrv_load(w->v[4], in[14], stride[14], k0, count);
  for (j = 0; j < SYMRV_B; ++j) {
    const double t28 = (w->v[4][j] * w->v[4][j]);
    const double t29 = (w->v[3][j] * t28);
    const double t30 = (t29 / c8);
    const double t40 = (t30 * c39);
    const double t41 = (w->v[2][j] + t40);
    const double t47 = (t28 * t28);
    const double t48 = (c46 * t47);
    const double t50 = (t48 * c49);
    const double t52 = (t50 * c51);
    const double t53 = (t52 / c8);
    const double t54 = (t41 + t53);
    const double t58 = (w->v[4][j] * c57);
    const double t59 = (c24 * t58);
    const double t60 = (w->v[0][j] * w->v[1][j]);
    const double t61 = (t59 * t60);
    const double t63 = (t61 / c62);
    const double t64 = (t63 / c8);
    const double t102 = (t64 * c101);
    const double t103 = (t54 + t102);
    const double t105 = (w->v[1][j] * c104);
    const double t106 = (c45 * t105);
    const double t107 = (t28 * t106);
    const double t109 = (t107 / c108);
    const double t110 = (c51 * t109);
    const double t111 = (t110 / c8);
    const double t118 = (t111 * c117);
    const double t127 = (t118 * c126);
    const double t128 = (t103 + t127);
    w->v[1][j] = t128;
  }
  symrv_store(out[0] + k0, w->v[1], count);
  for (j = 0; j < SYMRV_B; ++j) {
    const double t133 = (c132 / w->v[4][j]);
    const double t135 = (t133 / c134);
    const double t137 = (t135 / c136);
    w->v[1][j] = t137;
    const double t141 = (t137 / c140);
    const double t142 = fabs(w->v[0][j]);
    w->v[0][j] = t142;
    const double t143 = (t141 * t142);
    w->v[2][j] = t143;
  }
  symrv_store(out[1] + k0, w->v[2], count);
  for (j = 0; j < SYMRV_B; ++j) {
    const double t149 = (w->v[1][j] / c148);
    const double t150 = (w->v[0][j] * t149);
    w->v[0][j] = t150;
  }
  symrv_store(out[2] + k0, w->v[0], count);
}
static void symrv_block(symrv_work* restrict w, const double* const* in,
                        const long long* stride, double* const* out, long long k0,
                        long long count, const double* restrict s) {
  symrv_part0(w, in, stride, out, k0, count, s);
}

/* in[i][k * stride[i]] is input i at point k (stride 0 broadcasts a scalar;
   inputs this variant treats as fixed are read at index 0 only); out[j][k]
   receives output j. Returns 0 on success. */
SYMRV_EXPORT int symrv_grid_eval(const double* const* in, const long long* stride,
                                 double* const* out, long long n, int nthreads) {
  double s[21];
  long long n_blocks;
  int failed = 0;
  (void) s;
  if (n <= 0) return 0;
  /* Operations on fixed inputs only: once per call. */
  const double c3 = in[10][0];
  const double c4 = in[11][0];
  const double c5 = (c3 * c4);
  const double c6 = in[12][0];
  const double c7 = (c6 * c6);
  const double c8 = (c5 - c7);
  s[0] = c8;
  const double c10 = in[9][0];
  const double c11 = (c10 * c10);
  const double c12 = (c11 - c7);
  const double c13 = (c5 + c12);
  const double c14 = (c3 * c10);
  const double c15 = (c13 - c14);
  const double c16 = (c4 * c10);
  const double c17 = (c15 - c16);
  s[1] = c17;
  const double c19 = (-0x1.0000000000000p-1);
  const double c20 = in[13][0];
  const double c21 = (c19 * c20);
  const double c22 = in[15][0];
  const double c23 = (c21 * c22);
  const double c24 = in[18][0];
  s[2] = c24;
  const double c25 = (c23 * c24);
  s[3] = c25;
  const double c31 = in[3][0];
  const double c32 = (c10 * c31);
  const double c33 = in[6][0];
  const double c34 = (c4 * c33);
  const double c35 = (c32 + c34);
  const double c36 = (c3 * c31);
  const double c37 = (c35 - c36);
  const double c38 = (c10 * c33);
  const double c39 = (c37 - c38);
  s[4] = c39;
  const double c42 = (-0x1.0000000000000p-2);
  const double c43 = (c31 * c42);
  const double c44 = (c33 * c43);
  const double c45 = (c20 * c20);
  s[5] = c45;
  const double c46 = (c44 * c45);
  s[6] = c46;
  const double c49 = (c22 * c22);
  s[7] = c49;
  const double c51 = (c24 * c24);
  s[8] = c51;
  const double c55 = 0x1.0000000000000p-2;
  const double c56 = (c6 * c55);
  const double c57 = (c20 * c56);
  s[9] = c57;
  const double c62 = in[16][0];
  s[10] = c62;
  const double c65 = (-0x1.0000000000000p+1);
  const double c66 = in[0][0];
  const double c67 = (c65 * c66);
  const double c68 = (c3 * c67);
  const double c69 = in[1][0];
  const double c70 = (c65 * c69);
  const double c71 = (c10 * c70);
  const double c72 = (c68 + c71);
  const double c73 = in[2][0];
  const double c74 = (c65 * c73);
  const double c75 = (c3 * c74);
  const double c76 = (c72 + c75);
  const double c77 = (2. * c66);
  const double c78 = (c4 * c77);
  const double c79 = (c76 + c78);
  const double c80 = (2. * c69);
  const double c81 = (c4 * c80);
  const double c82 = (c79 + c81);
  const double c83 = (2. * c73);
  const double c84 = (c10 * c83);
  const double c85 = (c82 + c84);
  const double c86 = in[4][0];
  const double c87 = (c62 * c86);
  const double c88 = (c49 * c87);
  const double c89 = (c85 + c88);
  const double c90 = in[5][0];
  const double c91 = (c62 * c90);
  const double c92 = (c49 * c91);
  const double c93 = (c89 + c92);
  const double c94 = in[7][0];
  const double c95 = (c62 * c94);
  const double c96 = (c49 * c95);
  const double c97 = (c93 - c96);
  const double c98 = in[8][0];
  const double c99 = (c62 * c98);
  const double c100 = (c49 * c99);
  const double c101 = (c97 - c100);
  s[11] = c101;
  const double c104 = 0x1.0000000000000p-4;
  s[12] = c104;
  const double c108 = (c62 * c62);
  s[13] = c108;
  const double c112 = (c10 * c67);
  const double c113 = (c71 + c112);
  const double c114 = (c78 + c113);
  const double c115 = (c81 + c114);
  const double c116 = (c88 + c115);
  const double c117 = (c92 + c116);
  s[14] = c117;
  const double c119 = (c10 * c74);
  const double c120 = (c112 + c119);
  const double c121 = (c3 * c77);
  const double c122 = (c120 + c121);
  const double c123 = (c3 * c83);
  const double c124 = (c122 + c123);
  const double c125 = (c96 + c124);
  const double c126 = (c100 + c125);
  s[15] = c126;
  const double c130 = 0x1.6a09e667f3bcdp+0;
  const double c131 = sqrt(c20);
  const double c132 = (c130 / c131);
  s[16] = c132;
  const double c134 = sqrt(c22);
  s[17] = c134;
  const double c136 = sqrt(c24);
  s[18] = c136;
  const double c138 = (c10 - c4);
  const double c139 = (c31 / c138);
  const double c140 = sqrt(c139);
  s[19] = c140;
  const double c145 = (c10 - c3);
  const double c146 = (c33 / c145);
  const double c147 = (-c146);
  const double c148 = sqrt(c147);
  s[20] = c148;
  n_blocks = (n + SYMRV_B - 1) / SYMRV_B;
  if (nthreads < 1) nthreads = 1;
  (void) nthreads;
#ifdef _OPENMP
  #pragma omp parallel num_threads(nthreads) if (n >= 4096) reduction(|:failed)
#endif
  {
    void* raw = malloc(sizeof(symrv_work) + 64);
    symrv_work* w = raw ? (symrv_work*) (((uintptr_t) raw + 63) & ~(uintptr_t) 63) : 0;
    long long b;
    if (!raw) failed = 1;
#ifdef _OPENMP
    #pragma omp for schedule(static)
#endif
    for (b = 0; b < n_blocks; ++b) {
      const long long k0 = b * SYMRV_B;
      if (w) symrv_block(w, in, stride, out, k0, n - k0 < SYMRV_B ? n - k0 : SYMRV_B, s);
    }
    free(raw);
  }
  return failed;
}

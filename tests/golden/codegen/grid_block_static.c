/* DO NOT EDIT: golden file of generated C, checked by
   tests/golden/test_codegen_golden.py.
   Generator: symrv.numeric.codegen.emit._block_source (symrv's block-vectorised grid C).
   Content: the map criterion 'static' (symrv.maps), every input an array.
   Regenerate: pytest tests/golden/test_codegen_golden.py --update-golden
   (written with CasADi 3.8.2; only the text below the header is
   compared). */
/* ---- end of golden-file header; the generated code follows unchanged ---- */
/* symrv block-vectorised grid library (generated; do not edit).
   Inputs varying along the grid in this variant: inputs 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18. */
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
typedef struct { double v[31][SYMRV_B]; } symrv_work;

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
  const double c19 = s[0];
  const double c42 = s[1];
  const double c55 = s[2];
  const double c65 = s[3];
  const double c104 = s[4];
  const double c130 = s[5];
  symrv_load(w->v[0], in[17], stride[17], k0, count);
  for (j = 0; j < SYMRV_B; ++j) {
    const double t1 = (w->v[0][j] * w->v[0][j]);
    w->v[1][j] = t1;
    const double t2 = (t1 * t1);
    w->v[2][j] = t2;
  }
  symrv_load(w->v[3], in[10], stride[10], k0, count);
  symrv_load(w->v[4], in[11], stride[11], k0, count);
  for (j = 0; j < SYMRV_B; ++j) {
    const double t5 = (w->v[3][j] * w->v[4][j]);
    w->v[5][j] = t5;
  }
  symrv_load(w->v[6], in[12], stride[12], k0, count);
  for (j = 0; j < SYMRV_B; ++j) {
    const double t7 = (w->v[6][j] * w->v[6][j]);
    w->v[7][j] = t7;
    const double t8 = (w->v[5][j] - t7);
    w->v[8][j] = t8;
    const double t9 = (w->v[2][j] / t8);
    w->v[2][j] = t9;
  }
  symrv_load(w->v[9], in[9], stride[9], k0, count);
  for (j = 0; j < SYMRV_B; ++j) {
    const double t11 = (w->v[9][j] * w->v[9][j]);
    const double t12 = (t11 - w->v[7][j]);
    const double t13 = (w->v[5][j] + t12);
    const double t14 = (w->v[3][j] * w->v[9][j]);
    const double t15 = (t13 - t14);
    const double t16 = (w->v[4][j] * w->v[9][j]);
    const double t17 = (t15 - t16);
    const double t18 = (w->v[2][j] * t17);
    w->v[2][j] = t18;
  }
  symrv_load(w->v[5], in[13], stride[13], k0, count);
  for (j = 0; j < SYMRV_B; ++j) {
    const double t21 = (c19 * w->v[5][j]);
    w->v[7][j] = t21;
  }
  symrv_load(w->v[10], in[15], stride[15], k0, count);
  for (j = 0; j < SYMRV_B; ++j) {
    const double t23 = (w->v[7][j] * w->v[10][j]);
    w->v[7][j] = t23;
  }
  symrv_load(w->v[11], in[18], stride[18], k0, count);
  for (j = 0; j < SYMRV_B; ++j) {
    const double t25 = (w->v[7][j] * w->v[11][j]);
    const double t26 = (w->v[1][j] * t25);
    w->v[7][j] = t26;
  }
  symrv_load(w->v[12], in[14], stride[14], k0, count);
  for (j = 0; j < SYMRV_B; ++j) {
    const double t28 = (w->v[12][j] * w->v[12][j]);
    w->v[13][j] = t28;
    const double t29 = (w->v[7][j] * t28);
    const double t30 = (t29 / w->v[8][j]);
    w->v[7][j] = t30;
  }
  symrv_load(w->v[14], in[3], stride[3], k0, count);
  for (j = 0; j < SYMRV_B; ++j) {
    const double t32 = (w->v[9][j] * w->v[14][j]);
    w->v[15][j] = t32;
  }
  symrv_load(w->v[16], in[6], stride[6], k0, count);
  for (j = 0; j < SYMRV_B; ++j) {
    const double t34 = (w->v[4][j] * w->v[16][j]);
    const double t35 = (w->v[15][j] + t34);
    const double t36 = (w->v[3][j] * w->v[14][j]);
    const double t37 = (t35 - t36);
    const double t38 = (w->v[9][j] * w->v[16][j]);
    const double t39 = (t37 - t38);
    const double t40 = (w->v[7][j] * t39);
    const double t41 = (w->v[2][j] + t40);
    const double t43 = (w->v[14][j] * c42);
    const double t44 = (w->v[16][j] * t43);
    const double t45 = (w->v[5][j] * w->v[5][j]);
    w->v[2][j] = t45;
    const double t46 = (t44 * t45);
    const double t47 = (w->v[13][j] * w->v[13][j]);
    const double t48 = (t46 * t47);
    const double t49 = (w->v[10][j] * w->v[10][j]);
    w->v[7][j] = t49;
    const double t50 = (t48 * t49);
    const double t51 = (w->v[11][j] * w->v[11][j]);
    w->v[15][j] = t51;
    const double t52 = (t50 * t51);
    const double t53 = (t52 / w->v[8][j]);
    const double t54 = (t41 + t53);
    w->v[17][j] = t54;
    const double t56 = (w->v[6][j] * c55);
    const double t57 = (w->v[5][j] * t56);
    const double t58 = (w->v[12][j] * t57);
    const double t59 = (w->v[11][j] * t58);
    const double t60 = (w->v[0][j] * w->v[1][j]);
    const double t61 = (t59 * t60);
    w->v[6][j] = t61;
  }
  symrv_load(w->v[18], in[16], stride[16], k0, count);
  for (j = 0; j < SYMRV_B; ++j) {
    const double t63 = (w->v[6][j] / w->v[18][j]);
    const double t64 = (t63 / w->v[8][j]);
    w->v[6][j] = t64;
  }
  symrv_load(w->v[19], in[0], stride[0], k0, count);
  for (j = 0; j < SYMRV_B; ++j) {
    const double t67 = (c65 * w->v[19][j]);
    w->v[20][j] = t67;
    const double t68 = (w->v[3][j] * t67);
    w->v[21][j] = t68;
  }
  symrv_load(w->v[22], in[1], stride[1], k0, count);
  for (j = 0; j < SYMRV_B; ++j) {
    const double t70 = (c65 * w->v[22][j]);
    const double t71 = (w->v[9][j] * t70);
    w->v[23][j] = t71;
    const double t72 = (w->v[21][j] + t71);
    w->v[21][j] = t72;
  }
  symrv_load(w->v[24], in[2], stride[2], k0, count);
  for (j = 0; j < SYMRV_B; ++j) {
    const double t74 = (c65 * w->v[24][j]);
    w->v[25][j] = t74;
    const double t75 = (w->v[3][j] * t74);
    const double t76 = (w->v[21][j] + t75);
    const double t77 = (2. * w->v[19][j]);
    w->v[19][j] = t77;
    const double t78 = (w->v[4][j] * t77);
    w->v[21][j] = t78;
    const double t79 = (t76 + t78);
    const double t80 = (2. * w->v[22][j]);
    const double t81 = (w->v[4][j] * t80);
    w->v[22][j] = t81;
    const double t82 = (t79 + t81);
    const double t83 = (2. * w->v[24][j]);
    w->v[24][j] = t83;
    const double t84 = (w->v[9][j] * t83);
    const double t85 = (t82 + t84);
    w->v[26][j] = t85;
  }
  symrv_load(w->v[27], in[4], stride[4], k0, count);
  for (j = 0; j < SYMRV_B; ++j) {
    const double t87 = (w->v[18][j] * w->v[27][j]);
    const double t88 = (w->v[7][j] * t87);
    w->v[27][j] = t88;
    const double t89 = (w->v[26][j] + t88);
    w->v[26][j] = t89;
  }
  symrv_load(w->v[28], in[5], stride[5], k0, count);
  for (j = 0; j < SYMRV_B; ++j) {
    const double t91 = (w->v[18][j] * w->v[28][j]);
    const double t92 = (w->v[7][j] * t91);
    w->v[28][j] = t92;
    const double t93 = (w->v[26][j] + t92);
    w->v[26][j] = t93;
  }
  symrv_load(w->v[29], in[7], stride[7], k0, count);
  for (j = 0; j < SYMRV_B; ++j) {
    const double t95 = (w->v[18][j] * w->v[29][j]);
    const double t96 = (w->v[7][j] * t95);
    w->v[29][j] = t96;
    const double t97 = (w->v[26][j] - t96);
    w->v[26][j] = t97;
  }
  symrv_load(w->v[30], in[8], stride[8], k0, count);
  for (j = 0; j < SYMRV_B; ++j) {
    const double t99 = (w->v[18][j] * w->v[30][j]);
    const double t100 = (w->v[7][j] * t99);
    const double t101 = (w->v[26][j] - t100);
    const double t102 = (w->v[6][j] * t101);
    const double t103 = (w->v[17][j] + t102);
    const double t105 = (w->v[1][j] * c104);
    const double t106 = (w->v[2][j] * t105);
    const double t107 = (w->v[13][j] * t106);
    const double t108 = (w->v[18][j] * w->v[18][j]);
    const double t109 = (t107 / t108);
    const double t110 = (w->v[15][j] * t109);
    const double t111 = (t110 / w->v[8][j]);
    const double t112 = (w->v[9][j] * w->v[20][j]);
    const double t113 = (w->v[23][j] + t112);
    const double t114 = (w->v[21][j] + t113);
    const double t115 = (w->v[22][j] + t114);
    const double t116 = (w->v[27][j] + t115);
    const double t117 = (w->v[28][j] + t116);
    const double t118 = (t111 * t117);
    const double t119 = (w->v[9][j] * w->v[25][j]);
    const double t120 = (t112 + t119);
    const double t121 = (w->v[3][j] * w->v[19][j]);
    const double t122 = (t120 + t121);
    const double t123 = (w->v[3][j] * w->v[24][j]);
    const double t124 = (t122 + t123);
    const double t125 = (w->v[29][j] + t124);
    const double t126 = (t100 + t125);
    const double t127 = (t118 * t126);
    const double t128 = (t103 + t127);
    w->v[1][j] = t128;
  }
  symrv_store(out[0] + k0, w->v[1], count);
  for (j = 0; j < SYMRV_B; ++j) {
    const double t131 = sqrt(w->v[5][j]);
    const double t132 = (c130 / t131);
    const double t133 = (t132 / w->v[12][j]);
    const double t134 = sqrt(w->v[10][j]);
    const double t135 = (t133 / t134);
    const double t136 = sqrt(w->v[11][j]);
    const double t137 = (t135 / t136);
    w->v[1][j] = t137;
    const double t138 = (w->v[9][j] - w->v[4][j]);
    const double t139 = (w->v[14][j] / t138);
    const double t140 = sqrt(t139);
    const double t141 = (t137 / t140);
    const double t142 = fabs(w->v[0][j]);
    w->v[0][j] = t142;
    const double t143 = (t141 * t142);
    w->v[2][j] = t143;
  }
  symrv_store(out[1] + k0, w->v[2], count);
  for (j = 0; j < SYMRV_B; ++j) {
    const double t145 = (w->v[9][j] - w->v[3][j]);
    const double t146 = (w->v[16][j] / t145);
    const double t147 = (-t146);
    const double t148 = sqrt(t147);
    const double t149 = (w->v[1][j] / t148);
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
  double s[6];
  long long n_blocks;
  int failed = 0;
  (void) s;
  if (n <= 0) return 0;
  /* Operations on fixed inputs only: once per call. */
  const double c19 = (-0x1.0000000000000p-1);
  s[0] = c19;
  const double c42 = (-0x1.0000000000000p-2);
  s[1] = c42;
  const double c55 = 0x1.0000000000000p-2;
  s[2] = c55;
  const double c65 = (-0x1.0000000000000p+1);
  s[3] = c65;
  const double c104 = 0x1.0000000000000p-4;
  s[4] = c104;
  const double c130 = 0x1.6a09e667f3bcdp+0;
  s[5] = c130;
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

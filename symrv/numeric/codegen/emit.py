"""C text of the grid libraries.

:data:`_DRIVER` is the driver appended to CasADi's per-point C (the
``"c-scalar"`` back end); :func:`_block_source` emits the whole
block-vectorised library (the ``"c"`` back end) from the single-assignment
program of :func:`~symrv.numeric.codegen.ir._read_algorithm`, into the
template :data:`_BLOCK_SOURCE`. Both are deterministic: the same program and
input pattern give the same text (``tests/golden/test_codegen_golden.py``
keeps representative sources).
"""

from __future__ import annotations

__all__ = ["BLOCK_SIZE"]

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING

import casadi

from symrv.numeric.codegen.ops import _BLOCK_OPS

if TYPE_CHECKING:
    from symrv.numeric.codegen.ir import _Instruction

# Below this many points the drivers do not start a thread team.
_PARALLEL_MIN_POINTS = 4096

#: Points per block of the block-vectorised C back end. Every operation is a
#: loop over this many points; the live work arrays (a few tens for typical
#: criteria, 1 KiB each) then stay in the level-1 data cache.
BLOCK_SIZE = 32

# Longest run of inline (vectorisable) operations fused into one loop over a
# block, their intermediate values kept in registers. Longer runs make GCC
# spill registers; calls into libm always get a loop of their own, since one
# call in a loop keeps GCC from vectorising any of it.
_FUSE_MAX = 64

# Operations per function of the block kernel (compile time grows faster than
# linearly with function size; a call per part per block costs nothing visible).
_PART_OPS = 256

_DRIVER = r"""
/* ---- symrv grid driver: loops the kernel over flattened float64 buffers ---- */
#include <stdlib.h>

/* Only the driver is exported (-fvisibility=hidden), so the kernel can be inlined. */
#if defined(__GNUC__)
#define SYMRV_EXPORT __attribute__((visibility("default")))
#else
#define SYMRV_EXPORT
#endif

#define SYMRV_N_IN {n_in}
#define SYMRV_N_OUT {n_out}

SYMRV_EXPORT int symrv_grid_openmp(void) {{
#ifdef _OPENMP
  return 1;
#else
  return 0;
#endif
}}

/* in[i][k * stride[i]] is input i at point k (stride 0 broadcasts a scalar);
   out[j][k] receives output j. Returns 0 on success. */
SYMRV_EXPORT int symrv_grid_eval(const casadi_real* const* in, const long long* stride,
                                 casadi_real* const* out, long long n, int nthreads) {{
  casadi_int sz_arg = 0, sz_res = 0, sz_iw = 0, sz_w = 0;
  int failed = 0;
  if ({kernel}_work(&sz_arg, &sz_res, &sz_iw, &sz_w)) return -1;
  if (sz_arg < SYMRV_N_IN) sz_arg = SYMRV_N_IN;
  if (sz_res < SYMRV_N_OUT) sz_res = SYMRV_N_OUT;
  if (nthreads < 1) nthreads = 1;
  (void) nthreads;
#ifdef _OPENMP
  #pragma omp parallel num_threads(nthreads) if (n >= {parallel_min}) reduction(|:failed)
#endif
  {{
    /* Per-thread argument, result and work vectors. */
    const casadi_real** arg = malloc(sizeof(const casadi_real*) * (size_t) (sz_arg + 1));
    casadi_real** res = malloc(sizeof(casadi_real*) * (size_t) (sz_res + 1));
    casadi_int* iw = malloc(sizeof(casadi_int) * (size_t) (sz_iw + 1));
    casadi_real* w = malloc(sizeof(casadi_real) * (size_t) (sz_w + 1));
    int ok = arg && res && iw && w;
    int mem = 0;
    long long k;
    casadi_int i;
    if (ok) {{
      for (i = 0; i < sz_arg; ++i) arg[i] = 0;
      for (i = 0; i < sz_res; ++i) res[i] = 0;
      mem = {kernel}_checkout();
    }} else {{
      failed = 1;
    }}
#ifdef _OPENMP
    #pragma omp for schedule(static)
#endif
    for (k = 0; k < n; ++k) {{
      if (!ok) continue;
      for (i = 0; i < SYMRV_N_IN; ++i) arg[i] = in[i] + k * stride[i];
      for (i = 0; i < SYMRV_N_OUT; ++i) res[i] = out[i] + k;
      if ({kernel}(arg, res, iw, w, mem)) failed = 1;
    }}
    if (ok) {kernel}_release(mem);
    free(w);
    free(iw);
    free(res);
    free((void*) arg);
  }}
  return failed;
}}
"""

# The block-vectorised library. Placeholders: {n_slots} work arrays, {n_shared}
# invariant values passed to the block kernel, {invariants} (statements computing
# them once per call), {parts} (functions holding the kernel's loops), {calls}
# (the kernel calling them), {parallel_min}, {block}, {pattern} (a comment).
_BLOCK_SOURCE = r"""/* symrv block-vectorised grid library (generated; do not edit).
   Inputs varying along the grid in this variant: {pattern}. */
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

#define SYMRV_B {block}

/* One work array per live varying value; distinct members of one object, so
   the compiler knows they do not overlap. */
typedef struct {{ double v[{n_slots}][SYMRV_B]; }} symrv_work;

SYMRV_EXPORT int symrv_grid_openmp(void) {{
#ifdef _OPENMP
  return 1;
#else
  return 0;
#endif
}}

/* 2: the AVX2 clone of the block kernel runs here; 1: the baseline clone;
   0: built without clones. */
SYMRV_EXPORT int symrv_grid_simd(void) {{
#if defined(SYMRV_TARGET_CLONES)
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") ? 2 : 1;
#else
  return 0;
#endif
}}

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
    long long count) {{
  long long j;
  if (stride == 0) {{
    const double x = src[0];
    for (j = 0; j < SYMRV_B; ++j) dst[j] = x;
    return;
  }}
  src += k0 * stride;
  if (stride == 1 && count == SYMRV_B) {{
    memcpy(dst, src, sizeof(double) * SYMRV_B);
    return;
  }}
  for (j = 0; j < count; ++j) dst[j] = src[j * stride];
  for (; j < SYMRV_B; ++j) dst[j] = src[0];
}}

static SYMRV_NOINLINE SYMRV_MAYBE_UNUSED void symrv_store(
    double* restrict dst, const double* restrict src, long long count) {{
  memcpy(dst, src, sizeof(double) * (size_t) count);
}}

static SYMRV_NOINLINE SYMRV_MAYBE_UNUSED void symrv_fill(
    double* restrict dst, double x, long long count) {{
  long long j;
  for (j = 0; j < count; ++j) dst[j] = x;
}}

/* The kernel, in parts of bounded size (compile time grows faster than
   linearly with the size of a function); each evaluates its operations at
   points k0 .. k0 + count - 1 (count <= SYMRV_B). */
{parts}
static void symrv_block(symrv_work* restrict w, const double* const* in,
                        const long long* stride, double* const* out, long long k0,
                        long long count, const double* restrict s) {{
{calls}
}}

/* in[i][k * stride[i]] is input i at point k (stride 0 broadcasts a scalar;
   inputs this variant treats as fixed are read at index 0 only); out[j][k]
   receives output j. Returns 0 on success. */
SYMRV_EXPORT int symrv_grid_eval(const double* const* in, const long long* stride,
                                 double* const* out, long long n, int nthreads) {{
  double s[{n_shared}];
  long long n_blocks;
  int failed = 0;
  (void) s;
  if (n <= 0) return 0;
  /* Operations on fixed inputs only: once per call. */
{invariants}
  n_blocks = (n + SYMRV_B - 1) / SYMRV_B;
  if (nthreads < 1) nthreads = 1;
  (void) nthreads;
#ifdef _OPENMP
  #pragma omp parallel num_threads(nthreads) if (n >= {parallel_min}) reduction(|:failed)
#endif
  {{
    void* raw = malloc(sizeof(symrv_work) + 64);
    symrv_work* w = raw ? (symrv_work*) (((uintptr_t) raw + 63) & ~(uintptr_t) 63) : 0;
    long long b;
    if (!raw) failed = 1;
#ifdef _OPENMP
    #pragma omp for schedule(static)
#endif
    for (b = 0; b < n_blocks; ++b) {{
      const long long k0 = b * SYMRV_B;
      if (w) symrv_block(w, in, stride, out, k0, n - k0 < SYMRV_B ? n - k0 : SYMRV_B, s);
    }}
    free(raw);
  }}
  return failed;
}}
"""


def _c_literal(x: float) -> str:
    """Return an exact C99 literal of a double (hexadecimal; INFINITY, NAN)."""
    if math.isnan(x):
        return "NAN"
    if math.isinf(x):
        return "INFINITY" if x > 0 else "(-INFINITY)"
    text = float.hex(x)
    return f"({text})" if text.startswith("-") else text


def _block_source(program: Sequence[_Instruction], n_out: int, varying: Sequence[bool]) -> str:
    """Emit the block-vectorised C library of ``program`` for one input pattern.

    Parameters
    ----------
    program : sequence of _Instruction
        From :func:`_read_algorithm`.
    n_out : int
        Number of (scalar) outputs.
    varying : sequence of bool
        For each input, whether it may vary along the grid (read with its
        stride at every point) or is fixed for the call (read once).

    Returns
    -------
    str
        C source of a library exporting ``symrv_grid_eval``,
        ``symrv_grid_openmp`` and ``symrv_grid_simd``.
    """
    n = len(program)
    outputs = casadi.OP_OUTPUT
    vary = [False] * n
    uses: list[list[int]] = [[] for _ in range(n)]
    for k, ins in enumerate(program):
        for a in ins.args:
            uses[a].append(k)
        if ins.op == casadi.OP_INPUT:
            vary[k] = bool(varying[ins.index])
        elif ins.op not in (outputs, casadi.OP_CONST):
            vary[k] = any(vary[a] for a in ins.args)

    # Fixed values: computed once per call in the driver, as c<k>; those the
    # block kernel reads are passed to it in s[].
    invariants: list[str] = []
    shared: dict[int, int] = {}
    for k, ins in enumerate(program):
        if ins.op == outputs or vary[k]:
            continue
        if ins.op == casadi.OP_CONST:
            expr = _c_literal(ins.value)
        elif ins.op == casadi.OP_INPUT:
            expr = f"in[{ins.index}][0]"
        else:
            expr = _BLOCK_OPS[ins.op].template.format(*(f"c{a}" for a in ins.args))
        invariants.append(f"  const double c{k} = {expr};")
        if any(vary[u] or program[u].op == outputs for u in uses[k]):
            shared[k] = len(shared)
            invariants.append(f"  s[{shared[k]}] = c{k};")

    # The block kernel: group the varying instructions into loops. A group is
    # a run of up to _FUSE_MAX inline operations, or one load, call or store.
    groups: list[tuple[str, list[int]]] = []
    group_of = [-1] * n
    run: list[int] = []

    def flush() -> None:
        if run:
            groups.append(("fused", list(run)))
            run.clear()

    for k, ins in enumerate(program):
        if ins.op == outputs:
            flush()
            groups.append(("store", [k]))
        elif not vary[k]:
            continue
        elif ins.op == casadi.OP_INPUT:
            flush()
            groups.append(("load", [k]))
        elif _BLOCK_OPS[ins.op].inline:
            run.append(k)
            if len(run) >= _FUSE_MAX:
                flush()
        else:
            flush()
            groups.append(("call", [k]))
    flush()
    for g, (_, members) in enumerate(groups):
        for k in members:
            group_of[k] = g

    # A varying value used outside its own loop lives in a work array; work
    # arrays are reused once their value is dead (linear scan, in order).
    fused = {k for kind, members in groups if kind == "fused" for k in members}
    in_array = [
        vary[k] and (k not in fused or any(group_of[u] != group_of[k] for u in uses[k]))
        for k in range(n)
    ]
    last_use = [max(uses[k], default=k) for k in range(n)]
    slot: dict[int, int] = {}
    free: list[int] = []
    n_slots = 0
    for k, ins in enumerate(program):
        for a in set(ins.args):
            if a in slot and last_use[a] == k:
                free.append(slot[a])
        if in_array[k]:
            if free:
                free.sort(reverse=True)
                slot[k] = free.pop()
            else:
                slot[k] = n_slots
                n_slots += 1

    def array(a: int) -> str:
        return f"w->v[{slot[a]}]"

    # Each group becomes a few lines of C; record the fixed values they read.
    emitted: list[tuple[list[str], int, set[int]]] = []  # lines, operations, fixed values
    written: set[int] = set()
    for kind, members in groups:
        reads: set[int] = set()
        if kind == "load":
            (k,) = members
            i = program[k].index
            lines = [f"  symrv_load({array(k)}, in[{i}], stride[{i}], k0, count);"]
        elif kind == "store":
            (k,) = members
            a = program[k].args[0]
            o = program[k].index
            written.add(o)
            if vary[a]:
                lines = [f"  symrv_store(out[{o}] + k0, {array(a)}, count);"]
            else:
                lines = [f"  symrv_fill(out[{o}] + k0, c{a}, count);"]
                reads.add(a)
        else:
            inside = set(members)

            def operand(a: int, inside: set[int] = inside, reads: set[int] = reads) -> str:
                if a in inside:
                    return f"t{a}"
                if vary[a]:
                    return f"{array(a)}[j]"
                reads.add(a)
                return f"c{a}"

            lines = ["  for (j = 0; j < SYMRV_B; ++j) {"]
            for k in members:
                ins = program[k]
                expr = _BLOCK_OPS[ins.op].template.format(*(operand(a) for a in ins.args))
                lines.append(f"    const double t{k} = {expr};")
                if in_array[k]:
                    lines.append(f"    {array(k)}[j] = t{k};")
            lines.append("  }")
        emitted.append((lines, len(members), reads))
    zero = [o for o in range(n_out) if o not in written]  # structurally zero outputs
    emitted.extend(([f"  symrv_fill(out[{o}] + k0, 0., count);"], 1, set()) for o in zero)

    # Cut the kernel into functions of about _PART_OPS operations.
    chunks: list[list[tuple[list[str], int, set[int]]]] = [[]]
    size = 0
    for item in emitted:
        if size >= _PART_OPS:
            chunks.append([])
            size = 0
        chunks[-1].append(item)
        size += item[1]
    parts = []
    calls = []
    signature = (
        "(symrv_work* restrict w, const double* const* in, const long long* stride,\n"
        "    double* const* out, long long k0, long long count, const double* restrict s)"
    )
    for number, chunk in enumerate(chunks):
        reads = set().union(*(item[2] for item in chunk)) if chunk else set()
        unpack = [f"  const double c{k} = s[{shared[k]}];" for k in sorted(reads)]
        # The loop counter only where a loop is (no -Wunused-variable otherwise).
        loops = any(line.startswith("  for (j ") for item in chunk for line in item[0])
        text = [
            "SYMRV_CLONES",
            f"static void symrv_part{number}{signature} {{",
            *(["  long long j;"] if loops else []),
            "  (void) w; (void) in; (void) stride; (void) out; (void) k0; (void) count; (void) s;",
            *unpack,
            *(line for item in chunk for line in item[0]),
            "}",
        ]
        parts.append("\n".join(text))
        calls.append(f"  symrv_part{number}(w, in, stride, out, k0, count, s);")
    pattern = ", ".join(str(i) for i, v in enumerate(varying) if v) or "none"
    return _BLOCK_SOURCE.format(
        block=BLOCK_SIZE,
        n_slots=max(n_slots, 1),
        n_shared=max(len(shared), 1),
        invariants="\n".join(invariants),
        parts="\n\n".join(parts),
        calls="\n".join(calls),
        parallel_min=_PARALLEL_MIN_POINTS,
        pattern=f"inputs {pattern}",
    )

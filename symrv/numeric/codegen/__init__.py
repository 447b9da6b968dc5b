"""C generated from CasADi Functions, compiled, cached and evaluated over NumPy grids.

Modules, each importing only those listed before it:

:mod:`~symrv.numeric.codegen.ops`
    the CasADi SX operations the block-vectorised back end supports (arity,
    C expression, whether it vectorises);
:mod:`~symrv.numeric.codegen.ir`
    CasADi's instruction list read into single-assignment form;
:mod:`~symrv.numeric.codegen.emit`
    the C text: the block-vectorised grid library, the driver of CasADi's
    per-point C;
:mod:`~symrv.numeric.codegen.build`
    compiler discovery, flags, :func:`compile_cached` (the persistent library
    cache, its trust checked by :mod:`symrv.cache`), loading through
    :mod:`ctypes`;
:mod:`~symrv.numeric.codegen.grid`
    :class:`GridEvaluator` (its back ends are described there) and the
    builders and caller of its grid libraries.

The public names are re-exported here. Code that replaces one of them for a
test patches the module that calls it (e.g. ``build.compile_cached``, called by
the grid builders and by :class:`symrv.numeric.extrapolation.ExtrapolationIntegrator`),
not this package's binding.
"""

from __future__ import annotations

__all__ = [
    "BLOCK_SIZE",
    "CompilationError",
    "GridEvaluator",
    "UnsupportedOperationError",
    "compile_cached",
    "default_cache_dir",
    "find_c_compiler",
]

from symrv.numeric.codegen.build import (
    CompilationError,
    compile_cached,
    default_cache_dir,
    find_c_compiler,
)
from symrv.numeric.codegen.emit import BLOCK_SIZE
from symrv.numeric.codegen.grid import GridEvaluator
from symrv.numeric.codegen.ir import UnsupportedOperationError

"""SymPy → CasADi (and SymPy → NumPy) conversion.

This is the only module of :mod:`symrv` that imports both SymPy and CasADi.
Symbolic results derived with SymPy cross over to the numerical side here:

* :func:`to_casadi` turns named SymPy expressions (scalars or matrices) of
  named inputs into a :class:`casadi.Function` with named inputs and outputs;
* :func:`to_sx` exposes the converter for callers that assemble larger CasADi
  graphs (integrators, root finders) from several SymPy pieces;
* :func:`jacobian_function` builds the exact Jacobian of the outputs with
  respect to chosen inputs;
* :func:`split_complex` rewrites a complex expression as its real and
  imaginary parts (CasADi is real), so that complex results such as the
  complex angle of attack ξ = β + iα can be exported as two real outputs;
* :func:`to_numpy` is the vectorised NumPy fallback (``sympy.lambdify``).

Modules: :mod:`~symrv.numeric.bridge.expressions` (the converter, a memoised
walk of the expression graph, so common sub-expressions stay shared in the
CasADi graph; :func:`to_sx`), :mod:`~symrv.numeric.bridge.functions`
(:func:`to_casadi`, :func:`jacobian_function`, :func:`to_numpy`) and
:mod:`~symrv.numeric.bridge.complex` (:func:`split_complex`).

Derivatives
-----------
Besides :func:`jacobian_function`, any converted graph can be differentiated
with CasADi directly::

    f = to_casadi({"y": expr_matrix}, {"x": [x0, x1]}, "f")
    J = f.jacobian()            # inputs (x, y), output "jac_y_x"

or, on the expressions, ``casadi.jacobian(to_sx(expr, symbol_map), x_sx)``.
"""

from __future__ import annotations

__all__ = [
    "jacobian_function",
    "split_complex",
    "to_casadi",
    "to_numpy",
    "to_sx",
]

from symrv.numeric.bridge.complex import split_complex
from symrv.numeric.bridge.expressions import to_sx
from symrv.numeric.bridge.functions import jacobian_function, to_casadi, to_numpy

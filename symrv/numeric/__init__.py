"""Numerical side: the SymPy → CasADi bridge, compiled functions, integrators."""

__all__: list[str] = []

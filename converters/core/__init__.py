"""Values, bases and kernels: the B-spline value type, Bézier and curve values, basis functions, the
compiled evaluation kernels, exact B-spline algorithms, validation, limits and the error tree.

Imports nothing above it (numpy, numba in ``_kernels`` only, and the standard library).
"""

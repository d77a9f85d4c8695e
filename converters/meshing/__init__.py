"""The native certified mesher (``mesher``) and its compiled loops (``kernels``).

Imports ``core`` only.
"""

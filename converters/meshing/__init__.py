"""The native certified mesher (``mesher``), its trimmed-face mesher (``trimmed``), their compiled loops
(``kernels``) and the one mesh type, ``trimesh.Trimesh`` (``mesh``: the only module here importing trimesh).

Imports ``core`` only.
"""

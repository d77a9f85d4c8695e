"""Operations and analysis on built surfaces: twists, normal nets and convexity, triangular-patch
conditions, iso-curves, the de Casteljau pyramid.

Imports ``core``, ``constructions`` and ``crosscheck``.
"""

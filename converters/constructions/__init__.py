"""The constructions of the text, one module per family; each converts to ``core`` B-spline patches.

Imports ``core`` (and, for FFD of a curved-knot target, its sibling ``curved_knot``).
"""

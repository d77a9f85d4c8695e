"""The cross-check: a construction's own evaluator against OCCT's evaluation of its conversion.

The OCCT side is passed in as a ``Kernel`` (the ``converters.occt`` module satisfies it), so this
module stays pure numpy. design.md "The cross-check".
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import asdict, dataclass, field
from typing import Any, Protocol

import numpy as np

from .core import limits, operations
from .core.bspline import BSplineSurface
from .core.errors import InvalidInput
from .core.evaluation import unit_normals
from .core.model import Face, Model, loop_polyline
from .core.surface import Conversion, Surface

__all__ = [
    "Kernel",
    "Check",
    "CrosscheckReport",
    "crosscheck",
    "sample_params",
    "pole_deviation",
    "DEFAULT_RELATIVE_TOLERANCE",
    "EXACT_RELATIVE_TOLERANCE",
    "point_tolerance",
    "ModelCheckReport",
    "FaceFigures",
    "BodyFigures",
    "FIGURE_RTOL",
    "CURVATURE_RELATIVE_TOLERANCE",
    "CurvatureComparison",
    "compare_curvatures",
    "crosscheck_model",
    "trimmed_samples",
]

#: default point tolerance of an approximate conversion, relative to the model's size (bounding-box
#: diagonal of the poles): approximations are held to this (curved knots measure up to 7.6e-10 x size).
DEFAULT_RELATIVE_TOLERANCE = 1e-9
#: default point tolerance of an exact conversion, relative to the model's size. Exact conversions agree
#: with OCCT to 6e-15 x size at worst over every built-in example (rounding); 1e-11 leaves three and a half
#: orders of margin and still sees a pole moved by 1e-9 x size wherever its basis function reaches 1e-2
#: (a tolerance of 1e-9 x size could not: no point moves by more than the pole).
EXACT_RELATIVE_TOLERANCE = 1e-11
#: derivative tolerance, relative to the largest derivative magnitude on the samples.
DERIVATIVE_RELATIVE_TOLERANCE = 1e-9
#: normal angle tolerance in degrees.
NORMAL_ANGLE_TOLERANCE_DEG = 1e-6
#: curvature tolerance: |native - OCCT| relative to the point's curvature scale max(|k1|, |k2|, 1 / size)
#: (its square for the Gaussian curvature). Native and OCCT both take the curvatures from second derivatives
#: of the same geometry; measured over the 50 built-in examples: exact conversions
#: within 7.5e-13 (a T-spline skinning), the curved-knot approximations up to 2.1e-6 (informative there).
#: 1e-9 leaves three orders of margin (k1 and k2 carry the square root of H² - K, whose rounding grows as
#: k1 - k2 shrinks; umbilics are compared through K and H only) and sees a curvature wrong in its ninth digit.
CURVATURE_RELATIVE_TOLERANCE = 1e-9
#: relative tolerance of a body's area and volume, native against OCCT's ``BRepGProp``. Measured on the 14
#: real files: native and OCCT areas agree within 1e-9 on 9 of them and 4e-8 on 12; the worst, a file of 133
#: faces whose faces carry cubic pcurves of 46 spans, within 1.9e-6 (2e-5 on single faces) and 4.7e-5 in
#: volume (a divergence-theorem volume carries the file's own gaps between faces).
FIGURE_RTOL = 1e-4


class Kernel(Protocol):
    """What the cross-check needs from OCCT (``converters.occt`` provides all of it)."""

    def evaluate(self, s: BSplineSurface, u: np.ndarray, v: np.ndarray, nder: int) -> np.ndarray: ...

    def normals(self, s: BSplineSurface, u: np.ndarray, v: np.ndarray) -> np.ndarray: ...

    def increase_degree(self, s: BSplineSurface, u_degree: int, v_degree: int) -> BSplineSurface: ...

    def insert_knots(
        self, s: BSplineSurface, direction: str, knots: Sequence[float], mults: Sequence[int]
    ) -> BSplineSurface: ...

    def segment(self, s: BSplineSurface, u0: float, u1: float, v0: float, v1: float) -> BSplineSurface: ...

    def make_shape(self, patches: Sequence[BSplineSurface]) -> Any: ...

    def write_step(self, shape: Any, schema: str = "AP214") -> bytes: ...

    def read_step(self, data: bytes) -> list[Any]: ...

    def occt_version(self) -> str: ...

    def oracle(self, geometry: dict[str, Any], u: np.ndarray, v: np.ndarray, points: np.ndarray) -> np.ndarray: ...


@dataclass(frozen=True)
class Check:
    """One comparison: its largest deviation against its tolerance."""

    name: str
    max_deviation: float
    tolerance: float
    passed: bool
    detail: str = ""


@dataclass(frozen=True)
class CurvatureComparison:
    """Curvatures native against OCCT's ``GeomLProp_SLProps`` on the check's samples.

    ``max_relative`` maps gaussian, mean, k1, k2 to the largest relative deviation (see
    ``CURVATURE_RELATIVE_TOLERANCE``) over the ``compared`` samples; ``umbilics`` (k1 = k2 on either side: the
    principal curvatures are compared through H and K only, the directions are free) and ``degenerate``
    (no normal on either side: a collapsed edge, a singular map) are counted apart with their ``reasons``
    (reason -> count). ``flipped``: samples where OCCT's normal is opposite (mean, k1, k2 compared with OCCT's
    signs and roles swapped)."""

    max_relative: dict[str, float]
    tolerance: float
    passed: bool
    compared: int
    umbilics: int
    degenerate: int
    flipped: int
    reasons: dict[str, int]
    informative: bool = False


@dataclass(frozen=True)
class CrosscheckReport:
    """The report of design.md; ``checks`` lists every comparison with its own figure."""

    passed: bool
    max_point_deviation: float
    max_derivative_deviation: float
    max_normal_angle_deg: float
    rms_point_deviation: float
    samples: int
    exact: bool
    max_error: float
    tolerance: float
    size: float
    occt_version: str
    method: str
    patches: int
    checks: tuple[Check, ...] = field(default_factory=tuple)
    #: per-sample figures when asked for: ``u``, ``v`` (k,), ``points`` (k, 3) native, ``deviation`` (k,)
    #: = |native - OCCT| at each sample (the colour map of a viewer).
    deviation_map: dict[str, Any] | None = None
    #: curvatures native against OCCT on the samples (None when no OCCT curvature evaluator was given).
    curvature: CurvatureComparison | None = None

    def to_dict(self) -> dict[str, Any]:
        out = asdict(self)
        out["checks"] = [asdict(c) for c in self.checks]
        return out


def sample_params(surface: Surface, samples: int) -> tuple[np.ndarray, np.ndarray]:
    """The cross-check's sample parameters (flattened), from the surface's own ``samples`` hook."""
    if not 2 <= samples <= limits.MAX_CHECK_SAMPLES:
        raise InvalidInput(
            f"samples must be between 2 and {limits.MAX_CHECK_SAMPLES}", code="samples_out_of_range", field=("samples",)
        )
    return surface.samples(samples)


def _by_patch(
    conversion: Conversion, u: np.ndarray, v: np.ndarray, fn: Any
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Apply ``fn(patch, pu, pv)`` per patch at the mapped parameters; return results in sample order."""
    idx, pu, pv = conversion.param_map(u, v)
    out: np.ndarray | None = None
    for k in np.unique(idx):
        sel = idx == k
        res = fn(conversion.patches[int(k)], pu[sel], pv[sel])
        if out is None:
            out = np.zeros((u.size,) + res.shape[1:])
        out[sel] = res
    assert out is not None
    return out, idx, pu, pv


def _angle_deg(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    cross = np.linalg.norm(np.cross(a, b), axis=-1)
    dot = np.sum(a * b, axis=-1)
    return np.degrees(np.arctan2(cross, dot))


def point_tolerance(conversion: Conversion, size: float) -> float:
    """The default absolute point tolerance: ``EXACT_RELATIVE_TOLERANCE`` x size for an exact conversion,
    ``DEFAULT_RELATIVE_TOLERANCE`` x size for an approximate one."""
    return (EXACT_RELATIVE_TOLERANCE if conversion.exact else DEFAULT_RELATIVE_TOLERANCE) * size


def crosscheck(
    surface: Surface,
    kernel: Kernel,
    samples: int = 21,
    tolerance: float | None = None,
    step_roundtrip: bool = False,
    operations_check: bool = True,
    deviation_map: bool = False,
    curvatures: Any = None,
) -> CrosscheckReport:
    """Compare the native evaluator of ``surface`` with OCCT on its converted patches.

    Args:
        surface: any construction.
        kernel: the OCCT side (``converters.occt``).
        samples: grid values per direction (knot lines are added).
        tolerance: absolute point tolerance; default ``point_tolerance`` (1e-11 x the model's size for an
            exact conversion, 1e-9 x for an approximate one).
        step_roundtrip: also write STEP, read it back with OCCT and compare.
        operations_check: also compare numpy's degree elevation, knot insertion and segment
            with OCCT's ``IncreaseDegree``, ``InsertUKnot``/``InsertVKnot`` and ``Segment``.
        deviation_map: also return every sample's parameters, native point and point deviation.
        curvatures: OCCT's curvature evaluator ``(patch, u, v) -> dict`` (``converters.occt.analysis.curvatures``;
            default the kernel's own ``curvatures`` if it has one): adds ``compare_curvatures`` as the
            ``curvature`` figure and its four checks (pass/fail for an exact conversion, informative otherwise).

    Returns:
        The report; ``passed`` is the conjunction of every check.
    """
    conversion = surface.to_bspline()
    size = surface.size()
    tol = point_tolerance(conversion, size) if tolerance is None else float(tolerance)
    if not np.isfinite(tol) or tol <= 0.0:
        raise InvalidInput("tolerance must be a positive finite number", code="bad_tolerance", field=("tolerance",))
    u, v = sample_params(surface, samples)
    native = surface.derivatives(u, v, 1)
    occt, _, _, _ = _by_patch(conversion, u, v, lambda s, a, b: kernel.evaluate(s, a, b, 1))
    # the first derivatives compared: native (k, 2, 3), OCCT's carried to the same parameters
    first = np.stack([native[:, 1, 0], native[:, 0, 1]], axis=1)
    where = ""
    if conversion.inverse_jacobian is not None:
        first = np.einsum("kab,kbc->kac", np.asarray(conversion.inverse_jacobian(u, v), dtype=np.float64), first)
        where = " (in the patches' parameters, through the conversion's inverse Jacobian)"
    elif conversion.jacobian is not None:
        jac = conversion.jacobian(u, v)
        d_s, d_t = occt[:, 1, 0].copy(), occt[:, 0, 1].copy()
        occt[:, 1, 0] = d_s * jac[:, 0, 0, None] + d_t * jac[:, 1, 0, None]
        occt[:, 0, 1] = d_s * jac[:, 0, 1, None] + d_t * jac[:, 1, 1, None]
    else:
        scale_u, scale_v = (np.ones(u.size), np.ones(u.size)) if conversion.scales is None else conversion.scales(u, v)
        occt[:, 1, 0] *= scale_u[:, None]
        occt[:, 0, 1] *= scale_v[:, None]
    # an approximation's derivatives and normals are reported, but only its points decide ``passed``
    approximate = "" if conversion.exact else " (informative: approximate conversion)"

    checks: list[Check] = []
    dev = np.linalg.norm(native[:, 0, 0] - occt[:, 0, 0], axis=-1)
    max_pt = float(dev.max())
    rms_pt = float(np.sqrt(np.mean(dev**2)))
    checks.append(Check("points", max_pt, tol, max_pt <= tol, f"{u.size} samples, rms {rms_pt:.3g}"))

    max_der = 0.0
    for name, a, k, l in (("du", 0, 1, 0), ("dv", 1, 0, 1)):
        ref = float(np.linalg.norm(first[:, a], axis=-1).max())
        d = float(np.linalg.norm(first[:, a] - occt[:, k, l], axis=-1).max())
        rel = d / ref if ref > 0 else d
        max_der = max(max_der, rel)
        ok = rel <= DERIVATIVE_RELATIVE_TOLERANCE or not conversion.exact
        checks.append(Check(name, rel, DERIVATIVE_RELATIVE_TOLERANCE, ok, "relative to max |d|" + where + approximate))

    n_native = unit_normals(native[:, 1, 0], native[:, 0, 1])
    n_occt, _, _, _ = _by_patch(conversion, u, v, kernel.normals)
    defined = (np.linalg.norm(n_native, axis=-1) > 0.5) & (np.linalg.norm(n_occt, axis=-1) > 0.5)
    # where the map onto a patch is singular (a collapsed edge) OCCT's normal is a limit of its own choosing
    defined &= np.linalg.norm(unit_normals(first[:, 0], first[:, 1]), axis=-1) > 0.5
    ang = _angle_deg(n_native[defined], n_occt[defined]) if defined.any() else np.zeros(1)
    max_ang = float(ang.max())
    checks.append(
        Check(
            "normals",
            max_ang,
            NORMAL_ANGLE_TOLERANCE_DEG,
            max_ang <= NORMAL_ANGLE_TOLERANCE_DEG or not conversion.exact,
            f"degrees; {int((~defined).sum())} samples with an undefined normal (collapsed edge) skipped" + approximate,
        )
    )

    checks.extend(_closed_form_checks(surface, native[:, 0, 0], u, v, tol, "", "native evaluator"))
    checks.extend(_closed_form_checks(surface, occt[:, 0, 0], u, v, tol, "_occt", "OCCT's evaluation"))
    for o in surface.oracles():
        d = float(np.abs(kernel.oracle(o.geometry, u, v, native[:, 0, 0])).max())
        checks.append(
            Check(
                f"occt_{o.name}",
                d,
                tol,
                True if o.informative else d <= tol,
                f"OCCT {o.geometry.get('type')}"
                + (" (informative, not a pass/fail criterion)" if o.informative else ""),
            )
        )

    if not conversion.exact:
        checks.append(
            Check(
                "approximation",
                conversion.max_error,
                tol,
                True,
                "reported approximation error of the conversion (informative)",
            )
        )

    occt_curvatures = curvatures if curvatures is not None else getattr(kernel, "curvatures", None)
    curv = None
    if occt_curvatures is not None:
        curv = compare_curvatures(surface, conversion, u, v, occt_curvatures)
        for name, rel in curv.max_relative.items():
            checks.append(
                Check(
                    f"curvature_{name}",
                    rel,
                    curv.tolerance,
                    rel <= curv.tolerance or curv.informative,
                    f"relative to max(|k1|, |k2|, 1/size){'²' if name == 'gaussian' else ''}, vs GeomLProp_SLProps;"
                    f" {curv.compared} samples compared, {curv.umbilics} umbilics, {curv.degenerate} degenerate"
                    + (" (informative: approximate conversion)" if curv.informative else ""),
                )
            )

    if operations_check:
        checks.extend(_operation_checks(conversion.patches, kernel, tol))

    if step_roundtrip:
        data = kernel.write_step(kernel.make_shape(conversion.patches))
        faces = kernel.read_step(data)
        if len(faces) != len(conversion.patches):
            checks.append(
                Check(
                    "step_roundtrip",
                    float("inf"),
                    tol,
                    False,
                    f"{len(faces)} faces read back, expected {len(conversion.patches)}",
                )
            )
        else:
            back = Conversion(
                tuple(f.surface for f in faces), True, 0.0, conversion.param_map, "step", conversion.scales
            )
            pts, _, _, _ = _by_patch(back, u, v, lambda s, a, b: s.derivatives(a, b, 0)[:, 0, 0])
            d = float(np.linalg.norm(pts - native[:, 0, 0], axis=-1).max())
            checks.extend(_closed_form_checks(surface, pts, u, v, tol, "_step", "the STEP read-back"))
            checks.append(Check("step_roundtrip", d, tol, d <= tol, f"{len(data)} bytes of STEP"))

    passed = all(c.passed for c in checks)
    return CrosscheckReport(
        passed=passed,
        max_point_deviation=max_pt,
        max_derivative_deviation=max_der,
        max_normal_angle_deg=max_ang,
        rms_point_deviation=rms_pt,
        samples=int(u.size),
        exact=conversion.exact,
        max_error=conversion.max_error,
        tolerance=tol,
        size=size,
        occt_version=kernel.occt_version(),
        method=conversion.method,
        patches=len(conversion.patches),
        checks=tuple(checks),
        deviation_map=(
            {"u": u.tolist(), "v": v.tolist(), "points": native[:, 0, 0].tolist(), "deviation": dev.tolist()}
            if deviation_map
            else None
        ),
        curvature=curv,
    )


def compare_curvatures(
    surface: Surface, conversion: Conversion, u: np.ndarray, v: np.ndarray, occt_curvatures: Any
) -> CurvatureComparison:
    """Native curvatures (``ops.curvature``) at (u, v) against OCCT's on the conversion's patches at the mapped
    parameters (curvature does not depend on the parametrization; only the normal's sense may differ)."""
    from .ops.curvature import surface_curvature  # the cross-check's only use of ops

    native = surface_curvature(surface, u, v)
    idx, pu, pv = (np.asarray(a) for a in conversion.param_map(u, v))
    k = u.size
    occ: dict[str, np.ndarray] = {
        "gaussian": np.full(k, np.nan),
        "mean": np.full(k, np.nan),
        "k1": np.full(k, np.nan),
        "k2": np.full(k, np.nan),
        "normal": np.full((k, 3), np.nan),
        "umbilic": np.zeros(k, dtype=bool),
        "defined": np.zeros(k, dtype=bool),
    }
    for p in np.unique(idx):
        sel = np.flatnonzero(idx == p)
        got = occt_curvatures(conversion.patches[int(p)], pu[sel], pv[sel])
        for name in occ:
            occ[name][sel] = got[name]
    status = np.array(native.status)
    reasons: dict[str, int] = {}
    degenerate = (status == "degenerate") | ~occ["defined"] | ~np.all(np.isfinite(occ["normal"]), axis=1)
    for i in np.flatnonzero(degenerate):
        own = native.reason[i] if status[i] == "degenerate" else None
        why = own.split(":")[0] if own else "OCCT reports the curvature or the normal undefined"
        reasons[why] = reasons.get(why, 0) + 1
    umbilic = ~degenerate & ((status == "umbilic") | occ["umbilic"])
    if umbilic.any():
        reasons["umbilic: k1 = k2, compared through K and H"] = int(umbilic.sum())
    flip = ~degenerate & (np.einsum("ij,ij->i", np.nan_to_num(native.normal), np.nan_to_num(occ["normal"])) < 0.0)
    mean_o = np.where(flip, -occ["mean"], occ["mean"])
    k1_o = np.where(flip, -occ["k2"], occ["k1"])
    k2_o = np.where(flip, -occ["k1"], occ["k2"])
    scale = np.maximum(np.maximum(np.abs(native.k1), np.abs(native.k2)), 1.0 / max(surface.size(), 1e-300))
    ok = ~degenerate
    principal = ok & ~umbilic
    rel = {
        "gaussian": np.abs(native.gaussian - occ["gaussian"]) / scale**2,
        "mean": np.abs(native.mean - mean_o) / scale,
        "k1": np.abs(native.k1 - k1_o) / scale,
        "k2": np.abs(native.k2 - k2_o) / scale,
    }
    where = {"gaussian": ok, "mean": ok, "k1": principal, "k2": principal}
    # no sample with curvatures on both sides: nothing was compared, never a pass (inf); principal curvatures
    # of umbilics alone (a sphere) are compared through K and H, so an empty k1/k2 set is no failure
    nothing = {"gaussian": float("inf"), "mean": float("inf"), "k1": 0.0, "k2": 0.0}
    worst = {name: float(r[where[name]].max()) if where[name].any() else nothing[name] for name, r in rel.items()}
    tol = CURVATURE_RELATIVE_TOLERANCE
    return CurvatureComparison(
        max_relative=worst,
        tolerance=tol,
        passed=all(x <= tol for x in worst.values()),
        compared=int(ok.sum()),
        umbilics=int(umbilic.sum()),
        degenerate=int(degenerate.sum()),
        flipped=int(flip.sum()),
        reasons=reasons,
        informative=not conversion.exact,
    )


def _closed_form_checks(
    surface: Surface, points: np.ndarray, u: np.ndarray, v: np.ndarray, tol: float, suffix: str, source: str
) -> list[Check]:
    """The surface's closed forms (radius, implicit equation, interpolation ...) evaluated on ``points``."""
    out = []
    for name, residual in surface.closed_form(points, u, v):
        r = float(np.abs(residual).max())
        out.append(Check(f"closed_form_{name}{suffix}", r, tol, r <= tol, f"{source} vs the closed form"))
    return out


def pole_deviation(a: BSplineSurface, b: BSplineSurface) -> float:
    if a.shape != b.shape or a.u_degree != b.u_degree or a.v_degree != b.v_degree:
        return float("inf")
    d = float(np.abs(a.poles - b.poles).max())
    if (a.weights is None) != (b.weights is None):
        wa = np.ones(a.shape) if a.weights is None else a.weights
        wb = np.ones(b.shape) if b.weights is None else b.weights
        return max(d, float(np.abs(wa - wb).max()))
    if a.weights is not None and b.weights is not None:
        d = max(d, float(np.abs(a.weights - b.weights).max()))
    return d


def _operation_checks(patches: Sequence[BSplineSurface], kernel: Kernel, tol: float) -> list[Check]:
    """numpy's exact operations against OCCT's own algorithms, pole for pole."""
    worst: dict[str, float] = {"elevate": 0.0, "insert_knot": 0.0, "segment": 0.0}
    for s in patches:
        c = operations.clamp(s)
        (u0, u1), (v0, v1) = c.domain()
        if c.u_degree < limits.MAX_DEGREE and c.v_degree < limits.MAX_DEGREE:
            ours = operations.elevate(c, 1, 1)
            theirs = kernel.increase_degree(c, c.u_degree + 1, c.v_degree + 1)
            worst["elevate"] = max(worst["elevate"], pole_deviation(ours, theirs))
        x = u0 + 0.37 * (u1 - u0)
        if not np.any(np.isclose(c.u_knots, x)):
            ours = operations.insert_knots(c, "u", [x])
            theirs = kernel.insert_knots(c, "u", [x], [1])
            worst["insert_knot"] = max(worst["insert_knot"], pole_deviation(ours, theirs))
        a, b = u0 + 0.2 * (u1 - u0), u0 + 0.7 * (u1 - u0)
        e, f = v0 + 0.1 * (v1 - v0), v0 + 0.9 * (v1 - v0)
        ours = operations.segment(c, a, b, e, f)
        theirs = kernel.segment(c, a, b, e, f)
        worst["segment"] = max(worst["segment"], pole_deviation(ours, theirs))
    names = {
        "elevate": "degree elevation (1,1) vs OCCT IncreaseDegree",
        "insert_knot": "knot insertion vs OCCT InsertUKnot",
        "segment": "segment vs OCCT Segment",
    }
    return [Check(f"op_{k}", v, tol, v <= tol, names[k] + ", max pole/weight difference") for k, v in worst.items()]


@dataclass(frozen=True)
class FaceFigures:
    """One face's area: native (``converters.core.mass``: Green's theorem on its loops) and OCCT's
    (``BRepGProp`` on the built face)."""

    body: int
    face: int
    name: str | None
    kind: str
    area: float
    area_occt: float | None


@dataclass(frozen=True)
class BodyFigures:
    """One body: OCCT's sewing and validity, and its area and volume native and by OCCT."""

    body: int
    name: str | None
    kind: str
    faces: int
    free_edges: int
    valid: bool
    area: float
    area_occt: float
    volume: float | None
    volume_occt: float | None


@dataclass(frozen=True)
class ModelCheckReport:
    """The cross-check of a model: per face, the native evaluator against OCCT on the patches, at samples
    inside the face's loops (the trimmed region) and on the loops themselves (``checks``, one per face);
    per body (``bodies``, when OCCT built the model), its free edges after sewing, BRepCheck, and its
    area and volume integrated natively against OCCT's. ``passed`` is the conjunction of the face checks
    and ``body_checks`` (free edges of solids, validity, area and volume within ``figure_rtol``)."""

    passed: bool
    max_point_deviation: float
    faces: int
    samples: int
    checks: tuple[Check, ...]
    face_figures: tuple[FaceFigures, ...] = ()
    bodies: tuple[BodyFigures, ...] = ()
    body_checks: tuple[Check, ...] = ()
    area: float | None = None
    area_occt: float | None = None
    volume: float | None = None
    volume_occt: float | None = None
    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


def trimmed_samples(face: Face, samples: int) -> tuple[np.ndarray, np.ndarray]:
    """(u, v) samples of a face's trimmed region: the grid points inside the outer loop and outside every
    hole, and the points of the loops' polylines (on the boundary)."""
    (u0, u1), (v0, v1) = face.surface.domain()
    g = np.stack(np.meshgrid(np.linspace(u0, u1, samples), np.linspace(v0, v1, samples), indexing="ij"), -1)
    pts = g.reshape(-1, 2)
    keep = np.ones(pts.shape[0], dtype=bool)
    loops = ([] if face.outer is None else [face.outer]) + list(face.holes)
    if face.outer is not None:
        keep &= _inside_many(pts, loop_polyline(face.outer))
    for hole in face.holes:
        keep &= ~_inside_many(pts, loop_polyline(hole))
    boundary = [loop_polyline(loop) for loop in loops]
    uv = np.concatenate([pts[keep], *boundary]) if boundary else pts[keep]
    uv = np.clip(uv, [u0, v0], [u1, v1])  # loops may touch the domain's edge within its tolerance
    return uv[:, 0].copy(), uv[:, 1].copy()


def _inside_many(points: np.ndarray, poly: np.ndarray) -> np.ndarray:
    """Even-odd rule for many points at once."""
    x, y = points[:, 0:1], points[:, 1:2]
    xs, ys = poly[None, :, 0], poly[None, :, 1]
    xn, yn = np.roll(xs, -1, axis=1), np.roll(ys, -1, axis=1)
    cond = (ys > y) != (yn > y)
    with np.errstate(divide="ignore", invalid="ignore"):
        xcross = xs + (y - ys) * (xn - xs) / (yn - ys)
    return np.asarray(np.count_nonzero(cond & (x < xcross), axis=1) % 2 == 1)


def crosscheck_model(
    model: Model,
    kernel: Kernel,
    samples: int = 21,
    tolerance: float | None = None,
    built: Any = None,
    figure_rtol: float = FIGURE_RTOL,
) -> ModelCheckReport:
    """Every face of ``model``: its native evaluator against OCCT's evaluation of its converted patches at
    the face's trimmed samples (``trimmed_samples``); with ``built`` (``kernel.model_shape(model)``), every
    body's sewing, validity, area and volume, native against OCCT.

    Args:
        model: the model.
        kernel: the OCCT side (``converters.occt``).
        samples: grid values per direction of each face's domain.
        tolerance: absolute point tolerance; default ``point_tolerance`` of each face's conversion with
            the model's size.
        built: the model as OCCT built it, for the body figures (None: faces only).
        figure_rtol: relative tolerance of native against OCCT areas and volumes (per body).

    Raises:
        InvalidInput: ``samples_out_of_range``, ``bad_tolerance``.
    """
    if not 2 <= samples <= limits.MAX_CHECK_SAMPLES:
        raise InvalidInput(
            f"samples must be between 2 and {limits.MAX_CHECK_SAMPLES}", code="samples_out_of_range", field=("samples",)
        )
    if tolerance is not None and not (np.isfinite(tolerance) and tolerance > 0):
        raise InvalidInput("tolerance must be a positive finite number", code="bad_tolerance", field=("tolerance",))
    size = model.size()
    checks: list[Check] = []
    total = 0
    worst = 0.0
    for b, f, face in model.faces():
        conv = face.surface.to_bspline()
        tol = point_tolerance(conv, size) if tolerance is None else float(tolerance)
        u, v = trimmed_samples(face, samples)
        native = face.surface.derivatives(u, v, 0)[:, 0, 0]
        theirs, _, _, _ = _by_patch(conv, u, v, lambda s, a, c: kernel.evaluate(s, a, c, 0)[:, 0, 0])
        dev = float(np.linalg.norm(native - theirs, axis=-1).max()) if u.size else 0.0
        worst, total = max(worst, dev), total + int(u.size)
        checks.append(Check(f"bodies.{b}.faces.{f}", dev, tol, dev <= tol, f"{u.size} samples in the trimmed region"))
    if built is None:
        return ModelCheckReport(all(c.passed for c in checks), worst, len(checks), total, tuple(checks))
    return _with_figures(model, built, checks, worst, total, figure_rtol)


def _relative(a: float, b: float) -> float:
    return abs(a - b) / max(abs(b), 1e-300)


def _with_figures(
    model: Model, built: Any, checks: list[Check], worst: float, total: int, rtol: float
) -> ModelCheckReport:
    from .core.mass import model_figures

    native = model_figures(model)
    faces: list[FaceFigures] = []
    bodies: list[BodyFigures] = []
    body_checks: list[Check] = []
    k = 0
    for b, (body, bb) in enumerate(zip(model.bodies, built.bodies, strict=True)):
        occt_areas = bb.face_areas(len(body.faces))
        for f, face in enumerate(body.faces):
            faces.append(FaceFigures(b, f, face.name, face.surface.kind, native.faces[k].area, occt_areas[f]))
            k += 1
        vol, vol_occt = native.body_volumes[b], bb.volume
        bodies.append(
            BodyFigures(
                b, body.name, body.kind, len(body.faces), int(bb.free_edges), bool(bb.valid),
                native.body_areas[b], float(bb.area), vol, vol_occt,
            )
        )
        where = f"bodies.{b}"
        rel = _relative(native.body_areas[b], bb.area)
        body_checks.append(Check(f"{where}.area", rel, rtol, rel <= rtol, "relative difference, native vs BRepGProp"))
        if vol is not None and vol_occt is not None:
            rel = _relative(vol, vol_occt)
            body_checks.append(
                Check(f"{where}.volume", rel, rtol, rel <= rtol, "relative difference, native vs BRepGProp")
            )
        if body.kind == "solid":
            body_checks.append(
                Check(f"{where}.free_edges", float(bb.free_edges), 0.0, bb.free_edges == 0, "edges of one face only")
            )
        body_checks.append(Check(f"{where}.valid", 0.0 if bb.valid else 1.0, 0.0, bool(bb.valid), "BRepCheck_Analyzer"))
    passed = all(c.passed for c in checks) and all(c.passed for c in body_checks)
    return ModelCheckReport(
        passed, worst, len(checks), total, tuple(checks), tuple(faces), tuple(bodies), tuple(body_checks),
        native.area, float(built.area), native.volume, float(built.volume),
    )

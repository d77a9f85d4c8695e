"""The real STEP and IGES files of the developer corpus (../shared/realworld, MANIFEST.tsv) as models.

Oracles: the MANIFEST's counts (OCCT's own ``TopExp::MapShapes`` counts: faces, faces with more than
one wire, solids; an instanced part counts once per placement, as ``read_model`` gives one body per
placed instance) and OCCT's figures of the file's shape as OCCT reads it. The model is rebuilt by OCCT
from the model alone (``model_shape``) and its area and volume are compared with the file's own shape
integrated the same way (``shape_figures``): within 1e-6, widened only by what the file itself leaves
undefined (a loop whose pcurves do not meet by a gap g defines its face's area to about g x the face's
diameter; ``ImportedFaceInfo.gap``). The MANIFEST's figures are OCCT's default ``BRepGProp``
integration, which is off by up to 2e-3 on some B-spline faces (917_fusee, dm1, featuretype, U_Joint's
volume, the Rhino sphere: checked against a numpy integration in test_models_occt's ``_green``); the
comparison with them allows that difference, measured on the file's own shape.

The folder is ``SURFBRIDGE_REALWORLD`` or ``<checkout>/../shared/realworld``; without it the tests
skip, except under ``CI=true``, where they fail.
"""

from __future__ import annotations

import csv
import math
import os
import time
from functools import cache
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from surfbridge.converters import occt
from surfbridge.converters.core.errors import InvalidInput
from surfbridge.converters.occt import models

REALWORLD = Path(os.environ.get("SURFBRIDGE_REALWORLD") or Path(__file__).resolve().parents[2] / "shared" / "realworld")
IN_CI = os.environ.get("CI") == "true"
#: files whose rebuild and integration take several seconds each on two cores
HEAVY = {
    "917_fusee.stp",
    "918_pump_carter_sup_21_03_2006.stp",
    "U_Joint_2.stp",
    "Zylkopf.stp",
    "box_sides.STEP",
    "sunglasses_lens.igs",
}


def _manifest() -> dict[str, dict[str, str]]:
    path = REALWORLD / "MANIFEST.tsv"
    if not path.is_file():
        return {}
    with path.open(newline="", encoding="utf-8") as fh:
        return {row["file"]: row for row in csv.DictReader(fh, delimiter="\t")}


MANIFEST = _manifest()
FILES = sorted(MANIFEST) or ["(corpus missing)"]


def _require_corpus() -> None:
    if MANIFEST:
        return
    message = f"the real-world corpus is missing: {REALWORLD} (set SURFBRIDGE_REALWORLD)"
    if IN_CI:
        pytest.fail(message)
    pytest.skip(message)


def _param(name: str, heavy: bool = False) -> Any:
    marks = [pytest.mark.slow] if heavy and name in HEAVY else []
    return pytest.param(name, marks=marks, id=name)


def _fmt(name: str) -> str:
    return "iges" if name.lower().endswith((".igs", ".iges")) else "step"


@cache
def _imported(name: str) -> tuple[occt.ImportedModel, float]:
    data = (REALWORLD / name).read_bytes()
    start = time.perf_counter()
    imported = occt.read_model(data, _fmt(name))
    return imported, time.perf_counter() - start


def _occt_shape(name: str) -> Any:
    """The file's shape as OCCT's plain reader gives it (the MANIFEST's reading: ReadFile, TransferRoots,
    OneShape, default parameters)."""
    from OCP.IGESControl import IGESControl_Reader
    from OCP.STEPControl import STEPControl_Reader

    from surfbridge.converters.occt import _compat

    data = (REALWORLD / name).read_bytes()
    if _fmt(name) == "iges":
        reader = IGESControl_Reader()
        with _compat.quiet():
            _compat.read_with(reader, data, "input.igs", stream=False)
    else:
        reader = STEPControl_Reader()
        with _compat.quiet():
            _compat.read_with(reader, data, "input.step")
    with _compat.quiet():
        reader.TransferRoots()
    return reader.OneShape()


def _nurbs(shape: Any) -> Any:
    """The shape with every face a B-spline (``BRepBuilderAPI_NurbsConvert``)."""
    from OCP.BRepBuilderAPI import BRepBuilderAPI_NurbsConvert

    return BRepBuilderAPI_NurbsConvert(shape, True).Shape()


def _default_figures(shape: Any) -> tuple[float, float]:
    """OCCT's default ``BRepGProp`` (what the MANIFEST holds): surface properties of the whole shape,
    volume properties summed over its solids."""
    from OCP.BRepGProp import BRepGProp
    from OCP.GProp import GProp_GProps
    from OCP.TopAbs import TopAbs_SOLID
    from OCP.TopExp import TopExp_Explorer

    from surfbridge.converters.occt import _compat

    props = GProp_GProps()
    _compat.static(BRepGProp, "SurfaceProperties")(shape, props)
    area = props.Mass()
    volume = 0.0
    exp = TopExp_Explorer(shape, TopAbs_SOLID)
    while exp.More():
        p = GProp_GProps()
        _compat.static(BRepGProp, "VolumeProperties")(exp.Current(), p)
        volume += p.Mass()
        exp.Next()
    return area, volume


def _rounding(value: float) -> float:
    """Half a unit in the 6th significant digit (the MANIFEST's precision)."""
    if value == 0.0:
        return 0.0
    return 0.5 * 10 ** (math.floor(math.log10(abs(value))) - 5)


def _counts(model: Any) -> tuple[int, int, int]:
    faces = [f for b in model.bodies for f in b.faces]
    return len(faces), sum(bool(f.holes) for f in faces), sum(b.kind == "solid" for b in model.bodies)


def _undefined(imported: occt.ImportedModel) -> tuple[float, float]:
    """(area, volume) the file leaves undefined through the gaps between its loops' pcurves: g x the
    face's diameter, and that times the face's distance from the origin (the divergence theorem's lever)."""
    area = volume = 0.0
    for info, (_, _, face) in zip(imported.faces, imported.model.faces(), strict=True):
        if info.gap <= 0.0:
            continue
        poles = np.concatenate([p.poles.reshape(-1, 3) for p in face.surface.to_bspline().patches])
        diameter = float(np.linalg.norm(poles.max(axis=0) - poles.min(axis=0)))
        reach = float(np.linalg.norm(poles, axis=1).max())
        area += info.gap * diameter
        volume += info.gap * diameter * reach
    return area, volume


# ----------------------------------------------------------------- the corpus


def test_the_corpus_is_present() -> None:
    _require_corpus()
    assert len(MANIFEST) == 14
    for name in MANIFEST:
        assert (REALWORLD / name).is_file(), name


@pytest.mark.parametrize("name", [_param(n) for n in FILES])
def test_read_model_gives_the_manifest_counts(name: str, record_property: Any) -> None:
    _require_corpus()
    row = MANIFEST[name]
    imported, seconds = _imported(name)
    record_property("read_seconds", round(seconds, 3))
    assert imported.failed_faces == []
    faces, holed, solids = _counts(imported.model)
    assert faces == int(row["faces"])
    assert holed == int(row["faces_with_inner_wires"])
    assert solids == int(row["solids"])
    assert len(imported.faces) == faces
    assert all(i.tolerance > 0 and i.gap >= 0 for i in imported.faces)
    assert imported.tolerance >= models.SEWING_TOLERANCE * imported.model.size()
    assert imported.model.tolerance == imported.tolerance


@pytest.mark.parametrize("name", [_param(n, heavy=True) for n in FILES])
def test_the_rebuilt_model_has_the_file_s_area_and_volume(name: str, record_property: Any) -> None:
    _require_corpus()
    row = MANIFEST[name]
    imported, _ = _imported(name)
    start = time.perf_counter()
    built = occt.model_shape(imported.model)
    record_property("rebuild_seconds", round(time.perf_counter() - start, 3))
    assert [b.kind for b in built.bodies] == [b.kind for b in imported.model.bodies]
    assert all(b.valid for b in built.bodies)
    assert all(b.free_edges == 0 for b in built.bodies if b.kind == "solid")

    shape = _occt_shape(name)
    # the corpus: OCCT's default integration of the file's shape is the MANIFEST's figure
    default_area, default_volume = _default_figures(shape)
    manifest_area, manifest_volume = float(row["total_face_area_mm2"]), float(row["total_solid_volume_mm3"])
    assert abs(default_area - manifest_area) <= _rounding(manifest_area) + 1e-9 * manifest_area
    assert abs(default_volume - manifest_volume) <= _rounding(manifest_volume) + 1e-9 * abs(manifest_volume)

    # the model against the file's shape as B-splines (OCCT's NurbsConvert, which read_model applies to
    # the analytic faces), integrated alike: within 1e-6, and the gaps the file leaves open
    area, volume = models.shape_figures(_nurbs(shape))
    open_area, open_volume = _undefined(imported)
    record_property("area_rel", built.area / area - 1)
    record_property("volume_rel", built.volume / volume - 1 if volume else 0.0)
    assert abs(built.area - area) <= 1e-6 * area + open_area, (built.area, area, open_area)
    assert abs(built.volume - volume) <= 1e-6 * abs(volume) + open_volume, (built.volume, volume, open_volume)
    if open_area == 0.0:  # a file whose loops close: the faces are the file's
        assert built.area == pytest.approx(area, rel=1e-6)
        assert built.volume == pytest.approx(volume, rel=1e-6, abs=1e-9)
    # ... and against the file's own (analytic) faces, allowing what NurbsConvert itself changes (its
    # pcurves on tori are approximations: 4.8e-6 of Zylkopf's volume)
    own_area, own_volume = models.shape_figures(shape)
    assert abs(built.area - own_area) <= 1e-6 * own_area + open_area + abs(area - own_area)
    assert abs(built.volume - own_volume) <= 1e-6 * abs(own_volume) + open_volume + abs(volume - own_volume)

    # the MANIFEST's figures, allowing their default integration's own error on this file
    assert abs(built.area - manifest_area) <= (
        1e-6 * manifest_area + _rounding(manifest_area) + abs(area - default_area) + open_area
    )
    assert abs(built.volume - manifest_volume) <= (
        1e-6 * abs(manifest_volume) + _rounding(manifest_volume) + abs(volume - default_volume) + open_volume
    )
    record_property("manifest_area_rel", built.area / manifest_area - 1)


def test_files_with_load_failures_are_read_with_their_messages() -> None:
    """OCCT records load failures on these (a unit, the Global Section) and transfers every face: read_model
    keeps the messages as warnings, and the face readers (exchange.read_step / read_iges) read every face
    too, as many as the file's counts in the MANIFEST and the model's faces."""
    _require_corpus()
    manifest = _manifest()
    for name, needle in [("U_Joint_2.stp", "si_unit"), ("model1.igs", "Global Section")]:
        imported, _ = _imported(name)
        fails = [w for w in imported.warnings if w.startswith("OCCT load fail")]
        assert fails and any(needle in w for w in fails), imported.warnings[:5]
        faces = (occt.read_step if name.endswith(".stp") else occt.read_iges)((REALWORLD / name).read_bytes())
        assert len(faces) == int(manifest[name]["faces"]) == len(imported.model.faces())


def test_a_syntax_failure_is_still_refused() -> None:
    """A record OCCT cannot parse is read with uninitialised values: both readers refuse the file, naming it."""
    _require_corpus()
    data = (REALWORLD / "io1-ug-214.stp").read_bytes()
    head, _, tail = data.partition(b"CARTESIAN_POINT(")
    broken = head + b"CARTESIAN_POINT(#?!" + tail
    for read in (occt.read_step, lambda d: occt.read_model(d, "step")):
        with pytest.raises(InvalidInput, match="damaged"):
            read(broken)


def test_assemblies_keep_their_names_and_placements() -> None:
    _require_corpus()
    as1, _ = _imported("as1-tu-203.stp")
    assert as1.model.name == "as1"
    names = [b.name for b in as1.model.bodies]
    assert names.count("nut") == 8 and names.count("bolt") == 6 and names.count("l-bracket") == 2
    assert {"plate", "rod"} <= set(names)
    assert sum(b.placement is not None for b in as1.model.bodies) >= 16
    nuts = [b for b in as1.model.bodies if b.name == "nut"]
    assert all(b.faces[0] is nuts[0].faces[0] for b in nuts), "the nut's instances share their faces"
    assert len({tuple(np.round(b.placement[:3, 3], 6)) for b in nuts}) == 8

    dm1, _ = _imported("dm1-id-214.stp")
    assert dm1.model.name == "dm1"
    assert sorted(b.name for b in dm1.model.bodies) == sorted(
        ["l-bracket", "bolt", "bolt", "bolt", "nut", "nut", "nut"]
    )

    cars, _ = _imported("twoCars.igs")
    assert len(cars.model.bodies) == 12 and all(b.kind == "solid" for b in cars.model.bodies)
    shared = {id(b.faces[0]) for b in cars.model.bodies}
    assert len(shared) == 3, "12 solids of 3 parts placed 12 times"


@pytest.mark.slow
def test_the_fusee_round_trips_through_step() -> None:
    """The 249-face B-spline part: STEP out and in again keeps every count, and the figures within what
    its tolerances allow: sewing at the file's 0.2 mm re-approximates pcurves (3.8e-7 of the area on one
    sewing) and the re-read loops have gaps again (up to 0.02 mm). Exact models round-trip to the last
    digit (test_models_occt)."""
    _require_corpus()
    imported, _ = _imported("917_fusee.stp")
    built = occt.model_shape(imported.model)
    again = occt.read_model(occt.write_model(built, "step"), "step")
    assert again.failed_faces == []
    assert _counts(again.model) == _counts(imported.model)
    rebuilt = occt.model_shape(again.model)
    assert all(b.valid and b.free_edges == 0 for b in rebuilt.bodies)
    # what the two files leave undefined through their loops' gaps bounds the drift (measured: 4.4e-6 of
    # the area, 2.2e-4 of the volume, against bounds of 2.3e-4 and 6.1e-3)
    open_area, open_volume = (a + b for a, b in zip(_undefined(imported), _undefined(again), strict=True))
    assert abs(rebuilt.area - built.area) <= 1e-6 * built.area + open_area
    assert abs(rebuilt.volume - built.volume) <= 1e-6 * built.volume + open_volume

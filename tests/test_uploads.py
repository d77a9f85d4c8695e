"""Malformed STEP / IGES uploads: every answer is 200 or 422 naming the file, never 5xx or a hang, and the
service keeps serving. The valid files are the service's own exports."""

from __future__ import annotations

import random
import re
from collections.abc import Iterator
from typing import Any

import numpy as np
import pytest
from fastapi.testclient import TestClient

from surfbridge.converters import example
from surfbridge.service.app import create_app
from surfbridge.service.settings import Settings
from surfbridge.service.uploads import UploadLimits, check_iges, check_step

SETTINGS = Settings(workers=1, job_timeout=20.0)
TRUNCATIONS = 24


@pytest.fixture(scope="module")
def client() -> Iterator[TestClient]:
    # a hang cannot outlive the pool's job deadline (20 s here): it would answer 504 and fail the test
    with TestClient(create_app(SETTINGS)) as c:
        yield c


@pytest.fixture(scope="module")
def files(client: TestClient) -> dict[str, bytes]:
    wave = {"surface": example("nurbs_wave"), "crosscheck": False}
    out = {fmt: client.post(f"/v1/export/{fmt}", json=wave).content for fmt in ("step", "iges")}
    sphere = {"surface": example("sphere_octants"), "crosscheck": False}
    out["sphere_step"] = client.post("/v1/export/step", json=sphere).content
    return out


def _post(c: TestClient, data: bytes, multipart: bool = False) -> Any:
    if multipart:
        return c.post("/v1/import", files={"file": ("upload.bin", data, "application/octet-stream")})
    return c.post("/v1/import", content=data, headers={"content-type": "application/octet-stream"})


def _assert_answered(r: Any, what: str) -> dict:  # type: ignore[type-arg]
    assert r.status_code in (200, 422), (what, r.status_code, r.text[:300])
    body = r.json()
    if r.status_code == 422:
        assert r.headers["content-type"].startswith("application/problem+json")
        assert body["field"].split(".")[0] == "file" and body["code"], (what, body)
    return body


def _head(step: bytes) -> bytes:
    return step[: step.index(b"DATA;") + 5] + b"\n"


def _tail() -> bytes:
    return b"\nENDSEC;\nEND-ISO-10303-21;\n"


def test_the_valid_exports_import(client: TestClient, files: dict[str, bytes]) -> None:
    for key in ("step", "iges"):
        body = _assert_answered(_post(client, files[key]), key)
        assert body["format"] == key[:4] and len(body["patches"]) == 1
        assert np.allclose(body["patches"][0]["poles"], example("nurbs_wave")["poles"], atol=1e-12)


@pytest.mark.parametrize("fmt", ["step", "iges"])
def test_truncated_at_many_points(client: TestClient, files: dict[str, bytes], fmt: str) -> None:
    data = files[fmt]
    cuts = sorted({int(x) for x in np.linspace(1, len(data) - 1, TRUNCATIONS)} | {len(data) - 2, len(data) - 30})
    pool = client.app.state.pool  # type: ignore[attr-defined]
    for cut in cuts:
        body = _assert_answered(_post(client, data[:cut]), f"{fmt}[:{cut}]")
        if data[cut:].strip():  # (a cut in the trailing line break leaves the file whole)
            assert body.get("status") == 422, (fmt, cut)
    assert pool.stats["crashes"] == 0 and pool.stats["timeouts"] == 0


def test_random_bytes_and_binary_garbage_behind_a_header(client: TestClient, files: dict[str, bytes]) -> None:
    rnd = random.Random(20261213)
    head = _head(files["step"])
    cases = [bytes(rnd.getrandbits(8) for _ in range(n)) for n in (1, 80, 4096, 100_000)]
    cases += [head + bytes(rnd.getrandbits(8) for _ in range(20_000)) + _tail() for _ in range(3)]
    cases += [head + bytes(rnd.getrandbits(8) for _ in range(5_000))]
    iges_line = b" " * 72 + b"S      1\n"
    cases += [iges_line + bytes(rnd.getrandbits(8) for _ in range(3_000)), b"ISO-10303-21;", b"\x00" * 1000]
    for i, data in enumerate(cases):
        body = _assert_answered(_post(client, data, multipart=i % 2 == 1), f"garbage {i}")
        assert body["status"] == 422


def test_deep_nesting_and_huge_entity_counts_are_refused_fast(client: TestClient, files: dict[str, bytes]) -> None:
    head = _head(files["step"])
    deep = head + b"#1=A(" + b"(" * 100_000 + b")" * 100_000 + b");" + _tail()
    body = _assert_answered(_post(client, deep), "deep")
    assert body["code"] == "step_too_complex" and "100001" in body["detail"]
    many = head + b"".join(b"#%d=CARTESIAN_POINT('',(0.,0.,0.));\n" % i for i in range(1, 300_001)) + _tail()
    assert len(many) < SETTINGS.max_body_bytes
    body = _assert_answered(_post(client, many), "many")
    assert body["code"] == "step_too_complex"
    unbalanced = head + b"#1=CARTESIAN_POINT('',(0.,0.,0.);" + _tail()
    assert _assert_answered(_post(client, unbalanced), "unbalanced")["code"] == "malformed_step"


def test_nonfinite_and_absurd_numbers_and_empty_models(client: TestClient, files: dict[str, bytes]) -> None:
    step = files["step"]
    reals = re.compile(rb"-?\d\.\d{16}E[+-]\d{2}")
    for token in (b"NAN", b"INF", b"-INF", b"nan", b"1.#QNAN"):
        data = reals.sub(token, step, count=4)
        assert _assert_answered(_post(client, data), token.decode())["status"] == 422
    huge = re.sub(
        rb"CARTESIAN_POINT\('[^']*',\(([^)]*)\)",
        lambda m: m.group(0).replace(m.group(1), b"1.0000000000000000E+300,0.,0."),
        step,
    )
    body = _assert_answered(_post(client, huge), "1e300")
    # every face breaks the coordinate rule: no face can be represented, and the answer says which rule
    assert body["code"] == "bad_file" and body["field"] == "file"
    assert "no face of the STEP file could be represented" in body["detail"] and "1e+09" in body["detail"]
    empty = _head(step) + b"#1=CARTESIAN_POINT('',(0.,0.,0.));" + _tail()
    assert _assert_answered(_post(client, empty), "no faces")["code"] == "bad_file"
    zero = _head(step) + _tail()
    assert _assert_answered(_post(client, zero), "no entities")["code"] == "malformed_step"


def test_a_non_bspline_face_is_converted(client: TestClient, files: dict[str, bytes]) -> None:
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeSphere

    from surfbridge.converters import occt

    data = occt.write_step(BRepPrimAPI_MakeSphere(2.0).Shape())
    body = _assert_answered(_post(client, data), "sphere")
    assert body["faces"][0]["converted"] is True and body["faces"][0]["source_type"] == "Geom_SphericalSurface"
    poles = np.array(body["patches"][0]["poles"])
    assert np.abs(poles).max() <= 2.0 * 2.0  # a sphere's NURBS net stays within a box of twice its radius


def test_the_service_still_serves_after_the_campaign(client: TestClient, files: dict[str, bytes]) -> None:
    pool = client.app.state.pool  # type: ignore[attr-defined]
    assert pool.stats["crashes"] == 0 and pool.stats["timeouts"] == 0
    body = _assert_answered(_post(client, files["sphere_step"]), "sphere")
    assert len(body["patches"]) >= 1
    assert client.get("/healthz").json() == {"status": "ok"}


def test_layout_checks_directly() -> None:
    limits = UploadLimits(max_step_entities=3, max_step_depth=4, max_iges_entities=1)
    ok = (
        b"ISO-10303-21;\nHEADER;\nFILE_NAME('a(((((');\nENDSEC;\nDATA;\n#1=A((1.));\n#2=B(/* (((((( */2.);\n"
        b"ENDSEC;\nEND-ISO-10303-21;\n"
    )
    check_step(ok, limits)  # parentheses inside strings and comments do not count
    from surfbridge.converters import InvalidInput

    with pytest.raises(InvalidInput, match="nested 5 deep") as err:
        check_step(ok.replace(b"#1=A((1.))", b"#1=A(((((1.)))))"), limits)
    assert err.value.field == ("file",)
    with pytest.raises(InvalidInput, match="more than 3 entity"):
        check_step(ok.replace(b"ENDSEC;\nEND", b"#3=C();\n#4=D();\nENDSEC;\nEND"), limits)
    with pytest.raises(InvalidInput, match="IGES records must be 80 columns"):
        check_iges(b"short\n", limits)


LATTICE = '{"origin": [0, 0, 0], "axes": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "degrees": [1, 1, 1]}'
#: malformed meshes for POST /v1/ffd/mesh -> the expected code (all name ``file``); the last two were
#: answered 200 with garbage before (found by fuzzing the upload).
MESHES: dict[str, tuple[str, bytes, str]] = {
    "obj face index out of range": ("a.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 999\n", "bad_file"),
    "obj NaN vertex": ("a.obj", b"v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "not_finite"),
    "stl lying triangle count": ("a.stl", b"\x00" * 80 + (2**31).to_bytes(4, "little") + b"\x00" * 50, "bad_file"),
    "ply lying vertex count": (
        "a.ply",
        b"ply\nformat binary_little_endian 1.0\nelement vertex 1000000000\nproperty float x\nproperty float y\n"
        b"property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n" + b"\x00" * 100,
        "bad_file",
    ),
    "obj coordinates 1e308": ("a.obj", b"v 1e308 0 0\nv 1e308 1e308 0\nv 0 1 0\nf 1 2 3\n", "coordinate_too_large"),
    "ply face index out of range": (
        "a.ply",
        b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
        b"element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n",
        "bad_file",
    ),
}


@pytest.mark.parametrize("name", sorted(MESHES))
def test_malformed_meshes_for_ffd_are_refused(client: TestClient, name: str) -> None:
    filename, data, code = MESHES[name]
    r = client.post("/v1/ffd/mesh", files={"file": (filename, data)}, data={"lattice": LATTICE})
    assert r.status_code == 422, (name, r.status_code, r.text[:200])
    assert (r.json()["code"], r.json()["field"]) == (code, "file"), name


def test_comments_with_apostrophes_and_strings_with_comment_marks(client: TestClient, files: dict[str, bytes]) -> None:
    """Strings and comments are recognised in one pass: an apostrophe in a comment starts no string and ``/*``
    in a string starts no comment, so a valid file stays valid (and imports as the same patch)."""
    step = files["step"]
    marked = step.replace(b"HEADER;", b"HEADER;\n/* it's a comment with an apostrophe */\n", 1)
    marked = marked.replace(b"FILE_NAME('", b"FILE_NAME('/* not a comment */ ", 1)
    assert marked != step
    check_step(marked, UploadLimits())
    a, b = _post(client, step), _post(client, marked)
    assert a.status_code == b.status_code == 200, b.text
    assert a.json()["patches"] == b.json()["patches"]

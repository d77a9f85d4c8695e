"""The web viewer at ``/``: its static assets (no network), and end to end in Debian's chromium via Playwright.

The browser tests skip when ``/usr/bin/chromium`` or the ``playwright`` package is missing, except under CI
(``CI=true``), where they fail. Screenshots of the main states go to a temporary directory, or to
``$SURFBRIDGE_SCREENSHOTS`` when set (``SURFBRIDGE_SCREENSHOTS=docs/screenshots`` refreshes the README's images).
"""

from __future__ import annotations

import hashlib
import io
import json
import os
import re
import shutil
import struct
import tempfile
import threading
import time
import urllib.error
import urllib.request
from collections.abc import Iterator
from dataclasses import dataclass
from html.parser import HTMLParser
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from surfbridge import build
from surfbridge.converters import example, occt
from surfbridge.service.app import create_app
from surfbridge.service.settings import Settings
from surfbridge.service.viewer import STATIC

from .conftest import free_port

CHROMIUM = "/usr/bin/chromium"
CHROMIUM_ARGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-quic",
    "--no-first-run",
    "--disable-component-update",
    "--disable-sync",
]
#: the view's clear colour (web/src/scene.js BACKGROUND), the control net's and the patch boundaries' colours.
BACKGROUND = (0x20, 0x24, 0x2C)
NET = (0xFF, 0x8A, 0x3D)
BOUNDARY = (0xE8, 0x41, 0x4F)
#: XML namespaces are identifiers, not addresses the page fetches.
NAMESPACES = ("http://www.w3.org/",)
#: the developer corpus of real files (as tests/test_realworld.py finds it), and the small one the viewer shows:
#: one solid of 17 faces, 5 of them with holes, one face coloured red.
REALWORLD = Path(os.environ.get("SURFBRIDGE_REALWORLD") or Path(__file__).resolve().parents[2] / "shared" / "realworld")
REAL_FILE = "io1-ug-214.stp"
#: a model face's GLB node name and API field path.
FACE_FIELD = re.compile(r"^model\.bodies\.(\d+)\.faces\.(\d+)$")
#: the colour of a body without one of its own, and of faces within their tolerance (web/src/model.js).
SURFACE_HEX = "#b8c4d6"
MODEL_SAMPLES = 9


# ---------------------------------------------------------------- a live server on a loopback port


@pytest.fixture(scope="module")
def server() -> Iterator[str]:
    import uvicorn

    port = free_port()
    config = uvicorn.Config(create_app(Settings(workers=0)), host="127.0.0.1", port=port, log_level="warning")
    srv = uvicorn.Server(config)
    thread = threading.Thread(target=srv.run, daemon=True)
    thread.start()
    deadline = time.monotonic() + 30
    while not srv.started:
        if not thread.is_alive() or time.monotonic() > deadline:
            pytest.fail("the service did not start")
        time.sleep(0.05)
    base = f"http://127.0.0.1:{port}"
    # the first geometry request imports the kernel in this process: do it before any page races for it
    warm = {"surface": example("twist_net"), "mesh": {"linear_deflection": 0.05}, "crosscheck": True}
    assert _post(base + "/v1/export/glb", warm)[0] == 200
    yield base
    srv.should_exit = True
    thread.join(10)


def _get(url: str) -> tuple[int, str, bytes]:
    with urllib.request.urlopen(url, timeout=30) as resp:
        return resp.status, resp.headers.get("content-type", ""), resp.read()


def _headers(url: str) -> dict[str, str]:
    with urllib.request.urlopen(url, timeout=30) as resp:
        return {k.lower(): v for k, v in resp.headers.items()}


def _post(url: str, body: dict[str, Any]) -> tuple[int, dict[str, str], bytes]:
    req = urllib.request.Request(
        url, data=json.dumps(body).encode(), headers={"Content-Type": "application/json"}, method="POST"
    )
    try:
        with urllib.request.urlopen(req, timeout=60) as resp:
            return resp.status, {k.lower(): v for k, v in resp.headers.items()}, resp.read()
    except urllib.error.HTTPError as exc:
        return exc.code, {k.lower(): v for k, v in exc.headers.items()}, exc.read()


# ---------------------------------------------------------------- the page and its assets (no browser)


class _Refs(HTMLParser):
    """Every src / href of the page."""

    def __init__(self) -> None:
        super().__init__()
        self.refs: list[str] = []

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        self.refs += [v for k, v in attrs if k in ("src", "href") and v]


def _outside_urls(text: str) -> list[str]:
    return [u for u in re.findall(r"https?://[^\s\"'`)<>]+", text) if not u.startswith(NAMESPACES)]


def test_page_is_built_and_every_asset_is_served_without_outside_urls(server: str) -> None:
    status, ctype, body = _get(server + "/")
    assert status == 200 and ctype.startswith("text/html")
    html = body.decode()
    assert html == (STATIC / "index.html").read_text()
    assert _headers(server + "/")["cache-control"] == "no-cache"
    parser = _Refs()
    parser.feed(html)
    assets = [r for r in parser.refs if not r.startswith("data:")]
    assert {r.split("?")[0] for r in assets} >= {"assets/app.js", "assets/app.css"}, assets
    assert _outside_urls(html) == []
    for ref in assets:
        assert not ref.startswith(("http:", "https:", "//")), ref
        status, _, data = _get(f"{server}/{ref}")
        assert status == 200 and len(data) > 1000, ref
        assert _outside_urls(data.decode()) == [], ref
    # the bundle carries three.js (vendored at build time, not fetched)
    assert b"WebGLRenderer" in _get(server + "/assets/app.js")[2] or b"WebGL" in _get(server + "/assets/app.js")[2]
    # every file the build wrote is served, and none has an outside address (but the licences' own texts, which
    # cite theirs: a page never loads them)
    for path in (STATIC / "assets").rglob("*"):
        if path.is_file():
            if path.name != "LICENSES.txt":
                assert _outside_urls(path.read_text(errors="replace")) == [], path
            assert _get(f"{server}/assets/{path.relative_to(STATIC / 'assets').as_posix()}")[0] == 200


def test_the_committed_page_is_the_build_of_web_src() -> None:
    """service/static is web/src built (npm --prefix web run build): same HTML and CSS, content digests current."""
    web = Path(__file__).resolve().parent.parent / "web" / "src"
    built = (STATIC / "index.html").read_text()
    for name in ("app.js", "app.css"):
        digest = hashlib.sha256((STATIC / "assets" / name).read_bytes()).hexdigest()[:12]
        assert f'assets/{name}?v={digest}"' in built, f"{name}: rebuild the page (npm --prefix web run build)"
    assert re.sub(r"\?v=[0-9a-f]{12}", "", built) == (web / "index.html").read_text()
    assert (STATIC / "assets" / "app.css").read_text() == (web / "style.css").read_text()


def test_the_page_is_not_part_of_the_api_schema(server: str) -> None:
    schema = json.loads(_get(server + "/openapi.json")[2])
    assert "/" not in schema["paths"]
    assert not [p for p in schema["paths"] if p.startswith(("/assets", "/docs", "/redoc"))]


# ---------------------------------------------------------------- the browser


def _browser_missing() -> str | None:
    if not Path(CHROMIUM).is_file():
        return f"{CHROMIUM} is not installed (.ci/viewer-deps.sh installs Debian's chromium)"
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        return "the playwright package is not installed (pip install -e '.[test]')"
    return None


@dataclass(frozen=True)
class Session:
    """The browser tab on the viewer, and what it asked the network for and threw."""

    page: Any
    requests: list[str]
    errors: list[str]


@pytest.fixture(scope="module")
def browser(server: str) -> Iterator[Session]:
    missing = _browser_missing()
    if missing:
        if os.environ.get("CI") == "true":
            pytest.fail(f"CI needs the browser tests: {missing}")
        pytest.skip(missing)
    from playwright.sync_api import sync_playwright

    profile = tempfile.mkdtemp(prefix="surfbridge-chromium-")
    with sync_playwright() as pw:
        context = pw.chromium.launch_persistent_context(
            profile,
            executable_path=CHROMIUM,
            args=CHROMIUM_ARGS,
            headless=True,
            viewport={"width": 1400, "height": 860},
            accept_downloads=True,
        )
        page = context.new_page()
        session = Session(page, [], [])
        page.on("request", lambda r: session.requests.append(r.url))
        page.on("pageerror", lambda e: session.errors.append(str(e)))
        page.on("console", lambda m: session.errors.append(m.text) if m.type == "error" else None)
        page.goto(server + "/")
        try:
            page.wait_for_function("Number(document.body.dataset.generation) >= 1", timeout=120_000)
        except Exception:
            context.close()
            pytest.fail(f"the page did not load: {session.errors} {session.requests}")
        try:
            yield session
        finally:
            context.close()
    shutil.rmtree(profile, ignore_errors=True)


@pytest.fixture(scope="module")
def shots() -> Iterator[Path]:
    target = os.environ.get("SURFBRIDGE_SCREENSHOTS")
    if target:
        path = Path(target)
        path.mkdir(parents=True, exist_ok=True)
        yield path
        return
    tmp = Path(tempfile.mkdtemp(prefix="surfbridge-shots-"))
    yield tmp
    shutil.rmtree(tmp, ignore_errors=True)


def _generation(page: Any) -> int:
    return int(page.evaluate("Number(document.body.dataset.generation || 0)"))


def _after(page: Any, before: int) -> None:
    """Wait until the page has finished the next load (its generation counter moved on)."""
    page.wait_for_function(f"Number(document.body.dataset.generation) > {before}", timeout=60_000)


def _choose(page: Any, name: str) -> None:
    before = _generation(page)
    page.select_option("#example", name)
    _after(page, before)
    assert page.get_attribute("body", "data-state") == "ready", page.inner_text("#errors")


def _pixels(png: bytes) -> np.ndarray:
    """A screenshot as (h, w, 3) uint8 RGB."""
    from PIL import Image

    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB"))


def _near(px: np.ndarray, colour: tuple[int, int, int], tol: int) -> np.ndarray:
    """Mask of the pixels within ``tol`` of ``colour`` in every channel."""
    return np.all(np.abs(px.astype(np.int32) - np.array(colour)) <= tol, axis=-1)


def _value_at(obj: Any, field: str, root: str = "surface") -> Any:
    """The value of a surface (or model) object at the API's dotted field path ("surface.u_knots.2")."""
    parts = field.split(".")
    assert parts[0] == root, field
    for part in parts[1:]:
        obj = obj[int(part)] if isinstance(obj, list) else obj[part]
    return obj


def test_hemisphere_is_shaded_with_its_net_and_an_exact_deviation_legend(
    browser: Session, server: str, shots: Path
) -> None:
    page = browser.page
    _choose(page, "hemisphere_bezier")
    px = _pixels(page.locator("#view canvas").screenshot())
    h, w, _ = px.shape
    # the shell covers the middle of the view; the corners show the background
    centre = px[int(0.4 * h) : int(0.6 * h), int(0.4 * w) : int(0.6 * w)]
    assert _near(centre, BACKGROUND, 8).mean() < 0.02
    assert _near(px[: h // 12, : w // 12], BACKGROUND, 8).mean() > 0.5
    net_pixels = int(_near(px, NET, 40).sum())
    assert net_pixels > 100  # the 16 poles and their polygon
    # the legend is the cross-check's deviation map, the figures its report
    status, _, body = _post(
        server + "/v1/crosscheck", {"surface": example("hemisphere_bezier"), "deviation_map": True, "operations": False}
    )
    report = json.loads(body)
    assert status == 200 and report["passed"]
    legend_max = float(page.inner_text("#legend-max"))
    assert legend_max <= 1e-12
    assert legend_max == pytest.approx(max(report["deviation_map"]["deviation"]), rel=5e-3)
    shown = float(page.inner_text("[data-figure='max point deviation']"))
    assert shown == pytest.approx(report["max_point_deviation"], rel=5e-3)
    assert page.inner_text("[data-figure='passed']") == "yes"
    assert int(page.inner_text("[data-figure='samples']")) == report["samples"]
    page.screenshot(path=str(shots / "viewer-hemisphere.png"))
    page.click("#fit-all")  # framed with its whole control net: the net's pixels can only grow
    assert _near(_pixels(page.locator("#view canvas").screenshot()), NET, 40).sum() > net_pixels
    page.screenshot(path=str(shots / "viewer-control-net.png"))
    page.click("#fit-surface")
    # the net is what drew those pixels: hidden, they go
    page.uncheck("#show-net")
    page.uncheck("#show-iso")
    px_off = _pixels(page.locator("#view canvas").screenshot())
    assert _near(px_off, NET, 40).sum() < net_pixels / 20
    page.check("#show-net")
    page.check("#show-iso")
    assert browser.errors == []


def test_an_approximate_conversion_is_coloured_by_its_measured_deviation(
    browser: Session, server: str, shots: Path
) -> None:
    page = browser.page
    _choose(page, "curved_knot_tv_9_2")  # fitted, not exact: deviations of order 1e-9
    request = {"surface": example("curved_knot_tv_9_2"), "deviation_map": True, "operations": False}
    status, _, body = _post(server + "/v1/crosscheck", request)
    report = json.loads(body)
    assert status == 200 and not report["exact"]
    deviation = report["deviation_map"]["deviation"]
    assert float(page.inner_text("#legend-max")) == pytest.approx(max(deviation), rel=5e-3)
    assert float(page.inner_text("#legend-min")) == pytest.approx(min(deviation), rel=5e-3, abs=1e-300)
    assert page.inner_text("[data-figure='conversion']").startswith("approximate")
    page.uncheck("#show-net")
    page.uncheck("#show-iso")
    coloured = _pixels(page.locator("#view canvas").screenshot())
    page.screenshot(path=str(shots / "viewer-deviation.png"))
    page.check("#map-plain")
    plain = _pixels(page.locator("#view canvas").screenshot())
    page.check("#show-deviation")
    page.check("#show-net")
    page.check("#show-iso")
    # the colour map is what changes the surface's pixels: viridis hues where the plain shading is grey-blue
    surface = ~_near(plain, BACKGROUND, 8)
    assert surface.mean() > 0.1
    changed = np.abs(coloured.astype(np.int32) - plain.astype(np.int32)).max(axis=-1) > 24
    assert changed[surface].mean() > 0.5


def test_step_download_reads_back_in_occt_as_the_same_surface(browser: Session, tmp_path: Path) -> None:
    page = browser.page
    _choose(page, "hemisphere_bezier")
    with page.expect_download(timeout=60_000) as info:
        page.click("#dl-step")
    download = info.value
    assert download.suggested_filename.endswith((".step", ".stp"))
    path = tmp_path / download.suggested_filename
    download.save_as(str(path))
    faces = occt.read_step(path.read_bytes())
    assert len(faces) == 1
    native = build(example("hemisphere_bezier"))
    g = np.linspace(0.0, 1.0, 9)
    ref = native.evaluate_grid(g, g)["points"]
    got = faces[0].surface.evaluate_grid(g, g)["points"]
    assert np.abs(got - ref).max() <= 1e-12 * native.size()
    # the file goes back in through the page's STEP upload: a model of one face, and that face alone is the
    # same surface, checked again
    before = _generation(page)
    page.set_input_files("#upload-cad", str(path))
    _after(page, before)
    assert page.get_attribute("body", "data-state") == "ready", page.inner_text("#errors")
    assert "bodies" in json.loads(page.input_value("#editor"))
    assert page.inner_text("#model-figures [data-figure='faces']") == "1"
    before = _generation(page)
    page.select_option("#face", "model.bodies.0.faces.0")
    _after(page, before)
    assert page.get_attribute("body", "data-state") == "ready", page.inner_text("#errors")
    assert json.loads(page.input_value("#editor"))["kind"] == "bspline"
    assert float(page.inner_text("#legend-max")) <= 1e-12


@pytest.mark.parametrize("fmt", ["iges", "stl", "glb"])
def test_other_downloads_hold_the_surface_shown(browser: Session, tmp_path: Path, fmt: str) -> None:
    import trimesh

    page = browser.page
    _choose(page, "hemisphere_bezier")
    with page.expect_download(timeout=60_000) as info:
        page.click(f"#dl-{fmt}")
    path = tmp_path / info.value.suggested_filename
    info.value.save_as(str(path))
    assert path.suffix in (f".{fmt}", ".igs")
    native = build(example("hemisphere_bezier"))
    if fmt == "iges":
        faces = occt.read_iges(path.read_bytes())
        g = np.linspace(0.0, 1.0, 9)
        got = faces[0].surface.evaluate_grid(g, g)["points"]
        assert np.abs(got - native.evaluate_grid(g, g)["points"]).max() <= 1e-12 * native.size()
        before = _generation(page)  # and back in through the page's IGES upload
        page.set_input_files("#upload-cad", str(path))
        _after(page, before)
        assert page.get_attribute("body", "data-state") == "ready", page.inner_text("#errors")
        assert "IGES" in page.inner_text("#example-description")
        return
    # the mesh file is the one shown: its triangle count, every vertex on the unit sphere (this hemisphere)
    mesh = trimesh.load_mesh(path)
    assert isinstance(mesh, trimesh.Trimesh)
    assert len(mesh.faces) == int(page.inner_text("#triangles"))
    radius = np.linalg.norm(mesh.vertices, axis=1)
    assert np.abs(radius - 1.0).max() < 1e-6


def test_a_deflection_the_api_refuses_is_shown_under_the_deflection_field(browser: Session, server: str) -> None:
    page = browser.page
    _choose(page, "hemisphere_bezier")
    triangles = page.inner_text("#triangles")
    status, _, body = _post(
        server + "/v1/export/glb",
        {"surface": example("hemisphere_bezier"), "mesh": {"linear_deflection": 1e-7, "relative": False}},
    )
    problem = json.loads(body)
    assert status == 422 and problem["field"] == "mesh.linear_deflection"
    before = _generation(page)
    page.fill("#deflection", "1e-7")
    page.press("#deflection", "Tab")
    _after(page, before)
    msg = page.locator("#deflection-error")
    assert msg.is_visible()
    assert msg.get_attribute("data-field") == problem["field"] and msg.get_attribute("data-code") == problem["code"]
    assert problem["detail"] in msg.inner_text()
    field, box = page.locator("#deflection").bounding_box(), msg.bounding_box()
    assert field is not None and box is not None and 0 <= box["y"] - (field["y"] + field["height"]) <= 30
    assert page.inner_text("#triangles") == triangles  # the mesh shown stays


def test_an_uploaded_request_json_is_shown_and_its_errors_found_in_it(browser: Session) -> None:
    page = browser.page
    good = {"surface": example("twist_net")}
    before = _generation(page)
    page.set_input_files(
        "#upload-json",
        files=[{"name": "twist.json", "mimeType": "application/json", "buffer": json.dumps(good).encode()}],
    )
    _after(page, before)
    assert page.get_attribute("body", "data-state") == "ready", page.inner_text("#errors")
    # a request body {"surface": ...} keeps its wrapping: the API's field paths are found as they are
    bad = {"surface": {**example("twist_net"), "weights": [[1, 1], [1]]}}
    before = _generation(page)
    page.set_input_files(
        "#upload-json", files=[{"name": "bad.json", "mimeType": "application/json", "buffer": json.dumps(bad).encode()}]
    )
    _after(page, before)
    field = page.get_attribute("#field-error", "data-field")
    assert field is not None and field.startswith("surface.weights")
    assert json.loads(page.inner_text("#editor-backdrop mark")) == _value_at(bad["surface"], field)


def test_changing_the_deflection_remeshes_with_the_api_triangle_count(browser: Session, server: str) -> None:
    page = browser.page
    _choose(page, "hemisphere_bezier")
    fine = int(page.inner_text("#triangles"))
    d0 = float(page.input_value("#deflection"))
    assert d0 == pytest.approx(1e-3 * build(example("hemisphere_bezier")).size(), rel=1e-3)  # the service default
    coarse_d = 10 * d0
    before = _generation(page)
    page.fill("#deflection", repr(coarse_d))
    page.press("#deflection", "Tab")
    _after(page, before)
    coarse = int(page.inner_text("#triangles"))
    status, headers, _ = _post(
        server + "/v1/export/glb",
        {"surface": example("hemisphere_bezier"), "mesh": {"linear_deflection": coarse_d, "relative": False}},
    )
    assert status == 200
    assert coarse == int(headers["x-surfbridge-triangles"]) and coarse < fine
    if "x-surfbridge-mesh-bound" in headers:
        assert page.inner_text("#bound-label") == "guaranteed bound"
        assert float(page.inner_text("#bound")) == pytest.approx(float(headers["x-surfbridge-mesh-bound"]), rel=5e-3)
    else:
        assert page.inner_text("#bound-label") == "requested deflection"
        assert float(page.inner_text("#bound")) == pytest.approx(
            float(headers["x-surfbridge-linear-deflection"]), rel=5e-3
        )


def test_multipatch_result_shows_patch_boundaries(browser: Session, server: str, shots: Path) -> None:
    page = browser.page
    _choose(page, "sphere_octants")
    status, _, body = _post(server + "/v1/convert", {"surface": example("sphere_octants")})
    assert status == 200 and len(json.loads(body)["patches"]) == 8
    assert int(page.inner_text("[data-figure='patches']")) == 8
    px = _pixels(page.locator("#view canvas").screenshot())
    edges = int(_near(px, BOUNDARY, 30).sum())
    assert edges > 200
    page.screenshot(path=str(shots / "viewer-multipatch.png"))
    page.uncheck("#show-boundaries")
    assert _near(_pixels(page.locator("#view canvas").screenshot()), BOUNDARY, 30).sum() < edges / 20
    page.check("#show-boundaries")
    # orbit (drag), pan (right-drag) and zoom (wheel) each move the picture
    box = page.locator("#view canvas").bounding_box()
    assert box is not None
    cx, cy = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    for button, wheel in (("left", 0), ("right", 0), (None, 400)):
        start = _pixels(page.locator("#view canvas").screenshot())
        page.mouse.move(cx, cy)
        if button:
            page.mouse.down(button=button)
            page.mouse.move(cx + 120, cy + 40, steps=5)
            page.mouse.up(button=button)
        else:
            page.mouse.wheel(0, wheel)
        # the input is delivered asynchronously: look again a few times before calling the picture unchanged
        for _ in range(20):
            moved = _pixels(page.locator("#view canvas").screenshot())
            changed = (np.abs(moved.astype(np.int32) - start.astype(np.int32)).max(axis=-1) > 24).mean()
            if changed > 0.02:
                break
        assert changed > 0.02, button
    page.click("#fit-surface")


@pytest.mark.parametrize(
    "name, change",
    [
        ("nurbs_wave", {"u_knots": [0, 0.6, 0.4, 1]}),  # knots not increasing
        ("hemisphere_bezier", {"poles": [[[0, 0, -1], [0, 0, -1]], [[-2, 0, -1]]]}),  # ragged poles
    ],
)
def test_a_bad_pasted_surface_shows_the_api_error_at_its_field(
    browser: Session, server: str, shots: Path, name: str, change: dict[str, Any]
) -> None:
    page = browser.page
    bad = {**example(name), **change}
    status, _, body = _post(server + "/v1/convert", {"surface": bad})
    problem = json.loads(body)
    assert status == 422 and problem["field"].startswith("surface")
    before = _generation(page)
    page.fill("#editor", json.dumps(bad, indent=1))
    page.click("#apply")
    _after(page, before)
    assert page.get_attribute("body", "data-state") == "error"
    bubble = page.locator("#field-error")
    assert bubble.is_visible()
    assert bubble.get_attribute("data-field") == problem["field"]
    assert bubble.get_attribute("data-code") == problem["code"]
    assert problem["detail"] in bubble.inner_text()
    assert page.locator(f"#errors li[data-field='{problem['field']}'][data-code='{problem['code']}']").count() == 1
    # the highlighted text is the offending value, and the message sits right under it
    mark = page.locator("#editor-backdrop mark")
    assert json.loads(mark.inner_text()) == _value_at(bad, problem["field"])
    first_line_bottom = page.evaluate("document.querySelector('#editor-backdrop mark').getClientRects()[0].bottom")
    b = bubble.bounding_box()
    assert b is not None and 0 <= b["y"] - first_line_bottom <= 40
    # nothing of the previous surface stays on screen, and no report is claimed for the bad input
    assert _near(_pixels(page.locator("#view canvas").screenshot()), BACKGROUND, 8).mean() > 0.99
    assert page.inner_text("#legend-max") == "–" and page.locator("#report-figures dd").count() == 0
    if name == "nurbs_wave":
        page.screenshot(path=str(shots / "viewer-error.png"))


# ---------------------------------------------------------------- models: bodies, faces, colours, picking


def _real_file() -> Path:
    path = REALWORLD / REAL_FILE
    if not path.is_file():
        message = f"the real-world corpus is missing: {path} (set SURFBRIDGE_REALWORLD)"
        if os.environ.get("CI") == "true":
            pytest.fail(message)
        pytest.skip(message)
    return path


def _import(server: str, data: bytes) -> dict[str, Any]:
    req = urllib.request.Request(
        server + "/v1/import", data=data, headers={"Content-Type": "application/octet-stream"}, method="POST"
    )
    with urllib.request.urlopen(req, timeout=120) as resp:
        out: dict[str, Any] = json.loads(resp.read())
    return out


def _glb_names(glb: bytes) -> list[str]:
    """The node and mesh names in a GLB's JSON chunk."""
    (length,) = struct.unpack("<I", glb[12:16])
    doc = json.loads(glb[20 : 20 + length])
    return [str(x.get("name", "")) for x in doc.get("nodes", []) + doc.get("meshes", [])]


def _hex(rgb: list[float]) -> str:
    """As the page writes it (JavaScript's Math.round: halves up)."""
    return "#" + "".join(f"{int(min(1.0, max(0.0, x)) * 255 + 0.5):02x}" for x in rgb)


def _faces(model: dict[str, Any]) -> list[tuple[int, int, dict[str, Any]]]:
    return [(b, f, face) for b, body in enumerate(model["bodies"]) for f, face in enumerate(body["faces"])]


def _show_file(page: Any, path: Path) -> None:
    before = _generation(page)
    page.set_input_files("#upload-cad", str(path))
    _after(page, before)
    assert page.get_attribute("body", "data-state") == "ready", page.inner_text("#errors")


def _show_text(page: Any, text: str) -> None:
    """Paste ``text`` into the editor (set at once: typing a long model key by key is slow) and press Show."""
    before = _generation(page)
    page.locator("#editor").evaluate("(el, t) => { el.value = t; el.dispatchEvent(new Event('input')); }", text)
    page.click("#apply")
    _after(page, before)


def _load_json(page: Any, name: str, value: Any) -> None:
    """Load a JSON file through the page's upload."""
    before = _generation(page)
    page.set_input_files(
        "#upload-json", files=[{"name": name, "mimeType": "application/json", "buffer": json.dumps(value).encode()}]
    )
    _after(page, before)


def _view_point(page: Any) -> tuple[float, float]:
    """A point of the page inside the shaded model (its 7x7 neighbourhood off the background), nearest the centre."""
    canvas = page.locator("#view canvas")
    px = _pixels(canvas.screenshot())
    solid = ~_near(px, BACKGROUND, 8)
    inner = solid.copy()
    for dy in range(-3, 4):
        for dx in range(-3, 4):
            inner &= np.roll(np.roll(solid, dy, axis=0), dx, axis=1)
    ys, xs = np.nonzero(inner)
    assert ys.size, "nothing shaded in the view"
    h, w = solid.shape
    k = int(np.argmin((ys - h / 2) ** 2 + (xs - w / 2) ** 2))
    box = canvas.bounding_box()
    assert box is not None
    return box["x"] + xs[k] * box["width"] / w, box["y"] + ys[k] * box["height"] / h


def _patch(page: Any, x: float, y: float, r: int = 3) -> np.ndarray:
    """The mean RGB of the view's pixels around page point (x, y)."""
    canvas = page.locator("#view canvas")
    box = canvas.bounding_box()
    assert box is not None
    px = _pixels(canvas.screenshot()).astype(np.float64)
    i = int(round((y - box["y"]) * px.shape[0] / box["height"]))
    j = int(round((x - box["x"]) * px.shape[1] / box["width"]))
    return np.asarray(px[i - r : i + r + 1, j - r : j + r + 1].reshape(-1, 3).mean(axis=0))


def _script_errors(session: Session) -> list[str]:
    """What the page threw or logged as an error, apart from the browser's note of an API answer 4xx (the page
    shows those: a refused model, a cross-check that does not take models yet)."""
    refused = "Failed to load resource: the server responded with a status of 4"
    return [e for e in session.errors if not e.startswith(refused)]


def _pick(page: Any, x: float, y: float) -> dict[str, str]:
    """Click the view at (x, y); the picked panel's figures by name."""
    page.mouse.click(x, y)
    page.wait_for_function("document.querySelector('#pick-figures dd') !== null", timeout=10_000)
    names = page.locator("#pick-figures dd")
    return {str(names.nth(k).get_attribute("data-figure")): names.nth(k).inner_text() for k in range(names.count())}


def test_an_uploaded_step_file_shows_every_body_and_face_of_its_model(
    browser: Session, server: str, shots: Path
) -> None:
    """A real file, through the service as it is: the faces the GLB separates, picking, and what is not there yet."""
    page = browser.page
    path = _real_file()
    out = _import(server, path.read_bytes())
    model = out["model"]
    faces = _faces(model)
    assert len(faces) == len(out["faces"]) == 17
    status, headers, glb = _post(server + "/v1/export/glb", {"model": model, "crosscheck": False})
    assert status == 200
    per_face = {n for n in _glb_names(glb) if FACE_FIELD.match(n)}
    cc_status, _, cc_body = _post(server + "/v1/crosscheck", {"model": model, "samples": MODEL_SAMPLES})
    cc = json.loads(cc_body)
    _show_file(page, path)
    assert "bodies" in json.loads(page.input_value("#editor"))  # the editor holds the model
    assert page.inner_text("#model-figures [data-figure='faces']") == str(len(faces))
    assert page.inner_text("#model-figures [data-figure='bodies']") == str(len(model["bodies"]))
    assert page.locator("#bodies li").count() == len(model["bodies"])
    assert page.get_attribute("#bodies li[data-body='0']", "data-colour") == _hex(
        model["bodies"][0].get("color") or [0xB8 / 255, 0xC4 / 255, 0xD6 / 255]
    )
    assert int(page.inner_text("#triangles")) == int(headers["x-surfbridge-triangles"])
    if "x-surfbridge-area" in headers:  # BRepMesh exports state OCCT's area; the native mesher's do not
        area = float(page.inner_text("#model-figures [data-figure='area (OCCT)']"))
        assert area == pytest.approx(float(headers["x-surfbridge-area"]), rel=6e-3)
    else:
        assert page.locator("#model-figures [data-figure='area (OCCT)']").count() == 0
    assert page.locator("#face option").count() == len(faces) + 1  # the whole model, then each face alone
    face_meshes = int(page.get_attribute("#view", "data-face-meshes") or -1)
    if per_face:  # the GLB holds one mesh node per face
        assert len(per_face) == len(faces) and face_meshes == len(faces)
    else:  # one mesh for the model: at least one per body, and the page says faces are not separable
        assert face_meshes == 0 and int(page.get_attribute("#view", "data-meshes") or 0) >= len(model["bodies"])
        assert "faces are not separable" in page.inner_text("#model-note")
    if cc_status == 200:
        assert page.inner_text("#report-figures [data-figure='faces checked']") == str(len(cc["faces"]))
        shown = float(page.inner_text("#report-figures [data-figure='max point deviation']"))
        assert shown == pytest.approx(cc["max_point_deviation"], rel=6e-3, abs=1e-300)
    else:  # the per-face cross-check is not there: the panel says why, with the API's code
        assert "v1/crosscheck answered HTTP" in page.inner_text("#model-note")
        assert cc["code"] in page.inner_text("#model-note")
    x, y = _view_point(page)
    plain = _patch(page, x, y)
    picked = _pick(page, x, y)
    # the pick glows: the pixels under the cursor brighten
    assert (_patch(page, x, y) - plain).sum() > 20
    if per_face:
        match = FACE_FIELD.match(picked["field"])
        assert match, picked
        b, f = int(match[1]), int(match[2])
        face = model["bodies"][b]["faces"][f]
        flat = [(fb, ff) for fb, ff, _ in faces].index((b, f))
        entry = next((e for e in cc.get("faces", []) if e["field"] == picked["field"]), None)
        assert picked["kind"] == (entry["kind"] if entry and entry.get("kind") else face["surface"]["kind"])
        assert picked["imported from"].startswith(out["faces"][flat]["source_type"])
        assert picked["holes"] == str(len(face.get("holes", [])))
        if entry:
            assert float(picked["area"]) == pytest.approx(entry["area"], rel=6e-3)
            assert float(picked["deviation"]) == pytest.approx(entry["max_point_deviation"], rel=6e-3, abs=1e-300)
        else:
            assert "area and deviation unavailable" in page.inner_text("#pick-note")
    else:
        assert picked["field"] == "model.bodies.0" and picked["body"] == (model["bodies"][0].get("name") or "body.0")
        assert "faces are not separable" in page.inner_text("#pick-note")
        assert picked["faces"] == str(len(model["bodies"][0]["faces"]))
    page.screenshot(path=str(shots / "viewer-model.png"))
    # a click on the background picks nothing and the glow goes
    box = page.locator("#view canvas").bounding_box()
    assert box is not None
    page.mouse.click(box["x"] + 6, box["y"] + box["height"] - 6)
    assert page.locator("#pick-empty").is_visible() and page.locator("#pick-figures dd").count() == 0
    assert np.abs(_patch(page, x, y) - plain).max() < 4
    # a coarser deflection remeshes the model: the triangle count the API states for it
    coarse = 5 * float(page.input_value("#deflection"))
    before = _generation(page)
    page.fill("#deflection", repr(coarse))
    page.press("#deflection", "Tab")
    _after(page, before)
    status, headers, _ = _post(
        server + "/v1/export/glb",
        {"model": model, "crosscheck": False, "mesh": {"linear_deflection": coarse, "relative": False}},
    )
    assert status == 200 and int(page.inner_text("#triangles")) == int(headers["x-surfbridge-triangles"])
    assert int(page.get_attribute("#view", "data-face-meshes") or -1) == face_meshes
    assert _script_errors(browser) == []


def test_a_pasted_model_shows_each_body_in_its_colour_and_its_errors_by_field(
    browser: Session, server: str, shots: Path, tmp_path: Path
) -> None:
    """Two solids made with build123d (a plate with a hole, a post), their colours set in the pasted JSON."""
    from build123d import Box, Compound, Cylinder, Pos, export_step

    page = browser.page
    plate = Box(40, 30, 8) - Cylinder(7, 8)
    post = Pos(45, 0, 0) * Cylinder(6, 24)
    step = tmp_path / "plate_post.step"
    export_step(Compound([plate, post]), str(step))
    model = _import(server, step.read_bytes())["model"]
    assert len(model["bodies"]) == 2
    holed = [(b, f) for b, f, face in _faces(model) if face.get("holes")]
    assert holed, "the plate's top and bottom faces carry the hole"
    red, blue = [0.85, 0.15, 0.1], [0.1, 0.3, 0.9]
    plate_b = next(b for b, body in enumerate(model["bodies"]) if any(hb == b for hb, _ in holed))
    post_b = 1 - plate_b
    model["bodies"][plate_b]["color"], model["bodies"][post_b]["color"] = red, blue
    for face in model["bodies"][plate_b]["faces"] + model["bodies"][post_b]["faces"]:
        face.pop("color", None)
    _load_json(page, "plate_post.json", model)  # a bare model, as a file
    assert page.get_attribute("body", "data-state") == "ready", page.inner_text("#errors")
    assert page.inner_text("#model-figures [data-figure='faces']") == str(len(_faces(model)))
    assert page.get_attribute(f"#bodies li[data-body='{plate_b}']", "data-colour") == _hex(red)
    assert page.get_attribute(f"#bodies li[data-body='{post_b}']", "data-colour") == _hex(blue)
    px = _pixels(page.locator("#view canvas").screenshot()).astype(np.int32)
    r, g, b = px[..., 0], px[..., 1], px[..., 2]
    reddish = int(((r > g + 60) & (r > b + 60)).sum())
    bluish = int(((b > r + 60) & (b > g + 30)).sum())
    assert reddish > 2000 and bluish > 1000, (reddish, bluish)
    page.screenshot(path=str(shots / "viewer-model-bodies.png"))
    # a body's checkbox hides its meshes: its colour leaves the picture, the other body's stays
    page.uncheck(f"#bodies input[data-body='{plate_b}']")
    px = _pixels(page.locator("#view canvas").screenshot()).astype(np.int32)
    r, g, b = px[..., 0], px[..., 1], px[..., 2]
    assert ((r > g + 60) & (r > b + 60)).sum() < reddish / 50
    assert ((b > r + 60) & (b > g + 30)).sum() >= bluish
    page.check(f"#bodies input[data-body='{plate_b}']")
    # the STEP download is the model shown: OCCT reads back every face
    with page.expect_download(timeout=60_000) as info:
        page.click("#dl-step")
    path = tmp_path / info.value.suggested_filename
    info.value.save_as(str(path))
    assert len(occt.read_step(path.read_bytes())) == len(_faces(model))
    # a hole whose loop no longer closes: the API's error at its field in the model JSON
    hb, hf = holed[0]
    broken = json.loads(json.dumps(model))
    curve = broken["bodies"][hb]["faces"][hf]["holes"][0]["curves"][0]
    curve["poles"][-1] = [curve["poles"][-1][0] + 0.37 * abs(curve["poles"][-1][0] or 1.0), curve["poles"][-1][1]]
    status, _, body = _post(server + "/v1/export/glb", {"model": broken, "crosscheck": False})
    problem = json.loads(body)
    assert status == 422 and problem["field"].startswith(f"model.bodies.{hb}.faces.{hf}"), problem
    _show_text(page, json.dumps({"model": broken}, indent=1))
    assert page.get_attribute("body", "data-state") == "error"
    bubble = page.locator("#field-error")
    assert bubble.is_visible() and bubble.get_attribute("data-field") == problem["field"]
    assert bubble.get_attribute("data-code") == problem["code"]
    assert json.loads(page.inner_text("#editor-backdrop mark")) == _value_at(broken, problem["field"], "model")
    assert _near(_pixels(page.locator("#view canvas").screenshot()), BACKGROUND, 8).mean() > 0.99
    assert _script_errors(browser) == []


def _per_face_glb(spec: dict[str, Any]) -> tuple[bytes, dict[str, float], int]:
    """The model's GLB in the layout announced for the service (a node per body named ``body.<b>``, a child mesh
    node per face named ``model.bodies.<b>.faces.<f>``, the face's colour as its material), each face's mesh area
    and the triangle count. Made here from OCCT's mesh of each face until the service writes it."""
    import trimesh

    from surfbridge.service import engine

    model = engine.build_model(spec)
    built = occt.model_shape(model, model.tolerance)
    scene = trimesh.Scene()
    areas: dict[str, float] = {}
    triangles = 0
    for b, body in enumerate(built.bodies):
        scene.graph.update(frame_from=scene.graph.base_frame, frame_to=f"body.{b}")
        for shape, f in zip(body.faces, body.face_of, strict=True):
            m = occt.mesh(shape, 1e-3 * model.size(), 0.5)
            tm = trimesh.Trimesh(np.asarray(m.vertices), np.asarray(m.faces), process=False)
            colour = spec["bodies"][b]["faces"][f].get("color") or spec["bodies"][b].get("color")
            if colour:
                material = trimesh.visual.material.PBRMaterial(baseColorFactor=[*colour, 1.0])
                tm.visual = trimesh.visual.TextureVisuals(material=material)
            field = f"model.bodies.{b}.faces.{f}"
            areas[field] = areas.get(field, 0.0) + float(tm.area)
            triangles += len(tm.faces)
            scene.add_geometry(tm, node_name=f"{field}", geom_name=field, parent_node_name=f"body.{b}")
    return scene.export(file_type="glb"), areas, triangles


def _contract_report(spec: dict[str, Any], areas: dict[str, float], failing: str | None = None) -> dict[str, Any]:
    """A /v1/crosscheck answer for a model in the announced contract: each face's deviation and tolerance from
    the library's per-face check (``crosscheck_model``), its area from its mesh; ``failing`` is made to exceed its
    tolerance a hundredfold."""
    from surfbridge.converters.crosscheck import crosscheck_model
    from surfbridge.service import engine

    model = engine.build_model(spec)
    report = crosscheck_model(model, occt, samples=MODEL_SAMPLES)
    faces = []
    for check in report.checks:
        field = f"model.{check.name}"
        m = FACE_FIELD.match(field)
        assert m, field
        b, f = int(m[1]), int(m[2])
        dev = check.max_deviation if field != failing else 100 * check.tolerance
        faces.append(
            {
                "field": field,
                "body": b,
                "face": f,
                "name": spec["bodies"][b]["faces"][f].get("name"),
                "kind": spec["bodies"][b]["faces"][f]["surface"]["kind"],
                "area": areas[field],
                "area_occt": areas[field],
                "max_point_deviation": dev,
                "tolerance": check.tolerance,
                "passed": dev <= check.tolerance,
                "samples": int(check.detail.split()[0]),
            }
        )
    total = sum(areas.values())
    return {
        "passed": all(f["passed"] for f in faces),
        "max_point_deviation": max(f["max_point_deviation"] for f in faces),
        "faces": faces,
        "bodies": [
            {
                "body": b,
                "name": body.get("name"),
                "kind": body["kind"],
                "free_edges": 0,
                "valid": True,
                "area": sum(f["area"] for f in faces if f["body"] == b),
                "area_occt": None,
                "volume": None,
                "volume_occt": None,
            }
            for b, body in enumerate(spec["bodies"])
        ],
        "area": {"native": total, "occt": total},
        "volume": {"native": None, "occt": None},
    }


def test_picking_a_face_shows_its_field_kind_area_and_deviation_against_its_tolerance(
    browser: Session, server: str, shots: Path
) -> None:
    """The per-face GLB layout and the model cross-check as announced (answered here by the page's network
    routes, from the real file's faces), so the per-face path is tested before the service writes them."""
    page = browser.page
    path = _real_file()
    spec = _import(server, path.read_bytes())["model"]
    glb, areas, triangles = _per_face_glb(spec)
    answer = {"report": _contract_report(spec, areas)}

    def glb_route(route: Any) -> None:
        if '"model"' in (route.request.post_data or ""):
            route.fulfill(
                status=200,
                body=glb,
                headers={"Content-Type": "model/gltf-binary", "X-Surfbridge-Triangles": str(triangles)},
            )
        else:
            route.continue_()

    def crosscheck_route(route: Any) -> None:
        if '"model"' in (route.request.post_data or ""):
            route.fulfill(status=200, body=json.dumps(answer["report"]), headers={"Content-Type": "application/json"})
        else:
            route.continue_()

    page.route("**/v1/export/glb", glb_route)
    page.route("**/v1/crosscheck", crosscheck_route)
    try:
        page.check("#colour-body")
        _show_file(page, path)
        faces = _faces(spec)
        assert int(page.get_attribute("#view", "data-face-meshes") or 0) == len(faces) == 17
        assert int(page.inner_text("#triangles")) == triangles
        assert "not separable" not in page.inner_text("#model-note")
        report = answer["report"]
        assert page.inner_text("#report-figures [data-figure='faces checked']") == str(len(faces))
        assert page.inner_text("#report-figures [data-figure='faces over tolerance']") == "0"
        assert float(page.inner_text("#report-figures [data-figure='area']")) == pytest.approx(
            report["area"]["native"], rel=6e-3
        )
        assert page.get_attribute("#legend", "data-over") == "0"
        assert page.inner_text("#legend-note").startswith(f"all {len(faces)} faces within their tolerance")
        x, y = _view_point(page)
        picked = _pick(page, x, y)
        field = picked["field"]
        entry = next(e for e in report["faces"] if e["field"] == field)
        m = FACE_FIELD.match(field)
        assert m
        face = spec["bodies"][int(m[1])]["faces"][int(m[2])]
        assert picked["kind"] == entry["kind"] == face["surface"]["kind"]
        assert picked["holes"] == str(len(face.get("holes", [])))
        assert float(picked["area"]) == pytest.approx(entry["area"], rel=6e-3)
        assert float(picked["deviation"]) == pytest.approx(entry["max_point_deviation"], rel=6e-3, abs=1e-300)
        assert float(picked["tolerance"]) == pytest.approx(entry["tolerance"], rel=6e-3)
        assert picked["within tolerance"] == "yes" and int(picked["samples"]) == entry["samples"]
        assert page.get_attribute("#pick-figures [data-figure='deviation']", "class") == "ok"
        # the face under the cursor is the one picked: the same field whatever point of it is clicked again
        assert _pick(page, x + 1, y)["field"] == field
        page.screenshot(path=str(shots / "viewer-model-picking.png"))
        box = page.locator("#view canvas").bounding_box()
        assert box is not None
        page.mouse.click(box["x"] + 6, box["y"] + box["height"] - 6)  # nothing picked: no glow
        page.check("#colour-deviation")
        calm = _patch(page, x, y)
        assert calm[1] > calm[0]  # the calm colour (sea green) of a face within its tolerance
        page.screenshot(path=str(shots / "viewer-model-deviation.png"))
        # the same face a hundred times over its tolerance: amber to red, and said so
        answer["report"] = _contract_report(spec, areas, failing=field)
        before = _generation(page)
        page.select_option("#face", "")
        _after(page, before)
        over = _patch(page, x, y)
        assert over[0] > over[1] + 30 and over[0] > calm[0] + 30, (calm, over)
        assert page.get_attribute("#legend", "data-over") == "1"
        assert page.inner_text("#legend-note").startswith(f"1 of {len(faces)} faces over their tolerance")
        assert page.inner_text("#report-figures [data-figure='passed']") == "NO"
        assert page.locator("#checks tbody tr").first.get_attribute("data-field") == field  # worst first
        picked = _pick(page, x, y)
        assert picked["field"] == field and picked["within tolerance"] == "NO"
        assert float(picked["deviation"]) == pytest.approx(100 * entry["tolerance"], rel=6e-3)
        assert page.get_attribute("#pick-figures [data-figure='deviation']", "class") == "bad"
        page.check("#colour-body")
    finally:
        page.unroute("**/v1/export/glb", glb_route)
        page.unroute("**/v1/crosscheck", crosscheck_route)
    assert _script_errors(browser) == []


def test_the_page_talks_only_to_the_public_api(browser: Session, server: str) -> None:
    requests = browser.requests
    assert any(u.startswith(server + "/v1/") for u in requests)
    for url in requests:
        if url.startswith(("blob:", "data:")):
            continue
        assert url == server + "/" or url.startswith((server + "/assets/", server + "/v1/")), url


# ---------------------------------------------------------------- /docs and /redoc offline


def _offline_page(browser: Session, server: str) -> tuple[Any, list[str], list[str]]:
    """A new tab whose requests to any host but the server's are aborted (and recorded)."""
    page = browser.page.context.new_page()
    host = server.split("//", 1)[1]
    outside: list[str] = []
    asked: list[str] = []

    def gate(route: Any) -> None:
        url = route.request.url
        asked.append(url)
        if url.startswith(("data:", "blob:")) or url.split("//", 1)[-1].split("/", 1)[0] == host:
            route.continue_()
        else:
            outside.append(url)
            route.abort()

    page.route("**/*", gate)
    return page, outside, asked


def test_docs_and_redoc_are_served_from_the_package(server: str) -> None:
    from surfbridge.service.viewer import DOCS_ASSETS

    versions = json.loads((DOCS_ASSETS / "versions.json").read_text())
    lock = json.loads((Path(__file__).resolve().parent.parent / "web" / "package-lock.json").read_text())
    for name in ("swagger-ui-dist", "redoc"):  # the bundles are the locked npm packages' own files
        assert versions[name] == lock["packages"][f"node_modules/{name}"]["version"]
    for path, asset in (("/docs", "swagger-ui-bundle.js"), ("/redoc", "redoc.standalone.js")):
        status, ctype, body = _get(server + path)
        assert status == 200 and ctype.startswith("text/html")
        parser = _Refs()
        parser.feed(body.decode())
        assert parser.refs and all(r.startswith("/docs-assets/") for r in parser.refs), parser.refs
        assert f"/docs-assets/{asset}" in parser.refs
        for ref in parser.refs:
            status, _, data = _get(server + ref)
            assert status == 200 and data == (DOCS_ASSETS / ref.split("/")[-1]).read_bytes()
    assert _get(server + "/docs/oauth2-redirect")[0] == 200


def test_docs_render_the_operations_with_no_request_leaving_localhost(
    browser: Session, server: str, shots: Path
) -> None:
    schema = json.loads(_get(server + "/openapi.json")[2])
    operations = [(m.upper(), p) for p, item in schema["paths"].items() for m in item if m in ("get", "post")]
    page, outside, asked = _offline_page(browser, server)
    try:
        page.goto(server + "/docs")
        page.wait_for_selector(".opblock-summary-path", timeout=60_000)
        shown = {
            (page.locator(".opblock-summary-method").nth(k).inner_text().strip(), t.strip().replace("\u200b", ""))
            for k, t in enumerate(page.locator(".opblock-summary-path").all_inner_texts())
        }
        assert shown == set(operations)
        assert page.locator(".information-container .title").first.inner_text().startswith(schema["info"]["title"])
        page.screenshot(path=str(shots / "docs-swagger-ui.png"))
        page.goto(server + "/redoc")
        page.wait_for_selector("[data-section-id^='tag/'], [data-section-id^='operation/']", timeout=60_000)
        text = " ".join(page.inner_text("body").split())
        for item in schema["paths"].values():
            for method in ("get", "post"):
                if method in item:
                    summary = " ".join(item[method]["summary"].split())
                    assert summary in text, summary
        page.screenshot(path=str(shots / "docs-redoc.png"))
    finally:
        page.close()
    assert outside == [], outside
    assert any(u.endswith("/openapi.json") for u in asked)


# ---------------------------------------------------------------- surfaces: maps, wireframe, picking, comparison

WIRE = (0x00, 0xB4, 0xD8)  # the mesh edges' colour (web/src/scene.js WIRE)
WITHIN = (0.435, 0.682, 0.612)  # the calm colour of "within tolerance" (web/src/model.js WITHIN_RGB)


def _surface_only(page: Any) -> None:
    """Hide the net and the iso lines (the surface alone in the view)."""
    page.uncheck("#show-net")
    page.uncheck("#show-iso")


def _lines_back(page: Any) -> None:
    page.check("#show-net")
    page.check("#show-iso")


def _map(page: Any, name: str) -> None:
    """Choose a colour map and wait until the page has painted it."""
    before = int(page.evaluate("Number(document.body.dataset.mapGeneration || 0)"))
    page.check(f"#{'show-deviation' if name == 'deviation' else 'map-' + name}")
    page.wait_for_function(f"Number(document.body.dataset.mapGeneration || 0) > {before}", timeout=60_000)


def _figures(page: Any, dl: str) -> dict[str, str]:
    names = page.locator(f"{dl} dd")
    return {str(names.nth(k).get_attribute("data-figure")): names.nth(k).inner_text() for k in range(names.count())}


def _crosscheck(server: str, name: str) -> dict[str, Any]:
    status, _, body = _post(
        server + "/v1/crosscheck", {"surface": example(name), "deviation_map": True, "operations": False}
    )
    assert status == 200
    out: dict[str, Any] = json.loads(body)
    return out


def test_rounding_noise_is_one_calm_colour_and_only_real_deviations_get_the_scale(
    browser: Session, server: str, shots: Path
) -> None:
    page = browser.page
    _choose(page, "hemisphere_bezier")
    report = _crosscheck(server, "hemisphere_bezier")
    deviation = report["deviation_map"]["deviation"]
    assert 0 < max(deviation) < 1e-14 < report["tolerance"]  # rounding noise, far under the tolerance
    assert page.get_attribute("#legend", "data-over") == "0"
    assert float(page.get_attribute("#legend", "data-tolerance") or 0) == report["tolerance"]
    assert page.inner_text("#legend-note").startswith(f"all {len(deviation)} cross-check samples within the tolerance")
    assert page.inner_text("#legend-mid") == f"tol {report['tolerance']:.2e}"
    _surface_only(page)
    px = _pixels(page.locator("#view canvas").screenshot()).astype(np.float64)
    surface = ~_near(px.astype(np.uint8), BACKGROUND, 8)
    rgb = px[surface]
    # one hue (the calm sea green, shaded): the chromaticity of every surface pixel is the calm colour's
    chroma = rgb / rgb.sum(axis=1, keepdims=True)
    lit = rgb.sum(axis=1) > 120
    calm = np.array(WITHIN) / sum(WITHIN)
    assert np.abs(chroma[lit] - calm).max(axis=1).mean() < 0.03
    page.screenshot(path=str(shots / "viewer-deviation-within.png"))
    # real deviations over a tolerance get the scale: the same samples against a tolerance at their median,
    # served as the cross-check's answer
    real = _crosscheck(server, "curved_knot_tv_9_2")
    devs = real["deviation_map"]["deviation"]
    real["tolerance"] = float(np.median(devs))
    over = sum(1 for d in devs if d > real["tolerance"])
    assert 0 < over < len(devs)

    def route(r: Any) -> None:
        if '"deviation_map": true' in (r.request.post_data or "") or '"deviation_map":true' in (
            r.request.post_data or ""
        ):
            r.fulfill(status=200, body=json.dumps(real), headers={"Content-Type": "application/json"})
        else:
            r.continue_()

    page.route("**/v1/crosscheck", route)
    try:
        _choose(page, "curved_knot_tv_9_2")
        assert page.get_attribute("#legend", "data-over") == str(over)
        assert page.inner_text("#legend-note").startswith(f"{over} of {len(devs)} cross-check samples over")
        assert float(page.inner_text("#legend-max")) == pytest.approx(max(devs), rel=5e-3)
        px = _pixels(page.locator("#view canvas").screenshot()).astype(np.int32)
        r_, g_, b_ = px[..., 0], px[..., 1], px[..., 2]
        warm = ((r_ > g_ + 30) & (r_ > b_ + 40)).sum()  # amber to red: the samples over the tolerance
        green = ((g_ > r_ + 20) & (g_ >= b_)).sum()  # the calm colour: those within
        assert warm > 500 and green > 500, (warm, green)
        page.screenshot(path=str(shots / "viewer-deviation-over.png"))
    finally:
        page.unroute("**/v1/crosscheck", route)
        _lines_back(page)
    assert _script_errors(browser) == []


def _evaluate(server: str, body: dict[str, Any]) -> dict[str, Any]:
    status, _, out = _post(server + "/v1/evaluate", body)
    assert status == 200, out[:300]
    answer: dict[str, Any] = json.loads(out)
    return answer


def _curvature_of(answer: dict[str, Any]) -> dict[str, list[Any]]:
    """Gaussian, mean and principal curvatures from the API's derivatives (first and second fundamental forms,
    the normal from the API): the contract's answer where the service does not give curvature yet."""
    du, dv = np.asarray(answer["du"]), np.asarray(answer["dv"])
    duu, duv, dvv = np.asarray(answer["duu"]), np.asarray(answer["duv"]), np.asarray(answer["dvv"])
    n = np.asarray(answer["normals"])
    e_, f_, g_ = (du * du).sum(1), (du * dv).sum(1), (dv * dv).sum(1)
    l_, m_, n_ = (duu * n).sum(1), (duv * n).sum(1), (dvv * n).sum(1)
    det = e_ * g_ - f_**2
    k = (l_ * n_ - m_**2) / det
    h = (e_ * n_ - 2 * f_ * m_ + g_ * l_) / (2 * det)
    root = np.sqrt(np.maximum(h * h - k, 0.0))
    umbilic = root <= 1e-9 * np.maximum(1.0, np.abs(h))
    return {
        "gaussian": k.tolist(),
        "mean": h.tolist(),
        "k1": (h + root).tolist(),
        "k2": (h - root).tolist(),
        "dir1": [None] * len(k),
        "dir2": [None] * len(k),
        "status": ["umbilic" if u else "ok" for u in umbilic],
        "reason": [None] * len(k),
    }


def _curvature_route(server: str) -> Any:
    """A route answering v1/evaluate's "curvature": true from the API's own derivatives, when the service does not
    answer it yet (else None: the page talks to the service)."""
    status, _, _ = _post(
        server + "/v1/evaluate", {"surface": example("hemisphere_bezier"), "params": [[0.5, 0.5]], "curvature": True}
    )
    if status == 200:
        return None

    def route(r: Any) -> None:
        body = json.loads(r.request.post_data or "{}")
        if not body.pop("curvature", False):
            r.continue_()
            return
        answer = _evaluate(server, {**body, "derivatives": 2, "normals": True})
        out = {"params": answer["params"], "points": answer["points"], "curvature": _curvature_of(answer)}
        if "grid" in answer:
            out["grid"] = answer["grid"]
        r.fulfill(status=200, body=json.dumps(out), headers={"Content-Type": "application/json"})

    return route


def _foot(server: str, surface: dict[str, Any], p: list[float]) -> tuple[list[float], float]:
    """The foot point's (u, v) on a [0, 1]^2 surface and the distance: the nearest of a dense 201x201 grid of the
    API's points, then Newton on |S(u, v) - p|^2 with the API's derivatives."""
    grid = _evaluate(server, {"surface": surface, "grid": {"nu": 201, "nv": 201}})
    pts = np.asarray(grid["points"])
    k = int(np.argmin(((pts - p) ** 2).sum(1)))
    uv = np.asarray(grid["params"][k], dtype=float)
    for _ in range(12):
        d = _evaluate(server, {"surface": surface, "params": [uv.tolist()], "derivatives": 2})
        r = np.asarray(d["points"][0]) - p
        su, sv = np.asarray(d["du"][0]), np.asarray(d["dv"][0])
        suu, suv, svv = np.asarray(d["duu"][0]), np.asarray(d["duv"][0]), np.asarray(d["dvv"][0])
        grad = np.array([su @ r, sv @ r])
        hess = np.array([[su @ su + suu @ r, su @ sv + suv @ r], [su @ sv + suv @ r, sv @ sv + svv @ r]])
        step = np.linalg.solve(hess, -grad)
        uv = np.clip(uv + step, 0.0, 1.0)
        if np.abs(step).max() < 1e-14:
            break
    foot = _evaluate(server, {"surface": surface, "params": [uv.tolist()]})["points"][0]
    return uv.tolist(), float(np.linalg.norm(np.asarray(foot) - p))


def _pick_point(page: Any, x: float, y: float) -> dict[str, str]:
    before = int(page.evaluate("Number(document.body.dataset.pick || 0)"))
    page.mouse.click(x, y)
    page.wait_for_function(f"Number(document.body.dataset.pick || 0) > {before}", timeout=60_000)
    return _figures(page, "#pick-figures")


def test_picking_a_surface_point_shows_its_parameters_point_deviation_and_curvatures(
    browser: Session, server: str, shots: Path
) -> None:
    page = browser.page
    spec = example("hemisphere_bezier")  # the unit hemisphere: K = 1, |H| = 1, k1 = k2 (umbilic) everywhere
    report = _crosscheck(server, "hemisphere_bezier")
    curvature = _curvature_route(server)
    if curvature:
        page.route("**/v1/evaluate", curvature)
    project_status = _post(server + "/v1/operations/project", {"surface": spec, "points": [[0.0, 0.0, 1.0]]})[0]
    hits: list[list[float]] = []

    def project(r: Any) -> None:
        body = json.loads(r.request.post_data or "{}")
        feet = [_foot(server, body["surface"], p) for p in body["points"]]
        hits.extend(body["points"])
        params = [f[0] for f in feet]
        points = _evaluate(server, {"surface": body["surface"], "params": params})["points"]
        answer = {"params": params, "points": points, "distances": [f[1] for f in feet]}
        r.fulfill(status=200, body=json.dumps(answer), headers={"Content-Type": "application/json"})

    try:
        _choose(page, "hemisphere_bezier")
        _surface_only(page)
        x, y = _view_point(page)
        if project_status != 200:
            # the projection is not served yet: the panel says so, and (u, v) is the nearest grid sample's
            picked = _pick_point(page, x, y)
            assert "v1/operations/project answered HTTP" in page.inner_text("#pick-note")
            assert picked["(u, v) from"].startswith("nearest of the")
            uv = [float(picked["u"]), float(picked["v"])]
            grid = _evaluate(server, {"surface": spec, "grid": {"nu": 65, "nv": 65}})
            assert uv in grid["params"]
            page.route("**/v1/operations/project", project)
        picked = _pick_point(page, x, y)
        # a GLB with its uvs (TEXCOORD_0) gives the mesh's own (u, v); else the projection's
        assert picked["(u, v) from"] in ("the mesh's own (u, v)", "projected (v1/operations/project)")
        uv = [float(picked["u"]), float(picked["v"])]
        assert 0.0 <= uv[0] <= 1.0 and 0.0 <= uv[1] <= 1.0
        xyz = np.array([float(picked[c]) for c in "xyz"])
        # the point shown is the surface's at the (u, v) shown, on the unit sphere
        ref = _evaluate(server, {"surface": spec, "params": [uv]})["points"][0]
        assert np.abs(xyz - ref).max() < 1e-8
        assert abs(np.linalg.norm(xyz) - 1.0) < 1e-8
        if hits:  # the clicked mesh point is within the mesh's bound of the surface point shown
            assert np.linalg.norm(np.asarray(hits[-1]) - xyz) <= float(page.inner_text("#bound")) * 1.01 + 1e-9
            assert float(picked["mesh to surface"]) <= float(page.inner_text("#bound")) * 1.01
        # the curvatures are the API's at that (u, v), and the sphere's closed form
        api = _evaluate(server, {"surface": spec, "params": [uv], "curvature": True}) if not curvature else None
        want = (
            api["curvature"]
            if api
            else _curvature_of(_evaluate(server, {"surface": spec, "params": [uv], "derivatives": 2, "normals": True}))
        )
        for key, name in (("gaussian", "Gaussian K"), ("mean", "mean H"), ("k1", "k1"), ("k2", "k2")):
            assert float(picked[name]) == pytest.approx(want[key][0], rel=1e-8)
        assert float(picked["Gaussian K"]) == pytest.approx(1.0, abs=1e-9)
        assert abs(float(picked["mean H"])) == pytest.approx(1.0, abs=1e-9)
        assert float(picked["k1"]) == pytest.approx(float(picked["k2"]), abs=1e-6)
        assert picked["curvature status"] == want["status"][0]
        # the deviation is the nearest cross-check sample's, against the report's tolerance
        samples = report["deviation_map"]
        k = int(np.argmin(((np.asarray(samples["points"]) - xyz) ** 2).sum(1)))
        assert float(picked["deviation"]) == pytest.approx(samples["deviation"][k], rel=6e-3, abs=1e-300)
        assert float(picked["tolerance"]) == pytest.approx(report["tolerance"], rel=6e-3)
        assert page.get_attribute("#pick-figures [data-figure='deviation']", "class") == "ok"
        # the marker shows where: yellow pixels at the click
        assert _near(_pixels(page.locator("#view canvas").screenshot()), (0xFF, 0xE1, 0x4D), 40).sum() > 20
        page.screenshot(path=str(shots / "viewer-point-picking.png"))
    finally:
        page.unroute("**/v1/operations/project", project)
        if curvature:
            page.unroute("**/v1/evaluate", curvature)
        _lines_back(page)
    assert _script_errors(browser) == []


def _view_direction(page: Any) -> np.ndarray:
    """The camera's line of sight (from the target to the camera), read back from the page's projection of the
    mean normal: the page states the normal it framed and the angle it chose."""
    normal = np.array([float(c) for c in (page.get_attribute("#view", "data-mean-normal") or "0,0,0").split(",")])
    return normal


def test_curvature_maps_are_the_apis_values_on_a_diverging_scale(browser: Session, server: str, shots: Path) -> None:
    page = browser.page
    route = _curvature_route(server)
    if route:
        page.route("**/v1/evaluate", route)
    try:
        _choose(page, "nurbs_wave")
        _surface_only(page)
        _map(page, "gaussian")
        assert page.get_attribute("body", "data-map-state") == "ready", page.inner_text("#legend-note")
        body = {"surface": example("nurbs_wave"), "grid": {"nu": 65, "nv": 65}, "curvature": True}
        if route:
            plain = {k: v for k, v in body.items() if k != "curvature"}
            answer = {"curvature": _curvature_of(_evaluate(server, {**plain, "derivatives": 2, "normals": True}))}
        else:
            answer = _evaluate(server, body)
        for key in ("gaussian", "mean"):
            if key == "mean":
                _map(page, "mean")
            values = [k for k in answer["curvature"][key] if k is not None]
            assert min(values) < 0 < max(values)  # the wave bends both ways
            assert float(page.get_attribute("#legend", "data-min") or 0) == pytest.approx(min(values), rel=1e-9)
            assert float(page.get_attribute("#legend", "data-max") or 0) == pytest.approx(max(values), rel=1e-9)
            lim = float(np.quantile(np.abs(values), 0.98, method="lower"))
            assert float(page.inner_text("#legend-max")) == pytest.approx(lim, rel=5e-3)
            assert float(page.inner_text("#legend-min")) == pytest.approx(-lim, rel=5e-3)
            px = _pixels(page.locator("#view canvas").screenshot()).astype(np.int32)
            r, g, b = px[..., 0], px[..., 1], px[..., 2]
            reddish = int(((r > b + 40) & (r > g + 40)).sum())
            bluish = int(((b > r + 40) & (b > g + 20)).sum())
            assert reddish > 300 and bluish > 300, (key, reddish, bluish)
            page.screenshot(path=str(shots / f"viewer-curvature-{key}.png"))
        # a sphere: K = 1 everywhere (one colour at the end of the scale); the legend's range is the closed form
        _choose(page, "hemisphere_bezier")
        _map(page, "gaussian")
        assert float(page.get_attribute("#legend", "data-min") or 0) == pytest.approx(1.0, abs=1e-6)
        assert float(page.get_attribute("#legend", "data-max") or 0) == pytest.approx(1.0, abs=1e-6)
    finally:
        if route:
            page.unroute("**/v1/evaluate", route)
        _map(page, "deviation")
        _lines_back(page)
    assert _script_errors(browser) == []


def test_a_curvature_map_the_service_refuses_says_why_and_the_rest_keeps_working(browser: Session) -> None:
    page = browser.page

    def refuse(r: Any) -> None:
        if '"curvature"' in (r.request.post_data or ""):
            problem = {
                "title": "Invalid input",
                "status": 422,
                "code": "schema_extra_forbidden",
                "field": "curvature",
                "detail": "Extra inputs are not permitted",
            }
            r.fulfill(status=422, body=json.dumps(problem), headers={"Content-Type": "application/problem+json"})
        else:
            r.continue_()

    page.route("**/v1/evaluate", refuse)
    try:
        _choose(page, "twist_net")
        _map(page, "mean")
        assert page.get_attribute("body", "data-map-state") == "error"
        assert "v1/evaluate answered HTTP 422, schema_extra_forbidden" in page.inner_text("#legend-note")
        _map(page, "deviation")
        assert page.get_attribute("body", "data-map-state") == "ready"
        assert page.get_attribute("#legend", "data-over") == "0"
    finally:
        page.unroute("**/v1/evaluate", refuse)


def test_zebra_stripes_are_black_and_white_bands(browser: Session, shots: Path) -> None:
    page = browser.page
    _choose(page, "nurbs_wave")
    _surface_only(page)
    try:
        _map(page, "zebra")
        px = _pixels(page.locator("#view canvas").screenshot()).astype(np.int32)
        surface = ~_near(px.astype(np.uint8), BACKGROUND, 8)
        rgb = px[surface]
        grey = (rgb.max(axis=1) - rgb.min(axis=1)) < 12
        dark, light = grey & (rgb.max(axis=1) < 60), grey & (rgb.min(axis=1) > 200)
        assert (dark | light).mean() > 0.85  # bands, not shading (antialiased edges between them aside)
        assert dark.mean() > 0.15 and light.mean() > 0.15
        page.screenshot(path=str(shots / "viewer-zebra.png"))
        # the stripes follow the normal: orbiting moves them
        box = page.locator("#view canvas").bounding_box()
        assert box is not None
        cx, cy = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
        page.mouse.move(cx, cy)
        page.mouse.down()
        page.mouse.move(cx + 60, cy + 10, steps=4)
        page.mouse.up()
        moved = _pixels(page.locator("#view canvas").screenshot()).astype(np.int32)
        assert (np.abs(moved - px).max(axis=-1) > 100).mean() > 0.02
    finally:
        page.click("#fit-surface")
        _map(page, "deviation")
        _lines_back(page)


def test_the_wireframe_shows_the_triangles_the_deflection_gives(browser: Session, server: str, shots: Path) -> None:
    import trimesh

    page = browser.page
    _choose(page, "hemisphere_bezier")
    _surface_only(page)
    _map(page, "plain")
    try:
        assert _near(_pixels(page.locator("#view canvas").screenshot()), WIRE, 40).sum() < 20
        page.check("#show-wire")
        counts = []
        d0 = float(page.input_value("#deflection"))
        for d in (d0, 20 * d0):
            if d != d0:
                before = _generation(page)
                page.fill("#deflection", repr(d))
                page.press("#deflection", "Tab")
                _after(page, before)
            status, headers, glb = _post(
                server + "/v1/export/glb",
                {"surface": example("hemisphere_bezier"), "mesh": {"linear_deflection": d, "relative": False}},
            )
            assert status == 200
            scene = trimesh.load(io.BytesIO(glb), file_type="glb", process=False)
            edges = sum(len(g.edges_unique) for g in scene.geometry.values())
            assert int(page.get_attribute("#view", "data-wire-edges") or 0) == edges
            assert int(page.inner_text("#triangles")) == int(headers["x-surfbridge-triangles"])
            counts.append(int(_near(_pixels(page.locator("#view canvas").screenshot()), WIRE, 40).sum()))
            if d == d0:
                page.screenshot(path=str(shots / "viewer-wireframe.png"))
        fine, coarse = counts
        assert coarse > 200 and fine > 1.5 * coarse, counts  # the deflection visibly matters
        page.uncheck("#show-wire")
        assert _near(_pixels(page.locator("#view canvas").screenshot()), WIRE, 40).sum() < 20
    finally:
        page.uncheck("#show-wire")
        _map(page, "deviation")
        _lines_back(page)


def test_at_1024_px_the_view_keeps_the_width_and_frames_surfaces_obliquely(browser: Session, shots: Path) -> None:
    page = browser.page
    page.set_viewport_size({"width": 1024, "height": 768})
    try:
        for name in ("bicubic_matrix_form", "nurbs_wave", "bilinear_saddle", "revolution_half_bicubic"):
            _choose(page, name)
            box = page.locator("#view canvas").bounding_box()
            assert box is not None and box["width"] >= 0.6 * 1024, box
            angle = page.get_attribute("#view", "data-view-angle")
            assert angle == "closed" or float(angle or 90) == pytest.approx(40.0, abs=0.5), (name, angle)
            px = _pixels(page.locator("#view canvas").screenshot())
            covered = (~_near(px, BACKGROUND, 8)).mean()
            assert covered > 0.07, (name, covered)  # framed and seen from the side its normal faces, not edge-on
            if name == "nurbs_wave":
                page.screenshot(path=str(shots / "viewer-1024.png"))
        # the report column sits under the controls, both in reach
        assert page.locator("#report-figures dd").count() > 0
        left, right = page.locator("#left").bounding_box(), page.locator("#right").bounding_box()
        assert left is not None and right is not None and right["y"] >= left["y"] + left["height"] - 1
    finally:
        page.set_viewport_size({"width": 1400, "height": 860})


def _multipart(request: dict[str, Any], name: str, data: bytes) -> tuple[bytes, str]:
    """A multipart body with the `request` JSON part and the `file` part, as the page sends it."""
    boundary = "surfbridge-test-boundary"
    parts = [
        ('form-data; name="request"; filename="request.json"', "application/json", json.dumps(request).encode()),
        (f'form-data; name="file"; filename="{name}"', "application/octet-stream", data),
    ]
    body = b"".join(
        f"--{boundary}\r\nContent-Disposition: {d}\r\nContent-Type: {t}\r\n\r\n".encode() + v + b"\r\n"
        for d, t, v in parts
    )
    return body + f"--{boundary}--\r\n".encode(), f"multipart/form-data; boundary={boundary}"


def _form_parts(content_type: str, body: bytes) -> dict[str, bytes]:
    """The parts of a multipart/form-data body by name (split at the boundary: the parts may be binary)."""
    boundary = re.search(r"boundary=\"?([^\";]+)", content_type)
    assert boundary, content_type
    out: dict[str, bytes] = {}
    for chunk in body.split(b"--" + boundary[1].encode())[1:]:
        if chunk.startswith(b"--"):
            break
        head, _, value = chunk[2:].partition(b"\r\n\r\n")
        name = re.search(rb'name="([^"]+)"', head)
        assert name, head
        out[name[1].decode()] = value[:-2] if value.endswith(b"\r\n") else value
    return out


def test_comparing_with_an_uploaded_mesh_shows_its_deviation_both_ways(
    browser: Session, server: str, shots: Path, tmp_path: Path
) -> None:
    """The unit hemisphere against its own STL meshed 20 times coarser than the default: file -> definition by the
    sphere's closed form (1 - |p| at the triangles' vertices and centroids), definition -> file by the distance of
    the API's 33x33 grid points to the mesh (trimesh), served as v1/compare's answer where the service lacks it."""
    import trimesh

    page = browser.page
    spec = example("hemisphere_bezier")
    _choose(page, "hemisphere_bezier")
    d = 20 * float(page.input_value("#deflection"))
    status, _, stl = _post(
        server + "/v1/export/stl", {"surface": spec, "mesh": {"linear_deflection": d, "relative": False}}
    )
    assert status == 200
    path = tmp_path / "hemisphere_coarse.stl"
    path.write_bytes(stl)
    mesh = trimesh.load_mesh(path)
    grid = np.asarray(_evaluate(server, {"surface": spec, "grid": {"nu": 33, "nv": 33}})["points"])
    tris = mesh.triangles  # every grid point against every triangle (a coarse mesh: a few hundred)
    pairs = trimesh.triangles.closest_point(
        np.repeat(tris[None], len(grid), 0).reshape(-1, 3, 3), np.repeat(grid, len(tris), 0)
    )
    d2a = np.linalg.norm(pairs - np.repeat(grid, len(tris), 0), axis=1).reshape(len(grid), len(tris)).min(axis=1)
    probes = np.concatenate([mesh.vertices, mesh.triangles_center])
    a2d = np.abs(1.0 - np.linalg.norm(probes, axis=1))
    tolerance = float(np.median(d2a))
    over = int((d2a > tolerance).sum())
    assert 0 < over < len(d2a) and d2a.max() <= 1.01 * d

    def stats(x: np.ndarray) -> dict[str, Any]:
        return {"max": float(x.max()), "rms": float(np.sqrt((x**2).mean())), "count": int(x.size)}

    answer = {
        "passed": bool(max(a2d.max(), d2a.max()) <= tolerance),
        "tolerance": tolerance,
        "artifact_to_definition": stats(a2d),
        "definition_to_artifact": stats(d2a),
        "faces": [{"field": "surface", **stats(np.concatenate([a2d, d2a]))}],
        "deviation_map": {"points": grid.tolist(), "deviation": d2a.tolist()},
    }
    seen: list[tuple[dict[str, bytes], bytes]] = []

    def route(r: Any) -> None:
        raw = r.request.post_data_buffer or b""
        seen.append((_form_parts(r.request.headers["content-type"], raw), raw))
        r.fulfill(status=200, body=json.dumps(answer), headers={"Content-Type": "application/json"})

    body, ctype = _multipart({"surface": spec}, path.name, stl)
    req = urllib.request.Request(server + "/v1/compare", data=body, headers={"Content-Type": ctype}, method="POST")
    try:
        with urllib.request.urlopen(req, timeout=120) as resp:
            real_status = resp.status
    except urllib.error.HTTPError as exc:
        real_status = exc.code
    _surface_only(page)
    try:
        before = int(page.evaluate("Number(document.body.dataset.compare || 0)"))
        page.set_input_files("#upload-compare", str(path))
        page.wait_for_function(f"Number(document.body.dataset.compare || 0) > {before}", timeout=120_000)
        if real_status != 200:  # the service has no v1/compare yet: the panel says so, the rest keeps working
            assert f"v1/compare answered HTTP {real_status}" in page.inner_text("#compare-note")
            assert page.get_attribute("body", "data-state") == "ready"
            assert page.is_checked("#show-deviation") and page.is_disabled("#map-compare")
            assert page.get_attribute("#legend", "data-over") == "0"
        else:
            assert page.locator("#compare-figures [data-figure='passed']").count() == 1
        page.route("**/v1/compare", route)
        page.fill("#compare-tolerance", repr(tolerance))
        before = int(page.evaluate("Number(document.body.dataset.compare || 0)"))
        page.set_input_files("#upload-compare", str(path))
        page.wait_for_function(f"Number(document.body.dataset.compare || 0) > {before}", timeout=120_000)
        # what the page sent: the surface shown and the tolerance typed, and the file as the `file` part (chromium
        # does not hand a file's bytes to the route, only the part's header)
        sent, raw = seen[-1]
        assert json.loads(sent["request"]) == {"surface": spec, "tolerance": tolerance}
        assert f'name="file"; filename="{path.name}"'.encode() in raw
        shown = _figures(page, "#compare-figures")
        assert shown["passed"] == ("yes" if answer["passed"] else "NO")
        assert float(shown["tolerance"]) == pytest.approx(tolerance, rel=6e-3)
        for way, key in (
            ("file → definition", "artifact_to_definition"),
            ("definition → file", "definition_to_artifact"),
        ):
            figures = answer[key]
            assert float(shown[f"{way} max"]) == pytest.approx(figures["max"], rel=6e-3)
            assert float(shown[f"{way} rms"]) == pytest.approx(figures["rms"], rel=6e-3)
            assert int(shown[f"{way} points"]) == figures["count"]
        assert page.is_checked("#map-compare")
        assert page.get_attribute("#legend", "data-over") == str(over)
        assert page.inner_text("#legend-note").startswith(f"{over} of {len(d2a)} points of the map over the tolerance")
        px = _pixels(page.locator("#view canvas").screenshot()).astype(np.int32)
        r_, g_, b_ = px[..., 0], px[..., 1], px[..., 2]
        assert ((r_ > g_ + 30) & (r_ > b_ + 40)).sum() > 300  # over the tolerance: amber to red
        assert ((g_ > r_ + 20) & (g_ >= b_)).sum() > 300  # within: the calm colour
        page.screenshot(path=str(shots / "viewer-compare.png"))
        # back to the cross-check's map, and a new surface forgets the comparison
        _map(page, "deviation")
        _choose(page, "twist_net")
        assert page.is_disabled("#map-compare") and page.locator("#compare-figures dd").count() == 0
    finally:
        page.unroute("**/v1/compare", route)
        page.fill("#compare-tolerance", "")
        _lines_back(page)
    assert _script_errors(browser) == []


def test_a_model_of_many_faces_loads_colours_and_picks(browser: Session, shots: Path) -> None:
    """400 faces (a 20 x 20 sheet of bilinear tiles, every fourth tile raised): the per-face GLB and the per-face
    cross-check as announced, from OCCT's meshes and the library's check (as for the real file above)."""
    page = browser.page
    n = 20
    faces = []
    for i in range(n):
        for j in range(n):
            lift = 0.4 if (i + j) % 4 == 0 else 0.0
            poles = [[[i, j, 0.0], [i, j + 1, 0.0]], [[i + 1, j, 0.0], [i + 1, j + 1, lift]]]
            faces.append({"surface": {"kind": "bezier", "poles": poles}, "name": f"tile {i},{j}"})
    spec = {"name": "sheet", "bodies": [{"kind": "faces", "name": "sheet", "faces": faces}]}
    glb, areas, triangles = _per_face_glb(spec)
    report = _contract_report(spec, areas)

    def glb_route(route: Any) -> None:
        if '"model"' in (route.request.post_data or ""):
            headers = {"Content-Type": "model/gltf-binary", "X-Surfbridge-Triangles": str(triangles)}
            route.fulfill(status=200, body=glb, headers=headers)
        else:
            route.continue_()

    def crosscheck_route(route: Any) -> None:
        if '"model"' in (route.request.post_data or ""):
            route.fulfill(status=200, body=json.dumps(report), headers={"Content-Type": "application/json"})
        else:
            route.continue_()

    page.route("**/v1/export/glb", glb_route)
    page.route("**/v1/crosscheck", crosscheck_route)
    try:
        page.check("#colour-body")
        _load_json(page, "sheet.json", {"model": spec})
        assert page.get_attribute("body", "data-state") == "ready", page.inner_text("#errors")
        assert page.inner_text("#model-figures [data-figure='faces']") == str(n * n)
        assert int(page.get_attribute("#view", "data-face-meshes") or 0) == n * n
        assert int(page.inner_text("#triangles")) == triangles
        assert page.locator("#face option").count() == n * n + 1
        assert page.locator("#checks tbody tr").count() == 60  # the table shows the worst 60, not 400 rows
        assert page.inner_text("#report-figures [data-figure='faces checked']") == str(n * n)
        # an open sheet is framed from the side its normal faces
        assert float(page.get_attribute("#view", "data-view-angle") or 90) == pytest.approx(40.0, abs=0.5)
        x, y = _view_point(page)
        picked = _pick(page, x, y)
        entry = next(e for e in report["faces"] if e["field"] == picked["field"])
        assert picked["name"] == entry["name"] and float(picked["area"]) == pytest.approx(entry["area"], rel=6e-3)
        page.check("#colour-deviation")
        assert page.get_attribute("#legend", "data-over") == "0"
        page.check("#show-wire")
        assert int(page.get_attribute("#view", "data-wire-edges") or 0) > triangles  # every face's edges
        page.screenshot(path=str(shots / "viewer-model-many-faces.png"))
        page.uncheck("#show-wire")
        page.check("#colour-body")
    finally:
        page.unroute("**/v1/export/glb", glb_route)
        page.unroute("**/v1/crosscheck", crosscheck_route)
    assert _script_errors(browser) == []


# ---------------------------------------------------------------- evaluations through the binary path (Arrow)

ARROW = "application/vnd.apache.arrow.stream"


def _arrow_column(values: list[Any], text: bool = False) -> Any:
    import pyarrow as pa

    first = next((x for x in values if x is not None), None)
    if text or isinstance(first, str):
        return pa.array(values, pa.string())
    if isinstance(first, list):
        k = len(first)
        flat = [c for x in values for c in (x if x is not None else [0.0] * k)]
        mask = pa.array([x is None for x in values])
        return pa.FixedSizeListArray.from_arrays(pa.array(flat, pa.float64()), k, mask=mask)
    return pa.array(values, pa.float64())


def _arrow_answer(answer: dict[str, Any], batches: int = 2) -> bytes:
    """The binary contract's v1/evaluate answer, made with pyarrow from the service's JSON answer: each array field
    a column of the same name ((n, k) numbers a fixed_size_list<float64>[k], (n,) float64 with nulls), curvature a
    struct column of its fields, a grid's ``us``/``vs`` (and no ``params``: include_params is false) and every
    other field in the schema metadata ``surfbridge``; written as ``batches`` record batches (the page must read
    a chunked stream as well as the one batch the service writes)."""
    import pyarrow as pa

    n = len(answer["points"])
    meta: dict[str, Any] = {}
    columns: dict[str, Any] = {}
    for key, value in answer.items():
        if key == "curvature":
            fields = {name: _arrow_column(v, text=name in ("status", "reason")) for name, v in value.items()}
            columns[key] = pa.StructArray.from_arrays(list(fields.values()), names=list(fields))
        elif isinstance(value, list) and len(value) == n:
            columns[key] = _arrow_column(value)
        else:
            meta[key] = value
    if "grid" in answer:
        nv = answer["grid"]["nv"]
        params = np.asarray(answer["params"])
        meta["us"], meta["vs"] = params[::nv, 0].tolist(), params[:nv, 1].tolist()
        del columns["params"]
    table = pa.table(columns).replace_schema_metadata({"surfbridge": json.dumps(meta)})
    sink = pa.BufferOutputStream()
    with pa.ipc.new_stream(sink, table.schema) as writer:
        for batch in table.to_batches(max_chunksize=max(1, -(-n // batches))):
            writer.write_batch(batch)
    data: bytes = sink.getvalue().to_pybytes()
    return data


def test_the_arrow_fixture_is_the_json_answer(server: str) -> None:
    """The fixture the page is fed below holds the service's numbers exactly (read back by pyarrow)."""
    import pyarrow as pa

    answer = _evaluate(server, {"surface": example("nurbs_wave"), "grid": {"nu": 5, "nv": 4}, "curvature": True})
    answer["curvature"]["gaussian"][3] = None
    table = pa.ipc.open_stream(_arrow_answer(answer, batches=3)).read_all()
    assert table.num_rows == 20 and len(table.to_batches()) == 3
    assert np.array_equal(np.stack(table.column("points").to_pylist()), np.asarray(answer["points"]))
    meta = json.loads(table.schema.metadata[b"surfbridge"])
    assert meta["grid"] == {"nu": 5, "nv": 4} and "params" not in table.column_names
    params = np.asarray(answer["params"])
    assert np.array_equal(np.array([[u, v] for u in meta["us"] for v in meta["vs"]]), params)
    curvature = table.column("curvature").combine_chunks()
    assert curvature.field("gaussian").to_pylist() == answer["curvature"]["gaussian"]
    assert curvature.field("status").to_pylist() == answer["curvature"]["status"]


def test_the_page_reads_its_evaluations_from_arrow_streams(browser: Session, server: str, shots: Path) -> None:
    """Every v1/evaluate the page makes asks for Arrow and is answered by the pyarrow fixture of the service's own
    answer (chunked, curvature a struct column with a null, a grid's us/vs in place of params): the page shows
    the service's numbers, exactly where it prints them in full."""
    page = browser.page
    asked: list[tuple[str, dict[str, Any]]] = []
    degenerate: dict[str, Any] = {}

    def arrow(r: Any) -> None:
        body = json.loads(r.request.post_data or "{}")
        asked.append((r.request.headers.get("accept", ""), body))
        answer = _evaluate(server, body)
        if body.get("grid") and body.get("curvature"):
            # one point without curvature (null), as the service answers a degenerate point
            k = int(np.argmax(answer["curvature"]["gaussian"]))
            for name in ("gaussian", "mean", "k1", "k2", "dir1", "dir2"):
                answer["curvature"][name][k] = None
            answer["curvature"]["status"][k] = "degenerate"
            degenerate.update(answer["curvature"])
        r.fulfill(status=200, body=_arrow_answer(answer), headers={"Content-Type": ARROW})

    def no_projection(r: Any) -> None:
        problem = {"title": "Invalid input", "status": 422, "code": "too_expensive", "detail": "no projection here"}
        r.fulfill(status=422, body=json.dumps(problem), headers={"Content-Type": "application/problem+json"})

    def without_uvs(r: Any) -> None:
        resp = r.fetch()
        r.fulfill(response=resp, body=_glb_without_uvs(resp.body()))

    page.route("**/v1/evaluate", arrow)
    page.route("**/v1/operations/project", no_projection)
    page.route("**/v1/export/glb", without_uvs)
    try:
        # a multi-patch surface: its iso lines and its 8 patches' boundaries are drawn from Arrow grids
        _choose(page, "sphere_octants")
        grids = [b for _, b in asked if b.get("grid") and not b.get("curvature")]
        assert len(grids) == 9, asked  # the iso grid, then each patch's boundary grid
        assert _near(_pixels(page.locator("#view canvas").screenshot()), BOUNDARY, 30).sum() > 200
        # the curvature map: the legend's range is the fixture's, to the last bit, the null point counted apart
        _choose(page, "nurbs_wave")
        _surface_only(page)
        _map(page, "gaussian")
        assert page.get_attribute("body", "data-map-state") == "ready", page.inner_text("#legend-note")
        values = [k for k in degenerate["gaussian"] if k is not None]
        assert len(values) == 65 * 65 - 1
        assert float(page.get_attribute("#legend", "data-min") or "nan") == min(values)
        assert float(page.get_attribute("#legend", "data-max") or "nan") == max(values)
        assert "1 degenerate point(s)" in page.inner_text("#legend-note")
        _map(page, "mean")
        means = [h for h in degenerate["mean"] if h is not None]
        assert float(page.get_attribute("#legend", "data-min") or "nan") == min(means)
        assert float(page.get_attribute("#legend", "data-max") or "nan") == max(means)
        _map(page, "deviation")
        # picking on a mesh without uvs and no projection: (u, v) is the nearest grid point's, from the grid
        # answer's us and vs (the Arrow grid has no params column)
        x, y = _view_point(page)
        picked = _pick_point(page, x, y)
        assert picked["(u, v) from"].startswith("nearest of the")
        uv = [float(picked["u"]), float(picked["v"])]
        spec = example("nurbs_wave")
        grid = _evaluate(server, {"surface": spec, "grid": {"nu": 65, "nv": 65}})
        assert uv in grid["params"]
        # ... the grid point nearest the clicked mesh point (the marker is where the mesh was hit)
        points = np.asarray(grid["points"])
        assert np.abs(points[grid["params"].index(uv)] - [float(picked[c]) for c in "xyz"]).max() < 1e-8
        want = _evaluate(server, {"surface": spec, "params": [uv], "curvature": True})
        for c, got in zip("xyz", want["points"][0], strict=True):
            assert float(picked[c]) == pytest.approx(got, rel=1e-9, abs=1e-12)
        for key, name in (("gaussian", "Gaussian K"), ("mean", "mean H"), ("k1", "k1"), ("k2", "k2")):
            assert float(picked[name]) == pytest.approx(want["curvature"][key][0], rel=1e-9, abs=1e-12)
        assert picked["curvature status"] == want["curvature"]["status"][0]
        if want["curvature"]["dir1"][0] is not None:
            assert picked["dir1"] == ", ".join(_fmt4(c) for c in want["curvature"]["dir1"][0])
        # every evaluation asked for Arrow
        assert {a for a, _ in asked} == {ARROW}, asked
        assert len(asked) >= 12
    finally:
        page.unroute("**/v1/evaluate", arrow)
        page.unroute("**/v1/operations/project", no_projection)
        page.unroute("**/v1/export/glb", without_uvs)
        _lines_back(page)
    assert _script_errors(browser) == []


def _glb_without_uvs(glb: bytes) -> bytes:
    """A GLB with its TEXCOORD_0 attributes dropped (as exports without uvs were): the JSON chunk rewritten."""
    (length,) = struct.unpack("<I", glb[12:16])
    doc = json.loads(glb[20 : 20 + length])
    for mesh in doc.get("meshes", []):
        for prim in mesh["primitives"]:
            prim["attributes"].pop("TEXCOORD_0", None)
    text = json.dumps(doc).encode()
    text += b" " * (-len(text) % 4)
    rest = glb[20 + length :]
    return (
        struct.pack("<III", 0x46546C67, 2, 20 + len(text) + len(rest))
        + struct.pack("<II", len(text), 0x4E4F534A)
        + text
        + rest
    )


def _fmt4(x: float) -> str:
    """A figure as the page's fmt prints it (4 significant digits, or an exponent out of [1e-3, 1e4))."""
    if x == 0:
        return "0"
    if 1e-3 <= abs(x) < 1e4:
        text = f"{float(f'{x:.4g}')!r}"
        return text[:-2] if text.endswith(".0") else text
    mantissa, exp = f"{x:.2e}".split("e")
    return f"{mantissa}e{int(exp):+d}"


def test_the_pages_evaluations_are_arrow_from_the_service(browser: Session, server: str) -> None:
    """Against the service itself: each v1/evaluate and surface v1/crosscheck of the page asked for Arrow and was
    answered Arrow, the curvature map's range is the JSON answer's, bit for bit, and the report the JSON's."""
    probe = urllib.request.Request(
        server + "/v1/evaluate",
        data=json.dumps({"surface": example("twist_net"), "params": [[0.5, 0.5]]}).encode(),
        headers={"Content-Type": "application/json", "Accept": ARROW},
        method="POST",
    )
    with urllib.request.urlopen(probe, timeout=60) as resp:
        assert resp.headers.get("content-type", "").startswith(ARROW), resp.headers  # the service's binary path
    page = browser.page
    seen: list[tuple[str, str, int]] = []

    checks: list[tuple[str, str, int]] = []

    def on_response(resp: Any) -> None:
        got = (resp.request.headers.get("accept", ""), resp.headers.get("content-type", ""), resp.status)
        if resp.url == server + "/v1/evaluate":
            seen.append(got)
        elif resp.url == server + "/v1/crosscheck":
            checks.append(got)

    page.on("response", on_response)
    try:
        _choose(page, "sphere_octants")
        _choose(page, "nurbs_wave")
        _map(page, "gaussian")
        assert page.get_attribute("body", "data-map-state") == "ready", page.inner_text("#legend-note")
    finally:
        page.remove_listener("response", on_response)
        _map(page, "deviation")
    assert len(seen) >= 11, seen  # two iso grids, eight boundary grids, the curvature grid
    assert all(a == ARROW and t.startswith(ARROW) and s == 200 for a, t, s in seen), seen
    # the surfaces' cross-checks (their deviation maps) too
    assert len(checks) == 2 and all(a == ARROW and t.startswith(ARROW) and s == 200 for a, t, s in checks), checks
    report = _crosscheck(server, "nurbs_wave")
    assert float(page.inner_text("[data-figure='max point deviation']")) == pytest.approx(
        report["max_point_deviation"], rel=5e-3
    )
    assert int(page.inner_text("[data-figure='samples']")) == report["samples"]
    body = {"surface": example("nurbs_wave"), "grid": {"nu": 65, "nv": 65}, "curvature": True}
    values = [k for k in _evaluate(server, body)["curvature"]["gaussian"] if k is not None]
    assert float(page.get_attribute("#legend", "data-min") or "nan") == min(values)
    assert float(page.get_attribute("#legend", "data-max") or "nan") == max(values)
    assert _script_errors(browser) == []


def _glb_has_normals(glb: bytes) -> bool:
    """Whether every primitive of a GLB carries vertex normals (NORMAL)."""
    (length,) = struct.unpack("<I", glb[12:16])
    doc = json.loads(glb[20 : 20 + length])
    prims = [p for m in doc.get("meshes", []) for p in m["primitives"]]
    return bool(prims) and all("NORMAL" in p["attributes"] for p in prims)


def test_the_mesh_is_shaded_by_the_glbs_own_normals_when_it_has_them(browser: Session, server: str) -> None:
    """The page keeps fetching GLB; where the export carries the mesher's vertex normals, they shade the mesh
    (three.js computes its own only for a GLB without)."""
    page = browser.page
    _choose(page, "nurbs_wave")
    deflection = float(page.input_value("#deflection"))
    body = {"surface": example("nurbs_wave"), "crosscheck": False}
    body["mesh"] = {"linear_deflection": deflection, "relative": False}
    status, _, glb = _post(server + "/v1/export/glb", body)
    assert status == 200
    assert _glb_has_normals(glb)  # the export carries the mesher's normals: they, not three.js's, shade the mesh
    assert page.get_attribute("#view", "data-mesh-normals") == "file"


def test_a_service_answering_json_to_the_arrow_request_is_read_the_same(browser: Session, server: str) -> None:
    """A service without the binary path (JSON whatever the Accept): the page reads the JSON evaluations and
    cross-checks into the same columns, and draws the same lines and maps."""
    page = browser.page
    asked: list[str] = []

    def as_json(r: Any) -> None:
        asked.append(r.request.headers.get("accept", ""))
        r.continue_(headers={**r.request.headers, "accept": "application/json"})

    page.route("**/v1/evaluate", as_json)
    page.route("**/v1/crosscheck", as_json)
    try:
        _choose(page, "sphere_octants")
        assert _near(_pixels(page.locator("#view canvas").screenshot()), BOUNDARY, 30).sum() > 200
        _choose(page, "nurbs_wave")
        _map(page, "gaussian")
        assert page.get_attribute("body", "data-map-state") == "ready", page.inner_text("#legend-note")
        body = {"surface": example("nurbs_wave"), "grid": {"nu": 65, "nv": 65}, "curvature": True}
        values = [k for k in _evaluate(server, body)["curvature"]["gaussian"] if k is not None]
        assert float(page.get_attribute("#legend", "data-min") or "nan") == min(values)
        assert float(page.get_attribute("#legend", "data-max") or "nan") == max(values)
        # the deviation map and the report from the JSON cross-check
        _map(page, "deviation")
        report = _crosscheck(server, "nurbs_wave")
        legend_max = float(page.inner_text("#legend-max"))
        assert legend_max == pytest.approx(max(report["deviation_map"]["deviation"]), rel=5e-3)
        assert int(page.inner_text("[data-figure='samples']")) == report["samples"]
        assert page.get_attribute("#legend", "data-over") == "0"
    finally:
        page.unroute("**/v1/evaluate", as_json)
        page.unroute("**/v1/crosscheck", as_json)
        if page.get_attribute("body", "data-map") != "deviation":
            _map(page, "deviation")
    assert len(asked) >= 13 and set(asked) == {ARROW}
    assert _script_errors(browser) == []

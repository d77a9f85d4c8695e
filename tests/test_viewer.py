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
import socket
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


# ---------------------------------------------------------------- a live server on a loopback port


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


@pytest.fixture(scope="module")
def server() -> Iterator[str]:
    import uvicorn

    port = _free_port()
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
    # every file the build wrote is served, and none has an outside address
    for path in (STATIC / "assets").rglob("*"):
        if path.is_file():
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
    assert "/" not in schema["paths"] and all(p.startswith(("/v1/", "/healthz")) for p in schema["paths"])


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


def _value_at(obj: Any, field: str) -> Any:
    """The value of a surface object at the API's dotted field path ("surface.u_knots.2")."""
    parts = field.split(".")
    assert parts[0] == "surface", field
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
    page.uncheck("#show-deviation")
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
    # the file goes back in through the page's STEP upload: the same surface, checked again
    before = _generation(page)
    page.set_input_files("#upload-cad", str(path))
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


def test_the_page_talks_only_to_the_public_api(browser: Session, server: str) -> None:
    requests = browser.requests
    assert any(u.startswith(server + "/v1/") for u in requests)
    for url in requests:
        if url.startswith(("blob:", "data:")):
            continue
        assert url == server + "/" or url.startswith((server + "/assets/", server + "/v1/")), url

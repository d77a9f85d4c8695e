"""The web viewer: the built page under service/static served at ``/`` (it talks to /v1 only), and the API's
/docs (Swagger UI) and /redoc (ReDoc) pages from the assets bundled beside it (no network)."""

from __future__ import annotations

from pathlib import Path

from fastapi import FastAPI
from fastapi.openapi.docs import get_redoc_html, get_swagger_ui_html, get_swagger_ui_oauth2_redirect_html
from fastapi.responses import FileResponse, HTMLResponse
from fastapi.staticfiles import StaticFiles

STATIC = Path(__file__).resolve().parent / "static"
#: where the built Swagger UI and ReDoc bundles are (web/build.mjs copies them from the npm packages).
DOCS_ASSETS = STATIC / "docs"
DOCS_PREFIX = "/docs-assets"
#: Swagger UI's settings: FastAPI's defaults, without the online validator badge (it would call out).
SWAGGER_UI_PARAMETERS = {"validatorUrl": None}


def mount_viewer(app: FastAPI) -> None:
    """Serve ``index.html`` at ``/`` and the built assets under ``/assets`` (when they are built), and the
    offline /docs and /redoc pages (``mount_docs``)."""
    mount_docs(app)
    index = STATIC / "index.html"
    if not index.is_file():
        return

    @app.get("/", include_in_schema=False)
    def viewer_page() -> FileResponse:
        # revalidated on every visit: the page names its assets by content digest, so a rebuilt page
        # brings its new assets with it
        return FileResponse(index, media_type="text/html", headers={"Cache-Control": "no-cache"})

    if (STATIC / "assets").is_dir():
        app.mount("/assets", StaticFiles(directory=STATIC / "assets"), name="assets")


def mount_docs(app: FastAPI, docs_url: str = "/docs", redoc_url: str = "/redoc") -> None:
    """/docs (Swagger UI) and /redoc (ReDoc) on the app's OpenAPI document, their scripts, styles and icon
    served from the package (``DOCS_PREFIX``): the pages load nothing from outside. The app is made with
    ``docs_url=None, redoc_url=None`` so that these replace FastAPI's CDN-based pages; without the built
    assets nothing is mounted."""
    if not (DOCS_ASSETS / "swagger-ui-bundle.js").is_file() or app.openapi_url is None:
        return
    app.mount(DOCS_PREFIX, StaticFiles(directory=DOCS_ASSETS), name="docs-assets")
    openapi_url = app.openapi_url
    oauth2_url = f"{docs_url}/oauth2-redirect"
    title = app.title

    @app.get(docs_url, include_in_schema=False)
    def swagger_ui() -> HTMLResponse:
        return get_swagger_ui_html(
            openapi_url=openapi_url,
            title=f"{title} — Swagger UI",
            swagger_js_url=f"{DOCS_PREFIX}/swagger-ui-bundle.js",
            swagger_css_url=f"{DOCS_PREFIX}/swagger-ui.css",
            swagger_favicon_url=f"{DOCS_PREFIX}/favicon-32x32.png",
            oauth2_redirect_url=oauth2_url,
            swagger_ui_parameters=SWAGGER_UI_PARAMETERS,
        )

    @app.get(oauth2_url, include_in_schema=False)
    def swagger_ui_redirect() -> HTMLResponse:
        return get_swagger_ui_oauth2_redirect_html()

    @app.get(redoc_url, include_in_schema=False)
    def redoc() -> HTMLResponse:
        return get_redoc_html(
            openapi_url=openapi_url,
            title=f"{title} — ReDoc",
            redoc_js_url=f"{DOCS_PREFIX}/redoc.standalone.js",
            redoc_favicon_url=f"{DOCS_PREFIX}/favicon-32x32.png",
            with_google_fonts=False,
        )

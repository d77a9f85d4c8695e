"""The web viewer: the built page under service/static served at ``/`` (it talks to /v1 only)."""

from __future__ import annotations

from pathlib import Path

from fastapi import FastAPI
from fastapi.responses import FileResponse
from fastapi.staticfiles import StaticFiles

STATIC = Path(__file__).resolve().parent / "static"


def mount_viewer(app: FastAPI) -> None:
    """Serve ``index.html`` at ``/`` and the built assets under ``/assets`` (when they are built)."""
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

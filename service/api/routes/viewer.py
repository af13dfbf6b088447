"""``/viewer/``: the pressure viewer, static files of this package (no CDN: hospitals
run the service offline). The page is public and holds no data; it calls ``/v1`` with
the client's key. Served with a strict Content-Security-Policy: scripts from this
origin only, no inline script or style, no other host to connect to."""

from __future__ import annotations

from importlib import resources

from fastapi import APIRouter, HTTPException
from fastapi.responses import FileResponse, RedirectResponse

router = APIRouter(include_in_schema=False)

STATIC = resources.files("service.viewer") / "static"
#: What the viewer's files may be.
TYPES = {".js": "text/javascript", ".css": "text/css", ".html": "text/html", ".txt": "text/plain"}
CSP = (
    "default-src 'none'; script-src 'self'; style-src 'self'; img-src 'self' data:; connect-src 'self'; "
    "base-uri 'none'; form-action 'none'; frame-ancestors 'none'"
)


def _file(name: str) -> FileResponse:
    path = STATIC / name
    suffix = "." + name.rsplit(".", 1)[-1] if "." in name else ""
    if "/" in name.replace("licences/", "", 1) or suffix not in TYPES or not path.is_file():
        raise HTTPException(404, f"no viewer file {name!r}")
    return FileResponse(str(path), media_type=TYPES[suffix], headers={"Content-Security-Policy": CSP})


@router.get("/viewer")
def viewer_root() -> RedirectResponse:
    return RedirectResponse("/viewer/", status_code=308)


@router.get("/viewer/")
def viewer_page() -> FileResponse:
    """The job list, or with ``?job=ID`` one job or study (read by the page's script)."""
    return _file("index.html")


@router.get("/viewer/static/{name:path}")
def viewer_static(name: str) -> FileResponse:
    return _file(name)

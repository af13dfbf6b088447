"""``/viewer/``: the pressure viewer, static files of this package (no CDN: hospitals
run the service offline). The page is public and holds no data; it calls ``/v1`` with
the client's key, or a share link's token. Served with a strict Content-Security-Policy:
scripts from this origin only, no inline script or style, no other host to connect to,
framed only by the origins of ``DEA_FRAME_ANCESTORS``."""

from __future__ import annotations

from importlib import resources

from fastapi import APIRouter, HTTPException, Request
from fastapi.responses import FileResponse, RedirectResponse

router = APIRouter(include_in_schema=False)

STATIC = resources.files("service.viewer") / "static"
#: What the viewer's files may be.
TYPES = {".js": "text/javascript", ".css": "text/css", ".html": "text/html", ".txt": "text/plain"}
CSP = (
    "default-src 'none'; script-src 'self'; style-src 'self'; img-src 'self' data:; connect-src 'self'; "
    "base-uri 'none'; form-action 'none'; frame-ancestors "
)


def policy(frame_ancestors: list[str]) -> str:
    """The viewer's CSP: framed only by ``DEA_FRAME_ANCESTORS`` (by default by no page)."""
    return CSP + (" ".join(frame_ancestors) if frame_ancestors else "'none'")


def _file(request: Request, name: str) -> FileResponse:
    path = STATIC / name
    suffix = "." + name.rsplit(".", 1)[-1] if "." in name else ""
    if "/" in name.replace("licences/", "", 1) or suffix not in TYPES or not path.is_file():
        raise HTTPException(404, f"no viewer file {name!r}")
    headers = {"Content-Security-Policy": policy(request.app.state.settings.frame_ancestors)}
    return FileResponse(str(path), media_type=TYPES[suffix], headers=headers)


@router.get("/viewer")
def viewer_root() -> RedirectResponse:
    return RedirectResponse("/viewer/", status_code=308)


@router.get("/viewer/")
def viewer_page(request: Request) -> FileResponse:
    """The job list, or with ``?job=ID`` one job or study (read by the page's script);
    ``?job=ID#share=TOKEN`` opens a share link without asking for a key."""
    return _file(request, "index.html")


@router.get("/viewer/static/{name:path}")
def viewer_static(request: Request, name: str) -> FileResponse:
    return _file(request, name)

"""Large answers, sent in bounded pieces.

A response handed to uvicorn whole stays whole in the API's memory until the client has
read it: 40 clients that asked for a 52 MB result and never read it held 1-1.5 GB
(issue 22). Here every large answer is a stream of at most ``CHUNK_BYTES`` a piece:

* the stored result is read from the database a piece at a time (``stored_result``;
  SQLite's incremental blob I/O, PostgreSQL's ``substring`` of the ``bytea``), so a
  result is never whole in the API, gzip-encoded or decompressed on the way;
* a drawing or an export, made whole while its request holds the heavy-work slot, is
  spooled to an unlinked temporary file and sent from it (``spooled``).

uvicorn waits for its write buffer to drain before each piece, so a client that does
not read holds one piece and the transport's buffer; ``connections.GuardedH11`` closes
a connection whose buffer has not drained within ``DEA_WRITE_TIMEOUT_SECONDS``, and
``middleware.Downloads`` caps the answers in progress per key and per address.
"""

from __future__ import annotations

import logging
import tempfile
import zlib
from collections.abc import Iterator

from fastapi.responses import StreamingResponse
from sqlalchemy import func, select, text

from service.api.dependencies import Database
from service.core.db import is_sqlite
from service.core.models import Job

log = logging.getLogger("dea.api")

#: The largest piece of an answer that the API holds for one client at a time.
CHUNK_BYTES = 128 * 1024


class ResponseCut(Exception):
    """A stream that cannot go on (its job was deleted while it was being sent): the
    connection is closed, and the client sees a body shorter than its Content-Length."""


def stored_result(database: Database, job_id: str, size: int, chunk: int = CHUNK_BYTES) -> Iterator[bytes]:
    """The job's stored (gzip) result, ``size`` bytes, a piece of at most ``chunk`` bytes
    at a time, each read in a short transaction of its own (no lock is held while the
    client reads). The caller has checked that the job is the client's and succeeded."""
    read = _sqlite_piece if is_sqlite(str(database.read_engine.url)) else _postgres_piece
    for offset in range(0, size, chunk):
        piece = read(database, job_id, offset, min(chunk, size - offset))
        if piece is None or len(piece) != min(chunk, size - offset):
            raise ResponseCut(f"job {job_id}'s result went away while it was being sent")
        yield piece


def _sqlite_piece(database: Database, job_id: str, offset: int, length: int) -> bytes | None:
    # substr() would load the whole blob for every piece; blobopen reads only its pages.
    with database.read_engine.connect() as connection:
        rowid = connection.execute(text("SELECT rowid FROM jobs WHERE id = :id"), {"id": job_id}).scalar()
        if rowid is None:
            return None
        raw = connection.connection.driver_connection
        with raw.blobopen("jobs", "result_gz", rowid, readonly=True) as blob:
            blob.seek(offset)
            return blob.read(length)


def _postgres_piece(database: Database, job_id: str, offset: int, length: int) -> bytes | None:
    with database.reading() as session:
        piece = session.scalar(select(func.substring(Job.result_gz, offset + 1, length)).where(Job.id == job_id))
    return None if piece is None else bytes(piece)


def stored_size(session, job_id: str) -> int:
    """The stored result's size in bytes (``length`` of a BLOB or ``bytea`` counts bytes
    and reads no content)."""
    return int(session.scalar(select(func.length(Job.result_gz)).where(Job.id == job_id)) or 0)


def gunzipped(pieces: Iterator[bytes], chunk: int = CHUNK_BYTES) -> Iterator[bytes]:
    """The decompressed bytes of a gzip stream, at most ``chunk`` bytes a piece (JSON
    deflates about 2-10 to 1, so a piece in is not bounded out without ``max_length``)."""
    inflater = zlib.decompressobj(wbits=31)
    for piece in pieces:
        data = piece
        while data:
            out = inflater.decompress(data, chunk)
            if out:
                yield out
            data = inflater.unconsumed_tail
    tail = inflater.flush()
    if tail:
        yield tail


def spooled(content: bytes, media_type: str, headers: dict[str, str] | None = None) -> StreamingResponse:
    """An answer made whole (a PNG, a GLB, frames, VTP) sent from an unlinked temporary
    file a piece at a time, so that the bytes are not held while a client reads them."""
    spool = tempfile.TemporaryFile()
    spool.write(content)
    size = len(content)
    spool.seek(0)

    def pieces() -> Iterator[bytes]:
        with spool:
            while piece := spool.read(CHUNK_BYTES):
                yield piece

    return StreamingResponse(pieces(), media_type=media_type, headers={**(headers or {}), "Content-Length": str(size)})

"""Requests and results at rest: JSON (orjson) compressed with gzip, lossless.

orjson writes the same numbers as ``json`` (shortest round-trip floats) 25 times faster,
and gzip level 1 is 5 times faster than level 6 for 6 % more bytes. Measured on a
101-frame hip cycle (3,716 elements): 6.5 MB of JSON stored in 3.0 MB, packed in 70 ms
(``json`` and level 6: 2.8 MB in 530 ms).
"""

from __future__ import annotations

import gzip

import orjson

GZIP_LEVEL = 1


def pack(document: dict) -> bytes:
    """``document`` as gzip JSON; numpy arrays in it (``run(..., arrays=True)``) are written
    as the lists they hold, the same bytes as the list form's."""
    return gzip.compress(orjson.dumps(document, option=orjson.OPT_SERIALIZE_NUMPY), GZIP_LEVEL, mtime=0)


def unpack(blob: bytes) -> dict:
    return orjson.loads(gzip.decompress(blob))

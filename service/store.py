"""Requests and results at rest: canonical JSON, gzip-compressed (lossless; a 101-frame
hip cycle of ~3,700 elements is 6.9 MB of JSON and about a third of that stored)."""

from __future__ import annotations

import gzip
import json

GZIP_LEVEL = 6


def pack(document: dict) -> bytes:
    return gzip.compress(json.dumps(document, separators=(",", ":"), allow_nan=False).encode(), GZIP_LEVEL, mtime=0)


def unpack(blob: bytes) -> dict:
    return json.loads(gzip.decompress(blob))

"""The suite's processes and apps run keyless (``DEA_AUTH_MODE=keyless``, loopback only)
unless a test says otherwise: the service's default is ``keys``, and the tests of keys
set it, or create a key, which ends keyless mode for that database."""

import os

os.environ.setdefault("DEA_AUTH_MODE", "keyless")

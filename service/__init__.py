"""The DEA REST service: FastAPI in front, a durable job queue in the database behind,
worker processes running ``dea_engine.run``.

Pipeline: request -> ``schemas`` (the contract, from ``dea_engine.schemas``) ->
``jobs`` (validated at the door, stored) -> ``queue`` (claimed under a lease) ->
``worker`` (solved) -> ``store`` (compressed result) -> ``routes`` (served as JSON).
"""

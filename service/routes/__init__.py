"""The API's routes, a module per resource: ``jobs`` (submit, list, read, cancel,
delete), ``results`` (the result, its PNG and GLB), ``activities``, ``geometry``
(preview) and ``health`` (liveness, readiness, metrics). Each route parses, calls
``service.jobs`` or the engine, and shapes the answer; nothing else lives here."""

from . import activities, geometry, health, jobs, results

ROUTERS = (jobs.router, results.router, activities.router, geometry.router, health.router)

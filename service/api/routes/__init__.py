"""The API's routes, a module per resource: ``jobs`` (submit, list, read, cancel,
delete), ``results`` (the result, its PNG and GLB), ``shares`` (read-only links), ``activities``, ``geometry``
(preview), ``health`` (liveness, readiness, metrics) and ``viewer`` (the browser page,
static files). Each route parses, calls
``service.api.jobs`` or the engine, and shapes the answer; nothing else lives here."""

from . import activities, geometry, health, jobs, results, shares, viewer

ROUTERS = (jobs.router, results.router, shares.router, activities.router, geometry.router, health.router, viewer.router)

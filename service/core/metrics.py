"""``/metrics`` in the Prometheus text format, read from the database (so every API
replica reports the same numbers, whichever machines the workers run on)."""

from __future__ import annotations

import time

from sqlalchemy import case, func, select
from sqlalchemy.orm import Session

from service.core.models import JOB_STATUSES, Job, Worker
from service.core.settings import Settings

#: Upper bounds (seconds) of the job-duration histogram: claim to finish.
DURATION_BUCKETS = (0.05, 0.1, 0.25, 0.5, 1.0, 2.5, 5.0, 10.0, 30.0, 60.0, 300.0)


def live_workers(session: Session, settings: Settings) -> int:
    """Workers, on any machine, whose heartbeat is younger than three heartbeat periods."""
    cutoff = time.time() - 3 * settings.worker_heartbeat_seconds
    return session.scalar(select(func.count()).select_from(Worker).where(Worker.last_seen > cutoff)) or 0


def metrics_text(session: Session, settings: Settings) -> str:
    counts = dict(session.execute(select(Job.status, func.count()).group_by(Job.status)).all())
    live = live_workers(session, settings)
    # The histogram is counted by the database, one pass over the succeeded rows, not
    # by loading every duration into this process.
    duration = Job.finished_at - Job.started_at
    succeeded = (Job.status == "succeeded", Job.started_at.is_not(None), Job.finished_at.is_not(None))
    row = session.execute(
        select(
            func.count(),
            func.coalesce(func.sum(duration), 0.0),
            *[func.coalesce(func.sum(case((duration <= bound, 1), else_=0)), 0) for bound in DURATION_BUCKETS],
        ).where(*succeeded)
    ).one()
    count, total, buckets = int(row[0]), float(row[1]), [int(n) for n in row[2:]]
    lines = [
        "# HELP dea_queue_depth Jobs waiting for a worker.",
        "# TYPE dea_queue_depth gauge",
        f"dea_queue_depth {counts.get('queued', 0)}",
        "# HELP dea_jobs Jobs in the database by status.",
        "# TYPE dea_jobs gauge",
        *[f'dea_jobs{{status="{status}"}} {counts.get(status, 0)}' for status in JOB_STATUSES],
        "# HELP dea_workers_live Workers whose heartbeat is recent.",
        "# TYPE dea_workers_live gauge",
        f"dea_workers_live {live}",
        "# HELP dea_job_duration_seconds Claim-to-finish time of the succeeded jobs kept in the database.",
        "# TYPE dea_job_duration_seconds histogram",
    ]
    for bound, n in zip(DURATION_BUCKETS, buckets, strict=True):
        lines.append(f'dea_job_duration_seconds_bucket{{le="{bound:g}"}} {n}')
    lines += [
        f'dea_job_duration_seconds_bucket{{le="+Inf"}} {count}',
        f"dea_job_duration_seconds_sum {total:.6f}",
        f"dea_job_duration_seconds_count {count}",
    ]
    return "\n".join(lines) + "\n"

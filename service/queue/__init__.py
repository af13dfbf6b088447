"""The durable job queue: the jobs table's leases, the workers that claim from it, their compute processes."""

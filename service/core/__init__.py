"""What the API and the workers share: settings, the database and its models, migrations,
stored results, logs, metrics."""

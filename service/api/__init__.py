"""The HTTP side: the app, its middleware and routes, the API's schemas and errors, the job logic behind the routes."""

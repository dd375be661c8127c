"""The web app (`gesticulate serve`): `app.py` the page and its API, `jobs.py` one request."""

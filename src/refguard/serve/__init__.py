"""``refguard serve``: the grounding service (extra ``serve``: FastAPI + uvicorn).

- :mod:`refguard.serve.core`: request validation, limits and the stateless handlers
  (``parse``, ``ground``) -- framework-free, so they are tested without a server;
- :mod:`refguard.serve.sessions`: the clarification loop as a session (answer, new scene,
  history, expiry) and the locked session store;
- :mod:`refguard.serve.views`: camera views with the candidates' boxes (sim extra, Pillow);
- :mod:`refguard.serve.app`: the FastAPI application (routes, token, errors) and
  :func:`~refguard.serve.app.run` (uvicorn);
- ``static/``: the browser page served at ``/`` (plain HTML/JS, no build step, offline).

Importing this package imports neither FastAPI nor uvicorn; :mod:`refguard.serve.app` does.
The client for other processes is :mod:`refguard.client` (stdlib only).
"""

from __future__ import annotations

from .core import ServeConfig, ServiceError

__all__ = ["ServeConfig", "ServiceError"]

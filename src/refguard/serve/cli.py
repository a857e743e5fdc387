"""``refguard serve``: start the grounding service (needs the ``serve`` extra).

``refguard serve [--host 127.0.0.1] [--port 8000] [--token T] [--scenes DIR]``; the token
may come from ``REFGUARD_SERVE_TOKEN`` instead. Binding to anything but loopback logs a
warning. Registering the subcommand imports neither FastAPI nor uvicorn.
"""

from __future__ import annotations

import argparse
import os
import sys

TOKEN_ENV = "REFGUARD_SERVE_TOKEN"


def cmd_serve(args: argparse.Namespace) -> int:
    from ..errors import ConfigError
    from .core import ServeConfig
    try:
        import fastapi  # noqa: F401
        import uvicorn  # noqa: F401
    except ImportError as e:
        print(f"error: serve: needs the serve extra (pip install 'refguard[serve]'): {e}", file=sys.stderr)
        return 2
    token = args.token if args.token is not None else os.environ.get(TOKEN_ENV) or None
    try:
        config = ServeConfig(host=args.host, port=args.port, token=token, scenes_dir=args.scenes,
                             max_body_bytes=args.max_body_bytes, max_objects=args.max_objects,
                             max_instruction_chars=args.max_instruction_chars,
                             session_ttl_s=args.session_ttl, max_sessions=args.max_sessions)
    except ConfigError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    if args.scenes and not os.path.isdir(args.scenes):
        print(f"error: --scenes: not a directory: {args.scenes}", file=sys.stderr)
        return 2
    from .app import run
    print(f"refguard serve: http://{config.host}:{config.port}/ (API docs at /docs)"
          f"{' - token required' if config.token else ''}", file=sys.stderr, flush=True)
    run(config, log_level="debug" if getattr(args, "verbose", False) else "info")
    return 0


def add_serve_command(sub) -> None:
    """Register ``serve`` on the top-level CLI's subparsers."""
    p = sub.add_parser("serve", help="HTTP grounding service and browser page (serve extra)")
    p.add_argument("--host", default="127.0.0.1", help="bind address (default 127.0.0.1; others warn)")
    p.add_argument("--port", type=int, default=8000)
    p.add_argument("--token", default=None, help=f"bearer token required on every route (or ${TOKEN_ENV})")
    p.add_argument("--scenes", default=None, help="folder of example scenes for the page "
                                                  "(default: the repository's examples/scenes)")
    p.add_argument("--max-body-bytes", type=int, default=2_000_000)
    p.add_argument("--max-objects", type=int, default=500, help="objects per scene")
    p.add_argument("--max-instruction-chars", type=int, default=1000)
    p.add_argument("--session-ttl", type=float, default=900.0, help="seconds after the last use")
    p.add_argument("--max-sessions", type=int, default=256)
    p.set_defaults(func=cmd_serve)

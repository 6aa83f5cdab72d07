"""``python -m backend.viewer --api URL``: the viewer on its own, beside a running API."""

from __future__ import annotations

import argparse
import logging
import signal
import sys
import threading
from pathlib import Path
from types import FrameType

from pydantic import ValidationError

from backend.viewer.client import ViewerError
from backend.viewer.config import load_viewer_settings
from backend.viewer.server import start_viewer

log = logging.getLogger("hddrl.viewer")


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m backend.viewer", description=__doc__)
    p.add_argument("--api", default="http://127.0.0.1:8000", help="the service's URL")
    p.add_argument("--token-file", type=Path, default=None,
                   help="bearer token for reads from another host (DATA_DIR/token)")
    p.add_argument("--host", default="127.0.0.1")
    p.add_argument("--port", type=int, default=None, help="default: the API's port + 1")
    args = p.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(levelname)s %(name)s: "
                                                   "%(message)s")
    try:
        settings = load_viewer_settings(port=args.port)
    except ValidationError as exc:
        log.error("%s", exc)
        return 2
    api_port = int(args.api.rstrip("/").rsplit(":", 1)[-1]) if args.api.count(":") > 1 else 80
    port = settings.viewer_port(api_port)
    try:
        viewer = start_viewer(args.api, args.token_file, args.host, port, settings)
    except (ViewerError, OSError) as exc:
        log.error("cannot start the viewer: %s", exc)
        return 2
    log.info("viewer on http://%s:%d (replays from %s)", args.host, viewer.port, args.api)
    stop = threading.Event()

    def _stop(_signum: int, _frame: FrameType | None) -> None:
        stop.set()

    signal.signal(signal.SIGTERM, _stop)
    signal.signal(signal.SIGINT, _stop)
    stop.wait()
    viewer.stop()
    return 0


if __name__ == "__main__":
    sys.exit(main())

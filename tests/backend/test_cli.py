"""``hddrl up`` as its user starts it: the sign-in link with the token goes to the
terminal only, never into a log."""

from __future__ import annotations

import os
import pty
import select
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from tests.backend.server import free_port, wait_for, wait_healthy

pytestmark = pytest.mark.slow


def _up(tmp_path: Path, stdout: int, stderr: int) -> tuple[subprocess.Popen[bytes], str]:
    port = free_port()
    proc = subprocess.Popen(
        [sys.executable, "-m", "hddrl", "up", "--port", str(port), "--data-dir",
         str(tmp_path / "data"), "--workers", "0"], stdout=stdout, stderr=stderr,
        env={**os.environ, "HDDRL_VIEWER_ENABLED": "false"})
    url = f"http://127.0.0.1:{port}"
    try:
        wait_healthy(url, 180, "the API", proc)
    except BaseException:
        proc.kill()
        proc.wait()
        raise
    return proc, url


def _stop(proc: subprocess.Popen[bytes]) -> None:
    proc.send_signal(signal.SIGTERM)
    proc.wait(30)


def test_logs_name_the_token_file_not_the_token(tmp_path: Path) -> None:
    log_path = tmp_path / "up.log"
    with log_path.open("wb") as log:
        proc, url = _up(tmp_path, log.fileno(), subprocess.STDOUT)
        try:
            token = (tmp_path / "data" / "token").read_text().strip()
            wait_for(lambda: "dashboard:" in log_path.read_text(), 20, "the dashboard line")
        finally:
            _stop(proc)
    text = log_path.read_text()
    assert token not in text
    assert f"dashboard: {url}" in text and str((tmp_path / "data" / "token").resolve()) in text


def test_the_terminal_gets_the_sign_in_link(tmp_path: Path) -> None:
    main, child = pty.openpty()
    proc, url = _up(tmp_path, child, child)
    os.close(child)
    seen = b""
    try:
        token = (tmp_path / "data" / "token").read_text().strip()
        deadline = time.monotonic() + 20
        while token.encode() not in seen and time.monotonic() < deadline:
            ready, _, _ = select.select([main], [], [], 0.5)
            if ready:
                seen += os.read(main, 65536)
    finally:
        _stop(proc)
        os.close(main)
    assert f"{url}/#token={token}".encode() in seen

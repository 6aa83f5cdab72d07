"""The pieces both sides share: the token-file reader, worker names, the restart policy."""

from __future__ import annotations

from pathlib import Path

import pytest

from backend.auth import TokenFileError as ServiceTokenError
from backend.auth import read_token
from backend.viewer.client import ApiClient
from worker.service.errors import WorkerError
from worker.service.options import WorkerOptions, default_name
from worker.service.protocol import TokenFileError, read_token_file, safe_name
from worker.service.ray import worker_name
from worker.service.restarts import QUICK_EXIT_S, RESTART_BACKOFF_MAX_S, Restarts


def test_one_token_reader_for_service_worker_and_viewer(tmp_path: Path) -> None:
    good = tmp_path / "token"
    good.write_text("  abcdefghijklmnopqrstuvwxyz\n")
    assert read_token_file(good) == read_token(good) == "abcdefghijklmnopqrstuvwxyz"
    assert WorkerOptions.from_env("http://x/", str(good), "w").token == read_token_file(good)
    client = ApiClient.from_token_file("http://x", good)
    assert client.http.headers["Authorization"] == "Bearer abcdefghijklmnopqrstuvwxyz"
    client.close()
    short, missing = tmp_path / "short", tmp_path / "missing"
    short.write_text("abc\n")
    for path, match in ((short, "holds no usable token"), (missing, "cannot read token file")):
        with pytest.raises(TokenFileError, match=match):
            read_token_file(path)
        with pytest.raises(ServiceTokenError, match=match):
            read_token(path)
        with pytest.raises(WorkerError, match=match):
            WorkerOptions.from_env("http://x", str(path), "w")
    # The viewer starts without a token when the file is unusable, as before.
    client = ApiClient.from_token_file("http://x", short)
    assert "Authorization" not in client.http.headers
    client.close()


def test_worker_names_are_sanitised_once() -> None:
    assert safe_name("a b/c\u00e9:d@e") == "a-b-c-:d@e"
    assert len(safe_name("x" * 500)) == 200
    assert worker_name("my host/1", 3) == "ray-my-host-1-3"
    assert worker_name("\u00e9" * 0, 0) == "ray-node-0"
    assert default_name() == safe_name(default_name())


def test_one_restart_policy_backs_off_while_a_worker_keeps_dying() -> None:
    r = Restarts()
    r.start(100.0)
    assert [r.ended(100.0 + 1), r.ended(101.5)] == [2.0, 4.0] and not r.due(104.0)
    assert r.due(105.5)
    for _ in range(5):
        r.start(200.0)
        r.ended(200.5)
    assert r.next_start - 200.5 == RESTART_BACKOFF_MAX_S
    r.start(300.0)
    assert r.ended(300.0 + QUICK_EXIT_S) == 0.0 and r.failures == 0 and r.due(310.0)

"""Replays the service reads without trusting them (issue 24.2, 24.5): metas are capped and
cached by bytes, and ``.npy`` headers are checked against the bytes present before anything
is allocated."""

from __future__ import annotations

from pathlib import Path

from backend.services.replay_files import MAX_META_BYTES, MetaCache
from tests.backend.replay_fixtures import claim_own
from tests.backend.server import ProtocolWorker, create_run, running_server
from tests.planted_replays import forged_header, planted_replay


def _rss_kib(pid: int) -> int:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1])
    raise AssertionError("no VmRSS")


def test_the_meta_cache_is_bounded_by_bytes(tmp_path: Path) -> None:
    cache = MetaCache(max_bytes=64 * 1024)
    paths = [planted_replay(tmp_path / f"r{i}.npz", meta_pad=10_000) for i in range(20)]
    for i, p in enumerate(paths):
        meta = cache.get(p, f"sha{i}")
        assert meta is not None and meta["task"] == 1 and len(meta["pad"]) == 10_000
        assert cache.bytes <= cache.max_bytes
    assert 3 <= len(cache) < 20  # the oldest went; the newest are kept
    again = cache.get(paths[-1], "sha19")
    assert again is not None and again["seed"] == 3
    again["seed"] = 99  # a caller's copy: nobody else reads the change
    assert cache.get(paths[-1], "sha19")["seed"] == 3  # type: ignore[index]


def test_big_metas_and_forged_headers_are_refused_unread(tmp_path: Path) -> None:
    big = [planted_replay(tmp_path / f"big{i}.npz", meta_pad=2**20) for i in range(12)]
    forged = forged_header(tmp_path / "forged.npz", planted_replay(tmp_path / "good.npz"))
    with running_server(tmp_path / "data") as server, server.client() as c:
        assert server.proc is not None
        job = claim_own(c, create_run(c, seed=4242))
        w = ProtocolWorker(c)
        for k, path in enumerate(big):
            assert w.upload(job, f"live/{k:02d}.npz", path.read_bytes(),
                            kind="replay").status_code == 201
        assert w.upload(job, "live/50.npz", forged.read_bytes(), kind="replay").status_code == 201
        before = _rss_kib(server.proc.pid)
        for _ in range(3):
            items = c.get(f"/api/runs/{job['run']['id']}/replays").json()
        grown_mib = (_rss_kib(server.proc.pid) - before) / 1024
        assert grown_mib < 40, f"listing grew the server by {grown_mib:.0f} MiB"
        by_name = {i["name"]: i for i in items}
        assert all(by_name[f"live/{k:02d}.npz"]["task"] is None for k in range(12))
        r = c.get(f"/api/replays/{by_name['live/00.npz']['id']}")
        assert r.status_code == 409 and f"at most {MAX_META_BYTES}" in r.json()["detail"]
        # The forged header: its meta is fine (listed), its arrays are refused, not allocated.
        assert by_name["live/50.npz"]["task"] == 1
        r = c.get(f"/api/replays/{by_name['live/50.npz']['id']}")
        assert r.status_code == 409, r.text
        assert "declares shape (4294967296, 15)" in r.json()["detail"]
        assert "holds 60 bytes" in r.json()["detail"]

"""The replay format's names: what evaluation writes, the service parses back."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from worker.run.replay import (
    EpisodeName,
    Recording,
    episode_file,
    evaluation_name,
    live_name,
    load_replay,
    parse_evaluation_name,
)


def test_names_written_are_the_names_parsed(tmp_path: Path) -> None:
    name = evaluation_name(12, episode_file(0.6, 7))
    assert name == "evaluations/12/s0.60_ep0007.npz"
    assert parse_evaluation_name(name) == EpisodeName(12, 0.6, 7)
    weak = evaluation_name(12, episode_file(0.8, 3, "leg_weak"))
    assert weak == "evaluations/12/leg_weak_s0.80_ep0003.npz"
    assert parse_evaluation_name(weak) == EpisodeName(12, 0.8, 3, "leg_weak")
    for other in (live_name(3), "evaluations/x/s1.00_ep0001.npz", "evaluations/1/a.npz"):
        assert parse_evaluation_name(other) is None
    assert live_name(3) == "live/03.npz"
    rec = Recording(qpos=[np.zeros(15), np.ones(15)], actions=[np.zeros(8)], power=[2.0])
    rec.save(tmp_path / "r.npz", {"index": 7, "smoothness": 0.6})
    back = load_replay(tmp_path / "r.npz")
    assert back["meta"] == {"index": 7, "smoothness": 0.6} and back["qpos"].shape == (2, 15)
    assert back["latents"].shape[0] == 0 and back["actions"].shape == (1, 8)

"""System metrics sampled by the worker at each logged iteration (``worker.system``)."""

from __future__ import annotations

import time

from worker.service.system import PREFIX, SystemSampler, cores, peak_rss_bytes, rss_bytes


def test_samples_cpu_memory_speed_and_cores_under_the_system_prefix() -> None:
    sampler = SystemSampler()
    first = sampler.sample(0)
    assert all(k.startswith(PREFIX) for k in first)
    assert f"{PREFIX}steps_per_second" not in first  # no earlier step to measure from
    ballast = bytearray(64 * 2**20)  # resident once written
    for i in range(0, len(ballast), 4096):
        ballast[i] = 1
    deadline = time.process_time() + 0.2
    while time.process_time() < deadline:  # busy: CPU time accrues
        pass
    second = sampler.sample(5000)
    assert second[f"{PREFIX}cores"] == cores() >= 1
    assert second[f"{PREFIX}cpu_percent"] > 0
    assert second[f"{PREFIX}steps_per_second"] > 0
    assert second[f"{PREFIX}rss_mb"] >= 64
    assert second[f"{PREFIX}rss_peak_mb"] >= second[f"{PREFIX}rss_mb"] * 0.99
    assert rss_bytes() is not None and peak_rss_bytes() >= 64 * 2**20
    del ballast
    # A step that goes back (a resumed attempt) gives no speed rather than a negative one.
    assert f"{PREFIX}steps_per_second" not in sampler.sample(100)

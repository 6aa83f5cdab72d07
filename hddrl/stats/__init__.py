"""Statistics for comparing RL runs, importable alone (numpy and scipy; no torch, MuJoCo or
web stack): exact rank tests, Holm's correction and verdicts (``hddrl.stats.verdict``), and
the ``hddrl stats compare`` command over a CSV of anyone's scores (``hddrl.stats.command``).
The service's reproduction view calls the same functions."""

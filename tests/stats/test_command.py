"""``hddrl stats compare``: a CSV of anyone's scores in, one JSON line per comparison out,
without torch, MuJoCo or the web stack."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from hddrl.cli import main

HEADER = "comparison,row,run,stratum,score\n"


def _csv(tmp_path: Path, lines: list[str]) -> Path:
    p = tmp_path / "scores.csv"
    p.write_text(HEADER + "\n".join(lines) + "\n")
    return p


def _rows(comparison: str, row: str, runs: dict[str, tuple[float, float]]) -> list[str]:
    return [f"{comparison},{row},{run},{s},{v}" for run, vals in runs.items()
            for s, v in zip(("1.0", "0.6"), vals, strict=True)]


def test_one_json_line_per_comparison_in_a_fresh_interpreter(tmp_path: Path) -> None:
    strong = {f"d{i}": (0.9 + i / 100, 0.8 + i / 100) for i in range(5)}
    weak = {f"c{i}": (0.5 + i / 100, 0.2 + i / 100) for i in range(5)}
    f = _csv(tmp_path, [*_rows("task1", "Dec", strong), *_rows("task1", "Cen", weak),
                        *_rows("tiny", "Dec", dict(list(strong.items())[:2])),
                        *_rows("tiny", "Cen", dict(list(weak.items())[:3]))])
    code = ("import sys\nfrom hddrl.cli import main\n"
            f"rc = main(['stats', 'compare', {str(f)!r}, '--a', 'Dec', '--b', 'Cen'])\n"
            "bad = [m for m in ('torch', 'mujoco', 'fastapi', 'sqlalchemy') if m in sys.modules]\n"
            "assert rc == 0 and not bad, (rc, bad)\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         timeout=120, check=True).stdout.splitlines()
    got = [json.loads(line) for line in out]
    assert [g["comparison"] for g in got] == ["task1", "tiny"]
    t1, tiny = got
    assert {"comparison", "n_a", "n_b", "probability_of_improvement", "ci", "p_value",
            "verdict", "runs_needed"} <= set(t1)
    assert (t1["n_a"], t1["n_b"], t1["probability_of_improvement"]) == (5, 5, 1.0)
    assert t1["p_value"] == pytest.approx(1 / 252) and t1["verdict"] == "supported"
    assert t1["runs_needed"] is None and t1["ci"][0] > 0.5
    assert (tiny["n_a"], tiny["n_b"], tiny["verdict"]) == (2, 3, "inconclusive")
    assert tiny["runs_needed"] >= 4


def test_lower_is_better_turns_the_claim_round(tmp_path: Path,
                                               capsys: pytest.CaptureFixture[str]) -> None:
    low = {f"a{i}": (1.0 + i, 2.0 + i) for i in range(6)}
    high = {f"b{i}": (10.0 + i, 20.0 + i) for i in range(6)}
    f = _csv(tmp_path, [*_rows("power", "A", low), *_rows("power", "B", high)])
    assert main(["stats", "compare", str(f), "--a", "A", "--b", "B"]) == 0
    assert json.loads(capsys.readouterr().out)["verdict"] == "contradicted"
    assert main(["stats", "compare", str(f), "--a", "A", "--b", "B", "--lower-is-better"]) == 0
    assert json.loads(capsys.readouterr().out)["verdict"] == "supported"


@pytest.mark.parametrize(("lines", "args", "message"), [
    (["x,A,1,s,0.5", "x,B,2,s,oops"], [], "line 3: score 'oops' is not a number"),
    (["x,A,1,s,0.5", "x,A,1,s,0.6", "x,B,2,s,0.1"], [], "second score on stratum s"),
    (["x,A,1,s,0.5", "x,B,2,s,0.1"], ["--b", "C"], "no row 'C'"),
    (["x,A,1,s,0.5", "x,A,1,t,0.5", "x,B,2,s,0.1"], [], "run 2 has no score on stratum t"),
    (["x,A,1,s,nan", "x,B,2,s,0.1"], [], "finite"),
])
def test_bad_input_is_one_line_naming_it(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                         lines: list[str], args: list[str],
                                         message: str) -> None:
    f = _csv(tmp_path, lines)
    argv = ["stats", "compare", str(f), "--a", "A", "--b", "B", *args]
    if "--b" in args:
        argv = ["stats", "compare", str(f), "--a", "A", *args]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1


def test_missing_columns_and_files(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    f = tmp_path / "bad.csv"
    f.write_text("row,run,score\nA,1,0.5\n")
    assert main(["stats", "compare", str(f), "--a", "A", "--b", "B"]) == 2
    assert "missing column(s) comparison, stratum" in capsys.readouterr().err
    assert main(["stats", "compare", str(tmp_path / "none.csv"), "--a", "A", "--b", "B"]) == 2
    assert "cannot read" in capsys.readouterr().err

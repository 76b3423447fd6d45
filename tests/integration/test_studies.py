"""Study files in a run: a tiny two-variant study of the coarse water dam break writes study.csv/json/md and a
run folder per variant; a second run keeps the finished runs; a variant folder holding only a checkpoint
continues from it, bit-identically; ``wcmps study STUDY.yaml`` on the command line."""

from __future__ import annotations

import csv
import json
import shutil

import numpy as np
import pytest

from wcmps_cli.io.checkpoint import list_checkpoints, read_checkpoint
from wcmps_cli.studies import load_study, run_study, study_runs

from ..helpers import WATER, run_cli

pytestmark = [pytest.mark.integration, pytest.mark.slow]

STUDY = f"""\
study: tiny
description: two CFL numbers on the coarse water dam break
base: {WATER}
set: [numerics.dl=0.0073, numerics.end_time=0.02, output.checkpoint_interval=0.01, output.keep_checkpoints=5]
variants:
  - name: cfl02
    label: "CFL 0.2"
  - name: cfl01
    set: [numerics.cfl=0.1]
columns: [max_density_deviation, energy_growth]
"""
COST = {"wall_seconds", "particle_steps_per_second"}  # the only columns that may differ between two runs


@pytest.fixture
def study_path(tmp_path):
    path = tmp_path / "tiny.yaml"
    path.write_text(STUDY)
    return path


def _run(path, out):
    log: list[str] = []
    rows, paths = run_study(path, out, log=log.append)
    return rows, paths, "\n".join(log)


def _same_rows(a: list[dict], b: list[dict], skip: set[str] = frozenset()) -> None:
    """Equal rows but for the cost columns and ``skip`` (NaN metrics, e.g. no Martin & Moyce point yet, compare
    equal)."""

    def text(rows):
        return [json.dumps({k: v for k, v in r.items() if k not in COST | skip}, sort_keys=True) for r in rows]

    assert text(a) == text(b)


def _close_rows(a: list[dict], b: list[dict], rel: float = 1e-9) -> None:
    """Rows equal but for the cost columns, floats to ``rel``: a Dask worker loads the step from numba's cache, and
    cached and freshly compiled code of the same source can differ in the last bits (1e-15 here), which an exact
    restart does not cover; a wrong restart moves the metrics far more than ``rel``."""
    assert len(a) == len(b)
    for ra, rb in zip(a, b):
        assert set(ra) == set(rb)
        for k, va in ra.items():
            if k in COST:
                continue
            vb = rb[k]
            if isinstance(va, float) and isinstance(vb, float):
                assert va == pytest.approx(vb, rel=rel, abs=1e-300, nan_ok=True), k
            else:
                assert va == vb, k


def test_study_writes_tables_and_run_folders_and_keeps_finished_runs(study_path, tmp_path):
    out = tmp_path / "out"
    rows, paths, log = _run(study_path, out)
    assert {p.name for p in paths} >= {"study.csv", "study.json", "study.md"}
    assert [r["run"] for r in rows] == ["cfl02", "cfl01"] and [r["label"] for r in rows] == ["CFL 0.2", "cfl01"]
    for r in rows:
        assert r["status"] == "completed" and r["escaped"] == 0 and r["steps"] > 0
        summary = json.loads((out / r["run"] / "summary.json").read_text())
        assert summary["status"] == "completed" and summary["simulated_time"] == pytest.approx(0.02)
        assert (out / r["run"] / "case.yaml").is_file() and list_checkpoints(out / r["run"] / "checkpoints")
        assert summary["step_plan"]["codes"]["viscous"] == "uniform"
    assert rows[1]["steps"] > rows[0]["steps"]  # half the CFL number: more steps
    assert json.loads((out / "study.json").read_text()) == json.loads(json.dumps(rows))
    with (out / "study.csv").open() as f:
        assert [r["run"] for r in csv.DictReader(f)] == ["cfl02", "cfl01"]
    md = (out / "study.md").read_text()
    assert md.startswith("# tiny") and "cfl01" in md and "max_density_deviation" in md
    assert "completed earlier" not in log

    summaries = {r["run"]: (out / r["run"] / "summary.json").read_bytes() for r in rows}
    again, _, log = _run(study_path, out)
    assert "cfl02: completed earlier, kept" in log and "cfl01: completed earlier, kept" in log
    assert {r["run"]: (out / r["run"] / "summary.json").read_bytes() for r in again} == summaries  # not rerun
    _same_rows(again, rows)


def test_variant_folder_with_only_a_checkpoint_continues_from_it(study_path, tmp_path):
    """The fresh run checkpoints at t = 0.01 s (checkpoint_interval); a study folder holding just that checkpoint
    for one variant continues it to the same final state, bit for bit, and the other variant runs afresh."""
    fresh = tmp_path / "fresh"
    rows, _, _ = _run(study_path, fresh)
    mid = next(
        p for p in list_checkpoints(fresh / "cfl01" / "checkpoints") if read_checkpoint(p).t == pytest.approx(0.01)
    )
    resumed = tmp_path / "resumed"
    (resumed / "cfl01" / "checkpoints").mkdir(parents=True)
    shutil.copy(mid, resumed / "cfl01" / "checkpoints" / mid.name)

    rows2, _, log = _run(study_path, resumed)
    assert f"cfl01: continuing from t = 0.01 s (step {read_checkpoint(mid).step:,d})" in log
    assert "cfl02: continuing" not in log and "completed earlier" not in log
    a = read_checkpoint(list_checkpoints(fresh / "cfl01" / "checkpoints")[-1])
    b = read_checkpoint(list_checkpoints(resumed / "cfl01" / "checkpoints")[-1])
    assert a.step == b.step and a.t == b.t == pytest.approx(0.02)
    for name in ("x", "v", "p", "pid"):
        assert np.array_equal(getattr(a.state, name), getattr(b.state, name)), name
    _same_rows(rows2, rows)  # the same metrics, health and dt statistics: they travelled with the checkpoint


def test_continued_run_reports_the_time_step_statistics_of_the_whole_run(study_path, tmp_path):
    fresh = tmp_path / "fresh"
    rows, _, _ = _run(study_path, fresh)
    mid = next(
        p for p in list_checkpoints(fresh / "cfl01" / "checkpoints") if read_checkpoint(p).t == pytest.approx(0.01)
    )
    (tmp_path / "resumed" / "cfl01" / "checkpoints").mkdir(parents=True)
    shutil.copy(mid, tmp_path / "resumed" / "cfl01" / "checkpoints" / mid.name)
    rows2, _, _ = _run(study_path, tmp_path / "resumed")
    assert rows2[1]["mean_dt"] == rows[1]["mean_dt"]


def test_study_of_resolutions_names_a_run_per_spacing(tmp_path):
    path = tmp_path / "res.yaml"
    path.write_text(
        STUDY.replace("columns:", "resolutions: [0.0146, 0.0073]\ncolumns:")
        .replace("set: [numerics.cfl=0.1]", "set: [numerics.cfl=0.1, numerics.end_time=0.004]")
        .replace("numerics.end_time=0.02", "numerics.end_time=0.004")
    )
    names = [r.name for r in study_runs(load_study(path), path)]
    assert names == ["cfl02_dl0.0146", "cfl02_dl0.0073", "cfl01_dl0.0146", "cfl01_dl0.0073"]
    rows, _, _ = _run(path, tmp_path / "out")
    assert [r["run"] for r in rows] == names and [r["dl"] for r in rows] == [0.0146, 0.0073] * 2
    assert all((tmp_path / "out" / n / "summary.json").is_file() for n in names)
    assert all("selfconv_front" in r and "selfconv_height" in r for r in rows)  # each variant against its finest
    assert not (tmp_path / "out" / "cfl02").exists()  # no resolution figure for this benchmark: no empty folder


def test_cli_study_file(study_path, tmp_path):
    out = tmp_path / "cli"
    r = run_cli("study", str(study_path), "--out", str(out))
    assert r.returncode == 0, r.stderr
    assert "Traceback" not in r.stderr
    assert "| cfl02" in r.stdout and "| cfl01" in r.stdout  # the markdown table on stdout
    assert "study tiny: 2 runs" in r.stderr and "wrote " in r.stderr
    assert (out / "study.md").is_file() and (out / "cfl01" / "summary.json").is_file()
    bad = run_cli("study", str(study_path), "--dl", "0.01,0.005", "--out", str(tmp_path / "bad"))
    assert bad.returncode == 2 and "--dl applies to a case file" in bad.stderr
    r = run_cli("validate", str(study_path))
    assert r.returncode == 0 and "ok (study, 2 runs)" in r.stdout


@pytest.mark.slow
def test_a_study_on_a_local_dask_cluster_resumes_an_interrupted_run(tmp_path):
    """Two Dask workers run the variants; a run folder left with a checkpoint (its worker died) continues from it."""
    pytest.importorskip("distributed")
    from wcmps_cli.studies import dask_runner, run_study

    path = tmp_path / "dask.yaml"
    path.write_text(
        f"study: dask\nbase: {WATER}\nset: [numerics.dl=0.0146, numerics.end_time=0.02, output.frame_interval=null,"
        " output.checkpoint_interval=0.01]\nvariants:\n  - {name: a}\n  - {name: b, set: [numerics.cfl=0.1]}\n"
    )
    direct, _ = run_study(path, tmp_path / "direct", log=lambda m: None)
    # an interrupted run: only its first checkpoint is left in the folder
    interrupted = tmp_path / "dask_out" / "b" / "checkpoints"
    interrupted.mkdir(parents=True)
    first = sorted((tmp_path / "direct" / "b" / "checkpoints").glob("checkpoint_*.h5"))[0]
    assert read_checkpoint(first).t == pytest.approx(0.01)
    shutil.copy(first, interrupted / first.name)
    lines: list[str] = []
    rows, _ = run_study(path, tmp_path / "dask_out", log=lines.append, run_all=dask_runner(workers=2, log=lines.append))
    assert any("2 runs on 2 Dask workers" in m for m in lines)
    assert "continuing from t = 0.01" in (tmp_path / "dask_out" / "b" / "log.txt").read_text()
    _close_rows(rows, direct)  # the resumed run ends where the uninterrupted one did


def test_a_study_that_lowers_the_column_scores_it_against_ritter_and_says_why_not_martin_moyce(tmp_path):
    """The issue's study, short: the base case's column (n^2 = 2) and a column 0.1 m high (n^2 = 0.68), the analysis
    section left as the base case's.  The low column reports no Martin & Moyce or Koshizuka & Oka figure, says why
    in summary.json and log.txt (one line each) and in the table, and is compared with Ritter's front of its own
    depth; the high column keeps every reference."""
    path = tmp_path / "heights.yaml"
    path.write_text(
        f"study: heights\nbase: {WATER}\nset: [numerics.dl=0.0073, numerics.end_time=0.05]\nvariants:\n"
        "  - {name: high}\n  - {name: low, set: ['geometry.blocks.0.hi=[0.146, 0.1]']}\n"
        "columns: [front_rms_martin_moyce, height_rms_martin_moyce, front_speed_over_ritter, metrics_skipped]\n"
    )
    rows, _, _ = _run(path, tmp_path / "out")
    high, low = rows
    assert "front_rms_martin_moyce" in high and "front_speed_over_ritter" in high and "metrics_skipped" not in high
    assert not any("martin_moyce" in k or "koshizuka_oka" in k for k in low)
    assert low["metrics_skipped"] == "front_*_martin_moyce; front_*_koshizuka_oka; height_*_martin_moyce"
    assert 0.0 < low["front_speed_over_ritter"] < 1.0 and low["front_minus_ritter_max_over_H0"] < 0.01
    summary = json.loads((tmp_path / "out" / "low" / "summary.json").read_text())
    assert set(summary["metrics_skipped"]) == {"front_*_martin_moyce", "front_*_koshizuka_oka", "height_*_martin_moyce"}
    assert "this column has n^2 = 0.685" in summary["metrics_skipped"]["front_*_martin_moyce"]
    assert summary["notes"] == [
        "analysis.column_height = 0.292 m contradicts the scene: the height of geometry.blocks.0 ('column') is 0.1 m; "
        "the run uses the scene's value"
    ]
    assert json.loads((tmp_path / "out" / "high" / "summary.json").read_text())["metrics_skipped"] == {}
    log = (tmp_path / "out" / "low" / "log.txt").read_text()
    assert log.count("metrics skipped: front_*_martin_moyce: Martin & Moyce (1952) Table 2") == 1
    md = (tmp_path / "out" / "study.md").read_text()
    low_line = next(line for line in md.splitlines() if line.startswith("| low"))
    assert low_line.split(" | ")[5:7] == ["skipped", "skipped"]  # the two Martin & Moyce columns

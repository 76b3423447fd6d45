"""The command line in process (click's CliRunner): shipped cases by name, validate of every shipped file, schema
check, info, compare of checkpoints, and the force budget of a checkpoint."""

from __future__ import annotations

import dataclasses

import pytest
from click.testing import CliRunner

from wcmps_cli.cli import main
from wcmps_cli.config import load_case
from wcmps_cli.io.checkpoint import write_checkpoint
from wcmps_cli.runner import Run

from ..helpers import EROSIONAL, PARTICLE_BED, ROOT, case_files, coarse_case, study_files

pytestmark = pytest.mark.integration


def invoke(*args: str):
    return CliRunner().invoke(main, list(args))


@pytest.mark.no_step
def test_cases_lists_the_shipped_cases_and_studies():
    r = invoke("cases")
    assert r.exit_code == 0, r.output
    names = {line.strip() for line in r.output.splitlines()[1:]}
    assert {"dambreak_water", "studies/stress_suite"} <= names
    assert names >= {p.stem for p in (ROOT / "cases").glob("*.yaml")}


@pytest.mark.no_step
def test_validate_every_shipped_file_and_by_name():
    files = [str(p) for p in case_files() + study_files()]
    r = invoke("validate", *files)
    assert r.exit_code == 0, r.output
    assert r.output.count(": ok") == len(files)
    assert "warning" not in r.output  # every shipped analysis section agrees with its geometry
    r = invoke("validate", "dambreak_water", "stress_suite")  # shipped names resolve
    assert r.exit_code == 0 and "dambreak_water: ok" in r.output and "stress_suite: ok (study" in r.output


@pytest.mark.no_step
def test_validate_warns_of_an_analysis_section_that_contradicts_the_geometry(tmp_path):
    """A column changed with --set, or in a study's variants, and analysis.column_height left: a warning, exit 0."""
    r = invoke("validate", "dambreak_water", "--set", "geometry.blocks.0.hi=[0.146, 0.1]")
    assert r.exit_code == 0 and "dambreak_water: ok" in r.output
    assert (
        "dambreak_water: warning: analysis.column_height = 0.292 m contradicts the scene: the height of "
        "geometry.blocks.0 ('column') is 0.1 m; the run uses the scene's value"
    ) in r.output
    study = tmp_path / "heights.yaml"
    study.write_text(
        f"study: heights\nbase: {ROOT / 'cases' / 'dambreak_water.yaml'}\nresolutions: [0.0146, 0.0073]\nvariants:\n"
        "  - {name: high}\n  - {name: low, set: ['geometry.blocks.0.hi=[0.146, 0.1]']}\n"
    )
    r = invoke("validate", str(study))
    assert r.exit_code == 0 and "ok (study, 4 runs)" in r.output
    assert r.output.count("warning") == 1 and "variant 'low': warning: analysis.column_height" in r.output
    r = invoke("validate", str(study), "--set", "analysis.column_height=null")  # left to the scene: no warning
    assert r.exit_code == 0 and "warning" not in r.output


@pytest.mark.no_step
def test_schema_check():
    r = invoke("schema", "--check", "--out", str(ROOT / "schemas" / "case.schema.json"))
    assert r.exit_code == 0, r.output


@pytest.mark.no_step
def test_info_reports_lattice_sound_speed_and_dt():
    r = invoke("info", str(ROOT / "cases" / "dambreak_water.yaml"), "--set", "numerics.dl=0.0073")
    assert r.exit_code == 0, r.output
    for word in ("case        dambreak_water", "fluid", "n0, lambda", "c0          23.94 m/s", "dt ", "steps "):
        assert word in r.output, word


@pytest.fixture(scope="module")
def checkpoints(tmp_path_factory):
    """Two copies of a checkpoint of the coarse dam break at t = 4 ms, and one with a velocity changed."""
    folder = tmp_path_factory.mktemp("ck")
    run = Run(coarse_case("numerics.end_time=0.01", "output.frame_interval=null"))
    run.run(until=0.004)
    ck = run.checkpoint()
    for name in "abcd":
        (folder / name).mkdir()
    a = write_checkpoint(folder / "a" / "checkpoint_000000001.h5", ck)
    b = write_checkpoint(folder / "b" / "checkpoint_000000001.h5", ck)
    state = dataclasses.replace(ck.state, v=ck.state.v.copy())
    state.v[0, 0] += 1e-12
    c = write_checkpoint(folder / "c" / "checkpoint_000000001.h5", dataclasses.replace(ck, state=state))
    stress = dataclasses.replace(ck.state, stress=ck.state.stress + 1.0)
    d = write_checkpoint(folder / "d" / "checkpoint_000000001.h5", dataclasses.replace(ck, state=stress))
    return a, b, c, d


@pytest.mark.slow
def test_compare_checkpoints(checkpoints):
    a, b, c, _ = checkpoints
    r = invoke("compare", str(a), str(b))
    assert r.exit_code == 0 and "bit-identical" in r.output and "not bit-identical" not in r.output
    r = invoke("compare", str(a.parent), str(b.parent))  # folders: their newest checkpoint
    assert r.exit_code == 0, r.output
    r = invoke("compare", str(a), str(c))
    assert r.exit_code == 1 and "v      DIFFERENT" in r.output and "not bit-identical" in r.output


@pytest.mark.slow
def test_compare_sees_the_stress(checkpoints):
    a, _, _, d = checkpoints
    r = invoke("compare", str(a), str(d))
    assert r.exit_code == 1


@pytest.mark.slow
def test_budget_of_a_checkpoint(checkpoints):
    a, *_ = checkpoints
    r = invoke("budget", str(a), "--x-max", "0.1")
    assert r.exit_code == 0, r.output
    assert "particles of water with" in r.output and "Fx = " in r.output
    r = invoke("budget", str(a))  # all the water: its own viscous pairs only dissipate
    assert r.exit_code == 0, r.output
    line = next(x for x in r.output.splitlines() if x.split()[:3] == ["viscous", "from", "water"])
    assert float(line.split("P =")[1].split()[0]) < 0.0, line
    r = invoke("budget", str(a.parent), "--x-max", "0.1")  # a run folder: its newest checkpoint
    assert r.exit_code == 0 and "particles of water with" in r.output, r.output
    r = invoke("budget", str(a), "--material", "mud")
    assert r.exit_code != 0 and "--material 'mud'" in r.output


@pytest.mark.slow
def test_the_budget_of_water_over_a_mobile_bed_has_the_wall_functions_line(tmp_path):
    """The bed-shear wall function (E5) is a line of the region's budget: it holds the water back (-x) and does
    negative work on it; the surface grains' share goes to the sediment's budget (the bed's grains moving as
    particles, E3: under the bed load, E7, every grain is held and the hold takes that share)."""
    sets = ["numerics.dl=0.01", "numerics.end_time=0.4", "output.frame_interval=null", PARTICLE_BED]
    case = load_case(EROSIONAL, sets)
    run = Run(case)
    run.run(until=0.3)
    path = write_checkpoint(tmp_path / "checkpoint_000000001.h5", run.checkpoint())
    lines = {}
    for material in ("water", "pvc_bed"):
        r = invoke("budget", str(path), "--material", material, "--x-min", "1.0")
        assert r.exit_code == 0, r.output
        lines[material] = next(x for x in r.output.splitlines() if x.split()[:2] == ["bed", "shear"])
    fx = {m: float(line.split("Fx =")[1].split()[0]) for m, line in lines.items()}
    assert fx["water"] < 0.0 < fx["pvc_bed"] <= -fx["water"]  # the held grains' share is the hold's
    assert float(lines["water"].split("P =")[1].split()[0]) < 0.0

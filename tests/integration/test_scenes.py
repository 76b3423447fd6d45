"""Scenes a user builds: obstacles inside the tank, gauges in the case, the preview; checked on states whose answer
is known (a tank at rest: hydrostatic pressure, the water level, the force on the walls)."""

from __future__ import annotations

import numpy as np
import pytest

from wcmps_cli.cli import main
from wcmps_cli.codes import Kind
from wcmps_cli.config import load_case
from wcmps_cli.geometry.scene import build_scene, estimate_counts
from wcmps_cli.io.checkpoint import read_checkpoint, write_checkpoint
from wcmps_cli.runner import Run

from ..helpers import CASES, HYDROSTATIC

pytestmark = pytest.mark.integration

RHO, G, H, W = 1000.0, 9.81, 0.2, 0.1  # the hydrostatic tank: 0.1 m wide, 0.2 m of water
GAUGES = (
    "gauges=[{name: level, kind: surface_elevation, x: 0.05}, {name: p_mid, kind: pressure, point: [0.05, 0.1]},"
    " {name: p_wall, kind: pressure, segment: [[0.0025, 0.05], [0.0025, 0.15]]},"
    " {name: u_mid, kind: velocity, point: [0.05, 0.1]}, {name: f_bottom, kind: force, wall: bottom},"
    " {name: f_left, kind: force, wall: left}, {name: top, kind: front, material: water}]"
)


def test_an_obstacle_is_a_wall_row_around_ghosts_and_carves_the_blocks():
    case = load_case(CASES / "dambreak_obstacle.yaml")
    state = build_scene(case)
    (ob,) = case.geometry.obstacles
    inside = np.all((state.x > np.array(ob.lo)) & (state.x < np.array(ob.hi)), axis=1)
    kinds = set(state.kind[inside].tolist())
    assert kinds == {int(Kind.WALL), int(Kind.GHOST)}  # no material inside it
    outer = inside & (state.kind == Kind.WALL)
    assert outer.sum() == 4 * 12 - 4  # the outer row of a 12 x 12 lattice square
    est = estimate_counts(case)
    assert abs(est["total"] - state.n) < 0.05 * state.n


def test_a_block_crossing_an_obstacle_loses_the_particles_inside_it():
    base = load_case(HYDROSTATIC, ["numerics.dl=0.01"])
    holed = load_case(HYDROSTATIC, ["numerics.dl=0.01", "geometry.obstacles=[{lo: [0.03, 0.05], hi: [0.07, 0.09]}]"])
    n_base = build_scene(base).n_material
    n_holed = build_scene(holed).n_material
    assert n_base - n_holed == 4 * 4  # a 4 x 4 lattice square carved out


@pytest.mark.slow
def test_gauges_in_a_tank_at_rest(tmp_path):
    case = load_case(
        HYDROSTATIC,
        ["numerics.dl=0.01", "numerics.end_time=0.6", "analysis.settle_time=0.4", "output.frame_interval=null", GAUGES],
    )
    run = Run(case)
    run.run()
    d = run.gauges.series()
    late = d["t"] > 0.4
    assert abs(np.nanmean(d["level"][late]) - H) < 0.5 * 0.01  # within dl/2 of the water surface
    assert np.nanmean(d["p_mid"][late]) == pytest.approx(RHO * G * (H - 0.1), rel=0.05)
    assert np.nanmean(d["p_wall"][late]) == pytest.approx(RHO * G * (H - 0.1), rel=0.08)
    assert np.nanmax(np.abs(d["u_mid_u"][late])) < 0.02 and np.nanmax(np.abs(d["u_mid_v"][late])) < 0.02
    assert np.nanmean(d["f_bottom"][late]) == pytest.approx(RHO * G * H * W, rel=0.05)  # the weight
    assert np.nanmean(d["f_left"][late]) == pytest.approx(0.5 * RHO * G * H**2, rel=0.1)
    paths = run.gauges.write(tmp_path)
    header = paths[0].read_text().splitlines()[0]
    assert "level [m]" in header and "p_mid [Pa]" in header and "u_mid_u [m/s]" in header and "f_left [N/m]" in header
    assert paths[1].is_file()


@pytest.mark.slow
def test_a_gauge_is_compared_with_its_reference_and_survives_a_restart(tmp_path):
    ref = tmp_path / "level.csv"
    ref.write_text("# a made-up record: the still water level\nt,h\n0.3,0.2\n0.4,0.2\n0.5,0.2\n")
    g = f"gauges=[{{name: level, kind: surface_elevation, x: 0.05, reference: {{file: {ref}, value_column: h}}}}]"
    case = load_case(HYDROSTATIC, ["numerics.dl=0.01", "numerics.end_time=0.5", "output.frame_interval=null", g])
    first = Run(case)
    first.run(until=0.25)
    path = write_checkpoint(tmp_path / "ck.h5", first.checkpoint())
    first.run()
    second = Run(case, checkpoint=read_checkpoint(path))
    second.run()
    assert second.gauges.rows == first.gauges.rows  # the rows before the checkpoint travelled with it
    m = second.metrics()
    assert m["gauge_level_points"] == 3 and m["gauge_level_rms"] < 0.01


def test_bad_gauges_are_located_messages(tmp_path):
    from click.testing import CliRunner

    twice = "gauges=[{name: a, kind: front, material: water}, {name: a, kind: front, material: water}]"
    bad = {
        "gauges=[{name: a, kind: front, material: mud}]": "gauges.0 ('a').material: unknown material 'mud'",
        "gauges=[{name: a, kind: pressure, point: [5.0, 0.1]}]": "gauges.0 ('a'): the point [5.0, 0.1] is outside",
        twice: "gauges.1 ('a'): the name is used by an earlier gauge",
        "gauges=[{name: a, kind: force, wall: top}]": "the tank has no top wall",
        "gauges=[{name: a, kind: pressure}]": "give either point or segment",
        "gauges=[{name: a, kind: level, x: 0.05}]": "gauges.0",
    }
    for override, message in bad.items():
        r = CliRunner().invoke(main, ["validate", str(HYDROSTATIC), "--set", override])
        assert r.exit_code == 2 and message in r.output and "Traceback" not in r.output, (override, r.output)
    missing = "gauges=[{name: a, kind: bed_elevation, x: 0.05, reference: {file: nowhere.csv, value_column: h}}]"
    r = CliRunner().invoke(main, ["run", str(HYDROSTATIC), "--set", missing, "--out", str(tmp_path / "r")])
    assert r.exit_code == 2 and "gauges.0.reference ('a'): cannot read" in r.output and "Traceback" not in r.output


def test_bad_obstacles_and_polygons_are_located_messages():
    from click.testing import CliRunner

    bad = {
        "geometry.obstacles=[{polygon: [[0.0, 0.0], [0.05, 0.05], [0.05, 0.0], [0.0, 0.05]]}]": "intersects itself",
        "geometry.obstacles=[{lo: [0.05, 0.1], hi: [0.2, 0.2]}]": "is outside the domain",
        "geometry.obstacles=[{lo: [0.05, 0.1], hi: [0.055, 0.2]}]": "thinner than two particle spacings",
        "geometry.blocks.0.polygon=[[0.0, 0.0], [0.1, 0.0], [0.0, 0.1]]": "give either lo and hi",
        "geometry.blocks=[{material: water, polygon: [[0.0, 0.0], [0.5, 0.0], [0.0, 0.1]]}]": "outside the domain",
    }
    for override, message in bad.items():
        r = CliRunner().invoke(main, ["validate", str(HYDROSTATIC), "--set", override])
        assert r.exit_code == 2 and message in r.output and "Traceback" not in r.output, (override, r.output)
    overlap = (
        "geometry.blocks=[{material: water, lo: [0.0, 0.0], hi: [0.1, 0.1]},"
        " {material: water, polygon: [[0.0, 0.05], [0.1, 0.05], [0.05, 0.15]]}]"
    )
    r = CliRunner().invoke(main, ["info", str(HYDROSTATIC), "--set", overlap])
    assert r.exit_code == 2 and "overlaps geometry.blocks.0" in r.output and "Traceback" not in r.output


def test_preview_writes_the_particles_by_kind(tmp_path):
    from click.testing import CliRunner

    r = CliRunner().invoke(main, ["preview", str(CASES / "dambreak_obstacle.yaml"), "--out", str(tmp_path)])
    assert r.exit_code == 0, r.output
    assert (tmp_path / "preview.vtu").stat().st_size > 0 and (tmp_path / "preview.png").stat().st_size > 0
    assert "wall" in r.output and "ghost" in r.output


def test_a_particle_set_from_csv_or_vtu_is_the_scene_it_was_written_from(tmp_path):
    from wcmps_cli.io.vtu import write_frame

    heap = CASES / "granular_heap_steep.yaml"
    s = build_scene(load_case(heap, ["numerics.dl=0.005"]))
    m = s.kind < 2
    np.savetxt(tmp_path / "grains.csv", s.x[m], delimiter=",", header="# written by a test\nx,y", comments="")
    write_frame(tmp_path / "grains.vtu", s.x[m], {"pid": s.pid[m]})
    for name in ("grains.csv", "grains.vtu"):
        case = load_case(
            heap,
            [
                "numerics.dl=0.005",
                "geometry.blocks=[]",
                f"geometry.particles=[{{material: beads, file: {tmp_path / name}}}]",
            ],
        )
        s2 = build_scene(case)
        assert np.array_equal(_rows_sorted(s2.x[s2.kind < 2].round(6)), _rows_sorted(s.x[m].round(6))), name
        assert s2.n == s.n and estimate_counts(case)["material"] == int(m.sum())


def _rows_sorted(xy):
    """The (x, y) rows in lexicographic order (pairs kept together)."""
    return xy[np.lexsort((xy[:, 1], xy[:, 0]))]


def test_a_particle_set_file_is_relative_to_the_case_file(tmp_path, monkeypatch):
    """Given a case in one folder naming its particle file relatively, it loads from any working directory."""
    import shutil

    heap = CASES / "granular_heap_steep.yaml"
    s = build_scene(load_case(heap, ["numerics.dl=0.005"]))
    m = s.kind < 2
    (tmp_path / "case").mkdir()
    np.savetxt(tmp_path / "case" / "grains.csv", s.x[m], delimiter=",", header="x,y", comments="")
    shutil.copy(heap, tmp_path / "case" / "heap.yaml")
    monkeypatch.chdir(tmp_path)  # not the case's folder
    case = load_case(
        tmp_path / "case" / "heap.yaml",
        ["numerics.dl=0.005", "geometry.blocks=[]", "geometry.particles=[{material: beads, file: grains.csv}]"],
    )
    assert case.geometry.particles[0].file == str(tmp_path / "case" / "grains.csv")
    assert int((build_scene(case).kind < 2).sum()) == int(m.sum())


def test_a_particle_set_that_cannot_be_read_or_leaves_the_domain_is_a_message(tmp_path):
    from click.testing import CliRunner

    (tmp_path / "far.csv").write_text("x,y\n5.0,0.01\n")
    (tmp_path / "bad.csv").write_text("a,b\n1,2\n")
    for f, message in (
        ("nowhere.csv", "cannot read particles"),
        ("bad.csv", "a CSV needs columns x and y"),
        ("far.csv", "lie outside the domain"),
    ):
        r = CliRunner().invoke(
            main, ["info", str(HYDROSTATIC), "--set", f"geometry.particles=[{{material: water, file: {tmp_path / f}}}]"]
        )
        assert r.exit_code == 2 and message in r.output and "Traceback" not in r.output, (f, r.output)


def test_a_particle_set_is_read_once_while_its_file_is_unchanged(tmp_path):
    """The scene, the memory estimate and c0 all ask for the set: one read, unless the file changes."""
    import os

    from wcmps_cli.geometry import scene

    path = tmp_path / "grains.csv"
    path.write_text("x,y\n0.01,0.02\n0.03,0.02\n")
    first = scene.read_particle_set(str(path), "here")
    assert scene.read_particle_set(str(path), "here") is first and not first.flags.writeable
    path.write_text("x,y\n0.01,0.02\n0.03,0.02\n0.05,0.02\n")
    os.utime(path, ns=(0, 10**9 + os.stat(path).st_mtime_ns))  # a later time stamp even on a coarse clock
    again = scene.read_particle_set(str(path), "here")
    assert len(again) == 3 and again is not first

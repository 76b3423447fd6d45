"""VTU frames and the PVD collection: read back every frame, check times and fields."""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET

import meshio
import numpy as np
import pytest

from wcmps_cli.io.vtu import FrameWriter, pvd_text, read_pvd

from ..helpers import run_cli

pytestmark = pytest.mark.integration

FIELDS = {"velocity", "pressure", "density", "kind", "phase", "pid"}


@pytest.mark.slow
def test_pvd_lists_every_frame_with_its_time(tmp_path, water_run_args):
    out = tmp_path / "run"
    # reordered every 5 steps: the frames still list the particles by id
    args = ("numerics.end_time=0.03", "output.frame_interval=0.01", "numerics.reorder_interval=5")
    r = run_cli(*water_run_args(out, *args))
    assert r.returncode == 0, r.stderr
    pvd = out / "frames" / "frames.pvd"
    assert ET.parse(pvd).getroot().get("type") == "Collection"
    entries = read_pvd(pvd)
    assert [t for t, _ in entries] == pytest.approx([0.0, 0.01, 0.02, 0.03], abs=1e-15)
    n = json.loads((out / "summary.json").read_text())["particles"]["total"]
    sizes = []
    for k, (_, name) in enumerate(entries):
        path = pvd.parent / name
        mesh = meshio.read(path)
        assert mesh.points.shape == (n, 3) and np.all(mesh.points[:, 2] == 0.0)
        assert set(mesh.point_data) == FIELDS
        assert np.array_equal(mesh.point_data["pid"], np.arange(n))
        assert mesh.point_data["velocity"].shape == (n, 3)
        assert np.all(np.isfinite(mesh.point_data["pressure"]))
        rho = mesh.point_data["density"]
        fluid = mesh.point_data["kind"] == 0
        if k == 0:
            assert np.all(np.isnan(rho))  # no number density before the first step
        else:
            # n*/n0 <= 1 + max_density_deviation; free-surface rows have a truncated kernel (n* < n0)
            assert np.all((rho[fluid] > 0.0) & (rho[fluid] < 1200.0))
            assert abs(np.median(rho[fluid]) / 1000.0 - 1.0) < 0.02
        sizes.append(path.stat().st_size)
    assert b'compressor="vtkZLibDataCompressor"' in (pvd.parent / entries[-1][1]).read_bytes()[:2000]
    print(f"\nbytes per particle per frame: {np.mean(sizes) / n:.1f} ({n} particles, {len(sizes)} frames)")


def test_extra_fields_and_atomic_collection(tmp_path):
    """A scene's extra per-particle fields land in the frame; the collection is rewritten per frame."""
    w = FrameWriter(tmp_path)
    x = np.random.default_rng(1).random((50, 2))
    w.write(0.5, 10, x, {"strain_rate": np.arange(50.0)})
    w.write(1.0, 20, x, {"strain_rate": np.arange(50.0)})
    assert read_pvd(w.pvd) == [(0.5, "frame_000000010.vtu"), (1.0, "frame_000000020.vtu")]
    assert np.array_equal(meshio.read(tmp_path / "frame_000000020.vtu").point_data["strain_rate"], np.arange(50.0))
    assert not list(tmp_path.glob(".*.tmp"))
    resumed = FrameWriter(tmp_path, t_resume=0.5)  # a restart from t = 0.5 s drops the later listing
    assert resumed.entries == [(0.5, "frame_000000010.vtu")]


def test_pvd_text_round_trip(tmp_path):
    entries = [(0.0, "a.vtu"), (0.1, "b.vtu"), (1 / 3, "c.vtu")]
    (tmp_path / "x.pvd").write_text(pvd_text(entries))
    assert read_pvd(tmp_path / "x.pvd") == entries

"""The steady-transport analysis (analysis kind sheet_flow_transport): the bed-load laws, the sheet thickness, the
Shields number of the scene and which references apply."""

from __future__ import annotations

import numpy as np
import pytest

from wcmps_cli.analysis.benchmarks.sheet_flow_transport import (
    MPM,
    WONG_PARKER,
    SheetFlowTransportProbe,
    equilibrium_froude,
    sheet_thickness,
    transport_law,
)
from wcmps_cli.config import load_case
from wcmps_cli.geometry.scene import build_scene
from wcmps_cli.state import from_arrays

from ..helpers import ROOT

pytestmark = pytest.mark.unit

CHANNEL = ROOT / "cases" / "sheet_flow_channel.yaml"


def test_bed_load_laws():
    assert transport_law(0.2, MPM) == pytest.approx(8.0 * 0.153**1.5)
    assert transport_law(0.2, WONG_PARKER) == pytest.approx(3.97 * 0.1505**1.5)
    assert transport_law(0.04, MPM) == 0.0 and transport_law(0.049, WONG_PARKER) == 0.0
    assert transport_law(0.5, WONG_PARKER) < transport_law(0.5, MPM)  # the correction roughly halves MPM


def test_sheet_thickness_counts_the_rows_of_moving_sediment():
    dl = 0.005
    y = (np.arange(10) + 0.5) * dl
    c = np.array([0.58] * 6 + [0.2, 0.01, 0.0, 0.0])  # bed in rows 0-5, a dilute row 6, a trace in row 7
    u = np.array([0.0, 0.0, 0.0, 0.01, 0.05, 0.2, 0.4, 0.5, 0.0, 0.0])
    # the surface grains: row 7, 0.5 m/s; rows holding sediment (c > 5 % of 0.58): 0-6; above 10 % of 0.5: 5, 6
    assert sheet_thickness(y, u, c, 0.58, 0.1, dl) == pytest.approx(2 * dl)
    assert sheet_thickness(y, u, c, 0.58, 0.5, dl) == pytest.approx(1 * dl)
    assert sheet_thickness(y, np.where(y > 0.03, u, 0.0), c, 0.58, 0.1, dl) == pytest.approx(1 * dl)  # row 6
    assert sheet_thickness(y, np.zeros(10), c, 0.58, 0.1, dl) == 0.0


def test_the_channel_is_the_scene_of_its_references():
    probe = SheetFlowTransportProbe(load_case(CHANNEL))
    assert probe.theta == pytest.approx(0.5, rel=1e-5) and probe.depth == pytest.approx(0.2)
    assert probe.skipped == {} and probe.froude == pytest.approx(0.90, abs=0.01)
    low = SheetFlowTransportProbe(load_case(CHANNEL, ["gravity=[0.009270, -9.809996]"]))
    assert low.theta == pytest.approx(0.1, rel=1e-4) and set(low.skipped) == {"*_sumer"}
    still = SheetFlowTransportProbe(load_case(CHANNEL, ["gravity=[0.0, -9.81]"]))
    assert set(still.skipped) == {"*", "*_mpm", "*_wong_parker", "*_sumer"} and still.metrics() == {}


def test_fluxes_of_a_uniform_stream():
    """Every particle at u: q = (volume per unit width) u, for the grains their volume fraction of it."""
    case = load_case(CHANNEL, ["analysis.average_from=0.0"])
    probe = SheetFlowTransportProbe(case)
    s = build_scene(case)
    s = from_arrays(s.x, s.kind, s.phase, np.where((s.kind < 2)[:, None], [0.2, 0.0], 0.0))
    for t in (0.0, 0.5, 1.0):
        probe.sample(t, s)
    m = probe.metrics()
    assert m["q_w"] == pytest.approx(0.2 * 0.2) and m["depth_averaged_velocity"] == pytest.approx(0.2)
    assert m["froude_number"] == pytest.approx(0.2 / np.sqrt(9.81 * 0.2), rel=1e-4)
    assert m["q_s"] == pytest.approx(0.58 * 0.03 * 0.2)
    assert m["phi"] == pytest.approx(m["q_s"] / np.sqrt(0.54 * 9.81 * 0.0035**3), rel=1e-3)
    assert m["q_s_change"] == 0.0 and m["phi_ratio_mpm"] == pytest.approx(m["phi"] / m["phi_mpm"])
    pr = probe.profiles()
    assert np.nanmax(pr["c"]) == pytest.approx(0.58) and np.nanmax(pr["u_grain"]) == pytest.approx(0.2)


def test_the_laws_are_left_out_of_supercritical_flow():
    """Above Fr = 1 a mobile bed forms antidunes: the channel at H = 5 cm and theta = 0.5 (Fr 1.3) is not scored."""
    # by hand: u* = sqrt(9.81 x 0.2 x 0.004725) = 0.09629 m/s, U = u* ln(11 x 0.2 / 0.0105) / 0.41 = 1.2552 m/s,
    # sqrt(g cos(beta) H) = 1.4007 m/s
    assert equilibrium_froude(0.2, 0.004725, 9.81, 0.0105) == pytest.approx(0.8961, abs=2e-4)
    shallow = ["domain.hi=[0.4, 0.12]", "geometry.blocks.1.hi=[0.4, 0.08]", "gravity=[0.185409, -9.808248]"]
    probe = SheetFlowTransportProbe(load_case(CHANNEL, shallow))
    assert probe.theta == pytest.approx(0.5, rel=1e-5) and probe.froude == pytest.approx(1.33, abs=0.01)
    assert set(probe.skipped) == {"*_mpm", "*_wong_parker", "*_sumer"}
    assert "supercritical" in probe.skipped["*_mpm"]


def test_the_sub_grid_bed_load_is_counted_in_the_flux_and_the_sheet():
    """Under a bed load (model E7) the grains are held: the flux is the mean of the load's faces (times phi_s),
    the sheet the mean depth of the strips that carry one, and the bed's Shields number E2's over the wet strips."""
    case = load_case(CHANNEL, ["analysis.average_from=0.0", "materials.pvc_bed.erosion.bed_load=sheet"])
    probe = SheetFlowTransportProbe(case)
    s = build_scene(case)
    s = from_arrays(s.x, s.kind, s.phase, np.zeros_like(s.x))  # every particle at rest
    n_strips = 80  # 0.4 m / 5 mm
    load = np.zeros((n_strips, 2))
    load[:, 0] = 2e-4  # every face carries 2e-4 m^2/s of bed
    load[::2, 1] = 0.005  # half the strips carry a sheet 5 mm deep
    pair = np.zeros((n_strips, 2), np.int64)
    pair[:10] = -1  # ten strips without water on their bed: left out of the bed's Shields number
    theta = np.where(np.arange(n_strips) < 10, 9.0, 0.3)
    fields = {"bed_load": load, "strip_theta": theta, "strip_pair": pair}
    for t in (0.0, 0.5, 1.0):
        probe.sample(t, s, fields=fields)
    m = probe.metrics()
    assert m["q_bed_load"] == pytest.approx(0.58 * 2e-4) and m["q_s"] == pytest.approx(m["q_bed_load"])
    assert m["sheet_thickness_over_d"] == pytest.approx(0.005 / 0.0035)
    assert m["shields_number_bed_shear"] == pytest.approx(0.3)
    empty = {"bed_load": np.zeros((0, 2)), "strip_theta": np.zeros(0), "strip_pair": np.zeros((0, 2), np.int64)}
    plain = SheetFlowTransportProbe(load_case(CHANNEL, ["analysis.average_from=0.0"]))
    for t in (0.0, 1.0):
        plain.sample(t, s, fields=empty)  # a run without erosion terms: nothing to add
    assert plain.metrics()["q_s"] == 0.0 and plain.metrics()["shields_number_bed_shear"] == 0.0

"""A benchmark scores a run only against a reference that applies to it (analysis/applicability.py).

For each analysis kind: a scene changed the way a study or ``--set`` changes it is either rescaled (the
dimensionless reference with the scene's own quantities) or its metrics are left out with the reason; the
analysis section's stated values that contradict the geometry are reported and the geometry's are used.
The probes are fed synthetic samples (no time stepping)."""

from __future__ import annotations

import fnmatch
import math

import numpy as np
import pytest

from wcmps_cli.analysis import references
from wcmps_cli.analysis.applicability import SceneValue, find_column, layers_problems
from wcmps_cli.analysis.registry import analysis_conflicts, make_probe
from wcmps_cli.analysis.study import markdown_table, skipped_column
from wcmps_cli.config import load_case

from ..helpers import CASES, COLLAPSE, EROSIONAL, HYDROSTATIC, PARTICLE_BED, POISEUILLE, STUDIES, TWO_LAYER, WATER

pytestmark = pytest.mark.unit

G = 9.81
HEAP = CASES / "granular_heap_at_rest.yaml"


def reported_skipped(probe, metrics: dict) -> list[str]:
    """Metrics reported although their pattern is skipped (must be none)."""
    return [k for k in metrics if any(fnmatch.fnmatchcase(k, p) for p in probe.skipped)]


# --------------------------------------------------------------------------- the helper
def test_a_stated_value_is_used_where_the_scene_agrees_and_the_scenes_where_it_does_not():
    agree = SceneValue("column_height", 0.29200000000000004, 0.292, 0.003)
    assert agree.value == 0.292 and not agree.contradicts and agree.conflict() is None
    differ = SceneValue("column_height", 0.1, 0.292, 0.003, "the height of geometry.blocks.0 ('column')")
    assert differ.value == 0.1 and differ.contradicts
    assert differ.conflict() == (
        "analysis.column_height = 0.292 m contradicts the scene: the height of geometry.blocks.0 ('column') is "
        "0.1 m; the run uses the scene's value"
    )
    assert SceneValue("x", None, 0.3, 0.01).value == 0.3  # the scene cannot say: the stated value
    assert SceneValue("x", 0.2, None, 0.01).value == 0.2  # not stated: the scene's


# the references a shipped case leaves out by design: a heap under water is measured for rest only (its slope and
# stress references are for one dry material)
SHIPPED_SKIPS = {"granular_heap_under_water": {"slope_minus_friction_deg", "*_l2_rel"}}


def test_the_shipped_cases_are_the_scenes_their_references_describe():
    """Nothing skipped but what SHIPPED_SKIPS names, and no contradiction, on any shipped case."""
    for path in sorted(CASES.glob("*.yaml")):
        case = load_case(path)
        probe = make_probe(case)
        if probe is not None:
            assert set(probe.skipped) == SHIPPED_SKIPS.get(path.stem, set()), path.name
            assert analysis_conflicts(case) == [], path.name


def test_scene_forms():
    col, problems = find_column(load_case(WATER))
    assert col.width == 0.146 and col.height == 0.292 and problems == []
    _, problems = find_column(
        load_case(WATER, ["geometry.blocks.0.lo=[0.1, 0.0]", "geometry.blocks.0.hi=[0.246, 0.292]"])
    )
    assert problems and "does not stand on the floor against the back wall" in problems[0]
    _, problems = find_column(load_case(WATER, ["gravity=[1.0, -9.81]"]))
    assert problems == ["gravity is [1, -9.81] m/s^2, not vertical and downwards"]
    assert layers_problems(load_case(HYDROSTATIC)) == []
    narrow = layers_problems(load_case(HYDROSTATIC, ["geometry.blocks.0.hi=[0.05, 0.2]"]))
    assert narrow and "does not fill the tank's width" in narrow[0]


# --------------------------------------------------------------------------- dam_break
def dam_break_rows(probe, front, height, t_end: float = 0.2, dt: float = 0.002):
    t = np.arange(0.0, t_end + 0.5 * dt, dt)
    probe.rows = [(ti, front(ti), height(ti)) for ti in t]
    return probe.metrics()


@pytest.mark.parametrize("height", [0.2, 0.1])
def test_a_lower_water_column_is_scored_against_ritter_with_its_own_depth_not_martin_moyce(height):
    """The issue's study: a lower column than n^2 = 2 has no Martin & Moyce or Koshizuka & Oka reference; its front
    is compared with Ritter's a + 2 sqrt(g H0) t, H0 the scene's."""
    case = load_case(WATER, ["numerics.dl=0.0073", f"geometry.blocks.0.hi=[0.146, {height}]"])
    assert analysis_conflicts(case) == [
        f"analysis.column_height = 0.292 m contradicts the scene: the height of geometry.blocks.0 ('column') is "
        f"{height:g} m; the run uses the scene's value"
    ]
    probe = make_probe(case)
    assert (probe.a, probe.h0) == (0.146, height)
    assert set(probe.skipped) == {"front_*_martin_moyce", "front_*_koshizuka_oka", "height_*_martin_moyce"}
    n2 = f"n^2 = {height / 0.146:.3g}"
    assert all(n2 in why and "n^2 = H0/a = 2" in why for why in probe.skipped.values())
    c = 2.0 * math.sqrt(G * height)
    m = dam_break_rows(probe, lambda t: 0.146 + 0.6 * c * t, lambda t: height)  # a front at 0.6 of Ritter's speed
    assert reported_skipped(probe, m) == [] and not any("martin_moyce" in k or "koshizuka" in k for k in m)
    assert m["front_speed_over_ritter"] == pytest.approx(0.6, rel=1e-9)
    assert m["front_over_ritter"] == pytest.approx(0.6, rel=1e-9)
    assert m["front_minus_ritter_max_over_H0"] < 0.0


def test_an_n2_column_of_another_size_is_compared_with_martin_moyce_in_its_own_units():
    """Rescaled: a 0.1 m x 0.2 m column (n^2 = 2) that follows Martin & Moyce's Z(T) with a = 0.1 m has no error."""
    case = load_case(WATER, ["numerics.dl=0.0073", "geometry.blocks.0.hi=[0.1, 0.2]"])
    probe = make_probe(case)
    assert probe.skipped == {} and (probe.a, probe.h0) == (0.1, 0.2)
    a = 0.1
    ref = references.load("martin_moyce_1952_surge_front_n2eq2_table2").columns
    tt, zz = np.r_[0.0, ref["T"]] / math.sqrt(2 * G / a), np.r_[1.0, ref["Z"]]
    m = dam_break_rows(probe, lambda t: a * np.interp(t, tt, zz), lambda t: 0.2, t_end=float(tt[-1]), dt=1e-4)
    assert m["front_rms_martin_moyce"] < 1e-3 and m["front_points_martin_moyce"] >= 10
    assert "front_rms_koshizuka_oka" in m and "height_rms_martin_moyce" in m and "front_speed_over_ritter" in m


def test_a_dam_break_scene_that_is_no_column_collapse_has_no_reference():
    case = load_case(
        WATER, ["numerics.dl=0.0073", "geometry.obstacles=[{name: step, lo: [0.3, 0.0], hi: [0.4, 0.05]}]"]
    )
    probe = make_probe(case)
    assert set(probe.skipped) == {
        "front_*_martin_moyce",
        "front_*_koshizuka_oka",
        "height_*_martin_moyce",
        "front_*ritter*",
    }
    assert all("an obstacle stands in the tank (step)" in why for why in probe.skipped.values())
    m = dam_break_rows(probe, lambda t: 0.146 + t, lambda t: 0.292)
    assert m == {}


# --------------------------------------------------------------------------- granular_collapse
def collapse_metrics(probe, li: float, hi: float, runout: float):
    probe.rows = [(0.0, li, hi, 0.0), (0.5, li * (1 + runout), 0.9 * hi, 0.0), (1.0, li * (1 + runout), 0.9 * hi, 0.0)]
    return probe.metrics()


def test_a_taller_granular_column_is_scored_against_the_laws_at_its_own_aspect_ratio():
    """geometry.blocks.0.hi changed, analysis not: a = 2 from the scene; Lajeunesse's R = 1.8 a at a = 2, Lube's
    1.2 a (a < 1.8) and 1.9 a^(2/3) (a >= 2.8) have no row there: skipped."""
    case = load_case(
        COLLAPSE, ["geometry.blocks.0.hi=[0.1, 0.2]", "domain.hi=[0.6, 0.25]", "geometry.gate.height=0.22"]
    )
    assert [m.split(":")[0] for m in analysis_conflicts(case)] == [
        "analysis.column_height = 0.06 m contradicts the scene"
    ]
    probe = make_probe(case)
    assert (probe.li, probe.hi) == (0.1, 0.2) and probe.tc == pytest.approx(math.sqrt(0.2 / G))
    assert list(probe.skipped) == ["runout_*lube*"]
    assert "no Lube2005 law of R holds at a = H_i/L_i = 2" in probe.skipped["runout_*lube*"]
    m = collapse_metrics(probe, 0.1, 0.2, runout=3.0)
    assert reported_skipped(probe, m) == [] and "runout_error_lube" not in m
    assert m["aspect_ratio"] == 2.0 and m["runout_R_lajeunesse_1.8a"] == pytest.approx(3.6)
    assert m["runout_error_lajeunesse"] == pytest.approx(abs(3.0 - 3.6) / 3.6)
    # H_f/L_i = a^0.3333 for a >= 0.7 (Lajeunesse, as tabulated): the deposit height against 2^0.3333 L_i
    h_law = 2**0.3333 * 0.1
    assert m["final_height_error_lajeunesse"] == pytest.approx(abs(0.18 - h_law) / h_law)


def test_the_grain_layer_runout_ends_where_the_deposit_is_no_thicker_than_a_grain():
    """A deposit 2 grains thick to x = 0.2 m, then a film of half a grain to 0.24 m and a stray grain pile at
    0.28 m: runout_R follows the particles (here the series' front), runout_R_grain_layer stops at 0.2 m."""
    case = load_case(COLLAPSE, ["numerics.dl=0.0005"])
    probe = make_probe(case)
    d = probe.grain_d
    assert d == case.materials["beads"].rheology.grain_diameter
    x = 0.5 * (probe.edges[1:] + probe.edges[:-1])
    h = np.where(x < 0.2, 2 * d, np.where(x < 0.24, 0.5 * d, 0.0))
    h[np.argmin(abs(x - 0.28))] = 3 * d  # beyond the film: not part of the deposit followed from the back wall
    probe.final = h
    assert probe.layer_edge(h, d) == pytest.approx(0.2, abs=1e-12)
    m = collapse_metrics(probe, 0.1, 0.06, runout=1.4)
    assert m["runout_R"] == pytest.approx(1.4)
    assert m["runout_R_grain_layer"] == pytest.approx(1.0)
    no_grains = load_case(
        COLLAPSE,
        ["materials.beads.rheology={model: herschel_bulkley, consistency: 1.0, yield_stress: {friction_angle: 22.0}}"],
    )
    assert "runout_R_grain_layer" not in collapse_metrics(make_probe(no_grains), 0.1, 0.06, runout=1.4)


def test_a_sweep_of_collapses_writes_its_deposits_scaled_by_the_column_and_by_the_final_extent(tmp_path):
    """Two columns (a = 0.6 and 2): each final deposit, a wedge from h = H_f at the back wall to 0 at L_f, is
    written as x/L_i, h/L_i and x/L_f, h/H_f; the wedges of both then end at x/L_f = 1 from h/H_f = 1."""
    tall = ["geometry.blocks.0.hi=[0.1, 0.2]", "domain.hi=[0.6, 0.25]", "geometry.gate.height=0.22"]
    probes = [make_probe(load_case(COLLAPSE, sets)) for sets in ([], tall)]
    for pr, lf, hf in zip(probes, (0.2, 0.4), (0.05, 0.1)):
        x = 0.5 * (pr.edges[1:] + pr.edges[:-1]) - pr.x0
        pr.final = np.clip(hf * (1.0 - x / lf), 0.0, None)
        pr.rows = [(1.0, lf, hf, 0.0)]
    paths = type(probes[0]).variants_figure(probes, ["low", "tall"], tmp_path)
    assert [p.name for p in paths] == ["granular_collapse_deposits.csv", "granular_collapse_deposits.png"]
    rows = np.genfromtxt(paths[0], delimiter=",", skip_header=2, dtype=None, encoding="utf-8")
    for label, a, lf, hf in (("low", 0.6, 0.2, 0.05), ("tall", 2.0, 0.4, 0.1)):
        r = rows[rows["f0"] == label]
        assert np.allclose(r["f1"], a)
        x_li, h_li, x_lf, h_hf = (np.array(r[f"f{k}"], float) for k in (2, 3, 4, 5))
        assert np.allclose(h_hf[x_lf < 1.0], 1.0 - x_lf[x_lf < 1.0]) and np.all(h_hf[x_lf >= 1.0] == 0.0)
        assert np.allclose(x_li * 0.1, x_lf * lf) and np.allclose(h_li * 0.1, h_hf * hf)  # L_i = 0.1 m


def test_a_granular_column_whose_gate_is_not_at_its_face_has_no_law():
    case = load_case(COLLAPSE, ["geometry.blocks.0.hi=[0.06, 0.06]"])  # the gate stays at x = 0.1
    probe = make_probe(case)
    assert set(probe.skipped) == {"runout_*lajeunesse*", "runout_*lube*", "final_height_error_lajeunesse"}
    assert all("the gate (x = 0.1 m) is not at the column's face (x = 0.06 m)" in w for w in probe.skipped.values())
    m = collapse_metrics(probe, 0.06, 0.06, runout=1.0)
    assert reported_skipped(probe, m) == [] and m["runout_R"] == pytest.approx(1.0)


# --------------------------------------------------------------------------- erosional_dam_break
def erosional_metrics(probe, front_fraction: float, scour: float = 0.001):
    t = np.linspace(0.0, 1.0, 201)
    ritter = probe.ritter_speed * t
    probe.rows = [(ti, front_fraction * r, r, scour, 100, 200, 0.0, 0.0, 0.0) for ti, r in zip(t, ritter)]
    return probe.metrics()


DEEPER = ["geometry.blocks.1.hi=[1.0, 0.25]", "geometry.gate.height=0.25"]  # 0.2 m of water over the bed
COARSE_REFERENCE = ["analysis.reference_cells=200"]  # the two-layer model on a coarse grid: a fast band


def test_a_deeper_reservoir_is_scored_against_ritter_with_its_own_depth():
    case = load_case(EROSIONAL, [*DEEPER, *COARSE_REFERENCE])
    assert [m.split(":")[0] for m in analysis_conflicts(case)] == ["analysis.water_depth = 0.1 m contradicts the scene"]
    probe = make_probe(case)
    assert probe.h0 == pytest.approx(0.2) and probe.ritter_speed == pytest.approx(2 * math.sqrt(G * 0.2))
    assert probe.skipped == {} and probe.bed_thickness == 0.05 and probe.gate_x == 1.0
    m = erosional_metrics(probe, 0.5)
    assert m["front_over_ritter_t0.5"] == pytest.approx(0.5) and m["front_speed_over_ritter"] == pytest.approx(0.5)


def test_a_wall_floor_has_no_scour_and_water_downstream_no_ritter_front():
    from wcmps_cli.studies import load_study, study_runs

    path = STUDIES / "erosion_terms.yaml"
    (wall,) = [r.case for r in study_runs(load_study(path), path) if r.variant == "wall_floor"]
    assert wall.analysis.bed_thickness is None and analysis_conflicts(wall) == []
    probe = make_probe(wall)
    assert probe.bed_thickness == 0.0 and probe.h0 == pytest.approx(0.1)
    assert set(probe.skipped) == {"scour_at_gate_*", "*reference*"}
    assert probe.skipped["scour_at_gate_*"] == "the scene has no sediment bed"
    assert probe.skipped["*reference*"].startswith("the scene has no sediment bed (the two-layer model's")
    m = erosional_metrics(probe, 0.6)
    assert reported_skipped(probe, m) == [] and m["front_over_ritter_t1"] == pytest.approx(0.6)
    assert "scour_at_gate" not in probe.convergence_series()
    stated = load_case(EROSIONAL, wall_overrides())
    assert analysis_conflicts(stated)[0].startswith("analysis.bed_thickness = 0.05 m contradicts the scene")
    wet = load_case(
        EROSIONAL,
        [
            "geometry.blocks=[{name: bed, material: pvc_bed, lo: [0.0, 0.0], hi: [2.5, 0.05]}, "
            "{name: reservoir, material: water, lo: [0.0, 0.05], hi: [1.0, 0.15]}, "
            "{name: tail, material: water, lo: [1.1, 0.05], hi: [2.5, 0.07]}]"
        ],
    )
    probe = make_probe(wet)
    assert list(probe.skipped) == ["front_*ritter*", "*reference*"]
    assert all("water lies downstream of the dam" in why for why in probe.skipped.values())
    m = erosional_metrics(probe, 0.5)
    assert reported_skipped(probe, m) == [] and not any("ritter" in k for k in m)
    assert m["scour_at_gate_m_t0.5"] == pytest.approx(0.001)


def test_the_two_layer_band_scores_the_front_the_scour_and_the_level_at_the_gate():
    probe = make_probe(load_case(EROSIONAL, COARSE_REFERENCE))
    assert probe.skipped == {}
    band = erosional_metrics(probe, 0.5, scour=0.005)
    for t in (0.25, 0.5, 1):
        lo, hi = (band[f"front_over_ritter_reference_{e}_t{t:g}"] for e in ("lo", "hi"))
        assert 0.3 < lo < hi < 1.0  # Ritter's front runs ahead of any mobile bed's
        scour = [band[f"scour_at_gate_{w}reference_{e}_m_t{t:g}"] for w in ("", "static_bed_") for e in ("lo", "hi")]
        assert 0.0 < scour[0] < scour[1] and scour[0] < scour[2] and scour[1] < scour[3]  # the sheet's grains count
        lo, hi = (band[f"surface_at_gate_reference_{e}_m_t{t:g}"] for e in ("lo", "hi"))
        assert 0.3 * probe.h0 < lo <= hi < 0.5 * probe.h0  # about Ritter's 4 h0/9 at the dam
    lo, hi = band["front_over_ritter_reference_lo_t0.5"], band["front_over_ritter_reference_hi_t0.5"]
    for front, off in ((0.5 * (lo + hi), 0.0), (lo - 0.1, -0.1), (hi + 0.2, 0.2)):
        m = erosional_metrics(probe, front, scour=0.5 * (band["scour_at_gate_reference_lo_m_t0.5"] + 1e-3))
        assert m["front_over_ritter_outside_reference_t0.5"] == pytest.approx(off, abs=1e-12)
        assert m["front_over_ritter_reference_lo_t0.5"] == lo  # the band is the scene's, not the run's
        below = m["scour_at_gate_m_t0.5"] - m["scour_at_gate_reference_lo_m_t0.5"]
        assert m["scour_at_gate_outside_reference_m_t0.5"] == pytest.approx(below) and below < 0.0
    shut = make_probe(load_case(EROSIONAL, [*COARSE_REFERENCE, "geometry.gate.start_time=100"]))
    assert not any("reference" in k for k in erosional_metrics(shut, 0.0))  # no band before the dam opens
    c_f = probe.cfg.reference_bed_friction
    assert band["reference_sheet_coefficient_hi"] / band["reference_sheet_coefficient_lo"] == pytest.approx(
        c_f[1] / c_f[0]
    )


def test_the_bed_shear_laws_band_lies_below_the_frictionless_one_and_needs_the_law():
    probe = make_probe(load_case(EROSIONAL, COARSE_REFERENCE))
    assert probe.roughness == pytest.approx(3 * 0.0035)  # k_s = 3 d, the case's bed-shear law
    m = erosional_metrics(probe, 0.5)
    for e in ("lo", "hi"):  # each end (one m) slower with the friction, and slower in time
        law = [m[f"front_over_ritter_log_law_reference_{e}_t{t:g}"] for t in (0.25, 0.5, 0.75, 1)]
        free = [m[f"front_over_ritter_reference_{e}_t{t:g}"] for t in (0.25, 0.5, 0.75, 1)]
        assert all(a < b for a, b in zip(law, free)), (law, free)
        assert all(a > b for a, b in zip(law, law[1:])), law
    lo, hi = (m[f"front_over_ritter_log_law_reference_{e}_t1"] for e in ("lo", "hi"))
    assert lo < hi < 0.5  # the run's front here (0.5) lies above this band at 1 s, by:
    assert m["front_over_ritter_outside_log_law_reference_t1"] == pytest.approx(0.5 - hi, abs=1e-12)
    assert m["scour_at_gate_log_law_reference_hi_m_t1"] > m["scour_at_gate_log_law_reference_lo_m_t1"] > 0.0
    bare = make_probe(load_case(EROSIONAL, [*COARSE_REFERENCE, "materials.pvc_bed.erosion.bed_shear=false"]))
    assert list(bare.skipped) == ["*log_law_reference*"] and "bed_shear" in bare.skipped["*log_law_reference*"]
    m = erosional_metrics(bare, 0.5)
    assert reported_skipped(bare, m) == [] and "front_over_ritter_reference_lo_t1" in m
    assert not any("log_law" in k for k in m)
    off = make_probe(load_case(EROSIONAL, [*COARSE_REFERENCE, "analysis.reference_bed_shear_law=false"]))
    assert off.skipped == {} and not any("log_law" in k for k in erosional_metrics(off, 0.5))


def test_each_band_says_what_the_erosion_costs_its_front_against_the_same_model_over_a_fixed_bed():
    """The two-layer model over a bed that cannot erode (m = 0), with each band's friction: the band's own
    mobile/fixed-bed front ratio, and the run's front over the fixed bed's, while the fixed-bed wave is inside the
    domain."""
    probe = make_probe(load_case(EROSIONAL, COARSE_REFERENCE))
    slow, fast = erosional_metrics(probe, 0.3), erosional_metrics(probe, 0.6)
    for t in ("t0.25", "t0.5", "t0.75"):
        free = [fast[f"mobile_over_fixed_bed_front_reference_{e}_{t}"] for e in ("lo", "hi")]
        law = [fast[f"mobile_over_fixed_bed_front_log_law_reference_{e}_{t}"] for e in ("lo", "hi")]
        assert 0.0 < free[0] <= free[1] < 1.0 and 0.0 < law[0] <= law[1] <= 1.0, (free, law)  # erosion slows it
        assert free[1] < law[0], (free, law)  # and costs less where the bed's friction holds both fronts back
        for which in ("", "log_law_"):  # the run's front against the fixed bed's: proportional to the run's
            key = f"front_over_{which}fixed_bed_reference_{t}"
            assert fast[key] == pytest.approx(2.0 * slow[key], rel=1e-12)
            assert fast[key] > fast[f"front_over_ritter_{t}"]  # the fixed-bed model's front is behind Ritter's
    # without friction the fixed-bed wave reaches the end of the domain (2.5 m) before 1 s: no ratio then
    assert "mobile_over_fixed_bed_front_reference_lo_t1" not in fast and "front_over_fixed_bed_reference_t1" not in fast
    assert "mobile_over_fixed_bed_front_log_law_reference_lo_t1" in fast


def test_the_band_needs_a_bed_of_grains_with_a_friction_angle_and_scales_with_the_depth():
    newtonian = ["materials.pvc_bed.rheology={model: newtonian, viscosity: 1.0}", PARTICLE_BED]  # no friction angle
    plain = load_case(EROSIONAL, [*COARSE_REFERENCE, *newtonian])
    probe = make_probe(plain)
    assert list(probe.skipped) == ["*reference*"] and "has no friction angle" in probe.skipped["*reference*"]
    m = erosional_metrics(probe, 0.5)
    assert reported_skipped(probe, m) == [] and "front_over_ritter_t0.5" in m and "scour_at_gate_m_t0.5" in m
    # frictionless, the model has no length but h0: front/Ritter does not change with the depth (before the walls)
    base = erosional_metrics(make_probe(load_case(EROSIONAL, COARSE_REFERENCE)), 0.5)
    deep = make_probe(load_case(EROSIONAL, [*COARSE_REFERENCE, *DEEPER]))
    deeper = erosional_metrics(deep, 0.5)
    for e in ("lo", "hi"):
        assert deeper[f"front_over_ritter_reference_{e}_t0.25"] == pytest.approx(
            base[f"front_over_ritter_reference_{e}_t0.25"],
            rel=0.06,  # 4 % apart on the coarse grid
        )
    assert deeper["scour_at_gate_reference_hi_m_t0.25"] > 1.5 * base["scour_at_gate_reference_hi_m_t0.25"]


def wall_overrides() -> list[str]:
    """The erosional case over a wall floor at the bed top, analysis section kept (bed_thickness 0.05 stated)."""
    return [
        "domain.lo=[0.0, 0.05]",
        "materials={water: {density: 1000.0, rheology: {model: newtonian, viscosity: 1.0e-3}}}",
        "geometry.blocks=[{name: reservoir, material: water, lo: [0.0, 0.05], hi: [1.0, 0.15]}]",
    ]


# --------------------------------------------------------------------------- hydrostatic, two_layer_rest
def rest_rows(probe, n_cols: int):
    probe.rows = [(t, 0.02, *([0.01] * (n_cols - 2))) for t in np.linspace(0.0, 1.0, 11)]
    return probe.metrics()


def test_hydrostatic_pressure_takes_the_scenes_depth_and_needs_water_filling_the_tank():
    deeper = make_probe(load_case(HYDROSTATIC, ["geometry.blocks.0.hi=[0.1, 0.25]"]))
    assert deeper.surface == 0.25 and deeper.skipped == {}
    assert "pressure_l2_rel" in rest_rows(deeper, 3)
    narrow = make_probe(load_case(HYDROSTATIC, ["geometry.blocks.0.hi=[0.05, 0.2]"]))
    assert list(narrow.skipped) == ["pressure_l2_rel*"]
    assert "does not fill the tank's width" in narrow.skipped["pressure_l2_rel*"]
    m = rest_rows(narrow, 3)
    assert reported_skipped(narrow, m) == [] and set(m) == {"max_speed", "max_speed_over_sqrt_gH"}


def test_two_layer_pressure_takes_the_scenes_bed_top_and_needs_the_bed_under_the_water():
    thick = make_probe(load_case(TWO_LAYER, ["geometry.blocks.0.hi=[0.1, 0.15]", "geometry.blocks.1.lo=[0.0, 0.15]"]))
    assert thick.skipped == {} and thick.bed_top == 0.15
    p0 = thick.reference_pressure(np.array([0.0]))[0]
    assert p0 == pytest.approx(1000.0 * G * 0.05 + 1313.2 * G * 0.15)
    upside_down = make_probe(
        load_case(
            TWO_LAYER,
            [
                "geometry.blocks=[{name: water, material: water, lo: [0.0, 0.0], hi: [0.1, 0.1]}, "
                "{name: bed, material: pvc_bed, lo: [0.0, 0.1], hi: [0.1, 0.2]}]"
            ],
        )
    )
    assert upside_down.skipped == {
        "pressure_l2_rel*": "the sediment does not lie under the water (the reference is a sediment layer at rest "
        "under a water layer)"
    }
    m = rest_rows(upside_down, 6)
    assert reported_skipped(upside_down, m) == [] and "max_speed_sediment" in m


# --------------------------------------------------------------------------- granular_heap, bingham_poiseuille
def test_a_heap_takes_its_materials_friction_angle_and_without_one_has_no_slope_reference():
    changed = load_case(HEAP, ["analysis.friction_angle=20.9", "materials.beads.rheology.mu_s=0.5"])
    assert analysis_conflicts(changed)[0].startswith("analysis.friction_angle = 20.9 deg contradicts the scene")
    probe = make_probe(changed)
    assert probe.phi == pytest.approx(math.degrees(math.atan(0.5))) and probe.skipped == {}
    frictionless = load_case(
        HEAP, ["materials.beads.rheology={model: herschel_bulkley, consistency: 1.5, yield_stress: {cohesion: 10.0}}"]
    )
    probe = make_probe(frictionless)
    assert list(probe.skipped) == ["slope_minus_friction_deg"]
    probe.rows = [(0.0, 0.0, 0.0, 0.0, 15.0), (1.0, 0.0, 0.0, 0.0, 15.0)]
    m = probe.metrics()
    assert reported_skipped(probe, m) == [] and m["slope_deg_final"] == 15.0


def test_a_poiseuille_section_outside_the_slug_has_no_profile_reference():
    case = load_case(POISEUILLE, ["analysis.x_hi=0.07"])
    (msg,) = analysis_conflicts(case)
    assert "is not inside the slug" in msg
    probe = make_probe(case)
    assert set(probe.skipped) == {"u_*", "plug_*"}
    probe.rows = [(0.2, 0.0, 0.0, 0.0)]
    probe.profile = (np.linspace(-0.009, 0.009, 10), np.full(10, 0.02))
    assert probe.metrics() == {"particles_in_section": 10, "t_nu_over_h2": pytest.approx(2.0)}
    assert make_probe(load_case(POISEUILLE)).skipped == {}


# --------------------------------------------------------------------------- study tables
def test_a_study_table_marks_the_metrics_a_run_left_out():
    rows = [
        {"run": "high", "front_rms_martin_moyce": 0.05},
        {"run": "low", **skipped_column({"metrics_skipped": {"front_*_martin_moyce": "n^2 = 0.685"}})},
    ]
    assert rows[1]["metrics_skipped"] == "front_*_martin_moyce"
    table = markdown_table(rows, ["run", "front_rms_martin_moyce", "other"])
    assert table.splitlines()[2:] == ["| high | 0.05 |  |", "| low | skipped |  |"]


def test_energy_columns_give_the_numerical_share_only_where_the_run_dissipated():
    from wcmps_cli.analysis.study import NUMERICAL_SHARE, energy_columns

    assert energy_columns({"energy": {"shares": {"numerical": 0.158, "viscous": 0.97}}}) == {NUMERICAL_SHARE: 0.158}
    assert energy_columns({"energy": {"shares": {}}}) == {}  # nothing dissipated: no shares
    assert energy_columns({}) == {}  # a summary without a budget


def test_both_study_tables_carry_the_numerical_share():
    """The variant table (studies.study_row) and the resolution table (analysis.study.table_rows) take the column
    from a run's summary."""
    from wcmps_cli.analysis.study import NUMERICAL_SHARE, table_rows
    from wcmps_cli.studies import StudyRun, study_row

    summary = {
        "dl": 0.0025, "particles": {"total": 100}, "steps": 10, "mean_dt": 1e-4, "wall_seconds": 1.0,
        "particle_steps_per_second": 1e3, "status": "completed", "metrics": {"runout_R": 1.0},
        "time_step": {"mean_dt": 1e-4, "viscous_limited_fraction": 0.0},
        "energy": {"shares": {"numerical": 0.158}},
    }  # fmt: skip
    run = StudyRun("a", "a", "a", load_case(COLLAPSE))
    assert study_row(run, summary)[NUMERICAL_SHARE] == 0.158
    assert table_rows([summary], [{}])[0][NUMERICAL_SHARE] == 0.158

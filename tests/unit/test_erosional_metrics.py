"""The erosional dam break's bed-shape metric (analysis/benchmarks/erosional_dam_break.bed_rises): 0 for a flat bed
and for a scour that climbs back monotonically, the mounds' height otherwise, small steps left out."""

from __future__ import annotations

import numpy as np
import pytest

from wcmps_cli.analysis.benchmarks.erosional_dam_break import bed_rises

pytestmark = pytest.mark.unit

DL = 0.005


def test_a_flat_bed_and_a_monotone_scour_have_no_rises():
    assert bed_rises(np.full(20, 0.05), DL / 2) == 0.0
    scour = np.concatenate([np.linspace(0.045, 0.05, 8), np.full(12, 0.05)])  # the reference's shape behind its front
    assert bed_rises(scour, DL / 2) == 0.0
    assert bed_rises(np.array([0.05, 0.045, 0.045, 0.05, 0.05]), DL / 2) == 0.0  # one notch: its climb out
    assert bed_rises(np.array([0.05]), DL / 2) == 0.0


def test_mounds_count_their_height_and_small_steps_do_not():
    bed = np.full(30, 0.05)
    bed[5:7] += DL  # two mounds one spacing high
    bed[20:22] += DL
    assert bed_rises(bed, DL / 2) == pytest.approx(2 * DL)
    after_scour = bed.copy()
    after_scour[:3] -= DL  # a scour at the dam: its climb is not counted, the mounds still are
    assert bed_rises(after_scour, DL / 2) == pytest.approx(2 * DL)
    assert bed_rises(np.where(bed > 0.05, 0.05 + 0.2 * DL, 0.05), DL / 2) == 0.0  # below the step: noise

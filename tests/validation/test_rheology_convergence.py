"""Face no-slip walls on the Bingham Poiseuille flow: the error is no longer the dl/2 wall offset, and it
falls as dl is halved (three implicit runs, one at dl = 1 mm)."""

from __future__ import annotations

import pytest

from wcmps_cli.config import load_case
from wcmps_cli.runner import Run

from ..helpers import POISEUILLE

pytestmark = [pytest.mark.validation, pytest.mark.slow]


def test_face_noslip_moves_the_wall_to_the_face_and_converges():
    """With boundary velocities continued through u = 0 at the face (geometry.walls.slip: no_slip_face)
    the Bingham profile error is no longer set by the dl/2 wall offset: it must be well below the
    offset-dominated error of plain no-slip and fall as dl is halved."""

    def l2(*extra):
        run = Run(
            load_case(POISEUILLE, ["numerics.viscous_integration=implicit", "output.frame_interval=null", *extra])
        )
        run.run()
        return run.metrics()

    plain = l2("geometry.walls.slip=no_slip")  # the wall-row condition (no longer the default)
    face = l2("geometry.walls.slip=no_slip_face")
    fine = l2("geometry.walls.slip=no_slip_face", "numerics.dl=0.001")
    assert face["u_l2_rel"] < 0.25 * plain["u_l2_rel"]
    assert fine["u_l2_rel"] < face["u_l2_rel"]
    assert fine["plug_width_error"] < face["plug_width_error"] < plain["plug_width_error"]

"""The wheel carries what an installed wcmps needs: every shipped case and study file, the reference data."""

from __future__ import annotations

import subprocess
import sys
import zipfile

import pytest

from ..helpers import CASES, ROOT

pytestmark = [pytest.mark.integration, pytest.mark.slow, pytest.mark.no_step]


def test_the_wheel_ships_the_cases_and_the_reference_data(tmp_path):
    # pip builds in an isolated environment with the build backend pyproject.toml asks for (from the registry)
    cmd = [sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", str(tmp_path), str(ROOT)]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    if r.returncode != 0 and ("Could not find a version" in r.stderr or "connection" in r.stderr.lower()):
        pytest.skip(f"the build backend cannot be fetched here: {r.stderr.strip()[-200:]}")
    assert r.returncode == 0, r.stderr
    (wheel,) = tmp_path.glob("wcmps-*.whl")
    names = set(zipfile.ZipFile(wheel).namelist())
    for case in CASES.rglob("*.yaml"):
        assert f"wcmps_cli/data/cases/{case.relative_to(CASES).as_posix()}" in names, case.name
    for csv in (ROOT / "wcmps_cli" / "data" / "reference").glob("*.csv"):
        assert f"wcmps_cli/data/reference/{csv.name}" in names, csv.name
    assert "wcmps_cli/codes.py" in names and not any(n.startswith("tests/") for n in names)

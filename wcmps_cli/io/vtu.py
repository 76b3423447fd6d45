"""ParaView output: one VTU file per frame (meshio) and a ``.pvd`` collection with the times.

Each frame is an unstructured grid of vertex cells, binary and zlib-compressed,
with point data:

========  =====  ==========================================================
velocity  (n,3)  u [m/s] (z = 0 in 2-D)
pressure  (n,)   p [Pa]
density   (n,)   rho0 n*/n0 [kg/m^3] from the last step's number density n*;
                 NaN for ghost rows and before the first step
kind      (n,)   :class:`~wcmps_cli.state.Kind` code
phase     (n,)   material index
pid       (n,)   persistent particle id
========  =====  ==========================================================

and, for a multiphase scene (:func:`multiphase_fields`):

================  =====  =================================================
volume_fraction   (n,)   grain volume fraction phi_s of the particle's
                         material [-] (0 for water and boundary rows)
smoothed_density  (n,)   <rho> = sum rho_j W / sum W, the EOS reference
                         density [kg/m^3]; NaN for ghosts, before step 1
================  =====  =================================================

and, for a scene with a rheology (:func:`rheology_fields`):

==================  =====  ===============================================
effective_pressure  (n,)   p' of the yield stress [Pa] (NaN for ghosts)
shear_rate          (n,)   2|E| [1/s]
viscosity           (n,)   mu_eff [Pa s]
yield_ratio         (n,)   |s|/tau_y of the elastic stress (1: yielded);
                           written for an elastic material (model S1)
==================  =====  ===============================================

and, for a scene with an eroding bed (model E4):
==================  =====  ===============================================
held                (n,)   1 for a bed grain held at rest in the last step
==================  =====  ===============================================
plus any extra per-particle fields the caller passes.  Frames and the
collection are replaced atomically, so ParaView never opens a torn file.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Mapping
from pathlib import Path

import meshio
import numpy as np

from ..state import ParticleState
from .atomic import atomic_path, write_text

PVD_NAME = "frames.pvd"


def frame_fields(state: ParticleState, nd: np.ndarray, n0: float, rho0: np.ndarray, step: int) -> dict[str, np.ndarray]:
    """Point data of one frame (see the module table).

    Parameters
    ----------
    state : the particles
    nd : (n,) number density n* of the last step [-] (valid for the first ``state.n_pressure`` rows)
    n0 : lattice number density [-]
    rho0 : (n_phases,) reference densities [kg/m^3]
    step : steps taken (0: no n* yet, density is NaN)
    """
    n = state.n
    density = np.full(n, np.nan)
    if step > 0:
        m = state.n_pressure
        density[:m] = rho0[state.phase[:m]] * nd[:m] / n0
    velocity = np.zeros((n, 3))
    velocity[:, :2] = state.v
    return {
        "velocity": velocity,
        "pressure": np.asarray(state.p, np.float64),
        "density": density,
        "kind": state.kind.astype(np.int32),
        "phase": state.phase.astype(np.int32),
        "pid": state.pid,
    }


def multiphase_fields(state: ParticleState, phi_s: np.ndarray, rho_ref: np.ndarray, step: int) -> dict[str, np.ndarray]:
    """Extra point data of a multiphase frame (see the module table).

    phi_s : (n_phases,) grain volume fraction [-]; rho_ref : (n,) smoothed density of the last step [kg/m^3].
    """
    n, m = state.n, state.n_pressure
    phi = np.zeros(n)
    mat = state.n_material
    phi[:mat] = phi_s[state.phase[:mat]]
    rho = np.full(n, np.nan)
    if step > 0:
        rho[:m] = rho_ref[:m]
    return {"volume_fraction": phi, "smoothed_density": rho}


def _frame_dtype(a: np.ndarray) -> np.ndarray:
    """Frames are for looking at: float32 and int32 halve the bytes to compress (checkpoints keep float64)."""
    if a.dtype.kind == "f":
        return a.astype(np.float32)
    if a.dtype.kind in "iu" and a.dtype.itemsize > 4:
        return a.astype(np.int32)
    return a


def erosion_fields(held: np.ndarray) -> dict[str, np.ndarray]:
    """Point data of an eroding bed (model E4): ``held`` (n,) int8, 1 for a grain held at rest in the last step."""
    return {"held": held.astype(np.int32)}


def write_frame(path: Path, x: np.ndarray, fields: Mapping[str, np.ndarray]) -> Path:
    """Write particles at ``x`` (n, 2) [m] with ``fields`` as a compressed binary VTU file, atomically; with a
    ``pid`` field, in the order of the particle ids.

    Values are stored as float32 / int32 (see :func:`_frame_dtype`).
    """
    if "pid" in fields:  # in particle-id order, whatever the storage order (numerics.reorder_interval)
        order = np.argsort(fields["pid"], kind="stable")
        x = x[order]
        fields = {k: np.asarray(v)[order] for k, v in fields.items()}
    n = x.shape[0]
    points = np.zeros((n, 3), np.float32)
    points[:, :2] = x
    cells = [("vertex", np.arange(n, dtype=np.int32).reshape(-1, 1))]
    mesh = meshio.Mesh(points, cells, point_data={k: _frame_dtype(np.asarray(v)) for k, v in fields.items()})
    with atomic_path(Path(path)) as tmp:
        meshio.write(tmp, mesh, file_format="vtu", binary=True, compression="zlib")
    return Path(path)


def pvd_text(entries: list[tuple[float, str]]) -> str:
    """A ParaView collection listing (time [s], file relative to the .pvd) pairs."""
    root = ET.Element("VTKFile", type="Collection", version="0.1", byte_order="LittleEndian")
    coll = ET.SubElement(root, "Collection")
    for t, name in entries:
        ET.SubElement(coll, "DataSet", timestep=repr(float(t)), group="", part="0", file=name)
    ET.indent(root)
    return '<?xml version="1.0"?>\n' + ET.tostring(root, encoding="unicode") + "\n"


def read_pvd(path: Path) -> list[tuple[float, str]]:
    """(time [s], file) entries of a collection; [] if it does not exist."""
    path = Path(path)
    if not path.exists():
        return []
    return [(float(d.get("timestep")), d.get("file")) for d in ET.parse(path).getroot().iter("DataSet")]


class FrameWriter:
    """Writes numbered frames into a folder and keeps ``frames.pvd`` up to date.

    Parameters
    ----------
    folder : frame folder (created if needed)
    t_resume : on a restart, the restored time [s]: listed frames after it (from an
        abandoned continuation) are dropped from the collection, earlier ones kept
    """

    def __init__(self, folder: Path, t_resume: float = 0.0):
        self.folder = Path(folder)
        self.folder.mkdir(parents=True, exist_ok=True)
        self.pvd = self.folder / PVD_NAME
        self.entries = [(t, f) for t, f in read_pvd(self.pvd) if t <= t_resume * (1 + 1e-12)]

    def write(self, t: float, step: int, x: np.ndarray, fields: Mapping[str, np.ndarray]) -> Path:
        """Frame ``frame_<step>.vtu`` at time ``t`` [s], then the updated collection."""
        path = write_frame(self.folder / f"frame_{step:09d}.vtu", x, fields)
        self.entries = [e for e in self.entries if e[1] != path.name] + [(t, path.name)]
        write_text(self.pvd, pvd_text(self.entries))
        return path


def rheology_fields(
    state: ParticleState, p_eff: np.ndarray, gdot: np.ndarray, mu_eff: np.ndarray, tau_y: np.ndarray, elastic: bool
) -> dict[str, np.ndarray]:
    """Point data of the rheology (see the module table); the work arrays hold the last step's values."""
    n, m = state.n, min(state.n_pressure, p_eff.size)

    def padded(a):
        out = np.full(n, np.nan)
        out[:m] = a[:m]
        return out

    out = {"effective_pressure": padded(p_eff), "shear_rate": padded(gdot), "viscosity": padded(mu_eff)}
    if elastic:
        radius = state.stress_radius()
        ratio = np.full(n, np.nan)
        ty = tau_y[:m]
        ratio[:m] = np.where(ty > 0, radius[:m] / np.where(ty > 0, ty, 1.0), np.where(radius[:m] > 0, np.inf, 0.0))
        out["yield_ratio"] = ratio
    return out

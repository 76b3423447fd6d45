"""Error metrics against reference data (docs/validation.md section 3), and the measurements the benchmarks share.

The simulation is interpolated onto the reference abscissae, never the reverse.
"""

from __future__ import annotations

import numpy as np

from ..state import Kind


def interp_at(t_sim: np.ndarray, y_sim: np.ndarray, t_ref: np.ndarray) -> np.ndarray:
    """Simulation series at the reference times (NaN outside the simulated range)."""
    out = np.interp(t_ref, t_sim, y_sim)
    out[(t_ref < t_sim[0]) | (t_ref > t_sim[-1])] = np.nan
    return out


def normalised_rms(sim_at_ref: np.ndarray, ref: np.ndarray, scale: float) -> float:
    """sqrt(mean (sim - ref)^2) / scale over the points both define."""
    ok = np.isfinite(sim_at_ref) & np.isfinite(ref)
    if not ok.any():
        return float("nan")
    return float(np.sqrt(np.mean((sim_at_ref[ok] - ref[ok]) ** 2)) / scale)


def best_time_shift(t_sim, y_sim, t_ref, y_ref, scale, shifts) -> tuple[float, float]:
    """The lag s in ``shifts`` minimising the RMS of y_sim(t - s) against y_ref(t).

    An experiment whose release (gate, membrane) is not instantaneous lags the
    simulation; s > 0 delays the simulation. Returns (s, rms at s).
    """
    best = (0.0, np.inf)
    for s in shifts:
        e = normalised_rms(interp_at(t_sim + s, y_sim, t_ref), y_ref, scale)
        if e < best[1]:
            best = (float(s), e)
    return best


def relative_l2(value: np.ndarray, reference: np.ndarray) -> float:
    """||value - reference||_2 / ||reference||_2."""
    den = float(np.sqrt(np.sum(reference**2)))
    return float(np.sqrt(np.sum((value - reference) ** 2)) / den) if den > 0 else float("nan")


def rest_metrics(
    d: dict[str, np.ndarray], settle_time: float, u_scale: float, pressure: bool = True
) -> dict[str, float]:
    """Pressure error (mean over t >= settle_time, and final; left out unless ``pressure``) and largest spurious speed
    of a state at rest."""
    late = d["t"] >= settle_time
    if not late.any():
        return {}
    errors = {
        "pressure_l2_rel": float(d["pressure_l2_rel"][late].mean()),
        "pressure_l2_rel_final": float(d["pressure_l2_rel"][-1]),
    }
    return {
        **(errors if pressure else {}),
        "max_speed": float(d["max_speed"][late].max()),
        "max_speed_over_sqrt_gH": float(d["max_speed"][late].max() / u_scale),
    }


def strip_tops(x: np.ndarray, x_lo: float, dl: float) -> tuple[np.ndarray, np.ndarray]:
    """(strip of each particle, y of the highest particle of each strip) on strips dl wide from x_lo [m].

    x : (n, 2) positions with x >= x_lo; strips without particles get -inf.
    """
    strip = np.floor((x[:, 0] - x_lo) / dl).astype(int)
    top = np.full(strip.max() + 1, -np.inf)
    np.maximum.at(top, strip, x[:, 1])
    return strip, top


STRAYS = 3  # fronts and heights are the 3rd-largest particle extent: two detached particles do not move them


def kth_largest(a: np.ndarray, k: int) -> float:
    """The k-th largest value of ``a`` (k = 1: the maximum); robust to k - 1 stray particles."""
    k = min(k, a.size)
    return float(np.partition(a, a.size - k)[a.size - k])


def layer_depths(x: np.ndarray, kind: np.ndarray, x_lo: float, n_strips: int, width: float, dl: float):
    """Volume-equivalent layer depths on vertical strips: (bed depth, water depth) [m], each (n_strips,).

    Each material particle stands for a dl x dl cell, so in a strip of width w the sediment
    depth is dl^2 #sediment / w and the water depth dl^2 #water / w.  The bed interface is
    then z_b = y_bottom + bed depth and the water surface eta = z_b + water depth: the
    interface and surface of the layers with the same particle content, which, unlike the
    highest particle of a strip, is not moved by a few suspended grains or splashed drops.
    """
    k = np.floor((x[:, 0] - x_lo) / width).astype(int)
    ok = (k >= 0) & (k < n_strips)
    cell = dl * dl / width
    bed = np.bincount(k[ok & (kind == Kind.SEDIMENT)], minlength=n_strips)[:n_strips] * cell
    water = np.bincount(k[ok & (kind == Kind.FLUID)], minlength=n_strips)[:n_strips] * cell
    return bed, water


def column_bed_depths(x: np.ndarray, kind: np.ndarray, x_lo: float, y_lo: float, n_strips: int, width: float,
                      dl: float) -> np.ndarray:  # fmt: skip
    """Bed depth on vertical strips from the top of each lattice column of sediment [m], (n_strips,).

    For a bed whose grains stand in columns that a sub-grid bed load moves as a whole (model E7, ``erosion.
    bed_load``): a column's bed reaches its highest grain + dl/2, which moves below the particle scale, where
    the particle count of :func:`layer_depths` changes only when a grain changes columns.  Columns are dl wide
    from x_lo, the bed's floor is y_lo; a strip's depth is the mean over its columns that hold sediment (0: none).
    """
    sed = kind == Kind.SEDIMENT
    col = np.floor((x[sed, 0] - x_lo) / dl).astype(int)
    per_strip = max(1, int(round(width / dl)))
    n_cols = n_strips * per_strip
    ok = (col >= 0) & (col < n_cols)
    top = np.full(n_cols, -np.inf)
    np.maximum.at(top, col[ok], x[sed, 1][ok] + 0.5 * dl)
    depth = np.where(np.isfinite(top), top - y_lo, np.nan).reshape(n_strips, per_strip)
    has = np.isfinite(depth)
    return np.where(has.any(axis=1), np.nansum(depth, axis=1) / np.maximum(has.sum(axis=1), 1), 0.0)

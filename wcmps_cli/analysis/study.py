"""Resolution studies: one case at several spacings, error against run time.

Each run reports its particles, steps, mean dt, wall seconds, throughput and
the case's error metrics; series that the probe exposes
(:meth:`~wcmps_cli.analysis.probe.Probe.convergence_series`) are compared with
the finest run as self-convergence (normalised RMS difference).
"""

from __future__ import annotations

import csv
import fnmatch
import json
import math
from pathlib import Path

import numpy as np

from .metrics import interp_at, normalised_rms
from .plotting import pyplot, save_figure


def self_convergence(series: list[dict]) -> list[dict[str, float]]:
    """RMS difference of each run's series to the last (finest) run's, normalised by its scale."""
    finest = series[-1]
    out = []
    for ser in series:
        row = {}
        for name, (t, y, _) in ser.items():
            if name in finest:
                tf, yf, sf = finest[name]
                row[f"selfconv_{name}"] = normalised_rms(interp_at(t, y, tf), yf, sf)
        out.append(row)
    return out


def table_rows(summaries: list[dict], selfconv: list[dict]) -> list[dict]:
    rows = []
    for s, sc in zip(summaries, selfconv):
        row = {
            "dl": s["dl"],
            "particles": s["particles"]["total"],
            "steps": s["steps"],
            "mean_dt": s["mean_dt"],
            "wall_seconds": s["wall_seconds"],
            "particle_steps_per_second": s["particle_steps_per_second"],
        }
        row.update(s["metrics"])
        row.update(skipped_column(s))
        row.update(energy_columns(s))
        row.update(sc)
        rows.append(row)
    return rows


SKIPPED = "metrics_skipped"  # the table column naming the metrics a run left out (their reference does not apply)


def skipped_column(summary: dict) -> dict[str, str]:
    """``{"metrics_skipped": "pattern; pattern"}`` of a run's summary (empty when it left nothing out)."""
    skipped = summary.get(SKIPPED) or {}
    return {SKIPPED: "; ".join(skipped)} if skipped else {}


NUMERICAL_SHARE = "numerical_dissipation_share"  # the column of the energy budget's numerical share


def energy_columns(summary: dict) -> dict[str, float]:
    """``{"numerical_dissipation_share": ...}``: the part of the energy a run dissipated that went to its numerical
    terms (artificial viscosity, bulk viscosity, collisions; ``energy.shares.numerical`` of its summary), so that a
    study's table shows it beside the error; empty where the run dissipated nothing."""
    share = (summary.get("energy") or {}).get("shares", {}).get("numerical")
    return {NUMERICAL_SHARE: share} if share is not None else {}


def cell(row: dict, column: str, fmt) -> str:
    """A table cell: the value, "skipped" for a metric the run left out (no reference applies), else empty."""
    if column in row:
        return fmt(row[column])
    patterns = [p for p in str(row.get(SKIPPED, "")).split("; ") if p]
    return "skipped" if any(fnmatch.fnmatchcase(column, p) for p in patterns) else ""


def write_outputs(rows: list[dict], out_dir: Path, title: str) -> list[Path]:
    """study.csv, study.json and a work-precision plot (error against wall time, log-log)."""
    out_dir.mkdir(parents=True, exist_ok=True)
    keys = list(dict.fromkeys(k for r in rows for k in r))
    csv_path = out_dir / "study.csv"
    with csv_path.open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        w.writerows(rows)
    (out_dir / "study.json").write_text(json.dumps(rows, indent=2) + "\n")
    paths = [csv_path, out_dir / "study.json"]
    # an error some runs left out (no reference applies to them) is drawn for the runs that have it
    errors = [k for k in keys if _is_error_metric(k) and any(isinstance(r.get(k), float) for r in rows)]
    if errors:
        plt = pyplot()

        fig, ax = plt.subplots(figsize=(7, 5))
        wall = [r["wall_seconds"] for r in rows]
        for k in errors:  # self-convergence is 0 for the finest run: plot the positive points
            pts = [
                (w, r[k])
                for w, r in zip(wall, rows)
                if isinstance(r.get(k), float) and r[k] > 0 and math.isfinite(r[k])
            ]
            if pts:
                ax.loglog(*zip(*pts), "o-", label=k)
        ax.set_xlabel("wall time [s]")
        ax.set_ylabel("error")
        ax.set_title(f"{title}: work-precision")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
        paths.append(save_figure(fig, out_dir / "work_precision.png"))
    return paths


def _is_error_metric(key: str) -> bool:
    return any(w in key for w in ("rms", "l2", "selfconv", "error", "max_abs")) and "points" not in key


def format_table(rows: list[dict], columns: list[str]) -> str:
    """A fixed-width text table of the chosen columns."""

    def fmt(v):
        if isinstance(v, float):
            return f"{v:.4g}"
        return str(v)

    cells = [[cell(r, c, fmt) for c in columns] for r in rows]
    widths = [max(len(c), *(len(row[k]) for row in cells)) for k, c in enumerate(columns)]
    line = "  ".join(c.rjust(w) for c, w in zip(columns, widths))
    body = ["  ".join(v.rjust(w) for v, w in zip(row, widths)) for row in cells]
    return "\n".join([line, *body])


def power_fit(rows: list[dict], x: str, y: str, x_min: float = 0.0) -> dict:
    """Least-squares fit y = k x^b in log-log over the rows with x > x_min and finite positive x, y."""
    pts = [
        (r[x], r[y])
        for r in rows
        if isinstance(r.get(x), (int, float))
        and isinstance(r.get(y), (int, float))
        and r[x] > x_min
        and r[x] > 0
        and r[y] > 0
        and math.isfinite(r[y])
    ]
    out = {"x": x, "y": y, "x_min": x_min, "points": len(pts)}
    if len(pts) >= 2:
        lx, ly = np.log([p[0] for p in pts]), np.log([p[1] for p in pts])
        b, lk = np.polyfit(lx, ly, 1)
        out.update({"k": float(math.exp(lk)), "b": float(b)})
    return out


def markdown_table(rows: list[dict], columns: list[str]) -> str:
    """A GitHub markdown table of the chosen columns."""

    def fmt(v):
        return f"{v:.4g}" if isinstance(v, float) else str(v)

    lines = ["| " + " | ".join(columns) + " |", "|" + "---|" * len(columns)]
    lines += ["| " + " | ".join(cell(r, c, fmt) for c in columns) + " |" for r in rows]
    return "\n".join(lines)


def study_columns(rows: list[dict], wanted: list[str]) -> list[str]:
    """Identity and cost columns, then the study's chosen columns (all metrics when none are chosen)."""
    head = ["run", "particles", "steps", "wall_seconds", "status"]
    if not wanted:
        skip = set(head) | {"variant", "label", "dl", "mean_dt", "particle_steps_per_second"}
        wanted = [k for k in dict.fromkeys(k for r in rows for k in r) if k not in skip]
    return head + [c for c in wanted if c not in head]


def write_study_report(out_dir: Path, study, rows: list[dict], fits: list[dict]) -> list[Path]:
    """study.md (description, table, fits) and, for each fit, a log-log figure of its points and the law."""
    cols = study_columns(rows, list(study.columns))
    text = [f"# {study.study}", "", study.description.strip(), "", markdown_table(rows, cols), ""]
    paths = []
    for f in fits:
        if "b" in f:
            text.append(
                f"Fit over {f['x']} > {f['x_min']:g} ({f['points']} points): "
                f"{f['y']} = {f['k']:.4g} {f['x']}^{f['b']:.3f}"
            )
        else:
            text.append(f"Fit of {f['y']} against {f['x']}: too few points ({f['points']})")
        xs = [r.get(f["x"]) for r in rows]
        ys = [r.get(f["y"]) for r in rows]
        pts = [
            (a, b)
            for a, b in zip(xs, ys)
            if isinstance(a, (int, float)) and isinstance(b, (int, float)) and a > 0 and b > 0
        ]
        if pts:
            plt = pyplot()
            fig, ax = plt.subplots(figsize=(6, 4.5))
            ax.loglog(*zip(*pts), "ko", label="wcmps")
            if "b" in f:
                xx = np.linspace(max(f["x_min"], min(p[0] for p in pts)), max(p[0] for p in pts), 50)
                ax.loglog(xx, f["k"] * xx ** f["b"], "k--", label=f"fit {f['k']:.3g} x^{f['b']:.2f}")
            ax.set_xlabel(f["x"])
            ax.set_ylabel(f["y"])
            ax.grid(True, which="both", alpha=0.3)
            ax.legend()
            ax.set_title(study.study)
            paths.append(save_figure(fig, out_dir / f"fit_{f['y']}_vs_{f['x']}.png"))
    md = out_dir / "study.md"
    md.write_text("\n".join(text) + "\n")
    (out_dir / "fits.json").write_text(json.dumps(fits, indent=2) + "\n")
    return [md, out_dir / "fits.json", *paths]

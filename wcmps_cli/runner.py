"""A run: the one place that joins a :class:`~wcmps_cli.simulation.Simulation`, its benchmark probe and the output.

:class:`Run` is a simulation with the probe of its case's ``analysis`` attached
(in-process: studies, tests, scripts).  :func:`execute` runs it inside a run
folder: frames, checkpoints, signals, ``summary.json``.

Exit codes of :func:`execute` (and of ``wcmps run`` / ``wcmps restart``):

===  ==========================================================================
0    completed; a final checkpoint was written
3    stopped by a guard; the last good checkpoint is kept, the failed state is
     in ``frames/failed_<step>.vtu``, the diagnosis in log.txt and summary.json
130  SIGINT (Ctrl-C); a checkpoint of the last completed step was written
143  SIGTERM; likewise
===  ==========================================================================
"""

from __future__ import annotations

import contextlib
import signal
import threading
from collections.abc import Callable, Iterator

from . import __version__
from .analysis.energy import EnergyBudget
from .analysis.gauges import GaugeSet
from .analysis.health import HealthMonitor
from .analysis.momentum import MomentumBudget
from .analysis.probe import Probe
from .analysis.registry import make_probe
from .config.models import Case
from .integrator.plan import model_notes
from .io.checkpoint import Checkpoint, Checkpointer, list_checkpoints
from .io.run_folder import RunFolder
from .io.vtu import FrameWriter, erosion_fields, frame_fields, multiphase_fields, rheology_fields, write_frame
from .simulation import Simulation, SimulationError, StopRequested

EXIT_OK = 0
EXIT_GUARD = 3
STOP_SIGNALS = (signal.SIGINT, signal.SIGTERM)


class Run:
    """A simulation of ``case`` with its benchmark probe and a health monitor sampling it (``output.sample_interval``).

    ``checkpoint`` continues a stored run exactly (its probe rows included); ``case`` may then
    replace the stored case (e.g. a later end time).
    """

    def __init__(self, case: Case | None = None, checkpoint: Checkpoint | None = None):
        if checkpoint is not None:
            self.sim = Simulation.from_snapshot(checkpoint.snapshot(), case)
        elif case is not None:
            self.sim = Simulation(case)
        else:
            raise TypeError("Run needs a case or a checkpoint")
        self.case = self.sim.case
        self.notes = model_notes(self.case, self.sim.prm)  # model choices worth a line in the log and summary
        self.probe: Probe | None = make_probe(self.case)
        if self.probe is not None:  # an analysis section that contradicts the geometry: the scene's values are used
            self.notes += type(self.probe).analysis_conflicts(self.case)
        self.health = HealthMonitor(self.sim)
        self.energy = EnergyBudget(self.sim)
        self.momentum = MomentumBudget(self.sim)
        self.gauges = GaugeSet(self.case)
        # what the run records beside its probe, each under its own PREFIX in a checkpoint's probe state
        self.recorders = (self.health, self.energy, self.momentum, *((self.gauges,) if self.gauges else ()))
        stored = checkpoint.probe_state if checkpoint is not None else {}
        if stored:
            for r in self.recorders:
                r.load_state_dict(stored)
        interval = self.case.output.sample_interval
        if self.probe is not None:
            if stored:  # the rest is the probe's (a checkpoint may hold gauge rows this case no longer has)
                mine = (*(r.PREFIX for r in self.recorders), GaugeSet.PREFIX)
                self.probe.load_state_dict({k: a for k, a in stored.items() if not k.startswith(mine)})
            self.sim.add_schedule("sample", interval, self._sample)
        for r in self.recorders:
            self.sim.add_schedule(r.PREFIX.rstrip("."), interval, r.sample)

    def _sample(self, sim: Simulation) -> None:
        if self.probe.fields:
            self.probe.sample(sim.clock.t, sim.state, fields={f: getattr(sim.wk, f) for f in self.probe.fields})
        else:
            self.probe.sample(sim.clock.t, sim.state)

    def run(self, until: float | None = None, progress: Callable[[Simulation], None] | None = None) -> None:
        self.sim.run(until=until, progress=progress)

    def metrics(self) -> dict[str, float]:
        """The benchmark's error figures against its reference, and the gauges' against theirs."""
        return {**(self.probe.metrics() if self.probe is not None else {}), **self.gauges.metrics()}

    @property
    def metrics_skipped(self) -> dict[str, str]:
        """The benchmark's metrics left out because their reference does not apply to the scene: pattern -> why."""
        return dict(self.probe.skipped) if self.probe is not None else {}

    def checkpoint(self) -> Checkpoint:
        """A checkpoint of the run now (a restart point of the simulation, with the probe's rows)."""
        arrays = {
            **(self.probe.state_dict() if self.probe is not None else {}),
            **{k: a for r in self.recorders for k, a in r.state_dict().items()},
        }
        return Checkpoint.of(self.sim.snapshot(), arrays)

    def summary(self) -> dict:
        """The simulation's summary with the metrics and the health figures."""
        return {
            **self.sim.summary(),
            "notes": self.notes,
            "metrics": self.metrics(),
            "metrics_skipped": self.metrics_skipped,
            "health": self.health.metrics(),
            "energy": self.energy.metrics(),
            "momentum": self.momentum.metrics(),
        }


def frame_data(sim: Simulation) -> dict:
    """Point data of a frame of ``sim`` now."""
    fields = frame_fields(sim.state, sim.wk.nd, sim.prm.lattice.n0, sim.prm.eos.rho0, sim.clock.step)
    if sim.plan.multiphase:
        fields.update(multiphase_fields(sim.state, sim.prm.rheology.phi_s, sim.wk.rho_ref, sim.clock.step))
    if sim.plan.rheology:
        wk = sim.wk
        fields.update(rheology_fields(sim.state, wk.p_eff, wk.gdot, wk.mu_eff, wk.tau_y, sim.plan.elastic))
    if sim.plan.erosion:
        fields.update(erosion_fields(sim.wk.held))
    return fields


def attach_outputs(run: Run, folder: RunFolder) -> Checkpointer:
    """Schedule frames and checkpoints (after the probe's samples, so a checkpoint holds the sample at its time)."""
    sim, out = run.sim, run.case.output
    if out.frame_interval is not None:
        frames = FrameWriter(folder.frames, t_resume=sim.clock.t)
        sim.add_schedule(
            "frame", out.frame_interval, lambda s: frames.write(s.clock.t, s.clock.step, s.state.x, frame_data(s))
        )
    ckpt = Checkpointer(folder.checkpoints, out.keep_checkpoints, folder.log)
    if out.checkpoint_interval is not None:
        sim.add_schedule(
            "checkpoint", out.checkpoint_interval, lambda s: ckpt.write(run.checkpoint()), fire_at_start=False
        )
    if out.checkpoint_wall_interval is not None:
        sim.add_wall_schedule(out.checkpoint_wall_interval, lambda s: ckpt.write(run.checkpoint()))
    return ckpt


@contextlib.contextmanager
def stop_on_signals(sim: Simulation) -> Iterator[None]:
    """While inside, SIGINT/SIGTERM ask ``sim`` to stop at the next chunk boundary."""
    if threading.current_thread() is not threading.main_thread():  # e.g. a Dask worker: its process owns signals
        yield
        return
    old = {s: signal.signal(s, lambda signum, frame: sim.request_stop(signum)) for s in STOP_SIGNALS}
    try:
        yield
    finally:
        for s, h in old.items():
            signal.signal(s, h)


def execute(
    run: Run,
    folder: RunFolder,
    until: float | None = None,
    progress: Callable[[Simulation], None] | None = None,
    close_progress: Callable[[], None] = lambda: None,
) -> int:
    """Run ``run`` with its outputs in ``folder``; write summary.json; return the exit code (module table)."""
    sim = run.sim
    for term in sim.step_plan():
        folder.log(f"  step: {term['term']:<18} {term['form']}")
    for note in run.notes:
        folder.log(f"note: {note}")
    for pattern, why in run.metrics_skipped.items():
        folder.log(f"metrics skipped: {pattern}: {why}")
    ckpt = attach_outputs(run, folder)
    status, code, diagnosis = "completed", EXIT_OK, None
    try:
        with stop_on_signals(sim):
            run.run(until=until, progress=progress)
    except SimulationError as exc:
        close_progress()
        status, code, diagnosis = "stopped by guard", EXIT_GUARD, exc.diagnosis
        folder.log(f"STOPPED: {exc.diagnosis}")
        failed = write_frame(folder.frames / f"failed_{sim.clock.step:09d}.vtu", sim.state.x, frame_data(sim))
        folder.log(f"failed state (not in frames.pvd) written to {failed}")
        kept = list_checkpoints(folder.checkpoints)
        folder.log(f"last good checkpoint: {kept[-1] if kept else 'none'}")
    except StopRequested as exc:
        close_progress()
        status, code = f"interrupted by signal {signal.Signals(exc.signum).name}", 128 + exc.signum
        folder.log(f"{status}: checkpointing the last completed step")
    else:
        close_progress()
    if code != EXIT_GUARD and ckpt.last_step != sim.clock.step:
        ckpt.write(run.checkpoint())
    _finish(run, folder, status, diagnosis)
    return code


def _finish(run: Run, folder: RunFolder, status: str, diagnosis: str | None) -> None:
    """Write the probe outputs and summary.json; log the totals and metrics."""
    summary = run.summary()
    summary.update({"status": status, "diagnosis": diagnosis, "wcmps_version": __version__})
    kept = list_checkpoints(folder.checkpoints)
    summary["checkpoint"] = str(kept[-1]) if kept else None
    outputs = run.probe.write(folder.root) if run.probe is not None else []
    outputs += run.gauges.write(folder.root)
    outputs += run.energy.write(folder.root)
    outputs += run.momentum.write(folder.root)
    if outputs:
        summary["outputs"] = [str(p) for p in outputs]
    folder.write_summary(summary)
    folder.log(
        f"{status}: {summary['steps']:,d} steps to t = {summary['simulated_time']:.4g} s in "
        f"{summary['wall_seconds']:.1f} s ({summary['particle_steps_per_second'] / 1e6:.2f} M particle-steps/s)"
    )
    for k, v in summary["metrics"].items():
        folder.log(f"  {k:<32} {v:.6g}")

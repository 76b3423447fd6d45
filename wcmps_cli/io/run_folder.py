"""The run folder: where one run (and its restarts) keeps everything it writes.

::

    DIR/case.yaml        the validated case, fully resolved (defaults filled in)
    DIR/log.txt          the run log (a restart appends)
    DIR/summary.json     status, clock, throughput, metrics (replaced atomically)
    DIR/frames/          frame_<step>.vtu, frames.pvd, failed_<step>.vtu after a guard stop
    DIR/checkpoints/     checkpoint_<step>.h5, the newest output.keep_checkpoints of them
    DIR/<probe files>    e.g. dam_break_series.csv, dam_break_front.png
"""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path
from typing import TextIO

from ..config.loader import case_to_yaml
from ..config.models import Case
from .atomic import remove_stale_temporaries, write_text


class RunFolder:
    """Paths of a run folder, its log and its summary.

    Parameters
    ----------
    root : the folder (created if needed)
    append_log : keep the existing ``log.txt`` and append to it (restarts)
    echo : also write log lines to this stream (None: file only)
    """

    def __init__(self, root: Path, append_log: bool = False, echo: TextIO | None = sys.stderr):
        self.root = Path(root)
        self.frames = self.root / "frames"
        self.checkpoints = self.root / "checkpoints"
        for d in (self.root, self.frames, self.checkpoints):
            d.mkdir(parents=True, exist_ok=True)
            remove_stale_temporaries(d)
        self.echo = echo
        self._log = (self.root / "log.txt").open("a" if append_log else "w")

    @classmethod
    def containing(cls, checkpoint: Path, **kw) -> RunFolder:
        """The run folder that holds ``checkpoint`` (``DIR/checkpoints/<file>``), for appending."""
        return cls(Path(checkpoint).resolve().parent.parent, append_log=True, **kw)

    def write_case(self, case: Case) -> Path:
        """``case.yaml``: the validated case, fully resolved."""
        return write_text(self.root / "case.yaml", case_to_yaml(case), durable=True)

    def log(self, msg: str, when: float | None = None, echo: bool = True) -> None:
        """One time-stamped line to ``log.txt`` (flushed) and, if ``echo``, the echo stream.

        ``when``: the time of the line (``time.time()``), if not now (a line said before the folder existed).
        """
        line = f"[{time.strftime('%H:%M:%S', time.localtime(when))}] {msg}"
        if echo and self.echo is not None:
            print(line, file=self.echo, flush=True)
        self._log.write(line + "\n")
        self._log.flush()

    def write_summary(self, summary: dict) -> Path:
        """``summary.json``, replaced atomically."""
        return write_text(self.root / "summary.json", json.dumps(summary, indent=2) + "\n", durable=True)

    def close(self) -> None:
        """Close ``log.txt``."""
        self._log.close()

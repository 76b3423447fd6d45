"""Does a benchmark's reference apply to the scene of the run?  What each reference assumes, read from the case.

A reference describes one kind of scene: Martin & Moyce's front is that of a water column with
``n^2 = H0/a = 2`` collapsing on a dry floor against the back wall, Ritter's that of water of depth ``h0``
released on a dry bed, the collapse laws those of a granular column of aspect ratio ``a = H_i/L_i``
released where it stands.  A study or ``--set`` may change the scene and leave the analysis section as it
was, so each benchmark probe

- reads the quantities its references depend on from the geometry (:class:`SceneValue`): where the
  analysis section states one too, the stated value is used when the scene agrees with it (within
  :func:`length_tolerance`), the scene's when it does not, and the contradiction is a warning of
  ``wcmps validate`` and a note in the run's log and summary;
- checks the form of the scene the references assume (one column against the back wall, layers that
  fill the tank, a flat bed, vertical gravity: the helpers below);
- then evaluates a dimensionless reference with the scene's own quantities (Ritter with the scene's
  depth, a collapse law at the scene's ``a``, the hydrostatic profile with the scene's surface) and
  leaves out a reference that holds for one experiment's scene only when the scene is not that one
  (:meth:`~wcmps_cli.analysis.probe.Probe.skip`): the metrics it would give are not reported, and
  ``metrics_skipped`` in summary.json and one line of log.txt say why.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..config.models import Block, Case

RTOL = 0.01  # a scene quantity is the reference's when within 1 % of it (lengths: or dl/2, whichever is larger)


def length_tolerance(value: float, dl: float) -> float:
    """How far a length [m] may be from the value a reference assumes and still be it: 1 % of it or dl/2."""
    return max(RTOL * abs(value), 0.5 * dl)


def matches(value: float, assumed: float, tol: float) -> bool:
    """|value - assumed| <= tol."""
    return abs(value - assumed) <= tol


@dataclass(frozen=True)
class SceneValue:
    """A quantity of the scene that a reference depends on, as the analysis section states it and as the scene has it.

    ``scene`` is None where the geometry does not say (e.g. particles read from a file), ``stated`` where the
    analysis section leaves it to the scene.
    """

    field: str  # the analysis section's field, e.g. "column_height"
    scene: float | None
    stated: float | None
    tol: float
    where: str = "the scene's value"  # what the scene's value is, for the messages ("the width of ...")
    unit: str = "m"

    @property
    def contradicts(self) -> bool:
        """The analysis section states a value and the scene has another."""
        return self.stated is not None and self.scene is not None and not matches(self.stated, self.scene, self.tol)

    @property
    def value(self) -> float | None:
        """The value the probe uses: the stated one where the scene agrees with it (or cannot say), else the scene's."""
        return self.stated if self.stated is not None and not self.contradicts else self.scene

    def conflict(self) -> str | None:
        """The warning when the analysis section contradicts the scene (None when it does not)."""
        if not self.contradicts:
            return None
        return (
            f"analysis.{self.field} = {self.stated:g} {self.unit} contradicts the scene: {self.where} is "
            f"{self.scene:.6g} {self.unit}; the run uses the scene's value"
        )


def label(k: int, b: Block) -> str:
    """How messages name a block: ``geometry.blocks.<k> ('<name>')``."""
    return f"geometry.blocks.{k} ('{b.name}')"


def blocks_of(case: Case, kind: str | None = None) -> list[tuple[int, Block]]:
    """(index, block) of the blocks whose material is of ``kind`` ('fluid', 'sediment'; None: every block)."""
    return [
        (k, b) for k, b in enumerate(case.geometry.blocks) if kind is None or case.materials[b.material].kind == kind
    ]


def gravity_problem(case: Case) -> str | None:
    """Why gravity is not vertical and downwards, as every reference here assumes (None when it is)."""
    gx, gy = case.gravity
    if gx == 0.0 and gy < 0.0:
        return None
    return f"gravity is [{gx:g}, {gy:g}] m/s^2, not vertical and downwards"


@dataclass(frozen=True)
class Column:
    """The released column of a collapse benchmark: a rectangular block [m]."""

    index: int
    block: Block

    @property
    def width(self) -> float:
        return self.block.hi[0] - self.block.lo[0]

    @property
    def height(self) -> float:
        return self.block.hi[1] - self.block.lo[1]

    @property
    def where(self) -> str:
        return label(self.index, self.block)


def find_column(case: Case, kind: str | None = None) -> tuple[Column | None, list[str]]:
    """The column of a collapse (the first rectangular block of a ``kind`` material) and why the scene is not a
    column collapse (an empty list when it is).

    A column collapse: the column is the only material (no other block, no particle set); it stands on the
    floor against the back wall (its lower-left corner on the domain's, within dl/2; left wall and floor
    present); nothing stands in the tank (no obstacle); gravity is vertical.
    """
    found = [(k, b) for k, b in blocks_of(case, kind) if b.polygon is None]
    if not found:
        what = f"{kind} material" if kind else "material"
        return None, [f"the scene has no rectangular block of {what}"]
    col = Column(*found[0])
    problems = []
    others = len(case.geometry.blocks) - 1 + len(case.geometry.particles)
    if others:
        problems.append(f"the scene holds {others} more block(s) or particle set(s) besides {col.where}")
    lo, dlo, tol = col.block.lo, case.domain.lo, 0.5 * case.numerics.dl
    if not (matches(lo[0], dlo[0], tol) and matches(lo[1], dlo[1], tol)):
        problems.append(
            f"{col.where} does not stand on the floor against the back wall (its lower-left corner is "
            f"[{lo[0]:g}, {lo[1]:g}], the domain's [{dlo[0]:g}, {dlo[1]:g}])"
        )
    walls = case.geometry.walls
    if not (walls.left and walls.bottom):
        problems.append("the tank has no back (left) wall or no floor")
    if case.geometry.obstacles:
        problems.append("an obstacle stands in the tank (" + ", ".join(o.name for o in case.geometry.obstacles) + ")")
    if (g := gravity_problem(case)) is not None:
        problems.append(g)
    return col, problems


def layers_problems(case: Case) -> list[str]:
    """Why the material blocks are not horizontal layers filling the tank from its floor (empty when they are).

    Layers: rectangles as wide as the domain (within dl/2), stacked without gaps from the floor, no particle
    sets, side walls and floor present, vertical gravity: a state that can be at rest with a flat surface.
    """
    problems = []
    dl, (x_lo, y_lo), (x_hi, _) = case.numerics.dl, case.domain.lo, case.domain.hi
    tol = 0.5 * dl
    if case.geometry.particles:
        problems.append("material is read from a file (geometry.particles)")
    polygons = [label(k, b) for k, b in blocks_of(case) if b.polygon is not None]
    if polygons:
        problems.append(f"{', '.join(polygons)} is a polygon, not a layer")
    rects = sorted((b.lo[1], b.hi[1], k, b) for k, b in blocks_of(case) if b.polygon is None)
    narrow = [label(k, b) for _, _, k, b in rects if not (matches(b.lo[0], x_lo, tol) and matches(b.hi[0], x_hi, tol))]
    if narrow:
        problems.append(f"{', '.join(narrow)} does not fill the tank's width [{x_lo:g}, {x_hi:g}] m")
    top = y_lo
    for lo, hi, k, b in rects:
        if not matches(lo, top, tol):
            problems.append(f"{label(k, b)} starts at y = {lo:g} m, not on the layer below it (y = {top:g} m)")
            break
        top = hi
    walls = case.geometry.walls
    if not (walls.left and walls.right and walls.bottom):
        problems.append("the tank lacks a side wall or its floor")
    if (g := gravity_problem(case)) is not None:
        problems.append(g)
    return problems

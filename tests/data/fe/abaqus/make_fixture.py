"""Abaqus fixture of the bar (../bar_fixture.py), written by this script from the Abaqus formats (no
Abaqus run is possible here):

* bar.inp: an Abaqus-style flat deck (mixed-case keywords, *Heading, *Node, *Element, type=C3D8,
  *Nset with generate), read by the same reader as CalculiX decks.
* bar_STIF1.mtx / bar_MASS1.mtx: what `*MATRIX GENERATE, STIFFNESS, MASS` +
  `*MATRIX OUTPUT, STIFFNESS, MASS, FORMAT=MATRIX INPUT` writes: one line
  "row node, row DOF, column node, column DOF, value" per entry of the lower triangle (column major, as
  Abaqus lists them), values in %.15e. The matrices are CalculiX's (calculix/bar.sti, bar.mas).
* bar_clamped_STIF1.mtx: the stiffness with the face X0 held by *BOUNDARY: Abaqus keeps the
  constrained DOFs and puts 1e36 on their diagonal.

Run after calculix/make_fixture.py: python3 tests/data/fe/abaqus/make_fixture.py (numpy)."""
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent))
import bar_fixture as bar  # noqa: E402

HERE = pathlib.Path(__file__).resolve().parent


def deck():
    lines = ["*Heading", "** bar 1.0 x 0.1 x 0.1 m, 10 x 2 x 2 C3D8 (tests/data/fe/bar_fixture.py)", "*Node"]
    lines += [f"{n:7d}, {x:13.6e}, {y:13.6e}, {z:13.6e}" for n, x, y, z in bar.nodes()]
    lines.append("*Element, type=C3D8, elset=bar")
    lines += [f"{e:5d}, " + ", ".join(map(str, ns)) for e, ns in bar.bricks()]
    for name, i in (("X0", 0), ("X1", bar.NX)):
        lines.append(f"*Nset, nset={name}")
        ids = bar.face_set(i)
        lines += [", ".join(map(str, ids[c:c + 16])) for c in range(0, len(ids), 16)]
    lines += ["*Nset, nset=all, generate", f"1, {len(bar.nodes())}, 1",
              "*Material, name=steel", "*Elastic", f"{bar.E:g}, {bar.NU:g}", "*Density", f"{bar.RHO:g}",
              "*Solid Section, elset=bar, material=steel", "*Step, name=matrices",
              "*Matrix Generate, stiffness, mass", "*Matrix Output, stiffness, mass, format=matrix input",
              "*End Step"]
    return "\n".join(lines) + "\n"


def mtx(A, penalty_dofs=()):
    out = []
    n = A.shape[0]
    for c in range(n):
        for r in range(c, n):
            v = 1e36 if (r == c and c in penalty_dofs) else A[r, c]
            if v != 0.0:
                out.append(f"{r // 3 + 1},{r % 3 + 1}, {c // 3 + 1},{c % 3 + 1},  {v:.15e}")
    return "\n".join(out) + "\n"


K, M = bar.read_calculix_matrices()
(HERE / "bar.inp").write_text(deck())
(HERE / "bar_STIF1.mtx").write_text(mtx(K))
(HERE / "bar_MASS1.mtx").write_text(mtx(M))
clamped = {3 * (n - 1) + d for n in bar.face_set(0) for d in range(3)}
(HERE / "bar_clamped_STIF1.mtx").write_text(mtx(K, clamped))

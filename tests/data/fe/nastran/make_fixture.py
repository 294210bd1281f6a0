"""NASTRAN fixture of the bar (../bar_fixture.py).

* bar_small.bdf and bar_large.bdf: bulk data written by pyNastran 1.4 (BDF.write_bdf, size=8 small
  field and size=16 large field with "*" continuations): GRID, CHEXA (with continuation), PSOLID, MAT1,
  SPC1 on the face x = 0 (SID 1).
* bar_free.bdf: the same cards in free field (commas, "+" continuations), with executive and case
  control before BEGIN BULK, written by this script following the MSC Nastran Quick Reference Guide
  (free-field format).
* bar.pch: SOL 103 eigenvectors in punch format, written by this script following the layout NASTRAN
  punches (DISPLACEMENT(PUNCH) in SOL 103): $TITLE/$SUBTITLE/$LABEL, $EIGENVECTOR, $REAL OUTPUT,
  $SUBCASE ID, "$EIGENVALUE = x  MODE = n", then per grid "id G T1 T2 T3" and "-CONT- R1 R2 R3", 80
  columns with the sequence number in 73-80. Modes: the 16 lowest of CalculiX's matrices of the bar
  (6 rigid + 10 elastic) by scipy.linalg.eigh, mass-normalized (NASTRAN's default NORM=MASS).

Run after calculix/make_fixture.py: python3 tests/data/fe/nastran/make_fixture.py (pyNastran, scipy)."""
import pathlib
import sys

from pyNastran.bdf.bdf import BDF

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent))
import bar_fixture as bar  # noqa: E402

HERE = pathlib.Path(__file__).resolve().parent

model = BDF(debug=None)
for n, x, y, z in bar.nodes():
    model.add_grid(n, [x, y, z])
for e, ns in bar.bricks():
    model.add_chexa(e, 1, ns)
model.add_psolid(1, 1)
model.add_mat1(1, bar.E, None, bar.NU, rho=bar.RHO)
model.add_spc1(1, "123", bar.face_set(0))
model.write_bdf(str(HERE / "bar_small.bdf"), size=8, enddata=True)
model.write_bdf(str(HERE / "bar_large.bdf"), size=16, enddata=True)

free = ["SOL 103", "CEND", "TITLE = bar", "METHOD = 1", "DISPLACEMENT(PUNCH) = ALL", "BEGIN BULK",
        "$ free-field bulk data of the bar"]
free += [f"GRID,{n},,{x:.6g},{y:.6g},{z:.6g}" for n, x, y, z in bar.nodes()]
for e, ns in bar.bricks():
    free.append(f"CHEXA,{e},1," + ",".join(map(str, ns[:6])) + f",+E{e}")
    free.append(f"+E{e}," + ",".join(map(str, ns[6:])))
free += ["PSOLID,1,1", f"MAT1,1,{bar.E:.4g},,{bar.NU},{bar.RHO}"]
ids = bar.face_set(0)
free.append("SPC1,1,123," + ",".join(map(str, ids[:6])) + ",+S1")
free.append("+S1," + ",".join(map(str, ids[6:])))
free.append("ENDDATA")
(HERE / "bar_free.bdf").write_text("\n".join(free) + "\n")

w, V = bar.modes(16)
lines = []


def card(text):
    lines.append(f"{text:<72}{len(lines) + 1:8d}")


for m in range(len(w)):
    card("$TITLE   = bar")
    card("$SUBTITLE=")
    card("$LABEL   =")
    card("$EIGENVECTOR")
    card("$REAL OUTPUT")
    card(f"$SUBCASE ID = {1:11d}")
    card(f"$EIGENVALUE = {w[m]:14.7E}  MODE = {m + 1:5d}")
    for k, (n, *_xyz) in enumerate(bar.nodes()):
        t = V[3 * k:3 * k + 3, m]
        card(f"{n:10d}       G  {t[0]:16.6E}  {t[1]:16.6E}  {t[2]:16.6E}")
        card(f"-CONT-            {0.0:16.6E}  {0.0:16.6E}  {0.0:16.6E}")
(HERE / "bar.pch").write_text("\n".join(lines) + "\n")

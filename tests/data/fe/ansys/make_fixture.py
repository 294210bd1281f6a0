"""ANSYS fixture of the bar (../bar_fixture.py).

* bar.cdb: an archive as CDWRITE writes it, written by this script following the ANSYS archive
  format: ET,1,185; NBLOCK with the format (3i9,6e21.13e3) (node, 0, 0, x, y, z); EBLOCK,19,SOLID with
  (19i9) (material, type, real, section, esys, birth/death, solid model ref, shape, node count 8,
  unused, element number, 8 nodes), closed by -1; CMBLOCK node components X0 and X1 ((8i10), ranges as
  "first, -last"). One extra 4-node SHELL181 element (type 2) shows that non-solid elements are
  skipped.
* bar_K.hb / bar_M.hb: stiffness and mass as HBMAT exports them (Harwell-Boeing, assembled), written
  by scipy.io.hb_write from CalculiX's matrices of the bar, over equations numbered in a permuted
  order (nodes in reverse order, as ANSYS's own equation order differs from the node order). K is
  stored in full (RUA); M as its lower triangle with the type code RSA (symmetric), as HBMAT stores
  symmetric matrices (scipy writes the lower triangle it is given; the script sets the code).
* bar_K.mapping / bar_M.mapping: the HBMAT mapping file ("Matrix Eqn   Node   DOF", then one
  "equation node UX|UY|UZ" line per equation).

Run after calculix/make_fixture.py: python3 tests/data/fe/ansys/make_fixture.py (scipy)."""
import pathlib
import sys

import numpy as np
import scipy.io
import scipy.sparse

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent))
import bar_fixture as bar  # noqa: E402

HERE = pathlib.Path(__file__).resolve().parent
nodes = bar.nodes()
lines = ["/COM, bar 1.0 x 0.1 x 0.1 m, 10 x 2 x 2 SOLID185 (tests/data/fe/bar_fixture.py)", "/PREP7",
         "/NOPR", "ET,        1,185", "ET,        2,181",
         f"NBLOCK,6,SOLID,{len(nodes):10d},{len(nodes):10d}", "(3i9,6e21.13e3)"]
for n, x, y, z in nodes:
    coords = "".join(f"{v:21.13E}" for v in (x, y, z))
    lines.append(f"{n:9d}{0:9d}{0:9d}" + coords)
lines.append("N,R5.3,LOC,       -1,")
bricks = bar.bricks()
lines += [f"EBLOCK,19,SOLID,{len(bricks) + 1:10d},{len(bricks) + 1:10d}", "(19i9)"]
for e, ns in bricks:
    lines.append("".join(f"{v:9d}" for v in [1, 1, 1, 1, 0, 0, 0, 0, 8, 0, e] + ns))
shell = bar.face_set(bar.NX)[:4]
lines.append("".join(f"{v:9d}" for v in [1, 2, 1, 2, 0, 0, 0, 0, 4, 0, len(bricks) + 1] + shell))
lines.append(f"{-1:9d}")
for name, i in (("X0", 0), ("X1", bar.NX)):
    ids = bar.face_set(i)
    lines += [f"CMBLOCK,{name:<8},NODE,{len(ids):8d}", "(8i10)"]
    lines += ["".join(f"{v:10d}" for v in ids[c:c + 8]) for c in range(0, len(ids), 8)]
lines.append("FINISH")
(HERE / "bar.cdb").write_text("\n".join(lines) + "\n")

K, M = bar.read_calculix_matrices()
# Equation e (0-based) <- DOF perm[e]: nodes in reverse order, directions x, y, z.
count = len(nodes)
perm = [3 * (count - 1 - e // 3) + e % 3 for e in range(3 * count)]
mapping = ["Matrix Eqn   Node   DOF"]
mapping += [f"{e + 1:10d}{perm[e] // 3 + 1:10d}    {'UX UY UZ'.split()[perm[e] % 3]}" for e in range(3 * count)]
for name, A in (("K", K), ("M", M)):
    P = A[np.ix_(perm, perm)]
    file = HERE / f"bar_{name}.hb"
    if name == "K":
        scipy.io.hb_write(str(file), scipy.sparse.csc_matrix(P))
    else:
        scipy.io.hb_write(str(file), scipy.sparse.csc_matrix(np.tril(P)))
        text = file.read_text().split("\n")
        assert text[2].startswith("RUA")
        text[2] = "RSA" + text[2][3:]
        file.write_text("\n".join(text))
    (HERE / f"bar_{name}.mapping").write_text("\n".join(mapping) + "\n")

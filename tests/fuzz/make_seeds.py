#!/usr/bin/env python3
"""Writes the small FE fixtures (fixtures/) and matrix / mode seeds (corpus/fe_*) of the fuzz targets:
one C3D8 / CHEXA unit cube (8 nodes, 24 DOFs), a banded symmetric 24 x 24 matrix in each matrix format
and one mode shape in each mode format. Run once; the files are kept in the repository."""
import os

here = os.path.dirname(os.path.abspath(__file__))
nodes = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]
n_eq = 24
entries = [(i, i, 4.0e9) for i in range(1, n_eq + 1)] + [(i + 1, i, -1.0e9) for i in range(1, n_eq)]
lower = sorted(entries, key=lambda e: (e[1], e[0]))  # (row, col) with row >= col, column-major


def write(path, text):
    full = os.path.join(here, path)
    os.makedirs(os.path.dirname(full), exist_ok=True)
    with open(full, "w") as f:
        f.write(text)


inp = "*NODE, NSET=NALL\n" + "".join(f"{k + 1}, {x}., {y}., {z}.\n" for k, (x, y, z) in enumerate(nodes))
inp += "*ELEMENT, TYPE=C3D8, ELSET=EALL\n1, 1, 2, 3, 4, 5, 6, 7, 8\n"
inp += "*NSET, NSET=BASE\n1, 2, 3, 4\n*MATERIAL, NAME=STEEL\n*ELASTIC\n2.1e11, 0.3\n*DENSITY\n7850.\n"
inp += "*SOLID SECTION, ELSET=EALL, MATERIAL=STEEL\n"
write("fixtures/cube.inp", inp)
write("fixtures/cube.dof", "".join(f"{k}.{d}\n" for k in range(1, 9) for d in range(1, 4)))
write("fixtures/cube.mapping", "Matrix Eqn   Node   DOF\n" + "".join(
    f"{3 * (k - 1) + d:10d}{k:10d}    U{'XYZ'[d - 1]}\n" for k in range(1, 9) for d in range(1, 4)))
bdf = "CEND\nBEGIN BULK\n" + "".join(f"GRID,{k + 1},,{x}.,{y}.,{z}.\n" for k, (x, y, z) in enumerate(nodes))
bdf += "CHEXA,1,1,1,2,3,4,5,6,+\n+,7,8\nPSOLID,1,1\nMAT1,1,2.1e11,,0.3,7850.\nENDDATA\n"
write("fixtures/cube.bdf", bdf)

# CalculiX .sti: "row column value", upper triangle, 1-based.
write("corpus/fe_sti/cube.sti", "".join(f"{c} {r} {v:.13e}\n" for r, c, v in entries))
# Abaqus .mtx, FORMAT=MATRIX INPUT: row node, row dof, column node, column dof, value (lower triangle).
def nd(e):
    return (e - 1) // 3 + 1, (e - 1) % 3 + 1
write("corpus/fe_mtx/cube.mtx", "".join(
    f"{nd(r)[0]},{nd(r)[1]}, {nd(c)[0]},{nd(c)[1]},  {v:.15e}\n" for r, c, v in lower))
# Harwell-Boeing RSA (lower triangle, column-compressed).
ptr = [1]
for c in range(1, n_eq + 1):
    ptr.append(ptr[-1] + sum(1 for e in lower if e[1] == c))
def lines(values, per, fmt):
    return "".join("".join(fmt(v) for v in values[i:i + per]) + "\n" for i in range(0, len(values), per))
p = lines(ptr, 13, lambda v: f"{v:6d}")
i = lines([e[0] for e in lower], 20, lambda v: f"{v:4d}")
v = lines([e[2] for e in lower], 3, lambda v: f"{v:25.16E}")
counts = [p.count("\n"), i.count("\n"), v.count("\n")]
hb = f"{'cube stiffness':<72}{'K':<8}\n{sum(counts):14d}{counts[0]:14d}{counts[1]:14d}{counts[2]:14d}\n"
hb += f"RSA{'':11}{n_eq:14d}{n_eq:14d}{len(lower):14d}{0:14d}\n{'(13I6)':<16}{'(20I4)':<16}{'(3E25.16)':<20}\n"
write("corpus/fe_hb/cube.hb", hb + p + i + v)

shape = [(0.1 * (k + 1), -0.05 * k, 0.02) for k in range(8)]
def e12(x):
    return f"{x:12.5E}"
frd = "    1C\n    1UPGM               CalculiX\n"
frd += f"    2C{'':24}{8:2d}{'':37}1\n" + "".join(
    f" -1{k + 1:10d}{e12(x)}{e12(y)}{e12(z)}\n" for k, (x, y, z) in enumerate(nodes)) + " -3\n"
frd += f"    3C{'':24}{1:2d}{'':37}1\n -1         1    1    0    1\n"
frd += " -2" + "".join(f"{k:10d}" for k in range(1, 9)) + "\n -3\n"
frd += "    1PSTEP                         1           1           1\n"
frd += "  100CL  101 1.23450E+02           8                     2    1MODAL      1\n"
frd += " -4  DISP        4    1\n -5  D1          1    2    1    0\n -5  D2          1    2    2    0\n"
frd += " -5  D3          1    2    3    0\n -5  ALL         1    2    0    0    1ALL\n"
frd += "".join(f" -1{k + 1:10d}{e12(x)}{e12(y)}{e12(z)}\n" for k, (x, y, z) in enumerate(shape)) + " -3\n 9999\n"
write("corpus/fe_frd/cube.frd", frd)
pch = "$TITLE   = cube\n$EIGENVECTOR\n$REAL OUTPUT\n$SUBCASE ID =           1\n"
pch += "$EIGENVALUE =  6.0161245E+05  MODE =     1\n"
for k, (x, y, z) in enumerate(shape):
    pch += f"{k + 1:10d}       G     {x:13.6E}     {y:13.6E}     {z:13.6E}\n"
    pch += f"-CONT-                {0:13.6E}     {0:13.6E}     {0:13.6E}\n"
write("corpus/fe_pch/cube.pch", pch)

# Profiles (own shapes, not the benchmark files of ../shared/profiles, which stay out of the repository):
# a tread with a flange for the wheel, a rounded head for the rail, 25 points each, in every format.
import math
wheel = [(-70 + 5 * k, 0.05 * (5 * k - 70) + (max(0.0, -35 - (-70 + 5 * k)) ** 2) / 40.0) for k in range(25)]
rail = [(-36 + 3 * k, -((3 * k - 36) ** 2) / 300.0) for k in range(25)]
def simpack(kind, pts, extra):
    t = "! seed\n  header.begin\n    version = 1\n    type = %d\n  header.end\n  spline.begin\n" % kind
    t += extra + "    units.len.f = +1.0e+03\n    units.ang.f = 1\n    point.begin\n"
    t += "".join(f"      {y:+.6e} {-z:+.6e}\n" for y, z in pts) + "    point.end\n  spline.end\n"
    return t
write("corpus/profile_simpack/wheel.prw", simpack(1, wheel, "    mirror.y = 1\n    inversion = 1\n"))
write("corpus/profile_simpack/rail.prr", simpack(0, rail, (
    "    point.dist.min = 0.1\n    shift.y = 1.5\n    shift.z = -0.2\n    rotate = 0.025\n"
    "    bound.y.min = -30\n    bound.y.max = 30\n    bound.z.min = 1\n    bound.z.max = 0\n"
    "    mirror.y = 0\n    mirror.z = 0\n    inversion = 0\n")))
ban = "Filename=seed.ban\nMPTypeNo=299\nXYPoints=25\nXOffset=0.5000\nYOffset=-0.2500\nColumnDef=X,Y\n"
write("corpus/profile_miniprof/rail.ban", ban + "".join(f"{-y:.4f},{-z:.4f}\n" for y, z in rail))
write("corpus/profile_table/wheel.txt", "# y z [mm]\n" + "".join(f"{y:.4f} {z:.4f}\n" for y, z in wheel))
write("corpus/profile_table/rail.csv", "y,z\n" + "".join(f"{y:.4f},{z:.4f}\n" for y, z in rail))

# Universal files of the cube: 2411 nodes, 2412 one hex (FE descriptor 115), 2467 a node set, one mode
# as 2414 and as 55.
def unv_mesh():
    t = "    -1\n  2411\n"
    for k, (x, y, z) in enumerate(nodes):
        t += f"{k + 1:10d}{1:10d}{1:10d}{1:10d}\n" + "".join(f"{float(c):25.16e}" for c in (x, y, z)) + "\n"
    t += "    -1\n    -1\n  2412\n" + f"{1:10d}{115:10d}{1:10d}{1:10d}{7:10d}{8:10d}\n"
    t += "".join(f"{k:10d}" for k in range(1, 9)) + "\n    -1\n"
    t += "    -1\n  2467\n" + "".join(f"{v:10d}" for v in (1, 0, 0, 0, 0, 0, 0, 4)) + f"\n{'BASE':<40}\n"
    t += "".join(f"{7:10d}{k:10d}{2:10d}{0:10d}" + ("\n" if k % 2 == 0 else "") for k in range(1, 5)) + "    -1\n"
    return t
values = "".join(f"{k + 1:10d}\n" + "".join(f"{c:13.5e}" for c in s) + "\n" for k, s in enumerate(shape))
u2414 = "    -1\n  2414\n         1\nmode 1\n         1\ncube\nNONE\nmode 1\nNONE\nNONE\n"
u2414 += "".join(f"{v:10d}" for v in (1, 2, 2, 8, 2, 3)) + "\n" + "".join(f"{v:10d}" for v in (1, 1, 1, 0, 0, 1, 0, 0)) + "\n"
u2414 += "".join(f"{0:10d}" for _ in range(8)) + "\n" + "".join(f"{v:13.5e}" for v in (0, 123.45, 6.0161e5, 1, 0, 0)) + "\n"
u2414 += "".join(f"{0:13.5e}" for _ in range(6)) + "\n" + values + "    -1\n"
u55 = "    -1\n    55\nmode 1\ncube\nNONE\nNONE\nNONE\n" + "".join(f"{v:10d}" for v in (1, 2, 2, 8, 2, 3)) + "\n"
u55 += "".join(f"{v:10d}" for v in (2, 4, 1, 1)) + "\n" + "".join(f"{v:13.5e}" for v in (123.45, 1, 0, 0)) + "\n"
u55 += values + "    -1\n"
write("corpus/fe_unv/cube_2414.unv", unv_mesh() + u2414)
write("corpus/fe_unv/cube_55.unv", unv_mesh() + u55)

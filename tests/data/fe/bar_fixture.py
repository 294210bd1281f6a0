"""Shared geometry of the FE import fixtures: a steel bar 1.0 m x 0.1 m x 0.1 m along x, meshed with
10 x 2 x 2 eight-node bricks (99 nodes, 40 elements), node numbers 1..99, element numbers 1..40, node
sets X0 (face x = 0) and X1 (face x = 1). Written independently of RailFlex's own box mesher.

The stiffness and mass matrices every format's fixture carries come from CalculiX (C3D8, consistent
mass) through calculix/make_fixture.py, which must run first; the mode shapes come from scipy's dense
generalized eigen-solver on those matrices (mass-normalized)."""
import pathlib

import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
LX, LY, LZ = 1.0, 0.1, 0.1
NX, NY, NZ = 10, 2, 2
E, NU, RHO = 2.1e11, 0.3, 7850.0


def node_id(i, j, k):
    return 1 + i + (NX + 1) * (j + (NY + 1) * k)


def nodes():
    """[(id, x, y, z)] in id order."""
    out = []
    for k in range(NZ + 1):
        for j in range(NY + 1):
            for i in range(NX + 1):
                out.append((node_id(i, j, k), LX * i / NX, LY * j / NY, LZ * k / NZ))
    return out


def bricks():
    """[(id, [8 node ids])] in CalculiX/NASTRAN/ANSYS order: face z = k counter-clockwise, then z = k + 1."""
    out = []
    eid = 1
    for k in range(NZ):
        for j in range(NY):
            for i in range(NX):
                bottom = [node_id(i, j, k), node_id(i + 1, j, k), node_id(i + 1, j + 1, k), node_id(i, j + 1, k)]
                top = [node_id(i, j, k + 1), node_id(i + 1, j, k + 1), node_id(i + 1, j + 1, k + 1),
                       node_id(i, j + 1, k + 1)]
                out.append((eid, bottom + top))
                eid += 1
    return out


def face_set(i):
    return sorted(node_id(i, j, k) for j in range(NY + 1) for k in range(NZ + 1))


def read_calculix_matrices():
    """K, M (dense, 3 DOFs per node in node-id order) from the CalculiX MATRIXSTORAGE fixture."""
    d = HERE / "calculix"
    dofs = []
    for line in (d / "bar.dof").read_text().split():
        node, direction = line.split(".")
        dofs.append(3 * (int(node) - 1) + int(direction) - 1)
    n = 3 * len(nodes())
    mats = []
    for name in ("bar.sti", "bar.mas"):
        A = np.zeros((n, n))
        for line in (d / name).read_text().splitlines():
            r, c, v = line.split()
            i, j = dofs[int(r) - 1], dofs[int(c) - 1]
            A[i, j] = A[j, i] = float(v)
        mats.append(A)
    return mats


def modes(count):
    """The `count` lowest eigenpairs of the CalculiX matrices: (eigenvalues, mass-normalized modes)."""
    import scipy.linalg

    K, M = read_calculix_matrices()
    w, V = scipy.linalg.eigh(K, M, subset_by_index=[0, count - 1])
    return w, V

"""CalculiX fixture of the bar (../bar_fixture.py): runs ccx (Debian calculix-ccx 2.20) twice.

1. bar.inp with *FREQUENCY, SOLVER=MATRIXSTORAGE: ccx writes the assembled stiffness bar.sti, mass
   bar.mas ("row column value", upper triangle) and the equation file bar.dof ("node.direction").
2. bar_modes.inp (the same mesh, *FREQUENCY for 16 modes, free): ccx's own frequencies bar_modes.dat
   and mode shapes bar_modes.frd.

Run: python3 tests/data/fe/calculix/make_fixture.py (needs ccx on PATH)."""
import pathlib
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent))
import bar_fixture as bar  # noqa: E402

HERE = pathlib.Path(__file__).resolve().parent


def deck(step):
    lines = ["** bar 1.0 x 0.1 x 0.1 m, 10 x 2 x 2 C3D8 (tests/data/fe/bar_fixture.py)", "*NODE, NSET=NALL"]
    lines += [f"{n}, {x:.6f}, {y:.6f}, {z:.6f}" for n, x, y, z in bar.nodes()]
    lines.append("*ELEMENT, TYPE=C3D8, ELSET=EALL")
    lines += [f"{e}, " + ", ".join(map(str, ns)) for e, ns in bar.bricks()]
    for name, i in (("X0", 0), ("X1", bar.NX)):
        ids = bar.face_set(i)
        lines.append(f"*NSET, NSET={name}")
        lines += [", ".join(map(str, ids[c:c + 8])) for c in range(0, len(ids), 8)]
    lines += ["*MATERIAL, NAME=STEEL", "*ELASTIC", f"{bar.E:g}, {bar.NU:g}", "*DENSITY", f"{bar.RHO:g}",
              "*SOLID SECTION, ELSET=EALL, MATERIAL=STEEL", "*STEP"] + step + ["*END STEP"]
    return "\n".join(lines) + "\n"


def run(job, text, keep):
    with tempfile.TemporaryDirectory() as tmp:
        (pathlib.Path(tmp) / f"{job}.inp").write_text(text)
        subprocess.run(["ccx", "-i", job], cwd=tmp, check=True, stdout=subprocess.DEVNULL,
                       env={"OMP_NUM_THREADS": "1", "PATH": "/usr/bin:/bin"})
        for ext in keep:
            shutil.copy(pathlib.Path(tmp) / f"{job}{ext}", HERE / f"{job}{ext}")
    (HERE / f"{job}.inp").write_text(text)


run("bar", deck(["*FREQUENCY, SOLVER=MATRIXSTORAGE"]), [".sti", ".mas", ".dof"])
run("bar_modes", deck(["*FREQUENCY", "16", "*NODE FILE", "U"]), [".dat", ".frd"])

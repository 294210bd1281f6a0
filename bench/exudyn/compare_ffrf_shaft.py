#!/usr/bin/env python3
"""Side-by-side peer benchmark of issue 5: the same free spinning elastic shaft in RailFlex and Exudyn.

RailFlex side: build/bin/bench_ffrf_shaft (core/mbs/elastic_body, Park's method, fixed step) writes the
shaft's FE data (nodes, lumped masses, stiffness triplets, the modes it uses) and its own trajectory.
Exudyn side: the same nodes, mass matrix, stiffness matrix and mode basis go through Exudyn's
FEMinterface / ObjectFFRFreducedOrderInterface into an ObjectFFRFreducedOrder (Zwoelfer & Gerstmayr,
"The nodal-based floating frame of reference formulation with modal reduction", Acta Mech. 2021),
integrated by Exudyn's generalized-alpha solver at the same fixed step. Both are compared with the
tight CVODE reference of the RailFlex program (modal coordinates, which both codes share because the
mode basis is the same), and their wall times per simulated second are printed with the ratio.

Usage (Exudyn from PyPI in a virtual environment; not needed by CI):
  python3 -m venv /tmp/exu && /tmp/exu/bin/pip install exudyn numpy scipy
  /tmp/exu/bin/python bench/exudyn/compare_ffrf_shaft.py [--build build] [--step 5e-5] [--end 0.2]
"""
import argparse
import json
import pathlib
import subprocess
import tempfile
import time

import numpy as np
import scipy.sparse as sp

import exudyn as exu
import exudyn.itemInterface as eii
from exudyn.FEM import FEMinterface, ObjectFFRFreducedOrderInterface


def run_railflex(build, out, args):
    cmd = [str(pathlib.Path(build) / "bin" / "bench_ffrf_shaft"), str(out), "--step", str(args.step), "--end",
           str(args.end), "--modes", str(args.modes), "--spin", str(args.spin)]
    subprocess.run(cmd, check=True)
    return json.loads((out / "railflex.json").read_text())


def exudyn_run(out, args, spectral_radius, modified_newton):
    nodes = np.loadtxt(out / "shaft_nodes.txt")
    mass = np.loadtxt(out / "shaft_mass.txt")
    triplets = np.loadtxt(out / "shaft_K.txt")
    modes = np.loadtxt(out / "shaft_modes.txt", ndmin=2)
    wdot0 = np.loadtxt(out / "initial_modal_velocity.txt", ndmin=1)
    n = 3 * len(nodes)

    fem = FEMinterface()
    fem.nodes = {"Position": nodes}
    fem.massMatrix = sp.diags(np.repeat(mass, 3)).tocsr()
    fem.stiffnessMatrix = sp.csr_matrix((triplets[:, 2], (triplets[:, 0].astype(int), triplets[:, 1].astype(int))),
                                        shape=(n, n))
    fem.modeBasis = {"matrix": modes, "type": "NormalModes"}
    fem.surface = []

    SC = exu.SystemContainer()
    mbs = SC.AddSystem()
    cms = ObjectFFRFreducedOrderInterface(fem)
    body = cms.AddObjectFFRFreducedOrder(mbs, positionRef=[0, 0, 0], initialVelocity=[0, 0, 0],
                                         initialAngularVelocity=[0, args.spin, 0], gravity=[0, 0, 0])
    generic = body["nGenericODE2"]
    mbs.SetNodeParameter(generic, "initialCoordinates_t", list(wdot0))
    mbs.Assemble()

    settings = exu.SimulationSettings()
    steps = int(round(args.end / args.step))
    settings.timeIntegration.numberOfSteps = steps
    settings.timeIntegration.endTime = args.end
    settings.timeIntegration.generalizedAlpha.spectralRadius = spectral_radius
    settings.timeIntegration.newton.useModifiedNewton = modified_newton
    settings.timeIntegration.verboseMode = 0
    settings.solution.file.write = False
    settings.show.computationTime = False
    settings.show.statistics = False

    # A C++ sensor records the modal coordinates every millisecond (no Python in the time loop).
    sensor = mbs.AddSensor(eii.SensorNode(nodeNumber=generic, storeInternal=True, writeToFile=False,
                                          outputVariableType=exu.OutputVariableType.Coordinates))
    settings.solution.sensors.writePeriod = 1e-3
    mbs.Assemble()
    start = time.perf_counter()
    mbs.SolveDynamic(settings)
    wall = time.perf_counter() - start
    samples = np.array(mbs.GetSensorStoredData(sensor))
    return samples, wall


def max_error(trajectory, reference):
    """Largest modal-coordinate error over the run, relative to the reference's largest amplitude."""
    t_ref = reference[:, 0]
    errors = []
    for row in trajectory:
        j = int(np.argmin(np.abs(t_ref - row[0])))
        if abs(t_ref[j] - row[0]) < 1e-9:
            errors.append(np.linalg.norm(row[1:] - reference[j, 1:]))
    return max(errors) / np.max(np.linalg.norm(reference[:, 1:], axis=1)), len(errors)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build", default="build")
    parser.add_argument("--steps", default="2e-5,1e-5,5e-6", help="fixed steps to compare [s]")
    parser.add_argument("--end", type=float, default=0.05)
    parser.add_argument("--modes", type=int, default=12)
    parser.add_argument("--spin", type=float, default=100.0)
    args = parser.parse_args()

    rows = []
    for step in [float(h) for h in args.steps.split(",")]:
        args.step = step
        out = pathlib.Path(tempfile.mkdtemp(prefix="ffrf_shaft_"))
        rf = run_railflex(args.build, out, args)
        reference = np.loadtxt(out / "reference.txt")
        park_error, _ = max_error(np.loadtxt(out / "railflex_park.txt"), reference)
        # Exudyn's fastest setting here: trapezoidal generalized-alpha (rho_inf = 1) with modified Newton
        # (full Newton measured 4-5x slower with the same result).
        traj, exu_wall = exudyn_run(out, args, 1.0, True)
        exu_error, _ = max_error(traj, reference)
        rows.append((step, rf["wall_seconds"] / args.end, park_error, exu_wall / args.end, exu_error))
    print(f"shaft: {rf['nodes']} nodes, {rf['modes']} modes, spin {args.spin} rad/s, {args.end} s simulated; "
          "errors: largest modal-coordinate error against CVODE at rtol 1e-11, relative to the amplitude")
    print(f"{'step [s]':>10} {'RailFlex s/s':>13} {'error':>9} {'Exudyn s/s':>11} {'error':>9} {'ratio':>6}")
    for step, rf_cost, rf_err, ex_cost, ex_err in rows:
        print(f"{step:10.1e} {rf_cost:13.3f} {rf_err:9.2e} {ex_cost:11.3f} {ex_err:9.2e} {ex_cost / rf_cost:6.1f}")
    # Equal accuracy: RailFlex's cost at Exudyn's error, interpolated log-log along RailFlex's sweep.
    rf_cost = np.log([r[1] for r in rows])
    rf_err = np.log([r[2] for r in rows])
    order = np.argsort(rf_err)
    for step, _, _, ex_cost, ex_err in rows:
        if rf_err.min() <= np.log(ex_err) <= rf_err.max():
            cost = np.exp(np.interp(np.log(ex_err), rf_err[order], rf_cost[order]))
            print(f"equal accuracy {ex_err:.2e} (Exudyn at h = {step:.1e}): RailFlex {cost:.3f} s/s, "
                  f"Exudyn {ex_cost:.3f} s/s, ratio {ex_cost / cost:.1f}x")


if __name__ == "__main__":
    main()

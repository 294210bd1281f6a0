"""Universal-file fixture of the bar (../bar_fixture.py), written by pyuff 2.5 (UFF.write_sets):

* bar_55.unv: 164 (units, SI), 2411 (nodes), 2412 (40 linear bricks, FE descriptor 115, plus one
  2-node rod, descriptor 11, which the importer skips with a warning), and 10 datasets 55 (data at
  nodes, normal mode, analysis type 2, 3 DOFs per node, real single precision) with the frequency and
  the modal mass (1) of each mode; 2467 permanent groups X0 and X1 (node entities, type code 7).
* bar_2414.unv: 2411, 2412, 2467 and the same 10 modes as datasets 2414 (analysis data at nodes, dataset
  location 1, analysis type 2, result type 8 displacement; mode number in record 10 field 6, frequency
  and eigenvalue in record 12 fields 2 and 3).

The modes are the elastic modes 7-16 of CalculiX's matrices of the bar by scipy.linalg.eigh,
mass-normalized. pyuff writes 5 significant digits (E13.5) for 55 and 2414 values.

Run after calculix/make_fixture.py: python3 tests/data/fe/unv/make_fixture.py (pyuff, scipy)."""
import math
import pathlib
import sys

import numpy as np
import pyuff

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent))
import bar_fixture as bar  # noqa: E402

HERE = pathlib.Path(__file__).resolve().parent
nodes = bar.nodes()
ids = np.array([n for n, *_ in nodes], dtype=float)
mesh_sets = [
    {"type": 2411, "node_nums": ids, "def_cs": np.ones(len(nodes)), "disp_cs": np.ones(len(nodes)),
     "color": np.ones(len(nodes)), "x": np.array([p[1] for p in nodes]), "y": np.array([p[2] for p in nodes]),
     "z": np.array([p[3] for p in nodes])},
]
elements = {"type": 2412}
bricks = bar.bricks()
elements[115] = [{"element_nums": e, "fe_descriptor": 115, "phys_table": 1, "mat_table": 1, "color": 7,
                  "num_nodes": 8, "nodes_nums": ns} for e, ns in bricks]
elements[11] = [{"element_nums": len(bricks) + 1, "fe_descriptor": 11, "phys_table": 1, "mat_table": 1, "color": 7,
                 "num_nodes": 2, "beam_orientation": 0, "beam_foreend_cross": 0, "beam_aftend_cross": 0,
                 "nodes_nums": [1, 2]}]
mesh_sets.append(elements)
groups = []
for number, (name, i) in enumerate((("X0", 0), ("X1", bar.NX)), start=1):
    ids_face = bar.face_set(i)
    groups.append({"group_number": number, "group_name": name, "entity_type_code": [7] * len(ids_face),
                   "entity_tag": ids_face, "entity_node_leaf_id": [2] * len(ids_face),
                   "entity_component_id": [0] * len(ids_face),
                   **{f"active_{kind}_set_no_for_group": 0
                      for kind in ("constraint", "restraint", "load", "dof", "temperature", "contact")}})
mesh_sets.append({"type": 2467, "groups": groups})

w, V = bar.modes(16)
modes = range(6, 16)


def freq(m):
    return math.sqrt(max(w[m], 0.0)) / (2 * math.pi)


sets55 = [{"type": 164, "units_code": 1, "units_description": "SI - meter (newton)", "temp_mode": 2,
           "length": 1.0, "force": 1.0, "temp": 1.0, "temp_offset": 273.15}]
sets55 += mesh_sets
for i, m in enumerate(modes):
    sets55.append({"type": 55, "id1": f"mode {i + 1}", "id2": "bar", "id3": "NONE", "id4": "NONE", "id5": "NONE",
                   "model_type": 1, "analysis_type": 2, "data_ch": 2, "spec_data_type": 8, "load_case": 1,
                   "mode_n": i + 1, "freq": freq(m), "modal_m": 1.0, "modal_damp_vis": 0.0, "modal_damp_his": 0.0,
                   "node_nums": ids, "r1": V[0::3, m].copy(), "r2": V[1::3, m].copy(), "r3": V[2::3, m].copy()})
sets2414 = list(mesh_sets)
for i, m in enumerate(modes):
    sets2414.append({"type": 2414, "analysis_dataset_label": i + 1, "analysis_dataset_name": f"mode {i + 1}",
                     "dataset_location": 1, "id1": "bar", "id2": "NONE", "id3": f"mode {i + 1}", "id4": "NONE",
                     "id5": "NONE", "model_type": 1, "analysis_type": 2, "data_characteristic": 2, "result_type": 8,
                     "data_type": 2, "number_of_data_values_for_the_data_component": 3,
                     "record10_field1": 1, "record10_field2": 1, "record10_field3": 1, "record10_field4": 0,
                     "record10_field5": 0, "record10_field6": i + 1, "record10_field7": 0, "record10_field8": 0,
                     "record12_field1": 0.0, "record12_field2": freq(m), "record12_field3": w[m],
                     "record12_field4": 1.0, "node_nums": ids.astype(int),
                     "data_at_node": np.column_stack([V[0::3, m], V[1::3, m], V[2::3, m]])})
for name, sets in (("bar_55.unv", sets55), ("bar_2414.unv", sets2414)):
    path = HERE / name
    path.unlink(missing_ok=True)
    pyuff.UFF(str(path)).write_sets(sets, mode="add")

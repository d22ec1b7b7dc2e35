"""Unbalance-response peer results for the ROSS example rotors with speed tables, seals,
pedestals, layers and taper.

Output: testdata/ross/unbalance_response.json
For each rotor: complex x and y response (x(t) = Re(X e^{i w t}), 0-peak, m) at every shaft
node for unbalances at two nodes, over a list of speeds, from
Rotor.run_unbalance_response on the 4-DOF model.
"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import (REPO, TESTDATA, convert_6dof_to_4dof, np, provenance, rs,  # noqa: E402
                     write_json)

CASES = [
    # file, unbalance nodes, magnitudes (kg m), phases (rad), speeds (rad/s)
    ("testdata/reference/ross_features_example.ross.toml", [2, 4], [2e-4, 1e-4],
     [0.0, 1.2], np.linspace(40.0, 900.0, 12)),
    ("testdata/ross/tapered_example.ross.toml", [3, 6], [1e-4, 5e-5],
     [0.3, 3.0], np.linspace(30.0, 800.0, 12)),
]

if __name__ == "__main__":
    results = []
    for path, nodes, mags, phases, speeds in CASES:
        rotor = rs.Rotor.load(REPO / path)
        r4 = convert_6dof_to_4dof(rotor)
        resp = r4.run_unbalance_response(nodes, mags, phases, speeds)
        fr = np.asarray(resp.forced_resp)
        n_shaft = len(rotor.nodes_pos)
        per_node = {}
        for n in range(n_shaft):
            per_node[str(n)] = {
                "x": [[float(v.real), float(v.imag)] for v in fr[4 * n]],
                "y": [[float(v.real), float(v.imag)] for v in fr[4 * n + 1]],
            }
        results.append({
            "model_file": path,
            "unbalance_nodes": nodes,
            "unbalance_magnitude_kg_m": mags,
            "unbalance_phase_rad": phases,
            "speeds_rad_s": [float(s) for s in speeds],
            "response": per_node,
        })
        print(path, "max |x| at node", nodes[0], np.max(np.abs(fr[4 * nodes[0]])))
    out = {
        "title": "ROSS peer results: unbalance response of the ROSS example rotors",
        "provenance": provenance(
            "r4 = convert_6dof_to_4dof(ross.Rotor.load(file)); "
            "r4.run_unbalance_response(nodes, magnitudes, phases, speeds).forced_resp",
            __file__),
        "units": "response complex 0-peak displacement [re, im] in m with x(t) = Re(X e^{i w t}); "
                 "unbalance m*e in kg*m, phase rad from +x in the direction of rotation; speeds rad/s",
        "cases": results,
    }
    write_json("unbalance_response.json", out)

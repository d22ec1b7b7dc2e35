"""ROSS 3.1 time responses of Friswell 5.9.1 (rotorlab transient test 3).

The rotor is tools/ross/_common.friswell_rotor() in ROSS's lateral 4-DOF form (the same model
as examples/friswell_5_9_1.toml, checked against it by the unbalance-response tests). Unbalance
1e-4 kg*m at node 2, phase 0, from rest.
  constant: 2500 rpm, t = 0..0.3 s (3001 samples); Rotor.time_response(speed, F, t), which for a
            constant speed is scipy.signal.lsim of the state-space model (no Newmark).
  run_up:   0 -> 4000 rpm linearly over 1.0 s (10001 samples, dt = 1e-4 s);
            Rotor.time_response(speed_array, F, t) -> integrate_system: ROSS's own Newmark
            (beta 1/4, gamma 1/2) with C + speed*G and K + accel*Ksdt.
  run_up_kst_g: the same with Ksdt := G (the angular-acceleration term rotorlab uses).
Forces: Rotor.unbalance_force_over_time (Fx = me(w^2 cos + a sin), Fy = me(w^2 sin - a cos)).
Stored: x, y of nodes 2 and 4 every 10th sample.
Run: /work/venv-ross/bin/python tools/transient/ross_friswell.py
"""
import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "ross"))
from _common import convert_6dof_to_4dof, friswell_rotor, np, provenance, _default  # noqa: E402

REPO = Path(__file__).resolve().parents[2]
rotor = convert_6dof_to_4dof(friswell_rotor())
nd = rotor.number_dof
node, mag, phase = 2, 1e-4, 0.0
out_nodes = [2, 4]


def record(t, yout, every=10):
    r = {"time_s": t[::every].tolist()}
    for n in out_nodes:
        r[f"node{n}_x_m"] = yout[::every, nd * n].tolist()
        r[f"node{n}_y_m"] = yout[::every, nd * n + 1].tolist()
    return r


res = {}
# constant speed (lsim)
w = 2500 * np.pi / 30
t = np.linspace(0.0, 0.3, 3001)
F = rotor.unbalance_force_over_time([node], [mag], [phase], w, t).T
_, yout, _ = rotor.time_response(w, F, t)
res["constant"] = {"speed_rad_s": w, "method": "Rotor.time_response (scipy.signal.lsim)",
                   **record(t, yout)}
# run-up (ROSS Newmark)
t = np.linspace(0.0, 1.0, 10001)
speed = np.linspace(0.0, 4000 * np.pi / 30, len(t))
F = rotor.unbalance_force_over_time([node], [mag], [phase], speed, t).T
_, yout, _ = rotor.time_response(speed, F, t)
res["run_up"] = {"from_rad_s": 0.0, "to_rad_s": float(speed[-1]), "duration_s": 1.0,
                 "dt_s": 1e-4,
                 "method": "Rotor.time_response(speed array) -> integrate_system (Newmark, Ksdt)",
                 **record(t, yout)}
# the same run-up with Ksdt replaced by G (rotorlab's K_st = G, docs/transient.md)
_, yout, _ = rotor.time_response(speed, F, t, Ksdt=rotor.G())
res["run_up_kst_g"] = {"from_rad_s": 0.0, "to_rad_s": float(speed[-1]), "duration_s": 1.0,
                       "dt_s": 1e-4,
                       "method": "as run_up, with integrate_system(..., Ksdt=rotor4.G())",
                       **record(t, yout)}
out = {
    "provenance": provenance(
        "rotor4 = convert_6dof_to_4dof(friswell_rotor()); "
        "F = rotor4.unbalance_force_over_time([2], [1e-4], [0], speed, t); "
        "rotor4.time_response(speed, F.T, t)", __file__,
        {"script": "tools/transient/ross_friswell.py"}),
    "unbalance": {"node": node, "magnitude_kg_m": mag, "angle_deg": 0.0},
    **res,
}
path = REPO / "testdata" / "transient" / "ross_friswell.json"
with open(path, "w") as f:
    json.dump(out, f, indent=1, default=_default)
    f.write("\n")
print("wrote", path)

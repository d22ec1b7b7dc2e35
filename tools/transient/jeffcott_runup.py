"""Reference run-up of a Jeffcott rotor through its critical speed (rotorlab transient test 2).

The rotor: a massless steel shaft (E = 211 GPa, 20 mm, 1.0 m) on two bearings of 1e8 N/m with
a 10 kg point mass at mid-span and rotor Rayleigh damping C = alpha*M (alpha = 2*zeta*wn).
Per plane it is one DOF: m x'' + alpha m x' + k x = F(t), with the closed-form stiffness
k = 1/(L^3/(48 E I) + 1/(2 k_b)) (simply supported beam, centre load, plus the two springs).
The unbalance m_u e at angle phi, rotor angle theta = w0 t + a t^2/2 (linear ramp):
  Fx = m_u e (W^2 cos(theta+phi) + a sin(theta+phi)),  Fy = m_u e (W^2 sin(theta+phi) - a cos(theta+phi))
Integrated with scipy solve_ivp (DOP853, rtol 1e-10, atol 1e-16) from rest.
Run: /work/venv-ross/bin/python tools/transient/jeffcott_runup.py > testdata/transient/jeffcott_runup.json
"""
import json
import sys

import numpy as np
import scipy
from scipy.integrate import solve_ivp

E, d, L, kb, m = 211e9, 0.020, 1.0, 1e8, 10.0
I = np.pi * d**4 / 64
k = 1.0 / (L**3 / (48 * E * I) + 1.0 / (2 * kb))
wn = np.sqrt(k / m)
zeta = 0.02
alpha = 2 * zeta * wn
mu_e, phi = 1e-4, np.deg2rad(30.0)
w0, w1, T = 0.0, 1800.0 * np.pi / 30.0, 4.0
acc = (w1 - w0) / T


def rhs(t, s):
    x, y, vx, vy = s
    W = w0 + acc * t
    th = w0 * t + 0.5 * acc * t * t + phi
    fx = mu_e * (W * W * np.cos(th) + acc * np.sin(th))
    fy = mu_e * (W * W * np.sin(th) - acc * np.cos(th))
    return [vx, vy, (fx - alpha * m * vx - k * x) / m, (fy - alpha * m * vy - k * y) / m]


t_eval = np.linspace(0.0, T, 801)
sol = solve_ivp(rhs, (0.0, T), [0, 0, 0, 0], method="DOP853", rtol=1e-10, atol=1e-16,
                t_eval=t_eval)
assert sol.success
out = {
    "provenance": {
        "script": "tools/transient/jeffcott_runup.py",
        "tool": f"scipy {scipy.__version__} solve_ivp DOP853 rtol=1e-10 atol=1e-16, numpy {np.__version__}",
        "python": sys.version.split()[0],
        "equation": "m x'' + alpha m x' + k x = m_u e (W^2 cos(th+phi) + a sin(th+phi)), y likewise with (sin, -cos)",
    },
    "model": {"E_pa": E, "d_m": d, "L_m": L, "k_bearing_n_m": kb, "mass_kg": m,
              "k_n_m": k, "wn_rad_s": wn, "zeta": zeta, "rayleigh_alpha_1_s": alpha},
    "unbalance": {"node": 1, "magnitude_kg_m": mu_e, "angle_deg": 30.0},
    "run_up": {"from_rad_s": w0, "to_rad_s": w1, "duration_s": T},
    "time_s": sol.t.tolist(),
    "x_m": sol.y[0].tolist(),
    "y_m": sol.y[1].tolist(),
}
json.dump(out, sys.stdout, indent=1)

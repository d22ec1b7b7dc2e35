"""Peer result for the damped-root table of `rotorlab torsion`: the state-space eigenvalues of
testdata/torsion/overdamped_root.toml, computed with numpy from M, C, K written out by hand.

Train: J = diag(2, 5, 1) kg*m^2; shaft k1 between J1 and J2, k = 1e5 N*m/rad, c = 20 N*m*s/rad;
shaft k2 between J2 and J3 from geometry, k = G*pi*(od^4 - id^4)/(32*L) with G = 80 GPa,
od = 30 mm, id = 10 mm, L = 0.5 m, c = 10 N*m*s/rad; a damper of 5 N*m*s/rad from J3 to ground.
The first-order form [[0, I], [-M^-1 K, -M^-1 C]] has 6 eigenvalues: 0 (rigid body), one real
overdamped root and two conjugate pairs. Each root is written once (Im >= 0), ascending in |lambda|,
as (Re, Im) in rad/s and as damped frequency Im/(2 pi), |lambda|/(2 pi) in Hz and
zeta = -Re/|lambda|.

Writes testdata/torsion/damped_roots_numpy.json.
Run: /work/venv-ross/bin/python tools/torsion/damped_roots_numpy.py
"""

import json
import pathlib

import numpy as np

OUT = pathlib.Path(__file__).resolve().parents[2] / "testdata" / "torsion" / "damped_roots_numpy.json"

G, OD, ID, L = 80e9, 0.030, 0.010, 0.5
k1, c1 = 1e5, 20.0
k2, c2 = G * np.pi * (OD**4 - ID**4) / (32 * L), 10.0
c3 = 5.0
M = np.diag([2.0, 5.0, 1.0])
K = np.array([[k1, -k1, 0.0], [-k1, k1 + k2, -k2], [0.0, -k2, k2]])
C = np.array([[c1, -c1, 0.0], [-c1, c1 + c2, -c2], [0.0, -c2, c2 + c3]])
n = 3
Mi = np.linalg.inv(M)
A = np.block([[np.zeros((n, n)), np.eye(n)], [-Mi @ K, -Mi @ C]])
lam = np.linalg.eigvals(A)
# one root per conjugate pair (Im > 0); a real root (|Im| below round-off) on its own
TOL = 1e-9
roots = sorted((z for z in lam if z.imag > -TOL), key=abs)
out = []
for z in roots:
    re = float(z.real)
    im = float(z.imag) if z.imag > TOL else 0.0
    mag = abs(complex(re, im))
    out.append(
        {
            "re_rad_s": re,
            "im_rad_s": im,
            "damped_frequency_hz": im / (2 * np.pi),
            "undamped_frequency_hz": mag / (2 * np.pi),
            "damping_ratio": (-re / mag) if mag > 1e-9 else None,
        }
    )
OUT.write_text(
    json.dumps(
        {
            "provenance": f"numpy {np.__version__} numpy.linalg.eigvals of the first-order form, tools/torsion/damped_roots_numpy.py",
            "train": "testdata/torsion/overdamped_root.toml",
            "k2_n_m_rad": k2,
            "roots": out,
        },
        indent=1,
    )
    + "\n"
)
print(json.dumps(out, indent=1))

"""Q_0 of the first forward mode of the lightly damped API 617 compressor
(testdata/ross/api617_light.toml: examples/api617_compressor.toml with bearing damping cut to
300 N*s/m) at MCS 10500 rpm, from ROSS 3.1 `run_modal`, with a cross-coupled stiffness
Q (kxy = Q, kyx = -Q) at node 13 (z = 0.6 m, mid-span between the bearings):

- Level I model (no seal): Q_0, and the log decrement at Q_A = 522377.8 N/m;
- complete model (with the balance-piston seal): Q_0 (what `rotorlab stability --q-sweep` finds).

The first forward mode is the lowest mode ROSS's `whirl_direction()` calls "Forward" at Q = 0;
it is followed in Q by the nearest damped frequency (it moves by < 1 Hz over the range, far from
the other modes). The ROSS rotor is built element by element to mirror the rotorlab mesh
(26 elements, nodes as rotorlab makes them; tapered thrust end as linear-taper ROSS elements).

Run from the repository root: /work/venv-ross/bin/python tools/ross/api617_light_q0.py
"""

from _common import np, rs, provenance, write_json
from scipy.optimize import brentq
from scipy.interpolate import PchipInterpolator

steel = rs.Material(name="steel_rl", rho=7810, E=211e9, G_s=81.2e9)
z = [0, .05, .1, .15, .2, .25, .3, .35, .4, .45, .48, .5, .55, .6, .65, .7, .72, .75, .8, .85,
     .9, .95, 1.0, 1.05, 1.1, 1.15, 1.2]


def od(za, zb):
    zm = (za + zb) / 2
    if zm < 0.15:
        return .06, .06
    if zm < 0.25:
        return .07, .07
    if zm < 0.95:
        return .1, .1
    if zm < 1.05:
        return .07, .07
    f = lambda x: .07 + (.05 - .07) * (x - 1.05) / 0.15  # noqa: E731
    return f(za), f(zb)


shaft = []
for i in range(len(z) - 1):
    a, b = od(z[i], z[i + 1])
    shaft.append(rs.ShaftElement(L=z[i + 1] - z[i], idl=0, odl=a, idr=0, odr=b, material=steel,
                                 n=i, shear_effects=True, rotary_inertia=True, gyroscopic=True))


def impeller(n):
    D, d, w = .38, .1, .06
    m = 7810 * np.pi * w * (D**2 - d**2) / 4
    ip = m * (D**2 + d**2) / 8
    return rs.DiskElement(n=n, m=m, Ip=ip, Id=ip / 2 + m * w**2 / 12)


disks = [rs.DiskElement(n=1, m=8, Ip=.02, Id=.012), impeller(10), impeller(16)]
spd = np.array([0, 4000, 8000, 12000]) * np.pi / 30
kxx = np.array([30, 36, 44, 52]) * 1e6
kyy = np.array([40, 46, 54, 62]) * 1e6
W = 10500 * np.pi / 30
QA = 522377.8195488722


def P(v):
    return float(PchipInterpolator(spd, v)(W))


def rotor(q, seal):
    b = [rs.BearingElement(n=n, kxx=P(kxx), kyy=P(kyy), cxx=300, cyy=300) for n in (4, 22)]
    if seal:
        b.append(rs.SealElement(n=13, kxx=0, kyy=0, kxy=0.8e6, kyx=-0.8e6, cxx=400, cyy=400))
    if q:
        b.append(rs.BearingElement(n=13, kxx=0, kyy=0, cxx=0, kxy=q, kyx=-q))
    return rs.Rotor(shaft, disks, b)


def first_forward(seal):
    m = rotor(0.0, seal).run_modal(speed=W, num_modes=12)
    wh = m.whirl_direction()
    i = [j for j in np.argsort(m.wd) if wh[j] == "Forward"][0]
    return m.wd[i]


def mode(q, seal, wd0):
    m = rotor(q, seal).run_modal(speed=W, num_modes=12)
    i = int(np.argmin(abs(m.wd - wd0)))
    return m.log_dec[i], m.wd[i] / 2 / np.pi, m.whirl_direction()[i]


out = {"provenance": provenance(
    "Rotor.run_modal(speed=10500 rpm, num_modes=12); brentq on the log decrement of the first "
    "forward mode against Q at node 13 (xtol 1 N/m)", "tools/ross/api617_light_q0.py",
    {"rotorlab_model": "testdata/ross/api617_light.toml", "bearings": "kxx, kyy PCHIP-interpolated in "
     "the table at 10500 rpm, cxx = cyy = 300 N*s/m"})}
for key, seal, hi in (("level1_no_seal", False, 5.3e5), ("complete_with_seal", True, 2.5e5)):
    wd0 = first_forward(seal)
    ld0, f0, wh0 = mode(0.0, seal, wd0)
    q0 = brentq(lambda q: mode(q, seal, wd0)[0], 0.0, hi, xtol=1.0)
    out[key] = {"first_forward_hz": f0, "log_dec_at_q0_0": ld0, "whirl": wh0, "q0_n_m": q0}
    if not seal:
        out[key]["log_dec_at_qa"] = mode(QA, seal, wd0)[0]
        out[key]["qa_n_m"] = QA
write_json("api617_light_q0.json", out)

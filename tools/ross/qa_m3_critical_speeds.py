"""1x critical speeds of the QA rotor m3 (testdata/qa/m3_speed_tables.toml): two disks on a
1 m shaft, both bearings with PCHIP speed tables of stiffness, cross-coupling and heavy
low-speed damping (c = 80 kN s/m at 1000 rpm).

Output: testdata/ross/qa_m3_critical_speeds.json

Every ROSS root (run_modal, dense) with damping ratio < 1/sqrt(2) is scanned on a 25 rpm grid
from 1 to 15000 rpm for sign changes of wd_k(W) - W (k the index in ROSS's ascending-wd order);
each change is refined by brentq and kept only if, at the refined speed, some root has
|wd - W| <= 1e-9 W (an index change of the sorted list is not a crossing). This is independent
of any mode tracking.
"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import convert_6dof_to_4dof, np, provenance, rs, write_json  # noqa: E402
from scipy.optimize import brentq  # noqa: E402

RPM = np.array([1000, 3000, 4000, 7000, 10000.0])
W = RPM * np.pi / 30
TAB = dict(
    kxx=[30e6, 45e6, 42e6, 60e6, 90e6],
    kyy=[50e6, 52e6, 70e6, 71e6, 75e6],
    kxy=[2e6, 9e6, 14e6, 20e6, 35e6],
    kyx=[-5e6, -12e6, -16e6, -25e6, -40e6],
    cxx=[8e4, 5e4, 4.5e4, 3e4, 2.2e4],
    cyy=[9e4, 7e4, 5e4, 4e4, 3e4],
    cxy=[1e3, 2e3, 1.5e3, 3e3, 1e3],
    cyx=[1e3, 2e3, 1.5e3, 3e3, 1e3],
)


def rotor():
    steel = rs.materials.steel
    els = [rs.ShaftElement(L=0.05, idl=0, odl=0.1, material=steel, n=i) for i in range(20)]
    disks = [rs.DiskElement(n=7, m=40.0, Id=0.4, Ip=0.75, tag="d1"),
             rs.DiskElement(n=13, m=40.0, Id=0.4, Ip=0.75, tag="d2")]
    b = [rs.BearingElement(n=n, speed=W, interpolation="pchip", tag=t,
                           **{k: np.array(v) for k, v in TAB.items()})
         for n, t in ((1, "B1"), (19, "B2"))]
    return convert_6dof_to_4dof(rs.Rotor(els, disks, b))


R = rotor()
NM = 16


def roots(w):
    m = R.run_modal(w, num_modes=2 * NM, sparse=False)
    wd = np.array(m.wd)
    z = np.array(m.damping_ratio)
    keep = (wd > 0) & (z < 1 / np.sqrt(2))
    return wd[keep], z[keep], np.array(m.log_dec)[keep], m


if __name__ == "__main__":
    grid = np.linspace(1.0, 15000.0, 601) * np.pi / 30
    NK = 8
    vals = np.full((len(grid), NK), np.nan)
    for i, w in enumerate(grid):
        wd = roots(w)[0]
        vals[i, : min(NK, len(wd))] = wd[:NK] - w
    found = []
    for k in range(NK):
        for i in range(len(grid) - 1):
            a, b = vals[i, k], vals[i + 1, k]
            if not (np.isfinite(a) and np.isfinite(b)) or np.sign(a) == np.sign(b):
                continue

            def g(w, k=k):
                return roots(w)[0][k] - w

            try:
                ws = brentq(g, grid[i], grid[i + 1], xtol=1e-12, rtol=1e-14)
            except ValueError:
                continue
            wd, z, ld, m = roots(ws)
            j = int(np.argmin(np.abs(wd - ws)))
            if abs(wd[j] - ws) <= 1e-9 * ws:
                found.append({"speed_rad_s": ws, "speed_rpm": ws * 30 / np.pi,
                              "frequency_hz": wd[j] / (2 * np.pi), "log_dec": ld[j],
                              "damping_ratio": z[j]})
            else:
                print(f"rejected index change near {ws * 30 / np.pi:.2f} rpm "
                      f"(residual {abs(wd[j] - ws):.3e} rad/s)")
    found.sort(key=lambda c: c["speed_rad_s"])
    for c in found:
        print(c)
    write_json("qa_m3_critical_speeds.json", {
        "provenance": provenance(
            "Rotor.run_modal(w, num_modes=32, sparse=False) on a 601-point grid 1..15000 rpm, "
            "roots with damping_ratio < 1/sqrt(2); brentq(xtol=1e-12, rtol=1e-14) on "
            "wd_k(w) - w; kept if some root has |wd - w| <= 1e-9 w at the root",
            __file__),
        "model": "testdata/qa/m3_speed_tables.toml (QA rotor m3, PCHIP bearing tables)",
        "order": 1,
        "critical_speeds": found,
    })

"""Smallest log decrement of the QA rotor m2 (testdata/qa/m2_unstable_fan.toml): an overhung
fan on two bearings with a cross-coupled seal (kxy = -kyx = 1.5 MN/m), unstable from a few
tens of rpm on.

Output: testdata/ross/qa_m2_log_dec.json

At each speed: the smallest log decrement of the 16 lowest-frequency oscillatory roots of
Rotor.run_modal (dense), and the speed (brentq on that minimum) where it crosses zero.
"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import convert_6dof_to_4dof, np, provenance, rs, write_json  # noqa: E402
from scipy.optimize import brentq  # noqa: E402


def rotor():
    steel = rs.materials.steel
    els = [rs.ShaftElement(L=0.05, idl=0, odl=0.09, material=steel, n=i) for i in range(12)]
    els += [rs.ShaftElement(L=0.05, idl=0, odl=0.07, material=steel, n=12 + i) for i in range(4)]
    disks = [rs.DiskElement(n=16, m=80.0, Id=2.1, Ip=4.0, tag="fan"),
             rs.DiskElement(n=1, m=5.0, Id=0.01, Ip=0.015, tag="hub")]
    b = [rs.BearingElement(n=2, kxx=2e8, kyy=3e8, cxx=3e3, cyy=4e3, tag="NDE"),
         rs.BearingElement(n=11, kxx=2e8, kyy=3e8, cxx=3e3, cyy=4e3, tag="DE"),
         rs.SealElement(n=14, kxx=2e6, kyy=2e6, kxy=1.5e6, kyx=-1.5e6, cxx=600, cyy=600,
                        tag="seal")]
    return convert_6dof_to_4dof(rs.Rotor(els, disks, b))


R = rotor()


def least(w):
    m = R.run_modal(w, num_modes=40, sparse=False)
    wd = np.array(m.wd)
    ld = np.array(m.log_dec)
    keep = wd > 1e-6 * np.abs(np.array(m.evalues)).max()
    wd, ld = wd[keep][:16], ld[keep][:16]
    k = int(np.argmin(ld))
    return ld[k], wd[k] / (2 * np.pi)


if __name__ == "__main__":
    rpms = [0.0, 20.0, 40.0, 1000.0, 3000.0, 5000.0, 5500.0, 6000.0, 6500.0, 7000.0]
    rows = []
    for rpm in rpms:
        ld, f = least(rpm * np.pi / 30)
        rows.append({"speed_rpm": rpm, "min_log_dec": ld, "frequency_hz": f})
        print(rows[-1])
    onset = brentq(lambda w: least(w)[0], 1e-3, 40 * np.pi / 30, xtol=1e-10)
    print("onset rpm", onset * 30 / np.pi)
    write_json("qa_m2_log_dec.json", {
        "provenance": provenance(
            "Rotor.run_modal(w, num_modes=40, sparse=False); min log_dec of the 16 lowest "
            "oscillatory roots; onset by brentq(xtol=1e-10) on that minimum in (0, 40] rpm",
            __file__),
        "model": "testdata/qa/m2_unstable_fan.toml (QA rotor m2)",
        "speeds": rows,
        "onset_rpm": onset * 30 / np.pi,
    })

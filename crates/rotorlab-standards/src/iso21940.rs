//! ISO 21940-11:2016 *Mechanical vibration — Rotor balancing — Part 11: Procedures and
//! tolerances for rotors with rigid behaviour*: balance quality grades, the permissible
//! residual unbalance and its allocation to two correction planes.

use crate::{StandardsError, non_negative, positive};
use serde::Serialize;

/// The edition these formulas follow.
pub const EDITION: &str = "ISO 21940-11:2016";

/// `1000 · 60/(2π)`: the factor of `U_per [g·mm] = 9549 · G [mm/s] · m [kg] / n [rpm]`.
pub const FACTOR: f64 = 60_000.0 / (2.0 * std::f64::consts::PI);

/// A balance quality grade `G` (the product e·Ω in mm/s) with typical rotors (ISO 21940-11
/// Table 1, abridged).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Grade {
    /// grade label, e.g. "G 6.3"
    pub name: &'static str,
    /// e·Ω, mm/s
    pub e_omega_mm_s: f64,
    /// typical machinery
    pub examples: &'static str,
}

/// The grades of ISO 21940-11 Table 1 (examples abridged).
pub const GRADES: [Grade; 11] = [
    Grade {
        name: "G 4000",
        e_omega_mm_s: 4000.0,
        examples: "crankshaft drives of rigidly mounted slow marine diesel engines with an uneven number of cylinders",
    },
    Grade {
        name: "G 1600",
        e_omega_mm_s: 1600.0,
        examples: "crankshaft drives of rigidly mounted large two-cycle engines",
    },
    Grade {
        name: "G 630",
        e_omega_mm_s: 630.0,
        examples: "crankshaft drives of rigidly mounted large four-cycle engines; elastically mounted marine diesel engines",
    },
    Grade {
        name: "G 250",
        e_omega_mm_s: 250.0,
        examples: "crankshaft drives of rigidly mounted fast four-cylinder diesel engines",
    },
    Grade {
        name: "G 100",
        e_omega_mm_s: 100.0,
        examples: "crankshaft drives of fast diesel engines with six or more cylinders; complete car, truck and locomotive engines",
    },
    Grade {
        name: "G 40",
        e_omega_mm_s: 40.0,
        examples: "car wheels, wheel rims, wheel sets, drive shafts; crankshaft drives of elastically mounted fast engines",
    },
    Grade {
        name: "G 16",
        e_omega_mm_s: 16.0,
        examples: "drive shafts with special requirements; parts of crushing and agricultural machinery; crankshafts of car/truck engines",
    },
    Grade {
        name: "G 6.3",
        e_omega_mm_s: 6.3,
        examples: "process plant machines; marine main turbine gears; centrifuges; pumps, fans; electrical armatures; machine tools; general machinery parts",
    },
    Grade {
        name: "G 2.5",
        e_omega_mm_s: 2.5,
        examples: "gas and steam turbines incl. marine main turbines; rigid turbo-generator rotors; turbo-compressors; machine-tool drives; medium and large armatures with special requirements; turbine-driven pumps",
    },
    Grade {
        name: "G 1",
        e_omega_mm_s: 1.0,
        examples: "tape recorder and phonograph drives; grinding-machine drives; small electrical armatures with special requirements",
    },
    Grade {
        name: "G 0.4",
        e_omega_mm_s: 0.4,
        examples: "spindles, disks and armatures of precision grinders; gyroscopes",
    },
];

/// Look up a grade by its number (6.3, 2.5, ...); `None` when it is not in Table 1.
pub fn grade(e_omega_mm_s: f64) -> Option<&'static Grade> {
    GRADES
        .iter()
        .find(|g| (g.e_omega_mm_s - e_omega_mm_s).abs() < 1e-9 * g.e_omega_mm_s)
}

/// Permissible residual unbalance `U_per = 1000·G·m/Ω` in g·mm, i.e.
/// `9549 · G [mm/s] · m [kg] / n [rpm]`, for grade `g_mm_s`, rotor mass `mass_kg` and the
/// maximum service speed `speed_rpm`. (G 6.3, 100 kg, 3000 rpm → 2005.4 g·mm.)
pub fn permissible_residual_unbalance_g_mm(
    g_mm_s: f64,
    mass_kg: f64,
    speed_rpm: f64,
) -> Result<f64, StandardsError> {
    let g = positive("grade G (mm/s)", g_mm_s)?;
    let m = positive("rotor mass (kg)", mass_kg)?;
    let n = positive("maximum service speed (rpm)", speed_rpm)?;
    // inputs at the edges of floating point (1e300 kg at 1e-300 rpm) overflow
    positive("U_per (g*mm) from these inputs", FACTOR * g * m / n)
}

/// The permissible residual unbalance of one correction plane.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PlaneAllowance {
    /// g·mm
    pub u_per_g_mm: f64,
    /// share of the total U_per
    pub share: f64,
}

/// Allocation of `U_per` (g·mm) to two correction planes of a rotor whose centre of mass lies
/// `a` from plane 1 and `b` from plane 2 (m, both ≥ 0 for an inboard rotor, planes on either
/// side of the centre of mass): `U_1 = U_per·b/(a+b)`, `U_2 = U_per·a/(a+b)` (the lever rule of
/// ISO 21940-11 §7.2), each share limited to 30–70 % of `U_per` for an inboard rotor as that
/// clause recommends. (The 30/70 % limits were taken from secondary sources and could not be
/// checked against the standard's text here.)
pub fn allocate_two_planes(
    u_per_g_mm: f64,
    a_m: f64,
    b_m: f64,
) -> Result<[PlaneAllowance; 2], StandardsError> {
    let u = non_negative("U_per (g*mm)", u_per_g_mm)?;
    let a = non_negative("distance from the centre of mass to plane 1 (m)", a_m)?;
    let b = non_negative("distance from the centre of mass to plane 2 (m)", b_m)?;
    let l = positive("distance between the correction planes (m)", a + b)?;
    let s1 = (b / l).clamp(0.3, 0.7);
    let s2 = 1.0 - s1;
    Ok([
        PlaneAllowance {
            u_per_g_mm: u * s1,
            share: s1,
        },
        PlaneAllowance {
            u_per_g_mm: u * s2,
            share: s2,
        },
    ])
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Issue acceptance: G 6.3, 100 kg, 3000 rpm → 2005.4 g·mm (to the 0.05 g·mm the number
    /// is given to); by hand 60000/(2π)·6.3·100/3000 = 2005.352.
    /// An overflowing U_per (QA: 1e300 kg at 1e-300 rpm gave inf with exit 0) is an error.
    #[test]
    fn u_per_overflow_is_an_error() {
        let e = permissible_residual_unbalance_g_mm(2.5, 1e300, 1e-300).unwrap_err();
        assert!(e.to_string().contains("U_per"), "{e}");
    }

    #[test]
    fn u_per_reference() {
        let u = permissible_residual_unbalance_g_mm(6.3, 100.0, 3000.0).unwrap();
        assert!((u - 2005.4).abs() < 0.05, "{u}");
        assert!((u - 2_005.352_283).abs() < 1e-6, "{u}");
        // e·Ω = G: the specific unbalance e = U/m (µm = g·mm/kg) times Ω (rad/s) gives µm/s
        let e_um = u / 100.0;
        let omega = 3000.0 * std::f64::consts::PI / 30.0;
        assert!((e_um * omega / 1000.0 - 6.3).abs() < 1e-12);
        assert!(permissible_residual_unbalance_g_mm(6.3, -1.0, 3000.0).is_err());
        assert!(permissible_residual_unbalance_g_mm(6.3, 100.0, 0.0).is_err());
        assert!(permissible_residual_unbalance_g_mm(f64::NAN, 100.0, 3000.0).is_err());
    }

    #[test]
    fn two_plane_allocation() {
        // symmetric rotor: half each
        let [p1, p2] = allocate_two_planes(1000.0, 0.5, 0.5).unwrap();
        assert!((p1.u_per_g_mm - 500.0).abs() < 1e-12 && (p2.u_per_g_mm - 500.0).abs() < 1e-12);
        // lever rule: centre of mass 0.25 m from plane 1, 0.75 m from plane 2
        let [p1, p2] = allocate_two_planes(1000.0, 0.25, 0.75).unwrap();
        assert!((p1.u_per_g_mm - 700.0).abs() < 1e-9 && (p2.u_per_g_mm - 300.0).abs() < 1e-9);
        let [p1, _] = allocate_two_planes(1000.0, 0.4, 0.6).unwrap();
        assert!((p1.u_per_g_mm - 600.0).abs() < 1e-9);
        // limited to 70 %
        let [p1, p2] = allocate_two_planes(1000.0, 0.05, 0.95).unwrap();
        assert!((p1.share - 0.7).abs() < 1e-15 && (p2.share - 0.3).abs() < 1e-15);
        assert!(allocate_two_planes(1000.0, 0.0, 0.0).is_err());
        assert_eq!(grade(6.3).unwrap().name, "G 6.3");
        assert!(grade(7.0).is_none());
    }
}

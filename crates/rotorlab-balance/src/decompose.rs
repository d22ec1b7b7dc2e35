//! Static/couple decomposition of a two-plane correction (or unbalance).
//!
//! Two weights `W₁` at `z₁` and `W₂` at `z₂` (complex, kg·m) are the same as
//! - a **static** part: the resultant `S = W₁ + W₂` (its angle is where a single weight at the
//!   centre of mass would go), shared as `S/2` in each plane; plus
//! - a **couple** part: `C = (W₁ − W₂)/2` in plane 1 and `−C` in plane 2, whose moment is
//!   `C (z₁ − z₂)` (kg·m²).
//!
//! So `W₁ = S/2 + C` and `W₂ = S/2 − C` exactly. Referred to the centre of mass `z_c` the
//! dynamic unbalance is the resultant `S` at `z_c` plus the moment
//! `M_c = W₁ (z₁ − z_c) + W₂ (z₂ − z_c)` (ISO 21940-1 terms: resultant unbalance and
//! resultant moment unbalance).

use crate::vector::{Conventions, G_MM};
use num_complex::Complex64 as C64;
use serde::Serialize;

/// The decomposition, in the job's weight-angle convention.
#[derive(Debug, Clone, Serialize)]
pub struct StaticCouple {
    /// resultant (static) unbalance |W₁ + W₂|, g·mm
    pub static_g_mm: f64,
    /// its angle, deg
    pub static_angle_deg: f64,
    /// couple component per plane |W₁ − W₂|/2, g·mm (at `couple_angle_deg` in plane 1, opposite
    /// in plane 2)
    pub couple_per_plane_g_mm: f64,
    /// angle of the couple component in plane 1, deg
    pub couple_angle_deg: f64,
    /// couple moment |C (z₁ − z₂)|, g·mm² (`null` without plane positions)
    pub couple_moment_g_mm2: Option<f64>,
    /// centre of mass used for `moment_about_center_g_mm2`, m
    pub center_of_mass_m: Option<f64>,
    /// `center_of_mass_m` is the midpoint of the two planes, assumed because neither the job
    /// (`machine.center_of_mass`) nor a model gave one
    pub center_of_mass_assumed: bool,
    /// |W₁(z₁ − z_c) + W₂(z₂ − z_c)|, g·mm²
    pub moment_about_center_g_mm2: Option<f64>,
}

/// Decompose `w1` at `z1` and `w2` at `z2` (m; optional), centre of mass `zc`.
pub fn static_couple(
    conv: &Conventions,
    w1: C64,
    w2: C64,
    z1: Option<f64>,
    z2: Option<f64>,
    zc: Option<f64>,
) -> StaticCouple {
    let s = w1 + w2;
    let c = (w1 - w2) * 0.5;
    let lever = match (z1, z2) {
        (Some(a), Some(b)) => Some(a - b),
        _ => None,
    };
    let assumed = zc.is_none() && z1.is_some() && z2.is_some();
    let zc = zc.or(match (z1, z2) {
        (Some(a), Some(b)) => Some(0.5 * (a + b)),
        _ => None,
    });
    let mc = match (z1, z2, zc) {
        (Some(a), Some(b), Some(c0)) => Some((w1 * (a - c0) + w2 * (b - c0)).norm() * G_MM * 1e3),
        _ => None,
    };
    StaticCouple {
        static_g_mm: s.norm() * G_MM,
        static_angle_deg: conv.weight_angle(s),
        couple_per_plane_g_mm: c.norm() * G_MM,
        couple_angle_deg: conv.weight_angle(c),
        couple_moment_g_mm2: lever.map(|l| (c * l).norm() * G_MM * 1e3),
        center_of_mass_m: zc,
        center_of_mass_assumed: assumed,
        moment_about_center_g_mm2: mc,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// W₁ = S/2 + C, W₂ = S/2 − C by construction; a pure static pair has no couple and a pure
    /// couple no resultant (symmetry).
    #[test]
    fn identities() {
        let conv = Conventions::default();
        let (w1, w2) = (C64::new(3e-4, 1e-4), C64::new(-1e-4, 2e-4));
        let d = static_couple(&conv, w1, w2, Some(0.1), Some(0.9), Some(0.5));
        let s = conv.weight(d.static_g_mm / G_MM, d.static_angle_deg);
        let c = conv.weight(d.couple_per_plane_g_mm / G_MM, d.couple_angle_deg);
        assert!((s * 0.5 + c - w1).norm() < 1e-15 && (s * 0.5 - c - w2).norm() < 1e-15);
        assert!((d.couple_moment_g_mm2.unwrap() - c.norm() * 0.8 * 1e9).abs() < 1e-6);
        let p = static_couple(&conv, w1, w1, Some(0.0), Some(1.0), None);
        assert!(p.couple_per_plane_g_mm < 1e-9 && p.moment_about_center_g_mm2.unwrap() < 1e-6);
        let q = static_couple(&conv, w1, -w1, Some(0.0), Some(1.0), None);
        assert!(q.static_g_mm < 1e-9);
        // the moment of a pure couple is the same about any point
        let q2 = static_couple(&conv, w1, -w1, Some(0.0), Some(1.0), Some(0.3));
        assert!(
            (q.moment_about_center_g_mm2.unwrap() - q2.moment_about_center_g_mm2.unwrap()).abs()
                < 1e-6
        );
    }
}

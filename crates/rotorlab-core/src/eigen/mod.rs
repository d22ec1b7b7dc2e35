//! Eigenvalue problems of linear vibration: undamped (symmetric generalized) and damped
//! (quadratic, solved through a first-order state-space form).
//!
//! Conventions (docs/conventions.md): a root is `λ = σ + iω_d` of
//! `(λ² M + λ D + K) u = 0`, with the motion `q(t) = Re(u e^{λt})`. Only one root of each
//! complex-conjugate pair is kept (the one with `ω_d > 0`); real roots are kept once.
//! Damped natural frequency `ω_d = Im λ`, undamped natural frequency `|λ|`, damping ratio
//! `ζ = −σ/|λ|`, logarithmic decrement `δ = −2πσ/ω_d` (positive = stable).

pub mod arnoldi;
pub mod dense;
pub mod shift_invert;
pub mod symmetric;

use faer::c64;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// The six kinds of root of Adams, *Rotating Machinery Vibration*, ch. 1, Table 1.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Category {
    /// σ = 0, ω_d > 0: oscillates without decay or growth.
    ZeroDamped,
    /// σ < 0, ω_d > 0: decaying oscillation.
    Underdamped,
    /// σ > 0, ω_d > 0: growing oscillation (self-excited instability).
    NegativelyDamped,
    /// λ = 0: rigid-body (zero-stiffness) motion.
    RigidBody,
    /// σ < 0, ω_d = 0: non-oscillatory decay (critically or over-damped).
    Overdamped,
    /// σ > 0, ω_d = 0: non-oscillatory divergence (static instability).
    NonOscillatoryUnstable,
}

impl Category {
    /// Stable snake-case name (as in JSON output).
    pub fn as_str(self) -> &'static str {
        match self {
            Category::ZeroDamped => "zero_damped",
            Category::Underdamped => "underdamped",
            Category::NegativelyDamped => "negatively_damped",
            Category::RigidBody => "rigid_body",
            Category::Overdamped => "overdamped",
            Category::NonOscillatoryUnstable => "non_oscillatory_unstable",
        }
    }

    /// True for roots that oscillate (ω_d > 0).
    pub fn is_oscillatory(self) -> bool {
        matches!(
            self,
            Category::ZeroDamped | Category::Underdamped | Category::NegativelyDamped
        )
    }
}

/// Tolerances that decide the category of a root computed in floating point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tolerances {
    /// `|λ| ≤ rigid_body · scale` is a rigid-body root (`scale` from [`classification_scale`]).
    pub rigid_body: f64,
    /// `|ζ| ≤ zero_damping` is zero damping.
    pub zero_damping: f64,
    /// `|ω_d| ≤ real · |λ|` is a real (non-oscillatory) root.
    pub real: f64,
}

impl Default for Tolerances {
    /// rigid body 1e-7 of the model's frequency scale; |ζ| ≤ 1e-8 is zero damping;
    /// |ω_d| ≤ 1e-10 |λ| is real.
    /// Roots computed by the solvers here are accurate to ~1e-12 relative, and a rigid-body root
    /// (a double zero) to ~1e-8 of the smallest elastic |λ|, so these thresholds separate the
    /// categories with a wide margin.
    fn default() -> Self {
        Tolerances {
            rigid_body: 1e-7,
            zero_damping: 1e-8,
            real: 1e-10,
        }
    }
}

/// The frequency scale that decides what counts as a rigid-body root: the larger of
/// √(Σ|K_ii| / Σ|M_ii|) (a property of the model, the order of its highest natural frequency)
/// and the largest |λ| computed. Being a property of the model, it does not change with the
/// number of roots asked for.
pub fn classification_scale(trace_m: f64, trace_k: f64, pairs: &[EigenPair]) -> f64 {
    let model = if trace_m > 0.0 && trace_k > 0.0 {
        (trace_k / trace_m).sqrt()
    } else {
        0.0
    };
    let roots = pairs.iter().map(|p| p.lambda.norm()).fold(0.0, f64::max);
    model.max(roots)
}

/// Classify roots and keep one root per rigid-body mode: the double root λ = 0 of a rigid-body
/// mode comes out of a floating-point solver as one or two tiny roots with the same
/// eigenvector; the second copy (MAC > 0.99 with a kept rigid-body root) is dropped.
pub fn classify_all(
    pairs: Vec<EigenPair>,
    scale: f64,
    tol: &Tolerances,
) -> Vec<(EigenPair, Category)> {
    let mut out: Vec<(EigenPair, Category)> = Vec::with_capacity(pairs.len());
    for p in pairs {
        let c = classify(p.lambda, scale, tol);
        if c == Category::RigidBody
            && out.iter().any(|(q, qc)| {
                *qc == Category::RigidBody && crate::tracking::mac(&q.vector, &p.vector) > 0.99
            })
        {
            continue;
        }
        out.push((p, c));
    }
    out
}

/// Classify a root `λ` into the categories of Adams' Table 1.
pub fn classify(lambda: c64, scale: f64, tol: &Tolerances) -> Category {
    let mag = lambda.norm();
    if mag <= tol.rigid_body * scale {
        return Category::RigidBody;
    }
    let real = lambda.im.abs() <= tol.real * mag;
    let zeta = -lambda.re / mag;
    if real {
        if lambda.re < 0.0 {
            Category::Overdamped
        } else {
            Category::NonOscillatoryUnstable
        }
    } else if zeta.abs() <= tol.zero_damping {
        Category::ZeroDamped
    } else if zeta > 0.0 {
        Category::Underdamped
    } else {
        Category::NegativelyDamped
    }
}

/// One root with its (right) eigenvector: the displacement part `u` of the state vector.
#[derive(Debug, Clone, PartialEq)]
pub struct EigenPair {
    /// root λ = σ + iω_d in rad/s
    pub lambda: c64,
    /// displacement eigenvector, unit 2-norm, largest component real and positive
    pub vector: Vec<c64>,
}

impl EigenPair {
    /// Damped natural frequency ω_d = Im λ (rad/s).
    pub fn damped_frequency(&self) -> f64 {
        self.lambda.im
    }

    /// Undamped natural frequency |λ| (rad/s).
    pub fn undamped_frequency(&self) -> f64 {
        self.lambda.norm()
    }

    /// Damping ratio ζ = −σ/|λ| (1 for a real negative root; `None` for λ = 0).
    pub fn damping_ratio(&self) -> Option<f64> {
        let m = self.lambda.norm();
        (m > 0.0).then(|| -self.lambda.re / m)
    }

    /// Logarithmic decrement δ = −2πσ/ω_d; `None` for a non-oscillatory root.
    pub fn log_dec(&self) -> Option<f64> {
        (self.lambda.im > 0.0).then(|| -2.0 * PI * self.lambda.re / self.lambda.im)
    }
}

/// Scale `v` to unit 2-norm and rotate its phase so that the largest-magnitude component is real
/// and positive.
pub fn normalize(v: &mut [c64]) {
    let norm = v.iter().map(|z| z.norm_sqr()).sum::<f64>().sqrt();
    if norm == 0.0 {
        return;
    }
    // (squared moduli: |z| > a (1 + 1e-12) ⇔ |z|² > a² (1 + 1e-12)², without a hypot per entry)
    let mut imax = 0;
    let mut amax2 = 0.0;
    let grow = (1.0 + 1e-12) * (1.0 + 1e-12);
    for (i, z) in v.iter().enumerate() {
        let a2 = z.norm_sqr();
        if a2 > amax2 * grow {
            amax2 = a2;
            imax = i;
        }
    }
    let phase = v[imax] / v[imax].norm();
    let f = phase.conj() / norm;
    for z in v.iter_mut() {
        *z *= f;
    }
}

/// For a problem with rigid-body modes solved at the tiny shift `sigma`: a better shift, a
/// quarter of the lowest elastic |λ| (the first root above 1000|σ|), when that root is well
/// separated from the shift. The defective zero roots spoil the accuracy of the other roots
/// (~√ε relative) when the shift is tiny; at this shift every root is resolved to ~1e-12.
pub(crate) fn refined_shift(pairs: &[EigenPair], sigma: f64) -> Option<f64> {
    let l = pairs
        .iter()
        .map(|p| p.lambda.norm())
        .filter(|l| *l > 1e3 * sigma.abs())
        .reduce(f64::min)?;
    (l > 100.0 * sigma.abs()).then_some(-0.25 * l)
}

/// A conjugate pair `a ± iε` with `|ε| ≤ NEAR_REAL_PAIR · |λ|` is a double real root split by
/// rounding (the real Schur form of a double real eigenvalue, e.g. static divergence in two
/// identical planes, gives ε ~ √(machine ε)·|a|): both members are roots.
pub const NEAR_REAL_PAIR: f64 = 1e-6;

/// Convert roots to the conventional set: drop the member of each conjugate pair with ω_d < 0,
/// keep real roots once, and sort by |λ| ascending (ties by ω_d). A root with
/// `|ω_d| ≤ NEAR_REAL_PAIR · |λ|` is made real and kept whatever the sign of ω_d: a double
/// real root that rounding split into a conjugate pair keeps both its members (dropping the
/// lower one lost one of two divergence roots).
pub(crate) fn keep_upper(mut pairs: Vec<EigenPair>) -> Vec<EigenPair> {
    for p in pairs.iter_mut() {
        let mag = p.lambda.norm();
        if mag > 0.0 && p.lambda.im.abs() <= NEAR_REAL_PAIR * mag {
            p.lambda.im = 0.0;
        }
    }
    pairs.retain(|p| p.lambda.im >= 0.0 && p.lambda.re.is_finite() && p.lambda.im.is_finite());
    pairs.sort_by(|a, b| {
        a.lambda
            .norm()
            .total_cmp(&b.lambda.norm())
            .then(a.lambda.im.total_cmp(&b.lambda.im))
    });
    pairs
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn categories() {
        let t = Tolerances::default();
        let s = 100.0;
        assert_eq!(classify(c64::new(0.0, 10.0), s, &t), Category::ZeroDamped);
        assert_eq!(classify(c64::new(-1.0, 10.0), s, &t), Category::Underdamped);
        assert_eq!(
            classify(c64::new(1.0, 10.0), s, &t),
            Category::NegativelyDamped
        );
        assert_eq!(classify(c64::new(0.0, 0.0), s, &t), Category::RigidBody);
        assert_eq!(classify(c64::new(-3.0, 0.0), s, &t), Category::Overdamped);
        assert_eq!(
            classify(c64::new(3.0, 0.0), s, &t),
            Category::NonOscillatoryUnstable
        );
    }

    #[test]
    fn derived_quantities() {
        // λ = -ζω + iω√(1-ζ²) with ζ = 0.1, ω = 10: δ = 2πζ/√(1-ζ²)
        let z: f64 = 0.1;
        let w: f64 = 10.0;
        let p = EigenPair {
            lambda: c64::new(-z * w, w * (1.0 - z * z).sqrt()),
            vector: vec![],
        };
        assert!((p.damping_ratio().unwrap() - z).abs() < 1e-15);
        assert!((p.undamped_frequency() - w).abs() < 1e-13);
        let want = 2.0 * PI * z / (1.0 - z * z).sqrt();
        assert!((p.log_dec().unwrap() - want).abs() < 1e-13);
    }
}

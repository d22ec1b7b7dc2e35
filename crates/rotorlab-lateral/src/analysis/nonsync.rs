//! Roots with frequency-dependent (non-synchronous) bearing and seal coefficients.
//!
//! A whirl table gives K(Ω, ω), C(Ω, ω), M(Ω, ω) at whirl frequency ω. A root λ = σ + iω_d of
//! the rotor is consistent when the coefficients were evaluated at its own frequency,
//! ω = |ω_d|. Every root is iterated on its own (docs/numerics.md § Frequency-dependent
//! coefficients):
//!
//! 1. start from the roots of the synchronous matrices (ω = Ω);
//! 2. for root j at the guess ω: solve the eigenproblem with the coefficients at ω and take
//!    the root whose eigenvector matches root j's latest eigenvector best (largest MAC);
//! 3. g(ω) = |Im λ(ω)| − ω; the first step is the fixed point ω ← |Im λ|, the next ones secant
//!    steps on g (a fixed-point step when the secant fails or gives ω < 0);
//! 4. stop when |g| ≤ [`WHIRL_TOLERANCE`] · max(ω, |Im λ|, 1e-9 rad/s), at most
//!    [`WHIRL_MAX_ITERATIONS`] solves per root.
//!
//! A root that does not converge keeps its last value with the warning `whirl_unconverged`; a
//! step whose best MAC is below [`WHIRL_MAC_WARN`] warns `whirl_tracking_ambiguous`.
//! Repeated roots (an isotropic rotor's x and y copies) converge to the same frequency; they
//! are then taken as distinct roots of the same solve.

use crate::error::LateralError;
use rotorlab_core::Warning;
use rotorlab_core::eigen::EigenPair;
use rotorlab_core::tracking::mac;
use rotorlab_core::units::rad_s_to_hz;
use serde::Serialize;

/// Relative tolerance on the whirl frequency of an iterated root.
pub const WHIRL_TOLERANCE: f64 = 1e-10;

/// Largest number of eigen-solutions per root.
pub const WHIRL_MAX_ITERATIONS: usize = 50;

/// MAC below which a step of the iteration is reported as ambiguous.
pub const WHIRL_MAC_WARN: f64 = 0.8;

/// How the whirl-frequency iteration went (reported with the results).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct WhirlIteration {
    /// relative tolerance on each root's frequency
    pub tolerance: f64,
    /// cap on the eigen-solutions per root
    pub max_iterations: usize,
    /// the largest number of eigen-solutions a root needed
    pub iterations: usize,
    /// whether every root converged
    pub converged: bool,
}

impl WhirlIteration {
    /// Merge two summaries (sweeps).
    pub fn merge(self, o: WhirlIteration) -> WhirlIteration {
        WhirlIteration {
            iterations: self.iterations.max(o.iterations),
            converged: self.converged && o.converged,
            ..self
        }
    }
}

/// Solutions at one whirl frequency: the candidate roots and the warnings of the matrices.
type Solve<'a> = dyn FnMut(f64) -> Result<(Vec<EigenPair>, Vec<Warning>), LateralError> + 'a;

/// Solutions at the whirl frequencies tried: (ω, roots, warnings of the coefficient
/// evaluation at ω). The warnings are reported only for the frequencies roots converge to, so
/// that e.g. an extrapolation warning names a root's frequency, not an intermediate iterate's.
struct Cache {
    entries: Vec<(f64, Vec<EigenPair>, Vec<Warning>)>,
}

impl Cache {
    fn get(&mut self, w: f64, solve: &mut Solve) -> Result<usize, LateralError> {
        if let Some(i) = self.entries.iter().position(|(x, _, _)| *x == w) {
            return Ok(i);
        }
        let (pairs, ws) = solve(w)?;
        self.entries.push((w, pairs, ws));
        Ok(self.entries.len() - 1)
    }
}

fn push_unique(warnings: &mut Vec<Warning>, w: Warning) {
    if !w.is_repeated_in(warnings) {
        warnings.push(w);
    }
}

fn best(cands: &[EigenPair], v: &[faer::c64], skip: &[usize]) -> Option<(usize, f64)> {
    cands
        .iter()
        .enumerate()
        .filter(|(i, _)| !skip.contains(i))
        .map(|(i, c)| (i, mac(&c.vector, v)))
        .max_by(|a, b| a.1.total_cmp(&b.1))
}

/// Iterate every root of `initial` (the roots of the synchronous matrices) to a whirl
/// frequency consistent with its coefficients. `solve(ω)` returns the roots with the
/// frequency-dependent coefficients at ω. `at` labels warnings (e.g. "at 3000.0 rpm").
/// Returns the consistent roots (in the order of `initial`), the warnings and a summary.
pub fn iterate_roots(
    initial: &[EigenPair],
    solve: &mut Solve,
    at: &str,
) -> Result<(Vec<EigenPair>, Vec<Warning>, WhirlIteration), LateralError> {
    let mut cache = Cache {
        entries: Vec::new(),
    };
    let mut warnings = Vec::new();
    // (cache entry, candidate index) of every finished root
    let mut taken: Vec<(usize, usize)> = Vec::with_capacity(initial.len());
    let mut out = Vec::with_capacity(initial.len());
    let mut summary = WhirlIteration {
        tolerance: WHIRL_TOLERANCE,
        max_iterations: WHIRL_MAX_ITERATIONS,
        iterations: 0,
        converged: true,
    };
    for (j, p0) in initial.iter().enumerate() {
        let mut w = p0.lambda.im.abs();
        let mut v = p0.vector.clone();
        let mut prev: Option<(f64, f64)> = None;
        let mut result: Option<(usize, usize)> = None;
        let mut ambiguous = false;
        let mut iterations = 0;
        let mut last = (0, 0);
        for it in 1..=WHIRL_MAX_ITERATIONS {
            iterations = it;
            let e = cache.get(w, solve)?;
            let cands = &cache.entries[e].1;
            let Some((i, m)) = best(cands, &v, &[]) else {
                return Err(LateralError::invalid(
                    "whirl iteration",
                    format!("no roots {at} at whirl frequency {:.4} Hz", rad_s_to_hz(w)),
                ));
            };
            // a repeated root has an arbitrary basis: a low MAC there is no ambiguity
            let repeated = cands.iter().enumerate().any(|(k, c)| {
                k != i && (c.lambda - cands[i].lambda).norm() <= 1e-8 * cands[i].lambda.norm()
            });
            ambiguous |= m < WHIRL_MAC_WARN && !repeated;
            last = (e, i);
            let wn = cands[i].lambda.im.abs();
            v = cands[i].vector.clone();
            let g = wn - w;
            if g.abs() <= WHIRL_TOLERANCE * w.max(wn).max(1e-9) {
                result = Some((e, i));
                break;
            }
            let fixed = wn;
            let next = match prev {
                Some((wp, gp)) if g != gp => {
                    let s = w - g * (w - wp) / (g - gp);
                    if s.is_finite() && s >= 0.0 { s } else { fixed }
                }
                _ => fixed,
            };
            prev = Some((w, g));
            w = next;
        }
        summary.iterations = summary.iterations.max(iterations);
        let (mut e, mut i) = match result {
            Some(r) => r,
            None => {
                summary.converged = false;
                let (e, i) = last;
                let got = cache.entries[e].1[i].lambda.im.abs();
                push_unique(
                    &mut warnings,
                    Warning::new(
                        "whirl_unconverged",
                        format!(
                            "root {} {at}: the whirl frequency of the frequency-dependent coefficients did not converge in {WHIRL_MAX_ITERATIONS} eigen-solutions (last guess {:.6} Hz, root at {:.6} Hz); its values are approximate",
                            j + 1,
                            rad_s_to_hz(cache.entries[e].0),
                            rad_s_to_hz(got)
                        ),
                    ),
                );
                (e, i)
            }
        };
        // a repeated root converges to the frequency of its twin: take the other member
        let lam = cache.entries[e].1[i].lambda;
        if let Some(&(e0, _)) = taken.iter().find(|(e0, i0)| {
            let x = &cache.entries[*e0];
            (x.0 - cache.entries[e].0).abs() <= 1e-9 * x.0.max(1e-9)
                && (x.1[*i0].lambda - lam).norm() <= 1e-8 * lam.norm().max(1e-12)
        }) {
            let used: Vec<usize> = taken
                .iter()
                .filter(|(x, _)| *x == e0)
                .map(|(_, i)| *i)
                .collect();
            let cands = &cache.entries[e0].1;
            let twins: Vec<usize> = (0..cands.len())
                .filter(|k| (cands[*k].lambda - lam).norm() <= 1e-8 * lam.norm().max(1e-12))
                .collect();
            let skip: Vec<usize> = (0..cands.len())
                .filter(|k| used.contains(k) || !twins.contains(k))
                .collect();
            if let Some((k, _)) = best(cands, &p0.vector, &skip) {
                e = e0;
                i = k;
            } else {
                ambiguous = true;
            }
        }
        if ambiguous {
            push_unique(
                &mut warnings,
                Warning::new(
                    "whirl_tracking_ambiguous",
                    format!(
                        "root {} {at}: while iterating the whirl frequency of the frequency-dependent coefficients the mode could not be followed unambiguously (MAC below {WHIRL_MAC_WARN}); check the root",
                        j + 1
                    ),
                ),
            );
        }
        for x in cache.entries[e].2.clone() {
            push_unique(&mut warnings, x);
        }
        taken.push((e, i));
        out.push(cache.entries[e].1[i].clone());
    }
    Ok((out, warnings, summary))
}

//! Modal analysis at one rotor speed: damped natural frequencies, log decrements, damping
//! ratios, whirl directions, Adams' Table 1 categories, normalised complex mode shapes, and the
//! undamped natural frequencies.

use super::nonsync::{WhirlIteration, iterate_roots};
use super::solve::{Driver, Method, RootSet};
use super::whirl::{Orbit, Whirl, mode_whirl};
use crate::assembly::{Assembly, SpeedMatrices};
use crate::error::LateralError;
use crate::model::RotorModel;
use faer::c64;
use rotorlab_core::Warning;
use rotorlab_core::eigen::{Category, EigenPair, Tolerances, classification_scale, classify_all};
use rotorlab_core::units::{rad_s_to_hz, rad_s_to_rpm};
use serde::Serialize;

/// Options of a modal analysis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModalOptions {
    /// number of roots (modes) to compute, lowest |λ| first
    pub n_modes: usize,
    /// eigen-solver
    pub method: Method,
    /// also compute the undamped natural frequencies (K, M only)
    pub undamped: bool,
}

impl Default for ModalOptions {
    fn default() -> Self {
        ModalOptions {
            n_modes: 12,
            method: Method::Auto,
            undamped: true,
        }
    }
}

/// Complex amplitude and orbit of one node in a mode shape.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NodeShape {
    /// node number
    pub node: usize,
    /// axial position (m) for shaft nodes, `null` for extra nodes
    pub z_m: Option<f64>,
    /// x translation (complex, normalised)
    pub x: [f64; 2],
    /// y translation
    pub y: [f64; 2],
    /// rotation about x (shaft nodes; rad per unit of the normalisation)
    pub alpha: Option<[f64; 2]>,
    /// rotation about y
    pub beta: Option<[f64; 2]>,
    /// orbit of the node
    pub orbit: Orbit,
    /// whirl of this node (`null` for a straight-line orbit)
    pub whirl: Option<Whirl>,
}

/// One root (mode) of the rotor at a speed.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Mode {
    /// mode number (1-based, ascending damped frequency)
    pub mode: usize,
    /// eigenvalue λ = σ + iω_d as [re, im], rad/s
    pub eigenvalue: [f64; 2],
    /// damped natural frequency ω_d/2π, Hz
    pub damped_frequency_hz: f64,
    /// damped natural frequency ω_d, rad/s
    pub damped_frequency_rad_s: f64,
    /// damped natural frequency in cycles per minute (= rpm of a synchronous crossing)
    pub damped_frequency_cpm: f64,
    /// undamped natural frequency |λ|/2π, Hz
    pub undamped_frequency_hz: f64,
    /// logarithmic decrement δ = −2πσ/ω_d (`null` for non-oscillatory roots)
    pub log_dec: Option<f64>,
    /// damping ratio ζ = −σ/|λ| (`null` for λ = 0)
    pub damping_ratio: Option<f64>,
    /// whirl direction (`null` where undefined: straight-line orbits, degenerate pairs)
    pub whirl: Option<Whirl>,
    /// Adams' Table 1 category
    pub category: Category,
    /// normalised mode shape: largest semi-major axis 1, phase such that that node's
    /// larger translation is real and positive
    pub shape: Vec<NodeShape>,
}

/// Result of a modal analysis.
#[derive(Debug, Clone, Serialize)]
pub struct ModalResult {
    /// model name
    pub model: String,
    /// rotor speed, rad/s
    pub speed_rad_s: f64,
    /// rotor speed, rpm
    pub speed_rpm: f64,
    /// roots, ascending in damped frequency (non-oscillatory roots first, at 0)
    pub modes: Vec<Mode>,
    /// undamped natural frequencies of `K_s u = ω² M u` at this speed (K_s the symmetric part
    /// of the stiffness, C and G ignored), Hz
    pub undamped_natural_frequencies_hz: Option<Vec<f64>>,
    /// modes of `K_s u = ω² M u` with ω² < 0 (static divergence, e.g. negative bearing
    /// stiffness): not natural frequencies, so not in `undamped_natural_frequencies_hz`; each
    /// listed once by its growth rate `√(−ω²)`, 1/s (motion `e^{+√(−ω²) t}`), ascending. Empty
    /// when K_s is positive semi-definite; `None` when the undamped problem was not solved.
    pub undamped_divergence_rates_1_s: Option<Vec<f64>>,
    /// eigen-solver used
    pub method: Method,
    /// number of DOFs
    pub ndof: usize,
    /// largest relative backward error of the roots (shift-invert only)
    pub backward_error: Option<f64>,
    /// whether some bearings, seals or supports have frequency-dependent (whirl-table)
    /// coefficients; the roots were then iterated to their own whirl frequency
    pub frequency_dependent_supports: bool,
    /// the whirl-frequency iteration (`null` without frequency-dependent supports)
    pub whirl_iteration: Option<WhirlIteration>,
    /// warnings
    pub warnings: Vec<Warning>,
}

fn pair(z: c64) -> [f64; 2] {
    [z.re, z.im]
}

/// Build the mode list (ascending damped frequency, with shapes, whirl and category) from roots.
///
/// `sigma_error` (same order as `pairs`, or empty) bounds the round-off error of each root's
/// real part (1/s, see [`sigma_error_bound`]): a root with `0 < Re λ ≤ sigma_error` is
/// `zero_damped`, not `negatively_damped`.
pub fn build_modes(
    model: &RotorModel,
    pairs: &[EigenPair],
    scale: f64,
    sigma_error: &[f64],
) -> (Vec<Mode>, Vec<Warning>) {
    let tol = Tolerances::default();
    let mut warnings = Vec::new();
    // classify_all keeps the roots in order and only drops duplicate rigid-body roots: the
    // bound of each kept root is found by walking the input alongside
    let classified = classify_all(pairs.to_vec(), scale, &tol);
    let mut next = 0;
    let (pairs, categories): (Vec<EigenPair>, Vec<Category>) = classified
        .into_iter()
        .map(|(p, c)| {
            while next < pairs.len() && pairs[next].lambda != p.lambda {
                next += 1;
            }
            let err = sigma_error.get(next).copied().unwrap_or(0.0);
            next += 1;
            let c = if c == Category::NegativelyDamped && p.lambda.re <= err {
                Category::ZeroDamped
            } else {
                c
            };
            (p, c)
        })
        .unzip();
    let pairs = pairs.as_slice();
    let mut order: Vec<usize> = (0..pairs.len()).collect();
    order.sort_by(|&a, &b| {
        pairs[a]
            .lambda
            .im
            .total_cmp(&pairs[b].lambda.im)
            .then(pairs[a].lambda.norm().total_cmp(&pairs[b].lambda.norm()))
    });
    // degenerate (repeated) oscillatory roots have arbitrary eigenvectors in their subspace
    let degenerate: Vec<bool> = (0..pairs.len())
        .map(|i| {
            let li = pairs[i].lambda;
            li.im > 0.0
                && pairs.iter().enumerate().any(|(j, p)| {
                    j != i && p.lambda.im > 0.0 && (p.lambda - li).norm() <= 1e-8 * li.norm()
                })
        })
        .collect();
    if degenerate.iter().any(|d| *d) {
        warnings.push(Warning::new(
            "degenerate_modes",
            "some modes come in repeated pairs (e.g. an isotropic rotor at zero speed): their whirl is undefined and their shapes are an arbitrary basis of the pair",
        ));
    }
    let mut modes = Vec::with_capacity(pairs.len());
    for (index, &i) in order.iter().enumerate() {
        let p = &pairs[i];
        let category = categories[i];
        let (shape, whirl) = node_shapes(model, &p.vector);
        let w = p.lambda.im.max(0.0);
        modes.push(Mode {
            mode: index + 1,
            eigenvalue: pair(p.lambda),
            damped_frequency_hz: rad_s_to_hz(w),
            damped_frequency_rad_s: w,
            damped_frequency_cpm: rad_s_to_rpm(w),
            undamped_frequency_hz: rad_s_to_hz(p.lambda.norm()),
            log_dec: if category.is_oscillatory() {
                p.log_dec()
            } else {
                None
            },
            damping_ratio: if category == Category::RigidBody {
                None
            } else {
                p.damping_ratio()
            },
            whirl: if category.is_oscillatory() && !degenerate[i] {
                whirl
            } else {
                None
            },
            category,
            shape,
        });
    }
    (modes, warnings)
}

/// Safety factor on the first-order round-off estimate of [`sigma_error_bound`].
pub const SIGMA_ERROR_FACTOR: f64 = 10.0;

/// A bound on the floating-point error of a computed root λ with right eigenvector u of
/// `P(λ) = λ²M + λD + K` (1/s): `SIGMA_ERROR_FACTOR · ‖P(λ)u‖·‖u‖ / |uᴴP′(λ)u|`, with
/// `P′(λ) = 2λM + D`. This is Tisseur's first-order bound κ(λ)·η(λ,u)·|λ| (backward error
/// times condition number) with the right eigenvector standing in for the left one, which it
/// equals for an undamped gyroscopic system (M, K symmetric, D skew: `P(iω)ᴴ = P(iω)`), the
/// case where a root's real part is pure round-off. It is the size of the one-sided Newton
/// correction of λ, so a real part below it is not resolved by the solver.
pub fn sigma_error_bound(asm: &Assembly, m: &[f64], d: &[f64], k: &[f64], p: &EigenPair) -> f64 {
    let n = asm.ndof;
    if p.vector.len() < n {
        return 0.0;
    }
    let lam = p.lambda;
    let u = &p.vector[..n];
    let mut r = vec![c64::new(0.0, 0.0); n];
    let mut q = vec![c64::new(0.0, 0.0); n];
    for (i, j, s) in asm.pattern.entries() {
        r[i] += (lam * lam * m[s] + lam * d[s] + k[s]) * u[j];
        q[i] += (lam * (2.0 * m[s]) + d[s]) * u[j];
    }
    let nr: f64 = r.iter().map(|z| z.norm_sqr()).sum::<f64>().sqrt();
    let nu: f64 = u.iter().map(|z| z.norm_sqr()).sum::<f64>().sqrt();
    let uq: c64 = u.iter().zip(&q).map(|(a, b)| a.conj() * b).sum();
    if uq.norm() == 0.0 {
        return f64::INFINITY;
    }
    SIGMA_ERROR_FACTOR * nr * nu / uq.norm()
}

/// Node shapes of an eigenvector, normalised, and the mode's whirl.
pub fn node_shapes(model: &RotorModel, v: &[c64]) -> (Vec<NodeShape>, Option<Whirl>) {
    let nn = model.n_nodes();
    let mut orbits: Vec<Orbit> = (0..nn)
        .map(|n| {
            let d = model.dof(n);
            Orbit::new(v[d], v[d + 1])
        })
        .collect();
    // normalisation: largest semi-major axis = 1, that node's larger translation real positive
    let (imax, amax) =
        orbits.iter().enumerate().fold(
            (0, 0.0),
            |acc, (i, o)| if o.major > acc.1 { (i, o.major) } else { acc },
        );
    let scale = if amax > 0.0 {
        let d = model.dof(imax);
        let r = if v[d].norm() >= v[d + 1].norm() {
            v[d]
        } else {
            v[d + 1]
        };
        let ph = if r.norm() > 0.0 {
            r.conj() / r.norm()
        } else {
            c64::new(1.0, 0.0)
        };
        ph / amax
    } else {
        c64::new(1.0, 0.0)
    };
    let shaft_orbits: Vec<Orbit> = orbits[..model.n_shaft_nodes()].to_vec();
    let whirl = mode_whirl(&shaft_orbits);
    let shapes = (0..nn)
        .map(|n| {
            let d = model.dof(n);
            let (x, y) = (v[d] * scale, v[d + 1] * scale);
            let shaft = model.is_shaft_node(n);
            orbits[n] = Orbit::new(x, y);
            NodeShape {
                node: n,
                z_m: shaft.then(|| model.nodes_z[n]),
                x: pair(x),
                y: pair(y),
                alpha: shaft.then(|| pair(v[d + 2] * scale)),
                beta: shaft.then(|| pair(v[d + 3] * scale)),
                orbit: orbits[n],
                whirl: orbits[n].whirl(),
            }
        })
        .collect();
    (shapes, whirl)
}

/// The rigid-body classification scale of roots at one speed (see
/// [`rotorlab_core::eigen::classification_scale`]).
pub fn root_scale(asm: &Assembly, sm: &SpeedMatrices, pairs: &[EigenPair]) -> f64 {
    let (tm, tk) = asm.traces(sm);
    classification_scale(tm, tk, pairs)
}

/// Symmetric part of K, for undamped natural frequencies; and whether K was non-symmetric.
fn symmetric_part(asm: &Assembly, k: &[f64]) -> (Vec<f64>, bool) {
    let p = &asm.pattern;
    let mut out = k.to_vec();
    let scale = k.iter().map(|v| v.abs()).fold(0.0, f64::max);
    let mut nonsym = false;
    for (i, j, s) in p.entries() {
        let t = p
            .slot(j, i)
            .expect("assembled patterns are structurally symmetric");
        if (k[s] - k[t]).abs() > 1e-12 * scale {
            nonsym = true;
        }
        out[s] = 0.5 * (k[s] + k[t]);
    }
    (out, nonsym)
}

/// Modal analysis of `model` at rotor speed `speed` (rad/s).
pub fn modal(
    model: &RotorModel,
    speed: f64,
    opts: &ModalOptions,
) -> Result<ModalResult, LateralError> {
    let asm = Assembly::new(model)?;
    let mut driver = Driver::new(&asm, opts.method)?;
    modal_with(model, &asm, &mut driver, speed, opts)
}

/// Modal analysis reusing an assembly and a driver (sweeps).
pub fn modal_with(
    model: &RotorModel,
    asm: &Assembly,
    driver: &mut Driver,
    speed: f64,
    opts: &ModalOptions,
) -> Result<ModalResult, LateralError> {
    if opts.n_modes == 0 {
        return Err(LateralError::invalid(
            "modes",
            "the number of modes must be at least 1",
        ));
    }
    let sm: SpeedMatrices = asm.at_speed(model, speed)?;
    let mut warnings = sm.warnings.clone();
    // a rotor with fewer than two connections to ground can have rigid-body modes, whose
    // double roots may come out twice and are then reported once: ask for a few more roots
    let grounded = model.connections.iter().filter(|c| c.to.is_none()).count();
    let extra = if grounded < 2 { 4 } else { 0 };
    let mut roots: RootSet = driver.solve(asm, &sm, opts.n_modes + extra, None)?;
    let n_roots = opts.n_modes + extra;
    let fd = asm.frequency_dependent();
    let mut whirl_iteration = None;
    if fd {
        let at = format!("at {:.1} rpm", rad_s_to_rpm(speed));
        let mut be = roots.backward_error;
        let mut conv = roots.converged;
        let (pairs, w, summary) = iterate_roots(
            &roots.pairs,
            &mut |w| {
                let smw = asm.at_whirl(model, speed, w)?;
                let rs = driver.solve(asm, &smw, n_roots, None)?;
                be = match (be, rs.backward_error) {
                    (Some(a), Some(b)) => Some(a.max(b)),
                    (a, b) => a.or(b),
                };
                conv &= rs.converged;
                Ok((rs.pairs, smw.warnings))
            },
            &at,
        )?;
        roots.pairs = pairs;
        roots.backward_error = be;
        roots.converged = conv;
        for x in w {
            if !x.is_repeated_in(&warnings) {
                warnings.push(x);
            }
        }
        whirl_iteration = Some(summary);
    }
    if let Some(be) = roots.backward_error
        && be > 1e-8
    {
        warnings.push(Warning::new(
            "inaccurate_roots",
            format!("largest relative backward error of the roots is {be:.1e} (expected < 1e-8)"),
        ));
    }
    if !roots.converged {
        warnings.push(Warning::new(
            "unconverged",
            "the eigen-solver did not reach its tolerance for every root; the values are approximate",
        ));
    }
    let scale = root_scale(asm, &sm, &roots.pairs);
    // round-off bound of the real part of every growing root (the matrices at the root's own
    // whirl frequency when the supports are frequency-dependent)
    let mut sigma_error = vec![0.0; roots.pairs.len()];
    for (e, p) in sigma_error.iter_mut().zip(&roots.pairs) {
        if p.lambda.re > 0.0 {
            *e = if fd {
                let smw = asm.at_whirl(model, speed, p.lambda.im.abs())?;
                sigma_error_bound(asm, &smw.m, &smw.d, &smw.k, p)
            } else {
                sigma_error_bound(asm, &sm.m, &sm.d, &sm.k, p)
            };
        }
    }
    let (mut modes, w) = build_modes(model, &roots.pairs, scale, &sigma_error);
    modes.truncate(opts.n_modes);
    warnings.extend(w);
    if modes.len() < opts.n_modes {
        warnings.push(Warning::new(
            "fewer_modes",
            format!(
                "{} modes were asked for; the model has {} DOFs and {} roots were found",
                opts.n_modes,
                asm.ndof,
                modes.len()
            ),
        ));
    }
    let (undamped, divergence) = if opts.undamped {
        let (ks, nonsym) = symmetric_part(asm, &sm.k);
        if nonsym {
            warnings.push(Warning::new(
                "nonsymmetric_stiffness",
                "the stiffness matrix is not symmetric (cross-coupled stiffness or the circulatory term of internal damping); undamped natural frequencies use its symmetric part",
            ));
        }
        let zero = asm.pattern.zeros();
        let mut u = driver.solve_matrices(asm, &sm.m, &zero, &ks, opts.n_modes + extra, None)?;
        if fd {
            // the undamped frequencies with K and M at their own frequency
            let at = format!("at {:.1} rpm (undamped)", rad_s_to_rpm(speed));
            let (pairs, w, summary) = iterate_roots(
                &u.pairs,
                &mut |w| {
                    let smw = asm.at_whirl(model, speed, w)?;
                    let (ksw, _) = symmetric_part(asm, &smw.k);
                    let rs = driver.solve_matrices(asm, &smw.m, &zero, &ksw, n_roots, None)?;
                    Ok((rs.pairs, smw.warnings))
                },
                &at,
            )?;
            u.pairs = pairs;
            for x in w {
                if !x.is_repeated_in(&warnings) {
                    warnings.push(x);
                }
            }
            whirl_iteration = whirl_iteration.map(|s: WhirlIteration| s.merge(summary));
        }
        // one value per rigid-body mode, like the damped roots. Without C and G the roots are
        // λ = ±iω for ω² > 0 and the real pair λ = ±√(−ω²) for ω² < 0: a real root is a
        // diverging (or its mirror, decaying) static motion, not a natural frequency
        let uscale = root_scale(asm, &sm, &u.pairs);
        let mut f: Vec<f64> = Vec::new();
        let mut div: Vec<f64> = Vec::new();
        for (p, c) in classify_all(u.pairs, uscale, &Tolerances::default()) {
            match c {
                Category::RigidBody => f.push(0.0),
                Category::NonOscillatoryUnstable => div.push(p.lambda.re),
                Category::Overdamped => {}
                _ => f.push(rad_s_to_hz(p.lambda.norm())),
            }
        }
        f.sort_by(|a, b| a.total_cmp(b));
        f.truncate(opts.n_modes);
        div.sort_by(|a, b| a.total_cmp(b));
        if !div.is_empty() {
            warnings.push(Warning::new(
                "static_divergence",
                format!(
                    "the stiffness has {} negative eigenvalue(s) (ω² < 0) among the lowest undamped modes: the rotor diverges statically on its supports (e.g. a negative bearing stiffness); they are not natural frequencies and are listed as growth rates √(−ω²) = {} 1/s; among the damped roots they are real positive roots (non_oscillatory_unstable) or, with gyroscopics, growing roots with a slow precession",
                    div.len(),
                    div.iter()
                        .map(|r| format!("{r:.4}"))
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            ));
        }
        (Some(f), Some(div))
    } else {
        (None, None)
    };
    Ok(ModalResult {
        model: model.name.clone(),
        speed_rad_s: speed,
        speed_rpm: rad_s_to_rpm(speed),
        modes,
        undamped_natural_frequencies_hz: undamped,
        undamped_divergence_rates_1_s: divergence,
        method: roots.method,
        ndof: asm.ndof,
        backward_error: roots.backward_error,
        frequency_dependent_supports: fd,
        whirl_iteration,
        warnings,
    })
}

//! Stability: log decrement of every tracked mode against speed, the speeds where a mode
//! becomes unstable (root-finding on Re λ of the tracked root, from the Campbell analysis), and
//! the cross-coupled stiffness `Q_0` that drives a mode to zero log decrement at a fixed speed
//! (the API 617 Level I sweep).

use super::campbell::{CampbellOptions, Threshold, ThresholdKind, campbell};
use super::modal::root_scale;
use super::solve::{Driver, Method};
use super::whirl::{Whirl, vector_whirl};
use crate::assembly::Assembly;
use crate::error::LateralError;
use crate::model::{ConnectionKind, RotorModel};
use faer::c64;
use rotorlab_core::Warning;
use rotorlab_core::coeff::CoefficientModel;
use rotorlab_core::eigen::{EigenPair, Tolerances, classify};
use rotorlab_core::roots::brent;
use rotorlab_core::tracking::mac;
use rotorlab_core::units::{rad_s_to_hz, rad_s_to_rpm};
use serde::Serialize;

/// Log decrement of one tracked mode over the speeds.
#[derive(Debug, Clone, Serialize)]
pub struct StabilityMode {
    /// tracked line (1-based, as in the Campbell analysis)
    pub mode: usize,
    /// whirl over the range (`mixed` when it changes)
    pub whirl: Option<Whirl>,
    /// damped natural frequency per speed, Hz
    pub damped_frequency_hz: Vec<f64>,
    /// log decrement per speed (positive = stable)
    pub log_dec: Vec<Option<f64>>,
    /// smallest log decrement over the range
    pub min_log_dec: Option<f64>,
    /// speed of the smallest log decrement, rpm
    pub min_log_dec_speed_rpm: Option<f64>,
}

/// Result of a stability analysis over speed.
#[derive(Debug, Clone, Serialize)]
pub struct StabilityResult {
    /// model name
    pub model: String,
    /// speeds, rad/s
    pub speeds_rad_s: Vec<f64>,
    /// speeds, rpm
    pub speeds_rpm: Vec<f64>,
    /// tracked modes
    pub modes: Vec<StabilityMode>,
    /// speeds where a tracked mode's log decrement crosses zero, ascending
    pub thresholds: Vec<Threshold>,
    /// the lowest onset of instability, if any
    pub onset: Option<Threshold>,
    /// true when every tracked mode has a positive log decrement at every speed
    pub stable: bool,
    /// the destabilising elements of the model (cross-coupling, internal damping, bearings
    /// and seals with unequal cross-coupled stiffness)
    pub destabilizing: Vec<String>,
    /// eigen-solver used
    pub method: Method,
    /// whether some bearings, seals or supports have frequency-dependent coefficients (every
    /// root was then iterated to its own whirl frequency)
    pub frequency_dependent_supports: bool,
    /// warnings
    pub warnings: Vec<Warning>,
}

/// The model's potential sources of instability, for the report.
pub fn destabilizing_elements(model: &RotorModel) -> Vec<String> {
    let mut out = Vec::new();
    if let Some(eta) = model.damping.internal
        && eta > 0.0
    {
        out.push(format!(
            "internal shaft damping (viscous coefficient {eta:.3e} s)"
        ));
    }
    for c in &model.connections {
        // the largest skew-symmetric stiffness over a table's speeds (at 0 for constants)
        let speeds: Vec<f64> = match &c.coefficients {
            CoefficientModel::Table(t) => t.speeds().to_vec(),
            CoefficientModel::Constant(_) => vec![0.0],
        };
        let mut co = rotorlab_core::coeff::Coefficients::default();
        let mut skew: f64 = 0.0;
        let mut at = 0.0;
        for s in speeds {
            if let Ok((v, _)) = c.coefficients.at(s) {
                let k = v.k[0][1] - v.k[1][0];
                if k.abs() > skew.abs() || (s == 0.0 && skew == 0.0) {
                    skew = k;
                    co = v;
                    at = s;
                }
            }
        }
        if c.kind == ConnectionKind::CrossCoupling {
            out.push(format!(
                "cross-coupling '{}' at node {}: Q = {:.4e} N/m",
                c.name, c.node, co.k[0][1]
            ));
        } else if skew != 0.0 {
            let kind = match c.kind {
                ConnectionKind::Seal => "seal",
                ConnectionKind::Support => "support",
                _ => "bearing",
            };
            out.push(format!(
                "{kind} '{}' at node {}: cross-coupled stiffness kxy - kyx = {skew:.4e} N/m{}",
                c.name,
                c.node,
                if c.coefficients.is_speed_dependent() {
                    format!(" (largest in its table, at {:.0} rpm)", rad_s_to_rpm(at))
                } else {
                    String::new()
                }
            ));
        }
    }
    out
}

/// Log decrement of every tracked mode over `speeds` (rad/s, increasing) and the instability
/// thresholds. `opts.orders` is ignored (no critical speeds are needed).
pub fn stability(
    model: &RotorModel,
    speeds: &[f64],
    opts: &CampbellOptions,
) -> Result<StabilityResult, LateralError> {
    let cb = campbell(
        model,
        speeds,
        &CampbellOptions {
            orders: vec![1.0],
            ..opts.clone()
        },
    )?;
    let modes: Vec<StabilityMode> = cb
        .modes
        .iter()
        .map(|l| {
            let min = l
                .log_dec
                .iter()
                .enumerate()
                .filter_map(|(i, v)| v.map(|v| (i, v)))
                .min_by(|a, b| a.1.total_cmp(&b.1));
            StabilityMode {
                mode: l.mode,
                whirl: l.whirl,
                damped_frequency_hz: l.damped_frequency_hz.clone(),
                log_dec: l.log_dec.clone(),
                min_log_dec: min.map(|m| m.1),
                min_log_dec_speed_rpm: min.map(|m| cb.speeds_rpm[m.0]),
            }
        })
        .collect();
    let stable = modes
        .iter()
        .all(|m| m.log_dec.iter().all(|v| v.is_none_or(|v| v > 0.0)));
    let onset = cb
        .thresholds
        .iter()
        .find(|t| t.kind == ThresholdKind::Onset)
        .cloned();
    Ok(StabilityResult {
        model: cb.model,
        speeds_rad_s: cb.speeds_rad_s,
        speeds_rpm: cb.speeds_rpm,
        modes,
        thresholds: cb.thresholds,
        onset,
        stable,
        destabilizing: destabilizing_elements(model),
        method: cb.method,
        frequency_dependent_supports: cb.frequency_dependent_supports,
        warnings: cb.warnings,
    })
}

/// Where a swept cross-coupled stiffness is applied: a shaft node and the share of the total
/// `Q` it carries (shares sum to 1).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Placement {
    /// shaft node
    pub node: usize,
    /// share of the total Q
    pub share: f64,
}

/// Log decrement of the first forward mode against an applied cross-coupled stiffness.
#[derive(Debug, Clone, Serialize)]
pub struct CrossCouplingSweep {
    /// rotor speed, rpm
    pub speed_rpm: f64,
    /// where Q is applied
    pub placement: Vec<Placement>,
    /// total applied Q per point, N/m
    pub q_n_m: Vec<f64>,
    /// log decrement of the tracked first forward mode per point
    pub log_dec: Vec<f64>,
    /// its damped natural frequency per point, Hz
    pub frequency_hz: Vec<f64>,
    /// its whirl per point (orbit measure over the shaft nodes, as in the modal analysis)
    pub whirl: Vec<Option<Whirl>>,
    /// the Q where the log decrement is zero, N/m (`None`: stable over the whole sweep — see
    /// `q0_beyond_sweep` —, unstable from its start, or not determined — see `q0_ambiguous`)
    pub q0_n_m: Option<f64>,
    /// the tracked mode is stable at every Q of the sweep and tracked continuously: Q_0 is
    /// larger than the last Q
    pub q0_beyond_sweep: bool,
    /// Q_0 could not be determined: the tracking jumped (no eigenvector continuity even after
    /// subdividing the Q step) before or at the zero crossing, so the crossing may belong to
    /// another mode
    pub q0_ambiguous: bool,
    /// the first forward mode was followed by eigenvector continuity over the whole sweep
    pub tracking_continuous: bool,
    /// Q steps `[from, to]` (N/m) over which the tracking jumped
    pub tracking_jumps_n_m: Vec<[f64; 2]>,
    /// whether the root search for `q0_n_m` converged
    pub converged: bool,
    /// warnings
    pub warnings: Vec<Warning>,
}

/// MAC from which one Q step is taken as continuous without subdividing it.
const MAC_CONTINUOUS: f64 = 0.9;
/// MAC below which a step that cannot be subdivided further is a tracking jump.
const MAC_JUMP: f64 = 0.8;
/// A Q step is halved at most this many times (1/64 of the step) to restore continuity.
const MAX_SUBDIVISION: usize = 6;

struct QProblem<'a> {
    asm: Assembly,
    m: Vec<f64>,
    d: Vec<f64>,
    k0: Vec<f64>,
    dk: Vec<f64>,
    model: &'a RotorModel,
    n_roots: usize,
}

/// One oscillating root at some Q with its whirl.
#[derive(Clone)]
struct Root {
    pair: EigenPair,
    whirl: Option<Whirl>,
    /// precession measure `Σ(|x+iy|² − |x−iy|²)/Σ(|x+iy|² + |x−iy|²)` over the shaft nodes:
    /// +1 pure forward, −1 pure backward
    forward: f64,
    /// the other eigenvector of a repeated root (isotropic rotor without gyroscopic coupling):
    /// the eigenspace then holds both the forward and the backward circular mode
    twin: Option<Vec<c64>>,
}

fn forward_measure(model: &RotorModel, v: &[c64]) -> f64 {
    let i = c64::new(0.0, 1.0);
    let (mut num, mut den) = (0.0, 0.0);
    for n in 0..model.n_shaft_nodes() {
        let (x, y) = (v[4 * n], v[4 * n + 1]);
        let (f, b) = ((x + i * y).norm_sqr(), (x - i * y).norm_sqr());
        num += f - b;
        den += f + b;
    }
    if den > 0.0 { num / den } else { 0.0 }
}

/// MAC of `u` with the plane spanned by `a` and `b` (1 when `u` lies in it).
fn plane_mac(a: &[c64], b: &[c64], u: &[c64]) -> f64 {
    let dot = |p: &[c64], q: &[c64]| -> c64 { p.iter().zip(q).map(|(x, y)| x.conj() * y).sum() };
    let na = dot(a, a).re.sqrt();
    if na == 0.0 {
        return mac(b, u);
    }
    let e1: Vec<c64> = a.iter().map(|x| x / na).collect();
    let p = dot(&e1, b);
    let r: Vec<c64> = b.iter().zip(&e1).map(|(y, e)| y - p * e).collect();
    let nr = dot(&r, &r).re.sqrt();
    let uu = dot(u, u).re;
    if uu == 0.0 {
        return 0.0;
    }
    let mut s = dot(&e1, u).norm_sqr();
    if nr > 1e-8 * na {
        let e2: Vec<c64> = r.iter().map(|x| x / nr).collect();
        s += dot(&e2, u).norm_sqr();
    }
    s / uu
}

/// Eigenvector continuity of `c` with `prev` (a repeated root compares with its plane).
fn continuity(prev: &Root, c: &Root) -> f64 {
    match (&prev.twin, &c.twin) {
        (Some(t), _) => plane_mac(&prev.pair.vector, t, &c.pair.vector),
        (None, Some(t)) => plane_mac(&c.pair.vector, t, &prev.pair.vector),
        (None, None) => mac(&prev.pair.vector, &c.pair.vector),
    }
}

/// The root at the next Q continuing `prev`, and its continuity. After a repeated root only
/// forward-precessing roots are candidates (both circular modes lie in the repeated plane).
fn follow(prev: &Root, cands: &[Root]) -> Option<(Root, f64)> {
    let pool: Vec<&Root> = if prev.twin.is_some() {
        let f: Vec<&Root> = cands.iter().filter(|c| c.forward > 0.0).collect();
        if f.is_empty() {
            cands.iter().collect()
        } else {
            f
        }
    } else {
        cands.iter().collect()
    };
    pool.into_iter()
        .map(|c| (c.clone(), continuity(prev, c)))
        .max_by(|a, b| a.1.total_cmp(&b.1))
}

/// One point of the tracked line (requested or inserted by subdivision).
struct Link {
    q: f64,
    root: Root,
    /// continuous with the previous point
    continuous: bool,
    /// one of the requested Q values
    requested: bool,
}

impl QProblem<'_> {
    /// Oscillating roots (positive frequency) at total cross-coupling `q`, ascending in
    /// frequency, with their whirl.
    fn roots(&self, driver: &mut Driver, q: f64) -> Result<Vec<Root>, LateralError> {
        let k: Vec<f64> = self
            .k0
            .iter()
            .zip(&self.dk)
            .map(|(a, b)| a + q * b)
            .collect();
        let rs = driver.solve_matrices(&self.asm, &self.m, &self.d, &k, self.n_roots, None)?;
        let sm = crate::assembly::SpeedMatrices {
            speed: 0.0,
            m: self.m.clone(),
            c: self.d.clone(),
            d: self.d.clone(),
            k,
            warnings: vec![],
        };
        let scale = root_scale(&self.asm, &sm, &rs.pairs);
        let tol = Tolerances::default();
        let mut v: Vec<Root> = rs
            .pairs
            .iter()
            .filter(|p| p.lambda.im > 0.0 && classify(p.lambda, scale, &tol).is_oscillatory())
            .map(|p| {
                let twin = rs
                    .pairs
                    .iter()
                    .find(|o| {
                        !std::ptr::eq(*o, p)
                            && (o.lambda - p.lambda).norm() <= 1e-8 * p.lambda.norm()
                    })
                    .map(|o| o.vector.clone());
                Root {
                    whirl: vector_whirl(self.model, &p.vector),
                    forward: forward_measure(self.model, &p.vector),
                    pair: p.clone(),
                    twin,
                }
            })
            .collect();
        v.sort_by(|a, b| a.pair.lambda.im.total_cmp(&b.pair.lambda.im));
        Ok(v)
    }

    /// Follow `prev` (at `qa`) to `qb`, halving the step while the continuity is below
    /// [`MAC_CONTINUOUS`]; the points reached are appended to `chain` (the last one at `qb`),
    /// and the root reached at `qb` is returned.
    #[allow(clippy::too_many_arguments)]
    fn step(
        &self,
        driver: &mut Driver,
        prev: &Root,
        qa: f64,
        qb: f64,
        depth: usize,
        requested: bool,
        chain: &mut Vec<Link>,
    ) -> Result<Root, LateralError> {
        let cands = self.roots(driver, qb)?;
        let (best, score) = follow(prev, &cands).ok_or_else(|| {
            LateralError::invalid(
                "cross-coupling sweep",
                format!("no oscillating mode found at Q = {qb:.4e} N/m"),
            )
        })?;
        if score >= MAC_CONTINUOUS || depth >= MAX_SUBDIVISION {
            chain.push(Link {
                q: qb,
                root: best.clone(),
                continuous: score >= MAC_JUMP,
                requested,
            });
            return Ok(best);
        }
        let qm = 0.5 * (qa + qb);
        let mid = self.step(driver, prev, qa, qm, depth + 1, false, chain)?;
        self.step(driver, &mid, qm, qb, depth + 1, requested, chain)
    }
}

/// The first forward mode at the start of the sweep: the lowest oscillating root whose every
/// significant shaft node whirls forward (the rule of the modal analysis and of the API
/// complete-model line), or a member of a repeated pair (its plane holds the forward circular
/// mode). `None` when no root is purely forward; the caller then falls back on the lowest
/// root that precesses forward on balance.
fn first_forward(cands: &[Root]) -> Option<Root> {
    cands
        .iter()
        .find(|c| c.whirl == Some(Whirl::Forward) || c.twin.is_some())
        .cloned()
}

/// Sweep a cross-coupled stiffness `Q` (total, N/m, increasing from ≥ 0) applied at
/// `placement` with the rotor at `speed` (rad/s): log decrement of the first forward mode and
/// `Q_0` where it is zero.
///
/// The mode is chosen at the first Q as the lowest oscillating root whose shaft nodes all
/// whirl forward (the orbit measure of the modal analysis), then followed from one Q to the
/// next by eigenvector continuity (MAC), whatever its whirl becomes; a step whose MAC is below
/// 0.9 is halved (up to 6 times) until it is continuous, and a step that stays below 0.8 is
/// a tracking jump (warning `tracking_ambiguous`). `Q_0` is searched (Brent) only on a
/// continuous step where the log decrement changes sign, with no jump before it; otherwise it
/// is not reported (`q0_ambiguous`, warning `q0_ambiguous`). Seals and existing
/// cross-coupling elements are kept; remove them from the model for an API Level I screen.
pub fn cross_coupling_sweep(
    model: &RotorModel,
    speed: f64,
    placement: &[Placement],
    q_values: &[f64],
    method: Method,
) -> Result<CrossCouplingSweep, LateralError> {
    if placement.is_empty() {
        return Err(LateralError::invalid(
            "placement",
            "no location given for the cross-coupled stiffness",
        ));
    }
    for p in placement {
        if p.node >= model.n_shaft_nodes() {
            return Err(LateralError::invalid(
                "placement",
                format!(
                    "node {} is not a shaft node (0 to {})",
                    p.node,
                    model.n_shaft_nodes() - 1
                ),
            ));
        }
        if !(p.share.is_finite() && p.share >= 0.0) {
            return Err(LateralError::invalid(
                "placement",
                format!("share {} must be a finite number >= 0", p.share),
            ));
        }
    }
    if q_values.len() < 2 {
        return Err(LateralError::invalid(
            "q",
            "a cross-coupling sweep needs at least two values",
        ));
    }
    if q_values.iter().any(|q| !(q.is_finite() && *q >= 0.0))
        || q_values.windows(2).any(|w| w[1] <= w[0])
    {
        return Err(LateralError::invalid(
            "q",
            "cross-coupling values must be finite, >= 0 and strictly increasing",
        ));
    }
    let with = |scale: f64| {
        let mut m = model.clone();
        for (i, p) in placement.iter().enumerate() {
            m.add_cross_coupling(format!("swept Q {i}"), p.node, scale * p.share);
        }
        m
    };
    let (m0, m1) = (with(0.0), with(1.0));
    let asm = Assembly::new(&m0)?;
    let asm1 = Assembly::new(&m1)?;
    let sm0 = asm.at_speed(&m0, speed)?;
    let sm1 = asm1.at_speed(&m1, speed)?;
    let dk: Vec<f64> = sm1.k.iter().zip(&sm0.k).map(|(a, b)| a - b).collect();
    let mut warnings = sm0.warnings.clone();
    if asm.frequency_dependent() {
        warnings.push(Warning::new(
            "whirl_synchronous",
            "the cross-coupling sweep evaluates frequency-dependent bearing and seal coefficients synchronously (whirl frequency = rotor speed), not at the mode's frequency",
        ));
    }
    let prob = QProblem {
        asm,
        m: sm0.m,
        d: sm0.d,
        k0: sm0.k,
        dk,
        model,
        n_roots: 16,
    };
    let mut driver = Driver::new(&prob.asm, method)?;
    // the first forward mode at the first Q
    let cands = prob.roots(&mut driver, q_values[0])?;
    let start = match first_forward(&cands) {
        Some(r) => r,
        None => {
            let r = cands
                .iter()
                .find(|c| c.forward > 0.0)
                .cloned()
                .ok_or_else(|| {
                    LateralError::invalid(
                        "cross-coupling sweep",
                        format!(
                            "no forward oscillating mode found at Q = {:.4e} N/m",
                            q_values[0]
                        ),
                    )
                })?;
            warnings.push(Warning::new(
                "q_sweep_mixed_start",
                format!(
                    "no mode whirls forward at every shaft node at Q = {:.4e} N/m: the sweep follows the lowest mode that precesses forward on balance ({:.4} Hz, whirl {})",
                    q_values[0],
                    rad_s_to_hz(r.pair.lambda.im),
                    r.whirl.map_or("undefined", |w| w.as_str())
                ),
            ));
            r
        }
    };
    let mut chain = vec![Link {
        q: q_values[0],
        root: start.clone(),
        continuous: true,
        requested: true,
    }];
    let mut prev = start;
    for w in q_values.windows(2) {
        prev = prob.step(&mut driver, &prev, w[0], w[1], 0, true, &mut chain)?;
    }
    let mut jumps: Vec<[f64; 2]> = Vec::new();
    for i in 1..chain.len() {
        if !chain[i].continuous {
            jumps.push([chain[i - 1].q, chain[i].q]);
            warnings.push(Warning::new(
                "tracking_ambiguous",
                format!(
                    "first forward mode: no eigenvector continuity from Q = {:.4e} to {:.4e} N/m even after subdividing the step (MAC < {MAC_JUMP}); the mode may have been lost there",
                    chain[i - 1].q, chain[i].q
                ),
            ));
        }
    }
    let req: Vec<&Link> = chain.iter().filter(|l| l.requested).collect();
    let log_dec: Vec<f64> = req
        .iter()
        .map(|l| l.root.pair.log_dec().unwrap_or(f64::NAN))
        .collect();
    let frequency_hz = req
        .iter()
        .map(|l| rad_s_to_hz(l.root.pair.lambda.im))
        .collect();
    let whirl = req.iter().map(|l| l.root.whirl).collect();
    let first_jump = (1..chain.len()).find(|&i| !chain[i].continuous);
    let crossing = (0..chain.len() - 1)
        .find(|&s| chain[s].root.pair.lambda.re < 0.0 && chain[s + 1].root.pair.lambda.re >= 0.0);
    let mut q0 = None;
    let mut converged = true;
    let mut ambiguous = false;
    let mut beyond = false;
    if chain[0].root.pair.lambda.re >= 0.0 {
        warnings.push(Warning::new(
            "unstable_without_q",
            format!(
                "the first forward mode is already unstable at Q = {:.4e} N/m",
                q_values[0]
            ),
        ));
    } else {
        match (crossing, first_jump) {
            (Some(s), j) if j.is_none_or(|j| j > s + 1) => {
                let (ra, rb) = (chain[s].root.clone(), chain[s + 1].root.clone());
                let mut drv = driver.clone();
                let mut eval = |q: f64| -> Result<f64, rotorlab_core::CoreError> {
                    let cands = prob.roots(&mut drv, q).map_err(|e| {
                        rotorlab_core::CoreError::invalid("Q_0 search", e.to_string())
                    })?;
                    let best = cands
                        .iter()
                        .map(|c| (c, continuity(&ra, c).max(continuity(&rb, c))))
                        .max_by(|a, b| a.1.total_cmp(&b.1))
                        .ok_or_else(|| {
                            rotorlab_core::CoreError::invalid("Q_0 search", "no oscillating mode")
                        })?;
                    if best.1 < MAC_JUMP {
                        return Err(rotorlab_core::CoreError::invalid(
                            "Q_0 search",
                            format!(
                                "the tracked mode was lost at Q = {q:.4e} N/m (MAC {:.2})",
                                best.1
                            ),
                        ));
                    }
                    Ok(best.0.pair.lambda.re)
                };
                let (a, b) = (chain[s].q, chain[s + 1].q);
                let r = brent(
                    &mut eval,
                    a,
                    b,
                    ra.pair.lambda.re,
                    rb.pair.lambda.re,
                    1e-10 * b,
                    60,
                )
                .map_err(|e| LateralError::analysis("Q_0 search", e))?;
                q0 = Some(r.x);
                converged = r.converged;
                if !converged {
                    warnings.push(Warning::new(
                        "q0_unconverged",
                        "the search for Q_0 did not converge",
                    ));
                }
            }
            (None, None) => beyond = true,
            _ => {
                ambiguous = true;
                converged = false;
                warnings.push(Warning::new(
                    "q0_ambiguous",
                    "Q_0 is not reported: the tracking of the first forward mode jumped before or at the zero crossing of its log decrement (see tracking_ambiguous); refine the Q steps",
                ));
            }
        }
    }
    Ok(CrossCouplingSweep {
        speed_rpm: rad_s_to_rpm(speed),
        placement: placement.to_vec(),
        q_n_m: q_values.to_vec(),
        log_dec,
        frequency_hz,
        whirl,
        q0_n_m: q0,
        q0_beyond_sweep: beyond,
        q0_ambiguous: ambiguous,
        tracking_continuous: jumps.is_empty(),
        tracking_jumps_n_m: jumps,
        converged,
        warnings,
    })
}

impl CrossCouplingSweep {
    /// `Q_0` for a report: the value (N/m, `digits` decimals), `> X N/m (beyond the sweep)`,
    /// `not determined (tracking jump)` or `<= X N/m (unstable at the start of the sweep)`.
    pub fn q0_text(&self, digits: usize) -> String {
        let last = self.q_n_m.last().copied().unwrap_or(0.0);
        match self.q0_n_m {
            Some(q) => format!("{q:.digits$} N/m"),
            None if self.q0_beyond_sweep => format!("> {last:.4e} N/m (beyond the sweep)"),
            None if self.q0_ambiguous => "not determined (tracking jump, see warnings)".into(),
            None => format!(
                "<= {:.4e} N/m (unstable at the start of the sweep)",
                self.q_n_m.first().copied().unwrap_or(0.0)
            ),
        }
    }
}

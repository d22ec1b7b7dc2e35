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
    /// the Q where the log decrement is zero, N/m (`None`: stable over the whole sweep, or
    /// unstable from its start)
    pub q0_n_m: Option<f64>,
    /// whether the root search for `q0_n_m` converged
    pub converged: bool,
    /// warnings
    pub warnings: Vec<Warning>,
}

struct QProblem<'a> {
    asm: Assembly,
    m: Vec<f64>,
    d: Vec<f64>,
    k0: Vec<f64>,
    dk: Vec<f64>,
    model: &'a RotorModel,
    n_roots: usize,
}

impl QProblem<'_> {
    /// Non-backward oscillatory roots at total cross-coupling `q`, ascending in frequency.
    fn candidates(&self, driver: &mut Driver, q: f64) -> Result<Vec<EigenPair>, LateralError> {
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
        // backward modes are left out; a member of a degenerate pair (an isotropic rotor
        // without gyroscopic coupling at Q = 0) has no defined whirl — its eigenspace holds the
        // forward combination — so it stays whatever whirl its arbitrary basis vector shows
        let degenerate = |p: &EigenPair| {
            rs.pairs
                .iter()
                .filter(|o| (o.lambda - p.lambda).norm() <= 1e-8 * p.lambda.norm())
                .count()
                > 1
        };
        let mut v: Vec<EigenPair> = rs
            .pairs
            .iter()
            .filter(|p| classify(p.lambda, scale, &tol).is_oscillatory())
            .filter(|p| {
                degenerate(p) || vector_whirl(self.model, &p.vector) != Some(Whirl::Backward)
            })
            .cloned()
            .collect();
        v.sort_by(|a, b| a.lambda.im.total_cmp(&b.lambda.im));
        Ok(v)
    }
}

fn pick(cands: &[EigenPair], refs: &[&[c64]]) -> Option<EigenPair> {
    if refs.is_empty() {
        return cands.first().cloned();
    }
    cands
        .iter()
        .max_by(|a, b| {
            let ma = refs.iter().map(|r| mac(&a.vector, r)).fold(0.0, f64::max);
            let mb = refs.iter().map(|r| mac(&b.vector, r)).fold(0.0, f64::max);
            ma.total_cmp(&mb)
        })
        .cloned()
}

/// Sweep a cross-coupled stiffness `Q` (total, N/m, increasing from ≥ 0) applied at
/// `placement` with the rotor at `speed` (rad/s): log decrement of the first forward mode
/// (the lowest oscillating root that does not whirl backward, tracked by MAC from one Q to
/// the next) and `Q_0` where it is zero, by root-finding between the bracketing points.
/// Seals and existing cross-coupling elements are kept; remove them from the model for an API
/// Level I screen.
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
    let mut tracked: Vec<EigenPair> = Vec::with_capacity(q_values.len());
    let mut last_cands: Vec<EigenPair> = Vec::new();
    for &q in q_values {
        let cands = prob.candidates(&mut driver, q)?;
        let refs: Vec<&[c64]> = tracked
            .last()
            .map(|p| vec![p.vector.as_slice()])
            .unwrap_or_default();
        let p = pick(&cands, &refs).ok_or_else(|| {
            LateralError::invalid(
                "cross-coupling sweep",
                format!("no forward oscillating mode found at Q = {q:.4e} N/m"),
            )
        })?;
        if let Some(prev) = tracked.last() {
            let mv = mac(&p.vector, &prev.vector);
            // a repeated pair (isotropic rotor without Q) has an arbitrary basis
            let repeated = last_cands
                .iter()
                .filter(|c| (c.lambda - prev.lambda).norm() <= 1e-8 * prev.lambda.norm())
                .count()
                > 1;
            if mv < 0.8 && !repeated {
                warnings.push(Warning::new(
                    "tracking_ambiguous",
                    format!("first forward mode: weak continuity at Q = {q:.4e} N/m (MAC {mv:.2}); refine the Q steps"),
                ));
            }
        }
        tracked.push(p);
        last_cands = cands;
    }
    let log_dec: Vec<f64> = tracked
        .iter()
        .map(|p| p.log_dec().unwrap_or(f64::NAN))
        .collect();
    let frequency_hz = tracked.iter().map(|p| rad_s_to_hz(p.lambda.im)).collect();
    let mut q0 = None;
    let mut converged = true;
    if let Some(s) = (0..q_values.len() - 1)
        .find(|&s| tracked[s].lambda.re < 0.0 && tracked[s + 1].lambda.re >= 0.0)
    {
        let va = tracked[s].vector.clone();
        let vb = tracked[s + 1].vector.clone();
        let mut drv = driver.clone();
        let mut eval = |q: f64| -> Result<f64, rotorlab_core::CoreError> {
            let cands = prob
                .candidates(&mut drv, q)
                .map_err(|e| rotorlab_core::CoreError::invalid("Q_0 search", e.to_string()))?;
            let p = pick(&cands, &[va.as_slice(), vb.as_slice()]).ok_or_else(|| {
                rotorlab_core::CoreError::invalid("Q_0 search", "no forward mode")
            })?;
            Ok(p.lambda.re)
        };
        let (a, b) = (q_values[s], q_values[s + 1]);
        let r = brent(
            &mut eval,
            a,
            b,
            tracked[s].lambda.re,
            tracked[s + 1].lambda.re,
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
    } else if tracked[0].lambda.re >= 0.0 {
        warnings.push(Warning::new(
            "unstable_without_q",
            format!(
                "the first forward mode is already unstable at Q = {:.4e} N/m",
                q_values[0]
            ),
        ));
    }
    Ok(CrossCouplingSweep {
        speed_rpm: rad_s_to_rpm(speed),
        placement: placement.to_vec(),
        q_n_m: q_values.to_vec(),
        log_dec,
        frequency_hz,
        q0_n_m: q0,
        converged,
        warnings,
    })
}

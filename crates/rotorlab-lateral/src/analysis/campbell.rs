//! Campbell diagram: damped natural frequencies and log decrements over a speed range, with
//! modes tracked by eigenvector continuity (MAC) rather than by frequency order, and critical
//! speeds found by root-finding where a tracked line crosses an excitation line n×Ω.

use super::modal::root_scale;
use super::solve::{Driver, Method};
use super::whirl::Whirl;
use super::whirl::vector_whirl;
use crate::assembly::Assembly;
use crate::error::LateralError;
use crate::model::RotorModel;
use faer::c64;
use rayon::prelude::*;
use rotorlab_core::Warning;
use rotorlab_core::eigen::{Category, EigenPair, Tolerances, classify};
use rotorlab_core::roots::brent;
use rotorlab_core::tracking::{match_modes, subspace_mac};
use rotorlab_core::units::{rad_s_to_hz, rad_s_to_rpm};
use serde::Serialize;
use std::sync::Arc;

/// MAC below which a tracking step is reported as ambiguous. A critical-speed or threshold
/// bracket over such a step is not searched, and a root search whose best candidate falls below
/// it (the line was lost inside the bracket) is rejected.
pub const TRACKING_MAC_WARN: f64 = 0.8;

/// Relative residual a critical speed must meet at its converged speed:
/// |ω_d − n·Ω| ≤ `CRITICAL_RESIDUAL_REL`·n·Ω. Brent's speed tolerance (1e-9·Ω) leaves a residual
/// of about 1e-9·|dω_d/dΩ − n|·Ω at a true crossing; a search that closed in on a jump of the
/// tracked line (a different root on each side) leaves the size of the jump.
pub const CRITICAL_RESIDUAL_REL: f64 = 1e-6;

/// Damping ratio from which a crossing of n·Ω is not a critical speed: a single-degree-of-freedom
/// system with ζ ≥ 1/√2 has no resonance peak at all (|H(ω)| falls monotonically), so the
/// crossing of such a heavily damped, nearly real root is not reported (warning
/// `critical_speed_overdamped`).
pub const CRITICAL_MAX_DAMPING_RATIO: f64 = std::f64::consts::FRAC_1_SQRT_2;

/// Options of a Campbell analysis.
#[derive(Clone)]
pub struct CampbellOptions {
    /// number of tracked modes (lines)
    pub n_modes: usize,
    /// excitation orders n for the lines n×Ω and the critical speeds
    pub orders: Vec<f64>,
    /// eigen-solver
    pub method: Method,
    /// solve speeds in parallel (rayon)
    pub parallel: bool,
    /// called with the number of speeds done so far (for progress bars)
    pub progress: Option<Arc<dyn Fn(usize) + Send + Sync>>,
}

impl Default for CampbellOptions {
    fn default() -> Self {
        CampbellOptions {
            n_modes: 12,
            orders: vec![1.0],
            method: Method::Auto,
            parallel: true,
            progress: None,
        }
    }
}

impl std::fmt::Debug for CampbellOptions {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("CampbellOptions")
            .field("n_modes", &self.n_modes)
            .field("orders", &self.orders)
            .field("method", &self.method)
            .field("parallel", &self.parallel)
            .finish()
    }
}

/// One tracked mode line of the Campbell diagram.
#[derive(Debug, Clone, Serialize)]
pub struct Line {
    /// mode (line) number, 1-based, ascending damped frequency at the first speed
    pub mode: usize,
    /// damped natural frequency per speed, Hz
    pub damped_frequency_hz: Vec<f64>,
    /// damped natural frequency per speed, rad/s
    pub damped_frequency_rad_s: Vec<f64>,
    /// log decrement per speed
    pub log_dec: Vec<Option<f64>>,
    /// damping ratio per speed
    pub damping_ratio: Vec<Option<f64>>,
    /// whirl of the line: the common whirl of every speed where it is defined, `mixed` if they
    /// differ, `null` if undefined at every speed
    pub whirl: Option<Whirl>,
    /// whirl per speed (`null` where undefined, e.g. degenerate pairs at zero speed)
    pub whirl_per_speed: Vec<Option<Whirl>>,
    /// Table 1 category per speed
    pub category: Vec<Category>,
    /// MAC between this line's eigenvectors at consecutive speeds (first entry 1; `null` where
    /// the previous speed had a repeated root, whose eigenvectors are an arbitrary basis)
    pub mac: Vec<Option<f64>>,
}

/// A critical speed: a tracked line crossing the excitation line order×Ω.
#[derive(Debug, Clone, Serialize)]
pub struct CriticalSpeed {
    /// rotor speed, rpm
    pub speed_rpm: f64,
    /// rotor speed, rad/s
    pub speed_rad_s: f64,
    /// natural frequency at the crossing (= order × speed), Hz
    pub frequency_hz: f64,
    /// excitation order
    pub order: f64,
    /// mode (line) number, 1-based
    pub mode: usize,
    /// whirl of the mode at the crossing
    pub whirl: Option<Whirl>,
    /// log decrement at the crossing
    pub log_dec: Option<f64>,
    /// damping ratio at the crossing
    pub damping_ratio: Option<f64>,
    /// whether the root search converged
    pub converged: bool,
}

/// Whether a mode loses or regains stability as speed increases through a threshold.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ThresholdKind {
    /// log decrement goes from positive to negative with increasing speed
    Onset,
    /// log decrement goes from negative back to positive
    Recovery,
}

/// A speed where a tracked mode's log decrement is zero (Re λ = 0), found by root-finding.
#[derive(Debug, Clone, Serialize)]
pub struct Threshold {
    /// tracked line (1-based)
    pub mode: usize,
    /// speed, rpm
    pub speed_rpm: f64,
    /// speed, rad/s
    pub speed_rad_s: f64,
    /// whirl frequency at the threshold, Hz
    pub frequency_hz: f64,
    /// whirl direction of the mode at the threshold
    pub whirl: Option<Whirl>,
    /// onset or recovery
    pub kind: ThresholdKind,
    /// whether the root search met its tolerance
    pub converged: bool,
    /// mode shape at the threshold
    pub shape: Vec<super::modal::NodeShape>,
}

/// Result of a Campbell analysis.
#[derive(Debug, Clone, Serialize)]
pub struct CampbellResult {
    /// model name
    pub model: String,
    /// speeds, rad/s
    pub speeds_rad_s: Vec<f64>,
    /// speeds, rpm
    pub speeds_rpm: Vec<f64>,
    /// tracked lines
    pub modes: Vec<Line>,
    /// excitation orders
    pub orders: Vec<f64>,
    /// critical speeds, ascending
    pub critical_speeds: Vec<CriticalSpeed>,
    /// speeds where a tracked mode's log decrement crosses zero (ascending)
    pub thresholds: Vec<Threshold>,
    /// eigen-solver used
    pub method: Method,
    /// whether some bearings, seals or supports have frequency-dependent (whirl-table)
    /// coefficients; every root was then iterated to its own whirl frequency
    pub frequency_dependent_supports: bool,
    /// the whirl-frequency iteration over all speeds (`null` without frequency-dependent
    /// supports; the critical-speed and threshold searches are not included)
    pub whirl_iteration: Option<super::nonsync::WhirlIteration>,
    /// warnings
    pub warnings: Vec<Warning>,
}

struct SpeedRoots {
    /// oscillatory roots, ascending in damped frequency
    pairs: Vec<EigenPair>,
    /// classification scale at this speed
    scale: f64,
    warnings: Vec<Warning>,
    /// the whirl-frequency iteration (frequency-dependent supports only)
    whirl: Option<super::nonsync::WhirlIteration>,
}

fn oscillatory(pairs: Vec<EigenPair>, scale: f64, tol: &Tolerances) -> Vec<EigenPair> {
    let mut v: Vec<EigenPair> = pairs
        .into_iter()
        .filter(|p| classify(p.lambda, scale, tol).is_oscillatory())
        .collect();
    v.sort_by(|a, b| a.lambda.im.total_cmp(&b.lambda.im));
    v
}

fn solve_at(
    model: &RotorModel,
    asm: &Assembly,
    driver: &mut Driver,
    speed: f64,
    n_roots: usize,
    start: Option<&[EigenPair]>,
) -> Result<SpeedRoots, LateralError> {
    let sm = asm.at_speed(model, speed)?;
    let tol = Tolerances::default();
    let mut n = n_roots;
    loop {
        let mut rs = driver.solve(asm, &sm, n, start)?;
        let got = rs.pairs.len();
        let mut warnings = sm.warnings.clone();
        let mut whirl = None;
        if asm.frequency_dependent() {
            // every root at its own whirl frequency (analysis/nonsync.rs)
            let at = format!("at {:.1} rpm", rad_s_to_rpm(speed));
            let mut conv = rs.converged;
            let (pairs, ws, summary) = super::nonsync::iterate_roots(
                &rs.pairs,
                &mut |w| {
                    let smw = asm.at_whirl(model, speed, w)?;
                    let r = driver.solve(asm, &smw, n, start)?;
                    conv &= r.converged;
                    Ok((r.pairs, smw.warnings))
                },
                &at,
            )?;
            rs.pairs = pairs;
            rs.converged = conv;
            for x in ws {
                if !x.is_repeated_in(&warnings) {
                    warnings.push(x);
                }
            }
            whirl = Some(summary);
        }
        if let Some(be) = rs.backward_error
            && be > 1e-8
        {
            warnings.push(Warning::new(
                "inaccurate_roots",
                format!(
                    "at {:.1} rpm the largest backward error of the roots is {be:.1e}",
                    rad_s_to_rpm(speed)
                ),
            ));
        }
        if !rs.converged {
            warnings.push(Warning::new(
                "unconverged",
                format!(
                    "at {:.1} rpm the eigen-solver did not reach its tolerance for every root",
                    rad_s_to_rpm(speed)
                ),
            ));
        }
        let scale = root_scale(asm, &sm, &rs.pairs);
        let osc = oscillatory(rs.pairs, scale, &tol);
        // enough oscillatory roots, or the problem has no more
        if osc.len() >= n_roots.saturating_sub(n_roots / 3).max(1) || got < n || n >= asm.ndof {
            return Ok(SpeedRoots {
                pairs: osc,
                scale,
                warnings,
                whirl,
            });
        }
        n = (2 * n).min(asm.ndof);
    }
}

/// Outcome of one root search over a bracket of a tracked line.
enum Crossing {
    /// Brent's result: the speed (rad/s), the function value there, the root taken there
    Found {
        speed: f64,
        residual: f64,
        pair: EigenPair,
        converged: bool,
        degenerate: bool,
    },
    /// at `speed` (rad/s) no root continued the line (best shape MAC `mac`)
    Lost { speed: f64, mac: f64 },
}

fn degenerate(pairs: &[EigenPair], i: usize) -> bool {
    let li = pairs[i].lambda;
    pairs
        .iter()
        .enumerate()
        .any(|(j, p)| j != i && (p.lambda - li).norm() <= 1e-8 * li.norm())
}

/// Campbell diagram of `model` over `speeds` (rad/s, strictly increasing).
pub fn campbell(
    model: &RotorModel,
    speeds: &[f64],
    opts: &CampbellOptions,
) -> Result<CampbellResult, LateralError> {
    super::response::check_speeds(speeds)?;
    if opts.n_modes == 0 {
        return Err(LateralError::invalid(
            "modes",
            "the number of modes must be at least 1",
        ));
    }
    if let Some(o) = opts.orders.iter().find(|o| !(o.is_finite() && **o > 0.0)) {
        return Err(LateralError::invalid(
            "orders",
            format!("excitation order {o} must be a positive number"),
        ));
    }
    let asm = Assembly::new(model)?;
    let mut driver = Driver::new(&asm, opts.method)?;
    driver.set_backward_error(false);
    let method = driver.method();
    let n_track = opts.n_modes;
    let n_roots = n_track + (n_track / 4).max(3);
    // --- solve every speed; contiguous chunks in parallel, warm-started within a chunk
    let threads = if opts.parallel {
        rayon::current_num_threads().max(1)
    } else {
        1
    };
    let chunk = speeds.len().div_ceil(threads);
    let done = std::sync::atomic::AtomicUsize::new(0);
    let run_chunk = |part: &[f64]| -> Result<Vec<SpeedRoots>, LateralError> {
        let mut drv = driver.clone();
        let mut out: Vec<SpeedRoots> = Vec::with_capacity(part.len());
        for &w in part {
            let start = out.last().map(|r| r.pairs.as_slice());
            out.push(solve_at(model, &asm, &mut drv, w, n_roots, start)?);
            let d = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
            if let Some(p) = &opts.progress {
                p(d);
            }
        }
        Ok(out)
    };
    let per_speed: Vec<SpeedRoots> = if threads > 1 && speeds.len() > 1 {
        let parts: Vec<Result<Vec<SpeedRoots>, LateralError>> =
            speeds.par_chunks(chunk).map(run_chunk).collect();
        let mut v = Vec::with_capacity(speeds.len());
        for p in parts {
            v.extend(p?);
        }
        v
    } else {
        run_chunk(speeds)?
    };
    let whirl_iteration = per_speed
        .iter()
        .filter_map(|r| r.whirl)
        .reduce(|a, b| a.merge(b));
    let mut warnings: Vec<Warning> = Vec::new();
    for r in &per_speed {
        for w in &r.warnings {
            if !w.is_repeated_in(&warnings) {
                warnings.push(w.clone());
            }
        }
    }
    // --- tracking
    let first = &per_speed[0].pairs;
    let n_lines = n_track.min(first.len());
    if n_lines < n_track {
        warnings.push(Warning::new(
            "fewer_modes",
            format!("only {n_lines} oscillating modes exist at the first speed; {n_track} were asked for"),
        ));
    }
    // chosen[s][l] = index into per_speed[s].pairs
    let mut chosen: Vec<Vec<usize>> = vec![(0..n_lines).collect()];
    let mut macs: Vec<Vec<Option<f64>>> = vec![vec![Some(1.0); n_lines]];
    let mut per_speed = per_speed;
    let mut whirl_iteration = whirl_iteration;
    let mut wdrv = driver.clone();
    for s in 1..speeds.len() {
        // a weak match may only mean that the line's root is missing from the candidates (a
        // root entering lower down pushed it out of the solver's n_roots): the speed is then
        // solved again with twice, then four times as many roots before the match stands
        let mut n_asked = n_roots;
        let m = loop {
            let (before, after) = per_speed.split_at_mut(s);
            let prev_pairs = &before[s - 1].pairs;
            let prev: Vec<(&[c64], c64)> = chosen[s - 1]
                .iter()
                .map(|&i| (prev_pairs[i].vector.as_slice(), prev_pairs[i].lambda))
                .collect();
            let cand_pairs = &after[0].pairs;
            // fewer oscillating roots than lines: real (overdamped) roots took solver slots
            // (QA: 12 lines, 11 oscillating of the 15 roots at 1320 rpm); solve again with more
            let short = cand_pairs.len() < n_lines;
            let more_possible = n_asked < asm.ndof && (short || n_asked < 4 * n_roots);
            if short && !more_possible {
                return Err(LateralError::invalid(
                    "modes",
                    format!(
                        "only {} oscillating modes found at {:.1} rpm for {n_lines} tracked lines (the others are overdamped); ask for fewer modes",
                        cand_pairs.len(),
                        rad_s_to_rpm(speeds[s])
                    ),
                ));
            }
            let m = if short {
                Vec::new()
            } else {
                let cand: Vec<(&[c64], c64)> = cand_pairs
                    .iter()
                    .map(|p| (p.vector.as_slice(), p.lambda))
                    .collect();
                match_modes(&prev, &cand)
            };
            let weak = short
                || m.iter().enumerate().any(|(l, (_, mv))| {
                    *mv < TRACKING_MAC_WARN && !degenerate(prev_pairs, chosen[s - 1][l])
                });
            if !weak || !more_possible {
                break m;
            }
            n_asked = (2 * n_asked).min(asm.ndof);
            let again = solve_at(model, &asm, &mut wdrv, speeds[s], n_asked, Some(prev_pairs))?;
            for w in &again.warnings {
                if !w.is_repeated_in(&warnings) {
                    warnings.push(w.clone());
                }
            }
            if let Some(wi) = again.whirl {
                whirl_iteration = Some(match whirl_iteration {
                    Some(a) => a.merge(wi),
                    None => wi,
                });
            }
            after[0] = again;
        };
        let prev_pairs = &per_speed[s - 1].pairs;
        let mut row = Vec::with_capacity(n_lines);
        let mut mrow = Vec::with_capacity(n_lines);
        for (l, (j, mv)) in m.into_iter().enumerate() {
            // degenerate pairs at the previous speed have an arbitrary basis: low MAC there is
            // expected and not an ambiguity
            let undefined = degenerate(prev_pairs, chosen[s - 1][l]);
            if mv < TRACKING_MAC_WARN && !undefined {
                warnings.push(Warning::new(
                    "tracking_ambiguous",
                    format!(
                        "mode {}: eigenvector continuity between {:.1} and {:.1} rpm is weak (MAC {mv:.2}); refine the speed grid",
                        l + 1,
                        rad_s_to_rpm(speeds[s - 1]),
                        rad_s_to_rpm(speeds[s])
                    ),
                ));
            }
            row.push(j);
            mrow.push((!undefined).then_some(mv));
        }
        chosen.push(row);
        macs.push(mrow);
    }
    // --- lines
    let mut lines = Vec::with_capacity(n_lines);
    for l in 0..n_lines {
        let mut line = Line {
            mode: l + 1,
            damped_frequency_hz: vec![],
            damped_frequency_rad_s: vec![],
            log_dec: vec![],
            damping_ratio: vec![],
            whirl: None,
            whirl_per_speed: vec![],
            category: vec![],
            mac: vec![],
        };
        let tol = Tolerances::default();
        for s in 0..speeds.len() {
            let pairs = &per_speed[s].pairs;
            let i = chosen[s][l];
            let p = &pairs[i];
            line.damped_frequency_rad_s.push(p.lambda.im);
            line.damped_frequency_hz.push(rad_s_to_hz(p.lambda.im));
            line.log_dec.push(p.log_dec());
            line.damping_ratio.push(p.damping_ratio());
            line.category
                .push(classify(p.lambda, per_speed[s].scale, &tol));
            let wh = if degenerate(pairs, i) {
                None
            } else {
                vector_whirl(model, &p.vector)
            };
            line.whirl_per_speed.push(wh);
            line.mac.push(macs[s][l]);
        }
        let defined: Vec<Whirl> = line.whirl_per_speed.iter().flatten().copied().collect();
        line.whirl = match defined.first() {
            None => None,
            Some(w) if defined.iter().all(|x| x == w) => Some(*w),
            Some(_) => Some(Whirl::Mixed),
        };
        lines.push(line);
    }
    // the weakest tracking step of line `l` over the steps s → s+1, …, t-1 → t below
    // TRACKING_MAC_WARN (a step after a repeated root has no defined MAC and is not a jump)
    let jump = |l: usize, s: usize, t: usize| -> Option<f64> {
        (s + 1..=t)
            .filter_map(|k| lines[l].mac[k])
            .filter(|m| *m < TRACKING_MAC_WARN)
            .min_by(|a, b| a.total_cmp(b))
    };
    let rpm = |s: usize| rad_s_to_rpm(speeds[s]);
    let hz = |l: usize, s: usize| lines[l].damped_frequency_hz[s];
    // --- critical speeds: brackets where a line crosses order×Ω, refined in parallel; a
    // bracket over a tracking jump is not a crossing (the line is a different root on each side)
    let mut brackets = Vec::new();
    for order in &opts.orders {
        for (l, line) in lines.iter().enumerate() {
            for s in 0..speeds.len().saturating_sub(1) {
                let f0 = line.damped_frequency_rad_s[s] - order * speeds[s];
                let f1 = line.damped_frequency_rad_s[s + 1] - order * speeds[s + 1];
                if f0 == 0.0 && s > 0 {
                    continue; // counted as the end of the previous interval
                }
                if f0.signum() == f1.signum() && f1 != 0.0 {
                    continue;
                }
                if let Some(m) = jump(l, s, s + 1) {
                    warnings.push(Warning::new(
                        "critical_speed_rejected",
                        format!(
                            "mode {}, order {order}: no critical speed reported between {:.1} and {:.1} rpm: the tracked line passes {order}×speed there only by jumping to another root ({:.2} Hz → {:.2} Hz, MAC {m:.2}); refine the speed grid",
                            l + 1,
                            rpm(s),
                            rpm(s + 1),
                            hz(l, s),
                            hz(l, s + 1)
                        ),
                    ));
                    continue;
                }
                brackets.push((*order, l, s, f0, f1));
            }
        }
    }
    // refine where `g(root, speed)` of line `l` changes sign between speeds s and t
    let crossing = |l: usize,
                    s: usize,
                    t: usize,
                    f0: f64,
                    f1: f64,
                    g: &dyn Fn(&EigenPair, f64) -> f64|
     -> Result<Crossing, LateralError> {
        let mut drv = driver.clone();
        // the line's eigenvector at both ends, or the eigenspace of its degenerate group
        let span = |k: usize| -> Vec<&[c64]> {
            let pairs = &per_speed[k].pairs;
            let i = chosen[k][l];
            pairs
                .iter()
                .enumerate()
                .filter(|(j, p)| {
                    *j == i || (p.lambda - pairs[i].lambda).norm() <= 1e-8 * pairs[i].lambda.norm()
                })
                .map(|(_, p)| p.vector.as_slice())
                .collect()
        };
        let (sa, sb) = (span(s), span(t));
        let (fa, fb) = (
            per_speed[s].pairs[chosen[s][l]].lambda.im,
            per_speed[t].pairs[chosen[t][l]].lambda.im,
        );
        // only the roots up to this line's place at either end, and a margin of 3 for order
        // changes inside the bracket (a root search on mode 1 needs 4 roots, not all 15: the
        // refinement was ~8 % of a 200-speed sweep)
        let n_ref = (chosen[s][l].max(chosen[t][l]) + 1 + sa.len().max(sb.len()) + 3).min(n_roots);
        let start = &per_speed[s].pairs[..n_ref.min(per_speed[s].pairs.len())];
        // every evaluated speed with the root taken there (and whether it is degenerate)
        let mut evaluated: Vec<(f64, EigenPair, bool)> = Vec::new();
        let mut lost: Option<(f64, f64)> = None;
        let mut eval = |w: f64| -> Result<f64, rotorlab_core::CoreError> {
            // the tracking cost of match_modes: shape (in the eigenspace) first, frequency after
            let shape =
                |p: &EigenPair| subspace_mac(&sa, &p.vector).max(subspace_mac(&sb, &p.vector));
            let cost = |p: &EigenPair| {
                let df = (p.lambda.im - fa).abs().min((p.lambda.im - fb).abs());
                (1.0 - shape(p)) + 0.05 * (df / fa.abs().max(fb.abs()).max(1e-300)).min(1.0)
            };
            // as in the tracking: when no root continues the line, roots entering lower down
            // may have pushed it out of the n_ref asked for; ask for more before giving up
            let mut n_try = n_ref;
            let (r, k) = loop {
                let r = solve_at(model, &asm, &mut drv, w, n_try, Some(start))
                    .map_err(|e| rotorlab_core::CoreError::invalid("root search", e.to_string()))?;
                let k = (0..r.pairs.len())
                    .min_by(|&a, &b| cost(&r.pairs[a]).total_cmp(&cost(&r.pairs[b])))
                    .ok_or_else(|| rotorlab_core::CoreError::invalid("root search", "no modes"))?;
                if shape(&r.pairs[k]) >= TRACKING_MAC_WARN
                    || n_try >= 4 * n_roots
                    || n_try >= asm.ndof
                {
                    break (r, k);
                }
                n_try = (2 * n_try).max(n_roots).min(asm.ndof);
            };
            let best = r.pairs[k].clone();
            let m = shape(&best);
            if m < TRACKING_MAC_WARN {
                // no root at this speed continues the line: the search would follow another one
                lost = Some((w, m));
                return Err(rotorlab_core::CoreError::invalid(
                    "root search",
                    "the tracked line was lost",
                ));
            }
            let f = g(&best, w);
            evaluated.push((w, best, degenerate(&r.pairs, k)));
            Ok(f)
        };
        let (a, b) = (speeds[s], speeds[t]);
        let result = brent(&mut eval, a, b, f0, f1, 1e-9 * b.max(1.0), 60);
        if let Some((w, mac)) = lost {
            return Ok(Crossing::Lost { speed: w, mac });
        }
        let root = result.map_err(|e| LateralError::analysis("root search over speed", e))?;
        let (pair, degenerate) = match evaluated.iter().rev().find(|e| e.0 == root.x) {
            Some((_, p, d)) => (p.clone(), *d),
            None => {
                let k = if root.x == a { s } else { t };
                (
                    per_speed[k].pairs[chosen[k][l]].clone(),
                    degenerate(&per_speed[k].pairs, chosen[k][l]),
                )
            }
        };
        Ok(Crossing::Found {
            speed: root.x,
            residual: root.fx,
            pair,
            converged: root.converged,
            degenerate,
        })
    };
    let refine = |&(order, l, s, f0, f1): &(f64, usize, usize, f64, f64)| -> Result<Result<CriticalSpeed, Warning>, LateralError> {
        let c = crossing(l, s, s + 1, f0, f1, &|p: &EigenPair, w: f64| p.lambda.im - order * w)?;
        let head = format!(
            "mode {}, order {order}: no critical speed reported between {:.1} and {:.1} rpm",
            l + 1,
            rpm(s),
            rpm(s + 1)
        );
        let (w, residual, pair, converged, degen) = match c {
            Crossing::Lost { speed, mac } => {
                return Ok(Err(lost_line("critical_speed_rejected", &head, speed, mac)));
            }
            Crossing::Found {
                speed,
                residual,
                pair,
                converged,
                degenerate,
            } => (speed, residual, pair, converged, degenerate),
        };
        // a real crossing: ω_d = order·Ω at the converged speed
        if converged && residual.abs() > CRITICAL_RESIDUAL_REL * order * w {
            return Ok(Err(Warning::new(
                "critical_speed_rejected",
                format!(
                    "{head}: the line's damped frequency jumps across {order}×speed near {:.1} rpm ({:.4} Hz from {:.4} Hz) instead of crossing it; refine the speed grid",
                    rad_s_to_rpm(w),
                    rad_s_to_hz(pair.lambda.im),
                    rad_s_to_hz(order * w)
                ),
            )));
        }
        if let Some(z) = pair.damping_ratio()
            && z >= CRITICAL_MAX_DAMPING_RATIO
        {
            return Ok(Err(Warning::new(
                "critical_speed_overdamped",
                format!(
                    "mode {}, order {order}: the crossing at {:.1} rpm ({:.4} Hz) is of a root with damping ratio {z:.3} ≥ 1/√2, which has no resonance peak; not reported as a critical speed",
                    l + 1,
                    rad_s_to_rpm(w),
                    rad_s_to_hz(pair.lambda.im)
                ),
            )));
        }
        Ok(Ok(CriticalSpeed {
            speed_rpm: rad_s_to_rpm(w),
            speed_rad_s: w,
            frequency_hz: rad_s_to_hz(pair.lambda.im),
            order,
            mode: l + 1,
            // a degenerate pair has no defined whirl (any combination of its members is a mode)
            whirl: if degen {
                None
            } else {
                vector_whirl(model, &pair.vector)
            },
            log_dec: pair.log_dec(),
            damping_ratio: pair.damping_ratio(),
            converged,
        }))
    };
    let refined: Vec<Result<Result<CriticalSpeed, Warning>, LateralError>> = if opts.parallel {
        brackets.par_iter().map(refine).collect()
    } else {
        brackets.iter().map(refine).collect()
    };
    let mut critical = Vec::with_capacity(refined.len());
    for c in refined {
        let c = match c? {
            Ok(c) => c,
            Err(w) => {
                warnings.push(w);
                continue;
            }
        };
        if !c.converged {
            warnings.push(Warning::new(
                "critical_speed_unconverged",
                format!(
                    "critical speed of mode {} (order {}) near {:.1} rpm did not converge",
                    c.mode, c.order, c.speed_rpm
                ),
            ));
        }
        critical.push(c);
    }
    critical.sort_by(|a, b| a.speed_rad_s.total_cmp(&b.speed_rad_s));
    // --- instability thresholds: brackets where Re λ of a line changes sign (with a dead band
    // at rounding level, so that an undamped model has none), refined by root-finding on Re λ
    let sign = |p: &EigenPair| {
        if p.lambda.re.abs() <= 1e-9 * p.lambda.norm() {
            0
        } else if p.lambda.re > 0.0 {
            1
        } else {
            -1
        }
    };
    // (points inside the dead band are skipped: the bracket spans them)
    let mut tbrackets = Vec::new();
    for l in 0..lines.len() {
        let root = |s: usize| &per_speed[s].pairs[chosen[s][l]];
        let mut prev: Option<usize> = None;
        for s in 0..speeds.len() {
            if sign(root(s)) == 0 {
                continue;
            }
            if let Some(p) = prev
                && sign(root(p)) * sign(root(s)) < 0
            {
                if let Some(m) = jump(l, p, s) {
                    warnings.push(Warning::new(
                        "threshold_rejected",
                        format!(
                            "mode {}: no instability threshold reported between {:.1} and {:.1} rpm: the tracked line's log decrement changes sign there only by jumping to another root ({:.2} Hz → {:.2} Hz, MAC {m:.2}); refine the speed grid",
                            l + 1,
                            rpm(p),
                            rpm(s),
                            hz(l, p),
                            hz(l, s)
                        ),
                    ));
                } else {
                    tbrackets.push((l, p, s, root(p).lambda.re, root(s).lambda.re));
                }
            }
            prev = Some(s);
        }
    }
    let refine_threshold = |&(l, s, t, f0, f1): &(usize, usize, usize, f64, f64)| -> Result<Result<Threshold, Warning>, LateralError> {
        let head = format!(
            "mode {}: no instability threshold reported between {:.1} and {:.1} rpm",
            l + 1,
            rpm(s),
            rpm(t)
        );
        let (w, residual, pair, converged) =
            match crossing(l, s, t, f0, f1, &|p: &EigenPair, _| p.lambda.re)? {
                Crossing::Lost { speed, mac } => {
                    return Ok(Err(lost_line("threshold_rejected", &head, speed, mac)));
                }
                Crossing::Found {
                    speed,
                    residual,
                    pair,
                    converged,
                    ..
                } => (speed, residual, pair, converged),
            };
        if converged && residual.abs() > CRITICAL_RESIDUAL_REL * pair.lambda.norm() {
            return Ok(Err(Warning::new(
                "threshold_rejected",
                format!(
                    "{head}: Re λ of the line jumps across 0 near {:.1} rpm (to {residual:.4e} 1/s) instead of crossing it; refine the speed grid",
                    rad_s_to_rpm(w)
                ),
            )));
        }
        let (shape, whirl) = super::modal::node_shapes(model, &pair.vector);
        Ok(Ok(Threshold {
            mode: l + 1,
            speed_rpm: rad_s_to_rpm(w),
            speed_rad_s: w,
            frequency_hz: rad_s_to_hz(pair.lambda.im),
            whirl,
            kind: if f1 > 0.0 {
                ThresholdKind::Onset
            } else {
                ThresholdKind::Recovery
            },
            converged,
            shape,
        }))
    };
    let trefined: Vec<Result<Result<Threshold, Warning>, LateralError>> = if opts.parallel {
        tbrackets.par_iter().map(refine_threshold).collect()
    } else {
        tbrackets.iter().map(refine_threshold).collect()
    };
    let mut thresholds = Vec::with_capacity(trefined.len());
    for t in trefined {
        let t = match t? {
            Ok(t) => t,
            Err(w) => {
                warnings.push(w);
                continue;
            }
        };
        if !t.converged {
            warnings.push(Warning::new(
                "threshold_unconverged",
                format!(
                    "instability threshold of mode {} near {:.1} rpm did not converge",
                    t.mode, t.speed_rpm
                ),
            ));
        }
        thresholds.push(t);
    }
    thresholds.sort_by(|a, b| a.speed_rad_s.total_cmp(&b.speed_rad_s));
    Ok(CampbellResult {
        model: model.name.clone(),
        speeds_rad_s: speeds.to_vec(),
        speeds_rpm: speeds.iter().map(|w| rad_s_to_rpm(*w)).collect(),
        modes: lines,
        orders: opts.orders.clone(),
        critical_speeds: critical,
        thresholds,
        method,
        frequency_dependent_supports: asm.frequency_dependent(),
        whirl_iteration,
        warnings,
    })
}

/// The warning of a crossing search that lost its tracked line at `speed` (rad/s): no root
/// there continues it (best MAC `mac`); `head` names the mode and the bracket.
fn lost_line(code: &str, head: &str, speed: f64, mac: f64) -> Warning {
    Warning::new(
        code,
        format!(
            "{head}: no root at {:.1} rpm continues the tracked line (MAC {mac:.2}); refine the speed grid",
            rad_s_to_rpm(speed)
        ),
    )
}

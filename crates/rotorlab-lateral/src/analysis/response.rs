//! Forced harmonic response: unbalance response over a speed sweep (with probes, orbits and
//! amplitude/phase in stated conventions) and frequency response functions at a fixed speed.
//!
//! Each speed or frequency is one complex sparse solve of the dynamic stiffness
//! `Z = K + ΩK_c − ω²M + iω(C + ΩG)` on the model's banded pattern (symbolic factorisation done
//! once, numeric factorisation per point, speeds in parallel chunks). Responses are complex
//! 0-peak amplitudes with `x(t) = Re(X e^{iωt})` (docs/conventions.md).

use super::whirl::{Orbit, Whirl};
use crate::assembly::Assembly;
use crate::error::LateralError;
use crate::model::RotorModel;
use faer::c64;
use rayon::prelude::*;
use rotorlab_core::Warning;
use rotorlab_core::banded::BorderedSolver;
use rotorlab_core::sparse::LuSolver;
use rotorlab_core::units::rad_s_to_rpm;
use serde::Serialize;

/// A mass unbalance `m·e` (kg·m) at a shaft node, at `angle` (rad) from the reference mark
/// (the +x axis at t = 0) in the direction of rotation. Its force is `m e Ω²` rotating forward:
/// `F_x = meΩ² cos(Ωt + angle)`, `F_y = meΩ² sin(Ωt + angle)`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Unbalance {
    /// shaft node
    pub node: usize,
    /// m·e, kg·m
    pub magnitude: f64,
    /// angle from the reference mark in the direction of rotation, rad
    pub angle: f64,
}

/// A moment (couple) unbalance at a shaft node, e.g. a disk skewed by τ on the shaft:
/// `magnitude = (I_t − I_p)·τ` (kg·m²); the rotating moment is `magnitude·Ω²`, acting on β as
/// `cos(Ωt + angle)` and on the y–z plane rotation (−α) as `sin(Ωt + angle)`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MomentUnbalance {
    /// shaft node
    pub node: usize,
    /// moment per unit Ω², kg·m²
    pub magnitude: f64,
    /// angle of the tilt from the reference mark in the direction of rotation, rad
    pub angle: f64,
}

impl MomentUnbalance {
    /// The moment unbalance of a disk with polar and transverse inertia `ip`, `it` (kg·m²)
    /// mounted with a skew (tilt) of `tau` rad.
    pub fn skewed_disk(node: usize, ip: f64, it: f64, tau: f64, angle: f64) -> Self {
        MomentUnbalance {
            node,
            magnitude: (it - ip) * tau,
            angle,
        }
    }
}

/// A displacement probe: node and direction (rad from +x towards +y). It reads
/// `d = x cos θ + y sin θ`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Probe {
    /// label (for tables and plots)
    pub label: String,
    /// node
    pub node: usize,
    /// direction, rad from +x towards +y
    pub angle: f64,
}

/// How an amplitude is stated.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Default)]
pub enum Amplitude {
    /// zero to peak
    #[serde(rename = "0-pk")]
    ZeroPeak,
    /// peak to peak (twice 0-pk): the usual convention for shaft displacement
    #[default]
    #[serde(rename = "pk-pk")]
    PeakPeak,
    /// root mean square (0-pk/√2)
    #[serde(rename = "rms")]
    Rms,
}

impl Amplitude {
    /// Factor from 0-pk to this convention.
    pub fn factor(self) -> f64 {
        match self {
            Amplitude::ZeroPeak => 1.0,
            Amplitude::PeakPeak => 2.0,
            Amplitude::Rms => std::f64::consts::FRAC_1_SQRT_2,
        }
    }

    /// Label ("0-pk", "pk-pk", "rms").
    pub fn as_str(self) -> &'static str {
        match self {
            Amplitude::ZeroPeak => "0-pk",
            Amplitude::PeakPeak => "pk-pk",
            Amplitude::Rms => "rms",
        }
    }
}

/// Phase lag in degrees (0–360) of a complex amplitude: the signal `Re(D e^{iΩt})` peaks
/// `lag/Ω` after t = 0 (the reference mark at +x), i.e. lag = −arg D, measured against rotation
/// as instruments do.
pub fn phase_lag_deg(d: c64) -> f64 {
    if d.norm() == 0.0 {
        return 0.0;
    }
    let lag = (-d.arg()).to_degrees();
    let l = lag.rem_euclid(360.0);
    // 360 after rounding, and −0.0, are 0
    if l >= 360.0 || l == 0.0 { 0.0 } else { l }
}

/// Options of an unbalance response.
#[derive(Debug, Clone, Default)]
pub struct UnbalanceOptions {
    /// mass unbalances
    pub unbalances: Vec<Unbalance>,
    /// moment unbalances
    pub moments: Vec<MomentUnbalance>,
    /// probes (amplitude and phase tables)
    pub probes: Vec<Probe>,
    /// nodes whose x/y response is reported (default: the probed nodes, or every node)
    pub nodes: Option<Vec<usize>>,
    /// amplitude convention of the probe tables
    pub amplitude: Amplitude,
    /// solve speeds in parallel
    pub parallel: bool,
    /// leave out the check of the rotor's stability at the sweep speeds (the warning
    /// `unstable_at_speed`, [`super::unstable`]; one modal solution per checked speed): for
    /// callers that assess stability themselves (API 617) or call at single speeds many times
    /// (peak refinement, influence coefficients)
    pub skip_stability_check: bool,
}

/// Response of one node over the speeds.
#[derive(Debug, Clone, Serialize)]
pub struct NodeResponse {
    /// node
    pub node: usize,
    /// axial position, m (shaft nodes)
    pub z_m: Option<f64>,
    /// complex 0-peak x displacement per speed, `[re, im]`, m
    pub x: Vec<[f64; 2]>,
    /// complex 0-peak y displacement per speed, `[re, im]`, m
    pub y: Vec<[f64; 2]>,
    /// orbit semi-major axis per speed, m (0-pk)
    pub major_m: Vec<f64>,
    /// orbit semi-minor axis per speed, m (0-pk)
    pub minor_m: Vec<f64>,
    /// inclination of the major axis from +x towards +y per speed, deg
    pub inclination_deg: Vec<f64>,
    /// precession per speed (`null` for a straight-line or zero orbit)
    pub whirl: Vec<Option<Whirl>>,
    /// complex 0-peak slope dx/dz (= β) per speed, `[re, im]`, rad (`null` at support nodes)
    pub slope_x: Option<Vec<[f64; 2]>>,
    /// complex 0-peak slope dy/dz (= −α) per speed, `[re, im]`, rad (`null` at support nodes)
    pub slope_y: Option<Vec<[f64; 2]>>,
}

/// The largest reading of a probe over the sweep.
#[derive(Debug, Clone, Serialize)]
pub struct Peak {
    /// speed, rpm
    pub speed_rpm: f64,
    /// amplitude in the probe table's convention, m
    pub amplitude_m: f64,
}

/// Readings of one probe over the speeds.
#[derive(Debug, Clone, Serialize)]
pub struct ProbeResponse {
    /// label
    pub label: String,
    /// node
    pub node: usize,
    /// direction, deg from +x towards +y
    pub angle_deg: f64,
    /// amplitude per speed, m, in `amplitude_convention`
    pub amplitude_m: Vec<f64>,
    /// amplitude convention
    pub amplitude_convention: Amplitude,
    /// phase lag per speed, deg (0–360, against rotation, from the reference mark at t = 0)
    pub phase_lag_deg: Vec<f64>,
    /// largest amplitude
    pub peak: Option<Peak>,
}

/// Result of an unbalance response.
#[derive(Debug, Clone, Serialize)]
pub struct UnbalanceResult {
    /// model name
    pub model: String,
    /// speeds, rad/s
    pub speeds_rad_s: Vec<f64>,
    /// speeds, rpm
    pub speeds_rpm: Vec<f64>,
    /// the unbalances applied
    pub unbalances: Vec<Unbalance>,
    /// the moment unbalances applied
    pub moments: Vec<MomentUnbalance>,
    /// node responses
    pub nodes: Vec<NodeResponse>,
    /// probe readings
    pub probes: Vec<ProbeResponse>,
    /// warnings
    pub warnings: Vec<Warning>,
}

/// Complex solver of the dynamic stiffness: band + border (supports) when the shaft block is
/// banded, a general sparse LU otherwise (e.g. with modal damping, whose shaft block is dense).
#[derive(Debug, Clone)]
pub enum ComplexSolver {
    /// banded shaft block with bordered support DOFs
    Banded(Box<BorderedSolver>),
    /// general sparse LU
    Sparse(Box<LuSolver<c64>>),
}

impl ComplexSolver {
    /// Choose the solver for an assembly.
    pub fn new(asm: &Assembly) -> Result<Self, LateralError> {
        match BorderedSolver::new(&asm.pattern, asm.n_shaft_dofs) {
            Some(b) => Ok(ComplexSolver::Banded(Box::new(b))),
            None => Ok(ComplexSolver::Sparse(Box::new(
                LuSolver::new(asm.pattern.clone())
                    .map_err(|e| LateralError::analysis("response solver", e))?,
            ))),
        }
    }

    /// Factorise.
    pub fn factor(&mut self, values: &[c64]) -> Result<(), rotorlab_core::CoreError> {
        match self {
            ComplexSolver::Banded(b) => b.factor(values),
            ComplexSolver::Sparse(s) => s.factor(values),
        }
    }

    /// Solve in place.
    pub fn solve(&mut self, rhs: &mut [c64]) {
        match self {
            ComplexSolver::Banded(b) => b.solve(rhs),
            ComplexSolver::Sparse(s) => s.solve(rhs),
        }
    }

    /// Factorise and estimate the reciprocal condition number of the matrix; a matrix whose
    /// estimate is at most [`SINGULAR_RCOND`] is an error ([`CoreError::Singular`]), not a
    /// factorisation whose round-off pivots give finite but meaningless solutions (a
    /// free–free rotor at 0 Hz gave |H| = 3.8e6 m/N).
    ///
    /// The estimate: the matrix is equilibrated symmetrically, `Â = S A S` with
    /// `s_i = 1/√(max_j |A_ij|)` (the DOFs mix N/m and N·m/rad), one solve with a fixed
    /// pseudo-random complex vector `b̂` gives `‖Â⁻¹ b̂‖/‖b̂‖ ≈ ‖Â⁻¹‖`, and
    /// `rcond = 1 / (max|Â_ij| · ‖Â⁻¹ b̂‖/‖b̂‖)` (docs/numerics.md). Returns the estimate.
    ///
    /// [`CoreError::Singular`]: rotorlab_core::CoreError::Singular
    pub fn factor_checked<'h>(
        &mut self,
        pattern: &rotorlab_core::sparse::Pattern,
        values: &[c64],
        hint: &'h str,
    ) -> Result<Conditioning<'h>, rotorlab_core::CoreError> {
        let singular = |rcond: f64| rotorlab_core::CoreError::Singular {
            what: "dynamic stiffness".into(),
            hint: format!("{hint} (reciprocal condition estimate {rcond:.1e})"),
        };
        let n = pattern.n();
        // squared moduli throughout (no hypot on the hot path of a sweep)
        // (explicit column loops: the flattening `entries()` iterator cost as much as the
        // banded factorisation here)
        let sym = pattern.symbolic();
        let (col_ptr, row_idx) = (sym.col_ptr(), sym.row_idx());
        // (plain comparisons, not f64::max: its NaN handling doubled the cost of these loops;
        // a NaN or infinite entry cannot hide, since it reaches the factorisation or the
        // solution, and both are checked)
        let mut row = vec![0.0f64; n];
        for j in 0..n {
            for k in col_ptr[j]..col_ptr[j + 1] {
                let r = row_idx[k];
                let v = values[k].norm_sqr();
                if v > row[r] {
                    row[r] = v;
                }
            }
        }
        if row.iter().any(|&v| !(v.is_finite() && v > 0.0)) {
            return Err(singular(0.0));
        }
        self.factor(values).map_err(|_| singular(0.0))?;
        // max_j |A_ij| per row (r_i), s_i⁻¹ = √r_i, and max |Â_ij|² = max |A_ij|²/(r_i r_j);
        // one maximum per column, so the comparisons of different columns overlap
        let inv_r: Vec<f64> = row.iter().map(|v| 1.0 / v.sqrt()).collect();
        let mut a_max2 = 0.0f64;
        for j in 0..n {
            let mut m = 0.0f64;
            for k in col_ptr[j]..col_ptr[j + 1] {
                let t = values[k].norm_sqr() * inv_r[row_idx[k]];
                if t > m {
                    m = t;
                }
            }
            let m = m * inv_r[j];
            if m > a_max2 {
                a_max2 = m;
            }
        }
        let sqrt_r: Vec<f64> = row.iter().map(|v| v.sqrt().sqrt()).collect();
        Ok(Conditioning {
            sqrt_r,
            a_max: a_max2.sqrt(),
            hint,
        })
    }
}

/// The equilibration of a factorised dynamic stiffness (`Â = S A S`, `s_i = 1/√(max_j
/// |A_ij|)`), for the condition check of its solutions: a solve `A x = b` gives
/// `‖Â⁻¹‖ ≥ ‖S⁻¹x‖/‖S b‖`, so `rcond ≈ 1/(max|Â_ij| · ‖S⁻¹x‖/‖S b‖)`. The right-hand side is
/// the system's own forcing (no extra solve on the hot path of a sweep); a singular matrix
/// amplifies any forcing with a component along its null space by ~1/ε.
#[derive(Debug, Clone)]
pub struct Conditioning<'h> {
    sqrt_r: Vec<f64>,
    a_max: f64,
    hint: &'h str,
}

impl Conditioning<'_> {
    /// `‖S b‖` of a right-hand side, taken before the solve overwrites it.
    pub fn rhs_norm(&self, b: &[c64]) -> f64 {
        b.iter()
            .zip(&self.sqrt_r)
            .map(|(z, s)| z.norm_sqr() / (s * s))
            .sum::<f64>()
            .sqrt()
    }

    /// The reciprocal condition estimate from the solution `x` of a right-hand side of
    /// [`Conditioning::rhs_norm`] `b_norm`; at most [`SINGULAR_RCOND`] (or a non-finite
    /// solution) is an error. A zero right-hand side is not checked.
    pub fn check(&self, b_norm: f64, x: &[c64]) -> Result<f64, rotorlab_core::CoreError> {
        if b_norm == 0.0 {
            return Ok(f64::INFINITY);
        }
        let y = x
            .iter()
            .zip(&self.sqrt_r)
            .map(|(z, s)| z.norm_sqr() * s * s)
            .sum::<f64>()
            .sqrt();
        let growth = self.a_max * y / b_norm;
        let rcond = if growth.is_finite() && growth > 0.0 {
            1.0 / growth
        } else if growth == 0.0 {
            f64::INFINITY
        } else {
            0.0
        };
        if rcond <= SINGULAR_RCOND {
            return Err(rotorlab_core::CoreError::Singular {
                what: "dynamic stiffness".into(),
                hint: format!("{} (reciprocal condition estimate {rcond:.1e})", self.hint),
            });
        }
        Ok(rcond)
    }
}

/// A dynamic stiffness whose reciprocal condition estimate
/// ([`ComplexSolver::factor_checked`]) is at most this is singular: its solution is round-off.
/// Exactly singular matrices give estimates of 1e-16 to 1e-14 after equilibration; a response
/// amplified 1e12-fold over the static one (damping ratio 5e-13 at resonance) is still solved.
pub const SINGULAR_RCOND: f64 = 1e-12;

/// Unbalance force vector at speed `w` (rad/s).
fn unbalance_force(model: &RotorModel, n: usize, opts: &UnbalanceOptions, w: f64) -> Vec<c64> {
    let mut f = vec![c64::new(0.0, 0.0); n];
    let i = c64::new(0.0, 1.0);
    for u in &opts.unbalances {
        let a = c64::from_polar(u.magnitude * w * w, u.angle);
        let d = model.dof(u.node);
        f[d] += a;
        f[d + 1] += -i * a;
    }
    for u in &opts.moments {
        let a = c64::from_polar(u.magnitude * w * w, u.angle);
        let d = model.dof(u.node);
        // β (d + 3) carries cos, the y–z plane rotation −α carries sin ⇒ F_α = +i·a
        f[d + 3] += a;
        f[d + 2] += i * a;
    }
    f
}

fn check_node(
    model: &RotorModel,
    node: usize,
    what: &str,
    shaft_only: bool,
) -> Result<(), LateralError> {
    let limit = if shaft_only {
        model.n_shaft_nodes()
    } else {
        model.n_nodes()
    };
    if node >= limit {
        return Err(LateralError::invalid(
            what,
            format!(
                "node {node} does not exist; the model has {} nodes 0 to {}",
                if shaft_only { "shaft" } else { "" },
                limit - 1
            )
            .replace("  ", " "),
        ));
    }
    Ok(())
}

/// Check a speed list: finite, ≥ 0, strictly increasing, not empty.
pub fn check_speeds(speeds: &[f64]) -> Result<(), LateralError> {
    if speeds.is_empty() {
        return Err(LateralError::invalid("speeds", "no speeds given"));
    }
    if let Some(s) = speeds.iter().find(|s| !(s.is_finite() && **s >= 0.0)) {
        return Err(LateralError::invalid(
            "speeds",
            format!("speed {s} rad/s is not a finite speed >= 0"),
        ));
    }
    for w in speeds.windows(2) {
        if w[1] <= w[0] {
            return Err(LateralError::invalid(
                "speeds",
                format!(
                    "speeds must be strictly increasing, but {:.3} rpm follows {:.3} rpm",
                    rad_s_to_rpm(w[1]),
                    rad_s_to_rpm(w[0])
                ),
            ));
        }
    }
    Ok(())
}

/// The full DOF solution at speed `w` (rad/s) for the unbalances of `opts`.
fn solve_one(
    model: &RotorModel,
    asm: &Assembly,
    lu: &mut ComplexSolver,
    z: &mut Vec<c64>,
    opts: &UnbalanceOptions,
    w: f64,
) -> Result<(Vec<c64>, Vec<Warning>), LateralError> {
    let f = unbalance_force(model, asm.ndof, opts, w);
    let warnings = asm.dynamic_stiffness_into(model, w, w, z)?;
    let mut x = f;
    if x.iter().any(|v| v.norm() > 0.0) {
        let what = || format!("unbalance response at {:.1} rpm", rad_s_to_rpm(w));
        let hint = "the speed coincides with an undamped natural frequency";
        let cond = lu
            .factor_checked(&asm.pattern, z, hint)
            .map_err(|e| LateralError::analysis(what(), e))?;
        let b_norm = cond.rhs_norm(&x);
        lu.solve(&mut x);
        cond.check(b_norm, &x)
            .map_err(|e| LateralError::analysis(what(), e))?;
        if x.iter().any(|v| !(v.re.is_finite() && v.im.is_finite())) {
            return Err(LateralError::analysis(
                what(),
                rotorlab_core::CoreError::Singular {
                    what: "dynamic stiffness".into(),
                    hint: hint.into(),
                },
            ));
        }
    }
    Ok((x, warnings))
}

fn check_unbalances(model: &RotorModel, opts: &UnbalanceOptions) -> Result<(), LateralError> {
    if opts.unbalances.is_empty() && opts.moments.is_empty() {
        return Err(LateralError::invalid("unbalance", "no unbalance given"));
    }
    check_unbalance_list(model, &opts.unbalances)?;
    for (k, u) in opts.moments.iter().enumerate() {
        check_node(model, u.node, &format!("moment unbalance[{k}]"), true)?;
        if !(u.magnitude.is_finite() && u.angle.is_finite()) {
            return Err(LateralError::invalid(
                format!("moment unbalance[{k}]"),
                "magnitude and angle must be finite",
            ));
        }
    }
    Ok(())
}

/// Each mass unbalance at a shaft node, with a finite magnitude ≥ 0 and a finite angle (the
/// frequency-domain and the time-domain responses share this check).
pub(crate) fn check_unbalance_list(
    model: &RotorModel,
    unbalances: &[Unbalance],
) -> Result<(), LateralError> {
    for (k, u) in unbalances.iter().enumerate() {
        check_node(model, u.node, &format!("unbalance[{k}]"), true)?;
        if !(u.magnitude.is_finite() && u.magnitude >= 0.0 && u.angle.is_finite()) {
            return Err(LateralError::invalid(
                format!("unbalance[{k}]"),
                format!(
                    "magnitude {} kg*m and angle {} rad must be finite (magnitude >= 0)",
                    u.magnitude, u.angle
                ),
            ));
        }
    }
    Ok(())
}

/// Deflected shape and shaft internal forces (shear, bending moment) of the unbalance
/// response at one speed (rad/s).
pub fn unbalance_shape(
    model: &RotorModel,
    speed: f64,
    opts: &UnbalanceOptions,
) -> Result<(super::shape::DeflectedShape, Vec<Warning>), LateralError> {
    check_speeds(&[speed])?;
    check_unbalances(model, opts)?;
    let asm = Assembly::new(model)?;
    let mut lu = ComplexSolver::new(&asm)?;
    let mut z = Vec::new();
    let (x, warnings) = solve_one(model, &asm, &mut lu, &mut z, opts, speed)?;
    Ok((
        super::shape::deflected_shape(model, speed, speed, &x),
        warnings,
    ))
}

/// Unbalance response of `model` over `speeds` (rad/s, increasing).
pub fn unbalance_response(
    model: &RotorModel,
    speeds: &[f64],
    opts: &UnbalanceOptions,
) -> Result<UnbalanceResult, LateralError> {
    check_speeds(speeds)?;
    check_unbalances(model, opts)?;
    for p in &opts.probes {
        check_node(model, p.node, &format!("probe '{}'", p.label), false)?;
        if !p.angle.is_finite() {
            return Err(LateralError::invalid(
                format!("probe '{}'", p.label),
                "the probe angle is not a number",
            ));
        }
    }
    let nodes: Vec<usize> = match &opts.nodes {
        Some(v) => {
            for &n in v {
                check_node(model, n, "nodes", false)?;
            }
            v.clone()
        }
        None if !opts.probes.is_empty() => {
            let mut v: Vec<usize> = opts.probes.iter().map(|p| p.node).collect();
            v.sort_unstable();
            v.dedup();
            v
        }
        None => (0..model.n_nodes()).collect(),
    };
    let asm = Assembly::new(model)?;
    let solver = ComplexSolver::new(&asm)?;
    let threads = if opts.parallel {
        rayon::current_num_threads().max(1)
    } else {
        1
    };
    let chunk = speeds.len().div_ceil(threads);
    // per speed: (x, y) of the reported nodes, and warnings
    // per speed: (x, y, dx/dz, dy/dz) of the reported nodes, and warnings
    type Row = (Vec<[c64; 4]>, Vec<Warning>);
    let run = |part: &[f64]| -> Result<Vec<Row>, LateralError> {
        let mut lu = solver.clone();
        let mut out = Vec::with_capacity(part.len());
        let mut z = Vec::with_capacity(asm.pattern.nnz());
        for &w in part {
            let (x, warnings) = solve_one(model, &asm, &mut lu, &mut z, opts, w)?;
            let row = nodes
                .iter()
                .map(|&nd| {
                    let d = model.dof(nd);
                    if model.is_shaft_node(nd) {
                        [x[d], x[d + 1], x[d + 3], -x[d + 2]]
                    } else {
                        [x[d], x[d + 1], c64::new(0.0, 0.0), c64::new(0.0, 0.0)]
                    }
                })
                .collect();
            out.push((row, warnings));
        }
        Ok(out)
    };
    let rows: Vec<Row> = if threads > 1 && speeds.len() > 1 {
        let parts: Vec<Result<Vec<Row>, LateralError>> =
            speeds.par_chunks(chunk).map(run).collect();
        let mut v = Vec::with_capacity(speeds.len());
        for p in parts {
            v.extend(p?);
        }
        v
    } else {
        run(speeds)?
    };
    let mut warnings: Vec<Warning> = Vec::new();
    for (_, ws) in &rows {
        for w in ws {
            if !w.is_repeated_in(&warnings) {
                warnings.push(w.clone());
            }
        }
    }
    // the response of an unstable rotor is a formal solution only
    if !opts.skip_stability_check
        && let Some(w) = super::unstable::check_sweep_stability(model, &asm, speeds)
    {
        warnings.push(w);
    }
    let node_results: Vec<NodeResponse> = nodes
        .iter()
        .enumerate()
        .map(|(j, &nd)| {
            let mut r = NodeResponse {
                node: nd,
                z_m: model.is_shaft_node(nd).then(|| model.nodes_z[nd]),
                x: Vec::with_capacity(speeds.len()),
                y: Vec::with_capacity(speeds.len()),
                major_m: Vec::with_capacity(speeds.len()),
                minor_m: Vec::with_capacity(speeds.len()),
                inclination_deg: Vec::with_capacity(speeds.len()),
                whirl: Vec::with_capacity(speeds.len()),
                slope_x: None,
                slope_y: None,
            };
            let shaft = model.is_shaft_node(nd);
            let mut sx = Vec::new();
            let mut sy = Vec::new();
            for (row, _) in &rows {
                let [x, y, tx, ty] = row[j];
                if shaft {
                    sx.push([tx.re, tx.im]);
                    sy.push([ty.re, ty.im]);
                }
                let o = Orbit::new(x, y);
                r.x.push([x.re, x.im]);
                r.y.push([y.re, y.im]);
                r.major_m.push(o.major);
                r.minor_m.push(o.minor);
                r.inclination_deg.push(o.inclination.to_degrees());
                r.whirl.push(o.whirl());
            }
            if shaft {
                r.slope_x = Some(sx);
                r.slope_y = Some(sy);
            }
            r
        })
        .collect();
    let probes = opts
        .probes
        .iter()
        .map(|p| {
            let j = nodes
                .iter()
                .position(|n| *n == p.node)
                .expect("probed nodes are reported");
            let (c, s) = (p.angle.cos(), p.angle.sin());
            let mut amp = Vec::with_capacity(speeds.len());
            let mut lag = Vec::with_capacity(speeds.len());
            for (row, _) in &rows {
                let [x, y, _, _] = row[j];
                let d = x * c + y * s;
                amp.push(d.norm() * opts.amplitude.factor());
                lag.push(phase_lag_deg(d));
            }
            let peak = amp
                .iter()
                .enumerate()
                .max_by(|a, b| a.1.total_cmp(b.1))
                .map(|(k, a)| Peak {
                    speed_rpm: rad_s_to_rpm(speeds[k]),
                    amplitude_m: *a,
                });
            ProbeResponse {
                label: p.label.clone(),
                node: p.node,
                // degrees as given (30° → rad → deg is 29.999999999999996 in floating point)
                angle_deg: (p.angle.to_degrees() * 1e9).round() / 1e9,
                amplitude_m: amp,
                amplitude_convention: opts.amplitude,
                phase_lag_deg: lag,
                peak,
            }
        })
        .collect();
    Ok(UnbalanceResult {
        model: model.name.clone(),
        speeds_rad_s: speeds.to_vec(),
        speeds_rpm: speeds.iter().map(|w| rad_s_to_rpm(*w)).collect(),
        unbalances: opts.unbalances.clone(),
        moments: opts.moments.clone(),
        nodes: node_results,
        probes,
        warnings,
    })
}

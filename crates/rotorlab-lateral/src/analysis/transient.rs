//! Transient (time-domain) response of the lateral model: the start-up at constant speed and
//! run-ups / coast-downs through critical speeds (docs/transient.md).
//!
//! Equation, in the model's DOF order (docs/conventions.md):
//!
//! ```text
//! M q'' + (C(Ω) + Ω G) q' + (K(Ω) + Ω K_c + Ω' K_st) q = f(t)
//! ```
//!
//! with `K_st = G`: the gyroscopic moment is the rate of change of the spin angular momentum
//! `I_p Ω n` of each rotor slice (n ≈ (β, −α, 1) its axis), `d/dt(Ω G q) = Ω G q' + Ω' G q`, the
//! drive torque acting about the fixed z axis (docs/transient.md discusses the alternatives).
//!
//! Unbalance `m e` at angle φ (from the reference mark, in the direction of rotation; the same
//! [`Unbalance`] as the frequency-domain response) with the rotor angle `θ(t) = ∫Ω dt`
//! (θ(0) = 0):
//!
//! ```text
//! F_x = m e (Ω² cos(θ+φ) + Ω' sin(θ+φ)),   F_y = m e (Ω² sin(θ+φ) − Ω' cos(θ+φ))
//! ```
//!
//! the reaction of the rotating mass (at constant speed exactly the force of
//! [`super::response::unbalance_response`], whose steady state the time response reproduces).
//!
//! Numerics: the Newmark average-acceleration (or HHT-α) integrator of `rotorlab_core::newmark`.
//! At constant speed and full order the effective stiffness is factorised once. With a speed
//! ramp the matrices change every step; the default is a modal reduction onto the lowest
//! undamped modes of `(K_sym(Ω_ref), M)` augmented by the static shapes of the forcing, with
//! the full projected `C(Ω)`, `G`, `K(Ω)`, `K_st` and a dense refactorisation of the small
//! system each step; full order with a sparse refactorisation each step is available.

use super::response::{Unbalance, UnbalanceOptions, phase_lag_deg, unbalance_response};
use crate::assembly::Assembly;
use crate::error::LateralError;
use crate::model::RotorModel;
use faer::c64;
use rotorlab_core::Warning;
use rotorlab_core::eigen::symmetric::undamped_modes;
use rotorlab_core::newmark::{Newmark, Scheme, State};
use rotorlab_core::sparse::{LuSolver, Pattern};
use rotorlab_core::units::{rad_s_to_hz, rad_s_to_rpm};
use serde::Serialize;
use std::f64::consts::PI;

/// Rotor speed against time.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SpeedProfile {
    /// constant speed Ω, rad/s
    Constant {
        /// rad/s
        #[serde(rename = "speed_rad_s")]
        speed: f64,
    },
    /// linear ramp from `from` at t = 0 to `to` at the end of the run (rad/s); a run-up when
    /// `to > from`, a coast-down when `to < from`
    Ramp {
        /// rad/s
        #[serde(rename = "from_rad_s")]
        from: f64,
        /// rad/s
        #[serde(rename = "to_rad_s")]
        to: f64,
    },
}

impl SpeedProfile {
    fn ends(&self) -> (f64, f64) {
        match *self {
            SpeedProfile::Constant { speed } => (speed, speed),
            SpeedProfile::Ramp { from, to } => (from, to),
        }
    }
}

/// How the equation is integrated.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Order {
    /// all DOFs (sparse factorisation; refactorised each step when the speed changes)
    Full,
    /// this many lowest undamped modes plus the static shapes of the forcing
    Modal(usize),
    /// the modes up to 3 max(highest speed, first natural frequency) (at least 4) plus the
    /// static shapes, the modes doubled until the truncation check is within 1%
    ModalAuto,
}

/// A rotor–stator rub at a shaft node: a stator ring concentric with the bearing axis with
/// radial clearance `clearance` (m). When the orbit radius r exceeds it, the contact force on
/// the rotor is `−k_s (r − δ)` radially (N) and the Coulomb friction `μ N` tangentially,
/// against the direction of rotation (the rotor surface slides forward over the stator: its
/// surface speed RΩ is taken to exceed the whirl velocity of the centre, so no contact radius
/// is needed; rolling contact / dry whip is not modelled). No friction at Ω = 0.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Rub {
    /// shaft node
    pub node: usize,
    /// radial clearance δ, m (> 0)
    #[serde(rename = "clearance_m")]
    pub clearance: f64,
    /// contact stiffness k_s, N/m (> 0)
    #[serde(rename = "stiffness_n_m")]
    pub stiffness: f64,
    /// Coulomb friction coefficient μ (≥ 0)
    pub friction: f64,
}

impl Rub {
    /// Force (N, x and y) on the rotor at centre position `c` (m), speed `w`, and its
    /// Jacobian ∂F/∂c (row-major 2×2): `F = −g(r)(I + μ R₉₀) c`, `g = k_s (1 − δ/r)` in contact.
    pub fn force(&self, c: &[f64], w: f64) -> (Vec<f64>, Vec<f64>) {
        let r = c[0].hypot(c[1]);
        if r <= self.clearance {
            return (vec![0.0; 2], vec![0.0; 4]);
        }
        let mu = if w > 0.0 { self.friction } else { 0.0 };
        let ks = self.stiffness;
        let g = ks * (1.0 - self.clearance / r);
        // (I + μR90) = [[1, −μ], [μ, 1]]
        let p = [[1.0, -mu], [mu, 1.0]];
        let f = vec![
            -g * (p[0][0] * c[0] + p[0][1] * c[1]),
            -g * (p[1][0] * c[0] + p[1][1] * c[1]),
        ];
        // ∂(g c)/∂c = g I + k_s δ c cᵀ / r³
        let h = ks * self.clearance / (r * r * r);
        let d = [
            [g + h * c[0] * c[0], h * c[0] * c[1]],
            [h * c[1] * c[0], g + h * c[1] * c[1]],
        ];
        let mut jac = vec![0.0; 4];
        for i in 0..2 {
            for j in 0..2 {
                jac[i * 2 + j] = -(p[i][0] * d[0][j] + p[i][1] * d[1][j]);
            }
        }
        (f, jac)
    }
}

/// Contact statistics of a rub over the run.
#[derive(Debug, Clone, Serialize, Default)]
pub struct RubSummary {
    /// the rub
    pub rub: Option<Rub>,
    /// steps that ended in contact
    pub contact_steps: usize,
    /// share of the steps in contact
    pub contact_fraction: f64,
    /// first time in contact, s
    pub first_contact_s: Option<f64>,
    /// largest normal contact force, N
    pub max_normal_force_n: f64,
    /// largest penetration r − δ, m
    pub max_penetration_m: f64,
    /// most Newton iterations in a step
    pub newton_max_iterations: usize,
    /// steps whose Newton iterations did not converge
    pub newton_unconverged_steps: usize,
}

/// Options of a transient run.
#[derive(Debug, Clone)]
pub struct TransientOptions {
    /// speed profile
    pub profile: SpeedProfile,
    /// duration, s (> 0)
    pub duration: f64,
    /// time step, s (default: 40 steps per period of the highest frequency that matters)
    pub time_step: Option<f64>,
    /// mass unbalances
    pub unbalances: Vec<Unbalance>,
    /// static weight as a constant force (standard gravity, −y); the run then starts from the
    /// static deflection at the initial speed
    pub gravity: bool,
    /// initial displacement (full DOF vector, m / rad), e.g. for free vibration; added to the
    /// static deflection when `gravity` is on
    pub initial_displacement: Option<Vec<f64>>,
    /// nodes whose x/y response is reported (default: the unbalance nodes, or node 0)
    pub nodes: Vec<usize>,
    /// full or modal (default: full at constant speed, modal for a ramp)
    pub order: Option<Order>,
    /// integration scheme
    pub scheme: Scheme,
    /// a rotor–stator rub (nonlinear; Newton iterations within each step)
    pub rub: Option<Rub>,
    /// refuse runs of more steps than this
    pub max_steps: usize,
    /// at most about this many stored samples of the time traces (every k-th step; the
    /// summary and the envelope use every step)
    pub max_samples: usize,
}

impl Default for TransientOptions {
    fn default() -> Self {
        TransientOptions {
            profile: SpeedProfile::Constant { speed: 0.0 },
            duration: 1.0,
            time_step: None,
            unbalances: Vec::new(),
            gravity: false,
            initial_displacement: None,
            nodes: Vec::new(),
            order: None,
            scheme: Scheme::average_acceleration(),
            rub: None,
            max_steps: 5_000_000,
            max_samples: 20_000,
        }
    }
}

/// Largest values of one node's response over the run (every step).
#[derive(Debug, Clone, Serialize, Default)]
pub struct NodeSummary {
    /// largest orbit radius √(x² + y²), m (0-pk)
    pub max_radius_m: f64,
    /// time of `max_radius_m`, s
    pub max_radius_time_s: f64,
    /// speed at `max_radius_m`, rpm
    pub max_radius_speed_rpm: f64,
    /// largest |x|, m
    pub max_abs_x_m: f64,
    /// largest |y|, m
    pub max_abs_y_m: f64,
    /// 1X amplitude of x over the last whole revolution, m (0-pk)
    pub final_x_1x_m: Option<f64>,
    /// phase lag of that x component, deg (docs/conventions.md)
    pub final_x_phase_lag_deg: Option<f64>,
    /// 1X amplitude of y over the last whole revolution, m (0-pk)
    pub final_y_1x_m: Option<f64>,
    /// phase lag of that y component, deg
    pub final_y_phase_lag_deg: Option<f64>,
    /// peak-to-peak of x over the last whole revolution, m
    pub final_x_pkpk_m: Option<f64>,
    /// peak-to-peak of y over the last whole revolution, m
    pub final_y_pkpk_m: Option<f64>,
}

/// The per-revolution 1X (synchronous) component of one node's response.
#[derive(Debug, Clone, Serialize, Default)]
pub struct Envelope {
    /// speed at the middle of each revolution, rpm
    pub speed_rpm: Vec<f64>,
    /// time at the middle of each revolution, s
    pub time_s: Vec<f64>,
    /// 1X amplitude of x, m (0-pk)
    pub x_1x_m: Vec<f64>,
    /// 1X amplitude of y, m (0-pk)
    pub y_1x_m: Vec<f64>,
    /// phase lag of x's 1X component, deg (0–360)
    pub x_phase_lag_deg: Vec<f64>,
    /// phase lag of y's 1X component, deg
    pub y_phase_lag_deg: Vec<f64>,
    /// steady-state (frequency-domain) unbalance response amplitude of x at the same speed,
    /// m (0-pk); `null` without unbalance
    pub steady_x_m: Option<Vec<f64>>,
    /// steady-state amplitude of y, m (0-pk)
    pub steady_y_m: Option<Vec<f64>>,
}

/// Time response of one node.
#[derive(Debug, Clone, Serialize)]
pub struct TransientNode {
    /// node
    pub node: usize,
    /// x displacement at `time_s`, m
    pub x_m: Vec<f64>,
    /// y displacement at `time_s`, m
    pub y_m: Vec<f64>,
    /// largest values
    pub summary: NodeSummary,
    /// per-revolution 1X envelope against speed
    pub envelope: Envelope,
}

/// Result of a transient run.
#[derive(Debug, Clone, Serialize)]
pub struct TransientResult {
    /// model name
    pub model: String,
    /// speed profile
    pub profile: SpeedProfile,
    /// scheme (`newmark` average acceleration, or `hht`)
    pub method: String,
    /// HHT α (0 for average acceleration)
    pub hht_alpha: f64,
    /// time step, s
    pub time_step_s: f64,
    /// number of steps
    pub steps: usize,
    /// every how many steps a sample is stored in `time_s`
    pub output_stride: usize,
    /// `full` or `modal`
    pub order: String,
    /// retained undamped modes (modal order)
    pub modes: Option<usize>,
    /// basis vectors (modes + static shapes of the forcing) (modal order)
    pub basis_vectors: Option<usize>,
    /// highest retained (modal) or resolved (full) undamped natural frequency, Hz
    pub highest_mode_hz: f64,
    /// largest difference of the reduced model's steady unbalance response from the full
    /// model's over the envelope speeds, relative to the largest full amplitude (modal order
    /// with unbalance)
    pub modal_truncation_error: Option<f64>,
    /// run started from the static deflection under gravity
    pub gravity: bool,
    /// contact statistics of the rub (`null` without one)
    pub rub: Option<RubSummary>,
    /// sample times, s
    pub time_s: Vec<f64>,
    /// speed at each sample, rpm
    pub speed_rpm: Vec<f64>,
    /// per output node
    pub nodes: Vec<TransientNode>,
    /// warnings
    pub warnings: Vec<Warning>,
}

/// Rotor speed (rad/s), acceleration (rad/s²) and angle (rad) at time `t`.
fn kinematics(profile: SpeedProfile, duration: f64, t: f64) -> (f64, f64, f64) {
    match profile {
        SpeedProfile::Constant { speed } => (speed, 0.0, speed * t),
        SpeedProfile::Ramp { from, to } => {
            let acc = (to - from) / duration;
            (from + acc * t, acc, from * t + 0.5 * acc * t * t)
        }
    }
}

/// Unbalance forces on (dof, value) pairs at speed w, acceleration a, angle th.
fn unbalance_loads(
    model: &RotorModel,
    u: &[Unbalance],
    w: f64,
    a: f64,
    th: f64,
) -> Vec<(usize, f64)> {
    let mut out = Vec::with_capacity(2 * u.len());
    for ub in u {
        let (s, c) = (th + ub.angle).sin_cos();
        let d = model.dof(ub.node);
        out.push((d, ub.magnitude * (w * w * c + a * s)));
        out.push((d + 1, ub.magnitude * (w * w * s - a * c)));
    }
    out
}

fn check(model: &RotorModel, opts: &TransientOptions) -> Result<(), LateralError> {
    let (a, b) = opts.profile.ends();
    for (what, v) in [("speed", a), ("speed", b)] {
        if !(v.is_finite() && v >= 0.0) {
            return Err(LateralError::invalid(
                what,
                format!("{v} rad/s is not a finite speed >= 0"),
            ));
        }
    }
    if !(opts.duration.is_finite() && opts.duration > 0.0) {
        return Err(LateralError::invalid(
            "duration",
            format!("{} s must be a finite duration > 0", opts.duration),
        ));
    }
    if let Some(h) = opts.time_step
        && !(h.is_finite() && h > 0.0)
    {
        return Err(LateralError::invalid(
            "dt",
            format!("{h} s must be a finite time step > 0"),
        ));
    }
    super::response::check_unbalance_list(model, &opts.unbalances)?;
    for &n in &opts.nodes {
        if n >= model.n_nodes() {
            return Err(LateralError::invalid(
                "output",
                format!(
                    "node {n} does not exist; the model has nodes 0 to {}",
                    model.n_nodes() - 1
                ),
            ));
        }
    }
    if let Some(q0) = &opts.initial_displacement {
        if q0.len() != model.ndof() {
            return Err(LateralError::invalid(
                "initial_displacement",
                format!("{} entries, the model has {} DOFs", q0.len(), model.ndof()),
            ));
        }
        if q0.iter().any(|x| !x.is_finite()) {
            return Err(LateralError::invalid(
                "initial_displacement",
                "entries must be finite",
            ));
        }
    }
    let forced = opts.unbalances.iter().any(|u| u.magnitude > 0.0)
        || opts.gravity
        || opts
            .initial_displacement
            .as_ref()
            .is_some_and(|q| q.iter().any(|x| *x != 0.0));
    if !forced {
        return Err(LateralError::invalid(
            "unbalance",
            "no forcing: give an unbalance, gravity or an initial displacement (the rotor at rest stays at rest)",
        ));
    }
    if let Some(Order::Modal(0)) = opts.order {
        return Err(LateralError::invalid(
            "modes",
            "0 modes: give at least 1 (or the full order)",
        ));
    }
    if let Some(r) = &opts.rub {
        if r.node >= model.n_shaft_nodes() {
            return Err(LateralError::invalid(
                "rub",
                format!(
                    "node {} does not exist; the model has shaft nodes 0 to {}",
                    r.node,
                    model.n_shaft_nodes() - 1
                ),
            ));
        }
        if !(r.clearance.is_finite() && r.clearance > 0.0) {
            return Err(LateralError::invalid(
                "rub",
                format!("clearance {} m must be finite and > 0", r.clearance),
            ));
        }
        if !(r.stiffness.is_finite() && r.stiffness > 0.0) {
            return Err(LateralError::invalid(
                "rub",
                format!(
                    "contact stiffness {} N/m must be finite and > 0",
                    r.stiffness
                ),
            ));
        }
        if !(r.friction.is_finite() && r.friction >= 0.0) {
            return Err(LateralError::invalid(
                "rub",
                format!(
                    "friction coefficient {} must be finite and >= 0",
                    r.friction
                ),
            ));
        }
    }
    if opts.max_samples == 0 {
        return Err(LateralError::invalid("max_samples", "must be at least 1"));
    }
    Ok(())
}

/// Dense symmetric part of K and M at a speed (for the undamped modes).
fn undamped(
    asm: &Assembly,
    m: &[f64],
    k: &[f64],
) -> Result<(Vec<f64>, faer::Mat<f64>), LateralError> {
    let p = &asm.pattern;
    let kd = p.to_dense(k);
    let md = p.to_dense(m);
    let n = asm.ndof;
    let ks = faer::Mat::<f64>::from_fn(n, n, |i, j| 0.5 * (kd[(i, j)] + kd[(j, i)]));
    let ms = faer::Mat::<f64>::from_fn(n, n, |i, j| 0.5 * (md[(i, j)] + md[(j, i)]));
    let modes = undamped_modes(ks.as_ref(), ms.as_ref()).map_err(|e| {
        LateralError::analysis("undamped modes for the time step and the modal basis", e)
    })?;
    Ok((modes.omega, modes.shapes))
}

/// Matrices of the equation at speed w and acceleration acc: (M, C + ΩG, K + ΩK_c + Ω' G).
struct Matrices<'a> {
    model: &'a RotorModel,
    asm: &'a Assembly,
    warnings: Vec<Warning>,
}

impl Matrices<'_> {
    fn at(
        &mut self,
        w: f64,
        acc: f64,
        m: &mut Vec<f64>,
        c: &mut Vec<f64>,
        k: &mut Vec<f64>,
    ) -> Result<(), LateralError> {
        let a = self.asm;
        if a.speed_dependent() {
            let sm = a.at_speed(self.model, w)?;
            for x in sm.warnings {
                if !x.is_repeated_in(&self.warnings) {
                    self.warnings.push(x);
                }
            }
            *m = sm.m;
            *c = sm.d;
            *k = sm.k;
        } else {
            m.clone_from(&a.m0);
            c.clear();
            c.extend(a.c0.iter().zip(&a.g).map(|(c, g)| c + w * g));
            k.clear();
            k.extend(a.k0.iter().zip(&a.kc).map(|(k, kc)| k + w * kc));
        }
        if acc != 0.0 {
            for (k, g) in k.iter_mut().zip(&a.g) {
                *k += acc * g;
            }
        }
        Ok(())
    }
}

/// Streaming per-revolution 1X analysis of the output nodes.
struct Revolutions {
    k: usize,
    // per output: samples (θ, x, y) of the current revolution, plus the last sample before it
    buf: Vec<Vec<(f64, f64, f64)>>,
    t_buf: Vec<f64>,
    env: Vec<Envelope>,
    last_pkpk: Vec<Option<(f64, f64)>>,
}

/// Over [θa, θb] (covered by the samples), with x piecewise linear between samples and the
/// trapezoid rule on the intervals clipped to the window: (∫x dθ, ∫x e^{−iθ} dθ, ∫e^{−iθ} dθ)
/// (the last is ≈ 0 over a whole revolution; with it the mean is removed by the same rule).
fn one_x(s: &[(f64, f64, f64)], th_a: f64, th_b: f64, comp: usize) -> (f64, c64, c64) {
    let val = |p: &(f64, f64, f64)| if comp == 0 { p.1 } else { p.2 };
    let (mut i0, mut i1, mut ie) = (0.0, c64::new(0.0, 0.0), c64::new(0.0, 0.0));
    for w in s.windows(2) {
        let (t0, t1) = (w[0].0, w[1].0);
        let (lo, hi) = (t0.max(th_a), t1.min(th_b));
        if hi <= lo || t1 <= t0 {
            continue;
        }
        let x = |t: f64| val(&w[0]) + (val(&w[1]) - val(&w[0])) * (t - t0) / (t1 - t0);
        let half = 0.5 * (hi - lo);
        let (xa, xb) = (x(lo), x(hi));
        let (ea, eb) = (c64::from_polar(1.0, -lo), c64::from_polar(1.0, -hi));
        i0 += (xa + xb) * half;
        i1 += (ea * xa + eb * xb) * half;
        ie += (ea + eb) * half;
    }
    (i0, i1, ie)
}

impl Revolutions {
    fn new(n: usize) -> Self {
        Revolutions {
            k: 0,
            buf: vec![Vec::new(); n],
            t_buf: Vec::new(),
            env: vec![Envelope::default(); n],
            last_pkpk: vec![None; n],
        }
    }

    /// Add a sample at time t, angle th, speed w (per output node x, y).
    fn push(&mut self, t: f64, th: f64, profile: SpeedProfile, duration: f64, xy: &[(f64, f64)]) {
        for (b, &(x, y)) in self.buf.iter_mut().zip(xy) {
            b.push((th, x, y));
        }
        self.t_buf.push(t);
        let th_end = 2.0 * PI * (self.k + 1) as f64;
        if th >= th_end {
            let th_a = 2.0 * PI * self.k as f64;
            // time at the middle of the revolution (θ monotone in t)
            let th_mid = th_a + PI;
            let t_mid = {
                let i = self.buf[0].iter().position(|p| p.0 >= th_mid).unwrap_or(0);
                if i == 0 {
                    self.t_buf[0]
                } else {
                    let (a, b) = (self.buf[0][i - 1].0, self.buf[0][i].0);
                    let (ta, tb) = (self.t_buf[i - 1], self.t_buf[i]);
                    ta + (tb - ta) * (th_mid - a) / (b - a).max(f64::MIN_POSITIVE)
                }
            };
            let (w_mid, _, _) = kinematics(profile, duration, t_mid);
            for (j, b) in self.buf.iter().enumerate() {
                let inside: Vec<&(f64, f64, f64)> =
                    b.iter().filter(|p| p.0 >= th_a && p.0 <= th_end).collect();
                // 1X: (1/π) ∫ (x − x̄) e^{−iθ} dθ over the revolution, x = Re(X e^{iθ})
                let coef = |comp: usize| {
                    let (i0, i1, ie) = one_x(b, th_a, th_end, comp);
                    (i1 - ie * (i0 / (th_end - th_a))) / PI
                };
                let (cx, cy) = (coef(0), coef(1));
                // conj: x = Re(X e^{iθ}), ∫ x e^{−iθ} = π X
                let e = &mut self.env[j];
                e.speed_rpm.push(rad_s_to_rpm(w_mid));
                e.time_s.push(t_mid);
                e.x_1x_m.push(cx.norm());
                e.y_1x_m.push(cy.norm());
                e.x_phase_lag_deg.push(phase_lag_deg(cx));
                e.y_phase_lag_deg.push(phase_lag_deg(cy));
                let range = |f: fn(&&(f64, f64, f64)) -> f64| {
                    let (lo, hi) = inside
                        .iter()
                        .map(f)
                        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| {
                            (l.min(v), h.max(v))
                        });
                    hi - lo
                };
                self.last_pkpk[j] = Some((range(|p| p.1), range(|p| p.2)));
            }
            self.k += 1;
            // keep the last two samples: the interval across the boundary starts the next
            // revolution
            for b in self.buf.iter_mut() {
                let keep = b.len().saturating_sub(2);
                b.drain(..keep);
            }
            let keep = self.t_buf.len().saturating_sub(2);
            self.t_buf.drain(..keep);
            // a step longer than a revolution (a coarse --dt): skip to the current one
            self.k = self.k.max((th / (2.0 * PI)).floor() as usize);
        }
    }
}

/// Solve a small dense complex system (faer's partial-pivoting LU); `a` row-major n×n, `b`
/// overwritten with the solution. Returns false if the matrix is singular (a non-finite
/// solution).
fn solve_dense_c(n: usize, a: &[c64], b: &mut [c64]) -> bool {
    use faer::linalg::solvers::Solve;
    let m = faer::Mat::<c64>::from_fn(n, n, |i, j| a[i * n + j]);
    let rhs = faer::Mat::<c64>::from_fn(n, 1, |i, _| b[i]);
    let x = m.partial_piv_lu().solve(rhs.as_ref());
    if (0..n).any(|i| !(x[(i, 0)].re.is_finite() && x[(i, 0)].im.is_finite())) {
        return false;
    }
    for (i, bi) in b.iter_mut().enumerate() {
        *bi = x[(i, 0)];
    }
    true
}

/// The modal basis and the projected constant parts.
struct Reduced {
    r: usize,
    n: usize,
    /// basis, column-major n × r
    phi: Vec<f64>,
    m0: Vec<f64>,
    c0: Vec<f64>,
    k0: Vec<f64>,
    g: Vec<f64>,
    kc: Vec<f64>,
    dyn_slots: Vec<(usize, usize, usize)>,
}

impl Reduced {
    fn project(&self, pattern: &Pattern, v: &[f64]) -> Vec<f64> {
        // (Φᵀ A Φ) row-major r×r
        let (n, r) = (self.n, self.r);
        let mut ap = vec![0.0; n * r]; // A Φ, column-major
        for j in 0..r {
            pattern.mul_add(
                v,
                1.0,
                &self.phi[j * n..(j + 1) * n],
                &mut ap[j * n..(j + 1) * n],
            );
        }
        let mut out = vec![0.0; r * r];
        for i in 0..r {
            let pi = &self.phi[i * n..(i + 1) * n];
            for j in 0..r {
                out[i * r + j] = pi
                    .iter()
                    .zip(&ap[j * n..(j + 1) * n])
                    .map(|(a, b)| a * b)
                    .sum();
            }
        }
        out
    }

    /// Add Φᵀ (D on the dynamic slots) Φ to out (row-major r×r).
    fn add_slots(&self, d: impl Fn(usize) -> f64, out: &mut [f64]) {
        let (n, r) = (self.n, self.r);
        for &(row, col, s) in &self.dyn_slots {
            let v = d(s);
            if v == 0.0 {
                continue;
            }
            for i in 0..r {
                let a = v * self.phi[i * n + row];
                if a == 0.0 {
                    continue;
                }
                for j in 0..r {
                    out[i * r + j] += a * self.phi[j * n + col];
                }
            }
        }
    }

    fn expand_dof(&self, eta: &[f64], dof: usize) -> f64 {
        (0..self.r)
            .map(|j| self.phi[j * self.n + dof] * eta[j])
            .sum()
    }
}

/// K_sym⁻¹ f of every load (K at the reference speed, symmetric part); `None` when K is
/// singular.
fn static_shapes(
    asm: &Assembly,
    kv: &[f64],
    loads: &[Vec<f64>],
) -> Result<Option<Vec<Vec<f64>>>, LateralError> {
    if loads.is_empty() {
        return Ok(Some(Vec::new()));
    }
    let p = &asm.pattern;
    let mut ks = kv.to_vec();
    for (i, j, s) in p.entries() {
        let t = p.slot(j, i).map(|s2| kv[s2]).unwrap_or(0.0);
        ks[s] = 0.5 * (kv[s] + t);
    }
    let mut lu =
        LuSolver::<f64>::new(p.clone()).map_err(|e| LateralError::analysis("static shapes", e))?;
    if lu.factor(&ks).is_err() {
        return Ok(None);
    }
    let mut out = Vec::with_capacity(loads.len());
    for f in loads {
        let mut x = f.clone();
        lu.solve(&mut x);
        if x.iter().all(|v| v.is_finite()) {
            out.push(x);
        }
    }
    Ok(Some(out))
}

impl Reduced {
    /// The basis of the lowest `k` undamped modes (mass-normalised columns of `shapes`) and
    /// the static shapes, M-orthonormalised (Gram–Schmidt, twice); the projected constant
    /// matrices.
    fn new(
        asm: &Assembly,
        shapes: &faer::Mat<f64>,
        k: usize,
        statics: Option<&[Vec<f64>]>,
        mv: &[f64],
    ) -> Reduced {
        let n = asm.ndof;
        let p = &asm.pattern;
        let mut cols: Vec<Vec<f64>> = (0..k)
            .map(|j| (0..n).map(|i| shapes[(i, j)]).collect())
            .collect();
        let mdot = |a: &[f64], b: &[f64]| {
            let mut t = vec![0.0; n];
            p.mul_add(mv, 1.0, b, &mut t);
            a.iter().zip(&t).map(|(x, y)| x * y).sum::<f64>()
        };
        if k < n {
            for f in statics.unwrap_or(&[]) {
                let mut f = f.clone();
                let norm0 = mdot(&f, &f).sqrt();
                if !(norm0.is_finite() && norm0 > 0.0) {
                    continue;
                }
                for _pass in 0..2 {
                    for c in &cols {
                        let d = mdot(c, &f);
                        for (x, y) in f.iter_mut().zip(c) {
                            *x -= d * y;
                        }
                    }
                }
                let nr = mdot(&f, &f).sqrt();
                if nr > 1e-6 * norm0 {
                    f.iter_mut().for_each(|x| *x /= nr);
                    cols.push(f);
                }
            }
        }
        let mut red = Reduced {
            r: cols.len(),
            n,
            phi: cols.concat(),
            m0: Vec::new(),
            c0: Vec::new(),
            k0: Vec::new(),
            g: Vec::new(),
            kc: Vec::new(),
            dyn_slots: {
                let dynamic = asm.speed_dependent_slots();
                p.entries()
                    .filter(|e| dynamic.binary_search(&e.2).is_ok())
                    .collect()
            },
        };
        red.m0 = red.project(p, &asm.m0);
        red.c0 = red.project(p, &asm.c0);
        red.k0 = red.project(p, &asm.k0);
        red.g = red.project(p, &asm.g);
        red.kc = red.project(p, &asm.kc);
        red
    }

    /// Reduced M, C + ΩG and K + ΩK_c + Ω'G (row-major r×r) at speed `w`, acceleration `acc`.
    #[allow(clippy::too_many_arguments)]
    fn at(
        &self,
        asm: &Assembly,
        model: &RotorModel,
        w: f64,
        acc: f64,
        mats: &mut Matrices,
        mr: &mut Vec<f64>,
        cr: &mut Vec<f64>,
        kr: &mut Vec<f64>,
    ) -> Result<(), LateralError> {
        mr.clone_from(&self.m0);
        cr.clear();
        cr.extend(self.c0.iter().zip(&self.g).map(|(c, g)| c + w * g));
        kr.clear();
        kr.extend(
            self.k0
                .iter()
                .zip(&self.kc)
                .zip(&self.g)
                .map(|((k, kc), g)| k + w * kc + acc * g),
        );
        if asm.speed_dependent() {
            let sm = asm.at_speed(model, w)?;
            for x in sm.warnings {
                if !x.is_repeated_in(&mats.warnings) {
                    mats.warnings.push(x);
                }
            }
            self.add_slots(|s| sm.m[s] - asm.m0[s], mr);
            self.add_slots(|s| sm.c[s] - asm.c0[s], cr);
            self.add_slots(|s| sm.k[s] - asm.k0[s] - w * asm.kc[s], kr);
        }
        Ok(())
    }
}

/// Largest difference of the reduced model's steady unbalance response (x and y at the output
/// DOFs) from the full model's `full` at `speeds`, relative to the largest full amplitude.
#[allow(clippy::too_many_arguments)]
fn truncation_error(
    red: &Reduced,
    asm: &Assembly,
    model: &RotorModel,
    ub: &[Unbalance],
    dofs: &[usize],
    speeds: &[f64],
    full: &super::response::UnbalanceResult,
    mats: &mut Matrices,
) -> Result<Option<f64>, LateralError> {
    let (r, n) = (red.r, red.n);
    let (mut mr, mut cr, mut kr) = (Vec::new(), Vec::new(), Vec::new());
    let (mut worst, mut scale) = (0.0f64, 0.0f64);
    let i = c64::new(0.0, 1.0);
    for (si, &w) in speeds.iter().enumerate() {
        red.at(asm, model, w, 0.0, mats, &mut mr, &mut cr, &mut kr)?;
        let a: Vec<c64> = (0..r * r)
            .map(|ij| c64::new(kr[ij] - w * w * mr[ij], w * cr[ij]))
            .collect();
        let mut b = vec![c64::new(0.0, 0.0); r];
        for u in ub {
            let fa = c64::from_polar(u.magnitude * w * w, u.angle);
            let d = model.dof(u.node);
            for (j, bj) in b.iter_mut().enumerate() {
                *bj += red.phi[j * n + d] * fa - i * fa * red.phi[j * n + d + 1];
            }
        }
        if !solve_dense_c(r, &a, &mut b) {
            continue;
        }
        for (jn, &d) in dofs.iter().enumerate() {
            for c in 0..2 {
                let xr: c64 = (0..r).map(|j| b[j] * red.phi[j * n + d + c]).sum();
                let xf = if c == 0 {
                    full.nodes[jn].x[si]
                } else {
                    full.nodes[jn].y[si]
                };
                let xf = c64::new(xf[0], xf[1]);
                worst = worst.max((xr - xf).norm());
                scale = scale.max(xf.norm());
            }
        }
    }
    Ok((scale > 0.0).then(|| worst / scale))
}

/// Transient response of `model` (see the module documentation).
pub fn transient(
    model: &RotorModel,
    opts: &TransientOptions,
) -> Result<TransientResult, LateralError> {
    run(model, opts, None)
}

/// [`transient`], calling `observe(t, q, v)` with the full DOF displacement and velocity after
/// every step (and once at t = 0). With the modal order the full vectors are expanded from the
/// modal coordinates at every step, which costs O(n · basis) per step.
pub fn transient_observed(
    model: &RotorModel,
    opts: &TransientOptions,
    mut observe: impl FnMut(f64, &[f64], &[f64]),
) -> Result<TransientResult, LateralError> {
    run(model, opts, Some(&mut observe))
}

type Observer<'a> = Option<&'a mut dyn FnMut(f64, &[f64], &[f64])>;

fn run(
    model: &RotorModel,
    opts: &TransientOptions,
    mut observe: Observer<'_>,
) -> Result<TransientResult, LateralError> {
    check(model, opts)?;
    let asm = Assembly::new(model)?;
    let n = asm.ndof;
    let profile = opts.profile;
    let dur = opts.duration;
    let (w0, w1) = profile.ends();
    let w_max = w0.max(w1);
    let ramp = matches!(profile, SpeedProfile::Ramp { .. }) && w0 != w1;
    let order = opts
        .order
        .unwrap_or(if ramp { Order::ModalAuto } else { Order::Full });
    let mut warnings: Vec<Warning> = Vec::new();
    if asm.frequency_dependent() {
        warnings.push(Warning::new(
            "frequency_dependent_synchronous",
            "the model has whirl-frequency-dependent coefficients (e.g. a magnetic bearing or a whirl table); the time integration uses their synchronous values (whirl frequency = rotor speed) at the instantaneous speed, which is exact only for the 1X steady state",
        ));
    }
    // --- undamped modes at the reference speed: time step and modal basis
    let w_ref = 0.5 * (w0 + w1);
    let mut mats = Matrices {
        model,
        asm: &asm,
        warnings: Vec::new(),
    };
    let (mut mv, mut cv, mut kv) = (Vec::new(), Vec::new(), Vec::new());
    mats.at(w_ref, 0.0, &mut mv, &mut cv, &mut kv)?;
    // the undamped modes of the symmetric part of K; speed-dependent bearings whose symmetric
    // part is indefinite (fluid films near their stability limit) enter with only the moduli
    // of their direct stiffnesses: the basis only has to span the motion, and the truncation
    // check measures how well it does
    let (omega, shapes) = match undamped(&asm, &mv, &kv) {
        Ok(x) => x,
        Err(e) => {
            let dynamic = asm.speed_dependent_slots();
            if dynamic.is_empty() {
                return Err(e);
            }
            let mut kb = kv.clone();
            for (i, j, sl) in asm.pattern.entries() {
                if dynamic.binary_search(&sl).is_ok() {
                    let base = asm.k0[sl] + w_ref * asm.kc[sl];
                    kb[sl] = if i == j {
                        base + (kv[sl] - base).abs()
                    } else {
                        base
                    };
                }
            }
            undamped(&asm, &mv, &kb)?
        }
    };
    let w1st = omega
        .iter()
        .copied()
        .find(|w| *w > 1e-6 * omega.last().copied().unwrap_or(1.0))
        .unwrap_or(0.0);
    let w_cut = 3.0 * w_max.max(w1st);
    let n_modes = match order {
        Order::Full => 0,
        Order::ModalAuto => omega.iter().filter(|w| **w <= w_cut).count().max(4).min(n),
        Order::Modal(k) => k.min(n),
    };
    if let Order::Modal(k) = order
        && k > n
    {
        warnings.push(Warning::new(
            "modes_limited",
            format!("{k} modes asked for, the model has {n} DOFs: all are used"),
        ));
    }
    // the highest frequency that matters: the speed, or the highest mode up to the cut-off
    // (modes above it stay in a modal basis for their quasi-static contribution, integrated
    // stably but not resolved in time)
    let w_hi = omega
        .iter()
        .copied()
        .take(match order {
            Order::Modal(_) | Order::ModalAuto => n_modes,
            Order::Full => n,
        })
        .filter(|w| *w <= w_cut)
        .fold(0.0, f64::max)
        .max(w_max);
    if w_hi.is_nan() || w_hi <= 0.0 {
        return Err(LateralError::invalid(
            "dt",
            "no time step can be derived (zero speed and no elastic mode): give --dt",
        ));
    }
    let h_default = 2.0 * PI / (40.0 * w_hi);
    let h_req = opts.time_step.unwrap_or(h_default);
    let steps_f = (dur / h_req).ceil();
    if steps_f.is_nan() || steps_f > opts.max_steps as f64 {
        return Err(LateralError::invalid(
            "dt",
            format!(
                "a time step of {h_req:.3e} s over {dur} s gives {steps_f:.0} steps, more than the limit of {}; give a larger --dt or a shorter --duration",
                opts.max_steps
            ),
        ));
    }
    let steps = (steps_f as usize).max(1);
    let h = dur / steps as f64;
    if opts.time_step.is_some() && h * w_hi > 2.0 * PI / 10.0 {
        warnings.push(Warning::new(
            "coarse_time_step",
            format!(
                "the time step {h:.3e} s gives {:.1} steps per period of {:.2} Hz (the highest speed or retained mode); the period error of average acceleration is about (ω h)²/12 = {:.1}%, use at least 20–40 steps per period",
                2.0 * PI / (h * w_hi),
                rad_s_to_hz(w_hi),
                100.0 * (h * w_hi).powi(2) / 12.0
            ),
        ));
    }
    // --- output nodes, gravity
    let nodes: Vec<usize> = if opts.nodes.is_empty() {
        let mut v: Vec<usize> = opts.unbalances.iter().map(|u| u.node).collect();
        v.sort_unstable();
        v.dedup();
        if v.is_empty() { vec![0] } else { v }
    } else {
        opts.nodes.clone()
    };
    let mut f_grav = vec![0.0; n];
    if opts.gravity {
        let p = &asm.pattern;
        let mut mg = asm.m_rotor.clone();
        for pm in &model.point_masses {
            if !model.is_shaft_node(pm.node) {
                let a = model.dof(pm.node);
                mg[p.slot(a, a).expect("diagonal")] += pm.mass.0;
                mg[p.slot(a + 1, a + 1).expect("diagonal")] += pm.mass.1;
            }
        }
        let mut accel = vec![0.0; n];
        for node in 0..model.n_nodes() {
            accel[model.dof(node) + 1] = -super::statics::STANDARD_GRAVITY;
        }
        for (r, c, s) in p.entries() {
            f_grav[r] += mg[s] * accel[c];
        }
    }
    // stability at the speeds of the run
    {
        let mut sp: Vec<f64> = if ramp {
            (0..=10)
                .map(|i| w0.min(w1) + (w_max - w0.min(w1)) * i as f64 / 10.0)
                .collect()
        } else {
            vec![w0]
        };
        sp.dedup();
        if let Some(wn) = super::unstable::check_sweep_stability(model, &asm, &sp) {
            warnings.push(Warning::new(
                wn.code.clone(),
                format!("{}; the transient response grows without bound", wn.message),
            ));
        }
    }
    let stride = steps.div_ceil(opts.max_samples).max(1);
    let mut time_s = Vec::new();
    let mut speed_rpm = Vec::new();
    let mut traces: Vec<(Vec<f64>, Vec<f64>)> = vec![(Vec::new(), Vec::new()); nodes.len()];
    let mut summary = vec![NodeSummary::default(); nodes.len()];
    let mut revs = Revolutions::new(nodes.len());
    let dofs: Vec<usize> = nodes.iter().map(|&nd| model.dof(nd)).collect();
    let mut step_no = 0usize;
    let mut xy = vec![(0.0, 0.0); nodes.len()];
    let mut record = |t: f64, xy: &[(f64, f64)], step_no: usize| {
        let (w, _, th) = kinematics(profile, dur, t);
        if step_no.is_multiple_of(stride) || step_no == steps {
            time_s.push(t);
            speed_rpm.push(rad_s_to_rpm(w));
            for (tr, &(x, y)) in traces.iter_mut().zip(xy) {
                tr.0.push(x);
                tr.1.push(y);
            }
        }
        for (s, &(x, y)) in summary.iter_mut().zip(xy) {
            let r = x.hypot(y);
            if r > s.max_radius_m {
                s.max_radius_m = r;
                s.max_radius_time_s = t;
                s.max_radius_speed_rpm = rad_s_to_rpm(w);
            }
            s.max_abs_x_m = s.max_abs_x_m.max(x.abs());
            s.max_abs_y_m = s.max_abs_y_m.max(y.abs());
        }
        if w0.max(w1) > 0.0 {
            revs.push(t, th, profile, dur, xy);
        }
    };
    let (method, hht_alpha) = if opts.scheme.alpha == 0.0 {
        ("newmark".to_string(), 0.0)
    } else {
        ("hht".to_string(), opts.scheme.alpha)
    };
    let mut modal_truncation_error = None;
    let mut basis_vectors = None;
    let mut n_modes_used = n_modes;
    let rub = opts.rub;
    let mut rs = RubSummary {
        rub,
        ..Default::default()
    };
    // account one step's contact
    let contact =
        |rs: &mut RubSummary, c: &[f64], t: f64, newton: Option<rotorlab_core::newmark::Newton>| {
            let Some(r) = rub else { return };
            let pen = c[0].hypot(c[1]) - r.clearance;
            if pen > 0.0 {
                rs.contact_steps += 1;
                rs.first_contact_s.get_or_insert(t);
                rs.max_penetration_m = rs.max_penetration_m.max(pen);
                rs.max_normal_force_n = rs.max_normal_force_n.max(r.stiffness * pen);
            }
            if let Some(nw) = newton {
                rs.newton_max_iterations = rs.newton_max_iterations.max(nw.iterations);
                if !nw.converged {
                    rs.newton_unconverged_steps += 1;
                }
            }
        };
    let mut diverged = false;
    let ub = &opts.unbalances;
    match order {
        Order::Full => {
            let mut acc0 = kinematics(profile, dur, 0.0).1;
            if !ramp {
                acc0 = 0.0;
            }
            mats.at(w0, acc0, &mut mv, &mut cv, &mut kv)?;
            // initial state: static deflection under gravity at the initial speed
            let mut q0 = vec![0.0; n];
            if opts.gravity {
                let mut lu = LuSolver::<f64>::new(asm.pattern.clone())
                    .map_err(|e| LateralError::analysis("static deflection", e))?;
                let mut ks = kv.clone();
                if acc0 != 0.0 {
                    for (k, g) in ks.iter_mut().zip(&asm.g) {
                        *k -= acc0 * g;
                    }
                }
                lu.factor(&ks).map_err(|e| {
                    LateralError::analysis(
                        "static deflection under gravity (is the rotor supported?)",
                        e,
                    )
                })?;
                q0.copy_from_slice(&f_grav);
                lu.solve(&mut q0);
            }
            if let Some(d) = &opts.initial_displacement {
                for (q, d) in q0.iter_mut().zip(d) {
                    *q += d;
                }
            }
            let force = |t: f64, f: &mut [f64]| {
                f.copy_from_slice(&f_grav);
                let (w, a, th) = kinematics(profile, dur, t);
                for (d, v) in unbalance_loads(model, ub, w, a, th) {
                    f[d] += v;
                }
            };
            let mut f_n = vec![0.0; n];
            let mut f_np1 = vec![0.0; n];
            force(0.0, &mut f_n);
            let rub_basis: Vec<Vec<f64>> = match rub {
                Some(r) => (0..2)
                    .map(|c| {
                        let mut u = vec![0.0; n];
                        u[model.dof(r.node) + c] = 1.0;
                        u
                    })
                    .collect(),
                None => Vec::new(),
            };
            if let Some(r) = rub {
                let d = model.dof(r.node);
                let (g, _) = r.force(&[q0[d], q0[d + 1]], w0);
                f_n[d] += g[0];
                f_n[d + 1] += g[1];
            }
            let mut nm = Newmark::new(
                asm.pattern.clone(),
                mv.clone(),
                cv.clone(),
                kv.clone(),
                opts.scheme,
                h,
            )
            .map_err(|e| LateralError::analysis("transient", e))?;
            let mut st: State = nm
                .initial_state(0.0, &q0, &vec![0.0; n], &f_n)
                .map_err(|e| LateralError::analysis("transient initial state", e))?;
            for (o, &d) in xy.iter_mut().zip(&dofs) {
                *o = (st.q[d], st.q[d + 1]);
            }
            record(0.0, &xy, 0);
            if let Some(o) = observe.as_mut() {
                o(0.0, &st.q, &st.v);
            }
            for k in 1..=steps {
                let t1 = k as f64 * h;
                force(t1, &mut f_np1);
                if ramp {
                    let (w, a, _) = kinematics(profile, dur, t1);
                    mats.at(w, a, &mut mv, &mut cv, &mut kv)?;
                    nm.update_matrices(&mv, &cv, &kv)
                        .map_err(|e| LateralError::analysis("transient", e))?;
                }
                if let Some(r) = rub {
                    let w1 = kinematics(profile, dur, t1).0;
                    let (g, nw) = nm.step_nonlinear(
                        &mut st,
                        &f_n,
                        &f_np1,
                        &rub_basis,
                        |c| r.force(c, w1),
                        1e-10,
                        1e-3 * r.clearance,
                        50,
                    );
                    let d = model.dof(r.node);
                    f_np1[d] += g[0];
                    f_np1[d + 1] += g[1];
                    contact(&mut rs, &[st.q[d], st.q[d + 1]], t1, Some(nw));
                } else {
                    nm.step(&mut st, &f_n, &f_np1);
                }
                st.t = t1;
                std::mem::swap(&mut f_n, &mut f_np1);
                for (o, &d) in xy.iter_mut().zip(&dofs) {
                    *o = (st.q[d], st.q[d + 1]);
                }
                if !xy.iter().all(|(x, y)| x.is_finite() && y.is_finite()) {
                    diverged = true;
                    break;
                }
                step_no = k;
                record(t1, &xy, k);
                if let Some(o) = observe.as_mut() {
                    o(t1, &st.q, &st.v);
                }
            }
        }
        Order::Modal(_) | Order::ModalAuto => {
            // static loads whose shapes augment the modes
            let mut loads: Vec<Vec<f64>> = Vec::new();
            for u in ub {
                for c in 0..2 {
                    let mut f = vec![0.0; n];
                    f[model.dof(u.node) + c] = 1.0;
                    loads.push(f);
                }
            }
            if opts.gravity {
                loads.push(f_grav.clone());
            }
            if let Some(d) = &opts.initial_displacement {
                let mut f = vec![0.0; n];
                asm.pattern.mul_add(&kv, 1.0, d, &mut f);
                loads.push(f);
            }
            if let Some(rb) = rub {
                for c in 0..2 {
                    let mut f = vec![0.0; n];
                    f[model.dof(rb.node) + c] = 1.0;
                    loads.push(f);
                }
            }
            let static_shapes = static_shapes(&asm, &kv, &loads)?;
            if static_shapes.is_none() && !loads.is_empty() {
                warnings.push(Warning::new(
                    "no_static_shapes",
                    "the stiffness is singular (a free rotor?): the modal basis has no static shapes of the forcing",
                ));
            }
            // the steady response of the full model at up to 40 speeds, for the truncation check
            let check_speeds: Vec<f64> = {
                let lo = w0.min(w1);
                if ramp {
                    (0..40)
                        .map(|i| lo + (w_max - lo) * (i as f64 + 0.5) / 40.0)
                        .collect()
                } else {
                    vec![w0]
                }
            };
            let full_steady = if ub.iter().any(|u| u.magnitude > 0.0) && w_max > 0.0 {
                unbalance_response(
                    model,
                    &check_speeds,
                    &UnbalanceOptions {
                        unbalances: ub.clone(),
                        nodes: Some(nodes.clone()),
                        parallel: true,
                        skip_stability_check: true,
                        ..Default::default()
                    },
                )
                .ok()
            } else {
                None
            };
            // the default basis grows (doubling the modes) until the truncation error is 1% or
            // less; a given number of modes is used as it is
            let mut k_modes = n_modes;
            let red = loop {
                let red = Reduced::new(&asm, &shapes, k_modes, static_shapes.as_deref(), &mv);
                let err = full_steady.as_ref().and_then(|f| {
                    truncation_error(&red, &asm, model, ub, &dofs, &check_speeds, f, &mut mats)
                        .transpose()
                });
                let err = err.transpose()?;
                modal_truncation_error = err;
                let auto = matches!(order, Order::ModalAuto);
                match err {
                    Some(e) if auto && e > 0.01 && k_modes < n => {
                        k_modes = (2 * k_modes).min(n);
                    }
                    _ => break red,
                }
            };
            n_modes_used = k_modes;
            if let Some(e) = modal_truncation_error
                && e > 0.02
            {
                warnings.push(Warning::new(
                    "modal_truncation",
                    format!(
                        "the {}-vector modal basis reproduces the steady unbalance response at the output nodes only to {:.1}% of its peak; use more --modes (or --modes full)",
                        red.r,
                        100.0 * e
                    ),
                ));
            }
            let r = red.r;
            basis_vectors = Some(r);
            let dense = Pattern::new(r, (0..r).flat_map(|i| (0..r).map(move |j| (i, j))));
            // pattern slots of a dense pattern: map (i, j) → slot
            let slot: Vec<usize> = (0..r * r)
                .map(|ij| dense.slot(ij / r, ij % r).expect("dense"))
                .collect();
            let to_pattern = |rowmajor: &[f64], out: &mut Vec<f64>| {
                out.clear();
                out.resize(r * r, 0.0);
                for (ij, v) in rowmajor.iter().enumerate() {
                    out[slot[ij]] = *v;
                }
            };
            let reduced_at = |w: f64,
                              acc: f64,
                              mats: &mut Matrices,
                              mr: &mut Vec<f64>,
                              cr: &mut Vec<f64>,
                              kr: &mut Vec<f64>|
             -> Result<(), LateralError> {
                red.at(&asm, model, w, acc, mats, mr, cr, kr)
            };
            let (mut mr, mut cr, mut kr) = (Vec::new(), Vec::new(), Vec::new());
            let (mut mp, mut cp, mut kp) = (Vec::new(), Vec::new(), Vec::new());
            let acc0 = if ramp {
                kinematics(profile, dur, 0.0).1
            } else {
                0.0
            };
            reduced_at(w0, acc0, &mut mats, &mut mr, &mut cr, &mut kr)?;
            // reduced forcing
            let fg_r: Vec<f64> = (0..r)
                .map(|j| {
                    red.phi[j * n..(j + 1) * n]
                        .iter()
                        .zip(&f_grav)
                        .map(|(a, b)| a * b)
                        .sum()
                })
                .collect();
            let force = |t: f64, f: &mut [f64]| {
                f.copy_from_slice(&fg_r);
                let (w, a, th) = kinematics(profile, dur, t);
                for (d, v) in unbalance_loads(model, ub, w, a, th) {
                    for (j, fj) in f.iter_mut().enumerate() {
                        *fj += red.phi[j * n + d] * v;
                    }
                }
            };
            // initial modal coordinates: reduced static deflection + projection of q0
            let mut eta0 = vec![0.0; r];
            {
                let mut rhs: Vec<c64> = fg_r.iter().map(|v| c64::new(*v, 0.0)).collect();
                if let Some(d) = &opts.initial_displacement {
                    // Φᵀ M d (Φ is M-orthonormal)
                    let mut md = vec![0.0; n];
                    asm.pattern.mul_add(&mv, 1.0, d, &mut md);
                    for j in 0..r {
                        eta0[j] = red.phi[j * n..(j + 1) * n]
                            .iter()
                            .zip(&md)
                            .map(|(a, b)| a * b)
                            .sum();
                    }
                }
                if opts.gravity {
                    let a: Vec<c64> = kr
                        .iter()
                        .zip(&red.g)
                        .map(|(k, g)| c64::new(k - acc0 * g, 0.0))
                        .collect();
                    if !solve_dense_c(r, &a, &mut rhs) {
                        return Err(LateralError::invalid(
                            "gravity",
                            "the reduced stiffness is singular: the rotor has no static equilibrium under gravity (is it supported?)",
                        ));
                    }
                    for j in 0..r {
                        eta0[j] += rhs[j].re;
                    }
                }
            }
            to_pattern(&mr, &mut mp);
            to_pattern(&cr, &mut cp);
            to_pattern(&kr, &mut kp);
            let mut f_n = vec![0.0; r];
            let mut f_np1 = vec![0.0; r];
            force(0.0, &mut f_n);
            // the rub acts through the rows of the basis at the node's x and y
            let rub_basis: Vec<Vec<f64>> = match rub {
                Some(rb) => (0..2)
                    .map(|c| {
                        let d = model.dof(rb.node) + c;
                        (0..r).map(|j| red.phi[j * n + d]).collect()
                    })
                    .collect(),
                None => Vec::new(),
            };
            if let Some(rb) = rub {
                let d = model.dof(rb.node);
                let c = [red.expand_dof(&eta0, d), red.expand_dof(&eta0, d + 1)];
                let (g, _) = rb.force(&c, w0);
                for (u, gc) in rub_basis.iter().zip(&g) {
                    for (f, uj) in f_n.iter_mut().zip(u) {
                        *f += uj * gc;
                    }
                }
            }
            let mut nm = Newmark::new(
                dense.clone(),
                mp.clone(),
                cp.clone(),
                kp.clone(),
                opts.scheme,
                h,
            )
            .map_err(|e| LateralError::analysis("transient (modal)", e))?;
            let mut st = nm
                .initial_state(0.0, &eta0, &vec![0.0; r], &f_n)
                .map_err(|e| LateralError::analysis("transient initial state", e))?;
            let want_full = observe.is_some();
            let (mut qf, mut vf) = (vec![0.0; n], vec![0.0; n]);
            let expand = |st: &State, qf: &mut [f64], vf: &mut [f64]| {
                for i in 0..n {
                    qf[i] = red.expand_dof(&st.q, i);
                    vf[i] = red.expand_dof(&st.v, i);
                }
            };
            for (o, &d) in xy.iter_mut().zip(&dofs) {
                *o = (red.expand_dof(&st.q, d), red.expand_dof(&st.q, d + 1));
            }
            record(0.0, &xy, 0);
            if want_full {
                expand(&st, &mut qf, &mut vf);
                if let Some(o) = observe.as_mut() {
                    o(0.0, &qf, &vf);
                }
            }
            for k in 1..=steps {
                let t1 = k as f64 * h;
                force(t1, &mut f_np1);
                if ramp {
                    let (w, a, _) = kinematics(profile, dur, t1);
                    reduced_at(w, a, &mut mats, &mut mr, &mut cr, &mut kr)?;
                    to_pattern(&mr, &mut mp);
                    to_pattern(&cr, &mut cp);
                    to_pattern(&kr, &mut kp);
                    nm.update_matrices(&mp, &cp, &kp)
                        .map_err(|e| LateralError::analysis("transient (modal)", e))?;
                }
                if let Some(r) = rub {
                    let w1 = kinematics(profile, dur, t1).0;
                    let (g, nw) = nm.step_nonlinear(
                        &mut st,
                        &f_n,
                        &f_np1,
                        &rub_basis,
                        |c| r.force(c, w1),
                        1e-10,
                        1e-3 * r.clearance,
                        50,
                    );
                    for (u, gc) in rub_basis.iter().zip(&g) {
                        for (f, uj) in f_np1.iter_mut().zip(u) {
                            *f += uj * gc;
                        }
                    }
                    let d = model.dof(r.node);
                    let c = [red.expand_dof(&st.q, d), red.expand_dof(&st.q, d + 1)];
                    contact(&mut rs, &c, t1, Some(nw));
                } else {
                    nm.step(&mut st, &f_n, &f_np1);
                }
                st.t = t1;
                std::mem::swap(&mut f_n, &mut f_np1);
                for (o, &d) in xy.iter_mut().zip(&dofs) {
                    *o = (red.expand_dof(&st.q, d), red.expand_dof(&st.q, d + 1));
                }
                if !xy.iter().all(|(x, y)| x.is_finite() && y.is_finite()) {
                    diverged = true;
                    break;
                }
                step_no = k;
                record(t1, &xy, k);
                if want_full {
                    expand(&st, &mut qf, &mut vf);
                    if let Some(o) = observe.as_mut() {
                        o(t1, &qf, &vf);
                    }
                }
            }
        }
    }
    for x in std::mem::take(&mut mats.warnings) {
        if !x.is_repeated_in(&warnings) {
            warnings.push(x);
        }
    }
    let rub_summary = rub.map(|r| {
        rs.contact_fraction = rs.contact_steps as f64 / steps as f64;
        if rs.newton_unconverged_steps > 0 {
            warnings.push(Warning::new(
                "rub_newton_unconverged",
                format!(
                    "the Newton iterations of the rub at node {} did not converge in {} of {steps} steps (50 iterations); the contact force of those steps is the last iterate",
                    r.node, rs.newton_unconverged_steps
                ),
            ));
        }
        rs.clone()
    });
    if diverged {
        warnings.push(Warning::new(
            "diverged",
            format!(
                "the response became non-finite after {:.4} s; the run was stopped there",
                step_no as f64 * h
            ),
        ));
    }
    // steady-state overlay at the envelope speeds
    let Revolutions { env, last_pkpk, .. } = revs;
    let mut env = env;
    if ub.iter().any(|u| u.magnitude > 0.0) && !env.is_empty() && !env[0].speed_rpm.is_empty() {
        let mut sp: Vec<f64> = env[0].speed_rpm.iter().map(|r| r * PI / 30.0).collect();
        let constant = !ramp;
        if constant {
            sp = vec![w0];
        }
        let descending = sp.len() > 1 && sp[1] < sp[0];
        if descending {
            sp.reverse();
        }
        let strictly = sp.windows(2).all(|w| w[1] > w[0]) && sp[0] > 0.0;
        if strictly
            && let Ok(full) = unbalance_response(
                model,
                &sp,
                &UnbalanceOptions {
                    unbalances: ub.clone(),
                    nodes: Some(nodes.clone()),
                    parallel: true,
                    skip_stability_check: true,
                    ..Default::default()
                },
            )
        {
            for (e, nr) in env.iter_mut().zip(&full.nodes) {
                let mut xs: Vec<f64> = nr.x.iter().map(|z| z[0].hypot(z[1])).collect();
                let mut ys: Vec<f64> = nr.y.iter().map(|z| z[0].hypot(z[1])).collect();
                if descending {
                    xs.reverse();
                    ys.reverse();
                }
                if constant {
                    xs = vec![xs[0]; e.speed_rpm.len()];
                    ys = vec![ys[0]; e.speed_rpm.len()];
                }
                e.steady_x_m = Some(xs);
                e.steady_y_m = Some(ys);
            }
        }
    }
    let out_nodes = nodes
        .iter()
        .enumerate()
        .map(|(j, &nd)| {
            let mut s = summary[j].clone();
            let e = &env[j];
            if let Some(k) = e.x_1x_m.len().checked_sub(1) {
                s.final_x_1x_m = Some(e.x_1x_m[k]);
                s.final_y_1x_m = Some(e.y_1x_m[k]);
                s.final_x_phase_lag_deg = Some(e.x_phase_lag_deg[k]);
                s.final_y_phase_lag_deg = Some(e.y_phase_lag_deg[k]);
            }
            if let Some((px, py)) = last_pkpk[j] {
                s.final_x_pkpk_m = Some(px);
                s.final_y_pkpk_m = Some(py);
            }
            TransientNode {
                node: nd,
                x_m: std::mem::take(&mut traces[j].0),
                y_m: std::mem::take(&mut traces[j].1),
                summary: s,
                envelope: e.clone(),
            }
        })
        .collect();
    Ok(TransientResult {
        model: model.name.clone(),
        profile,
        method,
        hht_alpha,
        time_step_s: h,
        steps,
        output_stride: stride,
        order: match order {
            Order::Full => "full".into(),
            Order::Modal(_) | Order::ModalAuto => "modal".into(),
        },
        modes: matches!(order, Order::Modal(_) | Order::ModalAuto).then_some(n_modes_used),
        basis_vectors,
        highest_mode_hz: rad_s_to_hz(w_hi),
        modal_truncation_error,
        gravity: opts.gravity,
        rub: rub_summary,
        time_s,
        speed_rpm,
        nodes: out_nodes,
        warnings,
    })
}

//! Active magnetic bearings (AMB): the linearised electromagnet of a differentially driven
//! opposed pair per axis, and the frequency-dependent equivalent stiffness and damping of the
//! closed control loop.
//!
//! # Electromagnet
//!
//! Each axis has two opposed horseshoe magnets with N turns per coil, pole face area A_g, pole
//! half angle α (the force of a pole pair acts at ±α to the axis: factor cos α) and nominal air
//! gap g₀. The upper magnet carries I₀ + i, the lower I₀ − i (differential driving). With the
//! rotor displaced by x towards the upper magnet, neglecting iron reluctance, leakage, fringing
//! and saturation, the force on the rotor is
//!
//! ```text
//! F = k [ (I₀ + i)²/(g₀ − x)² − (I₀ − i)²/(g₀ + x)² ],   k = μ₀ N² A_g cos α / 4
//! F ≈ k_s x + k_i i,   k_s = 4 k I₀² / g₀³  (N/m, destabilising),   k_i = 4 k I₀ / g₀²  (N/A)
//! ```
//!
//! (Schweitzer & Maslen, *Magnetic Bearings*, 2009, ch. 2 and p. 343, as cited by ROSS's
//! `MagneticBearingElement`, whose k_s = −μ₀ N² A_g cos α I₀²/g₀³ and k_i = μ₀ N² A_g cos α I₀/g₀²
//! are the same expressions, with k_s carrying the sign). μ₀ = 4π·10⁻⁷ H/m as in ROSS (the
//! 2019 SI value differs by 5·10⁻¹⁰ relative).
//!
//! # Control loop and equivalent coefficients
//!
//! The coil current is `i = −G(s) x` with `G = k_amp · C(s) · k_sensor · L(s)`: sensor gain
//! k_sensor (V/m), controller C(s) (V/V), amplifier gain k_amp (A/V) and an optional
//! second-order Butterworth low-pass `L = ω_c²/(s² + √2 ω_c s + ω_c²)` for the amplifier/sensor
//! bandwidth. C(s) is either a PID with a first-order derivative filter
//! `C = k_p + k_i/s + k_d s/(1 + s/ω_d)` (no filter when ω_d is not given; ROSS's default is
//! ω_d = 10⁴ rad/s) or a rational transfer function `num(s)/den(s)` (coefficients in descending
//! powers of s, as in ROSS / python-control). For a harmonic motion at the whirl frequency ω the
//! bearing force `F = k_s x − k_i G(jω) x = −(K + jωC) x` gives
//!
//! ```text
//! K(ω) = −k_s + k_i Re G(jω),    C(ω) = k_i Im G(jω) / ω
//! ```
//!
//! isotropic (the same loop on both axes, no cross-coupling; a rotation of the magnet axes, ROSS's
//! `sensors_axis_rotation`, does not change an isotropic matrix). At ω = 0 the limits
//! K(0) = −k_s + k_i G(0), C(0) = k_i G′(0) are used; an integral term makes C(ω) unbounded as
//! ω → 0, so such a controller has no coefficients at ω = 0.
//!
//! **The coefficients depend on the whirl frequency, not on the rotor speed.** A table built
//! by [`MagneticBearing::operating_point`] evaluates them synchronously (whirl = speed): right for
//! the unbalance response, wrong for natural frequencies and stability, which need
//! [`MagneticBearing::coefficients_at`] at each mode's whirl frequency (or the controller as
//! extra states). [`MagneticBearing::rigid_mass_poles`] gives the exact closed-loop poles of a
//! rigid mass on one axis.
//!
//! **Levitation.** A rigid mass m on one axis has the closed-loop characteristic polynomial
//! `(m s² − k_s) den(s) + k_i num(s)` (G = num/den, den's leading coefficient positive). Its
//! constant coefficient must be positive for stability (necessary condition, independent of m):
//! without an integrator this is K(0) = −k_s + k_i G(0) > 0; with one, the integral gain must be
//! positive. [`MagneticBearing::check_levitation`] refuses a controller that fails it
//! ("K(0) < 0: the bearing cannot levitate the rotor"), and so does `operating_point`;
//! `coefficients_at` always evaluates.
//!
//! Not modelled: the static load (weight) carried by a current offset or an integrator (the
//! linearisation is about the centred rotor with the same bias on both axes), eddy currents,
//! magnetic saturation, sampling delay, non-collocation of sensor and actuator.

use crate::{BearingError, OperatingPoint};
use rotorlab_core::c64;
use rotorlab_core::units::{Quantity, Value};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Permeability of vacuum as ROSS uses it, 4π·10⁻⁷ H/m.
pub const MU0: f64 = 4.0 * PI * 1e-7;
/// Default pole half angle, rad (22.5°, an eight-pole radial bearing; ROSS's default).
pub const DEFAULT_POLE_ANGLE: f64 = PI / 8.0;
/// Damping ratio of the second-order low-pass (Butterworth).
pub const LOWPASS_DAMPING: f64 = std::f64::consts::FRAC_1_SQRT_2;
/// What the frequency dependence means for a table.
pub const FREQUENCY_NOTE: &str = "AMB coefficients depend on the whirl frequency; a speed table evaluated synchronously (whirl = speed) is right for unbalance response only; natural frequencies and stability need the coefficients at each mode's whirl frequency";

/// The controller between the sensor and the amplifier.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub enum Controller {
    /// `k_p + k_i/s + k_d s/(1 + s/ω_d)` (V/V, 1/s, s)
    Pid {
        /// proportional gain
        kp: f64,
        /// integral gain, 1/s
        ki: f64,
        /// derivative gain, s
        kd: f64,
        /// derivative filter cut-off ω_d, rad/s (`None`: ideal derivative)
        derivative_cutoff_rad_s: Option<f64>,
    },
    /// `num(s)/den(s)`, coefficients in descending powers of s
    Transfer {
        /// numerator
        num: Vec<f64>,
        /// denominator
        den: Vec<f64>,
    },
}

/// An active magnetic bearing: one radial bearing with two identical controlled axes.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MagneticBearing {
    /// nominal air gap g₀, m
    pub air_gap_m: f64,
    /// bias current I₀, A
    pub bias_current_a: f64,
    /// turns per coil N
    pub turns: f64,
    /// pole face area A_g, m²
    pub pole_area_m2: f64,
    /// pole half angle α, rad
    pub pole_angle_rad: f64,
    /// controller
    pub controller: Controller,
    /// displacement sensor gain, V/m
    pub sensor_gain_v_m: f64,
    /// power amplifier gain, A/V
    pub amplifier_gain_a_v: f64,
    /// second-order (Butterworth) low-pass cut-off, rad/s (`None`: no low-pass)
    pub lowpass_rad_s: Option<f64>,
}

/// The equivalent coefficients at one whirl frequency.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct AmbCoefficients {
    /// whirl frequency ω, rad/s
    pub whirl_rad_s: f64,
    /// K(ω) = −k_s + k_i Re G(jω), N/m (both axes)
    pub stiffness_n_m: f64,
    /// C(ω) = k_i Im G(jω)/ω, N·s/m (both axes)
    pub damping_n_s_m: f64,
    /// G(jω), A/m: [re, im]
    pub transfer_a_m: [f64; 2],
}

impl MagneticBearing {
    /// A bearing with a PID controller (unit sensor and amplifier gains, no filters).
    pub fn pid(g0: f64, i0: f64, turns: f64, area: f64, kp: f64, ki: f64, kd: f64) -> Self {
        MagneticBearing {
            air_gap_m: g0,
            bias_current_a: i0,
            turns,
            pole_area_m2: area,
            pole_angle_rad: DEFAULT_POLE_ANGLE,
            controller: Controller::Pid {
                kp,
                ki,
                kd,
                derivative_cutoff_rad_s: None,
            },
            sensor_gain_v_m: 1.0,
            amplifier_gain_a_v: 1.0,
            lowpass_rad_s: None,
        }
    }

    /// Check the inputs (not the levitation: [`MagneticBearing::check_levitation`]).
    pub fn validate(&self) -> Result<(), BearingError> {
        crate::check_positive(&[
            (self.air_gap_m, "air_gap"),
            (self.turns, "turns"),
            (self.pole_area_m2, "pole_area"),
            (self.sensor_gain_v_m, "sensor_gain"),
            (self.amplifier_gain_a_v, "amplifier_gain"),
        ])?;
        let i0 = self.bias_current_a;
        if !(i0.is_finite() && i0 >= 0.0) {
            return Err(BearingError::invalid(
                "bias_current",
                format!("{i0} A must be a finite current >= 0"),
            ));
        }
        let a = self.pole_angle_rad;
        if !(a.is_finite() && (0.0..PI / 2.0).contains(&a)) {
            return Err(BearingError::invalid(
                "pole_angle",
                format!("{a} rad must be in [0, 90°)"),
            ));
        }
        if let Some(w) = self.lowpass_rad_s {
            crate::check_positive(&[(w, "lowpass")])?;
        }
        match &self.controller {
            Controller::Pid {
                kp,
                ki,
                kd,
                derivative_cutoff_rad_s,
            } => {
                for (v, name) in [(kp, "kp"), (ki, "ki"), (kd, "kd")] {
                    if !v.is_finite() {
                        return Err(BearingError::invalid(
                            format!("controller.{name}"),
                            format!("{v} must be a finite gain"),
                        ));
                    }
                }
                if *kp == 0.0 && *ki == 0.0 && *kd == 0.0 {
                    return Err(BearingError::invalid(
                        "controller",
                        "all PID gains are zero: give kp, ki, kd or a transfer function",
                    ));
                }
                if let Some(w) = derivative_cutoff_rad_s {
                    crate::check_positive(&[(*w, "controller.derivative_cutoff")])?;
                }
            }
            Controller::Transfer { num, den } => {
                for (p, name) in [(num, "transfer.num"), (den, "transfer.den")] {
                    if p.is_empty() || p.iter().any(|v| !v.is_finite()) {
                        return Err(BearingError::invalid(
                            name,
                            "must be a non-empty list of finite coefficients (descending powers of s)",
                        ));
                    }
                    if p.iter().all(|&v| v == 0.0) {
                        return Err(BearingError::invalid(name, "is identically zero"));
                    }
                }
            }
        }
        Ok(())
    }

    /// `k = μ₀ N² A_g cos α / 4`, N·m²/A².
    pub fn force_constant(&self) -> f64 {
        MU0 * self.turns * self.turns * self.pole_area_m2 * self.pole_angle_rad.cos() / 4.0
    }

    /// Negative (destabilising) magnetic stiffness `k_s = 4 k I₀²/g₀³`, N/m, as a positive
    /// number: the force per displacement towards the magnet.
    pub fn position_stiffness(&self) -> f64 {
        4.0 * self.force_constant() * self.bias_current_a.powi(2) / self.air_gap_m.powi(3)
    }

    /// Current gain `k_i = 4 k I₀/g₀²`, N/A.
    pub fn current_gain(&self) -> f64 {
        4.0 * self.force_constant() * self.bias_current_a / self.air_gap_m.powi(2)
    }

    /// The nonlinear force of one axis on the rotor, N, at displacement `x` (m, towards the
    /// magnet carrying I₀ + i) and control current `i` (A).
    pub fn force(&self, x: f64, i: f64) -> f64 {
        let (g, i0) = (self.air_gap_m, self.bias_current_a);
        self.force_constant()
            * ((i0 + i).powi(2) / (g - x).powi(2) - (i0 - i).powi(2) / (g + x).powi(2))
    }

    /// G(s) = k_amp C(s) k_sensor L(s) as (numerator, denominator), descending powers of s,
    /// common factors of s cancelled, denominator's leading coefficient positive.
    pub fn transfer_polynomials(&self) -> (Vec<f64>, Vec<f64>) {
        let (mut num, mut den) = match &self.controller {
            Controller::Pid {
                kp,
                ki,
                kd,
                derivative_cutoff_rad_s,
            } => match derivative_cutoff_rad_s {
                None => (vec![*kd, *kp, *ki], vec![1.0, 0.0]),
                Some(wd) => {
                    let tau = 1.0 / wd;
                    (vec![kp * tau + kd, kp + ki * tau, *ki], vec![tau, 1.0, 0.0])
                }
            },
            Controller::Transfer { num, den } => (num.clone(), den.clone()),
        };
        let gain = self.amplifier_gain_a_v * self.sensor_gain_v_m;
        num.iter_mut().for_each(|v| *v *= gain);
        if let Some(wc) = self.lowpass_rad_s {
            num = poly_mul(&num, &[wc * wc]);
            den = poly_mul(&den, &[1.0, 2.0 * LOWPASS_DAMPING * wc, wc * wc]);
        }
        let mut num = trim(num);
        let mut den = trim(den);
        while num.len() > 1 && den.len() > 1 && num.last() == Some(&0.0) && den.last() == Some(&0.0)
        {
            num.pop();
            den.pop();
        }
        if den[0] < 0.0 {
            num.iter_mut().for_each(|v| *v = -*v);
            den.iter_mut().for_each(|v| *v = -*v);
        }
        (num, den)
    }

    /// G(jω), A/m (displacement to current).
    pub fn transfer(&self, omega: f64) -> c64 {
        let (num, den) = self.transfer_polynomials();
        let s = c64::new(0.0, omega);
        poly_eval(&num, s) / poly_eval(&den, s)
    }

    /// The equivalent coefficients at whirl frequency `omega` (rad/s, ≥ 0).
    pub fn coefficients_at(&self, omega: f64) -> Result<AmbCoefficients, BearingError> {
        self.validate()?;
        if !(omega.is_finite() && omega >= 0.0) {
            return Err(BearingError::invalid(
                "whirl frequency",
                format!("{omega} rad/s must be finite and >= 0"),
            ));
        }
        let (ks, ki) = (self.position_stiffness(), self.current_gain());
        if omega > 0.0 {
            let g = self.transfer(omega);
            return Ok(AmbCoefficients {
                whirl_rad_s: omega,
                stiffness_n_m: -ks + ki * g.re,
                damping_n_s_m: ki * g.im / omega,
                transfer_a_m: [g.re, g.im],
            });
        }
        let (num, den) = self.transfer_polynomials();
        let c = |p: &[f64], k: usize| {
            if p.len() > k { p[p.len() - 1 - k] } else { 0.0 }
        };
        let (n0, n1, d0, d1) = (c(&num, 0), c(&num, 1), c(&den, 0), c(&den, 1));
        if d0 == 0.0 {
            return Err(BearingError::invalid(
                "whirl frequency",
                "the controller has a pole at s = 0 (integral action): C(ω) is unbounded as ω → 0; evaluate at ω > 0",
            ));
        }
        let g0 = n0 / d0;
        let dg0 = (n1 * d0 - n0 * d1) / (d0 * d0);
        Ok(AmbCoefficients {
            whirl_rad_s: 0.0,
            stiffness_n_m: -ks + ki * g0,
            damping_n_s_m: ki * dg0,
            transfer_a_m: [g0, 0.0],
        })
    }

    /// K(0) = −k_s + k_i G(0), N/m; ±∞ with integral action (the sign of the integral gain).
    pub fn static_stiffness(&self) -> f64 {
        let (num, den) = self.transfer_polynomials();
        let (n0, d0) = (num[num.len() - 1], den[den.len() - 1]);
        if d0 == 0.0 {
            return if n0 > 0.0 {
                f64::INFINITY
            } else {
                f64::NEG_INFINITY
            };
        }
        -self.position_stiffness() + self.current_gain() * n0 / d0
    }

    /// `(m s² − k_s) den(s) + k_i num(s)`: the closed-loop characteristic polynomial of a rigid
    /// mass `mass` (kg) on one axis, descending powers of s.
    pub fn closed_loop_polynomial(&self, mass: f64) -> Vec<f64> {
        let (num, den) = self.transfer_polynomials();
        let plant = poly_mul(&[mass, 0.0, -self.position_stiffness()], &den);
        let ctrl: Vec<f64> = num.iter().map(|v| v * self.current_gain()).collect();
        trim(poly_add(&plant, &ctrl))
    }

    /// The closed-loop poles (rad/s) of a rigid mass `mass` (kg) on one axis.
    pub fn rigid_mass_poles(&self, mass: f64) -> Result<Vec<c64>, BearingError> {
        self.validate()?;
        crate::check_positive(&[(mass, "mass")])?;
        poly_roots(&self.closed_loop_polynomial(mass))
            .ok_or_else(|| BearingError::invalid("mass", "the pole computation did not converge"))
    }

    /// The necessary levitation condition: the constant coefficient of the closed-loop
    /// polynomial `k_i num(0) − k_s den(0)` must be > 0.
    pub fn check_levitation(&self) -> Result<(), BearingError> {
        self.validate()?;
        let (num, den) = self.transfer_polynomials();
        let (n0, d0) = (num[num.len() - 1], den[den.len() - 1]);
        let (ks, ki) = (self.position_stiffness(), self.current_gain());
        let c0 = ki * n0 - ks * d0;
        if c0 > 0.0 && d0 >= 0.0 {
            return Ok(());
        }
        let detail = if d0 == 0.0 {
            format!(
                "the integral action has the wrong sign (k_i num(0) = {:.4e} N/m/s)",
                ki * n0
            )
        } else if d0 < 0.0 {
            "the controller has an unstable real pole (den(0) < 0 with den's leading coefficient > 0)".to_string()
        } else {
            format!(
                "the magnetic stiffness k_s = {ks:.4e} N/m is not overcome by the controller's static stiffness k_i G(0) = {:.4e} N/m",
                ki * n0 / d0
            )
        };
        Err(BearingError::invalid(
            "controller",
            format!(
                "K(0) = {:.4e} N/m < 0: the bearing cannot levitate the rotor ({detail})",
                self.static_stiffness()
            ),
        ))
    }

    /// The coefficients evaluated synchronously (whirl frequency = rotor speed `omega`, rad/s) as
    /// an operating point for a rotor table; refuses a controller that cannot levitate.
    /// [`FREQUENCY_NOTE`]: only right for the unbalance response. There is no film: the
    /// eccentricity, the film and the other journal fields are `None` (JSON `null`).
    pub fn operating_point(&self, omega: f64) -> Result<OperatingPoint, BearingError> {
        self.check_levitation()?;
        let c = self.coefficients_at(omega)?;
        let (k, d) = (c.stiffness_n_m, c.damping_n_s_m);
        Ok(OperatingPoint {
            k: [[k, 0.0], [0.0, k]],
            c: [[d, 0.0], [0.0, d]],
            ..OperatingPoint::at_speed(omega)
        })
    }
}

fn trim(mut p: Vec<f64>) -> Vec<f64> {
    while p.len() > 1 && p[0] == 0.0 {
        p.remove(0);
    }
    p
}

/// Product of two polynomials (descending powers).
fn poly_mul(a: &[f64], b: &[f64]) -> Vec<f64> {
    let mut out = vec![0.0; a.len() + b.len() - 1];
    for (i, x) in a.iter().enumerate() {
        for (j, y) in b.iter().enumerate() {
            out[i + j] += x * y;
        }
    }
    out
}

/// Sum of two polynomials (descending powers, aligned at the constant term).
fn poly_add(a: &[f64], b: &[f64]) -> Vec<f64> {
    let n = a.len().max(b.len());
    let mut out = vec![0.0; n];
    for (i, x) in a.iter().enumerate() {
        out[n - a.len() + i] += x;
    }
    for (i, x) in b.iter().enumerate() {
        out[n - b.len() + i] += x;
    }
    out
}

fn poly_eval(p: &[f64], s: c64) -> c64 {
    p.iter()
        .fold(c64::new(0.0, 0.0), |acc, &c| acc * s + c64::new(c, 0.0))
}

/// All roots of a real polynomial (descending powers) by the Aberth–Ehrlich iteration on the
/// polynomial scaled to roots of order one; `None` if it does not converge.
pub fn poly_roots(p: &[f64]) -> Option<Vec<c64>> {
    let p = trim(p.to_vec());
    let n = p.len() - 1;
    if n == 0 {
        return Some(Vec::new());
    }
    // roots at zero
    let zeros = p.iter().rev().take_while(|&&v| v == 0.0).count();
    let p = &p[..p.len() - zeros];
    let n_nz = n - zeros;
    let mut roots: Vec<c64> = vec![c64::new(0.0, 0.0); zeros];
    if n_nz == 0 {
        return Some(roots);
    }
    // scale s = σ t with σ = |p_n / p_0|^{1/n}
    let sigma = (p[n_nz] / p[0]).abs().powf(1.0 / n_nz as f64);
    let q: Vec<f64> = p
        .iter()
        .enumerate()
        .map(|(i, &c)| c * sigma.powi((n_nz - i) as i32) / p[0])
        .collect();
    let dq: Vec<f64> = q[..n_nz]
        .iter()
        .enumerate()
        .map(|(i, &c)| c * (n_nz - i) as f64)
        .collect();
    let mut z: Vec<c64> = (0..n_nz)
        .map(|k| c64::from_polar(1.0, 2.0 * PI * k as f64 / n_nz as f64 + 0.4))
        .collect();
    let mut converged = false;
    for _ in 0..1000 {
        let mut max_step: f64 = 0.0;
        for k in 0..n_nz {
            let pz = poly_eval(&q, z[k]);
            let dpz = poly_eval(&dq, z[k]);
            if pz.norm() == 0.0 {
                continue;
            }
            let ratio = pz / dpz;
            let mut off = c64::new(0.0, 0.0);
            for j in 0..n_nz {
                if j != k {
                    off += (z[k] - z[j]).inv();
                }
            }
            let w = ratio / (c64::new(1.0, 0.0) - ratio * off);
            z[k] -= w;
            max_step = max_step.max(w.norm() / z[k].norm().max(1e-300));
        }
        if max_step < 1e-15 {
            converged = true;
            break;
        }
    }
    if !converged {
        return None;
    }
    roots.extend(z.into_iter().map(|t| t * sigma));
    Some(roots)
}

/// A magnetic bearing definition parsed from a table.
#[derive(Debug, Clone, PartialEq)]
pub struct Definition {
    /// name (default: the file stem)
    pub name: String,
    /// the bearing
    pub bearing: MagneticBearing,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Raw {
    name: Option<String>,
    #[serde(rename = "type")]
    kind: String,
    air_gap: Value,
    bias_current: Value,
    turns: f64,
    pole_area: Value,
    pole_angle: Option<Value>,
    controller: Option<RawPid>,
    transfer: Option<RawTransfer>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawPid {
    kp: Option<f64>,
    ki: Option<f64>,
    kd: Option<f64>,
    derivative_cutoff: Option<Value>,
    sensor_gain: Option<f64>,
    amplifier_gain: Option<f64>,
    lowpass_hz: Option<Value>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawTransfer {
    num: Vec<f64>,
    den: Vec<f64>,
    sensor_gain: Option<f64>,
    amplifier_gain: Option<f64>,
    lowpass_hz: Option<Value>,
}

/// Parse a magnetic bearing definition (`type = "magnetic"`) from a TOML table; `file` names
/// errors. Keys: `name`, `air_gap`, `bias_current` (A), `turns`, `pole_area`, `pole_angle`
/// (default 22.5 deg) and either `controller = { kp, ki, kd, derivative_cutoff, sensor_gain,
/// amplifier_gain, lowpass_hz }` or `transfer = { num = [...], den = [...], sensor_gain,
/// amplifier_gain, lowpass_hz }`. Gains: sensor V/m, amplifier A/V (default 1 each), kp V/V,
/// ki 1/s, kd s (bare numbers, SI). `derivative_cutoff` is a frequency with a unit
/// ("10000 rad/s"); `lowpass_hz` a bare number in Hz or a frequency with a unit.
pub fn parse(table: &toml::Table, file: &str) -> Result<Definition, BearingError> {
    let raw: Raw = crate::file::from_table(table, file)?;
    let field = |f: &str| format!("{file}: {f}");
    let si = |v: &Value, q: Quantity, f: &str| {
        v.si(q, f)
            .map_err(|e| BearingError::invalid(field(f), e.message()))
    };
    if raw.kind != "magnetic" {
        return Err(BearingError::invalid(
            field("type"),
            format!(
                "'{}' is not a magnetic bearing type; expected \"magnetic\"",
                raw.kind
            ),
        ));
    }
    let lowpass = |v: &Option<Value>, f: &str| -> Result<Option<f64>, BearingError> {
        match v {
            None => Ok(None),
            Some(Value::Number(hz)) => Ok(Some(2.0 * PI * hz)),
            Some(v) => Ok(Some(si(v, Quantity::Frequency, f)?)),
        }
    };
    let (controller, sensor, amp, lp) = match (&raw.controller, &raw.transfer) {
        (Some(c), None) => (
            Controller::Pid {
                kp: c.kp.unwrap_or(0.0),
                ki: c.ki.unwrap_or(0.0),
                kd: c.kd.unwrap_or(0.0),
                derivative_cutoff_rad_s: match &c.derivative_cutoff {
                    Some(v) => Some(si(v, Quantity::Frequency, "controller.derivative_cutoff")?),
                    None => None,
                },
            },
            c.sensor_gain,
            c.amplifier_gain,
            lowpass(&c.lowpass_hz, "controller.lowpass_hz")?,
        ),
        (None, Some(t)) => (
            Controller::Transfer {
                num: t.num.clone(),
                den: t.den.clone(),
            },
            t.sensor_gain,
            t.amplifier_gain,
            lowpass(&t.lowpass_hz, "transfer.lowpass_hz")?,
        ),
        _ => {
            return Err(BearingError::invalid(
                field("controller"),
                "give either controller = { kp, ki, kd, ... } or transfer = { num = [...], den = [...] }",
            ));
        }
    };
    let bearing = MagneticBearing {
        air_gap_m: si(&raw.air_gap, Quantity::Length, "air_gap")?,
        bias_current_a: si(&raw.bias_current, Quantity::Current, "bias_current")?,
        turns: raw.turns,
        pole_area_m2: si(&raw.pole_area, Quantity::Area, "pole_area")?,
        pole_angle_rad: match &raw.pole_angle {
            Some(v) => si(v, Quantity::Angle, "pole_angle")?,
            None => DEFAULT_POLE_ANGLE,
        },
        controller,
        sensor_gain_v_m: sensor.unwrap_or(1.0),
        amplifier_gain_a_v: amp.unwrap_or(1.0),
        lowpass_rad_s: lp,
    };
    bearing.validate().map_err(|e| match e {
        BearingError::Invalid { field: f, message } => BearingError::invalid(field(&f), message),
        e => e,
    })?;
    let name = raw.name.unwrap_or_else(|| {
        std::path::Path::new(file)
            .file_stem()
            .map(|s| s.to_string_lossy().to_string())
            .unwrap_or_else(|| "amb".into())
    });
    Ok(Definition { name, bearing })
}

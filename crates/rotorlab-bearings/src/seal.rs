//! Liquid annular (plain, smooth) seals: leakage and rotordynamic coefficients from the
//! turbulent bulk-flow equations of Hirs as Childs linearised them, for a centred rotor.
//!
//! Two models (docs/seals.md has the equations, the assumptions and the validation):
//!
//! - [`SealModel::Finite`]: Childs' finite-length analysis (D. W. Childs, "Finite-length
//!   solutions for rotordynamic coefficients of turbulent annular seals", ASME J. Lubr. Tech.
//!   105 (1983) 437–444). The zeroth-order flow (leakage, circumferential-velocity development
//!   along the seal) and the first-order perturbation for a circular whirl orbit of frequency ω
//!   are integrated along the seal (RK4, shooting with one unknown: the perturbed axial velocity
//!   at the inlet). The impedance is fitted by least squares over ω ∈ [0, 2Ω] to
//!   `K + cω − Mω²` (direct) and `−k + Cω + mω²` (quadrature); the fit residual is reported.
//! - [`SealModel::Short`]: Childs' short-seal closed forms (D. W. Childs, "Dynamic analysis
//!   of turbulent annular seals based on Hirs' lubrication equation", ASME J. Lubr. Tech. 105
//!   (1983) 429–436), with his inlet-swirl terms; cross-coupled mass m = 0.
//!
//! Friction (Hirs): the wall shear stress of each surface is `τ = ½ ρ f u²` along the mean
//! velocity relative to that surface, `f = n Re^m`, `Re = 2 h u / ν` (hydraulic diameter 2h).
//! The default [`Friction::BLASIUS`] (n = 0.079, m = −0.25) is the smooth-surface law of
//! Childs' papers (Yamada's data); on `Re = h u / ν` it reads n = 0.066.
//!
//! Frame and signs: the rotor frame of the crate (x horizontal, y vertical, rotation from +x
//! towards +y), force on the shaft `F = −K q − C q' − M q''`. For a centred seal
//! `K = [[K, k], [−k, K]]`, `C = [[C, c], [−c, C]]`, `M = [[M, m], [−m, M]]`, and k > 0 is the
//! forward (destabilising) cross-coupling. For a circular forward orbit `q = r e^{iωt}` the
//! radial and tangential (in the direction of whirl) force components are
//! `−F_r/r = K + cω − Mω²` and `F_t/r = k − Cω − mω²` (Childs' convention); [`Impedance`]
//! holds `H = −F_r/r + i(−F_t/r)`.

use crate::{BearingError, OperatingPoint};
use num_complex::Complex64 as C64;
use rotorlab_core::units::{Quantity, Value};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Blasius' smooth-surface coefficient n on `Re = 2hu/ν` ([`Friction::BLASIUS`]).
pub const BLASIUS_N: f64 = 0.079;
/// Blasius' exponent m ([`Friction::BLASIUS`]).
pub const BLASIUS_M: f64 = -0.25;

/// The friction law of one surface: the Fanning-type friction factor f of the wall shear
/// stress `τ = ½ ρ f u²` (u the bulk velocity relative to the surface), with the Reynolds number
/// on the hydraulic diameter, `Re = 2 h u / ν`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "law", rename_all = "lowercase")]
pub enum Friction {
    /// Hirs' power law `f = n Re^m`
    Hirs {
        /// coefficient n (> 0)
        n: f64,
        /// exponent m (in (−1, 0])
        m: f64,
    },
    /// Moody's friction factor as Childs writes it (Turbomachinery Rotordynamics, 1993,
    /// eq. 4.15; Nelson & Nguyen 1987): `f = 1.375e-3 [1 + (2e4 e/(2h) + 1e6/Re)^{1/3}]`,
    /// e the absolute (equivalent sand-grain) roughness of the surface. It is Moody's 1947
    /// approximation of the Colebrook–White law (within about 5 % for 4e3 < Re < 1e7,
    /// e/(2h) < 0.01) divided by 4.
    Moody {
        /// absolute roughness e of the surface, m (0: smooth)
        roughness_m: f64,
    },
}

impl Friction {
    /// The smooth-surface (Blasius) law of Childs' seal papers: n = 0.079, m = −0.25 on
    /// `Re = 2hu/ν` (= 0.066 on `Re = hu/ν`; Yamada's smooth annulus data).
    pub const BLASIUS: Friction = Friction::Hirs {
        n: BLASIUS_N,
        m: BLASIUS_M,
    };

    /// Friction factor at Reynolds number `re` (on 2h) and film thickness `h` (m).
    pub fn factor(&self, re: f64, h: f64) -> f64 {
        self.local(re, h).0
    }

    /// `(f, ∂ln f/∂ln Re, ∂ln f/∂ln h)` at Reynolds number `re` (on 2h) and film thickness
    /// `h` (m); the last is the roughness term at fixed Re (0 for Hirs' law, whose exponent is
    /// the second).
    pub fn local(&self, re: f64, h: f64) -> (f64, f64, f64) {
        match *self {
            Friction::Hirs { n, m } => (n * re.powf(m), m, 0.0),
            Friction::Moody { roughness_m } => {
                let (a1, b2, b3) = (1.375e-3, 2e4, 1e6);
                let rough = b2 * roughness_m / (2.0 * h);
                let x = rough + b3 / re;
                let x13 = x.cbrt();
                let f = a1 * (1.0 + x13);
                // d f / d x = a1 x^{-2/3} / 3
                let g = a1 * x13 / (3.0 * x * f);
                (f, -g * b3 / re, -g * rough)
            }
        }
    }

    /// Check the law's parameters for a film of clearance `c` (m); `name` is the field.
    fn validate(&self, name: &str, c: f64) -> Result<(), BearingError> {
        match *self {
            Friction::Hirs { n, m } => {
                if !(n.is_finite() && n > 0.0) {
                    return Err(BearingError::invalid(
                        format!("{name}.n"),
                        format!("{n} must be > 0 (0.079 for smooth surfaces)"),
                    ));
                }
                if !(m.is_finite() && m > -1.0 && m <= 0.0) {
                    return Err(BearingError::invalid(
                        format!("{name}.m"),
                        format!("{m} must be in (−1, 0] (−0.25 for smooth surfaces)"),
                    ));
                }
            }
            Friction::Moody { roughness_m: e } => {
                if !(e.is_finite() && e >= 0.0) {
                    return Err(BearingError::invalid(
                        format!("{name}.roughness"),
                        format!("{e} m must be a roughness >= 0"),
                    ));
                }
                if e / (2.0 * c) > 0.05 {
                    return Err(BearingError::invalid(
                        format!("{name}.roughness"),
                        format!(
                            "{e} m is {:.3} of the hydraulic diameter 2c = {} m: Moody's chart ends at 0.05",
                            e / (2.0 * c),
                            2.0 * c
                        ),
                    ));
                }
            }
        }
        Ok(())
    }
}

/// Finite-length or short-seal theory.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum SealModel {
    /// Childs' finite-length bulk-flow solution (numerical, any L/D)
    Finite,
    /// Childs' short-seal closed forms (L/D ≲ 0.25; equal rotor and stator friction, no exit
    /// recovery)
    Short,
}

/// A plain liquid annular seal with a centred rotor.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct AnnularSeal {
    /// rotor radius R, m
    pub radius_m: f64,
    /// seal length L, m
    pub length_m: f64,
    /// radial clearance c, m
    pub clearance_m: f64,
    /// fluid density ρ, kg/m³
    pub density_kg_m3: f64,
    /// dynamic viscosity μ, Pa·s
    pub viscosity_pa_s: f64,
    /// upstream (plenum) pressure, Pa
    pub inlet_pressure_pa: f64,
    /// downstream (plenum) pressure, Pa (must be below the inlet pressure)
    pub exit_pressure_pa: f64,
    /// inlet loss coefficient ξ: `p(0) = p_inlet − (1 + ξ) ρ W²/2` (0.1 … 0.5 typical)
    pub inlet_loss: f64,
    /// inlet swirl ratio u₀ = circumferential fluid velocity at the inlet / (RΩ), in [0, 1]
    pub inlet_swirl: f64,
    /// exit pressure recovery coefficient C_r in [0, 1]: `p(L) = p_exit − C_r ρ W²/2`
    /// (0: no recovery, Childs' assumption)
    pub exit_recovery: f64,
    /// friction law of the rotor surface
    pub rotor_friction: Friction,
    /// friction law of the stator surface
    pub stator_friction: Friction,
    /// finite-length or short-seal theory
    pub model: SealModel,
    /// RK4 steps along the seal for the finite-length model (≥ 20; 400 gives the
    /// coefficients to about 1e-9 relative)
    pub axial_steps: usize,
}

/// The zeroth-order (centred, steady) flow.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BaseFlow {
    /// mean axial velocity W, m/s
    pub axial_velocity_m_s: f64,
    /// leakage 2πRcW, m³/s
    pub flow_m3_s: f64,
    /// axial Reynolds number 2cW/ν
    pub reynolds_axial: f64,
    /// circumferential Reynolds number of the rotor surface 2cRΩ/ν
    pub reynolds_circumferential: f64,
    /// mean friction coefficient λ defined by the frictional pressure drop `ρ W² λ L / c`
    pub friction_lambda: f64,
    /// σ = λ L / c, so that `Δp = (1 + ξ − C_r + 2σ) ρ W²/2`
    pub sigma: f64,
    /// circumferential velocity over RΩ at the exit (the inlet value when Ω = 0)
    pub exit_swirl: f64,
    /// viscous drag torque on the rotor, N·m
    pub friction_torque_n_m: f64,
    /// axial positions of the swirl profile, m
    pub z_m: Vec<f64>,
    /// circumferential velocity over RΩ at `z_m` (the inlet value everywhere when Ω = 0)
    pub swirl: Vec<f64>,
}

/// The seal force per unit orbit radius for a centred circular orbit of frequency ω:
/// `H = −F_r/r + i(−F_t/r) = (K + cω − Mω²) + i(−k + Cω + mω²)`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Impedance {
    /// whirl frequency ω, rad/s (negative: backward whirl)
    pub whirl_rad_s: f64,
    /// direct part −F_r/r, N/m
    pub direct_n_m: f64,
    /// quadrature part −F_t/r, N/m
    pub quadrature_n_m: f64,
}

/// The eight (six independent) coefficients of a centred seal and how well they describe the
/// computed impedance.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SealCoefficients {
    /// rotor speed Ω, rad/s
    pub speed_rad_s: f64,
    /// direct stiffness K, N/m
    pub k_direct: f64,
    /// cross-coupled stiffness k, N/m (> 0 destabilising)
    pub k_cross: f64,
    /// direct damping C, N·s/m
    pub c_direct: f64,
    /// cross-coupled damping c, N·s/m
    pub c_cross: f64,
    /// direct added mass M, kg
    pub m_direct: f64,
    /// cross-coupled added mass m, kg
    pub m_cross: f64,
    /// whirl frequencies of the fit, rad/s (empty for the short model)
    pub fit_whirl_rad_s: Vec<f64>,
    /// max |H − H_fit| / max |H| over the fitted frequencies, backward and forward whirl
    /// −2Ω … 2Ω (0 for the short model): the part of the frequency dependence the constant
    /// K, C, M cannot represent
    pub fit_residual: f64,
    /// the zeroth-order flow
    pub base: BaseFlow,
}

impl SealCoefficients {
    /// The impedance the fitted coefficients give at whirl frequency `w`, rad/s.
    pub fn impedance(&self, w: f64) -> Impedance {
        Impedance {
            whirl_rad_s: w,
            direct_n_m: self.k_direct + self.c_cross * w - self.m_direct * w * w,
            quadrature_n_m: -self.k_cross + self.c_direct * w + self.m_cross * w * w,
        }
    }

    /// Stiffness, damping and mass matrices `[K, C, M]` in the rotor frame.
    pub fn matrices(&self) -> [[[f64; 2]; 2]; 3] {
        let skew = |d: f64, x: f64| [[d, x], [-x, d]];
        [
            skew(self.k_direct, self.k_cross),
            skew(self.c_direct, self.c_cross),
            skew(self.m_direct, self.m_cross),
        ]
    }
}

/// Number of whirl frequencies of the least-squares fit over forward whirl [0, 2Ω] (the fit
/// covers [−2Ω, 2Ω] with 2 FIT_POINTS − 1).
pub const FIT_POINTS: usize = 21;

/// The smallest Reynolds number `2c|u|/ν` of the wall friction laws (Hirs', Moody's) for
/// which the bulk-flow model is used without the warning `seal_laminar`: the laminar–turbulent
/// transition of pipe and channel flow on the hydraulic diameter (2c for an annulus) is near
/// Re = 2000–2300 (Reynolds 1883; Moody 1944, whose chart is laminar, 64/Re, below it), and
/// Blasius' law (n = 0.079, m = −0.25) is a fit to turbulent data for about 4000 < Re < 10⁵.
pub const MIN_TURBULENT_REYNOLDS: f64 = 2000.0;

/// Most RK4 steps along the seal (finite-length model), given or chosen to resolve the swirl
/// relaxation: each impedance is one integration, a fit 41 of them, a whirl table per speed
/// twice its frequencies.
pub const MAX_AXIAL_STEPS: usize = 100_000;

impl AnnularSeal {
    /// Pressure drop inlet − exit, Pa.
    pub fn pressure_drop_pa(&self) -> f64 {
        self.inlet_pressure_pa - self.exit_pressure_pa
    }

    /// Check the inputs.
    pub fn validate(&self) -> Result<(), BearingError> {
        crate::check_positive(&[
            (self.radius_m, "radius"),
            (self.length_m, "length"),
            (self.clearance_m, "clearance"),
            (self.density_kg_m3, "density"),
            (self.viscosity_pa_s, "viscosity"),
        ])?;
        crate::check_clearance(self.clearance_m, self.radius_m)?;
        for (v, f) in [
            (self.inlet_pressure_pa, "inlet_pressure"),
            (self.exit_pressure_pa, "exit_pressure"),
        ] {
            if !v.is_finite() {
                return Err(BearingError::invalid(
                    f,
                    format!("{v} Pa is not a finite pressure"),
                ));
            }
        }
        let dp = self.pressure_drop_pa();
        if dp.is_nan() || dp <= 0.0 {
            return Err(BearingError::invalid(
                "pressure_drop",
                format!(
                    "inlet_pressure − exit_pressure = {dp} Pa must be > 0: the seal leaks from the inlet to the exit"
                ),
            ));
        }
        if !(self.inlet_loss.is_finite() && self.inlet_loss >= 0.0) {
            return Err(BearingError::invalid(
                "inlet_loss",
                format!(
                    "{} must be a finite number >= 0 (0.1 … 0.5 is typical)",
                    self.inlet_loss
                ),
            ));
        }
        let u0 = self.inlet_swirl;
        if !(u0.is_finite() && (0.0..=1.0).contains(&u0)) {
            return Err(BearingError::invalid(
                "inlet_swirl",
                format!(
                    "{u0} is outside [0, 1]: it is the fluid's circumferential velocity at the inlet over the rotor surface speed RΩ (0 none, 0.5 half the rotor speed, 1 the rotor speed)"
                ),
            ));
        }
        let cr = self.exit_recovery;
        if !(cr.is_finite() && (0.0..=1.0).contains(&cr)) {
            return Err(BearingError::invalid(
                "recovery",
                format!("{cr} must be in [0, 1] (0: no exit pressure recovery)"),
            ));
        }
        if self.rotor_friction == self.stator_friction {
            self.stator_friction
                .validate("friction", self.clearance_m)?;
        } else {
            self.rotor_friction
                .validate("friction.rotor", self.clearance_m)?;
            self.stator_friction
                .validate("friction.stator", self.clearance_m)?;
        }
        if self.model == SealModel::Short {
            if self.rotor_friction != self.stator_friction {
                return Err(BearingError::invalid(
                    "friction",
                    "the short-seal model needs the same friction law on rotor and stator; use model = \"finite\"",
                ));
            }
            if !matches!(self.stator_friction, Friction::Hirs { .. }) {
                return Err(BearingError::invalid(
                    "friction",
                    "Childs' short-seal closed forms need Hirs' power law (n, m); use model = \"finite\" for Moody's law",
                ));
            }
            if cr != 0.0 {
                return Err(BearingError::invalid(
                    "recovery",
                    "the short-seal model has no exit pressure recovery; use model = \"finite\"",
                ));
            }
        }
        if self.model == SealModel::Finite && !(20..=MAX_AXIAL_STEPS).contains(&self.axial_steps) {
            return Err(BearingError::invalid(
                "axial_steps",
                format!(
                    "{} must be between 20 and {MAX_AXIAL_STEPS}",
                    self.axial_steps
                ),
            ));
        }
        Ok(())
    }

    fn check_speed(omega: f64) -> Result<(), BearingError> {
        if !(omega.is_finite() && omega >= 0.0) {
            return Err(BearingError::invalid(
                "speed",
                format!("{omega} rad/s must be a finite speed >= 0"),
            ));
        }
        Ok(())
    }

    /// RK4 steps at axial velocity `w`: at least `axial_steps`, and enough that the swirl
    /// relaxation (rate ≈ 2(a_s + a_r)/(ρcW) per m) takes no more than 0.25 per step, at most
    /// [`MAX_AXIAL_STEPS`] (reached only by a very slow, laminar leakage: warning
    /// `seal_laminar`).
    fn steps(&self, omega: f64, w: f64) -> usize {
        let rw = self.radius_m * omega;
        let u = self.inlet_swirl * rw;
        let (a_s, _) = self.shear(self.stator_friction, w, u.max(rw - u));
        let (a_r, _) = self.shear(self.rotor_friction, w, u.max(rw - u));
        let rate = 2.0 * (a_s + a_r) / (self.density_kg_m3 * self.clearance_m * w);
        let need = (rate * self.length_m / 0.25).ceil();
        if need.is_finite() {
            self.axial_steps
                .max(20)
                .max(need.min(MAX_AXIAL_STEPS as f64) as usize)
        } else {
            self.axial_steps.max(20)
        }
    }

    fn nu(&self) -> f64 {
        self.viscosity_pa_s / self.density_kg_m3
    }

    /// `a = ½ ρ f(Re) u` of a surface: the wall shear stress is `a` times the velocity
    /// relative to the surface.
    fn shear(&self, fr: Friction, w: f64, v: f64) -> (f64, f64) {
        let u2 = w * w + v * v;
        let u = u2.sqrt();
        let re = 2.0 * self.clearance_m * u / self.nu();
        (
            0.5 * self.density_kg_m3 * fr.factor(re, self.clearance_m) * u,
            u2,
        )
    }

    /// Zeroth-order derivatives at circumferential velocity `uc` (m/s) for axial velocity `w`:
    /// (dU/dz, dp/dz, rotor drag per unit area).
    fn zeroth_rhs(&self, omega: f64, w: f64, uc: f64) -> [f64; 3] {
        let rw = self.radius_m * omega;
        let (a_s, _) = self.shear(self.stator_friction, w, uc);
        let (a_r, _) = self.shear(self.rotor_friction, w, uc - rw);
        let c = self.clearance_m;
        [
            -(a_s * uc + a_r * (uc - rw)) / (self.density_kg_m3 * c * w),
            -(a_s + a_r) * w / c,
            a_r * (rw - uc),
        ]
    }

    /// Integrate the zeroth order at axial velocity `w`: the frictional pressure drop, the
    /// rotor drag integral and (optionally) the swirl profile.
    fn integrate_zeroth(&self, omega: f64, w: f64, profile: Option<&mut Vec<f64>>) -> [f64; 3] {
        let n = self.steps(omega, w);
        let dz = self.length_m / n as f64;
        let mut y = [self.inlet_swirl * self.radius_m * omega, 0.0, 0.0];
        let mut prof = profile;
        if let Some(p) = prof.as_deref_mut() {
            p.clear();
            p.push(y[0]);
        }
        for _ in 0..n {
            let f = |s: &[f64; 3]| self.zeroth_rhs(omega, w, s[0]);
            let add = |a: &[f64; 3], k: &[f64; 3], h: f64| {
                [a[0] + h * k[0], a[1] + h * k[1], a[2] + h * k[2]]
            };
            let k1 = f(&y);
            let k2 = f(&add(&y, &k1, dz / 2.0));
            let k3 = f(&add(&y, &k2, dz / 2.0));
            let k4 = f(&add(&y, &k3, dz));
            for i in 0..3 {
                y[i] += dz / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
            if let Some(p) = prof.as_deref_mut() {
                p.push(y[0]);
            }
        }
        [y[0], -y[1], y[2]]
    }

    /// Pressure drop the seal needs for axial velocity `w` (finite model), Pa.
    fn finite_drop(&self, omega: f64, w: f64) -> f64 {
        let rho = self.density_kg_m3;
        (1.0 + self.inlet_loss - self.exit_recovery) * rho * w * w / 2.0
            + self.integrate_zeroth(omega, w, None)[1]
    }

    /// Childs' short-seal friction coefficient λ at axial velocity `w`: Hirs' law with the
    /// fluid at half the rotor speed, `λ = n Ra^m (1 + (RΩ/2W)²)^{(1+m)/2}`.
    fn short_lambda(&self, omega: f64, w: f64) -> f64 {
        let (n, m) = self.short_law();
        let ra = 2.0 * self.clearance_m * w / self.nu();
        let s = self.radius_m * omega / w;
        n * ra.powf(m) * (1.0 + s * s / 4.0).powf((1.0 + m) / 2.0)
    }

    /// Hirs' n, m of the short-seal model ([`AnnularSeal::validate`] refuses other laws for
    /// it, so the Moody arm is never taken after validation).
    fn short_law(&self) -> (f64, f64) {
        match self.stator_friction {
            Friction::Hirs { n, m } => (n, m),
            Friction::Moody { .. } => (BLASIUS_N, BLASIUS_M),
        }
    }

    /// Solve `drop(W) = Δp` for W > 0 (drop increasing in W) by bracketing and the Illinois
    /// variant of regula falsi.
    fn solve_velocity(&self, drop: impl Fn(f64) -> f64) -> Result<f64, BearingError> {
        let dp = self.pressure_drop_pa();
        let g = |w: f64| drop(w) - dp;
        let mut hi = (2.0 * dp / self.density_kg_m3).sqrt();
        let mut g_hi = g(hi);
        let mut n = 0;
        while g_hi < 0.0 {
            hi *= 2.0;
            g_hi = g(hi);
            n += 1;
            if n > 60 {
                return Err(BearingError::invalid(
                    "pressure_drop",
                    "no leakage velocity balances the pressure drop",
                ));
            }
        }
        // lower end: halve from the upper one (a much too small W would make the swirl
        // equation stiff for no purpose)
        let mut lo = hi;
        let mut g_lo = g_hi;
        let mut n = 0;
        while g_lo.is_nan() || g_lo >= 0.0 {
            lo /= 2.0;
            g_lo = g(lo);
            n += 1;
            if n > 60 {
                return Err(BearingError::invalid(
                    "pressure_drop",
                    "no leakage velocity balances the pressure drop",
                ));
            }
        }
        let mut side = 0;
        for _ in 0..200 {
            let w = (lo * g_hi - hi * g_lo) / (g_hi - g_lo);
            let gw = g(w);
            if gw.abs() <= 1e-14 * dp || (hi - lo) <= 1e-15 * hi {
                return Ok(w);
            }
            if (gw > 0.0) == (g_hi > 0.0) {
                hi = w;
                g_hi = gw;
                if side == 1 {
                    g_lo /= 2.0;
                }
                side = 1;
            } else {
                lo = w;
                g_lo = gw;
                if side == -1 {
                    g_hi /= 2.0;
                }
                side = -1;
            }
        }
        Ok((lo * g_hi - hi * g_lo) / (g_hi - g_lo))
    }

    /// The zeroth-order flow at rotor speed `omega` (rad/s): leakage and swirl development.
    pub fn base_flow(&self, omega: f64) -> Result<BaseFlow, BearingError> {
        self.validate()?;
        Self::check_speed(omega)?;
        let (r, c, l, rho) = (
            self.radius_m,
            self.clearance_m,
            self.length_m,
            self.density_kg_m3,
        );
        let rw = r * omega;
        let nu = self.nu();
        let dp = self.pressure_drop_pa();
        let (w, swirl, torque) = match self.model {
            SealModel::Finite => {
                let w = self.solve_velocity(|w| self.finite_drop(omega, w))?;
                let mut prof = Vec::new();
                let y = self.integrate_zeroth(omega, w, Some(&mut prof));
                let swirl: Vec<f64> = if omega > 0.0 {
                    prof.iter().map(|u| u / rw).collect()
                } else {
                    vec![self.inlet_swirl; prof.len()]
                };
                (w, swirl, 2.0 * PI * r * r * y[2])
            }
            SealModel::Short => {
                let xi = self.inlet_loss;
                let w = self.solve_velocity(|w| {
                    let sigma = self.short_lambda(omega, w) * l / c;
                    (1.0 + xi + 2.0 * sigma) * rho * w * w / 2.0
                })?;
                // Childs' swirl development u(z) = 1/2 + (u0 − 1/2) exp(−a z/L)
                let sigma = self.short_lambda(omega, w) * l / c;
                let m0 = self.short_law().1;
                let s = rw / w;
                let a = sigma * (1.0 + (1.0 + m0) * s * s / (s * s + 4.0));
                let n = self.axial_steps.max(20);
                let swirl = (0..=n)
                    .map(|i| {
                        let z = i as f64 / n as f64;
                        0.5 + (self.inlet_swirl - 0.5) * (-a * z).exp()
                    })
                    .collect();
                // drag of the rotor with the fluid at half speed: τ = a_r RΩ/2
                let (a_r, _) = self.shear(self.rotor_friction, w, -rw / 2.0);
                (w, swirl, 2.0 * PI * r * r * l * a_r * rw / 2.0)
            }
        };
        let friction_drop = dp - (1.0 + self.inlet_loss - self.exit_recovery) * rho * w * w / 2.0;
        let lambda = friction_drop * c / (rho * w * w * l);
        Ok(BaseFlow {
            axial_velocity_m_s: w,
            flow_m3_s: 2.0 * PI * r * c * w,
            reynolds_axial: 2.0 * c * w / nu,
            reynolds_circumferential: 2.0 * c * rw / nu,
            friction_lambda: lambda,
            sigma: lambda * l / c,
            exit_swirl: *swirl.last().unwrap_or(&self.inlet_swirl),
            friction_torque_n_m: torque,
            z_m: {
                let n = swirl.len() - 1;
                (0..=n).map(|i| l * i as f64 / n as f64).collect()
            },
            swirl,
        })
    }

    /// First-order derivatives. `y = [ŵ, û, p̂, ∫p̂ dz]` for the film perturbation
    /// `ĥ = −forcing` (m) of a circular orbit of unit radius at whirl `wh`; `uc` is the
    /// zeroth-order circumferential velocity.
    fn first_rhs(
        &self,
        omega: f64,
        w: f64,
        wh: f64,
        uc: f64,
        y: &[C64; 4],
        forcing: f64,
    ) -> [C64; 4] {
        let (r, c, rho) = (self.radius_m, self.clearance_m, self.density_kg_m3);
        let i = C64::new(0.0, 1.0);
        let rw = r * omega;
        let hh = -forcing;
        let hc = hh / c;
        let [wt, ut, pt, _] = *y;
        let mut tz = C64::new(0.0, 0.0);
        let mut tt = C64::new(0.0, 0.0);
        let mut a_sum = 0.0;
        let mut av_sum = 0.0;
        for (fr, v) in [(self.stator_friction, uc), (self.rotor_friction, uc - rw)] {
            let (a, u2) = self.shear(fr, w, v);
            // δf/f = m_re (δu/u + δh/h) + m_h δh/h
            let re = 2.0 * c * u2.sqrt() / self.nu();
            let (_, m_re, m_h) = fr.local(re, c);
            let g = 1.0 + m_re;
            let mh = m_re + m_h;
            tz += a * (wt * (1.0 + g * w * w / u2) + ut * (g * w * v / u2) + mh * w * hc);
            tt += a * (ut * (1.0 + g * v * v / u2) + wt * (g * w * v / u2) + mh * v * hc);
            a_sum += a;
            av_sum += a * v;
        }
        let dp0 = -a_sum * w / c;
        let du0 = -av_sum / (rho * c * w);
        let of = uc / r - wh;
        let dw = -i / r * ut - i * hc * of;
        let dp = -(hh * dp0 + tz) / c - rho * (i * of * wt + w * dw);
        let du = (-(i * c / r) * pt - tt - rho * hh * w * du0 - rho * c * (i * of * ut + wt * du0))
            / (rho * c * w);
        [dw, du, dp, pt]
    }

    /// Finite-length impedance at whirl `wh` for the zeroth-order velocity `w`.
    fn finite_impedance(&self, omega: f64, w: f64, wh: f64) -> Impedance {
        let n = self.steps(omega, w);
        let dz = self.length_m / n as f64;
        let rho = self.density_kg_m3;
        let zero = C64::new(0.0, 0.0);
        // particular (forced, ŵ(0) = 0) and homogeneous (unforced, ŵ(0) = 1) solutions,
        // both with û(0) = 0 and the inlet-loss condition p̂(0) = −(1 + ξ) ρ W ŵ(0)
        let mut yp = [zero; 4];
        let mut yh = [
            C64::new(1.0, 0.0),
            zero,
            C64::new(-(1.0 + self.inlet_loss) * rho * w, 0.0),
            zero,
        ];
        let mut uc = self.inlet_swirl * self.radius_m * omega;
        type St = (f64, [C64; 4], [C64; 4]);
        let f = |s: &St| -> St {
            (
                self.zeroth_rhs(omega, w, s.0)[0],
                self.first_rhs(omega, w, wh, s.0, &s.1, 1.0),
                self.first_rhs(omega, w, wh, s.0, &s.2, 0.0),
            )
        };
        let add = |s: &St, k: &St, h: f64| -> St {
            let mut o = *s;
            o.0 += h * k.0;
            for j in 0..4 {
                o.1[j] += h * k.1[j];
                o.2[j] += h * k.2[j];
            }
            o
        };
        for _ in 0..n {
            let s: St = (uc, yp, yh);
            let k1 = f(&s);
            let k2 = f(&add(&s, &k1, dz / 2.0));
            let k3 = f(&add(&s, &k2, dz / 2.0));
            let k4 = f(&add(&s, &k3, dz));
            uc += dz / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0);
            for j in 0..4 {
                yp[j] += dz / 6.0 * (k1.1[j] + 2.0 * k2.1[j] + 2.0 * k3.1[j] + k4.1[j]);
                yh[j] += dz / 6.0 * (k1.2[j] + 2.0 * k2.2[j] + 2.0 * k3.2[j] + k4.2[j]);
            }
        }
        // exit: p̂(L) = −C_r ρ W ŵ(L)
        let cr = self.exit_recovery * rho * w;
        let gp = yp[2] + cr * yp[0];
        let gh = yh[2] + cr * yh[0];
        let s = -gp / gh;
        let integral = yp[3] + s * yh[3];
        // H = −F/r, F = F_x + i F_y at the instant the rotor is at (r, 0): F = −πR conj(∫p̂)
        let h = PI * self.radius_m * integral.conj();
        Impedance {
            whirl_rad_s: wh,
            direct_n_m: h.re,
            quadrature_n_m: h.im,
        }
    }

    /// The impedance at rotor speed `omega` and whirl frequencies `whirls` (rad/s; negative for
    /// backward whirl), for non-synchronous use. The short model evaluates its constant
    /// coefficients.
    pub fn impedances(&self, omega: f64, whirls: &[f64]) -> Result<Vec<Impedance>, BearingError> {
        if let Some(w) = whirls.iter().find(|w| !w.is_finite()) {
            return Err(BearingError::invalid(
                "whirl",
                format!("{w} rad/s is not a finite whirl frequency"),
            ));
        }
        match self.model {
            SealModel::Finite => {
                let base = self.base_flow(omega)?;
                Ok(whirls
                    .iter()
                    .map(|&wh| self.finite_impedance(omega, base.axial_velocity_m_s, wh))
                    .collect())
            }
            SealModel::Short => {
                let co = self.coefficients(omega)?;
                Ok(whirls.iter().map(|&wh| co.impedance(wh)).collect())
            }
        }
    }

    /// The impedance at rotor speed `omega` and one whirl frequency `whirl` (rad/s).
    pub fn impedance(&self, omega: f64, whirl: f64) -> Result<Impedance, BearingError> {
        Ok(self.impedances(omega, &[whirl])?[0])
    }

    /// The whirl frequencies of the fit: backward and forward whirl up to twice the speed,
    /// [−2Ω, 2Ω] with 2 [`FIT_POINTS`] − 1 points (the forward half [0, 2Ω] has
    /// [`FIT_POINTS`]): a rotor model uses the constants for its backward modes too; at Ω = 0
    /// (no preferred direction) the symmetric range [−2W/L, 2W/L] (W/L the inverse transit
    /// time) with [`FIT_POINTS`] points.
    pub fn fit_frequencies(omega: f64, base: &BaseFlow, length_m: f64) -> Vec<f64> {
        let n = FIT_POINTS;
        if omega > 0.0 {
            let m = 2 * n - 1;
            (0..m)
                .map(|k| 2.0 * omega * (2.0 * k as f64 / (m - 1) as f64 - 1.0))
                .collect()
        } else {
            let wt = 2.0 * base.axial_velocity_m_s / length_m;
            (0..n)
                .map(|k| wt * (2.0 * k as f64 / (n - 1) as f64 - 1.0))
                .collect()
        }
    }

    /// The coefficients at rotor speed `omega` (rad/s): the finite-length impedance fitted
    /// over [`AnnularSeal::fit_frequencies`], or Childs' short-seal closed forms.
    pub fn coefficients(&self, omega: f64) -> Result<SealCoefficients, BearingError> {
        let base = self.base_flow(omega)?;
        match self.model {
            SealModel::Short => Ok(self.short_coefficients(omega, base)),
            SealModel::Finite => {
                let ws = Self::fit_frequencies(omega, &base, self.length_m);
                let hs: Vec<Impedance> = ws
                    .iter()
                    .map(|&wh| self.finite_impedance(omega, base.axial_velocity_m_s, wh))
                    .collect();
                let scale = ws.iter().fold(0.0f64, |a, w| a.max(w.abs()));
                let re = lsq3(
                    &ws,
                    scale,
                    hs.iter().map(|h| h.direct_n_m),
                    [1.0, 1.0, -1.0],
                );
                let im = lsq3(
                    &ws,
                    scale,
                    hs.iter().map(|h| h.quadrature_n_m),
                    [-1.0, 1.0, 1.0],
                );
                let mut co = SealCoefficients {
                    speed_rad_s: omega,
                    k_direct: re[0],
                    c_cross: re[1],
                    m_direct: re[2],
                    k_cross: im[0],
                    c_direct: im[1],
                    m_cross: im[2],
                    fit_whirl_rad_s: ws.clone(),
                    fit_residual: 0.0,
                    base,
                };
                let hmax = hs
                    .iter()
                    .fold(0.0f64, |a, h| a.max(h.direct_n_m.hypot(h.quadrature_n_m)));
                let dmax = hs.iter().fold(0.0f64, |a, h| {
                    let f = co.impedance(h.whirl_rad_s);
                    a.max((h.direct_n_m - f.direct_n_m).hypot(h.quadrature_n_m - f.quadrature_n_m))
                });
                co.fit_residual = if hmax > 0.0 { dmax / hmax } else { 0.0 };
                Ok(co)
            }
        }
    }

    /// Childs' (1983) short-seal coefficients with his inlet-swirl terms (v₀ = u₀ − ½).
    fn short_coefficients(&self, omega: f64, base: BaseFlow) -> SealCoefficients {
        let w = base.axial_velocity_m_s;
        let (r, l, c) = (self.radius_m, self.length_m, self.clearance_m);
        let xi = self.inlet_loss;
        let m0 = self.short_law().1;
        let lambda = self.short_lambda(omega, w);
        let sigma = lambda * l / c;
        let s = r * omega / w; // 1/b
        let beta = s * s / (s * s + 4.0); // 1/(1 + 4b²)
        let bb = 1.0 + (1.0 + m0) * 4.0 / (s * s + 4.0); // 1 + 4b²β(1 + m0)
        let a = sigma * (1.0 + beta * (1.0 + m0));
        let e = (1.0 + xi) / (2.0 * (1.0 + xi + bb * sigma));
        let t = l / w;
        let wt = omega * t;
        let v0 = self.inlet_swirl - 0.5;
        let ea = (-a).exp();
        let den = 1.0 + xi + 2.0 * sigma;
        let mu3 = PI * r * self.pressure_drop_pa() / lambda;
        let k_t = 2.0 * sigma * sigma / den
            * (e * (1.0 - m0)
                - wt * wt / (4.0 * sigma)
                    * (0.5 * (1.0 / 6.0 + e)
                        + 2.0 * v0 / a
                            * ((e + 1.0 / (a * a)) * (1.0 - ea) - (0.5 + 1.0 / a) * ea)));
        let kc_t = sigma * sigma * wt / den
            * (e / sigma
                + bb / 2.0 * (1.0 / 6.0 + e)
                + 2.0 * v0 / a
                    * (e * bb + (1.0 / sigma - bb / a) * ((1.0 - ea) * (e + 0.5 + 1.0 / a) - 1.0)));
        let c_t = 2.0 * sigma * sigma / den * (e / sigma + bb / 2.0 * (1.0 / 6.0 + e));
        let cc_t = 2.0 * sigma * wt / den
            * (0.5 * (1.0 / 6.0 + e)
                + v0 / a * ((1.0 - ea) * (e + 0.5 + 1.0 / (a * a)) - (0.5 + ea / a)));
        let m_t = sigma * (1.0 / 6.0 + e) / den;
        SealCoefficients {
            speed_rad_s: omega,
            k_direct: mu3 * k_t,
            k_cross: mu3 * kc_t,
            c_direct: mu3 * t * c_t,
            c_cross: mu3 * t * cc_t,
            m_direct: mu3 * t * t * m_t,
            m_cross: 0.0,
            fit_whirl_rad_s: Vec::new(),
            fit_residual: 0.0,
            base,
        }
    }

    /// The seal at rotor speed `omega` (rad/s) as an operating point: K, C, M in the rotor
    /// frame, leakage as `flow_m3_s`, the inlet pressure as the peak pressure, the rotor drag
    /// torque, and the film Reynolds number ρΩRc/μ with the Taylor limit (the bulk-flow model
    /// assumes turbulent flow: well above the limit).
    pub fn operating_point(&self, omega: f64) -> Result<OperatingPoint, BearingError> {
        let co = self.coefficients(omega)?;
        let [k, c, m] = co.matrices();
        let mut warnings = Vec::new();
        let re_wall = self.min_wall_reynolds(omega, &co.base);
        if re_wall < MIN_TURBULENT_REYNOLDS {
            warnings.push(rotorlab_core::Warning::new(
                "seal_laminar",
                format!(
                    "the seal flow is not turbulent at {} rpm: axial Reynolds number 2cW/nu = {}, circumferential 2cR*Omega/nu = {}, the smallest of the friction law (2c|u|/nu relative to a wall) {} < {MIN_TURBULENT_REYNOLDS}; the Hirs/Moody bulk-flow model is for turbulent flow, so the leakage and coefficients are doubtful (docs/seals.md)",
                    crate::num(crate::clean_rpm(omega * 30.0 / PI)),
                    crate::num(co.base.reynolds_axial),
                    crate::num(co.base.reynolds_circumferential),
                    crate::num(re_wall)
                ),
            ));
        }
        let (re, limit) = crate::film_reynolds(
            self.density_kg_m3,
            omega,
            self.radius_m,
            self.clearance_m,
            self.viscosity_pa_s,
        );
        Ok(OperatingPoint {
            eccentricity_ratio: Some(0.0),
            min_film_m: Some(self.clearance_m),
            max_pressure_pa: Some(self.inlet_pressure_pa),
            flow_m3_s: Some(co.base.flow_m3_s),
            friction_torque_n_m: Some(co.base.friction_torque_n_m),
            friction_power_w: Some(co.base.friction_torque_n_m * omega),
            reynolds_number: Some(re),
            reynolds_limit: Some(limit),
            k,
            c,
            m,
            impedance_fit_residual: Some(co.fit_residual),
            warnings,
            ..OperatingPoint::at_speed(omega)
        })
    }

    /// The smallest Reynolds number `2c|u|/ν` of the wall friction, `u` the bulk velocity
    /// relative to the rotor or the stator (axial W and the circumferential velocity), at the
    /// inlet and the exit of the zeroth-order flow `base` at speed `omega` (rad/s).
    pub fn min_wall_reynolds(&self, omega: f64, base: &BaseFlow) -> f64 {
        let rw = self.radius_m * omega;
        let w = base.axial_velocity_m_s;
        let ends = [
            base.swirl.first().copied().unwrap_or(self.inlet_swirl),
            base.exit_swirl,
        ];
        ends.iter()
            .flat_map(|u| [u * rw, u * rw - rw])
            .map(|v| 2.0 * self.clearance_m * w.hypot(v) / self.nu())
            .fold(f64::INFINITY, f64::min)
    }
}

/// Least squares `y ≈ s0 p0 + s1 p1 ω + s2 p2 ω²` (signs `s`), columns scaled by `scale`.
fn lsq3(ws: &[f64], scale: f64, ys: impl Iterator<Item = f64>, s: [f64; 3]) -> [f64; 3] {
    let sc = if scale > 0.0 { scale } else { 1.0 };
    let mut a = [[0.0; 3]; 3];
    let mut b = [0.0; 3];
    for (&w, y) in ws.iter().zip(ys) {
        let x = w / sc;
        let row = [s[0], s[1] * x, s[2] * x * x];
        for i in 0..3 {
            for j in 0..3 {
                a[i][j] += row[i] * row[j];
            }
            b[i] += row[i] * y;
        }
    }
    let p = solve3(a, b);
    [p[0], p[1] / sc, p[2] / (sc * sc)]
}

/// Solve a symmetric positive-definite 3×3 system (Gaussian elimination, partial pivoting).
fn solve3(mut a: [[f64; 3]; 3], mut b: [f64; 3]) -> [f64; 3] {
    for col in 0..3 {
        let piv = (col..3)
            .max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))
            .unwrap_or(col);
        a.swap(col, piv);
        b.swap(col, piv);
        for row in col + 1..3 {
            let f = a[row][col] / a[col][col];
            let pivot_row = a[col];
            for (v, p) in a[row].iter_mut().zip(pivot_row).skip(col) {
                *v -= f * p;
            }
            b[row] -= f * b[col];
        }
    }
    let mut x = [0.0; 3];
    for row in (0..3).rev() {
        let mut v = b[row];
        for k in row + 1..3 {
            v -= a[row][k] * x[k];
        }
        x[row] = v / a[row][row];
    }
    x
}

// ----------------------------------------------------------------------------------------
// definition files

/// Default inlet loss coefficient of a definition file (Childs' examples use 0.1; a sharp
/// edged inlet is nearer 0.5).
pub const DEFAULT_INLET_LOSS: f64 = 0.1;
/// Default inlet swirl ratio of a definition file: fluid at half the rotor speed (no
/// anti-swirl device; the classical short-seal assumption).
pub const DEFAULT_INLET_SWIRL: f64 = 0.5;
/// Default RK4 steps along the seal.
pub const DEFAULT_AXIAL_STEPS: usize = 400;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSeal {
    #[serde(rename = "type")]
    kind: String,
    #[allow(dead_code)]
    name: Option<String>,
    diameter: Option<Value>,
    radius: Option<Value>,
    length: Value,
    clearance: Value,
    density: Value,
    viscosity: Value,
    inlet_pressure: Option<Value>,
    exit_pressure: Option<Value>,
    pressure_drop: Option<Value>,
    inlet_loss: Option<f64>,
    inlet_swirl: Option<f64>,
    friction: Option<RawFriction>,
    model: Option<String>,
    recovery: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawFriction {
    law: Option<String>,
    n: Option<f64>,
    m: Option<f64>,
    roughness: Option<Value>,
    rotor: Option<RawLaw>,
    stator: Option<RawLaw>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawLaw {
    law: Option<String>,
    n: Option<f64>,
    m: Option<f64>,
    roughness: Option<Value>,
}

impl RawLaw {
    /// The law: `law = "hirs"` (default; n, m default to Blasius') or `law = "moody"` with
    /// `roughness` (default 0, smooth); `field` names errors.
    fn law(&self, field: &str) -> Result<Friction, BearingError> {
        let err = |m: String| BearingError::invalid(field, m);
        let law = match self.law.as_deref() {
            Some(l) => l.to_string(),
            None if self.roughness.is_some() => {
                return Err(err(
                    "a roughness needs law = \"moody\" (Hirs' law takes n and m)".into(),
                ));
            }
            None => "hirs".into(),
        };
        match law.as_str() {
            "hirs" | "blasius" => {
                if self.roughness.is_some() {
                    return Err(err(format!(
                        "law = \"{law}\" takes n and m, not a roughness; use law = \"moody\""
                    )));
                }
                Ok(Friction::Hirs {
                    n: self.n.unwrap_or(BLASIUS_N),
                    m: self.m.unwrap_or(BLASIUS_M),
                })
            }
            "moody" => {
                if self.n.is_some() || self.m.is_some() {
                    return Err(err("law = \"moody\" takes a roughness, not n and m".into()));
                }
                let e = match &self.roughness {
                    Some(v) => v
                        .si(Quantity::Length, "roughness")
                        .map_err(|e| err(e.to_string()))?,
                    None => 0.0,
                };
                Ok(Friction::Moody { roughness_m: e })
            }
            other => Err(err(format!(
                "unknown friction law '{other}'; expected \"hirs\" (n, m) or \"moody\" (roughness)"
            ))),
        }
    }
}

/// Parse a seal definition (`type = "seal"`) from a TOML table; `file` names errors.
///
/// Keys: `type = "seal"`, `name` (accepted, read by the caller), `diameter` or `radius`,
/// `length`, `clearance`, `density`, `viscosity`, and two of `inlet_pressure`,
/// `exit_pressure`, `pressure_drop` (with only `pressure_drop` the exit is at 0 Pa gauge);
/// optional `inlet_loss` (default [`DEFAULT_INLET_LOSS`]), `inlet_swirl` (default
/// [`DEFAULT_INLET_SWIRL`]), `friction = { n = 0.079, m = -0.25 }` (Hirs' law on both
/// surfaces; default [`Friction::BLASIUS`]), `friction = { law = "moody", roughness = "2 um" }`
/// ([`Friction::Moody`]) or one law per surface `friction = { rotor = { .. }, stator = { .. } }`,
/// `model = "finite"` (default) or `"short"`, `recovery` (exit pressure recovery, default 0).
pub fn parse(table: &toml::Table, file: &str) -> Result<AnnularSeal, BearingError> {
    let raw: RawSeal = crate::file::from_table(table, file)?;
    let err = |f: &str, m: String| BearingError::invalid(format!("{file}: {f}"), m);
    if raw.kind != "seal" {
        return Err(err(
            "type",
            format!("'{}' is not a seal; expected type = \"seal\"", raw.kind),
        ));
    }
    let si = |v: &Value, q: Quantity, f: &str| {
        v.si(q, f)
            .map_err(|e| BearingError::invalid(format!("{file}: {f}"), e.message()))
    };
    let radius = match (&raw.diameter, &raw.radius) {
        (Some(d), None) => si(d, Quantity::Length, "diameter")? / 2.0,
        (None, Some(r)) => si(r, Quantity::Length, "radius")?,
        _ => {
            return Err(err(
                "diameter",
                "give either 'diameter' or 'radius' of the rotor".into(),
            ));
        }
    };
    let p = |v: &Option<Value>, f: &str| -> Result<Option<f64>, BearingError> {
        v.as_ref().map(|v| si(v, Quantity::Pressure, f)).transpose()
    };
    let (pin, pout, pdrop) = (
        p(&raw.inlet_pressure, "inlet_pressure")?,
        p(&raw.exit_pressure, "exit_pressure")?,
        p(&raw.pressure_drop, "pressure_drop")?,
    );
    let (inlet, exit) = match (pin, pout, pdrop) {
        (Some(i), Some(e), None) => (i, e),
        (None, e, Some(d)) => (e.unwrap_or(0.0) + d, e.unwrap_or(0.0)),
        (Some(i), None, Some(d)) => (i, i - d),
        (Some(_), Some(_), Some(_)) => {
            return Err(err(
                "pressure_drop",
                "give two of inlet_pressure, exit_pressure and pressure_drop, not all three".into(),
            ));
        }
        _ => {
            return Err(err(
                "pressure_drop",
                "give inlet_pressure and exit_pressure, or pressure_drop".into(),
            ));
        }
    };
    let (rotor_friction, stator_friction) = match &raw.friction {
        None => (Friction::BLASIUS, Friction::BLASIUS),
        Some(f) => {
            let both = RawLaw {
                law: f.law.clone(),
                n: f.n,
                m: f.m,
                roughness: f.roughness.clone(),
            };
            let any_both =
                f.law.is_some() || f.n.is_some() || f.m.is_some() || f.roughness.is_some();
            match (&f.rotor, &f.stator) {
                (None, None) => {
                    let law = both.law(&format!("{file}: friction"))?;
                    (law, law)
                }
                (Some(r), Some(s)) if !any_both => (
                    r.law(&format!("{file}: friction.rotor"))?,
                    s.law(&format!("{file}: friction.stator"))?,
                ),
                _ => {
                    return Err(err(
                        "friction",
                        "give one law for both surfaces (friction = { n = .., m = .. } or { law = \"moody\", roughness = \"2 um\" }) or one per surface (friction = { rotor = { .. }, stator = { .. } })".into(),
                    ));
                }
            }
        }
    };
    let model = match raw.model.as_deref() {
        None | Some("finite") => SealModel::Finite,
        Some("short") => SealModel::Short,
        Some(m) => {
            return Err(err(
                "model",
                format!("unknown seal model '{m}'; expected \"finite\" or \"short\""),
            ));
        }
    };
    let seal = AnnularSeal {
        radius_m: radius,
        length_m: si(&raw.length, Quantity::Length, "length")?,
        clearance_m: si(&raw.clearance, Quantity::Length, "clearance")?,
        density_kg_m3: si(&raw.density, Quantity::Density, "density")?,
        viscosity_pa_s: si(&raw.viscosity, Quantity::Viscosity, "viscosity")?,
        inlet_pressure_pa: inlet,
        exit_pressure_pa: exit,
        inlet_loss: raw.inlet_loss.unwrap_or(DEFAULT_INLET_LOSS),
        inlet_swirl: raw.inlet_swirl.unwrap_or(DEFAULT_INLET_SWIRL),
        exit_recovery: raw.recovery.unwrap_or(0.0),
        rotor_friction,
        stator_friction,
        model,
        axial_steps: DEFAULT_AXIAL_STEPS,
    };
    seal.validate().map_err(|e| match e {
        BearingError::Invalid { field, message } => {
            BearingError::invalid(format!("{file}: {field}"), message)
        }
        e => e,
    })?;
    Ok(seal)
}

/// Parse a seal definition from TOML text: the name (the `name` key, else the file stem)
/// and the seal.
pub fn parse_str(text: &str, file: &str) -> Result<(String, AnnularSeal), BearingError> {
    let table: toml::Table = toml::from_str(text).map_err(|e| BearingError::File {
        file: file.into(),
        message: e.to_string(),
    })?;
    let seal = parse(&table, file)?;
    let name = match table.get("name") {
        Some(toml::Value::String(s)) => s.clone(),
        _ => std::path::Path::new(file)
            .file_stem()
            .map(|s| s.to_string_lossy().to_string())
            .unwrap_or_else(|| "seal".into()),
    };
    Ok((name, seal))
}

//! Gas labyrinth seals (see-through, teeth on the rotor or on the stator, centred rotor):
//! leakage, cavity pressures and swirl, and the rotordynamic coefficients K, k, C, c from the
//! one-control-volume bulk-flow model of Childs & Scharrer (D. W. Childs and J. K. Scharrer,
//! "An Iwatsubo-based solution for labyrinth seals: comparison to experimental results",
//! ASME J. Eng. Gas Turbines Power 108 (1986) 325–331; Childs, Turbomachinery
//! Rotordynamics, 1993, ch. 5). docs/seals.md has the equations, the assumptions, what is not
//! covered and the validation.
//!
//! Zeroth order (per unit circumference, `N` teeth, cavities 1 … N−1 between them, station 0
//! the inlet plenum, station N the exit plenum; ideal gas, every cavity at the inlet
//! temperature T):
//!
//! - leakage through tooth i by Neumann's equation
//!   `ṁ = μ1 μ2 c √((P_{i−1}² − P_i²)/(R T))`, Chaplygin's flow coefficient
//!   `μ1 = π/(π + 2 − 5 s + 2 s²)`, `s = (P_{i−1}/P_i)^{(γ−1)/γ} − 1`, Vermes' kinetic-energy
//!   carry-over coefficient `μ2 = √(N/(N(1−j) + j))`, `j = 1 − (1 + 16.6 c/L)^{−2}` (μ2 = 1
//!   at the first tooth, fed from a plenum); if the last tooth's pressure ratio falls below
//!   the critical ratio `(2/(γ+1))^{γ/(γ−1)}` it chokes and passes Fliegner's flux
//!   `ṁ = C_F μ2 c P_{N−1}/√(R T)`, `C_F = μ1* √(γ (2/(γ+1))^{(γ+1)/(γ−1)})` (0.510 for air,
//!   Childs' value; μ1* is Chaplygin's coefficient at the critical ratio);
//! - the circumferential momentum of cavity i:
//!   `ṁ (V_i − V_{i−1}) = L (a_r τ_r − a_s τ_s)`, `V_0 = u0 R Ω` (pre-swirl), wall shear
//!   `τ = ½ ρ n u|u| (|u| D_h/ν)^m` (Blasius/Yamada n = 0.079, m = −0.25 by default), `u` the
//!   velocity relative to the wall, `D_h = 2 (B + c) L/(B + c + L)`, and the wetted-length
//!   ratios `a = (2B + L)/L` on the toothed surface, 1 on the smooth one.
//!
//! First order: a centred rotor whirling on a circular orbit of frequency ω; the clearance,
//! cavity pressures and swirl velocities are perturbed as `Re{x̂ e^{i(θ − ωt)}}` and the
//! linearised continuity and circumferential momentum equations of every cavity are solved
//! as one complex linear system (Childs & Scharrer's equations; the flow coefficient μ1 held
//! at its zeroth-order value). The integrated pressure gives the impedance
//! `H(ω) = −F_r/r + i(−F_t/r)` ([`Impedance`], as for liquid seals), and from the forward and
//! backward whirl at the same |ω| the frequency-dependent coefficients
//! `Z_d = (H(ω) + conj H(−ω))/2 = K(ω) + iωC(ω)`, `Z_c = i(H(ω) − conj H(−ω))/2 = k(ω) + iωc(ω)`.
//! [`LabyrinthSeal::coefficients`] evaluates them at synchronous whirl ω = Ω (Childs &
//! Scharrer's and ROSS's practice); the rotor model's whirl tables use them at every ω.
//!
//! Frame and signs as for liquid seals (src/seal.rs): `F = −K q − C q'`, `K = [[K, k], [−k,
//! K]]`, `C = [[C, c], [−c, C]]`, k > 0 destabilising (forward); no added mass (gas).

use crate::seal::Impedance;
use crate::{BearingError, OperatingPoint};
use num_complex::Complex64 as C64;
use rotorlab_core::units::{Quantity, Value};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Which surface carries the teeth (the other one is smooth).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum TeethOn {
    /// teeth on the rotor, smooth stator
    Rotor,
    /// teeth on the stator, smooth rotor
    Stator,
}

/// Hirs-type wall friction `f = n Re^m` on `Re = |u| D_h/ν` (Fanning-type: `τ = ½ ρ f u²`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct WallFriction {
    /// coefficient n (> 0)
    pub n: f64,
    /// exponent m (in (−1, 0])
    pub m: f64,
}

impl WallFriction {
    /// Childs & Scharrer's smooth-wall (Blasius/Yamada) law, n = 0.079, m = −0.25.
    pub const BLASIUS: WallFriction = WallFriction { n: 0.079, m: -0.25 };
}

/// Dynamic viscosity of the gas.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "law", rename_all = "lowercase")]
pub enum GasViscosity {
    /// a constant viscosity, Pa·s
    Constant {
        /// μ, Pa·s
        viscosity_pa_s: f64,
    },
    /// Sutherland's law `μ = μ_ref (T/T_ref)^{3/2} (T_ref + S)/(T + S)`
    Sutherland {
        /// μ_ref at T_ref, Pa·s
        viscosity_pa_s: f64,
        /// T_ref, K
        temperature_k: f64,
        /// Sutherland's constant S, K
        constant_k: f64,
    },
}

impl GasViscosity {
    /// Viscosity at temperature `t` (K), Pa·s.
    pub fn at(&self, t: f64) -> f64 {
        match *self {
            GasViscosity::Constant { viscosity_pa_s } => viscosity_pa_s,
            GasViscosity::Sutherland {
                viscosity_pa_s,
                temperature_k: t0,
                constant_k: s,
            } => viscosity_pa_s * (t / t0).powf(1.5) * (t0 + s) / (t + s),
        }
    }
}

/// An ideal gas.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Gas {
    /// specific gas constant R, J/(kg·K)
    pub gas_constant_j_kg_k: f64,
    /// ratio of specific heats γ (> 1)
    pub gamma: f64,
    /// dynamic viscosity
    pub viscosity: GasViscosity,
}

impl Gas {
    /// Dry air: R = 287.05 J/(kg·K), γ = 1.4, Sutherland's law with μ = 1.716e-5 Pa·s at
    /// 273.15 K and S = 110.4 K (White, Viscous Fluid Flow, table 1-2).
    pub const AIR: Gas = Gas {
        gas_constant_j_kg_k: 287.05,
        gamma: 1.4,
        viscosity: GasViscosity::Sutherland {
            viscosity_pa_s: 1.716e-5,
            temperature_k: 273.15,
            constant_k: 110.4,
        },
    };
}

/// A see-through gas labyrinth seal with a centred rotor.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LabyrinthSeal {
    /// rotor (shaft) radius R at the tooth tips' clearance, m
    pub radius_m: f64,
    /// radial clearance c under the tooth tips, m
    pub clearance_m: f64,
    /// number of teeth N (≥ 1; N − 1 cavities)
    pub teeth: usize,
    /// tooth pitch L (axial length of a cavity), m
    pub pitch_m: f64,
    /// tooth height B, m
    pub tooth_height_m: f64,
    /// which surface carries the teeth
    pub teeth_on: TeethOn,
    /// upstream plenum pressure, Pa (absolute)
    pub inlet_pressure_pa: f64,
    /// downstream plenum pressure, Pa (absolute, > 0, below the inlet pressure)
    pub exit_pressure_pa: f64,
    /// inlet (and cavity) temperature, K
    pub inlet_temperature_k: f64,
    /// pre-swirl ratio u0: circumferential gas velocity entering the first cavity over RΩ
    /// (negative: against the rotation)
    pub inlet_swirl: f64,
    /// the gas
    pub gas: Gas,
    /// friction law of the rotor surface
    pub rotor_friction: WallFriction,
    /// friction law of the stator surface
    pub stator_friction: WallFriction,
    /// kinetic-energy carry-over coefficient μ2 of teeth 2 … N; `None`: Vermes' value
    pub carry_over: Option<f64>,
}

/// The zeroth-order flow.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LabyrinthFlow {
    /// rotor speed Ω, rad/s
    pub speed_rad_s: f64,
    /// leakage, kg/s (mass flux × 2π(R + c/2), the area of the annular gap over c)
    pub leakage_kg_s: f64,
    /// mass flux per unit circumference ṁ, kg/(s·m)
    pub mass_flux_kg_s_m: f64,
    /// pressures at stations 0 (inlet) … N (exit), Pa
    pub pressures_pa: Vec<f64>,
    /// circumferential velocity at stations 0 (the pre-swirl) … N−1, m/s
    pub swirl_m_s: Vec<f64>,
    /// mass flux through teeth 1 … N recomputed from the pressures, kg/(s·m)
    pub tooth_flux_kg_s_m: Vec<f64>,
    /// Chaplygin's flow coefficient μ1 of teeth 1 … N
    pub flow_coefficients: Vec<f64>,
    /// kinetic-energy carry-over coefficient μ2 of teeth 2 … N
    pub carry_over: f64,
    /// whether the last tooth is choked (Fliegner's formula)
    pub choked: bool,
    /// teeth 1 … N−1 whose pressure ratio P_i/P_{i−1} is below the critical ratio: they
    /// would be sonic, which the model (choking checked at the last tooth only, as Childs &
    /// Scharrer) does not represent; the result is doubtful when this is not empty
    pub subcritical_teeth: Vec<usize>,
    /// viscous drag torque of the cavities on the rotor, N·m
    pub friction_torque_n_m: f64,
}

/// The coefficients at one speed and whirl frequency.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LabyrinthCoefficients {
    /// rotor speed Ω, rad/s
    pub speed_rad_s: f64,
    /// whirl frequency ω at which they are evaluated, rad/s
    pub whirl_rad_s: f64,
    /// direct stiffness K, N/m
    pub k_direct: f64,
    /// cross-coupled stiffness k, N/m (> 0 destabilising)
    pub k_cross: f64,
    /// direct damping C, N·s/m
    pub c_direct: f64,
    /// cross-coupled damping c, N·s/m
    pub c_cross: f64,
    /// the zeroth-order flow
    pub flow: LabyrinthFlow,
}

impl LabyrinthCoefficients {
    /// `[K, C]` in the rotor frame.
    pub fn matrices(&self) -> [[[f64; 2]; 2]; 2] {
        let skew = |d: f64, x: f64| [[d, x], [-x, d]];
        [
            skew(self.k_direct, self.k_cross),
            skew(self.c_direct, self.c_cross),
        ]
    }
}

/// The zeroth-order quantities the first-order system needs, per cavity.
struct Base {
    flow: LabyrinthFlow,
    /// density per cavity station 0..=N, kg/m³
    rho: Vec<f64>,
    /// kinematic viscosity per station, m²/s
    nu: Vec<f64>,
}

/// Largest number of teeth (the first-order system is solved densely: 2(N − 1) unknowns).
pub const MAX_TEETH: usize = 200;

/// Largest pressure ratio P_{i−1}/P_i over which Chaplygin's coefficient (and so the flux)
/// is monotone: s = 1.25.
const S_MAX: f64 = 1.25;

impl LabyrinthSeal {
    fn g(&self) -> f64 {
        (self.gas.gamma - 1.0) / self.gas.gamma
    }

    fn rt(&self) -> f64 {
        self.gas.gas_constant_j_kg_k * self.inlet_temperature_k
    }

    /// Chaplygin's flow coefficient at the pressure ratio `x = P_i/P_{i−1}`.
    pub fn flow_coefficient(&self, x: f64) -> f64 {
        let s = x.powf(-self.g()) - 1.0;
        PI / (PI + 2.0 - 5.0 * s + 2.0 * s * s)
    }

    /// `μ1(x) √(1 − x²)`: the dimensionless Neumann flux of a tooth at ratio x.
    fn phi(&self, x: f64) -> f64 {
        self.flow_coefficient(x) * (1.0 - x * x).max(0.0).sqrt()
    }

    /// Critical pressure ratio `(2/(γ+1))^{γ/(γ−1)}` of the last tooth.
    pub fn critical_ratio(&self) -> f64 {
        let g = self.gas.gamma;
        (2.0 / (g + 1.0)).powf(g / (g - 1.0))
    }

    /// Fliegner's coefficient C_F of the choked last tooth (0.510 for γ = 1.4).
    pub fn fliegner_coefficient(&self) -> f64 {
        let g = self.gas.gamma;
        self.flow_coefficient(self.critical_ratio())
            * (g * (2.0 / (g + 1.0)).powf((g + 1.0) / (g - 1.0))).sqrt()
    }

    /// The carry-over coefficient μ2 of teeth 2 … N: the given value or Vermes'
    /// `√(N/(N(1−j) + j))`, `j = 1 − (1 + 16.6 c/L)^{−2}`.
    pub fn carry_over_coefficient(&self) -> f64 {
        if let Some(m) = self.carry_over {
            return m;
        }
        let n = self.teeth as f64;
        let j = 1.0 - (1.0 + 16.6 * self.clearance_m / self.pitch_m).powi(-2);
        (n / (n * (1.0 - j) + j)).sqrt()
    }

    /// Wetted-length ratios (a_r, a_s) of rotor and stator.
    fn area_ratios(&self) -> (f64, f64) {
        let a = (2.0 * self.tooth_height_m + self.pitch_m) / self.pitch_m;
        match self.teeth_on {
            TeethOn::Rotor => (a, 1.0),
            TeethOn::Stator => (1.0, a),
        }
    }

    fn hydraulic_diameter(&self) -> f64 {
        let h = self.tooth_height_m + self.clearance_m;
        2.0 * h * self.pitch_m / (h + self.pitch_m)
    }

    /// Check the inputs; errors name the field.
    pub fn validate(&self) -> Result<(), BearingError> {
        if !(1..=MAX_TEETH).contains(&self.teeth) {
            return Err(BearingError::invalid(
                "teeth",
                format!(
                    "{} must be between 1 and {MAX_TEETH} (number of teeth)",
                    self.teeth
                ),
            ));
        }
        crate::check_positive(&[
            (self.radius_m, "radius"),
            (self.clearance_m, "clearance"),
            (self.pitch_m, "pitch"),
            (self.tooth_height_m, "tooth_height"),
        ])?;
        crate::check_clearance(self.clearance_m, self.radius_m)?;
        let t = self.inlet_temperature_k;
        if !(t.is_finite() && t > 0.0) {
            return Err(BearingError::invalid(
                "inlet_temperature",
                format!("{t} K must be an absolute temperature > 0 K"),
            ));
        }
        let (pi, pe) = (self.inlet_pressure_pa, self.exit_pressure_pa);
        if !(pe.is_finite() && pe > 0.0) {
            return Err(BearingError::invalid(
                "exit_pressure",
                format!("{pe} Pa must be an absolute pressure > 0"),
            ));
        }
        if !(pi.is_finite() && pi > pe) {
            return Err(BearingError::invalid(
                "inlet_pressure",
                format!(
                    "{pi} Pa must be above the exit pressure {pe} Pa: the seal leaks from the inlet to the exit"
                ),
            ));
        }
        let u0 = self.inlet_swirl;
        if !(u0.is_finite() && (-1.0..=1.0).contains(&u0)) {
            return Err(BearingError::invalid(
                "inlet_swirl",
                format!(
                    "{u0} is outside [-1, 1]: it is the gas's circumferential velocity entering the first cavity over the rotor surface speed RΩ"
                ),
            ));
        }
        let r = self.gas.gas_constant_j_kg_k;
        if !(r.is_finite() && r > 0.0) {
            return Err(BearingError::invalid(
                "gas.gas_constant",
                format!("{r} J/(kg*K) must be > 0 (287 for air)"),
            ));
        }
        let g = self.gas.gamma;
        if !(g.is_finite() && g > 1.0 && g <= 5.0 / 3.0) {
            return Err(BearingError::invalid(
                "gas.gamma",
                format!("{g} must be a ratio of specific heats in (1, 5/3] (1.4 for air)"),
            ));
        }
        match self.gas.viscosity {
            GasViscosity::Constant { viscosity_pa_s: m } => {
                if !(m.is_finite() && m > 0.0) {
                    return Err(BearingError::invalid(
                        "gas.viscosity",
                        format!("{m} Pa*s must be > 0"),
                    ));
                }
            }
            GasViscosity::Sutherland {
                viscosity_pa_s: m,
                temperature_k: t0,
                constant_k: s,
            } => {
                for (v, f) in [
                    (m, "gas.sutherland.viscosity"),
                    (t0, "gas.sutherland.temperature"),
                ] {
                    if !(v.is_finite() && v > 0.0) {
                        return Err(BearingError::invalid(f, format!("{v} must be > 0")));
                    }
                }
                if !(s.is_finite() && s >= 0.0) {
                    return Err(BearingError::invalid(
                        "gas.sutherland.constant",
                        format!("{s} K must be >= 0 (110.4 K for air)"),
                    ));
                }
            }
        }
        for (fr, f) in [
            (self.rotor_friction, "friction.rotor"),
            (self.stator_friction, "friction.stator"),
        ] {
            if !(fr.n.is_finite() && fr.n > 0.0) {
                return Err(BearingError::invalid(
                    format!("{f}.n"),
                    format!("{} must be > 0 (0.079)", fr.n),
                ));
            }
            if !(fr.m.is_finite() && fr.m > -1.0 && fr.m <= 0.0) {
                return Err(BearingError::invalid(
                    format!("{f}.m"),
                    format!("{} must be in (-1, 0] (-0.25)", fr.m),
                ));
            }
        }
        if let Some(m) = self.carry_over
            && !(m.is_finite() && m >= 1.0)
        {
            return Err(BearingError::invalid(
                "carry_over",
                format!("{m} must be >= 1 (1: no kinetic energy carried over)"),
            ));
        }
        Ok(())
    }

    /// The pressure ratio `x = P_i/P_{i−1}` at which a tooth passes the dimensionless flux
    /// `target = ṁ √(RT)/(μ2 c P_{i−1})`; `None` if it cannot (the flux is too large).
    fn tooth_ratio(&self, target: f64) -> Option<f64> {
        let x_min = (1.0 + S_MAX).powf(-1.0 / self.g());
        if target > self.phi(x_min) {
            return None;
        }
        // φ decreases from φ(x_min) to 0 at x = 1
        Some(decreasing_root(|x| self.phi(x) - target, x_min, 1.0))
    }

    /// March the pressures from the inlet through the first `teeth` teeth at mass flux `m`;
    /// `None` if a tooth cannot pass it.
    fn march(&self, m: f64, teeth: usize, mu2: f64) -> Option<Vec<f64>> {
        let k = self.rt().sqrt() / self.clearance_m;
        let mut p = Vec::with_capacity(teeth + 1);
        p.push(self.inlet_pressure_pa);
        for i in 0..teeth {
            let carry = if i == 0 { 1.0 } else { mu2 };
            let prev = p[i];
            let x = self.tooth_ratio(m * k / (carry * prev))?;
            p.push(x * prev);
        }
        Some(p)
    }

    /// The zeroth-order flow at rotor speed `omega` (rad/s).
    pub fn flow(&self, omega: f64) -> Result<LabyrinthFlow, BearingError> {
        Ok(self.base(omega)?.flow)
    }

    fn base(&self, omega: f64) -> Result<Base, BearingError> {
        self.validate()?;
        if !omega.is_finite() {
            return Err(BearingError::invalid(
                "speed",
                format!("{omega} rad/s is not a finite speed"),
            ));
        }
        let n = self.teeth;
        let mu2 = self.carry_over_coefficient();
        let (p0, pe) = (self.inlet_pressure_pa, self.exit_pressure_pa);
        let srt = self.rt().sqrt();
        let c = self.clearance_m;
        // unchoked: the mass flux for which the march ends at the exit pressure
        let hi = self.phi((pe / p0).max((1.0 + S_MAX).powf(-1.0 / self.g()))) * c * p0 / srt;
        let m_un = decreasing_root_opt(
            |m| self.march(m, n, mu2).map(|p| p[n] - pe),
            0.0,
            hi,
            p0 - pe,
        );
        let p_un = self.march(m_un, n, mu2).unwrap_or_else(|| vec![p0; n + 1]);
        let last_carry = if n == 1 { 1.0 } else { mu2 };
        let choked = pe / p_un[n - 1] < self.critical_ratio();
        let (m, mut p) = if choked {
            let cf = self.fliegner_coefficient() * last_carry * c / srt;
            let hi = cf * p0;
            let m = decreasing_root_opt(
                |m| self.march(m, n - 1, mu2).map(|p| cf * p[n - 1] - m),
                0.0,
                hi,
                hi,
            );
            let p = self
                .march(m, n - 1, mu2)
                .unwrap_or_else(|| vec![p0; n.max(1)]);
            (m, p)
        } else {
            (m_un, p_un)
        };
        p.truncate(n);
        p.push(pe);
        // the flux of every tooth from the final pressures
        let mut flux = Vec::with_capacity(n);
        let mut mu1 = Vec::with_capacity(n);
        for i in 1..=n {
            let carry = if i == 1 { 1.0 } else { mu2 };
            if choked && i == n {
                mu1.push(self.flow_coefficient(self.critical_ratio()));
                flux.push(self.fliegner_coefficient() * carry * c * p[n - 1] / srt);
            } else {
                let x = p[i] / p[i - 1];
                mu1.push(self.flow_coefficient(x));
                flux.push(self.phi(x) * carry * c * p[i - 1] / srt);
            }
        }
        let crit = self.critical_ratio();
        let subcritical_teeth: Vec<usize> = (1..n).filter(|&i| p[i] / p[i - 1] < crit).collect();
        // circumferential momentum of each cavity
        let r = self.radius_m;
        let us = r * omega;
        let l = self.pitch_m;
        let (ar, as_) = self.area_ratios();
        let dh = self.hydraulic_diameter();
        let mu = self.gas.viscosity.at(self.inlet_temperature_k);
        let rho: Vec<f64> = p.iter().map(|p| p / self.rt()).collect();
        let nu: Vec<f64> = rho.iter().map(|rho| mu / rho).collect();
        let mut v = vec![self.inlet_swirl * us];
        let mut torque = 0.0;
        for i in 1..n {
            let tau = |u: f64, fr: WallFriction| shear(rho[i], nu[i], dh, u, fr);
            let vp = v[i - 1];
            let res = |vi: f64| {
                m * (vi - vp)
                    - l * (ar * tau(us - vi, self.rotor_friction)
                        - as_ * tau(vi, self.stator_friction))
            };
            let lo = vp.min(us).min(0.0);
            let hi = vp.max(us).max(0.0);
            let vi = if hi > lo {
                // res increases with V
                decreasing_root(|x| -res(x), lo, hi)
            } else {
                lo
            };
            v.push(vi);
            torque += l * ar * tau(us - vi, self.rotor_friction) * 2.0 * PI * r * r;
        }
        Ok(Base {
            flow: LabyrinthFlow {
                speed_rad_s: omega,
                leakage_kg_s: m * 2.0 * PI * (r + 0.5 * c),
                mass_flux_kg_s_m: m,
                pressures_pa: p,
                swirl_m_s: v,
                tooth_flux_kg_s_m: flux,
                flow_coefficients: mu1,
                carry_over: mu2,
                choked,
                subcritical_teeth,
                friction_torque_n_m: torque,
            },
            rho,
            nu,
        })
    }

    /// The impedances at rotor speed `omega` for the whirl frequencies `whirls` (rad/s,
    /// negative: backward), one zeroth-order solution for all.
    pub fn impedances(&self, omega: f64, whirls: &[f64]) -> Result<Vec<Impedance>, BearingError> {
        let base = self.base(omega)?;
        Ok(whirls
            .iter()
            .map(|&w| self.impedance_of(&base, w, false))
            .collect())
    }

    /// The impedance at rotor speed `omega` and whirl `whirl` (rad/s).
    pub fn impedance(&self, omega: f64, whirl: f64) -> Result<Impedance, BearingError> {
        Ok(self.impedances(omega, &[whirl])?[0])
    }

    /// The first-order solution for whirl `w`; `ross_density_law`: the wall shear's density
    /// dependence taken as τ ∝ ρ (ROSS 3.1) instead of the friction law's ρ^{1+m} (tests).
    fn impedance_of(&self, base: &Base, w: f64, ross_density_law: bool) -> Impedance {
        let n = self.teeth;
        let f = &base.flow;
        if n < 2 {
            return Impedance {
                whirl_rad_s: w,
                direct_n_m: 0.0,
                quadrature_n_m: 0.0,
            };
        }
        let nc = n - 1;
        let (r, c, l, b) = (
            self.radius_m,
            self.clearance_m,
            self.pitch_m,
            self.tooth_height_m,
        );
        let m = f.mass_flux_kg_s_m;
        let p = &f.pressures_pa;
        let v = &f.swirl_m_s;
        let us = r * f.speed_rad_s;
        let gg = 1.0 / self.rt();
        let area = (b + c) * l;
        let (ar, as_) = self.area_ratios();
        let dh = self.hydraulic_diameter();
        let delta = l / ((b + c) * (b + c + l));
        let h = C64::new(-1.0, 0.0);
        let i1 = C64::new(0.0, 1.0);
        // leakage derivatives of tooth j (1..=n): ṁ̂_j = ṁ ĥ/c + α_j p̂_{j−1} − β_j p̂_j
        let ab = |j: usize| -> (f64, f64) {
            if f.choked && j == n {
                (m / p[n - 1], 0.0)
            } else {
                let d = p[j - 1] * p[j - 1] - p[j] * p[j];
                (m * p[j - 1] / d, m * p[j] / d)
            }
        };
        let dim = 2 * nc;
        let mut a = vec![C64::new(0.0, 0.0); dim * dim];
        let mut rhs = vec![C64::new(0.0, 0.0); dim];
        for i in 1..=nc {
            let (pr, vr) = (2 * (i - 1), 2 * (i - 1) + 1);
            let rho = base.rho[i];
            let wi = v[i] / r - w;
            let (al_i, be_i) = ab(i);
            let (al_n, be_n) = ab(i + 1);
            // continuity
            a[pr * dim + pr] = i1 * wi * area * gg + al_n + be_i;
            if i < nc {
                a[pr * dim + pr + 2] = C64::new(-be_n, 0.0);
            }
            if i > 1 {
                a[pr * dim + pr - 2] = C64::new(-al_i, 0.0);
            }
            a[pr * dim + vr] = i1 * rho * area / r;
            rhs[pr] = -i1 * wi * rho * l * h;
            // circumferential momentum
            let (fr, fs) = (self.rotor_friction, self.stator_friction);
            let (ur, uv) = (us - v[i], v[i]);
            let tr = shear(rho, base.nu[i], dh, ur, fr);
            let ts = shear(rho, base.nu[i], dh, uv, fs);
            let sr = shear_slope(rho, base.nu[i], dh, ur, fr);
            let ss = shear_slope(rho, base.nu[i], dh, uv, fs);
            let (er, es) = if ross_density_law {
                (1.0, 1.0)
            } else {
                (1.0 + fr.m, 1.0 + fs.m)
            };
            let dv = v[i] - v[i - 1];
            a[vr * dim + vr] = i1 * rho * area * wi + m + l * (ar * sr + as_ * ss);
            if i > 1 {
                a[vr * dim + vr - 2] = C64::new(-m, 0.0);
                a[vr * dim + pr - 2] = C64::new(dv * al_i, 0.0);
            }
            a[vr * dim + pr] =
                i1 * area / r - dv * be_i - l * (ar * er * tr - as_ * es * ts) / p[i];
            rhs[vr] = -dv * m * h / c + l * delta * (ar * fr.m * tr - as_ * fs.m * ts) * h;
        }
        let x = solve_complex(&mut a, &mut rhs, dim);
        let sum: C64 = (1..=nc).map(|i| x[2 * (i - 1)]).sum();
        Impedance {
            whirl_rad_s: w,
            direct_n_m: PI * r * l * sum.re,
            quadrature_n_m: -PI * r * l * sum.im,
        }
    }

    /// K, k, C, c from the forward and backward impedances at |ω| = `whirl` (> 0).
    fn coefficients_from(&self, base: &Base, whirl: f64, ross: bool) -> [f64; 4] {
        let hf = self.impedance_of(base, whirl, ross);
        let hb = self.impedance_of(base, -whirl, ross);
        let hf = C64::new(hf.direct_n_m, hf.quadrature_n_m);
        let hb = C64::new(hb.direct_n_m, -hb.quadrature_n_m);
        let zd = (hf + hb) / 2.0;
        let zc = C64::new(0.0, 1.0) * (hf - hb) / 2.0;
        [zd.re, zc.re, zd.im / whirl, zc.im / whirl]
    }

    /// The coefficients at rotor speed `omega` and synchronous whirl (ω = Ω; at Ω = 0 the
    /// static stiffness and the damping at a vanishing whirl frequency).
    pub fn coefficients(&self, omega: f64) -> Result<LabyrinthCoefficients, BearingError> {
        self.coefficients_at(omega, omega.abs())
    }

    /// The coefficients at rotor speed `omega` and whirl frequency `whirl` ≥ 0 (rad/s):
    /// `K(ω) + iωC(ω)` and `k(ω) + iωc(ω)` (at ω = 0 the damping is the slope at 1e-6 rad/s).
    pub fn coefficients_at(
        &self,
        omega: f64,
        whirl: f64,
    ) -> Result<LabyrinthCoefficients, BearingError> {
        self.coefficients_variant(omega, whirl, false)
    }

    /// As [`LabyrinthSeal::coefficients_at`] with the wall shear's density dependence of ROSS
    /// 3.1's perturbation equations, `τ̂/τ ⊃ ρ̂/ρ`, instead of the `(1 + m) ρ̂/ρ` that the
    /// friction law `τ = ½ ρ n u² (u D_h ρ/μ)^m` implies: for the cross-check against ROSS
    /// only (tests/labyrinth.rs).
    pub fn coefficients_ross_shear_density(
        &self,
        omega: f64,
        whirl: f64,
    ) -> Result<LabyrinthCoefficients, BearingError> {
        self.coefficients_variant(omega, whirl, true)
    }

    fn coefficients_variant(
        &self,
        omega: f64,
        whirl: f64,
        ross: bool,
    ) -> Result<LabyrinthCoefficients, BearingError> {
        if !(whirl.is_finite() && whirl >= 0.0) {
            return Err(BearingError::invalid(
                "whirl",
                format!("{whirl} rad/s must be a finite whirl frequency >= 0"),
            ));
        }
        let base = self.base(omega)?;
        let w = if whirl > 0.0 { whirl } else { 1e-6 };
        let [k, kc, cd, cc] = self.coefficients_from(&base, w, ross);
        Ok(LabyrinthCoefficients {
            speed_rad_s: omega,
            whirl_rad_s: whirl,
            k_direct: k,
            k_cross: kc,
            c_direct: cd,
            c_cross: cc,
            flow: base.flow,
        })
    }

    /// How far the synchronous constants are from the exact impedance over backward and
    /// forward whirl −2Ω … 2Ω (2 [`crate::seal::FIT_POINTS`] − 1 points, the range of the
    /// liquid seal's fit): max |H(ω) − H_sync(ω)| / max |H| with
    /// `H_sync(ω) = (K + cω) + i(−k + Cω)` (`None` at Ω = 0). Gas labyrinths are strongly
    /// frequency dependent: this says how much.
    pub fn synchronous_residual(
        &self,
        co: &LabyrinthCoefficients,
    ) -> Result<Option<f64>, BearingError> {
        let om = co.speed_rad_s.abs();
        if om == 0.0 {
            return Ok(None);
        }
        let n = 2 * crate::seal::FIT_POINTS - 1;
        let ws: Vec<f64> = (0..n)
            .map(|k| 2.0 * om * (2.0 * k as f64 / (n - 1) as f64 - 1.0))
            .collect();
        let hs = self.impedances(co.speed_rad_s, &ws)?;
        let (mut hmax, mut dmax) = (0.0f64, 0.0f64);
        for h in &hs {
            let w = h.whirl_rad_s;
            let d = h.direct_n_m - (co.k_direct + co.c_cross * w);
            let q = h.quadrature_n_m - (-co.k_cross + co.c_direct * w);
            hmax = hmax.max(h.direct_n_m.hypot(h.quadrature_n_m));
            dmax = dmax.max(d.hypot(q));
        }
        Ok(Some(if hmax > 0.0 { dmax / hmax } else { 0.0 }))
    }

    /// The seal at rotor speed `omega` (rad/s) as an operating point: K, C at synchronous
    /// whirl in the rotor frame, the leakage (`leakage_kg_s`, and `flow_m3_s` as the volume
    /// flow at inlet conditions), the cavity pressures, the inlet pressure as the peak
    /// pressure, the rotor drag torque, and as `impedance_fit_residual` the
    /// [`LabyrinthSeal::synchronous_residual`].
    pub fn operating_point(&self, omega: f64) -> Result<OperatingPoint, BearingError> {
        let co = self.coefficients(omega)?;
        let residual = self.synchronous_residual(&co)?;
        let [k, c] = co.matrices();
        let rho_in = self.inlet_pressure_pa / self.rt();
        Ok(OperatingPoint {
            eccentricity_ratio: Some(0.0),
            min_film_m: Some(self.clearance_m),
            max_pressure_pa: Some(self.inlet_pressure_pa),
            flow_m3_s: Some(co.flow.leakage_kg_s / rho_in),
            leakage_kg_s: Some(co.flow.leakage_kg_s),
            cavity_pressures_pa: Some(co.flow.pressures_pa.clone()),
            choked: Some(co.flow.choked),
            friction_torque_n_m: Some(co.flow.friction_torque_n_m),
            friction_power_w: Some(co.flow.friction_torque_n_m * omega),
            impedance_fit_residual: residual,
            k,
            c,
            ..OperatingPoint::at_speed(omega)
        })
    }
}

/// Wall shear `τ = ½ ρ n u|u| (|u| D_h/ν)^m` along u (Pa).
fn shear(rho: f64, nu: f64, dh: f64, u: f64, fr: WallFriction) -> f64 {
    if u == 0.0 {
        return 0.0;
    }
    0.5 * rho * fr.n * u * u.abs() * (u.abs() * dh / nu).powf(fr.m)
}

/// `dτ/du = (2 + m) ½ ρ n |u|^{1+m} (D_h/ν)^m` (finite at u = 0 for m > −1).
fn shear_slope(rho: f64, nu: f64, dh: f64, u: f64, fr: WallFriction) -> f64 {
    if u == 0.0 {
        return 0.0;
    }
    (2.0 + fr.m) * 0.5 * rho * fr.n * u.abs() * (u.abs() * dh / nu).powf(fr.m)
}

/// The root of a decreasing function on [a, b] (f(a) ≥ 0 ≥ f(b)), by Illinois regula falsi
/// safeguarded with bisection, to machine precision.
fn decreasing_root(f: impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
    let (mut fa, mut fb) = (f(a), f(b));
    if fa <= 0.0 {
        return a;
    }
    if fb >= 0.0 {
        return b;
    }
    let mut side = 0;
    for _ in 0..200 {
        let mut x = (a * fb - b * fa) / (fb - fa);
        if !(x > a && x < b) {
            x = 0.5 * (a + b);
        }
        let fx = f(x);
        if fx == 0.0 {
            return x;
        }
        if fx > 0.0 {
            a = x;
            fa = fx;
            if side == 1 {
                fb *= 0.5;
            }
            side = 1;
        } else {
            b = x;
            fb = fx;
            if side == -1 {
                fa *= 0.5;
            }
            side = -1;
        }
        if b - a <= 4.0 * f64::EPSILON * a.abs().max(b.abs()) {
            break;
        }
    }
    if fa.abs() < fb.abs() { a } else { b }
}

/// As [`decreasing_root`] for a function that is undefined (`None`) beyond some point of
/// [a, b], where it counts as negative; `scale` is the size of f at a. Bisection while an
/// end is undefined.
fn decreasing_root_opt(f: impl Fn(f64) -> Option<f64>, a: f64, mut b: f64, scale: f64) -> f64 {
    let mut a = a;
    for _ in 0..200 {
        match f(b) {
            Some(_) => break,
            None => {
                let mid = 0.5 * (a + b);
                match f(mid) {
                    Some(v) if v > 0.0 => a = mid,
                    Some(_) => {
                        b = mid;
                        break;
                    }
                    None => b = mid,
                }
            }
        }
        if b - a <= 4.0 * f64::EPSILON * b.abs() {
            break;
        }
    }
    decreasing_root(|x| f(x).unwrap_or(-scale), a, b)
}

/// Solve the dense complex system `a x = b` (`a` row-major n×n) by Gaussian elimination with
/// partial pivoting.
fn solve_complex(a: &mut [C64], b: &mut [C64], n: usize) -> Vec<C64> {
    for col in 0..n {
        let piv = (col..n)
            .max_by(|&i, &j| a[i * n + col].norm().total_cmp(&a[j * n + col].norm()))
            .unwrap_or(col);
        if piv != col {
            for k in 0..n {
                a.swap(col * n + k, piv * n + k);
            }
            b.swap(col, piv);
        }
        let d = a[col * n + col];
        for row in col + 1..n {
            let fct = a[row * n + col] / d;
            if fct == C64::new(0.0, 0.0) {
                continue;
            }
            for k in col..n {
                let v = a[col * n + k];
                a[row * n + k] -= fct * v;
            }
            let bc = b[col];
            b[row] -= fct * bc;
        }
    }
    let mut x = vec![C64::new(0.0, 0.0); n];
    for row in (0..n).rev() {
        let mut s = b[row];
        for k in row + 1..n {
            s -= a[row * n + k] * x[k];
        }
        x[row] = s / a[row * n + row];
    }
    x
}

// ----------------------------------------------------------------------------------------
// definition files

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawLabyrinth {
    #[serde(rename = "type")]
    kind: String,
    #[allow(dead_code)]
    name: Option<String>,
    diameter: Option<Value>,
    radius: Option<Value>,
    clearance: Value,
    teeth: i64,
    pitch: Value,
    tooth_height: Value,
    teeth_on: String,
    inlet_pressure: Value,
    exit_pressure: Value,
    inlet_temperature: Value,
    inlet_swirl: Option<f64>,
    /// `"air"` or a table ([`RawGasData`]); read by hand so that an unknown key is named
    gas: toml::Value,
    friction: Option<RawWallFriction>,
    carry_over: Option<f64>,
}

/// `gas = "air"` or `gas = { gas_constant | molar_mass, gamma, viscosity | sutherland }`.
enum RawGas {
    Name(String),
    Data(RawGasData),
}

impl RawGas {
    /// Read `gas` (a name or a table); errors name the unknown or missing key.
    fn read(v: &toml::Value, file: &str) -> Result<Self, BearingError> {
        match v {
            toml::Value::String(s) => Ok(RawGas::Name(s.clone())),
            toml::Value::Table(t) => {
                crate::file::from_keyed_table(t, file, "gas").map(RawGas::Data)
            }
            other => Err(BearingError::invalid(
                format!("{file}: gas"),
                format!(
                    "{other} is neither a gas name (gas = \"air\") nor its parameters (gas = {{ gas_constant = 287.05, gamma = 1.4, viscosity = \"1.8e-5 Pa*s\" }})"
                ),
            )),
        }
    }
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawGasData {
    gas_constant: Option<f64>,
    molar_mass: Option<f64>,
    gamma: f64,
    viscosity: Option<Value>,
    sutherland: Option<RawSutherland>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSutherland {
    viscosity: Value,
    temperature: Value,
    constant: Value,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawWallFriction {
    n: Option<f64>,
    m: Option<f64>,
    rotor: Option<RawLaw>,
    stator: Option<RawLaw>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawLaw {
    n: Option<f64>,
    m: Option<f64>,
}

/// A temperature of a definition file in K, refused at or below absolute zero in the user's
/// own units ("-300 degC (-26.85 K) is at or below absolute zero"); `field` names errors.
pub(crate) fn absolute_temperature(v: &Value, field: &str) -> Result<f64, BearingError> {
    let t = v
        .si(Quantity::Temperature, field)
        .map_err(|e| BearingError::invalid(field, e.to_string()))?;
    if !(t.is_finite() && t > 0.0) {
        let given = match v {
            Value::Text(s) => s.trim().to_string(),
            Value::Number(x) => format!("{x}"),
        };
        return Err(BearingError::invalid(
            field,
            format!(
                "{given} ({} K) is at or below absolute zero: give a temperature above 0 K (-273.15 degC)",
                crate::round_significant(t, 6)
            ),
        ));
    }
    Ok(t)
}

/// Parse a labyrinth definition (`type = "labyrinth"`) from a TOML table; `file` names
/// errors. Keys (docs/seals.md): `diameter` or `radius`, `clearance`, `teeth`, `pitch`,
/// `tooth_height`, `teeth_on = "rotor" | "stator"`, `inlet_pressure`, `exit_pressure`
/// (absolute), `inlet_temperature`, optional `inlet_swirl` (default 0), `gas = "air"` or
/// `gas = { gas_constant = 287.05 (J/(kg*K)) | molar_mass = 28.97 (kg/kmol), gamma = 1.4,
/// viscosity = "1.8e-5 Pa*s" | sutherland = { viscosity, temperature, constant } }`,
/// optional `friction = { n, m }` or `{ rotor = { n, m }, stator = { n, m } }` (default
/// n = 0.079, m = −0.25), optional `carry_over` (μ2; default Vermes').
pub fn parse(table: &toml::Table, file: &str) -> Result<LabyrinthSeal, BearingError> {
    let raw: RawLabyrinth = crate::file::from_table(table, file)?;
    let field = |f: &str| format!("{file}: {f}");
    let err = |f: &str, m: String| BearingError::invalid(field(f), m);
    if raw.kind != "labyrinth" {
        return Err(err(
            "type",
            format!(
                "'{}' is not a labyrinth; expected type = \"labyrinth\"",
                raw.kind
            ),
        ));
    }
    let si = |v: &Value, q: Quantity, f: &str| {
        v.si(q, f)
            .map_err(|e| BearingError::invalid(field(f), e.message()))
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
    if raw.teeth < 1 || raw.teeth > MAX_TEETH as i64 {
        return Err(err(
            "teeth",
            format!(
                "{} must be between 1 and {MAX_TEETH} (number of teeth)",
                raw.teeth
            ),
        ));
    }
    let teeth_on = match raw.teeth_on.as_str() {
        "rotor" => TeethOn::Rotor,
        "stator" => TeethOn::Stator,
        o => {
            return Err(err(
                "teeth_on",
                format!(
                    "'{o}': expected \"rotor\" or \"stator\" (interlocking labyrinths are not modelled)"
                ),
            ));
        }
    };
    let gas = match &RawGas::read(&raw.gas, file)? {
        RawGas::Name(n) => match n.to_ascii_lowercase().as_str() {
            "air" => Gas::AIR,
            _ => {
                return Err(err(
                    "gas",
                    format!(
                        "unknown gas '{n}'; give \"air\" or the parameters: gas = {{ gas_constant = 287.05, gamma = 1.4, viscosity = \"1.8e-5 Pa*s\" }}"
                    ),
                ));
            }
        },
        RawGas::Data(d) => {
            let r = match (d.gas_constant, d.molar_mass) {
                (Some(r), None) => r,
                (None, Some(mm)) => {
                    if !(mm.is_finite() && mm > 0.0) {
                        return Err(err(
                            "gas.molar_mass",
                            format!("{mm} kg/kmol must be > 0 (28.97 for air)"),
                        ));
                    }
                    8314.462618 / mm
                }
                _ => {
                    return Err(err(
                        "gas.gas_constant",
                        "give either gas_constant (J/(kg*K)) or molar_mass (kg/kmol)".into(),
                    ));
                }
            };
            let viscosity = match (&d.viscosity, &d.sutherland) {
                (Some(v), None) => GasViscosity::Constant {
                    viscosity_pa_s: si(v, Quantity::Viscosity, "gas.viscosity")?,
                },
                (None, Some(s)) => GasViscosity::Sutherland {
                    viscosity_pa_s: si(
                        &s.viscosity,
                        Quantity::Viscosity,
                        "gas.sutherland.viscosity",
                    )?,
                    temperature_k: absolute_temperature(
                        &s.temperature,
                        &field("gas.sutherland.temperature"),
                    )?,
                    constant_k: si(
                        &s.constant,
                        Quantity::Temperature,
                        "gas.sutherland.constant",
                    )?,
                },
                _ => {
                    return Err(err(
                        "gas.viscosity",
                        "give either viscosity (constant) or sutherland = { viscosity, temperature, constant }".into(),
                    ));
                }
            };
            Gas {
                gas_constant_j_kg_k: r,
                gamma: d.gamma,
                viscosity,
            }
        }
    };
    let law = |l: &RawLaw| WallFriction {
        n: l.n.unwrap_or(WallFriction::BLASIUS.n),
        m: l.m.unwrap_or(WallFriction::BLASIUS.m),
    };
    let (rotor_friction, stator_friction) = match &raw.friction {
        None => (WallFriction::BLASIUS, WallFriction::BLASIUS),
        Some(f) => match (&f.rotor, &f.stator, f.n.is_some() || f.m.is_some()) {
            (None, None, _) => {
                let l = law(&RawLaw { n: f.n, m: f.m });
                (l, l)
            }
            (r, s, false) => (
                r.as_ref().map(law).unwrap_or(WallFriction::BLASIUS),
                s.as_ref().map(law).unwrap_or(WallFriction::BLASIUS),
            ),
            _ => {
                return Err(err(
                    "friction",
                    "give one law for both surfaces (friction = { n = .., m = .. }) or one per surface (friction = { rotor = { .. }, stator = { .. } })".into(),
                ));
            }
        },
    };
    let seal = LabyrinthSeal {
        radius_m: radius,
        clearance_m: si(&raw.clearance, Quantity::Length, "clearance")?,
        teeth: raw.teeth as usize,
        pitch_m: si(&raw.pitch, Quantity::Length, "pitch")?,
        tooth_height_m: si(&raw.tooth_height, Quantity::Length, "tooth_height")?,
        teeth_on,
        inlet_pressure_pa: si(&raw.inlet_pressure, Quantity::Pressure, "inlet_pressure")?,
        exit_pressure_pa: si(&raw.exit_pressure, Quantity::Pressure, "exit_pressure")?,
        inlet_temperature_k: absolute_temperature(
            &raw.inlet_temperature,
            &field("inlet_temperature"),
        )?,
        inlet_swirl: raw.inlet_swirl.unwrap_or(0.0),
        gas,
        rotor_friction,
        stator_friction,
        carry_over: raw.carry_over,
    };
    seal.validate().map_err(|e| match e {
        BearingError::Invalid { field: f, message } => {
            BearingError::invalid(format!("{file}: {f}"), message)
        }
        e => e,
    })?;
    Ok(seal)
}

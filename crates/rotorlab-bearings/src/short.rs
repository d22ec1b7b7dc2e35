//! The short (Ocvirk) plain journal bearing: closed-form static equilibrium and the eight
//! linearised stiffness and damping coefficients.
//!
//! The short-bearing approximation drops the circumferential pressure flow from Reynolds'
//! equation (valid for L/D ≲ 0.5) and takes the half-film (Gümbel, π-film) cavitation
//! condition. With journal radius R, length L, radial clearance c, viscosity μ and speed Ω
//! the fluid force on the journal for an eccentricity ratio ε is
//!
//! ```text
//! F_r = μ Ω R L³ ε² / (c² (1 − ε²)²)          (towards the bearing centre)
//! F_t = π μ Ω R L³ ε / (4 c² (1 − ε²)^{3/2})   (perpendicular, in the direction of rotation)
//! ```
//!
//! so the load is `W = μ Ω R L³ ε √(16ε² + π²(1 − ε²)) / (4 c² (1 − ε²)²)` and the attitude angle
//! `tan φ = π √(1 − ε²) / (4ε)` (Friswell, Penny, Garvey & Lees, *Dynamics of Rotating
//! Machines*, 2010, §5.5.2). The coefficients are `K = (W/c)·a_ij`, `C = (W/(cΩ))·b_ij` with
//! the a_ij, b_ij of that section, in the **load frame**: x′ perpendicular to the load, y′
//! opposite to it (the direction of the fluid force), rotation from x′ towards y′.

use crate::{BearingError, FRAME_NOTE, LoadFrame, OperatingPoint, mat_rotate};
use std::f64::consts::PI;

/// A short plain journal bearing.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ShortBearing {
    /// journal radius R, m
    pub radius_m: f64,
    /// bearing length L, m
    pub length_m: f64,
    /// radial clearance c, m
    pub clearance_m: f64,
    /// dynamic viscosity μ, Pa·s
    pub viscosity_pa_s: f64,
    /// lubricant density, kg/m³ (only for the Reynolds number)
    pub density_kg_m3: f64,
}

/// Largest eccentricity ratio accepted: beyond it the film is thinner than 0.5 % of the
/// clearance and the short-bearing load capacity formula is meaningless in practice.
pub const MAX_ECCENTRICITY: f64 = 0.995;

impl ShortBearing {
    /// Check the geometry and the viscosity.
    pub fn validate(&self) -> Result<(), BearingError> {
        crate::check_positive(&[
            (self.radius_m, "radius"),
            (self.length_m, "length"),
            (self.clearance_m, "clearance"),
            (self.viscosity_pa_s, "viscosity"),
        ])?;
        if self.clearance_m >= 0.1 * self.radius_m {
            return Err(BearingError::invalid(
                "clearance",
                format!(
                    "radial clearance {} m is not small against the radius {} m (thin-film theory needs c/R << 1)",
                    self.clearance_m, self.radius_m
                ),
            ));
        }
        Ok(())
    }

    /// `μ Ω R L³ / (4 c²)`: the load scale at speed `omega` (rad/s), N.
    fn scale(&self, omega: f64) -> f64 {
        self.viscosity_pa_s * omega * self.radius_m * self.length_m.powi(3)
            / (4.0 * self.clearance_m * self.clearance_m)
    }

    /// Dimensionless load `W / (μΩRL³/(4c²))` at eccentricity ratio `e`.
    pub fn load_function(e: f64) -> f64 {
        let s = 1.0 - e * e;
        e * (16.0 * e * e + PI * PI * s).sqrt() / (s * s)
    }

    /// Fluid force (x, y) on the journal at position (x, y) (m) from the bearing centre, speed
    /// `omega` (rad/s), no squeeze motion; rotation from +x towards +y. Used by tests to check
    /// the stiffness by differentiation.
    pub fn static_force(&self, x: f64, y: f64, omega: f64) -> [f64; 2] {
        let e = (x * x + y * y).sqrt() / self.clearance_m;
        if e == 0.0 {
            return [0.0, 0.0];
        }
        let th = y.atan2(x);
        let s = 1.0 - e * e;
        let k = 4.0 * self.scale(omega);
        let fr = k * e * e / (s * s);
        let ft = k * PI * e / (4.0 * s.powf(1.5));
        let (c, sn) = (th.cos(), th.sin());
        // −F_r ê + F_t ê⊥, ê = (cos θ, sin θ), ê⊥ = (−sin θ, cos θ)
        [-fr * c - ft * sn, -fr * sn + ft * c]
    }

    /// The operating point for a load `load_n` (N) acting on the journal in the direction
    /// `frame` and speed `omega` (rad/s): equilibrium by bisection on the closed-form load
    /// (monotonic in ε) to 1e-14, then the coefficients.
    pub fn operating_point(
        &self,
        load_n: f64,
        omega: f64,
        frame: &LoadFrame,
    ) -> Result<OperatingPoint, BearingError> {
        self.validate()?;
        crate::check_operating(load_n, omega)?;
        let target = load_n / self.scale(omega);
        if target >= Self::load_function(MAX_ECCENTRICITY) {
            return Err(BearingError::NoEquilibrium {
                speed_rpm: omega * 30.0 / PI,
                load_n,
                eccentricity: MAX_ECCENTRICITY,
                detail: format!(
                    "the short-bearing film reaches eccentricity ratio {MAX_ECCENTRICITY} (minimum film {:.3e} m) before it carries the load",
                    self.clearance_m * (1.0 - MAX_ECCENTRICITY)
                ),
            });
        }
        let (mut lo, mut hi) = (0.0f64, MAX_ECCENTRICITY);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if Self::load_function(mid) < target {
                lo = mid;
            } else {
                hi = mid;
            }
            if hi - lo < 1e-15 {
                break;
            }
        }
        let e = 0.5 * (lo + hi);
        Ok(self.point_at(e, load_n, omega, frame))
    }

    /// Coefficients and operating data at a known eccentricity ratio (the load must be the one
    /// that eccentricity carries).
    fn point_at(&self, e: f64, w: f64, omega: f64, frame: &LoadFrame) -> OperatingPoint {
        let (e2, s) = (e * e, 1.0 - e * e);
        let pi2 = PI * PI;
        let h0 = 1.0 / (pi2 * s + 16.0 * e2).powf(1.5);
        let rs = s.sqrt();
        let a = [
            [
                h0 * 4.0 * (pi2 * (2.0 - e2) + 16.0 * e2),
                h0 * PI * (pi2 * s * s - 16.0 * e2 * e2) / (e * rs),
            ],
            [
                -h0 * PI * (pi2 * s * (1.0 + 2.0 * e2) + 32.0 * e2 * (1.0 + e2)) / (e * rs),
                h0 * 4.0 * (pi2 * (1.0 + 2.0 * e2) + 32.0 * e2 * (1.0 + e2) / s),
            ],
        ];
        let b = [
            [
                h0 * 2.0 * PI * rs * (pi2 * (1.0 + 2.0 * e2) - 16.0 * e2) / e,
                -h0 * 8.0 * (pi2 * (1.0 + 2.0 * e2) - 16.0 * e2),
            ],
            [
                -h0 * 8.0 * (pi2 * (1.0 + 2.0 * e2) - 16.0 * e2),
                h0 * 2.0 * PI * (pi2 * s * s + 48.0 * e2) / (e * rs),
            ],
        ];
        let c = self.clearance_m;
        let k_load = [
            [a[0][0] * w / c, a[0][1] * w / c],
            [a[1][0] * w / c, a[1][1] * w / c],
        ];
        let c_load = [
            [b[0][0] * w / (c * omega), b[0][1] * w / (c * omega)],
            [b[1][0] * w / (c * omega), b[1][1] * w / (c * omega)],
        ];
        let phi = (PI * rs / (4.0 * e)).atan();
        // journal centre in the load frame: towards the load (−y′) and to the +x′ side
        let pos_load = [c * e * phi.sin(), -c * e * phi.cos()];
        let n_rev = omega / (2.0 * PI);
        let d = 2.0 * self.radius_m;
        let re = crate::film_reynolds(
            self.density_kg_m3,
            omega,
            self.radius_m,
            c,
            self.viscosity_pa_s,
        );
        // friction torque: Couette shear over the whole circumference (full film assumed in the
        // cavitated half, an upper bound) plus the pressure term e W sin φ / 2
        let torque = 2.0 * PI * self.viscosity_pa_s * omega * self.radius_m.powi(3) * self.length_m
            / (c * rs)
            + 0.5 * c * e * w * phi.sin();
        OperatingPoint {
            load_n: Some(w),
            eccentricity_ratio: Some(e),
            attitude_angle_deg: Some(phi.to_degrees()),
            sommerfeld: Some(
                self.viscosity_pa_s * n_rev * self.length_m * d / w * (self.radius_m / c).powi(2),
            ),
            min_film_m: Some(c * (1.0 - e)),
            max_pressure_pa: Some(self.max_pressure(e, omega)),
            // side flow of the half film: ε c Ω R L (both ends)
            flow_m3_s: Some(e * c * omega * self.radius_m * self.length_m),
            friction_torque_n_m: Some(torque),
            friction_power_w: Some(torque * omega),
            reynolds_number: Some(re.0),
            reynolds_limit: Some(re.1),
            journal_position_m: Some(frame.to_rotor(pos_load)),
            k: mat_rotate(&k_load, frame),
            c: mat_rotate(&c_load, frame),
            k_dimensionless: Some(a),
            c_dimensionless: Some(b),
            dimensionless_frame: Some(FRAME_NOTE.to_string()),
            ..OperatingPoint::at_speed(omega)
        }
    }

    /// Peak film pressure, Pa: `p = 3μΩ/c² (L²/4 − z²) ε sin θ/(1 + ε cos θ)³` at z = 0 and the
    /// θ where `cos θ = (1 − √(1 + 24ε²))/(4ε)`.
    pub fn max_pressure(&self, e: f64, omega: f64) -> f64 {
        if e <= 0.0 {
            return 0.0;
        }
        let ct = (1.0 - (1.0 + 24.0 * e * e).sqrt()) / (4.0 * e);
        let st = (1.0 - ct * ct).max(0.0).sqrt();
        let c = self.clearance_m;
        3.0 * self.viscosity_pa_s * omega / (c * c) * self.length_m.powi(2) / 4.0 * e * st
            / (1.0 + e * ct).powi(3)
    }
}

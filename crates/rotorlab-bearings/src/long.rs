//! The long (infinitely long) plain journal bearing with the π (Gümbel) film: no side leakage,
//! the film pressurised from the thickest to the thinnest film, ambient at both ends of that
//! half.
//!
//! With α measured from the thinnest film in the direction of rotation, `H = 1 − ε cos α`, the
//! dimensionless one-dimensional Reynolds equation for a journal at eccentricity ε moving with
//! radial velocity ε′ and whirling at ψ′ (both per τ = Ωt) is
//! `d/dα(H³ dP/dα) = (1 − 2ψ′) ε sin α − 2ε′ cos α` on `α ∈ (π, 2π)` with `P(π) = P(2π) = 0`.
//! Its solution is `H³ P′ = G(α) + C₁`, `G = −(1 − 2ψ′) ε cos α − 2ε′ sin α`, with C₁ from the
//! second boundary condition; by parts the force components need only P′:
//! `F_r = ∫ P′ sin α`, `F_t = −∫ P′ cos α` (per unit ζ; times L/R for the bearing). These
//! single integrals of smooth functions are evaluated by composite Simpson's rule to round-off;
//! the static forces are Gümbel's closed forms
//! `F_r = −2ε²/((2+ε²)(1−ε²))`, `F_t = πε/((2+ε²)√(1−ε²))` (tested).

use crate::{BearingError, FRAME_NOTE, LoadFrame, OperatingPoint, mat_rotate};
use serde::Serialize;
use std::f64::consts::PI;

/// A long plain journal bearing (π film).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LongBearing {
    /// journal radius R, m
    pub radius_m: f64,
    /// bearing length L, m (the theory assumes L ≫ D: no side flow)
    pub length_m: f64,
    /// radial clearance c, m
    pub clearance_m: f64,
    /// dynamic viscosity μ, Pa·s
    pub viscosity_pa_s: f64,
    /// lubricant density (Reynolds number only), kg/m³
    pub density_kg_m3: f64,
}

/// Simpson's rule with `n` (even) intervals.
fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
    let h = (b - a) / n as f64;
    let mut s = f(a) + f(b);
    for i in 1..n {
        s += f(a + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
    }
    s * h / 3.0
}

const N: usize = 4000;

/// The dimensionless force per unit ζ, (radial along the line of centres, tangential in the
/// direction of rotation), of the π film for a right-hand side `G(α)` of `H³P′ = G + C₁`.
fn film_force(e: f64, g: impl Fn(f64) -> f64) -> [f64; 2] {
    let h3 = |a: f64| (1.0 - e * a.cos()).powi(3);
    let (a, b) = (PI, 2.0 * PI);
    let c1 = -simpson(|x| g(x) / h3(x), a, b, N) / simpson(|x| 1.0 / h3(x), a, b, N);
    let dp = |x: f64| (g(x) + c1) / h3(x);
    [
        simpson(|x| dp(x) * x.sin(), a, b, N),
        -simpson(|x| dp(x) * x.cos(), a, b, N),
    ]
}

impl LongBearing {
    /// Check the inputs.
    pub fn validate(&self) -> Result<(), BearingError> {
        crate::check_positive(&[
            (self.radius_m, "radius"),
            (self.length_m, "length"),
            (self.clearance_m, "clearance"),
            (self.viscosity_pa_s, "viscosity"),
            (self.density_kg_m3, "density"),
        ])
    }

    /// The static (wedge) force per unit ζ at eccentricity ratio `e`: (F_r, F_t).
    pub fn wedge_force(e: f64) -> [f64; 2] {
        film_force(e, |a| -e * a.cos())
    }

    /// The squeeze force per unit ζ for a unit radial velocity ε′ = 1: (F_r, F_t).
    pub fn squeeze_force(e: f64) -> [f64; 2] {
        film_force(e, |a| -2.0 * a.sin())
    }

    /// Stiffness and damping (dimensionless per unit ζ, force scale 6μΩR⁴/c², velocities per
    /// τ) in the (radial, tangential) frame of the line of centres at eccentricity `e`.
    pub fn coefficients_rt(e: f64) -> ([[f64; 2]; 2], [[f64; 2]; 2]) {
        let f = Self::wedge_force(e);
        let h = 1e-6 * e.max(1e-3);
        let (fp, fm) = (Self::wedge_force(e + h), Self::wedge_force(e - h));
        let d = [(fp[0] - fm[0]) / (2.0 * h), (fp[1] - fm[1]) / (2.0 * h)];
        let s = Self::squeeze_force(e);
        // K = −∂F/∂(u_r, u_t): a tangential displacement u_t = ε δψ turns the force with the
        // line of centres; C = −∂F/∂(u_r′, u_t′): u_t′ = ε ψ′ enters as (1 − 2ψ′) on the wedge
        let k = [[-d[0], f[1] / e], [-d[1], -f[0] / e]];
        let c = [[-s[0], 2.0 * f[0] / e], [-s[1], 2.0 * f[1] / e]];
        (k, c)
    }

    /// The operating point for a load `load_n` (N) along `frame` at speed `omega` (rad/s).
    pub fn operating_point(
        &self,
        load_n: f64,
        omega: f64,
        frame: &LoadFrame,
    ) -> Result<OperatingPoint, BearingError> {
        self.validate()?;
        crate::check_operating(load_n, omega)?;
        let (r, l, c, mu) = (
            self.radius_m,
            self.length_m,
            self.clearance_m,
            self.viscosity_pa_s,
        );
        // F = (6μΩR⁴/c²)(L/R) F̄
        let scale = 6.0 * mu * omega * r.powi(3) * l / (c * c);
        let wd = load_n / scale;
        let mag = |e: f64| {
            let f = Self::wedge_force(e);
            f[0].hypot(f[1])
        };
        // the same limit as the short and finite-length bearings: beyond ε = 0.995 the film is
        // thinner than 0.5 % of the clearance
        let e_max = crate::short::MAX_ECCENTRICITY;
        let (mut lo, mut hi) = (1e-9, e_max);
        if mag(hi) < wd {
            return Err(BearingError::NoEquilibrium {
                speed_rpm: omega * 30.0 / PI,
                load_n,
                eccentricity: e_max,
                detail: format!(
                    "the long-bearing film reaches eccentricity ratio {e_max} (minimum film {:.3e} m) before it carries the load",
                    c * (1.0 - e_max)
                ),
            });
        }
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if mag(mid) < wd {
                lo = mid;
            } else {
                hi = mid;
            }
            if hi - lo < 1e-15 {
                break;
            }
        }
        let e = 0.5 * (lo + hi);
        let f = Self::wedge_force(e);
        // attitude: the angle between the load line and the line of centres; the fluid force
        // is −(load), in the (r, t) frame of the line of centres at angle φ from the load
        let phi = f[1].atan2(-f[0]);
        let (krt, crt) = Self::coefficients_rt(e);
        // (r, t) → load frame (x′ perpendicular to the load, y′ opposite the load): the line of
        // centres points along the load turned by φ in the direction of rotation,
        // r̂ = (sin φ, −cos φ), t̂ = (cos φ, sin φ)
        let (rr, tt) = ([phi.sin(), -phi.cos()], [phi.cos(), phi.sin()]);
        let to_load = |m: &[[f64; 2]; 2]| {
            let q = [[rr[0], tt[0]], [rr[1], tt[1]]];
            let mut out = [[0.0; 2]; 2];
            for (i, row) in out.iter_mut().enumerate() {
                for (j, v) in row.iter_mut().enumerate() {
                    for a in 0..2 {
                        for b in 0..2 {
                            *v += q[i][a] * m[a][b] * q[j][b];
                        }
                    }
                }
            }
            out
        };
        let (kl, cl) = (to_load(&krt), to_load(&crt));
        // dimensionless k c/W and c c ω/W, then the rotor frame
        let a = kl.map(|row| row.map(|v| v / wd));
        let b = cl.map(|row| row.map(|v| v / wd));
        let k_load = kl.map(|row| row.map(|v| v * scale / c));
        let c_load = cl.map(|row| row.map(|v| v * scale / (c * omega)));
        let pos_load = [e * c * phi.sin(), -e * c * phi.cos()];
        let re = crate::film_reynolds(self.density_kg_m3, omega, r, c, mu);
        // friction: Couette over the whole film plus the pressure term ½ e W sin φ
        let couette = 2.0 * PI * mu * omega * r.powi(3) * l / (c * (1.0 - e * e).sqrt());
        let torque = couette + 0.5 * e * c * load_n * phi.sin();
        // peak pressure on a fine grid of the static π film
        let pmax = {
            let h3 = |x: f64| (1.0 - e * x.cos()).powi(3);
            let g = |x: f64| -e * x.cos();
            let c1 = -simpson(|x| g(x) / h3(x), PI, 2.0 * PI, N)
                / simpson(|x| 1.0 / h3(x), PI, 2.0 * PI, N);
            let (mut p, mut m) = (0.0f64, 0.0f64);
            let dx = PI / N as f64;
            for i in 0..N {
                let x = PI + (i as f64 + 0.5) * dx;
                p += (g(x) + c1) / h3(x) * dx;
                m = m.max(p);
            }
            m * 6.0 * mu * omega * r * r / (c * c)
        };
        Ok(OperatingPoint {
            load_n: Some(load_n),
            eccentricity_ratio: Some(e),
            attitude_angle_deg: Some(phi.to_degrees()),
            sommerfeld: Some(mu * omega / (2.0 * PI) * l * 2.0 * r / load_n * (r / c).powi(2)),
            min_film_m: Some(c * (1.0 - e)),
            max_pressure_pa: Some(pmax),
            flow_m3_s: Some(0.0),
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
        })
    }
}

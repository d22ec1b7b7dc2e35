//! Squeeze-film dampers: force coefficients for a centred circular orbit of radius `e = εc` at
//! whirl frequency ω, from Reynolds' equation with the journal not spinning (only squeeze).
//!
//! With journal radius R, land length L, radial clearance c and viscosity μ (no end seals, no
//! feed groove effect: open ends, p = 0 at both ends):
//!
//! | model | film | C (N·s/m) | K (N/m) |
//! |---|---|---|---|
//! | short | π (cavitated) | π μ R L³ / (2 c³ (1 − ε²)^{3/2}) | 2 μ ω R L³ ε / (c³ (1 − ε²)²) |
//! | short | 2π (full) | π μ R L³ / (c³ (1 − ε²)^{3/2}) | 0 |
//! | long | π | 12 π μ R³ L / (c³ (2 + ε²) √(1 − ε²)) | 24 μ ω R³ L ε / (c³ (2 + ε²)(1 − ε²)) |
//! | long | 2π | 24 π μ R³ L / (c³ (2 + ε²) √(1 − ε²)) | 0 |
//!
//! (Vance, *Rotordynamics of Turbomachinery*, 1988, ch. 6; San Andrés' SFD notes.) The damper
//! force opposes the orbital velocity (C) and, in the π film, pulls the journal towards the
//! centre (K, a "direct stiffness" that exists only while the orbit lasts). A centring spring
//! adds its stiffness to K. End seals raise the force towards the long-damper value: a user
//! factor is not offered yet (the short form is the conservative open-end limit).

use crate::BearingError;
use std::f64::consts::PI;

/// Short or long damper theory.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum SfdModel {
    /// short (L/D ≲ 0.25, open ends)
    Short,
    /// long (sealed ends, no axial flow)
    Long,
}

/// Cavitated (π) or full (2π) film.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum Film {
    /// half film: the negative pressures cavitate
    #[serde(rename = "pi")]
    Pi,
    /// full film: negative pressures sustained (pressurised damper)
    #[serde(rename = "2pi")]
    TwoPi,
}

/// A squeeze-film damper on a centred circular orbit.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct SqueezeFilmDamper {
    /// journal (damper) radius R, m
    pub radius_m: f64,
    /// land length L, m
    pub length_m: f64,
    /// radial clearance c, m
    pub clearance_m: f64,
    /// dynamic viscosity μ, Pa·s
    pub viscosity_pa_s: f64,
    /// orbit radius over clearance ε, in [0, 1)
    pub eccentricity_ratio: f64,
    /// short or long theory
    pub model: SfdModel,
    /// π or 2π film
    pub film: Film,
    /// centring-spring stiffness, N/m (0 if none)
    pub centring_stiffness_n_m: f64,
}

impl SqueezeFilmDamper {
    /// Check the inputs.
    pub fn validate(&self) -> Result<(), BearingError> {
        crate::check_positive(&[
            (self.radius_m, "radius"),
            (self.length_m, "length"),
            (self.clearance_m, "clearance"),
            (self.viscosity_pa_s, "viscosity"),
        ])?;
        let e = self.eccentricity_ratio;
        if !(e.is_finite() && (0.0..0.99).contains(&e)) {
            return Err(BearingError::invalid(
                "eccentricity_ratio",
                format!("{e} must be in [0, 0.99): the orbit radius over the clearance"),
            ));
        }
        if !(self.centring_stiffness_n_m.is_finite() && self.centring_stiffness_n_m >= 0.0) {
            return Err(BearingError::invalid(
                "centring_stiffness",
                format!("{} N/m must be >= 0", self.centring_stiffness_n_m),
            ));
        }
        Ok(())
    }

    /// Direct damping C (N·s/m) and direct stiffness K (N/m, including the centring spring)
    /// at whirl frequency `omega` (rad/s); the coefficients are isotropic with no
    /// cross-coupling for a centred circular orbit.
    pub fn coefficients(&self, omega: f64) -> Result<(f64, f64), BearingError> {
        self.validate()?;
        if !(omega.is_finite() && omega >= 0.0) {
            return Err(BearingError::invalid(
                "speed",
                format!("whirl frequency {omega} rad/s must be >= 0"),
            ));
        }
        let (mu, r, l, c, e) = (
            self.viscosity_pa_s,
            self.radius_m,
            self.length_m,
            self.clearance_m,
            self.eccentricity_ratio,
        );
        let s = 1.0 - e * e;
        let c3 = c * c * c;
        let (cc, kk) = match (self.model, self.film) {
            (SfdModel::Short, Film::Pi) => (
                PI * mu * r * l.powi(3) / (2.0 * c3 * s.powf(1.5)),
                2.0 * mu * omega * r * l.powi(3) * e / (c3 * s * s),
            ),
            (SfdModel::Short, Film::TwoPi) => (PI * mu * r * l.powi(3) / (c3 * s.powf(1.5)), 0.0),
            (SfdModel::Long, Film::Pi) => (
                12.0 * PI * mu * r.powi(3) * l / (c3 * (2.0 + e * e) * s.sqrt()),
                24.0 * mu * omega * r.powi(3) * l * e / (c3 * (2.0 + e * e) * s),
            ),
            (SfdModel::Long, Film::TwoPi) => (
                24.0 * PI * mu * r.powi(3) * l / (c3 * (2.0 + e * e) * s.sqrt()),
                0.0,
            ),
        };
        Ok((cc, kk + self.centring_stiffness_n_m))
    }
}

impl SqueezeFilmDamper {
    /// The damper's coefficients at whirl frequency `omega` (rad/s) as an operating point.
    pub fn operating_point(&self, omega: f64) -> Result<crate::OperatingPoint, BearingError> {
        let (cc, kk) = self.coefficients(omega)?;
        Ok(crate::OperatingPoint {
            eccentricity_ratio: Some(self.eccentricity_ratio),
            min_film_m: Some(self.clearance_m * (1.0 - self.eccentricity_ratio)),
            k: [[kk, 0.0], [0.0, kk]],
            c: [[cc, 0.0], [0.0, cc]],
            whirl_hz: Some(crate::round_significant(
                omega / (2.0 * std::f64::consts::PI),
                12,
            )),
            ..crate::OperatingPoint::at_speed(omega)
        })
    }
}

//! Rolling-element bearings: radial stiffness of ball (deep-groove, angular-contact) and
//! cylindrical roller bearings from the Hertzian contact of every element and the load
//! distribution over the elements; or, as `model = "gargiulo"`, from the empirical formulas of
//! Gargiulo (1980) that ROSS uses.
//!
//! # Contact (model `hertz`)
//!
//! **Ball.** Each ball touches the inner and the outer raceway in an elliptical Hertzian point
//! contact. With ball diameter D, pitch diameter d_m, contact angle α, γ = D cos α / d_m and the
//! groove curvature factors f = r_groove / D, the principal radii of relative curvature are
//! (Harris & Kotzalas, *Rolling Bearing Analysis*, 5th ed., ch. 2)
//!
//! ```text
//! inner: R_x = D (1 − γ)/2,  R_y = f_i D / (2 f_i − 1)
//! outer: R_x = D (1 + γ)/2,  R_y = f_o D / (2 f_o − 1)
//! ```
//!
//! (x rolling direction, y transverse). For `1/R = 1/R_x + 1/R_y` and the ellipticity
//! k = a/b (a the semi-axis along the larger of R_x, R_y) from the **exact** Hertz condition
//! `R_y/R_x = (k² E(m) − K(m)) / (K(m) − E(m))`, `m = 1 − 1/k²`, solved by bisection with the
//! complete elliptic integrals K, E computed exactly (Carlson's R_F, R_D; written cancellation
//! free as `R_y/R_x = k² (3 K / R_D(0, 1−m, 1) − 1)`):
//!
//! ```text
//! a = (3 k² E Q R / (π E*))^{1/3},  b = a / k,  p_max = 3 Q / (2 π a b)
//! δ = K(m) (9 Q² / (8 π² E*² k² E(m) R))^{1/3}       so  Q = K_c δ^{3/2}
//! ```
//!
//! with `1/E* = (1 − ν₁²)/E₁ + (1 − ν₂²)/E₂` (Johnson, *Contact Mechanics*, §3.4; for k = 1 this
//! is the sphere formula δ = (9Q²/(16 E*² R_s))^{1/3}). The Hamrock–Brewe (1983) curve fits
//! `k ≈ 1.0339 (R_y/R_x)^0.636`, `E ≈ 1.0003 + 0.5968 R_x/R_y`, `K ≈ 1.5277 + 0.6023 ln(R_y/R_x)`
//! are provided ([`hamrock_brewe`]) and compared with the exact values in the tests; the bearing
//! uses the exact values. Inner and outer contacts act in series:
//! `K_n = (K_i^{−2/3} + K_o^{−2/3})^{−3/2}`, `Q = K_n δ_n^{3/2}`.
//!
//! **Roller.** Line contact after Palmgren (Harris & Kotzalas): `δ = 3.84·10⁻⁵ Q^0.9 / l^0.8`
//! per contact with δ in mm, Q in N and the effective roller length l in mm. In SI (δ, l in m):
//! `δ = 3.84·10⁻⁵ · 10⁻³ · (10³)^{−0.8} Q^0.9 / l^0.8 = 1.5287·10⁻¹⁰ Q^0.9 / l^0.8`. Inner and outer
//! contacts are the same in this formula, so `δ_n = 2δ` and `Q = K_n δ_n^{10/9}` with
//! `K_n = (l^0.8 / (2 · 1.5287·10⁻¹⁰))^{10/9}`. Palmgren's formula is empirical for steel on
//! steel: it does not use E, ν (they enter only the line-contact pressure
//! `p_max = √(Q E* / (π l R_x))`) nor the raceway curvatures.
//!
//! # Load distribution
//!
//! Rigid rings; the inner ring (with the shaft) moves by u relative to the outer ring. The
//! elements sit at `ψ_j = ψ_cage + 2πj/Z` from the load line (ψ_cage = 0: one element on the
//! load line), measured in the direction of rotation. Element j is compressed by
//! `δ_j = cos α · (u·e_j − P_d/2)₊` (P_d the diametral clearance, e_j the unit vector towards the
//! element) and carries `Q_j = K_n δ_j^n` (n = 3/2 ball, 10/9 roller). The radial load is
//! `F_r = Σ Q_j cos α cos ψ_j`: for an arrangement symmetric about the load line this is one
//! equation for the deflection along the load δ_r, monotonic in δ_r, solved by bisection
//! between P_d/2 and a doubled upper bound to 1e-15. An unsymmetric cage position then moves the
//! ring sideways a little: Newton's method with a line search on the convex potential
//! `Σ K_n δ_j^{n+1}/(n+1) − L·u` refines the full 2-D equilibrium (a no-op when symmetric).
//! The stiffness is the analytic tangent
//!
//! ```text
//! K = Σ_j n K_n δ_j^{n−1} cos²α e_j e_jᵀ            (load frame, 2×2, symmetric)
//! ```
//!
//! Assumptions: radial load only, the contact angle is fixed and the axial ring position held
//! (angular-contact bearings as in a preloaded pair; an axial load is not modelled), no preload
//! (clearance ≥ 0), rigid rings and housing, no elastohydrodynamic film, and **centrifugal and
//! gyroscopic element forces neglected**: the speed only labels the operating point. With
//! clearance and a light load only the element on the load line may be compressed; the
//! stiffness perpendicular to the load is then zero (this model has no other source of it).
//!
//! # Damping
//!
//! There is no physical damping model: `C = β K` with β = 1.25·10⁻⁵ s by default (`damping_ratio`),
//! an **estimate** in the middle of the range (0.25…2.5)·10⁻⁵ s that Kramer (*Dynamics of Rotors
//! and Foundations*, 1993) gives for rolling bearings, and the value ROSS uses.
//!
//! # Gargiulo (model `gargiulo`)
//!
//! As ROSS's `BallBearingElement` / `RollerBearingElement` (SI: D, l in m, F in N, k in N/m):
//! ball `k_load = 13·10⁶ Z^{2/3} D^{1/3} F^{1/3} cos^{5/3} α`, roller
//! `k_load = 1·10⁹ Z^0.9 l^0.8 F^0.1 cos^1.9 α`; the stiffness perpendicular to the load is
//! `ratio(Z) · k_load` with ratio through (Z = 8, 12, 16) → ball (0.46, 0.64, 0.73), roller
//! (0.49, 0.66, 0.74), the quadratic through the three points otherwise (extrapolated outside,
//! as ROSS does). No clearance, no curvature, no material enter.

use crate::{BearingError, LoadFrame, OperatingPoint, mat_rotate};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Default Young's modulus of bearing steel (AISI 52100), Pa.
pub const DEFAULT_YOUNGS_MODULUS: f64 = 208e9;
/// Default Poisson's ratio of bearing steel.
pub const DEFAULT_POISSON: f64 = 0.3;
/// Default damping-to-stiffness ratio β, s (C = β K): an estimate, see the module docs.
pub const DEFAULT_DAMPING_RATIO: f64 = 1.25e-5;
/// What the damping of a rolling-element bearing is.
pub const DAMPING_NOTE: &str = "estimate, not a physical model: C = beta*K (Kramer 1993: beta = 0.25e-5 to 2.5e-5 s for rolling-element bearings)";
/// Palmgren's line-contact constant in SI: δ = PALMGREN_SI · Q^0.9 / l^0.8 (m, N, m) per contact,
/// from 3.84e-5 in mm, N.
pub const PALMGREN_SI: f64 = 3.84e-5 * 1e-3 * 3.981_071_705_534_972e-3;

/// Ball or roller.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum ElementKind {
    /// ball (point contact)
    Ball,
    /// cylindrical roller (line contact)
    Roller,
}

/// Stiffness model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum RollingModel {
    /// Hertzian contact and load distribution (default)
    Hertz,
    /// Gargiulo's (1980) empirical formulas, as in ROSS
    Gargiulo,
}

/// A rolling-element bearing.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RollingBearing {
    /// ball or roller
    pub kind: ElementKind,
    /// stiffness model
    pub model: RollingModel,
    /// number of rolling elements Z
    pub element_count: usize,
    /// ball or roller diameter D, m
    pub element_diameter_m: f64,
    /// pitch diameter d_m, m
    pub pitch_diameter_m: f64,
    /// contact angle α, rad (0 for deep-groove and cylindrical roller bearings)
    pub contact_angle_rad: f64,
    /// groove curvature factors [f_i, f_o] = groove radius / D (balls, Hertz model), > 0.5
    pub curvature: Option<[f64; 2]>,
    /// effective roller length l, m (rollers)
    pub roller_length_m: Option<f64>,
    /// diametral clearance P_d, m (≥ 0)
    pub clearance_m: f64,
    /// Young's modulus of rings and elements, Pa
    pub youngs_modulus_pa: f64,
    /// Poisson's ratio of rings and elements
    pub poisson: f64,
    /// β in C = β K, s (an estimate)
    pub damping_ratio_s: f64,
    /// angle of the first element from the load line, in the direction of rotation, rad
    pub cage_angle_rad: f64,
}

/// The largest Young's modulus accepted, Pa (10 TPa: above any bearing material; diamond is
/// ~1.2 TPa). Larger values are input slips (GPa for Pa) and overflow the Hertz constants.
pub const MAX_YOUNGS_MODULUS: f64 = 1e13;

impl RollingBearing {
    /// A deep-groove ball bearing (α = 0, no clearance, steel, β default, Hertz model).
    pub fn ball(z: usize, d: f64, d_m: f64, curvature: [f64; 2]) -> Self {
        RollingBearing {
            kind: ElementKind::Ball,
            model: RollingModel::Hertz,
            element_count: z,
            element_diameter_m: d,
            pitch_diameter_m: d_m,
            contact_angle_rad: 0.0,
            curvature: Some(curvature),
            roller_length_m: None,
            clearance_m: 0.0,
            youngs_modulus_pa: DEFAULT_YOUNGS_MODULUS,
            poisson: DEFAULT_POISSON,
            damping_ratio_s: DEFAULT_DAMPING_RATIO,
            cage_angle_rad: 0.0,
        }
    }

    /// A cylindrical roller bearing (α = 0, no clearance, steel, β default, Hertz model).
    pub fn roller(z: usize, d: f64, d_m: f64, length: f64) -> Self {
        RollingBearing {
            kind: ElementKind::Roller,
            curvature: None,
            roller_length_m: Some(length),
            ..Self::ball(z, d, d_m, [0.52, 0.52])
        }
    }

    /// Check the inputs.
    pub fn validate(&self) -> Result<(), BearingError> {
        if self.element_count < 3 {
            return Err(BearingError::invalid(
                "element_count",
                format!(
                    "{} rolling elements: a bearing needs at least 3",
                    self.element_count
                ),
            ));
        }
        crate::check_positive(&[
            (self.element_diameter_m, "element_diameter"),
            (self.pitch_diameter_m, "pitch_diameter"),
            (self.youngs_modulus_pa, "youngs_modulus"),
        ])?;
        let (d, dm, z) = (
            self.element_diameter_m,
            self.pitch_diameter_m,
            self.element_count,
        );
        if dm <= d {
            return Err(BearingError::invalid(
                "pitch_diameter",
                format!(
                    "{} m must be larger than the element diameter {} m",
                    crate::num(dm),
                    crate::num(d)
                ),
            ));
        }
        if dm * (PI / z as f64).sin() < d {
            return Err(BearingError::invalid(
                "element_count",
                format!(
                    "{z} elements of {} m do not fit on a pitch circle of {} m (at most {})",
                    crate::num(d),
                    crate::num(dm),
                    (PI / (d / dm).asin()).floor()
                ),
            ));
        }
        let a = self.contact_angle_rad;
        if !(a.is_finite() && (0.0..PI / 2.0).contains(&a)) {
            return Err(BearingError::invalid(
                "contact_angle",
                format!("{a} rad must be in [0, 90°)"),
            ));
        }
        if !(self.clearance_m.is_finite() && self.clearance_m >= 0.0) {
            return Err(BearingError::invalid(
                "clearance",
                format!(
                    "{} m: the diametral clearance must be >= 0 (preload is not modelled)",
                    crate::num(self.clearance_m)
                ),
            ));
        }
        if self.clearance_m >= d {
            return Err(BearingError::invalid(
                "clearance",
                format!(
                    "{} m: a diametral clearance as large as the rolling element ({} m) leaves the element loose; bearing clearances are micrometres",
                    crate::num(self.clearance_m),
                    crate::num(d)
                ),
            ));
        }
        if self.youngs_modulus_pa > MAX_YOUNGS_MODULUS {
            return Err(BearingError::invalid(
                "youngs_modulus",
                format!(
                    "{} Pa is above {} Pa: no bearing material is that stiff (steel 208 GPa, silicon nitride 310 GPa, diamond ~1.2 TPa)",
                    crate::num(self.youngs_modulus_pa),
                    crate::num(MAX_YOUNGS_MODULUS)
                ),
            ));
        }
        if !(self.poisson.is_finite() && (0.0..0.5).contains(&self.poisson)) {
            return Err(BearingError::invalid(
                "poisson",
                format!("{} must be in [0, 0.5)", self.poisson),
            ));
        }
        if !(self.damping_ratio_s.is_finite() && self.damping_ratio_s >= 0.0) {
            return Err(BearingError::invalid(
                "damping_ratio",
                format!("{} s must be >= 0", self.damping_ratio_s),
            ));
        }
        if !self.cage_angle_rad.is_finite() {
            return Err(BearingError::invalid(
                "cage_angle",
                "must be a finite angle",
            ));
        }
        match self.kind {
            ElementKind::Ball => {
                if self.model == RollingModel::Hertz {
                    let Some([fi, fo]) = self.curvature else {
                        return Err(BearingError::invalid(
                            "curvature",
                            "a ball bearing needs the groove curvature factors [f_i, f_o] (groove radius / ball diameter, typically 0.515 to 0.53)",
                        ));
                    };
                    for (f, name) in [(fi, "inner"), (fo, "outer")] {
                        if !(f.is_finite() && f > 0.5) {
                            return Err(BearingError::invalid(
                                "curvature",
                                format!(
                                    "{name} groove curvature factor {f} must be > 0.5 (groove radius larger than the ball radius)"
                                ),
                            ));
                        }
                    }
                }
            }
            ElementKind::Roller => {
                let l = self.roller_length_m.ok_or_else(|| {
                    BearingError::invalid(
                        "roller_length",
                        "a roller bearing needs the effective roller length",
                    )
                })?;
                crate::check_positive(&[(l, "roller_length")])?;
            }
        }
        if self.model == RollingModel::Gargiulo && self.clearance_m > 0.0 {
            return Err(BearingError::invalid(
                "clearance",
                "the Gargiulo formula has no clearance; use model = \"hertz\" or clearance = 0",
            ));
        }
        Ok(())
    }

    /// Load–deflection exponent n: 3/2 (ball), 10/9 (roller).
    pub fn exponent(&self) -> f64 {
        match self.kind {
            ElementKind::Ball => 1.5,
            ElementKind::Roller => 10.0 / 9.0,
        }
    }

    /// Effective modulus E* of two bodies of the bearing's material, Pa.
    pub fn effective_modulus(&self) -> f64 {
        effective_modulus(
            self.youngs_modulus_pa,
            self.poisson,
            self.youngs_modulus_pa,
            self.poisson,
        )
    }

    /// Principal radii of relative curvature `[[R_x, R_y] inner, [R_x, R_y] outer]`, m (R_y is
    /// infinite for a roller).
    pub fn contact_radii(&self) -> [[f64; 2]; 2] {
        let d = self.element_diameter_m;
        let g = d * self.contact_angle_rad.cos() / self.pitch_diameter_m;
        let ry = |f: f64| f * d / (2.0 * f - 1.0);
        let (ryi, ryo) = match (self.kind, self.curvature) {
            (ElementKind::Ball, Some([fi, fo])) => (ry(fi), ry(fo)),
            _ => (f64::INFINITY, f64::INFINITY),
        };
        [[0.5 * d * (1.0 - g), ryi], [0.5 * d * (1.0 + g), ryo]]
    }

    /// The element's load–deflection constant K_n (inner and outer contacts in series) in
    /// `Q = K_n δ_n^n`, SI (N/m^n), and the exponent n (Hertz model).
    pub fn load_deflection_constant(&self) -> Result<(f64, f64), BearingError> {
        self.validate()?;
        let n = self.exponent();
        let kn = match self.kind {
            ElementKind::Ball => {
                let [[rxi, ryi], [rxo, ryo]] = self.contact_radii();
                let es = self.effective_modulus();
                let ki = point_contact_constant(rxi, ryi, es);
                let ko = point_contact_constant(rxo, ryo, es);
                (ki.powf(-2.0 / 3.0) + ko.powf(-2.0 / 3.0)).powf(-1.5)
            }
            ElementKind::Roller => {
                let l = self.roller_length_m.unwrap_or(f64::NAN);
                (l.powf(0.8) / (2.0 * PALMGREN_SI)).powf(10.0 / 9.0)
            }
        };
        Ok((kn, n))
    }

    /// Element angles ψ_j from the load line, rad.
    pub fn element_angles(&self) -> Vec<f64> {
        let z = self.element_count;
        (0..z)
            .map(|j| self.cage_angle_rad + 2.0 * PI * j as f64 / z as f64)
            .collect()
    }

    /// The force the rolling elements exert on the inner ring's surroundings — i.e. the load
    /// they carry — for a ring displacement `u` (m) in the load frame (x′ perpendicular to the
    /// load, y′ opposite to it): `Σ Q_j cos α e_j` (N, load frame). At equilibrium it equals the
    /// load vector (0, −W); its Jacobian is the stiffness. Hertz model only.
    pub fn ring_force(&self, u: [f64; 2]) -> Result<[f64; 2], BearingError> {
        if self.model != RollingModel::Hertz {
            return Err(BearingError::invalid(
                "model",
                "the element forces need model = \"hertz\"",
            ));
        }
        let (kn, n) = self.load_deflection_constant()?;
        let f = self.sums(kn, n, u);
        Ok(f.force)
    }

    /// Element deflections, forces, stiffness and potential at ring displacement u.
    fn sums(&self, kn: f64, n: f64, u: [f64; 2]) -> Sums {
        let ca = self.contact_angle_rad.cos();
        let half = 0.5 * self.clearance_m;
        let mut s = Sums {
            force: [0.0; 2],
            k: [[0.0; 2]; 2],
            potential: 0.0,
            loads: Vec::with_capacity(self.element_count),
        };
        // an element at 90° to the displacement (cos ψ = 6e-17 in floating point) is not loaded
        let tiny = 1e-12 * u[0].hypot(u[1]);
        for psi in self.element_angles() {
            let e = [psi.sin(), -psi.cos()];
            let gap = u[0] * e[0] + u[1] * e[1] - half;
            let d = ca * gap;
            if gap <= tiny {
                s.loads.push(0.0);
                continue;
            }
            let q = kn * d.powf(n);
            s.loads.push(q);
            s.potential += q * d / (n + 1.0);
            let kt = n * kn * d.powf(n - 1.0) * ca * ca;
            for i in 0..2 {
                s.force[i] += q * ca * e[i];
                for j in 0..2 {
                    s.k[i][j] += kt * e[i] * e[j];
                }
            }
        }
        s
    }

    /// Solve the load distribution and the coefficients for a radial load `load_n` (N, the
    /// force of the shaft on the bearing) acting along `frame`, at speed `omega` (rad/s; the
    /// speed only labels the point: centrifugal effects are neglected).
    pub fn solve(
        &self,
        load_n: f64,
        omega: f64,
        frame: &LoadFrame,
    ) -> Result<RollingSolution, BearingError> {
        self.validate()?;
        if !(load_n.is_finite() && load_n > 0.0) {
            return Err(BearingError::invalid(
                "load",
                format!("{load_n} N must be a finite radial load > 0"),
            ));
        }
        if !(omega.is_finite() && omega >= 0.0) {
            return Err(BearingError::invalid(
                "speed",
                format!("{omega} rad/s must be a finite speed >= 0"),
            ));
        }
        match self.model {
            RollingModel::Hertz => self.solve_hertz(load_n, omega, frame),
            RollingModel::Gargiulo => Ok(self.solve_gargiulo(load_n, omega, frame)),
        }
    }

    /// The operating point (coefficients in the rotor frame) of [`RollingBearing::solve`].
    pub fn operating_point(
        &self,
        load_n: f64,
        omega: f64,
        frame: &LoadFrame,
    ) -> Result<OperatingPoint, BearingError> {
        Ok(self.solve(load_n, omega, frame)?.point)
    }

    fn solve_hertz(
        &self,
        w: f64,
        omega: f64,
        frame: &LoadFrame,
    ) -> Result<RollingSolution, BearingError> {
        let (kn, n) = self.load_deflection_constant()?;
        let no_eq = |detail: String| BearingError::NoEquilibrium {
            speed_rpm: omega * 30.0 / PI,
            load_n: w,
            eccentricity: 0.0,
            detail,
        };
        if !self.element_angles().iter().any(|p| p.cos() > 1e-12) {
            return Err(no_eq("no rolling element faces the load".into()));
        }
        // 1-D: the load-line component, monotonic in δ_r for δ_r > P_d/2
        let radial = |dr: f64| -self.sums(kn, n, [0.0, -dr]).force[1];
        let mut lo = 0.5 * self.clearance_m;
        let mut hi = lo.max(1e-9) * 2.0;
        let mut grow = 0;
        while radial(hi) < w {
            lo = hi;
            hi *= 2.0;
            grow += 1;
            if grow > 200 || !hi.is_finite() {
                return Err(no_eq("no ring deflection carries the load".into()));
            }
        }
        for _ in 0..300 {
            let mid = 0.5 * (lo + hi);
            if radial(mid) < w {
                lo = mid;
            } else {
                hi = mid;
            }
            if hi - lo <= 1e-15 * hi {
                break;
            }
        }
        let mut u = [0.0, -0.5 * (lo + hi)];
        // 2-D refinement (Newton with a line search on the convex potential)
        let load = [0.0, -w];
        let pot = |s: &Sums, u: [f64; 2]| s.potential - (load[0] * u[0] + load[1] * u[1]);
        let mut s = self.sums(kn, n, u);
        for _ in 0..100 {
            let g = [s.force[0] - load[0], s.force[1] - load[1]];
            if g[0].hypot(g[1]) <= 1e-13 * w {
                break;
            }
            let mut k = s.k;
            let tr = k[0][0] + k[1][1];
            let mut det = k[0][0] * k[1][1] - k[0][1] * k[1][0];
            if det <= 1e-12 * tr * tr {
                // one loaded element: regularise the sideways direction
                k[0][0] += 1e-6 * tr;
                k[1][1] += 1e-6 * tr;
                det = k[0][0] * k[1][1] - k[0][1] * k[1][0];
            }
            let step = [
                -(k[1][1] * g[0] - k[0][1] * g[1]) / det,
                -(-k[1][0] * g[0] + k[0][0] * g[1]) / det,
            ];
            let p0 = pot(&s, u);
            let slope = g[0] * step[0] + g[1] * step[1];
            let mut t = 1.0;
            loop {
                let un = [u[0] + t * step[0], u[1] + t * step[1]];
                let sn = self.sums(kn, n, un);
                if pot(&sn, un) <= p0 + 1e-4 * t * slope || t < 1e-12 {
                    u = un;
                    s = sn;
                    break;
                }
                t *= 0.5;
            }
        }
        let resid = (s.force[0] - load[0]).hypot(s.force[1] - load[1]);
        if resid > 1e-9 * w {
            return Err(no_eq(format!(
                "the load distribution did not converge (residual {resid:.3e} N)"
            )));
        }
        let k_load = s.k;
        let beta = self.damping_ratio_s;
        let c_load = [
            [beta * k_load[0][0], beta * k_load[0][1]],
            [beta * k_load[1][0], beta * k_load[1][1]],
        ];
        let (q_max, j_max) = s
            .loads
            .iter()
            .enumerate()
            .fold((0.0, 0), |a, (j, &q)| if q > a.0 { (q, j) } else { a });
        let p_max = self.max_pressure(q_max);
        let loaded = s.loads.iter().filter(|&&q| q > 0.0).count();
        let angles = self.element_angles();
        Ok(RollingSolution {
            point: self.point(w, omega, frame, &k_load, &c_load, Some(u), Some(p_max)),
            model: RollingModel::Hertz,
            stiffness_load_frame: k_load,
            ring_displacement_m: Some(u),
            deflection_along_load_m: Some(-u[1]),
            load_deflection_constant: Some(kn),
            exponent: Some(n),
            loaded_elements: Some(loaded),
            element_angles_deg: Some(angles.iter().map(|a| a.to_degrees()).collect()),
            element_loads_n: Some(s.loads),
            max_element_load_n: Some(q_max),
            max_element_angle_deg: Some(angles[j_max].to_degrees()),
            max_contact_pressure_pa: Some(p_max),
            damping: DAMPING_NOTE,
            speed_note: SPEED_NOTE,
        })
    }

    /// Largest Hertz pressure of the inner and outer contacts of an element carrying `q` N.
    pub fn max_pressure(&self, q: f64) -> f64 {
        if q <= 0.0 {
            return 0.0;
        }
        let es = self.effective_modulus();
        let radii = self.contact_radii();
        radii
            .iter()
            .map(|&[rx, ry]| match self.kind {
                ElementKind::Ball => hertz_point_contact(rx, ry, es, q).max_pressure_pa,
                ElementKind::Roller => {
                    let l = self.roller_length_m.unwrap_or(f64::NAN);
                    (q * es / (PI * l * rx)).sqrt()
                }
            })
            .fold(0.0, f64::max)
    }

    fn solve_gargiulo(&self, w: f64, omega: f64, frame: &LoadFrame) -> RollingSolution {
        let (k_load, k_perp) = gargiulo(
            self.kind,
            self.element_count,
            self.element_diameter_m,
            self.roller_length_m.unwrap_or(f64::NAN),
            w,
            self.contact_angle_rad,
        );
        let k = [[k_perp, 0.0], [0.0, k_load]];
        let beta = self.damping_ratio_s;
        let c = [[beta * k_perp, 0.0], [0.0, beta * k_load]];
        RollingSolution {
            point: self.point(w, omega, frame, &k, &c, None, None),
            model: RollingModel::Gargiulo,
            stiffness_load_frame: k,
            ring_displacement_m: None,
            deflection_along_load_m: None,
            load_deflection_constant: None,
            exponent: None,
            loaded_elements: None,
            element_angles_deg: None,
            element_loads_n: None,
            max_element_load_n: None,
            max_element_angle_deg: None,
            max_contact_pressure_pa: None,
            damping: DAMPING_NOTE,
            speed_note: SPEED_NOTE,
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn point(
        &self,
        w: f64,
        omega: f64,
        frame: &LoadFrame,
        k: &[[f64; 2]; 2],
        c: &[[f64; 2]; 2],
        u: Option<[f64; 2]>,
        p_max: Option<f64>,
    ) -> OperatingPoint {
        OperatingPoint {
            load_n: Some(w),
            max_pressure_pa: p_max,
            journal_position_m: u.map(|u| frame.to_rotor(u)),
            k: mat_rotate(k, frame),
            c: mat_rotate(c, frame),
            ..OperatingPoint::at_speed(omega)
        }
    }
}

/// What the speed of a rolling-bearing operating point means.
pub const SPEED_NOTE: &str =
    "the speed only labels the point: centrifugal and gyroscopic element forces are neglected";

struct Sums {
    force: [f64; 2],
    k: [[f64; 2]; 2],
    potential: f64,
    loads: Vec<f64>,
}

/// A solved rolling-bearing operating point with the load distribution. In the
/// [`OperatingPoint`], `eccentricity_ratio` and `min_film_m` are 0 (not applicable: no film is
/// modelled), `max_pressure_pa` is the largest Hertz contact pressure and
/// `journal_position_m` the inner-ring displacement (rotor frame).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RollingSolution {
    /// the coefficients in the rotor frame (C is an estimate: [`DAMPING_NOTE`])
    pub point: OperatingPoint,
    /// the model used
    pub model: RollingModel,
    /// stiffness in the load frame (x′ perpendicular to the load, y′ opposite to it), N/m
    pub stiffness_load_frame: [[f64; 2]; 2],
    /// inner-ring displacement in the load frame, m (Hertz model)
    pub ring_displacement_m: Option<[f64; 2]>,
    /// deflection along the load δ_r, m (Hertz model)
    pub deflection_along_load_m: Option<f64>,
    /// element load–deflection constant K_n, N/m^n (Hertz model)
    pub load_deflection_constant: Option<f64>,
    /// load–deflection exponent n (Hertz model)
    pub exponent: Option<f64>,
    /// number of elements carrying load (Hertz model)
    pub loaded_elements: Option<usize>,
    /// element angles from the load line, deg (Hertz model)
    pub element_angles_deg: Option<Vec<f64>>,
    /// element (normal contact) loads Q_j, N (Hertz model)
    pub element_loads_n: Option<Vec<f64>>,
    /// Q_max, N (Hertz model)
    pub max_element_load_n: Option<f64>,
    /// angle of the most loaded element from the load line, deg (Hertz model)
    pub max_element_angle_deg: Option<f64>,
    /// largest Hertz contact pressure (inner or outer contact of the most loaded element), Pa
    pub max_contact_pressure_pa: Option<f64>,
    /// the damping is an estimate
    pub damping: &'static str,
    /// what the speed means
    pub speed_note: &'static str,
}

/// Gargiulo's (1980) stiffnesses (load direction, perpendicular), N/m, as in ROSS: `d` the ball
/// diameter (m, balls), `l` the roller length (m, rollers), `f` the radial load (N), `alpha`
/// the contact angle (rad).
pub fn gargiulo(kind: ElementKind, z: usize, d: f64, l: f64, f: f64, alpha: f64) -> (f64, f64) {
    let zf = z as f64;
    let (k, ratios) = match kind {
        ElementKind::Ball => (
            13.0e6
                * zf.powf(2.0 / 3.0)
                * d.powf(1.0 / 3.0)
                * f.powf(1.0 / 3.0)
                * alpha.cos().powf(5.0 / 3.0),
            [0.46, 0.64, 0.73],
        ),
        ElementKind::Roller => (
            1.0e9 * zf.powf(0.9) * l.powf(0.8) * f.powf(0.1) * alpha.cos().powf(1.9),
            [0.49, 0.66, 0.74],
        ),
    };
    // the quadratic through (8, r0), (12, r1), (16, r2)
    let (x0, x1, x2) = (8.0, 12.0, 16.0);
    let r = ratios[0] * (zf - x1) * (zf - x2) / ((x0 - x1) * (x0 - x2))
        + ratios[1] * (zf - x0) * (zf - x2) / ((x1 - x0) * (x1 - x2))
        + ratios[2] * (zf - x0) * (zf - x1) / ((x2 - x0) * (x2 - x1));
    (k, r * k)
}

/// `E* = 1 / ((1 − ν₁²)/E₁ + (1 − ν₂²)/E₂)`, Pa.
pub fn effective_modulus(e1: f64, nu1: f64, e2: f64, nu2: f64) -> f64 {
    1.0 / ((1.0 - nu1 * nu1) / e1 + (1.0 - nu2 * nu2) / e2)
}

/// Carlson's symmetric elliptic integral R_F(x, y, z) (duplication; relative error ~1e-16).
pub fn carlson_rf(x: f64, y: f64, z: f64) -> f64 {
    let (mut x, mut y, mut z) = (x, y, z);
    for _ in 0..100 {
        let (sx, sy, sz) = (x.sqrt(), y.sqrt(), z.sqrt());
        let lam = sx * (sy + sz) + sy * sz;
        x = 0.25 * (x + lam);
        y = 0.25 * (y + lam);
        z = 0.25 * (z + lam);
        let ave = (x + y + z) / 3.0;
        let (dx, dy, dz) = ((ave - x) / ave, (ave - y) / ave, (ave - z) / ave);
        if dx.abs().max(dy.abs()).max(dz.abs()) < 1e-4 {
            let e2 = dx * dy - dz * dz;
            let e3 = dx * dy * dz;
            return (1.0 + (e2 / 24.0 - 0.1 - 3.0 / 44.0 * e3) * e2 + e3 / 14.0) / ave.sqrt();
        }
    }
    f64::NAN
}

/// Carlson's symmetric elliptic integral R_D(x, y, z) (duplication; relative error ~1e-16).
pub fn carlson_rd(x: f64, y: f64, z: f64) -> f64 {
    let (mut x, mut y, mut z) = (x, y, z);
    let (mut sum, mut fac) = (0.0, 1.0);
    for _ in 0..100 {
        let (sx, sy, sz) = (x.sqrt(), y.sqrt(), z.sqrt());
        let lam = sx * (sy + sz) + sy * sz;
        sum += fac / (sz * (z + lam));
        fac *= 0.25;
        x = 0.25 * (x + lam);
        y = 0.25 * (y + lam);
        z = 0.25 * (z + lam);
        let ave = 0.2 * (x + y + 3.0 * z);
        let (dx, dy, dz) = ((ave - x) / ave, (ave - y) / ave, (ave - z) / ave);
        if dx.abs().max(dy.abs()).max(dz.abs()) < 1e-4 {
            let (c1, c2, c3, c4) = (3.0 / 14.0, 1.0 / 6.0, 9.0 / 22.0, 3.0 / 26.0);
            let (c5, c6) = (0.25 * c3, 1.5 * c4);
            let ea = dx * dy;
            let eb = dz * dz;
            let ec = ea - eb;
            let ed = ea - 6.0 * eb;
            let ee = ed + ec + ec;
            return 3.0 * sum
                + fac
                    * (1.0
                        + ed * (-c1 + c5 * ed - c6 * dz * ee)
                        + dz * (c2 * ee + dz * (-c3 * ec + dz * c4 * ea)))
                    / (ave * ave.sqrt());
        }
    }
    f64::NAN
}

/// Complete elliptic integral of the first kind K(m), parameter m = k² < 1.
pub fn ellip_k(m: f64) -> f64 {
    carlson_rf(0.0, 1.0 - m, 1.0)
}

/// Complete elliptic integral of the second kind E(m), parameter m = k² ≤ 1.
pub fn ellip_e(m: f64) -> f64 {
    carlson_rf(0.0, 1.0 - m, 1.0) - m / 3.0 * carlson_rd(0.0, 1.0 - m, 1.0)
}

/// Exact Hertz ellipticity k = a/b ≥ 1 for a curvature-radius ratio `ratio` = R_large/R_small
/// (≥ 1), with K(m) and E(m), m = 1 − 1/k²: `(k, K, E)`.
pub fn exact_ellipticity(ratio: f64) -> (f64, f64, f64) {
    let ratio = if ratio < 1.0 { 1.0 / ratio } else { ratio };
    let g = |k: f64| {
        let m = 1.0 - 1.0 / (k * k);
        let rd = carlson_rd(0.0, 1.0 - m, 1.0);
        k * k * (3.0 * ellip_k(m) / rd - 1.0)
    };
    if ratio == 1.0 {
        return (1.0, PI / 2.0, PI / 2.0);
    }
    let (mut lo, mut hi) = (1.0, 2.0);
    while g(hi) < ratio {
        lo = hi;
        hi *= 2.0;
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if g(mid) < ratio {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi - lo <= 4.0 * f64::EPSILON * hi {
            break;
        }
    }
    let k = 0.5 * (lo + hi);
    let m = 1.0 - 1.0 / (k * k);
    (k, ellip_k(m), ellip_e(m))
}

/// The Hamrock–Brewe (1983) approximations `(k, E, K)` for `ratio` = R_y/R_x ≥ 1:
/// k ≈ 1.0339 ratio^0.6360, E ≈ 1.0003 + 0.5968/ratio, K ≈ 1.5277 + 0.6023 ln ratio.
pub fn hamrock_brewe(ratio: f64) -> (f64, f64, f64) {
    (
        1.0339 * ratio.powf(0.6360),
        1.0003 + 0.5968 / ratio,
        1.5277 + 0.6023 * ratio.ln(),
    )
}

/// One elliptical Hertz contact.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PointContact {
    /// ellipticity k = a/b ≥ 1
    pub ellipticity: f64,
    /// semi-major axis a (along the larger principal radius), m
    pub semi_major_m: f64,
    /// semi-minor axis b, m
    pub semi_minor_m: f64,
    /// approach of distant points δ, m
    pub deflection_m: f64,
    /// maximum contact pressure 3Q/(2πab), Pa
    pub max_pressure_pa: f64,
}

/// Exact Hertz point contact of principal relative radii `rx`, `ry` (m, finite), effective
/// modulus `e_star` (Pa) under the load `q` (N).
pub fn hertz_point_contact(rx: f64, ry: f64, e_star: f64, q: f64) -> PointContact {
    let r = 1.0 / (1.0 / rx + 1.0 / ry);
    let (k, kk, ee) = exact_ellipticity(ry.max(rx) / ry.min(rx));
    let a = (3.0 * k * k * ee * q * r / (PI * e_star)).cbrt();
    let b = a / k;
    let delta = kk * (9.0 * q * q / (8.0 * PI * PI * e_star * e_star * k * k * ee * r)).cbrt();
    PointContact {
        ellipticity: k,
        semi_major_m: a,
        semi_minor_m: b,
        deflection_m: delta,
        max_pressure_pa: 3.0 * q / (2.0 * PI * a * b),
    }
}

/// Load–deflection constant K_c of a Hertz point contact, `Q = K_c δ^{3/2}` (N/m^{3/2}).
pub fn point_contact_constant(rx: f64, ry: f64, e_star: f64) -> f64 {
    1.0 / hertz_point_contact(rx, ry, e_star, 1.0)
        .deflection_m
        .powf(1.5)
}

/// A rolling-bearing definition parsed from a table.
#[derive(Debug, Clone, PartialEq)]
pub struct Definition {
    /// name (default: the file stem)
    pub name: String,
    /// the bearing
    pub bearing: RollingBearing,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Raw {
    name: Option<String>,
    #[serde(rename = "type")]
    kind: String,
    model: Option<String>,
    element_count: usize,
    element_diameter: Value,
    pitch_diameter: Value,
    contact_angle: Option<Value>,
    curvature: Option<[f64; 2]>,
    clearance: Option<Value>,
    roller_length: Option<Value>,
    youngs_modulus: Option<Value>,
    poisson: Option<f64>,
    damping_ratio: Option<Value>,
    cage_angle: Option<Value>,
}

use rotorlab_core::units::{Quantity, Value};

/// Parse a rolling-element bearing definition (`type = "ball"` or `"roller"`) from a TOML table;
/// `file` names errors. Keys: `name`, `model` (`"hertz"` default, `"gargiulo"`),
/// `element_count`, `element_diameter`, `pitch_diameter`, `contact_angle` (default 0 deg),
/// `curvature = [f_i, f_o]` (balls, Hertz), `clearance` (diametral, default 0), `roller_length`
/// (rollers), `youngs_modulus` (default 208 GPa), `poisson` (default 0.3), `damping_ratio`
/// (β in C = βK, default 1.25e-5 s), `cage_angle` (default 0 deg).
pub fn parse(table: &toml::Table, file: &str) -> Result<Definition, BearingError> {
    let raw: Raw = crate::file::from_table(table, file)?;
    let si = |v: &Value, q: Quantity, f: &str| {
        v.si(q, f)
            .map_err(|e| BearingError::invalid(format!("{file}: {f}"), e.message()))
    };
    let opt = |v: &Option<Value>, q: Quantity, f: &str, default: f64| match v {
        Some(v) => si(v, q, f),
        None => Ok(default),
    };
    let kind = match raw.kind.as_str() {
        "ball" => ElementKind::Ball,
        "roller" => ElementKind::Roller,
        other => {
            return Err(BearingError::invalid(
                format!("{file}: type"),
                format!(
                    "'{other}' is not a rolling-element bearing type; expected \"ball\" or \"roller\""
                ),
            ));
        }
    };
    let model = match raw.model.as_deref() {
        None | Some("hertz") => RollingModel::Hertz,
        Some("gargiulo") => RollingModel::Gargiulo,
        Some(m) => {
            return Err(BearingError::invalid(
                format!("{file}: model"),
                format!("unknown model '{m}'; expected \"hertz\" or \"gargiulo\""),
            ));
        }
    };
    let only = |present: bool, key: &str, why: &str| {
        if present {
            Err(BearingError::invalid(
                format!("{file}: {key}"),
                format!("'{key}' does not apply to {why}"),
            ))
        } else {
            Ok(())
        }
    };
    match kind {
        ElementKind::Ball => only(raw.roller_length.is_some(), "roller_length", "balls")?,
        ElementKind::Roller => only(raw.curvature.is_some(), "curvature", "rollers")?,
    }
    if model == RollingModel::Gargiulo {
        only(raw.curvature.is_some(), "curvature", "model = \"gargiulo\"")?;
        only(
            raw.youngs_modulus.is_some() || raw.poisson.is_some(),
            "youngs_modulus",
            "model = \"gargiulo\" (an empirical formula for steel)",
        )?;
    }
    let bearing = RollingBearing {
        kind,
        model,
        element_count: raw.element_count,
        element_diameter_m: si(&raw.element_diameter, Quantity::Length, "element_diameter")?,
        pitch_diameter_m: si(&raw.pitch_diameter, Quantity::Length, "pitch_diameter")?,
        contact_angle_rad: opt(&raw.contact_angle, Quantity::Angle, "contact_angle", 0.0)?,
        curvature: raw.curvature,
        roller_length_m: match &raw.roller_length {
            Some(v) => Some(si(v, Quantity::Length, "roller_length")?),
            None => None,
        },
        clearance_m: opt(&raw.clearance, Quantity::Length, "clearance", 0.0)?,
        youngs_modulus_pa: opt(
            &raw.youngs_modulus,
            Quantity::Pressure,
            "youngs_modulus",
            DEFAULT_YOUNGS_MODULUS,
        )?,
        poisson: raw.poisson.unwrap_or(DEFAULT_POISSON),
        damping_ratio_s: opt(
            &raw.damping_ratio,
            Quantity::Time,
            "damping_ratio",
            DEFAULT_DAMPING_RATIO,
        )?,
        cage_angle_rad: opt(&raw.cage_angle, Quantity::Angle, "cage_angle", 0.0)?,
    };
    bearing.validate().map_err(|e| match e {
        BearingError::Invalid { field, message } => {
            BearingError::invalid(format!("{file}: {field}"), message)
        }
        e => e,
    })?;
    let name = raw.name.unwrap_or_else(|| {
        std::path::Path::new(file)
            .file_stem()
            .map(|s| s.to_string_lossy().to_string())
            .unwrap_or_else(|| "bearing".into())
    });
    Ok(Definition { name, bearing })
}

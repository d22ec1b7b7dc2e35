//! Tilting-pad journal bearings: each pad a finite-length Reynolds film (Swift–Stieber
//! cavitation) on its own arc, free to tilt about a pivot; the journal in equilibrium with the
//! load while every pad is in moment equilibrium; the full coefficients with the pad tilt
//! DOFs and the reduced (synchronous) 8 coefficients.
//!
//! Film of pad k (dimensionless by the assembled clearance c_b, φ = θ − θ_k from its pivot):
//! `H = 1/(1−m) − m/(1−m) cos φ − X cos θ − Y sin θ − Δ_k sin φ`, with the preload
//! `m = 1 − c_b/c_p` and the tilt `Δ_k = R δ_k / c_b` (δ_k in rad, positive closing the
//! trailing edge). Pad moment equilibrium: `∫∫ P sin φ = 0`. Because a tangential journal
//! displacement and a tilt enter H alike, a pad in equilibrium pushes the journal along its
//! pivot line only. docs/bearings.md gives the assumptions (rigid pivots on the pad surface,
//! isothermal, rigid pads) and the validation.

use crate::reynolds::{Cavitation, Film, FiniteBearing, Layout, Shape};
use crate::{BearingError, FRAME_NOTE, LoadFrame, OperatingPoint};
use rotorlab_core::roots::brent;
use serde::Serialize;
use std::f64::consts::PI;

/// One pad.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Pad {
    /// pivot angle from the load direction, rad, positive in the direction of rotation
    pub pivot_angle: f64,
    /// pad arc, rad
    pub arc: f64,
    /// pivot offset: fraction of the arc from the leading edge to the pivot (0.5 centred)
    pub offset: f64,
    /// preload m = 1 − c_b/c_p (0: pad bore concentric with the assembled clearance)
    pub preload: f64,
}

/// The pivot between a pad and the housing, along the pad's pivot line.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Default)]
pub enum Pivot {
    /// rigid pivots: the pads only tilt
    #[default]
    Rigid,
    /// a linear spring, N/m, between each pad and the housing: the pad moves outward by
    /// `F / k` under the film force F
    Stiffness(f64),
    /// a spherical pivot in a spherical socket (same material): Hertz's approach
    /// `δ = (9F²/(16E*²R))^{1/3}`, `R = R_p R_s/(R_s − R_p)`, `E* = E/(2(1 − ν²))`
    BallInSocket {
        /// pivot (ball) radius, m
        pivot_radius_m: f64,
        /// socket radius, m (larger than the pivot's)
        socket_radius_m: f64,
        /// Young's modulus, Pa
        youngs_modulus_pa: f64,
        /// Poisson's ratio
        poisson: f64,
    },
    /// a rocker-back (cylindrical line contact) pivot of axial length L: Palmgren's law
    /// `δ = 1.5287·10⁻¹⁰ F^0.9 / L^0.8` (m, N; 3.84·10⁻⁵ Q^0.9/l^0.8 in mm and N), as for
    /// rollers ([`crate::rolling`])
    RockerBack {
        /// contact length, m
        length_m: f64,
    },
}

/// Palmgren's line-contact constant in SI: δ = PALMGREN · F^0.9 / L^0.8 (m, N, m).
const PALMGREN: f64 = 3.84e-5 * 1e-3 / 251.188_643_150_958;

impl Pivot {
    /// The pivot's deflection (m, outward) under the film force `f` (N) on the pad.
    pub fn deflection(&self, f: f64) -> f64 {
        let f = f.max(0.0);
        match *self {
            Pivot::Rigid => 0.0,
            Pivot::Stiffness(k) => f / k,
            Pivot::BallInSocket { .. } => {
                let (e, r) = self.hertz();
                (9.0 * f * f / (16.0 * e * e * r)).cbrt()
            }
            Pivot::RockerBack { length_m } => PALMGREN * f.powf(0.9) / length_m.powf(0.8),
        }
    }

    /// The pivot's spring force (N, inward on the pad) at the deflection `d` (m); contacts
    /// carry no tension (0 for d < 0).
    pub fn force(&self, d: f64) -> f64 {
        match *self {
            Pivot::Rigid => 0.0,
            Pivot::Stiffness(k) => k * d,
            Pivot::BallInSocket { .. } => {
                let (e, r) = self.hertz();
                4.0 / 3.0 * e * r.sqrt() * d.max(0.0).powf(1.5)
            }
            Pivot::RockerBack { length_m } => {
                (d.max(0.0) * length_m.powf(0.8) / PALMGREN).powf(1.0 / 0.9)
            }
        }
    }

    /// The tangent stiffness dF/dδ (N/m) at the film force `f` (N).
    pub fn tangent(&self, f: f64) -> f64 {
        match *self {
            Pivot::Rigid => f64::INFINITY,
            Pivot::Stiffness(k) => k,
            // F ∝ δ^{3/2} and F ∝ δ^{1/0.9}: dF/dδ = 1.5 F/δ and F/(0.9 δ); at F → 0 the
            // Hertz contact's stiffness vanishes
            Pivot::BallInSocket { .. } | Pivot::RockerBack { .. } => {
                let d = self.deflection(f);
                let n = if matches!(self, Pivot::BallInSocket { .. }) {
                    1.5
                } else {
                    1.0 / 0.9
                };
                if d > 0.0 { n * f / d } else { 0.0 }
            }
        }
    }

    /// E* and the effective radius of the ball-in-socket contact.
    fn hertz(&self) -> (f64, f64) {
        match *self {
            Pivot::BallInSocket {
                pivot_radius_m: rp,
                socket_radius_m: rs,
                youngs_modulus_pa: e,
                poisson: nu,
            } => (e / (2.0 * (1.0 - nu * nu)), rp * rs / (rs - rp)),
            _ => (f64::NAN, f64::NAN),
        }
    }
}

/// A tilting-pad journal bearing.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TiltingPadBearing {
    /// journal radius R, m
    pub radius_m: f64,
    /// pad length L, m
    pub length_m: f64,
    /// assembled radial clearance c_b (at the pivots), m
    pub clearance_m: f64,
    /// dynamic viscosity μ, Pa·s
    pub viscosity_pa_s: f64,
    /// lubricant density (Reynolds number only), kg/m³
    pub density_kg_m3: f64,
    /// the pads
    pub pads: Vec<Pad>,
    /// pad moment of inertia about its pivot, kg·m² (0: massless pads)
    pub pad_inertia_kg_m2: f64,
    /// pivot flexibility along the pivot lines (default rigid)
    pub pivot: Pivot,
    /// pad mass for its radial motion on a flexible pivot, kg (0: massless pads; unused
    /// with rigid pivots)
    pub pad_mass_kg: f64,
    /// cells round the full circumference (each pad gets its share)
    pub n_theta: usize,
    /// cells over half the length
    pub n_z: usize,
    /// flow regime of the pad films
    pub turbulence: crate::reynolds::Turbulence,
}

/// The state of one pad at an operating point.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PadState {
    /// pivot angle in the rotor frame, deg from +x towards +y
    pub pivot_angle_deg: f64,
    /// tilt δ about the pivot, rad (positive closes the trailing edge)
    pub tilt_rad: f64,
    /// film force on the pad, N (along its pivot line)
    pub load_n: f64,
    /// outward deflection of the pivot under the pad's load, m (0 with rigid pivots)
    pub pivot_deflection_m: f64,
    /// thinnest film on the pad, m
    pub min_film_m: f64,
    /// peak pressure on the pad, Pa
    pub max_pressure_pa: f64,
}

/// The full coefficients of a tilting-pad bearing with its pad DOFs.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PadCoefficients {
    /// the DOFs: "x", "y" (journal, m), "tilt k" (pad k, rad), then with flexible pivots
    /// "pivot k" (pad k's outward radial motion along its pivot line, m)
    pub dofs: Vec<String>,
    /// stiffness, N/m, N/rad, N·m/m, N·m/rad (row = force or moment, column = motion); the
    /// pivot springs on the diagonal of the pivot DOFs
    #[serde(rename = "K")]
    pub k: Vec<Vec<f64>>,
    /// damping, the same units per m/s or rad/s
    #[serde(rename = "C")]
    pub c: Vec<Vec<f64>>,
    /// pad inertia about the pivots on the diagonal of the tilt DOFs, kg·m², and the pad
    /// mass on the diagonal of the pivot DOFs, kg
    #[serde(rename = "M")]
    pub m: Vec<Vec<f64>>,
}

/// All pads solved at a journal position: the pads, the journal force and the
/// tilt-condensed stiffness (dimensionless).
type PadSet = (Vec<PadSolution>, [f64; 2], [[f64; 2]; 2]);

/// Most pad film solves of one operating point (journal equilibrium with every pad in moment
/// equilibrium). A converging point needs a few hundred (about 520 for four pads); pads that
/// cannot carry load (a pivot near the leading edge) would otherwise keep the damped Newton
/// iteration, its line search and every pad's tilt search busy for minutes.
pub const MAX_FILM_SOLVES: usize = 5_000;

/// Most pads of a tilting-pad bearing.
pub const MAX_PADS: usize = 32;

/// Most cells of a tilting-pad bearing's grid (round the full circumference × half the
/// length): every pad film is solved many times per operating point (its tilt search inside
/// the journal's Newton iteration), so 360 × 20 takes about 2 s of CPU and 720 × 40 about 15 s
/// (docs/bearings.md).
pub const MAX_PAD_GRID_CELLS: usize = 15_000;

/// The count of pad film solves of one operating point, against [`MAX_FILM_SOLVES`].
struct Budget(std::cell::Cell<usize>);

impl Budget {
    fn new() -> Self {
        Budget(std::cell::Cell::new(0))
    }

    /// Count one film solve; an error once the budget is spent.
    fn spend(&self) -> Result<(), BearingError> {
        let n = self.0.get() + 1;
        self.0.set(n);
        if n > MAX_FILM_SOLVES {
            return Err(BearingError::invalid(
                "pads",
                format!("gave up after {MAX_FILM_SOLVES} pad film solves"),
            ));
        }
        Ok(())
    }

    fn spent(&self) -> bool {
        self.0.get() >= MAX_FILM_SOLVES
    }
}

/// One pad solved at a journal position: its tilt, pivot deflection, film and generalised
/// coefficients.
struct PadSolution {
    tilt: f64,
    /// pivot deflection ξ = δ_r / c_b (0 with rigid pivots)
    xi: f64,
    /// the journal position the film sees, `pos − ξ n_k` (the pad's outward motion ξ cos φ
    /// in H is a journal motion of −ξ along the pivot line)
    at: [f64; 2],
    /// dimensionless tangent pivot stiffness `k_piv c / scale` (0 with rigid pivots)
    kpiv: f64,
    film: Film,
    /// dimensionless stiffness and damping over (X, Y, Δ), and ξ (∂H/∂ξ = cos φ) with
    /// flexible pivots; the film's only (no pivot spring)
    k: Vec<Vec<f64>>,
    c: Vec<Vec<f64>>,
    layout: Layout,
}

impl TiltingPadBearing {
    /// Check the inputs: positive dimensions, pads with arcs in (0, 360°), offsets in
    /// [0, 1], preloads in [0, 1), pads that do not overlap and a grid that resolves them.
    pub fn validate(&self) -> Result<(), BearingError> {
        if self.pads.len() > MAX_PADS {
            return Err(BearingError::invalid(
                "pads",
                format!(
                    "{} pads: at most {MAX_PADS} (each pad needs cells of its own on the grid)",
                    self.pads.len()
                ),
            ));
        }
        // the pads' tighter cap first (the plain bearing's is larger)
        self.film_model().check_grid(MAX_PAD_GRID_CELLS)?;
        self.film_model().validate()?;
        if !(self.density_kg_m3.is_finite() && self.density_kg_m3 > 0.0) {
            return Err(BearingError::invalid(
                "density",
                format!("{} kg/m^3 must be > 0", self.density_kg_m3),
            ));
        }
        if !(self.pad_inertia_kg_m2.is_finite() && self.pad_inertia_kg_m2 >= 0.0) {
            return Err(BearingError::invalid(
                "pad_inertia",
                format!("{} kg m^2 must be >= 0", self.pad_inertia_kg_m2),
            ));
        }
        if !(self.pad_mass_kg.is_finite() && self.pad_mass_kg >= 0.0) {
            return Err(BearingError::invalid(
                "pad_mass",
                format!("{} kg must be >= 0", self.pad_mass_kg),
            ));
        }
        match self.pivot {
            Pivot::Rigid => {}
            Pivot::Stiffness(k) => {
                if !(k.is_finite() && k > 0.0) {
                    return Err(BearingError::invalid(
                        "pivot_stiffness",
                        format!("{k} N/m must be > 0 (omit it for rigid pivots)"),
                    ));
                }
            }
            Pivot::BallInSocket {
                pivot_radius_m: rp,
                socket_radius_m: rs,
                youngs_modulus_pa: e,
                poisson: nu,
            } => {
                crate::check_positive(&[
                    (rp, "pivot.pivot_radius"),
                    (rs, "pivot.socket_radius"),
                    (e, "pivot.youngs_modulus"),
                ])?;
                if rs <= rp {
                    return Err(BearingError::invalid(
                        "pivot.socket_radius",
                        format!(
                            "{rs} m must be larger than the pivot radius {rp} m (a ball in a socket)"
                        ),
                    ));
                }
                if !(nu.is_finite() && (0.0..0.5).contains(&nu)) {
                    return Err(BearingError::invalid(
                        "pivot.poisson",
                        format!("{nu} must be in [0, 0.5)"),
                    ));
                }
            }
            Pivot::RockerBack { length_m } => {
                crate::check_positive(&[(length_m, "pivot.length")])?;
            }
        }
        if self.pads.is_empty() {
            return Err(BearingError::invalid(
                "pads",
                "a tilting-pad bearing needs at least one pad",
            ));
        }
        let dth = 2.0 * PI / self.n_theta as f64;
        for (k, p) in self.pads.iter().enumerate() {
            let field = |f: &str| format!("pads[{k}].{f}");
            if !(p.arc.is_finite() && p.arc > 0.0 && p.arc < 2.0 * PI) {
                return Err(BearingError::invalid(
                    field("arc"),
                    format!("{} deg must be in (0, 360)", p.arc.to_degrees()),
                ));
            }
            if !(p.offset.is_finite() && (0.0..=1.0).contains(&p.offset)) {
                return Err(BearingError::invalid(
                    field("offset"),
                    format!(
                        "{} must be in (0, 1) (fraction of the arc from the leading edge to the pivot)",
                        p.offset
                    ),
                ));
            }
            // a pivot on an edge of a pad of less than 180°: sin φ has one sign over the
            // whole pad, so any film pressure has a moment about the pivot and the pad tilts
            // until its film carries nothing
            if (p.offset == 0.0 || p.offset == 1.0) && p.arc <= PI {
                return Err(BearingError::invalid(
                    field("offset"),
                    format!(
                        "{} puts the pivot on the pad's {} edge: any film pressure then turns the pad about it, so the pad carries no load; give an offset inside (0, 1), typically 0.5 (centred) to 0.6",
                        p.offset,
                        if p.offset == 0.0 {
                            "leading"
                        } else {
                            "trailing"
                        }
                    ),
                ));
            }
            if !(p.preload.is_finite() && (0.0..1.0).contains(&p.preload)) {
                return Err(BearingError::invalid(
                    field("preload"),
                    format!("{} must be in [0, 1)", p.preload),
                ));
            }
            if !p.pivot_angle.is_finite() {
                return Err(BearingError::invalid(field("pivot_angle"), "not a number"));
            }
            if p.arc < 4.0 * dth {
                return Err(BearingError::invalid(
                    "grid",
                    format!(
                        "pad {k}: {:.1} deg arc spans fewer than 4 of the {} cells round the bearing; refine the grid",
                        p.arc.to_degrees(),
                        self.n_theta
                    ),
                ));
            }
        }
        // the arcs [leading, trailing] must not overlap
        let mut arcs: Vec<(f64, f64)> = self
            .pads
            .iter()
            .map(|p| {
                (
                    (p.pivot_angle - p.offset * p.arc).rem_euclid(2.0 * PI),
                    p.arc,
                )
            })
            .collect();
        arcs.sort_by(|a, b| a.0.total_cmp(&b.0));
        for k in 0..arcs.len() {
            let (a, b) = (arcs[k], arcs[(k + 1) % arcs.len()]);
            let gap = if arcs.len() == 1 {
                2.0 * PI
            } else {
                (b.0 - a.0).rem_euclid(2.0 * PI)
            };
            if gap + 1e-9 < a.1 {
                return Err(BearingError::invalid(
                    "pads",
                    format!(
                        "pads overlap: the pad starting at {:.1} deg (arc {:.1} deg) runs into the next one at {:.1} deg",
                        a.0.to_degrees(),
                        a.1.to_degrees(),
                        b.0.to_degrees()
                    ),
                ));
            }
        }
        Ok(())
    }

    /// The film solver (no grooves: the pads' arcs are the films).
    fn film_model(&self) -> FiniteBearing {
        FiniteBearing {
            radius_m: self.radius_m,
            length_m: self.length_m,
            clearance_m: self.clearance_m,
            viscosity_pa_s: self.viscosity_pa_s,
            grooves: vec![],
            n_theta: self.n_theta,
            n_z: self.n_z,
            cavitation: Cavitation::Reynolds,
            turbulence: self.turbulence,
            lobes: None,
            density_kg_m3: self.density_kg_m3,
        }
    }

    /// Absolute pivot angle (rad from +x) of pad `k` for a load at `load_angle`.
    fn pivot(&self, k: usize, load_angle: f64) -> f64 {
        load_angle + self.pads[k].pivot_angle
    }

    /// φ = θ − θ_k wrapped to (−π, π].
    fn phi(theta: f64, pivot: f64) -> f64 {
        (theta - pivot + PI).rem_euclid(2.0 * PI) - PI
    }

    /// Grid layout of pad `k` with tilt Δ: every node off the pad masked, the preload and
    /// tilt as clearance offsets.
    fn pad_layout(&self, k: usize, load_angle: f64, tilt: f64, re: Option<f64>) -> Layout {
        let n = self.n_theta;
        let dth = 2.0 * PI / n as f64;
        let pad = &self.pads[k];
        let pivot = self.pivot(k, load_angle);
        let lead = pivot - pad.offset * pad.arc;
        let pre = pad.preload / (1.0 - pad.preload);
        let off = |th: f64| {
            let phi = Self::phi(th, pivot);
            pre * (1.0 - phi.cos()) - tilt * phi.sin()
        };
        Layout {
            mask: (0..n)
                .map(|i| {
                    let rel = (i as f64 * dth - lead).rem_euclid(2.0 * PI);
                    !(rel > 1e-9 && rel < pad.arc - 1e-9)
                })
                .collect(),
            offset_n: (0..n).map(|i| off(i as f64 * dth)).collect(),
            offset_f: (0..n).map(|i| off((i as f64 + 0.5) * dth)).collect(),
            turbulent_reynolds: re,
            fixed_p: vec![0.0; n],
        }
    }

    /// The range of tilts that keeps the film of pad `k` at least `h_min` thick on its nodes
    /// and the faces next to them, at journal position `pos`.
    fn tilt_range(&self, k: usize, load_angle: f64, pos: [f64; 2], h_min: f64) -> (f64, f64) {
        let layout = self.pad_layout(k, load_angle, 0.0, None);
        let n = self.n_theta;
        let dth = 2.0 * PI / n as f64;
        let pivot = self.pivot(k, load_angle);
        let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
        let mut bound = |th: f64, offset: f64| {
            let a = 1.0 - pos[0] * th.cos() - pos[1] * th.sin() + offset;
            let s = Self::phi(th, pivot).sin();
            // H = a − Δ s ≥ h_min
            if s > 1e-12 {
                hi = hi.min((a - h_min) / s);
            } else if s < -1e-12 {
                lo = lo.max((a - h_min) / s);
            }
        };
        for i in 0..n {
            let film_node = !layout.mask[i];
            if film_node {
                bound(i as f64 * dth, layout.offset_n[i]);
            }
            if film_node || !layout.mask[(i + 1) % n] {
                bound((i as f64 + 0.5) * dth, layout.offset_f[i]);
            }
        }
        (lo, hi)
    }

    /// `∂H/∂(X, Y, Δ)` of pad `k`, and `∂H/∂ξ = cos φ` with `pivot_dof`.
    fn pad_shapes(
        &self,
        fm: &FiniteBearing,
        k: usize,
        load_angle: f64,
        pivot_dof: bool,
    ) -> Vec<Shape> {
        let pivot = self.pivot(k, load_angle);
        let mut v = vec![
            fm.shape(|t| -t.cos()),
            fm.shape(|t| -t.sin()),
            fm.shape(|t| -Self::phi(t, pivot).sin()),
        ];
        if pivot_dof {
            v.push(fm.shape(|t| Self::phi(t, pivot).cos()));
        }
        v
    }

    /// Solve pad `k` for its moment equilibrium at journal position `pos`: the tilt where the
    /// centre of pressure `∫∫P sin φ / ∫∫P` is at the pivot (Brent's method on a bracket that
    /// keeps the film open; a pad without pressure counts as −1, its leading edge), then its
    /// generalised coefficients (over X, Y, Δ and with `pivot_dof` also ξ; the film is
    /// solved at `pos` with no pivot deflection).
    #[allow(clippy::too_many_arguments)]
    fn solve_pad(
        &self,
        fm: &FiniteBearing,
        k: usize,
        load_angle: f64,
        pos: [f64; 2],
        guess: Option<&PadSolution>,
        re: Option<f64>,
        pivot_dof: bool,
        budget: &Budget,
    ) -> Result<PadSolution, BearingError> {
        let shapes = self.pad_shapes(fm, k, load_angle, pivot_dof);
        let weight_sum = fm.shape(|_| 1.0);
        let (lo, hi) = self.tilt_range(k, load_angle, pos, 1e-3);
        if lo >= hi || lo.is_nan() || hi.is_nan() {
            return Err(BearingError::invalid(
                "position",
                format!("the journal touches pad {k} whatever its tilt"),
            ));
        }
        // warm start: Newton's iteration on the pivot moment with its derivative from the
        // perturbation equations (the tilt column), inside the open range; the bracketed
        // search below is the fallback
        if let Some(g) = guess {
            let tilt_shape = [shapes[2].clone()];
            let mut t = g.tilt.clamp(lo, hi);
            let mut start = g.film.p.clone();
            for _ in 0..12 {
                let layout = self.pad_layout(k, load_angle, t, re);
                budget.spend()?;
                let Ok(film) = fm.solve(pos, [0.0, 0.0], &layout, Some(&start)) else {
                    break;
                };
                if fm.generalized_force(&film.p, &weight_sum) <= 0.0 {
                    break;
                }
                // moment ∫∫P sin φ = −Q_Δ; d(−Q_Δ)/dΔ = K̄_ΔΔ
                let moment = -fm.generalized_force(&film.p, &shapes[2]);
                let Ok((kt, _)) = fm.generalized_coefficients(pos, &layout, &film, &tilt_shape)
                else {
                    break;
                };
                let kdd = kt[0][0];
                if !(kdd.is_finite() && kdd > 0.0) {
                    break;
                }
                let step = -moment / kdd;
                if step.abs() <= 1e-12 * (1.0 + t.abs()) {
                    let (kk, cc) = fm.generalized_coefficients(pos, &layout, &film, &shapes)?;
                    return Ok(PadSolution {
                        tilt: t,
                        xi: 0.0,
                        at: pos,
                        kpiv: 0.0,
                        film,
                        k: kk,
                        c: cc,
                        layout,
                    });
                }
                let next = t + step;
                if !(next > lo && next < hi) {
                    break;
                }
                start = film.p;
                t = next;
            }
        }
        let failure: std::cell::RefCell<Option<BearingError>> = std::cell::RefCell::new(None);
        let mut start: Option<Vec<f64>> = guess.map(|g| g.film.p.clone());
        let mut centre = |tilt: f64| -> rotorlab_core::error::Result<f64> {
            let layout = self.pad_layout(k, load_angle, tilt, re);
            if let Err(e) = budget.spend() {
                *failure.borrow_mut() = Some(e);
                return Err(rotorlab_core::error::CoreError::invalid("pad", "budget"));
            }
            match fm.solve(pos, [0.0, 0.0], &layout, start.as_deref()) {
                Ok(f) => {
                    let total = fm.generalized_force(&f.p, &weight_sum);
                    // ∂H/∂Δ = −sin φ, so ∫∫P sin φ = −Q_Δ
                    let moment = -fm.generalized_force(&f.p, &shapes[2]);
                    start = Some(f.p);
                    Ok(if total > 0.0 { moment / total } else { -1.0 })
                }
                Err(e) => {
                    *failure.borrow_mut() = Some(e);
                    Err(rotorlab_core::error::CoreError::invalid("pad", "film"))
                }
            }
        };
        // bracket: around the previous tilt when there is one, else the whole open range
        let (mut a, mut b) = match guess {
            Some(g) => {
                let w = 0.02 * (hi - lo).min(10.0);
                ((g.tilt - w).max(lo), (g.tilt + w).min(hi))
            }
            None => (lo, hi),
        };
        let mut fa =
            centre(a).map_err(|_| failure.borrow_mut().take().unwrap_or_else(pad_error))?;
        let mut fb =
            centre(b).map_err(|_| failure.borrow_mut().take().unwrap_or_else(pad_error))?;
        let mut widen = 0;
        while fa * fb > 0.0 {
            widen += 1;
            if widen > 8 || (a <= lo && b >= hi) {
                return Err(BearingError::invalid(
                    format!("pads[{k}]"),
                    "no tilt puts the centre of pressure at the pivot (check the pivot offset)",
                ));
            }
            // widen both ends (the sign does not tell which side the root is on: a pad
            // without pressure counts −1 at either end)
            let w = (b - a) * 2.0;
            if a > lo {
                a = (a - w).max(lo);
                fa =
                    centre(a).map_err(|_| failure.borrow_mut().take().unwrap_or_else(pad_error))?;
            }
            if fa * fb > 0.0 && b < hi {
                b = (b + w).min(hi);
                fb =
                    centre(b).map_err(|_| failure.borrow_mut().take().unwrap_or_else(pad_error))?;
            }
        }
        let root = brent(&mut centre, a, b, fa, fb, 1e-13 * (1.0 + hi - lo), 80)
            .map_err(|_| failure.borrow_mut().take().unwrap_or_else(pad_error))?;
        let tilt = root.x;
        let layout = self.pad_layout(k, load_angle, tilt, re);
        budget.spend()?;
        let film = fm.solve(pos, [0.0, 0.0], &layout, None)?;
        let (kk, cc) = fm.generalized_coefficients(pos, &layout, &film, &shapes)?;
        Ok(PadSolution {
            tilt,
            xi: 0.0,
            at: pos,
            kpiv: 0.0,
            film,
            k: kk,
            c: cc,
            layout,
        })
    }

    /// Solve pad `k` on a flexible pivot at journal position `pos`: the pivot deflection ξ
    /// where the film force along the pivot line balances the pivot spring,
    /// `Q̄_ξ(ξ) = F_piv(c ξ) / scale` with `Q̄_ξ = ∫∫P cos φ`, the tilt solved for each ξ (the
    /// film of a pad moved out by ξ is the rigid pad's film at `pos − ξ n_k`). Newton's
    /// iteration on ξ with the tilt-condensed film stiffness, kept inside a bracket: the film
    /// force falls as the pad moves out, so the deflection under the film force at any ξ lies
    /// on the other side of the root; bisection when a step leaves the bracket.
    #[allow(clippy::too_many_arguments)]
    fn solve_flexible_pad(
        &self,
        fm: &FiniteBearing,
        k: usize,
        load_angle: f64,
        pos: [f64; 2],
        guess: Option<&PadSolution>,
        re: Option<f64>,
        scale: f64,
        budget: &Budget,
    ) -> Result<PadSolution, BearingError> {
        let c = self.clearance_m;
        let th = self.pivot(k, load_angle);
        let n = [th.cos(), th.sin()];
        let shape_xi = fm.shape(|t| Self::phi(t, th).cos());
        let at = |xi: f64| [pos[0] - xi * n[0], pos[1] - xi * n[1]];
        let mut xi = guess.map_or(0.0, |g| g.xi);
        let mut s = self.solve_pad(fm, k, load_angle, at(xi), guess, re, true, budget)?;
        let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
        for _ in 0..60 {
            let q = fm.generalized_force(&s.film.p, &shape_xi);
            let spring = self.pivot.force(c * xi) / scale;
            let g = q - spring;
            let other = self.pivot.deflection(q * scale) / c;
            if g >= 0.0 {
                lo = lo.max(xi);
                hi = hi.min(other);
            } else {
                hi = hi.min(xi);
                lo = lo.max(other);
            }
            let kt = self.pivot.tangent(q * scale) * c / scale;
            if g.abs() <= 1e-11 * q.abs().max(spring.abs()) || hi - lo <= 1e-14 * (1.0 + xi.abs()) {
                s.xi = xi;
                s.at = at(xi);
                s.kpiv = kt;
                return Ok(s);
            }
            // g′ = −(K̄_ξξ − K̄_ξΔ K̄_Δξ / K̄_ΔΔ) − k̄_piv
            let kd = s.k[2][2];
            let kc = s.k[3][3]
                - if kd.abs() > 1e-300 {
                    s.k[3][2] * s.k[2][3] / kd
                } else {
                    0.0
                };
            let mut next = xi + g / (kc + kt);
            if !(next.is_finite() && next >= lo && next <= hi) {
                next = 0.5 * (lo + hi);
            }
            xi = next;
            s = self.solve_pad(fm, k, load_angle, at(xi), Some(&s), re, true, budget)?;
        }
        Err(BearingError::invalid(
            format!("pads[{k}]"),
            "the pivot deflection did not converge in 60 steps",
        ))
    }

    /// All pads at journal position `pos`: the journal force and the pad-condensed
    /// (quasi-static) stiffness; `scale = 6μΩR⁴/c²` makes the pivot springs dimensionless.
    #[allow(clippy::too_many_arguments)]
    fn solve_pads(
        &self,
        fm: &FiniteBearing,
        load_angle: f64,
        pos: [f64; 2],
        guess: Option<&[PadSolution]>,
        re: Option<f64>,
        scale: f64,
        budget: &Budget,
    ) -> Result<PadSet, BearingError> {
        let mut pads = Vec::with_capacity(self.pads.len());
        let (mut f, mut k) = ([0.0; 2], [[0.0; 2]; 2]);
        if self.pivot != Pivot::Rigid {
            for i in 0..self.pads.len() {
                let s = self.solve_flexible_pad(
                    fm,
                    i,
                    load_angle,
                    pos,
                    guess.map(|g| &g[i]),
                    re,
                    scale,
                    budget,
                )?;
                f[0] += s.film.force[0];
                f[1] += s.film.force[1];
                // K_jj − K_jp (K_pp + diag(0, k̄_piv))⁻¹ K_pj over the pad DOFs p = (Δ, ξ)
                let a = [[s.k[2][2], s.k[2][3]], [s.k[3][2], s.k[3][3] + s.kpiv]];
                let det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
                let inv = if det.abs() > 1e-300 {
                    [
                        [a[1][1] / det, -a[0][1] / det],
                        [-a[1][0] / det, a[0][0] / det],
                    ]
                } else {
                    // an unloaded pad: no film coupling to condense
                    [[0.0; 2]; 2]
                };
                for (r, row) in k.iter_mut().enumerate() {
                    for (cc, v) in row.iter_mut().enumerate() {
                        let mut sum = 0.0;
                        for (p, ip) in inv.iter().enumerate() {
                            for (q, iq) in ip.iter().enumerate() {
                                sum += s.k[r][2 + p] * iq * s.k[2 + q][cc];
                            }
                        }
                        *v += s.k[r][cc] - sum;
                    }
                }
                pads.push(s);
            }
            return Ok((pads, f, k));
        }
        for i in 0..self.pads.len() {
            let s = self.solve_pad(
                fm,
                i,
                load_angle,
                pos,
                guess.map(|g| &g[i]),
                re,
                false,
                budget,
            )?;
            f[0] += s.film.force[0];
            f[1] += s.film.force[1];
            let kdd = s.k[2][2];
            for (r, row) in k.iter_mut().enumerate() {
                for (c, v) in row.iter_mut().enumerate() {
                    *v += s.k[r][c]
                        - if kdd.abs() > 1e-300 {
                            s.k[r][2] * s.k[2][c] / kdd
                        } else {
                            0.0
                        };
                }
            }
            pads.push(s);
        }
        Ok((pads, f, k))
    }

    /// The operating point for a load `load_n` (N) along `frame` at speed `omega` (rad/s):
    /// journal equilibrium with every pad in moment equilibrium (Newton on the journal
    /// position with the tilt-condensed Jacobian), the pad states, the full coefficients with
    /// the pad tilt DOFs and the 8 coefficients reduced at the synchronous frequency.
    pub fn operating_point(
        &self,
        load_n: f64,
        omega: f64,
        frame: &LoadFrame,
    ) -> Result<OperatingPoint, BearingError> {
        let (fm, pads, pos, load_angle) = self.equilibrium(load_n, omega, frame)?;
        self.assemble(&fm, &pads, pos, load_n, omega, frame, load_angle)
    }

    /// The film pressure at the mid-plane of every pad at equilibrium for a load `load_n`
    /// (N) along `frame` at speed `omega` (rad/s): `(θ in deg from +x, p in Pa)` on the pad
    /// nodes, pads one after another (the spaces between pads carry no film).
    pub fn mid_plane_pressure(
        &self,
        load_n: f64,
        omega: f64,
        frame: &LoadFrame,
    ) -> Result<Vec<(f64, f64)>, BearingError> {
        let (_, pads, _, _) = self.equilibrium(load_n, omega, frame)?;
        let (r, c, mu) = (self.radius_m, self.clearance_m, self.viscosity_pa_s);
        let pscale = 6.0 * mu * omega * r * r / (c * c);
        let nt = self.n_theta;
        let mut out = Vec::new();
        for i in 0..nt {
            if let Some(s) = pads.iter().find(|s| !s.layout.mask[i]) {
                out.push((360.0 * i as f64 / nt as f64, s.film.p[i] * pscale));
            } else {
                out.push((360.0 * i as f64 / nt as f64, 0.0));
            }
        }
        Ok(out)
    }

    /// Journal equilibrium with every pad in equilibrium: the film model, the pads, the
    /// dimensionless journal position and the load angle.
    fn equilibrium(
        &self,
        load_n: f64,
        omega: f64,
        frame: &LoadFrame,
    ) -> Result<(FiniteBearing, Vec<PadSolution>, [f64; 2], f64), BearingError> {
        self.validate()?;
        crate::check_operating(load_n, omega)?;
        let fm = self.film_model();
        let (r, c, mu) = (self.radius_m, self.clearance_m, self.viscosity_pa_s);
        let scale = 6.0 * mu * omega * r.powi(4) / (c * c);
        let wd = load_n / scale;
        let dir = frame.load_direction;
        let load_angle = dir[1].atan2(dir[0]);
        let speed_rpm = omega * 30.0 / PI;
        let target = [-wd * dir[0], -wd * dir[1]];
        let mut pos = [0.2 * dir[0], 0.2 * dir[1]];
        let budget = Budget::new();
        let (mut pads, mut f, mut kq) = self.solve_pads(
            &fm,
            load_angle,
            pos,
            None,
            fm.turbulent_reynolds(omega),
            scale,
            &budget,
        )?;
        // what the pads carry when the iteration gives up, for the error message
        let carried = |f: [f64; 2]| {
            format!(
                "the pads carry {} N of it at the journal position reached{}",
                crate::num(f[0].hypot(f[1]) * scale),
                if self.pads.iter().any(|p| p.offset < 0.3 || p.offset > 0.9) {
                    " (a pivot near a pad edge lets the pad tilt open)"
                } else {
                    ""
                }
            )
        };
        let mut converged = false;
        let mut history: Vec<f64> = Vec::with_capacity(60);
        for _ in 0..60 {
            let res = [f[0] - target[0], f[1] - target[1]];
            let rn = res[0].hypot(res[1]);
            if rn <= 1e-9 * wd {
                converged = true;
                break;
            }
            // a stalled iteration (the residual not halved in 10 steps, or three steps in a
            // row that the line search could only take by making the residual larger) will
            // not converge
            history.push(rn);
            let k = history.len();
            let worse = k > 3 && (1..4).all(|j| history[k - j] >= history[k - j - 1]);
            if worse || (k > 10 && rn > 0.5 * history[k - 11]) {
                return Err(BearingError::NoEquilibrium {
                    speed_rpm,
                    load_n,
                    eccentricity: pos[0].hypot(pos[1]),
                    detail: format!(
                        "Newton's iteration stalls ({}; the residual {} N {})",
                        carried(f),
                        crate::num(rn * scale),
                        if worse {
                            "grew in the last three steps"
                        } else {
                            "fell by less than half in 10 steps"
                        }
                    ),
                });
            }
            if budget.spent() {
                break;
            }
            // the exact Newton step first; if no damped version of it is admissible (a
            // nearly singular K throws the journal into a pad), the least-norm step
            let candidates: Vec<[f64; 2]> = [exact_step(&kq, res), least_norm_step(&kq, res)]
                .into_iter()
                .flatten()
                .collect();
            if candidates.is_empty() {
                break;
            }
            let mut moved = false;
            'directions: for d in candidates {
                // damped step: halve while a pad cannot open its film or the residual grows
                let mut step = 1.0;
                while step >= 1e-6 {
                    let np = [pos[0] + step * d[0], pos[1] + step * d[1]];
                    if budget.spent() {
                        break 'directions;
                    }
                    let trial = self.solve_pads(
                        &fm,
                        load_angle,
                        np,
                        Some(&pads),
                        fm.turbulent_reynolds(omega),
                        scale,
                        &budget,
                    );
                    if let Ok((tp, tf, tk)) = trial {
                        let tr = [tf[0] - target[0], tf[1] - target[1]];
                        if tr[0].hypot(tr[1]) < res[0].hypot(res[1]) || step < 1e-3 {
                            pos = np;
                            pads = tp;
                            f = tf;
                            kq = tk;
                            moved = true;
                            break 'directions;
                        }
                    }
                    step *= 0.5;
                }
            }
            if budget.spent() {
                break;
            }
            if !moved {
                return Err(BearingError::NoEquilibrium {
                    speed_rpm,
                    load_n,
                    eccentricity: pos[0].hypot(pos[1]),
                    detail: "the pads cannot carry the load (the journal reaches a pad)".into(),
                });
            }
        }
        if !converged {
            return Err(BearingError::NoEquilibrium {
                speed_rpm,
                load_n,
                eccentricity: pos[0].hypot(pos[1]),
                detail: if budget.spent() {
                    format!(
                        "gave up after {MAX_FILM_SOLVES} pad film solves ({})",
                        carried(f)
                    )
                } else {
                    format!(
                        "Newton's iteration did not converge in 60 steps ({})",
                        carried(f)
                    )
                },
            });
        }
        Ok((fm, pads, pos, load_angle))
    }

    /// The pads in equilibrium at a given journal position (m, rotor frame) and speed — no
    /// journal equilibrium: the fluid force on the journal (N, rotor frame) and the point
    /// (its `load_n` is the force's magnitude, its dimensionless coefficients refer to it).
    /// For assembling pads by hand and for orbits.
    pub fn at_position(
        &self,
        position_m: [f64; 2],
        omega: f64,
        frame: &LoadFrame,
    ) -> Result<(OperatingPoint, [f64; 2]), BearingError> {
        self.validate()?;
        crate::check_operating(1.0, omega)?;
        let fm = self.film_model();
        let (r, c, mu) = (self.radius_m, self.clearance_m, self.viscosity_pa_s);
        let scale = 6.0 * mu * omega * r.powi(4) / (c * c);
        let dir = frame.load_direction;
        let load_angle = dir[1].atan2(dir[0]);
        let pos = [position_m[0] / c, position_m[1] / c];
        let (pads, f, _) = self.solve_pads(
            &fm,
            load_angle,
            pos,
            None,
            fm.turbulent_reynolds(omega),
            scale,
            &Budget::new(),
        )?;
        let force = [f[0] * scale, f[1] * scale];
        let w = force[0].hypot(force[1]);
        let point = self.assemble(&fm, &pads, pos, w, omega, frame, load_angle)?;
        Ok((point, force))
    }

    /// The operating point from the solved pads.
    #[allow(clippy::too_many_arguments)]
    fn assemble(
        &self,
        fm: &FiniteBearing,
        pads: &[PadSolution],
        pos: [f64; 2],
        load_n: f64,
        omega: f64,
        frame: &LoadFrame,
        load_angle: f64,
    ) -> Result<OperatingPoint, BearingError> {
        let (r, c, mu) = (self.radius_m, self.clearance_m, self.viscosity_pa_s);
        let scale = 6.0 * mu * omega * r.powi(4) / (c * c);
        let np = pads.len();
        let flexible = self.pivot != Pivot::Rigid;
        let n = if flexible { 2 + 2 * np } else { 2 + np };
        // dimensional full matrices over (x, y, δ_1 … δ_N[, r_1 … r_N]): with x = cX,
        // δ = cΔ/R, r = cξ, force = scale·Q̄ and moment = scale·R·Q̄_Δ, a dimensionless
        // coefficient scales by scale/c, times R for a moment row and R for a tilt column
        // (damping also by 1/Ω)
        let lever = |i: usize| if (2..2 + np).contains(&i) { r } else { 1.0 };
        let mut kf = vec![vec![0.0; n]; n];
        let mut cf = vec![vec![0.0; n]; n];
        let mut mf = vec![vec![0.0; n]; n];
        let idx = |p: usize, a: usize| match a {
            0 | 1 => a,
            2 => 2 + p,
            _ => 2 + np + p,
        };
        for (p, s) in pads.iter().enumerate() {
            let m = s.k.len();
            for a in 0..m {
                for b in 0..m {
                    let (i, j) = (idx(p, a), idx(p, b));
                    let f = scale / c * lever(i) * lever(j);
                    kf[i][j] += s.k[a][b] * f;
                    cf[i][j] += s.c[a][b] * f / omega;
                }
            }
            mf[2 + p][2 + p] = self.pad_inertia_kg_m2;
            if flexible {
                let q = 2 + np + p;
                kf[q][q] += s.kpiv * scale / c;
                mf[q][q] = self.pad_mass_kg;
            }
        }
        // synchronous reduction (ω = Ω)
        let zr = reduce(&kf, &cf, &mf, np, flexible, omega);
        let kr = zr.map(|row| row.map(|v| v.re));
        let cr = zr.map(|row| row.map(|v| v.im / omega));
        let e = pos[0].hypot(pos[1]);
        let phi = {
            let a = pos[1].atan2(pos[0]) - load_angle;
            ((a + PI).rem_euclid(2.0 * PI) - PI).abs()
        };
        let mut pmax: f64 = 0.0;
        let mut hmin = f64::INFINITY;
        let mut flow = 0.0;
        let mut friction = 0.0;
        let mut states = Vec::with_capacity(np);
        let dth = 2.0 * PI / self.n_theta as f64;
        for (p, s) in pads.iter().enumerate() {
            let pm = s.film.p.iter().fold(0.0f64, |m, v| m.max(*v)) * scale / (r * r);
            pmax = pmax.max(pm);
            // thinnest film on the pad's nodes
            let mut h = f64::INFINITY;
            for i in (0..self.n_theta).filter(|&i| !s.layout.mask[i]) {
                let th = i as f64 * dth;
                h = h.min(1.0 - s.at[0] * th.cos() - s.at[1] * th.sin() + s.layout.offset_n[i]);
            }
            hmin = hmin.min(h);
            flow += s.film.end_flow;
            friction += s.film.friction;
            let pivot = self.pivot(p, load_angle);
            let shapes = self.pad_shapes(fm, p, load_angle, false);
            let fx = fm.generalized_force(&s.film.p, &shapes[0]);
            let fy = fm.generalized_force(&s.film.p, &shapes[1]);
            states.push(PadState {
                pivot_angle_deg: pivot.to_degrees().rem_euclid(360.0),
                tilt_rad: s.tilt * c / r,
                load_n: fx.hypot(fy) * scale,
                pivot_deflection_m: s.xi * c,
                min_film_m: h * c,
                max_pressure_pa: pm,
            });
        }
        let mut dofs = vec!["x".to_string(), "y".to_string()];
        dofs.extend((0..np).map(|p| format!("tilt {p}")));
        if flexible {
            dofs.extend((0..np).map(|p| format!("pivot {p}")));
        }
        let to_load =
            |m: &[[f64; 2]; 2], f: f64| crate::mat_to_load(m, frame).map(|row| row.map(|v| v * f));
        let re = crate::film_reynolds(self.density_kg_m3, omega, r, c, mu);
        Ok(OperatingPoint {
            load_n: Some(load_n),
            eccentricity_ratio: Some(e),
            attitude_angle_deg: Some(phi.to_degrees()),
            sommerfeld: Some(
                mu * omega / (2.0 * PI) * self.length_m * 2.0 * r / load_n * (r / c).powi(2),
            ),
            min_film_m: Some(hmin * c),
            max_pressure_pa: Some(pmax),
            flow_m3_s: Some(c * omega * r * r / 2.0 * flow),
            friction_torque_n_m: Some(mu * omega * r.powi(4) / c * friction),
            friction_power_w: Some(mu * omega * omega * r.powi(4) / c * friction),
            reynolds_number: Some(re.0),
            reynolds_limit: Some(re.1),
            journal_position_m: Some([pos[0] * c, pos[1] * c]),
            k: kr,
            c: cr,
            k_dimensionless: Some(to_load(&kr, c / load_n)),
            c_dimensionless: Some(to_load(&cr, c * omega / load_n)),
            dimensionless_frame: Some(FRAME_NOTE.to_string()),
            pads: Some(states),
            pad_coefficients: Some(PadCoefficients {
                dofs,
                k: kf,
                c: cf,
                m: mf,
            }),
            ..OperatingPoint::at_speed(omega)
        })
    }
}

impl PadCoefficients {
    /// The 2×2 journal impedance `K + iωC` with the pad DOFs condensed at whirl frequency
    /// `w` (rad/s, > 0): `Z_red = Z_jj − Σ_p Z_jp Z_pp⁻¹ Z_pj`, `Z = K + iωC − ω²M`, per pad a
    /// 1×1 (tilt) or 2×2 (tilt, pivot) block. Re is the stiffness, Im/ω the damping.
    pub fn reduced(&self, w: f64) -> [[num_complex::Complex64; 2]; 2] {
        let flexible = self.dofs.iter().any(|d| d.starts_with("pivot"));
        let np = if flexible {
            (self.dofs.len() - 2) / 2
        } else {
            self.dofs.len() - 2
        };
        reduce(&self.k, &self.c, &self.m, np, flexible, w)
    }
}

/// Condense the pad DOFs of full matrices over (x, y, tilt 0…, [pivot 0…]) at frequency `w`.
fn reduce(
    kf: &[Vec<f64>],
    cf: &[Vec<f64>],
    mf: &[Vec<f64>],
    np: usize,
    flexible: bool,
    w: f64,
) -> [[num_complex::Complex64; 2]; 2] {
    let z =
        |i: usize, j: usize| num_complex::Complex64::new(kf[i][j] - w * w * mf[i][j], w * cf[i][j]);
    let mut out = [[num_complex::Complex64::new(0.0, 0.0); 2]; 2];
    for (i, row) in out.iter_mut().enumerate() {
        for (j, v) in row.iter_mut().enumerate() {
            *v = z(i, j);
            for p in 0..np {
                let q = 2 + p;
                if flexible {
                    let t = 2 + np + p;
                    let (a, b, cc, d) = (z(q, q), z(q, t), z(t, q), z(t, t));
                    let det = a * d - b * cc;
                    if det.norm() > 0.0 {
                        // [z_iq z_it] [[d, −b], [−c, a]] / det [z_qj z_tj]ᵀ
                        *v -= (z(i, q) * (d * z(q, j) - b * z(t, j))
                            + z(i, t) * (a * z(t, j) - cc * z(q, j)))
                            / det;
                    } else {
                        // an unloaded massless pad: no film coupling, only the spring
                        for u in [q, t] {
                            if z(u, u).norm() > 0.0 {
                                *v -= z(i, u) * z(u, j) / z(u, u);
                            }
                        }
                    }
                    continue;
                }
                let zpp = z(q, q);
                if zpp.norm() > 0.0 {
                    *v -= z(i, q) * z(q, j) / zpp;
                }
            }
        }
    }
    out
}

fn pad_error() -> BearingError {
    BearingError::invalid("pads", "the pad film could not be solved")
}

/// The Newton step `d` with `K d = r` for a 2 × 2 journal stiffness (`None` when K is
/// singular to round-off or not finite).
fn exact_step(k: &[[f64; 2]; 2], r: [f64; 2]) -> Option<[f64; 2]> {
    let norm2 = k.iter().flatten().map(|v| v * v).sum::<f64>();
    let det = k[0][0] * k[1][1] - k[0][1] * k[1][0];
    if !(norm2.is_finite() && det.is_finite()) || det.abs() <= 1e-14 * norm2 {
        return None;
    }
    Some([
        (k[1][1] * r[0] - k[0][1] * r[1]) / det,
        (-k[1][0] * r[0] + k[0][0] * r[1]) / det,
    ])
}

/// The least-norm step of K's rank-one part, `d = v (u·r)/σ` with K ≈ σ u vᵀ (v the dominant
/// eigenvector of KᵀK): for a (nearly) singular journal stiffness — a tilting-pad bearing
/// whose only loaded pad gives no stiffness across its pivot line, e.g. load on a pad with
/// zero preload — the journal does not move along the direction the film does not fix.
/// `None` if K is zero or not finite.
fn least_norm_step(k: &[[f64; 2]; 2], r: [f64; 2]) -> Option<[f64; 2]> {
    let norm2 = k.iter().flatten().map(|v| v * v).sum::<f64>();
    if !norm2.is_finite() || norm2 <= 1e-300 {
        return None;
    }
    let (a, b, c) = (
        k[0][0] * k[0][0] + k[1][0] * k[1][0],
        k[0][0] * k[0][1] + k[1][0] * k[1][1],
        k[0][1] * k[0][1] + k[1][1] * k[1][1],
    );
    let lambda = 0.5 * (a + c) + (0.25 * (a - c) * (a - c) + b * b).sqrt();
    let v = if b.abs() > 1e-300 {
        let (x, y) = (b, lambda - a);
        let n = x.hypot(y);
        [x / n, y / n]
    } else if a >= c {
        [1.0, 0.0]
    } else {
        [0.0, 1.0]
    };
    let sigma = lambda.sqrt();
    let u = [
        (k[0][0] * v[0] + k[0][1] * v[1]) / sigma,
        (k[1][0] * v[0] + k[1][1] * v[1]) / sigma,
    ];
    let t = (u[0] * r[0] + u[1] * r[1]) / sigma;
    Some([v[0] * t, v[1] * t])
}

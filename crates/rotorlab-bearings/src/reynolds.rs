//! Finite-length fluid-film journal bearing: Reynolds' equation by finite volumes on the
//! unwrapped film, Swift–Stieber (Reynolds) cavitation as a complementarity problem, static equilibrium
//! by Newton iteration on the journal position, and the eight coefficients by two methods:
//! small-step differences of the full (free-boundary) solution, and the linearised
//! perturbation equations with the cavitation region of the equilibrium frozen.
//!
//! Dimensionless form (θ from +x towards +y, the direction of rotation; ζ = z/R; H = h/c;
//! P = p c²/(6μΩR²); τ = Ωt; journal centre (X, Y) = (x, y)/c):
//!
//! ```text
//! ∂/∂θ(H³ ∂P/∂θ) + ∂/∂ζ(H³ ∂P/∂ζ) = ∂H/∂θ + 2 ∂H/∂τ,   H = 1 − X cos θ − Y sin θ
//! ```
//!
//! with P = 0 at the bearing ends and in the grooves, periodic in θ, P ≥ 0 (cavitation,
//! solved as a linear complementarity problem by a primal–dual active-set iteration with a
//! sparse LU per step). The
//! grid has `n_theta` cells round the circumference and `n_z` cells over half the length
//! (the film is symmetric about the mid-plane). The force on the journal is
//! `F = −∫∫ p (cos θ, sin θ) R dθ dz`.

use crate::{BearingError, FRAME_NOTE, LoadFrame, OperatingPoint};
use std::f64::consts::PI;

/// An axial groove: a zero-pressure arc (supply pressure neglected).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Groove {
    /// centre angle, rad, measured from the **load direction** in the direction of rotation
    pub angle: f64,
    /// arc width, rad
    pub width: f64,
    /// supply pressure in the groove, Pa gauge (0: the groove is at the ambient/cavitation
    /// pressure); it acts along the whole groove length, the bearing ends at ambient
    pub pressure_pa: f64,
}

/// Cavitation model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Cavitation {
    /// Swift–Stieber (Reynolds) condition: p ≥ 0 with zero gradient at the film rupture
    Reynolds,
    /// full film: negative pressures kept (Sommerfeld); for checks against closed forms
    FullFilm,
    /// mass-conserving Jakobsson–Floberg–Olsson cavitation (Elrod–Adams film content as a
    /// complementarity problem): in the cavitated region the film content `F = 1 − r < 1` is
    /// transported by the Couette flow and the film reforms where the content fills the gap
    Jfo,
}

/// Flow regime of the film.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
pub enum Turbulence {
    /// laminar Reynolds equation (default)
    #[default]
    Laminar,
    /// Ng & Pan's linearised turbulent lubrication (as fitted in Frene et al., *Hydrodynamic
    /// Lubrication*, 1997): pressure flow coefficients `k_θ = 12 + 0.0136 Re_h^0.90`,
    /// `k_z = 12 + 0.0043 Re_h^0.96` in place of 12, Couette shear factor
    /// `1 + 0.0012 Re_h^0.94`, with the local film Reynolds number `Re_h = ρΩRh/μ`
    NgPan,
}

/// A finite-length plain journal bearing with optional axial grooves.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct FiniteBearing {
    /// journal radius R, m
    pub radius_m: f64,
    /// bearing length L, m
    pub length_m: f64,
    /// radial clearance c, m
    pub clearance_m: f64,
    /// dynamic viscosity μ, Pa·s
    pub viscosity_pa_s: f64,
    /// axial grooves (zero-pressure arcs)
    pub grooves: Vec<Groove>,
    /// cells round the circumference
    pub n_theta: usize,
    /// cells over half the length
    pub n_z: usize,
    /// cavitation model
    pub cavitation: Cavitation,
    /// flow regime (laminar or the Ng–Pan turbulence correction)
    pub turbulence: Turbulence,
    /// lobed (preloaded) bore: elliptical, offset halves, multi-lobe; `None` for a circular bore
    pub lobes: Option<Lobes>,
    /// lubricant density, kg/m³ (only for the Reynolds number)
    pub density_kg_m3: f64,
}

/// A bore of `count` equal lobes (arcs). Lobe k spans `[first + k·2π/count, first +
/// (k+1)·2π/count)` (angles from the load direction in the direction of rotation); its
/// centre of curvature lies `preload·c` from the bearing centre, opposite the point at
/// `offset` (0–1) along the arc, where the clearance is smallest: the film is
/// `h = c (1 − preload·cos(θ − θ_k)) − x cos θ − y sin θ` with θ_k that point and c the lobe
/// (machined) clearance; the set bore clearance is `c (1 − preload)`. Two lobes centred on
/// the load line with offset 0.5 are the elliptical (lemon) bore; offset ≠ 0.5 gives offset
/// halves.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Lobes {
    /// number of lobes (≥ 2)
    pub count: usize,
    /// preload m = 1 − c_bearing / c_lobe, in [0, 1)
    pub preload: f64,
    /// where along each lobe the clearance is smallest, fraction of the arc (0.5: the middle)
    pub offset: f64,
    /// start angle of the first lobe from the load direction, rad
    pub first: f64,
}

/// Grooves and lobe geometry on the θ grid for one load direction.
#[derive(Debug, Clone)]
pub struct Layout {
    /// groove (zero-pressure) nodes
    pub mask: Vec<bool>,
    /// dimensionless clearance change at the nodes added to `1 − X cos θ − Y sin θ` (lobe
    /// bores: −m cos(θ − θ_k); pads: preload and tilt)
    pub offset_n: Vec<f64>,
    /// the same at the cell faces (θ = (i + ½)Δθ)
    pub offset_f: Vec<f64>,
    /// the film Reynolds number ρΩRc/μ when the turbulence correction applies (`None`:
    /// laminar)
    pub turbulent_reynolds: Option<f64>,
    /// dimensionless pressure `p c²/(6μΩR²)` held at the masked (groove) nodes of each θ
    /// index: the supply pressure of a groove, 0 elsewhere
    pub fixed_p: Vec<f64>,
}

impl Layout {
    /// The pressures held on the grid (n_θ × (n_z + 1) nodes, `n_z` cells over the half
    /// length): the grooves' supply pressure on their nodes, 0 elsewhere and on the end row.
    pub fn held_pressures(&self, nz: usize) -> Vec<f64> {
        let nt = self.mask.len();
        (0..nt * (nz + 1))
            .map(|k| {
                if k < nt * nz && self.mask[k % nt] {
                    self.fixed_p.get(k % nt).copied().unwrap_or(0.0)
                } else {
                    0.0
                }
            })
            .collect()
    }
}

/// `∂H/∂q` of a generalised coordinate q on the grid: at the nodes θ = iΔθ and at the cell
/// faces θ = (i + ½)Δθ.
#[derive(Debug, Clone)]
pub struct Shape {
    /// at the nodes
    pub node: Vec<f64>,
    /// at the faces
    pub face: Vec<f64>,
}

/// A 2×2 coefficient matrix.
pub type Mat2 = [[f64; 2]; 2];
/// A square matrix of generalised coefficients, row-major.
pub type Matrix = Vec<Vec<f64>>;
/// A dimensionless journal position (X, Y).
type Position = [f64; 2];

/// A solved film: pressures on the grid (θ fastest) and the dimensionless force.
#[derive(Clone)]
pub struct Film {
    /// P per node (n_theta × (n_z + 1)), index `j * n_theta + i`
    pub p: Vec<f64>,
    /// dimensionless force ∫∫ −P (cos θ, sin θ) dθ dζ over the whole length
    pub force: [f64; 2],
    /// linear solves used (active-set iterations)
    pub sweeps: usize,
    /// dimensionless side flow through both ends, `−2 ∫ H³ ∂P/∂ζ dθ` at the end
    pub end_flow: f64,
    /// dimensionless friction torque `∫∫ (1/H + 3H ∂P/∂θ) dθ dζ` over the whole length
    pub friction: f64,
    /// film content F per node (1 in the full film, < 1 in a cavitated region) of the
    /// mass-conserving (JFO) model; `None` for the other models
    pub fill: Option<Vec<f64>>,
    /// the factorised operator on the final pressurised set (reused by the perturbation
    /// equations, which have the same operator)
    operator: Option<std::sync::Arc<Operator>>,
}

impl std::fmt::Debug for Film {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Film")
            .field("force", &self.force)
            .field("sweeps", &self.sweeps)
            .finish()
    }
}

/// Most cells round the circumference of a film grid (0.25° cells).
pub const MAX_GRID_THETA: usize = 1440;
/// Most cells over half the length of a film grid.
pub const MAX_GRID_Z: usize = 240;
/// Most cells of a plain bearing's grid (`n_theta × n_z`): one operating point (equilibrium
/// and coefficients) on 576 × 96 = 55 296 cells takes about 8 s of CPU, and the time grows
/// a little faster than the cell count (docs/bearings.md).
pub const MAX_GRID_CELLS: usize = 60_000;

impl FiniteBearing {
    /// Check the grid: at least 12 × 2 cells, at most [`MAX_GRID_THETA`] round,
    /// [`MAX_GRID_Z`] along half the length and `max_cells` in all (checked before anything
    /// is allocated).
    pub fn check_grid(&self, max_cells: usize) -> Result<(), BearingError> {
        let (nt, nz) = (self.n_theta, self.n_z);
        if nt < 12 || nz < 2 {
            return Err(BearingError::invalid(
                "grid",
                format!(
                    "{nt} x {nz} cells is too coarse (at least 12 round and 2 along half the length)"
                ),
            ));
        }
        let cells = (nt as u128) * (nz as u128);
        if nt > MAX_GRID_THETA || nz > MAX_GRID_Z || cells > max_cells as u128 {
            return Err(BearingError::invalid(
                "grid",
                format!(
                    "[{nt}, {nz}] ({cells} cells) is too fine: at most {MAX_GRID_THETA} cells round, {MAX_GRID_Z} along half the length and {max_cells} in all, which keeps one operating point within a few seconds (docs/bearings.md gives the grid accuracy)"
                ),
            ));
        }
        Ok(())
    }

    /// Check the inputs.
    pub fn validate(&self) -> Result<(), BearingError> {
        crate::check_positive(&[
            (self.radius_m, "radius"),
            (self.length_m, "length"),
            (self.clearance_m, "clearance"),
            (self.viscosity_pa_s, "viscosity"),
        ])?;
        self.check_grid(MAX_GRID_CELLS)?;
        if self.cavitation == Cavitation::Jfo && self.grooves.is_empty() {
            return Err(BearingError::invalid(
                "cavitation",
                "the mass-conserving (jfo) film needs a supply groove: a bore without grooves is fed only through its ends; add grooves or use cavitation = \"reynolds\"",
            ));
        }
        // grooves must not overlap
        let mut arcs: Vec<(f64, f64)> = self
            .grooves
            .iter()
            .map(|g| (g.angle.rem_euclid(2.0 * PI), g.width))
            .collect();
        arcs.sort_by(|a, b| a.0.total_cmp(&b.0));
        for g in &arcs {
            if !(g.1.is_finite() && g.1 > 0.0 && g.1 < 2.0 * PI - 1e-6) {
                return Err(BearingError::invalid(
                    "grooves",
                    format!(
                        "groove width {} deg must be in (0, 360) (a partial arc is a wide groove)",
                        g.1.to_degrees()
                    ),
                ));
            }
        }
        for k in 0..arcs.len() {
            let (a, b) = (arcs[k], arcs[(k + 1) % arcs.len()]);
            let gap = if arcs.len() == 1 {
                2.0 * PI
            } else {
                (b.0 - a.0).rem_euclid(2.0 * PI)
            };
            if gap < 0.5 * (a.1 + b.1) {
                return Err(BearingError::invalid(
                    "grooves",
                    "grooves overlap: the arcs between them must not be negative",
                ));
            }
        }
        self.check_lobes()
    }

    fn check_lobes(&self) -> Result<(), BearingError> {
        if let Some(l) = &self.lobes {
            if l.count < 2 {
                return Err(BearingError::invalid(
                    "lobes.count",
                    format!("{} lobes: a lobed bore has at least 2", l.count),
                ));
            }
            if l.count > self.n_theta / 4 {
                return Err(BearingError::invalid(
                    "lobes.count",
                    format!(
                        "{} lobes on {} cells round the bearing: each lobe needs at least 4 cells (at most {} lobes; refine the grid)",
                        l.count,
                        self.n_theta,
                        self.n_theta / 4
                    ),
                ));
            }
            if !(l.preload.is_finite() && (0.0..1.0).contains(&l.preload)) {
                return Err(BearingError::invalid(
                    "lobes.preload",
                    format!("preload {} must be in [0, 1)", l.preload),
                ));
            }
            if !(l.offset.is_finite() && (0.0..=1.0).contains(&l.offset) && l.first.is_finite()) {
                return Err(BearingError::invalid(
                    "lobes.offset",
                    format!("offset {} must be in [0, 1]", l.offset),
                ));
            }
        }
        Ok(())
    }

    fn zeta_half(&self) -> f64 {
        self.length_m / (2.0 * self.radius_m)
    }

    /// Grooves and lobe geometry on the grid for a load at `load_angle` (rad from +x).
    pub fn layout(&self, load_angle: f64) -> Layout {
        let n = self.n_theta;
        let dth = 2.0 * PI / n as f64;
        let mask = (0..n)
            .map(|i| {
                let th = i as f64 * dth;
                self.grooves.iter().any(|g| {
                    let c = load_angle + g.angle;
                    let d = (th - c + PI).rem_euclid(2.0 * PI) - PI;
                    d.abs() <= 0.5 * g.width + 1e-12
                })
            })
            .collect();
        let lobe = |th: f64| -> f64 {
            let Some(l) = &self.lobes else { return 0.0 };
            let arc = 2.0 * PI / l.count as f64;
            let rel = (th - load_angle - l.first).rem_euclid(2.0 * PI);
            let k = ((rel / arc).floor() as usize).min(l.count - 1);
            let centre = load_angle + l.first + (k as f64 + l.offset) * arc;
            -l.preload * (th - centre).cos()
        };
        Layout {
            mask,
            offset_n: (0..n).map(|i| lobe(i as f64 * dth)).collect(),
            offset_f: (0..n).map(|i| lobe((i as f64 + 0.5) * dth)).collect(),
            turbulent_reynolds: None,
            fixed_p: vec![0.0; n],
        }
    }

    /// The layout for a load at `load_angle` (rad from +x) and speed `omega` (rad/s): with
    /// the turbulence correction, the film Reynolds number of that speed; the grooves' supply
    /// pressures in the dimensionless scale of that speed.
    pub fn layout_at(&self, load_angle: f64, omega: f64) -> Layout {
        let mut l = self.layout(load_angle);
        l.turbulent_reynolds = self.turbulent_reynolds(omega);
        let n = self.n_theta;
        let dth = 2.0 * PI / n as f64;
        let (r, c, mu) = (self.radius_m, self.clearance_m, self.viscosity_pa_s);
        let pscale = c * c / (6.0 * mu * omega * r * r);
        for (i, v) in l.fixed_p.iter_mut().enumerate() {
            let th = i as f64 * dth;
            for g in &self.grooves {
                let d = (th - load_angle - g.angle + PI).rem_euclid(2.0 * PI) - PI;
                if d.abs() <= 0.5 * g.width + 1e-12 {
                    *v = g.pressure_pa * pscale;
                }
            }
        }
        l
    }

    /// `Some(ρΩRc/μ)` when the bearing uses the turbulence correction.
    pub fn turbulent_reynolds(&self, omega: f64) -> Option<f64> {
        match self.turbulence {
            Turbulence::Laminar => None,
            Turbulence::NgPan => Some(
                crate::film_reynolds(
                    self.density_kg_m3,
                    omega,
                    self.radius_m,
                    self.clearance_m,
                    self.viscosity_pa_s,
                )
                .0,
            ),
        }
    }

    /// The film thickness at the nodes and cell faces for journal position (X, Y).
    fn grid(&self, pos: [f64; 2], layout: &Layout) -> Result<Grid, BearingError> {
        let (nt, nz) = (self.n_theta, self.n_z);
        let dth = 2.0 * PI / nt as f64;
        let dz = self.zeta_half() / nz as f64;
        let h = |th: f64| 1.0 - pos[0] * th.cos() - pos[1] * th.sin();
        let mut hn: Vec<f64> = (0..nt)
            .map(|i| h(i as f64 * dth) + layout.offset_n[i])
            .collect();
        let mut hf: Vec<f64> = (0..nt)
            .map(|i| h((i as f64 + 0.5) * dth) + layout.offset_f[i])
            .collect();
        // only the film next to film nodes matters (grooves and the space between pads carry
        // no film); elsewhere any positive value will do
        for i in 0..nt {
            let film_node = !layout.mask[i];
            let film_face = film_node || !layout.mask[(i + 1) % nt];
            if (film_node && hn[i] <= 0.0) || (film_face && hf[i] <= 0.0) {
                return Err(BearingError::invalid(
                    "position",
                    format!(
                        "the journal touches the bearing (film {:.3e} of the clearance)",
                        hn[i].min(hf[i])
                    ),
                ));
            }
            if !film_node {
                hn[i] = hn[i].max(1.0);
            }
            if !film_face {
                hf[i] = hf[i].max(1.0);
            }
        }
        // H³ times the flow factor 12/k(Re_h) and its derivative d(H³·12/k)/dH; the Couette
        // shear factor (all 1 and 3H² when laminar)
        let flow = |h: f64, a: f64, e: f64| -> (f64, f64) {
            match layout.turbulent_reynolds {
                None => (h * h * h, 3.0 * h * h),
                Some(re) => {
                    let r = (re * h).max(0.0);
                    let k = 12.0 + a * r.powf(e);
                    let g = 12.0 / k;
                    // dk/dH = a e Re^e H^(e−1)
                    let dk = if h > 0.0 { a * e * r.powf(e) / h } else { 0.0 };
                    (
                        h * h * h * g,
                        3.0 * h * h * g - h * h * h * 12.0 * dk / (k * k),
                    )
                }
            }
        };
        let (h3f, dh3f): (Vec<f64>, Vec<f64>) = hf.iter().map(|&h| flow(h, 0.0136, 0.90)).unzip();
        let (h3n, dh3n): (Vec<f64>, Vec<f64>) = hn.iter().map(|&h| flow(h, 0.0043, 0.96)).unzip();
        let couette: Vec<f64> = hn
            .iter()
            .map(|&h| match layout.turbulent_reynolds {
                None => 1.0,
                Some(re) => 1.0 + 0.0012 * (re * h).max(0.0).powf(0.94),
            })
            .collect();
        Ok(Grid {
            nt,
            nz,
            dth,
            ax: 1.0 / (dth * dth),
            az: 1.0 / (dz * dz),
            h3f,
            h3n,
            dh3f,
            dh3n,
            couette,
            hf,
            hn,
        })
    }

    /// Solve the film for journal position (X, Y) and squeeze velocity (X′, Y′) = d(X, Y)/dτ.
    /// Full film: one linear solve. Reynolds cavitation: the complementarity problem
    /// `P ≥ 0, A P − b ≥ 0, P·(A P − b) = 0` by a primal–dual active-set iteration (each step a
    /// sparse LU solve on the pressurised nodes), warm-started from `start`.
    pub fn solve(
        &self,
        pos: [f64; 2],
        vel: [f64; 2],
        layout: &Layout,
        start: Option<&[f64]>,
    ) -> Result<Film, BearingError> {
        let g = self.grid(pos, layout)?;
        if self.cavitation == Cavitation::Jfo {
            return self.solve_jfo(&g, vel, layout, start);
        }
        let mask = &layout.mask;
        let (nt, nz) = (g.nt, g.nz);
        let n = nt * (nz + 1);
        // source per node: ∂H/∂θ (conservative) + 2 ∂H/∂τ; b = −source
        let src: Vec<f64> = (0..nt)
            .map(|i| {
                let th = i as f64 * g.dth;
                (g.hf[i] - g.hf[(i + nt - 1) % nt]) / g.dth
                    - 2.0 * (vel[0] * th.cos() + vel[1] * th.sin())
            })
            .collect();
        let free = |k: usize| k < nt * nz && !mask[k % nt];
        // warm start from the pressurised set of `start` (all free nodes when it has none)
        let mut active: Vec<bool> = match start {
            Some(s)
                if s.len() == n
                    && self.cavitation == Cavitation::Reynolds
                    && (0..n).any(|k| free(k) && s[k] > 0.0) =>
            {
                (0..n).map(|k| free(k) && s[k] > 0.0).collect()
            }
            _ => (0..n).map(free).collect(),
        };
        let pfix = layout.held_pressures(nz);
        let supplied = pfix.iter().any(|v| *v != 0.0);
        let mut p = pfix.clone();
        for it in 0..200 {
            if !active.iter().any(|a| *a) {
                // a fully divergent film (e.g. an unloaded pad): no film pressure
                let (end_flow, friction) = g.flow_and_friction(&pfix, self.zeta_half(), mask);
                return Ok(Film {
                    force: self.integrate(&pfix),
                    p: pfix,
                    sweeps: it,
                    end_flow,
                    friction,
                    fill: None,
                    operator: None,
                });
            }
            let op = std::sync::Arc::new(Operator::new(&g, &active)?);
            let mut rhs: Vec<f64> = op
                .unknowns
                .iter()
                .map(|&k| {
                    let mut b = -src[k % nt];
                    if supplied {
                        // held neighbours move to the right-hand side
                        let (_, nb, m) = g.stencil(k);
                        for &(j, w) in &nb[..m] {
                            if !active[j] {
                                b += w * pfix[j];
                            }
                        }
                    }
                    b
                })
                .collect();
            op.solve(&mut rhs);
            p.copy_from_slice(&pfix);
            for (u, &k) in op.unknowns.iter().enumerate() {
                p[k] = rhs[u];
            }
            if self.cavitation == Cavitation::FullFilm {
                let (end_flow, friction) = g.flow_and_friction(&p, self.zeta_half(), mask);
                return Ok(Film {
                    force: self.integrate(&p),
                    p,
                    sweeps: 1,
                    end_flow,
                    friction,
                    fill: None,
                    operator: Some(op),
                });
            }
            // next active set: pressurised nodes stay, cavitated nodes whose flow balance
            // would push the pressure up join
            let mut next = vec![false; n];
            let mut changed = false;
            for k in 0..n {
                if !free(k) {
                    continue;
                }
                next[k] = if active[k] {
                    p[k] > 0.0
                } else {
                    g.residual(&p, k, src[k % nt]) < 0.0
                };
                changed |= next[k] != active[k];
            }
            if !changed {
                let (end_flow, friction) = g.flow_and_friction(&p, self.zeta_half(), mask);
                return Ok(Film {
                    force: self.integrate(&p),
                    p,
                    sweeps: it + 1,
                    end_flow,
                    friction,
                    fill: None,
                    operator: Some(op),
                });
            }
            active = next;
        }
        Err(BearingError::invalid(
            "grid",
            "the cavitation (active-set) iteration did not settle in 200 steps",
        ))
    }

    /// The mass-conserving (JFO) film: every free node has one unknown — P on the
    /// pressurised set, the void fraction r = 1 − F on the cavitated set — and one mass
    /// balance, `A P − (H_{i+½} r_i − H_{i−½} r_{i−1})/Δθ − 2(∂H/∂τ) r_i = −(∂H/∂θ + 2 ∂H/∂τ)`
    /// (Couette flux upwind, H at the faces); the complementarity `P ≥ 0, r ≥ 0, P r = 0` by
    /// the same primal–dual active-set iteration (a pressurised node with P < 0 cavitates, a
    /// cavitated node with r < 0 reforms). Grooves and ends supply full film (r = 0).
    fn solve_jfo(
        &self,
        g: &Grid,
        vel: [f64; 2],
        layout: &Layout,
        start: Option<&[f64]>,
    ) -> Result<Film, BearingError> {
        let mask = &layout.mask;
        let (nt, nz) = (g.nt, g.nz);
        let n = nt * (nz + 1);
        if !mask.iter().any(|m| *m) {
            return Err(BearingError::invalid(
                "cavitation",
                "the mass-conserving (jfo) film needs a supply groove: a bore without grooves is fed only through its ends and its cavitated content is undetermined; add grooves or use cavitation = \"reynolds\"",
            ));
        }
        let free = |k: usize| k < nt * nz && !mask[k % nt];
        let nodes: Vec<usize> = (0..n).filter(|&k| free(k)).collect();
        if nodes.is_empty() {
            return Err(BearingError::invalid("film", "no film node"));
        }
        let mut number = vec![usize::MAX; n];
        for (u, &k) in nodes.iter().enumerate() {
            number[k] = u;
        }
        let pfix = layout.held_pressures(nz);
        let sq: Vec<f64> = (0..nt)
            .map(|i| {
                let th = i as f64 * g.dth;
                -2.0 * (vel[0] * th.cos() + vel[1] * th.sin())
            })
            .collect();
        let wedge: Vec<f64> = (0..nt)
            .map(|i| (g.hf[i] - g.hf[(i + nt - 1) % nt]) / g.dth)
            .collect();
        // pressurised set: from the start's pressures, else all
        let mut pressurised: Vec<bool> = match start {
            Some(s) if s.len() == n && nodes.iter().any(|&k| s[k] > 0.0) => {
                (0..n).map(|k| free(k) && s[k] > 0.0).collect()
            }
            _ => (0..n).map(free).collect(),
        };
        let upwind = |k: usize| {
            let (i, j) = (k % nt, k / nt);
            j * nt + (i + nt - 1) % nt
        };
        let mut p = pfix.clone();
        let mut r = vec![0.0; n];
        for it in 0..300 {
            // assemble: column u is P_k (pressurised) or r_k (cavitated)
            let mut entries: Vec<(usize, usize, f64)> = Vec::with_capacity(6 * nodes.len());
            let mut rhs = vec![0.0; nodes.len()];
            for (row, &k) in nodes.iter().enumerate() {
                let i = k % nt;
                let (d, nb, m) = g.stencil(k);
                rhs[row] = -(wedge[i] + sq[i]);
                if pressurised[k] {
                    entries.push((row, row, d));
                }
                for &(j, w) in &nb[..m] {
                    if free(j) {
                        if pressurised[j] {
                            entries.push((row, number[j], -w));
                        }
                    } else {
                        rhs[row] += w * pfix[j];
                    }
                }
                if !pressurised[k] {
                    entries.push((row, row, -g.hf[i] / g.dth - sq[i]));
                }
                let up = upwind(k);
                if free(up) && !pressurised[up] {
                    entries.push((row, number[up], g.hf[(i + nt - 1) % nt] / g.dth));
                }
            }
            let mut lu = factorise(nodes.len(), &entries)?;
            lu.solve(&mut rhs);
            p.copy_from_slice(&pfix);
            r.iter_mut().for_each(|v| *v = 0.0);
            let mut changed = false;
            for (row, &k) in nodes.iter().enumerate() {
                if pressurised[k] {
                    p[k] = rhs[row];
                    if p[k] < 0.0 {
                        pressurised[k] = false;
                        changed = true;
                    }
                } else {
                    r[k] = rhs[row];
                    if r[k] < 0.0 {
                        pressurised[k] = true;
                        changed = true;
                    }
                }
            }
            if !nodes.iter().any(|&k| pressurised[k]) {
                return Err(BearingError::invalid(
                    "cavitation",
                    "the mass-conserving film lost all its pressure: it is starved (too little supply from the grooves)",
                ));
            }
            if !changed {
                if r.iter().any(|v| *v > 1.0 + 1e-9) {
                    return Err(BearingError::invalid(
                        "film",
                        "the mass-conserving film needs more lubricant than the grooves and ends supply (film content below zero): the bearing is starved",
                    ));
                }
                let fill: Vec<f64> = r.iter().map(|v| 1.0 - v).collect();
                let (end_flow, _) = g.flow_and_friction(&p, self.zeta_half(), mask);
                let friction = g.friction_with_fill(&p, self.zeta_half(), mask, &fill);
                return Ok(Film {
                    force: self.integrate(&p),
                    p,
                    sweeps: it + 1,
                    end_flow,
                    friction,
                    fill: Some(fill),
                    operator: None,
                });
            }
        }
        Err(BearingError::invalid(
            "grid",
            "the mass-conserving cavitation iteration did not settle in 300 steps",
        ))
    }

    /// The film's discrete mass balance at journal position `pos` (no squeeze): the flow the
    /// grooves give to the film (Couette and pressure flow across the film–groove faces) and
    /// the flow that leaves through the ends, both dimensionless like `end_flow` and over the
    /// whole length — the finite-volume fluxes of the solver itself, so a mass-conserving film
    /// balances them to round-off. Swift–Stieber cavitation does not: the difference is the
    /// mass it creates or destroys at the film's rupture and reformation.
    pub fn flow_balance(
        &self,
        pos: [f64; 2],
        layout: &Layout,
        film: &Film,
    ) -> Result<(f64, f64), BearingError> {
        let g = self.grid(pos, layout)?;
        let mask = &layout.mask;
        let (nt, nz) = (g.nt, g.nz);
        let n = nt * (nz + 1);
        let free = |k: usize| k < nt * nz && !mask[k % nt];
        let dz = self.zeta_half() / nz as f64;
        let fill = |k: usize| match &film.fill {
            Some(f) if free(k) => f[k],
            _ => 1.0,
        };
        let (mut supply, mut leak) = (0.0, 0.0);
        for k in (0..n).filter(|&k| free(k)) {
            let (i, j) = (k % nt, k / nt);
            // cell area: the mid-plane row is half a cell
            let a = g.dth * dz * if j == 0 { 0.5 } else { 1.0 };
            let (_, nb, m) = g.stencil(k);
            for &(q, w) in &nb[..m] {
                if !free(q) {
                    // pressure flow from the groove into the film
                    supply += w * (film.p[q] - film.p[k]) * a;
                }
            }
            if j == nz - 1 {
                // pressure flow to the end row (P = 0)
                leak += g.h3n[i] * g.az * film.p[k] * a;
            }
            let (west, east) = (j * nt + (i + nt - 1) % nt, j * nt + (i + 1) % nt);
            if !free(west) {
                // Couette inflow from a full groove
                supply += g.hf[(i + nt - 1) % nt] / g.dth * a;
            }
            if !free(east) {
                // Couette outflow into a groove
                supply -= g.hf[i] * fill(k) / g.dth * a;
            }
        }
        // both halves; in the units of `end_flow` (the equation is scaled by Δθ²/Δθ…: the
        // fluxes here are per unit of the dimensionless film, as `end_flow`)
        Ok((2.0 * supply, 2.0 * leak))
    }

    /// Dimensionless force of a pressure field: −∫∫ P (cos θ, sin θ) dθ dζ over the whole
    /// length (trapezoid in ζ over the half, doubled).
    fn integrate(&self, p: &[f64]) -> [f64; 2] {
        let (nt, nz) = (self.n_theta, self.n_z);
        let dth = 2.0 * PI / nt as f64;
        let dz = self.zeta_half() / nz as f64;
        let mut f = [0.0; 2];
        for j in 0..=nz {
            let wz = if j == 0 || j == nz { 0.5 } else { 1.0 } * dz * 2.0;
            for i in 0..nt {
                let th = i as f64 * dth;
                let v = p[j * nt + i] * wz * dth;
                f[0] -= v * th.cos();
                f[1] -= v * th.sin();
            }
        }
        f
    }

    /// Newton equilibrium: the journal position (X, Y) where the fluid force balances a
    /// dimensionless load `wd` along `dir` (unit vector of the load on the bearing), with the
    /// Jacobian from the perturbation equations. Returns the position, the film and the
    /// dimensionless stiffness and damping there.
    fn equilibrium(
        &self,
        wd: f64,
        dir: [f64; 2],
        layout: &Layout,
        speed_rpm: f64,
        load_n: f64,
    ) -> Result<(Position, Film, Mat2, Mat2), BearingError> {
        // start: 0.3 of the clearance towards the load
        let mut pos = [0.3 * dir[0], 0.3 * dir[1]];
        let mut film = self.solve(pos, [0.0, 0.0], layout, None)?;
        let target = [-wd * dir[0], -wd * dir[1]];
        let resid = |f: &Film| (f.force[0] - target[0]).hypot(f.force[1] - target[1]);
        let no_eq = |pos: Position, detail: &str| BearingError::NoEquilibrium {
            speed_rpm,
            load_n,
            eccentricity: pos[0].hypot(pos[1]),
            detail: detail.into(),
        };
        // the mass-conserving film's perturbation K (cavitated region frozen) is only an
        // approximation of its Jacobian: when it stalls Newton, differences take over
        let mut differences = false;
        for _ in 0..60 {
            let r = [film.force[0] - target[0], film.force[1] - target[1]];
            let r0 = r[0].hypot(r[1]);
            if r0 <= 1e-9 * wd {
                let (k, cdamp) = self.perturbation(pos, layout, &film)?;
                return Ok((pos, film, k, cdamp));
            }
            let k = if differences {
                self.stiffness_fd(pos, layout, &film)?
            } else {
                self.perturbation(pos, layout, &film)?.0
            };
            // F(pos + d) ≈ F − K d = target ⇒ K d = r
            let det = k[0][0] * k[1][1] - k[0][1] * k[1][0];
            if det.abs() < 1e-300 {
                break;
            }
            let d = [
                (k[1][1] * r[0] - k[0][1] * r[1]) / det,
                (-k[1][0] * r[0] + k[0][0] * r[1]) / det,
            ];
            // damped Newton: halve the step while it leaves 0.995 of the clearance, makes
            // the journal touch a lobe, or does not reduce the force residual (after 10
            // halvings the smallest admissible step is taken)
            let mut step = 1.0;
            let mut taken: Option<(Position, Film)> = None;
            let mut failure: Option<BearingError> = None;
            for _ in 0..20 {
                let np = [pos[0] + step * d[0], pos[1] + step * d[1]];
                if np[0].hypot(np[1]) < 0.995 {
                    match self.solve(np, [0.0, 0.0], layout, Some(&film.p)) {
                        Ok(f) => {
                            let better = resid(&f) < r0;
                            taken = Some((np, f));
                            if better || step < 1e-3 {
                                break;
                            }
                        }
                        // the journal touches a lobe: a shorter step
                        Err(BearingError::Invalid { field, .. }) if field == "position" => {}
                        Err(e) => failure = Some(e),
                    }
                }
                step *= 0.5;
            }
            let Some((np, f)) = taken else {
                return Err(failure.unwrap_or_else(|| {
                    no_eq(pos, "the Newton iteration drives the journal to the wall")
                }));
            };
            if step < 0.25 && self.cavitation == Cavitation::Jfo {
                differences = true;
            }
            pos = np;
            film = f;
        }
        Err(no_eq(
            pos,
            "Newton's iteration did not converge in 60 steps",
        ))
    }

    /// Dimensionless stiffness −∂F/∂(X, Y) by central differences of the full solution.
    fn stiffness_fd(
        &self,
        pos: [f64; 2],
        layout: &Layout,
        f0: &Film,
    ) -> Result<[[f64; 2]; 2], BearingError> {
        let d = 1e-5;
        let mut k = [[0.0; 2]; 2];
        for j in 0..2 {
            let (mut a, mut b) = (pos, pos);
            a[j] += d;
            b[j] -= d;
            let fa = self.solve(a, [0.0, 0.0], layout, Some(&f0.p))?;
            let fb = self.solve(b, [0.0, 0.0], layout, Some(&f0.p))?;
            for (i, row) in k.iter_mut().enumerate() {
                row[j] = -(fa.force[i] - fb.force[i]) / (2.0 * d);
            }
        }
        Ok(k)
    }

    /// Dimensionless damping −∂F/∂(X′, Y′) by central differences of the full solution.
    fn damping_fd(
        &self,
        pos: [f64; 2],
        layout: &Layout,
        f0: &Film,
    ) -> Result<[[f64; 2]; 2], BearingError> {
        let d = 1e-5;
        let mut c = [[0.0; 2]; 2];
        for j in 0..2 {
            let (mut a, mut b) = ([0.0; 2], [0.0; 2]);
            a[j] = d;
            b[j] = -d;
            let fa = self.solve(pos, a, layout, Some(&f0.p))?;
            let fb = self.solve(pos, b, layout, Some(&f0.p))?;
            for (i, row) in c.iter_mut().enumerate() {
                row[j] = -(fa.force[i] - fb.force[i]) / (2.0 * d);
            }
        }
        Ok(c)
    }

    /// `∂H/∂q` of a generalised coordinate given as a function of θ, on the grid's nodes and
    /// cell faces.
    pub fn shape(&self, f: impl Fn(f64) -> f64) -> Shape {
        let nt = self.n_theta;
        let dth = 2.0 * PI / nt as f64;
        Shape {
            node: (0..nt).map(|i| f(i as f64 * dth)).collect(),
            face: (0..nt).map(|i| f((i as f64 + 0.5) * dth)).collect(),
        }
    }

    /// The generalised force of a pressure field on coordinate q, `Q = ∫∫ P ∂H/∂q dθ dζ`
    /// over the whole length (for the journal's X: `−∫∫ P cos θ`, the force along x).
    pub fn generalized_force(&self, p: &[f64], shape: &Shape) -> f64 {
        let (nt, nz) = (self.n_theta, self.n_z);
        let dth = 2.0 * PI / nt as f64;
        let dz = self.zeta_half() / nz as f64;
        let mut q = 0.0;
        for j in 0..=nz {
            let wz = if j == 0 || j == nz { 0.5 } else { 1.0 } * dz * 2.0;
            for i in 0..nt {
                q += p[j * nt + i] * shape.node[i] * wz * dth;
            }
        }
        q
    }

    /// Dimensionless stiffness and damping from the linearised perturbation equations with
    /// the cavitated region of the film `f0` frozen: for each perturbation q ∈ {X, Y, X′, Y′}
    /// solve `∇·(H³∇P_q) = s_q − ∇·(3H²H_q∇P₀)` on the pressurised nodes (P_q = 0 elsewhere;
    /// every free node of a full film).
    pub fn perturbation(
        &self,
        pos: [f64; 2],
        layout: &Layout,
        f0: &Film,
    ) -> Result<(Mat2, Mat2), BearingError> {
        // ∂H/∂X = −cos θ, ∂H/∂Y = −sin θ
        let shapes = [self.shape(|t| -t.cos()), self.shape(|t| -t.sin())];
        let (k, c) = self.generalized_coefficients(pos, layout, f0, &shapes)?;
        Ok((
            [[k[0][0], k[0][1]], [k[1][0], k[1][1]]],
            [[c[0][0], c[0][1]], [c[1][0], c[1][1]]],
        ))
    }

    /// Generalised dimensionless stiffness `K_rq = −∂Q_r/∂q` and damping `C_rq = −∂Q_r/∂q′`
    /// (q′ = dq/dτ) for coordinates whose film derivatives `∂H/∂q` are `shapes` (H linear in
    /// each): the perturbation equations with the cavitated region of `f0` frozen — for a
    /// displacement `∇·(H³∇P_q) = ∂(∂H/∂q)/∂θ − ∇·(3H²(∂H/∂q)∇P₀)`, for a velocity the
    /// source `2 ∂H/∂q` — and `Q_r = ∫∫ P ∂H/∂q_r`.
    pub fn generalized_coefficients(
        &self,
        pos: [f64; 2],
        layout: &Layout,
        f0: &Film,
        shapes: &[Shape],
    ) -> Result<(Matrix, Matrix), BearingError> {
        let g = self.grid(pos, layout)?;
        let mask = &layout.mask;
        let (nt, nz) = (g.nt, g.nz);
        let n = shapes.len();
        let mut k = vec![vec![0.0; n]; n];
        let mut c = vec![vec![0.0; n]; n];
        // the pressurised set: every free node for a full film (negative pressures kept),
        // else where the film pressure is positive
        let full = self.cavitation == Cavitation::FullFilm;
        let active: Vec<bool> = (0..nt * (nz + 1))
            .map(|k| k < nt * nz && !mask[k % nt] && (full || f0.p[k] > 0.0))
            .collect();
        if !active.iter().any(|a| *a) {
            return Ok((k, c));
        }
        // the film's final operator is this one (same pressurised set) unless the film was
        // solved with a squeeze velocity or full film (then every free node is active)
        let op = match &f0.operator {
            Some(op)
                if op.unknowns.iter().all(|&k| active[k])
                    && op.unknowns.len() == active.iter().filter(|a| **a).count() =>
            {
                op.clone()
            }
            _ => std::sync::Arc::new(Operator::new(&g, &active)?),
        };
        let p0 = &f0.p;
        for (q, sh) in shapes.iter().enumerate() {
            for velocity in [false, true] {
                let mut rhs = Vec::with_capacity(op.unknowns.len());
                for &idx in &op.unknowns {
                    let (i, j) = (idx % nt, idx / nt);
                    let im = (i + nt - 1) % nt;
                    if velocity {
                        rhs.push(-2.0 * sh.node[i]);
                        continue;
                    }
                    let ip = (i + 1) % nt;
                    let s = (sh.face[i] - sh.face[im]) / g.dth;
                    // ∇·(3H²H_q ∇P₀) with the same stencil
                    let gw = g.dh3f[im] * sh.face[im] * g.ax;
                    let ge = g.dh3f[i] * sh.face[i] * g.ax;
                    let gz = g.dh3n[i] * sh.node[i] * g.az;
                    let up = p0[(j + 1) * nt + i];
                    let down = if j == 0 { up } else { p0[(j - 1) * nt + i] };
                    let l0 = ge * (p0[j * nt + ip] - p0[idx]) - gw * (p0[idx] - p0[j * nt + im])
                        + gz * (up - 2.0 * p0[idx] + down);
                    rhs.push(-(s - l0));
                }
                op.solve(&mut rhs);
                let mut pq = vec![0.0; nt * (nz + 1)];
                for (u, &node) in op.unknowns.iter().enumerate() {
                    pq[node] = rhs[u];
                }
                let target = if velocity { &mut c } else { &mut k };
                for (r, shr) in shapes.iter().enumerate() {
                    target[r][q] = -self.generalized_force(&pq, shr);
                }
            }
        }
        Ok((k, c))
    }

    /// The operating point for a load `load_n` (N) along `frame` at speed `omega` (rad/s):
    /// equilibrium, then the coefficients from the perturbation equations.
    pub fn operating_point(
        &self,
        load_n: f64,
        omega: f64,
        frame: &LoadFrame,
    ) -> Result<OperatingPoint, BearingError> {
        Ok(self.solve_point(load_n, omega, frame, false)?.0)
    }

    /// The film pressure at the mid-plane at equilibrium for a load `load_n` (N) along
    /// `frame` at speed `omega` (rad/s): `(θ from +x in deg, p in Pa)` per grid node.
    pub fn mid_plane_pressure(
        &self,
        load_n: f64,
        omega: f64,
        frame: &LoadFrame,
    ) -> Result<Vec<(f64, f64)>, BearingError> {
        self.validate()?;
        crate::check_operating(load_n, omega)?;
        let (r, c, mu) = (self.radius_m, self.clearance_m, self.viscosity_pa_s);
        let scale = 6.0 * mu * omega * r.powi(4) / (c * c);
        let dir = frame.load_direction;
        let layout = self.layout_at(dir[1].atan2(dir[0]), omega);
        let (_, film, _, _) =
            self.equilibrium(load_n / scale, dir, &layout, omega * 30.0 / PI, load_n)?;
        let nt = self.n_theta;
        // p = P · 6μΩR²/c²
        Ok((0..nt)
            .map(|i| (360.0 * i as f64 / nt as f64, film.p[i] * scale / (r * r)))
            .collect())
    }

    /// As [`FiniteBearing::operating_point`], and also the coefficients by small-step
    /// differences of the full free-boundary solution: returns the point and the largest
    /// difference between the two methods, relative to the largest coefficient of each matrix.
    pub fn operating_point_checked(
        &self,
        load_n: f64,
        omega: f64,
        frame: &LoadFrame,
    ) -> Result<(OperatingPoint, f64), BearingError> {
        self.solve_point(load_n, omega, frame, true)
    }

    fn solve_point(
        &self,
        load_n: f64,
        omega: f64,
        frame: &LoadFrame,
        check: bool,
    ) -> Result<(OperatingPoint, f64), BearingError> {
        self.validate()?;
        crate::check_operating(load_n, omega)?;
        let (r, c, mu) = (self.radius_m, self.clearance_m, self.viscosity_pa_s);
        // F = (6μΩR⁴/c²) F̄
        let scale = 6.0 * mu * omega * r.powi(4) / (c * c);
        let wd = load_n / scale;
        let dir = frame.load_direction;
        let load_angle = dir[1].atan2(dir[0]);
        let layout = self.layout_at(load_angle, omega);
        let speed_rpm = crate::clean_rpm(omega * 30.0 / PI);
        let (pos, film, kd, cd) = self.equilibrium(wd, dir, &layout, speed_rpm, load_n)?;
        // the mass-conserving film has no frozen-boundary perturbation: its coefficients are
        // small-step differences of the full solution (quasi-static content in the cavitated
        // region)
        let (kd, cd) = if self.cavitation == Cavitation::Jfo {
            (
                self.stiffness_fd(pos, &layout, &film)?,
                self.damping_fd(pos, &layout, &film)?,
            )
        } else {
            (kd, cd)
        };
        // rotor-frame dimensional coefficients: K = scale/c · K̄, C = scale/(cΩ) · C̄
        let k = [
            [kd[0][0] * scale / c, kd[0][1] * scale / c],
            [kd[1][0] * scale / c, kd[1][1] * scale / c],
        ];
        let cc = [
            [
                cd[0][0] * scale / (c * omega),
                cd[0][1] * scale / (c * omega),
            ],
            [
                cd[1][0] * scale / (c * omega),
                cd[1][1] * scale / (c * omega),
            ],
        ];
        // dimensionless k c/W, c c ω/W in the load frame: rotate the rotor-frame matrices back
        let to_load =
            |m: &[[f64; 2]; 2], f: f64| crate::mat_to_load(m, frame).map(|row| row.map(|v| v * f));
        let e = pos[0].hypot(pos[1]);
        // attitude: angle between the load direction and the line of centres
        let phi = {
            let a = pos[1].atan2(pos[0]) - load_angle;
            ((a + PI).rem_euclid(2.0 * PI) - PI).abs()
        };
        // p = P · 6μΩR²/c²
        let pmax = film.p.iter().fold(0.0f64, |m, v| m.max(*v)) * scale / (r * r);
        let n_rev = omega / (2.0 * PI);
        let re = crate::film_reynolds(self.density_kg_m3, omega, r, c, mu);
        let point = OperatingPoint {
            speed_rpm,
            load_n: Some(load_n),
            eccentricity_ratio: Some(e),
            attitude_angle_deg: Some(phi.to_degrees()),
            sommerfeld: Some(mu * n_rev * self.length_m * 2.0 * r / load_n * (r / c).powi(2)),
            // circular bore: c(1 − ε); lobed: the thinnest film on the grid (nodes and faces)
            min_film_m: Some(if self.lobes.is_none() {
                c * (1.0 - e)
            } else {
                let g = self.grid(pos, &layout)?;
                c * g
                    .hn
                    .iter()
                    .chain(&g.hf)
                    .fold(f64::INFINITY, |m, v| m.min(*v))
            }),
            max_pressure_pa: Some(pmax),
            // Q = c Ω R² / 2 · (dimensionless flow), T = μ Ω R⁴ / c · (dimensionless torque)
            flow_m3_s: Some(c * omega * r * r / 2.0 * film.end_flow),
            friction_torque_n_m: Some(mu * omega * r.powi(4) / c * film.friction),
            friction_power_w: Some(mu * omega * omega * r.powi(4) / c * film.friction),
            reynolds_number: Some(re.0),
            reynolds_limit: Some(re.1),
            journal_position_m: Some([pos[0] * c, pos[1] * c]),
            k,
            c: cc,
            k_dimensionless: Some(to_load(&k, c / load_n)),
            c_dimensionless: Some(to_load(&cc, c * omega / load_n)),
            dimensionless_frame: Some(FRAME_NOTE.to_string()),
            ..OperatingPoint::at_speed(omega)
        };
        let diff = if check {
            let kf = self.stiffness_fd(pos, &layout, &film)?;
            let cf = self.damping_fd(pos, &layout, &film)?;
            let kn = kd.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
            let cn = cd.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
            let mut d: f64 = 0.0;
            for i in 0..2 {
                for j in 0..2 {
                    d = d.max((kd[i][j] - kf[i][j]).abs() / kn);
                    d = d.max((cd[i][j] - cf[i][j]).abs() / cn);
                }
            }
            d
        } else {
            0.0
        };
        Ok((point, diff))
    }
}

/// Film thickness on the grid and the stencil weights.
struct Grid {
    nt: usize,
    nz: usize,
    dth: f64,
    ax: f64,
    az: f64,
    hf: Vec<f64>,
    hn: Vec<f64>,
    /// H³·12/k_θ at the faces (H³ when laminar)
    h3f: Vec<f64>,
    /// H³·12/k_z at the nodes
    h3n: Vec<f64>,
    /// d(H³·12/k_θ)/dH at the faces
    dh3f: Vec<f64>,
    /// d(H³·12/k_z)/dH at the nodes
    dh3n: Vec<f64>,
    /// Couette shear factor at the nodes (1 when laminar)
    couette: Vec<f64>,
}

impl Grid {
    /// Stencil of node `k` (θ index i, ζ index j): (neighbour node, weight) pairs and the
    /// diagonal, for `diag·P_k − Σ w P_nb = −source` (the mid-plane ghost mirrors the node
    /// above; the end row nz is P = 0 and is not a neighbour).
    fn stencil(&self, k: usize) -> (f64, [(usize, f64); 4], usize) {
        let (nt, nz) = (self.nt, self.nz);
        let (i, j) = (k % nt, k / nt);
        let (im, ip) = ((i + nt - 1) % nt, (i + 1) % nt);
        let (w, e) = (self.h3f[im] * self.ax, self.h3f[i] * self.ax);
        let zc = self.h3n[i] * self.az;
        let mut nb = [(usize::MAX, 0.0); 4];
        let mut m = 0;
        nb[m] = (j * nt + im, w);
        m += 1;
        nb[m] = (j * nt + ip, e);
        m += 1;
        if j + 1 < nz {
            nb[m] = ((j + 1) * nt + i, if j == 0 { 2.0 * zc } else { zc });
            m += 1;
        }
        if j > 0 {
            nb[m] = ((j - 1) * nt + i, zc);
            m += 1;
        }
        (w + e + 2.0 * zc, nb, m)
    }

    /// Side flow through both ends and the friction torque, dimensionless: `−H³ ∂P/∂ζ` at the
    /// end (second-order one-sided difference) summed round the circumference (both ends),
    /// and `∫∫ (1/H + 3H ∂P/∂θ)` over the film (Couette shear everywhere, Poiseuille where
    /// pressurised; grooves and the space between pads, `mask`, carry no film shear).
    fn flow_and_friction(&self, p: &[f64], zeta_half: f64, mask: &[bool]) -> (f64, f64) {
        let (nt, nz) = (self.nt, self.nz);
        let dz = zeta_half / nz as f64;
        let mut flow = 0.0;
        for i in 0..nt {
            // −∂P/∂ζ at the end, second order one-sided (P = 0 at the end)
            let a = p[(nz - 1) * nt + i];
            let b = if nz >= 2 { p[(nz - 2) * nt + i] } else { 0.0 };
            let grad = if nz >= 2 {
                (4.0 * a - b) / (2.0 * dz)
            } else {
                a / dz
            };
            flow += self.h3n[i] * grad * self.dth;
        }
        let mut fr = 0.0;
        for j in 0..=nz {
            let wz = if j == 0 || j == nz { 0.5 } else { 1.0 } * dz * 2.0;
            for i in (0..nt).filter(|&i| !mask[i]) {
                let (im, ip) = ((i + nt - 1) % nt, (i + 1) % nt);
                let dp = (p[j * nt + ip] - p[j * nt + im]) / (2.0 * self.dth);
                fr += (self.couette[i] / self.hn[i] + 3.0 * self.hn[i] * dp) * wz * self.dth;
            }
        }
        (2.0 * flow, fr)
    }

    /// The friction torque with the Couette shear of each node scaled by its film content
    /// (a partly filled cavitated region shears only its liquid).
    fn friction_with_fill(&self, p: &[f64], zeta_half: f64, mask: &[bool], fill: &[f64]) -> f64 {
        let (nt, nz) = (self.nt, self.nz);
        let dz = zeta_half / nz as f64;
        let mut fr = 0.0;
        for j in 0..=nz {
            let wz = if j == 0 || j == nz { 0.5 } else { 1.0 } * dz * 2.0;
            for i in (0..nt).filter(|&i| !mask[i]) {
                let (im, ip) = ((i + nt - 1) % nt, (i + 1) % nt);
                let dp = (p[j * nt + ip] - p[j * nt + im]) / (2.0 * self.dth);
                let f = if j < nz { fill[j * nt + i] } else { 1.0 };
                fr += (f * self.couette[i] / self.hn[i] + 3.0 * self.hn[i] * dp) * wz * self.dth;
            }
        }
        fr
    }

    /// `(A P)_k − b_k` of a node: the complementarity residual (≥ 0 where cavitated).
    fn residual(&self, p: &[f64], k: usize, source: f64) -> f64 {
        let (d, nb, m) = self.stencil(k);
        let mut r = d * p[k] + source;
        for &(n, w) in &nb[..m] {
            r -= w * p[n];
        }
        r
    }
}

/// Sparse LU factors of the `n × n` matrix given as `(row, column, value)` entries
/// (repeated entries add up).
fn factorise(
    n: usize,
    entries: &[(usize, usize, f64)],
) -> Result<rotorlab_core::sparse::LuSolver<f64>, BearingError> {
    let pattern = rotorlab_core::sparse::Pattern::new(n, entries.iter().map(|&(r, c, _)| (r, c)));
    let mut values = vec![0.0; pattern.nnz()];
    for &(r, c, v) in entries {
        values[pattern
            .slot(r, c)
            .expect("entry in the pattern built from it")] += v;
    }
    let mut lu = rotorlab_core::sparse::LuSolver::<f64>::new(pattern)
        .map_err(|e| BearingError::invalid("film", e.to_string()))?;
    lu.factor(&values)
        .map_err(|e| BearingError::invalid("film", e.to_string()))?;
    Ok(lu)
}

/// The discrete Reynolds operator on a set of unknown nodes, factorised.
struct Operator {
    unknowns: Vec<usize>,
    lu: std::sync::Mutex<rotorlab_core::sparse::LuSolver<f64>>,
}

impl Operator {
    fn new(g: &Grid, active: &[bool]) -> Result<Self, BearingError> {
        let unknowns: Vec<usize> = (0..active.len()).filter(|&n| active[n]).collect();
        if unknowns.is_empty() {
            return Err(BearingError::invalid(
                "film",
                "no pressurised node: the film carries no load",
            ));
        }
        let mut number = vec![usize::MAX; active.len()];
        for (u, &n) in unknowns.iter().enumerate() {
            number[n] = u;
        }
        let mut entries: Vec<(usize, usize, f64)> = Vec::with_capacity(5 * unknowns.len());
        for (u, &k) in unknowns.iter().enumerate() {
            let (d, nb, m) = g.stencil(k);
            entries.push((u, u, d));
            for &(n, w) in &nb[..m] {
                if active[n] {
                    entries.push((u, number[n], -w));
                }
            }
        }
        let lu = factorise(unknowns.len(), &entries)?;
        Ok(Operator {
            unknowns,
            lu: std::sync::Mutex::new(lu),
        })
    }

    fn solve(&self, rhs: &mut [f64]) {
        self.lu
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
            .solve(rhs);
    }
}

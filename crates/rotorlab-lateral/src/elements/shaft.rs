//! Shaft beam elements: Euler–Bernoulli and Timoshenko, with consistent, distributed or
//! lumped mass, rotary inertia and gyroscopic matrices, uniform or linearly tapered, with one or
//! more concentric layers.
//!
//! # Formulation (docs/elements.md)
//! Each bending plane is a two-node beam with planar DOFs `(w₁, θ₁, w₂, θ₂)`, θ = dw/dz in the
//! Euler–Bernoulli limit. Displacement and cross-section rotation are interpolated independently
//! with the Timoshenko shape functions of Friedman & Kosmatka (1993), which are the exact static
//! solutions of a uniform Timoshenko beam:
//!
//! ```text
//! N_w = 1/(1+φ) [1−3ξ²+2ξ³+φ(1−ξ),  L(ξ−2ξ²+ξ³+φ(ξ−ξ²)/2),  3ξ²−2ξ³+φξ,  L(−ξ²+ξ³+φ(ξ²−ξ)/2)]
//! N_ψ = 1/(1+φ) [6(ξ²−ξ)/L,  1−4ξ+3ξ²+φ(1−ξ),  6(ξ−ξ²)/L,  −2ξ+3ξ²+φξ]
//! ```
//!
//! with ξ = z/L and the shear parameter φ = 12EI/(κGAL²) (φ = 0: Euler–Bernoulli). Then
//!
//! ```text
//! K  = ∫ EI N_ψ'ᵀN_ψ' + κGA (N_w' − N_ψ)ᵀ(N_w' − N_ψ) dz      bending + shear stiffness
//! Mt = ∫ ρA N_wᵀN_w dz                                          translational inertia
//! Mr = ∫ ρI N_ψᵀN_ψ dz                                          rotary (diametral) inertia
//! Np = ∫ ρI_p N_ψᵀN_ψ dz  (I_p = 2I for circular sections)      polar inertia → gyroscopics
//! ```
//!
//! integrated by 6-point Gauss–Legendre quadrature, exact for uniform and linearly tapered
//! sections (the integrands are polynomials of degree ≤ 10 in ξ). For a uniform section the
//! results equal the closed-form matrices of Friswell et al. (2010) §5.4 and Nelson (1980). For
//! a tapered element φ and κ use the mid-length section.
//!
//! Mass formulations (stiffness is the same in all three):
//! - **consistent**: the shape-function matrices above;
//! - **lumped**: diagonal; each station receives `∫ρA(1−ξ)dz` resp. `∫ρAξ dz` of translational
//!   mass, and likewise of the rotary and polar inertia;
//! - **distributed**: the average ½(lumped + consistent). It is multidiagonal, coupling the
//!   inertia of adjacent stations (Adams' "first-order account of inertia coupling between
//!   adjacent masses"), and the opposite leading errors of the lumped (from below) and consistent
//!   (from above) matrices cancel, so it needs the fewest elements for a given accuracy. This
//!   "averaged" mass matrix is described by Cook, Malkus, Plesha & Witt, *Concepts and
//!   Applications of Finite Element Analysis* (4th ed., 2002), §11.3. See docs/elements.md for
//!   the measured convergence of the three.
//!
//! Planar matrices are expanded to the 4 lateral DOFs per node `[x, y, α, β]`
//! (docs/conventions.md): the x–z plane uses `(x, β)` with β = dx/dz, the y–z plane `(y, −α)`
//! with α = −dy/dz. The gyroscopic matrix couples the planes: `G[y-plane, x-plane] = −S Np` and
//! `G[x-plane, y-plane] = Np S`, S the sign map, which gives for a disk `G[α,β] = +I_p`,
//! `G[β,α] = −I_p`.

use crate::material::Material;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Beam theory of a shaft element.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum Beam {
    /// shear deformation included (φ from the shear coefficient)
    #[default]
    Timoshenko,
    /// no shear deformation (φ = 0)
    EulerBernoulli,
}

/// Mass-matrix formulation of a shaft element.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum MassModel {
    /// same shape functions as the stiffness (Nelson/Friswell)
    #[default]
    Consistent,
    /// linear interpolation between stations (tri-diagonal, Adams' "distributed mass")
    Distributed,
    /// diagonal
    Lumped,
}

/// Timoshenko shear coefficient κ.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
pub enum ShearCoefficient {
    /// Cowper (1966) for a hollow circular section:
    /// κ = 6(1+ν)(1+m²)² / ((7+6ν)(1+m²)² + (20+12ν)m²), m = d_i/d_o
    #[default]
    Cowper,
    /// Hutchinson (2001) for a hollow circular section
    Hutchinson,
    /// a fixed value
    Value(f64),
}

/// Element formulation switches.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Formulation {
    /// beam theory
    pub beam: Beam,
    /// mass formulation
    pub mass: MassModel,
    /// shear coefficient (Timoshenko only)
    pub shear: ShearCoefficient,
    /// include rotary (diametral) inertia of the cross-sections
    pub rotary_inertia: bool,
    /// include gyroscopic (polar inertia) terms
    pub gyroscopic: bool,
}

impl Default for Formulation {
    fn default() -> Self {
        Formulation {
            beam: Beam::Timoshenko,
            mass: MassModel::Consistent,
            shear: ShearCoefficient::Cowper,
            rotary_inertia: true,
            gyroscopic: true,
        }
    }
}

/// One concentric layer of a shaft element (SI units).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Layer {
    /// outer diameter at the left and right ends, m
    pub od: (f64, f64),
    /// inner diameter at the left and right ends, m
    pub id: (f64, f64),
    /// material
    pub material: Material,
    /// whether the layer adds stiffness (false: mass and inertia only, e.g. a shrunk-on sleeve
    /// or impeller hub that does not carry bending)
    pub stiffness: bool,
}

/// A shaft element between shaft nodes `left` and `left + 1`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ShaftElement {
    /// left node index (the right node is `left + 1`)
    pub left: usize,
    /// length, m
    pub length: f64,
    /// layers; the first is the main (structural) section
    pub layers: Vec<Layer>,
    /// formulation switches
    pub formulation: Formulation,
    /// element proportional damping C = α M + β K (s⁻¹, s), as in ROSS
    pub rayleigh: (f64, f64),
}

/// Planar 4×4 matrices over `(w₁, θ₁, w₂, θ₂)`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Planar {
    /// stiffness
    pub k: [[f64; 4]; 4],
    /// translational + rotary mass (the mass matrix of one plane)
    pub m: [[f64; 4]; 4],
    /// polar-inertia matrix (gyroscopic coupling per unit speed)
    pub np: [[f64; 4]; 4],
}

impl Planar {
    fn add(&mut self, o: &Planar) {
        for i in 0..4 {
            for j in 0..4 {
                self.k[i][j] += o.k[i][j];
                self.m[i][j] += o.m[i][j];
                self.np[i][j] += o.np[i][j];
            }
        }
    }
}

/// Gauss–Legendre nodes and weights on [0, 1] (6 points, exact to degree 11).
const GAUSS6: [(f64, f64); 6] = [
    (0.033_765_242_898_423_98, 0.085_662_246_189_585_17),
    (0.169_395_306_766_867_74, 0.180_380_786_524_069_3),
    (0.380_690_406_958_401_5, 0.233_956_967_286_345_5),
    (0.619_309_593_041_598_5, 0.233_956_967_286_345_5),
    (0.830_604_693_233_132_3, 0.180_380_786_524_069_3),
    (0.966_234_757_101_576, 0.085_662_246_189_585_17),
];

/// Section properties of a (hollow) circle: area, second moment of area.
fn section(od: f64, id: f64) -> (f64, f64) {
    let a = PI * (od * od - id * id) / 4.0;
    let i = PI * (od.powi(4) - id.powi(4)) / 64.0;
    (a, i)
}

/// Shear coefficient of a hollow circular section.
pub fn shear_coefficient(kind: ShearCoefficient, nu: f64, od: f64, id: f64) -> f64 {
    let m = if od > 0.0 { id / od } else { 0.0 };
    let m2 = m * m;
    match kind {
        ShearCoefficient::Value(k) => k,
        ShearCoefficient::Cowper => {
            6.0 * (1.0 + nu) * (1.0 + m2).powi(2)
                / ((7.0 + 6.0 * nu) * (1.0 + m2).powi(2) + (20.0 + 12.0 * nu) * m2)
        }
        ShearCoefficient::Hutchinson => {
            // Hutchinson (2001), "Shear coefficients for Timoshenko beam theory", J. Appl.
            // Mech. 68(1) 87–92, hollow circle with radius ratio m:
            // κ = 6(1+m²)²(1+ν)² / [7+34m²+7m⁴ + ν(12+48m²+12m⁴) + ν²(4+16m²+4m⁴)]
            let m4 = m2 * m2;
            6.0 * (1.0 + m2).powi(2) * (1.0 + nu).powi(2)
                / ((7.0 + 34.0 * m2 + 7.0 * m4)
                    + nu * (12.0 + 48.0 * m2 + 12.0 * m4)
                    + nu * nu * (4.0 + 16.0 * m2 + 4.0 * m4))
        }
    }
}

/// The shear coefficient ROSS 3.1 computes for `shear_method_calc = "hutchinson"`:
/// `6(1+m²)²(1+ν) / ((1+m²)²(7+12ν+4ν²) + 4m²(5+6ν+2ν²))`, with m the ratio of the mean inner
/// to the mean outer diameter. It has one factor (1+ν) less than Hutchinson (2001) (0.712
/// instead of 0.925 for a solid steel shaft); the ROSS importer uses it so that imported
/// models reproduce ROSS's results.
pub fn ross_hutchinson(nu: f64, od: f64, id: f64) -> f64 {
    let m = if od > 0.0 { id / od } else { 0.0 };
    let m2 = m * m;
    6.0 * (1.0 + nu) * (1.0 + m2).powi(2)
        / ((1.0 + m2).powi(2) * (7.0 + 12.0 * nu + 4.0 * nu * nu)
            + 4.0 * m2 * (5.0 + 6.0 * nu + 2.0 * nu * nu))
}

/// Timoshenko shape functions and derivatives at ξ: (N_w, N_w', N_ψ, N_ψ') with d/dz.
fn shape(xi: f64, l: f64, phi: f64) -> ([f64; 4], [f64; 4], [f64; 4], [f64; 4]) {
    let f = 1.0 / (1.0 + phi);
    let (x, x2, x3) = (xi, xi * xi, xi * xi * xi);
    let nw = [
        f * (1.0 - 3.0 * x2 + 2.0 * x3 + phi * (1.0 - x)),
        f * l * (x - 2.0 * x2 + x3 + phi * (x - x2) / 2.0),
        f * (3.0 * x2 - 2.0 * x3 + phi * x),
        f * l * (-x2 + x3 + phi * (x2 - x) / 2.0),
    ];
    let dnw = [
        f * (-6.0 * x + 6.0 * x2 - phi) / l,
        f * (1.0 - 4.0 * x + 3.0 * x2 + phi * (1.0 - 2.0 * x) / 2.0),
        f * (6.0 * x - 6.0 * x2 + phi) / l,
        f * (-2.0 * x + 3.0 * x2 + phi * (2.0 * x - 1.0) / 2.0),
    ];
    let npsi = [
        f * 6.0 * (x2 - x) / l,
        f * (1.0 - 4.0 * x + 3.0 * x2 + phi * (1.0 - x)),
        f * 6.0 * (x - x2) / l,
        f * (-2.0 * x + 3.0 * x2 + phi * x),
    ];
    let dnpsi = [
        f * 6.0 * (2.0 * x - 1.0) / (l * l),
        f * (-4.0 + 6.0 * x - phi) / l,
        f * 6.0 * (1.0 - 2.0 * x) / (l * l),
        f * (-2.0 + 6.0 * x + phi) / l,
    ];
    (nw, dnw, npsi, dnpsi)
}

/// Shear parameter φ = 12EI/(κGAL²) of a layer over an element of length `l`, with A, I and κ
/// of the mid-length section (as ROSS does for tapered elements).
pub fn shear_parameter(layer: &Layer, l: f64, f: &Formulation) -> f64 {
    if f.beam == Beam::EulerBernoulli {
        return 0.0;
    }
    let od = 0.5 * (layer.od.0 + layer.od.1);
    let id = 0.5 * (layer.id.0 + layer.id.1);
    let (am, im) = section(od, id);
    let kappa = shear_coefficient(f.shear, layer.material.poisson(), od, id);
    12.0 * layer.material.e * im / (kappa * layer.material.g * am * l * l)
}

/// Planar matrices of one layer.
pub fn layer_planar(layer: &Layer, l: f64, f: &Formulation) -> Planar {
    layer_planar_phi(layer, l, f, shear_parameter(layer, l, f))
}

/// Planar matrices of one layer with a given shear parameter φ (the interpolation of the
/// element's deformation).
fn layer_planar_phi(layer: &Layer, l: f64, f: &Formulation, phi: f64) -> Planar {
    let mat = &layer.material;
    let kappa = if phi > 0.0 {
        let od = 0.5 * (layer.od.0 + layer.od.1);
        let id = 0.5 * (layer.id.0 + layer.id.1);
        shear_coefficient(f.shear, mat.poisson(), od, id)
    } else {
        0.0
    };
    let mut p = Planar::default();
    for (x, w) in GAUSS6 {
        let od = layer.od.0 + (layer.od.1 - layer.od.0) * x;
        let id = layer.id.0 + (layer.id.1 - layer.id.0) * x;
        let (a, i) = section(od, id);
        let (nw, dnw, npsi, dnpsi) = shape(x, l, phi);
        let wl = w * l;
        for r in 0..4 {
            for c in 0..4 {
                if layer.stiffness {
                    let mut kv = mat.e * i * dnpsi[r] * dnpsi[c];
                    if phi > 0.0 {
                        kv += kappa * mat.g * a * (dnw[r] - npsi[r]) * (dnw[c] - npsi[c]);
                    }
                    p.k[r][c] += wl * kv;
                }
            }
        }
        let (ra, ri) = (mat.density * a, mat.density * i);
        let rot = if f.rotary_inertia { ri } else { 0.0 };
        let pol = if f.gyroscopic { 2.0 * ri } else { 0.0 };
        // consistent (shape-function) and lumped (diagonal) contributions; the distributed
        // mass is their average
        let (wc, wlump) = match f.mass {
            MassModel::Consistent => (1.0, 0.0),
            MassModel::Lumped => (0.0, 1.0),
            MassModel::Distributed => (0.5, 0.5),
        };
        if wc > 0.0 {
            for r in 0..4 {
                for c in 0..4 {
                    p.m[r][c] += wc * wl * (ra * nw[r] * nw[c] + rot * npsi[r] * npsi[c]);
                    p.np[r][c] += wc * wl * pol * npsi[r] * npsi[c];
                }
            }
        }
        if wlump > 0.0 {
            let lin = [1.0 - x, x];
            for (a_, ia) in [0usize, 2].iter().enumerate() {
                p.m[*ia][*ia] += wlump * wl * ra * lin[a_];
                p.m[ia + 1][ia + 1] += wlump * wl * rot * lin[a_];
                p.np[ia + 1][ia + 1] += wlump * wl * pol * lin[a_];
            }
        }
    }
    p
}

impl ShaftElement {
    /// Planar matrices of the element (sum over layers).
    ///
    /// Each structural layer uses its own shear parameter (as ROSS does for parallel elements);
    /// a mass-only layer moves with the structure, so its mass matrices use the shear parameter
    /// of the first structural layer.
    pub fn planar(&self) -> Planar {
        let f = &self.formulation;
        let structural_phi = self
            .layers
            .iter()
            .find(|l| l.stiffness)
            .map(|l| shear_parameter(l, self.length, f))
            .unwrap_or(0.0);
        let mut p = Planar::default();
        for layer in &self.layers {
            let phi = if layer.stiffness {
                shear_parameter(layer, self.length, f)
            } else {
                structural_phi
            };
            p.add(&layer_planar_phi(layer, self.length, f, phi));
        }
        p
    }

    /// Mass of the element (all layers), kg.
    pub fn mass(&self) -> f64 {
        self.mass_integral(|_| 1.0)
    }

    /// First moment of the element's mass about its left node, kg·m: ∫ ρ A(s) s ds over the
    /// length (Gauss, exact for the linear taper of the diameters, whose area is quadratic).
    /// Its centroid is `mass_moment() / mass()` from the left node (mid-length when uniform).
    pub fn mass_moment(&self) -> f64 {
        self.mass_integral(|s| s)
    }

    /// ∫ ρ A(s) g(s) ds over the element (all layers), s from the left node, m (6-point Gauss).
    fn mass_integral(&self, g: impl Fn(f64) -> f64) -> f64 {
        self.layers
            .iter()
            .map(|ly| {
                let mut m = 0.0;
                for (x, w) in GAUSS6 {
                    let (a, _) = section(
                        ly.od.0 + (ly.od.1 - ly.od.0) * x,
                        ly.id.0 + (ly.id.1 - ly.id.0) * x,
                    );
                    m += w * a * ly.material.density * self.length * g(x * self.length);
                }
                m
            })
            .sum()
    }
}

/// Position in the 8-DOF element vector `[x1, y1, α1, β1, x2, y2, α2, β2]` and sign of each
/// planar DOF `(w₁, θ₁, w₂, θ₂)`, for the x–z plane (θ = β) and the y–z plane (θ = −α).
pub const X_PLANE: [(usize, f64); 4] = [(0, 1.0), (3, 1.0), (4, 1.0), (7, 1.0)];
/// See [`X_PLANE`].
pub const Y_PLANE: [(usize, f64); 4] = [(1, 1.0), (2, -1.0), (5, 1.0), (6, -1.0)];

/// 8×8 row-major element matrices (K, M, G) over `[x1, y1, α1, β1, x2, y2, α2, β2]`.
pub fn expand(p: &Planar) -> ([f64; 64], [f64; 64], [f64; 64]) {
    let mut k = [0.0; 64];
    let mut m = [0.0; 64];
    let mut g = [0.0; 64];
    for plane in [X_PLANE, Y_PLANE] {
        for (i, (ri, si)) in plane.iter().enumerate() {
            for (j, (cj, sj)) in plane.iter().enumerate() {
                k[ri * 8 + cj] += si * sj * p.k[i][j];
                m[ri * 8 + cj] += si * sj * p.m[i][j];
            }
        }
    }
    for (i, (ry, sy)) in Y_PLANE.iter().enumerate() {
        for (j, (cx, sx)) in X_PLANE.iter().enumerate() {
            // G[y-plane row, x-plane col] = −sy Np sx ; G[x-plane row, y-plane col] = +sx Np sy
            g[ry * 8 + cx] += -sy * sx * p.np[i][j];
            g[cx * 8 + ry] += sx * sy * p.np[j][i];
        }
    }
    (k, m, g)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::material::builtin;

    fn layer(od: f64, id: f64) -> Layer {
        Layer {
            od: (od, od),
            id: (id, id),
            material: builtin("steel").unwrap(),
            stiffness: true,
        }
    }

    /// Euler–Bernoulli stiffness equals EI/L³ [12 6L −12 6L; 6L 4L² −6L 2L²; …].
    #[test]
    fn euler_bernoulli_closed_form() {
        let f = Formulation {
            beam: Beam::EulerBernoulli,
            ..Default::default()
        };
        let ly = layer(0.05, 0.01);
        let l = 0.3;
        let p = layer_planar(&ly, l, &f);
        let (a, i) = section(0.05, 0.01);
        let ei = ly.material.e * i;
        let want = [
            [12.0, 6.0 * l, -12.0, 6.0 * l],
            [6.0 * l, 4.0 * l * l, -6.0 * l, 2.0 * l * l],
            [-12.0, -6.0 * l, 12.0, -6.0 * l],
            [6.0 * l, 2.0 * l * l, -6.0 * l, 4.0 * l * l],
        ];
        for r in 0..4 {
            for c in 0..4 {
                let w = ei / l.powi(3) * want[r][c];
                assert!((p.k[r][c] - w).abs() < 1e-10 * ei / l, "K[{r}][{c}]");
            }
        }
        // consistent translational mass ρAL/420 [156 22L 54 −13L; …]
        let ra = ly.material.density * a * l / 420.0;
        let mt = [
            [156.0, 22.0 * l, 54.0, -13.0 * l],
            [22.0 * l, 4.0 * l * l, 13.0 * l, -3.0 * l * l],
            [54.0, 13.0 * l, 156.0, -22.0 * l],
            [-13.0 * l, -3.0 * l * l, -22.0 * l, 4.0 * l * l],
        ];
        // rotary inertia ρI/(30L) [36 3L −36 3L; 3L 4L² −3L −L²; …]
        let ri = ly.material.density * i / (30.0 * l);
        let mr = [
            [36.0, 3.0 * l, -36.0, 3.0 * l],
            [3.0 * l, 4.0 * l * l, -3.0 * l, -l * l],
            [-36.0, -3.0 * l, 36.0, -3.0 * l],
            [3.0 * l, -l * l, -3.0 * l, 4.0 * l * l],
        ];
        for r in 0..4 {
            for c in 0..4 {
                let w = ra * mt[r][c] + ri * mr[r][c];
                assert!((p.m[r][c] - w).abs() < 1e-12 * ra * 156.0, "M[{r}][{c}]");
                assert!((p.np[r][c] - 2.0 * ri * mr[r][c]).abs() < 1e-12 * ri * 36.0);
            }
        }
    }

    /// Timoshenko stiffness equals EI/((1+φ)L³) [12 6L −12 6L; 6L (4+φ)L² −6L (2−φ)L²; …].
    #[test]
    fn timoshenko_stiffness_closed_form() {
        let f = Formulation::default();
        let ly = layer(0.2, 0.05);
        let l = 0.1;
        let p = layer_planar(&ly, l, &f);
        let phi = shear_parameter(&ly, l, &f);
        assert!(phi > 0.5, "thick element should have large φ, got {phi}");
        let (_, i) = section(0.2, 0.05);
        let c = ly.material.e * i / ((1.0 + phi) * l.powi(3));
        let want = [
            [12.0, 6.0 * l, -12.0, 6.0 * l],
            [6.0 * l, (4.0 + phi) * l * l, -6.0 * l, (2.0 - phi) * l * l],
            [-12.0, -6.0 * l, 12.0, -6.0 * l],
            [6.0 * l, (2.0 - phi) * l * l, -6.0 * l, (4.0 + phi) * l * l],
        ];
        for r in 0..4 {
            for cc in 0..4 {
                assert!((p.k[r][cc] - c * want[r][cc]).abs() < 1e-9 * c * 12.0);
            }
        }
    }

    /// Tapered cantilever: the tip flexibility from the element stiffness equals the
    /// closed-form ∫ (L−z)²/(E I(z)) dz for a linearly tapered solid shaft (Euler–Bernoulli).
    #[test]
    fn tapered_tip_flexibility() {
        let f = Formulation {
            beam: Beam::EulerBernoulli,
            ..Default::default()
        };
        let (d0, d1, l) = (0.08, 0.04, 0.5);
        let ly = Layer {
            od: (d0, d1),
            id: (0.0, 0.0),
            material: builtin("steel").unwrap(),
            stiffness: true,
        };
        let p = layer_planar(&ly, l, &f);
        // clamp left node: keep DOFs (w2, θ2); flexibility = inverse of the 2x2 block
        let (a, b, c) = (p.k[2][2], p.k[2][3], p.k[3][3]);
        let det = a * c - b * b;
        let tip = c / det;
        // closed form with d(z) = d0 + (d1-d0) z/L: I = π d⁴/64, ∫0^L (L−z)²/(E I) dz
        let e = ly.material.e;
        let s = (d1 - d0) / l;
        // antiderivative by substitution u = d(z): (L−z) = (d1 − u)/s... evaluate numerically
        // with a 20000-panel Simpson rule as the independent reference
        let n = 20000;
        let h = l / n as f64;
        let g = |z: f64| {
            let d = d0 + s * z;
            (l - z).powi(2) / (e * PI * d.powi(4) / 64.0)
        };
        let mut sum = g(0.0) + g(l);
        for k in 1..n {
            let z = k as f64 * h;
            sum += if k % 2 == 1 { 4.0 * g(z) } else { 2.0 * g(z) };
        }
        let want = sum * h / 3.0;
        // one cubic element is not exact for a 2:1 taper (2.0 % stiff here)
        assert!((tip - want).abs() < 0.03 * want, "{tip} vs {want}");
        // and eight elements converge to 1e-4
        let mut kk = vec![vec![0.0; 18]; 18];
        for el in 0..8 {
            let z0 = el as f64 * l / 8.0;
            let ly = Layer {
                od: (d0 + s * z0, d0 + s * (z0 + l / 8.0)),
                ..ly.clone()
            };
            let pe = layer_planar(&ly, l / 8.0, &f);
            for r in 0..4 {
                for c in 0..4 {
                    kk[2 * el + r][2 * el + c] += pe.k[r][c];
                }
            }
        }
        // clamp node 0 (dofs 0,1): solve K_ff u = e_tip for tip load
        let nf = 16;
        let mut a = faer::Mat::<f64>::zeros(nf, nf);
        for r in 0..nf {
            for c in 0..nf {
                a[(r, c)] = kk[r + 2][c + 2];
            }
        }
        let mut rhs = faer::Mat::<f64>::zeros(nf, 1);
        rhs[(nf - 2, 0)] = 1.0;
        use faer::linalg::solvers::Solve;
        let u = a.partial_piv_lu().solve(rhs.as_ref());
        assert!((u[(nf - 2, 0)] - want).abs() < 1e-4 * want);
    }

    /// Shear coefficients of a solid circle: Cowper 6(1+ν)/(7+6ν), Hutchinson
    /// 6(1+ν)²/(7+12ν+4ν²); thin-walled tube limits (m → 1): Cowper 2(1+ν)/(4+3ν), Hutchinson
    /// (1+ν)/(2+ν).
    #[test]
    fn shear_coefficient_limits() {
        let nu: f64 = 0.3;
        let c = shear_coefficient(ShearCoefficient::Cowper, nu, 1.0, 0.0);
        assert!((c - 6.0 * (1.0 + nu) / (7.0 + 6.0 * nu)).abs() < 1e-15);
        let h = shear_coefficient(ShearCoefficient::Hutchinson, nu, 1.0, 0.0);
        assert!((h - 6.0 * (1.0 + nu).powi(2) / (7.0 + 12.0 * nu + 4.0 * nu * nu)).abs() < 1e-15);
        let c = shear_coefficient(ShearCoefficient::Cowper, nu, 1.0, 0.999_999);
        assert!((c - 2.0 * (1.0 + nu) / (4.0 + 3.0 * nu)).abs() < 1e-5);
        let h = shear_coefficient(ShearCoefficient::Hutchinson, nu, 1.0, 0.999_999);
        assert!((h - (1.0 + nu) / (2.0 + nu)).abs() < 1e-5);
        assert!((ross_hutchinson(nu, 1.0, 0.0) - 0.711_678_832_116_788).abs() < 1e-12);
    }

    /// Disk-like sign check: G[α,β] = +Np, G[β,α] = −Np on the rotational DOFs.
    #[test]
    fn gyroscopic_signs() {
        let mut p = Planar::default();
        p.np[1][1] = 2.0;
        let (_, _, g) = expand(&p);
        // α1 = index 2, β1 = index 3
        assert_eq!(g[2 * 8 + 3], 2.0);
        assert_eq!(g[3 * 8 + 2], -2.0);
        // skew-symmetry of a full element G
        let ly = layer(0.05, 0.0);
        let pe = layer_planar(&ly, 0.1, &Formulation::default());
        let (_, _, g) = expand(&pe);
        for r in 0..8 {
            for c in 0..8 {
                assert!((g[r * 8 + c] + g[c * 8 + r]).abs() < 1e-18);
            }
        }
    }
}

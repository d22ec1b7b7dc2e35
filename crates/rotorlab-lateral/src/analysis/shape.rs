//! Deflected shape along the rotor and the shaft's internal forces (shear force and bending
//! moment) from a displacement solution: harmonic (complex amplitudes) or static (real).
//!
//! Internal forces come from each element's own equilibrium: the end forces
//! `f_e = Z_e q_e − M_e a_e` with the element dynamic stiffness
//! `Z_e = K_e + ΩK_c,e − ω²M_e + iω(C_e + ΩG_e)` and, for static loads, the element's share of
//! a body acceleration `a` (gravity). In each bending plane with displacement `w` and slope
//! `θ = dw/dz`, the bending moment is `M = EI w''` and the shear force `V = dM/dz = EI w'''`
//! (docs/conventions.md): at an element's left end `V = F₁`, `M = −M₁`, at its right end
//! `V = −F₂`, `M = M₂`. Forces are exact for the element's own matrices; modal rotor damping
//! (a global matrix) is not included.

use super::whirl::{Orbit, Whirl};
use crate::assembly::circulatory;
use crate::elements::shaft::{X_PLANE, Y_PLANE, expand};
use crate::model::RotorModel;
use faer::c64;
use rotorlab_core::units::{rad_s_to_hz, rad_s_to_rpm};
use serde::Serialize;

/// Shear force and bending moment at the ends of each shaft element (two stations per
/// element, so a jump at a node — a disk, bearing or load — shows as two values at one z).
/// Complex 0-peak amplitudes for harmonic results (imaginary part 0 for static ones).
#[derive(Debug, Clone, Serialize, Default)]
pub struct ShaftForces {
    /// axial position of each station, m
    pub z_m: Vec<f64>,
    /// element (left node) of each station
    pub element: Vec<usize>,
    /// shear force in the x–z plane, N, `[re, im]`
    pub shear_x_n: Vec<[f64; 2]>,
    /// shear force in the y–z plane, N, `[re, im]`
    pub shear_y_n: Vec<[f64; 2]>,
    /// bending moment in the x–z plane (EI x''), N·m, `[re, im]`
    pub moment_x_n_m: Vec<[f64; 2]>,
    /// bending moment in the y–z plane (EI y''), N·m, `[re, im]`
    pub moment_y_n_m: Vec<[f64; 2]>,
    /// largest resultant bending moment over a cycle (semi-major axis of the moment
    /// ellipse), N·m (0-pk); for static results the resultant √(Mx² + My²)
    pub moment_n_m: Vec<f64>,
    /// largest resultant shear force over a cycle, N (0-pk)
    pub shear_n: Vec<f64>,
}

/// One node of a deflected shape.
#[derive(Debug, Clone, Serialize)]
pub struct ShapeNode {
    /// node
    pub node: usize,
    /// axial position, m
    pub z_m: f64,
    /// complex 0-peak x displacement, m
    pub x: [f64; 2],
    /// complex 0-peak y displacement, m
    pub y: [f64; 2],
    /// orbit semi-major axis, m (0-pk): the envelope of the shape
    pub major_m: f64,
    /// orbit semi-minor axis, m (0-pk)
    pub minor_m: f64,
    /// inclination of the major axis from +x towards +y, deg
    pub inclination_deg: f64,
    /// precession
    pub whirl: Option<Whirl>,
    /// instantaneous x displacement at t = 0 (reference mark at +x), m
    pub x_t0_m: f64,
    /// instantaneous y displacement at t = 0, m
    pub y_t0_m: f64,
}

/// Deflected shape of the shaft at one speed and its internal forces.
#[derive(Debug, Clone, Serialize)]
pub struct DeflectedShape {
    /// rotor speed, rad/s
    pub speed_rad_s: f64,
    /// rotor speed, rpm
    pub speed_rpm: f64,
    /// excitation frequency, Hz
    pub frequency_hz: f64,
    /// shaft nodes
    pub nodes: Vec<ShapeNode>,
    /// shear force and bending moment along the shaft
    pub forces: ShaftForces,
}

fn pair(z: c64) -> [f64; 2] {
    [z.re, z.im]
}

/// Internal forces of the shaft for the displacement solution `q` (all DOFs) of a motion at
/// frequency `omega` (rad/s) with the rotor at `speed` (rad/s); `accel` is a body acceleration
/// field (all DOFs, m/s²) whose inertia load the elements carry (gravity in a static analysis).
pub fn shaft_forces(
    model: &RotorModel,
    speed: f64,
    omega: f64,
    q: &[c64],
    accel: Option<&[c64]>,
) -> ShaftForces {
    let eta = model.damping.internal.unwrap_or(0.0);
    let (ra, rb) = model.damping.rayleigh.unwrap_or((0.0, 0.0));
    let n_el = model.nodes_z.len().saturating_sub(1);
    // end forces per element position (parallel layer elements share a position)
    let mut ends = vec![[c64::new(0.0, 0.0); 8]; n_el];
    for e in &model.elements {
        let p = e.planar();
        let (k, m, g) = expand(&p);
        let kc = if eta > 0.0 {
            circulatory(&p)
        } else {
            [0.0; 64]
        };
        let (a, b) = e.rayleigh;
        let d0 = 4 * e.left;
        for r in 0..8 {
            let mut f = c64::new(0.0, 0.0);
            for c in 0..8 {
                let i = r * 8 + c;
                let cc = (a + ra) * m[i] + (b + rb + eta) * k[i];
                let z = c64::new(
                    k[i] + speed * eta * kc[i] - omega * omega * m[i],
                    omega * (cc + speed * g[i]),
                );
                f += z * q[d0 + c];
                if let Some(acc) = accel {
                    f -= acc[d0 + c] * m[i];
                }
            }
            ends[e.left][r] += f;
        }
    }
    let mut out = ShaftForces::default();
    for (el, f) in ends.iter().enumerate() {
        let plane =
            |map: &[(usize, f64); 4]| -> [c64; 4] { [0, 1, 2, 3].map(|i| f[map[i].0] * map[i].1) };
        let (fx, fy) = (plane(&X_PLANE), plane(&Y_PLANE));
        for (end, z) in [(0, model.nodes_z[el]), (1, model.nodes_z[el + 1])] {
            let (vx, mx, vy, my) = if end == 0 {
                (fx[0], -fx[1], fy[0], -fy[1])
            } else {
                (-fx[2], fx[3], -fy[2], fy[3])
            };
            out.z_m.push(z);
            out.element.push(el);
            out.shear_x_n.push(pair(vx));
            out.shear_y_n.push(pair(vy));
            out.moment_x_n_m.push(pair(mx));
            out.moment_y_n_m.push(pair(my));
            out.moment_n_m.push(Orbit::new(mx, my).major);
            out.shear_n.push(Orbit::new(vx, vy).major);
        }
    }
    out
}

/// Deflected shape and internal forces at one speed from the full solution `q`.
pub fn deflected_shape(model: &RotorModel, speed: f64, omega: f64, q: &[c64]) -> DeflectedShape {
    let nodes = (0..model.n_shaft_nodes())
        .map(|n| {
            let d = model.dof(n);
            let (x, y) = (q[d], q[d + 1]);
            let o = Orbit::new(x, y);
            ShapeNode {
                node: n,
                z_m: model.nodes_z[n],
                x: pair(x),
                y: pair(y),
                major_m: o.major,
                minor_m: o.minor,
                inclination_deg: o.inclination.to_degrees(),
                whirl: o.whirl(),
                x_t0_m: x.re,
                y_t0_m: y.re,
            }
        })
        .collect();
    DeflectedShape {
        speed_rad_s: speed,
        speed_rpm: rad_s_to_rpm(speed),
        frequency_hz: rad_s_to_hz(omega),
        nodes,
        forces: shaft_forces(model, speed, omega, q, None),
    }
}

//! Model-based balancing: influence coefficients predicted by the FE rotor model, planar mode
//! shapes, and the modal weight sets of N and N+2 modal balancing.
//!
//! - **Influence coefficients**: for each plane, the unbalance response of the model
//!   (`rotorlab_lateral::analysis::response::unbalance_response`) to a unit unbalance at the
//!   plane's node, angle 0 (with rotation), read at each sensor's node and direction
//!   `d = x cos θ + y sin θ` (velocity `iΩ d`, acceleration `−Ω² d`). Linear in the complex
//!   unbalance also with anisotropic supports, since the unbalance force is `u Ω² (1, −i)`.
//! - **Planar modes**: the undamped modes of `K_s u = ω² M u` at a speed (`K_s` the symmetric
//!   part of K; damping and gyroscopics left out), each reduced to one real shaft-line shape
//!   along its principal direction; the horizontal and vertical versions of one bending mode
//!   (shapes with MAC ≥ 0.9) count once.
//! - **Modal weight sets**: for N modes and P planes, the set `s_k` (one real number per
//!   plane) has unit modal unbalance in mode k and none in the other N − 1 modes
//!   (`Σ_j φ_m(z_j) s_kj = δ_mk`); the N+2 method also asks `Σ_j s_kj = 0` and
//!   `Σ_j z_j s_kj = 0` (no resultant force or moment: the rigid-body balance is kept;
//!   Kellenberger). The correction is `w = Σ_k c_k s_k` with the complex modal amounts `c_k`
//!   found from the readings at each mode's balancing speed.

use crate::error::{BalanceError, Result};
use crate::vector::VibQuantity;
use faer::{Mat, c64};
use rotorlab_core::Warning;
use rotorlab_core::eigen::symmetric::undamped_modes;
use rotorlab_lateral::RotorModel;
use rotorlab_lateral::analysis::response::{
    Amplitude, Unbalance, UnbalanceOptions, unbalance_response,
};
use rotorlab_lateral::assembly::Assembly;
use serde::Serialize;

/// Where and what a sensor reads in the model.
#[derive(Debug, Clone, Copy)]
pub struct ModelSensor {
    /// node
    pub node: usize,
    /// direction, rad from +x towards +y
    pub angle: f64,
    /// measured quantity
    pub quantity: VibQuantity,
}

/// Complex readings (SI 0-pk) at the sensors, rows `sensor × speeds + speed`, of the model
/// under the mass unbalances `unbalances` (node, complex m·e in kg·m with angle with rotation).
pub fn sensor_response(
    model: &RotorModel,
    sensors: &[ModelSensor],
    speeds: &[f64],
    unbalances: &[(usize, c64)],
) -> Result<(Vec<c64>, Vec<Warning>)> {
    for (k, s) in sensors.iter().enumerate() {
        if s.node >= model.n_nodes() {
            return Err(BalanceError::invalid(
                format!("sensors[{k}].node"),
                format!(
                    "node {} does not exist; the model has nodes 0 to {}",
                    s.node,
                    model.n_nodes() - 1
                ),
            ));
        }
    }
    for &(n, _) in unbalances {
        if n >= model.n_shaft_nodes() {
            return Err(BalanceError::invalid(
                "planes[].node",
                format!(
                    "node {n} is not a shaft node; the shaft has nodes 0 to {}",
                    model.n_shaft_nodes() - 1
                ),
            ));
        }
    }
    // the response needs increasing speeds
    let mut order: Vec<usize> = (0..speeds.len()).collect();
    order.sort_by(|a, b| speeds[*a].total_cmp(&speeds[*b]));
    let sorted: Vec<f64> = order.iter().map(|&k| speeds[k]).collect();
    let mut nodes: Vec<usize> = sensors.iter().map(|s| s.node).collect();
    nodes.sort_unstable();
    nodes.dedup();
    let opts = UnbalanceOptions {
        unbalances: unbalances
            .iter()
            .map(|&(node, u)| Unbalance {
                node,
                magnitude: u.norm(),
                angle: if u.norm() > 0.0 { u.arg() } else { 0.0 },
            })
            .collect(),
        moments: vec![],
        probes: vec![],
        nodes: Some(nodes.clone()),
        amplitude: Amplitude::ZeroPeak,
        parallel: true,
        // influence coefficients: one response per plane, no stability verdict wanted
        skip_stability_check: true,
    };
    let r = unbalance_response(model, &sorted, &opts)?;
    let ns = speeds.len();
    let mut out = vec![c64::new(0.0, 0.0); sensors.len() * ns];
    for (si, s) in sensors.iter().enumerate() {
        let nr = r
            .nodes
            .iter()
            .find(|n| n.node == s.node)
            .expect("sensor nodes are reported");
        for (q, &k) in order.iter().enumerate() {
            let x = c64::new(nr.x[q][0], nr.x[q][1]);
            let y = c64::new(nr.y[q][0], nr.y[q][1]);
            let d = x * s.angle.cos() + y * s.angle.sin();
            let w = speeds[k];
            out[si * ns + k] = match s.quantity {
                VibQuantity::Displacement => d,
                VibQuantity::Velocity => d * c64::new(0.0, w),
                VibQuantity::Acceleration => d * (-w * w),
            };
        }
    }
    Ok((out, r.warnings))
}

/// Model influence coefficients (rows × planes, SI per kg·m) for planes at `plane_nodes`.
pub fn influence(
    model: &RotorModel,
    sensors: &[ModelSensor],
    speeds: &[f64],
    plane_nodes: &[usize],
) -> Result<(Mat<c64>, Vec<Warning>)> {
    let nr = sensors.len() * speeds.len();
    let mut a = Mat::<c64>::zeros(nr, plane_nodes.len());
    let mut warnings: Vec<Warning> = Vec::new();
    // a unit unbalance of 1 kg·m; the response is linear
    for (j, &n) in plane_nodes.iter().enumerate() {
        let (col, w) = sensor_response(model, sensors, speeds, &[(n, c64::new(1.0, 0.0))])?;
        for (i, v) in col.into_iter().enumerate() {
            a[(i, j)] = v;
        }
        for x in w {
            if !warnings.iter().any(|y| y.code == x.code) {
                warnings.push(x);
            }
        }
    }
    Ok((a, warnings))
}

/// One planar bending mode of the model.
#[derive(Debug, Clone, Serialize)]
pub struct PlanarMode {
    /// undamped natural frequency, Hz
    pub frequency_hz: f64,
    /// principal direction of the shape, deg from +x towards +y
    pub direction_deg: f64,
    /// real shape per shaft node (largest |value| = 1, positive)
    pub shape: Vec<f64>,
}

impl PlanarMode {
    /// Modal unbalance `Σ φ(node) u` of mass unbalances (node, complex kg·m).
    pub fn modal_unbalance(&self, unbalances: &[(usize, c64)]) -> c64 {
        unbalances.iter().map(|&(n, u)| u * self.shape[n]).sum()
    }
}

/// The first `n` planar modes of the model at `speed` (rad/s; sets the speed-dependent
/// support coefficients).
pub fn planar_modes(model: &RotorModel, speed: f64, n: usize) -> Result<Vec<PlanarMode>> {
    let asm = Assembly::new(model)?;
    let sm = asm.at_speed(model, speed)?;
    let m = asm.pattern.to_dense(&sm.m);
    let k0 = asm.pattern.to_dense(&sm.k);
    let nd = m.nrows();
    let k = Mat::from_fn(nd, nd, |i, j| 0.5 * (k0[(i, j)] + k0[(j, i)]));
    let um = undamped_modes(k.as_ref(), m.as_ref())
        .map_err(|e| BalanceError::numerical("undamped modes of the rotor model", e.to_string()))?;
    let ns = model.n_shaft_nodes();
    let wmax = um.omega.iter().cloned().fold(0.0, f64::max);
    let mut out: Vec<PlanarMode> = Vec::new();
    for (q, &w) in um.omega.iter().enumerate() {
        if out.len() >= n {
            break;
        }
        if w <= 1e-6 * wmax {
            continue; // free-free rigid-body mode
        }
        let x: Vec<f64> = (0..ns).map(|i| um.shapes[(4 * i, q)]).collect();
        let y: Vec<f64> = (0..ns).map(|i| um.shapes[(4 * i + 1, q)]).collect();
        let (sxx, syy, sxy) = x.iter().zip(&y).fold((0.0, 0.0, 0.0), |(a, b, c), (p, r)| {
            (a + p * p, b + r * r, c + p * r)
        });
        let g = 0.5 * (2.0 * sxy).atan2(sxx - syy);
        let mut phi: Vec<f64> = x
            .iter()
            .zip(&y)
            .map(|(p, r)| p * g.cos() + r * g.sin())
            .collect();
        let vmax = phi
            .iter()
            .fold(0.0f64, |v0, v| if v.abs() > v0.abs() { *v } else { v0 });
        if vmax == 0.0 {
            continue;
        }
        for v in &mut phi {
            *v /= vmax;
        }
        let mac = |a: &[f64], b: &[f64]| {
            let ab: f64 = a.iter().zip(b).map(|(p, r)| p * r).sum();
            let aa: f64 = a.iter().map(|p| p * p).sum();
            let bb: f64 = b.iter().map(|p| p * p).sum();
            ab * ab / (aa * bb)
        };
        if out.iter().any(|o| mac(&o.shape, &phi) >= 0.9) {
            continue;
        }
        out.push(PlanarMode {
            frequency_hz: w / (2.0 * std::f64::consts::PI),
            direction_deg: g.to_degrees(),
            shape: phi,
        });
    }
    if out.len() < n {
        return Err(BalanceError::invalid(
            "modal.modes",
            format!(
                "the model has only {} distinct flexural modes; {n} asked for",
                out.len()
            ),
        ));
    }
    Ok(out)
}

/// Modal weight sets, planes × modes: column k has unit modal unbalance in mode k, none in
/// the other modes and (N+2) no resultant force and moment. Minimum-norm when there are more
/// planes than conditions.
pub fn modal_sets(
    modes: &[PlanarMode],
    plane_nodes: &[usize],
    plane_z: &[f64],
    n_plus_2: bool,
) -> Result<Mat<f64>> {
    let (nm, np) = (modes.len(), plane_nodes.len());
    let rows = nm + if n_plus_2 { 2 } else { 0 };
    if np < rows {
        return Err(BalanceError::invalid(
            "modal",
            format!("{rows} conditions need at least {rows} planes; {np} given"),
        ));
    }
    let zs = plane_z
        .iter()
        .map(|z| z.abs())
        .fold(0.0, f64::max)
        .max(1e-12);
    let mut phi = Mat::<f64>::zeros(rows, np);
    for j in 0..np {
        for (k, m) in modes.iter().enumerate() {
            phi[(k, j)] = m.shape[plane_nodes[j]];
        }
        if n_plus_2 {
            phi[(nm, j)] = 1.0;
            phi[(nm + 1, j)] = plane_z[j] / zs;
        }
    }
    let svd = phi
        .thin_svd()
        .map_err(|e| BalanceError::numerical("modal weight sets", format!("{e:?}")))?;
    let s: Vec<f64> = (0..rows.min(np)).map(|i| svd.S()[i]).collect();
    if s.last().copied().unwrap_or(0.0) <= 1e-8 * s[0] {
        return Err(BalanceError::invalid(
            "modal",
            "the planes cannot separate the modes (a plane at a node line of a mode, or two planes at one place): move or add planes",
        ));
    }
    // S = Φ⁺ E, E = [I; 0]
    let (u, v) = (svd.U(), svd.V());
    let mut out = Mat::<f64>::zeros(np, nm);
    for k in 0..nm {
        for q in 0..s.len() {
            let f = u[(k, q)] / s[q];
            for j in 0..np {
                out[(j, k)] += v[(j, q)] * f;
            }
        }
    }
    Ok(out)
}

//! Assembly of the global matrices `M, C, G, K` of a [`RotorModel`] on one shared sparse
//! pattern, for the equation of motion
//! `M q'' + (C + Ω G) q' + (K + Ω K_c) q = f(t)` (docs/conventions.md), with `K_c` the
//! circulatory term of internal (rotating) shaft damping.
//!
//! Speed-independent parts are assembled once; connections whose coefficients depend on speed
//! are re-stamped by [`Assembly::at_speed`]. The shaft DOFs come first and are numbered along
//! the rotor, so that part of every matrix is banded (half-bandwidth 7); extra nodes add a few
//! off-band entries.

use crate::elements::shaft::expand;
use crate::elements::{connection_block, disk_matrices};
use crate::error::LateralError;
use crate::model::RotorModel;
use faer::c64;
use rotorlab_core::Warning;
use rotorlab_core::coeff::Coefficients;
use rotorlab_core::eigen::symmetric::undamped_modes;
use rotorlab_core::linear::modal_damping_matrix;
use rotorlab_core::sparse::{Pattern, Stamp};
use rotorlab_core::units::{rad_s_to_hz, rad_s_to_rpm};

#[derive(Debug, Clone)]
struct Dynamic {
    index: usize,
    stamp: Stamp,
    to_ground: bool,
    /// coefficients depend on the whirl frequency
    whirl: bool,
}

/// Assembled matrices of a rotor model.
#[derive(Debug, Clone)]
pub struct Assembly {
    /// number of DOFs
    pub ndof: usize,
    /// number of shaft DOFs (4 per shaft node; they come first)
    pub n_shaft_dofs: usize,
    /// shared sparsity pattern
    pub pattern: Pattern,
    /// mass matrix of the speed-independent parts (kg, kg·m²)
    pub m0: Vec<f64>,
    /// damping matrix of the speed-independent parts (N·s/m …)
    pub c0: Vec<f64>,
    /// stiffness matrix of the speed-independent parts (N/m …)
    pub k0: Vec<f64>,
    /// gyroscopic matrix per unit speed (kg·m²; skew-symmetric)
    pub g: Vec<f64>,
    /// circulatory matrix of internal shaft damping per unit speed (N·s/m; couples the two
    /// bending planes: `+η K_p` in x-plane rows / y-plane columns, `−η K_p` in the others)
    pub kc: Vec<f64>,
    /// rotor-only stiffness (shaft elements), for static checks
    pub k_rotor: Vec<f64>,
    /// rotor-only mass (shaft, disks, point masses on shaft nodes)
    pub m_rotor: Vec<f64>,
    dynamic: Vec<Dynamic>,
}

/// Matrices at one rotor speed.
#[derive(Debug, Clone)]
pub struct SpeedMatrices {
    /// rotor speed Ω, rad/s
    pub speed: f64,
    /// mass matrix
    pub m: Vec<f64>,
    /// damping matrix C (without gyroscopics)
    pub c: Vec<f64>,
    /// total velocity matrix D = C + Ω G
    pub d: Vec<f64>,
    /// stiffness matrix
    pub k: Vec<f64>,
    /// warnings (e.g. a coefficient table extrapolated)
    pub warnings: Vec<Warning>,
}

fn connection_dofs(model: &RotorModel, node: usize, to: Option<usize>) -> Vec<usize> {
    let a = model.dof(node);
    match to {
        None => vec![a, a + 1],
        Some(b) => {
            let b = model.dof(b);
            vec![a, a + 1, b, b + 1]
        }
    }
}

fn stamp_coefficients(
    st: &Stamp,
    c: &Coefficients,
    to_ground: bool,
    m: &mut [f64],
    cc: &mut [f64],
    k: &mut [f64],
) {
    st.add(k, &connection_block(&c.k, to_ground), 1.0);
    st.add(cc, &connection_block(&c.c, to_ground), 1.0);
    st.add(m, &connection_block(&c.m, to_ground), 1.0);
}

/// Damping ratio of each free–free rotor mode from the user's list: the four rigid-body modes
/// (two translations, two rotations) get none; the list then runs over the elastic modes in
/// ascending frequency, one value per mode *pair* (the two bending planes of an axisymmetric
/// rotor have equal frequencies and get the same ratio); the last value repeats.
fn modal_ratios(omega: &[f64], zetas: &[f64]) -> Vec<f64> {
    let n = omega.len();
    let mut out = vec![0.0; n];
    let mut level = 0;
    let mut j = 4.min(n);
    while j < n {
        let z = zetas[level.min(zetas.len() - 1)];
        out[j] = z;
        if j + 1 < n && (omega[j + 1] - omega[j]).abs() <= 1e-6 * omega[j] {
            out[j + 1] = z;
            j += 2;
        } else {
            j += 1;
        }
        level += 1;
    }
    out
}

/// 8×8 row-major circulatory matrix per unit internal damping coefficient and unit speed of
/// one element: the rotating-frame strain rate `u̇_x + Ω u_y`, `u̇_y − Ω u_x` (planar
/// coordinates) gives `+K_p` in x-plane rows / y-plane columns and `−K_p` in y-plane rows /
/// x-plane columns.
pub fn circulatory(p: &crate::elements::shaft::Planar) -> [f64; 64] {
    use crate::elements::shaft::{X_PLANE, Y_PLANE};
    let mut kc = [0.0; 64];
    for (i, (rx, sx)) in X_PLANE.iter().enumerate() {
        for (j, (cy, sy)) in Y_PLANE.iter().enumerate() {
            kc[rx * 8 + cy] += sx * sy * p.k[i][j];
        }
    }
    for (i, (ry, sy)) in Y_PLANE.iter().enumerate() {
        for (j, (cx, sx)) in X_PLANE.iter().enumerate() {
            kc[ry * 8 + cx] -= sy * sx * p.k[i][j];
        }
    }
    kc
}

impl Assembly {
    /// Assemble a model. Errors: modal damping that cannot be built (e.g. a massless rotor).
    pub fn new(model: &RotorModel) -> Result<Self, LateralError> {
        if let Some(bf) = model.bearing_files.first() {
            return Err(LateralError::invalid(
                &bf.field,
                format!(
                    "the coefficients come from the bearing file {}, which has not been computed: load the model with rotorlab::load_model (or the rotorlab command), which runs the bearing calculator",
                    bf.file.display()
                ),
            ));
        }
        let ndof = model.ndof();
        let n_shaft_dofs = 4 * model.n_shaft_nodes();
        // --- pattern: union of every element's entries
        let mut entries: Vec<(usize, usize)> = Vec::new();
        let mut block = |dofs: &[usize]| {
            for &r in dofs {
                for &c in dofs {
                    entries.push((r, c));
                }
            }
        };
        let elem_dofs: Vec<Vec<usize>> = model
            .elements
            .iter()
            .map(|e| (4 * e.left..4 * e.left + 8).collect())
            .collect();
        for d in &elem_dofs {
            block(d);
        }
        for d in &model.disks {
            block(&(4 * d.node..4 * d.node + 4).collect::<Vec<_>>());
        }
        for c in &model.connections {
            block(&connection_dofs(model, c.node, c.to));
        }
        let modal = model.damping.modal.is_some();
        if modal {
            block(&(0..n_shaft_dofs).collect::<Vec<_>>());
        }
        let pattern = Pattern::new(ndof, entries);
        let (mut m0, mut c0, mut k0, mut g) = (
            pattern.zeros(),
            pattern.zeros(),
            pattern.zeros(),
            pattern.zeros(),
        );
        let mut kc = pattern.zeros();
        let internal = model.damping.internal.unwrap_or(0.0);
        let mut k_rotor = pattern.zeros();
        let mut m_rotor = pattern.zeros();
        // --- shaft elements
        for (e, dofs) in model.elements.iter().zip(&elem_dofs) {
            let st = Stamp::new(&pattern, dofs);
            let planar = e.planar();
            let (ke, me, ge) = expand(&planar);
            if internal > 0.0 {
                st.add(&mut c0, &ke, internal);
                st.add(&mut kc, &circulatory(&planar), internal);
            }
            st.add(&mut k_rotor, &ke, 1.0);
            st.add(&mut m_rotor, &me, 1.0);
            st.add(&mut g, &ge, 1.0);
            let (a, b) = e.rayleigh;
            if a != 0.0 || b != 0.0 {
                st.add(&mut c0, &me, a);
                st.add(&mut c0, &ke, b);
            }
        }
        // --- disks and point masses
        for d in &model.disks {
            let st = Stamp::new(&pattern, &(4 * d.node..4 * d.node + 4).collect::<Vec<_>>());
            let (md, gd) = disk_matrices(d.mass, d.ip, d.it);
            st.add(&mut m_rotor, &md, 1.0);
            st.add(&mut g, &gd, 1.0);
        }
        for p in &model.point_masses {
            let a = model.dof(p.node);
            let target = if model.is_shaft_node(p.node) {
                &mut m_rotor
            } else {
                &mut m0
            };
            target[pattern.slot(a, a).expect("diagonal")] += p.mass.0;
            target[pattern.slot(a + 1, a + 1).expect("diagonal")] += p.mass.1;
        }
        // --- rotor damping
        if let Some((alpha, beta)) = model.damping.rayleigh {
            for i in 0..pattern.nnz() {
                c0[i] += alpha * m_rotor[i] + beta * k_rotor[i];
            }
        }
        if let Some(zetas) = &model.damping.modal {
            let kd = pattern.to_dense(&k_rotor);
            let md = pattern.to_dense(&m_rotor);
            let ks = kd.as_ref().submatrix(0, 0, n_shaft_dofs, n_shaft_dofs);
            let ms = md.as_ref().submatrix(0, 0, n_shaft_dofs, n_shaft_dofs);
            let modes = undamped_modes(ks, ms).map_err(|e| LateralError::Analysis {
                what: "modal damping (free-free rotor modes)".into(),
                error: e,
            })?;
            let per_mode = modal_ratios(&modes.omega, zetas);
            let cm = modal_damping_matrix(ms, &modes, &per_mode).map_err(|e| {
                LateralError::Analysis {
                    what: "modal damping".into(),
                    error: e,
                }
            })?;
            for j in 0..n_shaft_dofs {
                for i in 0..n_shaft_dofs {
                    let v = cm[(i, j)];
                    if v != 0.0 {
                        c0[pattern.slot(i, j).expect("dense shaft block")] += v;
                    }
                }
            }
        }
        for i in 0..pattern.nnz() {
            m0[i] += m_rotor[i];
            k0[i] += k_rotor[i];
        }
        // --- connections
        let mut dynamic = Vec::new();
        for (index, c) in model.connections.iter().enumerate() {
            let st = Stamp::new(&pattern, &connection_dofs(model, c.node, c.to));
            if c.coefficients.is_speed_dependent() {
                dynamic.push(Dynamic {
                    index,
                    stamp: st,
                    to_ground: c.to.is_none(),
                    whirl: c.coefficients.is_frequency_dependent(),
                });
            } else {
                let (co, _) = c.coefficients.at(0.0).map_err(|e| LateralError::Analysis {
                    what: format!("coefficients of '{}'", c.name),
                    error: e,
                })?;
                stamp_coefficients(&st, &co, c.to.is_none(), &mut m0, &mut c0, &mut k0);
            }
        }
        Ok(Assembly {
            ndof,
            n_shaft_dofs,
            pattern,
            m0,
            c0,
            k0,
            g,
            kc,
            k_rotor,
            m_rotor,
            dynamic,
        })
    }

    /// The complex dynamic stiffness `Z = K − ω²M + iω(C + ΩG)` at rotor speed `speed` (Ω,
    /// rad/s, for the coefficient tables and gyroscopics) and excitation frequency `omega`
    /// (rad/s), written into `out` (pattern order). Returns the warnings of the coefficient
    /// evaluation.
    pub fn dynamic_stiffness_into(
        &self,
        model: &RotorModel,
        speed: f64,
        omega: f64,
        out: &mut Vec<c64>,
    ) -> Result<Vec<Warning>, LateralError> {
        let (w, w2) = (omega, omega * omega);
        let fill = |m: &[f64], c: &[f64], k: &[f64], out: &mut Vec<c64>| {
            out.clear();
            out.extend(
                k.iter()
                    .zip(m)
                    .zip(c)
                    .zip(&self.g)
                    .map(|(((k, m), c), g)| c64::new(k - w2 * m, w * (c + speed * g))),
            );
        };
        let fill0 = |out: &mut Vec<c64>| {
            out.clear();
            // (zipped slices, not indices: no bounds checks, so the loop vectorises)
            out.extend(
                self.k0
                    .iter()
                    .zip(&self.kc)
                    .zip(&self.m0)
                    .zip(&self.c0)
                    .zip(&self.g)
                    .map(|((((k, kc), m), c), g)| {
                        c64::new(k + speed * kc - w2 * m, w * (c + speed * g))
                    }),
            );
        };
        if self.dynamic.is_empty() {
            if !speed.is_finite() || !omega.is_finite() {
                return Err(LateralError::invalid(
                    "speed",
                    "speed and frequency must be finite",
                ));
            }
            fill0(out);
            return Ok(Vec::new());
        }
        // frequency-dependent coefficients at the excitation frequency (for the synchronous
        // unbalance response omega = speed, the same as at_speed)
        let sm = if self.frequency_dependent() {
            self.at_whirl(model, speed, omega)?
        } else {
            self.at_speed(model, speed)?
        };
        fill(&sm.m, &sm.c, &sm.k, out);
        Ok(sm.warnings)
    }

    /// Σ|M_ii| and Σ|K_ii| of the matrices at a speed (the model's frequency scale).
    pub fn traces(&self, sm: &SpeedMatrices) -> (f64, f64) {
        let mut tm = 0.0;
        let mut tk = 0.0;
        for i in 0..self.ndof {
            if let Some(s) = self.pattern.slot(i, i) {
                tm += sm.m[s].abs();
                tk += sm.k[s].abs();
            }
        }
        (tm, tk)
    }

    /// The dense general linear model `M q'' + (C + ΩG) q' + K q = f` of the rotor at a speed
    /// (the primer layer of `rotorlab-core` then gives its undamped modes, damped roots and
    /// harmonic response).
    pub fn linear_model(
        &self,
        sm: &SpeedMatrices,
    ) -> Result<rotorlab_core::linear::LinearModel, LateralError> {
        rotorlab_core::linear::LinearModel::new(
            self.pattern.to_dense(&sm.m),
            Some(self.pattern.to_dense(&sm.d)),
            self.pattern.to_dense(&sm.k),
        )
        .map_err(|e| LateralError::analysis("linear model", e))
    }

    /// True if any matrix depends on speed (besides Ω G).
    pub fn speed_dependent(&self) -> bool {
        !self.dynamic.is_empty()
    }

    /// The value slots (pattern order, sorted) that [`Assembly::at_speed`] changes besides the
    /// speed-proportional terms `Ω G` and `Ω K_c`: those of connections with speed- or
    /// frequency-dependent coefficients. Off these slots, `M`, `C` and `K` at any speed equal
    /// `m0`, `c0` and `k0 + Ω kc`.
    pub fn speed_dependent_slots(&self) -> Vec<usize> {
        let mut v: Vec<usize> = self
            .dynamic
            .iter()
            .flat_map(|d| d.stamp.slots.iter().flatten().copied())
            .collect();
        v.sort_unstable();
        v.dedup();
        v
    }

    /// True if any connection's coefficients depend on the whirl frequency.
    pub fn frequency_dependent(&self) -> bool {
        self.dynamic.iter().any(|d| d.whirl)
    }

    /// Matrices at rotor speed `speed` (rad/s), frequency-dependent coefficients evaluated
    /// synchronously (whirl frequency = speed).
    pub fn at_speed(&self, model: &RotorModel, speed: f64) -> Result<SpeedMatrices, LateralError> {
        self.matrices(model, speed, None)
    }

    /// Matrices at rotor speed `speed` with the frequency-dependent coefficients evaluated at
    /// whirl frequency `whirl` (rad/s). Without such coefficients this is [`Assembly::at_speed`].
    pub fn at_whirl(
        &self,
        model: &RotorModel,
        speed: f64,
        whirl: f64,
    ) -> Result<SpeedMatrices, LateralError> {
        if !whirl.is_finite() {
            return Err(LateralError::invalid(
                "frequency",
                format!("{whirl} is not a finite whirl frequency"),
            ));
        }
        self.matrices(model, speed, Some(whirl))
    }

    fn matrices(
        &self,
        model: &RotorModel,
        speed: f64,
        whirl: Option<f64>,
    ) -> Result<SpeedMatrices, LateralError> {
        if !speed.is_finite() {
            return Err(LateralError::invalid(
                "speed",
                format!("{speed} is not a finite speed"),
            ));
        }
        let (mut m, mut c, mut k) = (self.m0.clone(), self.c0.clone(), self.k0.clone());
        let mut warnings = Vec::new();
        for dy in &self.dynamic {
            let conn = &model.connections[dy.index];
            if let (true, Some(w)) = (dy.whirl, whirl) {
                let (co, extrapolated) =
                    conn.coefficients
                        .at_whirl(speed, w)
                        .map_err(|e| LateralError::Analysis {
                            what: format!(
                                "coefficients of '{}' at {:.1} rpm and whirl frequency {:.4} Hz",
                                conn.name,
                                rad_s_to_rpm(speed),
                                rad_s_to_hz(w)
                            ),
                            error: e,
                        })?;
                if extrapolated {
                    warnings.push(Warning::about(
                        "extrapolation",
                        conn.name.clone(),
                        format!(
                            "'{}': {:.1} rpm and whirl frequency {:.4} Hz are not both inside its coefficient table; coefficients were extrapolated",
                            conn.name,
                            rad_s_to_rpm(speed),
                            rad_s_to_hz(w)
                        ),
                    ));
                }
                stamp_coefficients(&dy.stamp, &co, dy.to_ground, &mut m, &mut c, &mut k);
                continue;
            }
            let (co, extrapolated) =
                conn.coefficients
                    .at(speed)
                    .map_err(|e| LateralError::Analysis {
                        what: format!(
                            "coefficients of '{}' at {:.1} rpm",
                            conn.name,
                            rad_s_to_rpm(speed)
                        ),
                        error: e,
                    })?;
            if extrapolated {
                warnings.push(Warning::about(
                    "extrapolation",
                    conn.name.clone(),
                    format!(
                        "'{}': {:.1} rpm is outside its coefficient table; coefficients were extrapolated",
                        conn.name,
                        rad_s_to_rpm(speed)
                    ),
                ));
            }
            stamp_coefficients(&dy.stamp, &co, dy.to_ground, &mut m, &mut c, &mut k);
        }
        let d: Vec<f64> = c.iter().zip(&self.g).map(|(c, g)| c + speed * g).collect();
        if speed != 0.0 {
            for (k, kc) in k.iter_mut().zip(&self.kc) {
                *k += speed * kc;
            }
        }
        Ok(SpeedMatrices {
            speed,
            m,
            c,
            d,
            k,
            warnings,
        })
    }
}

//! Steady harmonic response: harmonic torques at inertias → vibratory torque and shear stress in
//! every shaft, coupling and flexible mesh against frequency, with the resonance peaks.
//!
//! At each angular frequency ω the referred system `(K_r − ω² M_r + iω C_r) Φ = Tᵀ F` is solved
//! by a sparse complex LU (one symbolic analysis for the sweep). The torque transmitted by an
//! element is `(k + iωc) δ` with its twist δ (so a coupling's damper torque is included); the
//! shear stress is `τ = |T| r_o / J_p` × the stress concentration factor. Amplitudes are 0-peak;
//! phases are leads (x(t) = Re(X e^{iωt})), in degrees.

use crate::assembly::Assembly;
use crate::error::{Result, TorsionError};
use crate::model::ForcedSpec;
use rotorlab_core::Warning;
use rotorlab_core::c64;
use rotorlab_core::sparse::LuSolver;
use rotorlab_core::units::rad_s_to_hz;
use serde::Serialize;

/// Relative distance from an undamped natural frequency below which an undamped train's forced
/// response is refused as singular.
pub const RESONANCE_TOLERANCE: f64 = 1e-9;

/// The most excitation frequencies of a sweep: the limit of every `START..STOP:COUNT` list,
/// [`rotorlab_core::units::MAX_LIST_POINTS`] (1 000 000), also for a list written out as an
/// array. Documented in docs/torsion.md.
pub const MAX_FREQUENCIES: usize = rotorlab_core::units::MAX_LIST_POINTS;

/// A frequency (rad/s) in Hz with at most 9 significant digits, for messages ("42", "37.5").
pub(crate) fn hz_text(w: f64) -> String {
    let f = rad_s_to_hz(w);
    let s = format!("{f:.8e}");
    s.parse::<f64>().map_or(s, |v| v.to_string())
}

/// Check the excitation frequencies of a sweep (rad/s): at least one, at most
/// [`MAX_FREQUENCIES`], finite, ≥ 0 and strictly increasing (the peaks are the local maxima
/// along the list, and the tables and plots give its first and last entries as the range).
/// Errors name `forced.frequencies` and the offending values in Hz.
pub fn check_frequencies(w: &[f64]) -> Result<()> {
    let field = "forced.frequencies";
    if w.is_empty() {
        return Err(TorsionError::invalid(field, "no frequencies"));
    }
    if w.len() > MAX_FREQUENCIES {
        return Err(TorsionError::invalid(
            field,
            format!(
                "{} frequencies; a sweep may have at most {MAX_FREQUENCIES}",
                w.len()
            ),
        ));
    }
    if let Some(x) = w.iter().find(|x| !x.is_finite()) {
        return Err(TorsionError::invalid(
            field,
            format!("frequency {x} rad/s is not finite"),
        ));
    }
    if let Some(x) = w.iter().find(|x| **x < 0.0) {
        return Err(TorsionError::invalid(
            field,
            format!("frequency {} Hz is negative", hz_text(*x)),
        ));
    }
    if let Some(p) = w.windows(2).find(|p| p[1] <= p[0]) {
        return Err(TorsionError::invalid(
            field,
            format!(
                "frequencies must be strictly increasing, but {} Hz follows {} Hz",
                hz_text(p[1]),
                hz_text(p[0])
            ),
        ));
    }
    Ok(())
}

/// The response of one element over the sweep.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ElementResponse {
    /// element name
    pub element: String,
    /// `"shaft"`, `"coupling"` or `"mesh"`
    pub kind: &'static str,
    /// vibratory torque amplitude (0-peak), N·m, per frequency; for a distributed-mass shaft the
    /// largest over its elements
    pub torque_n_m: Vec<f64>,
    /// phase lead of that torque, degrees in (−180, 180]
    pub torque_phase_deg: Vec<f64>,
    /// shear stress amplitude (0-peak) at the outer surface, Pa (`None` without a diameter)
    pub shear_stress_pa: Option<Vec<f64>>,
    /// largest torque amplitude over the sweep, N·m
    pub max_torque_n_m: f64,
    /// frequency of the largest torque, Hz
    pub max_torque_at_hz: f64,
    /// largest shear stress over the sweep, Pa
    pub max_shear_stress_pa: Option<f64>,
}

/// A resonance peak: a local maximum of an element's torque amplitude on the frequency grid.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Peak {
    /// element name
    pub element: String,
    /// grid frequency of the peak, Hz
    pub frequency_hz: f64,
    /// torque amplitude, N·m (0-peak)
    pub torque_n_m: f64,
    /// shear stress amplitude, Pa
    pub shear_stress_pa: Option<f64>,
    /// nearest undamped natural frequency, Hz
    pub nearest_natural_frequency_hz: Option<f64>,
}

/// A harmonic torque as applied.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AppliedTorque {
    /// inertia
    pub inertia: String,
    /// amplitude, N·m (0-peak)
    pub amplitude_n_m: f64,
    /// phase lead, degrees
    pub phase_deg: f64,
}

/// Result of a forced-response sweep.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ForcedResult {
    /// excitation frequencies, Hz
    pub frequencies_hz: Vec<f64>,
    /// the applied torques
    pub torques: Vec<AppliedTorque>,
    /// response of every shaft, coupling and flexible mesh
    pub elements: Vec<ElementResponse>,
    /// resonance peaks of all elements, largest torque first
    pub peaks: Vec<Peak>,
    /// warnings
    pub warnings: Vec<Warning>,
}

/// The referred complex amplitudes Φ (one vector per frequency) for the torques of `spec`.
pub fn referred_response(asm: &Assembly, spec: &ForcedSpec) -> Result<Vec<Vec<c64>>> {
    check_frequencies(&spec.frequencies)?;
    let n = asm.ndof;
    let mut f = vec![c64::new(0.0, 0.0); n];
    for (i, t) in spec.torques.iter().enumerate() {
        let (d, s) = asm.load_dof(&t.inertia, &format!("forced.torque[{i}].inertia"))?;
        f[d] += c64::from_polar(t.amplitude_n_m, t.phase_rad) * s;
    }
    let mut lu = LuSolver::<c64>::new(asm.pattern.clone())
        .map_err(|e| TorsionError::analysis("forced response", e))?;
    let mut z = vec![c64::new(0.0, 0.0); asm.pattern.nnz()];
    let mut out = Vec::with_capacity(spec.frequencies.len());
    for &w in &spec.frequencies {
        if w == 0.0 && asm.rigid_body_modes > 0 {
            return Err(TorsionError::invalid(
                "forced.frequencies",
                "0 Hz: a free train has a rigid-body mode and no static response to a torque; start the sweep above 0 Hz",
            ));
        }
        for s in 0..z.len() {
            z[s] = c64::new(
                asm.k_values[s] - w * w * asm.m_values[s],
                w * asm.c_values[s],
            );
        }
        let singular = || {
            TorsionError::analysis(
                "forced response",
                rotorlab_core::CoreError::Singular {
                    what: format!(
                        "dynamic stiffness K - w^2 M + i w C at {:.6} Hz",
                        rad_s_to_hz(w)
                    ),
                    hint: "the frequency coincides with a natural frequency of an undamped train; add damping or move the frequency".into(),
                },
            )
        };
        lu.factor(&z).map_err(|_| singular())?;
        let mut x = f.clone();
        lu.solve(&mut x);
        if x.iter().any(|v| !(v.re.is_finite() && v.im.is_finite())) {
            return Err(singular());
        }
        out.push(x);
    }
    Ok(out)
}

/// Forced response of the train; `omega_n` are its undamped natural frequencies (rad/s) for
/// labelling the peaks. The frequencies of `spec` must pass [`check_frequencies`].
pub fn forced(asm: &Assembly, spec: &ForcedSpec, omega_n: &[f64]) -> Result<ForcedResult> {
    check_frequencies(&spec.frequencies)?;
    let undamped = asm.c_values.iter().all(|c| *c == 0.0);
    if undamped {
        // at a natural frequency the undamped dynamic stiffness is singular; in floating point
        // the solve would return a huge but finite "amplitude" instead
        for &w in &spec.frequencies {
            if let Some(wn) = omega_n
                .iter()
                .skip(asm.rigid_body_modes)
                .find(|wn| (w - **wn).abs() <= RESONANCE_TOLERANCE * **wn)
            {
                return Err(TorsionError::analysis(
                    "forced response",
                    rotorlab_core::CoreError::Singular {
                        what: format!("dynamic stiffness K - w^2 M at {:.6} Hz", rad_s_to_hz(w)),
                        hint: format!(
                            "the frequency is within {RESONANCE_TOLERANCE:e} of the natural frequency {:.6} Hz of an undamped train; add damping or move the frequency",
                            rad_s_to_hz(*wn)
                        ),
                    },
                ));
            }
        }
    }
    let phis = referred_response(asm, spec)?;
    let mut warnings = Vec::new();
    if undamped {
        warnings.push(Warning::new(
            "undamped_forced_response",
            "the train has no damping: resonance amplitudes are bounded only by the frequency grid",
        ));
    }
    let freqs_hz: Vec<f64> = spec.frequencies.iter().map(|w| rad_s_to_hz(*w)).collect();
    let mut elements = Vec::new();
    let mut peaks = Vec::new();
    let elastic: Vec<f64> = omega_n
        .iter()
        .skip(asm.rigid_body_modes)
        .map(|w| rad_s_to_hz(*w))
        .collect();
    for (o, ss) in asm.elements() {
        let mut amp = Vec::with_capacity(phis.len());
        let mut phase = Vec::with_capacity(phis.len());
        let mut stress: Vec<f64> = Vec::with_capacity(phis.len());
        let has_stress = ss
            .iter()
            .any(|&s| asm.springs[s].stress_per_torque.is_some());
        for (fi, phi) in phis.iter().enumerate() {
            let w = spec.frequencies[fi];
            let mut best = c64::new(0.0, 0.0);
            let mut smax: f64 = 0.0;
            for &s in &ss {
                let sp = &asm.springs[s];
                let t = sp.twist(phi) * c64::new(sp.k, w * sp.c);
                if t.norm() > best.norm() {
                    best = t;
                }
                if let Some(r) = sp.stress_per_torque {
                    smax = smax.max(t.norm() * r);
                }
            }
            amp.push(best.norm());
            phase.push(best.arg().to_degrees());
            stress.push(smax);
        }
        let (imax, tmax) =
            amp.iter().enumerate().fold(
                (0, 0.0),
                |(bi, bv), (i, v)| if *v > bv { (i, *v) } else { (bi, bv) },
            );
        let name = asm.owner_name(o).to_string();
        for i in 1..amp.len().saturating_sub(1) {
            if amp[i] > amp[i - 1] && amp[i] >= amp[i + 1] {
                let f = freqs_hz[i];
                peaks.push(Peak {
                    element: name.clone(),
                    frequency_hz: f,
                    torque_n_m: amp[i],
                    shear_stress_pa: has_stress.then(|| stress[i]),
                    nearest_natural_frequency_hz: elastic
                        .iter()
                        .copied()
                        .min_by(|a, b| (a - f).abs().total_cmp(&(b - f).abs())),
                });
            }
        }
        elements.push(ElementResponse {
            element: name,
            kind: asm.owner_kind(o),
            max_torque_n_m: tmax,
            max_torque_at_hz: freqs_hz[imax],
            max_shear_stress_pa: has_stress.then(|| stress.iter().copied().fold(0.0, f64::max)),
            torque_n_m: amp,
            torque_phase_deg: phase,
            shear_stress_pa: has_stress.then_some(stress),
        });
    }
    peaks.sort_by(|a, b| b.torque_n_m.total_cmp(&a.torque_n_m));
    Ok(ForcedResult {
        frequencies_hz: freqs_hz,
        torques: spec
            .torques
            .iter()
            .map(|t| AppliedTorque {
                inertia: t.inertia.clone(),
                amplitude_n_m: t.amplitude_n_m,
                phase_deg: t.phase_rad.to_degrees(),
            })
            .collect(),
        elements,
        peaks,
        warnings,
    })
}

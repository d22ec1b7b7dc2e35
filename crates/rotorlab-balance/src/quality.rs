//! Balance quality: ISO 21940-11 permissible residual unbalance and its allocation to the
//! correction planes, API 617 `U_max = 4W/N` per plane, and the API six-position residual
//! unbalance check.
//!
//! The formulas themselves live in `rotorlab-standards` (`iso21940`, `api617`); this module
//! applies them to the planes of a job and evaluates the check readings.

use crate::error::{BalanceError, Result};
use crate::vector::{G_MM, fold_deg};
use rotorlab_core::Warning;
use rotorlab_standards::{api617, iso21940};
use serde::Serialize;

/// The tolerance of one plane and how the plane stands against it.
#[derive(Debug, Clone, Serialize)]
pub struct PlaneTolerance {
    /// plane name
    pub plane: String,
    /// share of the rotor tolerance given to this plane
    pub share: f64,
    /// permissible residual unbalance of the plane, g·mm
    pub permissible_g_mm: f64,
    /// unbalance in the plane now (the correction still to be made), g·mm
    pub current_g_mm: f64,
    /// unbalance left after the correction as installed (rounded and split weights), g·mm
    pub after_correction_g_mm: f64,
    /// `after_correction_g_mm <= permissible_g_mm`
    pub within_after_correction: bool,
}

/// ISO 21940-11 check.
#[derive(Debug, Clone, Serialize)]
pub struct IsoCheck {
    /// edition of the formulas
    pub edition: &'static str,
    /// grade G, mm/s
    pub grade_mm_s: f64,
    /// rotor mass, kg
    pub mass_kg: f64,
    /// maximum service speed, rpm
    pub service_speed_rpm: f64,
    /// U_per = (60000/2π) G m / n ≈ 9549.3 G m / n, g·mm
    pub u_per_g_mm: f64,
    /// U_per in oz·in
    pub u_per_oz_in: f64,
    /// how U_per was shared between the planes
    pub allocation: String,
    /// per plane
    pub planes: Vec<PlaneTolerance>,
}

/// API 617 check (U_max = 4W/N oz·in = 6350 W/N g·mm per plane).
#[derive(Debug, Clone, Serialize)]
pub struct ApiCheck {
    /// maximum continuous speed N, rpm
    pub speed_rpm: f64,
    /// journal static load per plane, kg
    pub journal_loads_kg: Vec<f64>,
    /// where the journal loads came from
    pub loads: String,
    /// per plane (share = 1)
    pub planes: Vec<PlaneTolerance>,
}

/// Per-plane tolerances from shares and the plane's current and after-correction unbalance.
fn planes_check(
    names: &[String],
    permissible: &[f64],
    share: &[f64],
    current: &[f64],
    after: &[f64],
) -> Vec<PlaneTolerance> {
    (0..names.len())
        .map(|j| PlaneTolerance {
            plane: names[j].clone(),
            share: share[j],
            permissible_g_mm: permissible[j],
            current_g_mm: current[j] * G_MM,
            after_correction_g_mm: after[j] * G_MM,
            within_after_correction: after[j] * G_MM <= permissible[j] * (1.0 + 1e-12),
        })
        .collect()
}

/// ISO 21940-11 tolerance shared over the planes: all in one plane; for two planes with axial
/// positions `z` and a centre of mass `zc` between them, the lever rule of ISO 21940-11 with
/// its 30–70 % limits (`rotorlab_standards::iso21940::allocate_two_planes`); otherwise equal
/// shares. `current` and `after` are per-plane unbalances in kg·m.
#[allow(clippy::too_many_arguments)]
pub fn iso_check(
    grade_mm_s: f64,
    mass_kg: f64,
    speed_rpm: f64,
    names: &[String],
    z: &[Option<f64>],
    zc: Option<f64>,
    current: &[f64],
    after: &[f64],
) -> Result<IsoCheck> {
    let u = iso21940::permissible_residual_unbalance_g_mm(grade_mm_s, mass_kg, speed_rpm)
        .map_err(|e| BalanceError::invalid("machine", e.to_string()))?;
    let n = names.len();
    let (share, allocation): (Vec<f64>, String) = if n == 1 {
        (vec![1.0], "one plane: all of U_per".into())
    } else if n == 2 {
        match (z[0], z[1], zc) {
            (Some(z1), Some(z2), Some(c)) if (z1.min(z2) <= c && c <= z1.max(z2)) && z1 != z2 => {
                let al = iso21940::allocate_two_planes(u, (c - z1).abs(), (z2 - c).abs())
                    .map_err(|e| BalanceError::invalid("planes", e.to_string()))?;
                (
                    vec![al[0].share, al[1].share],
                    format!("lever rule about the centre of mass at z = {c:.4} m (ISO 21940-11, shares limited to 30-70 %)"),
                )
            }
            _ => (
                vec![0.5, 0.5],
                "equal halves (give planes[].z and machine.center_of_mass, or a [model], for the lever rule)".into(),
            ),
        }
    } else {
        (
            vec![1.0 / n as f64; n],
            format!("equal shares over {n} planes"),
        )
    };
    let perm: Vec<f64> = share.iter().map(|s| s * u).collect();
    Ok(IsoCheck {
        edition: iso21940::EDITION,
        grade_mm_s,
        mass_kg,
        service_speed_rpm: speed_rpm,
        u_per_g_mm: u,
        u_per_oz_in: u / crate::vector::G_MM_PER_OZ_IN,
        allocation,
        planes: planes_check(names, &perm, &share, current, after),
    })
}

/// API 617 `U_max = 6350 W/N` g·mm per plane for the journal loads `loads_kg` (one per plane).
pub fn api_check(
    speed_rpm: f64,
    loads_kg: &[f64],
    loads: String,
    names: &[String],
    current: &[f64],
    after: &[f64],
) -> Result<ApiCheck> {
    let perm = loads_kg
        .iter()
        .map(|w| api617::unbalance_g_mm(*w, speed_rpm))
        .collect::<std::result::Result<Vec<_>, _>>()
        .map_err(|e| BalanceError::invalid("machine.journal_loads", e.to_string()))?;
    Ok(ApiCheck {
        speed_rpm,
        journal_loads_kg: loads_kg.to_vec(),
        loads,
        planes: planes_check(names, &perm, &vec![1.0; names.len()], current, after),
    })
}

/// Result of an API six-position residual unbalance check.
#[derive(Debug, Clone, Serialize)]
pub struct ResidualCheckResult {
    /// plane
    pub plane: String,
    /// trial unbalance, g·mm
    pub trial_g_mm: f64,
    /// trial positions, deg
    pub positions_deg: Vec<f64>,
    /// readings
    pub readings: Vec<f64>,
    /// residual unbalance from the fit of `a = s |R + T e^{iθ}|` to the readings, g·mm
    pub residual_g_mm: f64,
    /// angle of the residual unbalance (the position of the largest reading of the fit), deg
    pub residual_angle_deg: f64,
    /// API worksheet value `T (max − min)/(max + min)` from the readings, g·mm
    pub worksheet_residual_g_mm: f64,
    /// RMS misfit of the fit relative to the mean reading
    pub fit_error: f64,
    /// allowed residual, g·mm (given, or API 4W/N)
    pub limit_g_mm: Option<f64>,
    /// `residual_g_mm <= limit_g_mm`
    pub pass: Option<bool>,
    /// warnings
    pub warnings: Vec<Warning>,
}

/// Evaluate the API residual unbalance check: a trial unbalance `trial` (kg·m) is placed at
/// each of `positions_deg` in turn and the amplitude `readings` recorded (API 617 Annex B:
/// six positions 60° apart, trial 1–2 × U_max). With the rotor's residual unbalance `R`, the
/// reading at position θ is `a = s|R + T e^{iθ}|`, so `a² = c₀ + c₁ cos θ + c₂ sin θ` with
/// `c₀ = s²(|R|² + T²)` and `c₁ + i c₂ = 2 s² T |R| e^{iφ_R}`: a linear least-squares fit,
/// then `|R|/T = q − √(q² − 1)` with `q = c₀/|c₁ + i c₂|` (the root below 1: the check
/// assumes, as API does, that the trial exceeds the residual).
pub fn residual_check(
    plane: &str,
    trial: f64,
    positions_deg: &[f64],
    readings: &[f64],
    limit: Option<f64>,
) -> Result<ResidualCheckResult> {
    let n = readings.len();
    if n < 3 || positions_deg.len() != n {
        return Err(BalanceError::invalid(
            "residual check",
            "needs at least 3 readings, one per position",
        ));
    }
    // normal equations of the 3-parameter fit
    let mut ata = [[0.0f64; 3]; 3];
    let mut atb = [0.0f64; 3];
    for k in 0..n {
        let t = positions_deg[k].to_radians();
        let row = [1.0, t.cos(), t.sin()];
        for i in 0..3 {
            for j in 0..3 {
                ata[i][j] += row[i] * row[j];
            }
            atb[i] += row[i] * readings[k] * readings[k];
        }
    }
    let c = crate::vector::solve3(ata, atb).ok_or_else(|| {
        BalanceError::invalid(
            "residual check positions",
            "the positions do not determine a circle (give at least 3 distinct positions)",
        )
    })?;
    let amp = (c[1] * c[1] + c[2] * c[2]).sqrt();
    let mut warnings = Vec::new();
    let (x, phi) = if amp <= 0.0 || c[0] <= 0.0 {
        (0.0, 0.0)
    } else {
        let q = c[0] / amp;
        if q < 1.0 {
            warnings.push(Warning::new(
                "check_inconsistent",
                "the readings vary more than a trial weight larger than the residual can explain; the residual is at least as large as the trial weight: use a larger trial or rebalance",
            ));
            (1.0, c[2].atan2(c[1]))
        } else {
            (q - (q * q - 1.0).sqrt(), c[2].atan2(c[1]))
        }
    };
    let rho = x * trial;
    // fitted readings for the misfit
    let s2 = if trial > 0.0 {
        c[0] / (rho * rho + trial * trial)
    } else {
        0.0
    };
    let mean = readings.iter().sum::<f64>() / n as f64;
    let mut e2 = 0.0;
    for k in 0..n {
        let t = positions_deg[k].to_radians();
        let z = num_complex::Complex64::from_polar(rho, phi)
            + num_complex::Complex64::from_polar(trial, t);
        let fit = s2.max(0.0).sqrt() * z.norm();
        e2 += (fit - readings[k]).powi(2);
    }
    let fit_error = if mean > 0.0 {
        (e2 / n as f64).sqrt() / mean
    } else {
        0.0
    };
    if fit_error > 0.05 {
        warnings.push(Warning::new(
            "check_not_circular",
            format!(
                "the readings depart from the fitted circle by {:.1} % RMS; API asks for points that approximate a circle: repeat the test",
                100.0 * fit_error
            ),
        ));
    }
    let mx = readings.iter().cloned().fold(f64::MIN, f64::max);
    let mn = readings.iter().cloned().fold(f64::MAX, f64::min);
    let worksheet = if mx + mn > 0.0 {
        trial * (mx - mn) / (mx + mn)
    } else {
        0.0
    };
    if let Some(l) = limit
        && !(trial >= l * (1.0 - 1e-9) && trial <= 2.0 * l * (1.0 + 1e-9))
    {
        warnings.push(Warning::new(
            "check_trial_size",
            format!(
                "the trial unbalance {:.1} g*mm is not between 1 and 2 times the allowed residual {:.1} g*mm (API 617 Annex B)",
                trial * G_MM,
                l * G_MM
            ),
        ));
    }
    Ok(ResidualCheckResult {
        plane: plane.to_string(),
        trial_g_mm: trial * G_MM,
        positions_deg: positions_deg.to_vec(),
        readings: readings.to_vec(),
        residual_g_mm: rho * G_MM,
        residual_angle_deg: fold_deg(phi.to_degrees()),
        worksheet_residual_g_mm: worksheet * G_MM,
        fit_error,
        limit_g_mm: limit.map(|l| l * G_MM),
        pass: limit.map(|l| rho <= l),
        warnings,
    })
}

//! Destabilising cross-coupled stiffness of impellers, turbine stages and labyrinths.
//!
//! A cross-coupled stiffness `Q` acts on a shaft node as the connection matrix
//! `K = [[0, Q], [−Q, 0]]` (force on the shaft `F = −K q`: `F_x = −Q y`, `F_y = +Q x`), a force
//! perpendicular to the displacement and pointing in the direction of rotation. It feeds
//! forward whirl for `Q > 0` (docs/conventions.md).

use crate::error::LateralError;

fn check(v: f64, name: &str, positive: bool) -> Result<f64, LateralError> {
    if v.is_finite() && (v > 0.0 || (!positive && v >= 0.0)) {
        Ok(v)
    } else {
        Err(LateralError::invalid(
            name,
            format!(
                "{v} must be a finite number {}",
                if positive { "> 0" } else { ">= 0" }
            ),
        ))
    }
}

/// Alford's cross-coupling of a turbine stage or impeller, N/m: `Q = β·T/(D·h)`, with the
/// dimensionless Alford factor `β` (tip-clearance efficiency sensitivity, typically 1–5), the
/// stage torque `T` (N·m), the pitch (or impeller) diameter `D` (m) and the blade height (or
/// impeller exit width) `h` (m).
pub fn alford(beta: f64, torque: f64, diameter: f64, height: f64) -> Result<f64, LateralError> {
    let beta = check(beta, "alford.beta", false)?;
    let torque = check(torque, "alford.torque", false)?;
    let d = check(diameter, "alford.diameter", true)?;
    let h = check(height, "alford.height", true)?;
    Ok(beta * torque / (d * h))
}

/// The API 617 (8th ed., §2.6.5 / API 684 §2.9) anticipated cross-coupling of one stage, N/m,
/// the modified Wachel formula `q = P·B·C/(D·H·N)·(ρ_d/ρ_s)` with the rated power of the stage
/// `P` (W), `B` = 3 for centrifugal compressors and 1.5 for turbines, `C = 9.55` (SI: `60/2π`),
/// the impeller diameter `D` (m), the minimum of the diffuser or impeller discharge width `H`
/// (m), the maximum continuous speed `N` (rpm) and the discharge/suction density ratio
/// `ρ_d/ρ_s` (1 for turbines). In SI this is Alford's form with `β = B` and `T = P/Ω`.
pub fn api_stage(
    power: f64,
    b: f64,
    diameter: f64,
    height: f64,
    speed_rpm: f64,
    density_ratio: f64,
) -> Result<f64, LateralError> {
    rotorlab_standards::api617::stage_cross_coupling(
        power,
        b,
        diameter,
        height,
        speed_rpm,
        density_ratio,
    )
    .map_err(|e| LateralError::invalid("api", e.to_string()))
}

/// The constant `C` of the API 617 Level I formula in SI units (9.55 ≈ 60/2π).
pub const API_C: f64 = rotorlab_standards::api617::LEVEL1_C;

#[cfg(test)]
mod tests {
    use super::*;

    /// API 617 worked example (issue 3): two stages, D = 0.35 m, H = 0.08 m, 10 kW each,
    /// density ratios 1.11 and 1.14, N = 1000 rpm, B = 3: Q_A = 23 022.32 N/m.
    #[test]
    fn api_level1_two_stages() {
        let q1 = api_stage(10e3, 3.0, 0.35, 0.08, 1000.0, 1.11).unwrap();
        let q2 = api_stage(10e3, 3.0, 0.35, 0.08, 1000.0, 1.14).unwrap();
        assert!(((q1 + q2) - 23_022.32).abs() < 0.005, "{}", q1 + q2);
    }

    /// With β = B and T = P/Ω, Alford's form equals the API formula up to C = 9.55 vs 60/2π.
    #[test]
    fn alford_matches_api_form() {
        let (p, n) = (2.0e6, 9000.0);
        let t = p / (n * std::f64::consts::PI / 30.0);
        let a = alford(3.0, t, 0.4, 0.02).unwrap();
        let b = api_stage(p, 3.0, 0.4, 0.02, n, 1.0).unwrap();
        assert!((a / b - (60.0 / (2.0 * std::f64::consts::PI)) / API_C).abs() < 1e-12);
        assert!(alford(3.0, t, 0.0, 0.02).is_err());
        assert!(api_stage(p, 3.0, 0.4, 0.02, f64::NAN, 1.0).is_err());
    }
}

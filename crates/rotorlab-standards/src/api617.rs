//! API 617 (axial and centrifugal compressors and expander-compressors) and API RP 684 (rotor
//! dynamics tutorial) lateral analysis criteria: amplification factor by the half-power
//! method, required separation margins, the analysis unbalance, the vibration limit, the scale
//! factor and the Level I stability screen (anticipated cross-coupling, CSR regions).
//!
//! The formulas are those of API 617 8th edition (2014) §4.8 (lateral analysis) and §4.9
//! (stability), with API RP 684 2nd edition (2005) §2.6/2.8. The section numbers and the
//! scale-factor bounds and CSR boundary were taken from secondary sources (the issue text and
//! the digitised criteria in ROSS's former API report module) and could not be checked against
//! the standards' text in this project; the formulas themselves are reproduced in the tests.

use crate::{StandardsError, non_negative, positive};
use serde::Serialize;

/// The editions these criteria follow.
pub const EDITION: &str = "API 617 8th edition (2014), lateral analysis and Level I stability; API RP 684 2nd edition (2005)";

/// Amplification factor below which no separation margin is required.
pub const AF_NO_MARGIN: f64 = 2.5;

/// `C` of the Level I formula in SI units (N/m with power in W, D and H in m, N in rpm).
pub const LEVEL1_C: f64 = 9.55;

/// Required separation margins (percent of the speed limit) for a mode with amplification
/// factor `af`: `None` when `af < 2.5` (no margin required). Below the minimum operating speed
/// `SM = min(16, 17·(1 − 1/(AF − 1.5)))`, above the maximum continuous speed
/// `SM = min(26, 10 + 17·(1 − 1/(AF − 1.5)))`.
pub fn required_separation_margin(af: f64) -> Result<Option<Margins>, StandardsError> {
    let af = non_negative("amplification factor", af)?;
    if af < AF_NO_MARGIN {
        return Ok(None);
    }
    let t = 17.0 * (1.0 - 1.0 / (af - 1.5));
    Ok(Some(Margins {
        below_min_speed_pct: t.min(16.0),
        above_mcs_pct: (10.0 + t).min(26.0),
    }))
}

/// Required separation margins, percent.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Margins {
    /// for a critical speed below the minimum operating speed
    pub below_min_speed_pct: f64,
    /// for a critical speed above the maximum continuous speed
    pub above_mcs_pct: f64,
}

/// Where a critical speed lies relative to the operating speed range.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Side {
    /// below the minimum operating speed
    Below,
    /// inside the operating range
    Inside,
    /// above the maximum continuous speed
    Above,
}

/// Actual separation margin of critical speed `nc` from the operating range `[min, mcs]`
/// (any one speed unit), percent: `(min − nc)/min` below, `(nc − mcs)/mcs` above, 0 inside.
pub fn actual_separation_margin(
    nc: f64,
    min_speed: f64,
    mcs: f64,
) -> Result<(Side, f64), StandardsError> {
    let nc = non_negative("critical speed", nc)?;
    let lo = positive("minimum operating speed", min_speed)?;
    let hi = positive("maximum continuous speed", mcs)?;
    if hi < lo {
        return Err(StandardsError::Domain {
            name: "maximum continuous speed",
            value: hi,
            expected: "expected a speed >= the minimum operating speed",
        });
    }
    Ok(if nc < lo {
        (Side::Below, 100.0 * (lo - nc) / lo)
    } else if nc > hi {
        (Side::Above, 100.0 * (nc - hi) / hi)
    } else {
        (Side::Inside, 0.0)
    })
}

/// An amplification factor found by the half-power method.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct HalfPower {
    /// speed of the peak (parabolic refinement of the sampled maximum)
    pub peak_speed: f64,
    /// peak amplitude (refined)
    pub peak_amplitude: f64,
    /// lower half-power speed (amplitude = peak/√2), linear interpolation
    pub n1: f64,
    /// upper half-power speed
    pub n2: f64,
    /// `AF = N_c / (N_2 − N_1)`
    pub af: f64,
}

/// Half-power amplification factor of the peak at sample `k` of the response `amp(speeds)`
/// (speeds increasing, any unit; amplitudes in any one convention). `None` when the amplitude
/// does not fall to peak/√2 on both sides within the data (a heavily damped or truncated peak)
/// or `k` is not an interior local maximum.
pub fn half_power(speeds: &[f64], amp: &[f64], k: usize) -> Option<HalfPower> {
    let n = speeds.len().min(amp.len());
    if k == 0 || k + 1 >= n || amp[k] < amp[k - 1] || amp[k] < amp[k + 1] {
        return None;
    }
    // parabola through the three samples around the peak
    let (x0, x1, x2) = (speeds[k - 1], speeds[k], speeds[k + 1]);
    let (y0, y1, y2) = (amp[k - 1], amp[k], amp[k + 1]);
    let d1 = (y1 - y0) / (x1 - x0);
    let d2 = (y2 - y1) / (x2 - x1);
    let a = (d2 - d1) / (x2 - x0);
    let (mut xp, mut yp) = (x1, y1);
    if a < 0.0 {
        let b = d1 - a * (x0 + x1);
        let c = y0 - a * x0 * x0 - b * x0;
        let x = -b / (2.0 * a);
        if x > x0 && x < x2 {
            xp = x;
            yp = (a * x * x + b * x + c).max(y1);
        }
    }
    let half = yp / std::f64::consts::SQRT_2;
    let cross = |i: usize, j: usize| {
        let t = (half - amp[i]) / (amp[j] - amp[i]);
        speeds[i] + t * (speeds[j] - speeds[i])
    };
    let mut n1 = None;
    for i in (0..k).rev() {
        if amp[i] > yp {
            return None;
        }
        if amp[i] <= half {
            n1 = Some(cross(i, i + 1));
            break;
        }
    }
    let mut n2 = None;
    for (i, &a) in amp.iter().enumerate().take(n).skip(k + 1) {
        if a > yp {
            return None;
        }
        if a <= half {
            n2 = Some(cross(i - 1, i));
            break;
        }
    }
    let (n1, n2) = (n1?, n2?);
    (n2 > n1).then(|| HalfPower {
        peak_speed: xp,
        peak_amplitude: yp,
        n1,
        n2,
        af: xp / (n2 - n1),
    })
}

/// The unbalance of an API unbalance response analysis per plane, g·mm:
/// `U = 6350·W/N` with `W` the journal static load (or the overhung mass) in kg and `N` the
/// maximum continuous speed in rpm (4W/N in oz·in with W in lb). The analysis applies twice
/// this value.
pub fn unbalance_g_mm(w_kg: f64, mcs_rpm: f64) -> Result<f64, StandardsError> {
    let w = non_negative("journal static load W (kg)", w_kg)?;
    let n = positive("maximum continuous speed N (rpm)", mcs_rpm)?;
    Ok(6350.0 * w / n)
}

/// The mechanical-test vibration limit `A_vl = min(25.4, 25.4·√(12000/N))` µm pk-pk of shaft
/// relative displacement at the probes, for the maximum continuous speed `N` (rpm).
pub fn vibration_limit_um(mcs_rpm: f64) -> Result<f64, StandardsError> {
    let n = positive("maximum continuous speed N (rpm)", mcs_rpm)?;
    Ok((25.4 * (12000.0 / n).sqrt()).min(25.4))
}

/// Scale factor `S_cc = A_vl / A_1` (`A_1`: the largest predicted probe amplitude in the
/// operating range), bounded to `[0.5, 6]` as in ROSS's API report module.
pub fn scale_factor(avl: f64, a1: f64) -> Result<f64, StandardsError> {
    let avl = positive("vibration limit A_vl", avl)?;
    let a1 = positive("peak probe amplitude A_1", a1)?;
    Ok((avl / a1).clamp(0.5, 6.0))
}

/// Anticipated cross-coupling of one stage, N/m: `q = P·B·C/(D·H·N)·(ρ_d/ρ_s)` with rated
/// stage power `P` (W), `B` = 3 (centrifugal compressor) or 1.5 (turbine), `C` = 9.55, the
/// impeller diameter `D` (m), the minimum of diffuser or impeller discharge width `H` (m), the
/// maximum continuous speed `N` (rpm) and the discharge/suction density ratio.
pub fn stage_cross_coupling(
    power_w: f64,
    b: f64,
    diameter_m: f64,
    height_m: f64,
    speed_rpm: f64,
    density_ratio: f64,
) -> Result<f64, StandardsError> {
    let p = non_negative("stage power P (W)", power_w)?;
    let b = positive("machine factor B", b)?;
    let d = positive("impeller diameter D (m)", diameter_m)?;
    let h = positive("discharge width H (m)", height_m)?;
    let n = positive("maximum continuous speed N (rpm)", speed_rpm)?;
    let r = positive("density ratio rho_d/rho_s", density_ratio)?;
    Ok(p * b * LEVEL1_C / (d * h * n) * r)
}

/// Region of the Level I screening chart of the critical speed ratio (MCS over the first
/// critical speed on rigid supports) against the average gas density.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum CsrRegion {
    /// region A: below the boundary
    A,
    /// region B: on or above the boundary (Level II analysis required)
    B,
}

/// The CSR boundary between regions A and B at average gas density `rho` (kg/m³): 2.5 up to
/// 16.53 kg/m³, then `2.69 − 0.0115·ρ` (continuous, 2.0 at 60 kg/m³); above 60 kg/m³ every
/// rotor is in region B (`None`).
pub fn csr_boundary(rho: f64) -> Result<Option<f64>, StandardsError> {
    let rho = non_negative("average gas density (kg/m^3)", rho)?;
    Ok(if rho <= 16.53 {
        Some(2.5)
    } else if rho <= 60.0 {
        Some(2.69 - 0.0115 * rho)
    } else {
        None
    })
}

/// Region of a rotor with critical speed ratio `csr` at average gas density `rho` (kg/m³).
pub fn csr_region(csr: f64, rho: f64) -> Result<CsrRegion, StandardsError> {
    let csr = positive("critical speed ratio", csr)?;
    Ok(match csr_boundary(rho)? {
        Some(b) if csr < b => CsrRegion::A,
        _ => CsrRegion::B,
    })
}

/// Level I screening result (API 617 8th edition, Level I screening criteria, as implemented
/// in ROSS's former API report module): Level II is required when `Q_0/Q_A < 2`, or
/// `δ(Q_A) < 0.1`, or `2 ≤ Q_0/Q_A < 10` and the rotor lies in CSR region B. A rotor with
/// `Q_0/Q_A ≥ 10` (or `Q_0` beyond the sweep to 10 Q_A) is not sent to Level II by its CSR.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LevelOneCriteria {
    /// `Q_0 / Q_A` (`None` when the sweep never reaches δ = 0: stable to 10 Q_A)
    pub q_ratio: Option<f64>,
    /// `Q_0/Q_A >= 2` (true when Q_0 is beyond the sweep)
    pub q_ratio_pass: bool,
    /// log decrement at `Q_A`
    pub log_dec_at_qa: f64,
    /// `δ(Q_A) >= 0.1`
    pub log_dec_pass: bool,
    /// CSR region (when the gas density is known)
    pub csr_region: Option<CsrRegion>,
    /// the CSR region decides (`2 ≤ Q_0/Q_A < 10` with the other two criteria met)
    pub csr_applies: bool,
    /// Level II analysis required
    pub level2_required: bool,
}

/// Apply the Level I criteria.
pub fn level_one(
    q0: Option<f64>,
    qa: f64,
    log_dec_at_qa: f64,
    csr_region: Option<CsrRegion>,
) -> Result<LevelOneCriteria, StandardsError> {
    let qa = positive("anticipated cross-coupling Q_A (N/m)", qa)?;
    let q_ratio = q0.map(|q| q / qa);
    let q_ratio_pass = q_ratio.is_none_or(|r| r >= 2.0);
    let log_dec_pass = log_dec_at_qa >= 0.1;
    let csr_applies = q_ratio_pass && log_dec_pass && q_ratio.is_some_and(|r| r < 10.0);
    Ok(LevelOneCriteria {
        q_ratio,
        q_ratio_pass,
        log_dec_at_qa,
        log_dec_pass,
        csr_region,
        csr_applies,
        level2_required: !q_ratio_pass
            || !log_dec_pass
            || (csr_applies && csr_region == Some(CsrRegion::B)),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Issue acceptance: AF 3.0 → 5.67 % / 15.67 %; 5 → 12.14 / 22.14; 10 → 15.00 / 25.00;
    /// ≥ 18.5 → 16 / 26 (to the 0.005 % they are given to); AF < 2.5: none.
    #[test]
    fn separation_margins() {
        for (af, lo, hi) in [
            (3.0, 5.67, 15.67),
            (5.0, 12.14, 22.14),
            (10.0, 15.00, 25.00),
            (18.5, 16.0, 26.0),
            (40.0, 16.0, 26.0),
        ] {
            let m = required_separation_margin(af).unwrap().unwrap();
            assert!((m.below_min_speed_pct - lo).abs() < 0.005, "{af}: {m:?}");
            assert!((m.above_mcs_pct - hi).abs() < 0.005, "{af}: {m:?}");
        }
        assert_eq!(required_separation_margin(2.49).unwrap(), None);
        assert!(required_separation_margin(2.5).unwrap().is_some());
        assert!(required_separation_margin(f64::NAN).is_err());
        let (s, m) = actual_separation_margin(8000.0, 10000.0, 12000.0).unwrap();
        assert_eq!(s, Side::Below);
        assert!((m - 20.0).abs() < 1e-12);
        let (s, m) = actual_separation_margin(15000.0, 10000.0, 12000.0).unwrap();
        assert_eq!(s, Side::Above);
        assert!((m - 25.0).abs() < 1e-12);
        assert!(actual_separation_margin(1.0, 3.0, 2.0).is_err());
    }

    /// Issue acceptance: A_vl 25.4 µm at N ≤ 12000, 22.72 at 15000, 19.67 at 20000 rpm.
    #[test]
    fn vibration_limits() {
        assert_eq!(vibration_limit_um(3600.0).unwrap(), 25.4);
        assert_eq!(vibration_limit_um(12000.0).unwrap(), 25.4);
        assert!((vibration_limit_um(15000.0).unwrap() - 22.72).abs() < 0.005);
        assert!((vibration_limit_um(20000.0).unwrap() - 19.67).abs() < 0.005);
        assert!(vibration_limit_um(0.0).is_err());
        // U = 6350 W/N: 4 W/N oz·in with W in lb (1 oz·in = 720.078 g·mm, 1 lb = 0.453592 kg)
        let u = unbalance_g_mm(0.45359237, 10000.0).unwrap();
        let oz_in = 4.0 * 1.0 / 10000.0;
        assert!((u - oz_in * 28.349523125 * 25.4).abs() / u < 0.001);
        assert!((scale_factor(25.4, 10.0).unwrap() - 2.54).abs() < 1e-12);
        assert_eq!(scale_factor(25.4, 1.0).unwrap(), 6.0);
        assert_eq!(scale_factor(25.4, 100.0).unwrap(), 0.5);
    }

    /// Issue acceptance: Q_A = 23 022.32 N/m for two stages (D 0.35 m, H 0.08 m, 10 kW,
    /// density ratios 1.11 and 1.14, N 1000 rpm, B = 3).
    #[test]
    fn level_one_screen() {
        let qa = stage_cross_coupling(10e3, 3.0, 0.35, 0.08, 1000.0, 1.11).unwrap()
            + stage_cross_coupling(10e3, 3.0, 0.35, 0.08, 1000.0, 1.14).unwrap();
        assert!((qa - 23_022.32).abs() < 0.005, "{qa}");
        // CSR boundary: continuous at 16.53 kg/m³, 2.0 at 60, region B beyond
        assert_eq!(csr_boundary(10.0).unwrap(), Some(2.5));
        assert!((csr_boundary(16.53).unwrap().unwrap() - 2.5).abs() < 1e-3);
        assert!((csr_boundary(60.0).unwrap().unwrap() - 2.0).abs() < 1e-12);
        assert_eq!(csr_boundary(61.0).unwrap(), None);
        assert_eq!(csr_region(2.4, 10.0).unwrap(), CsrRegion::A);
        assert_eq!(csr_region(2.5, 10.0).unwrap(), CsrRegion::B);
        assert_eq!(csr_region(1.5, 70.0).unwrap(), CsrRegion::B);
        let c = level_one(Some(3.0 * qa), qa, 0.3, Some(CsrRegion::A)).unwrap();
        assert!(!c.level2_required && c.q_ratio_pass && c.log_dec_pass);
        let c = level_one(Some(1.5 * qa), qa, 0.3, None).unwrap();
        assert!(c.level2_required && !c.q_ratio_pass);
        let c = level_one(None, qa, 0.05, None).unwrap();
        assert!(c.level2_required && c.q_ratio_pass && !c.log_dec_pass);
        // region B sends a rotor to Level II only when 2 <= Q_0/Q_A < 10
        let c = level_one(Some(3.0 * qa), qa, 0.3, Some(CsrRegion::B)).unwrap();
        assert!(c.level2_required && c.csr_applies);
        let c = level_one(Some(12.0 * qa), qa, 0.3, Some(CsrRegion::B)).unwrap();
        assert!(!c.level2_required && !c.csr_applies);
        let c = level_one(None, qa, 0.3, Some(CsrRegion::B)).unwrap();
        assert!(!c.level2_required);
    }

    /// Half-power method on the closed-form 1-DOF response |H| = 1/√((1−r²)² + (2ζr)²):
    /// AF → 1/(2ζ) for light damping (0.5 % at ζ = 0.02, the method's own O(ζ) error); a peak
    /// at the end of the data or one that never falls to peak/√2 gives `None`.
    #[test]
    fn half_power_on_closed_form() {
        let zeta: f64 = 0.02;
        let r: Vec<f64> = (0..=4000).map(|i| i as f64 * 0.0005).collect();
        let a: Vec<f64> = r
            .iter()
            .map(|r| 1.0 / ((1.0 - r * r).powi(2) + (2.0 * zeta * r).powi(2)).sqrt())
            .collect();
        let k = (1..a.len() - 1)
            .max_by(|i, j| a[*i].total_cmp(&a[*j]))
            .unwrap();
        let h = half_power(&r, &a, k).unwrap();
        assert!(
            (h.af - 1.0 / (2.0 * zeta)).abs() < 0.005 / (2.0 * zeta),
            "{h:?}"
        );
        // exact half-power points of the closed form (|H| = peak/√2 with the peak
        // 1/(2ζ√(1−ζ²))): r² = 1 − 2ζ² ∓ 2ζ√(1 − ζ²); the interpolated crossings to 1e-4
        let peak = 1.0 / (2.0 * zeta * (1.0 - zeta * zeta).sqrt());
        assert!((h.peak_amplitude - peak).abs() < 1e-3 * peak);
        let s = (1.0 - zeta * zeta).sqrt();
        let r1 = (1.0 - 2.0 * zeta * zeta - 2.0 * zeta * s).sqrt();
        let r2 = (1.0 - 2.0 * zeta * zeta + 2.0 * zeta * s).sqrt();
        assert!(
            (h.n1 - r1).abs() < 1e-4 && (h.n2 - r2).abs() < 1e-4,
            "{h:?} {r1} {r2}"
        );
        assert!(half_power(&r, &a, 0).is_none());
        // truncated data: the upper half-power point is missing
        let cut = k + 3;
        assert!(half_power(&r[..cut], &a[..cut], k).is_none());
    }
}

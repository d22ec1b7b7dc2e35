//! Amplitude@angle notation, the angle conventions, and the conversion to and from complex
//! numbers.
//!
//! # Notation
//! A vector is written `MAGNITUDE [UNIT] [AMPLITUDE KIND] @ ANGLE`, e.g. `"1.96@238"`,
//! `"10 g@45"`, `"2.5 mil pp@120"`, `"45 um pk-pk @ 120 deg"`, `"3.1 mm/s rms@300"`.
//! The angle is in degrees (a `deg`, `°` or `rad` suffix is accepted) and must lie within
//! ±360°; anything else is refused as a typing error. An amplitude without `@ANGLE` is an
//! amplitude-only reading (the four-run method, the API residual unbalance check).
//!
//! # Conventions (docs/balancing.md)
//! Internally every quantity is the complex amplitude of the model convention of
//! docs/conventions.md: a reading `d(t) = Re(D e^{iΩt})` (SI, 0-pk), a weight
//! `u = m·r·e^{iθ}` (kg·m) with θ measured from the reference mark **in the direction of
//! rotation**. The job file states how its numbers relate to that:
//!
//! - [`PhaseConvention::Lag`] (default, the instrument convention): a reading `A@φ` is
//!   `D = A e^{−iφ}`: the signal peaks φ degrees of rotation after the keyphasor.
//!   [`PhaseConvention::Lead`]: `D = A e^{+iφ}`.
//! - [`AngleDirection::AgainstRotation`] (default): a weight `m@θ` sits θ degrees from the
//!   reference mark measured against rotation, `u = m e^{−iθ}`.
//!   [`AngleDirection::WithRotation`]: `u = m e^{+iθ}`.
//!
//! With the defaults (phase lag, weight angles against rotation) phase and weight angles are
//! counted the same way round, so the hand rule "correction = −A/α" works directly on the
//! written angles, as in most field-balancing texts.

use crate::error::{BalanceError, Result};
use num_complex::Complex64 as C64;
use rotorlab_core::units::{self, Quantity};
use rotorlab_lateral::analysis::response::Amplitude;
use serde::{Deserialize, Serialize};

/// How the phase angle of a reading is counted.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum PhaseConvention {
    /// phase lag from the keyphasor (the instrument convention): `D = A e^{−iφ}`
    #[default]
    Lag,
    /// phase lead: `D = A e^{+iφ}`
    Lead,
}

/// How the angle of a weight is counted from the reference mark.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum AngleDirection {
    /// against the direction of rotation: `u = m e^{−iθ}`
    #[default]
    AgainstRotation,
    /// in the direction of rotation: `u = m e^{+iθ}` (the model's unbalance convention)
    WithRotation,
}

/// The angle conventions of a job.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct Conventions {
    /// phase of readings (default `lag`)
    #[serde(default)]
    pub phase: PhaseConvention,
    /// angle of weights and positions (default `against-rotation`)
    #[serde(default)]
    pub weight_angle: AngleDirection,
}

/// Angle in degrees folded into [0, 360), with −0 and 360-after-rounding as 0.
pub fn fold_deg(a: f64) -> f64 {
    let l = a.rem_euclid(360.0);
    if l >= 360.0 - 1e-9 || l.abs() < 1e-12 {
        0.0
    } else {
        l
    }
}

impl Conventions {
    /// Complex reading `D` (model convention) from an amplitude (SI, 0-pk) and a phase (deg).
    pub fn reading(&self, amp: f64, phase_deg: f64) -> C64 {
        let s = match self.phase {
            PhaseConvention::Lag => -1.0,
            PhaseConvention::Lead => 1.0,
        };
        C64::from_polar(amp, s * phase_deg.to_radians())
    }

    /// Phase angle (deg, 0–360) of a complex reading in this convention.
    pub fn reading_angle(&self, d: C64) -> f64 {
        if d.norm() == 0.0 {
            return 0.0;
        }
        let a = d.arg().to_degrees();
        fold_deg(match self.phase {
            PhaseConvention::Lag => -a,
            PhaseConvention::Lead => a,
        })
    }

    /// Complex weight `u` (kg·m, angle with rotation) from a magnitude and an angle (deg).
    pub fn weight(&self, mag: f64, angle_deg: f64) -> C64 {
        let s = match self.weight_angle {
            AngleDirection::AgainstRotation => -1.0,
            AngleDirection::WithRotation => 1.0,
        };
        C64::from_polar(mag, s * angle_deg.to_radians())
    }

    /// Angle (deg, 0–360) of a complex weight in this convention.
    pub fn weight_angle(&self, u: C64) -> f64 {
        if u.norm() == 0.0 {
            return 0.0;
        }
        let a = u.arg().to_degrees();
        fold_deg(match self.weight_angle {
            AngleDirection::AgainstRotation => -a,
            AngleDirection::WithRotation => a,
        })
    }

    /// Angle (deg) of an influence coefficient: the phase, in this convention, of the reading
    /// that a unit weight at 0° produces.
    pub fn coefficient_angle(&self, alpha: C64) -> f64 {
        self.reading_angle(alpha * self.weight(1.0, 0.0))
    }

    /// Complex influence coefficient from an amplitude (SI per kg·m) and the angle of
    /// [`Conventions::coefficient_angle`].
    pub fn coefficient(&self, amp: f64, angle_deg: f64) -> C64 {
        self.reading(amp, angle_deg) / self.weight(1.0, 0.0)
    }

    /// One-line statement of the conventions for reports.
    pub fn describe(&self) -> String {
        format!(
            "phase angles are {}; weight angles are measured from the reference mark {} rotation",
            match self.phase {
                PhaseConvention::Lag => "phase lag (against rotation, instrument convention)",
                PhaseConvention::Lead => "phase lead",
            },
            match self.weight_angle {
                AngleDirection::AgainstRotation => "against",
                AngleDirection::WithRotation => "with",
            }
        )
    }
}

/// A parsed `MAGNITUDE [UNIT] [KIND] [@ ANGLE]`.
#[derive(Debug, Clone, PartialEq)]
pub struct Polar {
    /// magnitude as written
    pub magnitude: f64,
    /// unit text as written (without the amplitude kind), if any
    pub unit: Option<String>,
    /// amplitude kind as written, if any
    pub kind: Option<Amplitude>,
    /// angle in degrees, `None` for an amplitude-only value
    pub angle_deg: Option<f64>,
}

/// Split a leading number off `s`: (number, rest).
fn split_number(s: &str) -> Option<(f64, &str)> {
    let b = s.as_bytes();
    let mut i = 0;
    if i < b.len() && (b[i] == b'+' || b[i] == b'-') {
        i += 1;
    }
    let start_digits = i;
    while i < b.len() && (b[i].is_ascii_digit() || b[i] == b'.') {
        i += 1;
    }
    if i == start_digits {
        return None;
    }
    if i < b.len() && (b[i] == b'e' || b[i] == b'E') {
        let mut j = i + 1;
        if j < b.len() && (b[j] == b'+' || b[j] == b'-') {
            j += 1;
        }
        let d = j;
        while j < b.len() && b[j].is_ascii_digit() {
            j += 1;
        }
        if j > d {
            i = j;
        }
    }
    s[..i].parse().ok().map(|v| (v, s[i..].trim()))
}

/// The amplitude kind of a token, if it is one.
pub fn amplitude_kind(token: &str) -> Option<Amplitude> {
    match token.to_ascii_lowercase().as_str() {
        "pp" | "pk-pk" | "p-p" | "pkpk" | "peak-peak" | "peak-to-peak" => Some(Amplitude::PeakPeak),
        "0-pk" | "0-p" | "pk" | "peak" | "0pk" | "zero-peak" => Some(Amplitude::ZeroPeak),
        "rms" => Some(Amplitude::Rms),
        _ => None,
    }
}

/// Largest |angle| accepted, degrees.
pub const MAX_ANGLE_DEG: f64 = 360.0;

/// Parse an angle: a number of degrees, optionally with `deg`, `°` or `rad`.
pub fn parse_angle_deg(field: &str, text: &str) -> Result<f64> {
    let t = text.trim();
    let Some((v, rest)) = split_number(t) else {
        return Err(BalanceError::invalid(
            field,
            format!("'{text}' is not an angle (expected degrees, e.g. \"238\" or \"45 deg\")"),
        ));
    };
    let deg = match rest {
        "" | "deg" | "°" | "degrees" => v,
        "rad" => v.to_degrees(),
        _ => {
            return Err(BalanceError::invalid(
                field,
                format!("'{text}': unknown angle unit '{rest}' (use deg or rad)"),
            ));
        }
    };
    if !deg.is_finite() || deg.abs() > MAX_ANGLE_DEG {
        return Err(BalanceError::invalid(
            field,
            format!(
                "angle {deg} deg in '{text}' is outside -360..360 deg; angles are degrees from the reference mark"
            ),
        ));
    }
    Ok(deg)
}

/// Parse `MAGNITUDE [UNIT] [KIND] [@ ANGLE]`.
pub fn parse_polar(field: &str, text: &str) -> Result<Polar> {
    let (left, angle) = match text.split_once('@') {
        Some((l, r)) => {
            if r.contains('@') {
                return Err(BalanceError::invalid(
                    field,
                    format!("'{text}' has more than one '@' (write MAGNITUDE@ANGLE)"),
                ));
            }
            // an angle error names the whole reading, not only its angle part
            let angle = parse_angle_deg(field, r).map_err(|e| match e {
                BalanceError::Invalid { field, message } => BalanceError::Invalid {
                    field,
                    message: message.replacen(&format!("'{r}'"), &format!("'{text}'"), 1),
                },
                other => other,
            })?;
            (l, Some(angle))
        }
        None => (text, None),
    };
    let l = left.trim();
    let Some((magnitude, rest)) = split_number(l) else {
        return Err(BalanceError::invalid(
            field,
            format!("'{text}' is not MAGNITUDE@ANGLE (e.g. \"1.96@238\", \"10 g@45\")"),
        ));
    };
    if !magnitude.is_finite() || magnitude < 0.0 {
        return Err(BalanceError::invalid(
            field,
            format!("magnitude {magnitude} in '{text}' must be a finite number >= 0"),
        ));
    }
    let mut unit = rest.to_string();
    let mut kind = None;
    if let Some((u, last)) = rest.rsplit_once(char::is_whitespace) {
        if let Some(k) = amplitude_kind(last) {
            kind = Some(k);
            unit = u.trim().to_string();
        }
    } else if let Some(k) = amplitude_kind(rest) {
        kind = Some(k);
        unit.clear();
    }
    Ok(Polar {
        magnitude,
        unit: (!unit.is_empty()).then_some(unit),
        kind,
        angle_deg: angle,
    })
}

/// What a vibration sensor measures.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum VibQuantity {
    /// displacement (m)
    Displacement,
    /// velocity (m/s)
    Velocity,
    /// acceleration (m/s²)
    Acceleration,
}

impl VibQuantity {
    /// Name in messages: "displacement", "velocity", "acceleration".
    pub fn name(self) -> &'static str {
        match self {
            VibQuantity::Displacement => "displacement",
            VibQuantity::Velocity => "velocity",
            VibQuantity::Acceleration => "acceleration",
        }
    }

    /// The name with its article: "a displacement", "a velocity", "an acceleration".
    pub fn with_article(self) -> &'static str {
        match self {
            VibQuantity::Displacement => "a displacement",
            VibQuantity::Velocity => "a velocity",
            VibQuantity::Acceleration => "an acceleration",
        }
    }

    /// SI unit
    pub fn si_unit(self) -> &'static str {
        match self {
            VibQuantity::Displacement => "m",
            VibQuantity::Velocity => "m/s",
            VibQuantity::Acceleration => "m/s^2",
        }
    }
}

/// Standard gravity, m/s² (an accelerometer's `g`).
pub const G_N: f64 = 9.80665;

/// A vibration unit with its amplitude kind, e.g. `um pp`, `mm/s rms`, `g pk`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct VibUnit {
    /// the text as written, normalised (`"um pk-pk"`)
    pub label: String,
    /// unit symbol (`"um"`)
    pub symbol: String,
    /// what it measures
    pub quantity: VibQuantity,
    /// SI value of one unit
    pub factor: f64,
    /// amplitude kind
    pub kind: Amplitude,
}

/// The quantity and SI factor of a vibration unit symbol (`um`, `mil`, `mm/s`, `in/s`,
/// `m/s^2`, `g`).
pub fn vib_symbol(field: &str, sym: &str) -> Result<(VibQuantity, f64)> {
    if sym == "g" || sym == "gn" {
        // an accelerometer's g (a sensor never reads a mass)
        return Ok((VibQuantity::Acceleration, G_N));
    }
    if sym.eq_ignore_ascii_case("ips") {
        // inches per second, as `signal` reads it (QA)
        return Ok((VibQuantity::Velocity, 0.0254));
    }
    for (q, vq) in [
        (Quantity::Length, VibQuantity::Displacement),
        (Quantity::Velocity, VibQuantity::Velocity),
        (Quantity::Acceleration, VibQuantity::Acceleration),
    ] {
        if let Ok(f) = units::parse(&format!("1 {sym}"), q) {
            return Ok((vq, f));
        }
    }
    Err(BalanceError::invalid(
        field,
        format!(
            "'{sym}' is not a vibration unit (displacement um, mil, mm; velocity mm/s, in/s, ips; acceleration m/s^2, g)"
        ),
    ))
}

/// Parse a sensor's units, e.g. `"um pp"`, `"mil pk-pk"`, `"mm/s rms"`, `"g pk"`. The
/// amplitude kind is required: a bare amplitude is ambiguous.
pub fn parse_vib_unit(field: &str, text: &str) -> Result<VibUnit> {
    let t = text.trim();
    let Some((sym, last)) = t.rsplit_once(char::is_whitespace) else {
        return Err(BalanceError::invalid(
            field,
            format!(
                "'{text}' needs a unit and an amplitude kind, e.g. \"um pp\", \"mil pk-pk\", \"mm/s rms\", \"g 0-pk\""
            ),
        ));
    };
    let Some(kind) = amplitude_kind(last) else {
        return Err(BalanceError::invalid(
            field,
            format!("'{last}' in '{text}' is not an amplitude kind (pp, 0-pk or rms)"),
        ));
    };
    let sym = sym.trim();
    let (quantity, factor) = vib_symbol(field, sym)?;
    Ok(VibUnit {
        label: format!("{sym} {}", kind.as_str()),
        symbol: sym.to_string(),
        quantity,
        factor,
        kind,
    })
}

impl VibUnit {
    /// SI 0-pk value of an amplitude in this unit.
    pub fn to_si(&self, v: f64) -> f64 {
        v * self.factor / self.kind.factor()
    }

    /// Value in this unit of an SI 0-pk amplitude.
    pub fn from_si(&self, v: f64) -> f64 {
        v * self.kind.factor() / self.factor
    }
}

/// A reading (amplitude, optional phase) of a sensor, converted to SI 0-pk. A unit written
/// with the value must measure the sensor's quantity; its amplitude kind defaults to the
/// sensor's.
pub fn reading_si(field: &str, p: &Polar, sensor: &VibUnit) -> Result<f64> {
    let (factor, kind) = match &p.unit {
        None => (sensor.factor, p.kind.unwrap_or(sensor.kind)),
        Some(u) => {
            let (q, f) = vib_symbol(field, u)?;
            if q != sensor.quantity {
                return Err(BalanceError::invalid(
                    field,
                    format!(
                        "inconsistent units: '{u}' is {} unit but the sensor measures {} in {}",
                        q.with_article(),
                        sensor.quantity.name(),
                        sensor.label
                    ),
                ));
            }
            (f, p.kind.unwrap_or(sensor.kind))
        }
    };
    Ok(p.magnitude * factor / kind.factor())
}

/// A weight magnitude: a mass (kg) at a radius, or an unbalance (kg·m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum WeightAmount {
    /// mass, kg (placed at the plane's radius)
    Mass(f64),
    /// unbalance m·r, kg·m
    Unbalance(f64),
}

/// Parse a weight magnitude with its unit: `"10 g"`, `"0.5 oz"`, `"360 g*mm"`, `"2 oz*in"`.
/// A bare number is refused (it could be a mass or an unbalance).
pub fn parse_weight_amount(
    field: &str,
    magnitude: f64,
    unit: Option<&str>,
) -> Result<WeightAmount> {
    let Some(u) = unit else {
        return Err(BalanceError::invalid(
            field,
            format!(
                "weight {magnitude} has no unit; give a mass (g, oz, kg) or an unbalance (g*mm, oz*in)"
            ),
        ));
    };
    if let Ok(f) = units::parse(&format!("1 {u}"), Quantity::Mass) {
        return Ok(WeightAmount::Mass(magnitude * f));
    }
    if let Ok(f) = units::parse(&format!("1 {u}"), Quantity::Unbalance) {
        return Ok(WeightAmount::Unbalance(magnitude * f));
    }
    Err(BalanceError::invalid(
        field,
        format!(
            "inconsistent units: '{u}' is neither a mass (g, oz, kg) nor an unbalance (g*mm, oz*in)"
        ),
    ))
}

impl WeightAmount {
    /// Unbalance in kg·m at radius `radius` (m; needed for a mass).
    pub fn unbalance(&self, field: &str, radius: Option<f64>) -> Result<f64> {
        match *self {
            WeightAmount::Unbalance(u) => Ok(u),
            WeightAmount::Mass(m) => match radius {
                Some(r) => Ok(m * r),
                None => Err(BalanceError::invalid(
                    field,
                    "a weight given as a mass needs the plane's radius (planes[].radius), or give it as an unbalance (g*mm)",
                )),
            },
        }
    }
}

/// Output unit of weight masses.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MassUnit {
    /// symbol, e.g. "g"
    pub symbol: String,
    /// kg per unit
    pub factor: f64,
}

impl MassUnit {
    /// Parse a mass unit symbol (`g`, `oz`, `kg`, `lb`).
    pub fn parse(field: &str, sym: &str) -> Result<Self> {
        let f = units::parse(&format!("1 {sym}"), Quantity::Mass).map_err(|_| {
            BalanceError::invalid(field, format!("'{sym}' is not a mass unit (g, oz, kg)"))
        })?;
        Ok(MassUnit {
            symbol: sym.to_string(),
            factor: f,
        })
    }
}

impl Default for MassUnit {
    fn default() -> Self {
        MassUnit {
            symbol: "g".into(),
            factor: 1e-3,
        }
    }
}

/// g·mm per kg·m.
pub const G_MM: f64 = 1e6;
/// g·mm per oz·in.
pub const G_MM_PER_OZ_IN: f64 = 28.349523125 * 25.4;

/// Solve the 3 × 3 system `a x = b` by Cramer's rule (the normal equations of the
/// three-parameter fits of the single-plane and residual-unbalance methods); `None` when `a`
/// is singular to 1e-12 of its scale.
pub(crate) fn solve3(a: [[f64; 3]; 3], b: [f64; 3]) -> Option<[f64; 3]> {
    let det = |m: &[[f64; 3]; 3]| {
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    };
    let d = det(&a);
    let scale = a
        .iter()
        .flatten()
        .map(|v| v.abs())
        .fold(0.0, f64::max)
        .powi(3);
    if d.abs() <= 1e-12 * scale || scale == 0.0 {
        return None;
    }
    let mut x = [0.0; 3];
    for (c, xc) in x.iter_mut().enumerate() {
        let mut m = a;
        for r in 0..3 {
            m[r][c] = b[r];
        }
        *xc = det(&m) / d;
    }
    Some(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn notation() {
        let p = parse_polar("x", "1.96@238").unwrap();
        assert_eq!(
            (p.magnitude, p.angle_deg, p.unit, p.kind),
            (1.96, Some(238.0), None, None)
        );
        let p = parse_polar("x", "2.5 mil pp@120").unwrap();
        assert_eq!(p.unit.as_deref(), Some("mil"));
        assert_eq!(p.kind, Some(Amplitude::PeakPeak));
        let p = parse_polar("x", " 10 g @ 45 deg").unwrap();
        assert_eq!(
            (p.magnitude, p.unit.as_deref(), p.angle_deg),
            (10.0, Some("g"), Some(45.0))
        );
        let p = parse_polar("x", "3.1 mm/s rms@-30").unwrap();
        assert_eq!(p.angle_deg, Some(-30.0));
        assert_eq!(parse_polar("x", "7").unwrap().angle_deg, None);
        assert!(
            parse_polar("x", "1@400")
                .unwrap_err()
                .to_string()
                .contains("outside")
        );
        assert!(parse_polar("x", "-1@40").is_err());
        assert!(parse_polar("x", "abc@40").is_err());
        assert!(parse_polar("x", "1@2@3").is_err());
        assert!(parse_polar("x", "1@nan").is_err());
    }

    /// Round trips and the sign of each convention: lag means D = A e^{−iφ}; against rotation
    /// means u = m e^{−iθ}.
    #[test]
    fn conventions() {
        let c = Conventions::default();
        let d = c.reading(2.0, 90.0);
        assert!((d - C64::new(0.0, -2.0)).norm() < 1e-15);
        assert!((c.reading_angle(d) - 90.0).abs() < 1e-12);
        let u = c.weight(1.0, 90.0);
        assert!((u - C64::new(0.0, -1.0)).norm() < 1e-15);
        assert!((c.weight_angle(u) - 90.0).abs() < 1e-12);
        let w = Conventions {
            phase: PhaseConvention::Lead,
            weight_angle: AngleDirection::WithRotation,
        };
        assert!((w.reading(1.0, 30.0) - C64::from_polar(1.0, 30f64.to_radians())).norm() < 1e-15);
        assert!((w.weight_angle(w.weight(3.0, 300.0)) - 300.0).abs() < 1e-9);
        // coefficient angle: phase of the reading of a unit weight at 0°
        let a = c.coefficient(5.0, 123.0);
        assert!((c.coefficient_angle(a) - 123.0).abs() < 1e-9);
    }

    #[test]
    fn units() {
        let u = parse_vib_unit("s", "um pp").unwrap();
        assert_eq!(u.quantity, VibQuantity::Displacement);
        assert!((u.to_si(50.0) - 25e-6).abs() < 1e-18);
        let u = parse_vib_unit("s", "mil pk-pk").unwrap();
        assert!((u.to_si(1.0) - 12.7e-6).abs() < 1e-18);
        // ips is in/s
        let (q, f) = vib_symbol("s", "ips").unwrap();
        assert_eq!((q, f), (VibQuantity::Velocity, 0.0254));
        let v = parse_vib_unit("s", "mm/s rms").unwrap();
        assert_eq!(v.quantity, VibQuantity::Velocity);
        assert!((v.to_si(1.0) - 1e-3 * 2f64.sqrt()).abs() < 1e-15);
        let g = parse_vib_unit("s", "g 0-pk").unwrap();
        assert_eq!(g.quantity, VibQuantity::Acceleration);
        assert!(parse_vib_unit("s", "um").is_err());
        assert!(parse_vib_unit("s", "kg pp").is_err());
        // a reading in mm/s for a displacement sensor is inconsistent
        let p = parse_polar("r", "3 mm/s@10").unwrap();
        let e = reading_si("r", &p, &parse_vib_unit("s", "um pp").unwrap()).unwrap_err();
        assert!(e.to_string().contains("inconsistent units"), "{e}");
        // mil written with a displacement sensor in um: converted
        let p = parse_polar("r", "1 mil pp@10").unwrap();
        let x = reading_si("r", &p, &parse_vib_unit("s", "um 0-pk").unwrap()).unwrap();
        assert!((x - 12.7e-6).abs() < 1e-18);
        assert!(matches!(
            parse_weight_amount("w", 10.0, Some("g")).unwrap(),
            WeightAmount::Mass(m) if (m - 0.01).abs() < 1e-15
        ));
        assert!(matches!(
            parse_weight_amount("w", 1.0, Some("oz*in")).unwrap(),
            WeightAmount::Unbalance(u) if (u * G_MM - G_MM_PER_OZ_IN).abs() < 1e-9
        ));
        assert!(parse_weight_amount("w", 1.0, None).is_err());
        assert!(parse_weight_amount("w", 1.0, Some("mm")).is_err());
    }
}

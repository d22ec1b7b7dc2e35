//! Severity of each measurement point against the standards (rotorlab-standards) and
//! user-defined limit tables.
//!
//! Every [`Assessment`] names the standard, its edition, the criterion, the value with its units
//! and the zone. A value **equal to a boundary belongs to the higher zone**. When a standard
//! cannot be applied (machine group or support not given or not defined, speed outside the
//! standard's range, units of the channel unknown), the assessment is kept with the zone
//! `not_assessed` and the reason, instead of being dropped or guessed.

use crate::error::{DiagnoseError, Result};
use rotorlab_signal::units::{EngUnit, Kind};
use rotorlab_standards::{api610, api617, iso20816};
use serde::{Deserialize, Serialize};

/// The zone value of an assessment that could not be made.
pub const NOT_ASSESSED: &str = "not_assessed";
/// The zone value of a limit (API) that is met: the value is below it.
pub const WITHIN_LIMIT: &str = "within_limit";
/// The zone value of a limit (API) that is reached or exceeded.
pub const ABOVE_LIMIT: &str = "above_limit";

/// The measured quantity a criterion grades.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Measure {
    /// broadband housing velocity, RMS
    VelocityRms,
    /// the largest discrete line of the velocity spectrum, RMS
    DiscreteVelocityRms,
    /// broadband housing displacement, RMS
    DisplacementRms,
    /// shaft relative displacement, peak-to-peak
    DisplacementPkPk,
    /// broadband acceleration, RMS
    AccelerationRms,
}

impl Measure {
    /// The physical kind of the quantity.
    pub fn kind(self) -> Kind {
        match self {
            Measure::VelocityRms | Measure::DiscreteVelocityRms => Kind::Velocity,
            Measure::DisplacementRms | Measure::DisplacementPkPk => Kind::Displacement,
            Measure::AccelerationRms => Kind::Acceleration,
        }
    }

    /// The unit rotorlab reports it in (`mm/s`, `um`, `m/s^2`).
    pub fn report_unit(self) -> &'static str {
        match self {
            Measure::VelocityRms | Measure::DiscreteVelocityRms => "mm/s",
            Measure::DisplacementRms | Measure::DisplacementPkPk => "um",
            Measure::AccelerationRms => "m/s^2",
        }
    }

    /// The amplitude convention of the quantity.
    pub fn convention(self) -> &'static str {
        match self {
            Measure::DisplacementPkPk => "pk-pk",
            _ => "rms",
        }
    }
}

/// The broadband levels of one record, in the units rotorlab reports them. `None`: not measured
/// (wrong transducer kind) or not known (channel units unknown).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct Levels {
    /// broadband velocity RMS in `velocity_band_hz`, mm/s
    pub velocity_rms_mm_s: Option<f64>,
    /// band of the velocity level, Hz
    pub velocity_band_hz: Option<(f64, f64)>,
    /// the largest line of the velocity spectrum in the band: (frequency Hz, mm/s RMS)
    pub max_discrete_mm_s: Option<(f64, f64)>,
    /// broadband displacement RMS in the same band, µm
    pub displacement_rms_um: Option<f64>,
    /// peak-to-peak displacement of the record (shaft probes), µm
    pub displacement_pk_pk_um: Option<f64>,
    /// broadband acceleration RMS (whole record), m/s²
    pub acceleration_rms_m_s2: Option<f64>,
}

impl Levels {
    /// The value of a measure, in [`Measure::report_unit`].
    pub fn get(&self, m: Measure) -> Option<f64> {
        match m {
            Measure::VelocityRms => self.velocity_rms_mm_s,
            Measure::DiscreteVelocityRms => self.max_discrete_mm_s.map(|p| p.1),
            Measure::DisplacementRms => self.displacement_rms_um,
            Measure::DisplacementPkPk => self.displacement_pk_pk_um,
            Measure::AccelerationRms => self.acceleration_rms_m_s2,
        }
    }
}

/// One severity assessment of one point.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Assessment {
    /// measurement point
    pub point: String,
    /// standard, e.g. `ISO 20816-3`, `API 610`, or `user: NAME` for a limit table
    pub standard: String,
    /// edition and provenance note
    pub edition: String,
    /// what is graded, e.g. `broadband velocity 10–1000 Hz, group 2, rigid support`
    pub criterion: String,
    /// the graded quantity
    pub measure: Measure,
    /// the value, in `units` (`None` when it could not be measured)
    pub value: Option<f64>,
    /// unit of `value` and `boundaries`
    pub units: String,
    /// amplitude convention of `value` (`rms`, `pk-pk`)
    pub convention: String,
    /// `A` … `D` (ISO zones), a user table's zone label, `within_limit` / `above_limit` (API
    /// limits), or `not_assessed`
    pub zone: String,
    /// the boundaries between the zones (or the single limit), ascending, in `units`
    pub boundaries: Vec<f64>,
    /// the zone names in order (one more than the boundaries)
    pub zone_names: Vec<String>,
    /// why the point was not assessed
    pub reason: Option<String>,
    /// the rank of the zone among `zone_names` (0 = best); `None` when not assessed
    pub rank: Option<usize>,
}

impl Assessment {
    /// Whether the zone is the worst or second-worst of a four-zone scale (C or D), or a
    /// limit is exceeded.
    pub fn is_alarming(&self) -> bool {
        match self.rank {
            Some(r) => {
                let n = self.zone_names.len();
                (n >= 4 && r >= n - 2) || (n == 2 && r == 1) || (n == 3 && r == 2)
            }
            None => false,
        }
    }
}

/// The index of the zone of `value` between ascending `boundaries`: the number of boundaries
/// ≤ value (equal belongs to the higher zone). Value and boundaries are compared at
/// [`ZONE_DIGITS`] significant digits, so that the round-off of a computed level
/// (4.499999999999994 mm/s for 4.5) does not put it below the boundary it equals (QA: printed
/// 4.500 and graded C under "a value equal to a boundary belongs to the higher zone").
pub fn zone_index(value: f64, boundaries: &[f64]) -> usize {
    let v = round_significant(value, ZONE_DIGITS);
    boundaries
        .iter()
        .filter(|b| v >= round_significant(**b, ZONE_DIGITS))
        .count()
}

/// Significant digits at which values meet zone boundaries (far below any measurement's
/// precision, far above floating-point round-off).
pub const ZONE_DIGITS: usize = 9;

pub use rotorlab_core::units::round_significant;

#[cfg(test)]
mod zone_tests {
    use super::*;

    /// Round-off below a boundary belongs to the boundary (4.499999999999994 → zone of 4.5);
    /// a real difference of 1e-6 does not.
    #[test]
    fn round_off_at_a_boundary() {
        let b = [2.8, 4.5];
        assert_eq!(zone_index(4.499999999999994, &b), 2);
        assert_eq!(zone_index(4.5, &b), 2);
        assert_eq!(zone_index(4.499999, &b), 1);
        assert_eq!(zone_index(2.7999999999999994, &b), 1);
        assert_eq!(zone_index(0.0, &b), 0);
    }
}

fn letters() -> Vec<String> {
    ["A", "B", "C", "D"].iter().map(|s| s.to_string()).collect()
}

fn limit_names() -> Vec<String> {
    vec![WITHIN_LIMIT.into(), ABOVE_LIMIT.into()]
}

struct Spec<'a> {
    point: &'a str,
    standard: &'a str,
    edition: &'a str,
    criterion: String,
    measure: Measure,
    units: &'a str,
}

fn graded(s: Spec, value: Option<f64>, boundaries: Vec<f64>, names: Vec<String>) -> Assessment {
    let (zone, reason, rank) = match value {
        Some(v) if v.is_finite() => {
            let i = zone_index(v, &boundaries);
            (names[i].clone(), None, Some(i))
        }
        _ => (
            NOT_ASSESSED.to_string(),
            Some(format!(
                "no {} value: the channel does not measure {} in known units",
                s.measure.convention(),
                match s.measure.kind() {
                    Kind::Velocity => "velocity",
                    Kind::Displacement => "displacement",
                    _ => "acceleration",
                }
            )),
            None,
        ),
    };
    assessment(s, value, zone, boundaries, names, reason, rank)
}

fn not_assessed(s: Spec, value: Option<f64>, reason: String) -> Assessment {
    assessment(
        s,
        value,
        NOT_ASSESSED.into(),
        Vec::new(),
        Vec::new(),
        Some(reason),
        None,
    )
}

/// The assessment of one spec: its identity fields and the zone found.
fn assessment(
    s: Spec,
    value: Option<f64>,
    zone: String,
    boundaries: Vec<f64>,
    zone_names: Vec<String>,
    reason: Option<String>,
    rank: Option<usize>,
) -> Assessment {
    Assessment {
        point: s.point.into(),
        standard: s.standard.into(),
        edition: s.edition.into(),
        criterion: s.criterion,
        measure: s.measure,
        value,
        units: s.units.into(),
        convention: s.measure.convention().into(),
        zone,
        boundaries,
        zone_names,
        reason,
        rank,
    }
}

/// ISO 20816-3 housing vibration: the velocity criterion, and below 600 rpm the displacement
/// criterion too. `group` and `support` carry the reason when they are not defined.
pub fn iso20816_3(
    point: &str,
    levels: &Levels,
    speed_rpm: f64,
    group: std::result::Result<iso20816::Group, String>,
    support: std::result::Result<iso20816::Support, String>,
) -> Vec<Assessment> {
    let spec = |m: Measure, criterion: String| Spec {
        point,
        standard: "ISO 20816-3",
        edition: iso20816::EDITION_20816_3,
        criterion,
        measure: m,
        units: m.report_unit(),
    };
    let app = match iso20816::applicability(speed_rpm) {
        Ok(a) => a,
        Err(r) => {
            return vec![not_assessed(
                spec(Measure::VelocityRms, "broadband velocity".into()),
                levels.velocity_rms_mm_s,
                r,
            )];
        }
    };
    let (g, s) = match (group, support) {
        (Ok(g), Ok(s)) => (g, s),
        (g, s) => {
            let mut why = Vec::new();
            if let Err(e) = g {
                why.push(e);
            }
            if let Err(e) = s {
                why.push(e);
            }
            return vec![not_assessed(
                spec(Measure::VelocityRms, "broadband velocity 10–1000 Hz".into()),
                levels.velocity_rms_mm_s,
                why.join("; "),
            )];
        }
    };
    let (lo, hi) = app.band_hz;
    let what = format!("group {}, {} support", g.number(), s.name());
    let mut out = vec![graded(
        spec(
            Measure::VelocityRms,
            format!(
                "broadband velocity {}–{} Hz, {what}",
                round_significant(lo, 6),
                round_significant(hi, 6)
            ),
        ),
        levels.velocity_rms_mm_s,
        iso20816::velocity_boundaries_mm_s(g, s).to_vec(),
        letters(),
    )];
    if app.displacement {
        out.push(graded(
            spec(
                Measure::DisplacementRms,
                format!(
                    "broadband displacement {}–{} Hz (machines at 120–600 rpm), {what}",
                    round_significant(lo, 6),
                    round_significant(hi, 6)
                ),
            ),
            levels.displacement_rms_um,
            iso20816::displacement_boundaries_um(g, s).to_vec(),
            letters(),
        ));
    }
    out
}

/// ISO 10816-1 Annex B general guidance for a machine class.
pub fn iso10816_1(point: &str, levels: &Levels, class: iso20816::Class) -> Assessment {
    graded(
        Spec {
            point,
            standard: "ISO 10816-1",
            edition: iso20816::EDITION_10816_1,
            criterion: format!("broadband velocity 10–1000 Hz, class {}", class.name()),
            measure: Measure::VelocityRms,
            units: "mm/s",
        },
        levels.velocity_rms_mm_s,
        iso20816::class_boundaries_mm_s(class).to_vec(),
        letters(),
    )
}

/// ISO 7919-3 shaft relative displacement (pk-pk) against the speed-dependent curves.
pub fn iso7919_3(point: &str, levels: &Levels, speed_rpm: f64) -> Assessment {
    let spec = Spec {
        point,
        standard: "ISO 7919-3",
        edition: iso20816::EDITION_7919_3,
        criterion: format!("shaft relative displacement at {speed_rpm:.0} rpm"),
        measure: Measure::DisplacementPkPk,
        units: "um",
    };
    match iso20816::shaft_boundaries_um_pp(speed_rpm) {
        Ok(b) => graded(spec, levels.displacement_pk_pk_um, b.to_vec(), letters()),
        Err(r) => not_assessed(spec, levels.displacement_pk_pk_um, r),
    }
}

/// API 617 mechanical-test shaft vibration limit A_vl = min(25.4, 25.4 √(12000/N)) µm pk-pk at
/// the maximum continuous speed N.
pub fn api617_shaft(point: &str, levels: &Levels, mcs_rpm: f64) -> Result<Assessment> {
    let avl = api617::vibration_limit_um(mcs_rpm)?;
    Ok(graded(
        Spec {
            point,
            standard: "API 617",
            edition: api617::EDITION,
            criterion: format!(
                "shaft relative displacement, A_vl at the maximum continuous speed {mcs_rpm:.0} rpm"
            ),
            measure: Measure::DisplacementPkPk,
            units: "um",
        },
        levels.displacement_pk_pk_um,
        vec![avl],
        limit_names(),
    ))
}

/// API 610 bearing-housing limits: overall and the largest discrete line.
pub fn api610_housing(
    point: &str,
    levels: &Levels,
    speed_rpm: f64,
    power_per_stage_w: Option<f64>,
    region: api610::Region,
) -> Result<Vec<Assessment>> {
    let spec = |m: Measure, c: String| Spec {
        point,
        standard: "API 610",
        edition: api610::EDITION,
        criterion: c,
        measure: m,
        units: "mm/s",
    };
    let region_name = match region {
        api610::Region::Preferred => "inside the preferred operating region",
        api610::Region::Allowable => "in the allowable region outside the preferred one (× 1.3)",
    };
    let Some(p) = power_per_stage_w else {
        return Ok(vec![not_assessed(
            spec(Measure::VelocityRms, "bearing-housing velocity".into()),
            levels.velocity_rms_mm_s,
            "API 610 limits depend on the power per stage: give machine.power (and machine.stages)"
                .into(),
        )]);
    };
    let l = api610::housing_limits(speed_rpm, p, region)?;
    Ok(vec![
        graded(
            spec(
                Measure::VelocityRms,
                format!("overall bearing-housing velocity, {region_name}"),
            ),
            levels.velocity_rms_mm_s,
            vec![l.overall_mm_s],
            limit_names(),
        ),
        graded(
            spec(
                Measure::DiscreteVelocityRms,
                format!(
                    "largest discrete line{}, {region_name}",
                    levels
                        .max_discrete_mm_s
                        .map(|(f, _)| format!(" (at {f:.1} Hz)"))
                        .unwrap_or_default()
                ),
            ),
            levels.max_discrete_mm_s.map(|p| p.1),
            vec![l.discrete_mm_s],
            limit_names(),
        ),
    ])
}

/// A company or vendor limit table (`[[limits]]` in a case file).
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct LimitTable {
    /// name, reported as `user: NAME`
    pub name: String,
    /// the graded quantity
    pub measure: Measure,
    /// unit of the boundaries, e.g. `mm/s`, `in/s`, `um`, `mil`, `g`
    pub units: String,
    /// ascending boundaries between the zones
    pub boundaries: Vec<f64>,
    /// zone names, one more than the boundaries (default A, B, C, D for three boundaries;
    /// `within_limit`, `above_limit` for one)
    #[serde(default)]
    pub zones: Option<Vec<String>>,
    /// points it applies to (default: all)
    #[serde(default)]
    pub points: Option<Vec<String>>,
    /// where the numbers come from
    #[serde(default)]
    pub source: Option<String>,
}

impl LimitTable {
    /// Check the table: boundaries finite, positive, strictly ascending; zone names matching;
    /// units of the measure's kind. Returns the factor from the report unit to the table's unit.
    pub fn check(&self, field: &str) -> Result<f64> {
        if self.boundaries.is_empty()
            || self.boundaries.iter().any(|b| !(b.is_finite() && *b > 0.0))
            || self.boundaries.windows(2).any(|w| !(w[1] > w[0]))
        {
            return Err(DiagnoseError::invalid(
                format!("{field}.boundaries"),
                format!(
                    "{:?} must be one or more positive numbers in strictly ascending order",
                    self.boundaries
                ),
            ));
        }
        let n = self.zone_names().len();
        if n != self.boundaries.len() + 1 {
            return Err(DiagnoseError::invalid(
                format!("{field}.zones"),
                format!(
                    "{} zone names for {} boundaries: give one more name than boundaries",
                    n,
                    self.boundaries.len()
                ),
            ));
        }
        let u = EngUnit::parse(&self.units)
            .map_err(|e| DiagnoseError::invalid(format!("{field}.units"), e.to_string()))?;
        if u.kind != self.measure.kind() {
            return Err(DiagnoseError::invalid(
                format!("{field}.units"),
                format!(
                    "'{}' is not a unit of {:?} (the table grades {:?})",
                    self.units,
                    self.measure.kind(),
                    self.measure
                ),
            ));
        }
        let report = EngUnit::parse(self.measure.report_unit()).expect("known unit");
        Ok(report.factor_to(&u)?)
    }

    fn zone_names(&self) -> Vec<String> {
        match (&self.zones, self.boundaries.len()) {
            (Some(z), _) => z.clone(),
            (None, 1) => limit_names(),
            (None, 3) => letters(),
            (None, n) => (0..=n).map(|i| format!("zone {}", i + 1)).collect(),
        }
    }

    /// Whether the table applies to a point.
    pub fn applies_to(&self, point: &str) -> bool {
        self.points
            .as_ref()
            .is_none_or(|p| p.iter().any(|x| x == point))
    }

    /// Grade a point's levels.
    pub fn assess(&self, point: &str, levels: &Levels, field: &str) -> Result<Assessment> {
        let f = self.check(field)?;
        let standard = format!("user: {}", self.name);
        let edition = self
            .source
            .clone()
            .unwrap_or_else(|| "user-defined limit table".into());
        Ok(graded(
            Spec {
                point,
                standard: &standard,
                edition: &edition,
                criterion: format!("{:?} limits of '{}'", self.measure, self.name),
                measure: self.measure,
                units: &self.units,
            },
            levels.get(self.measure).map(|v| v * f),
            self.boundaries.clone(),
            self.zone_names(),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use iso20816::{Group, Support};

    fn lv(v: f64) -> Levels {
        Levels {
            velocity_rms_mm_s: Some(v),
            velocity_band_hz: Some((10.0, 1000.0)),
            max_discrete_mm_s: Some((24.0, v * 0.8)),
            displacement_rms_um: Some(30.0),
            ..Levels::default()
        }
    }

    /// Zones through the assessment layer on both sides of each ISO 20816-3 boundary (group 2,
    /// flexible: 2.3/4.5/7.1 mm/s), the 120–600 rpm displacement criterion, and "not assessed"
    /// with the reason for an undefined group, a missing support and a speed outside the range.
    #[test]
    fn iso20816_assessments() {
        for (v, z) in [
            (2.2999, "A"),
            (2.3, "B"),
            (4.4999, "B"),
            (4.5, "C"),
            (7.0999, "C"),
            (7.1, "D"),
        ] {
            let a = iso20816_3(
                "p",
                &lv(v),
                1480.0,
                Ok(Group::Group2),
                Ok(Support::Flexible),
            );
            assert_eq!(a.len(), 1);
            assert_eq!(a[0].zone, z, "{v}");
            assert_eq!(a[0].units, "mm/s");
        }
        let slow = iso20816_3("p", &lv(1.0), 500.0, Ok(Group::Group1), Ok(Support::Rigid));
        assert_eq!(slow.len(), 2);
        assert_eq!(slow[1].measure, Measure::DisplacementRms);
        assert_eq!(slow[1].zone, "B"); // 30 µm between 29 and 57
        let g = iso20816_3(
            "p",
            &lv(1.0),
            1480.0,
            Group::from_number(3),
            Ok(Support::Rigid),
        );
        assert_eq!(g[0].zone, NOT_ASSESSED);
        assert!(
            g[0].reason
                .as_ref()
                .unwrap()
                .contains("group 3 is not defined")
        );
        let s = iso20816_3(
            "p",
            &lv(1.0),
            1480.0,
            Ok(Group::Group1),
            Err("no support given".into()),
        );
        assert!(s[0].reason.as_ref().unwrap().contains("no support"));
        let n = iso20816_3("p", &lv(1.0), 60.0, Ok(Group::Group1), Ok(Support::Rigid));
        assert!(n[0].reason.as_ref().unwrap().contains("120–30 000"));
        let none = iso20816_3(
            "p",
            &Levels::default(),
            1480.0,
            Ok(Group::Group1),
            Ok(Support::Rigid),
        );
        assert_eq!(none[0].zone, NOT_ASSESSED);
    }

    /// API 610 through the assessment layer: 2.9999 within, 3.0 above (overall); discrete
    /// 0.8·v against 2.0; no power → not assessed.
    #[test]
    fn api610_assessments() {
        let a = api610_housing(
            "p",
            &lv(2.9999),
            2980.0,
            Some(100e3),
            api610::Region::Preferred,
        )
        .unwrap();
        assert_eq!(a[0].zone, WITHIN_LIMIT);
        assert_eq!(a[1].zone, ABOVE_LIMIT); // 2.4 ≥ 2.0
        let b = api610_housing(
            "p",
            &lv(3.0),
            2980.0,
            Some(100e3),
            api610::Region::Preferred,
        )
        .unwrap();
        assert_eq!(b[0].zone, ABOVE_LIMIT);
        assert!(b[0].is_alarming());
        let c = api610_housing(
            "p",
            &lv(3.8),
            2980.0,
            Some(100e3),
            api610::Region::Allowable,
        )
        .unwrap();
        assert_eq!(c[0].zone, WITHIN_LIMIT);
        let d = api610_housing("p", &lv(1.0), 2980.0, None, api610::Region::Preferred).unwrap();
        assert!(d[0].reason.as_ref().unwrap().contains("power"));
    }

    /// User tables: unit conversion (0.1 in/s = 2.54 mm/s), custom zone names, bad tables.
    #[test]
    fn user_tables() {
        let t = LimitTable {
            name: "vendor".into(),
            measure: Measure::VelocityRms,
            units: "in/s".into(),
            boundaries: vec![0.1, 0.2],
            zones: Some(vec!["good".into(), "alert".into(), "danger".into()]),
            points: None,
            source: None,
        };
        let a = t.assess("p", &lv(2.54), "limits[0]").unwrap();
        assert!((a.value.unwrap() - 0.1).abs() < 1e-12);
        assert_eq!(a.zone, "alert"); // equal to the boundary: the higher zone
        assert_eq!(t.assess("p", &lv(2.53), "limits[0]").unwrap().zone, "good");
        let mut bad = t.clone();
        bad.boundaries = vec![0.2, 0.1];
        assert!(
            bad.check("limits[0]")
                .unwrap_err()
                .to_string()
                .contains("ascending")
        );
        let mut bad = t.clone();
        bad.units = "um".into();
        assert!(
            bad.check("limits[0]")
                .unwrap_err()
                .to_string()
                .contains("not a unit")
        );
        let mut bad = t;
        bad.zones = Some(vec!["x".into()]);
        assert!(bad.check("limits[0]").is_err());
    }

    /// API 617 A_vl at 12000 rpm is 25.4 µm, so 25.4 is above the limit; ISO 7919-3 at 3600 rpm.
    #[test]
    fn shaft_limits() {
        let l = Levels {
            displacement_pk_pk_um: Some(25.4),
            ..Levels::default()
        };
        assert_eq!(api617_shaft("p", &l, 12000.0).unwrap().zone, ABOVE_LIMIT);
        let l = Levels {
            displacement_pk_pk_um: Some(79.9),
            ..Levels::default()
        };
        assert_eq!(iso7919_3("p", &l, 3600.0).zone, "A");
        assert_eq!(iso7919_3("p", &l, 500.0).zone, NOT_ASSESSED);
    }
}

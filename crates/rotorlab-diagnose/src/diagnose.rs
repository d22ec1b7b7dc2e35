//! The whole diagnosis of a case: read the records, extract the features, assess the severity,
//! relate the points, run the rules, rank the findings ([`Diagnosis`]). The one-record shortcut
//! ([`RecordRequest`]) builds a one-point case.

use crate::case::{
    Bearing, BearingType, Case, Direction, Machine, MachineType, Point, Record, Sensor, Source,
    SpeedSpec, StandardChoice,
};
use crate::error::{DiagnoseError, Result};
use crate::features::{self, BearingLines, Component, RecordFeatures, RecordSetup, Transducer};
use crate::frequencies::{self, BearingGeometry};
use crate::rules::{
    self, AxialRatio, BaselineChange, CouplingPhase, Evidence, Finding, HvPair, MachineInfo,
    OrbitShape, Outcome, PointData, REPORT_MIN, Relations, SubsyncTracking, fold_deg, ramp,
    ramp_log,
};
use crate::severity::{self, Assessment};
use num_complex::Complex64;
use rotorlab_core::Warning;
use rotorlab_signal::io::{self, ReadOptions};
use rotorlab_signal::orbit::{OrbitOptions, ProbePair, orbit};
use rotorlab_signal::order::{AngleModel, Edge, KeyphasorOptions, Tacho};
use rotorlab_signal::spectrum::{Averaging, Correction, Spectrum};
use rotorlab_signal::units::Kind;
use rotorlab_signal::{EngUnit, Signal};
use rotorlab_standards::{api610, iso20816};
use serde::Serialize;
use std::f64::consts::PI;
use std::path::{Path, PathBuf};

/// A fault rule that could not be applied.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NotAssessed {
    /// fault name
    pub fault: String,
    /// why
    pub reason: String,
}

/// A fault rule that was applied and found (almost) nothing.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RuledOut {
    /// fault name
    pub fault: String,
    /// its confidence (below the reporting threshold)
    pub confidence: f64,
    /// the main reason
    pub reason: String,
}

/// One point in the report.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PointReport {
    /// name
    pub name: String,
    /// location
    pub location: String,
    /// direction
    pub direction: Direction,
    /// transducer
    pub sensor: Sensor,
    /// the current record (index into `records`)
    pub current: usize,
    /// the baseline record
    pub baseline: Option<usize>,
    /// how significant the level is for mechanical faults (0 … 1), `None` if levels unknown
    pub significance: Option<f64>,
    /// how the significance was judged
    pub significance_note: String,
    /// features per record
    pub records: Vec<RecordFeatures>,
    /// the component frequencies looked for at this point (current record's speed)
    pub fault_frequencies: Vec<Component>,
}

/// The diagnosis of a case.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Diagnosis {
    /// title
    pub title: String,
    /// the machine
    pub machine: Machine,
    /// the bearings (with geometry and defect multiples)
    pub bearings: Vec<BearingReport>,
    /// one line: the main conclusion
    pub summary: String,
    /// findings at or above the reporting threshold, by confidence (the score), highest first
    pub faults: Vec<Finding>,
    /// rules applied that found nothing significant
    pub ruled_out: Vec<RuledOut>,
    /// rules that could not be applied, with the reason
    pub not_assessed: Vec<NotAssessed>,
    /// severity assessments of every point
    pub severity: Vec<Assessment>,
    /// the points with their features
    pub points: Vec<PointReport>,
    /// relations across points and records
    pub relations: Relations,
    /// notes
    pub warnings: Vec<Warning>,
}

/// A bearing in the report.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BearingReport {
    /// name
    pub name: String,
    /// type
    pub kind: BearingType,
    /// catalogue designation
    pub catalogue: Option<String>,
    /// source of the catalogue geometry
    pub source: Option<String>,
    /// geometry
    pub geometry: Option<BearingGeometry>,
    /// defect frequencies as multiples of its shaft speed
    pub multiples: Option<frequencies::BearingMultiples>,
}

struct Loaded {
    signal: Option<Signal>,
    spectrum: Option<Spectrum>,
    path: PathBuf,
    keyphasor: Option<AngleModel>,
    speed_rpm: f64,
    speed_source: String,
}

/// The point's transducer against the record's unit. A proximity probe measures
/// displacement, and a velocity pickup cannot deliver acceleration: those mismatches are
/// errors (a casing record graded against shaft limits, or the reverse). A casing record in a
/// unit other than its transducer's — an accelerometer exported as velocity by the data
/// collector — is accepted with the warning `sensor_unit_differs`: such a record was
/// integrated, and the envelope analysis needs the acceleration.
fn check_sensor(point: &str, sensor: Sensor, l: &Loaded) -> Result<Option<Warning>> {
    let (kind, unit) = match (&l.signal, &l.spectrum) {
        (Some(s), _) => (s.meta.unit.kind, s.meta.unit.symbol.clone()),
        (None, Some(sp)) => match EngUnit::parse(&sp.units) {
            Ok(u) => (u.kind, u.symbol),
            Err(_) => return Ok(None),
        },
        (None, None) => return Ok(None),
    };
    let own = sensor_kind(sensor);
    if !matches!(
        kind,
        Kind::Acceleration | Kind::Velocity | Kind::Displacement
    ) || kind == own
    {
        return Ok(None);
    }
    let name = match sensor {
        Sensor::Accelerometer => "an accelerometer",
        Sensor::Velocity => "a velocity pickup",
        Sensor::Proximity => "a proximity probe",
    };
    let refused =
        sensor == Sensor::Proximity || (sensor == Sensor::Velocity && kind == Kind::Acceleration);
    if refused {
        return Err(DiagnoseError::invalid(
            format!("{point}.sensor"),
            format!(
                "the record is in {unit} ({kind:?}), which {name} does not measure: give the sensor that made the record (a proximity probe measures displacement, µm or mil)"
            ),
        ));
    }
    Ok(Some(Warning::new(
        "sensor_unit_differs",
        format!(
            "{point}: the record is in {unit} ({kind:?}) but the sensor is {name}: it was converted by the acquisition; the envelope analysis of bearing defects needs the acceleration and is not made"
        ),
    )))
}

fn rpm_of_file(sig: &Signal) -> Option<f64> {
    sig.meta.file_rpm.filter(|r| r.is_finite() && *r > 0.0)
}

fn read_spectrum_csv(path: &Path) -> Result<(Vec<f64>, Vec<f64>)> {
    let text = std::fs::read_to_string(path).map_err(|e| DiagnoseError::Io {
        path: path.to_path_buf(),
        source: e,
    })?;
    let (mut f, mut a) = (Vec::new(), Vec::new());
    for (i, line) in text.lines().enumerate() {
        let t = line.trim();
        if t.is_empty() || t.starts_with('#') {
            continue;
        }
        let cols: Vec<&str> = t.split([',', ';', '\t']).map(str::trim).collect();
        let (Some(x), Some(y)) = (cols.first(), cols.get(1)) else {
            return Err(DiagnoseError::Parse {
                path: path.to_path_buf(),
                message: format!(
                    "line {}: expected two columns (frequency Hz, amplitude)",
                    i + 1
                ),
            });
        };
        match (x.parse::<f64>(), y.parse::<f64>()) {
            (Ok(x), Ok(y)) => {
                f.push(x);
                a.push(y);
            }
            _ if f.is_empty() => continue, // header
            _ => {
                return Err(DiagnoseError::Parse {
                    path: path.to_path_buf(),
                    message: format!("line {}: '{t}' is not two numbers", i + 1),
                });
            }
        }
    }
    if f.len() < 16 {
        return Err(DiagnoseError::Parse {
            path: path.to_path_buf(),
            message: format!("{} lines: a spectrum needs at least 16", f.len()),
        });
    }
    let df = f[1] - f[0];
    if !(df > 0.0)
        || f.windows(2)
            .any(|w| ((w[1] - w[0]) - df).abs() > 1e-6 * df.max(1.0))
        || f[0].abs() > 1e-9 * df.max(1.0)
    {
        return Err(DiagnoseError::Parse {
            path: path.to_path_buf(),
            message: "the frequencies must start at 0 Hz and be evenly spaced".into(),
        });
    }
    Ok((f, a))
}

fn load_record(case_machine: &Machine, field: &str, r: &Record) -> Result<Loaded> {
    match &r.source {
        Source::Signal { path, channel } => {
            let mut sig = io::read(
                path,
                channel.as_deref(),
                &ReadOptions {
                    fs_hz: r.fs_hz,
                    time_column: None,
                },
            )?;
            if let Some(u) = &r.units {
                let u = EngUnit::parse(u)
                    .map_err(|e| DiagnoseError::invalid(format!("{field}.units"), e.to_string()))?;
                if sig.meta.unit.kind != Kind::Other && sig.meta.unit != u {
                    return Err(DiagnoseError::invalid(
                        format!("{field}.units"),
                        format!(
                            "the file states '{}' for channel '{}'; units only names the unit of files that give none",
                            sig.meta.unit.symbol, sig.meta.name
                        ),
                    ));
                }
                sig.meta.unit = u;
            }
            let (speed_rpm, speed_source) = match (&r.speed, rpm_of_file(&sig)) {
                (SpeedSpec::Given { rpm }, _) => (*rpm, "given".to_string()),
                (SpeedSpec::File, Some(f)) | (SpeedSpec::Default, Some(f)) => {
                    (f, "file".to_string())
                }
                (SpeedSpec::File, None) => {
                    return Err(DiagnoseError::invalid(
                        format!("{field}.speed"),
                        format!(
                            "{} stores no running speed (no scalar ending in RPM); give the speed, e.g. speed = \"1797 rpm\" (--speed 1797rpm)",
                            path.display()
                        ),
                    ));
                }
                (SpeedSpec::Default, None) => match case_machine.speed_rpm {
                    Some(n) => (n, "nominal".to_string()),
                    None => {
                        return Err(DiagnoseError::invalid(
                            format!("{field}.speed"),
                            "no running speed: the rules need it; give speed = \"1480 rpm\" on the record, speed = \"file\" for a file that stores it, or machine.speed",
                        ));
                    }
                },
            };
            let keyphasor = match &r.keyphasor {
                Some((p, c)) => {
                    let kp = io::read(
                        p,
                        c.as_deref(),
                        &ReadOptions {
                            fs_hz: r.fs_hz,
                            time_column: None,
                        },
                    )?;
                    let t = Tacho::from_signal(
                        &kp,
                        &KeyphasorOptions {
                            edge: Edge::Rising,
                            pulses_per_rev: 1,
                            ..KeyphasorOptions::default()
                        },
                    )?;
                    Some(t.angle_model()?)
                }
                None => None,
            };
            Ok(Loaded {
                signal: Some(sig),
                spectrum: None,
                path: path.clone(),
                keyphasor,
                speed_rpm,
                speed_source,
            })
        }
        Source::Spectrum {
            path,
            units,
            convention,
            window,
        } => {
            let (f, a) = read_spectrum_csv(path)?;
            let (speed_rpm, speed_source) = match (&r.speed, case_machine.speed_rpm) {
                (SpeedSpec::Given { rpm }, _) => (*rpm, "given".to_string()),
                (SpeedSpec::File, _) => {
                    return Err(DiagnoseError::invalid(
                        format!("{field}.speed"),
                        "a spectrum file stores no speed; give speed = \"… rpm\"",
                    ));
                }
                (SpeedSpec::Default, Some(n)) => (n, "nominal".to_string()),
                (SpeedSpec::Default, None) => {
                    return Err(DiagnoseError::invalid(
                        format!("{field}.speed"),
                        "no running speed: give speed = \"… rpm\" or machine.speed",
                    ));
                }
            };
            let df = f[1] - f[0];
            let n = 2 * (f.len() - 1);
            let sums = rotorlab_signal::window::WindowSums::of(&window.samples(n));
            let spectrum = Spectrum {
                frequency_hz: f,
                amplitude: a,
                units: units.clone(),
                amplitude_convention: *convention,
                correction: Correction::Amplitude,
                window: *window,
                nfft: n,
                resolution_hz: df,
                enbw_hz: sums.enbw_bins() * df,
                n_averages: 1,
                overlap: 0.0,
                averaging: Averaging::Linear,
                fs_hz: df * n as f64,
                warnings: Vec::new(),
            };
            Ok(Loaded {
                signal: None,
                spectrum: Some(spectrum),
                path: path.clone(),
                keyphasor: None,
                speed_rpm,
                speed_source,
            })
        }
    }
}

fn applies(points: &Option<Vec<String>>, p: &str) -> bool {
    points.as_ref().is_none_or(|l| l.iter().any(|x| x == p))
}

/// The component frequencies to look for at a point at a running speed.
pub fn components(case: &Case, point: &str, speed_hz: f64) -> Vec<Component> {
    let mut v = Vec::new();
    let mut push = |label: String, group: &str, element: &str, f: f64| {
        if f.is_finite() && f > 0.0 {
            v.push(Component {
                label,
                group: group.into(),
                element: element.into(),
                frequency_hz: f,
            });
        }
    };
    for g in case.gears.iter().filter(|g| applies(&g.points, point)) {
        let fs = speed_hz * g.shaft_speed_ratio;
        let Ok(gf) = frequencies::gear_frequencies(fs, g.teeth, g.mating_teeth) else {
            continue;
        };
        push(format!("GMF {}", g.name), "gear", &g.name, gf.mesh_hz);
        push(
            format!("2xGMF {}", g.name),
            "gear",
            &g.name,
            2.0 * gf.mesh_hz,
        );
        for k in 1..=3 {
            let kf = k as f64;
            push(
                format!("GMF {} -{k}X", g.name),
                "gear",
                &g.name,
                gf.mesh_hz - kf * fs,
            );
            push(
                format!("GMF {} +{k}X", g.name),
                "gear",
                &g.name,
                gf.mesh_hz + kf * fs,
            );
            push(
                format!("GMF {} -{k}xmate", g.name),
                "gear",
                &g.name,
                gf.mesh_hz - kf * gf.mating_shaft_hz,
            );
            push(
                format!("GMF {} +{k}xmate", g.name),
                "gear",
                &g.name,
                gf.mesh_hz + kf * gf.mating_shaft_hz,
            );
        }
    }
    for b in case.blades.iter().filter(|b| applies(&b.points, point)) {
        let fs = speed_hz * b.shaft_speed_ratio;
        let f = fs * b.count as f64;
        push(format!("BPF {}", b.name), "blade", &b.name, f);
        push(format!("2xBPF {}", b.name), "blade", &b.name, 2.0 * f);
        push(format!("BPF {} -1X", b.name), "blade", &b.name, f - fs);
        push(format!("BPF {} +1X", b.name), "blade", &b.name, f + fs);
    }
    for b in case.belts.iter().filter(|b| applies(&b.points, point)) {
        if let Ok(bf) = frequencies::belt_frequencies(
            speed_hz * b.shaft_speed_ratio,
            b.drive_diameter_m,
            b.driven_diameter_m,
            b.length_m,
        ) {
            push(format!("belt {}", b.name), "belt", &b.name, bf.belt_hz);
            push(
                format!("2xbelt {}", b.name),
                "belt",
                &b.name,
                2.0 * bf.belt_hz,
            );
            push(
                format!("driven 1X {}", b.name),
                "belt",
                &b.name,
                bf.driven_shaft_hz,
            );
        }
    }
    if let (Some(lf), Some(p)) = (case.machine.line_frequency_hz, case.machine.poles)
        && let Ok(m) = frequencies::motor_frequencies(lf, p, speed_hz, case.machine.rotor_bars)
    {
        push("2xLF".into(), "electrical", "motor", m.twice_line_hz);
        push(
            "1X -PPF".into(),
            "electrical",
            "motor",
            speed_hz - m.pole_pass_hz,
        );
        push(
            "1X +PPF".into(),
            "electrical",
            "motor",
            speed_hz + m.pole_pass_hz,
        );
        if let Some(r) = m.rotor_bar_pass_hz {
            push("RBPF".into(), "electrical", "motor", r);
            push("RBPF -2LF".into(), "electrical", "motor", r - 2.0 * lf);
            push("RBPF +2LF".into(), "electrical", "motor", r + 2.0 * lf);
        }
    }
    for b in case.bearings.iter().filter(|b| applies(&b.points, point)) {
        if let Some(g) = &b.geometry {
            for (n, f) in g.multiples().at(speed_hz * b.shaft_speed_ratio) {
                push(format!("{n} {}", b.name), "bearing", &b.name, f);
            }
        }
    }
    v
}

fn sensor_kind(s: Sensor) -> Kind {
    match s {
        Sensor::Accelerometer => Kind::Acceleration,
        Sensor::Velocity => Kind::Velocity,
        Sensor::Proximity => Kind::Displacement,
    }
}

/// Severity assessments of a point's current record.
fn assess(case: &Case, p: &Point, f: &RecordFeatures) -> Result<Vec<Assessment>> {
    let m = &case.machine;
    let shaft = p.sensor == Sensor::Proximity;
    let default = || {
        let mut v = Vec::new();
        if shaft {
            v.push(StandardChoice::Iso7919_3);
            if m.max_continuous_speed_rpm.is_some() {
                v.push(StandardChoice::Api617);
            }
        } else {
            v.push(StandardChoice::Iso20816_3);
            if m.iso10816_class.is_some() {
                v.push(StandardChoice::Iso10816_1);
            }
            if m.kind == MachineType::Pump {
                v.push(StandardChoice::Api610);
            }
        }
        v
    };
    let chosen = m.standards.clone().unwrap_or_else(default);
    let mut out = Vec::new();
    let lv = &f.levels;
    for s in chosen {
        match (s, shaft) {
            (StandardChoice::Iso20816_3, false) => out.extend(severity::iso20816_3(
                &p.name,
                lv,
                f.speed_rpm,
                m.group.clone(),
                m.support.clone(),
            )),
            (StandardChoice::Iso10816_1, false) => match m.iso10816_class {
                Some(c) => out.push(severity::iso10816_1(&p.name, lv, c)),
                None => {
                    return Err(DiagnoseError::invalid(
                        "machine.iso10816_class",
                        "ISO 10816-1 needs the machine class: iso10816_class = \"I\" … \"IV\"",
                    ));
                }
            },
            (StandardChoice::Api610, false) => out.extend(severity::api610_housing(
                &p.name,
                lv,
                f.speed_rpm,
                m.power_w.map(|w| w / m.stages as f64),
                m.api610_region,
            )?),
            (StandardChoice::Iso7919_3, true) => {
                out.push(severity::iso7919_3(&p.name, lv, f.speed_rpm))
            }
            (StandardChoice::Api617, true) => {
                let mcs = m.max_continuous_speed_rpm.or(m.speed_rpm).ok_or_else(|| {
                    DiagnoseError::invalid(
                        "machine.max_continuous_speed",
                        "API 617 A_vl needs the maximum continuous speed",
                    )
                })?;
                out.push(severity::api617_shaft(&p.name, lv, mcs)?);
            }
            _ => {} // a housing standard at a shaft probe or the reverse: not applicable
        }
    }
    for (i, t) in case.limits.iter().enumerate() {
        if t.applies_to(&p.name) && (t.measure == severity::Measure::DisplacementPkPk) == shaft {
            out.push(t.assess(&p.name, lv, &format!("limits[{i}]"))?);
        }
    }
    Ok(out)
}

/// How significant a level is for mechanical faults (see [`PointData::significance`]).
fn significance(
    p: &Point,
    f: &RecordFeatures,
    base: Option<&RecordFeatures>,
    assessments: &[Assessment],
) -> (Option<f64>, String) {
    let shaft = p.sensor == Sensor::Proximity;
    let mut best: Option<(f64, String)> = None;
    for a in assessments.iter().filter(|a| a.point == p.name) {
        let graded = match (a.value, a.boundaries.as_slice()) {
            (Some(v), [ab, bc, ..]) => {
                let g = ramp(v, 0.5 * ab, *bc);
                Some((
                    g,
                    format!(
                        "{:.3} {} against {} A/B {:.3}, B/C {:.3} (significance {:.2})",
                        v, a.units, a.standard, ab, bc, g
                    ),
                ))
            }
            // a single acceptance limit (API): significant from half of it, fully at it (QA:
            // 30 µm over API 617's 25.4 µm read significance 0.02 from ISO 7919-3 alone)
            (Some(v), [limit]) => {
                let g = ramp(v, 0.5 * limit, *limit);
                Some((
                    g,
                    format!(
                        "{:.3} {} against the {} limit {:.3} (significance {:.2})",
                        v, a.units, a.standard, limit, g
                    ),
                ))
            }
            _ => None,
        };
        if let Some((g, t)) = graded
            && best.as_ref().is_none_or(|b| g > b.0)
        {
            best = Some((g, t));
        }
    }
    if best.is_none() {
        if shaft {
            if let (Some(v), Ok(b)) = (
                f.levels.displacement_pk_pk_um,
                iso20816::shaft_boundaries_um_pp(f.speed_rpm.clamp(1000.0, 30_000.0)),
            ) {
                let g = ramp(v, 0.5 * b[0], b[1]);
                best = Some((
                    g,
                    format!(
                        "{v:.1} um pk-pk against the ISO 7919-3 curve A/B {:.1}, B/C {:.1} um (reference only; significance {g:.2})",
                        b[0], b[1]
                    ),
                ));
            }
        } else if let Some(v) = f.levels.velocity_rms_mm_s {
            let b = iso20816::class_boundaries_mm_s(iso20816::Class::I);
            let g = ramp(v, 0.5 * b[0], b[1]);
            best = Some((
                g,
                format!(
                    "{v:.3} mm/s RMS; no limits apply, judged against the smallest ISO 10816-1 boundaries (class I: A/B {}, B/C {} mm/s; significance {g:.2})",
                    b[0], b[1]
                ),
            ));
        }
    }
    // a clear growth since the baseline makes a level significant too
    if let (Some((g, t)), Some(b)) = (&mut best, base) {
        let (now, then) = if shaft {
            (
                f.levels.displacement_pk_pk_um,
                b.levels.displacement_pk_pk_um,
            )
        } else {
            (f.levels.velocity_rms_mm_s, b.levels.velocity_rms_mm_s)
        };
        if let (Some(n), Some(o)) = (now, then) {
            let r = n / o.max(1e-30);
            let gb = ramp_log(r, 1.5, 3.0);
            if gb > *g {
                *g = gb;
                *t = format!("overall grew ×{r:.2} since the baseline (significance {gb:.2})");
            }
        }
    }
    match best {
        Some((g, t)) => (Some(g), t),
        None => (
            None,
            "the level is not known (channel units unknown), so its significance cannot be judged"
                .into(),
        ),
    }
}

fn vector_z(f: &RecordFeatures, order: f64) -> Option<(Complex64, bool)> {
    f.vector(order).map(|v| {
        (
            Complex64::from_polar(v.amplitude, -v.phase_lag_deg.to_radians()),
            v.referenced,
        )
    })
}

/// Phases of two records are comparable: both referenced to a keyphasor (or given with
/// spectra), or both from the same file (same time origin).
fn comparable(a: (&RecordFeatures, &Path), b: (&RecordFeatures, &Path)) -> bool {
    match (a.0.vector(1.0), b.0.vector(1.0)) {
        (Some(x), Some(y)) => (x.referenced && y.referenced) || a.1 == b.1,
        _ => false,
    }
}

/// Features of one record analysed at `speed_hz` (the given speed, or the measured 1X when it
/// differs), with the component frequencies at that speed; `speed_source` labels it.
fn analyse_record(
    case: &Case,
    p: &Point,
    r: &Record,
    l: &Loaded,
    speed_hz: f64,
    speed_source: &str,
) -> Result<(RecordFeatures, Vec<Component>)> {
    let m = &case.machine;
    let comps = components(case, &p.name, speed_hz);
    let mut warnings = Vec::new();
    if let (Some(lf), Some(poles)) = (m.line_frequency_hz, m.poles)
        && let Err(e) = frequencies::motor_frequencies(lf, poles, speed_hz, m.rotor_bars)
    {
        // QA: a speed above synchronous read "give machine.line_frequency and poles"
        warnings.push(Warning::new(
            "motor_frequencies_not_computed",
            format!("{} {}: no motor frequencies: {e}", p.name, r.label),
        ));
    }
    let bearings: Vec<BearingLines> = case
        .bearings
        .iter()
        .filter(|b| applies(&b.points, &p.name))
        .filter_map(|b| {
            b.geometry.map(|g| BearingLines {
                name: b.name.clone(),
                multiples: g.multiples(),
                ratio: b.shaft_speed_ratio,
            })
        })
        .collect();
    let band_hz = iso20816::applicability(l.speed_rpm)
        .map(|a| a.band_hz)
        .unwrap_or((10.0, 1000.0));
    let setup = RecordSetup {
        label: format!("{} {}", p.name, r.label),
        speed_hz,
        speed_source: speed_source.to_string(),
        transducer: if p.sensor == Sensor::Proximity {
            Transducer::Shaft
        } else {
            Transducer::Casing
        },
        sensor_kind: sensor_kind(p.sensor),
        components: &comps,
        bearings: &bearings,
        keyphasor: l.keyphasor.as_ref(),
        band_hz,
        load: r.load.clone(),
        baseline: r.baseline,
    };
    let mut f = match (&l.signal, &l.spectrum) {
        (Some(s), _) => features::from_signal(s, &setup)?,
        (None, Some(sp)) => features::from_spectrum(sp.clone(), r.phase_1x_deg, &setup)?,
        (None, None) => unreachable!("a record has a signal or a spectrum"),
    };
    warnings.append(&mut f.warnings);
    f.warnings = warnings;
    Ok((f, comps))
}

/// Diagnose a case.
pub fn diagnose_case(case: &Case) -> Result<Diagnosis> {
    let m = &case.machine;
    let mut warnings = Vec::new();
    let mut points = Vec::new();
    let mut paths: Vec<Vec<PathBuf>> = Vec::new();
    let mut signals: Vec<Option<Signal>> = Vec::new();
    let mut models: Vec<Option<AngleModel>> = Vec::new();
    let mut severity = Vec::new();
    let mut reports = Vec::new();
    let mut dead: Option<DiagnoseError> = None;
    'points: for (i, p) in case.points.iter().enumerate() {
        let mut recs = Vec::new();
        let mut ps = Vec::new();
        // the records kept (a dead channel in a record other than the current one leaves
        // that record out)
        let mut kept: Vec<usize> = Vec::new();
        let current = p.records.iter().rposition(|r| !r.baseline).ok_or_else(|| {
            DiagnoseError::invalid(
                format!("points[{i}] ({})", p.name),
                "every record is a baseline; the point needs a current record",
            )
        })?;
        let baseline = p.records.iter().rposition(|r| r.baseline);
        let mut last_comp = Vec::new();
        for (k, r) in p.records.iter().enumerate() {
            let field = format!("points[{i}] ({}).records[{k}]", p.name);
            let l = load_record(m, &field, r)?;
            if let Some(w) = check_sensor(&format!("points[{i}] ({})", p.name), p.sensor, &l)? {
                warnings.push(w);
            }
            if l.speed_source == "nominal" {
                warnings.push(Warning::new(
                    "nominal_speed",
                    format!(
                        "{} {}: no speed in the record or its file; the nominal machine speed {:.1} rpm is used",
                        p.name, r.label, l.speed_rpm
                    ),
                ));
            }
            let given_hz = l.speed_rpm / 60.0;
            let (mut f, mut comps) = match analyse_record(case, p, r, &l, given_hz, &l.speed_source)
            {
                Ok(x) => x,
                // a failed transducer at one point of several: that point (or record) is
                // not assessed, the others are (QA: one dead channel stopped the case)
                Err(e @ DiagnoseError::DeadChannel { .. }) if case.points.len() > 1 => {
                    let (code, what) = if k == current {
                        (
                            "point_not_assessed",
                            "the point is left out of the severity assessment and the diagnosis",
                        )
                    } else {
                        ("record_not_assessed", "the record is left out")
                    };
                    warnings.push(Warning::about(code, p.name.clone(), format!("{e}; {what}")));
                    dead.get_or_insert(e);
                    if k == current {
                        continue 'points;
                    }
                    continue;
                }
                Err(e) => return Err(e),
            };
            // the measured 1X more than SPEED_MISMATCH from the given speed: the component
            // and bearing defect frequencies move with the shaft, so the record is analysed
            // again at the measured 1X (QA: they were looked for at the given speed, 1-3 % off)
            if let Some(one_x) = f
                .measured_1x_hz
                .filter(|h| ((h - given_hz) / given_hz).abs() > features::SPEED_MISMATCH)
            {
                let (mut again, c) = analyse_record(case, p, r, &l, one_x, "measured_1x")?;
                let mut w: Vec<Warning> = f
                    .warnings
                    .drain(..)
                    .filter(|w| w.code == "speed_mismatch")
                    .collect();
                w.append(&mut again.warnings);
                again.warnings = w;
                (f, comps) = (again, c);
            }
            f.label = r.label.clone();
            warnings.append(&mut f.warnings.clone());
            if k == current {
                last_comp = comps;
                signals.push(l.signal);
                models.push(l.keyphasor);
            }
            ps.push(l.path);
            recs.push(f);
            kept.push(k);
        }
        // indices among the kept records
        let current = kept
            .iter()
            .position(|k| *k == current)
            .expect("current kept");
        let baseline = baseline.and_then(|b| kept.iter().position(|k| *k == b));
        let mut a = assess(case, p, &recs[current])?;
        if recs[current]
            .warnings
            .iter()
            .any(|w| w.code == "clipped_signal")
        {
            for x in a.iter_mut().filter(|x| x.value.is_some()) {
                x.criterion
                    .push_str("; clipped record: the value is a lower bound");
            }
        }
        let (sig, note) = significance(p, &recs[current], baseline.map(|b| &recs[b]), &a);
        severity.extend(a);
        points.push(PointData {
            name: p.name.clone(),
            location: p.location.clone(),
            direction: p.direction,
            sensor: p.sensor,
            records: recs,
            current,
            baseline,
            significance: sig,
            significance_note: note,
        });
        paths.push(ps);
        reports.push(last_comp);
    }
    if points.is_empty()
        && let Some(e) = dead
    {
        // every point dead: nothing to diagnose
        return Err(e);
    }
    let relations = relations(case, &points, &paths, &signals, &models, &mut warnings);
    let machine = MachineInfo {
        kind: m.kind,
        bearing_types: case.bearings.iter().map(|b| b.kind).collect(),
        bearing_geometry: case.bearings.iter().any(|b| b.geometry.is_some()),
        natural_frequencies_hz: m.natural_frequencies_hz.clone(),
        gears: case.gears.iter().map(|g| g.name.clone()).collect(),
        blades: case.blades.iter().map(|b| b.name.clone()).collect(),
        line_frequency_hz: m.line_frequency_hz,
    };
    let e = Evidence {
        machine: &machine,
        points: &points,
        relations: &relations,
        severity: &severity,
    };
    let mut faults = Vec::new();
    let mut ruled_out = Vec::new();
    let mut not_assessed = Vec::new();
    for r in rules::all() {
        match r.evaluate(&e) {
            Outcome::Finding(f) if f.confidence >= REPORT_MIN => faults.push(f),
            Outcome::Finding(f) => ruled_out.push(RuledOut {
                fault: f.fault.clone(),
                confidence: f.confidence,
                reason: if f.primary.is_empty() {
                    f.evidence_against.first().cloned().unwrap_or_default()
                } else {
                    f.primary.clone()
                },
            }),
            Outcome::NotAssessed(reason) => not_assessed.push(NotAssessed {
                fault: r.fault().to_string(),
                reason,
            }),
        }
    }
    faults.sort_by(|a, b| b.confidence.total_cmp(&a.confidence));
    if let Some(h) = rules::healthy::decide(&e, &faults) {
        faults.insert(0, h);
    }
    let summary = summary(&faults);
    let bearings = case
        .bearings
        .iter()
        .map(|b: &Bearing| BearingReport {
            name: b.name.clone(),
            kind: b.kind,
            catalogue: b.catalogue.clone(),
            source: b.source.clone(),
            geometry: b.geometry,
            multiples: b.geometry.map(|g| g.multiples()),
        })
        .collect();
    let points = points
        .into_iter()
        .zip(reports)
        .map(|(p, comps)| PointReport {
            name: p.name,
            location: p.location,
            direction: p.direction,
            sensor: p.sensor,
            current: p.current,
            baseline: p.baseline,
            significance: p.significance,
            significance_note: p.significance_note,
            records: p.records,
            fault_frequencies: comps,
        })
        .collect();
    warnings.dedup();
    Ok(Diagnosis {
        title: case.title.clone(),
        machine: m.clone(),
        bearings,
        summary,
        faults,
        ruled_out,
        not_assessed,
        severity,
        points,
        relations,
        warnings,
    })
}

fn summary(faults: &[Finding]) -> String {
    match faults.first() {
        None => "no fault pattern found, but the machine cannot be called healthy (see the warnings and the severity)".into(),
        Some(f) if f.fault == "healthy" => format!(
            "healthy ({}, confidence {:.2}): no fault pattern and no high vibration",
            f.verdict, f.confidence
        ),
        Some(f) if f.confidence < rules::MEDIUM => format!(
            "inconclusive: weak evidence only; the strongest is {} ({}, {:.2})",
            f.fault, f.verdict, f.confidence
        ),
        Some(f) => {
            let others: Vec<String> = faults[1..]
                .iter()
                .filter(|x| x.confidence >= rules::MEDIUM)
                .map(|x| format!("{} ({:.2})", x.fault, x.confidence))
                .collect();
            format!(
                "{}: {} (confidence {:.2}){}",
                f.fault,
                f.verdict,
                f.confidence,
                if others.is_empty() {
                    String::new()
                } else {
                    format!("; also {}", others.join(", "))
                }
            )
        }
    }
}

/// Relations across points: H–V, axial, couplings, orbits, baseline, tracking, speed sets.
fn relations(
    case: &Case,
    points: &[PointData],
    paths: &[Vec<PathBuf>],
    signals: &[Option<Signal>],
    models: &[Option<AngleModel>],
    warnings: &mut Vec<Warning>,
) -> Relations {
    let mut r = Relations::default();
    let idx = |n: &str| points.iter().position(|p| p.name == n);
    let cur = |i: usize| {
        (
            &points[i].records[points[i].current],
            paths[i][points[i].current].as_path(),
        )
    };
    // H–V pairs and axial ratios per location
    let mut locations: Vec<&str> = points.iter().map(|p| p.location.as_str()).collect();
    locations.sort();
    locations.dedup();
    for loc in locations {
        let at: Vec<usize> = (0..points.len())
            .filter(|i| points[*i].location == loc)
            .collect();
        let find = |d: Direction| at.iter().copied().find(|i| points[*i].direction == d);
        if let (Some(h), Some(v)) = (find(Direction::Horizontal), find(Direction::Vertical)) {
            let (fh, ph) = cur(h);
            let (fv, pv) = cur(v);
            let phase = comparable((fh, ph), (fv, pv)).then(|| {
                fold_deg(
                    fh.vector(1.0).expect("h").phase_lag_deg
                        - fv.vector(1.0).expect("v").phase_lag_deg,
                )
            });
            r.hv.push(HvPair {
                location: loc.to_string(),
                horizontal: points[h].name.clone(),
                vertical: points[v].name.clone(),
                ratio_v_over_h: fv.one_x() / fh.one_x().max(1e-30),
                phase_difference_deg: phase,
            });
        }
        if let Some(a) = find(Direction::Axial) {
            let radial = at
                .iter()
                .copied()
                .filter(|i| points[*i].radial() && points[*i].sensor != Sensor::Proximity)
                .max_by(|x, y| cur(*x).0.one_x().total_cmp(&cur(*y).0.one_x()));
            if let Some(rd) = radial {
                let (fa, _) = cur(a);
                let (fr, _) = cur(rd);
                r.axial.push(AxialRatio {
                    location: loc.to_string(),
                    axial: points[a].name.clone(),
                    radial: points[rd].name.clone(),
                    ratio_1x: fa.one_x() / fr.one_x().max(1e-30),
                    ratio_overall: match (fa.levels.velocity_rms_mm_s, fr.levels.velocity_rms_mm_s)
                    {
                        (Some(x), Some(y)) if y > 0.0 => Some(x / y),
                        _ => None,
                    },
                });
            }
        }
        // orbit of a proximity pair
        let probes: Vec<usize> = at
            .iter()
            .copied()
            .filter(|i| points[*i].sensor == Sensor::Proximity && points[*i].radial())
            .collect();
        if probes.len() >= 2 {
            let (a, b) = (probes[0], probes[1]);
            let angle = |i: usize| -> Option<f64> {
                // by name: a point not assessed is not in `points`
                let p = case.points.iter().find(|q| q.name == points[i].name)?;
                p.orientation_deg.or(match p.direction {
                    Direction::Horizontal => Some(0.0),
                    Direction::Vertical => Some(90.0),
                    _ => None,
                })
            };
            if let (Some(sa), Some(sb), Some(ta), Some(tb)) =
                (&signals[a], &signals[b], angle(a), angle(b))
            {
                match orbit_shape(
                    loc,
                    (&points[a], sa, ta),
                    (&points[b], sb, tb),
                    models[a].as_ref(),
                ) {
                    Ok(o) => r.orbits.push(o),
                    Err(e) => {
                        warnings.push(Warning::new("no_orbit", format!("orbit at {loc}: {e}")))
                    }
                }
            }
        }
    }
    for (a, b) in &case.couplings {
        let (Some(i), Some(j)) = (idx(a), idx(b)) else {
            continue;
        };
        let (fa, pa) = cur(i);
        let (fb, pb) = cur(j);
        r.couplings.push(CouplingPhase {
            points: (a.clone(), b.clone()),
            direction: points[i].direction,
            phase_difference_deg: comparable((fa, pa), (fb, pb)).then(|| {
                fold_deg(
                    fa.vector(1.0).expect("a").phase_lag_deg
                        - fb.vector(1.0).expect("b").phase_lag_deg,
                )
            }),
        });
    }
    for (i, p) in points.iter().enumerate() {
        // baseline
        if let Some(b) = p.baseline {
            let (now, then) = (&p.records[p.current], &p.records[b]);
            let amp = |f: &RecordFeatures, n: f64| {
                f.order(n).map(|l| l.amplitude.max(l.floor)).unwrap_or(0.0)
            };
            let (zn, zb) = (vector_z(now, 1.0), vector_z(then, 1.0));
            let (vc, pc) = match (zn, zb) {
                (Some((x, true)), Some((y, true))) if y.norm() > 0.0 => (
                    Some((x - y).norm() / y.norm()),
                    Some(((x.arg() - y.arg()).to_degrees() + 180.0).rem_euclid(360.0) - 180.0),
                ),
                _ if paths[i][p.current] == paths[i][b] => (None, None),
                _ => (None, None),
            };
            r.baseline.push(BaselineChange {
                point: p.name.clone(),
                one_x_ratio: amp(now, 1.0) / amp(then, 1.0).max(1e-30),
                one_x_vector_change: vc,
                one_x_phase_change_deg: pc.map(|d: f64| -d),
                two_x_ratio: amp(now, 2.0) / amp(then, 2.0).max(1e-30),
                overall_ratio: match (now.levels.velocity_rms_mm_s, then.levels.velocity_rms_mm_s) {
                    (Some(x), Some(y)) if y > 0.0 => Some(x / y),
                    _ => match (
                        now.levels.displacement_pk_pk_um,
                        then.levels.displacement_pk_pk_um,
                    ) {
                        (Some(x), Some(y)) if y > 0.0 => Some(x / y),
                        _ => None,
                    },
                },
                speeds_rpm: (then.speed_rpm, now.speed_rpm),
            });
        }
        // speed set
        let live: Vec<&RecordFeatures> = p.records.iter().filter(|f| !f.baseline).collect();
        if live.len() >= 2 {
            let speeds: Vec<f64> = live.iter().map(|f| f.speed_rpm).collect();
            let mean = speeds.iter().sum::<f64>() / speeds.len() as f64;
            let spread = (speeds.iter().cloned().fold(f64::MIN, f64::max)
                - speeds.iter().cloned().fold(f64::MAX, f64::min))
                / mean;
            if spread > 0.05 {
                let mut v: Vec<(f64, f64, Option<f64>)> = live
                    .iter()
                    .map(|f| {
                        (
                            f.speed_rpm,
                            f.one_x(),
                            f.vector(1.0)
                                .filter(|v| v.referenced)
                                .map(|v| v.phase_lag_deg),
                        )
                    })
                    .collect();
                v.sort_by(|a, b| a.0.total_cmp(&b.0));
                r.speed_sets.push((p.name.clone(), v));
                let subs: Option<Vec<(f64, f64, f64)>> = live
                    .iter()
                    .map(|f| {
                        f.subsynchronous
                            .iter()
                            .max_by(|a, b| a.relative_to_1x.total_cmp(&b.relative_to_1x))
                            .filter(|c| c.relative_to_1x >= 0.05)
                            .map(|c| (f.speed_rpm, c.frequency_hz, c.ratio))
                    })
                    .collect();
                if let Some(mut s) = subs {
                    s.sort_by(|a, b| a.0.total_cmp(&b.0));
                    let spread_of = |k: usize| {
                        let x: Vec<f64> =
                            s.iter().map(|t| if k == 1 { t.1 } else { t.2 }).collect();
                        let m = x.iter().sum::<f64>() / x.len() as f64;
                        (x.iter().cloned().fold(f64::MIN, f64::max)
                            - x.iter().cloned().fold(f64::MAX, f64::min))
                            / m
                    };
                    let (fs, rs) = (spread_of(1), spread_of(2));
                    let behaviour = if rs < 0.03 && fs > 0.5 * spread {
                        "tracks_speed"
                    } else if fs < 0.03 && rs > 0.5 * spread {
                        "fixed_frequency"
                    } else {
                        "unclear"
                    };
                    r.tracking.push(SubsyncTracking {
                        point: p.name.clone(),
                        samples: s,
                        ratio_spread: rs,
                        frequency_spread: fs,
                        speed_spread: spread,
                        behaviour: behaviour.into(),
                    });
                }
            }
        }
    }
    r
}

/// Orbit shape of a probe pair (rotorlab_signal::orbit for the 1X ellipse and the raw orbit).
fn orbit_shape(
    loc: &str,
    a: (&PointData, &Signal, f64),
    b: (&PointData, &Signal, f64),
    keyphasor: Option<&AngleModel>,
) -> Result<OrbitShape> {
    let fa = a.0.now();
    let f1 = fa.measured_1x_hz.unwrap_or(fa.speed_rpm / 60.0);
    let (sa, sb) = (a.1, b.1);
    let t0 = sa.t0_s;
    let t1 = sa.time(sa.len() - 1);
    let constant;
    let model = match keyphasor {
        Some(m) => m,
        None => {
            constant = AngleModel::new(vec![t0, t1], vec![0.0, 2.0 * PI * f1 * (t1 - t0)], false)?;
            &constant
        }
    };
    let probes = ProbePair::new(a.2, b.2)?;
    let spr = (((sa.fs_hz / f1).floor() as usize).clamp(16, 512)) & !1;
    let o = orbit(
        sa,
        sb,
        &probes,
        model,
        &OrbitOptions {
            orders: vec![1.0],
            samples_per_rev: spr,
            points_per_rev: 64,
            slow_roll: None,
        },
    )?;
    let e = &o.filtered[0].ellipse;
    // raw orbit, low-passed to 5.5X, mean removed
    let sos = rotorlab_signal::filter::design(
        rotorlab_signal::filter::Family::Butterworth,
        4,
        rotorlab_signal::filter::Band::Lowpass((5.5 * f1).min(0.45 * sa.fs_hz)),
        sa.fs_hz,
    )?;
    let x = sos.filtfilt(&o.raw.x)?;
    let y = sos.filtfilt(&o.raw.y)?;
    let n = x.len();
    let (mx, my) = (
        x.iter().sum::<f64>() / n as f64,
        y.iter().sum::<f64>() / n as f64,
    );
    let inc = e.inclination_deg.to_radians();
    let (c, s) = (inc.cos(), inc.sin());
    // extents along the major and minor axes, both sides (99.5th percentiles)
    let ext = |u: &mut Vec<f64>| {
        u.sort_by(f64::total_cmp);
        let k = ((u.len() as f64) * 0.005) as usize;
        (-u[k], u[u.len() - 1 - k])
    };
    let mut along: Vec<f64> = x
        .iter()
        .zip(&y)
        .map(|(a, b)| (a - mx) * c + (b - my) * s)
        .collect();
    let mut across: Vec<f64> = x
        .iter()
        .zip(&y)
        .map(|(a, b)| -(a - mx) * s + (b - my) * c)
        .collect();
    let (a1, a2) = ext(&mut along);
    let (b1, b2) = ext(&mut across);
    let ratio = |p: f64, q: f64| {
        if p.max(q) > 0.0 {
            p.min(q) / p.max(q)
        } else {
            1.0
        }
    };
    let truncation = ratio(a1, a2).min(if e.minor > 0.2 * e.major {
        ratio(b1, b2)
    } else {
        1.0
    });
    // turning of the tangent per revolution: ±1 for a simple orbit
    let dt = 1.0 / sa.fs_hz;
    let mut turn = 0.0;
    let mut prev: Option<f64> = None;
    let step = ((sa.fs_hz / f1) / 64.0).floor().max(1.0) as usize;
    let mut k = step;
    while k + step < n {
        let vx = (x[k + step] - x[k - step]) / (2.0 * step as f64 * dt);
        let vy = (y[k + step] - y[k - step]) / (2.0 * step as f64 * dt);
        let ang = vy.atan2(vx);
        if let Some(p) = prev {
            let mut d = ang - p;
            while d > PI {
                d -= 2.0 * PI;
            }
            while d < -PI {
                d += 2.0 * PI;
            }
            turn += d;
        }
        prev = Some(ang);
        k += step;
    }
    let revs = (n as f64 * dt * f1).max(1e-9);
    let per_rev = turn / (2.0 * PI * revs);
    Ok(OrbitShape {
        location: loc.to_string(),
        points: (a.0.name.clone(), b.0.name.clone()),
        ellipticity: if e.major > 0.0 {
            e.minor / e.major
        } else {
            0.0
        },
        precession: e.precession.map(|p| p.as_str().to_string()),
        truncation,
        inner_loops: (per_rev.abs() - 1.0).abs() > 0.25,
        raw_precession: o.raw.precession.map(|p| p.as_str().to_string()),
    })
}

/// The one-record shortcut (`rotorlab diagnose --record`).
#[derive(Debug, Clone, Default)]
pub struct RecordRequest {
    /// file
    pub path: PathBuf,
    /// channel
    pub channel: Option<String>,
    /// sample rate, Hz
    pub fs_hz: Option<f64>,
    /// speed, rpm; `None` with `speed_from_file` takes the file's RPM
    pub speed_rpm: Option<f64>,
    /// take the speed from the file
    pub speed_from_file: bool,
    /// unit of the samples when the file gives none
    pub units: Option<String>,
    /// bearing (name, geometry, catalogue designation and source)
    pub bearing: Option<(BearingGeometry, Option<String>, Option<String>)>,
    /// ISO 20816-3 group (1 or 2)
    pub group: Option<i64>,
    /// ISO 20816-3 support
    pub support: Option<String>,
}

/// Diagnose one record: a one-point case with the transducer its unit implies (`--units`, or
/// else the unit the file states: displacement → proximity probe, velocity → velocity pickup,
/// anything else → accelerometer), the given bearing, and ISO 20816-3 if group and support are given.
pub fn diagnose_record(r: &RecordRequest) -> Result<Diagnosis> {
    let speed = match (r.speed_rpm, r.speed_from_file) {
        (Some(n), false) => SpeedSpec::Given { rpm: n },
        (None, true) => SpeedSpec::File,
        (Some(_), true) => {
            return Err(DiagnoseError::invalid(
                "--speed",
                "give either --speed or --speed-from-file, not both",
            ));
        }
        (None, false) => {
            return Err(DiagnoseError::invalid(
                "--speed",
                "the rules need the running speed: give --speed (e.g. 1797rpm) or --speed-from-file",
            ));
        }
    };
    // the transducer from the unit: --units, else the unit the file states for the channel
    // (a file that cannot be read here fails with its own error when the case is run)
    let unit = match r.units.as_deref().map(EngUnit::parse).transpose() {
        Ok(Some(u)) => Some(u),
        Ok(None) => io::read(
            &r.path,
            r.channel.as_deref(),
            &ReadOptions {
                fs_hz: r.fs_hz,
                time_column: None,
            },
        )
        .ok()
        .map(|s| s.meta.unit),
        Err(e) => return Err(DiagnoseError::invalid("--units", e.to_string())),
    };
    let sensor = match unit.map(|u| u.kind) {
        Some(Kind::Displacement) => Sensor::Proximity,
        Some(Kind::Velocity) => Sensor::Velocity,
        _ => Sensor::Accelerometer,
    };
    let group = match r.group {
        Some(g) => iso20816::Group::from_number(g),
        None => Err("the one-record shortcut knows no machine group: give --group 1|2 (ISO 20816-3), or use a case file".into()),
    };
    let support = match &r.support {
        Some(s) => iso20816::Support::parse(s),
        None => Err("no support flexibility: give --support rigid|flexible (ISO 20816-3), or use a case file".into()),
    };
    let name = r
        .path
        .file_name()
        .map(|s| s.to_string_lossy().to_string())
        .unwrap_or_else(|| "record".into());
    let case = Case {
        title: match &r.channel {
            Some(c) => format!("{name}:{c}"),
            None => name.clone(),
        },
        path: r.path.clone(),
        machine: Machine {
            iso20816_group: group.as_ref().ok().map(|g| g.number()),
            iso20816_support: support.as_ref().ok().map(|s| s.name()),
            name: name.clone(),
            kind: MachineType::Other,
            power_w: None,
            stages: 1,
            speed_rpm: None,
            max_continuous_speed_rpm: None,
            group,
            support,
            iso10816_class: None,
            api610_region: api610::Region::Preferred,
            line_frequency_hz: None,
            poles: None,
            rotor_bars: None,
            natural_frequencies_hz: Vec::new(),
            standards: None,
        },
        bearings: r
            .bearing
            .iter()
            .map(|(g, cat, src)| Bearing {
                name: cat.clone().unwrap_or_else(|| "bearing".into()),
                kind: BearingType::Rolling,
                catalogue: cat.clone(),
                source: src.clone(),
                geometry: Some(*g),
                points: None,
                shaft_speed_ratio: 1.0,
            })
            .collect(),
        gears: Vec::new(),
        blades: Vec::new(),
        belts: Vec::new(),
        couplings: Vec::new(),
        limits: Vec::new(),
        points: vec![Point {
            name: "record".into(),
            location: "record".into(),
            direction: Direction::Radial,
            orientation_deg: None,
            sensor,
            records: vec![Record {
                label: name,
                source: Source::Signal {
                    path: r.path.clone(),
                    channel: r.channel.clone(),
                },
                fs_hz: r.fs_hz,
                units: r.units.clone(),
                speed,
                keyphasor: None,
                phase_1x_deg: None,
                load: None,
                baseline: false,
            }],
        }],
    };
    diagnose_case(&case)
}

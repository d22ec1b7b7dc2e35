//! The case file (`CASE.toml`): the machine described once, and a measurement set.
//!
//! The schema is documented field by field in docs/diagnosis.md#the-case-file. Quantities carry
//! units (`"250 kW"`, `"1480 rpm"`, `"0.3126 in"`); paths are relative to the case file.
//! [`Case::read`] parses and checks the file into [`Case`], with SI values and the bearings
//! resolved from the catalogue; signals are read later by [`crate::diagnose`].

use crate::error::{DiagnoseError, Result};
use crate::frequencies::{BearingGeometry, Catalogue};
use crate::severity::LimitTable;
use rotorlab_core::units::{self, Quantity};
use rotorlab_standards::{api610, iso20816};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// What kind of machine it is (used to choose standards and to weigh some rules).
/// A quantity as written in a case file: text with a unit (`"45 deg"`, `"1500 rpm"`), or a bare
/// TOML number ([`rotorlab_core::units::Value`]), kept as its decimal text so that the quantity
/// parser names the field and says whether the quantity needs a unit (QA: `orientation = 45`
/// gave TOML's "invalid type: integer, expected a string" at the `[[points]]` line).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(from = "rotorlab_core::units::Value")]
struct Text(String);

impl From<rotorlab_core::units::Value> for Text {
    fn from(v: rotorlab_core::units::Value) -> Text {
        match v {
            rotorlab_core::units::Value::Number(x) => Text(x.to_string()),
            rotorlab_core::units::Value::Text(t) => Text(t),
        }
    }
}

impl std::ops::Deref for Text {
    type Target = str;
    fn deref(&self) -> &str {
        &self.0
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum MachineType {
    /// electric motor
    Motor,
    /// centrifugal pump
    Pump,
    /// fan
    Fan,
    /// blower
    Blower,
    /// centrifugal or axial compressor
    Compressor,
    /// steam turbine
    SteamTurbine,
    /// gas turbine
    GasTurbine,
    /// generator
    Generator,
    /// gearbox
    Gearbox,
    /// anything else
    #[default]
    Other,
}

impl MachineType {
    /// Turbomachines that can show aerodynamic (steam) cross-coupling.
    pub fn is_turbomachine(self) -> bool {
        matches!(
            self,
            MachineType::Compressor | MachineType::SteamTurbine | MachineType::GasTurbine
        )
    }
}

/// The bearing type of a support.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum BearingType {
    /// rolling-element bearing
    #[default]
    Rolling,
    /// fixed-geometry fluid-film (plain, grooved, lobed) bearing
    Plain,
    /// tilting-pad fluid-film bearing
    TiltingPad,
    /// magnetic bearing
    Magnetic,
}

impl BearingType {
    /// Whether it is a fluid-film bearing.
    pub fn fluid_film(self) -> bool {
        matches!(self, BearingType::Plain | BearingType::TiltingPad)
    }
}

/// Measurement direction of a point.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Direction {
    /// horizontal radial
    Horizontal,
    /// vertical radial
    Vertical,
    /// axial
    Axial,
    /// radial at another angle (give `orientation`)
    Radial,
}

impl Direction {
    /// Radial (horizontal, vertical or other radial).
    pub fn is_radial(self) -> bool {
        !matches!(self, Direction::Axial)
    }
}

/// Transducer of a point.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Sensor {
    /// casing accelerometer
    Accelerometer,
    /// casing velocity pickup
    Velocity,
    /// proximity probe (shaft relative displacement)
    Proximity,
}

/// `[machine]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct MachineFile {
    name: Option<String>,
    #[serde(rename = "type", default)]
    kind: MachineType,
    power: Option<Text>,
    stages: Option<u32>,
    speed: Option<Text>,
    max_continuous_speed: Option<Text>,
    support: Option<String>,
    group: Option<i64>,
    iso10816_class: Option<String>,
    api610_region: Option<String>,
    line_frequency: Option<Text>,
    poles: Option<u32>,
    rotor_bars: Option<u32>,
    #[serde(default)]
    natural_frequencies: Vec<Text>,
    standards: Option<Vec<String>>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct BearingFile {
    name: String,
    #[serde(rename = "type", default)]
    kind: BearingType,
    catalogue: Option<String>,
    elements: Option<usize>,
    element_diameter: Option<Text>,
    pitch_diameter: Option<Text>,
    contact_angle: Option<Text>,
    points: Option<Vec<String>>,
    #[serde(default = "one")]
    shaft_speed_ratio: f64,
}

fn one() -> f64 {
    1.0
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct GearFile {
    name: String,
    teeth: u32,
    mating_teeth: u32,
    #[serde(default = "one")]
    shaft_speed_ratio: f64,
    points: Option<Vec<String>>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct BladeFile {
    name: String,
    count: u32,
    #[serde(default = "one")]
    shaft_speed_ratio: f64,
    points: Option<Vec<String>>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct BeltFile {
    name: String,
    drive_diameter: Text,
    driven_diameter: Text,
    length: Text,
    #[serde(default = "one")]
    shaft_speed_ratio: f64,
    points: Option<Vec<String>>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct CouplingFile {
    points: Vec<String>,
}

#[derive(Debug, Clone, Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct RecordFile {
    signal: Option<String>,
    fs: Option<Text>,
    units: Option<String>,
    speed: Option<Text>,
    keyphasor: Option<String>,
    spectrum: Option<String>,
    spectrum_units: Option<String>,
    spectrum_convention: Option<String>,
    spectrum_window: Option<String>,
    phase_1x: Option<Text>,
    load: Option<String>,
    label: Option<String>,
    #[serde(default)]
    baseline: bool,
}

/// A `[[points]]` entry: its own keys, and the fields of a single record written on the point
/// itself (`inline`) or a list of `[[points.records]]`.
#[derive(Debug, Clone)]
struct PointFile {
    name: String,
    location: Option<String>,
    direction: Direction,
    orientation: Option<Text>,
    sensor: Sensor,
    inline: RecordFile,
    records: Vec<RecordFile>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct PointHead {
    name: String,
    location: Option<String>,
    direction: Direction,
    orientation: Option<Text>,
    sensor: Sensor,
    #[serde(default)]
    records: Vec<RecordFile>,
}

impl<'de> Deserialize<'de> for PointFile {
    /// The point's own keys go to [`PointHead`], every other key must be a [`RecordFile`]
    /// field (serde's `flatten` cannot be combined with `deny_unknown_fields`).
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        use serde::de::Error;
        let mut t = toml::Table::deserialize(d)?;
        let mut head = toml::Table::new();
        for k in [
            "name",
            "location",
            "direction",
            "orientation",
            "sensor",
            "records",
        ] {
            if let Some(v) = t.remove(k) {
                head.insert(k.into(), v);
            }
        }
        let h = PointHead::deserialize(toml::Value::Table(head))
            .map_err(|e| D::Error::custom(e.message()))?;
        let inline = RecordFile::deserialize(toml::Value::Table(t)).map_err(|e| {
            D::Error::custom(format!(
                "{} (a point takes name, location, direction, orientation, sensor, records and the fields of one record)",
                e.message()
            ))
        })?;
        Ok(PointFile {
            name: h.name,
            location: h.location,
            direction: h.direction,
            orientation: h.orientation,
            sensor: h.sensor,
            inline,
            records: h.records,
        })
    }
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct CaseFile {
    title: Option<String>,
    bearing_catalogue: Option<String>,
    machine: MachineFile,
    #[serde(default)]
    bearings: Vec<BearingFile>,
    #[serde(default)]
    gears: Vec<GearFile>,
    #[serde(default)]
    blades: Vec<BladeFile>,
    #[serde(default)]
    belts: Vec<BeltFile>,
    #[serde(default)]
    couplings: Vec<CouplingFile>,
    #[serde(default)]
    limits: Vec<LimitTable>,
    points: Vec<PointFile>,
}

/// Standards a case can ask for (`machine.standards`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum StandardChoice {
    /// ISO 20816-3 housing zones
    Iso20816_3,
    /// ISO 10816-1 general classes
    Iso10816_1,
    /// ISO 7919-3 shaft curves
    Iso7919_3,
    /// API 617 A_vl
    Api617,
    /// API 610 housing limits
    Api610,
}

impl StandardChoice {
    fn parse(s: &str) -> Result<StandardChoice> {
        match s
            .trim()
            .to_ascii_lowercase()
            .replace([' ', '_'], "-")
            .as_str()
        {
            "iso20816-3" | "iso-20816-3" | "iso10816-3" => Ok(StandardChoice::Iso20816_3),
            "iso10816-1" | "iso-10816-1" | "iso20816-1" => Ok(StandardChoice::Iso10816_1),
            "iso7919-3" | "iso-7919-3" => Ok(StandardChoice::Iso7919_3),
            "api617" | "api-617" => Ok(StandardChoice::Api617),
            "api610" | "api-610" => Ok(StandardChoice::Api610),
            _ => Err(DiagnoseError::invalid(
                "machine.standards",
                format!(
                    "'{s}' is not a supported standard; use iso20816-3, iso10816-1, iso7919-3, api617, api610"
                ),
            )),
        }
    }
}

/// The machine, in SI units.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Machine {
    /// name
    pub name: String,
    /// machine type
    pub kind: MachineType,
    /// rated power, W
    pub power_w: Option<f64>,
    /// number of stages (API 610 power per stage)
    pub stages: u32,
    /// nominal speed, rpm
    pub speed_rpm: Option<f64>,
    /// maximum continuous speed, rpm (API 617)
    pub max_continuous_speed_rpm: Option<f64>,
    /// ISO 20816-3 group number (1, 2), `None` when not defined
    pub iso20816_group: Option<u8>,
    /// ISO 20816-3 support (`rigid`, `flexible`), `None` when not defined
    pub iso20816_support: Option<&'static str>,
    /// ISO 20816-3 group, or the reason it is not defined
    #[serde(skip)]
    pub group: std::result::Result<iso20816::Group, String>,
    /// ISO 20816-3 support, or the reason it is not defined
    #[serde(skip)]
    pub support: std::result::Result<iso20816::Support, String>,
    /// ISO 10816-1 class
    pub iso10816_class: Option<iso20816::Class>,
    /// API 610 operating region
    pub api610_region: api610::Region,
    /// line frequency, Hz
    pub line_frequency_hz: Option<f64>,
    /// poles of an induction motor
    pub poles: Option<u32>,
    /// rotor bars
    pub rotor_bars: Option<u32>,
    /// known natural frequencies (bump test, model), Hz
    pub natural_frequencies_hz: Vec<f64>,
    /// standards to apply (`None`: the defaults of docs/diagnosis.md)
    pub standards: Option<Vec<StandardChoice>>,
}

/// A bearing of the machine.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Bearing {
    /// name
    pub name: String,
    /// type
    pub kind: BearingType,
    /// catalogue designation, if it came from the catalogue
    pub catalogue: Option<String>,
    /// the catalogue entry's source
    pub source: Option<String>,
    /// geometry (rolling-element bearings)
    pub geometry: Option<BearingGeometry>,
    /// points that see it (`None`: all)
    pub points: Option<Vec<String>>,
    /// its shaft speed / the machine's measured speed
    pub shaft_speed_ratio: f64,
}

/// A gear pair; `teeth` is the gear on the shaft turning at `shaft_speed_ratio` × speed.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Gear {
    /// name
    pub name: String,
    /// teeth of the gear
    pub teeth: u32,
    /// teeth of its mate
    pub mating_teeth: u32,
    /// its shaft speed / the measured speed
    pub shaft_speed_ratio: f64,
    /// points that see it
    pub points: Option<Vec<String>>,
}

/// A bladed row or impeller.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Blades {
    /// name
    pub name: String,
    /// blade or vane count
    pub count: u32,
    /// its shaft speed / the measured speed
    pub shaft_speed_ratio: f64,
    /// points that see it
    pub points: Option<Vec<String>>,
}

/// A belt drive.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Belt {
    /// name
    pub name: String,
    /// drive sheave pitch diameter, m
    pub drive_diameter_m: f64,
    /// driven sheave pitch diameter, m
    pub driven_diameter_m: f64,
    /// belt length, m
    pub length_m: f64,
    /// drive shaft speed / measured speed
    pub shaft_speed_ratio: f64,
    /// points that see it
    pub points: Option<Vec<String>>,
}

/// Where the running speed of a record comes from.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "snake_case", tag = "kind")]
pub enum SpeedSpec {
    /// given, rpm
    Given {
        /// rpm
        rpm: f64,
    },
    /// the RPM stored in the signal file
    File,
    /// not given: the file's RPM if it has one, else the machine's nominal speed
    Default,
}

/// What a record holds.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "snake_case", tag = "kind")]
pub enum Source {
    /// a time signal: file and channel
    Signal {
        /// the file (resolved against the case directory)
        path: PathBuf,
        /// channel selector
        channel: Option<String>,
    },
    /// a spectrum (CSV: frequency in Hz, amplitude)
    Spectrum {
        /// the file
        path: PathBuf,
        /// unit of the amplitudes
        units: String,
        /// amplitude convention
        convention: rotorlab_signal::Amplitude,
        /// window the spectrum was made with
        window: rotorlab_signal::Window,
    },
}

/// One record of a point.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Record {
    /// label (default `record N`)
    pub label: String,
    /// data
    pub source: Source,
    /// sample rate, Hz
    pub fs_hz: Option<f64>,
    /// unit of the samples when the file gives none
    pub units: Option<String>,
    /// running speed
    pub speed: SpeedSpec,
    /// keyphasor: file and channel
    pub keyphasor: Option<(PathBuf, Option<String>)>,
    /// 1X phase lag given with a spectrum, deg
    pub phase_1x_deg: Option<f64>,
    /// operating condition label (e.g. load)
    pub load: Option<String>,
    /// a reference (baseline) record of the point
    pub baseline: bool,
}

/// A measurement point.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Point {
    /// name
    pub name: String,
    /// location (bearing housing); points of one location are compared (H–V, axial)
    pub location: String,
    /// direction
    pub direction: Direction,
    /// transducer angle, deg from +x towards +y
    pub orientation_deg: Option<f64>,
    /// transducer
    pub sensor: Sensor,
    /// records
    pub records: Vec<Record>,
}

/// A checked case.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Case {
    /// title
    pub title: String,
    /// the case file
    pub path: PathBuf,
    /// the machine
    pub machine: Machine,
    /// bearings
    pub bearings: Vec<Bearing>,
    /// gears
    pub gears: Vec<Gear>,
    /// bladed rows
    pub blades: Vec<Blades>,
    /// belts
    pub belts: Vec<Belt>,
    /// pairs of points across a coupling (same direction)
    pub couplings: Vec<(String, String)>,
    /// user limit tables
    pub limits: Vec<LimitTable>,
    /// points
    pub points: Vec<Point>,
}

fn q(field: &str, s: &str, quantity: Quantity) -> Result<f64> {
    units::parse(s, quantity).map_err(|e| DiagnoseError::invalid(field, e.to_string()))
}

fn rpm(field: &str, s: &str) -> Result<f64> {
    let w = q(field, s, Quantity::AngularSpeed)?;
    if !(w > 0.0) {
        return Err(DiagnoseError::invalid(
            field,
            format!("speed '{s}' must be positive"),
        ));
    }
    Ok(units::rad_s_to_rpm(w))
}

fn hz(field: &str, s: &str) -> Result<f64> {
    let w = q(field, s, Quantity::Frequency)?;
    if !(w > 0.0) {
        return Err(DiagnoseError::invalid(
            field,
            format!("frequency '{s}' must be positive"),
        ));
    }
    Ok(units::rad_s_to_hz(w))
}

/// `FILE[:CHANNEL]` relative to `base`: the whole text if it names a file, else split at the
/// last ':'.
pub fn split_file_channel(base: &Path, s: &str) -> (PathBuf, Option<String>) {
    let whole = base.join(s);
    if whole.exists() {
        return (whole, None);
    }
    if let Some((f, c)) = s.rsplit_once(':')
        && !f.is_empty()
        && !c.contains('/')
    {
        return (base.join(f), Some(c.to_string()));
    }
    (whole, None)
}

fn ratio(field: &str, r: f64) -> Result<f64> {
    if r.is_finite() && r > 0.0 {
        Ok(r)
    } else {
        Err(DiagnoseError::invalid(
            field,
            format!("{r} must be a positive ratio of shaft speeds"),
        ))
    }
}

impl Case {
    /// Read and check a case file. The bearing catalogue is the built-in one plus the case's
    /// `bearing_catalogue` file and `extra` (e.g. a `--catalogue` file).
    pub fn read(path: &Path, extra: Option<&Catalogue>) -> Result<Case> {
        let text = std::fs::read_to_string(path).map_err(|e| DiagnoseError::Io {
            path: path.to_path_buf(),
            source: e,
        })?;
        Case::parse(&text, path, extra)
    }

    /// Parse and check a case file's text; `path` gives the directory that relative paths start
    /// from.
    pub fn parse(text: &str, path: &Path, extra: Option<&Catalogue>) -> Result<Case> {
        let f: CaseFile = toml::from_str(text).map_err(|e| DiagnoseError::Parse {
            path: path.to_path_buf(),
            message: format!(
                "{e}{}",
                rotorlab_core::input_kind::hint(
                    text,
                    rotorlab_core::input_kind::InputKind::Diagnose
                )
            ),
        })?;
        let base = path.parent().unwrap_or(Path::new("")).to_path_buf();
        let mut catalogue = Catalogue::builtin();
        if let Some(c) = &f.bearing_catalogue {
            catalogue.extend(Catalogue::read(&base.join(c))?);
        }
        if let Some(c) = extra {
            catalogue.extend(c.clone());
        }
        let m = &f.machine;
        let power_w = m
            .power
            .as_deref()
            .map(|s| q("machine.power", s, Quantity::Power))
            .transpose()?;
        let group = match (m.group, power_w) {
            (Some(g), _) => iso20816::Group::from_number(g),
            (None, Some(p)) => iso20816::Group::from_power(p),
            (None, None) => Err(
                "no machine group: give machine.power (or machine.group = 1 or 2) for ISO 20816-3"
                    .to_string(),
            ),
        };
        let support = match &m.support {
            Some(s) => iso20816::Support::parse(s),
            None => Err(
                "no support flexibility: give machine.support = \"rigid\" or \"flexible\" for ISO 20816-3"
                    .to_string(),
            ),
        };
        let machine = Machine {
            iso20816_group: group.as_ref().ok().map(|g| g.number()),
            iso20816_support: support.as_ref().ok().map(|s| s.name()),
            name: m.name.clone().unwrap_or_else(|| "machine".into()),
            kind: m.kind,
            power_w,
            stages: m.stages.unwrap_or(1).max(1),
            speed_rpm: m
                .speed
                .as_deref()
                .map(|s| rpm("machine.speed", s))
                .transpose()?,
            max_continuous_speed_rpm: m
                .max_continuous_speed
                .as_deref()
                .map(|s| rpm("machine.max_continuous_speed", s))
                .transpose()?,
            group,
            support,
            iso10816_class: m
                .iso10816_class
                .as_deref()
                .map(|s| {
                    iso20816::Class::parse(s)
                        .map_err(|e| DiagnoseError::invalid("machine.iso10816_class", e))
                })
                .transpose()?,
            api610_region: match &m.api610_region {
                Some(s) => api610::Region::parse(s)
                    .map_err(|e| DiagnoseError::invalid("machine.api610_region", e))?,
                None => api610::Region::Preferred,
            },
            line_frequency_hz: m
                .line_frequency
                .as_deref()
                .map(|s| hz("machine.line_frequency", s))
                .transpose()?,
            poles: m.poles,
            rotor_bars: m.rotor_bars,
            natural_frequencies_hz: m
                .natural_frequencies
                .iter()
                .enumerate()
                .map(|(i, s)| hz(&format!("machine.natural_frequencies[{i}]"), s))
                .collect::<Result<_>>()?,
            standards: m
                .standards
                .as_ref()
                .map(|v| v.iter().map(|s| StandardChoice::parse(s)).collect())
                .transpose()?,
        };
        if machine.poles.is_some() != machine.line_frequency_hz.is_some() {
            return Err(DiagnoseError::invalid(
                "machine.poles",
                "give both machine.line_frequency and machine.poles for the motor frequencies",
            ));
        }
        if let Some(p) = machine.poles
            && (p == 0 || !p.is_multiple_of(2))
        {
            // QA: 3 poles read "no induction-motor frequencies (give … machine.poles)"
            return Err(DiagnoseError::invalid(
                "machine.poles",
                format!("{p} poles: the number of poles must be even and at least 2"),
            ));
        }
        let mut bearings = Vec::new();
        for (i, b) in f.bearings.iter().enumerate() {
            let field = format!("bearings[{i}] ({})", b.name);
            let geom = (
                b.elements,
                &b.element_diameter,
                &b.pitch_diameter,
                &b.contact_angle,
            );
            let (geometry, cat, source) = match (&b.catalogue, geom) {
                (Some(_), (Some(_), _, _, _)) | (Some(_), (_, Some(_), _, _)) => {
                    return Err(DiagnoseError::invalid(
                        field,
                        "give either catalogue or the geometry (elements, element_diameter, pitch_diameter), not both",
                    ));
                }
                (Some(c), _) => {
                    let (e, g) = catalogue
                        .lookup(c)
                        .map_err(|e| DiagnoseError::invalid(&field, e.to_string()))?;
                    (Some(g), Some(e.name.clone()), Some(e.source.clone()))
                }
                (None, (Some(n), Some(d), Some(dp), a)) => {
                    let d = q(&format!("{field}.element_diameter"), d, Quantity::Length)?;
                    let dp = q(&format!("{field}.pitch_diameter"), dp, Quantity::Length)?;
                    let a = a
                        .as_deref()
                        .map(|s| q(&format!("{field}.contact_angle"), s, Quantity::Angle))
                        .transpose()?
                        .unwrap_or(0.0);
                    (Some(BearingGeometry::new(n, d, dp, a)?), None, None)
                }
                (None, (None, None, None, None)) if b.kind != BearingType::Rolling => {
                    (None, None, None)
                }
                (None, _) => {
                    return Err(DiagnoseError::invalid(
                        field,
                        "a rolling-element bearing needs catalogue = \"6205\" (a catalogue designation) or its geometry: elements, element_diameter, pitch_diameter (and contact_angle)",
                    ));
                }
            };
            bearings.push(Bearing {
                name: b.name.clone(),
                kind: b.kind,
                catalogue: cat,
                source,
                geometry,
                points: b.points.clone(),
                shaft_speed_ratio: ratio(
                    &format!("{field}.shaft_speed_ratio"),
                    b.shaft_speed_ratio,
                )?,
            });
        }
        let gears = f
            .gears
            .iter()
            .enumerate()
            .map(|(i, g)| {
                if g.teeth == 0 || g.mating_teeth == 0 {
                    return Err(DiagnoseError::invalid(
                        format!("gears[{i}]"),
                        "teeth and mating_teeth must be at least 1",
                    ));
                }
                Ok(Gear {
                    name: g.name.clone(),
                    teeth: g.teeth,
                    mating_teeth: g.mating_teeth,
                    shaft_speed_ratio: ratio(
                        &format!("gears[{i}].shaft_speed_ratio"),
                        g.shaft_speed_ratio,
                    )?,
                    points: g.points.clone(),
                })
            })
            .collect::<Result<Vec<_>>>()?;
        let blades = f
            .blades
            .iter()
            .enumerate()
            .map(|(i, b)| {
                if b.count == 0 {
                    return Err(DiagnoseError::invalid(
                        format!("blades[{i}].count"),
                        "the blade or vane count must be at least 1",
                    ));
                }
                Ok(Blades {
                    name: b.name.clone(),
                    count: b.count,
                    shaft_speed_ratio: ratio(
                        &format!("blades[{i}].shaft_speed_ratio"),
                        b.shaft_speed_ratio,
                    )?,
                    points: b.points.clone(),
                })
            })
            .collect::<Result<Vec<_>>>()?;
        let belts = f
            .belts
            .iter()
            .enumerate()
            .map(|(i, b)| {
                let fl = |n: &str| format!("belts[{i}].{n}");
                Ok(Belt {
                    name: b.name.clone(),
                    drive_diameter_m: q(
                        &fl("drive_diameter"),
                        &b.drive_diameter,
                        Quantity::Length,
                    )?,
                    driven_diameter_m: q(
                        &fl("driven_diameter"),
                        &b.driven_diameter,
                        Quantity::Length,
                    )?,
                    length_m: q(&fl("length"), &b.length, Quantity::Length)?,
                    shaft_speed_ratio: ratio(&fl("shaft_speed_ratio"), b.shaft_speed_ratio)?,
                    points: b.points.clone(),
                })
            })
            .collect::<Result<Vec<_>>>()?;
        let mut points = Vec::new();
        if f.points.is_empty() {
            return Err(DiagnoseError::invalid(
                "points",
                "the case has no measurement points ([[points]])",
            ));
        }
        for (i, p) in f.points.iter().enumerate() {
            let field = format!("points[{i}] ({})", p.name);
            if points.iter().any(|x: &Point| x.name == p.name) {
                return Err(DiagnoseError::invalid(
                    field,
                    format!("point name '{}' is used twice", p.name),
                ));
            }
            let mut list: Vec<(String, &RecordFile)> = Vec::new();
            let inline = &p.inline;
            let has_inline = inline.signal.is_some() || inline.spectrum.is_some();
            if has_inline {
                list.push((field.clone(), inline));
            }
            for (j, r) in p.records.iter().enumerate() {
                list.push((format!("{field}.records[{j}]"), r));
            }
            if list.is_empty() {
                return Err(DiagnoseError::invalid(
                    field,
                    "the point has no data: give signal = \"FILE[:CHANNEL]\" or spectrum = \"FILE.csv\" (or [[points.records]])",
                ));
            }
            let mut records = Vec::new();
            for (k, (rf, r)) in list.into_iter().enumerate() {
                records.push(record(&base, &rf, r, k)?);
            }
            points.push(Point {
                name: p.name.clone(),
                location: p.location.clone().unwrap_or_else(|| p.name.clone()),
                direction: p.direction,
                orientation_deg: p
                    .orientation
                    .as_deref()
                    .map(|s| {
                        q(&format!("{field}.orientation"), s, Quantity::Angle).map(f64::to_degrees)
                    })
                    .transpose()?,
                sensor: p.sensor,
                records,
            });
        }
        let names: Vec<&str> = points.iter().map(|p| p.name.as_str()).collect();
        let check_points = |field: &str, list: &Option<Vec<String>>| -> Result<()> {
            if let Some(l) = list {
                for n in l {
                    if !names.contains(&n.as_str()) {
                        return Err(DiagnoseError::invalid(
                            field,
                            format!(
                                "point '{n}' does not exist; the points are {}",
                                names.join(", ")
                            ),
                        ));
                    }
                }
            }
            Ok(())
        };
        for (i, b) in bearings.iter().enumerate() {
            check_points(&format!("bearings[{i}].points"), &b.points)?;
        }
        for (i, g) in gears.iter().enumerate() {
            check_points(&format!("gears[{i}].points"), &g.points)?;
        }
        for (i, b) in blades.iter().enumerate() {
            check_points(&format!("blades[{i}].points"), &b.points)?;
        }
        for (i, l) in f.limits.iter().enumerate() {
            l.check(&format!("limits[{i}]"))?;
            check_points(&format!("limits[{i}].points"), &l.points)?;
        }
        let mut couplings = Vec::new();
        for (i, c) in f.couplings.iter().enumerate() {
            if c.points.len() != 2 {
                return Err(DiagnoseError::invalid(
                    format!("couplings[{i}].points"),
                    "give two points, one on each side of the coupling, in the same direction",
                ));
            }
            check_points(&format!("couplings[{i}].points"), &Some(c.points.clone()))?;
            couplings.push((c.points[0].clone(), c.points[1].clone()));
        }
        Ok(Case {
            title: f.title.unwrap_or_else(|| machine.name.clone()),
            path: path.to_path_buf(),
            machine,
            bearings,
            gears,
            blades,
            belts,
            couplings,
            limits: f.limits,
            points,
        })
    }
}

fn record(base: &Path, field: &str, r: &RecordFile, k: usize) -> Result<Record> {
    let source = match (&r.signal, &r.spectrum) {
        (Some(_), Some(_)) => {
            return Err(DiagnoseError::invalid(
                field,
                "give either signal or spectrum, not both",
            ));
        }
        (Some(s), None) => {
            let (path, channel) = split_file_channel(base, s);
            Source::Signal { path, channel }
        }
        (None, Some(s)) => {
            let units = r.spectrum_units.clone().ok_or_else(|| {
                DiagnoseError::invalid(
                    format!("{field}.spectrum_units"),
                    "a spectrum needs the unit of its amplitudes, e.g. spectrum_units = \"mm/s\"",
                )
            })?;
            let convention = match &r.spectrum_convention {
                Some(c) => rotorlab_signal::Amplitude::parse(c).map_err(|e| {
                    DiagnoseError::invalid(format!("{field}.spectrum_convention"), e.to_string())
                })?,
                None => {
                    return Err(DiagnoseError::invalid(
                        format!("{field}.spectrum_convention"),
                        "a spectrum needs its amplitude convention: rms, 0-pk or pk-pk",
                    ));
                }
            };
            let window = match &r.spectrum_window {
                Some(w) => rotorlab_signal::Window::parse(w).map_err(|e| {
                    DiagnoseError::invalid(format!("{field}.spectrum_window"), e.to_string())
                })?,
                None => rotorlab_signal::Window::Hann,
            };
            Source::Spectrum {
                path: base.join(s),
                units,
                convention,
                window,
            }
        }
        (None, None) => {
            return Err(DiagnoseError::invalid(
                field,
                "a record needs signal = \"FILE[:CHANNEL]\" or spectrum = \"FILE.csv\"",
            ));
        }
    };
    let speed = match r.speed.as_deref().map(str::trim) {
        None => SpeedSpec::Default,
        Some("file") => SpeedSpec::File,
        Some(s) => SpeedSpec::Given {
            rpm: rpm(&format!("{field}.speed"), s)?,
        },
    };
    Ok(Record {
        label: r
            .label
            .clone()
            .unwrap_or_else(|| format!("record {}", k + 1)),
        source,
        fs_hz: r
            .fs
            .as_deref()
            .map(|s| hz(&format!("{field}.fs"), s))
            .transpose()?,
        units: r.units.clone(),
        speed,
        keyphasor: r.keyphasor.as_deref().map(|s| split_file_channel(base, s)),
        phase_1x_deg: r
            .phase_1x
            .as_deref()
            .map(|s| q(&format!("{field}.phase_1x"), s, Quantity::Angle).map(f64::to_degrees))
            .transpose()?,
        load: r.load.clone(),
        baseline: r.baseline,
    })
}

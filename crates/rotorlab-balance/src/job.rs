//! The balance job file (`job.toml`): schema, validation and conversion to SI.
//!
//! The file grows run by run: machine, planes, sensors, the as-found run, each trial run with
//! the weights added and removed, coefficients given directly, the solver settings, an
//! optional rotor model for model-based coefficients and modal balancing, and API residual
//! unbalance checks. The schema is documented in docs/balancing.md.

use crate::error::{BalanceError, Result};
use crate::vector::{
    Conventions, MassUnit, Polar, VibUnit, WeightAmount, parse_angle_deg, parse_polar,
    parse_vib_unit, parse_weight_amount, reading_si,
};
use num_complex::Complex64 as C64;
use rotorlab_core::units::{self, Quantity, Value};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// A value, or a list of values, one per balancing speed.
#[derive(Debug, Clone, Deserialize)]
#[serde(untagged)]
pub enum OneOrMany {
    /// one value (a job with one speed)
    One(Item),
    /// one value per speed, in the order of `machine.speeds`
    Many(Vec<Item>),
}

/// A reading or coefficient: `"45@120"`, or a bare amplitude number.
#[derive(Debug, Clone, Deserialize)]
#[serde(untagged)]
pub enum Item {
    /// text in the amplitude@angle notation
    Text(String),
    /// an amplitude (amplitude-only readings)
    Number(f64),
}

impl Item {
    fn polar(&self, field: &str) -> Result<Polar> {
        match self {
            Item::Text(s) => parse_polar(field, s),
            Item::Number(v) => parse_polar(field, &v.to_string()),
        }
    }
}

/// `[machine]`
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MachineFile {
    /// name
    pub name: Option<String>,
    /// rotor mass (ISO 21940-11)
    pub mass: Option<Value>,
    /// one balancing speed ("3000 rpm"; a bare number is refused by name: a speed needs a unit)
    pub speed: Option<Value>,
    /// the balancing speeds; readings lists follow this order
    pub speeds: Option<Vec<Value>>,
    /// maximum service (continuous) speed for ISO/API (default: the highest balancing speed)
    pub service_speed: Option<Value>,
    /// ISO 21940-11 grade: 6.3, "G6.3" or "G 2.5"
    pub grade: Option<toml::Value>,
    /// static journal loads (mass units) per plane, for API 4W/N
    pub journal_loads: Option<Vec<Value>>,
    /// axial position of the centre of mass (ISO two-plane allocation, static/couple)
    pub center_of_mass: Option<Value>,
    /// support stiffness for the trial-weight sizing rule
    pub support_stiffness: Option<Value>,
}

/// `[[planes]]`
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlaneFile {
    /// name
    pub name: String,
    /// radius at which weights are fixed
    pub radius: Option<Value>,
    /// axial position
    pub z: Option<Value>,
    /// number of equally spaced holes (weight positions)
    pub holes: Option<usize>,
    /// angle of the first hole (default 0 deg)
    pub first_hole: Option<Value>,
    /// explicit allowed positions (angles)
    pub positions: Option<Vec<Value>>,
    /// largest correction allowed in this plane (mass at the radius, or unbalance)
    pub max_weight: Option<String>,
    /// smallest weight increment available (mass or unbalance)
    pub weight_step: Option<String>,
    /// shaft node of the plane in the rotor model
    pub node: Option<usize>,
}

/// `[[sensors]]`
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SensorFile {
    /// name, used as the key of readings
    pub name: String,
    /// unit and amplitude kind, e.g. "um pp", "mm/s rms"
    pub units: String,
    /// dimensionless weight for the weighted methods (default 1)
    pub weight: Option<f64>,
    /// reference amplitude: residuals are divided by it (an alternative to `weight` that makes
    /// sensors of different quantities comparable)
    pub scale: Option<String>,
    /// node of the rotor model where the sensor reads
    pub node: Option<usize>,
    /// direction of the sensor, from +x towards +y (model-based use)
    pub angle: Option<Value>,
}

/// A weight: `{ name = "T1", plane = "P1", weight = "10 g@0" }`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WeightFile {
    /// name (to remove it later)
    pub name: Option<String>,
    /// plane name
    pub plane: String,
    /// magnitude with unit, @ angle
    pub weight: String,
}

/// `[[runs]]`
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunFile {
    /// name
    pub name: Option<String>,
    /// weights added before this run
    #[serde(default)]
    pub add: Vec<WeightFile>,
    /// names of weights removed before this run
    #[serde(default)]
    pub remove: Vec<String>,
    /// readings per sensor (one per speed)
    #[serde(default)]
    pub readings: BTreeMap<String, OneOrMany>,
}

/// `[[coefficients]]`: influence coefficients of one plane given directly.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CoefficientFile {
    /// plane name
    pub plane: String,
    /// "READING UNIT per WEIGHT UNIT", e.g. "um pp per g", "mil pp per oz", "mm/s rms per g*mm"
    pub units: String,
    /// per sensor (one per speed), amplitude@angle
    pub values: BTreeMap<String, OneOrMany>,
}

/// The solution method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum Method {
    /// least squares of the residual readings (Goodman 1964)
    #[default]
    LeastSquares,
    /// least squares with per-sensor/speed weights
    Weighted,
    /// minimise the largest residual magnitude (second-order cone program)
    MinMax,
}

impl Method {
    /// Label as on the command line.
    pub fn as_str(self) -> &'static str {
        match self {
            Method::LeastSquares => "least-squares",
            Method::Weighted => "weighted",
            Method::MinMax => "min-max",
        }
    }
}

/// `[solve]`
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SolveFile {
    /// method (the command line's --method wins)
    pub method: Option<Method>,
    /// planes left out of the solution
    #[serde(default)]
    pub drop_planes: Vec<String>,
    /// drop planes found non-independent (Darlow) automatically
    #[serde(default)]
    pub auto_drop: bool,
    /// Darlow significance factor below which a plane is non-independent (default 0.2)
    pub independence_threshold: Option<f64>,
    /// condition number above which a warning is given (default 100)
    pub condition_limit: Option<f64>,
    /// per-speed weights (weighted methods), one per balancing speed
    pub speed_weights: Option<Vec<f64>>,
    /// weighted methods: divide each residual by its as-found amplitude, so the objective is
    /// the relative residual (min-max then maximises the smallest reduction)
    #[serde(default)]
    pub relative: bool,
}

/// How the rotor model's influence coefficients are used.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum ModelUse {
    /// for planes that have neither trial runs nor given coefficients (a first guess)
    #[default]
    MissingPlanes,
    /// for every plane (trial runs then only give the as-found readings)
    AllPlanes,
    /// computed and reported beside the measured ones, not used
    Compare,
}

/// `[model]`
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModelFile {
    /// rotor model file, relative to the job file
    pub file: String,
    /// how the model coefficients are used
    #[serde(default)]
    pub use_for: ModelUse,
}

/// N or N+2 modal balancing.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum ModalMethod {
    /// N planes for N modes (each modal set leaves the other balanced modes alone)
    #[serde(rename = "N")]
    N,
    /// N+2 planes: the modal sets also have no resultant force and moment (rigid-body balance
    /// kept; Kellenberger)
    #[serde(rename = "N+2")]
    NPlus2,
}

/// `[modal]`
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModalFile {
    /// number of flexural modes balanced
    pub modes: usize,
    /// "N" or "N+2"
    pub method: ModalMethod,
    /// the balancing speed used for each mode (one of machine.speeds, near its critical)
    pub speeds: Option<Vec<Value>>,
    /// speed at which the model's mode shapes are computed (default: the first modal speed)
    pub shape_speed: Option<Value>,
}

/// `[[residual_checks]]`: the API six-position residual unbalance test of one plane.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ResidualCheckFile {
    /// plane name
    pub plane: String,
    /// trial weight: mass at the plane radius, or unbalance
    pub trial: String,
    /// trial positions (default: equally spaced, one per reading, from 0)
    pub positions: Option<Vec<Value>>,
    /// amplitudes read at each position (any one unit)
    pub readings: Vec<f64>,
    /// allowed residual unbalance (default: API 4W/N of the plane's journal load)
    pub limit: Option<String>,
}

/// `[output]`
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OutputFile {
    /// unit of weight masses in the results (default g)
    pub mass_unit: Option<String>,
}

/// The job file as written.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JobFile {
    /// title
    pub title: Option<String>,
    /// angle conventions
    #[serde(default)]
    pub conventions: Conventions,
    /// machine data
    #[serde(default)]
    pub machine: MachineFile,
    /// output settings
    #[serde(default)]
    pub output: OutputFile,
    /// correction planes
    pub planes: Vec<PlaneFile>,
    /// sensors
    #[serde(default)]
    pub sensors: Vec<SensorFile>,
    /// weights on the rotor at the as-found run
    #[serde(default)]
    pub existing_weights: Vec<WeightFile>,
    /// runs, in the order they were made
    #[serde(default)]
    pub runs: Vec<RunFile>,
    /// coefficients given directly
    #[serde(default)]
    pub coefficients: Vec<CoefficientFile>,
    /// solver settings
    #[serde(default)]
    pub solve: SolveFile,
    /// rotor model
    pub model: Option<ModelFile>,
    /// modal balancing
    pub modal: Option<ModalFile>,
    /// API residual unbalance checks
    #[serde(default)]
    pub residual_checks: Vec<ResidualCheckFile>,
}

/// Machine data in SI.
#[derive(Debug, Clone, Default)]
pub struct Machine {
    /// name
    pub name: Option<String>,
    /// rotor mass, kg
    pub mass_kg: Option<f64>,
    /// balancing speeds, rad/s
    pub speeds: Vec<f64>,
    /// maximum service speed, rad/s
    pub service_speed: f64,
    /// ISO grade G, mm/s
    pub grade_mm_s: Option<f64>,
    /// journal static loads per plane, kg
    pub journal_loads_kg: Option<Vec<f64>>,
    /// centre of mass, m
    pub center_of_mass_m: Option<f64>,
    /// support stiffness, N/m
    pub support_stiffness_n_m: Option<f64>,
}

/// A correction plane in SI.
#[derive(Debug, Clone)]
pub struct Plane {
    /// name
    pub name: String,
    /// radius, m
    pub radius_m: Option<f64>,
    /// axial position, m
    pub z_m: Option<f64>,
    /// allowed weight positions, degrees in the job's weight-angle convention
    pub positions_deg: Option<Vec<f64>>,
    /// largest correction, kg·m
    pub max_unbalance: Option<f64>,
    /// weight increment
    pub step: Option<WeightAmount>,
    /// model node
    pub node: Option<usize>,
}

/// A sensor.
#[derive(Debug, Clone)]
pub struct Sensor {
    /// name
    pub name: String,
    /// unit of its readings
    pub unit: VibUnit,
    /// objective weight per SI 0-pk unit (1 unless `weight` or `scale` is given)
    pub weight: f64,
    /// whether `weight` or `scale` was given
    pub weighted: bool,
    /// whether the weight makes the residual dimensionless (`scale`)
    pub scaled: bool,
    /// model node
    pub node: Option<usize>,
    /// direction, rad from +x towards +y
    pub angle_rad: Option<f64>,
}

/// A weight on the rotor.
#[derive(Debug, Clone)]
pub struct Weight {
    /// name
    pub name: String,
    /// plane index
    pub plane: usize,
    /// complex unbalance, kg·m (model convention)
    pub u: C64,
}

/// One run: the weights added since the as-found state and the readings.
#[derive(Debug, Clone)]
pub struct Run {
    /// name
    pub name: String,
    /// total weight per plane added relative to the as-found state, kg·m (complex)
    pub state: Vec<C64>,
    /// the weights on the rotor during the run that were added during the job
    pub weights: Vec<Weight>,
    /// readings per row (`sensor × speeds + speed`): complex (SI 0-pk) or amplitude only
    pub readings: Vec<Option<Reading>>,
}

/// A reading.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Reading {
    /// amplitude and phase: complex, SI 0-pk
    Vector(C64),
    /// amplitude only, SI 0-pk
    Amplitude(f64),
}

impl Reading {
    /// Amplitude, SI 0-pk.
    pub fn amplitude(&self) -> f64 {
        match self {
            Reading::Vector(c) => c.norm(),
            Reading::Amplitude(a) => *a,
        }
    }
}

/// Coefficients of one plane given directly (complex, SI per kg·m), per row.
#[derive(Debug, Clone)]
pub struct GivenCoefficients {
    /// plane index
    pub plane: usize,
    /// per row
    pub values: Vec<Option<C64>>,
}

/// Solver settings.
#[derive(Debug, Clone)]
pub struct SolveOptions {
    /// method
    pub method: Method,
    /// planes dropped (indices)
    pub drop: Vec<usize>,
    /// drop non-independent planes automatically
    pub auto_drop: bool,
    /// Darlow threshold
    pub independence_threshold: f64,
    /// condition number warning limit
    pub condition_limit: f64,
    /// per-speed weights
    pub speed_weights: Vec<f64>,
    /// relative residuals (weighted and min-max methods)
    pub relative: bool,
}

/// Model reference.
#[derive(Debug, Clone)]
pub struct ModelRef {
    /// resolved path
    pub path: PathBuf,
    /// use
    pub use_for: ModelUse,
}

/// Modal balancing settings.
#[derive(Debug, Clone)]
pub struct ModalSpec {
    /// number of modes
    pub modes: usize,
    /// method
    pub method: ModalMethod,
    /// index into machine.speeds per mode
    pub speed_index: Vec<usize>,
    /// speed of the mode shapes, rad/s
    pub shape_speed: f64,
}

/// API residual unbalance check.
#[derive(Debug, Clone)]
pub struct ResidualCheck {
    /// plane index
    pub plane: usize,
    /// trial unbalance, kg·m
    pub trial: f64,
    /// positions, deg (job convention)
    pub positions_deg: Vec<f64>,
    /// amplitudes
    pub readings: Vec<f64>,
    /// allowed residual, kg·m
    pub limit: Option<f64>,
}

/// A validated job in SI units.
#[derive(Debug, Clone)]
pub struct Job {
    /// title
    pub title: String,
    /// file it was read from
    pub file: Option<PathBuf>,
    /// conventions
    pub conventions: Conventions,
    /// mass unit of results
    pub mass_unit: MassUnit,
    /// machine
    pub machine: Machine,
    /// planes
    pub planes: Vec<Plane>,
    /// sensors
    pub sensors: Vec<Sensor>,
    /// weights on the rotor at the as-found run
    pub existing: Vec<Weight>,
    /// runs
    pub runs: Vec<Run>,
    /// coefficients given directly
    pub given: Vec<GivenCoefficients>,
    /// solver settings
    pub solve: SolveOptions,
    /// model
    pub model: Option<ModelRef>,
    /// modal balancing
    pub modal: Option<ModalSpec>,
    /// residual checks
    pub residual_checks: Vec<ResidualCheck>,
    /// all readings are amplitude-only (four-run method)
    pub amplitude_only: bool,
}

impl Job {
    /// Number of rows (sensor × speed).
    pub fn n_rows(&self) -> usize {
        self.sensors.len() * self.machine.speeds.len()
    }

    /// (sensor, speed) of a row.
    pub fn row(&self, i: usize) -> (usize, usize) {
        let ns = self.machine.speeds.len();
        (i / ns, i % ns)
    }

    /// Label of a row: "1H @ 3000 rpm".
    pub fn row_label(&self, i: usize) -> String {
        let (s, k) = self.row(i);
        format!(
            "{} @ {:.0} rpm",
            self.sensors[s].name,
            units::rad_s_to_rpm(self.machine.speeds[k])
        )
    }

    /// The plane index of a name.
    pub fn plane_index(&self, field: &str, name: &str) -> Result<usize> {
        plane_index(&self.planes, field, name)
    }
}

fn plane_index(planes: &[Plane], field: &str, name: &str) -> Result<usize> {
    planes.iter().position(|p| p.name == name).ok_or_else(|| {
        BalanceError::invalid(
            field,
            format!(
                "no plane '{name}'; the planes are {}",
                planes
                    .iter()
                    .map(|p| format!("'{}'", p.name))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        )
    })
}

fn si(v: &Value, q: Quantity, field: &str) -> Result<f64> {
    v.si(q, field)
        .map_err(|e| BalanceError::invalid(field, e.to_string().replace(&format!("{field}: "), "")))
}

fn speed(field: &str, v: &Value) -> Result<f64> {
    // QA: `speed = 1800` gave TOML's "invalid type: integer, expected a string"
    let w = si(v, Quantity::AngularSpeed, field)?;
    if w <= 0.0 {
        return Err(BalanceError::invalid(
            field,
            format!(
                "speed {} rpm must be > 0 (balancing is done running)",
                units::rad_s_to_rpm(w)
            ),
        ));
    }
    Ok(w)
}

fn grade(v: &toml::Value) -> Result<f64> {
    let g = match v {
        toml::Value::Float(f) => *f,
        toml::Value::Integer(i) => *i as f64,
        toml::Value::String(s) => {
            let t = s.trim().trim_start_matches(['G', 'g']).trim();
            t.parse().map_err(|_| {
                BalanceError::invalid(
                    "machine.grade",
                    format!("'{s}' is not a grade such as 6.3, \"G6.3\" or \"G 2.5\""),
                )
            })?
        }
        _ => {
            return Err(BalanceError::invalid(
                "machine.grade",
                "expected a grade such as 6.3 or \"G6.3\"",
            ));
        }
    };
    if !(g.is_finite() && g > 0.0) {
        return Err(BalanceError::invalid(
            "machine.grade",
            format!("grade {g} must be > 0 mm/s"),
        ));
    }
    Ok(g)
}

/// A weight magnitude string (no angle), e.g. "20 g" or "300 g*mm".
fn amount(field: &str, text: &str) -> Result<WeightAmount> {
    let p = parse_polar(field, text)?;
    if p.angle_deg.is_some() {
        return Err(BalanceError::invalid(
            field,
            format!("'{text}' is a magnitude; leave out the @angle"),
        ));
    }
    parse_weight_amount(field, p.magnitude, p.unit.as_deref())
}

/// Parse a weight "10 g@45" of a plane into its complex unbalance.
fn weight(field: &str, text: &str, plane: &Plane, conv: &Conventions) -> Result<C64> {
    let p = parse_polar(field, text)?;
    let Some(angle) = p.angle_deg else {
        return Err(BalanceError::invalid(
            field,
            format!("weight '{text}' needs an angle: MAGNITUDE UNIT@ANGLE, e.g. \"10 g@45\""),
        ));
    };
    let amount = parse_weight_amount(field, p.magnitude, p.unit.as_deref())?;
    let u = amount.unbalance(field, plane.radius_m)?;
    Ok(conv.weight(u, angle))
}

impl JobFile {
    /// Parse job text. `file` names it in errors.
    pub fn parse(text: &str, file: &str) -> Result<Self> {
        toml::from_str(text).map_err(|e| BalanceError::Parse {
            file: file.to_string(),
            message: format!(
                "{e}{}",
                rotorlab_core::input_kind::hint(
                    text,
                    rotorlab_core::input_kind::InputKind::Balance
                )
            ),
        })
    }
}

/// Read and validate a job file; paths inside it are relative to its folder.
pub fn load_job(path: &Path) -> Result<Job> {
    let file = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| BalanceError::Io {
        file: file.clone(),
        message: e.to_string(),
    })?;
    let jf = JobFile::parse(&text, &file)?;
    let mut job = validate(&jf, path.parent())?;
    job.file = Some(path.to_path_buf());
    Ok(job)
}

/// Parse and validate job text; `base` is the folder for relative paths.
pub fn parse_job(text: &str, base: Option<&Path>) -> Result<Job> {
    validate(&JobFile::parse(text, "job")?, base)
}

fn items(field: &str, v: &OneOrMany, n_speeds: usize) -> Result<Vec<Item>> {
    let list = match v {
        OneOrMany::One(i) => vec![i.clone()],
        OneOrMany::Many(l) => l.clone(),
    };
    if list.len() != n_speeds {
        return Err(BalanceError::invalid(
            field,
            format!(
                "{} value(s) given but the job has {n_speeds} balancing speed(s) (machine.speeds); give one per speed",
                list.len()
            ),
        ));
    }
    Ok(list)
}

/// Validate the job file and convert it to SI.
pub fn validate(jf: &JobFile, base: Option<&Path>) -> Result<Job> {
    let conv = jf.conventions;
    let m = &jf.machine;
    let mass_unit = match &jf.output.mass_unit {
        Some(s) => MassUnit::parse("output.mass_unit", s)?,
        None => MassUnit::default(),
    };
    // speeds
    let mut speeds = Vec::new();
    match (&m.speed, &m.speeds) {
        (Some(_), Some(_)) => {
            return Err(BalanceError::invalid(
                "machine",
                "give either speed or speeds, not both",
            ));
        }
        (Some(s), None) => speeds.push(speed("machine.speed", s)?),
        (None, Some(l)) => {
            for (k, s) in l.iter().enumerate() {
                speeds.push(speed(&format!("machine.speeds[{k}]"), s)?);
            }
        }
        (None, None) => {}
    }
    if speeds.is_empty() {
        return Err(BalanceError::invalid(
            "machine.speeds",
            "no balancing speed given (e.g. speed = \"3000 rpm\" or speeds = [\"1500 rpm\", \"3000 rpm\"])",
        ));
    }
    for i in 0..speeds.len() {
        for j in 0..i {
            if (speeds[i] - speeds[j]).abs() <= 1e-9 * speeds[i] {
                return Err(BalanceError::invalid(
                    "machine.speeds",
                    format!("speed {} is given twice", i + 1),
                ));
            }
        }
    }
    let service_speed = match &m.service_speed {
        Some(s) => speed("machine.service_speed", s)?,
        None => speeds.iter().cloned().fold(0.0, f64::max),
    };
    let mass_kg = match &m.mass {
        Some(v) => {
            let x = si(v, Quantity::Mass, "machine.mass")?;
            if x <= 0.0 {
                return Err(BalanceError::invalid("machine.mass", "must be > 0"));
            }
            Some(x)
        }
        None => None,
    };
    let grade_mm_s = m.grade.as_ref().map(grade).transpose()?;
    let journal_loads_kg = match &m.journal_loads {
        Some(l) => Some(
            l.iter()
                .enumerate()
                .map(|(k, v)| {
                    let f = format!("machine.journal_loads[{k}]");
                    let x = si(v, Quantity::Mass, &f)?;
                    if x < 0.0 {
                        return Err(BalanceError::invalid(f, "must be >= 0"));
                    }
                    Ok(x)
                })
                .collect::<Result<Vec<_>>>()?,
        ),
        None => None,
    };
    let center_of_mass_m = m
        .center_of_mass
        .as_ref()
        .map(|v| si(v, Quantity::Length, "machine.center_of_mass"))
        .transpose()?;
    let support_stiffness_n_m = m
        .support_stiffness
        .as_ref()
        .map(|v| si(v, Quantity::Stiffness, "machine.support_stiffness"))
        .transpose()?;
    let machine = Machine {
        name: m.name.clone(),
        mass_kg,
        speeds: speeds.clone(),
        service_speed,
        grade_mm_s,
        journal_loads_kg,
        center_of_mass_m,
        support_stiffness_n_m,
    };
    let ns = speeds.len();

    // planes
    if jf.planes.is_empty() {
        return Err(BalanceError::invalid(
            "planes",
            "no correction plane given ([[planes]] with name and radius)",
        ));
    }
    let mut planes: Vec<Plane> = Vec::new();
    for (j, p) in jf.planes.iter().enumerate() {
        let f = |x: &str| format!("planes[{j}].{x}");
        if planes.iter().any(|q| q.name == p.name) {
            return Err(BalanceError::invalid(
                f("name"),
                format!("plane '{}' is given twice", p.name),
            ));
        }
        let radius_m = p
            .radius
            .as_ref()
            .map(|v| si(v, Quantity::Length, &f("radius")))
            .transpose()?;
        if let Some(r) = radius_m
            && r <= 0.0
        {
            return Err(BalanceError::invalid(
                f("radius"),
                format!("radius {r} m must be > 0"),
            ));
        }
        let z_m =
            p.z.as_ref()
                .map(|v| si(v, Quantity::Length, &f("z")))
                .transpose()?;
        let positions_deg = match (&p.holes, &p.positions) {
            (Some(_), Some(_)) => {
                return Err(BalanceError::invalid(
                    f("holes"),
                    "give either holes (a count) or positions (angles), not both",
                ));
            }
            (Some(n), None) => {
                if *n < 3 {
                    return Err(BalanceError::invalid(
                        f("holes"),
                        format!(
                            "{n} holes cannot place an arbitrary correction; at least 3 are needed"
                        ),
                    ));
                }
                let a0 = match &p.first_hole {
                    Some(s) => parse_angle_deg(&f("first_hole"), &s.to_string())?,
                    None => 0.0,
                };
                Some((0..*n).map(|k| a0 + 360.0 * k as f64 / *n as f64).collect())
            }
            (None, Some(l)) => Some(
                l.iter()
                    .enumerate()
                    .map(|(k, s)| {
                        parse_angle_deg(&format!("planes[{j}].positions[{k}]"), &s.to_string())
                    })
                    .collect::<Result<Vec<_>>>()?,
            ),
            (None, None) => None,
        };
        let max_unbalance = match &p.max_weight {
            Some(s) => {
                let a = amount(&f("max_weight"), s)?;
                let u = a.unbalance(&f("max_weight"), radius_m)?;
                // a limit of 0 would give 0 g corrections with meaningless angles
                if u <= 0.0 {
                    return Err(BalanceError::invalid(
                        f("max_weight"),
                        format!(
                            "plane '{}': max_weight '{}' must be > 0 (the largest correction allowed in the plane; leave it out for no limit)",
                            p.name,
                            s.trim()
                        ),
                    ));
                }
                Some(u)
            }
            None => None,
        };
        let step = match &p.weight_step {
            Some(s) => {
                let a = amount(&f("weight_step"), s)?;
                if a.unbalance(&f("weight_step"), radius_m)? <= 0.0 {
                    return Err(BalanceError::invalid(f("weight_step"), "must be > 0"));
                }
                Some(a)
            }
            None => None,
        };
        planes.push(Plane {
            name: p.name.clone(),
            radius_m,
            z_m,
            positions_deg,
            max_unbalance,
            step,
            node: p.node,
        });
    }

    // sensors
    let mut sensors: Vec<Sensor> = Vec::new();
    for (s, x) in jf.sensors.iter().enumerate() {
        let f = |y: &str| format!("sensors[{s}].{y}");
        if sensors.iter().any(|q| q.name == x.name) {
            return Err(BalanceError::invalid(
                f("name"),
                format!("sensor '{}' is given twice", x.name),
            ));
        }
        let unit = parse_vib_unit(&f("units"), &x.units)?;
        let (weight, weighted, scaled) = match (&x.weight, &x.scale) {
            (Some(_), Some(_)) => {
                return Err(BalanceError::invalid(
                    f("weight"),
                    "give either weight (dimensionless) or scale (a reference amplitude), not both",
                ));
            }
            (Some(w), None) => {
                if !(w.is_finite() && *w > 0.0) {
                    return Err(BalanceError::invalid(
                        f("weight"),
                        format!("weight {w} must be > 0"),
                    ));
                }
                (*w, true, false)
            }
            (None, Some(t)) => {
                let p = parse_polar(&f("scale"), t)?;
                let a = reading_si(&f("scale"), &p, &unit)?;
                if a <= 0.0 {
                    return Err(BalanceError::invalid(f("scale"), "must be > 0"));
                }
                (1.0 / a, true, true)
            }
            (None, None) => (1.0, false, false),
        };
        let angle_rad = x
            .angle
            .as_ref()
            .map(|a| parse_angle_deg(&f("angle"), &a.to_string()).map(f64::to_radians))
            .transpose()?;
        sensors.push(Sensor {
            name: x.name.clone(),
            unit,
            weight,
            weighted,
            scaled,
            node: x.node,
            angle_rad,
        });
    }
    let n_rows = sensors.len() * ns;
    let sensor_index = |field: &str, name: &str| -> Result<usize> {
        sensors.iter().position(|x| x.name == name).ok_or_else(|| {
            BalanceError::invalid(
                field,
                format!(
                    "no sensor '{name}'; the sensors are {}",
                    sensors
                        .iter()
                        .map(|x| format!("'{}'", x.name))
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            )
        })
    };

    // existing weights
    let mut existing = Vec::new();
    for (k, w) in jf.existing_weights.iter().enumerate() {
        let f = format!("existing_weights[{k}]");
        let j = plane_index(&planes, &format!("{f}.plane"), &w.plane)?;
        existing.push(Weight {
            name: w
                .name
                .clone()
                .unwrap_or_else(|| format!("existing {}", k + 1)),
            plane: j,
            u: weight(&format!("{f}.weight"), &w.weight, &planes[j], &conv)?,
        });
    }

    // runs: the ledger of added and removed weights
    let mut runs = Vec::new();
    let mut on: Vec<Weight> = Vec::new();
    let mut phase_count = 0usize;
    let mut amp_count = 0usize;
    for (r, x) in jf.runs.iter().enumerate() {
        let name = x.name.clone().unwrap_or_else(|| format!("run {}", r + 1));
        for (k, rm) in x.remove.iter().enumerate() {
            match on.iter().position(|w| &w.name == rm) {
                Some(i) => {
                    on.remove(i);
                }
                None => {
                    return Err(BalanceError::invalid(
                        format!("runs[{r}].remove[{k}]"),
                        format!(
                            "weight '{rm}' is not on the rotor before run '{name}'; weights on it: {}",
                            if on.is_empty() {
                                "none".to_string()
                            } else {
                                on.iter()
                                    .map(|w| format!("'{}'", w.name))
                                    .collect::<Vec<_>>()
                                    .join(", ")
                            }
                        ),
                    ));
                }
            }
        }
        for (k, a) in x.add.iter().enumerate() {
            let f = format!("runs[{r}].add[{k}]");
            let j = plane_index(&planes, &format!("{f}.plane"), &a.plane)?;
            let wname = a
                .name
                .clone()
                .unwrap_or_else(|| format!("{} ({name})", planes[j].name));
            if on.iter().any(|w| w.name == wname) {
                return Err(BalanceError::invalid(
                    format!("{f}.name"),
                    format!("a weight named '{wname}' is already on the rotor"),
                ));
            }
            let u = weight(&format!("{f}.weight"), &a.weight, &planes[j], &conv)?;
            if u.norm() == 0.0 {
                // it would change nothing, and the plane would be reported as having no trial run
                return Err(BalanceError::invalid(
                    format!("{f}.weight"),
                    format!(
                        "trial weight {} must be > 0 (run '{name}', plane '{}'): a zero weight changes nothing, so the run gives no influence coefficients",
                        a.weight.split('@').next().unwrap_or("").trim(),
                        planes[j].name
                    ),
                ));
            }
            on.push(Weight {
                name: wname,
                plane: j,
                u,
            });
        }
        let mut state = vec![C64::new(0.0, 0.0); planes.len()];
        for w in &on {
            state[w.plane] += w.u;
        }
        let mut readings = vec![None; n_rows];
        for (sname, v) in &x.readings {
            let f = format!("runs[{r}].readings.{sname}");
            let s = sensor_index(&f, sname)?;
            for (k, it) in items(&f, v, ns)?.iter().enumerate() {
                let fk = if ns > 1 {
                    format!("{f}[{k}]")
                } else {
                    f.clone()
                };
                let p = it.polar(&fk)?;
                let a = reading_si(&fk, &p, &sensors[s].unit)?;
                let rd = match p.angle_deg {
                    Some(ph) => {
                        phase_count += 1;
                        Reading::Vector(conv.reading(a, ph))
                    }
                    None => {
                        amp_count += 1;
                        Reading::Amplitude(a)
                    }
                };
                readings[s * ns + k] = Some(rd);
            }
        }
        runs.push(Run {
            name,
            state,
            weights: on.clone(),
            readings,
        });
    }
    if phase_count > 0 && amp_count > 0 {
        return Err(BalanceError::invalid(
            "runs",
            format!(
                "{phase_count} readings have a phase and {amp_count} have none; give every reading as AMPLITUDE@PHASE, or all as amplitudes (four-run method)"
            ),
        ));
    }

    // coefficients given directly
    let mut given: Vec<GivenCoefficients> = Vec::new();
    for (c, x) in jf.coefficients.iter().enumerate() {
        let f = format!("coefficients[{c}]");
        let j = plane_index(&planes, &format!("{f}.plane"), &x.plane)?;
        if given.iter().any(|g| g.plane == j) {
            return Err(BalanceError::invalid(
                format!("{f}.plane"),
                format!("coefficients of plane '{}' are given twice", x.plane),
            ));
        }
        let Some((vib, wt)) = x.units.split_once(" per ") else {
            return Err(BalanceError::invalid(
                format!("{f}.units"),
                format!(
                    "'{}' is not 'READING UNIT per WEIGHT UNIT' (e.g. \"um pp per g\", \"mil pp per oz\", \"mm/s rms per g*mm\")",
                    x.units
                ),
            ));
        };
        let vu = parse_vib_unit(&format!("{f}.units"), vib)?;
        let wa = parse_weight_amount(&format!("{f}.units"), 1.0, Some(wt.trim()))?;
        let per = wa.unbalance(&format!("{f}.units"), planes[j].radius_m)?;
        let mut values = vec![None; n_rows];
        for (sname, v) in &x.values {
            let fs = format!("{f}.values.{sname}");
            let s = sensor_index(&fs, sname)?;
            if vu.quantity != sensors[s].unit.quantity {
                return Err(BalanceError::invalid(
                    format!("{f}.units"),
                    format!(
                        "inconsistent units: the coefficients are in {} but sensor '{sname}' reads {}",
                        vu.label, sensors[s].unit.label
                    ),
                ));
            }
            for (k, it) in items(&fs, v, ns)?.iter().enumerate() {
                let fk = if ns > 1 {
                    format!("{fs}[{k}]")
                } else {
                    fs.clone()
                };
                let p = it.polar(&fk)?;
                if p.unit.is_some() {
                    return Err(BalanceError::invalid(
                        &fk,
                        "write coefficient values without units; their unit is coefficients[].units",
                    ));
                }
                let Some(ang) = p.angle_deg else {
                    return Err(BalanceError::invalid(
                        &fk,
                        "an influence coefficient needs an angle (AMPLITUDE@ANGLE)",
                    ));
                };
                values[s * ns + k] = Some(conv.coefficient(vu.to_si(p.magnitude) / per, ang));
            }
        }
        given.push(GivenCoefficients { plane: j, values });
    }

    // solve
    let sf = &jf.solve;
    let mut drop = Vec::new();
    for (k, n) in sf.drop_planes.iter().enumerate() {
        let j = plane_index(&planes, &format!("solve.drop_planes[{k}]"), n)?;
        if !drop.contains(&j) {
            drop.push(j);
        }
    }
    if drop.len() >= planes.len() {
        return Err(BalanceError::invalid(
            "solve.drop_planes",
            "every plane is dropped; at least one must remain",
        ));
    }
    let independence_threshold = sf.independence_threshold.unwrap_or(0.2);
    if !(0.0..1.0).contains(&independence_threshold) {
        return Err(BalanceError::invalid(
            "solve.independence_threshold",
            format!("{independence_threshold} must be in [0, 1)"),
        ));
    }
    let condition_limit = sf.condition_limit.unwrap_or(100.0);
    if condition_limit.is_nan() || condition_limit <= 1.0 {
        return Err(BalanceError::invalid(
            "solve.condition_limit",
            format!("{condition_limit} must be > 1"),
        ));
    }
    let speed_weights = match &sf.speed_weights {
        Some(w) => {
            if w.len() != ns {
                return Err(BalanceError::invalid(
                    "solve.speed_weights",
                    format!("{} weights for {ns} speeds", w.len()),
                ));
            }
            if let Some(x) = w.iter().find(|x| !(x.is_finite() && **x > 0.0)) {
                return Err(BalanceError::invalid(
                    "solve.speed_weights",
                    format!("weight {x} must be > 0"),
                ));
            }
            w.clone()
        }
        None => vec![1.0; ns],
    };
    let solve = SolveOptions {
        method: sf.method.unwrap_or_default(),
        drop,
        auto_drop: sf.auto_drop,
        independence_threshold,
        condition_limit,
        speed_weights,
        relative: sf.relative,
    };

    let model = jf.model.as_ref().map(|m| ModelRef {
        path: match base {
            Some(b) if !Path::new(&m.file).is_absolute() => b.join(&m.file),
            _ => PathBuf::from(&m.file),
        },
        use_for: m.use_for,
    });
    if model.is_some() {
        for (j, p) in planes.iter().enumerate() {
            if p.node.is_none() {
                return Err(BalanceError::invalid(
                    format!("planes[{j}].node"),
                    format!(
                        "plane '{}' needs the shaft node where it sits in the rotor model",
                        p.name
                    ),
                ));
            }
        }
        for (s, x) in sensors.iter().enumerate() {
            if x.node.is_none() || x.angle_rad.is_none() {
                return Err(BalanceError::invalid(
                    format!("sensors[{s}]"),
                    format!(
                        "sensor '{}' needs node and angle (direction from +x towards +y) for the rotor model",
                        x.name
                    ),
                ));
            }
        }
    }

    let modal = match &jf.modal {
        None => None,
        Some(mf) => {
            if model.is_none() {
                return Err(BalanceError::invalid(
                    "modal",
                    "modal balancing uses the mode shapes of a rotor model: add [model] file = \"rotor.toml\"",
                ));
            }
            if mf.modes == 0 {
                return Err(BalanceError::invalid("modal.modes", "must be >= 1"));
            }
            let need = match mf.method {
                ModalMethod::N => mf.modes,
                ModalMethod::NPlus2 => mf.modes + 2,
            };
            if planes.len() - solve.drop.len() < need {
                return Err(BalanceError::invalid(
                    "modal",
                    format!(
                        "the {} method for {} mode(s) needs {need} planes; the job has {}",
                        match mf.method {
                            ModalMethod::N => "N",
                            ModalMethod::NPlus2 => "N+2",
                        },
                        mf.modes,
                        planes.len() - solve.drop.len()
                    ),
                ));
            }
            let speed_index = match &mf.speeds {
                Some(l) => {
                    if l.len() != mf.modes {
                        return Err(BalanceError::invalid(
                            "modal.speeds",
                            format!(
                                "{} speeds for {} modes; give one per mode",
                                l.len(),
                                mf.modes
                            ),
                        ));
                    }
                    l.iter()
                        .enumerate()
                        .map(|(k, s)| {
                            let f = format!("modal.speeds[{k}]");
                            let w = speed(&f, s)?;
                            speeds
                                .iter()
                                .position(|x| (x - w).abs() <= 1e-6 * w)
                                .ok_or_else(|| {
                                    BalanceError::invalid(
                                        f,
                                        format!("{s} is not one of machine.speeds"),
                                    )
                                })
                        })
                        .collect::<Result<Vec<_>>>()?
                }
                None => {
                    if ns != mf.modes {
                        return Err(BalanceError::invalid(
                            "modal.speeds",
                            "give the balancing speed of each mode (modal.speeds), or exactly one machine speed per mode",
                        ));
                    }
                    (0..ns).collect()
                }
            };
            let shape_speed = match &mf.shape_speed {
                Some(s) => speed("modal.shape_speed", s)?,
                None => speeds[speed_index[0]],
            };
            Some(ModalSpec {
                modes: mf.modes,
                method: mf.method,
                speed_index,
                shape_speed,
            })
        }
    };

    let mut residual_checks = Vec::new();
    for (k, c) in jf.residual_checks.iter().enumerate() {
        let f = |x: &str| format!("residual_checks[{k}].{x}");
        let j = plane_index(&planes, &f("plane"), &c.plane)?;
        let trial = amount(&f("trial"), &c.trial)?.unbalance(&f("trial"), planes[j].radius_m)?;
        if trial <= 0.0 {
            return Err(BalanceError::invalid(f("trial"), "must be > 0"));
        }
        let n = c.readings.len();
        if n < 3 {
            return Err(BalanceError::invalid(
                f("readings"),
                format!("{n} readings; the check needs at least 3 positions (API: 6)"),
            ));
        }
        if let Some(x) = c.readings.iter().find(|x| !(x.is_finite() && **x >= 0.0)) {
            return Err(BalanceError::invalid(
                f("readings"),
                format!("reading {x} must be >= 0"),
            ));
        }
        let positions_deg = match &c.positions {
            Some(l) => {
                if l.len() != n {
                    return Err(BalanceError::invalid(
                        f("positions"),
                        format!("{} positions for {n} readings", l.len()),
                    ));
                }
                l.iter()
                    .enumerate()
                    .map(|(i, s)| {
                        parse_angle_deg(
                            &format!("residual_checks[{k}].positions[{i}]"),
                            &s.to_string(),
                        )
                    })
                    .collect::<Result<Vec<_>>>()?
            }
            None => (0..n).map(|i| 360.0 * i as f64 / n as f64).collect(),
        };
        let limit = c
            .limit
            .as_ref()
            .map(|s| amount(&f("limit"), s)?.unbalance(&f("limit"), planes[j].radius_m))
            .transpose()?;
        residual_checks.push(ResidualCheck {
            plane: j,
            trial,
            positions_deg,
            readings: c.readings.clone(),
            limit,
        });
    }

    if sensors.is_empty() && (!runs.is_empty() || !given.is_empty()) {
        return Err(BalanceError::invalid(
            "sensors",
            "readings need sensors ([[sensors]] with name and units)",
        ));
    }
    Ok(Job {
        title: jf
            .title
            .clone()
            .or_else(|| m.name.clone())
            .unwrap_or_else(|| "balance job".into()),
        file: None,
        conventions: conv,
        mass_unit,
        machine,
        planes,
        sensors,
        existing,
        runs,
        given,
        solve,
        model,
        modal,
        residual_checks,
        amplitude_only: amp_count > 0,
    })
}

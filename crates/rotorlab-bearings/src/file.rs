//! Bearing definition files (TOML, or JSON with the same keys): values with units as in the
//! rotor model files. Documented in docs/bearings.md.

use crate::reynolds::{Cavitation, FiniteBearing, Groove, Lobes, Turbulence};
use crate::sfd::{Film, SfdModel, SqueezeFilmDamper};
use crate::short::ShortBearing;
use crate::tilting::{Pad, Pivot, TiltingPadBearing};
use crate::{BearingError, LoadFrame, OperatingPoint};
use rotorlab_core::units::{Quantity, Value};
use serde::Deserialize;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Raw {
    name: Option<String>,
    #[serde(rename = "type")]
    kind: String,
    diameter: Option<Value>,
    radius: Option<Value>,
    length: Value,
    clearance: Value,
    viscosity: Option<Value>,
    /// `"ISO VG 32"` or a table ([`RawOilData`]); read by hand so that an unknown key is named
    oil: Option<toml::Value>,
    temperature: Option<Value>,
    model: Option<String>,
    film: Option<String>,
    eccentricity_ratio: Option<f64>,
    centring_stiffness: Option<Value>,
    grooves: Option<Vec<RawGroove>>,
    grid: Option<[usize; 2]>,
    cavitation: Option<String>,
    lobes: Option<RawLobes>,
    density: Option<Value>,
    pads: Option<usize>,
    arc: Option<Value>,
    offset: Option<f64>,
    preload: Option<f64>,
    load_on: Option<String>,
    first_pivot: Option<Value>,
    pad_inertia: Option<Value>,
    pivot_stiffness: Option<Value>,
    pivot: Option<RawPivot>,
    pad_mass: Option<Value>,
    pad: Option<Vec<RawPad>>,
    turbulence: Option<String>,
}

/// `oil = { viscosity_40C = "32 cSt", viscosity_100C = "5.4 cSt" }` (or `oil = "ISO VG 32"`).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawOilData {
    #[serde(rename = "viscosity_40C")]
    nu40: Value,
    #[serde(rename = "viscosity_100C")]
    nu100: Value,
}

/// An `oil` entry: a grade name or the data-sheet viscosities.
enum RawOil {
    Grade(String),
    Data(RawOilData),
}

impl RawOil {
    /// Read `oil` (a string or a table); errors name the unknown or missing key.
    fn read(v: &toml::Value, file: &str) -> Result<Self, BearingError> {
        match v {
            toml::Value::String(s) => Ok(RawOil::Grade(s.clone())),
            toml::Value::Table(t) => from_keyed_table(t, file, "oil").map(RawOil::Data),
            other => Err(BearingError::invalid(
                format!("{file}: oil"),
                format!(
                    "{other} is neither a grade (oil = \"ISO VG 32\") nor the data-sheet viscosities (oil = {{ viscosity_40C = \"32 cSt\", viscosity_100C = \"5.4 cSt\" }})"
                ),
            )),
        }
    }
}

/// `pivot = { type = "ball-in-socket", pivot_radius, socket_radius, youngs_modulus, poisson }`
/// or `pivot = { type = "rocker", length }`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawPivot {
    #[serde(rename = "type")]
    kind: String,
    pivot_radius: Option<Value>,
    socket_radius: Option<Value>,
    youngs_modulus: Option<Value>,
    poisson: Option<f64>,
    length: Option<Value>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawPad {
    pivot: Value,
    arc: Value,
    offset: Option<f64>,
    preload: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawLobes {
    count: usize,
    preload: f64,
    offset: Option<f64>,
    first: Option<Value>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawGroove {
    angle: Value,
    width: Value,
    pressure: Option<Value>,
}

/// A bearing or damper definition.
#[derive(Debug, Clone, PartialEq)]
pub enum BearingDef {
    /// short plain journal bearing
    Short {
        /// name
        name: String,
        /// the bearing
        bearing: ShortBearing,
    },
    /// long plain journal bearing (π film)
    Long {
        /// name
        name: String,
        /// the bearing
        bearing: crate::long::LongBearing,
    },
    /// finite-length plain journal bearing (Reynolds solver), optionally grooved
    Plain {
        /// name
        name: String,
        /// the bearing
        bearing: FiniteBearing,
    },
    /// tilting-pad journal bearing
    TiltingPad {
        /// name
        name: String,
        /// the bearing
        bearing: TiltingPadBearing,
    },
    /// liquid annular seal (bulk flow)
    Seal {
        /// name
        name: String,
        /// the seal
        seal: crate::seal::AnnularSeal,
    },
    /// gas labyrinth seal (Childs & Scharrer bulk flow)
    Labyrinth {
        /// name
        name: String,
        /// the seal
        seal: crate::labyrinth::LabyrinthSeal,
    },
    /// rolling-element bearing (ball or cylindrical roller)
    Rolling {
        /// name
        name: String,
        /// the bearing
        bearing: crate::rolling::RollingBearing,
    },
    /// active magnetic bearing
    Magnetic {
        /// name
        name: String,
        /// the bearing
        bearing: crate::magnetic::MagneticBearing,
    },
    /// squeeze-film damper
    Sfd {
        /// name
        name: String,
        /// the damper
        damper: SqueezeFilmDamper,
    },
}

impl BearingDef {
    /// Name of the bearing.
    pub fn name(&self) -> &str {
        match self {
            BearingDef::Short { name, .. }
            | BearingDef::Long { name, .. }
            | BearingDef::Plain { name, .. }
            | BearingDef::TiltingPad { name, .. }
            | BearingDef::Seal { name, .. }
            | BearingDef::Labyrinth { name, .. }
            | BearingDef::Rolling { name, .. }
            | BearingDef::Magnetic { name, .. }
            | BearingDef::Sfd { name, .. } => name,
        }
    }

    /// Kind label.
    pub fn kind(&self) -> &'static str {
        match self {
            BearingDef::Short { .. } => "short plain journal bearing (Ocvirk, half film)",
            BearingDef::Long { .. } => {
                "long plain journal bearing (Guembel half film, no side flow)"
            }
            BearingDef::Plain { bearing, .. } => match bearing.cavitation {
                Cavitation::Reynolds => {
                    "finite-length journal bearing (Reynolds equation, Swift-Stieber cavitation)"
                }
                Cavitation::FullFilm => {
                    "finite-length journal bearing (Reynolds equation, full film)"
                }
                Cavitation::Jfo => {
                    "finite-length journal bearing (Reynolds equation, mass-conserving JFO cavitation)"
                }
            },
            BearingDef::TiltingPad { .. } => {
                "tilting-pad journal bearing (Reynolds equation per pad, Swift-Stieber cavitation; synchronously reduced)"
            }
            BearingDef::Seal { seal, .. } => match seal.model {
                crate::seal::SealModel::Finite => {
                    "liquid annular seal (Hirs/Childs bulk flow, finite length, centred)"
                }
                crate::seal::SealModel::Short => {
                    "liquid annular seal (Childs' short-seal closed forms, centred)"
                }
            },
            BearingDef::Labyrinth { seal, .. } => match seal.teeth_on {
                crate::labyrinth::TeethOn::Rotor => {
                    "gas labyrinth seal, teeth on rotor (Childs-Scharrer bulk flow, centred; synchronous K, C)"
                }
                crate::labyrinth::TeethOn::Stator => {
                    "gas labyrinth seal, teeth on stator (Childs-Scharrer bulk flow, centred; synchronous K, C)"
                }
            },
            BearingDef::Rolling { bearing, .. } => match (bearing.kind, bearing.model) {
                (crate::rolling::ElementKind::Ball, crate::rolling::RollingModel::Hertz) => {
                    "ball bearing (Hertz contact, load distribution; damping an estimate)"
                }
                (crate::rolling::ElementKind::Roller, crate::rolling::RollingModel::Hertz) => {
                    "cylindrical roller bearing (Palmgren line contact, load distribution; damping an estimate)"
                }
                (crate::rolling::ElementKind::Ball, _) => {
                    "ball bearing (Gargiulo's empirical stiffness; damping an estimate)"
                }
                (crate::rolling::ElementKind::Roller, _) => {
                    "roller bearing (Gargiulo's empirical stiffness; damping an estimate)"
                }
            },
            BearingDef::Magnetic { .. } => {
                "active magnetic bearing (linearised actuator and controller; synchronous: whirl = speed)"
            }
            BearingDef::Sfd { .. } => "squeeze-film damper (centred circular orbit)",
        }
    }

    /// The mid-plane film pressure at equilibrium (`(θ deg from +x, p Pa)`), for the
    /// finite-length bearing; `None` for the other types.
    pub fn mid_plane_pressure(
        &self,
        load_n: f64,
        omega: f64,
        frame: &LoadFrame,
    ) -> Option<Result<Vec<(f64, f64)>, BearingError>> {
        match self {
            BearingDef::Plain { bearing, .. } => {
                Some(bearing.mid_plane_pressure(load_n, omega, frame))
            }
            BearingDef::TiltingPad { bearing, .. } => {
                Some(bearing.mid_plane_pressure(load_n, omega, frame))
            }
            _ => None,
        }
    }

    /// Whether the film model is laminar (the Taylor-vortex warning applies): journal
    /// bearings without the turbulence correction and dampers; not seals (turbulent bulk
    /// flow).
    pub fn laminar(&self) -> bool {
        match self {
            BearingDef::Plain { bearing, .. } => bearing.turbulence == Turbulence::Laminar,
            BearingDef::TiltingPad { bearing, .. } => bearing.turbulence == Turbulence::Laminar,
            BearingDef::Seal { .. }
            | BearingDef::Labyrinth { .. }
            | BearingDef::Rolling { .. }
            | BearingDef::Magnetic { .. } => false,
            BearingDef::Short { .. } | BearingDef::Long { .. } | BearingDef::Sfd { .. } => true,
        }
    }

    /// Whether the definition needs a load.
    pub fn needs_load(&self) -> bool {
        matches!(
            self,
            BearingDef::Short { .. }
                | BearingDef::Long { .. }
                | BearingDef::Plain { .. }
                | BearingDef::TiltingPad { .. }
                | BearingDef::Rolling { .. }
        )
    }

    /// The lubricant's (or the seal fluid's) dynamic viscosity, Pa·s — given, or computed
    /// from `oil` and `temperature`; `None` for rolling-element and magnetic bearings and
    /// gas labyrinths (whose gas viscosity depends on the temperature law).
    pub fn viscosity_pa_s(&self) -> Option<f64> {
        match self {
            BearingDef::Short { bearing, .. } => Some(bearing.viscosity_pa_s),
            BearingDef::Long { bearing, .. } => Some(bearing.viscosity_pa_s),
            BearingDef::Plain { bearing, .. } => Some(bearing.viscosity_pa_s),
            BearingDef::TiltingPad { bearing, .. } => Some(bearing.viscosity_pa_s),
            BearingDef::Seal { seal, .. } => Some(seal.viscosity_pa_s),
            BearingDef::Sfd { damper, .. } => Some(damper.viscosity_pa_s),
            BearingDef::Labyrinth { .. }
            | BearingDef::Rolling { .. }
            | BearingDef::Magnetic { .. } => None,
        }
    }

    /// Warnings about the definition as a whole (not about one speed): `short_seal_length`
    /// (Childs' short-seal forms for a seal with L/D above 0.25).
    pub fn definition_warnings(&self) -> Vec<rotorlab_core::Warning> {
        let mut out = Vec::new();
        if let BearingDef::Seal { seal, .. } = self {
            let ld = seal.length_m / (2.0 * seal.radius_m);
            if seal.model == crate::seal::SealModel::Short && ld > 0.25 {
                out.push(rotorlab_core::Warning::new(
                    "short_seal_length",
                    format!(
                        "L/D = {ld:.2}: Childs' short-seal forms are derived for short seals (L/D up to about 0.25); model = \"finite\" integrates the full length"
                    ),
                ));
            }
        }
        out
    }

    /// Add to `p.warnings` what is doubtful at this point: `laminar_doubtful` (a laminar
    /// film above the Taylor-vortex limit), `singular_stiffness`, `seal_frequency_dependent`
    /// (the constants miss more than 2 % of the impedance over whirl −2Ω…2Ω),
    /// `labyrinth_choked`, `labyrinth_sonic_tooth`. (Seals add `seal_laminar` themselves.)
    fn point_warnings(&self, p: &mut OperatingPoint) -> Result<(), BearingError> {
        use rotorlab_core::Warning;
        let rpm = p.speed_rpm;
        let at = if p.whirl_hz.is_some() {
            format!("at whirl {} Hz", crate::num(p.whirl_hz.unwrap_or(0.0)))
        } else {
            format!("at {} rpm", crate::num(rpm))
        };
        if let (true, Some(re), Some(limit)) = (self.laminar(), p.reynolds_number, p.reynolds_limit)
            && re > limit
        {
            p.warnings.push(Warning::new(
                "laminar_doubtful",
                format!(
                    "film Reynolds number {re:.0} exceeds the Taylor-vortex limit {limit:.0} {at}: the laminar theory used is doubtful (turbulence = \"ng-pan\" corrects plain and tilting-pad bearings)"
                ),
            ));
        }
        // a direction without stiffness (tilting pads loaded on a pad with zero preload: the
        // unloaded pads carry nothing and the loaded one resists only along its pivot line; a
        // lightly loaded rolling bearing with clearance) leaves the position there undetermined
        let k = p.k;
        let n2: f64 = k.iter().flatten().map(|v| v * v).sum();
        if n2 > 0.0 && (k[0][0] * k[1][1] - k[0][1] * k[1][0]).abs() <= 1e-6 * n2 {
            p.warnings.push(Warning::new(
                "singular_stiffness",
                format!(
                    "the stiffness matrix is singular {at}: one direction has (almost) no stiffness, so the shaft's position along it is not fixed by the bearing (tilting pads: zero preload with unloaded pads, add preload or load between pads; rolling bearings: a light load on an internal clearance loads one element); a rotor model gets no support stiffness there"
                ),
            ));
        }
        if let Some(res) = p.impedance_fit_residual.filter(|r| *r > SEAL_FIT_WARNING) {
            p.warnings.push(Warning::new(
                "seal_frequency_dependent",
                format!(
                    "the seal's impedance departs from K + iwC - w^2 M by up to {:.1} % of its size over backward and forward whirl -2..2x speed {at}: use the impedance at the whirl frequency (--whirl, or `whirl` in a rotor model) for stability",
                    100.0 * res
                ),
            ));
        }
        if let BearingDef::Labyrinth { seal, .. } = self {
            // a gas labyrinth: say when the last tooth is choked (Fliegner's formula, which is
            // not continuous with Neumann's) and when an upstream tooth would be sonic (not
            // modelled)
            let flow = seal.flow(p.speed_rad_s)?;
            if flow.choked {
                p.warnings.push(Warning::new(
                    "labyrinth_choked",
                    format!(
                        "the last tooth is choked {at} (exit/last-cavity pressure ratio below {:.4}): the leakage is Fliegner's and no longer depends on the exit pressure; near the onset it is about 1.5 % below Neumann's",
                        seal.critical_ratio()
                    ),
                ));
            }
            if !flow.subcritical_teeth.is_empty() {
                p.warnings.push(Warning::new(
                    "labyrinth_sonic_tooth",
                    format!(
                        "teeth {:?} have a pressure ratio below the critical {:.4} {at}: they would be sonic, which the model (choking checked at the last tooth only) does not represent; the leakage and coefficients are doubtful",
                        flow.subcritical_teeth,
                        seal.critical_ratio()
                    ),
                ));
            }
        }
        Ok(())
    }

    /// Operating points at `speeds` (rad/s; the whirl frequencies of a damper) under
    /// `load_n` (N) acting along `frame` (ignored by dampers), each with its warnings
    /// ([`OperatingPoint::warnings`]).
    pub fn operating_points(
        &self,
        speeds: &[f64],
        load_n: Option<f64>,
        frame: &LoadFrame,
    ) -> Result<Vec<OperatingPoint>, BearingError> {
        let mut pts = self.points(speeds, load_n, frame)?;
        for p in &mut pts {
            self.point_warnings(p)?;
        }
        Ok(pts)
    }

    fn points(
        &self,
        speeds: &[f64],
        load_n: Option<f64>,
        frame: &LoadFrame,
    ) -> Result<Vec<OperatingPoint>, BearingError> {
        // the load a type needs, with what to tell the user when it is missing
        let load = |what: &str| {
            load_n.ok_or_else(|| {
                BearingError::invalid("load", format!("{what} needs a load (e.g. 5kN)"))
            })
        };
        match self {
            BearingDef::Short { bearing, .. } => {
                let w = load("a journal bearing")?;
                each(speeds, false, |s| bearing.operating_point(w, s, frame))
            }
            BearingDef::Long { bearing, .. } => {
                let w = load("a journal bearing")?;
                each(speeds, false, |s| bearing.operating_point(w, s, frame))
            }
            BearingDef::Plain { bearing, .. } => {
                let w = load("a journal bearing")?;
                each(speeds, true, |s| bearing.operating_point(w, s, frame))
            }
            BearingDef::TiltingPad { bearing, .. } => {
                let w = load("a journal bearing")?;
                each(speeds, true, |s| bearing.operating_point(w, s, frame))
            }
            BearingDef::Rolling { bearing, .. } => {
                let w = load("a rolling-element bearing")?;
                each(speeds, false, |s| bearing.operating_point(w, s, frame))
            }
            BearingDef::Magnetic { bearing, .. } => {
                each(speeds, false, |s| bearing.operating_point(s))
            }
            BearingDef::Seal { seal, .. } => each(speeds, true, |s| seal.operating_point(s)),
            BearingDef::Labyrinth { seal, .. } => each(speeds, true, |s| seal.operating_point(s)),
            BearingDef::Sfd { damper, .. } => each(speeds, false, |s| damper.operating_point(s)),
        }
    }
}

/// The impedance fit residual above which a seal's constants are reported as frequency
/// dependent (warning `seal_frequency_dependent`).
pub const SEAL_FIT_WARNING: f64 = 0.02;

/// The operating points at `speeds` (rad/s), in parallel for the numerical calculators
/// (each speed is independent).
fn each<F>(speeds: &[f64], parallel: bool, f: F) -> Result<Vec<OperatingPoint>, BearingError>
where
    F: Fn(f64) -> Result<OperatingPoint, BearingError> + Sync,
{
    use rayon::prelude::*;
    // a calculator's result that is not finite (inputs at the edge of floating point) is an
    // error, never a table of NaN
    let checked = |s: f64| {
        let p = f(s)?;
        let finite = |m: &[[f64; 2]; 2]| m.iter().flatten().all(|v| v.is_finite());
        if finite(&p.k) && finite(&p.c) && finite(&p.m) {
            Ok(p)
        } else {
            Err(BearingError::invalid(
                "coefficients",
                format!(
                    "the coefficients at {} rpm are not finite numbers (K {:?}, C {:?}): the inputs are outside the range the calculator handles",
                    crate::num(crate::clean_rpm(s * 30.0 / std::f64::consts::PI)),
                    p.k,
                    p.c
                ),
            ))
        }
    };
    if parallel {
        speeds.par_iter().map(|s| checked(*s)).collect()
    } else {
        speeds.iter().map(|s| checked(*s)).collect()
    }
}

/// Deserialize a definition table into a type's raw key struct; `file` names errors.
pub(crate) fn from_table<T: serde::de::DeserializeOwned>(
    table: &toml::Table,
    file: &str,
) -> Result<T, BearingError> {
    toml::Value::Table(table.clone())
        .try_into()
        .map_err(|e: toml::de::Error| BearingError::File {
            file: file.into(),
            message: e.to_string(),
        })
}

/// [`from_table`] of the sub-table under `key` (`oil = { … }`, `gas = { … }`), its errors
/// prefixed with the key (`gas: unknown field \`gama\``).
pub(crate) fn from_keyed_table<T: serde::de::DeserializeOwned>(
    table: &toml::Table,
    file: &str,
    key: &str,
) -> Result<T, BearingError> {
    from_table(table, file).map_err(|e| match e {
        BearingError::File { file, message } => BearingError::File {
            file,
            message: format!("{key}: {message}"),
        },
        e => e,
    })
}

/// Parse a definition (TOML, or JSON when the text starts with `{`); `file` names errors.
pub fn parse(text: &str, file: &str) -> Result<BearingDef, BearingError> {
    let json = text.trim_start().starts_with('{');
    let table: toml::Table = if json {
        serde_json::from_str(text).map_err(|e| BearingError::File {
            file: file.into(),
            message: e.to_string(),
        })?
    } else {
        toml::from_str(text).map_err(|e| BearingError::File {
            file: file.into(),
            message: e.to_string(),
        })?
    };
    // types with their own keys
    match table.get("type").and_then(|v| v.as_str()) {
        Some("ball" | "roller") => {
            let d = crate::rolling::parse(&table, file)?;
            return Ok(BearingDef::Rolling {
                name: d.name,
                bearing: d.bearing,
            });
        }
        Some("magnetic") => {
            let d = crate::magnetic::parse(&table, file)?;
            return Ok(BearingDef::Magnetic {
                name: d.name,
                bearing: d.bearing,
            });
        }
        _ => {}
    }
    if table.get("type").and_then(|v| v.as_str()) == Some("labyrinth") {
        let seal = crate::labyrinth::parse(&table, file)?;
        let name = match table.get("name") {
            Some(toml::Value::String(s)) => s.clone(),
            _ => std::path::Path::new(file)
                .file_stem()
                .map(|s| s.to_string_lossy().to_string())
                .unwrap_or_else(|| "labyrinth".into()),
        };
        return Ok(BearingDef::Labyrinth { name, seal });
    }
    if table.get("type").and_then(|v| v.as_str()) == Some("seal") {
        let seal = crate::seal::parse(&table, file)?;
        let name = match table.get("name") {
            Some(toml::Value::String(s)) => s.clone(),
            _ => std::path::Path::new(file)
                .file_stem()
                .map(|s| s.to_string_lossy().to_string())
                .unwrap_or_else(|| "seal".into()),
        };
        return Ok(BearingDef::Seal { name, seal });
    }
    let raw: Raw = if json {
        serde_json::from_str(text).map_err(|e| BearingError::File {
            file: file.into(),
            message: e.to_string(),
        })?
    } else {
        toml::from_str(text).map_err(|e| BearingError::File {
            file: file.into(),
            message: format!(
                "{e}{}",
                rotorlab_core::input_kind::hint(
                    text,
                    rotorlab_core::input_kind::InputKind::Bearing
                )
            ),
        })?
    };
    let si = |v: &Value, q: Quantity, f: &str| {
        v.si(q, f)
            .map_err(|e| BearingError::invalid(format!("{file}: {f}"), e.message()))
    };
    let radius = match (&raw.diameter, &raw.radius) {
        (Some(d), None) => si(d, Quantity::Length, "diameter")? / 2.0,
        (None, Some(r)) => si(r, Quantity::Length, "radius")?,
        _ => {
            return Err(BearingError::invalid(
                format!("{file}: diameter"),
                "give either 'diameter' or 'radius' of the journal",
            ));
        }
    };
    let length = si(&raw.length, Quantity::Length, "length")?;
    let clearance = si(&raw.clearance, Quantity::Length, "clearance")?;
    let density = match &raw.density {
        Some(v) => si(v, Quantity::Density, "density")?,
        None => crate::DEFAULT_OIL_DENSITY,
    };
    if !(density.is_finite() && density > 0.0) {
        return Err(BearingError::invalid(
            format!("{file}: density"),
            format!("{density} kg/m^3 must be > 0"),
        ));
    }
    let viscosity = match (&raw.viscosity, &raw.oil, &raw.temperature) {
        (Some(v), None, None) => si(v, Quantity::Viscosity, "viscosity")?,
        (None, Some(o), Some(t)) => {
            let oil = match RawOil::read(o, file)? {
                RawOil::Grade(g) => {
                    let digits: String = g
                        .to_ascii_uppercase()
                        .replace("ISO", "")
                        .replace("VG", "")
                        .trim()
                        .to_string();
                    let grade: u32 = digits.parse().map_err(|_| {
                        BearingError::invalid(
                            format!("{file}: oil"),
                            format!("'{g}' is not an ISO viscosity grade such as \"ISO VG 32\""),
                        )
                    })?;
                    crate::oil::Oil::iso_vg(grade, density)
                }
                RawOil::Data(RawOilData { nu40, nu100 }) => crate::oil::Oil::new(
                    "data-sheet oil",
                    si(&nu40, Quantity::KinematicViscosity, "oil.viscosity_40C")?,
                    si(&nu100, Quantity::KinematicViscosity, "oil.viscosity_100C")?,
                    density,
                ),
            }
            .map_err(|e| match e {
                BearingError::Invalid { field, message } => {
                    BearingError::invalid(format!("{file}: {field}"), message)
                }
                e => e,
            })?;
            let t = si(t, Quantity::Temperature, "temperature")?;
            oil.viscosity(t).map_err(|e| match e {
                BearingError::Invalid { field, message } => {
                    BearingError::invalid(format!("{file}: {field}"), message)
                }
                e => e,
            })?
        }
        (Some(_), Some(_), _) => {
            return Err(BearingError::invalid(
                format!("{file}: viscosity"),
                "give either 'viscosity' or 'oil' with 'temperature', not both",
            ));
        }
        (None, Some(_), None) => {
            return Err(BearingError::invalid(
                format!("{file}: temperature"),
                "an 'oil' needs the film temperature, e.g. temperature = \"50 degC\"",
            ));
        }
        (_, None, Some(_)) => {
            return Err(BearingError::invalid(
                format!("{file}: temperature"),
                "'temperature' sets the viscosity of an 'oil'; give oil = \"ISO VG 32\" (or the oil's data) with it",
            ));
        }
        (None, None, None) => {
            return Err(BearingError::invalid(
                format!("{file}: viscosity"),
                "give the lubricant's 'viscosity' (e.g. \"0.02 Pa*s\") or an 'oil' (e.g. \"ISO VG 32\") with its 'temperature'",
            ));
        }
    };
    let name = raw.name.clone().unwrap_or_else(|| {
        std::path::Path::new(file)
            .file_stem()
            .map(|s| s.to_string_lossy().to_string())
            .unwrap_or_else(|| "bearing".into())
    });
    let wrap = |e: BearingError| match e {
        BearingError::Invalid { field, message } => {
            BearingError::invalid(format!("{file}: {field}"), message)
        }
        e => e,
    };
    // which keys each type takes (the common ones — name, diameter/radius, length,
    // clearance, viscosity or oil and temperature, density — apply to all)
    const PLAIN: &[&str] = &["plain"];
    const PADS: &[&str] = &["tilting-pad"];
    const FILMS: &[&str] = &["plain", "tilting-pad"];
    const SFD: &[&str] = &["sfd"];
    for (key, present, types) in [
        ("model", raw.model.is_some(), SFD),
        ("film", raw.film.is_some(), SFD),
        ("eccentricity_ratio", raw.eccentricity_ratio.is_some(), SFD),
        ("centring_stiffness", raw.centring_stiffness.is_some(), SFD),
        ("grooves", raw.grooves.is_some(), PLAIN),
        ("lobes", raw.lobes.is_some(), PLAIN),
        ("cavitation", raw.cavitation.is_some(), PLAIN),
        ("grid", raw.grid.is_some(), FILMS),
        ("turbulence", raw.turbulence.is_some(), FILMS),
        ("pads", raw.pads.is_some(), PADS),
        ("arc", raw.arc.is_some(), PADS),
        ("offset", raw.offset.is_some(), PADS),
        ("preload", raw.preload.is_some(), PADS),
        ("load_on", raw.load_on.is_some(), PADS),
        ("first_pivot", raw.first_pivot.is_some(), PADS),
        ("pad_inertia", raw.pad_inertia.is_some(), PADS),
        ("pivot_stiffness", raw.pivot_stiffness.is_some(), PADS),
        ("pivot", raw.pivot.is_some(), PADS),
        ("pad_mass", raw.pad_mass.is_some(), PADS),
        ("pad", raw.pad.is_some(), PADS),
    ] {
        let known = ["short", "long", "plain", "tilting-pad", "sfd"].contains(&raw.kind.as_str());
        if present && known && !types.contains(&raw.kind.as_str()) {
            return Err(BearingError::invalid(
                format!("{file}: {key}"),
                format!(
                    "'{key}' does not apply to type = \"{}\" (it is a key of {})",
                    raw.kind,
                    types.join(", ")
                ),
            ));
        }
    }
    let turbulence = match raw.turbulence.as_deref() {
        None | Some("laminar") => Turbulence::Laminar,
        Some("ng-pan") => Turbulence::NgPan,
        Some(t) => {
            return Err(BearingError::invalid(
                format!("{file}: turbulence"),
                format!("unknown '{t}'; expected \"laminar\" or \"ng-pan\""),
            ));
        }
    };
    match raw.kind.as_str() {
        kind @ ("short" | "long") => {
            if kind == "short" {
                let bearing = ShortBearing {
                    density_kg_m3: density,
                    radius_m: radius,
                    length_m: length,
                    clearance_m: clearance,
                    viscosity_pa_s: viscosity,
                };
                bearing.validate().map_err(wrap)?;
                Ok(BearingDef::Short { name, bearing })
            } else {
                let bearing = crate::long::LongBearing {
                    density_kg_m3: density,
                    radius_m: radius,
                    length_m: length,
                    clearance_m: clearance,
                    viscosity_pa_s: viscosity,
                };
                bearing.validate().map_err(wrap)?;
                Ok(BearingDef::Long { name, bearing })
            }
        }
        "plain" => {
            let mut grooves = Vec::new();
            for (i, g) in raw.grooves.iter().flatten().enumerate() {
                let pressure = match &g.pressure {
                    Some(v) => si(v, Quantity::Pressure, &format!("grooves[{i}].pressure"))?,
                    None => 0.0,
                };
                if !(pressure.is_finite() && pressure >= 0.0) {
                    return Err(BearingError::invalid(
                        format!("{file}: grooves[{i}].pressure"),
                        format!("{pressure} Pa must be a gauge pressure >= 0"),
                    ));
                }
                grooves.push(Groove {
                    angle: si(&g.angle, Quantity::Angle, &format!("grooves[{i}].angle"))?,
                    width: si(&g.width, Quantity::Angle, &format!("grooves[{i}].width"))?,
                    pressure_pa: pressure,
                });
            }
            let [n_theta, n_z] = raw.grid.unwrap_or([72, 12]);
            let cavitation = match raw.cavitation.as_deref() {
                None | Some("reynolds") => Cavitation::Reynolds,
                Some("full-film") => Cavitation::FullFilm,
                Some("jfo") => Cavitation::Jfo,
                Some(c) => {
                    return Err(BearingError::invalid(
                        format!("{file}: cavitation"),
                        format!(
                            "unknown cavitation '{c}'; expected \"reynolds\", \"jfo\" or \"full-film\""
                        ),
                    ));
                }
            };
            let lobes = match &raw.lobes {
                None => None,
                Some(l) => Some(Lobes {
                    count: l.count,
                    preload: l.preload,
                    offset: l.offset.unwrap_or(0.5),
                    // default: the first lobe centred on the load line
                    first: match &l.first {
                        Some(v) => si(v, Quantity::Angle, "lobes.first")?,
                        None => -std::f64::consts::PI / l.count.max(1) as f64,
                    },
                }),
            };
            let bearing = FiniteBearing {
                density_kg_m3: density,
                lobes,
                radius_m: radius,
                length_m: length,
                clearance_m: clearance,
                viscosity_pa_s: viscosity,
                grooves,
                n_theta,
                n_z,
                cavitation,
                turbulence,
            };
            bearing.validate().map_err(wrap)?;
            Ok(BearingDef::Plain { name, bearing })
        }
        "sfd" => {
            let model = match raw.model.as_deref() {
                None | Some("short") => SfdModel::Short,
                Some("long") => SfdModel::Long,
                Some(m) => {
                    return Err(BearingError::invalid(
                        format!("{file}: model"),
                        format!("unknown damper model '{m}'; expected \"short\" or \"long\""),
                    ));
                }
            };
            let film = match raw.film.as_deref() {
                None | Some("pi") => Film::Pi,
                Some("2pi") => Film::TwoPi,
                Some(f) => {
                    return Err(BearingError::invalid(
                        format!("{file}: film"),
                        format!(
                            "unknown film '{f}'; expected \"pi\" (cavitated) or \"2pi\" (full)"
                        ),
                    ));
                }
            };
            let eccentricity_ratio = raw.eccentricity_ratio.ok_or_else(|| {
                BearingError::invalid(
                    format!("{file}: eccentricity_ratio"),
                    "a damper needs the orbit radius over the clearance, e.g. eccentricity_ratio = 0.3",
                )
            })?;
            let centring = match &raw.centring_stiffness {
                Some(v) => si(v, Quantity::Stiffness, "centring_stiffness")?,
                None => 0.0,
            };
            let damper = SqueezeFilmDamper {
                radius_m: radius,
                length_m: length,
                clearance_m: clearance,
                viscosity_pa_s: viscosity,
                eccentricity_ratio,
                model,
                film,
                centring_stiffness_n_m: centring,
            };
            damper.validate().map_err(wrap)?;
            Ok(BearingDef::Sfd { name, damper })
        }
        "tilting-pad" => {
            let pads = match (&raw.pad, raw.pads) {
                (Some(list), None) => {
                    for (present, key) in [
                        (raw.arc.is_some(), "arc"),
                        (raw.offset.is_some(), "offset"),
                        (raw.preload.is_some(), "preload"),
                        (raw.load_on.is_some(), "load_on"),
                        (raw.first_pivot.is_some(), "first_pivot"),
                    ] {
                        if present {
                            return Err(BearingError::invalid(
                                format!("{file}: {key}"),
                                format!(
                                    "'{key}' goes inside each [[pad]] when the pads are listed one by one"
                                ),
                            ));
                        }
                    }
                    let mut pads = Vec::new();
                    for (i, p) in list.iter().enumerate() {
                        pads.push(Pad {
                            pivot_angle: si(&p.pivot, Quantity::Angle, &format!("pad[{i}].pivot"))?,
                            arc: si(&p.arc, Quantity::Angle, &format!("pad[{i}].arc"))?,
                            offset: p.offset.unwrap_or(0.5),
                            preload: p.preload.unwrap_or(0.0),
                        });
                    }
                    pads
                }
                (None, Some(n)) => {
                    if n == 0 {
                        return Err(BearingError::invalid(
                            format!("{file}: pads"),
                            "a tilting-pad bearing needs at least one pad",
                        ));
                    }
                    // before the pads are made
                    if n > crate::tilting::MAX_PADS {
                        return Err(BearingError::invalid(
                            format!("{file}: pads"),
                            format!(
                                "{n} pads: at most {} (each pad needs cells of its own on the grid)",
                                crate::tilting::MAX_PADS
                            ),
                        ));
                    }
                    let arc = match &raw.arc {
                        Some(v) => si(v, Quantity::Angle, "arc")?,
                        None => {
                            return Err(BearingError::invalid(
                                format!("{file}: arc"),
                                "give the pad arc, e.g. arc = \"72 deg\"",
                            ));
                        }
                    };
                    let step = 2.0 * std::f64::consts::PI / n as f64;
                    let first = match (&raw.first_pivot, raw.load_on.as_deref()) {
                        (Some(_), Some(_)) => {
                            return Err(BearingError::invalid(
                                format!("{file}: first_pivot"),
                                "give either 'first_pivot' or 'load_on', not both",
                            ));
                        }
                        (Some(v), None) => si(v, Quantity::Angle, "first_pivot")?,
                        (None, None) | (None, Some("between-pads" | "between_pads" | "lbp")) => {
                            0.5 * step
                        }
                        (None, Some("pad" | "on-pad" | "on_pad" | "lop")) => 0.0,
                        (None, Some(o)) => {
                            return Err(BearingError::invalid(
                                format!("{file}: load_on"),
                                format!(
                                    "unknown '{o}'; expected \"pad\" (also \"on-pad\", \"lop\") or \"between-pads\" (\"lbp\")"
                                ),
                            ));
                        }
                    };
                    (0..n)
                        .map(|k| Pad {
                            pivot_angle: first + step * k as f64,
                            arc,
                            offset: raw.offset.unwrap_or(0.5),
                            preload: raw.preload.unwrap_or(0.0),
                        })
                        .collect()
                }
                _ => {
                    return Err(BearingError::invalid(
                        format!("{file}: pads"),
                        "give either 'pads = N' (equal, evenly spaced pads) or a [[pad]] list",
                    ));
                }
            };
            let [n_theta, n_z] = raw.grid.unwrap_or([180, 10]);
            let pivot = match (&raw.pivot_stiffness, &raw.pivot) {
                (Some(v), None) => Pivot::Stiffness(si(v, Quantity::Stiffness, "pivot_stiffness")?),
                (None, None) => Pivot::Rigid,
                (Some(_), Some(_)) => {
                    return Err(BearingError::invalid(
                        format!("{file}: pivot"),
                        "give either 'pivot_stiffness' (linear) or a 'pivot' contact, not both",
                    ));
                }
                (None, Some(p)) => {
                    let need = |v: &Option<Value>, key: &str, q: Quantity| match v {
                        Some(v) => si(v, q, &format!("pivot.{key}")),
                        None => Err(BearingError::invalid(
                            format!("{file}: pivot.{key}"),
                            format!("a '{}' pivot needs '{key}'", p.kind),
                        )),
                    };
                    match p.kind.as_str() {
                        "ball-in-socket" => Pivot::BallInSocket {
                            pivot_radius_m: need(
                                &p.pivot_radius,
                                "pivot_radius",
                                Quantity::Length,
                            )?,
                            socket_radius_m: need(
                                &p.socket_radius,
                                "socket_radius",
                                Quantity::Length,
                            )?,
                            youngs_modulus_pa: match &p.youngs_modulus {
                                Some(v) => si(v, Quantity::Pressure, "pivot.youngs_modulus")?,
                                None => 2.08e11,
                            },
                            poisson: p.poisson.unwrap_or(0.3),
                        },
                        "rocker" => Pivot::RockerBack {
                            length_m: need(&p.length, "length", Quantity::Length)?,
                        },
                        other => {
                            return Err(BearingError::invalid(
                                format!("{file}: pivot.type"),
                                format!(
                                    "unknown pivot '{other}'; expected \"ball-in-socket\" or \"rocker\""
                                ),
                            ));
                        }
                    }
                }
            };
            let pad_mass_kg = match &raw.pad_mass {
                Some(v) => si(v, Quantity::Mass, "pad_mass")?,
                None => 0.0,
            };
            if raw.pad_mass.is_some() && pivot == Pivot::Rigid {
                return Err(BearingError::invalid(
                    format!("{file}: pad_mass"),
                    "'pad_mass' is the pads' radial inertia on flexible pivots; give 'pivot_stiffness' with it (or use 'pad_inertia' for the tilt)",
                ));
            }
            let bearing = TiltingPadBearing {
                radius_m: radius,
                length_m: length,
                clearance_m: clearance,
                viscosity_pa_s: viscosity,
                density_kg_m3: density,
                pads,
                pad_inertia_kg_m2: match &raw.pad_inertia {
                    Some(v) => si(v, Quantity::Inertia, "pad_inertia")?,
                    None => 0.0,
                },
                pivot,
                pad_mass_kg,
                n_theta,
                n_z,
                turbulence,
            };
            bearing.validate().map_err(wrap)?;
            Ok(BearingDef::TiltingPad { name, bearing })
        }
        other => Err(BearingError::invalid(
            format!("{file}: type"),
            format!(
                "unknown bearing type '{other}'; this version has \"plain\" (finite-length journal bearing, Reynolds solver, optional grooves and lobes), \"short\" and \"long\" (plain journal, short- and long-bearing theory), \"tilting-pad\", \"sfd\" (squeeze-film damper), \"seal\" (liquid annular seal), \"labyrinth\" (gas labyrinth seal), \"ball\", \"roller\" (rolling-element bearings) and \"magnetic\" (active magnetic bearing)"
            ),
        )),
    }
}

/// Read a definition file.
pub fn load(path: &std::path::Path) -> Result<BearingDef, BearingError> {
    let text = std::fs::read_to_string(path).map_err(|e| BearingError::File {
        file: path.display().to_string(),
        message: e.to_string(),
    })?;
    parse(&text, &path.display().to_string())
}

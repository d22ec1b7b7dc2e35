//! The drive-train file (TOML, or JSON with the same schema): the serde schema and its
//! translation into a [`Train`] in SI units. Every value with a unit goes through
//! `rotorlab_core::units`; errors name the table, the element and the field. The format is
//! documented in docs/torsion.md.

use crate::error::{Result, TorsionError};
use crate::model::*;
use rotorlab_core::Warning;
use rotorlab_core::units::{Quantity, Value, parse_list, rad_s_to_rpm};
use serde::Deserialize;

/// The most shaft elements a train may have (the sum of `elements` x sections over the
/// distributed-mass shafts; a massless shaft is one). Real trains need a few to a few hundred;
/// the limit stops a typo before the train is assembled. Documented in docs/torsion.md.
pub const MAX_ELEMENTS: usize = 100_000;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawFile {
    train: Option<RawHeader>,
    defaults: Option<RawDefaults>,
    #[serde(default)]
    inertia: Vec<RawInertia>,
    #[serde(default)]
    shaft: Vec<RawShaft>,
    #[serde(default)]
    coupling: Vec<RawCoupling>,
    #[serde(default)]
    gear: Vec<RawGear>,
    damping: Option<RawDamping>,
    modes: Option<RawModes>,
    interference: Option<RawInterference>,
    forced: Option<RawForced>,
    transient: Option<RawTransient>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawHeader {
    name: Option<String>,
    #[allow(dead_code)]
    description: Option<String>,
    reference: Option<String>,
    closed_loops: Option<bool>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawDefaults {
    shear_modulus: Option<Value>,
    density: Option<Value>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawDisk {
    od: Value,
    id: Option<Value>,
    length: Value,
    density: Option<Value>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawInertia {
    name: String,
    inertia: Option<Value>,
    disk: Option<RawDisk>,
    cylinder: Option<RawDisk>,
    mass: Option<Value>,
    radius_of_gyration: Option<Value>,
    damping: Option<Value>,
    fixed: Option<bool>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSection {
    length: Value,
    od: Value,
    id: Option<Value>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawShaft {
    name: String,
    from: String,
    to: String,
    stiffness: Option<Value>,
    inertia: Option<Value>,
    length: Option<Value>,
    od: Option<Value>,
    id: Option<Value>,
    sections: Option<Vec<RawSection>>,
    shear_modulus: Option<Value>,
    density: Option<Value>,
    mass: Option<String>,
    elements: Option<usize>,
    damping: Option<Value>,
    stress_concentration: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawCoupling {
    name: String,
    from: String,
    to: String,
    stiffness: Value,
    damping: Option<Value>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawGear {
    name: String,
    from: String,
    to: String,
    speed_ratio: Option<f64>,
    teeth: Option<Vec<i64>>,
    base_radii: Option<Vec<Value>>,
    mesh_stiffness: Option<Value>,
    mesh_damping: Option<Value>,
    torsional_mesh_stiffness: Option<Value>,
    torsional_mesh_damping: Option<Value>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawDamping {
    modal: Option<Vec<f64>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawModes {
    count: usize,
}

#[derive(Debug, Deserialize)]
#[serde(untagged)]
enum RawList {
    Text(String),
    Items(Vec<Value>),
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawInterference {
    operating_speeds: Vec<Value>,
    speed_of: Option<String>,
    diagram_max_speed: Option<Value>,
    required_margin_percent: Option<f64>,
    shaft_orders: Option<Vec<f64>>,
    max_frequency: Option<Value>,
    #[serde(default)]
    excitation: Vec<RawExcitation>,
}

#[derive(Debug, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
enum RawExcitation {
    Order {
        shaft: String,
        orders: Vec<f64>,
    },
    Mesh {
        gear: String,
        orders: Option<Vec<f64>>,
    },
    BladePass {
        shaft: String,
        blades: u32,
        orders: Option<Vec<f64>>,
    },
    Line {
        frequency: Value,
        orders: Option<Vec<f64>>,
    },
    Vfd {
        shaft: String,
        poles: u32,
        harmonics: Vec<f64>,
        line_frequency: Option<Value>,
        interharmonics: Option<Vec<Vec<f64>>>,
    },
    Slip {
        shaft: String,
        poles: u32,
        line_frequency: Value,
        orders: Option<Vec<f64>>,
    },
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawForced {
    frequencies: RawList,
    #[serde(default)]
    torque: Vec<RawTorque>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawTorque {
    inertia: String,
    amplitude: Value,
    phase: Option<Value>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawTransient {
    duration: Value,
    time_step: Option<Value>,
    output_step: Option<Value>,
    method: Option<String>,
    hht_alpha: Option<f64>,
    initial: Option<String>,
    #[serde(default)]
    load: Vec<RawLoad>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawCurveTable {
    speed_fraction: Vec<f64>,
    torque: Vec<Value>,
}

#[derive(Debug, Deserialize)]
#[serde(untagged)]
enum RawCurve {
    Table(RawCurveTable),
    Value(Value),
}

#[derive(Debug, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
enum RawLoad {
    Constant {
        inertia: String,
        torque: Value,
    },
    Step {
        inertia: String,
        torque: Value,
        time: Option<Value>,
        rise_time: Option<Value>,
    },
    Table {
        inertia: String,
        time: Vec<Value>,
        torque: Vec<Value>,
    },
    Harmonic {
        inertia: String,
        amplitude: Value,
        frequency: Value,
        phase: Option<Value>,
        start: Option<Value>,
    },
    ShortCircuit {
        inertia: String,
        time: Option<Value>,
        line_frequency: Value,
        phases: Option<u32>,
        rated_torque: Option<Value>,
        subtransient_reactance: Option<f64>,
        time_constant: Option<Value>,
        unidirectional: Option<Value>,
        unidirectional_time_constant: Option<Value>,
        fundamental: Option<Value>,
        fundamental_time_constant: Option<Value>,
        fundamental_phase: Option<Value>,
        second_harmonic: Option<Value>,
        second_harmonic_time_constant: Option<Value>,
        second_harmonic_phase: Option<Value>,
    },
    MotorStart {
        inertia: String,
        start: Option<Value>,
        line_frequency: Value,
        poles: Option<u32>,
        synchronous_speed: Option<Value>,
        average_torque: RawCurve,
        pulsating_torque: Option<RawCurve>,
        pulsation_order: Option<f64>,
        load_inertia: Option<String>,
        load_torque: Option<Value>,
        load_exponent: Option<f64>,
    },
}

// ---------------------------------------------------------------------------------------------
// value helpers

fn si(v: &Value, q: Quantity, field: &str) -> Result<f64> {
    v.si(q, field)
        .map_err(|e| TorsionError::invalid(field, strip_field(&e.to_string(), field)))
}

/// `CoreError::Invalid` prints as "field: message"; keep the message only.
fn strip_field(msg: &str, field: &str) -> String {
    msg.strip_prefix(&format!("{field}: "))
        .unwrap_or(msg)
        .to_string()
}

fn positive(v: &Value, q: Quantity, field: &str) -> Result<f64> {
    let x = si(v, q, field)?;
    if x > 0.0 {
        Ok(x)
    } else {
        Err(TorsionError::invalid(
            field,
            format!("{} must be > 0 (got {})", q.name(), show(v)),
        ))
    }
}

fn nonneg(v: &Value, q: Quantity, field: &str) -> Result<f64> {
    let x = si(v, q, field)?;
    if x >= 0.0 {
        Ok(x)
    } else {
        Err(TorsionError::invalid(
            field,
            format!("{} must be >= 0 (got {})", q.name(), show(v)),
        ))
    }
}

fn opt_nonneg(v: &Option<Value>, q: Quantity, field: &str) -> Result<f64> {
    v.as_ref().map_or(Ok(0.0), |v| nonneg(v, q, field))
}

fn show(v: &Value) -> String {
    match v {
        Value::Number(x) => format!("{x}"),
        Value::Text(s) => format!("'{s}'"),
    }
}

/// A number with at most 9 significant digits, for messages (0.30000000000000004 → "0.3").
fn g9(x: f64) -> String {
    let s = format!("{x:.8e}");
    s.parse::<f64>().map_or(s, |v| v.to_string())
}

fn orders(v: &Option<Vec<f64>>, field: &str, default: &[f64]) -> Result<Vec<f64>> {
    let o = v.clone().unwrap_or_else(|| default.to_vec());
    if o.is_empty() {
        return Err(TorsionError::invalid(field, "the list is empty"));
    }
    for x in &o {
        if !(x.is_finite() && *x > 0.0) {
            return Err(TorsionError::invalid(
                field,
                format!("order {x} must be a finite number > 0"),
            ));
        }
    }
    Ok(o)
}

/// Inner and outer diameters of a section: od > 0, 0 ≤ id < od.
fn diameters(od: &Value, id: &Option<Value>, field: &str) -> Result<(f64, f64)> {
    let od_m = positive(od, Quantity::Length, &format!("{field}.od"))?;
    let id_m = opt_nonneg(id, Quantity::Length, &format!("{field}.id"))?;
    if id_m >= od_m {
        return Err(TorsionError::invalid(
            format!("{field}.id"),
            format!(
                "inner diameter {id_m} m must be smaller than the outer diameter {od_m} m (0 for a solid section)"
            ),
        ));
    }
    Ok((od_m, id_m))
}

// ---------------------------------------------------------------------------------------------

/// Read a drive train from a file (TOML, or JSON if the text starts with `{`).
pub fn load(path: &std::path::Path) -> Result<Train> {
    let file = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| TorsionError::Io {
        file: file.clone(),
        message: e.to_string(),
    })?;
    parse(&text, &file)
}

/// Parse a drive train from TOML (or JSON, if the text starts with `{`); `file` is used in
/// messages and as the default name.
pub fn parse(text: &str, file: &str) -> Result<Train> {
    let raw: RawFile = if text.trim_start().starts_with('{') {
        serde_json::from_str(text).map_err(|e| TorsionError::Parse {
            file: file.to_string(),
            message: e.to_string(),
        })?
    } else {
        toml::from_str(text).map_err(|e| TorsionError::Parse {
            file: file.to_string(),
            message: format!(
                "{}{}",
                e.to_string().trim_end(),
                rotorlab_core::input_kind::hint(
                    text,
                    rotorlab_core::input_kind::InputKind::Torsion
                )
            ),
        })?
    };
    convert(raw, file)
}

fn convert(raw: RawFile, file: &str) -> Result<Train> {
    let mut warnings = Vec::new();
    let header = raw.train.as_ref();
    let name = header.and_then(|h| h.name.clone()).unwrap_or_else(|| {
        std::path::Path::new(file)
            .file_stem()
            .map_or("train".into(), |s| s.to_string_lossy().into_owned())
    });
    let g_default = match raw.defaults.as_ref().and_then(|d| d.shear_modulus.as_ref()) {
        Some(v) => Some(positive(v, Quantity::Pressure, "defaults.shear_modulus")?),
        None => None,
    };
    let rho_default = match raw.defaults.as_ref().and_then(|d| d.density.as_ref()) {
        Some(v) => Some(positive(v, Quantity::Density, "defaults.density")?),
        None => None,
    };

    let mut inertias = Vec::new();
    for (i, r) in raw.inertia.iter().enumerate() {
        inertias.push(inertia(r, i, rho_default)?);
    }
    let mut shafts = Vec::new();
    let mut n_elements = 0usize;
    for (i, r) in raw.shaft.iter().enumerate() {
        let s = shaft(r, i, g_default, rho_default, &mut warnings)?;
        // checked before the train is assembled (allocated): `elements` times the sections
        let n = if s.mass == MassModel::Massless {
            1
        } else {
            s.elements.saturating_mul(s.sections.len())
        };
        n_elements = n_elements.saturating_add(n);
        if n_elements > MAX_ELEMENTS {
            return Err(TorsionError::invalid(
                format!("shaft '{}'.elements", r.name),
                format!(
                    "{} elements per section x {} sections{}; a train may have at most {MAX_ELEMENTS} shaft elements",
                    s.elements,
                    s.sections.len(),
                    if n_elements > n {
                        format!(" (with {} in the shafts before)", n_elements - n)
                    } else {
                        String::new()
                    }
                ),
            ));
        }
        shafts.push(s);
    }
    for r in &raw.coupling {
        let f = format!("coupling '{}'", r.name);
        let k = positive(
            &r.stiffness,
            Quantity::RotationalStiffness,
            &format!("{f}.stiffness"),
        )?;
        shafts.push(Shaft {
            name: r.name.clone(),
            kind: ShaftKind::Coupling,
            from: r.from.clone(),
            to: r.to.clone(),
            sections: vec![Section {
                stiffness_n_m_rad: k,
                inertia_kg_m2: 0.0,
                stress_per_torque: None,
            }],
            mass: MassModel::Massless,
            elements: 1,
            damping_n_m_s_rad: opt_nonneg(
                &r.damping,
                Quantity::RotationalDamping,
                &format!("{f}.damping"),
            )?,
            stress_concentration: 1.0,
        });
    }
    let mut gears = Vec::new();
    for r in &raw.gear {
        gears.push(gear(r)?);
    }
    let modal_damping = match raw.damping.as_ref().and_then(|d| d.modal.clone()) {
        Some(z) => {
            if z.is_empty() {
                return Err(TorsionError::invalid(
                    "damping.modal",
                    "the list of modal damping ratios is empty (give e.g. [0.02])",
                ));
            }
            for x in &z {
                if !(x.is_finite() && (0.0..1.0).contains(x)) {
                    return Err(TorsionError::invalid(
                        "damping.modal",
                        format!("damping ratio {x} must be in [0, 1) (0.02 is 2 % of critical)"),
                    ));
                }
            }
            z
        }
        None => vec![],
    };
    let mode_count = match &raw.modes {
        Some(m) if m.count == 0 => {
            return Err(TorsionError::invalid("modes.count", "must be at least 1"));
        }
        Some(m) => Some(m.count),
        None => None,
    };
    let interference = raw.interference.as_ref().map(interference).transpose()?;
    let forced = raw.forced.as_ref().map(forced).transpose()?;
    let transient = raw.transient.as_ref().map(transient).transpose()?;
    if inertias.is_empty() {
        return Err(TorsionError::invalid(
            "inertia",
            "the train has no [[inertia]] table",
        ));
    }
    Ok(Train {
        name,
        reference: header.and_then(|h| h.reference.clone()),
        closed_loops: header.and_then(|h| h.closed_loops).unwrap_or(false),
        inertias,
        shafts,
        gears,
        modal_damping,
        mode_count,
        interference,
        forced,
        transient,
        warnings,
    })
}

fn inertia(r: &RawInertia, _i: usize, rho_default: Option<f64>) -> Result<Inertia> {
    let f = format!("inertia '{}'", r.name);
    let given = [
        r.inertia.is_some(),
        r.disk.is_some(),
        r.cylinder.is_some(),
        r.mass.is_some() || r.radius_of_gyration.is_some(),
    ];
    if given.iter().filter(|x| **x).count() > 1 {
        return Err(TorsionError::invalid(
            &f,
            "give exactly one of `inertia`, `disk`, `cylinder` or `mass` with `radius_of_gyration`",
        ));
    }
    let j = if let Some(v) = &r.inertia {
        nonneg(v, Quantity::Inertia, &format!("{f}.inertia"))?
    } else if let Some((d, key)) = r
        .disk
        .as_ref()
        .map(|d| (d, "disk"))
        .or(r.cylinder.as_ref().map(|d| (d, "cylinder")))
    {
        let g = format!("{f}.{key}");
        let (od, id) = diameters(&d.od, &d.id, &g)?;
        let len = positive(&d.length, Quantity::Length, &format!("{g}.length"))?;
        let rho = match &d.density {
            Some(v) => positive(v, Quantity::Density, &format!("{g}.density"))?,
            None => rho_default.ok_or_else(|| {
                TorsionError::invalid(
                    format!("{g}.density"),
                    "no density: give one here or in [defaults] density",
                )
            })?,
        };
        disk_inertia(od, id, len, rho)
    } else if r.mass.is_some() || r.radius_of_gyration.is_some() {
        let (Some(m), Some(k)) = (&r.mass, &r.radius_of_gyration) else {
            return Err(TorsionError::invalid(
                &f,
                "`mass` and `radius_of_gyration` go together (J = m k²)",
            ));
        };
        let m = nonneg(m, Quantity::Mass, &format!("{f}.mass"))?;
        let k = nonneg(k, Quantity::Length, &format!("{f}.radius_of_gyration"))?;
        m * k * k
    } else {
        return Err(TorsionError::invalid(
            format!("{f}.inertia"),
            "missing: give `inertia` (e.g. \"12 kg*m^2\"), `disk`/`cylinder` geometry or `mass` with `radius_of_gyration`",
        ));
    };
    Ok(Inertia {
        name: r.name.clone(),
        inertia_kg_m2: j,
        damping_n_m_s_rad: opt_nonneg(
            &r.damping,
            Quantity::RotationalDamping,
            &format!("{f}.damping"),
        )?,
        fixed: r.fixed.unwrap_or(false),
    })
}

fn shaft(
    r: &RawShaft,
    _i: usize,
    g_default: Option<f64>,
    rho_default: Option<f64>,
    warnings: &mut Vec<Warning>,
) -> Result<Shaft> {
    let f = format!("shaft '{}'", r.name);
    let mass = match r.mass.as_deref() {
        None | Some("massless") => MassModel::Massless,
        Some("lumped") => MassModel::Lumped,
        Some("consistent") => MassModel::Consistent,
        Some(other) => {
            return Err(TorsionError::invalid(
                format!("{f}.mass"),
                format!(
                    "'{other}' is not a mass model; use \"massless\", \"lumped\" or \"consistent\""
                ),
            ));
        }
    };
    let elements = r.elements.unwrap_or(1);
    if elements == 0 {
        return Err(TorsionError::invalid(
            format!("{f}.elements"),
            "must be at least 1",
        ));
    }
    if elements > 1 && mass == MassModel::Massless {
        return Err(TorsionError::invalid(
            format!("{f}.elements"),
            format!(
                "{elements} elements of a massless shaft are one spring; set mass = \"consistent\" (or \"lumped\") for a distributed-mass shaft"
            ),
        ));
    }
    let needs_density = mass != MassModel::Massless;
    let g = |field: &str| -> Result<f64> {
        match &r.shear_modulus {
            Some(v) => positive(v, Quantity::Pressure, &format!("{f}.shear_modulus")),
            None => g_default.ok_or_else(|| {
                TorsionError::invalid(
                    format!("{f}.shear_modulus"),
                    format!("no shear modulus for the {field}: give one here or in [defaults] shear_modulus (steel: \"79.3 GPa\")"),
                )
            }),
        }
    };
    let rho = || -> Result<Option<f64>> {
        match &r.density {
            Some(v) => Ok(Some(positive(
                v,
                Quantity::Density,
                &format!("{f}.density"),
            )?)),
            None => Ok(rho_default),
        }
    };
    let geometry = r.length.is_some() || r.sections.is_some();
    let sections = if let Some(kv) = &r.stiffness {
        if geometry {
            return Err(TorsionError::invalid(
                &f,
                "give either `stiffness` or the geometry (`length`, `od`, `id` or `sections`), not both",
            ));
        }
        let k = positive(kv, Quantity::RotationalStiffness, &format!("{f}.stiffness"))?;
        let j = match &r.inertia {
            Some(v) => nonneg(v, Quantity::Inertia, &format!("{f}.inertia"))?,
            None => 0.0,
        };
        if !needs_density && j > 0.0 {
            return Err(TorsionError::invalid(
                format!("{f}.inertia"),
                "a massless shaft has no inertia of its own: set mass = \"lumped\" or \"consistent\", or add the inertia to the end inertias",
            ));
        }
        if needs_density && j == 0.0 {
            return Err(TorsionError::invalid(
                format!("{f}.inertia"),
                format!(
                    "a {} shaft given by its stiffness needs its total polar inertia `inertia`",
                    mass.as_str()
                ),
            ));
        }
        // a diameter without a length is used for the shear stress only
        let stress = match &r.od {
            Some(od) => {
                let (od_m, id_m) = diameters(od, &r.id, &f)?;
                Some(0.5 * od_m / polar_moment(od_m, id_m))
            }
            None => None,
        };
        vec![Section {
            stiffness_n_m_rad: k,
            inertia_kg_m2: j,
            stress_per_torque: stress,
        }]
    } else if let Some(secs) = &r.sections {
        if r.length.is_some() || r.od.is_some() || r.id.is_some() {
            return Err(TorsionError::invalid(
                &f,
                "give either `sections` or one uniform `length`/`od`/`id`, not both",
            ));
        }
        if secs.is_empty() {
            return Err(TorsionError::invalid(
                format!("{f}.sections"),
                "the list is empty",
            ));
        }
        let gm = g("sections")?;
        let dens = rho()?;
        let mut out = Vec::new();
        for (k, s) in secs.iter().enumerate() {
            let sf = format!("{f}.sections[{k}]");
            let len = positive(&s.length, Quantity::Length, &format!("{sf}.length"))?;
            let (od, id) = diameters(&s.od, &s.id, &sf)?;
            out.push(section_from_geometry(len, od, id, gm, dens));
        }
        out
    } else if let Some(lv) = &r.length {
        let len = positive(lv, Quantity::Length, &format!("{f}.length"))?;
        let Some(od) = &r.od else {
            return Err(TorsionError::invalid(
                format!("{f}.od"),
                "missing: a shaft given by its length needs an outer diameter `od`",
            ));
        };
        let (od_m, id_m) = diameters(od, &r.id, &f)?;
        vec![section_from_geometry(len, od_m, id_m, g("shaft")?, rho()?)]
    } else {
        return Err(TorsionError::invalid(
            format!("{f}.stiffness"),
            "missing: give `stiffness` (e.g. \"2.5 MN*m/rad\") or the geometry (`length` and `od`, or `sections`)",
        ));
    };
    if r.inertia.is_some() && r.stiffness.is_none() {
        return Err(TorsionError::invalid(
            format!("{f}.inertia"),
            "a shaft from geometry gets its inertia from the density; `inertia` goes with `stiffness`",
        ));
    }
    if needs_density && sections.iter().any(|s| s.inertia_kg_m2 == 0.0) {
        return Err(TorsionError::invalid(
            format!("{f}.density"),
            format!(
                "a {} shaft needs a density (here or in [defaults] density)",
                mass.as_str()
            ),
        ));
    }
    if mass == MassModel::Massless && sections.iter().any(|s| s.inertia_kg_m2 > 0.0) {
        // the density is known but the shaft's inertia is left out: only a note
        let j: f64 = sections.iter().map(|s| s.inertia_kg_m2).sum();
        if r.stiffness.is_none() {
            warnings.push(Warning::new(
                "massless_shaft_inertia_ignored",
                format!(
                    "{f}: massless spring; its own polar inertia {j:.4e} kg*m^2 (from the density) is not in the model (set mass = \"consistent\" to include it)"
                ),
            ));
        }
    }
    let scf = r.stress_concentration.unwrap_or(1.0);
    if !(scf.is_finite() && scf >= 1.0) {
        return Err(TorsionError::invalid(
            format!("{f}.stress_concentration"),
            format!("{scf} must be a factor >= 1"),
        ));
    }
    Ok(Shaft {
        name: r.name.clone(),
        kind: ShaftKind::Shaft,
        from: r.from.clone(),
        to: r.to.clone(),
        sections,
        mass,
        elements,
        damping_n_m_s_rad: opt_nonneg(
            &r.damping,
            Quantity::RotationalDamping,
            &format!("{f}.damping"),
        )?,
        stress_concentration: scf,
    })
}

/// Relative tolerance between the speed ratios implied by `speed_ratio`, `teeth` and
/// `base_radii` of one gear pair (rounded base radii); the first given of the three is used.
pub const RATIO_TOLERANCE: f64 = 1e-4;

fn gear(r: &RawGear) -> Result<Gear> {
    let f = format!("gear '{}'", r.name);
    let teeth = match &r.teeth {
        None => None,
        Some(t) => {
            if t.len() != 2 {
                return Err(TorsionError::invalid(
                    format!("{f}.teeth"),
                    format!("give two tooth numbers [from, to], got {} values", t.len()),
                ));
            }
            if t[0] <= 0 || t[1] <= 0 {
                return Err(TorsionError::invalid(
                    format!("{f}.teeth"),
                    format!("tooth numbers {t:?} must be > 0"),
                ));
            }
            Some([t[0] as u32, t[1] as u32])
        }
    };
    let radii = match &r.base_radii {
        None => None,
        Some(b) => {
            if b.len() != 2 {
                return Err(TorsionError::invalid(
                    format!("{f}.base_radii"),
                    format!("give two base radii [from, to], got {} values", b.len()),
                ));
            }
            let ra = positive(&b[0], Quantity::Length, &format!("{f}.base_radii[0]"))?;
            let rb = positive(&b[1], Quantity::Length, &format!("{f}.base_radii[1]"))?;
            Some([ra, rb])
        }
    };
    // speed ratio = speed(to)/speed(from) = z_from/z_to = r_from/r_to
    let mut candidates: Vec<(&str, f64)> = Vec::new();
    if let Some(n) = r.speed_ratio {
        if !(n.is_finite() && n > 0.0) {
            return Err(TorsionError::invalid(
                format!("{f}.speed_ratio"),
                format!(
                    "gear ratio {n} must be > 0: it is the speed of `to` over the speed of `from` (0.25 for a 4:1 reduction); angles are measured in each shaft's own direction of rotation, so no sign is needed"
                ),
            ));
        }
        candidates.push(("speed_ratio", n));
    }
    if let Some([a, b]) = teeth {
        candidates.push(("teeth", a as f64 / b as f64));
    }
    if let Some([a, b]) = radii {
        candidates.push(("base_radii", a / b));
    }
    let Some(&(_, ratio)) = candidates.first() else {
        return Err(TorsionError::invalid(
            format!("{f}.speed_ratio"),
            "missing: give `speed_ratio` (speed of `to` / speed of `from`), `teeth` = [z_from, z_to] or `base_radii`",
        ));
    };
    for (name, n) in &candidates[1..] {
        if ((n - ratio) / ratio).abs() > RATIO_TOLERANCE {
            return Err(TorsionError::invalid(
                format!("{f}.{name}"),
                format!(
                    "gives the speed ratio {n:.8}, but `{}` gives {ratio:.8}",
                    candidates[0].0
                ),
            ));
        }
    }
    let lin_k = r.mesh_stiffness.is_some() || r.mesh_damping.is_some();
    let tor_k = r.torsional_mesh_stiffness.is_some() || r.torsional_mesh_damping.is_some();
    if lin_k && tor_k {
        return Err(TorsionError::invalid(
            &f,
            "give the mesh as `mesh_stiffness`/`mesh_damping` (along the line of action, with `base_radii`) or as `torsional_mesh_stiffness`/`torsional_mesh_damping` (referred to `from`), not both",
        ));
    }
    let mesh = if lin_k {
        let Some([ra, _]) = radii else {
            return Err(TorsionError::invalid(
                format!("{f}.base_radii"),
                "a mesh stiffness along the line of action (N/m) needs the base radii [from, to]",
            ));
        };
        let Some(kv) = &r.mesh_stiffness else {
            return Err(TorsionError::invalid(
                format!("{f}.mesh_stiffness"),
                "mesh damping without a mesh stiffness; a rigid mesh cannot have damping",
            ));
        };
        let k = positive(kv, Quantity::Stiffness, &format!("{f}.mesh_stiffness"))?;
        let c = opt_nonneg(
            &r.mesh_damping,
            Quantity::Damping,
            &format!("{f}.mesh_damping"),
        )?;
        Some(Mesh {
            stiffness_n_m_rad: k * ra * ra,
            damping_n_m_s_rad: c * ra * ra,
        })
    } else if tor_k {
        let Some(kv) = &r.torsional_mesh_stiffness else {
            return Err(TorsionError::invalid(
                format!("{f}.torsional_mesh_stiffness"),
                "mesh damping without a mesh stiffness; a rigid mesh cannot have damping",
            ));
        };
        Some(Mesh {
            stiffness_n_m_rad: positive(
                kv,
                Quantity::RotationalStiffness,
                &format!("{f}.torsional_mesh_stiffness"),
            )?,
            damping_n_m_s_rad: opt_nonneg(
                &r.torsional_mesh_damping,
                Quantity::RotationalDamping,
                &format!("{f}.torsional_mesh_damping"),
            )?,
        })
    } else {
        None
    };
    Ok(Gear {
        name: r.name.clone(),
        from: r.from.clone(),
        to: r.to.clone(),
        speed_ratio: ratio,
        teeth,
        base_radii_m: radii,
        mesh,
    })
}

fn list(l: &RawList, q: Quantity, field: &str) -> Result<Vec<f64>> {
    match l {
        RawList::Text(s) => {
            parse_list(s, q).map_err(|e| TorsionError::invalid(field, e.to_string()))
        }
        RawList::Items(v) => v
            .iter()
            .enumerate()
            .map(|(i, x)| si(x, q, &format!("{field}[{i}]")))
            .collect(),
    }
}

fn interference(r: &RawInterference) -> Result<InterferenceSpec> {
    let f = "interference";
    if r.operating_speeds.len() != 2 {
        return Err(TorsionError::invalid(
            format!("{f}.operating_speeds"),
            format!(
                "give [minimum, maximum] operating speed, e.g. [\"3000 rpm\", \"3600 rpm\"] (got {} values)",
                r.operating_speeds.len()
            ),
        ));
    }
    let lo = nonneg(
        &r.operating_speeds[0],
        Quantity::AngularSpeed,
        &format!("{f}.operating_speeds[0]"),
    )?;
    let hi = positive(
        &r.operating_speeds[1],
        Quantity::AngularSpeed,
        &format!("{f}.operating_speeds[1]"),
    )?;
    if lo > hi {
        return Err(TorsionError::invalid(
            format!("{f}.operating_speeds"),
            format!(
                "give [minimum, maximum]: the minimum speed {} rpm is above the maximum speed {} rpm",
                g9(rad_s_to_rpm(lo)),
                g9(rad_s_to_rpm(hi))
            ),
        ));
    }
    let diagram_max_speed = match &r.diagram_max_speed {
        Some(v) => {
            let s = positive(v, Quantity::AngularSpeed, &format!("{f}.diagram_max_speed"))?;
            if s < hi {
                return Err(TorsionError::invalid(
                    format!("{f}.diagram_max_speed"),
                    format!(
                        "{} rpm must not be below the maximum operating speed {} rpm",
                        g9(rad_s_to_rpm(s)),
                        g9(rad_s_to_rpm(hi))
                    ),
                ));
            }
            Some(s)
        }
        None => None,
    };
    let m = r.required_margin_percent.unwrap_or(10.0);
    if !(m.is_finite() && (0.0..100.0).contains(&m)) {
        return Err(TorsionError::invalid(
            format!("{f}.required_margin_percent"),
            format!("{m} must be a percentage in [0, 100)"),
        ));
    }
    let shaft_orders = match &r.shaft_orders {
        Some(o) if o.is_empty() => vec![],
        o => orders(o, &format!("{f}.shaft_orders"), &[1.0, 2.0])?,
    };
    let mut excitations = Vec::new();
    for (i, e) in r.excitation.iter().enumerate() {
        let g = format!("{f}.excitation[{i}]");
        excitations.push(match e {
            RawExcitation::Order { shaft, orders: o } => ExcitationSpec::Order {
                shaft: shaft.clone(),
                orders: orders(&Some(o.clone()), &format!("{g}.orders"), &[])?,
            },
            RawExcitation::Mesh { gear, orders: o } => ExcitationSpec::Mesh {
                gear: gear.clone(),
                orders: orders(o, &format!("{g}.orders"), &[1.0])?,
            },
            RawExcitation::BladePass {
                shaft,
                blades,
                orders: o,
            } => {
                if *blades == 0 {
                    return Err(TorsionError::invalid(
                        format!("{g}.blades"),
                        "must be at least 1",
                    ));
                }
                ExcitationSpec::BladePass {
                    shaft: shaft.clone(),
                    blades: *blades,
                    orders: orders(o, &format!("{g}.orders"), &[1.0])?,
                }
            }
            RawExcitation::Line {
                frequency,
                orders: o,
            } => ExcitationSpec::Line {
                frequency: positive(frequency, Quantity::Frequency, &format!("{g}.frequency"))?,
                orders: orders(o, &format!("{g}.orders"), &[1.0, 2.0])?,
            },
            RawExcitation::Vfd {
                shaft,
                poles,
                harmonics,
                line_frequency,
                interharmonics,
            } => {
                if *poles == 0 || poles % 2 != 0 {
                    return Err(TorsionError::invalid(
                        format!("{g}.poles"),
                        format!("{poles} must be an even number of poles (2, 4, 6, …)"),
                    ));
                }
                let lf = match line_frequency {
                    Some(v) => Some(positive(
                        v,
                        Quantity::Frequency,
                        &format!("{g}.line_frequency"),
                    )?),
                    None => None,
                };
                let mut ih = Vec::new();
                for (k, p) in interharmonics.iter().flatten().enumerate() {
                    if p.len() != 2 || p.iter().any(|x| !(x.is_finite() && *x >= 0.0)) {
                        return Err(TorsionError::invalid(
                            format!("{g}.interharmonics[{k}]"),
                            format!("{p:?} must be a pair [p, q] >= 0 for |p f_line - q f_out|"),
                        ));
                    }
                    ih.push((p[0], p[1]));
                }
                if !ih.is_empty() && lf.is_none() {
                    return Err(TorsionError::invalid(
                        format!("{g}.line_frequency"),
                        "interharmonics |p f_line - q f_out| need the supply line frequency",
                    ));
                }
                ExcitationSpec::Vfd {
                    shaft: shaft.clone(),
                    poles: *poles,
                    harmonics: orders(&Some(harmonics.clone()), &format!("{g}.harmonics"), &[])?,
                    line_frequency: lf,
                    interharmonics: ih,
                }
            }
            RawExcitation::Slip {
                shaft,
                poles,
                line_frequency,
                orders: o,
            } => {
                if *poles == 0 || poles % 2 != 0 {
                    return Err(TorsionError::invalid(
                        format!("{g}.poles"),
                        format!("{poles} must be an even number of poles (2, 4, 6, …)"),
                    ));
                }
                ExcitationSpec::Slip {
                    shaft: shaft.clone(),
                    poles: *poles,
                    line_frequency: positive(
                        line_frequency,
                        Quantity::Frequency,
                        &format!("{g}.line_frequency"),
                    )?,
                    orders: orders(o, &format!("{g}.orders"), &[2.0])?,
                }
            }
        });
    }
    let max_frequency = match &r.max_frequency {
        Some(v) => Some(positive(
            v,
            Quantity::Frequency,
            &format!("{f}.max_frequency"),
        )?),
        None => None,
    };
    Ok(InterferenceSpec {
        operating_speeds: (lo, hi),
        speed_of: r.speed_of.clone(),
        diagram_max_speed,
        required_margin: m / 100.0,
        shaft_orders,
        excitations,
        max_frequency,
    })
}

fn forced(r: &RawForced) -> Result<ForcedSpec> {
    let frequencies = list(&r.frequencies, Quantity::Frequency, "forced.frequencies")?;
    crate::forced::check_frequencies(&frequencies)?;
    if r.torque.is_empty() {
        return Err(TorsionError::invalid(
            "forced.torque",
            "no [[forced.torque]]: give at least one harmonic torque (inertia, amplitude)",
        ));
    }
    let mut torques = Vec::new();
    for (i, t) in r.torque.iter().enumerate() {
        let f = format!("forced.torque[{i}]");
        torques.push(HarmonicTorque {
            inertia: t.inertia.clone(),
            amplitude_n_m: nonneg(&t.amplitude, Quantity::Moment, &format!("{f}.amplitude"))?,
            phase_rad: match &t.phase {
                Some(p) => si(p, Quantity::Angle, &format!("{f}.phase"))?,
                None => 0.0,
            },
        });
    }
    Ok(ForcedSpec {
        frequencies,
        torques,
    })
}

fn curve(c: &RawCurve, field: &str) -> Result<Curve> {
    match c {
        RawCurve::Value(v) => Ok(Curve::Constant(si(v, Quantity::Moment, field)?)),
        RawCurve::Table(t) => {
            if t.speed_fraction.len() != t.torque.len() || t.speed_fraction.len() < 2 {
                return Err(TorsionError::invalid(
                    field,
                    format!(
                        "a torque-speed table needs at least two points and as many torques as speed fractions (got {} and {})",
                        t.speed_fraction.len(),
                        t.torque.len()
                    ),
                ));
            }
            if let Some(x) = t.speed_fraction.iter().find(|x| !x.is_finite()) {
                return Err(TorsionError::invalid(
                    format!("{field}.speed_fraction"),
                    format!("speed fraction {x} is not finite"),
                ));
            }
            if let Some(w) = t.speed_fraction.windows(2).find(|w| w[1] <= w[0]) {
                return Err(TorsionError::invalid(
                    format!("{field}.speed_fraction"),
                    format!(
                        "speed fractions must be strictly increasing, but {} follows {}",
                        w[1], w[0]
                    ),
                ));
            }
            let torque = t
                .torque
                .iter()
                .enumerate()
                .map(|(i, v)| si(v, Quantity::Moment, &format!("{field}.torque[{i}]")))
                .collect::<Result<Vec<_>>>()?;
            Ok(Curve::Table {
                speed_fraction: t.speed_fraction.clone(),
                torque_n_m: torque,
            })
        }
    }
}

fn time_constant(v: &Option<Value>, default: Option<f64>, field: &str) -> Result<f64> {
    match v {
        Some(v) => positive(v, Quantity::Time, field),
        None => Ok(default.unwrap_or(f64::INFINITY)),
    }
}

fn transient(r: &RawTransient) -> Result<TransientSpec> {
    let f = "transient";
    let duration = positive(&r.duration, Quantity::Time, &format!("{f}.duration"))?;
    let time_step = match &r.time_step {
        Some(v) => {
            let h = positive(v, Quantity::Time, &format!("{f}.time_step"))?;
            if h > duration {
                return Err(TorsionError::invalid(
                    format!("{f}.time_step"),
                    "is longer than the duration",
                ));
            }
            Some(h)
        }
        None => None,
    };
    let output_step = match &r.output_step {
        Some(v) => Some(positive(v, Quantity::Time, &format!("{f}.output_step"))?),
        None => None,
    };
    let method = match (r.method.as_deref(), r.hht_alpha) {
        (None | Some("average_acceleration") | Some("newmark"), None) => {
            Method::AverageAcceleration
        }
        (None | Some("hht"), Some(a)) => {
            rotorlab_core::newmark::Scheme::hht(a).map_err(|e| {
                TorsionError::invalid(
                    format!("{f}.hht_alpha"),
                    strip_field(&e.to_string(), "hht_alpha"),
                )
            })?;
            Method::Hht(a)
        }
        (Some("hht"), None) => Method::Hht(-0.05),
        (Some(m), a) => {
            return Err(TorsionError::invalid(
                format!("{f}.method"),
                if a.is_some() {
                    format!("'{m}' with `hht_alpha`: use method = \"hht\"")
                } else {
                    format!(
                        "'{m}' is not a method; use \"average_acceleration\" (Newmark, default) or \"hht\""
                    )
                },
            ));
        }
    };
    let initial = match r.initial.as_deref() {
        None | Some("rest") => Initial::Rest,
        Some("static") => Initial::Static,
        Some(o) => {
            return Err(TorsionError::invalid(
                format!("{f}.initial"),
                format!("'{o}' is not an initial condition; use \"rest\" or \"static\""),
            ));
        }
    };
    if r.load.is_empty() {
        return Err(TorsionError::invalid(
            format!("{f}.load"),
            "no [[transient.load]]: give at least one torque",
        ));
    }
    let mut loads = Vec::new();
    for (i, l) in r.load.iter().enumerate() {
        let g = format!("{f}.load[{i}]");
        let time = |v: &Option<Value>, name: &str| -> Result<f64> {
            v.as_ref().map_or(Ok(0.0), |v| {
                nonneg(v, Quantity::Time, &format!("{g}.{name}"))
            })
        };
        loads.push(match l {
            RawLoad::Constant { inertia, torque } => Load::Constant {
                inertia: inertia.clone(),
                torque_n_m: si(torque, Quantity::Moment, &format!("{g}.torque"))?,
            },
            RawLoad::Step {
                inertia,
                torque,
                time: t,
                rise_time,
            } => Load::Step {
                inertia: inertia.clone(),
                torque_n_m: si(torque, Quantity::Moment, &format!("{g}.torque"))?,
                time_s: time(t, "time")?,
                rise_time_s: time(rise_time, "rise_time")?,
            },
            RawLoad::Table {
                inertia,
                time: t,
                torque,
            } => {
                if t.len() != torque.len() || t.is_empty() {
                    return Err(TorsionError::invalid(
                        &g,
                        format!(
                            "`time` and `torque` need the same number of entries (got {} and {})",
                            t.len(),
                            torque.len()
                        ),
                    ));
                }
                let ts = t
                    .iter()
                    .enumerate()
                    .map(|(k, v)| nonneg(v, Quantity::Time, &format!("{g}.time[{k}]")))
                    .collect::<Result<Vec<_>>>()?;
                if let Some(w) = ts.windows(2).find(|w| w[1] <= w[0]) {
                    return Err(TorsionError::invalid(
                        format!("{g}.time"),
                        format!(
                            "times must be strictly increasing, but {} s follows {} s",
                            g9(w[1]),
                            g9(w[0])
                        ),
                    ));
                }
                Load::Table {
                    inertia: inertia.clone(),
                    time_s: ts,
                    torque_n_m: torque
                        .iter()
                        .enumerate()
                        .map(|(k, v)| si(v, Quantity::Moment, &format!("{g}.torque[{k}]")))
                        .collect::<Result<Vec<_>>>()?,
                }
            }
            RawLoad::Harmonic {
                inertia,
                amplitude,
                frequency,
                phase,
                start,
            } => Load::Harmonic {
                inertia: inertia.clone(),
                amplitude_n_m: si(amplitude, Quantity::Moment, &format!("{g}.amplitude"))?,
                frequency_rad_s: positive(frequency, Quantity::Frequency, &format!("{g}.frequency"))?,
                phase_rad: match phase {
                    Some(p) => si(p, Quantity::Angle, &format!("{g}.phase"))?,
                    None => 0.0,
                },
                start_s: time(start, "start")?,
            },
            RawLoad::ShortCircuit {
                inertia,
                time: t,
                line_frequency,
                phases,
                rated_torque,
                subtransient_reactance,
                time_constant: tc,
                unidirectional,
                unidirectional_time_constant,
                fundamental,
                fundamental_time_constant,
                fundamental_phase,
                second_harmonic,
                second_harmonic_time_constant,
                second_harmonic_phase,
            } => {
                let phases = phases.unwrap_or(3);
                if phases != 2 && phases != 3 {
                    return Err(TorsionError::invalid(
                        format!("{g}.phases"),
                        format!("{phases}: a short circuit is 2-phase (line to line) or 3-phase"),
                    ));
                }
                let tau = match tc {
                    Some(v) => Some(positive(v, Quantity::Time, &format!("{g}.time_constant"))?),
                    None => None,
                };
                // standard shape of an ideal machine (docs/torsion.md): amplitude T_r / x''_d of
                // the line-frequency term; the 2-phase fault adds −½ of it at twice line frequency
                let (mut a1, mut a2) = (0.0, 0.0);
                match (rated_torque, subtransient_reactance) {
                    (Some(tr), Some(x)) => {
                        let tr = positive(tr, Quantity::Moment, &format!("{g}.rated_torque"))?;
                        if !(x.is_finite() && *x > 0.0) {
                            return Err(TorsionError::invalid(
                                format!("{g}.subtransient_reactance"),
                                format!("{x} must be > 0 (per unit, e.g. 0.15)"),
                            ));
                        }
                        a1 = tr / x;
                        if phases == 2 {
                            a2 = -0.5 * a1;
                        }
                    }
                    (None, None) => {}
                    _ => {
                        return Err(TorsionError::invalid(
                            &g,
                            "the standard short-circuit shape needs both `rated_torque` and `subtransient_reactance` (per unit)",
                        ));
                    }
                }
                if let Some(v) = fundamental {
                    a1 = si(v, Quantity::Moment, &format!("{g}.fundamental"))?;
                }
                if let Some(v) = second_harmonic {
                    a2 = si(v, Quantity::Moment, &format!("{g}.second_harmonic"))?;
                }
                let a0 = match unidirectional {
                    Some(v) => si(v, Quantity::Moment, &format!("{g}.unidirectional"))?,
                    None => 0.0,
                };
                if a0 == 0.0 && a1 == 0.0 && a2 == 0.0 {
                    return Err(TorsionError::invalid(
                        &g,
                        "no torque: give `rated_torque` and `subtransient_reactance` (standard shape) or the amplitudes `fundamental`, `second_harmonic`, `unidirectional`",
                    ));
                }
                let ph = |v: &Option<Value>, name: &str| -> Result<f64> {
                    v.as_ref()
                        .map_or(Ok(0.0), |v| si(v, Quantity::Angle, &format!("{g}.{name}")))
                };
                Load::ShortCircuit {
                    inertia: inertia.clone(),
                    time_s: time(t, "time")?,
                    line_frequency_rad_s: positive(
                        line_frequency,
                        Quantity::Frequency,
                        &format!("{g}.line_frequency"),
                    )?,
                    phases,
                    components: [
                        Component {
                            amplitude_n_m: a0,
                            time_constant_s: time_constant(
                                unidirectional_time_constant,
                                tau,
                                &format!("{g}.unidirectional_time_constant"),
                            )?,
                            phase_rad: 0.0,
                        },
                        Component {
                            amplitude_n_m: a1,
                            time_constant_s: time_constant(
                                fundamental_time_constant,
                                tau,
                                &format!("{g}.fundamental_time_constant"),
                            )?,
                            phase_rad: ph(fundamental_phase, "fundamental_phase")?,
                        },
                        Component {
                            amplitude_n_m: a2,
                            time_constant_s: time_constant(
                                second_harmonic_time_constant,
                                tau,
                                &format!("{g}.second_harmonic_time_constant"),
                            )?,
                            phase_rad: ph(second_harmonic_phase, "second_harmonic_phase")?,
                        },
                    ],
                }
            }
            RawLoad::MotorStart {
                inertia,
                start,
                line_frequency,
                poles,
                synchronous_speed,
                average_torque,
                pulsating_torque,
                pulsation_order,
                load_inertia,
                load_torque,
                load_exponent,
            } => {
                let lf = positive(
                    line_frequency,
                    Quantity::Frequency,
                    &format!("{g}.line_frequency"),
                )?;
                let sync = match (poles, synchronous_speed) {
                    (Some(p), None) => {
                        if *p == 0 || p % 2 != 0 {
                            return Err(TorsionError::invalid(
                                format!("{g}.poles"),
                                format!("{p} must be an even number of poles"),
                            ));
                        }
                        2.0 * lf / *p as f64
                    }
                    (None, Some(v)) => positive(
                        v,
                        Quantity::AngularSpeed,
                        &format!("{g}.synchronous_speed"),
                    )?,
                    _ => {
                        return Err(TorsionError::invalid(
                            &g,
                            "give the motor's `poles` or its `synchronous_speed` (one of them)",
                        ));
                    }
                };
                let order = pulsation_order.unwrap_or(2.0);
                if !(order.is_finite() && order > 0.0) {
                    return Err(TorsionError::invalid(
                        format!("{g}.pulsation_order"),
                        format!("{order} must be > 0 (2: twice slip frequency)"),
                    ));
                }
                let load = match (load_inertia, load_torque) {
                    (Some(n), Some(t)) => {
                        let e = load_exponent.unwrap_or(2.0);
                        if !(e.is_finite() && e >= 0.0) {
                            return Err(TorsionError::invalid(
                                format!("{g}.load_exponent"),
                                format!("{e} must be >= 0 (2 for a fan or compressor)"),
                            ));
                        }
                        Some((
                            n.clone(),
                            nonneg(t, Quantity::Moment, &format!("{g}.load_torque"))?,
                            e,
                        ))
                    }
                    (None, None) => None,
                    _ => {
                        return Err(TorsionError::invalid(
                            &g,
                            "`load_inertia` and `load_torque` go together",
                        ));
                    }
                };
                Load::MotorStart {
                    inertia: inertia.clone(),
                    start_s: time(start, "start")?,
                    line_frequency_rad_s: lf,
                    synchronous_speed_rad_s: sync,
                    average_torque: curve(average_torque, &format!("{g}.average_torque"))?,
                    pulsating_torque: match pulsating_torque {
                        Some(c) => curve(c, &format!("{g}.pulsating_torque"))?,
                        None => Curve::Constant(0.0),
                    },
                    pulsation_order: order,
                    load,
                }
            }
        });
    }
    Ok(TransientSpec {
        duration,
        time_step,
        output_step,
        method,
        initial,
        loads,
    })
}

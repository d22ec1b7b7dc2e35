//! # rotorlab-bearings
//!
//! Bearing and seal calculators: from geometry and operating conditions to the linearised
//! stiffness and damping coefficients a rotor model uses, per speed, as the core crate's
//! [`CoefficientTable`].
//!
//! Implemented: the short (Ocvirk) and long (Gümbel π film) plain journal bearings in closed
//! form ([`short`], [`long`]); the
//! finite-length Reynolds solver with Swift–Stieber cavitation for plain, grooved, partial-arc
//! and lobed bores, laminar or with the Ng–Pan turbulence correction ([`reynolds`]);
//! tilting-pad bearings ([`tilting`]); squeeze-film dampers on a centred circular orbit
//! ([`sfd`]); liquid annular seals ([`seal`]); gas labyrinth seals ([`labyrinth`]);
//! rolling-element ([`rolling`]) and active magnetic ([`magnetic`]) bearings; lubricant viscosity from temperature ([`oil`]);
//! definition files ([`file`]). docs/bearings.md lists the formulas, the validation and what
//! is still to come.
//!
//! Conventions (docs/conventions.md): the force of the bearing on the shaft is
//! `F = −K q − C q' − M q''`, row = force direction, column = motion direction, in the rotor frame
//! (x horizontal, y vertical, rotation from +x towards +y). The load is the force the journal
//! puts on the bearing; by default it acts along −y (gravity).

pub mod file;
pub mod labyrinth;
pub mod long;
pub mod magnetic;
pub mod oil;
pub mod reynolds;
pub mod rolling;
pub mod seal;
pub mod sfd;
pub mod short;
pub mod tilting;

use rotorlab_core::Warning;
use rotorlab_core::coeff::{CoefficientTable, Coefficients};
use rotorlab_core::interp::{Extrapolation, Method};
use serde::Serialize;

/// Errors of the bearing calculators.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum BearingError {
    /// a field has a value outside its domain
    #[error("{field}: {message}")]
    Invalid {
        /// field name
        field: String,
        /// what is wrong and what was expected
        message: String,
    },
    /// the bearing cannot carry the load at this speed
    #[error(
        "no equilibrium at {speed_rpm:.1} rpm for a load of {load_n} N: {detail} (eccentricity ratio reached {eccentricity})"
    )]
    NoEquilibrium {
        /// speed, rpm
        speed_rpm: f64,
        /// load, N
        load_n: f64,
        /// eccentricity ratio reached
        eccentricity: f64,
        /// explanation
        detail: String,
    },
    /// a definition file could not be read or parsed
    #[error("{file}: {message}")]
    File {
        /// file name
        file: String,
        /// what is wrong
        message: String,
    },
}

impl BearingError {
    /// Shorthand for [`BearingError::Invalid`].
    pub fn invalid(field: impl Into<String>, message: impl Into<String>) -> Self {
        BearingError::Invalid {
            field: field.into(),
            message: message.into(),
        }
    }
}

/// A bearing kind (or any noun) with its indefinite article: "an active magnetic bearing".
pub fn with_article(noun: &str) -> String {
    let an = noun.starts_with(['a', 'e', 'i', 'o', 'u']);
    format!("{} {noun}", if an { "an" } else { "a" })
}

/// A speed in rpm computed from rad/s, rounded to 12 significant digits: a point of an rpm
/// range (`1000rpm..6000rpm:11`, held in rad/s) prints as 1000, not 999.9999999999999.
pub fn clean_rpm(rpm: f64) -> f64 {
    round_significant(rpm, 12)
}

pub use rotorlab_core::units::round_significant;

/// A number for a message: 6 significant digits, trailing zeros dropped, plain between 1e-3
/// and 1e6, else in exponent form (-1e-5, 0.00794004, 2.08e11).
pub fn num(x: f64) -> String {
    if !x.is_finite() {
        return x.to_string();
    }
    let r = round_significant(x, 6);
    let a = r.abs();
    if r == 0.0 || (1e-3..1e6).contains(&a) {
        r.to_string()
    } else {
        format!("{r:e}")
    }
}

/// The SI unit in which a definition file's field is held, for error messages.
fn si_unit(field: &str) -> &'static str {
    let last = field.rsplit('.').next().unwrap_or(field);
    match last {
        "viscosity_40C" | "viscosity_100C" => " m^2/s",
        "viscosity" => " Pa*s",
        "density" => " kg/m^3",
        "youngs_modulus" => " Pa",
        "pole_area" => " m^2",
        "sensor_gain" => " V/m",
        "amplifier_gain" => " A/V",
        "lowpass" | "derivative_cutoff" => " rad/s",
        "mass" => " kg",
        "turns" => "",
        _ if last.contains("radius")
            || last.contains("length")
            || last.contains("clearance")
            || last.contains("diameter")
            || last.contains("gap")
            || last.contains("pitch")
            || last.contains("height") =>
        {
            " m"
        }
        _ => "",
    }
}

/// Check that every `(value, field)` is a finite number > 0; the message gives the value in
/// its SI unit ("clearance: 0 m must be a finite number > 0").
pub(crate) fn check_positive(fields: &[(f64, &str)]) -> Result<(), BearingError> {
    for &(v, name) in fields {
        if !(v.is_finite() && v > 0.0) {
            return Err(BearingError::invalid(
                name,
                format!("{}{} must be a finite number > 0", num(v), si_unit(name)),
            ));
        }
    }
    Ok(())
}

/// Check that a seal's radial clearance (m) is small against its radius (m).
pub(crate) fn check_clearance(clearance_m: f64, radius_m: f64) -> Result<(), BearingError> {
    if clearance_m >= radius_m {
        return Err(BearingError::invalid(
            "clearance",
            format!(
                "{} m must be much smaller than the radius {} m",
                num(clearance_m),
                num(radius_m)
            ),
        ));
    }
    Ok(())
}

/// Check a journal bearing's operating condition: a finite load > 0 (N) and a speed > 0
/// (rad/s).
pub(crate) fn check_operating(load_n: f64, omega: f64) -> Result<(), BearingError> {
    if !(load_n.is_finite() && load_n > 0.0) {
        return Err(BearingError::invalid(
            "load",
            format!("{load_n} N must be a finite load > 0"),
        ));
    }
    if !(omega.is_finite() && omega > 0.0) {
        return Err(BearingError::invalid(
            "speed",
            format!(
                "{} rpm ({omega} rad/s): a hydrodynamic bearing needs a speed > 0 to carry load",
                rotorlab_core::units::rad_s_to_rpm(omega)
            ),
        ));
    }
    Ok(())
}

/// Default lubricant density for the Reynolds number, kg/m³ (a mineral oil).
pub const DEFAULT_OIL_DENSITY: f64 = 870.0;

/// Film Reynolds number `ρΩRc/μ` and the Taylor-vortex limit `41.2 √(R/c)` (Taylor 1923):
/// above the limit the laminar theory of these calculators is doubtful.
pub fn film_reynolds(density: f64, omega: f64, radius: f64, clearance: f64, mu: f64) -> (f64, f64) {
    (
        density * omega * radius * clearance / mu,
        41.2 * (radius / clearance).sqrt(),
    )
}

/// Where the load acts: the unit vector of the load on the bearing in the rotor frame.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LoadFrame {
    /// direction of the load (force of the journal on the bearing), unit vector (x, y)
    pub load_direction: [f64; 2],
}

impl Default for LoadFrame {
    /// Load along −y (gravity).
    fn default() -> Self {
        LoadFrame {
            load_direction: [0.0, -1.0],
        }
    }
}

impl LoadFrame {
    /// A load at `angle` rad from +x towards +y (−π/2 is −y).
    pub fn from_angle(angle: f64) -> Self {
        let (s, c) = angle.sin_cos();
        let clean = |v: f64| if v.abs() < 1e-15 { 0.0 } else { v };
        LoadFrame {
            load_direction: [clean(c), clean(s)],
        }
    }

    /// The load frame's axes in the rotor frame: y′ opposite the load (the fluid force on the
    /// journal), x′ = y′ turned by −90° (for a load along −y: x′ = +x, y′ = +y).
    fn axes(&self) -> ([f64; 2], [f64; 2]) {
        let y = [-self.load_direction[0], -self.load_direction[1]];
        let x = [y[1], -y[0]];
        (x, y)
    }

    /// A vector from the load frame to the rotor frame.
    pub fn to_rotor(&self, v: [f64; 2]) -> [f64; 2] {
        let (x, y) = self.axes();
        [v[0] * x[0] + v[1] * y[0], v[0] * x[1] + v[1] * y[1]]
    }
}

/// `R A Rᵀ` (`to_rotor`) or `Rᵀ A R` (from the rotor frame to the load frame): a 2×2
/// coefficient matrix between the frames, R holding the load-frame axes as columns.
fn rotate(a: &[[f64; 2]; 2], frame: &LoadFrame, to_rotor: bool) -> [[f64; 2]; 2] {
    let (x, y) = frame.axes();
    let r = if to_rotor {
        [[x[0], y[0]], [x[1], y[1]]]
    } else {
        [[x[0], x[1]], [y[0], y[1]]]
    };
    let mut out = [[0.0; 2]; 2];
    for (i, row) in out.iter_mut().enumerate() {
        for (j, v) in row.iter_mut().enumerate() {
            for k in 0..2 {
                for l in 0..2 {
                    *v += r[i][k] * a[k][l] * r[j][l];
                }
            }
        }
    }
    out
}

/// A 2×2 coefficient matrix from the load frame to the rotor frame.
pub(crate) fn mat_rotate(a: &[[f64; 2]; 2], frame: &LoadFrame) -> [[f64; 2]; 2] {
    rotate(a, frame, true)
}

/// A 2×2 coefficient matrix from the rotor frame to the load frame.
pub(crate) fn mat_to_load(a: &[[f64; 2]; 2], frame: &LoadFrame) -> [[f64; 2]; 2] {
    rotate(a, frame, false)
}

/// What the dimensionless coefficients refer to.
pub const FRAME_NOTE: &str = "load frame: x' perpendicular to the load, y' opposite the load (rotation from x' to y'); k*c/W and c*c*omega/W";

/// One operating point of a bearing or damper.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OperatingPoint {
    /// rotor (or whirl) speed, rpm
    pub speed_rpm: f64,
    /// rotor (or whirl) speed, rad/s
    pub speed_rad_s: f64,
    /// squeeze-film dampers: the whirl frequency of the orbit, Hz (the same value as
    /// `speed_rad_s`; a damper does not spin); absent otherwise
    #[serde(skip_serializing_if = "Option::is_none")]
    pub whirl_hz: Option<f64>,
    /// load, N (`null` for a damper)
    pub load_n: Option<f64>,
    /// eccentricity ratio e/c (for a damper: the orbit radius over the clearance; 0 for the
    /// centred seals; `None`, JSON `null`, where it does not apply: rolling-element and
    /// magnetic bearings)
    pub eccentricity_ratio: Option<f64>,
    /// attitude angle between the load line and the line of centres, deg (`null` for a damper)
    pub attitude_angle_deg: Option<f64>,
    /// Sommerfeld number S = μ N L D / W (R/c)², N in rev/s (`null` for a damper)
    pub sommerfeld: Option<f64>,
    /// minimum film thickness c(1 − ε), m (the clearance of a centred seal; `None`, JSON
    /// `null`, where there is no film: rolling-element and magnetic bearings)
    pub min_film_m: Option<f64>,
    /// peak film pressure, Pa
    pub max_pressure_pa: Option<f64>,
    /// side leakage through both ends, m³/s (the flow the supply must make up)
    pub flow_m3_s: Option<f64>,
    /// viscous friction torque on the journal, N·m (the cavitated region shears a full film:
    /// an upper bound there)
    pub friction_torque_n_m: Option<f64>,
    /// friction power = torque × speed, W
    pub friction_power_w: Option<f64>,
    /// Reynolds number of the film ρΩRc/μ (`null` for a damper)
    pub reynolds_number: Option<f64>,
    /// the Taylor-vortex limit 41.2 √(R/c): above it the laminar film theory used here is
    /// doubtful (`null` for a damper)
    pub reynolds_limit: Option<f64>,
    /// journal centre relative to the bearing centre, rotor frame, m (`null` for a damper)
    pub journal_position_m: Option<[f64; 2]>,
    /// stiffness [[kxx, kxy], [kyx, kyy]], N/m, rotor frame (JSON `K`)
    #[serde(rename = "K")]
    pub k: [[f64; 2]; 2],
    /// damping [[cxx, cxy], [cyx, cyy]], N·s/m, rotor frame (JSON `C`)
    #[serde(rename = "C")]
    pub c: [[f64; 2]; 2],
    /// added mass [[mxx, mxy], [myx, myy]], kg, rotor frame (JSON `M`; zero for fluid-film
    /// bearings and dampers, whose fluid inertia is neglected; seals have one)
    #[serde(rename = "M")]
    pub m: [[f64; 2]; 2],
    /// dimensionless stiffness k·c/W in the load frame ([`FRAME_NOTE`]; `null` for a damper)
    #[serde(rename = "K_dimensionless")]
    pub k_dimensionless: Option<[[f64; 2]; 2]>,
    /// dimensionless damping c·c·ω/W in the load frame (`null` for a damper)
    #[serde(rename = "C_dimensionless")]
    pub c_dimensionless: Option<[[f64; 2]; 2]>,
    /// the frame of the dimensionless coefficients
    pub dimensionless_frame: Option<String>,
    /// tilting-pad bearings: the state of each pad (absent otherwise)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub pads: Option<Vec<tilting::PadState>>,
    /// tilting-pad bearings: the full coefficients with the pad tilt DOFs, from which `K`
    /// and `C` are reduced at the synchronous frequency (absent otherwise)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub pad_coefficients: Option<tilting::PadCoefficients>,
    /// seals: max |H − H_fit| / max |H| of the fitted K + iωC − ω²M over backward and
    /// forward whirl −2Ω…2Ω (gas labyrinths: of their synchronous K + iωC; absent
    /// otherwise): how much of the impedance's frequency dependence the constants miss
    #[serde(skip_serializing_if = "Option::is_none")]
    pub impedance_fit_residual: Option<f64>,
    /// gas labyrinth seals: the mass leakage, kg/s (absent otherwise)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub leakage_kg_s: Option<f64>,
    /// gas labyrinth seals: the pressures at the inlet, in each cavity and at the exit, Pa
    /// (absent otherwise)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cavity_pressures_pa: Option<Vec<f64>>,
    /// gas labyrinth seals: whether the last tooth is choked (absent otherwise)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub choked: Option<bool>,
    /// what is numerically or physically doubtful at this point (`{code, message}`;
    /// docs/bearings.md lists the codes), empty when nothing is
    pub warnings: Vec<Warning>,
}

impl OperatingPoint {
    /// A point at rotor (or whirl) speed `omega` (rad/s) with nothing else known: zero
    /// coefficients, no journal quantities; the calculators fill in what they compute
    /// (`OperatingPoint { k, c, ..OperatingPoint::at_speed(omega) }`).
    pub fn at_speed(omega: f64) -> Self {
        OperatingPoint {
            speed_rpm: clean_rpm(omega * 30.0 / std::f64::consts::PI),
            speed_rad_s: omega,
            whirl_hz: None,
            load_n: None,
            eccentricity_ratio: None,
            attitude_angle_deg: None,
            sommerfeld: None,
            min_film_m: None,
            max_pressure_pa: None,
            flow_m3_s: None,
            friction_torque_n_m: None,
            friction_power_w: None,
            reynolds_number: None,
            reynolds_limit: None,
            journal_position_m: None,
            k: [[0.0; 2]; 2],
            c: [[0.0; 2]; 2],
            m: [[0.0; 2]; 2],
            k_dimensionless: None,
            c_dimensionless: None,
            dimensionless_frame: None,
            pads: None,
            pad_coefficients: None,
            impedance_fit_residual: None,
            leakage_kg_s: None,
            cavity_pressures_pa: None,
            choked: None,
            warnings: Vec::new(),
        }
    }

    /// The coefficients in the rotor frame.
    pub fn coefficients(&self) -> Coefficients {
        Coefficients {
            k: self.k,
            c: self.c,
            m: self.m,
        }
    }
}

/// A table of operating points against speed as the rotor model's coefficient table
/// (PCHIP interpolation, end values held outside the speeds).
pub fn coefficient_table(
    name: &str,
    points: &[OperatingPoint],
) -> Result<CoefficientTable, BearingError> {
    let speeds: Vec<f64> = points.iter().map(|p| p.speed_rad_s).collect();
    let rows: Vec<[f64; 12]> = points.iter().map(|p| p.coefficients().to_array()).collect();
    let method = if points.len() >= 3 {
        Method::Pchip
    } else {
        Method::Linear
    };
    CoefficientTable::new(name, speeds, &rows, method, Extrapolation::Hold)
        .map_err(|e| BearingError::invalid(name, e.to_string()))
}

/// The coefficient table of a bearing definition file for a rotor model: the operating points
/// at `speeds` (rad/s) under `load_n` (N) acting at `load_angle` (rad from +x towards +y); for
/// magnetic bearings, seals and tilting pads a frequency-dependent table at the default whirl
/// frequencies ([`table_for_rotor_whirl`] with `None`). This is the calculator
/// `rotorlab::load_model` and the CLI pass to the lateral crate for
/// `[[bearings]] bearing = { file = … }` (with the entry's `whirl` frequencies).
pub fn table_for_rotor(
    path: &std::path::Path,
    load_n: f64,
    load_angle: f64,
    speeds: &[f64],
) -> Result<CoefficientTable, BearingError> {
    table_for_rotor_whirl(path, load_n, load_angle, speeds, None)
}

/// Number of whirl frequencies of the default grid of [`table_for_rotor_whirl`].
pub const WHIRL_POINTS: usize = 25;

/// The default whirl frequencies of a frequency-dependent table for a rotor run at `speeds`
/// (rad/s): [`WHIRL_POINTS`] equally spaced frequencies from 0 to twice the highest speed.
pub fn default_whirl_frequencies(speeds: &[f64]) -> Vec<f64> {
    let top = 2.0 * speeds.iter().fold(0.0f64, |a, s| a.max(*s));
    let n = WHIRL_POINTS;
    (0..n).map(|k| top * k as f64 / (n - 1) as f64).collect()
}

/// Whether the coefficients of a definition depend on the whirl frequency (magnetic bearings,
/// annular seals, gas labyrinth seals, tilting-pad bearings with their pad DOFs), so that
/// [`table_for_rotor_whirl`] gives a frequency-dependent table for it.
pub fn is_frequency_dependent(def: &file::BearingDef) -> bool {
    matches!(
        def,
        file::BearingDef::Magnetic { .. }
            | file::BearingDef::Seal { .. }
            | file::BearingDef::Labyrinth { .. }
            | file::BearingDef::TiltingPad { .. }
    )
}

/// What the definition in `path` is to a rotor model ([`SupportRole`]): journal and rolling
/// bearings need their share of the static load; a magnetic bearing or a damper with a
/// centring spring shares it without needing it; a damper without a centring spring and a
/// seal carry none.
///
/// [`SupportRole`]: rotorlab_core::coeff::SupportRole
pub fn rotor_role(
    path: &std::path::Path,
) -> Result<rotorlab_core::coeff::SupportRole, BearingError> {
    use rotorlab_core::coeff::SupportRole;
    Ok(match file::load(path)? {
        file::BearingDef::Seal { .. } | file::BearingDef::Labyrinth { .. } => SupportRole::Seal,
        file::BearingDef::Sfd { damper, .. } if damper.centring_stiffness_n_m > 0.0 => {
            SupportRole::Support
        }
        file::BearingDef::Sfd { .. } => SupportRole::Damper,
        file::BearingDef::Magnetic { .. } => SupportRole::Support,
        d if d.needs_load() => SupportRole::Journal,
        _ => SupportRole::Support,
    })
}

/// The coefficient table of a bearing definition file for a rotor model, as
/// [`table_for_rotor`], and for the types whose coefficients depend on the whirl frequency
/// ([`is_frequency_dependent`]) a frequency-dependent table at the whirl frequencies
/// `whirl` (rad/s, ≥ 0, increasing; `None`: [`default_whirl_frequencies`] of `speeds`):
///
/// - **magnetic bearing**: K(ω) and C(ω) of the controller (`coefficients_at`), independent
///   of speed (a table without speeds). With integral action C(ω) is unbounded at ω = 0; a
///   first frequency 0 is then replaced by a tenth of the second.
/// - **annular seal**: at every speed Ω the impedances H(Ω, ±ω) give the direct and
///   cross-coupled dynamic stiffness exactly at ω; the added mass M of the least-squares fit
///   is kept as the mass matrix and K(ω), C(ω) take the rest:
///   `Z_d = (H(ω) + conj H(−ω))/2`, `Z_c = i (H(ω) − conj H(−ω))/2`,
///   `K = Re Z_d + ω² M`, `k = Re Z_c + ω² m`, `C = Im Z_d / ω`, `c = Im Z_c / ω`.
/// - **gas labyrinth seal**: the same from its impedances, without added mass (M = 0).
/// - **tilting pads**: at every speed the full coefficients with the pad tilt DOFs are reduced
///   at each ω: `Z_red(ω) = Z_jj − Σ_p Z_jp Z_pj / Z_pp` with `Z = K + iωC − ω²M`,
///   `K(ω) = Re Z_red`, `C(ω) = Im Z_red / ω`.
///
/// At ω = 0 the damping is `Im Z(δ)/δ` with δ = 1e-6 × the highest frequency or speed.
/// Interpolation PCHIP on both axes, end values held.
pub fn table_for_rotor_whirl(
    path: &std::path::Path,
    load_n: f64,
    load_angle: f64,
    speeds: &[f64],
    whirl: Option<&[f64]>,
) -> Result<CoefficientTable, BearingError> {
    let def = file::load(path)?;
    if !is_frequency_dependent(&def) {
        let frame = LoadFrame::from_angle(load_angle);
        let load = def.needs_load().then_some(load_n);
        let pts = def.operating_points(speeds, load, &frame)?;
        return coefficient_table(def.name(), &pts);
    }
    let freqs = match whirl {
        Some(w) => w.to_vec(),
        None => default_whirl_frequencies(speeds),
    };
    whirl_table(&def, load_n, load_angle, speeds, &freqs)
}

/// The frequency-dependent table of a definition ([`table_for_rotor_whirl`]); errors for the
/// types that have none.
pub fn whirl_table(
    def: &file::BearingDef,
    load_n: f64,
    load_angle: f64,
    speeds: &[f64],
    freqs: &[f64],
) -> Result<CoefficientTable, BearingError> {
    use file::BearingDef;
    use num_complex::Complex64 as C;
    use rayon::prelude::*;
    let name = def.name();
    if let Some(w) = freqs.iter().find(|w| !(w.is_finite() && **w >= 0.0)) {
        return Err(BearingError::invalid(
            "whirl",
            format!("{w} rad/s must be a finite whirl frequency >= 0"),
        ));
    }
    let top = freqs
        .iter()
        .chain(speeds)
        .fold(0.0f64, |a, w| a.max(w.abs()));
    let delta = 1e-6 * top.max(1e-3);
    // 12 coefficients from the complex 2×2 dynamic stiffness Z (without the mass part) at ω,
    // the damping at ω = 0 from Z(δ)
    let row = |z: &dyn Fn(f64) -> [[C; 2]; 2], m: [[f64; 2]; 2], w: f64| -> [f64; 12] {
        let z0 = z(w);
        let (zc, wc) = if w > 0.0 { (z0, w) } else { (z(delta), delta) };
        let mut co = Coefficients::default();
        for i in 0..2 {
            for j in 0..2 {
                co.k[i][j] = z0[i][j].re + w * w * m[i][j];
                co.c[i][j] = zc[i][j].im / wc;
                co.m[i][j] = m[i][j];
            }
        }
        co.to_array()
    };
    let table = |speeds: Option<Vec<f64>>, freqs: Vec<f64>, values: Vec<Vec<[f64; 12]>>| {
        CoefficientTable::with_frequencies(
            name,
            speeds,
            freqs,
            &values,
            Method::Pchip,
            Extrapolation::Hold,
        )
        .map_err(|e| BearingError::invalid("whirl", e.to_string()))
    };
    match def {
        BearingDef::Magnetic { bearing, .. } => {
            bearing.check_levitation()?;
            let mut fs = freqs.to_vec();
            if fs.first() == Some(&0.0) && bearing.coefficients_at(0.0).is_err() && fs.len() > 1 {
                fs[0] = fs[1] / 10.0;
            }
            let values = fs
                .iter()
                .map(|w| {
                    let c = bearing.coefficients_at(*w)?;
                    Ok(Coefficients::isotropic(c.stiffness_n_m, c.damping_n_s_m).to_array())
                })
                .collect::<Result<Vec<_>, BearingError>>()?;
            table(None, fs, vec![values])
        }
        BearingDef::Seal { .. } | BearingDef::Labyrinth { .. } => {
            let values = speeds
                .par_iter()
                .map(|&om| {
                    let mut whirls = Vec::with_capacity(2 * freqs.len() + 2);
                    for w in freqs.iter().chain([&delta]) {
                        whirls.push(*w);
                        whirls.push(-*w);
                    }
                    // the liquid seal's fitted added mass is kept as M; a gas labyrinth has
                    // none
                    let (m, hs) = match def {
                        BearingDef::Seal { seal, .. } => {
                            let [_, _, m] = seal.coefficients(om)?.matrices();
                            (m, seal.impedances(om, &whirls)?)
                        }
                        BearingDef::Labyrinth { seal, .. } => {
                            ([[0.0; 2]; 2], seal.impedances(om, &whirls)?)
                        }
                        _ => {
                            return Err(BearingError::invalid("whirl", "not a seal"));
                        }
                    };
                    let h = |w: f64| -> [[C; 2]; 2] {
                        let k = whirls.iter().position(|x| *x == w).expect("tabulated");
                        let hf = C::new(hs[k].direct_n_m, hs[k].quadrature_n_m);
                        let hb = C::new(hs[k + 1].direct_n_m, -hs[k + 1].quadrature_n_m);
                        let zd = (hf + hb) / 2.0;
                        let zc = C::new(0.0, 1.0) * (hf - hb) / 2.0;
                        [[zd, zc], [-zc, zd]]
                    };
                    Ok(freqs.iter().map(|w| row(&h, m, *w)).collect())
                })
                .collect::<Result<Vec<Vec<[f64; 12]>>, BearingError>>()?;
            table(Some(speeds.to_vec()), freqs.to_vec(), values)
        }
        BearingDef::TiltingPad { bearing, .. } => {
            let frame = LoadFrame::from_angle(load_angle);
            let values = speeds
                .par_iter()
                .map(|&om| {
                    let op = bearing.operating_point(load_n, om, &frame)?;
                    let pc = op.pad_coefficients.ok_or_else(|| {
                        BearingError::invalid("pads", "no pad coefficients at this speed")
                    })?;
                    let z = |w: f64| -> [[C; 2]; 2] { pc.reduced(w) };
                    Ok(freqs.iter().map(|w| row(&z, [[0.0; 2]; 2], *w)).collect())
                })
                .collect::<Result<Vec<Vec<[f64; 12]>>, BearingError>>()?;
            table(Some(speeds.to_vec()), freqs.to_vec(), values)
        }
        _ => Err(BearingError::invalid(
            "whirl",
            format!(
                "the coefficients of {} do not depend on the whirl frequency",
                with_article(def.kind())
            ),
        )),
    }
}

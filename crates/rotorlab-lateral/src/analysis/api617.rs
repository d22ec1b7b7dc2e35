//! The API 617 / API RP 684 lateral analysis of a rotor model: for each forward critical
//! speed in the analysis range, the API unbalance placed at the mode's antinodes, the damped
//! unbalance response, the amplification factor (half-power), required and actual separation
//! margins, the vibration limit and scale factor, and the close-clearance check; then the
//! Level I stability screen (anticipated cross-coupling `Q_A`, the `Q` sweep to `Q_0`, the
//! critical speed ratio region) and the log decrement of the complete model at the maximum
//! continuous speed.
//!
//! The criteria (formulas, limits, edition) are in `rotorlab_standards::api617`; this module
//! applies them to a model. Choices the standard leaves to the analyst are stated on each item
//! and in docs/api617.md.

use super::campbell::{CampbellOptions, campbell};
use super::modal::{ModalOptions, modal};
use super::response::{Amplitude, Unbalance, UnbalanceOptions, unbalance_response};
use super::solve::Method;
use super::stability::{CrossCouplingSweep, Placement, cross_coupling_sweep};
use super::statics::{StaticOptions, static_analysis};
use super::whirl::Whirl;
use crate::error::LateralError;
use crate::model::{Connection, ConnectionKind, Machine, RotorModel};
use faer::c64;
use rotorlab_core::Warning;
use rotorlab_core::coeff::{CoefficientModel, Coefficients};
use rotorlab_core::roots::brent;
use rotorlab_core::units::rad_s_to_rpm;
use rotorlab_standards::api617 as api;
use serde::Serialize;
use std::f64::consts::PI;

/// Stiffness standing in for rigid supports in the critical speed ratio, N/m.
pub const RIGID_SUPPORT_STIFFNESS: f64 = 1e11;

/// Standard gravity used to turn journal reactions into the weight W (kg).
const G: f64 = 9.80665;

/// Settings of an API 617 lateral analysis.
#[derive(Debug, Clone)]
pub struct Api617Options {
    /// minimum operating speed, rad/s
    pub min_speed: f64,
    /// maximum continuous speed (MCS), rad/s
    pub mcs: f64,
    /// trip speed, rad/s (≥ MCS)
    pub trip: f64,
    /// machine kind (B of the stage formula)
    pub machine: Machine,
    /// average gas density for the CSR screen, kg/m³
    pub gas_density: Option<f64>,
    /// response speeds, rad/s (default 0 to 125 % of trip speed, 401 points)
    pub speeds: Option<Vec<f64>>,
    /// at most this many forward critical speeds are checked, lowest first
    pub max_modes: usize,
    /// eigen-solver
    pub method: Method,
}

impl Api617Options {
    /// Settings from the model's `[design]`: min speed and MCS are required, the trip speed
    /// defaults to the MCS.
    pub fn from_model(model: &RotorModel) -> Result<Self, LateralError> {
        let d = &model.design;
        let need = |v: Option<f64>, what: &str| {
            v.ok_or_else(|| {
                LateralError::invalid(
                    format!("design.{what}"),
                    format!(
                        "the API 617 analysis needs the {} in [design] (e.g. {what} = \"10000 rpm\")",
                        what.replace('_', " ")
                    ),
                )
            })
        };
        let min_speed = need(d.min_speed, "min_speed")?;
        let mcs = need(d.max_continuous_speed, "max_continuous_speed")?;
        Ok(Api617Options {
            min_speed,
            mcs,
            trip: d.trip_speed.unwrap_or(mcs),
            machine: d.machine,
            gas_density: d.gas_density,
            speeds: None,
            max_modes: 3,
            method: Method::Auto,
        })
    }
}

/// One applied unbalance of an API case.
#[derive(Debug, Clone, Serialize)]
pub struct ApiUnbalance {
    /// shaft node
    pub node: usize,
    /// axial position, m
    pub z_m: f64,
    /// the weight W behind it, kg (journal load, sum of journal loads, or overhung mass)
    pub w_kg: f64,
    /// what W is
    pub w_basis: String,
    /// applied unbalance (2 × 6350 W/N), g·mm
    pub magnitude_g_mm: f64,
    /// angle, deg
    pub angle_deg: f64,
}

/// The close-clearance check at one location.
#[derive(Debug, Clone, Serialize)]
pub struct ClearanceCheck {
    /// name
    pub name: String,
    /// node
    pub node: usize,
    /// axial position, m
    pub z_m: f64,
    /// minimum diametral clearance, µm
    pub clearance_um: f64,
    /// 75 % of it, µm
    pub limit_um: f64,
    /// largest orbit major axis (pk-pk) from 0 to trip speed, times the scale factor, µm
    pub scaled_major_um: f64,
    /// speed of that largest orbit, rpm
    pub at_rpm: f64,
    /// scaled major axis below the limit
    pub pass: bool,
}

/// One unbalance case: a forward critical speed and the response to its API unbalance.
#[derive(Debug, Clone, Serialize)]
pub struct ApiCase {
    /// case number (1-based, ascending critical speed)
    pub case: usize,
    /// critical speed from the Campbell analysis, rpm: a forward (or mixed / straight-line)
    /// one, or a backward one whose mode the unbalance excites (a response peak of its own)
    pub critical_speed_rpm: f64,
    /// whirl of the critical's mode (`null`: straight-line orbit, e.g. a split critical on
    /// anisotropic supports without gyroscopics)
    pub whirl: Option<Whirl>,
    /// the bearing reading whose peak gives the amplification factor: the orbit major axis, or
    /// the x or y probe when no bearing's major axis peaks near this critical (`null`: no peak)
    pub peak_curve: Option<PeakCurve>,
    /// mode shape at the critical: "translatory" (one antinode sign) or "conical" (two lobes
    /// of opposite sign)
    pub shape: String,
    /// unbalances applied
    pub unbalances: Vec<ApiUnbalance>,
    /// probe (bearing node) whose response peak defines the amplification factor
    pub probe_node: Option<usize>,
    /// speed of the response peak (half-power refinement), rpm
    pub peak_speed_rpm: Option<f64>,
    /// peak orbit major axis at the probe, µm pk-pk
    pub peak_um: Option<f64>,
    /// lower and upper half-power speeds, rpm
    pub half_power_rpm: Option<[f64; 2]>,
    /// amplification factor (`None`: no peak with half-power points: critically damped)
    pub amplification_factor: Option<f64>,
    /// required separation margin, % (`None`: AF < 2.5 or no peak, none required)
    pub required_margin_pct: Option<f64>,
    /// where the peak lies relative to the operating range
    pub side: Option<api::Side>,
    /// actual separation margin, %
    pub actual_margin_pct: Option<f64>,
    /// separation margin met (true when none is required; false when the peak is not
    /// resolved)
    pub margin_pass: bool,
    /// this mode's response peak was found within ±20 % of its critical speed (false: the
    /// case is not assessed, warning `api617_peak_not_resolved`)
    pub peak_resolved: bool,
    /// largest probe major axis inside the operating range (A1), µm pk-pk
    pub a1_um: f64,
    /// vibration limit A_vl met by A1
    pub vibration_pass: bool,
    /// scale factor S_cc = A_vl/A1 (bounded to [0.5, 6])
    pub scale_factor: f64,
    /// close-clearance checks
    pub clearances: Vec<ClearanceCheck>,
    /// response speeds, rpm
    pub speeds_rpm: Vec<f64>,
    /// orbit major axis at each bearing node per speed, µm pk-pk: `(node, values)`
    pub probe_major_um: Vec<(usize, Vec<f64>)>,
}

/// A bearing reading the amplification factor is taken from (µm pk-pk).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum PeakCurve {
    /// the orbit major axis (the most any probe pair sees)
    MajorAxis,
    /// the x (horizontal) probe
    X,
    /// the y (vertical) probe
    Y,
}

impl PeakCurve {
    /// The reading at speed index `k` of a node's response, µm pk-pk.
    fn reading(self, n: &super::response::NodeResponse, k: usize) -> f64 {
        let abs = |v: [f64; 2]| c64::new(v[0], v[1]).norm();
        2e6 * match self {
            PeakCurve::MajorAxis => n.major_m[k],
            PeakCurve::X => abs(n.x[k]),
            PeakCurve::Y => abs(n.y[k]),
        }
    }

    /// name as in the JSON
    pub fn as_str(self) -> &'static str {
        match self {
            PeakCurve::MajorAxis => "major_axis",
            PeakCurve::X => "x",
            PeakCurve::Y => "y",
        }
    }
}

/// A journal's static load.
#[derive(Debug, Clone, Serialize)]
pub struct JournalLoad {
    /// bearing name
    pub bearing: String,
    /// shaft node
    pub node: usize,
    /// load, N
    pub load_n: f64,
    /// load / g, kg
    pub w_kg: f64,
}

/// One stage's anticipated cross-coupling.
#[derive(Debug, Clone, Serialize)]
pub struct StageQ {
    /// name
    pub name: String,
    /// node
    pub node: usize,
    /// q, N/m
    pub q_n_m: f64,
}

/// The Level I stability screen.
#[derive(Debug, Clone, Serialize)]
pub struct LevelOne {
    /// stage contributions
    pub stages: Vec<StageQ>,
    /// anticipated cross-coupling Q_A, N/m
    pub qa_n_m: f64,
    /// where the swept Q is applied
    pub placement: Vec<Placement>,
    /// "mid-span" or "impellers (overhung)"
    pub placement_rule: String,
    /// the sweep 0 … 10 Q_A at MCS, seals and cross-coupling removed
    pub sweep: CrossCouplingSweep,
    /// first critical speed on rigid supports, rpm
    pub rigid_critical_rpm: Option<f64>,
    /// critical speed ratio MCS / rigid-support critical
    pub csr: Option<f64>,
    /// average gas density used, kg/m³
    pub gas_density_kg_m3: Option<f64>,
    /// the criteria
    pub criteria: api::LevelOneCriteria,
}

/// Log decrement of the complete model (its own seals and cross-coupling) at MCS.
#[derive(Debug, Clone, Serialize)]
pub struct CompleteModelStability {
    /// mode (1-based, ascending frequency at MCS)
    pub mode: usize,
    /// damped natural frequency, Hz
    pub frequency_hz: f64,
    /// whirl
    pub whirl: Option<Whirl>,
    /// log decrement
    pub log_dec: Option<f64>,
    /// log decrement ≥ 0.1
    pub pass: bool,
}

/// Result of an API 617 lateral analysis.
#[derive(Debug, Clone, Serialize)]
pub struct Api617Result {
    /// standards and editions applied
    pub edition: &'static str,
    /// model name
    pub model: String,
    /// machine kind
    pub machine: Machine,
    /// minimum operating speed, rpm
    pub min_speed_rpm: f64,
    /// maximum continuous speed, rpm
    pub mcs_rpm: f64,
    /// trip speed, rpm
    pub trip_rpm: f64,
    /// journal static loads (model supports, gravity −y)
    pub journals: Vec<JournalLoad>,
    /// vibration limit A_vl, µm pk-pk
    pub avl_um: f64,
    /// unbalance cases
    pub cases: Vec<ApiCase>,
    /// backward critical speeds (rpm) below 125 % of trip whose mode the unbalance does not
    /// excite (no response peak of their own at any bearing): no case
    pub backward_not_excited_rpm: Vec<f64>,
    /// Level I screen (when the model has [[design.stages]])
    pub level1: Option<LevelOne>,
    /// first forward mode of the complete model at MCS
    pub complete_model: Option<CompleteModelStability>,
    /// `verdict == "pass"`: every check was made and passed and no Level II analysis is
    /// required (false when something could not be assessed)
    pub pass: bool,
    /// "pass", "fail" or "not_assessed" (a check could not be made: see `not_assessed`)
    pub verdict: &'static str,
    /// why the analysis could not assess the rotor (empty when it could)
    pub not_assessed: Vec<String>,
    /// warnings
    pub warnings: Vec<Warning>,
}

impl Api617Result {
    /// `backward_not_excited_rpm` as text, e.g. "5665, 9120" (rpm, whole numbers).
    pub fn backward_not_excited_text(&self) -> String {
        self.backward_not_excited_rpm
            .iter()
            .map(|n| format!("{n:.0}"))
            .collect::<Vec<_>>()
            .join(", ")
    }
}

fn std_err(field: &str, e: rotorlab_standards::StandardsError) -> LateralError {
    LateralError::invalid(field, e.to_string())
}

/// Signed deflection of a mode shape along the plane of its largest orbit.
fn signed_shape(shape: &[super::modal::NodeShape], n_shaft: usize) -> Vec<f64> {
    let shaft: Vec<&super::modal::NodeShape> = shape.iter().filter(|s| s.node < n_shaft).collect();
    let Some(k) =
        (0..shaft.len()).max_by(|a, b| shaft[*a].orbit.major.total_cmp(&shaft[*b].orbit.major))
    else {
        return Vec::new();
    };
    let th = shaft[k].orbit.inclination;
    let (c, s) = (th.cos(), th.sin());
    let proj =
        |n: &super::modal::NodeShape| c64::new(n.x[0], n.x[1]) * c + c64::new(n.y[0], n.y[1]) * s;
    let r = proj(shaft[k]);
    let rn = if r.norm() > 0.0 {
        r.conj() / r.norm()
    } else {
        c64::new(1.0, 0.0)
    };
    shaft.iter().map(|n| (proj(n) * rn).re).collect()
}

/// The mass outboard of `z_b` (towards `left` or right), kg: shaft elements (by the fraction
/// of their length outside), disks and point masses.
fn overhung_mass(model: &RotorModel, z_b: f64, left: bool) -> f64 {
    let out = |z: f64| if left { z < z_b } else { z > z_b };
    let mut m = 0.0;
    for e in &model.elements {
        let (a, b) = (model.nodes_z[e.left], model.nodes_z[e.left + 1]);
        let frac = if left {
            ((z_b.min(b) - a) / (b - a)).clamp(0.0, 1.0)
        } else {
            ((b - z_b.max(a)) / (b - a)).clamp(0.0, 1.0)
        };
        m += frac * e.mass();
    }
    m += model
        .disks
        .iter()
        .filter(|d| out(model.nodes_z[d.node]))
        .map(|d| d.mass)
        .sum::<f64>();
    m += model
        .point_masses
        .iter()
        .filter(|p| model.is_shaft_node(p.node) && out(model.nodes_z[p.node]))
        .map(|p| 0.5 * (p.mass.0 + p.mass.1))
        .sum::<f64>();
    m
}

/// Whether a connection has direct stiffness (at zero speed or in its table).
fn is_stiff(c: &Connection) -> bool {
    let speeds = match &c.coefficients {
        CoefficientModel::Table(t) => t.speeds().to_vec(),
        CoefficientModel::Constant(_) => vec![0.0],
    };
    speeds.iter().any(|s| {
        c.coefficients
            .at(*s)
            .map(|(k, _)| k.k[0][0] > 0.0 || k.k[1][1] > 0.0)
            .unwrap_or(true)
    })
}

/// The model without seals and cross-coupling elements (API Level I).
fn without_destabilizing(model: &RotorModel) -> RotorModel {
    let mut m = model.clone();
    m.connections
        .retain(|c| !matches!(c.kind, ConnectionKind::Seal | ConnectionKind::CrossCoupling));
    m.damping.internal = None;
    m
}

/// The model on rigid supports: bearings grounded with an isotropic stiffness
/// [`RIGID_SUPPORT_STIFFNESS`], no damping; bearings without direct stiffness (pure dampers),
/// seals and cross-coupling removed.
fn on_rigid_supports(model: &RotorModel) -> RotorModel {
    let mut m = without_destabilizing(model);
    let rigid = Coefficients {
        k: [
            [RIGID_SUPPORT_STIFFNESS, 0.0],
            [0.0, RIGID_SUPPORT_STIFFNESS],
        ],
        ..Default::default()
    };
    let mut conns: Vec<Connection> = Vec::new();
    for c in &m.connections {
        if c.kind == ConnectionKind::Bearing && model.is_shaft_node(c.node) {
            // a pure damper (no direct stiffness) is no support: leave it out
            if !is_stiff(c) {
                continue;
            }
            conns.push(Connection {
                to: None,
                coefficients: CoefficientModel::Constant(rigid),
                ..c.clone()
            });
        } else if c.kind == ConnectionKind::Support {
            conns.push(c.clone());
        }
    }
    m.connections = conns;
    m
}

/// Maximum of `f` on `[a, b]` by golden-section search (a unimodal bracket; to 1e-10 of `b`),
/// returning the best point evaluated.
fn golden_max<F>(mut f: F, a: f64, b: f64) -> Result<(f64, f64), rotorlab_core::CoreError>
where
    F: FnMut(f64) -> Result<f64, rotorlab_core::CoreError>,
{
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let (mut a, mut b) = (a, b);
    let mut c = b - g * (b - a);
    let mut d = a + g * (b - a);
    let (mut fc, mut fd) = (f(c)?, f(d)?);
    let tol = 1e-10 * b.abs().max(1.0);
    for _ in 0..80 {
        if (b - a).abs() <= tol {
            break;
        }
        if fc > fd {
            b = d;
            d = c;
            fd = fc;
            c = b - g * (b - a);
            fc = f(c)?;
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + g * (b - a);
            fd = f(d)?;
        }
    }
    Ok(if fc > fd { (c, fc) } else { (d, fd) })
}

fn linspace(a: f64, b: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| a + (b - a) * i as f64 / (n - 1) as f64)
        .collect()
}

/// Run the API 617 lateral analysis.
pub fn api617(model: &RotorModel, opts: &Api617Options) -> Result<Api617Result, LateralError> {
    let mut warnings: Vec<Warning> = Vec::new();
    for (v, f) in [
        (opts.min_speed, "min_speed"),
        (opts.mcs, "max_continuous_speed"),
        (opts.trip, "trip_speed"),
    ] {
        if !(v.is_finite() && v > 0.0) {
            return Err(LateralError::invalid(
                format!("design.{f}"),
                format!("{v} rad/s must be a finite speed > 0"),
            ));
        }
    }
    if opts.mcs < opts.min_speed || opts.trip < opts.mcs {
        return Err(LateralError::invalid(
            "design",
            format!(
                "speeds must satisfy min_speed <= MCS <= trip speed, got {:.1}, {:.1}, {:.1} rpm",
                rad_s_to_rpm(opts.min_speed),
                rad_s_to_rpm(opts.mcs),
                rad_s_to_rpm(opts.trip)
            ),
        ));
    }
    let (min_rpm, mcs_rpm, trip_rpm) = (
        rad_s_to_rpm(opts.min_speed),
        rad_s_to_rpm(opts.mcs),
        rad_s_to_rpm(opts.trip),
    );
    let speeds = opts
        .speeds
        .clone()
        .unwrap_or_else(|| linspace(0.0, 1.25 * opts.trip, 401));
    // the supporting bearings: probes sit there and they carry the journal loads (a pure
    // damper without direct stiffness is not one)
    let bearings: Vec<&Connection> = model
        .connections
        .iter()
        .filter(|c| c.kind == ConnectionKind::Bearing && model.is_shaft_node(c.node))
        .filter(|c| is_stiff(c))
        .collect();
    if bearings.len() < 2 {
        return Err(LateralError::invalid(
            "bearings",
            "the API 617 analysis needs at least two bearings on the shaft",
        ));
    }
    let (zb_min, zb_max) = bearings
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |a, b| {
            let z = model.nodes_z[b.node];
            (a.0.min(z), a.1.max(z))
        });
    // 1. journal loads: the rotor's weight on its bearings. Seals and cross-couplings are
    // left out: their stiffness is a dynamic coefficient at the operating pressure, not a
    // support of the rotor at rest (QA: in ROSS's compressor example the seals took 55 % of
    // the weight and the API unbalance came out that much low)
    let mut on_bearings = model.clone();
    on_bearings
        .connections
        .retain(|c| matches!(c.kind, ConnectionKind::Bearing | ConnectionKind::Support));
    let st = static_analysis(&on_bearings, &StaticOptions::default())?;
    warnings.extend(st.warnings.iter().cloned());
    let journals: Vec<JournalLoad> = st
        .bearings
        .iter()
        .filter(|b| {
            b.kind == ConnectionKind::Bearing
                && bearings
                    .iter()
                    .any(|c| c.name == b.name && c.node == b.node)
        })
        .map(|b| JournalLoad {
            bearing: b.name.clone(),
            node: b.node,
            load_n: b.load_n,
            w_kg: b.load_n / G,
        })
        .collect();
    let w_total: f64 = journals.iter().map(|j| j.w_kg).sum();
    let avl = api::vibration_limit_um(mcs_rpm).map_err(|e| std_err("design", e))?;
    // 2. forward critical speeds over the response range
    let cb_speeds = linspace(0.0, 1.25 * opts.trip, 41);
    let cb = campbell(
        model,
        &cb_speeds,
        &CampbellOptions {
            n_modes: (2 * opts.max_modes + 2).max(6),
            orders: vec![1.0],
            method: opts.method,
            parallel: true,
            progress: None,
        },
    )?;
    warnings.extend(cb.warnings.iter().cloned());
    // the forward (and mixed or straight-line) criticals, lowest `max_modes`, and as many
    // backward ones: a backward critical whose mode the unbalance excites (anisotropic
    // supports make its orbit elliptical) has a response peak of its own and is a case too
    let crit_of = |backward: bool| -> Vec<(f64, Option<Whirl>)> {
        let mut v: Vec<(f64, Option<Whirl>)> = cb
            .critical_speeds
            .iter()
            .filter(|c| (c.whirl == Some(Whirl::Backward)) == backward && c.speed_rad_s > 0.0)
            .map(|c| (c.speed_rad_s, c.whirl))
            .collect();
        v.sort_by(|a, b| a.0.total_cmp(&b.0));
        v.dedup_by(|a, b| (a.0 - b.0).abs() < 1e-6 * b.0.abs());
        v.truncate(opts.max_modes);
        v
    };
    let forward_criticals = crit_of(false);
    let mut criticals = forward_criticals.clone();
    criticals.extend(crit_of(true));
    criticals.sort_by(|a, b| a.0.total_cmp(&b.0));
    // every critical speed of the Campbell analysis, rpm: a backward case's peak must be
    // nearer its own critical than any other
    let all_crit_rpm: Vec<f64> = cb
        .critical_speeds
        .iter()
        .filter(|c| c.speed_rad_s > 0.0)
        .map(|c| c.speed_rpm)
        .collect();
    let mut backward_not_excited = Vec::new();
    if forward_criticals.is_empty() {
        warnings.push(Warning::new(
            "api617_no_critical",
            format!(
                "no forward critical speed below 125 % of trip speed ({:.0} rpm): no unbalance case to run",
                1.25 * trip_rpm
            ),
        ));
    }
    let probe_nodes: Vec<usize> = {
        let mut v: Vec<usize> = bearings.iter().map(|b| b.node).collect();
        v.sort_unstable();
        v.dedup();
        v
    };
    let mut report_nodes = probe_nodes.clone();
    report_nodes.extend(model.design.clearances.iter().map(|c| c.node));
    report_nodes.sort_unstable();
    report_nodes.dedup();
    let n_shaft = model.n_shaft_nodes();
    let mut cases = Vec::new();
    for (ck, &(wc, crit_whirl)) in criticals.iter().enumerate() {
        let backward = crit_whirl == Some(Whirl::Backward);
        // case number: a backward critical the unbalance does not excite makes no case
        let ci = cases.len();
        // 3. the mode at its critical speed and where to put the unbalance
        let mr = modal(
            model,
            wc,
            &ModalOptions {
                n_modes: 2 * (ck + 4),
                method: opts.method,
                ..Default::default()
            },
        )?;
        let mode = mr
            .modes
            .iter()
            .filter(|m| {
                m.category.is_oscillatory() && (m.whirl == Some(Whirl::Backward)) == backward
            })
            .min_by(|a, b| {
                (a.damped_frequency_rad_s - wc)
                    .abs()
                    .total_cmp(&(b.damped_frequency_rad_s - wc).abs())
            });
        let Some(mode) = mode else { continue };
        let d = signed_shape(&mode.shape, n_shaft);
        let (ka, da) = d
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
            .map(|(k, v)| (k, *v))
            .unwrap_or((0, 0.0));
        let opposite = d
            .iter()
            .enumerate()
            .filter(|(_, v)| v.signum() != da.signum() && v.abs() >= 0.5 * da.abs())
            .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
            .map(|(k, _)| k);
        let mut nodes = vec![(ka, 0.0)];
        if let Some(kb) = opposite {
            nodes.push((kb, 180.0));
        }
        let conical = nodes.len() == 2;
        let mut unbalances = Vec::new();
        for &(n, ang) in &nodes {
            let z = model.nodes_z[n];
            let (w, basis) = if z < zb_min || z > zb_max {
                (
                    overhung_mass(model, if z < zb_min { zb_min } else { zb_max }, z < zb_min),
                    "overhung mass outboard of the bearing".to_string(),
                )
            } else if conical {
                let j = journals
                    .iter()
                    .min_by(|a, b| {
                        (model.nodes_z[a.node] - z)
                            .abs()
                            .total_cmp(&(model.nodes_z[b.node] - z).abs())
                    })
                    .expect("two bearings");
                (j.w_kg, format!("static load of '{}'", j.bearing))
            } else {
                (w_total, "sum of the journal static loads".to_string())
            };
            let u = 2.0 * api::unbalance_g_mm(w, mcs_rpm).map_err(|e| std_err("design", e))?;
            unbalances.push(ApiUnbalance {
                node: n,
                z_m: z,
                w_kg: w,
                w_basis: basis,
                magnitude_g_mm: u,
                angle_deg: ang,
            });
        }
        // 4. the response: the requested speeds, the operating-range limits and the trip speed
        // exactly, and a local sweep over ±20 % of the critical fine enough to hold about 10
        // samples in the half-power band (from the mode's log decrement); the peak and the
        // half-power crossings are then refined on the response itself (golden section, Brent)
        let zeta = mode
            .log_dec
            .filter(|d| d.is_finite() && *d > 0.0)
            .map(|d| d / (4.0 * PI * PI + d * d).sqrt())
            .unwrap_or(0.0);
        let coarse_step = speeds
            .windows(2)
            .map(|w| w[1] - w[0])
            .fold(0.0, f64::max)
            .max(1e-9 * wc);
        let band = 2.0 * zeta * wc;
        let n_local = if band > 0.0 {
            ((0.4 * wc / (band / 10.0).min(coarse_step)).ceil() as usize + 1).clamp(41, 1601)
        } else {
            1601
        };
        let mut all: Vec<f64> = speeds.clone();
        all.extend([opts.min_speed, opts.mcs, opts.trip]);
        all.extend(linspace(0.8 * wc, 1.2 * wc, n_local));
        all.sort_by(|a, b| a.total_cmp(b));
        all.dedup_by(|a, b| (*a - *b).abs() <= 1e-9 * b.abs().max(1.0));
        let uopts = UnbalanceOptions {
            unbalances: unbalances
                .iter()
                .map(|u| Unbalance {
                    node: u.node,
                    magnitude: u.magnitude_g_mm * 1e-6,
                    angle: u.angle_deg.to_radians(),
                })
                .collect(),
            nodes: Some(report_nodes.clone()),
            amplitude: Amplitude::PeakPeak,
            parallel: true,
            // Level I and the modes' log decrements assess stability; the refinement below
            // calls the response at single speeds many times (0.30 s → 1.53 s with the check)
            skip_stability_check: true,
            ..Default::default()
        };
        let r = unbalance_response(model, &all, &uopts)?;
        warnings.extend(r.warnings.iter().cloned());
        let single = UnbalanceOptions {
            parallel: false,
            nodes: None,
            ..uopts.clone()
        };
        // a reading (µm pk-pk) of one node at one speed (rad/s)
        let at_curve = |node: usize,
                        curve: PeakCurve,
                        w: f64|
         -> Result<f64, rotorlab_core::CoreError> {
            let rr = unbalance_response(
                model,
                &[w],
                &UnbalanceOptions {
                    nodes: Some(vec![node]),
                    ..single.clone()
                },
            )
            .map_err(|e| rotorlab_core::CoreError::invalid("response refinement", e.to_string()))?;
            Ok(curve.reading(&rr.nodes[0], 0))
        };
        let at = |node: usize, w: f64| at_curve(node, PeakCurve::MajorAxis, w);
        let curve_pp = |node: usize, curve: PeakCurve| -> Vec<f64> {
            r.nodes
                .iter()
                .find(|n| n.node == node)
                .map(|n| (0..n.major_m.len()).map(|k| curve.reading(n, k)).collect())
                .unwrap_or_default()
        };
        let major_pp = |node: usize| curve_pp(node, PeakCurve::MajorAxis);
        let rpm: Vec<f64> = r.speeds_rpm.clone();
        let crit_rpm = rad_s_to_rpm(wc);
        let to_w = |n: f64| n * PI / 30.0;
        // the case's own peak: at each probe the local maximum nearest the critical speed
        // (within ±20 %; a larger peak of another mode in the window is not this case's), then
        // the probe whose peak is largest among those nearest the critical. The orbit major
        // axis first; when no bearing's major axis has such a peak (a split critical whose
        // direction is stiff at the bearings, hidden under the other direction's larger
        // orbit), the x and y probe readings. A backward case's peak must also lie nearer its
        // own critical than any other critical speed.
        let own = |k: usize| -> bool {
            (rpm[k] - crit_rpm).abs() <= 0.2 * crit_rpm
                && (!backward
                    || all_crit_rpm
                        .iter()
                        .filter(|c| (**c - crit_rpm).abs() > 1e-9 * crit_rpm)
                        .all(|c| (rpm[k] - crit_rpm).abs() < (rpm[k] - c).abs()))
        };
        let mut chosen: Option<(usize, PeakCurve, usize, f64)> = None;
        for curves in [
            &[PeakCurve::MajorAxis][..],
            &[PeakCurve::X, PeakCurve::Y][..],
        ] {
            let mut cands: Vec<(usize, PeakCurve, usize, f64)> = Vec::new();
            for &p in &probe_nodes {
                for &curve in curves {
                    let a = curve_pp(p, curve);
                    let near = (1..a.len().saturating_sub(1))
                        .filter(|&k| a[k] >= a[k - 1] && a[k] >= a[k + 1] && a[k] > 0.0 && own(k))
                        .min_by(|x, y| {
                            (rpm[*x] - crit_rpm)
                                .abs()
                                .total_cmp(&(rpm[*y] - crit_rpm).abs())
                        });
                    if let Some(k) = near {
                        cands.push((p, curve, k, a[k]));
                    }
                }
            }
            let dmin = cands
                .iter()
                .map(|c| (rpm[c.2] - crit_rpm).abs())
                .fold(f64::INFINITY, f64::min);
            chosen = cands
                .iter()
                .filter(|c| (rpm[c.2] - crit_rpm).abs() <= dmin + 0.01 * crit_rpm)
                .max_by(|x, y| x.3.total_cmp(&y.3))
                .copied();
            if chosen.is_some() {
                break;
            }
        }
        if backward && chosen.is_none() {
            backward_not_excited.push(crit_rpm);
            continue;
        }
        let peak_resolved = chosen.is_some();
        let mut refined: Option<api::HalfPower> = None;
        if let Some((p, curve, k, _)) = chosen {
            let a = curve_pp(p, curve);
            if let Some(h) = api::half_power(&rpm, &a, k) {
                // the peak: golden section on the response between the neighbouring samples
                let (xp, yp) = golden_max(
                    |w| at_curve(p, curve, w),
                    to_w(rpm[k - 1]),
                    to_w(rpm[k + 1]),
                )
                .map_err(|e| LateralError::analysis("API response peak", e))?;
                let (xp, yp) = if yp >= a[k] {
                    (rad_s_to_rpm(xp), yp)
                } else {
                    (rpm[k], a[k])
                };
                let half = yp / std::f64::consts::SQRT_2;
                // the half-power crossings: the samples that bracket peak/√2, then Brent
                let lo = (0..k).rev().find(|&i| a[i] <= half);
                let hi = (k + 1..a.len()).find(|&i| a[i] <= half);
                if let (Some(i), Some(j)) = (lo, hi) {
                    let mut f = |w: f64| at_curve(p, curve, w).map(|v| v - half);
                    let tol = 1e-9 * wc;
                    let n1 = brent(
                        &mut f,
                        to_w(rpm[i]),
                        to_w(rpm[i + 1]),
                        a[i] - half,
                        a[i + 1] - half,
                        tol,
                        80,
                    );
                    let n2 = brent(
                        &mut f,
                        to_w(rpm[j - 1]),
                        to_w(rpm[j]),
                        a[j - 1] - half,
                        a[j] - half,
                        tol,
                        80,
                    );
                    if let (Ok(n1), Ok(n2)) = (n1, n2) {
                        let (n1, n2) = (rad_s_to_rpm(n1.x), rad_s_to_rpm(n2.x));
                        if n2 > n1 {
                            refined = Some(api::HalfPower {
                                peak_speed: xp,
                                peak_amplitude: yp,
                                n1,
                                n2,
                                af: xp / (n2 - n1),
                            });
                        }
                    }
                }
                if refined.is_none() {
                    refined = Some(h);
                }
            }
        } else {
            warnings.push(Warning::new(
                "api617_peak_not_resolved",
                format!(
                    "case {}: no response peak of this mode within ±20 % of its critical speed {:.0} rpm (at any bearing): the case is not assessed",
                    ci + 1,
                    crit_rpm
                ),
            ));
        }
        let peak_curve = chosen.map(|c| c.1);
        let (probe_node, peak_rpm, peak_um, hp, af) = match (refined, chosen) {
            (Some(h), Some((p, _, _, _))) => (
                Some(p),
                Some(h.peak_speed),
                Some(h.peak_amplitude),
                Some([h.n1, h.n2]),
                Some(h.af),
            ),
            (None, Some((p, _, k, a))) => (Some(p), Some(rpm[k]), Some(a), None, None),
            _ => (None, None, None, None, None),
        };
        let (side, actual, required, margin_pass) = match (af, peak_rpm) {
            (Some(af), Some(nc)) => {
                let (side, actual) = api::actual_separation_margin(nc, min_rpm, mcs_rpm)
                    .map_err(|e| std_err("design", e))?;
                let req = api::required_separation_margin(af).map_err(|e| std_err("design", e))?;
                let required = req.map(|m| match side {
                    api::Side::Below => m.below_min_speed_pct,
                    _ => m.above_mcs_pct,
                });
                let pass = match (side, required) {
                    (_, None) => true,
                    (api::Side::Inside, Some(_)) => false,
                    (_, Some(req)) => actual >= req,
                };
                (Some(side), Some(actual), required, pass)
            }
            _ => (None, None, None, peak_resolved),
        };
        if af.is_none() && peak_resolved {
            warnings.push(Warning::new(
                "api617_no_half_power",
                format!(
                    "case {}: no response peak with half-power points near {:.0} rpm: treated as critically damped (no separation margin required)",
                    ci + 1,
                    crit_rpm
                ),
            ));
        }
        // the largest value of `node` over the samples `keep`, refined by golden section when
        // it is an interior local maximum of those samples
        let refined_max = |node: usize,
                           keep: &dyn Fn(f64) -> bool|
         -> Result<(f64, f64), LateralError> {
            let a = major_pp(node);
            let idx: Vec<usize> = (0..a.len()).filter(|&k| keep(rpm[k])).collect();
            let Some(&kmax) = idx.iter().max_by(|x, y| a[**x].total_cmp(&a[**y])) else {
                return Ok((0.0, 0.0));
            };
            let interior = kmax > 0
                && kmax + 1 < a.len()
                && keep(rpm[kmax - 1])
                && keep(rpm[kmax + 1])
                && a[kmax] >= a[kmax - 1]
                && a[kmax] >= a[kmax + 1];
            if interior {
                let (x, y) = golden_max(|w| at(node, w), to_w(rpm[kmax - 1]), to_w(rpm[kmax + 1]))
                    .map_err(|e| LateralError::analysis("API response maximum", e))?;
                if y > a[kmax] {
                    return Ok((rad_s_to_rpm(x), y));
                }
            }
            Ok((rpm[kmax], a[kmax]))
        };
        let in_range = |n: f64| n >= min_rpm * (1.0 - 1e-12) && n <= mcs_rpm * (1.0 + 1e-12);
        let mut a1: f64 = 0.0;
        for &p in &probe_nodes {
            a1 = a1.max(refined_max(p, &in_range)?.1);
        }
        let scc = if a1 > 0.0 {
            api::scale_factor(avl, a1).map_err(|e| std_err("design", e))?
        } else {
            6.0
        };
        let to_trip = |n: f64| n <= trip_rpm * (1.0 + 1e-12);
        let mut clearances = Vec::new();
        for c in &model.design.clearances {
            let (at_rpm, m) = refined_max(c.node, &to_trip)?;
            let limit = 0.75 * c.diametral_m * 1e6;
            clearances.push(ClearanceCheck {
                name: c.name.clone(),
                node: c.node,
                z_m: c.z_m,
                clearance_um: c.diametral_m * 1e6,
                limit_um: limit,
                scaled_major_um: m * scc,
                at_rpm,
                pass: m * scc < limit,
            });
        }
        cases.push(ApiCase {
            case: ci + 1,
            critical_speed_rpm: crit_rpm,
            whirl: crit_whirl,
            peak_curve,
            shape: if conical { "conical" } else { "translatory" }.into(),
            unbalances,
            probe_node,
            peak_speed_rpm: peak_rpm,
            peak_um,
            half_power_rpm: hp,
            amplification_factor: af,
            required_margin_pct: required,
            side,
            actual_margin_pct: actual,
            margin_pass,
            peak_resolved,
            a1_um: a1,
            vibration_pass: a1 <= avl,
            scale_factor: scc,
            clearances,
            speeds_rpm: rpm.clone(),
            probe_major_um: probe_nodes.iter().map(|p| (*p, major_pp(*p))).collect(),
        });
    }
    // 5. Level I
    let level1 = if model.design.stages.is_empty() {
        warnings.push(Warning::new(
            "api617_no_stages",
            "no [[design.stages]] in the model: the Level I stability screen is skipped",
        ));
        None
    } else {
        let b = opts.machine.api_b();
        let mut stages = Vec::new();
        for s in &model.design.stages {
            let q = api::stage_cross_coupling(
                s.power_w,
                b,
                s.diameter_m,
                s.height_m,
                mcs_rpm,
                s.density_ratio,
            )
            .map_err(|e| std_err(&format!("design.stages '{}'", s.name), e))?;
            stages.push(StageQ {
                name: s.name.clone(),
                node: s.node,
                q_n_m: q,
            });
        }
        let qa: f64 = stages.iter().map(|s| s.q_n_m).sum();
        let between = stages.iter().all(|s| {
            let z = model.nodes_z[s.node];
            z >= zb_min && z <= zb_max
        });
        let (placement, rule) = if between {
            let mid = 0.5 * (zb_min + zb_max);
            let node = (0..n_shaft)
                .min_by(|a, b| {
                    (model.nodes_z[*a] - mid)
                        .abs()
                        .total_cmp(&(model.nodes_z[*b] - mid).abs())
                })
                .unwrap_or(0);
            (
                vec![Placement { node, share: 1.0 }],
                "mid-span between the bearings".to_string(),
            )
        } else {
            (
                stages
                    .iter()
                    .map(|s| Placement {
                        node: s.node,
                        share: if qa > 0.0 {
                            s.q_n_m / qa
                        } else {
                            1.0 / stages.len() as f64
                        },
                    })
                    .collect(),
                "at the impellers (overhung rotor), shared as each stage's q".to_string(),
            )
        };
        if qa <= 0.0 {
            return Err(LateralError::invalid(
                "design.stages",
                "the anticipated cross-coupling Q_A is 0 (all stage powers are 0)",
            ));
        }
        let qs: Vec<f64> = (0..=20).map(|i| 0.5 * qa * i as f64).collect();
        let level_model = without_destabilizing(model);
        let sweep = cross_coupling_sweep(&level_model, opts.mcs, &placement, &qs, opts.method)?;
        warnings.extend(sweep.warnings.iter().cloned());
        let delta_a = sweep.log_dec[2];
        // first critical speed on rigid supports
        let rigid = on_rigid_supports(model);
        let rc = campbell(
            &rigid,
            &linspace(0.0, 4.0 * opts.mcs, 41),
            &CampbellOptions {
                n_modes: 6,
                orders: vec![1.0],
                method: opts.method,
                parallel: true,
                progress: None,
            },
        )?;
        let rigid_crit = rc
            .critical_speeds
            .iter()
            .filter(|c| c.whirl != Some(Whirl::Backward) && c.speed_rad_s > 0.0)
            .map(|c| c.speed_rpm)
            .fold(None, |a: Option<f64>, v| Some(a.map_or(v, |a| a.min(v))));
        if rigid_crit.is_none() {
            warnings.push(Warning::new(
                "api617_no_rigid_critical",
                "no critical speed on rigid supports below 4 x MCS: CSR not computed",
            ));
        }
        let csr = rigid_crit.map(|c| mcs_rpm / c);
        let region = match (csr, opts.gas_density) {
            (Some(c), Some(rho)) => {
                Some(api::csr_region(c, rho).map_err(|e| std_err("design.gas_density", e))?)
            }
            _ => None,
        };
        if opts.gas_density.is_none() {
            warnings.push(Warning::new(
                "api617_no_gas_density",
                "no design.gas_density: the CSR region criterion is not applied",
            ));
        }
        let criteria = api::level_one(sweep.q0_n_m, qa, delta_a, region)
            .map_err(|e| std_err("design.stages", e))?;
        Some(LevelOne {
            stages,
            qa_n_m: qa,
            placement,
            placement_rule: rule,
            sweep,
            rigid_critical_rpm: rigid_crit,
            csr,
            gas_density_kg_m3: opts.gas_density,
            criteria,
        })
    };
    // 6. the complete model at MCS
    let mr = modal(
        model,
        opts.mcs,
        &ModalOptions {
            n_modes: 12,
            method: opts.method,
            ..Default::default()
        },
    )?;
    let complete_model = mr
        .modes
        .iter()
        .filter(|m| m.category.is_oscillatory() && m.whirl == Some(Whirl::Forward))
        .min_by(|a, b| a.damped_frequency_hz.total_cmp(&b.damped_frequency_hz))
        .map(|m| CompleteModelStability {
            mode: m.mode,
            frequency_hz: m.damped_frequency_hz,
            whirl: m.whirl,
            log_dec: m.log_dec,
            pass: m.log_dec.is_some_and(|d| d >= 0.1),
        });
    let failed = !cases
        .iter()
        .all(|c| c.margin_pass && c.vibration_pass && c.clearances.iter().all(|x| x.pass))
        || level1.as_ref().is_some_and(|l| l.criteria.level2_required);
    let mut not_assessed = Vec::new();
    for c in cases.iter().filter(|c| !c.peak_resolved) {
        not_assessed.push(format!(
            "case {}: the response peak of the {:.0} rpm critical was not resolved",
            c.case, c.critical_speed_rpm
        ));
    }
    match &level1 {
        None => not_assessed
            .push("Level I stability screen not made (no [[design.stages]])".to_string()),
        Some(l) => {
            if l.sweep.q0_ambiguous
                || l.sweep.log_dec[..=2].iter().any(|d| !d.is_finite())
                || l.sweep.tracking_jumps_n_m.iter().any(|j| j[0] < l.qa_n_m)
            {
                not_assessed.push(
                    "Level I: the first forward mode could not be tracked continuously to Q_0 / Q_A"
                        .to_string(),
                );
            }
            if l.criteria.csr_applies && l.criteria.csr_region.is_none() {
                not_assessed.push(
                    "Level I: 2 <= Q_0/Q_A < 10, so the CSR region decides, but it is unknown (no gas density or no rigid-support critical)"
                        .to_string(),
                );
            }
        }
    }
    let verdict = if failed {
        "fail"
    } else if not_assessed.is_empty() {
        "pass"
    } else {
        "not_assessed"
    };
    for n in &not_assessed {
        warnings.push(Warning::new("api617_not_assessed", n.clone()));
    }
    let pass = verdict == "pass";
    // one warning per kind and subject (e.g. extrapolation at several speeds, once per
    // bearing as the other commands give it)
    let mut seen: Vec<Warning> = Vec::new();
    warnings.retain(|w| {
        if w.code.starts_with("api617") {
            return true;
        }
        if w.is_repeated_in(&seen) {
            false
        } else {
            seen.push(w.clone());
            true
        }
    });
    Ok(Api617Result {
        edition: api::EDITION,
        model: model.name.clone(),
        machine: opts.machine,
        min_speed_rpm: min_rpm,
        mcs_rpm,
        trip_rpm,
        journals,
        avl_um: avl,
        cases,
        backward_not_excited_rpm: backward_not_excited,
        level1,
        complete_model,
        pass,
        verdict,
        not_assessed,
        warnings,
    })
}

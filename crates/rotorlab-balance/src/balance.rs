//! A whole balancing job: influence coefficients, the correction by the chosen method, its
//! split onto allowed positions, the predicted residual vibration, balance quality, and the
//! diagnostics (condition number, plane independence, warnings).

use crate::decompose::{StaticCouple, static_couple};
use crate::error::{BalanceError, Result};
use crate::influence::{self, Source};
use crate::job::{Job, Method, ModalMethod, ModelUse, Reading, load_job};
use crate::model::{self, ModelSensor, PlanarMode};
use crate::practical;
use crate::quality::{self, ApiCheck, IsoCheck, ResidualCheckResult};
use crate::single;
use crate::solve::{self, Limits, Objective};
use crate::vector::{G_MM, VibQuantity, fold_deg};
use faer::{Mat, c64};
use rotorlab_core::Warning;
use rotorlab_core::units::rad_s_to_rpm;
use rotorlab_lateral::RotorModel;
use serde::Serialize;
use std::path::Path;

/// Options of [`balance`].
#[derive(Debug, Clone, Default)]
pub struct BalanceOptions {
    /// method (overrides the job's `[solve] method`)
    pub method: Option<Method>,
    /// the rotor model, already loaded (otherwise the job's `[model] file` is read)
    pub model: Option<RotorModel>,
}

/// The job's conventions, stated in the results.
#[derive(Debug, Clone, Serialize)]
pub struct ConventionsOut {
    /// "lag" or "lead"
    pub phase: crate::vector::PhaseConvention,
    /// "against-rotation" or "with-rotation"
    pub weight_angle: crate::vector::AngleDirection,
    /// one sentence
    pub description: String,
}

/// A plane in the results.
#[derive(Debug, Clone, Serialize)]
pub struct PlaneOut {
    /// name
    pub name: String,
    /// radius, m
    pub radius_m: Option<f64>,
    /// axial position, m
    pub z_m: Option<f64>,
    /// where its influence coefficients come from
    pub source: Source,
    /// left out of the solution
    pub dropped: bool,
}

/// One influence coefficient.
#[derive(Debug, Clone, Serialize)]
pub struct CoefficientOut {
    /// sensor
    pub sensor: String,
    /// speed, rpm
    pub speed_rpm: f64,
    /// plane
    pub plane: String,
    /// amplitude in `units`
    pub amplitude: f64,
    /// "READING UNIT per WEIGHT UNIT"
    pub units: String,
    /// phase (job convention) of the reading a unit weight at 0° produces, deg (`null` for
    /// amplitude-only data)
    pub angle_deg: Option<f64>,
    /// source
    pub source: Source,
}

/// A weight as mass (or unbalance) and angle.
#[derive(Debug, Clone, Serialize)]
pub struct WeightOut {
    /// amount in `units`
    pub mass: f64,
    /// mass unit (or "g*mm" for a plane without radius)
    pub units: String,
    /// angle, deg (job convention)
    pub angle_deg: f64,
}

/// One part of a split correction.
#[derive(Debug, Clone, Serialize)]
pub struct SplitOut {
    /// position angle, deg
    pub position_deg: f64,
    /// index of the position (hole) counted from the first, 0-based
    pub position: usize,
    /// amount in the correction's units
    pub mass: f64,
    /// amount rounded to the plane's weight step (if given)
    pub installed_mass: Option<f64>,
}

/// Correction of one plane.
#[derive(Debug, Clone, Serialize)]
pub struct CorrectionOut {
    /// plane name
    pub plane: String,
    /// weight to add to the as-found rotor (trial weights removed), in `units`
    pub mass: f64,
    /// unit of `mass`
    pub units: String,
    /// angle, deg (job convention)
    pub angle_deg: f64,
    /// the same as unbalance, g·mm
    pub unbalance_g_mm: f64,
    /// the correction split onto the two allowed positions around it (`null` without
    /// positions)
    pub split: Option<Vec<SplitOut>>,
    /// the weight to add instead if the weights added during the job (trials) stay on
    pub if_current_weights_kept: Option<WeightOut>,
    /// one weight replacing the existing weights of the plane and the correction
    pub combined_with_existing: Option<WeightOut>,
    /// the plane's weight limit, in `units`
    pub max_mass: Option<f64>,
    /// whether the solution sits on the limit
    pub at_limit: bool,
    /// the weight as installed (split and rounded), when that differs from the correction
    pub installed: Option<WeightOut>,
}

/// Predicted residual at one sensor and speed.
#[derive(Debug, Clone, Serialize)]
pub struct ResidualOut {
    /// sensor
    pub sensor: String,
    /// speed, rpm
    pub speed_rpm: f64,
    /// predicted amplitude after the correction, in `units`
    pub amplitude: f64,
    /// the sensor's units
    pub units: String,
    /// predicted phase, deg. Meaningless when the predicted amplitude is zero to round-off
    /// (an exact fit: as many readings as planes); see [`ResidualOut::phase_is_defined`].
    /// Kept as a number in the JSON; the text table prints "-".
    pub angle_deg: f64,
    /// as-found amplitude (fitted), in `units`
    pub as_found_amplitude: f64,
    /// 100·(1 − amplitude/as_found)
    pub reduction_percent: f64,
    /// predicted amplitude with the weights as installed (split, rounded)
    pub installed_amplitude: f64,
    /// whether the row entered the objective (modal balancing uses the modal speeds only)
    pub in_objective: bool,
}

/// A predicted residual amplitude at or below this fraction of the as-found amplitude is zero to
/// round-off (the residual of an exact fit comes out at about 1e-16 of it): its phase is noise.
pub const RESIDUAL_ROUNDOFF: f64 = 1e-9;

impl ResidualOut {
    /// Whether `angle_deg` means anything: false when `amplitude` is at or below
    /// [`RESIDUAL_ROUNDOFF`] × `as_found_amplitude` (or is 0).
    pub fn phase_is_defined(&self) -> bool {
        self.amplitude > RESIDUAL_ROUNDOFF * self.as_found_amplitude && self.amplitude > 0.0
    }
}

/// Readings of one sensor and speed over the runs (for the record and the polar plots).
#[derive(Debug, Clone, Serialize)]
pub struct RowReadings {
    /// sensor
    pub sensor: String,
    /// speed, rpm
    pub speed_rpm: f64,
    /// units
    pub units: String,
    /// per run: (run name, amplitude, angle deg or null)
    pub runs: Vec<(String, f64, Option<f64>)>,
    /// fitted as-found reading (amplitude, angle)
    pub as_found: Option<(f64, f64)>,
    /// predicted residual (amplitude, angle)
    pub predicted: Option<(f64, f64)>,
}

/// Darlow significance of a plane.
#[derive(Debug, Clone, Serialize)]
pub struct IndependenceOut {
    /// plane
    pub plane: String,
    /// significance factor (1: independent; below the threshold: non-independent)
    pub significance: f64,
    /// below the threshold
    pub dependent: bool,
}

/// A weight on the rotor.
#[derive(Debug, Clone, Serialize)]
pub struct OnRotorOut {
    /// name
    pub name: String,
    /// plane
    pub plane: String,
    /// weight
    #[serde(flatten)]
    pub weight: WeightOut,
    /// "existing" (at the as-found run) or "added" (during the job)
    pub kind: &'static str,
}

/// Trial weight suggested for a plane.
#[derive(Debug, Clone, Serialize)]
pub struct TrialSuggestion {
    /// plane
    pub plane: String,
    /// suggested mass in `units` (at the plane radius)
    pub mass: f64,
    /// unit
    pub units: String,
    /// unbalance, g·mm
    pub unbalance_g_mm: f64,
    /// the rule used
    pub rule: String,
}

/// Balance quality.
#[derive(Debug, Clone, Serialize, Default)]
pub struct QualityOut {
    /// ISO 21940-11 (needs machine.mass and machine.grade)
    pub iso: Option<IsoCheck>,
    /// API 617 4W/N (needs machine.journal_loads)
    pub api: Option<ApiCheck>,
}

/// Modal balancing details.
#[derive(Debug, Clone, Serialize)]
pub struct ModalOut {
    /// "N" or "N+2"
    pub method: ModalMethod,
    /// the modes balanced
    pub modes: Vec<ModalModeOut>,
    /// the modal weight sets: per mode, the weight per plane (units of `planes`; one unit of
    /// modal unbalance)
    pub sets: Vec<Vec<f64>>,
}

/// One mode of modal balancing.
#[derive(Debug, Clone, Serialize)]
pub struct ModalModeOut {
    /// mode number (1-based)
    pub mode: usize,
    /// undamped natural frequency of the planar mode, Hz
    pub frequency_hz: f64,
    /// balancing speed used, rpm
    pub speed_rpm: f64,
    /// modal correction amount |c_k| (kg·m of modal unbalance)
    pub modal_amount_kg_m: f64,
}

/// Four-run method details.
#[derive(Debug, Clone, Serialize)]
pub struct FourRunOut {
    /// as-found amplitude, sensor units
    pub as_found: f64,
    /// trial runs: amplitude read and amplitude of the fit, sensor units
    pub trial_amplitudes: Vec<(f64, f64)>,
    /// relative inconsistency of the four readings
    pub inconsistency: f64,
}

/// Everything a balancing job gives.
#[derive(Debug, Clone, Serialize)]
pub struct BalanceResult {
    /// title
    pub title: String,
    /// method used
    pub method: Method,
    /// conventions
    pub conventions: ConventionsOut,
    /// balancing speeds, rpm
    pub speeds_rpm: Vec<f64>,
    /// planes
    pub planes: Vec<PlaneOut>,
    /// influence coefficients (those used)
    pub influence_coefficients: Vec<CoefficientOut>,
    /// model-predicted coefficients when `[model] use_for = "compare"`
    pub model_influence_coefficients: Option<Vec<CoefficientOut>>,
    /// corrections, one per plane
    pub corrections: Vec<CorrectionOut>,
    /// predicted residual per sensor and speed
    pub predicted_residual: Vec<ResidualOut>,
    /// largest predicted residual over the rows in the objective, relative to the largest
    /// as-found reading there (weighted as in the objective)
    pub worst_residual_ratio: Option<f64>,
    /// 2-norm condition number of the (weighted) influence matrix of the planes solved for
    /// (modal balancing: of the matrix of the modal weight sets' effects; `null`: rank
    /// deficient, or fewer readings than unknowns)
    pub condition_number: Option<f64>,
    /// Darlow significance factors of the planes solved for
    pub plane_independence: Vec<IndependenceOut>,
    /// weights on the rotor at the last run
    pub weights_on_rotor: Vec<OnRotorOut>,
    /// readings per sensor and speed
    pub readings: Vec<RowReadings>,
    /// ISO/API balance quality
    pub balance_quality: QualityOut,
    /// static/couple decomposition of a two-plane correction
    pub static_couple: Option<StaticCouple>,
    /// modal balancing
    pub modal: Option<ModalOut>,
    /// four-run method
    pub four_run: Option<FourRunOut>,
    /// API residual unbalance checks
    pub residual_checks: Vec<ResidualCheckResult>,
    /// trial weights suggested
    pub trial_weight_suggestions: Vec<TrialSuggestion>,
    /// the planar modes of the model (modal balancing)
    pub model_modes: Vec<PlanarMode>,
    /// the correction as complex unbalance per plane, kg·m, model convention `[re, im]`
    pub correction_kg_m: Vec<[f64; 2]>,
    /// warnings
    pub warnings: Vec<Warning>,
}

fn push_unique(w: &mut Vec<Warning>, x: Warning) {
    if !w.iter().any(|y| y.code == x.code && y.message == x.message) {
        w.push(x);
    }
}

/// Read a job file and balance.
pub fn balance_file(path: &Path, opts: &BalanceOptions) -> Result<BalanceResult> {
    let job = load_job(path)?;
    balance(&job, opts)
}

struct Display<'a> {
    job: &'a Job,
}

impl Display<'_> {
    /// (amount, unit) of an unbalance in plane j.
    fn amount(&self, j: usize, u: f64) -> (f64, String) {
        match self.job.planes[j].radius_m {
            Some(r) => (
                u / r / self.job.mass_unit.factor,
                self.job.mass_unit.symbol.clone(),
            ),
            None => (u * G_MM, "g*mm".into()),
        }
    }
    fn weight(&self, j: usize, u: c64) -> WeightOut {
        let (mass, units) = self.amount(j, u.norm());
        WeightOut {
            mass,
            units,
            angle_deg: self.job.conventions.weight_angle(u),
        }
    }
    fn coef_units(&self, s: usize, j: usize) -> (String, f64) {
        let su = &self.job.sensors[s].unit;
        match self.job.planes[j].radius_m {
            Some(r) => (
                format!("{} per {}", su.label, self.job.mass_unit.symbol),
                su.from_si(1.0) * r * self.job.mass_unit.factor,
            ),
            None => (format!("{} per g*mm", su.label), su.from_si(1.0) / G_MM),
        }
    }
}

/// Balance a job.
pub fn balance(job: &Job, opts: &BalanceOptions) -> Result<BalanceResult> {
    let method = opts.method.unwrap_or(job.solve.method);
    let conv = job.conventions;
    let np = job.planes.len();
    let nr = job.n_rows();
    let disp = Display { job };
    let mut warnings: Vec<Warning> = Vec::new();

    // the rotor model
    let model_owned;
    let model: Option<&RotorModel> = match (&opts.model, &job.model) {
        (Some(m), _) => Some(m),
        (None, Some(r)) => {
            let mut m = rotorlab_lateral::load_model(&r.path)?;
            for w in m.warnings.drain(..) {
                push_unique(&mut warnings, w);
            }
            model_owned = m;
            Some(&model_owned)
        }
        (None, None) => None,
    };
    if job.modal.is_some() && model.is_none() {
        return Err(BalanceError::invalid(
            "modal",
            "modal balancing needs [model]",
        ));
    }
    let (model_alpha, use_model) = match model {
        Some(m) => {
            let sensors = model_sensors(job)?;
            let nodes: Vec<usize> = job
                .planes
                .iter()
                .map(|p| p.node.unwrap_or(usize::MAX))
                .collect();
            if let Some((j, _)) = nodes.iter().enumerate().find(|(_, n)| **n == usize::MAX) {
                return Err(BalanceError::invalid(
                    format!("planes[{j}].node"),
                    "planes need their model node",
                ));
            }
            let (a, w) = model::influence(m, &sensors, &job.machine.speeds, &nodes)?;
            for x in w {
                push_unique(&mut warnings, x);
            }
            let use_for = job.model.as_ref().map(|r| r.use_for).unwrap_or_default();
            let has_trials = |j: usize| {
                job.runs
                    .iter()
                    .any(|r| (r.state[j] - job.runs[0].state[j]).norm() > 0.0)
            };
            let use_model: Vec<bool> = (0..np)
                .map(|j| match use_for {
                    ModelUse::AllPlanes => true,
                    ModelUse::Compare => false,
                    ModelUse::MissingPlanes => {
                        !has_trials(j) && !job.given.iter().any(|g| g.plane == j)
                    }
                })
                .collect();
            (Some(a), use_model)
        }
        None => (None, vec![false; np]),
    };

    // weights on the rotor at the last run
    let last = job.runs.last();
    let current: Vec<c64> = last
        .map(|r| r.state.clone())
        .unwrap_or_else(|| vec![c64::new(0.0, 0.0); np]);
    let mut weights_on_rotor: Vec<OnRotorOut> = job
        .existing
        .iter()
        .map(|w| OnRotorOut {
            name: w.name.clone(),
            plane: job.planes[w.plane].name.clone(),
            weight: disp.weight(w.plane, w.u),
            kind: "existing",
        })
        .collect();
    if let Some(r) = last {
        for w in &r.weights {
            weights_on_rotor.push(OnRotorOut {
                name: w.name.clone(),
                plane: job.planes[w.plane].name.clone(),
                weight: disp.weight(w.plane, w.u),
                kind: "added",
            });
        }
    }

    // readings record
    let mut readings: Vec<RowReadings> = (0..nr)
        .map(|i| {
            let (s, k) = job.row(i);
            let su = &job.sensors[s].unit;
            RowReadings {
                sensor: job.sensors[s].name.clone(),
                speed_rpm: rad_s_to_rpm(job.machine.speeds[k]),
                units: su.label.clone(),
                runs: job
                    .runs
                    .iter()
                    .filter_map(|r| {
                        r.readings[i].map(|rd| match rd {
                            Reading::Vector(z) => (
                                r.name.clone(),
                                su.from_si(z.norm()),
                                Some(conv.reading_angle(z)),
                            ),
                            Reading::Amplitude(a) => (r.name.clone(), su.from_si(a), None),
                        })
                    })
                    .collect(),
                as_found: None,
                predicted: None,
            }
        })
        .collect();

    let trial_weight_suggestions = suggestions(job, &disp);
    let mut residual_checks = Vec::new();
    for c in &job.residual_checks {
        let limit = c.limit.or_else(|| {
            job.machine.journal_loads_kg.as_ref().and_then(|l| {
                l.get(c.plane).and_then(|w| {
                    rotorlab_standards::api617::unbalance_g_mm(
                        *w,
                        rad_s_to_rpm(job.machine.service_speed),
                    )
                    .ok()
                    .map(|g| g / G_MM)
                })
            })
        });
        residual_checks.push(quality::residual_check(
            &job.planes[c.plane].name,
            c.trial,
            &c.positions_deg,
            &c.readings,
            limit,
        )?);
    }

    // four-run method (amplitude-only readings)
    if job.amplitude_only {
        return four_run_job(
            job,
            method,
            &disp,
            warnings,
            readings,
            weights_on_rotor,
            residual_checks,
            trial_weight_suggestions,
        );
    }
    if job.runs.is_empty() {
        return Err(BalanceError::invalid(
            "runs",
            "no runs: add the as-found run with its readings",
        ));
    }

    let inf = influence::build(job, model_alpha.as_ref(), &use_model)?;
    for w in &inf.warnings {
        push_unique(&mut warnings, w.clone());
    }

    // rows usable and the row weights
    let mixed = {
        let q0 = job.sensors.first().map(|s| s.unit.quantity);
        job.sensors.iter().any(|s| Some(s.unit.quantity) != q0)
    };
    let all_scaled = job.sensors.iter().all(|s| s.scaled);
    if mixed && !all_scaled {
        let qs: Vec<String> = job
            .sensors
            .iter()
            .map(|s| format!("'{}' {}", s.name, s.unit.quantity.name()))
            .collect();
        return Err(BalanceError::invalid(
            "sensors",
            format!(
                "inconsistent units: the sensors measure different quantities ({}); one objective cannot add them. Give every sensor a scale (a reference amplitude such as scale = \"25 um pp\") and use --method weighted or min-max",
                qs.join(", ")
            ),
        ));
    }
    if mixed && method == Method::LeastSquares {
        return Err(BalanceError::invalid(
            "sensors",
            "inconsistent units: the sensors measure different quantities; plain least squares adds them as they are. Use --method weighted (or min-max) with the sensors' scale",
        ));
    }
    let row_weight = |i: usize| -> f64 {
        let (s, k) = job.row(i);
        match method {
            Method::LeastSquares => 1.0,
            Method::Weighted | Method::MinMax => {
                let rel = match (job.solve.relative, inf.baseline[i]) {
                    (true, Some(a)) if a.norm() > 0.0 => 1.0 / a.norm(),
                    _ => 1.0,
                };
                job.sensors[s].weight * job.solve.speed_weights[k] * rel
            }
        }
    };
    if job.solve.relative && method == Method::LeastSquares {
        push_unique(
            &mut warnings,
            Warning::new(
                "relative_ignored",
                "solve.relative applies to the weighted and min-max methods; plain least squares ignores it",
            ),
        );
    }
    if method == Method::Weighted
        && job.sensors.iter().all(|s| !s.weighted)
        && job.solve.speed_weights.iter().all(|w| *w == 1.0)
    {
        push_unique(
            &mut warnings,
            Warning::new(
                "no_weights",
                "method weighted without any sensors[].weight, sensors[].scale or solve.speed_weights: the result is plain least squares",
            ),
        );
    }

    // planes solved for
    let mut active: Vec<usize> = (0..np).filter(|j| !job.solve.drop.contains(j)).collect();
    let rows_data: Vec<usize> = (0..nr)
        .filter(|&i| inf.baseline[i].is_some() && (0..np).all(|j| inf.alpha[(i, j)].re.is_finite()))
        .collect();
    let mut sig_out;
    let mut cond;
    loop {
        let m = Mat::from_fn(rows_data.len(), active.len(), |r, c| {
            inf.alpha[(rows_data[r], active[c])] * row_weight(rows_data[r])
        });
        cond = solve::condition_number(&m)?;
        let sig = solve::darlow(&m);
        sig_out = sig
            .iter()
            .map(|s| IndependenceOut {
                plane: job.planes[active[s.column]].name.clone(),
                significance: s.significance,
                dependent: s.significance < job.solve.independence_threshold,
            })
            .collect::<Vec<_>>();
        let dependent: Vec<usize> = sig
            .iter()
            .filter(|s| s.significance < job.solve.independence_threshold)
            .map(|s| active[s.column])
            .collect();
        if !dependent.is_empty() && job.solve.auto_drop && active.len() > dependent.len() {
            // drop the least significant one and test again
            let worst = sig
                .iter()
                .min_by(|a, b| a.significance.total_cmp(&b.significance))
                .map(|s| active[s.column])
                .unwrap_or(dependent[0]);
            push_unique(
                &mut warnings,
                Warning::new(
                    "plane_dropped",
                    format!(
                        "plane '{}' was dropped (solve.auto_drop): its influence coefficients are nearly a combination of the other planes'",
                        job.planes[worst].name
                    ),
                ),
            );
            active.retain(|j| *j != worst);
            continue;
        }
        for d in &dependent {
            push_unique(
                &mut warnings,
                Warning::new(
                    "non_independent_planes",
                    format!(
                        "plane '{}' is not independent (Darlow significance {:.3} < {}): its effect is nearly a combination of the other planes', so the corrections can grow large and cancel each other. Drop it (solve.drop_planes = [\"{}\"] or solve.auto_drop = true) or move it",
                        job.planes[*d].name,
                        sig.iter()
                            .find(|s| active[s.column] == *d)
                            .map(|s| s.significance)
                            .unwrap_or(0.0),
                        job.solve.independence_threshold,
                        job.planes[*d].name
                    ),
                ),
            );
        }
        break;
    }
    match cond {
        Some(c) if c > job.solve.condition_limit => push_unique(
            &mut warnings,
            Warning::new(
                "ill_conditioned",
                format!(
                    "the influence matrix is ill-conditioned (condition number {c:.1} > {}): small reading errors give large changes of the correction",
                    job.solve.condition_limit
                ),
            ),
        ),
        None if rows_data.len() >= active.len() => push_unique(
            &mut warnings,
            Warning::new(
                "rank_deficient",
                "the influence matrix is rank deficient: some planes have no independent effect; the minimum-norm correction is given",
            ),
        ),
        _ => {}
    }

    // the problem in the unknowns: planes, or modal amounts
    let mut model_modes = Vec::new();
    let mut modal_out = None;
    let (rows_obj, transform): (Vec<usize>, Mat<c64>) = match (&job.modal, model) {
        (Some(spec), Some(m)) => {
            let modes = model::planar_modes(m, spec.shape_speed, spec.modes)?;
            let nodes: Vec<usize> = active
                .iter()
                .map(|j| job.planes[*j].node.unwrap_or(0))
                .collect();
            let zs: Vec<f64> = nodes.iter().map(|n| m.nodes_z[*n]).collect();
            let sets = model::modal_sets(&modes, &nodes, &zs, spec.method == ModalMethod::NPlus2)?;
            let rows: Vec<usize> = rows_data
                .iter()
                .cloned()
                .filter(|i| spec.speed_index.contains(&job.row(*i).1))
                .collect();
            modal_out = Some(ModalOut {
                method: spec.method,
                modes: modes
                    .iter()
                    .enumerate()
                    .map(|(k, md)| ModalModeOut {
                        mode: k + 1,
                        frequency_hz: md.frequency_hz,
                        speed_rpm: rad_s_to_rpm(job.machine.speeds[spec.speed_index[k]]),
                        modal_amount_kg_m: 0.0,
                    })
                    .collect(),
                sets: (0..spec.modes)
                    .map(|k| {
                        active
                            .iter()
                            .enumerate()
                            .map(|(c, j)| {
                                disp.amount(*j, sets[(c, k)].abs()).0 * sets[(c, k)].signum()
                            })
                            .collect()
                    })
                    .collect(),
            });
            model_modes = modes;
            (
                rows,
                Mat::from_fn(active.len(), spec.modes, |r, c| c64::new(sets[(r, c)], 0.0)),
            )
        }
        _ => (
            rows_data.clone(),
            Mat::from_fn(active.len(), active.len(), |r, c| {
                c64::new(if r == c { 1.0 } else { 0.0 }, 0.0)
            }),
        ),
    };
    let nk = transform.ncols();
    if rows_obj.is_empty() {
        return Err(BalanceError::invalid("runs", "no readings to balance on"));
    }
    if rows_obj.len() < nk {
        push_unique(
            &mut warnings,
            Warning::new(
                "underdetermined",
                format!(
                    "{} reading(s) for {} unknown(s): fewer readings than planes, so many corrections give the same residual; the smallest one is given. Add sensors or speeds, or drop planes",
                    rows_obj.len(),
                    nk
                ),
            ),
        );
    }
    let mobj = Mat::from_fn(rows_obj.len(), nk, |r, k| {
        let i = rows_obj[r];
        let mut s = c64::new(0.0, 0.0);
        for (c, j) in active.iter().enumerate() {
            s += inf.alpha[(i, *j)] * transform[(c, k)];
        }
        s
    });
    if job.modal.is_some() {
        // the unknowns are the modal amounts: the conditioning that matters is that of the
        // reduced matrix; the plane diagnostics stay in `plane_independence`
        warnings.retain(|w| w.code != "ill_conditioned" && w.code != "non_independent_planes");
        let dm = Mat::from_fn(rows_obj.len(), nk, |r, k| {
            mobj[(r, k)] * row_weight(rows_obj[r])
        });
        cond = solve::condition_number(&dm)?;
        if let Some(c) = cond
            && c > job.solve.condition_limit
        {
            push_unique(
                &mut warnings,
                Warning::new(
                    "ill_conditioned",
                    format!(
                        "the modal influence matrix is ill-conditioned (condition number {c:.1} > {})",
                        job.solve.condition_limit
                    ),
                ),
            );
        }
    }
    let bobj: Vec<c64> = rows_obj.iter().map(|i| inf.baseline[*i].unwrap()).collect();
    let dobj: Vec<f64> = rows_obj.iter().map(|i| row_weight(*i)).collect();
    let limited: Vec<usize> = (0..active.len())
        .filter(|c| job.planes[active[*c]].max_unbalance.is_some())
        .collect();
    let limits = (!limited.is_empty()).then(|| Limits {
        map: Mat::from_fn(limited.len(), nk, |r, k| transform[(limited[r], k)]),
        values: limited
            .iter()
            .map(|c| job.planes[active[*c]].max_unbalance.unwrap())
            .collect(),
    });
    let sol = match (&job.modal, method, &limits) {
        // modal balancing without limits: mode by mode, each modal amount from the readings
        // at its own speed, after the modes before it (the classical procedure; a joint fit
        // would let the huge readings at one critical bend the other modes' amounts)
        (Some(spec), _, None) => {
            let mut x = vec![c64::new(0.0, 0.0); nk];
            let mut bcur = bobj.clone();
            for k in 0..nk {
                let rk: Vec<usize> = (0..rows_obj.len())
                    .filter(|r| job.row(rows_obj[*r]).1 == spec.speed_index[k])
                    .collect();
                if rk.is_empty() {
                    return Err(BalanceError::invalid(
                        "modal.speeds",
                        format!("no readings at the balancing speed of mode {}", k + 1),
                    ));
                }
                let mk = Mat::from_fn(rk.len(), 1, |r, _| mobj[(rk[r], k)]);
                let bk: Vec<c64> = rk.iter().map(|r| bcur[*r]).collect();
                let dk: Vec<f64> = rk.iter().map(|r| dobj[*r]).collect();
                let s = match method {
                    Method::MinMax => solve::cone(&mk, &bk, &dk, Objective::MinMax, None)?,
                    _ => solve::least_squares(&mk, &bk, &dk)?.0,
                };
                x[k] = s.x[0];
                for (r, b) in bcur.iter_mut().enumerate() {
                    *b += mobj[(r, k)] * x[k];
                }
            }
            solve::Solution {
                residual: solve::residual(&mobj, &bobj, &x),
                x,
                iterations: None,
                reduced_accuracy: false,
            }
        }
        (_, Method::MinMax, l) => solve::cone(&mobj, &bobj, &dobj, Objective::MinMax, l.as_ref())?,
        (_, _, Some(l)) => solve::cone(&mobj, &bobj, &dobj, Objective::LeastSquares, Some(l))?,
        (_, _, None) => solve::least_squares(&mobj, &bobj, &dobj)?.0,
    };
    if sol.reduced_accuracy {
        push_unique(
            &mut warnings,
            Warning::new(
                "solver_reduced_accuracy",
                "the cone solver stopped at reduced accuracy",
            ),
        );
    }
    if let Some(mo) = &mut modal_out {
        for (k, md) in mo.modes.iter_mut().enumerate() {
            md.modal_amount_kg_m = sol.x[k].norm();
        }
    }
    // total correction per plane (relative to the as-found rotor)
    let mut wstar = vec![c64::new(0.0, 0.0); np];
    for (c, j) in active.iter().enumerate() {
        for k in 0..nk {
            wstar[*j] += transform[(c, k)] * sol.x[k];
        }
    }
    // installed weights: split onto positions and rounded
    let mut corrections = Vec::new();
    let mut installed = wstar.clone();
    for j in 0..np {
        let p = &job.planes[j];
        let w = disp.weight(j, wstar[j]);
        let step = p.step.map(|s| match s {
            crate::vector::WeightAmount::Mass(m) => m / job.mass_unit.factor,
            crate::vector::WeightAmount::Unbalance(u) => disp.amount(j, u).0,
        });
        let mut split = None;
        let mut inst = wstar[j];
        let mut changed = false;
        if let Some(pos) = &p.positions_deg
            && w.mass > 0.0
        {
            match practical::split(w.mass, w.angle_deg, pos) {
                Ok(parts) => {
                    let mut v = c64::new(0.0, 0.0);
                    let mut out = Vec::new();
                    for q in parts {
                        let im = step.map(|s| practical::round_to(q.amount, s));
                        let amt = im.unwrap_or(q.amount);
                        v += conv.weight(unit_to_u(&disp, j, amt), q.position_deg);
                        out.push(SplitOut {
                            position_deg: q.position_deg,
                            position: q.position,
                            mass: q.amount,
                            installed_mass: im,
                        });
                    }
                    changed = step.is_some();
                    inst = v;
                    split = Some(out);
                }
                Err(e) => push_unique(
                    &mut warnings,
                    Warning::new("split_failed", format!("plane '{}': {e}", p.name)),
                ),
            }
        } else if let Some(s) = step {
            let m = practical::round_to(w.mass, s);
            inst = conv.weight(unit_to_u(&disp, j, m), w.angle_deg);
            changed = true;
        }
        installed[j] = inst;
        let kept = (current[j].norm() > 0.0).then(|| disp.weight(j, wstar[j] - current[j]));
        let existing: c64 = job
            .existing
            .iter()
            .filter(|e| e.plane == j)
            .map(|e| e.u)
            .sum();
        let combined = (existing.norm() > 0.0).then(|| disp.weight(j, wstar[j] + existing));
        let max_mass = p.max_unbalance.map(|u| disp.amount(j, u).0);
        let at_limit = p
            .max_unbalance
            .is_some_and(|u| wstar[j].norm() >= u * (1.0 - 1e-4));
        if at_limit {
            push_unique(
                &mut warnings,
                Warning::new(
                    "weight_limit_active",
                    format!(
                        "the correction in plane '{}' is at its limit (max_weight): the residual is larger than without the limit",
                        p.name
                    ),
                ),
            );
        }
        // a correction far larger than the trial weights that measured the plane's effect
        // rests on a small, uncertain change of the readings
        let trial = job
            .runs
            .iter()
            .map(|r| r.state.get(j).map_or(0.0, |u| u.norm()))
            .fold(0.0f64, f64::max);
        if trial > 0.0 && wstar[j].norm() > 10.0 * trial {
            push_unique(
                &mut warnings,
                Warning::new(
                    "correction_much_larger_than_trial",
                    format!(
                        "the correction in plane '{}' is {:.0} × the largest trial weight used there: the influence coefficient rests on a small change of the readings, so the correction is uncertain; install part of it and re-measure, or repeat the trial with a larger weight",
                        p.name,
                        wstar[j].norm() / trial
                    ),
                ),
            );
        }
        corrections.push(CorrectionOut {
            plane: p.name.clone(),
            mass: w.mass,
            units: w.units.clone(),
            angle_deg: w.angle_deg,
            unbalance_g_mm: wstar[j].norm() * G_MM,
            split,
            if_current_weights_kept: kept,
            combined_with_existing: combined,
            max_mass,
            at_limit,
            installed: changed.then(|| disp.weight(j, inst)),
        });
    }
    // predicted residual
    let mut predicted_residual = Vec::new();
    let mut worst = 0.0f64;
    let mut worst_before = 0.0f64;
    for &i in &rows_data {
        let (s, k) = job.row(i);
        let su = &job.sensors[s].unit;
        let a = inf.baseline[i].unwrap();
        let r = a + (0..np).map(|j| inf.alpha[(i, j)] * wstar[j]).sum::<c64>();
        let ri = a
            + (0..np)
                .map(|j| inf.alpha[(i, j)] * installed[j])
                .sum::<c64>();
        let in_obj = rows_obj.contains(&i);
        if in_obj {
            worst = worst.max(r.norm() * row_weight(i));
            worst_before = worst_before.max(a.norm() * row_weight(i));
        }
        readings[i].as_found = Some((su.from_si(a.norm()), conv.reading_angle(a)));
        readings[i].predicted = Some((su.from_si(r.norm()), conv.reading_angle(r)));
        predicted_residual.push(ResidualOut {
            sensor: job.sensors[s].name.clone(),
            speed_rpm: rad_s_to_rpm(job.machine.speeds[k]),
            amplitude: su.from_si(r.norm()),
            units: su.label.clone(),
            angle_deg: conv.reading_angle(r),
            as_found_amplitude: su.from_si(a.norm()),
            reduction_percent: if a.norm() > 0.0 {
                100.0 * (1.0 - r.norm() / a.norm())
            } else {
                0.0
            },
            installed_amplitude: su.from_si(ri.norm()),
            in_objective: in_obj,
        });
    }
    let coefs = |alpha: &Mat<c64>, src: &dyn Fn(usize) -> Source| -> Vec<CoefficientOut> {
        let mut v = Vec::new();
        for &i in &rows_data {
            let (s, k) = job.row(i);
            for j in 0..np {
                let (units, f) = disp.coef_units(s, j);
                let a = alpha[(i, j)];
                v.push(CoefficientOut {
                    sensor: job.sensors[s].name.clone(),
                    speed_rpm: rad_s_to_rpm(job.machine.speeds[k]),
                    plane: job.planes[j].name.clone(),
                    amplitude: a.norm() * f,
                    units,
                    angle_deg: Some(conv.coefficient_angle(a)),
                    source: src(j),
                });
            }
        }
        v
    };
    let influence_coefficients = coefs(&inf.alpha, &|j| inf.sources[j]);
    let model_influence_coefficients = match (&model_alpha, job.model.as_ref().map(|m| m.use_for)) {
        (Some(a), Some(ModelUse::Compare)) => Some(coefs(a, &|_| Source::Model)),
        _ => None,
    };
    // quality
    let names: Vec<String> = job.planes.iter().map(|p| p.name.clone()).collect();
    let cur_unb: Vec<f64> = (0..np).map(|j| (wstar[j] - current[j]).norm()).collect();
    let after: Vec<f64> = (0..np).map(|j| (installed[j] - wstar[j]).norm()).collect();
    let mut balance_quality = QualityOut::default();
    let zc = job
        .machine
        .center_of_mass_m
        .or(model.map(|m| m.mass_center()));
    if let (Some(mass), Some(g)) = (job.machine.mass_kg, job.machine.grade_mm_s) {
        let z: Vec<Option<f64>> = job
            .planes
            .iter()
            .map(|p| p.z_m.or(p.node.and_then(|n| model.map(|m| m.nodes_z[n]))))
            .collect();
        balance_quality.iso = Some(quality::iso_check(
            g,
            mass,
            rad_s_to_rpm(job.machine.service_speed),
            &names,
            &z,
            zc,
            &cur_unb,
            &after,
        )?);
    }
    if let Some(l) = &job.machine.journal_loads_kg {
        if l.len() != np {
            return Err(BalanceError::invalid(
                "machine.journal_loads",
                format!(
                    "{} journal loads for {np} planes; give one per plane",
                    l.len()
                ),
            ));
        }
        balance_quality.api = Some(quality::api_check(
            rad_s_to_rpm(job.machine.service_speed),
            l,
            "machine.journal_loads".into(),
            &names,
            &cur_unb,
            &after,
        )?);
    }
    let static_couple = (active.len() == 2).then(|| {
        let (a, b) = (active[0], active[1]);
        let z = |j: usize| {
            job.planes[j]
                .z_m
                .or(job.planes[j].node.and_then(|n| model.map(|m| m.nodes_z[n])))
        };
        static_couple(&conv, wstar[a], wstar[b], z(a), z(b), zc)
    });
    let planes = (0..np)
        .map(|j| PlaneOut {
            name: job.planes[j].name.clone(),
            radius_m: job.planes[j].radius_m,
            z_m: job.planes[j].z_m,
            source: inf.sources[j],
            dropped: !active.contains(&j),
        })
        .collect();
    Ok(BalanceResult {
        title: job.title.clone(),
        method,
        conventions: conventions_out(job),
        speeds_rpm: job
            .machine
            .speeds
            .iter()
            .map(|w| rad_s_to_rpm(*w))
            .collect(),
        planes,
        influence_coefficients,
        model_influence_coefficients,
        corrections,
        predicted_residual,
        worst_residual_ratio: (worst_before > 0.0).then(|| worst / worst_before),
        condition_number: cond,
        plane_independence: sig_out,
        weights_on_rotor,
        readings,
        balance_quality,
        static_couple,
        modal: modal_out,
        four_run: None,
        residual_checks,
        trial_weight_suggestions,
        model_modes,
        correction_kg_m: wstar.iter().map(|w| [w.re, w.im]).collect(),
        warnings,
    })
}

fn unit_to_u(disp: &Display, j: usize, amount: f64) -> f64 {
    match disp.job.planes[j].radius_m {
        Some(r) => amount * disp.job.mass_unit.factor * r,
        None => amount / G_MM,
    }
}

fn conventions_out(job: &Job) -> ConventionsOut {
    ConventionsOut {
        phase: job.conventions.phase,
        weight_angle: job.conventions.weight_angle,
        description: job.conventions.describe(),
    }
}

fn model_sensors(job: &Job) -> Result<Vec<ModelSensor>> {
    job.sensors
        .iter()
        .enumerate()
        .map(|(k, s)| match (s.node, s.angle_rad) {
            (Some(node), Some(angle)) => Ok(ModelSensor {
                node,
                angle,
                quantity: s.unit.quantity,
            }),
            _ => Err(BalanceError::invalid(
                format!("sensors[{k}]"),
                "model-based balancing needs the sensor's node and angle",
            )),
        })
        .collect()
}

fn suggestions(job: &Job, disp: &Display) -> Vec<TrialSuggestion> {
    let mut out = Vec::new();
    let np = job.planes.len();
    let w = job.machine.speeds.iter().cloned().fold(0.0, f64::max);
    for (j, p) in job.planes.iter().enumerate() {
        let load = match (&job.machine.journal_loads_kg, job.machine.mass_kg) {
            (Some(l), _) if l.len() == np => Some((l[j], "the journal load")),
            (_, Some(m)) => Some((
                m / np as f64,
                "the rotor weight shared equally over the planes",
            )),
            _ => None,
        };
        if let Some((load, what)) = load
            && let Ok(u) = practical::trial_weight_force(load, w, 0.1)
        {
            let (mass, units) = disp.amount(j, u);
            out.push(TrialSuggestion {
                plane: p.name.clone(),
                mass,
                units,
                unbalance_g_mm: u * G_MM,
                rule: format!(
                    "centrifugal force 10 % of {what} ({load:.1} kg) at {:.0} rpm",
                    rad_s_to_rpm(w)
                ),
            });
        }
        if let (Some(k), Some(m)) = (job.machine.support_stiffness_n_m, job.machine.mass_kg) {
            // 30 % of the largest as-found displacement at the highest speed
            let kw = job.machine.speeds.iter().position(|x| *x == w).unwrap_or(0);
            let ns = job.machine.speeds.len();
            let a = job.runs.first().map(|r| {
                (0..job.sensors.len())
                    .filter(|s| job.sensors[*s].unit.quantity == VibQuantity::Displacement)
                    .filter_map(|s| r.readings[s * ns + kw].map(|x| x.amplitude()))
                    .fold(0.0, f64::max)
            });
            if let Some(a) = a
                && a > 0.0
                && let Ok(u) = practical::trial_weight_stiffness(k, m / np as f64, w, 0.3 * a)
            {
                let (mass, units) = disp.amount(j, u);
                out.push(TrialSuggestion {
                    plane: p.name.clone(),
                    mass,
                    units,
                    unbalance_g_mm: u * G_MM,
                    rule: format!(
                        "a 30 % change of the as-found displacement on supports of {k:.3e} N/m (rigid rotor share {:.1} kg)",
                        m / np as f64
                    ),
                });
            }
        }
    }
    out
}

#[allow(clippy::too_many_arguments)]
fn four_run_job(
    job: &Job,
    method: Method,
    disp: &Display,
    mut warnings: Vec<Warning>,
    readings: Vec<RowReadings>,
    weights_on_rotor: Vec<OnRotorOut>,
    residual_checks: Vec<ResidualCheckResult>,
    trial_weight_suggestions: Vec<TrialSuggestion>,
) -> Result<BalanceResult> {
    let np = job.planes.len();
    if np != 1 || job.n_rows() != 1 {
        return Err(BalanceError::invalid(
            "runs",
            format!(
                "readings without phase (four-run method) need one plane and one sensor at one speed; the job has {np} plane(s) and {} sensor/speed row(s). Give AMPLITUDE@PHASE readings for multi-plane balancing",
                job.n_rows()
            ),
        ));
    }
    let r0 = &job.runs[0];
    if r0.state[0].norm() != 0.0 {
        return Err(BalanceError::invalid(
            "runs[0]",
            "the first run of the four-run method is the as-found run, without a trial weight",
        ));
    }
    let Some(a0) = r0.readings[0].map(|r| r.amplitude()) else {
        return Err(BalanceError::invalid(
            "runs[0]",
            "the as-found run has no reading",
        ));
    };
    let trials: Vec<(c64, f64)> = job.runs[1..]
        .iter()
        .filter_map(|r| r.readings[0].map(|x| (r.state[0], x.amplitude())))
        .collect();
    let fr = single::four_run(a0, &trials)?;
    warnings.extend(fr.warnings.clone());
    let w = c64::new(fr.correction[0], fr.correction[1]);
    let su = &job.sensors[0].unit;
    let wo = disp.weight(0, w);
    let p = &job.planes[0];
    let split = p.positions_deg.as_ref().and_then(|pos| {
        practical::split(wo.mass, wo.angle_deg, pos)
            .ok()
            .map(|parts| {
                parts
                    .iter()
                    .map(|q| SplitOut {
                        position_deg: q.position_deg,
                        position: q.position,
                        mass: q.amount,
                        installed_mass: None,
                    })
                    .collect()
            })
    });
    let (units, f) = disp.coef_units(0, 0);
    let current = job.runs.last().map(|r| r.state[0]).unwrap_or_default();
    Ok(BalanceResult {
        title: job.title.clone(),
        method,
        conventions: conventions_out(job),
        speeds_rpm: job
            .machine
            .speeds
            .iter()
            .map(|w| rad_s_to_rpm(*w))
            .collect(),
        planes: vec![PlaneOut {
            name: p.name.clone(),
            radius_m: p.radius_m,
            z_m: p.z_m,
            source: Source::TrialRuns,
            dropped: false,
        }],
        influence_coefficients: vec![CoefficientOut {
            sensor: job.sensors[0].name.clone(),
            speed_rpm: rad_s_to_rpm(job.machine.speeds[0]),
            plane: p.name.clone(),
            amplitude: fr.alpha_magnitude * f,
            units,
            angle_deg: None,
            source: Source::TrialRuns,
        }],
        model_influence_coefficients: None,
        corrections: vec![CorrectionOut {
            plane: p.name.clone(),
            mass: wo.mass,
            units: wo.units.clone(),
            angle_deg: wo.angle_deg,
            unbalance_g_mm: w.norm() * G_MM,
            split,
            if_current_weights_kept: (current.norm() > 0.0).then(|| disp.weight(0, w - current)),
            combined_with_existing: None,
            max_mass: None,
            at_limit: false,
            installed: None,
        }],
        predicted_residual: vec![ResidualOut {
            sensor: job.sensors[0].name.clone(),
            speed_rpm: rad_s_to_rpm(job.machine.speeds[0]),
            amplitude: 0.0,
            units: su.label.clone(),
            angle_deg: 0.0,
            as_found_amplitude: su.from_si(a0),
            reduction_percent: 100.0,
            installed_amplitude: 0.0,
            in_objective: true,
        }],
        worst_residual_ratio: Some(0.0),
        condition_number: Some(1.0),
        plane_independence: vec![],
        weights_on_rotor,
        readings,
        balance_quality: QualityOut::default(),
        static_couple: None,
        modal: None,
        four_run: Some(FourRunOut {
            as_found: su.from_si(a0),
            trial_amplitudes: trials
                .iter()
                .zip(&fr.fitted)
                .map(|((_, a), f)| (su.from_si(*a), su.from_si(*f)))
                .collect(),
            inconsistency: fr.inconsistency,
        }),
        residual_checks,
        trial_weight_suggestions,
        model_modes: vec![],
        correction_kg_m: vec![[w.re, w.im]],
        warnings,
    })
}

/// The angle of a unit vector e^{iθ} folded (helper for tests and plots).
pub fn angle_of(z: c64) -> f64 {
    fold_deg(z.arg().to_degrees())
}

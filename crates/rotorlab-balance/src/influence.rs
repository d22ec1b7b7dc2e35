//! Influence coefficients from trial runs, given directly, or from the rotor model.
//!
//! Every run `r` has readings `z_r` (one per sensor and speed: a *row*) and a total weight
//! `w_r` per plane added since the as-found state. The linear model is
//! `z_r = A + α w_r`: per row `i`, `z_ri = A_i + Σ_j α_ij w_rj`. Trial weights that are kept
//! or removed, several trials per plane and check runs after a correction all fit this one
//! model; with exactly one trial run per plane it gives the textbook
//! `α_ij = (B_ij − A_i)/T_j`. With more runs, `A_i` and `α_ij` are the least-squares fit of
//! the runs (and the fit residual is a consistency check). Columns given directly or by the
//! model are moved to the left-hand side.

use crate::error::{BalanceError, Result};
use crate::job::{Job, Reading};
use faer::{Mat, c64};
use rotorlab_core::Warning;
use serde::Serialize;

/// Where a plane's coefficients come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Source {
    /// fitted from the trial runs
    TrialRuns,
    /// given directly in the job
    Given,
    /// predicted by the rotor model
    Model,
}

/// Influence coefficients and the as-found readings.
#[derive(Debug, Clone)]
pub struct Influence {
    /// α, rows × planes, SI reading (0-pk) per kg·m
    pub alpha: Mat<c64>,
    /// as-found readings A per row (SI 0-pk); `None` for rows without data
    pub baseline: Vec<Option<c64>>,
    /// source of each plane's column
    pub sources: Vec<Source>,
    /// largest relative misfit of the runs per row (0 when exactly determined)
    pub misfit: Vec<f64>,
    /// warnings
    pub warnings: Vec<Warning>,
}

/// Relative size of the reading change below which a trial run is flagged as weak.
pub const WEAK_TRIAL: f64 = 0.1;

/// Solve a small complex least-squares problem `X p ≈ y` by SVD; returns (p, rank ok).
pub(crate) fn small_lstsq(x: &Mat<c64>, y: &[c64]) -> Result<(Vec<c64>, f64)> {
    let n = x.ncols();
    // scale columns to unit norm for the rank test
    let mut xs = x.clone();
    let mut sc = vec![1.0; n];
    for j in 0..n {
        let nrm = (0..x.nrows())
            .map(|i| x[(i, j)].norm_sqr())
            .sum::<f64>()
            .sqrt();
        sc[j] = if nrm > 0.0 { nrm } else { 1.0 };
        for i in 0..x.nrows() {
            xs[(i, j)] = x[(i, j)] / sc[j];
        }
    }
    let svd = xs
        .thin_svd()
        .map_err(|e| BalanceError::numerical("influence-coefficient fit", format!("{e:?}")))?;
    let s: Vec<f64> = (0..n.min(x.nrows())).map(|k| svd.S()[k].re).collect();
    let smax = s.first().copied().unwrap_or(0.0);
    let smin = if x.nrows() >= n {
        s.last().copied().unwrap_or(0.0)
    } else {
        0.0
    };
    let rcond = if smax > 0.0 { smin / smax } else { 0.0 };
    let u = svd.U();
    let v = svd.V();
    let mut p = vec![c64::new(0.0, 0.0); n];
    for k in 0..s.len() {
        if s[k] <= 1e-12 * smax {
            continue;
        }
        let mut uy = c64::new(0.0, 0.0);
        for i in 0..x.nrows() {
            uy += u[(i, k)].conj() * y[i];
        }
        let f = uy / s[k];
        for j in 0..n {
            p[j] += v[(j, k)] * f;
        }
    }
    for j in 0..n {
        p[j] /= sc[j];
    }
    Ok((p, rcond))
}

/// Build the influence coefficients of a job. `model` holds the model-predicted columns
/// (rows × planes) when the job has a rotor model; `use_model[j]` says which planes take them.
pub fn build(job: &Job, model: Option<&Mat<c64>>, use_model: &[bool]) -> Result<Influence> {
    let nr = job.n_rows();
    let np = job.planes.len();
    let mut warnings = Vec::new();
    let mut sources = vec![Source::TrialRuns; np];
    let mut known: Vec<Option<Vec<Option<c64>>>> = vec![None; np];
    for g in &job.given {
        known[g.plane] = Some(g.values.clone());
        sources[g.plane] = Source::Given;
    }
    if let Some(m) = model {
        for j in 0..np {
            if use_model[j] {
                known[j] = Some((0..nr).map(|i| Some(m[(i, j)])).collect());
                sources[j] = Source::Model;
            }
        }
    }
    if job.runs.is_empty() {
        return Err(BalanceError::invalid(
            "runs",
            "no run with readings: add the as-found run ([[runs]] name = \"as found\", readings = {...})",
        ));
    }
    // planes whose weight changes between runs have trial data
    let varies = |j: usize| {
        let w0 = job.runs[0].state[j];
        job.runs.iter().any(|r| (r.state[j] - w0).norm() > 0.0)
    };
    let unknown: Vec<usize> = (0..np).filter(|&j| known[j].is_none()).collect();
    for &j in &unknown {
        if !varies(j) {
            return Err(BalanceError::invalid(
                format!("planes[{j}]"),
                format!(
                    "plane '{}' has no trial run (no run adds or removes a weight in it) and no coefficients given ([[coefficients]]) or predicted ([model])",
                    job.planes[j].name
                ),
            ));
        }
    }
    let mut alpha = Mat::<c64>::zeros(nr, np);
    for (j, k) in known.iter().enumerate() {
        if let Some(v) = k {
            for i in 0..nr {
                alpha[(i, j)] = v[i].unwrap_or(c64::new(f64::NAN, f64::NAN));
            }
        }
    }
    let mut baseline = vec![None; nr];
    let mut misfit = vec![0.0; nr];
    for i in 0..nr {
        let runs: Vec<(usize, c64)> = job
            .runs
            .iter()
            .enumerate()
            .filter_map(|(r, run)| match run.readings[i] {
                Some(Reading::Vector(z)) => Some((r, z)),
                _ => None,
            })
            .collect();
        if runs.is_empty() {
            continue;
        }
        // known columns must be defined at this row
        for (j, k) in known.iter().enumerate() {
            if let Some(v) = k
                && v[i].is_none()
            {
                return Err(BalanceError::invalid(
                    format!("coefficients of plane '{}'", job.planes[j].name),
                    format!("no coefficient for {}", job.row_label(i)),
                ));
            }
        }
        let nu = unknown.len();
        let mut x = Mat::<c64>::zeros(runs.len(), 1 + nu);
        let mut y = vec![c64::new(0.0, 0.0); runs.len()];
        for (q, &(r, z)) in runs.iter().enumerate() {
            let st = &job.runs[r].state;
            let mut rhs = z;
            for j in 0..np {
                if known[j].is_some() {
                    rhs -= alpha[(i, j)] * st[j];
                }
            }
            y[q] = rhs;
            x[(q, 0)] = c64::new(1.0, 0.0);
            for (c, &j) in unknown.iter().enumerate() {
                x[(q, 1 + c)] = st[j];
            }
        }
        if runs.len() < 1 + nu {
            return Err(BalanceError::invalid(
                "runs",
                format!(
                    "{} has readings in {} run(s); the as-found run and one trial run per plane fitted from trials ({} planes) are needed",
                    job.row_label(i),
                    runs.len(),
                    nu
                ),
            ));
        }
        let (p, rcond) = small_lstsq(&x, &y)?;
        if rcond < 1e-9 {
            return Err(BalanceError::invalid(
                "runs",
                format!(
                    "the runs with readings at {} do not separate the planes' effects (trial weights of two planes always changed together, or a plane's trial weight never changed between the runs read here)",
                    job.row_label(i)
                ),
            ));
        }
        baseline[i] = Some(p[0]);
        for (c, &j) in unknown.iter().enumerate() {
            alpha[(i, j)] = p[1 + c];
        }
        if runs.len() > 1 + nu {
            let zmax = y.iter().map(|v| v.norm()).fold(0.0, f64::max);
            let mut e: f64 = 0.0;
            for q in 0..runs.len() {
                let mut fit = c64::new(0.0, 0.0);
                for c in 0..=nu {
                    fit += x[(q, c)] * p[c];
                }
                e = e.max((fit - y[q]).norm());
            }
            misfit[i] = if zmax > 0.0 { e / zmax } else { 0.0 };
        }
    }
    trial_effects(job, &unknown, &alpha, &mut warnings)?;
    let worst = misfit.iter().cloned().fold(0.0, f64::max);
    if worst > 0.1 {
        let i = misfit.iter().position(|m| *m == worst).unwrap_or(0);
        warnings.push(Warning::new(
            "runs_inconsistent",
            format!(
                "the runs do not fit one linear influence model: at {} the misfit is {:.0} % of the largest reading (nonlinearity, changed operating conditions or a reading error)",
                job.row_label(i),
                100.0 * worst
            ),
        ));
    }
    if baseline.iter().all(|b| b.is_none()) {
        return Err(BalanceError::invalid(
            "runs",
            "no run has amplitude@phase readings",
        ));
    }
    Ok(Influence {
        alpha,
        baseline,
        sources,
        misfit,
        warnings,
    })
}

/// Checks that every plane fitted from trial runs changed the readings: the largest change its
/// trial weights made, `max_i |α_ij| · max_r |w_rj − w_0j|`, against the largest reading of any
/// run. Zero (round-off) is an error naming the first run that changed the plane's weight;
/// below [`WEAK_TRIAL`] of the largest reading it warns `weak_trial`. The effect is judged
/// from the fitted coefficients, not by comparing consecutive runs: a run that removes one
/// trial and adds another may leave the readings unchanged with both coefficients non-zero
/// (planes with the same effect, which Darlow's test reports), and a trial that changed
/// nothing may follow a run whose readings differed.
fn trial_effects(
    job: &Job,
    unknown: &[usize],
    alpha: &Mat<c64>,
    warnings: &mut Vec<Warning>,
) -> Result<()> {
    let zmax = job
        .runs
        .iter()
        .flat_map(|r| r.readings.iter())
        .filter_map(|z| match z {
            Some(Reading::Vector(z)) => Some(z.norm()),
            _ => None,
        })
        .fold(0.0, f64::max);
    if zmax == 0.0 {
        return Ok(());
    }
    for &j in unknown {
        let w0 = job.runs[0].state[j];
        let dw = job
            .runs
            .iter()
            .map(|r| (r.state[j] - w0).norm())
            .fold(0.0, f64::max);
        let Some(r) = job.runs.iter().position(|r| (r.state[j] - w0).norm() > 0.0) else {
            continue;
        };
        let amax = (0..alpha.nrows())
            .map(|i| alpha[(i, j)].norm())
            .filter(|a| a.is_finite())
            .fold(0.0, f64::max);
        let effect = amax * dw;
        let (run, plane) = (&job.runs[r].name, &job.planes[j].name);
        if effect <= 1e-9 * zmax {
            return Err(BalanceError::invalid(
                format!("runs[{r}]"),
                format!(
                    "run '{run}' changed the weight in plane '{plane}' but no reading changed beyond round-off: its influence coefficient would be zero. Was the trial weight fitted, large enough, and were the readings taken anew?"
                ),
            ));
        }
        if effect < WEAK_TRIAL * zmax {
            warnings.push(Warning::new(
                "weak_trial",
                format!(
                    "the trial weight in plane '{plane}' (run '{run}') changed the readings by at most {:.1} % of the largest reading; aim for a change of 30 % in amplitude or 30 deg in phase (a larger trial weight)",
                    100.0 * effect / zmax
                ),
            ));
        }
    }
    Ok(())
}

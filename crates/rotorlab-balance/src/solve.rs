//! Correction weights from influence coefficients: least squares (Goodman 1964), weighted
//! least squares, min-max (a second-order cone program solved with Clarabel), weight limits
//! per plane, the condition number and Darlow's test for non-independent planes.
//!
//! The residual readings of a correction `x` (complex, one per unknown) are
//! `r = b + M x` (`M`: rows × unknowns, `b`: as-found readings). With row weights `d_i > 0`:
//!
//! - least squares: minimise `Σ |d_i r_i|²`; without limits
//!   `x = −(D M)⁺ D b` by SVD (minimum-norm when there are fewer rows than unknowns);
//! - min-max: minimise `t` subject to `|d_i r_i| ≤ t` for every row — one 3-dimensional
//!   second-order cone per row (`(t, Re d_i r_i, Im d_i r_i)`);
//! - limits `|(L x)_j| ≤ l_j` (kg·m) are further 3-dimensional cones; least squares with
//!   limits becomes `min t, ‖D r‖₂ ≤ t` (one cone of dimension 2N+1) plus the limit cones.
//!
//! The cone programs are scaled (readings by their largest weighted value, each unknown by
//! its column norm) before they are handed to the solver.

#![allow(clippy::needless_range_loop)]

use crate::error::{BalanceError, Result};
use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettings, DefaultSolver, IPSolver, SolverStatus, SupportedConeT};
use faer::{Mat, c64};
use serde::Serialize;

/// What is minimised.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Objective {
    /// the (weighted) sum of squared residual magnitudes
    LeastSquares,
    /// the largest (weighted) residual magnitude
    MinMax,
}

/// A solved correction.
#[derive(Debug, Clone)]
pub struct Solution {
    /// the unknowns (kg·m, complex), one per column of `M`
    pub x: Vec<c64>,
    /// residual readings `b + M x` (unweighted)
    pub residual: Vec<c64>,
    /// cone-solver iterations (`None` for the closed-form least squares)
    pub iterations: Option<u32>,
    /// `true` when the cone solver stopped at reduced accuracy
    pub reduced_accuracy: bool,
}

/// `b + M x`.
pub fn residual(m: &Mat<c64>, b: &[c64], x: &[c64]) -> Vec<c64> {
    (0..m.nrows())
        .map(|i| {
            let mut r = b[i];
            for (k, xk) in x.iter().enumerate() {
                r += m[(i, k)] * xk;
            }
            r
        })
        .collect()
}

fn weighted(m: &Mat<c64>, d: &[f64]) -> Mat<c64> {
    Mat::from_fn(m.nrows(), m.ncols(), |i, j| m[(i, j)] * d[i])
}

/// Singular values of `M`, descending.
pub fn singular_values(m: &Mat<c64>) -> Result<Vec<f64>> {
    if m.nrows() == 0 || m.ncols() == 0 {
        return Ok(vec![]);
    }
    let s = m
        .singular_values()
        .map_err(|e| BalanceError::numerical("singular value decomposition", format!("{e:?}")))?;
    Ok(s)
}

/// 2-norm condition number σ_max/σ_min of `M` (`None` when σ_min = 0 or there are fewer
/// rows than columns: the problem is then rank deficient).
pub fn condition_number(m: &Mat<c64>) -> Result<Option<f64>> {
    let s = singular_values(m)?;
    if m.nrows() < m.ncols() || s.is_empty() {
        return Ok(None);
    }
    let (a, b) = (s[0], s[s.len() - 1]);
    Ok((b > 1e-14 * a && b > 0.0).then(|| a / b))
}

/// Unconstrained weighted least squares `x = −(D M)⁺ D b` (minimum norm). Returns the
/// solution and the numerical rank.
pub fn least_squares(m: &Mat<c64>, b: &[c64], d: &[f64]) -> Result<(Solution, usize)> {
    let dm = weighted(m, d);
    let db: Vec<c64> = b.iter().zip(d).map(|(v, w)| -*v * *w).collect();
    let n = m.ncols();
    let svd = dm
        .thin_svd()
        .map_err(|e| BalanceError::numerical("least squares (SVD)", format!("{e:?}")))?;
    let k = n.min(m.nrows());
    let s: Vec<f64> = (0..k).map(|i| svd.S()[i].re).collect();
    let smax = s.first().copied().unwrap_or(0.0);
    let (u, v) = (svd.U(), svd.V());
    let mut x = vec![c64::new(0.0, 0.0); n];
    let mut rank = 0;
    for q in 0..k {
        if s[q] <= 1e-12 * smax || s[q] == 0.0 {
            continue;
        }
        rank += 1;
        let mut uy = c64::new(0.0, 0.0);
        for i in 0..m.nrows() {
            uy += u[(i, q)].conj() * db[i];
        }
        let f = uy / s[q];
        for j in 0..n {
            x[j] += v[(j, q)] * f;
        }
    }
    let residual = residual(m, b, &x);
    Ok((
        Solution {
            x,
            residual,
            iterations: None,
            reduced_accuracy: false,
        },
        rank,
    ))
}

/// Limits `|(L x)_j| ≤ l_j` on linear combinations of the unknowns (for plain weight limits
/// `L` is the identity restricted to the limited planes).
#[derive(Debug, Clone)]
pub struct Limits {
    /// rows of `L`
    pub map: Mat<c64>,
    /// the limits l_j (kg·m)
    pub values: Vec<f64>,
}

/// Solve the cone program of `objective` with optional `limits`.
pub fn cone(
    m: &Mat<c64>,
    b: &[c64],
    d: &[f64],
    objective: Objective,
    limits: Option<&Limits>,
) -> Result<Solution> {
    let (nr, n) = (m.nrows(), m.ncols());
    let sa = b
        .iter()
        .zip(d)
        .map(|(v, w)| v.norm() * w)
        .fold(0.0, f64::max);
    if sa == 0.0 || n == 0 {
        let x = vec![c64::new(0.0, 0.0); n];
        return Ok(Solution {
            residual: residual(m, b, &x),
            x,
            iterations: Some(0),
            reduced_accuracy: false,
        });
    }
    // column scales
    let cs: Vec<f64> = (0..n)
        .map(|k| {
            let s = (0..nr)
                .map(|i| (m[(i, k)] * d[i]).norm_sqr())
                .sum::<f64>()
                .sqrt();
            if s > 0.0 { s } else { 1.0 }
        })
        .collect();
    // scaled: r̂ = b̂ + M̂ y with x_k = y_k·sa/cs_k
    let mh = Mat::from_fn(nr, n, |i, k| m[(i, k)] * d[i] / cs[k]);
    let bh: Vec<c64> = b.iter().zip(d).map(|(v, w)| *v * *w / sa).collect();
    // variables: [t, Re y_1, Im y_1, ...]
    let nv = 1 + 2 * n;
    let mut cols: Vec<Vec<(usize, f64)>> = vec![Vec::new(); nv];
    let mut rhs: Vec<f64> = Vec::new();
    let mut cones: Vec<SupportedConeT<f64>> = Vec::new();
    let mut row = 0usize;
    // push one cone row: s = rhs − A x, with A entries given as (var, value)
    let mut push = |entries: &[(usize, f64)], r: f64, cols: &mut Vec<Vec<(usize, f64)>>| {
        for &(v, a) in entries {
            if a != 0.0 {
                cols[v].push((row, a));
            }
        }
        rhs.push(r);
        row += 1;
    };
    let residual_rows = |i: usize| -> ([Vec<(usize, f64)>; 2], [f64; 2]) {
        // Re r̂_i = Re b̂ + Σ (Re M̂ Re y − Im M̂ Im y); s = b − A x ⇒ A = −coefficients
        let mut re = Vec::with_capacity(2 * n);
        let mut im = Vec::with_capacity(2 * n);
        for k in 0..n {
            let a = mh[(i, k)];
            re.push((1 + 2 * k, -a.re));
            re.push((2 + 2 * k, a.im));
            im.push((1 + 2 * k, -a.im));
            im.push((2 + 2 * k, -a.re));
        }
        ([re, im], [bh[i].re, bh[i].im])
    };
    match objective {
        Objective::MinMax => {
            for i in 0..nr {
                let ([re, im], [br, bi]) = residual_rows(i);
                push(&[(0, -1.0)], 0.0, &mut cols);
                push(&re, br, &mut cols);
                push(&im, bi, &mut cols);
                cones.push(SupportedConeT::SecondOrderConeT(3));
            }
        }
        Objective::LeastSquares => {
            push(&[(0, -1.0)], 0.0, &mut cols);
            for i in 0..nr {
                let ([re, im], [br, bi]) = residual_rows(i);
                push(&re, br, &mut cols);
                push(&im, bi, &mut cols);
            }
            cones.push(SupportedConeT::SecondOrderConeT(1 + 2 * nr));
        }
    }
    if let Some(l) = limits {
        for (j, &lim) in l.values.iter().enumerate() {
            // |Σ_k L_jk x_k| ≤ lim with x_k = y_k sa/cs_k, i.e. |Σ_k L_jk y_k / cs_k| ≤ lim/sa
            let mut re = Vec::new();
            let mut im = Vec::new();
            for k in 0..n {
                let a = l.map[(j, k)] / cs[k];
                re.push((1 + 2 * k, -a.re));
                re.push((2 + 2 * k, a.im));
                im.push((1 + 2 * k, -a.im));
                im.push((2 + 2 * k, -a.re));
            }
            push(&[], lim / sa, &mut cols);
            push(&re, 0.0, &mut cols);
            push(&im, 0.0, &mut cols);
            cones.push(SupportedConeT::SecondOrderConeT(3));
        }
    }
    let nrows = rhs.len();
    let mut colptr = vec![0usize];
    let mut rowval = Vec::new();
    let mut nzval = Vec::new();
    for c in &cols {
        let mut c = c.clone();
        c.sort_by_key(|e| e.0);
        for (r, v) in c {
            rowval.push(r);
            nzval.push(v);
        }
        colptr.push(rowval.len());
    }
    let a = CscMatrix::new(nrows, nv, colptr, rowval, nzval);
    let p = CscMatrix::new(nv, nv, vec![0; nv + 1], vec![], vec![]);
    let mut q = vec![0.0; nv];
    q[0] = 1.0;
    let settings = DefaultSettings {
        verbose: false,
        max_iter: 200,
        ..DefaultSettings::default()
    };
    let mut solver = DefaultSolver::new(&p, &q, &a, &rhs, &cones, settings)
        .map_err(|e| BalanceError::numerical("cone program set-up", format!("{e:?}")))?;
    solver.solve();
    let sol = &solver.solution;
    let reduced = match sol.status {
        SolverStatus::Solved => false,
        SolverStatus::AlmostSolved => true,
        SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => {
            return Err(BalanceError::numerical(
                "cone program",
                "infeasible: the weight limits cannot be met",
            ));
        }
        s => {
            return Err(BalanceError::numerical(
                "cone program",
                format!(
                    "the solver stopped with status {s:?} after {} iterations",
                    sol.iterations
                ),
            ));
        }
    };
    let x: Vec<c64> = (0..n)
        .map(|k| c64::new(sol.x[1 + 2 * k], sol.x[2 + 2 * k]) * (sa / cs[k]))
        .collect();
    Ok(Solution {
        residual: residual(m, b, &x),
        x,
        iterations: Some(sol.iterations),
        reduced_accuracy: reduced,
    })
}

/// Darlow's significance factor of one plane.
#[derive(Debug, Clone, Serialize)]
pub struct Significance {
    /// plane index (into the columns given)
    pub column: usize,
    /// norm of the part of the plane's influence vector not explained by the planes before it
    /// in the order, over its norm (1: independent, 0: a combination of the others)
    pub significance: f64,
}

/// Darlow's test for non-independent balance planes (Darlow, *Balancing of High-Speed
/// Machinery*, 1989, ch. 6, as transcribed in hsbalance): order the columns of `M` by
/// decreasing norm, orthogonalise them in that order by Gram–Schmidt, and report for each the
/// ratio of its orthogonal remainder to its norm. The first column has significance 1.
pub fn darlow(m: &Mat<c64>) -> Vec<Significance> {
    let (nr, n) = (m.nrows(), m.ncols());
    let norm = |v: &[c64]| v.iter().map(|z| z.norm_sqr()).sum::<f64>().sqrt();
    let cols: Vec<Vec<c64>> = (0..n)
        .map(|k| (0..nr).map(|i| m[(i, k)]).collect())
        .collect();
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|a, b| norm(&cols[*b]).total_cmp(&norm(&cols[*a])));
    let largest = order.first().map(|&k| norm(&cols[k])).unwrap_or(0.0);
    let mut basis: Vec<Vec<c64>> = Vec::new();
    let mut out = Vec::new();
    for &k in &order {
        let u = &cols[k];
        let nu = norm(u);
        if nu <= 1e-12 * largest {
            // a column of round-off: no effect of its own (its "remainder" would be noise)
            out.push(Significance {
                column: k,
                significance: 0.0,
            });
            continue;
        }
        let mut v = u.clone();
        // modified Gram–Schmidt, twice for stability
        for _ in 0..2 {
            for e in &basis {
                let mut p = c64::new(0.0, 0.0);
                for i in 0..nr {
                    p += e[i].conj() * v[i];
                }
                for i in 0..nr {
                    v[i] -= p * e[i];
                }
            }
        }
        let nv = norm(&v);
        out.push(Significance {
            column: k,
            significance: if nu > 0.0 { nv / nu } else { 0.0 },
        });
        if nv > 1e-14 * nu.max(f64::MIN_POSITIVE) {
            basis.push(v.iter().map(|z| z / nv).collect());
        }
    }
    out
}

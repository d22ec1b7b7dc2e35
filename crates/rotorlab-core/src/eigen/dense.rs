//! Dense solution of the quadratic eigenproblem `(λ² M + λ D + K) u = 0` for all roots.
//!
//! The problem is written in first-order form `A z = λ B z` with `z = [u; λu]`,
//! `A = [[0, I], [−K, −D]]`, `B = [[I, 0], [0, M]]`, and solved as the standard eigenproblem of
//! the shift-inverted matrix `T = (A − σB)⁻¹ B`, whose eigenvalues are `μ = 1/(λ − σ)`. This
//! needs only `P(σ) = K + σD + σ²M` to be invertible, so a singular mass matrix (massless
//! rotational DOFs of a lumped model) is allowed: its infinite roots map to μ = 0 and are
//! dropped. The shift is σ = 0 when K is invertible; otherwise (free-free structures, rigid-body
//! modes) a small negative real shift is used, which keeps the arithmetic real.

use super::{EigenPair, keep_upper, normalize};
use crate::error::{CoreError, Result};
use faer::linalg::solvers::{FullPivLu, PartialPivLu, Solve};
use faer::{Mat, MatRef, c64};

/// Validate a square, finite matrix of size n.
pub(crate) fn check_square(name: &str, a: MatRef<'_, f64>, n: usize) -> Result<()> {
    if a.nrows() != n || a.ncols() != n {
        return Err(CoreError::Shape {
            what: name.to_string(),
            expected: format!("{n}x{n}"),
            got: format!("{}x{}", a.nrows(), a.ncols()),
        });
    }
    for j in 0..n {
        for i in 0..n {
            if !a[(i, j)].is_finite() {
                return Err(CoreError::invalid(
                    name,
                    format!("entry ({i}, {j}) is {}; matrices must be finite", a[(i, j)]),
                ));
            }
        }
    }
    Ok(())
}

/// Largest matrix for which [`real_eigen`] uses the unblocked real QR.
const LAHQR_MAX: usize = 300;

/// Eigenvalues and right eigenvectors of a real square matrix with explicit parallelism
/// (faer's `Mat::eigen` uses the global setting, which wakes the thread pool even for tiny
/// matrices inside parallel sweeps).
pub fn real_eigen(a: MatRef<'_, f64>, par: faer::Par) -> Result<(Vec<c64>, Mat<c64>)> {
    use faer::dyn_stack::{MemBuffer, MemStack};
    use faer::linalg::evd::{ComputeEigenvectors, evd_cplx, evd_real, evd_scratch};
    let n = a.nrows();
    let (vals, mut vecs) = if n <= LAHQR_MAX {
        // the plain double-shift QR (lahqr): faer's aggressive early deflation was seen to loop
        // forever in its 2×2 Schur-block swaps on shift-inverted state matrices with widely
        // spread, nearly defective eigenvalues
        let mut params: faer::Spec<faer::linalg::evd::EvdParams, f64> = Default::default();
        params.schur.blocking_threshold = usize::MAX;
        let mut u = Mat::<f64>::zeros(n, n);
        let mut s_re = faer::diag::Diag::<f64>::zeros(n);
        let mut s_im = faer::diag::Diag::<f64>::zeros(n);
        let mut mem = MemBuffer::new(evd_scratch::<f64>(
            n,
            ComputeEigenvectors::No,
            ComputeEigenvectors::Yes,
            par,
            params,
        ));
        evd_real(
            a,
            s_re.as_mut(),
            s_im.as_mut(),
            None,
            Some(u.as_mut()),
            par,
            MemStack::new(&mut mem),
            params,
        )
        .map_err(|e| CoreError::Eigen(format!("{e:?}")))?;
        let mut vals = vec![c64::new(0.0, 0.0); n];
        let mut vecs = Mat::<c64>::zeros(n, n);
        let mut j = 0;
        while j < n {
            if s_im[j] == 0.0 {
                vals[j] = c64::new(s_re[j], 0.0);
                for i in 0..n {
                    vecs[(i, j)] = c64::new(u[(i, j)], 0.0);
                }
                j += 1;
            } else {
                vals[j] = c64::new(s_re[j], s_im[j]);
                vals[j + 1] = c64::new(s_re[j], -s_im[j]);
                for i in 0..n {
                    vecs[(i, j)] = c64::new(u[(i, j)], u[(i, j + 1)]);
                    vecs[(i, j + 1)] = c64::new(u[(i, j)], -u[(i, j + 1)]);
                }
                j += 2;
            }
        }
        (vals, vecs)
    } else {
        // larger matrices: the complex multishift QR (its Schur form has no 2×2 blocks to swap)
        let ac = Mat::from_fn(n, n, |i, j| c64::new(a[(i, j)], 0.0));
        let mut u = Mat::<c64>::zeros(n, n);
        let mut s = faer::diag::Diag::<c64>::zeros(n);
        let mut mem = MemBuffer::new(evd_scratch::<c64>(
            n,
            ComputeEigenvectors::No,
            ComputeEigenvectors::Yes,
            par,
            Default::default(),
        ));
        evd_cplx(
            ac.as_ref(),
            s.as_mut(),
            None,
            Some(u.as_mut()),
            par,
            MemStack::new(&mut mem),
            Default::default(),
        )
        .map_err(|e| CoreError::Eigen(format!("{e:?}")))?;
        // a real eigenvalue comes out with a rounding-level imaginary part of either sign:
        // make it real (the eigenvalues of a real matrix are real or come in conjugate pairs)
        let vals = (0..n)
            .map(|i| {
                let v = s[i];
                if v.im.abs() <= 1e-12 * v.norm() {
                    c64::new(v.re, 0.0)
                } else {
                    v
                }
            })
            .collect::<Vec<_>>();
        (vals, u)
    };
    repair_eigenvectors(a, &vals, &mut vecs);
    Ok((vals, vecs))
}

/// Eigenvectors of repeated eigenvalues (an isotropic rotor at zero speed has every mode
/// twice) are not determined by the Schur form to full accuracy: back-substitution through the
/// nearly singular diagonal can leave a vector far from the eigenspace. Every vector whose
/// residual ‖Ay − λy‖ exceeds 1e-10‖A‖‖y‖ is recomputed by two steps of inverse iteration with a
/// slightly shifted λ (one factorisation per cluster of equal eigenvalues, distinct start
/// vectors, orthogonalised within the cluster), which gives an accurate basis of the eigenspace.
fn repair_eigenvectors(a: MatRef<'_, f64>, vals: &[c64], vecs: &mut Mat<c64>) {
    let n = a.nrows();
    if n == 0 {
        return;
    }
    let anorm = (0..n)
        .flat_map(|j| (0..n).map(move |i| (i, j)))
        .map(|(i, j)| a[(i, j)] * a[(i, j)])
        .sum::<f64>()
        .sqrt();
    if anorm == 0.0 {
        return;
    }
    // residuals of all vectors at once: A·Re(Y) and A·Im(Y) by two real products
    let yr = Mat::from_fn(n, n, |i, j| vecs[(i, j)].re);
    let yi = Mat::from_fn(n, n, |i, j| vecs[(i, j)].im);
    let mut ar = Mat::<f64>::zeros(n, n);
    let mut ai = Mat::<f64>::zeros(n, n);
    faer::linalg::matmul::matmul(
        ar.as_mut(),
        faer::Accum::Replace,
        a,
        yr.as_ref(),
        1.0,
        faer::Par::Seq,
    );
    faer::linalg::matmul::matmul(
        ai.as_mut(),
        faer::Accum::Replace,
        a,
        yi.as_ref(),
        1.0,
        faer::Par::Seq,
    );
    let bad: Vec<usize> = (0..n)
        .filter(|&j| {
            let mut r = 0.0;
            let mut yn = 0.0;
            for i in 0..n {
                let ay = c64::new(ar[(i, j)], ai[(i, j)]);
                r += (ay - vals[j] * vecs[(i, j)]).norm_sqr();
                yn += vecs[(i, j)].norm_sqr();
            }
            (r / yn.max(f64::MIN_POSITIVE)).sqrt() / anorm > 1e-10
        })
        .collect();
    if bad.is_empty() {
        return;
    }
    let residual = |y: &[c64], l: c64| -> f64 {
        let mut r = 0.0;
        let mut yn = 0.0;
        for i in 0..n {
            let mut s = -l * y[i];
            for j in 0..n {
                s += y[j] * a[(i, j)];
            }
            r += s.norm_sqr();
            yn += y[i].norm_sqr();
        }
        (r / yn.max(f64::MIN_POSITIVE)).sqrt() / anorm
    };
    let col = |m: &Mat<c64>, j: usize| -> Vec<c64> { (0..n).map(|i| m[(i, j)]).collect() };
    let mut done = vec![false; n];
    for &j in &bad {
        if done[j] {
            continue;
        }
        let lam = vals[j];
        let tol = 1e-6 * lam.norm().max(1e-12 * anorm);
        let cluster: Vec<usize> = bad
            .iter()
            .copied()
            .filter(|&i| !done[i] && (vals[i] - lam).norm() <= tol)
            .collect();
        let mu = lam + c64::new(0.6, 0.8) * (1e-9 * (lam.norm() + 1e-12 * anorm));
        let shifted = Mat::from_fn(n, n, |r, c| {
            c64::new(a[(r, c)], 0.0) - if r == c { mu } else { c64::new(0.0, 0.0) }
        });
        let lu = PartialPivLu::new(shifted.as_ref());
        let mut basis: Vec<Vec<c64>> = Vec::with_capacity(cluster.len());
        for (k, &i) in cluster.iter().enumerate() {
            let mut y = Mat::from_fn(n, 1, |r, _| {
                let t = ((r * 7919 + k * 104_729 + 13) % 1009) as f64 / 1009.0;
                c64::new(1.0 + t, 0.5 - t)
            });
            for _ in 0..2 {
                y = lu.solve(y.as_ref());
                let nrm = (0..n).map(|r| y[(r, 0)].norm_sqr()).sum::<f64>().sqrt();
                if !(nrm.is_finite() && nrm > 0.0) {
                    break;
                }
                for r in 0..n {
                    y[(r, 0)] /= nrm;
                }
            }
            let mut v: Vec<c64> = (0..n).map(|r| y[(r, 0)]).collect();
            for b in &basis {
                let proj: c64 = b.iter().zip(&v).map(|(x, z)| x.conj() * z).sum();
                for (z, x) in v.iter_mut().zip(b) {
                    *z -= proj * x;
                }
            }
            let nrm = v.iter().map(|z| z.norm_sqr()).sum::<f64>().sqrt();
            if !(nrm.is_finite() && nrm > 0.0) {
                continue;
            }
            v.iter_mut().for_each(|z| *z /= nrm);
            if residual(&v, vals[i]) < residual(&col(vecs, i), vals[i]) {
                for r in 0..n {
                    vecs[(r, i)] = v[r];
                }
            }
            basis.push(v);
            done[i] = true;
        }
    }
}

/// Ratio of the smallest to largest pivot of a full-pivoting LU: a rank-revealing estimate of
/// 1/cond.
pub(crate) fn pivot_ratio(a: MatRef<'_, f64>) -> f64 {
    let n = a.nrows();
    if n == 0 {
        return 1.0;
    }
    let lu = FullPivLu::new(a);
    let u = lu.U();
    let mut mx: f64 = 0.0;
    let mut mn = f64::INFINITY;
    for i in 0..n {
        let v = u[(i, i)].abs();
        mx = mx.max(v);
        mn = mn.min(v);
    }
    if mx == 0.0 { 0.0 } else { mn / mx }
}

/// Pivot ratio below which K is treated as singular and a shift is used.
pub const SINGULAR_PIVOT_RATIO: f64 = 1e-13;

/// Shift used when K is singular: σ = −1e-6 · sqrt(tr K / tr M) (a small fraction of the
/// highest natural frequency scale; see docs/numerics.md).
pub fn rigid_body_shift(trace_k: f64, trace_m: f64) -> f64 {
    if trace_k > 0.0 && trace_m > 0.0 {
        -1e-6 * (trace_k / trace_m).sqrt()
    } else {
        -1.0
    }
}

/// DOFs whose rows and columns of M and D are all zero (massless, undamped): they carry no
/// dynamics of their own and are eliminated exactly by static condensation.
pub(crate) fn static_dofs(m: MatRef<'_, f64>, d: MatRef<'_, f64>) -> Vec<usize> {
    let n = m.nrows();
    (0..n)
        .filter(|&i| {
            (0..n).all(|j| {
                m[(i, j)] == 0.0 && m[(j, i)] == 0.0 && d[(i, j)] == 0.0 && d[(j, i)] == 0.0
            })
        })
        .collect()
}

/// Static condensation of the DOFs `b` out of `(M, D, K)`: returns the reduced matrices over
/// the kept DOFs `a` and the recovery matrix `R = −K_bb⁻¹ K_ba` (u_b = R u_a).
#[allow(clippy::type_complexity)]
pub(crate) fn condense(
    m: MatRef<'_, f64>,
    d: MatRef<'_, f64>,
    k: MatRef<'_, f64>,
    b: &[usize],
) -> Result<(Vec<usize>, Mat<f64>, Mat<f64>, Mat<f64>, Mat<f64>)> {
    let n = m.nrows();
    let a: Vec<usize> = (0..n).filter(|i| !b.contains(i)).collect();
    let sub = |x: MatRef<'_, f64>, r: &[usize], c: &[usize]| {
        Mat::from_fn(r.len(), c.len(), |i, j| x[(r[i], c[j])])
    };
    let kbb = sub(k, b, b);
    if pivot_ratio(kbb.as_ref()) <= SINGULAR_PIVOT_RATIO {
        return Err(CoreError::Singular {
            what: "stiffness of the massless DOFs".into(),
            hint: "some DOFs have neither mass, damping nor stiffness (e.g. an unrestrained rotation of a lumped-mass model without rotary inertia)".into(),
        });
    }
    let kba = sub(k, b, &a);
    let r = -PartialPivLu::new(kbb.as_ref()).solve(kba.as_ref());
    let kab = sub(k, &a, b);
    let kr = sub(k, &a, &a) + &kab * &r;
    Ok((a.clone(), sub(m, &a, &a), sub(d, &a, &a), kr, r))
}

/// All finite roots of `(λ² M + λ D + K) u = 0` with `Im λ ≥ 0`, sorted by |λ|, with unit
/// displacement eigenvectors.
///
/// DOFs without mass and damping are condensed out first (exact); their eigenvector entries are
/// recovered from the static relation.
///
/// Errors: shapes, non-finite entries, or `K + σD + σ²M` singular for every tried shift.
pub fn quadratic_eigen(
    m: MatRef<'_, f64>,
    d: MatRef<'_, f64>,
    k: MatRef<'_, f64>,
) -> Result<Vec<EigenPair>> {
    let n = m.nrows();
    check_square("M", m, n)?;
    check_square("C", d, n)?;
    check_square("K", k, n)?;
    if n == 0 {
        return Ok(Vec::new());
    }
    let b = static_dofs(m, d);
    if !b.is_empty() && b.len() < n {
        let (a, mr, dr, kr, r) = condense(m, d, k, &b)?;
        let reduced = quadratic_eigen_full(mr.as_ref(), dr.as_ref(), kr.as_ref())?;
        return Ok(reduced
            .into_iter()
            .map(|p| {
                let mut v = vec![c64::new(0.0, 0.0); n];
                for (ia, &ga) in a.iter().enumerate() {
                    v[ga] = p.vector[ia];
                }
                for (ib, &gb) in b.iter().enumerate() {
                    let mut s = c64::new(0.0, 0.0);
                    for (ia, ua) in p.vector.iter().enumerate() {
                        s += *ua * r[(ib, ia)];
                    }
                    v[gb] = s;
                }
                normalize(&mut v);
                EigenPair {
                    lambda: p.lambda,
                    vector: v,
                }
            })
            .collect());
    }
    quadratic_eigen_full(m, d, k)
}

fn quadratic_eigen_full(
    m: MatRef<'_, f64>,
    d: MatRef<'_, f64>,
    k: MatRef<'_, f64>,
) -> Result<Vec<EigenPair>> {
    let n = m.nrows();
    let tr_k: f64 = (0..n).map(|i| k[(i, i)].abs()).sum();
    let tr_m: f64 = (0..n).map(|i| m[(i, i)].abs()).sum();
    if tr_m == 0.0 {
        return Err(CoreError::Singular {
            what: "M".into(),
            hint: "the mass matrix is zero; there is nothing to vibrate".into(),
        });
    }
    if pivot_ratio(k) > SINGULAR_PIVOT_RATIO {
        return shifted(m, d, k, 0.0);
    }
    // Singular K (rigid-body modes): shift to a quarter of the lowest elastic frequency of the
    // undamped problem (symmetric parts of K and M), where every root is resolved accurately
    if let Some(w1) = lowest_elastic_undamped(m, k)
        && let Ok(r) = shifted(m, d, k, -0.25 * w1)
    {
        return Ok(r);
    }
    // otherwise find the roots with a tiny shift, then solve again at a shift where they are
    // all accurate
    let tiny = rigid_body_shift(tr_k, tr_m);
    let first = shifted(m, d, k, tiny)?;
    match super::refined_shift(&first, tiny) {
        Some(s) => shifted(m, d, k, s).or(Ok(first)),
        None => Ok(first),
    }
}

/// The lowest non-zero natural frequency of `K_s u = ω² M_s u` (symmetric parts), if M_s is
/// positive definite and K_s has a clear gap between its rigid-body and elastic modes.
fn lowest_elastic_undamped(m: MatRef<'_, f64>, k: MatRef<'_, f64>) -> Option<f64> {
    let n = m.nrows();
    let ms = Mat::from_fn(n, n, |i, j| 0.5 * (m[(i, j)] + m[(j, i)]));
    let ks = Mat::from_fn(n, n, |i, j| 0.5 * (k[(i, j)] + k[(j, i)]));
    let u = super::symmetric::undamped_modes(ks.as_ref(), ms.as_ref()).ok()?;
    let wmax = u.omega.last().copied()?;
    // rigid-body ω come out at ~√ε·ω_max
    u.omega.iter().copied().find(|w| *w > 1e-4 * wmax)
}

/// Dense solution with the shift σ (moved away if P(σ) happens to be singular).
fn shifted(
    m: MatRef<'_, f64>,
    d: MatRef<'_, f64>,
    k: MatRef<'_, f64>,
    sigma0: f64,
) -> Result<Vec<EigenPair>> {
    let n = m.nrows();
    let tr_k: f64 = (0..n).map(|i| k[(i, i)].abs()).sum();
    let tr_m: f64 = (0..n).map(|i| m[(i, i)].abs()).sum();
    let mut sigma = sigma0;
    // P(σ) = K + σD + σ²M; retry with a larger shift if it happens to hit a real root.
    let mut p = Mat::<f64>::zeros(n, n);
    let mut ok = false;
    for _ in 0..4 {
        p = Mat::from_fn(n, n, |i, j| {
            k[(i, j)] + sigma * d[(i, j)] + sigma * sigma * m[(i, j)]
        });
        if pivot_ratio(p.as_ref()) > SINGULAR_PIVOT_RATIO {
            ok = true;
            break;
        }
        sigma = if sigma == 0.0 {
            rigid_body_shift(tr_k, tr_m)
        } else {
            sigma * 10.0
        };
    }
    if !ok {
        return Err(CoreError::Singular {
            what: "K + σC + σ²M".into(),
            hint: "no shift makes the dynamic stiffness invertible; check for DOFs with neither mass nor stiffness".into(),
        });
    }
    let lu = PartialPivLu::new(p.as_ref());
    // time scale ω_s (λ = ω_s λ′) from three inverse iterations u ← P⁻¹ M u, so that the
    // displacement and velocity halves of the state vector have the same magnitude for the
    // lowest modes (without it the state matrix is badly balanced and the roots lose accuracy)
    let mut u0 = Mat::from_fn(n, 1, |i, _| 1.0 + (i % 3) as f64);
    for _ in 0..3 {
        let w = lu.solve((m * &u0).as_ref());
        let nw = (0..n).map(|i| w[(i, 0)] * w[(i, 0)]).sum::<f64>().sqrt();
        if !(nw.is_finite() && nw > 0.0) {
            break;
        }
        u0 = Mat::from_fn(n, 1, |i, _| w[(i, 0)] / nw);
    }
    let quad = |a: MatRef<'_, f64>| (u0.transpose() * a * &u0)[(0, 0)].abs();
    let (uku, umu) = (quad(k), quad(m));
    let mut ws = if umu > 0.0 { (uku / umu).sqrt() } else { 0.0 };
    if !(ws.is_finite() && ws > sigma.abs()) {
        ws = sigma.abs();
    }
    if !(ws.is_finite() && ws > 0.0) {
        ws = 1.0;
    }
    // X = P⁻¹ (D + σM), Y = P⁻¹ M; the scaled operator is
    // T′ = [[−ω_s X, −ω_s² Y], [I − σX, −σ ω_s Y]] with eigenvalues μ′ = ω_s/(λ − σ)
    let dsm = Mat::from_fn(n, n, |i, j| d[(i, j)] + sigma * m[(i, j)]);
    let x = lu.solve(dsm.as_ref());
    let y = lu.solve(m);
    let t = Mat::from_fn(2 * n, 2 * n, |i, j| match (i < n, j < n) {
        (true, true) => -ws * x[(i, j)],
        (true, false) => -ws * ws * y[(i, j - n)],
        (false, true) => {
            let id = if i - n == j { 1.0 } else { 0.0 };
            id - sigma * x[(i - n, j)]
        }
        (false, false) => -sigma * ws * y[(i - n, j - n)],
    });
    let (s, u) = real_eigen(t.as_ref(), faer::Par::Seq)?;
    let mu_max = (0..2 * n).map(|i| s[i].norm()).fold(0.0, f64::max);
    // Infinite roots: one per DOF whose row and column of M are zero (a massless DOF with
    // damping — the massless undamped ones were condensed out — has one first-order root and
    // one infinite root). They map to μ = 0, but a zero eigenvalue of that (defective) kind is
    // computed only to about √ε·μ_max, i.e. as a "root" of ~1e8 × the model's frequencies with
    // any sign; a 1e-13 threshold does not catch it. The smallest |μ| of that count are
    // dropped, as are any below the threshold.
    let massless = (0..n)
        .filter(|&i| (0..n).all(|j| m[(i, j)] == 0.0 && m[(j, i)] == 0.0))
        .count();
    let mut by_size: Vec<usize> = (0..2 * n).collect();
    by_size.sort_by(|&a, &b| s[a].norm().total_cmp(&s[b].norm()));
    let infinite: Vec<usize> = by_size[..massless.min(2 * n)].to_vec();
    let mut pairs = Vec::new();
    for i in 0..2 * n {
        let mu = s[i];
        if mu.norm() <= 1e-13 * mu_max || infinite.contains(&i) {
            continue; // infinite root (massless DOF)
        }
        let lambda = c64::new(sigma, 0.0) + c64::new(ws, 0.0) / mu;
        let mut v: Vec<c64> = (0..n).map(|r| u[(r, i)]).collect();
        normalize(&mut v);
        pairs.push(EigenPair { lambda, vector: v });
    }
    // Real T gives exact conjugate pairs; a root with tiny negative imaginary part from
    // rounding is still the lower member of a pair.
    Ok(keep_upper(pairs))
}

#[cfg(test)]
mod tests {
    use super::*;
    use faer::mat;

    /// Repeated eigenvalues (two identical uncoupled blocks): every returned eigenvector is an
    /// accurate eigenvector (residual at rounding level), and the two of each pair are
    /// independent.
    #[test]
    fn repeated_eigenvalues_have_accurate_vectors() {
        let b = [[0.0, 1.0, 0.2], [-4.0, -0.1, 0.3], [0.5, -0.2, -1.0]];
        let a = Mat::from_fn(
            6,
            6,
            |i, j| if i / 3 == j / 3 { b[i % 3][j % 3] } else { 0.0 },
        );
        let (vals, vecs) = real_eigen(a.as_ref(), faer::Par::Seq).unwrap();
        for j in 0..6 {
            let y: Vec<c64> = (0..6).map(|i| vecs[(i, j)]).collect();
            let yn = y.iter().map(|z| z.norm_sqr()).sum::<f64>().sqrt();
            let r: f64 = (0..6)
                .map(|i| {
                    let s: c64 = (0..6).map(|k| y[k] * a[(i, k)]).sum::<c64>() - vals[j] * y[i];
                    s.norm_sqr()
                })
                .sum::<f64>()
                .sqrt();
            assert!(r < 1e-12 * yn, "vector {j}: residual {r}");
        }
        // each eigenvalue twice, with independent vectors (MAC well below 1)
        for j in 0..6 {
            let twin = (0..6)
                .find(|&k| k != j && (vals[k] - vals[j]).norm() < 1e-10)
                .unwrap();
            let yj: Vec<c64> = (0..6).map(|i| vecs[(i, j)]).collect();
            let yk: Vec<c64> = (0..6).map(|i| vecs[(i, twin)]).collect();
            assert!(crate::tracking::mac(&yj, &yk) < 0.99);
        }
    }

    /// 1-DOF: λ = −ζω ± iω√(1−ζ²).
    #[test]
    fn single_dof() {
        let (mm, c, kk) = (2.0, 0.8, 50.0);
        let r =
            quadratic_eigen(mat![[mm]].as_ref(), mat![[c]].as_ref(), mat![[kk]].as_ref()).unwrap();
        assert_eq!(r.len(), 1);
        let w = (kk / mm).sqrt();
        let z = c / (2.0 * (kk * mm).sqrt());
        assert!((r[0].lambda.re + z * w).abs() < 1e-12);
        assert!((r[0].lambda.im - w * (1.0 - z * z).sqrt()).abs() < 1e-12);
    }

    /// Free mass: K = 0 gives a rigid-body root at 0 (double root, one kept).
    #[test]
    fn free_mass() {
        let r = quadratic_eigen(
            mat![[1.0]].as_ref(),
            mat![[0.0]].as_ref(),
            mat![[0.0]].as_ref(),
        )
        .unwrap();
        assert!(!r.is_empty());
        assert!(r.iter().all(|p| p.lambda.norm() < 1e-6));
    }

    /// Massless DOF: a spring chain ground–k–(m)–k–(massless)–k–ground reduces to one mass on
    /// an effective stiffness k + k/2.
    /// A massless DOF with a damper (a bearing damper on a massless shaft station): mass m on
    /// k₁ to ground, joined by a stiff k₂ to a massless DOF with a damper c to ground. The
    /// characteristic cubic m c s³ + m k₂ s² + (k₁ + k₂) c s + k₁ k₂ = 0 has three finite roots
    /// (numpy.roots 2.x: −9.99999990e8 and −5.00000005 ± 99.87492228i for k₂ = 1e12; the
    /// others for k₂ = 1e9 below); the fourth root of the pencil is infinite. (One such DOF is
    /// caught by the 1e-13 threshold as well; the rotor with four of them, where it was not, is
    /// `tests/stability.rs::q_sweep_on_a_massless_shaft`.)
    #[test]
    fn damped_massless_dof_has_one_infinite_root() {
        let (m, c, k1) = (100.0, 1e3, 1e6);
        for (k2, real, cre, cim) in [
            (1e12, -9.99999990e8, -5.00000005, 99.87492228),
            (1e9, -9.99990000e5, -5.00004995, 99.87541991),
        ] {
            let r = quadratic_eigen(
                mat![[m, 0.0], [0.0, 0.0]].as_ref(),
                mat![[0.0, 0.0], [0.0, c]].as_ref(),
                mat![[k1 + k2, -k2], [-k2, k2]].as_ref(),
            )
            .unwrap();
            assert_eq!(
                r.len(),
                2,
                "k2 = {k2}: {:?}",
                r.iter().map(|p| p.lambda).collect::<Vec<_>>()
            );
            let osc = r
                .iter()
                .find(|p| p.lambda.im > 1.0)
                .expect("the oscillating root");
            let rl = r
                .iter()
                .find(|p| p.lambda.im.abs() < 1e-6 * p.lambda.norm())
                .expect("the real root");
            assert!(
                (osc.lambda - c64::new(cre, cim)).norm() < 1e-7 * cim,
                "{}",
                osc.lambda
            );
            assert!(
                (rl.lambda.re - real).abs() < 1e-7 * real.abs(),
                "{}",
                rl.lambda
            );
        }
    }

    #[test]
    fn massless_dof() {
        let k = 1000.0;
        let mm = 1.0;
        let r = quadratic_eigen(
            mat![[mm, 0.0], [0.0, 0.0]].as_ref(),
            mat![[0.0, 0.0], [0.0, 0.0]].as_ref(),
            mat![[2.0 * k, -k], [-k, 2.0 * k]].as_ref(),
        )
        .unwrap();
        assert_eq!(r.len(), 1);
        let w = ((2.0 * k - k / 2.0) / mm).sqrt();
        assert!((r[0].lambda.im - w).abs() < 1e-10 * w);
    }
}

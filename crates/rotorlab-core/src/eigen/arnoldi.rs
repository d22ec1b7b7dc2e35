//! Band (block size 2) Arnoldi iteration for the largest-magnitude eigenvalues of a real
//! operator, used by the shift-invert solver.
//!
//! **Why a block of two.** A Krylov space grown from one vector holds only one direction of
//! every eigenspace: for an eigenvalue of multiplicity two — every mode of an isotropic rotor
//! without gyroscopic coupling, or of a free–free shaft at rest, comes as an x/y pair — a
//! single-vector Arnoldi returns one member and fills the wanted set with the next roots,
//! which the convergence test cannot notice. The band variant (Ruhe 1979) starts from two
//! vectors and generates column `j + 2` from `A v_j`, so the space is
//! span{v₀, v₁, A v₀, A v₁, …} and holds both members of a double eigenvalue. `H` is then a
//! band matrix with two subdiagonals, `A V_m = V_{m+2} H_{m+2,m}`, and the residual of a Ritz
//! pair is `‖H[m.., ..m] y‖`. When a new vector vanishes (deflation or an invariant subspace)
//! it is replaced by a pseudo-random vector orthogonal to the basis, so the iteration also
//! continues past an invariant subspace of a degenerate operator instead of stopping with
//! an incomplete set. Operators of dimension below 8 use one vector.
//!
//! The block costs Krylov room (the polynomial degree per start vector is halved: one sweep
//! speed of the 404-DOF benchmark rotor needs 62 applications instead of 52), so the caller
//! chooses it: the shift-invert solver uses two vectors when it has no warm start or when the
//! warm start holds a double root, and one vector otherwise (a warm start that found both
//! members keeps them apart, and a root splitting off later is a near-double root that the
//! residual test resolves).
//!
//! Classical Gram–Schmidt with re-orthogonalisation when the DGKS criterion asks for it (each
//! pass two dense matrix–vector products with the basis, ~4·n·j flops in BLAS-2 form). The
//! Krylov space is extended until the wanted Ritz pairs converge (`‖H[m.., ..m] y‖ ≤ tol·|θ|`),
//! and restarted explicitly from the unconverged Ritz vectors if the dimension limit is
//! reached. For shift-inverted rotor problems the spectrum decays like 1/ω, so a single pass of
//! dimension ~nev + 20 usually suffices.
//!
//! faer 0.24's `partial_eigen` (Krylov–Schur) was measured first: its re-orthogonalisation
//! recomputes a scaled 2-norm of the new vector inside the inner loop, which made one solve of a
//! 808-state problem take 20 ms, against ~2 ms here (docs/numerics.md).

use crate::error::{CoreError, Result};
use faer::linalg::matmul::matmul;
use faer::reborrow::{Reborrow, ReborrowMut};
use faer::{Accum, Mat, MatRef, Par, c64};

/// Outcome of [`largest`].
#[derive(Debug, Clone)]
pub struct Ritz {
    /// eigenvalues θ (largest magnitude first)
    pub values: Vec<c64>,
    /// eigenvectors restricted to the first `keep_rows` rows, one column per value
    pub vectors: Vec<Vec<c64>>,
    /// Krylov dimension used in the last pass
    pub dimension: usize,
    /// number of operator applications
    pub applications: usize,
    /// number of explicit restarts
    pub restarts: usize,
    /// whether all wanted values met the tolerance
    pub converged: bool,
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn norm(a: &[f64]) -> f64 {
    dot(a, a).sqrt()
}

/// Orthogonalises `w` against the columns of `basis` by classical Gram–Schmidt, repeated
/// while the vector loses more than half of its norm (Daniel–Gragg–Kaufman–Stewart, η = 1/√2;
/// at most three passes). Adds the coefficients to `total` and returns the remaining norm.
fn orthogonalise(
    basis: MatRef<'_, f64>,
    w: &mut [f64],
    coef: &mut Mat<f64>,
    total: &mut [f64],
) -> f64 {
    let (n, k) = (basis.nrows(), basis.ncols());
    let mut before = norm(w);
    if k == 0 {
        return before;
    }
    let mut wm = faer::MatMut::from_column_major_slice_mut(w, n, 1);
    for _pass in 0..3 {
        let mut c = coef.as_mut().subrows_mut(0, k);
        matmul(
            c.rb_mut(),
            Accum::Replace,
            basis.transpose(),
            wm.rb(),
            1.0,
            Par::Seq,
        );
        matmul(wm.rb_mut(), Accum::Add, basis, c.rb(), -1.0, Par::Seq);
        for (t, ci) in total.iter_mut().zip(0..k) {
            *t += c[(ci, 0)];
        }
        let after = (0..n).map(|i| wm[(i, 0)] * wm[(i, 0)]).sum::<f64>().sqrt();
        if after > std::f64::consts::FRAC_1_SQRT_2 * before {
            return after;
        }
        before = after;
    }
    before
}

/// A deterministic pseudo-random vector (xorshift64*), entries in [−1, 1).
fn pseudo_random(n: usize, seed: &mut u64) -> Vec<f64> {
    (0..n)
        .map(|_| {
            *seed ^= *seed >> 12;
            *seed ^= *seed << 25;
            *seed ^= *seed >> 27;
            let r = seed.wrapping_mul(0x2545_F491_4F6C_DD1D);
            (r >> 11) as f64 / (1u64 << 52) as f64 - 1.0
        })
        .collect()
}

/// Writes into column `col` of `v` a unit vector orthogonal to its columns `0..col`: `w` if
/// enough of it remains after orthogonalisation (more than `1e-10` of `scale`), otherwise
/// pseudo-random vectors. Returns false if no such vector exists (the basis spans the space).
fn put_orthogonal(
    v: &mut Mat<f64>,
    col: usize,
    w: Option<&[f64]>,
    seed: &mut u64,
    coef: &mut Mat<f64>,
) -> bool {
    let n = v.nrows();
    if col >= n {
        return false;
    }
    let mut scratch = vec![0.0; col];
    let mut candidate = w.map(|w| w.to_vec());
    for _try in 0..4 {
        let mut x = candidate.take().unwrap_or_else(|| pseudo_random(n, seed));
        let scale = norm(&x);
        if scale > 0.0 && scale.is_finite() {
            scratch.fill(0.0);
            let r = orthogonalise(v.as_ref().subcols(0, col), &mut x, coef, &mut scratch);
            if r > 1e-10 * scale {
                for i in 0..n {
                    v[(i, col)] = x[i] / r;
                }
                return true;
            }
        }
    }
    false
}

/// The `nev` eigenvalues of largest magnitude of the n×n real operator `apply` (out = A·x),
/// with eigenvectors restricted to rows `0..keep_rows`. Conjugate pairs are kept together (so
/// up to `nev + 1` values may be returned). `block` is the block size, 1 or 2 (2 finds both
/// members of double eigenvalues; see the module notes). `starts` are the starting vectors:
/// the first must be non-zero; with `block = 2` the second is the other vector of the block
/// (pseudo-random if not given or dependent).
#[allow(clippy::too_many_arguments)]
pub fn largest(
    n: usize,
    nev: usize,
    mut apply: impl FnMut(&[f64], &mut [f64]),
    starts: &[&[f64]],
    block: usize,
    tol: f64,
    max_dim: usize,
    max_restarts: usize,
    keep_rows: usize,
) -> Result<Ritz> {
    if nev == 0 || n == 0 {
        return Ok(Ritz {
            values: vec![],
            vectors: vec![],
            dimension: 0,
            applications: 0,
            restarts: 0,
            converged: true,
        });
    }
    let s0 = starts.first().map(|v| norm(v)).unwrap_or(0.0);
    if !(s0 > 0.0 && s0.is_finite()) {
        return Err(CoreError::invalid(
            "Arnoldi",
            "zero or non-finite starting vector",
        ));
    }
    let b = if n >= 8 { block.clamp(1, 2) } else { 1 };
    // columns with the operator applied; the basis holds b more (never more than n: past
    // that the space is exhausted and the Ritz values are exact)
    let max_dim = max_dim.min(n).max(nev.min(n));
    let mut seed: u64 = 0x9E37_79B9_7F4A_7C15;
    let mut starts: Vec<Vec<f64>> = starts.iter().map(|v| v.to_vec()).collect();
    let mut applications = 0;
    let mut restarts = 0;
    loop {
        // first check at nev + 20 columns of polynomial degree per start vector ~ (nev + 20)/b
        // would fail for b = 2; nev + 10 + 10 b converges in one pass in most sweeps
        let mut m = (nev + 10 + 10 * b).min(max_dim);
        // V: n × (m + b), column-major; H: (m + b) × m, b subdiagonals; both grow with m (not
        // allocated for max_dim up front: zeroing that was 3 % of a Campbell sweep)
        let mut v = Mat::<f64>::zeros(n, m + b);
        let mut h = Mat::<f64>::zeros(m + b, m);
        let mut coef = Mat::<f64>::zeros(max_dim + b, 1);
        let mut ncols = 0;
        for c in 0..b {
            if !put_orthogonal(
                &mut v,
                c,
                starts.get(c).map(|x| x.as_slice()),
                &mut seed,
                &mut coef,
            ) {
                return Err(CoreError::invalid(
                    "Arnoldi",
                    "no starting vector could be orthonormalised",
                ));
            }
            ncols += 1;
        }
        let mut j = 0;
        let mut w = vec![0.0; n];
        let mut exhausted = false;
        loop {
            // extend the factorisation to m applied columns
            while j < m {
                {
                    let vj = v
                        .col(j)
                        .try_as_col_major()
                        .expect("contiguous column")
                        .as_slice();
                    apply(vj, &mut w);
                    applications += 1;
                }
                let mut total = vec![0.0; ncols];
                let beta =
                    orthogonalise(v.as_ref().subcols(0, ncols), &mut w, &mut coef, &mut total);
                for (i, t) in total.iter().enumerate() {
                    h[(i, j)] = *t;
                }
                let scale = total.iter().map(|x| x.abs()).fold(beta, f64::max);
                j += 1;
                if beta > 1e-14 * scale && ncols < n {
                    h[(ncols, j - 1)] = beta;
                    for i in 0..n {
                        v[(i, ncols)] = w[i] / beta;
                    }
                    ncols += 1;
                } else if put_orthogonal(&mut v, ncols, None, &mut seed, &mut coef) {
                    // A v_j lies in the basis (an invariant subspace, or a deflated block
                    // direction): continue with a fresh direction, h[ncols, j] = 0
                    ncols += 1;
                } else {
                    // the basis spans the whole space: the Ritz values are exact
                    exhausted = true;
                    m = j;
                    break;
                }
            }
            // Ritz pairs of H_m
            let hm = h.as_ref().submatrix(0, 0, m, m).to_owned();
            let (s, y) = super::dense::real_eigen(hm.as_ref(), Par::Seq)?;
            let mut order: Vec<usize> = (0..m).collect();
            order.sort_by(|&a, &b| s[b].norm().total_cmp(&s[a].norm()));
            let mut want = nev.min(m);
            // keep conjugate pairs together
            if want < m {
                let last = s[order[want - 1]];
                if last.im != 0.0 {
                    let mate = order[want];
                    if (s[mate] - last.conj()).norm() <= 1e-12 * last.norm() {
                        want += 1;
                    }
                }
            }
            // residual ‖H[m..ncols, 0..m] y‖ / ‖y‖ (rows below the square block)
            let mut all = true;
            let mut resid = Vec::with_capacity(want);
            for &k in &order[..want] {
                let yn: f64 = (0..m).map(|i| y[(i, k)].norm_sqr()).sum::<f64>().sqrt();
                let mut r2 = 0.0;
                if !exhausted {
                    for row in m..ncols {
                        let mut acc = c64::new(0.0, 0.0);
                        for col in m.saturating_sub(b)..m {
                            acc += y[(col, k)] * h[(row, col)];
                        }
                        r2 += acc.norm_sqr();
                    }
                }
                let r = r2.sqrt() / yn;
                resid.push(r);
                if r > tol * s[k].norm().max(1e-300) {
                    all = false;
                }
            }
            if all || m >= max_dim {
                if all || restarts >= max_restarts {
                    // Ritz vectors (rows 0..keep_rows): V_m y
                    let vm = v.as_ref().submatrix(0, 0, keep_rows, m);
                    let mut yr = Mat::<f64>::zeros(m, want);
                    let mut yi = Mat::<f64>::zeros(m, want);
                    for (c, &k) in order[..want].iter().enumerate() {
                        for i in 0..m {
                            yr[(i, c)] = y[(i, k)].re;
                            yi[(i, c)] = y[(i, k)].im;
                        }
                    }
                    let mut xr = Mat::<f64>::zeros(keep_rows, want);
                    let mut xi = Mat::<f64>::zeros(keep_rows, want);
                    matmul(xr.as_mut(), Accum::Replace, vm, yr.as_ref(), 1.0, Par::Seq);
                    matmul(xi.as_mut(), Accum::Replace, vm, yi.as_ref(), 1.0, Par::Seq);
                    let vectors = (0..want)
                        .map(|c| {
                            (0..keep_rows)
                                .map(|i| c64::new(xr[(i, c)], xi[(i, c)]))
                                .collect()
                        })
                        .collect();
                    return Ok(Ritz {
                        values: order[..want].iter().map(|&k| s[k]).collect(),
                        vectors,
                        dimension: m,
                        applications,
                        restarts,
                        converged: all,
                    });
                }
                // explicit restart from two combinations of the unconverged wanted Ritz
                // vectors (weighted by their residuals; real and imaginary parts apart)
                let vm = v.as_ref().submatrix(0, 0, n, m);
                let mut comb = Mat::<f64>::zeros(m, 2);
                for (c, &k) in order[..want].iter().enumerate() {
                    let wgt = resid[c] / s[k].norm().max(1e-300);
                    let alt = if c % 2 == 0 { 1.0 } else { -1.0 };
                    for i in 0..m {
                        comb[(i, 0)] += wgt * (y[(i, k)].re + y[(i, k)].im);
                        comb[(i, 1)] += wgt * (alt * y[(i, k)].re - y[(i, k)].im);
                    }
                }
                let mut x = Mat::<f64>::zeros(n, 2);
                matmul(x.as_mut(), Accum::Replace, vm, comb.as_ref(), 1.0, Par::Seq);
                starts = (0..2)
                    .map(|c| (0..n).map(|i| x[(i, c)]).collect())
                    .collect();
                restarts += 1;
                break;
            }
            m = (m + 10).min(max_dim);
            v.resize_with(n, m + b, |_, _| 0.0);
            h.resize_with(m + b, m, |_, _| 0.0);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A = Q B Qᵀ with B block diagonal: a complex pair 5 ± 2i of multiplicity two, the real
    /// value 3 twice, then 1.5/(1 + 0.1 k) (k = 0, 1, …; a decaying tail like a shift-inverted
    /// rotor spectrum; n = 120), and Q a Householder reflection so that nothing is aligned with
    /// the coordinates. The six largest eigenvalues in magnitude are 5 ± 2i (twice each) and 3
    /// (twice): a single-vector Krylov space finds each only once. Krylov room as the
    /// shift-invert solver gives it (3·nev + 40).
    #[test]
    fn multiple_eigenvalues_are_found_with_their_multiplicity() {
        let n = 120;
        let mut b = Mat::<f64>::zeros(n, n);
        for k in [0, 2] {
            b[(k, k)] = 5.0;
            b[(k + 1, k + 1)] = 5.0;
            b[(k, k + 1)] = 2.0;
            b[(k + 1, k)] = -2.0;
        }
        b[(4, 4)] = 3.0;
        b[(5, 5)] = 3.0;
        for i in 6..n {
            b[(i, i)] = 1.5 / (1.0 + 0.1 * (i - 6) as f64);
        }
        let u: Vec<f64> = (0..n).map(|i| 1.0 + ((i * 7) % 11) as f64 / 5.0).collect();
        let uu = dot(&u, &u);
        let q = Mat::<f64>::from_fn(n, n, |i, j| {
            (if i == j { 1.0 } else { 0.0 }) - 2.0 * u[i] * u[j] / uu
        });
        let a = &q * &b * q.transpose();
        let apply = |x: &[f64], out: &mut [f64]| {
            for i in 0..n {
                out[i] = (0..n).map(|j| a[(i, j)] * x[j]).sum();
            }
        };
        let v0: Vec<f64> = (0..n).map(|i| 1.0 / (1.0 + i as f64)).collect();
        let r = largest(n, 6, apply, &[&v0], 2, 1e-12, 58, 10, n).unwrap();
        assert!(r.converged);
        let mut got: Vec<c64> = r.values.clone();
        got.sort_by(|x, y| {
            if (x.norm() - y.norm()).abs() < 1e-9 {
                x.im.total_cmp(&y.im)
            } else {
                y.norm().total_cmp(&x.norm())
            }
        });
        let want = [
            c64::new(5.0, -2.0),
            c64::new(5.0, -2.0),
            c64::new(5.0, 2.0),
            c64::new(5.0, 2.0),
            c64::new(3.0, 0.0),
            c64::new(3.0, 0.0),
        ];
        assert_eq!(got.len(), 6, "{got:?}");
        for (g, w) in got.iter().zip(&want) {
            assert!((g - w).norm() < 1e-9, "{got:?}");
        }
        // the two eigenvectors of 3 span its eigenspace: Q e4, Q e5 (residual and rank)
        let threes: Vec<&Vec<c64>> = r
            .values
            .iter()
            .zip(&r.vectors)
            .filter(|(v, _)| (*v - c64::new(3.0, 0.0)).norm() < 1e-9)
            .map(|(_, x)| x)
            .collect();
        let proj = |x: &Vec<c64>| -> f64 {
            let nx: f64 = x.iter().map(|z| z.norm_sqr()).sum();
            let p: f64 = [4, 5]
                .iter()
                .map(|&c| (0..n).map(|i| x[i] * q[(i, c)]).sum::<c64>().norm_sqr())
                .sum();
            p / nx
        };
        assert!(threes.iter().all(|x| (proj(x) - 1.0).abs() < 1e-9));
        let (x, y) = (threes[0], threes[1]);
        let xy: c64 = x.iter().zip(y).map(|(a, b)| a.conj() * b).sum();
        let (nx, ny): (f64, f64) = (
            x.iter().map(|z| z.norm_sqr()).sum(),
            y.iter().map(|z| z.norm_sqr()).sum(),
        );
        assert!(
            xy.norm_sqr() / (nx * ny) < 1.0 - 1e-6,
            "the two vectors are parallel"
        );
    }
}

//! The lowest roots of a large sparse quadratic eigenproblem `(λ² M + λ D + K) u = 0` by
//! shift-invert Arnoldi.
//!
//! The first-order pencil `A z = λ B z` (see [`super::dense`]) is never formed. Its
//! shift-inverted operator `T = (A − σB)⁻¹ B` is applied to `z = [b₁; b₂]` with one sparse solve
//! of the second-order matrix `P = K + σD + σ²M`:
//!
//! ```text
//! x₁ = −P⁻¹ ((D + σM) b₁ + M b₂),   x₂ = b₁ + σ x₁
//! ```
//!
//! The eigenvalues of T with the largest magnitude, μ = 1/(λ − σ), are the roots nearest σ, found
//! by the Arnoldi iteration of [`super::arnoldi`]. With σ = 0 (K invertible) P = K does not
//! depend on D, so one factorisation of K serves every rotor speed of a sweep; only the
//! matrix–vector products change. For singular K (rigid-body modes) a small negative real shift
//! is used. All arithmetic is real.
//!
//! Time is rescaled (λ = ω_s λ′, with ω_s an estimate of the lowest natural frequency from three
//! inverse iterations) so that the displacement and velocity halves of the state vector have
//! the same magnitude; this makes the residual tolerance a relative one.

use super::arnoldi;
use super::dense::{SINGULAR_PIVOT_RATIO, rigid_body_shift};
use super::{EigenPair, keep_upper, normalize};
use crate::error::{CoreError, Result};
use crate::sparse::Pattern;
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::sparse::linalg::lu::{LuRef, NumericLu, SymbolicLu, factorize_symbolic_lu};
use faer::{Conj, Par, c64};

/// Options of the partial solver.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Options {
    /// Ritz residual tolerance relative to each eigenvalue of the scaled operator. Default 1e-12
    /// (the roots then agree with a dense solve to ~1e-9; see docs/numerics.md).
    pub tol: f64,
    /// Maximum explicit restarts when the Krylov dimension limit is reached. Default 20.
    pub max_restarts: usize,
    /// Compute the backward error of every root (six sparse products per root). Default true.
    pub backward_error: bool,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            tol: 1e-12,
            max_restarts: 20,
            backward_error: true,
        }
    }
}

/// Result of a partial solve.
#[derive(Debug, Clone)]
pub struct Partial {
    /// roots with Im λ ≥ 0 nearest the shift, sorted by |λ|
    pub pairs: Vec<EigenPair>,
    /// number of state-space eigenvalues requested from the Arnoldi iteration
    pub requested: usize,
    /// Krylov dimension of the last pass
    pub dimension: usize,
    /// operator applications (sparse solves)
    pub applications: usize,
    /// whether every requested Ritz pair met the tolerance
    pub converged: bool,
    /// shift σ used (rad/s)
    pub sigma: f64,
    /// time scale ω_s (rad/s)
    pub scale: f64,
    /// largest relative backward error ‖P(λ)u‖ / ((|λ|²‖M‖ + |λ|‖D‖ + ‖K‖)‖u‖) of the roots
    /// (0 when not computed)
    pub max_backward_error: f64,
}

/// Reusable sparse solver for one sparsity pattern (one model). Holds the symbolic LU and the
/// last numeric factorisation, which is reused when the same K (σ = 0) comes again.
#[derive(Debug, Clone)]
pub struct Solver {
    pattern: Pattern,
    symbolic: SymbolicLu<usize>,
    cached: Option<(Vec<f64>, f64, NumericLu<usize, f64>)>,
    /// shift found for a singular K (reused by later calls of a sweep)
    shift_hint: Option<f64>,
    /// solver options
    pub options: Options,
}

fn frob(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

/// Sparse triangular solves with a preallocated workspace.
struct Lu<'a> {
    symbolic: &'a SymbolicLu<usize>,
    numeric: &'a NumericLu<usize, f64>,
    mem: MemBuffer,
    n: usize,
}

impl<'a> Lu<'a> {
    fn new(symbolic: &'a SymbolicLu<usize>, numeric: &'a NumericLu<usize, f64>, n: usize) -> Self {
        Lu {
            symbolic,
            numeric,
            mem: MemBuffer::new(symbolic.solve_in_place_scratch::<f64>(1, Par::Seq)),
            n,
        }
    }
    fn solve(&mut self, x: &mut [f64]) {
        LuRef::new_unchecked(self.symbolic, self.numeric).solve_in_place_with_conj(
            Conj::No,
            faer::MatMut::from_column_major_slice_mut(x, self.n, 1),
            Par::Seq,
            MemStack::new(&mut self.mem),
        );
    }
}

impl Solver {
    /// Prepare a solver for matrices with this pattern (symbolic LU analysis, done once).
    pub fn new(pattern: Pattern) -> Result<Self> {
        let symbolic = factorize_symbolic_lu(pattern.symbolic(), Default::default())
            .map_err(|e| CoreError::Eigen(format!("symbolic LU: {e:?}")))?;
        Ok(Solver {
            pattern,
            symbolic,
            cached: None,
            shift_hint: None,
            options: Options::default(),
        })
    }

    /// The sparsity pattern.
    pub fn pattern(&self) -> &Pattern {
        &self.pattern
    }

    /// Numeric LU of `p` and an estimate of its reciprocal condition (from one solve).
    fn factor(&self, p: &[f64]) -> Result<(NumericLu<usize, f64>, f64)> {
        let mut numeric = NumericLu::new();
        let par = Par::Seq;
        let mut mem = MemBuffer::new(
            self.symbolic
                .factorize_numeric_lu_scratch::<f64>(par, Default::default()),
        );
        self.symbolic
            .factorize_numeric_lu(
                &mut numeric,
                self.pattern.view(p),
                par,
                MemStack::new(&mut mem),
                Default::default(),
            )
            .map_err(|e| CoreError::Singular {
                what: "K + σC + σ²M".into(),
                hint: format!("sparse LU failed ({e:?})"),
            })?;
        let n = self.pattern.n();
        let mut x: Vec<f64> = (0..n)
            .map(|i| 1.0 + ((i * 7919) % 13) as f64 / 13.0)
            .collect();
        let xnorm = frob(&x);
        Lu::new(&self.symbolic, &numeric, n).solve(&mut x);
        let pnorm = p.iter().map(|v| v.abs()).fold(0.0, f64::max);
        let growth = frob(&x) / xnorm * pnorm;
        let rcond = if growth.is_finite() && growth > 0.0 {
            1.0 / growth
        } else {
            0.0
        };
        Ok((numeric, rcond))
    }

    /// The `n_roots` roots (Im λ ≥ 0) of smallest |λ| with their displacement eigenvectors.
    ///
    /// `m`, `d`, `k` are value arrays on this solver's pattern (`d` = C + ΩG for a rotor).
    /// `start` optionally gives eigenpairs of a nearby problem (e.g. the previous speed of a
    /// sweep) to warm-start the Krylov iteration. Fewer roots than asked are returned only if
    /// the problem has fewer.
    ///
    /// For singular K (rigid-body modes) the roots are first found with a tiny negative shift;
    /// the shift is then moved to a quarter of the lowest elastic |λ| and the solve repeated,
    /// because the defective rigid-body roots degrade the accuracy of the others when the shift
    /// is tiny. Later calls reuse that shift.
    pub fn lowest(
        &mut self,
        m: &[f64],
        d: &[f64],
        k: &[f64],
        n_roots: usize,
        start: Option<&[EigenPair]>,
    ) -> Result<Partial> {
        let first = self.lowest_once(m, d, k, n_roots, start)?;
        if first.sigma == 0.0 || self.shift_hint.is_some() {
            return Ok(first);
        }
        match super::refined_shift(&first.pairs, first.sigma) {
            Some(s) => {
                self.shift_hint = Some(s);
                self.lowest_once(m, d, k, n_roots, Some(&first.pairs))
            }
            None => Ok(first),
        }
    }

    fn lowest_once(
        &mut self,
        m: &[f64],
        d: &[f64],
        k: &[f64],
        n_roots: usize,
        start: Option<&[EigenPair]>,
    ) -> Result<Partial> {
        let n = self.pattern.n();
        let nnz = self.pattern.nnz();
        for (name, v) in [("M", m), ("C", d), ("K", k)] {
            if v.len() != nnz {
                return Err(CoreError::Shape {
                    what: name.into(),
                    expected: format!("{nnz} values"),
                    got: format!("{}", v.len()),
                });
            }
            if let Some(i) = v.iter().position(|x| !x.is_finite()) {
                return Err(CoreError::invalid(
                    name,
                    format!("value {i} is {}; matrices must be finite", v[i]),
                ));
            }
        }
        let diag = |v: &[f64]| -> f64 {
            (0..n)
                .map(|i| self.pattern.slot(i, i).map(|s| v[s].abs()).unwrap_or(0.0))
                .sum()
        };
        let (tr_k, tr_m) = (diag(k), diag(m));
        if tr_m == 0.0 {
            return Err(CoreError::Singular {
                what: "M".into(),
                hint: "the mass matrix is zero".into(),
            });
        }
        // choose σ and factorise P(σ), reusing the cached factorisation of the same matrix
        let mut sigma = 0.0;
        let numeric = loop {
            let p: Vec<f64> = if sigma == 0.0 {
                k.to_vec()
            } else {
                (0..nnz)
                    .map(|i| k[i] + sigma * d[i] + sigma * sigma * m[i])
                    .collect()
            };
            if let Some((cp, cs, num)) = &self.cached
                && *cs == sigma
                && cp == &p
            {
                break num.clone();
            }
            match self.factor(&p) {
                Ok((num, rcond)) if rcond > SINGULAR_PIVOT_RATIO => {
                    self.cached = Some((p, sigma, num.clone()));
                    break num;
                }
                _ => {
                    let base = rigid_body_shift(tr_k, tr_m);
                    if sigma == 0.0 {
                        sigma = self.shift_hint.unwrap_or(base);
                    } else if sigma.abs() < 1e3 * base.abs() {
                        sigma *= 10.0;
                    } else {
                        return Err(CoreError::Singular {
                            what: "K + σC + σ²M".into(),
                            hint: "no shift makes the dynamic stiffness invertible; check for DOFs with neither mass nor stiffness".into(),
                        });
                    }
                }
            }
        };
        let mut lu = Lu::new(&self.symbolic, &numeric, n);
        let pattern = &self.pattern;
        // time scale from three inverse iterations u ← P⁻¹ M u
        let fallback = |i: usize| 1.0 + (i % 3) as f64;
        let mut u: Vec<f64> = match start {
            Some(s) if !s.is_empty() && s.iter().all(|p| p.vector.len() == n) => (0..n)
                .map(|i| s.iter().map(|p| p.vector[i].re + p.vector[i].im).sum())
                .collect(),
            _ => (0..n).map(fallback).collect(),
        };
        if frob(&u) == 0.0 {
            u = (0..n).map(fallback).collect();
        }
        let mut w = vec![0.0; n];
        for _ in 0..3 {
            w.fill(0.0);
            pattern.mul_add(m, 1.0, &u, &mut w);
            lu.solve(&mut w);
            let nw = frob(&w);
            if nw == 0.0 || !nw.is_finite() {
                break;
            }
            for (a, b) in u.iter_mut().zip(&w) {
                *a = b / nw;
            }
        }
        let quad = |v: &[f64], x: &[f64]| {
            let mut y = vec![0.0; n];
            pattern.mul_add(v, 1.0, x, &mut y);
            x.iter().zip(&y).map(|(a, b)| a * b).sum::<f64>()
        };
        let (uku, umu) = (quad(k, &u).abs(), quad(m, &u).abs());
        let mut scale = if umu > 0.0 { (uku / umu).sqrt() } else { 0.0 };
        if !(scale.is_finite() && scale > sigma.abs()) {
            scale = sigma.abs().max(if scale.is_finite() { scale } else { 0.0 });
        }
        if !(scale.is_finite() && scale > 0.0) {
            scale = 1.0;
        }
        // scaled operator blocks: a1 (D + σM) and a2 M
        let (a1, a2, sp) = (scale, scale * scale, sigma / scale);
        let dsm: Vec<f64> = (0..nnz).map(|i| a1 * (d[i] + sigma * m[i])).collect();
        let ms: Vec<f64> = m.iter().map(|v| a2 * v).collect();
        // the scaled operator T′ on z = [b1; b2]
        let apply = |z: &[f64], out: &mut [f64]| {
            let (b1, b2) = z.split_at(n);
            let (top, bot) = out.split_at_mut(n);
            top.fill(0.0);
            pattern.mul_add2(&dsm, b1, &ms, b2, top);
            lu.solve(top);
            for i in 0..n {
                top[i] = -top[i];
                bot[i] = b1[i] + sp * top[i];
            }
        };
        // starting vector: a combination of the warm-start eigenvectors in the scaled state
        // space z = [u; (λ/ω_s) u], or a fixed pseudo-random vector
        // (two combinations with different weights: the second vector of the band Arnoldi,
        // so that both members of a degenerate pair found at the previous speed are kept)
        let mut v0: Vec<f64> = vec![0.0; 2 * n];
        let mut v1: Vec<f64> = vec![0.0; 2 * n];
        if let Some(s) = start.filter(|s| s.iter().all(|p| p.vector.len() == n)) {
            for (j, p) in s.iter().enumerate() {
                let wgt = 1.0 + 0.37 * j as f64;
                let wgt1 = if j % 2 == 0 { 1.0 } else { -0.6 } + 0.11 * j as f64;
                let l = p.lambda / scale;
                for i in 0..n {
                    let uu = p.vector[i];
                    let vv = l * uu;
                    v0[i] += wgt * (uu.re + uu.im);
                    v0[n + i] += wgt * (vv.re + vv.im);
                    v1[i] += wgt1 * (uu.re - uu.im);
                    v1[n + i] += wgt1 * (vv.re - vv.im);
                }
            }
        }
        if frob(&v0) == 0.0 || v0.iter().any(|x| !x.is_finite()) {
            v0 = (0..2 * n)
                .map(|i| 1.0 + 0.5 * (((i * 2654435761usize) % 1000) as f64 / 1000.0))
                .collect();
        }
        // block Arnoldi (two vectors) unless the warm start shows no double root: a cold
        // start may face degenerate pairs (an isotropic rotor at rest), and a warm start that
        // holds one needs both members again (arnoldi.rs module notes)
        let block = match start {
            Some(s) if !s.is_empty() => {
                let double = s.iter().enumerate().any(|(i, a)| {
                    s[i + 1..]
                        .iter()
                        .any(|b| (a.lambda - b.lambda).norm() <= 1e-6 * a.lambda.norm())
                });
                if double { 2 } else { 1 }
            }
            _ => 2,
        };
        // with rigid-body modes (σ ≠ 0) their defective double roots take extra Krylov room
        let extra = if sigma != 0.0 { 8 } else { 0 };
        let mut nev = (2 * n_roots + 2 + extra).min(2 * n);
        let mut apply = apply;
        let (mut pairs, ritz) = loop {
            let max_dim = (3 * nev + 40).min(2 * n);
            let ritz = arnoldi::largest(
                2 * n,
                nev,
                &mut apply,
                &[&v0, &v1],
                block,
                self.options.tol,
                max_dim,
                self.options.max_restarts,
                n,
            )?;
            let mut pairs = Vec::with_capacity(ritz.values.len());
            for (mu, vec) in ritz.values.iter().zip(&ritz.vectors) {
                if mu.norm() == 0.0 {
                    continue;
                }
                let lambda = c64::new(sigma, 0.0) + c64::new(scale, 0.0) / mu;
                let mut v = vec.clone();
                normalize(&mut v);
                pairs.push(EigenPair { lambda, vector: v });
            }
            let pairs = keep_upper(pairs);
            if pairs.len() >= n_roots || nev >= 2 * n {
                break (pairs, ritz);
            }
            nev = (nev + nev / 2 + 2).min(2 * n);
        };
        // rigid-body roots: a double root λ = 0 is resolved only to ~√tol·|σ|; a root far below
        // the shift whose vector lies in the null space of K is set to exactly 0
        if sigma != 0.0 {
            let nk = frob(k).max(f64::MIN_POSITIVE);
            for p in pairs.iter_mut() {
                if p.lambda.norm() < 1e-3 * sigma.abs() {
                    let ur: Vec<f64> = p.vector.iter().map(|z| z.re).collect();
                    let ui: Vec<f64> = p.vector.iter().map(|z| z.im).collect();
                    let mut kr = vec![0.0; n];
                    let mut ki = vec![0.0; n];
                    pattern.mul_add(k, 1.0, &ur, &mut kr);
                    pattern.mul_add(k, 1.0, &ui, &mut ki);
                    let res = (frob(&kr).powi(2) + frob(&ki).powi(2)).sqrt();
                    if res <= 1e-6 * nk {
                        p.lambda = c64::new(0.0, 0.0);
                    }
                }
            }
            pairs.sort_by(|a, b| a.lambda.norm().total_cmp(&b.lambda.norm()));
        }
        pairs.truncate(n_roots);
        // backward errors
        let (nm, nd, nk) = (frob(m), frob(d), frob(k));
        let mut max_be: f64 = 0.0;
        let mut tmp = [
            vec![0.0; n],
            vec![0.0; n],
            vec![0.0; n],
            vec![0.0; n],
            vec![0.0; n],
            vec![0.0; n],
        ];
        // (rigid-body roots, |λ| far below the time scale, are defective double roots whose
        // computed vectors carry a √ε-size error; they are not a sign of an inaccurate solve)
        for p in pairs
            .iter()
            .filter(|p| self.options.backward_error && p.lambda.norm() > 1e-6 * scale)
        {
            let ur: Vec<f64> = p.vector.iter().map(|z| z.re).collect();
            let ui: Vec<f64> = p.vector.iter().map(|z| z.im).collect();
            for t in tmp.iter_mut() {
                t.fill(0.0);
            }
            let [kr, ki, dr, di, mr, mi] = &mut tmp;
            pattern.mul_add(k, 1.0, &ur, kr);
            pattern.mul_add(k, 1.0, &ui, ki);
            pattern.mul_add(d, 1.0, &ur, dr);
            pattern.mul_add(d, 1.0, &ui, di);
            pattern.mul_add(m, 1.0, &ur, mr);
            pattern.mul_add(m, 1.0, &ui, mi);
            let l = p.lambda;
            let l2 = l * l;
            let mut rn = 0.0;
            for i in 0..n {
                let r = c64::new(kr[i], ki[i])
                    + l * c64::new(dr[i], di[i])
                    + l2 * c64::new(mr[i], mi[i]);
                rn += r.norm_sqr();
            }
            let denom = l.norm_sqr() * nm + l.norm() * nd + nk;
            max_be = max_be.max(rn.sqrt() / denom);
        }
        if !ritz.converged && pairs.len() < n_roots {
            return Err(CoreError::NotConverged {
                what: "shift-invert Arnoldi eigen-solver".into(),
                detail: format!(
                    "the wanted Ritz values did not reach the tolerance {:e} after {} restarts",
                    self.options.tol, ritz.restarts
                ),
            });
        }
        Ok(Partial {
            pairs,
            requested: nev,
            dimension: ritz.dimension,
            applications: ritz.applications,
            converged: ritz.converged,
            sigma,
            scale,
            max_backward_error: max_be,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::eigen::dense::quadratic_eigen;

    /// A damped, gyroscopic-like chain of 60 DOFs: the partial solver reproduces the 8 lowest
    /// roots of the dense solver to 1e-10.
    #[test]
    fn matches_dense_on_chain() {
        let n = 60;
        let mut entries = Vec::new();
        for i in 0..n {
            entries.push((i, i));
            if i + 1 < n {
                entries.push((i, i + 1));
                entries.push((i + 1, i));
            }
            if i + 2 < n {
                entries.push((i, i + 2));
                entries.push((i + 2, i));
            }
        }
        let p = Pattern::new(n, entries);
        let mut m = p.zeros();
        let mut d = p.zeros();
        let mut k = p.zeros();
        for i in 0..n {
            m[p.slot(i, i).unwrap()] = 1.0 + 0.01 * i as f64;
            k[p.slot(i, i).unwrap()] = 2000.0;
            d[p.slot(i, i).unwrap()] = 0.3;
            if i + 1 < n {
                k[p.slot(i, i + 1).unwrap()] = -1000.0;
                k[p.slot(i + 1, i).unwrap()] = -1000.0;
            }
            if i + 2 < n {
                // skew (gyroscopic-like) coupling
                d[p.slot(i, i + 2).unwrap()] = 2.0;
                d[p.slot(i + 2, i).unwrap()] = -2.0;
            }
        }
        let dense = quadratic_eigen(
            p.to_dense(&m).as_ref(),
            p.to_dense(&d).as_ref(),
            p.to_dense(&k).as_ref(),
        )
        .unwrap();
        let mut s = Solver::new(p).unwrap();
        let part = s.lowest(&m, &d, &k, 8, None).unwrap();
        assert_eq!(part.pairs.len(), 8);
        assert!(part.converged);
        for (a, b) in part.pairs.iter().zip(&dense) {
            assert!(
                (a.lambda - b.lambda).norm() < 1e-10 * b.lambda.norm(),
                "{} vs {}",
                a.lambda,
                b.lambda
            );
        }
        assert!(part.max_backward_error < 1e-12);
        // warm start from the converged pairs converges again with fewer applications
        let again = s.lowest(&m, &d, &k, 8, Some(&part.pairs)).unwrap();
        assert!(
            (again.pairs[7].lambda - part.pairs[7].lambda).norm()
                < 1e-10 * part.pairs[7].lambda.norm()
        );
    }

    /// A free–free chain (singular K) is solved with a negative shift; the rigid-body root
    /// comes out at ~0.
    #[test]
    fn singular_stiffness_uses_shift() {
        let n = 40;
        let mut entries = Vec::new();
        for i in 0..n - 1 {
            entries.push((i, i + 1));
            entries.push((i + 1, i));
        }
        let p = Pattern::new(n, entries);
        let mut m = p.zeros();
        let d = p.zeros();
        let mut k = p.zeros();
        for i in 0..n {
            m[p.slot(i, i).unwrap()] = 1.0;
        }
        for i in 0..n - 1 {
            for (r, c, v) in [
                (i, i, 1.0),
                (i + 1, i + 1, 1.0),
                (i, i + 1, -1.0),
                (i + 1, i, -1.0),
            ] {
                k[p.slot(r, c).unwrap()] += 1e4 * v;
            }
        }
        let mut s = Solver::new(p.clone()).unwrap();
        let part = s.lowest(&m, &d, &k, 4, None).unwrap();
        assert!(part.sigma < 0.0);
        // the rigid-body double root λ = 0 comes out as one or two tiny roots (a √ε-size split
        // of the Jordan block), far below the first elastic root
        let elastic: Vec<_> = part
            .pairs
            .iter()
            .filter(|p| p.lambda.norm() > 1e-4)
            .collect();
        assert!((1..=2).contains(&(part.pairs.len() - elastic.len())));
        // free–free chain of unit masses and springs k: ω_j = 2√k sin(jπ/(2n))
        for (j, p) in elastic.iter().enumerate() {
            let want =
                2.0 * 100.0 * ((j + 1) as f64 * std::f64::consts::PI / (2.0 * n as f64)).sin();
            assert!(
                (p.lambda.im - want).abs() < 1e-9 * want,
                "{} vs {want}",
                p.lambda
            );
        }
    }
}

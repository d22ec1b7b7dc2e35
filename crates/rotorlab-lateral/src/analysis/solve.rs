//! The eigen-solution driver shared by modal, Campbell and critical-speed analyses: dense for
//! small models, sparse shift-invert Krylov–Schur for large ones (only the requested roots).

use crate::assembly::{Assembly, SpeedMatrices};
use crate::error::LateralError;
use rotorlab_core::eigen::EigenPair;
use rotorlab_core::eigen::dense::quadratic_eigen;
use rotorlab_core::eigen::shift_invert::Solver;
use serde::Serialize;

/// Which eigen-solver to use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Method {
    /// dense for models up to [`DENSE_MAX_DOF`] DOFs, shift-invert above
    #[default]
    Auto,
    /// full dense state-space solution (all roots)
    Dense,
    /// sparse shift-invert Krylov–Schur (requested roots only)
    ShiftInvert,
}

/// Largest model solved densely by [`Method::Auto`].
pub const DENSE_MAX_DOF: usize = 64;

/// Largest model [`Method::Auto`] solves densely when a quarter of its roots or more are asked
/// for: a Krylov space that nearly spans the state space gives spurious roots at the top of
/// the spectrum (QA: 80 of an 84-DOF undamped shaft's roots came with invented damping).
pub const DENSE_MAX_DOF_MANY_ROOTS: usize = 200;

/// Roots at one speed.
#[derive(Debug, Clone)]
pub struct RootSet {
    /// roots with Im λ ≥ 0 sorted by |λ| (at most the number requested)
    pub pairs: Vec<EigenPair>,
    /// the solver used
    pub method: Method,
    /// largest relative backward error of the returned roots (shift-invert only)
    pub backward_error: Option<f64>,
    /// whether every root met the solver's tolerance (always true for the dense solver)
    pub converged: bool,
}

/// Reusable driver: keeps the sparse solver (symbolic factorisation, cached numeric
/// factorisation of K) across calls on the same assembly.
#[derive(Debug, Clone)]
pub struct Driver {
    method: Method,
    requested: Method,
    solver: Option<Solver>,
}

impl Driver {
    /// Prepare a driver for an assembly.
    pub fn new(asm: &Assembly, method: Method) -> Result<Self, LateralError> {
        let requested = method;
        let method = match method {
            Method::Auto if asm.ndof <= DENSE_MAX_DOF => Method::Dense,
            Method::Auto => Method::ShiftInvert,
            m => m,
        };
        let solver = if method == Method::ShiftInvert {
            Some(
                Solver::new(asm.pattern.clone())
                    .map_err(|e| LateralError::analysis("sparse solver setup", e))?,
            )
        } else {
            None
        };
        Ok(Driver {
            method,
            requested,
            solver,
        })
    }

    /// The method in use.
    pub fn method(&self) -> Method {
        self.method
    }

    /// Turn the per-root backward-error check of the sparse solver on or off (sweeps turn it
    /// off: the Ritz residual test already bounds the error).
    pub fn set_backward_error(&mut self, on: bool) {
        if let Some(s) = &mut self.solver {
            s.options.backward_error = on;
        }
    }

    /// The `n_roots` roots of smallest |λ| (all roots with the dense method when `n_roots` is
    /// `usize::MAX`). `start` warm-starts the sparse solver with eigenvectors of a nearby speed.
    pub fn solve(
        &mut self,
        asm: &Assembly,
        sm: &SpeedMatrices,
        n_roots: usize,
        start: Option<&[EigenPair]>,
    ) -> Result<RootSet, LateralError> {
        self.solve_matrices(asm, &sm.m, &sm.d, &sm.k, n_roots, start)
    }

    /// As [`Driver::solve`] with explicit value arrays.
    pub fn solve_matrices(
        &mut self,
        asm: &Assembly,
        m: &[f64],
        d: &[f64],
        k: &[f64],
        n_roots: usize,
        start: Option<&[EigenPair]>,
    ) -> Result<RootSet, LateralError> {
        match &mut self.solver {
            None => {
                let p = &asm.pattern;
                let mut pairs = quadratic_eigen(
                    p.to_dense(m).as_ref(),
                    p.to_dense(d).as_ref(),
                    p.to_dense(k).as_ref(),
                )
                .map_err(|e| LateralError::analysis("eigen-solution", e))?;
                pairs.truncate(n_roots);
                Ok(RootSet {
                    pairs,
                    method: Method::Dense,
                    backward_error: None,
                    converged: true,
                })
            }
            Some(s) => {
                // DOFs without mass and damping (a massless shaft): the shift-invert solver
                // needs a regular mass matrix; the dense solver condenses them exactly
                let p = &asm.pattern;
                let massless = (0..asm.ndof)
                    .filter(|&i| {
                        p.slot(i, i).is_none_or(|k| m[k] == 0.0)
                            && p.slot(i, i).is_none_or(|k| d[k] == 0.0)
                    })
                    .count();
                let many = 4 * n_roots >= asm.ndof && asm.ndof <= DENSE_MAX_DOF_MANY_ROOTS;
                if massless > 0 || (many && self.requested == Method::Auto) {
                    if self.requested == Method::Auto {
                        self.solver = None;
                        self.method = Method::Dense;
                        return self.solve_matrices(asm, m, d, k, n_roots, start);
                    }
                    return Err(LateralError::analysis(
                        "eigen-solution",
                        rotorlab_core::CoreError::Singular {
                            what: format!("mass matrix ({massless} DOFs without mass or damping)"),
                            hint: "the shift-invert solver needs mass at every DOF (e.g. a massless shaft); use --method dense, which condenses massless DOFs exactly".into(),
                        },
                    ));
                }
                let n_roots = n_roots.min(asm.ndof);
                let part = s
                    .lowest(m, d, k, n_roots, start)
                    .map_err(|e| LateralError::analysis("eigen-solution", e))?;
                Ok(RootSet {
                    pairs: part.pairs,
                    method: Method::ShiftInvert,
                    backward_error: s.options.backward_error.then_some(part.max_backward_error),
                    converged: part.converged,
                })
            }
        }
    }
}

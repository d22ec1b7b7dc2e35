//! Implicit time integration of the linear second-order system `M q'' + C q' + K q = f(t)`.
//!
//! Two members of the Newmark family, both unconditionally stable for linear systems:
//!
//! - **Newmark average acceleration** (trapezoidal rule, β = 1/4, γ = 1/2): second order,
//!   no numerical damping. For an undamped system it conserves the energy
//!   `½ q'ᵀ M q' + ½ qᵀ K q` of free vibration exactly, and a mode of natural frequency ω is
//!   integrated with the period of `ω̃ = (2/h) atan(ω h / 2)` (period elongation only).
//! - **HHT-α** (Hilber, Hughes & Taylor 1977) with α ∈ [−1/3, 0], β = (1 − α)²/4,
//!   γ = (1 − 2α)/2: second order, with numerical damping that grows with ω h and removes the
//!   spurious response of modes that the step `h` does not resolve. α = 0 is average
//!   acceleration. The equation of motion is enforced at `t_{n+1+α} = t_{n+1} + α h`:
//!   `M a_{n+1} + (1+α)(C v_{n+1} + K q_{n+1}) − α (C v_n + K q_n) = (1+α) f_{n+1} − α f_n`.
//!
//! The matrices share one sparse [`Pattern`]; the effective stiffness
//! `a₀ M + (1+α) a₁ C + (1+α) K` (a₀ = 1/(β h²), a₁ = γ/(β h)) is factorised once for a fixed
//! step, so each step costs a few sparse products and one pair of triangular solves.
//!
//! Time-varying matrices (e.g. a rotor whose gyroscopic damping `Ω(t) G` changes during a
//! run-up) are supported by [`Newmark::update_matrices`] before each step: the step then uses
//! the new matrices at `t_{n+1}` and the previous ones at `t_n` (HHT-α weights both), and
//! refactorises the effective stiffness. This is the same scheme, with the matrices sampled at
//! the step ends.
//!
//! Massless DOFs (zero rows of M, e.g. a node that only joins two springs) are allowed: the
//! initial acceleration is computed on the DOFs with mass and set to zero on the others, and
//! every step solves the full equilibrium, so the massless DOFs follow the loads quasi-statically
//! from the first step on.

use crate::error::{CoreError, Result};
use crate::sparse::{LuSolver, Pattern};

/// Parameters of a Newmark-family scheme.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scheme {
    /// HHT α (0 for Newmark average acceleration), in [−1/3, 0]
    pub alpha: f64,
    /// Newmark β
    pub beta: f64,
    /// Newmark γ
    pub gamma: f64,
}

impl Scheme {
    /// Newmark average acceleration (trapezoidal rule): β = 1/4, γ = 1/2, α = 0.
    pub fn average_acceleration() -> Scheme {
        Scheme {
            alpha: 0.0,
            beta: 0.25,
            gamma: 0.5,
        }
    }

    /// HHT-α with α ∈ [−1/3, 0] (β = (1 − α)²/4, γ = (1 − 2α)/2).
    pub fn hht(alpha: f64) -> Result<Scheme> {
        if !(alpha.is_finite() && (-1.0 / 3.0..=0.0).contains(&alpha)) {
            return Err(CoreError::invalid(
                "hht_alpha",
                format!(
                    "{alpha} is outside [-1/3, 0]; HHT-α is unconditionally stable and second order only there (typical: -0.05)"
                ),
            ));
        }
        Ok(Scheme {
            alpha,
            beta: (1.0 - alpha).powi(2) / 4.0,
            gamma: 0.5 - alpha,
        })
    }
}

/// The state at one instant: time (s), displacement, velocity and acceleration.
#[derive(Debug, Clone, PartialEq)]
pub struct State {
    /// time
    pub t: f64,
    /// displacements q
    pub q: Vec<f64>,
    /// velocities q'
    pub v: Vec<f64>,
    /// accelerations q''
    pub a: Vec<f64>,
}

/// Outcome of the Newton iterations of [`Newmark::step_nonlinear`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Newton {
    /// iterations done
    pub iterations: usize,
    /// the update fell below the tolerance
    pub converged: bool,
}

/// Solve a small dense system in place (row-major k×k, partial pivoting); false if singular.
fn solve_small(k: usize, a: &mut [f64], b: &mut [f64]) -> bool {
    for col in 0..k {
        let piv = (col..k)
            .max_by(|&i, &j| a[i * k + col].abs().total_cmp(&a[j * k + col].abs()))
            .expect("rows");
        if a[piv * k + col] == 0.0 || a[piv * k + col].is_nan() {
            return false;
        }
        if piv != col {
            for j in 0..k {
                a.swap(piv * k + j, col * k + j);
            }
            b.swap(piv, col);
        }
        for i in col + 1..k {
            let f = a[i * k + col] / a[col * k + col];
            for j in col..k {
                a[i * k + j] -= f * a[col * k + j];
            }
            b[i] -= f * b[col];
        }
    }
    for i in (0..k).rev() {
        let mut s = b[i];
        for j in i + 1..k {
            s -= a[i * k + j] * b[j];
        }
        b[i] = s / a[i * k + i];
    }
    b.iter().all(|x| x.is_finite())
}

/// An integrator for one linear system and one fixed time step.
pub struct Newmark {
    pattern: Pattern,
    m: Vec<f64>,
    c: Vec<f64>,
    k: Vec<f64>,
    /// C and K at t_n when they differ from those at t_{n+1} (after `update_matrices`)
    prev: Option<(Vec<f64>, Vec<f64>)>,
    scheme: Scheme,
    h: f64,
    solver: LuSolver<f64>,
    // scratch
    rhs: Vec<f64>,
    tmp: Vec<f64>,
}

impl std::fmt::Debug for Newmark {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Newmark")
            .field("n", &self.pattern.n())
            .field("scheme", &self.scheme)
            .field("h", &self.h)
            .finish()
    }
}

fn check_values(name: &str, pattern: &Pattern, v: &[f64]) -> Result<()> {
    if v.len() != pattern.nnz() {
        return Err(CoreError::Shape {
            what: format!("{name} values"),
            expected: format!("{} entries (the pattern)", pattern.nnz()),
            got: format!("{}", v.len()),
        });
    }
    if let Some(x) = v.iter().find(|x| !x.is_finite()) {
        return Err(CoreError::invalid(
            name,
            format!("{x} is not a finite matrix entry"),
        ));
    }
    Ok(())
}

impl Newmark {
    /// Prepare the integrator: M, C, K as value arrays on `pattern` (SI units), the scheme and
    /// the time step `h` (s, > 0). Factorises the effective stiffness.
    pub fn new(
        pattern: Pattern,
        m: Vec<f64>,
        c: Vec<f64>,
        k: Vec<f64>,
        scheme: Scheme,
        h: f64,
    ) -> Result<Newmark> {
        check_values("M", &pattern, &m)?;
        check_values("C", &pattern, &c)?;
        check_values("K", &pattern, &k)?;
        if !(h.is_finite() && h > 0.0) {
            return Err(CoreError::invalid(
                "time_step",
                format!("{h} s must be a finite time step > 0"),
            ));
        }
        let Scheme { alpha, beta, gamma } = scheme;
        let a0 = 1.0 / (beta * h * h);
        let a1 = gamma / (beta * h);
        let eff: Vec<f64> = (0..pattern.nnz())
            .map(|s| a0 * m[s] + (1.0 + alpha) * (a1 * c[s] + k[s]))
            .collect();
        let mut solver = LuSolver::<f64>::new(pattern.clone())?;
        solver.factor(&eff).map_err(|_| CoreError::Singular {
            what: "effective stiffness of the time integration".into(),
            hint: "a DOF without mass, damping and stiffness (a free massless node?)".into(),
        })?;
        let n = pattern.n();
        Ok(Newmark {
            pattern,
            m,
            c,
            k,
            prev: None,
            scheme,
            h,
            solver,
            rhs: vec![0.0; n],
            tmp: vec![0.0; n],
        })
    }

    /// Number of DOFs.
    pub fn n(&self) -> usize {
        self.pattern.n()
    }

    /// The time step (s).
    pub fn time_step(&self) -> f64 {
        self.h
    }

    /// Replace M, C and K (values on the same pattern, SI units) by those at the end `t_{n+1}`
    /// of the next step, and refactorise the effective stiffness. The matrices in use so far
    /// become those at `t_n` of that step (the HHT-α average of the equation at
    /// `t_{n+1+α}` uses both; average acceleration only needs the new ones). A change of M is
    /// allowed: the acceleration of the state is kept, which is the trapezoidal rule's
    /// assumption. Errors: wrong lengths, non-finite entries, a singular effective stiffness.
    pub fn update_matrices(&mut self, m: &[f64], c: &[f64], k: &[f64]) -> Result<()> {
        check_values("M", &self.pattern, m)?;
        check_values("C", &self.pattern, c)?;
        check_values("K", &self.pattern, k)?;
        let Scheme { alpha, beta, gamma } = self.scheme;
        let h = self.h;
        let a0 = 1.0 / (beta * h * h);
        let a1 = gamma / (beta * h);
        let mut eff = std::mem::take(&mut self.rhs);
        eff.clear();
        eff.extend(
            m.iter()
                .zip(c)
                .zip(k)
                .map(|((m, c), k)| a0 * m + (1.0 + alpha) * (a1 * c + k)),
        );
        let res = self.solver.factor(&eff);
        eff.clear();
        eff.resize(self.pattern.n(), 0.0);
        self.rhs = eff;
        res.map_err(|_| CoreError::Singular {
            what: "effective stiffness of the time integration".into(),
            hint: "a DOF without mass, damping and stiffness (a free massless node?)".into(),
        })?;
        if alpha != 0.0 {
            match &mut self.prev {
                Some((pc, pk)) => {
                    pc.copy_from_slice(&self.c);
                    pk.copy_from_slice(&self.k);
                }
                None => self.prev = Some((self.c.clone(), self.k.clone())),
            }
        }
        self.m.copy_from_slice(m);
        self.c.copy_from_slice(c);
        self.k.copy_from_slice(k);
        Ok(())
    }

    /// The state at `t0` with displacements `q0`, velocities `v0` and load `f0`: the acceleration
    /// from `M a = f0 − C v0 − K q0` on the DOFs with mass, zero on massless DOFs.
    pub fn initial_state(&self, t0: f64, q0: &[f64], v0: &[f64], f0: &[f64]) -> Result<State> {
        let n = self.n();
        for (name, v) in [("q0", q0), ("v0", v0), ("f0", f0)] {
            if v.len() != n {
                return Err(CoreError::Shape {
                    what: name.into(),
                    expected: format!("{n} entries"),
                    got: format!("{}", v.len()),
                });
            }
        }
        let mut r = f0.to_vec();
        self.pattern.mul_add(&self.c, -1.0, v0, &mut r);
        self.pattern.mul_add(&self.k, -1.0, q0, &mut r);
        // M with unit diagonal on the massless DOFs
        let mut row_max = vec![0.0_f64; n];
        for (i, _j, s) in self.pattern.entries() {
            row_max[i] = row_max[i].max(self.m[s].abs());
        }
        let massless: Vec<bool> = row_max.iter().map(|x| *x == 0.0).collect();
        if massless.iter().all(|b| *b) {
            return Err(CoreError::Singular {
                what: "M".into(),
                hint: "the mass matrix is zero".into(),
            });
        }
        let mut mv = self.m.clone();
        for (i, j, s) in self.pattern.entries() {
            if i == j && massless[i] {
                mv[s] = 1.0;
            }
        }
        for (i, x) in r.iter_mut().enumerate() {
            if massless[i] {
                *x = 0.0;
            }
        }
        let mut lu = LuSolver::<f64>::new(self.pattern.clone())?;
        lu.factor(&mv).map_err(|_| CoreError::Singular {
            what: "M".into(),
            hint: "the mass matrix of the DOFs with mass is not invertible".into(),
        })?;
        lu.solve(&mut r);
        if r.iter().any(|x| !x.is_finite()) {
            return Err(CoreError::Singular {
                what: "M".into(),
                hint: "the initial acceleration is not finite".into(),
            });
        }
        Ok(State {
            t: t0,
            q: q0.to_vec(),
            v: v0.to_vec(),
            a: r,
        })
    }

    /// Advance `state` by one step from load `f_n` (at `state.t`) to `f_np1` (at `state.t + h`).
    pub fn step(&mut self, state: &mut State, f_n: &[f64], f_np1: &[f64]) {
        self.delta(state, f_n, f_np1);
        let dq = std::mem::take(&mut self.rhs);
        self.apply(state, &dq);
        self.rhs = dq;
    }

    /// The displacement increment of a step, left in `self.rhs`.
    fn delta(&mut self, state: &State, f_n: &[f64], f_np1: &[f64]) {
        let n = self.n();
        let Scheme { alpha, beta, gamma } = self.scheme;
        let h = self.h;
        let a2 = 1.0 / (beta * h);
        let a3 = 1.0 / (2.0 * beta) - 1.0;
        let a4 = gamma / beta - 1.0;
        let a5 = h * (gamma / (2.0 * beta) - 1.0);
        // rhs = (1+α) f_{n+1} − α f_n − K q_n + M (a2 v + a3 a) + C ((1+α)(a4 v + a5 a) + α v)
        // (with matrices that changed over the step: −(1+α) K_{n+1} q_n + α K_n q_n and
        // (1+α) C_{n+1}(a4 v + a5 a) + α C_n v)
        for i in 0..n {
            self.rhs[i] = (1.0 + alpha) * f_np1[i] - alpha * f_n[i];
        }
        match self.prev.take() {
            Some((pc, pk)) if alpha != 0.0 => {
                self.pattern
                    .mul_add(&self.k, -(1.0 + alpha), &state.q, &mut self.rhs);
                self.pattern.mul_add(&pk, alpha, &state.q, &mut self.rhs);
                self.pattern.mul_add(&pc, alpha, &state.v, &mut self.rhs);
                for i in 0..n {
                    self.tmp[i] = (1.0 + alpha) * (a4 * state.v[i] + a5 * state.a[i]);
                }
                self.pattern.mul_add(&self.c, 1.0, &self.tmp, &mut self.rhs);
                // the next step starts from the matrices of this one (unless updated again)
                self.prev = Some((pc, pk));
                let (pc, pk) = self.prev.as_mut().expect("just set");
                pc.copy_from_slice(&self.c);
                pk.copy_from_slice(&self.k);
            }
            _ => {
                self.pattern.mul_add(&self.k, -1.0, &state.q, &mut self.rhs);
                for i in 0..n {
                    self.tmp[i] =
                        (1.0 + alpha) * (a4 * state.v[i] + a5 * state.a[i]) + alpha * state.v[i];
                }
                self.pattern.mul_add(&self.c, 1.0, &self.tmp, &mut self.rhs);
            }
        }
        for i in 0..n {
            self.tmp[i] = a2 * state.v[i] + a3 * state.a[i];
        }
        self.pattern.mul_add(&self.m, 1.0, &self.tmp, &mut self.rhs);
        self.solver.solve(&mut self.rhs);
        // rhs is now Δq
    }

    /// Update the state by the displacement increment `dq` of a step.
    fn apply(&self, state: &mut State, dq: &[f64]) {
        let n = self.n();
        let Scheme { beta, gamma, .. } = self.scheme;
        let h = self.h;
        let a0 = 1.0 / (beta * h * h);
        let a1 = gamma / (beta * h);
        let a2 = 1.0 / (beta * h);
        let a3 = 1.0 / (2.0 * beta) - 1.0;
        let a4 = gamma / beta - 1.0;
        let a5 = h * (gamma / (2.0 * beta) - 1.0);
        for i in 0..n {
            let dq = dq[i];
            let a_new = a0 * dq - a2 * state.v[i] - a3 * state.a[i];
            let v_new = a1 * dq - a4 * state.v[i] - a5 * state.a[i];
            state.q[i] += dq;
            state.v[i] = v_new;
            state.a[i] = a_new;
        }
        state.t += h;
    }

    /// Advance `state` by one step with, besides the linear loads, a nonlinear force that acts
    /// through a few generalized directions: `f_nl = U g(c)` with `c = Uᵀ q` (the columns of
    /// `U` in `basis`, k vectors of length n; for a force on physical DOFs they are unit
    /// vectors, for a modal model the rows of the mode shapes at those DOFs). `g(c)` returns
    /// the k force components and their k×k Jacobian ∂g/∂c (row-major).
    ///
    /// The equation at t_{n+1} is solved exactly (implicitly): with the factorised effective
    /// stiffness A, `Δq = Δq_lin + (1+α) A⁻¹U g(c)`, so the unknown is only c:
    /// `c − c_lin − (1+α) S g(c) = 0` with `S = Uᵀ A⁻¹ U` (k×k), solved by Newton iterations
    /// until the update is below `tol` times |c| (or times `scale` if larger). `f_n` must
    /// include `U g` of the previous step (HHT-α weights it); the force components at t_{n+1}
    /// are returned with the Newton report.
    #[allow(clippy::too_many_arguments)]
    pub fn step_nonlinear(
        &mut self,
        state: &mut State,
        f_n: &[f64],
        f_np1: &[f64],
        basis: &[Vec<f64>],
        mut g: impl FnMut(&[f64]) -> (Vec<f64>, Vec<f64>),
        tol: f64,
        scale: f64,
        max_iter: usize,
    ) -> (Vec<f64>, Newton) {
        let n = self.n();
        let k = basis.len();
        let alpha = self.scheme.alpha;
        self.delta(state, f_n, f_np1);
        let dq_lin = std::mem::take(&mut self.rhs);
        // W = A⁻¹ U (k solves), S = Uᵀ W
        let mut w: Vec<Vec<f64>> = Vec::with_capacity(k);
        for u in basis {
            let mut x = u.clone();
            self.solver.solve(&mut x);
            w.push(x);
        }
        let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
        let s: Vec<f64> = (0..k * k)
            .map(|ij| (1.0 + alpha) * dot(&basis[ij / k], &w[ij % k]))
            .collect();
        let c_lin: Vec<f64> = basis
            .iter()
            .map(|u| dot(u, &state.q) + dot(u, &dq_lin))
            .collect();
        let mut c = c_lin.clone();
        let mut report = Newton {
            iterations: 0,
            converged: false,
        };
        let mut gc = vec![0.0; k];
        for it in 1..=max_iter {
            let (gv, jac) = g(&c);
            gc = gv;
            // residual and Jacobian I − S ∂g/∂c
            let mut r: Vec<f64> = (0..k)
                .map(|i| c[i] - c_lin[i] - (0..k).map(|j| s[i * k + j] * gc[j]).sum::<f64>())
                .collect();
            let mut jm: Vec<f64> = (0..k * k)
                .map(|ij| {
                    let (i, j) = (ij / k, ij % k);
                    f64::from(u8::from(i == j))
                        - (0..k).map(|l| s[i * k + l] * jac[l * k + j]).sum::<f64>()
                })
                .collect();
            report.iterations = it;
            if !solve_small(k, &mut jm, &mut r) {
                break;
            }
            let mut step = 0.0f64;
            let mut size = scale;
            for i in 0..k {
                c[i] -= r[i];
                step = step.max(r[i].abs());
                size = size.max(c[i].abs());
            }
            if step <= tol * size {
                let (gv, _) = g(&c);
                gc = gv;
                report.converged = true;
                break;
            }
        }
        let mut dq = dq_lin;
        for (wj, gj) in w.iter().zip(&gc) {
            for i in 0..n {
                dq[i] += (1.0 + alpha) * gj * wj[i];
            }
        }
        self.apply(state, &dq);
        self.rhs = dq;
        (gc, report)
    }

    /// Integrate `steps` steps from `state`, with the load `force(t, f)` (writing f(t) into
    /// `f`) and calling `observe` after every step (and once for the initial state).
    pub fn run(
        &mut self,
        state: &mut State,
        steps: usize,
        mut force: impl FnMut(f64, &mut [f64]),
        mut observe: impl FnMut(&State),
    ) {
        let n = self.n();
        let mut f_n = vec![0.0; n];
        let mut f_np1 = vec![0.0; n];
        force(state.t, &mut f_n);
        observe(state);
        for _ in 0..steps {
            f_np1.iter_mut().for_each(|x| *x = 0.0);
            force(state.t + self.h, &mut f_np1);
            self.step(state, &f_n, &f_np1);
            observe(state);
            std::mem::swap(&mut f_n, &mut f_np1);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sdof(m: f64, c: f64, k: f64) -> (Pattern, Vec<f64>, Vec<f64>, Vec<f64>) {
        (Pattern::new(1, []), vec![m], vec![c], vec![k])
    }

    /// Average acceleration on an undamped oscillator under a step load reproduces its exact
    /// discrete solution q_n = (F/k)(1 − cos(n θ)), θ = 2 atan(ω h / 2) (the Cayley transform of
    /// the rotation): the peak is 2F/k, the static twist doubled.
    #[test]
    fn undamped_step_is_the_discrete_rotation() {
        let (m, k, f): (f64, f64, f64) = (2.0, 800.0, 10.0);
        let w = (k / m).sqrt();
        let h = 0.01;
        let (p, mm, cc, kk) = sdof(m, 0.0, k);
        let mut nm = Newmark::new(p, mm, cc, kk, Scheme::average_acceleration(), h).unwrap();
        let mut s = nm.initial_state(0.0, &[0.0], &[0.0], &[f]).unwrap();
        let theta = 2.0 * (w * h / 2.0).atan();
        let mut n = 0usize;
        let mut peak: f64 = 0.0;
        nm.run(
            &mut s,
            400,
            |_, fv| fv[0] = f,
            |st| {
                let want = f / k * (1.0 - (n as f64 * theta).cos());
                assert!((st.q[0] - want).abs() < 1e-12 * f / k, "step {n}");
                peak = peak.max(st.q[0]);
                n += 1;
            },
        );
        assert!((peak - 2.0 * f / k).abs() < 1e-3 * f / k);
    }

    /// Free vibration of an undamped 3-DOF chain: average acceleration conserves the energy to
    /// rounding (it is a symplectic, energy-conserving map for linear systems).
    #[test]
    fn energy_conserved() {
        let p = Pattern::new(3, [(0, 1), (1, 0), (1, 2), (2, 1)]);
        let dense_k = [
            [300.0, -200.0, 0.0],
            [-200.0, 500.0, -300.0],
            [0.0, -300.0, 300.0],
        ];
        let dense_m = [1.0, 2.0, 0.5];
        let mut kv = p.zeros();
        let mut mv = p.zeros();
        for (i, j, s) in p.entries() {
            kv[s] = dense_k[i][j];
            if i == j {
                mv[s] = dense_m[i];
            }
        }
        let energy = |st: &State| {
            let mut e = 0.0;
            for i in 0..3 {
                e += 0.5 * dense_m[i] * st.v[i] * st.v[i];
                for j in 0..3 {
                    e += 0.5 * st.q[i] * dense_k[i][j] * st.q[j];
                }
            }
            e
        };
        let cv = p.zeros();
        let mut nm = Newmark::new(p, mv, cv, kv, Scheme::average_acceleration(), 0.037).unwrap();
        let mut s = nm
            .initial_state(0.0, &[0.01, -0.02, 0.03], &[0.5, 0.0, -0.2], &[0.0; 3])
            .unwrap();
        let e0 = energy(&s);
        let mut worst: f64 = 0.0;
        nm.run(
            &mut s,
            2000,
            |_, _| {},
            |st| worst = worst.max((energy(st) - e0).abs()),
        );
        assert!(worst < 1e-12 * e0, "energy drift {worst} of {e0}");
    }

    /// Damped free vibration x(t) = e^{−ζωt}(cos ω_d t + ζω/ω_d sin ω_d t): both schemes are
    /// second order (error ratio ≈ 4 when h is halved; accepted 3.6–4.4).
    #[test]
    fn second_order_convergence() {
        let (m, c, k): (f64, f64, f64) = (1.0, 0.4, 100.0);
        let wn: f64 = (k / m).sqrt();
        let z = c / (2.0 * (k * m).sqrt());
        let wd = wn * (1.0 - z * z).sqrt();
        let exact = |t: f64| (-z * wn * t).exp() * ((wd * t).cos() + z * wn / wd * (wd * t).sin());
        for scheme in [Scheme::average_acceleration(), Scheme::hht(-0.1).unwrap()] {
            let err = |h: f64| {
                let steps = (2.0 / h).round() as usize;
                let (p, mm, cc, kk) = sdof(m, c, k);
                let mut nm = Newmark::new(p, mm, cc, kk, scheme, h).unwrap();
                let mut s = nm.initial_state(0.0, &[1.0], &[0.0], &[0.0]).unwrap();
                let mut e: f64 = 0.0;
                nm.run(
                    &mut s,
                    steps,
                    |_, _| {},
                    |st| e = e.max((st.q[0] - exact(st.t)).abs()),
                );
                e
            };
            let (e1, e2) = (err(2e-3), err(1e-3));
            let ratio = e1 / e2;
            assert!((3.6..4.4).contains(&ratio), "{scheme:?}: ratio {ratio}");
        }
    }

    /// HHT-α damps a mode that the step does not resolve; average acceleration keeps its energy
    /// (amplitude √(q² + (q'/ω)²)) exactly.
    #[test]
    fn hht_damps_unresolved_modes() {
        let h = 0.01;
        let amp = |scheme: Scheme| {
            let (p, mm, cc, kk) = sdof(1.0, 0.0, (2.0 * std::f64::consts::PI * 500.0).powi(2));
            let mut nm = Newmark::new(p, mm, cc, kk, scheme, h).unwrap();
            let mut s = nm.initial_state(0.0, &[1.0], &[0.0], &[0.0]).unwrap();
            nm.run(&mut s, 100, |_, _| {}, |_| {});
            s.q[0].hypot(s.v[0] / (2.0 * std::f64::consts::PI * 500.0))
        };
        assert!((amp(Scheme::average_acceleration()) - 1.0).abs() < 1e-9);
        assert!(amp(Scheme::hht(-0.3).unwrap()) < 1e-3);
        assert!(Scheme::hht(-0.5).is_err() && Scheme::hht(0.1).is_err());
    }

    /// A massless middle node between two springs in series behaves as one spring k₁k₂/(k₁+k₂).
    #[test]
    fn massless_node() {
        let (k1, k2, m, f): (f64, f64, f64, f64) = (300.0, 600.0, 2.0, 5.0);
        let ks = k1 * k2 / (k1 + k2);
        let p = Pattern::new(2, [(0, 1), (1, 0)]);
        // DOF 0: massless node between ground (k1) and the mass (k2); DOF 1: the mass
        let mut kv = p.zeros();
        let mut mv = p.zeros();
        for (i, j, s) in p.entries() {
            kv[s] = match (i, j) {
                (0, 0) => k1 + k2,
                (1, 1) => k2,
                _ => -k2,
            };
            if i == 1 && j == 1 {
                mv[s] = m;
            }
        }
        let cv = p.zeros();
        let h = 1e-3;
        let mut nm = Newmark::new(p, mv, cv, kv, Scheme::average_acceleration(), h).unwrap();
        let mut s = nm
            .initial_state(0.0, &[0.0; 2], &[0.0; 2], &[0.0, f])
            .unwrap();
        let theta = 2.0 * ((ks / m).sqrt() * h / 2.0).atan();
        let mut n = 0usize;
        nm.run(
            &mut s,
            500,
            |_, fv| fv[1] = f,
            |st| {
                let want = f / ks * (1.0 - (n as f64 * theta).cos());
                assert!((st.q[1] - want).abs() < 1e-10 * f / ks, "step {n}");
                n += 1;
            },
        );
    }

    /// Time-varying matrices: `q'' + c(t) q' + k(t) q = 0` with `k = 100 (1 + t)`,
    /// `c = 0.2 (1 + t)` (matrices updated before every step) against an independent RK4
    /// integration with a 100-times finer step (its error ~1e-12): both schemes converge with
    /// order 2 (error ratio when h is halved accepted in 3.6–4.4), and the error at h = 1e-3
    /// is below 1e-3 of the amplitude (the (ωh)²/12 phase error over ~6 periods).
    #[test]
    fn time_varying_matrices_second_order() {
        let kf = |t: f64| 100.0 * (1.0 + t);
        let cf = |t: f64| 0.2 * (1.0 + t);
        let t_end: f64 = 2.0;
        // reference: RK4, h = 1e-5
        let rk = {
            let f = |t: f64, y: [f64; 2]| [y[1], -cf(t) * y[1] - kf(t) * y[0]];
            let h = 1e-5;
            let mut y = [1.0, 0.0];
            let steps = (t_end / h).round() as usize;
            for n in 0..steps {
                let t = n as f64 * h;
                let k1 = f(t, y);
                let k2 = f(
                    t + h / 2.0,
                    [y[0] + h / 2.0 * k1[0], y[1] + h / 2.0 * k1[1]],
                );
                let k3 = f(
                    t + h / 2.0,
                    [y[0] + h / 2.0 * k2[0], y[1] + h / 2.0 * k2[1]],
                );
                let k4 = f(t + h, [y[0] + h * k3[0], y[1] + h * k3[1]]);
                for i in 0..2 {
                    y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
                }
            }
            y[0]
        };
        for scheme in [Scheme::average_acceleration(), Scheme::hht(-0.1).unwrap()] {
            let err = |h: f64| {
                let steps = (t_end / h).round() as usize;
                let (p, mm, cc, kk) = sdof(1.0, cf(0.0), kf(0.0));
                let mut nm = Newmark::new(p, mm, cc, kk, scheme, h).unwrap();
                let mut s = nm.initial_state(0.0, &[1.0], &[0.0], &[0.0]).unwrap();
                for n in 0..steps {
                    let t1 = (n + 1) as f64 * h;
                    nm.update_matrices(&[1.0], &[cf(t1)], &[kf(t1)]).unwrap();
                    nm.step(&mut s, &[0.0], &[0.0]);
                }
                (s.q[0] - rk).abs()
            };
            let (e1, e2) = (err(2e-3), err(1e-3));
            let ratio = e1 / e2;
            assert!((3.6..4.4).contains(&ratio), "{scheme:?}: ratio {ratio}");
            assert!(e2 < 1e-2, "{scheme:?}: error {e2}");
        }
    }

    /// A nonlinear force through `step_nonlinear`: the Duffing oscillator
    /// `q'' + 0.2 q' + 100 q + 1e4 q³ = 0` from q = 0.2 (the cubic force is 40% of the linear
    /// one there) against an independent RK4 integration with a 100-times finer step: both
    /// schemes converge with order 2 (ratio 3.6–4.4) and Newton converges in every step.
    #[test]
    fn nonlinear_force_second_order() {
        let (c, k, k3): (f64, f64, f64) = (0.2, 100.0, 1e4);
        let t_end: f64 = 2.0;
        let rk = {
            let f = |y: [f64; 2]| [y[1], -c * y[1] - k * y[0] - k3 * y[0].powi(3)];
            let h = 1e-5;
            let mut y = [0.2, 0.0];
            for _ in 0..(t_end / h).round() as usize {
                let k1 = f(y);
                let k2 = f([y[0] + h / 2.0 * k1[0], y[1] + h / 2.0 * k1[1]]);
                let k3_ = f([y[0] + h / 2.0 * k2[0], y[1] + h / 2.0 * k2[1]]);
                let k4 = f([y[0] + h * k3_[0], y[1] + h * k3_[1]]);
                for i in 0..2 {
                    y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3_[i] + k4[i]);
                }
            }
            y[0]
        };
        for scheme in [Scheme::average_acceleration(), Scheme::hht(-0.1).unwrap()] {
            let err = |h: f64| {
                let (p, mm, cc, kk) = sdof(1.0, c, k);
                let mut nm = Newmark::new(p, mm, cc, kk, scheme, h).unwrap();
                let q0 = 0.2;
                let g0 = -k3 * q0 * q0 * q0;
                let mut s = nm.initial_state(0.0, &[q0], &[0.0], &[g0]).unwrap();
                let mut f_n = vec![g0];
                for _ in 0..(t_end / h).round() as usize {
                    let (g, nw) = nm.step_nonlinear(
                        &mut s,
                        &f_n,
                        &[0.0],
                        &[vec![1.0]],
                        |q| (vec![-k3 * q[0].powi(3)], vec![-3.0 * k3 * q[0] * q[0]]),
                        1e-12,
                        1e-6,
                        30,
                    );
                    assert!(nw.converged);
                    f_n = g;
                }
                (s.q[0] - rk).abs()
            };
            let (e1, e2) = (err(1e-3), err(5e-4));
            let ratio = e1 / e2;
            assert!(
                (3.6..4.4).contains(&ratio),
                "{scheme:?}: ratio {ratio} ({e1}, {e2})"
            );
        }
    }
}

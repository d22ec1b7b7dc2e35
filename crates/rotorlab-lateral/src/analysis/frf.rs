//! Frequency response functions and general harmonic response at a fixed rotor speed, swept
//! in excitation frequency (or synchronous: the frequency equals the speed at every point).
//!
//! Each frequency is one factorisation of the dynamic stiffness
//! `Z = K + ΩK_c − ω²M + iω(C + ΩG)` on the model's banded pattern and one solve per requested
//! input column: the inverse is never formed. With `x(t) = Re(X e^{iωt})`, a receptance is
//! `H = X/F`, a mobility `iω·H` and an accelerance `−ω²·H`.

use super::response::ComplexSolver;
use crate::assembly::Assembly;
use crate::error::LateralError;
use crate::model::RotorModel;
use faer::c64;
use rayon::prelude::*;
use rotorlab_core::Warning;
use rotorlab_core::units::{rad_s_to_hz, rad_s_to_rpm};
use serde::Serialize;

/// Direction of a DOF at a node (docs/conventions.md: shaft nodes `[x, y, α, β]`, support
/// nodes `[x, y]`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Direction {
    /// translation x, m (force F_x, N)
    X,
    /// translation y, m (force F_y, N)
    Y,
    /// rotation α about x, rad (moment M_x, N·m)
    Alpha,
    /// rotation β about y, rad (moment M_y, N·m)
    Beta,
}

impl Direction {
    /// Offset within the node's DOFs.
    pub fn offset(self) -> usize {
        match self {
            Direction::X => 0,
            Direction::Y => 1,
            Direction::Alpha => 2,
            Direction::Beta => 3,
        }
    }

    /// Label ("x", "y", "alpha", "beta").
    pub fn as_str(self) -> &'static str {
        match self {
            Direction::X => "x",
            Direction::Y => "y",
            Direction::Alpha => "alpha",
            Direction::Beta => "beta",
        }
    }

    /// Whether the DOF is a rotation.
    pub fn is_rotation(self) -> bool {
        matches!(self, Direction::Alpha | Direction::Beta)
    }

    /// Parse "x", "y", "alpha"/"a"/"rx", "beta"/"b"/"ry".
    pub fn parse(s: &str) -> Option<Self> {
        match s.trim().to_ascii_lowercase().as_str() {
            "x" => Some(Direction::X),
            "y" => Some(Direction::Y),
            "alpha" | "a" | "rx" => Some(Direction::Alpha),
            "beta" | "b" | "ry" => Some(Direction::Beta),
            _ => None,
        }
    }
}

/// One DOF: node and direction.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Dof {
    /// node
    pub node: usize,
    /// direction
    pub direction: Direction,
}

impl Dof {
    /// Global DOF index, checked against the model.
    pub fn index(&self, model: &RotorModel, what: &str) -> Result<usize, LateralError> {
        if self.node >= model.n_nodes() {
            return Err(LateralError::invalid(
                what,
                format!(
                    "node {} does not exist; the model has nodes 0 to {}",
                    self.node,
                    model.n_nodes() - 1
                ),
            ));
        }
        if !model.is_shaft_node(self.node) && self.direction.is_rotation() {
            return Err(LateralError::invalid(
                what,
                format!(
                    "node {} is a support node with x and y only; {} is a shaft-node rotation",
                    self.node,
                    self.direction.as_str()
                ),
            ));
        }
        Ok(model.dof(self.node) + self.direction.offset())
    }

    /// Label such as "3x" or "5beta".
    pub fn label(&self) -> String {
        format!("{}{}", self.node, self.direction.as_str())
    }
}

/// Which FRF.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum FrfKind {
    /// displacement per force, `X/F`
    #[default]
    Receptance,
    /// velocity per force, `iω X/F`
    Mobility,
    /// acceleration per force, `−ω² X/F`
    Accelerance,
}

impl FrfKind {
    /// Label.
    pub fn as_str(self) -> &'static str {
        match self {
            FrfKind::Receptance => "receptance",
            FrfKind::Mobility => "mobility",
            FrfKind::Accelerance => "accelerance",
        }
    }

    /// Factor from receptance at frequency ω.
    fn factor(self, w: f64) -> c64 {
        match self {
            FrfKind::Receptance => c64::new(1.0, 0.0),
            FrfKind::Mobility => c64::new(0.0, w),
            FrfKind::Accelerance => c64::new(-w * w, 0.0),
        }
    }

    /// SI unit of one entry from the input and output DOF kinds: `m/N`, `rad/(N*m)`,
    /// `(m/s)/N`, `(rad/s^2)/(N*m)`, … A compound numerator or denominator is in parentheses
    /// (in the input unit grammar of docs/conventions.md `/` divides by the next factor only,
    /// so `m/N*m` would read m²/N). This is an output label; the input grammar refuses
    /// parentheses.
    pub fn unit(self, output_rotation: bool, input_rotation: bool) -> String {
        let out = if output_rotation { "rad" } else { "m" };
        let inp = if input_rotation { "(N*m)" } else { "N" };
        match self {
            FrfKind::Receptance => format!("{out}/{inp}"),
            FrfKind::Mobility => format!("({out}/s)/{inp}"),
            FrfKind::Accelerance => format!("({out}/s^2)/{inp}"),
        }
    }
}

/// Frequency axis: fixed rotor speed swept in frequency, or synchronous.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "lowercase", tag = "type")]
pub enum Sweep {
    /// rotor at `speed_rad_s`, excitation frequency swept
    Fixed {
        /// rotor speed, rad/s
        speed_rad_s: f64,
    },
    /// excitation frequency equal to the rotor speed at every point
    Synchronous,
}

/// Options of an FRF computation.
#[derive(Debug, Clone)]
pub struct FrfOptions {
    /// frequency axis
    pub sweep: Sweep,
    /// excitation frequencies (rotor speeds when synchronous), rad/s, increasing
    pub frequencies: Vec<f64>,
    /// input (force or moment) DOFs: one column of Z⁻¹ each
    pub inputs: Vec<Dof>,
    /// output (response) DOFs
    pub outputs: Vec<Dof>,
    /// receptance, mobility or accelerance
    pub kind: FrfKind,
}

/// One FRF between an output and an input DOF.
#[derive(Debug, Clone, Serialize)]
pub struct FrfPair {
    /// response DOF
    pub output: Dof,
    /// excitation DOF
    pub input: Dof,
    /// SI unit of `h`
    pub unit: String,
    /// complex FRF per frequency, `[re, im]`
    pub h: Vec<[f64; 2]>,
}

impl FrfPair {
    /// "H(3x, 5y)": response at 3x per unit excitation at 5y.
    pub fn label(&self) -> String {
        format!("H({}, {})", self.output.label(), self.input.label())
    }
}

/// Result of an FRF computation.
#[derive(Debug, Clone, Serialize)]
pub struct FrfResult {
    /// model name
    pub model: String,
    /// FRF kind
    pub kind: FrfKind,
    /// frequency axis
    pub sweep: Sweep,
    /// rotor speed, rpm (`null` when synchronous)
    pub speed_rpm: Option<f64>,
    /// excitation frequencies, rad/s
    pub frequencies_rad_s: Vec<f64>,
    /// excitation frequencies, Hz
    pub frequencies_hz: Vec<f64>,
    /// one entry per (output, input) pair, outputs varying fastest
    pub pairs: Vec<FrfPair>,
    /// whether some bearings, seals or supports have frequency-dependent coefficients; they
    /// were evaluated at each excitation frequency
    pub frequency_dependent_supports: bool,
    /// warnings
    pub warnings: Vec<Warning>,
}

/// Solutions at the output DOFs: `[frequency][right-hand side][output]`.
type Columns = Vec<Vec<Vec<c64>>>;

/// Solve `Z(Ω, ω) X = F` for every right-hand side at every frequency, returning the chosen
/// output DOFs: `out[freq][rhs][output]`. Right-hand sides are sparse `(dof, value)` lists.
fn solve_columns(
    model: &RotorModel,
    sweep: Sweep,
    freqs: &[f64],
    rhs: &[Vec<(usize, c64)>],
    outputs: &[usize],
) -> Result<(Columns, Vec<Warning>), LateralError> {
    let asm = Assembly::new(model)?;
    let solver = ComplexSolver::new(&asm)?;
    let threads = rayon::current_num_threads().max(1);
    let chunk = freqs.len().div_ceil(threads).max(1);
    type Part = (Columns, Vec<Warning>);
    let run = |part: &[f64]| -> Result<Part, LateralError> {
        let mut lu = solver.clone();
        let mut z = Vec::with_capacity(asm.pattern.nnz());
        let mut out = Vec::with_capacity(part.len());
        let mut warnings = Vec::new();
        let mut x = vec![c64::new(0.0, 0.0); asm.ndof];
        for &w in part {
            let speed = match sweep {
                Sweep::Fixed { speed_rad_s } => speed_rad_s,
                Sweep::Synchronous => w,
            };
            warnings.extend(asm.dynamic_stiffness_into(model, speed, w, &mut z)?);
            let what = || format!("harmonic response at {:.4} Hz", rad_s_to_hz(w));
            let cond = lu.factor_checked(
                &asm.pattern,
                &z,
                "the frequency coincides with an undamped natural frequency, or the rotor is free (no bearing holds a rigid-body motion) at 0 Hz",
            )
            .map_err(|e| LateralError::analysis(what(), e))?;
            let mut cols = Vec::with_capacity(rhs.len());
            for f in rhs {
                x.iter_mut().for_each(|v| *v = c64::new(0.0, 0.0));
                for &(d, v) in f {
                    x[d] += v;
                }
                let b_norm = cond.rhs_norm(&x);
                lu.solve(&mut x);
                cond.check(b_norm, &x)
                    .map_err(|e| LateralError::analysis(what(), e))?;
                if x.iter().any(|v| !(v.re.is_finite() && v.im.is_finite())) {
                    return Err(LateralError::analysis(
                        what(),
                        rotorlab_core::CoreError::Singular {
                            what: "dynamic stiffness".into(),
                            hint: "the frequency coincides with an undamped natural frequency"
                                .into(),
                        },
                    ));
                }
                cols.push(outputs.iter().map(|&o| x[o]).collect());
            }
            out.push(cols);
        }
        Ok((out, warnings))
    };
    let parts: Vec<Result<Part, LateralError>> = if threads > 1 && freqs.len() > 1 {
        freqs.par_chunks(chunk).map(run).collect()
    } else {
        vec![run(freqs)]
    };
    let mut all = Vec::with_capacity(freqs.len());
    let mut warnings: Vec<Warning> = Vec::new();
    // the response of an unstable rotor is a formal solution only: check the rotor speed (or
    // every speed of a synchronous sweep)
    let check = match sweep {
        Sweep::Fixed { speed_rad_s } => {
            super::unstable::check_sweep_stability(model, &asm, &[speed_rad_s])
        }
        Sweep::Synchronous => super::unstable::check_sweep_stability(model, &asm, freqs),
    };
    for p in parts {
        let (v, ws) = p?;
        all.extend(v);
        for w in ws {
            if !w.is_repeated_in(&warnings) {
                warnings.push(w);
            }
        }
    }
    warnings.extend(check);
    Ok((all, warnings))
}

fn check_sweep(sweep: Sweep, freqs: &[f64]) -> Result<(), LateralError> {
    if freqs.is_empty() {
        return Err(LateralError::invalid("frequencies", "no frequencies given"));
    }
    if let Some(f) = freqs.iter().find(|f| !(f.is_finite() && **f >= 0.0)) {
        return Err(LateralError::invalid(
            "frequencies",
            format!("frequency {f} rad/s is not a finite frequency >= 0"),
        ));
    }
    if let Some(w) = freqs.windows(2).find(|w| w[1] <= w[0]) {
        return Err(LateralError::invalid(
            "frequencies",
            format!(
                "frequencies must be strictly increasing, but {:.4} Hz follows {:.4} Hz",
                rad_s_to_hz(w[1]),
                rad_s_to_hz(w[0])
            ),
        ));
    }
    if let Sweep::Fixed { speed_rad_s } = sweep
        && !(speed_rad_s.is_finite() && speed_rad_s >= 0.0)
    {
        return Err(LateralError::invalid(
            "speed",
            format!("rotor speed {speed_rad_s} rad/s must be finite and >= 0"),
        ));
    }
    Ok(())
}

/// FRFs between every output and input DOF of `opts`.
pub fn frf(model: &RotorModel, opts: &FrfOptions) -> Result<FrfResult, LateralError> {
    check_sweep(opts.sweep, &opts.frequencies)?;
    if opts.inputs.is_empty() || opts.outputs.is_empty() {
        return Err(LateralError::invalid(
            "frf",
            "give at least one input and one output DOF",
        ));
    }
    let ins = opts
        .inputs
        .iter()
        .map(|d| d.index(model, "input"))
        .collect::<Result<Vec<_>, _>>()?;
    let outs = opts
        .outputs
        .iter()
        .map(|d| d.index(model, "output"))
        .collect::<Result<Vec<_>, _>>()?;
    let rhs: Vec<Vec<(usize, c64)>> = ins.iter().map(|&d| vec![(d, c64::new(1.0, 0.0))]).collect();
    let (sol, warnings) = solve_columns(model, opts.sweep, &opts.frequencies, &rhs, &outs)?;
    let mut pairs = Vec::with_capacity(ins.len() * outs.len());
    for (j, inp) in opts.inputs.iter().enumerate() {
        for (i, out) in opts.outputs.iter().enumerate() {
            pairs.push(FrfPair {
                output: *out,
                input: *inp,
                unit: opts
                    .kind
                    .unit(out.direction.is_rotation(), inp.direction.is_rotation()),
                h: opts
                    .frequencies
                    .iter()
                    .zip(&sol)
                    .map(|(w, s)| {
                        let h = s[j][i] * opts.kind.factor(*w);
                        [h.re, h.im]
                    })
                    .collect(),
            });
        }
    }
    Ok(FrfResult {
        model: model.name.clone(),
        kind: opts.kind,
        sweep: opts.sweep,
        speed_rpm: match opts.sweep {
            Sweep::Fixed { speed_rad_s } => Some(rad_s_to_rpm(speed_rad_s)),
            Sweep::Synchronous => None,
        },
        frequencies_hz: opts.frequencies.iter().map(|w| rad_s_to_hz(*w)).collect(),
        frequencies_rad_s: opts.frequencies.clone(),
        pairs,
        frequency_dependent_supports: model
            .connections
            .iter()
            .any(|c| c.coefficients.is_frequency_dependent()),
        warnings,
    })
}

/// A harmonic force or moment `Re(F e^{iωt})` at one DOF (N, or N·m for rotations).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct HarmonicForce {
    /// where it acts
    pub dof: Dof,
    /// complex 0-peak amplitude `[re, im]`, N or N·m
    pub amplitude: [f64; 2],
}

/// Response of one DOF to a set of harmonic forces.
#[derive(Debug, Clone, Serialize)]
pub struct HarmonicDof {
    /// DOF
    pub dof: Dof,
    /// complex 0-peak response per frequency `[re, im]`, m or rad
    pub response: Vec<[f64; 2]>,
}

/// Result of a harmonic response.
#[derive(Debug, Clone, Serialize)]
pub struct HarmonicResult {
    /// model name
    pub model: String,
    /// frequency axis
    pub sweep: Sweep,
    /// rotor speed, rpm (`null` when synchronous)
    pub speed_rpm: Option<f64>,
    /// excitation frequencies, rad/s
    pub frequencies_rad_s: Vec<f64>,
    /// excitation frequencies, Hz
    pub frequencies_hz: Vec<f64>,
    /// the forces applied
    pub forces: Vec<HarmonicForce>,
    /// responses
    pub outputs: Vec<HarmonicDof>,
    /// whether some bearings, seals or supports have frequency-dependent coefficients; they
    /// were evaluated at each excitation frequency
    pub frequency_dependent_supports: bool,
    /// warnings
    pub warnings: Vec<Warning>,
}

/// Response at `outputs` to the harmonic `forces` (all at the same frequency) over the sweep.
pub fn harmonic_response(
    model: &RotorModel,
    sweep: Sweep,
    frequencies: &[f64],
    forces: &[HarmonicForce],
    outputs: &[Dof],
) -> Result<HarmonicResult, LateralError> {
    check_sweep(sweep, frequencies)?;
    if forces.is_empty() {
        return Err(LateralError::invalid("forces", "no harmonic force given"));
    }
    let mut rhs = Vec::with_capacity(forces.len());
    for (k, f) in forces.iter().enumerate() {
        if !(f.amplitude[0].is_finite() && f.amplitude[1].is_finite()) {
            return Err(LateralError::invalid(
                format!("force[{k}]"),
                "amplitude must be finite",
            ));
        }
        rhs.push((
            f.dof.index(model, &format!("force[{k}]"))?,
            c64::new(f.amplitude[0], f.amplitude[1]),
        ));
    }
    let outs = outputs
        .iter()
        .map(|d| d.index(model, "output"))
        .collect::<Result<Vec<_>, _>>()?;
    let (sol, warnings) = solve_columns(model, sweep, frequencies, &[rhs], &outs)?;
    Ok(HarmonicResult {
        model: model.name.clone(),
        sweep,
        speed_rpm: match sweep {
            Sweep::Fixed { speed_rad_s } => Some(rad_s_to_rpm(speed_rad_s)),
            Sweep::Synchronous => None,
        },
        frequencies_hz: frequencies.iter().map(|w| rad_s_to_hz(*w)).collect(),
        frequencies_rad_s: frequencies.to_vec(),
        forces: forces.to_vec(),
        outputs: outputs
            .iter()
            .enumerate()
            .map(|(i, d)| HarmonicDof {
                dof: *d,
                response: sol.iter().map(|s| [s[0][i].re, s[0][i].im]).collect(),
            })
            .collect(),
        frequency_dependent_supports: model
            .connections
            .iter()
            .any(|c| c.coefficients.is_frequency_dependent()),
        warnings,
    })
}

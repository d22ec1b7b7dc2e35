//! Stability check at the speeds of a forced-response sweep (unbalance, FRF, harmonic).
//!
//! A forced response is the steady-state solution of `Z(Ω, ω) X = F`. For a rotor with a root
//! of positive real part at that speed the solution still exists, and equals what ROSS and any
//! other frequency-domain code prints, but the free motion grows without bound, so the rotor
//! never settles to it. The forced analyses therefore look at the roots at the sweep speeds
//! and warn `unstable_at_speed`, naming the speed ranges where some root grows and the smallest
//! log decrement found.
//!
//! Cost: one modal solution (the [`CHECK_MODES`] lowest roots, no mode shapes kept) per checked
//! speed. Sweeps of up to [`CHECK_SAMPLES`] speeds are checked at every speed; longer sweeps at
//! [`CHECK_SAMPLES`] evenly spaced speeds (first and last included), and where two neighbouring
//! samples differ, the boundary is located on the sweep's own grid by bisection (about
//! log₂ of the gap more solutions per boundary). An unstable stretch shorter than the sample
//! spacing that starts and ends between two stable samples can therefore be missed; the
//! `stability` command sweeps every speed.

use super::modal::{ModalOptions, modal_with};
use super::solve::{Driver, Method};
use crate::assembly::Assembly;
use crate::error::LateralError;
use crate::model::RotorModel;
use rayon::prelude::*;
use rotorlab_core::Warning;
use rotorlab_core::eigen::Category;
use rotorlab_core::units::rad_s_to_rpm;

/// Number of roots (lowest damped frequency first) checked at each speed.
pub const CHECK_MODES: usize = 16;
/// Sweeps with more speeds than this are checked at this many evenly spaced speeds, and the
/// boundaries between stable and unstable samples are refined by bisection on the sweep grid.
pub const CHECK_SAMPLES: usize = 17;

/// The least stable root at one speed.
#[derive(Debug, Clone, Copy)]
struct Least {
    /// some root grows (negatively damped, or a real root > 0)
    unstable: bool,
    /// smallest log decrement of the oscillatory roots (`None`: none, or only a real growing root)
    log_dec: Option<f64>,
    /// damped frequency of that root, Hz
    frequency_hz: f64,
    /// a real root grows (static divergence)
    divergent: bool,
}

fn least(
    model: &RotorModel,
    asm: &Assembly,
    driver: &mut Driver,
    speed: f64,
) -> Result<Least, LateralError> {
    let r = modal_with(
        model,
        asm,
        driver,
        speed,
        &ModalOptions {
            n_modes: CHECK_MODES.min(asm.ndof.max(1)),
            method: driver.method(),
            undamped: false,
        },
    )?;
    let mut out = Least {
        unstable: false,
        log_dec: None,
        frequency_hz: f64::NAN,
        divergent: false,
    };
    for m in &r.modes {
        match m.category {
            Category::NegativelyDamped => out.unstable = true,
            Category::NonOscillatoryUnstable => {
                out.unstable = true;
                out.divergent = true;
            }
            _ => {}
        }
        if let Some(ld) = m.log_dec
            && out.log_dec.is_none_or(|l| ld < l)
        {
            out.log_dec = Some(ld);
            out.frequency_hz = m.damped_frequency_hz;
        }
    }
    Ok(out)
}

/// Stability of the rotor over the speeds of a sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepStability {
    /// sweep speeds (rpm, first and last of each stretch) where some root grows
    pub unstable_ranges_rpm: Vec<[f64; 2]>,
    /// smallest log decrement found at an unstable checked speed (`None` when stable, or when
    /// only a real root grows)
    pub min_log_dec: Option<f64>,
    /// speed of `min_log_dec` (or of a growing real root), rpm
    pub min_log_dec_speed_rpm: Option<f64>,
    /// damped frequency of the root with `min_log_dec`, Hz
    pub min_log_dec_frequency_hz: Option<f64>,
    /// a real root grows (static divergence) at some checked speed
    pub divergent: bool,
    /// number of speeds at which the roots were computed
    pub checked_speeds: usize,
    /// the warning `unstable_at_speed` (`None` when stable at every checked speed)
    pub warning: Option<Warning>,
}

/// Check the rotor's stability at the sweep `speeds` (rad/s, increasing) and return the
/// warning `unstable_at_speed` when some root grows at some of them, or `stability_unchecked`
/// when the roots could not be computed. `None`: stable at every checked speed.
pub fn check_sweep_stability(
    model: &RotorModel,
    asm: &Assembly,
    speeds: &[f64],
) -> Option<Warning> {
    match scan(model, asm, speeds) {
        Ok(s) => s.warning,
        Err(e) => Some(Warning::new(
            "stability_unchecked",
            format!("the stability of the rotor at the sweep speeds was not checked: {e}"),
        )),
    }
}

/// The stability check of the forced analyses over `speeds` (rad/s, increasing); see the
/// module documentation for which speeds are solved.
pub fn sweep_stability(model: &RotorModel, speeds: &[f64]) -> Result<SweepStability, LateralError> {
    super::response::check_speeds(speeds)?;
    let asm = Assembly::new(model)?;
    scan(model, &asm, speeds)
}

fn scan(
    model: &RotorModel,
    asm: &Assembly,
    speeds: &[f64],
) -> Result<SweepStability, LateralError> {
    let n = speeds.len();
    let mut out = SweepStability {
        unstable_ranges_rpm: vec![],
        min_log_dec: None,
        min_log_dec_speed_rpm: None,
        min_log_dec_frequency_hz: None,
        divergent: false,
        checked_speeds: 0,
        warning: None,
    };
    if n == 0 {
        return Ok(out);
    }
    let mut driver = Driver::new(asm, Method::Auto)?;
    driver.set_backward_error(false);
    // the sampled grid indices
    let mut idx: Vec<usize> = if n <= CHECK_SAMPLES {
        (0..n).collect()
    } else {
        (0..CHECK_SAMPLES)
            .map(|k| {
                ((k as f64) * ((n - 1) as f64) / ((CHECK_SAMPLES - 1) as f64)).round() as usize
            })
            .collect()
    };
    idx.dedup();
    let solved: Vec<Result<(usize, Least), LateralError>> = idx
        .par_iter()
        .map_init(
            || driver.clone(),
            |d, &i| least(model, asm, d, speeds[i]).map(|l| (i, l)),
        )
        .collect();
    let mut at: Vec<Option<Least>> = vec![None; n];
    for s in solved {
        let (i, l) = s?;
        at[i] = Some(l);
    }
    // refine each change between neighbouring samples on the grid by bisection
    for w in idx.windows(2) {
        let (mut a, mut b) = (w[0], w[1]);
        let ua = at[a].map(|l| l.unstable);
        if ua == at[b].map(|l| l.unstable) {
            continue;
        }
        while b - a > 1 {
            let m = (a + b) / 2;
            let l = least(model, asm, &mut driver, speeds[m])?;
            at[m] = Some(l);
            if Some(l.unstable) == ua {
                a = m;
            } else {
                b = m;
            }
        }
    }
    // every grid speed takes the state of the last checked speed at or before it
    let mut state = vec![false; n];
    let mut cur = false;
    for i in 0..n {
        if let Some(l) = at[i] {
            cur = l.unstable;
        }
        state[i] = cur;
    }
    out.checked_speeds = at.iter().flatten().count();
    if !state.iter().any(|u| *u) {
        return Ok(out);
    }
    let mut ranges: Vec<(usize, usize)> = Vec::new();
    for i in 0..n {
        if state[i] {
            match ranges.last_mut() {
                Some(r) if r.1 + 1 == i => r.1 = i,
                _ => ranges.push((i, i)),
            }
        }
    }
    let text: Vec<String> = ranges
        .iter()
        .map(|&(a, b)| {
            if a == b {
                format!("{:.1} rpm", rad_s_to_rpm(speeds[a]))
            } else {
                format!(
                    "{:.1}–{:.1} rpm",
                    rad_s_to_rpm(speeds[a]),
                    rad_s_to_rpm(speeds[b])
                )
            }
        })
        .collect();
    // the smallest log decrement among the checked speeds
    let worst = at
        .iter()
        .enumerate()
        .filter_map(|(i, l)| l.map(|l| (i, l)))
        .filter(|(_, l)| l.unstable)
        .min_by(|x, y| {
            x.1.log_dec
                .unwrap_or(f64::INFINITY)
                .total_cmp(&y.1.log_dec.unwrap_or(f64::INFINITY))
        });
    out.unstable_ranges_rpm = ranges
        .iter()
        .map(|&(a, b)| [rad_s_to_rpm(speeds[a]), rad_s_to_rpm(speeds[b])])
        .collect();
    out.divergent = at.iter().flatten().any(|l| l.divergent);
    if let Some((i, l)) = worst {
        out.min_log_dec_speed_rpm = Some(rad_s_to_rpm(speeds[i]));
        if !l.divergent {
            out.min_log_dec = l.log_dec;
            out.min_log_dec_frequency_hz = Some(l.frequency_hz);
        }
    }
    let detail = match worst {
        Some((i, l)) if l.divergent => format!(
            "a real root grows (static divergence) at {:.1} rpm",
            rad_s_to_rpm(speeds[i])
        ),
        Some((i, l)) => format!(
            "smallest log decrement {:.4} at {:.1} rpm, mode at {:.2} Hz",
            l.log_dec.unwrap_or(f64::NAN),
            rad_s_to_rpm(speeds[i]),
            l.frequency_hz
        ),
        None => String::new(),
    };
    let how = if n <= CHECK_SAMPLES {
        "every sweep speed checked".to_string()
    } else {
        format!("{} of {n} sweep speeds checked", out.checked_speeds)
    };
    out.warning = Some(Warning::new(
        "unstable_at_speed",
        format!(
            "the rotor is unstable (some mode has a negative log decrement) at {} ({detail}; {how}, the {CHECK_MODES} lowest roots): the response there is the formal steady-state solution, which the unstable rotor does not settle to",
            text.join(", ")
        ),
    ));
    Ok(out)
}

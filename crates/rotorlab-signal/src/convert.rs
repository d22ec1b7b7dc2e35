//! Acceleration ↔ velocity ↔ displacement.
//!
//! - **Frequency domain** (`Method::Frequency`): X(f) is divided by (i 2π f)^m (multiplied for
//!   differentiation, with the lines below the corner set to zero) and, for integration,
//!   weighted by the zero-phase high-pass gain 1/(1 + (fc/f)^8) per integration — the magnitude of a 4th-order Butterworth high-pass applied forward and
//!   backward, as in the time method. The record is extended by its mirror image to length 2n
//!   before the FFT, so that the implied periodic signal has no jump at the ends. (An ideal
//!   brick-wall high-pass rings over the whole record: the edge mismatch of the integrand, turned
//!   into content at the corner and amplified by 1/ω^m there, gave errors of 24 µm mid-record and
//!   339 µm at the ends on a 104 µm displacement.)
//! - **Time domain** (`Method::Time`): each integration is a 4th-order Butterworth high-pass
//!   (zero phase) at the corner, the cumulative trapezoidal rule, and the same high-pass again to
//!   remove the integration constant and drift. The trapezoidal rule has the gain
//!   (ωΔt/2)/tan(ωΔt/2) ≈ 1 − (ωΔt)²/12 relative to 1/(iω): 0.03 % at f = fs/60. Differentiation
//!   uses central differences (gain sin(ωΔt)/(ωΔt)).
//!
//! Both methods are exact in phase above the corner (zero-phase filters); the filtfilt high-pass
//! gain at f is 1/(1 + (fc/f)^8) per pass, 0.4 % at 2 fc and 4·10⁻⁶ at 5 fc.
//!
//! # Edge transients
//! Whatever the method, the ends of the record hold the high-pass filter's settling transient:
//! the integration constants (the unknown initial velocity and displacement) and the mismatch
//! of the integrand at the ends are only removed by the high-pass, whose impulse response decays
//! as e^{−2π sin(π/8) fc t} = e^{−2.40 fc t}. [`settling_time_s`] = 4/fc (a decay to 7·10⁻⁵) is
//! the part at each end that overall levels leave out ([`settled_range`]).

use crate::channel::Signal;
use crate::error::{Result, SignalError};
use crate::filter::{Band, Family, design};
use crate::units::EngUnit;
use num_complex::Complex64;
use serde::Serialize;
use std::f64::consts::PI;

/// Integration/differentiation method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Method {
    /// division by iω in the frequency domain
    #[default]
    Frequency,
    /// trapezoidal integration between zero-phase high-pass filters
    Time,
}

impl Method {
    /// Parse `frequency` (`fft`) or `time`.
    pub fn parse(s: &str) -> Result<Method> {
        match s.trim().to_ascii_lowercase().as_str() {
            "frequency" | "fft" | "freq" => Ok(Method::Frequency),
            "time" => Ok(Method::Time),
            _ => Err(SignalError::invalid(
                "method",
                format!("'{s}' is not an integration method; use frequency or time"),
            )),
        }
    }
}

fn check_corner(fs: f64, hp: f64) -> Result<()> {
    if !(hp.is_finite() && hp > 0.0 && hp < fs / 2.0) {
        return Err(SignalError::invalid(
            "highpass",
            format!(
                "high-pass corner {hp} Hz must be above 0 and below the Nyquist frequency {} Hz (integration needs it to suppress drift)",
                fs / 2.0
            ),
        ));
    }
    Ok(())
}

/// Apply (i 2π f)^(−m) (m integrations; negative m differentiates) in the frequency domain, with
/// the zero-phase high-pass gain 1/(1 + (fc/f)^8) per integration at fc = `highpass_hz`.
/// Samples in SI in, SI out.
pub fn integrate_frequency(x: &[f64], fs_hz: f64, m: i32, highpass_hz: f64) -> Result<Vec<f64>> {
    check_corner(fs_hz, highpass_hz)?;
    let n = x.len();
    if n < 4 {
        return Err(SignalError::invalid(
            "signal",
            format!("{n} samples are too few to integrate"),
        ));
    }
    let mut e = Vec::with_capacity(2 * n);
    e.extend_from_slice(x);
    e.extend(x.iter().rev());
    let nn = e.len();
    let mut spec = crate::fft::rfft(&e);
    for (k, c) in spec.iter_mut().enumerate() {
        let f = k as f64 * fs_hz / nn as f64;
        if k == 0 || (m < 0 && f < highpass_hz) {
            // differentiation keeps the ideal high-pass (it attenuates the low lines anyway)
            *c = Complex64::new(0.0, 0.0);
        } else {
            let iw = Complex64::new(0.0, 2.0 * PI * f);
            let hp = if m > 0 {
                (1.0 / (1.0 + (highpass_hz / f).powi(8))).powi(m)
            } else {
                1.0
            };
            *c *= iw.powi(-m) * hp;
        }
    }
    // the Nyquist line of an even length cannot carry a quadrature term
    if nn.is_multiple_of(2) && m % 2 != 0 {
        let last = spec.len() - 1;
        spec[last] = Complex64::new(0.0, 0.0);
    }
    let y = crate::fft::irfft(&spec, nn);
    Ok(y[..n].to_vec())
}

/// Time-domain integration (m ≥ 1) or differentiation (m ≤ −1); see the module docs.
pub fn integrate_time(x: &[f64], fs_hz: f64, m: i32, highpass_hz: f64) -> Result<Vec<f64>> {
    let dt = 1.0 / fs_hz;
    let mut y = x.to_vec();
    if m > 0 {
        check_corner(fs_hz, highpass_hz)?;
        let hp = design(Family::Butterworth, 4, Band::Highpass(highpass_hz), fs_hz)?;
        for _ in 0..m {
            let f = hp.filtfilt(&y)?;
            let mut acc = 0.0;
            y[0] = 0.0;
            for i in 1..f.len() {
                acc += 0.5 * dt * (f[i] + f[i - 1]);
                y[i] = acc;
            }
            y = hp.filtfilt(&y)?;
        }
    } else {
        for _ in 0..(-m) {
            let n = y.len();
            if n < 3 {
                return Err(SignalError::invalid(
                    "signal",
                    format!("{n} samples are too few to differentiate"),
                ));
            }
            let mut d = vec![0.0; n];
            d[0] = (y[1] - y[0]) / dt;
            d[n - 1] = (y[n - 1] - y[n - 2]) / dt;
            for i in 1..n - 1 {
                d[i] = (y[i + 1] - y[i - 1]) / (2.0 * dt);
            }
            y = d;
        }
    }
    Ok(y)
}

/// Settling time of the integration high-pass at `highpass_hz`, s: 4/fc, over which its
/// slowest mode, e^{−2π sin(π/8) fc t}, decays to 7·10⁻⁵.
pub fn settling_time_s(highpass_hz: f64) -> f64 {
    4.0 / highpass_hz
}

/// The samples [start, end) of a record of `n` samples at `fs_hz` that are clear of the
/// high-pass settling transient at both ends ([`settling_time_s`]); `None` when the record is
/// shorter than three settling times (no settled middle of at least one settling time).
pub fn settled_range(n: usize, fs_hz: f64, highpass_hz: f64) -> Option<(usize, usize)> {
    let k = (settling_time_s(highpass_hz) * fs_hz).ceil() as usize;
    (n >= 3 * k && k > 0).then_some((k, n - k))
}

/// Samples left out at each end of a differentiated record in its overall levels. The mirror
/// extension of the frequency method keeps the record continuous but not its slope, and the
/// kink rings over a few tens of samples after differentiation (measured on a 25 µm tone at
/// 50.37 Hz, fs 2560 Hz, twice differentiated: 865 % of the peak at the last sample, 0.09 % at
/// 20 samples, 7·10⁻⁵ at 50; once: 29 %, 0.05 %, 2·10⁻⁵). QA: the 0-pk acceleration read 2.28 g
/// for a true 0.255 g.
pub const DIFFERENTIATION_EDGE: usize = 64;

/// The samples [start, end) of a differentiated record of `n` samples clear of the edge
/// ringing ([`DIFFERENTIATION_EDGE`] at each end); `None` below 4 × that length.
pub fn differentiated_range(n: usize) -> Option<(usize, usize)> {
    let k = DIFFERENTIATION_EDGE;
    (n >= 4 * k).then_some((k, n - k))
}

/// Convert a motion channel to `to` (another motion unit): scaling to SI, integrating or
/// differentiating as needed by `method`, scaling to `to`. A high-pass corner is needed for
/// integration.
pub fn convert(sig: &Signal, to: &EngUnit, method: Method, highpass_hz: f64) -> Result<Signal> {
    let from = &sig.meta.unit;
    let m = from.kind.integrations_to(to.kind).ok_or_else(|| {
        SignalError::invalid(
            "to",
            format!(
                "cannot convert '{}' ({:?}) to '{}' ({:?}): both must be acceleration, velocity or displacement units",
                from.symbol, from.kind, to.symbol, to.kind
            ),
        )
    })?;
    let si: Vec<f64> = sig.samples.iter().map(|v| v * from.si_factor).collect();
    let y = match (m, method) {
        (0, _) => si,
        (_, Method::Frequency) => integrate_frequency(&si, sig.fs_hz, m, highpass_hz)?,
        (_, Method::Time) => integrate_time(&si, sig.fs_hz, m, highpass_hz)?,
    };
    let mut out = sig.clone();
    out.samples = y.into_iter().map(|v| v / to.si_factor).collect();
    out.meta.unit = to.clone();
    Ok(out)
}

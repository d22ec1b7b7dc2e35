//! Spectral windows. All are cosine sums, periodic ("DFT-even", as `scipy.signal.get_window`
//! with `fftbins=True`): w[n] = Σ_k (−1)^k a_k cos(2π k n / N), n = 0 … N−1.
//!
//! | window | coefficients a_k | max. scalloping loss | ENBW (bins) |
//! |---|---|---|---|
//! | rectangular | 1 | 36.3 % (3.92 dB) | 1.000 |
//! | Hann | 0.5, 0.5 | 15.1 % (1.42 dB) | 1.500 |
//! | Hamming | 0.54, 0.46 | 18.3 % (1.75 dB) | 1.363 |
//! | Blackman–Harris (4-term, −92 dB) | 0.35875, 0.48829, 0.14128, 0.01168 | 9.1 % (0.83 dB) | 2.004 |
//! | flat-top (HFT95, Heinzel et al. 2002) | 1, 1.9383379, 1.3045202, 0.4028270, 0.0350665 | 0.051 % (0.0044 dB) | 3.811 |
//! | flat-top (scipy/MATLAB `flattop`) | 0.21557895, 0.41663158, 0.277263158, 0.083578947, 0.006947368 | 0.11 % (0.0098 dB) | 3.770 |
//!
//! Scalloping loss is the drop of a tone's bin value when the tone lies half-way between two
//! bins. The kernel [`Window::kernel`] gives the exact response at any bin offset; peak
//! interpolation ([`crate::spectrum::interpolate_peak`]) uses it to remove the loss for any
//! window.

use crate::error::{Result, SignalError};
use num_complex::Complex64;
use serde::Serialize;
use std::f64::consts::PI;

/// A spectral window.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum Window {
    /// no taper (boxcar)
    Rectangular,
    /// Hann (raised cosine)
    #[default]
    Hann,
    /// Hamming (0.54/0.46)
    Hamming,
    /// 4-term Blackman–Harris (−92 dB side lobes)
    BlackmanHarris,
    /// HFT95 flat-top (Heinzel, Rüdiger & Schilling 2002): amplitude within 0.051 % at any
    /// tone frequency
    FlatTop,
    /// the flat-top of scipy and MATLAB (`flattop`): 0.11 % scalloping
    FlatTopScipy,
}

impl Window {
    /// Every window, in the order of the table above.
    pub const ALL: [Window; 6] = [
        Window::Rectangular,
        Window::Hann,
        Window::Hamming,
        Window::BlackmanHarris,
        Window::FlatTop,
        Window::FlatTopScipy,
    ];

    /// Half-width of the main lobe, bins: the first zero of the kernel of a K-term cosine-sum
    /// window is K bins from its centre (rectangular 1, Hann and Hamming 2, Blackman-Harris 4,
    /// the 5-term flat-tops 5).
    pub fn main_lobe_half_width_bins(self) -> usize {
        self.coefficients().len()
    }

    /// The cosine-sum coefficients a_k.
    pub fn coefficients(self) -> &'static [f64] {
        match self {
            Window::Rectangular => &[1.0],
            Window::Hann => &[0.5, 0.5],
            Window::Hamming => &[0.54, 0.46],
            Window::BlackmanHarris => &[0.35875, 0.48829, 0.14128, 0.01168],
            Window::FlatTop => &[1.0, 1.9383379, 1.3045202, 0.4028270, 0.0350665],
            Window::FlatTopScipy => &[
                0.21557895,
                0.41663158,
                0.277263158,
                0.083578947,
                0.006947368,
            ],
        }
    }

    /// The name used on the command line and in JSON.
    pub fn name(self) -> &'static str {
        match self {
            Window::Rectangular => "rectangular",
            Window::Hann => "hann",
            Window::Hamming => "hamming",
            Window::BlackmanHarris => "blackman-harris",
            Window::FlatTop => "flat-top",
            Window::FlatTopScipy => "flat-top-scipy",
        }
    }

    /// Parse a window name (`rectangular`/`rect`/`boxcar`/`none`, `hann`/`hanning`, `hamming`,
    /// `blackman-harris`/`bh`, `flat-top`/`flattop`, `flat-top-scipy`).
    pub fn parse(text: &str) -> Result<Window> {
        match text.trim().to_ascii_lowercase().replace('_', "-").as_str() {
            "rectangular" | "rect" | "boxcar" | "uniform" | "none" => Ok(Window::Rectangular),
            "hann" | "hanning" => Ok(Window::Hann),
            "hamming" => Ok(Window::Hamming),
            "blackman-harris" | "blackmanharris" | "bh" => Ok(Window::BlackmanHarris),
            "flat-top" | "flattop" | "hft95" => Ok(Window::FlatTop),
            "flat-top-scipy" | "flattop-scipy" => Ok(Window::FlatTopScipy),
            _ => Err(SignalError::invalid(
                "window",
                format!(
                    "'{text}' is not a window; use rectangular, hann, hamming, blackman-harris, flat-top or flat-top-scipy"
                ),
            )),
        }
    }

    /// The N window samples.
    pub fn samples(self, n: usize) -> Vec<f64> {
        let a = self.coefficients();
        (0..n)
            .map(|i| {
                let th = 2.0 * PI * i as f64 / n as f64;
                a.iter()
                    .enumerate()
                    .map(|(k, ak)| {
                        let s = if k.is_multiple_of(2) { 1.0 } else { -1.0 };
                        s * ak * (k as f64 * th).cos()
                    })
                    .sum()
            })
            .collect()
    }

    /// The window's DTFT at a fractional bin offset ν: W(ν) = Σ_n w[n] e^{−i2πνn/N}, exact
    /// (a sum of shifted Dirichlet kernels). |W(0)| = Σ w.
    pub fn kernel(self, n: usize, nu: f64) -> Complex64 {
        let nf = n as f64;
        let dirichlet = |x: f64| -> Complex64 {
            // Σ_{m=0}^{N-1} e^{-i 2π x m / N}
            let s = (PI * x / nf).sin();
            let mag = if s.abs() < 1e-300 {
                // x is a multiple of N
                let k = (x / nf).round();
                nf * if (k as i64 * (n as i64 - 1)).rem_euclid(2) == 0 {
                    1.0
                } else {
                    -1.0
                }
            } else {
                (PI * x).sin() / s
            };
            Complex64::from_polar(1.0, -PI * x * (nf - 1.0) / nf) * mag
        };
        let a = self.coefficients();
        let mut w = Complex64::new(0.0, 0.0);
        for (k, ak) in a.iter().enumerate() {
            let s = if k.is_multiple_of(2) { 1.0 } else { -1.0 };
            if k == 0 {
                w += dirichlet(nu) * *ak;
            } else {
                w += (dirichlet(nu - k as f64) + dirichlet(nu + k as f64)) * (s * ak * 0.5);
            }
        }
        w
    }

    /// |W(ν)| / |W(0)|: the relative response to a tone ν bins from a bin centre.
    pub fn relative_response(self, n: usize, nu: f64) -> f64 {
        self.kernel(n, nu).norm() / self.kernel(n, 0.0).norm()
    }
}

/// Sums of a window used for the corrections: S1 = Σ w, S2 = Σ w².
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct WindowSums {
    /// N
    pub n: usize,
    /// Σ w (coherent gain × N)
    pub s1: f64,
    /// Σ w²
    pub s2: f64,
}

impl WindowSums {
    /// The sums of the given samples.
    pub fn of(w: &[f64]) -> WindowSums {
        WindowSums {
            n: w.len(),
            s1: w.iter().sum(),
            s2: w.iter().map(|v| v * v).sum(),
        }
    }

    /// Equivalent noise bandwidth in bins, N S2 / S1².
    pub fn enbw_bins(&self) -> f64 {
        self.n as f64 * self.s2 / (self.s1 * self.s1)
    }

    /// Coherent gain S1 / N.
    pub fn coherent_gain(&self) -> f64 {
        self.s1 / self.n as f64
    }
}

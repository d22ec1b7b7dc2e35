//! Engineering units of measured channels, transducer sensitivities and amplitude conventions.
//!
//! Samples are kept in the channel's engineering unit (g, mm/s, µm, V …) so that tables show the
//! numbers an analyst expects; [`EngUnit::si_factor`] converts to SI (m/s², m/s, m). The
//! conventions are documented in `docs/signals.md`.

use crate::error::{Result, SignalError};
use serde::Serialize;

/// Standard gravity, m/s² (the `g` of accelerometer calibrations).
pub const STANDARD_GRAVITY: f64 = 9.80665;

/// The physical kind of a channel's samples.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Kind {
    /// acceleration (SI m/s²)
    Acceleration,
    /// velocity (SI m/s)
    Velocity,
    /// displacement (SI m)
    Displacement,
    /// electrical signal (SI V)
    Voltage,
    /// anything else (full-scale fractions of a WAV file, counts, unknown units)
    Other,
}

impl Kind {
    /// The SI unit of the kind.
    pub fn si_symbol(self) -> &'static str {
        match self {
            Kind::Acceleration => "m/s^2",
            Kind::Velocity => "m/s",
            Kind::Displacement => "m",
            Kind::Voltage => "V",
            Kind::Other => "",
        }
    }

    /// Number of time integrations from `self` to `to` (negative: differentiations), for the
    /// motion kinds acceleration → velocity → displacement.
    pub fn integrations_to(self, to: Kind) -> Option<i32> {
        let rank = |k: Kind| match k {
            Kind::Acceleration => Some(0),
            Kind::Velocity => Some(1),
            Kind::Displacement => Some(2),
            _ => None,
        };
        Some(rank(to)? - rank(self)?)
    }
}

/// An engineering unit: its symbol, its kind and the factor that converts it to SI.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EngUnit {
    /// the symbol as printed, e.g. `"g"`, `"mm/s"`, `"um"`, `"mil"`
    pub symbol: String,
    /// the physical kind
    pub kind: Kind,
    /// SI value of one unit (1 g = 9.80665 m/s², 1 mil = 25.4e-6 m)
    pub si_factor: f64,
}

/// Known unit symbols: (symbols, kind, SI factor). The first symbol is the canonical one.
const UNITS: &[(&[&str], Kind, f64)] = &[
    (&["g", "G"], Kind::Acceleration, STANDARD_GRAVITY),
    (&["m/s^2", "m/s2", "m/s²"], Kind::Acceleration, 1.0),
    (&["mm/s^2", "mm/s2", "mm/s²"], Kind::Acceleration, 1e-3),
    (&["in/s^2", "in/s2", "in/s²"], Kind::Acceleration, 0.0254),
    (&["ft/s^2", "ft/s2", "ft/s²"], Kind::Acceleration, 0.3048),
    (&["m/s"], Kind::Velocity, 1.0),
    (&["mm/s"], Kind::Velocity, 1e-3),
    (&["um/s", "µm/s"], Kind::Velocity, 1e-6),
    (&["in/s", "ips"], Kind::Velocity, 0.0254),
    (&["m"], Kind::Displacement, 1.0),
    (&["mm"], Kind::Displacement, 1e-3),
    (&["um", "µm", "μm", "micron"], Kind::Displacement, 1e-6),
    (&["mil", "mils", "thou"], Kind::Displacement, 25.4e-6),
    (&["in", "inch"], Kind::Displacement, 0.0254),
    (&["V", "volt"], Kind::Voltage, 1.0),
    (&["mV"], Kind::Voltage, 1e-3),
];

/// The canonical symbols of the known units.
pub fn known_symbols() -> Vec<&'static str> {
    UNITS.iter().map(|u| u.0[0]).collect()
}

impl EngUnit {
    /// Look up a unit symbol (`"g"`, `"m/s^2"`, `"mm/s"`, `"in/s"`, `"um"`, `"mil"`, `"V"`, `"mV"` …).
    /// An unknown symbol is an error listing the accepted ones.
    pub fn parse(text: &str) -> Result<EngUnit> {
        let t = text.trim();
        let t = t
            .strip_prefix('(')
            .and_then(|s| s.strip_suffix(')'))
            .unwrap_or(t);
        for (syms, kind, f) in UNITS {
            if syms.contains(&t) {
                return Ok(EngUnit {
                    symbol: syms[0].to_string(),
                    kind: *kind,
                    si_factor: *f,
                });
            }
        }
        Err(SignalError::invalid(
            "unit",
            format!(
                "unknown engineering unit '{text}'; use one of: {}",
                known_symbols().join(", ")
            ),
        ))
    }

    /// A unit of kind [`Kind::Other`] with SI factor 1 (e.g. `"FS"` for WAV full scale).
    pub fn other(symbol: &str) -> EngUnit {
        EngUnit {
            symbol: symbol.to_string(),
            kind: Kind::Other,
            si_factor: 1.0,
        }
    }

    /// Parse a known symbol, or keep an unknown label as [`Kind::Other`].
    pub fn parse_or_other(text: &str) -> EngUnit {
        EngUnit::parse(text).unwrap_or_else(|_| EngUnit::other(text.trim()))
    }

    /// The SI unit of this unit's kind.
    pub fn si(&self) -> EngUnit {
        match self.kind {
            Kind::Other => self.clone(),
            k => EngUnit::parse(k.si_symbol()).expect("SI symbols are known"),
        }
    }

    /// Whether the unit is imperial (in, mil, in/s, in/s², ft/s²).
    pub fn is_imperial(&self) -> bool {
        self.symbol.contains("in") || self.symbol.contains("mil") || self.symbol.contains("ft")
    }

    /// The unit of the same system one integration further (acceleration → velocity →
    /// displacement): metric g or m/s² → mm/s → µm, imperial in/s² → in/s → mil.
    pub fn integrated(&self) -> Option<EngUnit> {
        let s = match (self.kind, self.is_imperial()) {
            (Kind::Acceleration, false) => "mm/s",
            (Kind::Acceleration, true) => "in/s",
            (Kind::Velocity, false) => "um",
            (Kind::Velocity, true) => "mil",
            _ => return None,
        };
        EngUnit::parse(s).ok()
    }

    /// The symbol of the unit squared, as a PSD or a squared envelope is written: `g^2`, but
    /// `(mm/s)^2` and `(m/s^2)^2` for compound symbols (`mm/s^2` would read as mm/s²).
    pub fn squared_symbol(&self) -> String {
        squared(&self.symbol)
    }

    /// Factor from this unit to `to` (same kind); an error for different kinds.
    pub fn factor_to(&self, to: &EngUnit) -> Result<f64> {
        if self.kind != to.kind || (self.kind == Kind::Other && self.symbol != to.symbol) {
            return Err(SignalError::invalid(
                "unit",
                format!(
                    "cannot convert {} ({:?}) to {} ({:?}) by scaling",
                    self.symbol, self.kind, to.symbol, to.kind
                ),
            ));
        }
        Ok(self.si_factor / to.si_factor)
    }
}

/// `s^2`, with parentheses around a compound symbol (one holding `/`, `*`, `^`, a space or
/// a parenthesis): `g^2`, `V^2`, `(mm/s)^2`, `(m/s^2)^2`. An empty symbol stays empty.
pub fn squared(s: &str) -> String {
    let s = s.trim();
    if s.is_empty() {
        return String::new();
    }
    if s.chars().any(|c| "/*^() ·²".contains(c)) {
        format!("({s})^2")
    } else {
        format!("{s}^2")
    }
}

/// A transducer sensitivity: volts per engineering unit, e.g. 100 mV/g, 4 mV/(mm/s),
/// 200 mV/mil (API 670 proximity probe) or 7.87 V/mm.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Sensitivity {
    /// volts per one engineering unit
    pub volts_per_unit: f64,
    /// the engineering unit the transducer measures
    pub unit: EngUnit,
}

impl Sensitivity {
    /// Parse `"100 mV/g"`, `"100mV/g"`, `"4 mV/(mm/s)"`, `"200 mV/mil"`, `"7.87 V/mm"`,
    /// `"10.2 mV/(m/s^2)"`.
    pub fn parse(text: &str) -> Result<Sensitivity> {
        let bad = |why: &str| {
            SignalError::invalid(
                "sensitivity",
                format!(
                    "'{text}' {why}; expected a number with mV/<unit> or V/<unit>, e.g. \"100 mV/g\", \"4 mV/(mm/s)\", \"200 mV/mil\""
                ),
            )
        };
        let t = text.trim();
        let split = t
            .find(|c: char| !(c.is_ascii_digit() || matches!(c, '.' | 'e' | 'E' | '+' | '-')))
            .ok_or_else(|| bad("has no unit"))?;
        let (num, rest) = t.split_at(split);
        let v: f64 = num
            .trim()
            .parse()
            .map_err(|_| bad("does not start with a number"))?;
        if !(v.is_finite() && v > 0.0) {
            return Err(bad("is not a positive finite number"));
        }
        let rest = rest.trim();
        let (scale, after) = if let Some(r) = rest.strip_prefix("mV/") {
            (1e-3, r)
        } else if let Some(r) = rest.strip_prefix("V/") {
            (1.0, r)
        } else {
            return Err(bad("is not in mV/… or V/…"));
        };
        let unit = EngUnit::parse(after).map_err(|_| bad("has an unknown measured unit"))?;
        if !matches!(
            unit.kind,
            Kind::Acceleration | Kind::Velocity | Kind::Displacement
        ) {
            return Err(bad("does not measure a motion"));
        }
        Ok(Sensitivity {
            volts_per_unit: v * scale,
            unit,
        })
    }
}

/// How an amplitude is stated. Spectral lines and overall levels are always labelled with one.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Default)]
pub enum Amplitude {
    /// zero-to-peak (the |X| of x = Re(X e^{iωt}))
    #[serde(rename = "0-pk")]
    #[default]
    ZeroPeak,
    /// peak-to-peak, 2 × 0-pk for a sinusoid
    #[serde(rename = "pk-pk")]
    PeakPeak,
    /// root mean square, 0-pk/√2 for a sinusoid
    #[serde(rename = "RMS")]
    Rms,
}

impl Amplitude {
    /// The label used in tables and JSON: `0-pk`, `pk-pk` or `RMS`.
    pub fn label(self) -> &'static str {
        match self {
            Amplitude::ZeroPeak => "0-pk",
            Amplitude::PeakPeak => "pk-pk",
            Amplitude::Rms => "RMS",
        }
    }

    /// Factor from a sinusoid's 0-pk amplitude to this convention (1, 2, 1/√2).
    pub fn from_zero_peak(self) -> f64 {
        match self {
            Amplitude::ZeroPeak => 1.0,
            Amplitude::PeakPeak => 2.0,
            Amplitude::Rms => std::f64::consts::FRAC_1_SQRT_2,
        }
    }

    /// Convert a sinusoid's amplitude from `self` to `to`.
    pub fn convert(self, value: f64, to: Amplitude) -> f64 {
        value / self.from_zero_peak() * to.from_zero_peak()
    }

    /// Parse `0-pk` (`pk`, `peak`, `0-p`), `pk-pk` (`p-p`, `pp`) or `rms`.
    pub fn parse(text: &str) -> Result<Amplitude> {
        match text.trim().to_ascii_lowercase().as_str() {
            "0-pk" | "0-p" | "pk" | "peak" | "0pk" => Ok(Amplitude::ZeroPeak),
            "pk-pk" | "p-p" | "pp" | "pkpk" => Ok(Amplitude::PeakPeak),
            "rms" => Ok(Amplitude::Rms),
            _ => Err(SignalError::invalid(
                "amplitude",
                format!("'{text}' is not an amplitude convention; use 0-pk, pk-pk or rms"),
            )),
        }
    }
}

/// Overall levels of a record in the time domain: RMS, the true 0-pk (largest |x − mean|) and
/// the true pk-pk (max − min). For a pure sinusoid 0-pk = √2 RMS, pk-pk = 2√2 RMS.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Overall {
    /// RMS about the mean
    pub rms: f64,
    /// largest deviation from the mean
    pub zero_peak: f64,
    /// max − min
    pub peak_peak: f64,
    /// the mean (DC)
    pub mean: f64,
}

/// Time-domain overall levels of `x` (see [`Overall`]). Empty input gives zeros.
pub fn overall(x: &[f64]) -> Overall {
    if x.is_empty() {
        return Overall {
            rms: 0.0,
            zero_peak: 0.0,
            peak_peak: 0.0,
            mean: 0.0,
        };
    }
    let n = x.len() as f64;
    let mean = x.iter().sum::<f64>() / n;
    let ms = x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n;
    let (lo, hi) = x
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    Overall {
        rms: ms.sqrt(),
        zero_peak: (hi - mean).max(mean - lo),
        peak_peak: hi - lo,
        mean,
    }
}

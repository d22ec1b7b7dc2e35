//! Physical quantities with unit suffixes, parsed to SI.
//!
//! Every value entered by a user (model files, command-line flags) goes through this module:
//! `"3600 rpm"`, `"50 mm"`, `"1e6 N/m"`, `"2 lbf*s/in"`, `"0.1 Pa*s"`, `"45 deg"` are turned into
//! SI numbers (m, kg, s, N, rad, rad/s, Pa, K, A).
//!
//! # Unit expressions
//! A unit expression is a product of unit symbols, each optionally raised to an integer power
//! with `^` (or `²`, `³`), joined by `*`, `·` or `-` (multiplication) and `/` (division of the
//! next factor only, so `N*s/m` is N·s/m and `W/m/K` is W/(m·K)). Parentheses are not accepted.
//!
//! # Angular speeds and frequencies
//! Rotor speeds and vibration frequencies are both stored as **angular rates in rad/s**.
//! `rpm` (rev/min), `Hz` and `cpm` (cycles/min) carry a factor 2π. A bare `1/s` is rejected for
//! these quantities because it does not say whether cycles or radians are meant.
//!
//! # Bare numbers
//! A number without a unit is taken as SI for quantities whose SI unit is unambiguous (lengths in
//! m, masses in kg, stiffness in N/m …). It is an error for angular speeds, frequencies, angles and
//! temperatures, where rpm/rad/s/Hz, degrees/radians and °C/K are all in common use.

use std::f64::consts::PI;
use std::fmt;

/// Base-dimension exponents: mass, length, time, temperature, plane angle, electric current.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Dim {
    m: i8,
    l: i8,
    t: i8,
    th: i8,
    a: i8,
    i: i8,
}

impl Dim {
    /// A dimension without electric current.
    const fn new(m: i8, l: i8, t: i8, th: i8, a: i8) -> Self {
        Dim {
            m,
            l,
            t,
            th,
            a,
            i: 0,
        }
    }
    fn mul(self, o: Dim, p: i8) -> Dim {
        Dim {
            m: self.m + o.m * p,
            l: self.l + o.l * p,
            t: self.t + o.t * p,
            th: self.th + o.th * p,
            a: self.a + o.a * p,
            i: self.i + o.i * p,
        }
    }
}

const NONE: Dim = Dim::new(0, 0, 0, 0, 0);
const MASS: Dim = Dim::new(1, 0, 0, 0, 0);
const LEN: Dim = Dim::new(0, 1, 0, 0, 0);
const TIME: Dim = Dim::new(0, 0, 1, 0, 0);
const FORCE: Dim = Dim::new(1, 1, -2, 0, 0);
const PRESS: Dim = Dim::new(1, -1, -2, 0, 0);
const ENERGY: Dim = Dim::new(1, 2, -2, 0, 0);
const POWER: Dim = Dim::new(1, 2, -3, 0, 0);
const ANGLE: Dim = Dim::new(0, 0, 0, 0, 1);
const RATE: Dim = Dim::new(0, 0, -1, 0, 1);
const TEMP: Dim = Dim::new(0, 0, 0, 1, 0);
const VISC: Dim = Dim::new(1, -1, -1, 0, 0);
const CURRENT: Dim = Dim { i: 1, ..NONE };

/// The physical kind of a quantity. It fixes the SI unit a value is converted to and which
/// unit expressions are accepted.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Quantity {
    /// m
    Length,
    /// m²
    Area,
    /// kg
    Mass,
    /// s
    Time,
    /// N
    Force,
    /// N·m
    Moment,
    /// N/m
    Stiffness,
    /// N·s/m
    Damping,
    /// N·m/rad
    RotationalStiffness,
    /// N·m·s/rad
    RotationalDamping,
    /// kg·m² (mass moment of inertia)
    Inertia,
    /// kg/m³
    Density,
    /// Pa (elastic moduli and pressures)
    Pressure,
    /// rad/s (rotor speeds)
    AngularSpeed,
    /// rad/s (vibration frequencies; same SI unit as speeds)
    Frequency,
    /// rad
    Angle,
    /// kg·m (unbalance m·e)
    Unbalance,
    /// Pa·s (dynamic viscosity)
    Viscosity,
    /// m²/s (kinematic viscosity)
    KinematicViscosity,
    /// K (absolute temperature)
    Temperature,
    /// W
    Power,
    /// m/s² (gravity)
    Acceleration,
    /// m/s (vibration velocity)
    Velocity,
    /// A (electric current, e.g. a magnetic bearing's bias current)
    Current,
    /// dimensionless
    Dimensionless,
}

impl Quantity {
    fn dim(self) -> Dim {
        match self {
            Quantity::Length => LEN,
            Quantity::Area => Dim::new(0, 2, 0, 0, 0),
            Quantity::Mass => MASS,
            Quantity::Time => TIME,
            Quantity::Force => FORCE,
            Quantity::Moment => ENERGY,
            Quantity::Stiffness => Dim::new(1, 0, -2, 0, 0),
            Quantity::Damping => Dim::new(1, 0, -1, 0, 0),
            Quantity::RotationalStiffness => Dim::new(1, 2, -2, 0, -1),
            Quantity::RotationalDamping => Dim::new(1, 2, -1, 0, -1),
            Quantity::Inertia => Dim::new(1, 2, 0, 0, 0),
            Quantity::Density => Dim::new(1, -3, 0, 0, 0),
            Quantity::Pressure => PRESS,
            Quantity::AngularSpeed | Quantity::Frequency => RATE,
            Quantity::Angle => ANGLE,
            Quantity::Unbalance => Dim::new(1, 1, 0, 0, 0),
            Quantity::Viscosity => VISC,
            Quantity::KinematicViscosity => Dim::new(0, 2, -1, 0, 0),
            Quantity::Temperature => TEMP,
            Quantity::Power => POWER,
            Quantity::Acceleration => Dim::new(0, 1, -2, 0, 0),
            Quantity::Velocity => Dim::new(0, 1, -1, 0, 0),
            Quantity::Current => CURRENT,
            Quantity::Dimensionless => NONE,
        }
    }

    /// Whether a bare number (no unit) is refused for this quantity because several units are in
    /// common use (rpm / rad/s / Hz, deg / rad, °C / K).
    pub fn needs_unit(self) -> bool {
        matches!(
            self,
            Quantity::AngularSpeed | Quantity::Frequency | Quantity::Angle | Quantity::Temperature
        )
    }

    /// Human name used in error messages.
    pub fn name(self) -> &'static str {
        match self {
            Quantity::Length => "length",
            Quantity::Area => "area",
            Quantity::Mass => "mass",
            Quantity::Time => "time",
            Quantity::Force => "force",
            Quantity::Moment => "moment",
            Quantity::Stiffness => "stiffness",
            Quantity::Damping => "damping coefficient",
            Quantity::RotationalStiffness => "rotational stiffness",
            Quantity::RotationalDamping => "rotational damping coefficient",
            Quantity::Inertia => "mass moment of inertia",
            Quantity::Density => "density",
            Quantity::Pressure => "pressure or modulus",
            Quantity::AngularSpeed => "rotational speed",
            Quantity::Frequency => "frequency",
            Quantity::Angle => "angle",
            Quantity::Unbalance => "unbalance (mass times radius)",
            Quantity::Viscosity => "dynamic viscosity",
            Quantity::KinematicViscosity => "kinematic viscosity",
            Quantity::Temperature => "temperature",
            Quantity::Power => "power",
            Quantity::Acceleration => "acceleration",
            Quantity::Velocity => "velocity",
            Quantity::Current => "electric current",
            Quantity::Dimensionless => "dimensionless number",
        }
    }

    /// The SI unit values are converted to.
    pub fn si_unit(self) -> &'static str {
        match self {
            Quantity::Length => "m",
            Quantity::Area => "m^2",
            Quantity::Mass => "kg",
            Quantity::Time => "s",
            Quantity::Force => "N",
            Quantity::Moment => "N*m",
            Quantity::Stiffness => "N/m",
            Quantity::Damping => "N*s/m",
            Quantity::RotationalStiffness => "N*m/rad",
            Quantity::RotationalDamping => "N*m*s/rad",
            Quantity::Inertia => "kg*m^2",
            Quantity::Density => "kg/m^3",
            Quantity::Pressure => "Pa",
            Quantity::AngularSpeed | Quantity::Frequency => "rad/s",
            Quantity::Angle => "rad",
            Quantity::Unbalance => "kg*m",
            Quantity::Viscosity => "Pa*s",
            Quantity::KinematicViscosity => "m^2/s",
            Quantity::Temperature => "K",
            Quantity::Power => "W",
            Quantity::Acceleration => "m/s^2",
            Quantity::Velocity => "m/s",
            Quantity::Current => "A",
            Quantity::Dimensionless => "",
        }
    }

    /// Examples of accepted units, for error messages.
    pub fn examples(self) -> &'static str {
        match self {
            Quantity::Length => "m, mm, um, in, mil",
            Quantity::Area => "m^2, mm^2, in^2",
            Quantity::Mass => "kg, g, lb",
            Quantity::Time => "s, ms, us, ns",
            Quantity::Force => "N, kN, lbf",
            Quantity::Moment => "N*m, lbf*in",
            Quantity::Stiffness => "N/m, MN/m, lbf/in",
            Quantity::Damping => "N*s/m, lbf*s/in",
            Quantity::RotationalStiffness => "N*m/rad, lbf*in/rad",
            Quantity::RotationalDamping => "N*m*s/rad",
            Quantity::Inertia => "kg*m^2, lb*in^2",
            Quantity::Density => "kg/m^3, lb/in^3",
            Quantity::Pressure => "Pa, MPa, GPa, psi, bar",
            Quantity::AngularSpeed => "rpm, rad/s, Hz",
            Quantity::Frequency => "Hz, rad/s, rpm, cpm",
            Quantity::Angle => "deg, rad",
            Quantity::Unbalance => "kg*m, g*mm, oz*in",
            Quantity::Viscosity => "Pa*s, cP, reyn",
            Quantity::KinematicViscosity => "cSt, mm^2/s, m^2/s",
            Quantity::Temperature => "degC, K, degF",
            Quantity::Power => "W, kW, MW, hp",
            Quantity::Acceleration => "m/s^2, ft/s^2",
            Quantity::Velocity => "mm/s, m/s, in/s",
            Quantity::Current => "A, mA",
            Quantity::Dimensionless => "no unit",
        }
    }
}

impl Quantity {
    /// The name with its indefinite article: "an angle", "a stiffness".
    pub fn with_article(self) -> String {
        let n = self.name();
        let an = n.starts_with(['a', 'e', 'i', 'o', 'u']);
        format!("{} {n}", if an { "an" } else { "a" })
    }
}

impl fmt::Display for Quantity {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Why a quantity could not be read.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum UnitError {
    /// The text does not start with a number.
    #[error("'{input}' is not a number with a unit (expected {}, e.g. \"{example}\")", .quantity.with_article())]
    NotANumber {
        /// the text given
        input: String,
        /// what was expected
        quantity: Quantity,
        /// an example of valid input
        example: String,
    },
    /// A number is NaN or infinite.
    #[error("'{input}' is not a finite number")]
    NotFinite {
        /// the text given
        input: String,
    },
    /// A unit symbol is not known.
    #[error("unknown unit '{unit}' in '{input}' ({} takes units such as {examples})", .quantity.with_article())]
    UnknownUnit {
        /// the text given
        input: String,
        /// the unknown symbol
        unit: String,
        /// what was expected
        quantity: Quantity,
        /// accepted units
        examples: &'static str,
    },
    /// The unit is valid but has the wrong dimension.
    #[error("'{input}' is not {} (use units such as {examples})", .quantity.with_article())]
    WrongDimension {
        /// the text given
        input: String,
        /// what was expected
        quantity: Quantity,
        /// accepted units
        examples: &'static str,
    },
    /// No unit was given where one is required.
    #[error("'{input}' has no unit; {} needs one of: {examples}", .quantity.with_article())]
    MissingUnit {
        /// the text given
        input: String,
        /// what was expected
        quantity: Quantity,
        /// accepted units
        examples: &'static str,
    },
    /// `1/s` or `s^-1` for a speed or frequency.
    #[error(
        "'{input}' is ambiguous: 1/s could mean cycles or radians per second; write Hz or rad/s"
    )]
    AmbiguousRate {
        /// the text given
        input: String,
    },
    /// Malformed unit expression.
    #[error("cannot read the unit expression in '{input}': {reason}")]
    Syntax {
        /// the text given
        input: String,
        /// what is wrong
        reason: String,
    },
}

/// One unit symbol: factor to SI and dimension.
struct UnitDef {
    sym: &'static str,
    factor: f64,
    dim: Dim,
}

const LBF: f64 = 4.448_221_615_260_5;
const LB: f64 = 0.453_592_37;
const INCH: f64 = 0.0254;
const OZ: f64 = 0.028_349_523_125;

macro_rules! u {
    ($s:expr, $f:expr, $d:expr) => {
        UnitDef {
            sym: $s,
            factor: $f,
            dim: $d,
        }
    };
}

/// Unit table. Symbols are case-sensitive (`mm` vs `Mm` is never meant, but `MN` vs `mN` is).
const UNITS: &[UnitDef] = &[
    // length
    u!("m", 1.0, LEN),
    u!("km", 1e3, LEN),
    u!("cm", 1e-2, LEN),
    u!("mm", 1e-3, LEN),
    u!("um", 1e-6, LEN),
    u!("µm", 1e-6, LEN),
    u!("μm", 1e-6, LEN),
    u!("micron", 1e-6, LEN),
    u!("nm", 1e-9, LEN),
    u!("in", INCH, LEN),
    u!("inch", INCH, LEN),
    u!("ft", 0.3048, LEN),
    u!("mil", 1e-3 * INCH, LEN),
    u!("thou", 1e-3 * INCH, LEN),
    // mass
    u!("kg", 1.0, MASS),
    u!("g", 1e-3, MASS),
    u!("mg", 1e-6, MASS),
    u!("t", 1e3, MASS),
    u!("lb", LB, MASS),
    u!("lbm", LB, MASS),
    u!("oz", OZ, MASS),
    u!("slug", LBF / 0.3048, MASS),
    // time
    u!("s", 1.0, TIME),
    u!("sec", 1.0, TIME),
    u!("ms", 1e-3, TIME),
    u!("us", 1e-6, TIME),
    u!("µs", 1e-6, TIME),
    u!("μs", 1e-6, TIME),
    u!("ns", 1e-9, TIME),
    u!("min", 60.0, TIME),
    u!("h", 3600.0, TIME),
    // force
    u!("N", 1.0, FORCE),
    u!("mN", 1e-3, FORCE),
    u!("kN", 1e3, FORCE),
    u!("MN", 1e6, FORCE),
    u!("GN", 1e9, FORCE),
    u!("lbf", LBF, FORCE),
    u!("kip", 1e3 * LBF, FORCE),
    u!("kgf", 9.806_65, FORCE),
    // pressure
    u!("Pa", 1.0, PRESS),
    u!("kPa", 1e3, PRESS),
    u!("MPa", 1e6, PRESS),
    u!("GPa", 1e9, PRESS),
    u!("bar", 1e5, PRESS),
    u!("mbar", 1e2, PRESS),
    u!("psi", LBF / (INCH * INCH), PRESS),
    u!("ksi", 1e3 * LBF / (INCH * INCH), PRESS),
    u!("Msi", 1e6 * LBF / (INCH * INCH), PRESS),
    // energy, power
    u!("J", 1.0, ENERGY),
    u!("W", 1.0, POWER),
    u!("kW", 1e3, POWER),
    u!("MW", 1e6, POWER),
    u!("hp", 745.699_871_582_270_2, POWER),
    // viscosity
    u!("P", 0.1, VISC),
    u!("cP", 1e-3, VISC),
    u!("reyn", LBF / (INCH * INCH), VISC),
    u!("cSt", 1e-6, Dim::new(0, 2, -1, 0, 0)),
    u!("St", 1e-4, Dim::new(0, 2, -1, 0, 0)),
    // angles
    u!("rad", 1.0, ANGLE),
    u!("deg", PI / 180.0, ANGLE),
    u!("°", PI / 180.0, ANGLE),
    u!("rev", 2.0 * PI, ANGLE),
    u!("cycle", 2.0 * PI, ANGLE),
    // rates (angle per time)
    u!("rpm", 2.0 * PI / 60.0, RATE),
    u!("RPM", 2.0 * PI / 60.0, RATE),
    u!("cpm", 2.0 * PI / 60.0, RATE),
    u!("Hz", 2.0 * PI, RATE),
    u!("kHz", 2.0 * PI * 1e3, RATE),
    u!("rps", 2.0 * PI, RATE),
    // temperature (absolute kelvin only; degC/degF are handled before expressions)
    u!("K", 1.0, TEMP),
    // electric current
    u!("A", 1.0, CURRENT),
    u!("mA", 1e-3, CURRENT),
    u!("kA", 1e3, CURRENT),
];

fn lookup(sym: &str) -> Option<&'static UnitDef> {
    UNITS.iter().find(|u| u.sym == sym)
}

/// Split `"3600 rpm"` into the number and the unit text.
fn split_number(input: &str) -> Option<(f64, &str)> {
    let s = input.trim();
    let bytes = s.as_bytes();
    let mut end = 0;
    let mut seen_digit = false;
    let mut seen_e = false;
    let mut i = 0;
    while i < bytes.len() {
        let c = bytes[i] as char;
        let ok = match c {
            '0'..='9' => {
                seen_digit = true;
                true
            }
            '+' | '-' => i == 0 || matches!(bytes[i - 1] as char, 'e' | 'E'),
            '.' => !seen_e,
            // an exponent only if followed by a digit or a sign and a digit
            'e' | 'E' if seen_digit && !seen_e => {
                let next = bytes.get(i + 1).map(|b| *b as char);
                let next2 = bytes.get(i + 2).map(|b| *b as char);
                match next {
                    Some('0'..='9') => true,
                    Some('+') | Some('-') => matches!(next2, Some('0'..='9')),
                    _ => false,
                }
            }
            _ => false,
        };
        if !ok {
            break;
        }
        if c == 'e' || c == 'E' {
            seen_e = true;
        }
        i += 1;
        end = i;
    }
    if !seen_digit {
        // allow "nan"/"inf" to be detected by the caller
        return None;
    }
    let v: f64 = s[..end].parse().ok()?;
    Some((v, s[end..].trim()))
}

/// Parse a unit expression into (factor to SI, dimension).
fn parse_unit_expr(expr: &str, input: &str) -> Result<(f64, Dim), UnitError> {
    let mut factor = 1.0;
    let mut dim = NONE;
    let mut sign: i8 = 1;
    let mut token = String::new();
    let syntax = |reason: &str| UnitError::Syntax {
        input: input.to_string(),
        reason: reason.to_string(),
    };
    // tokenise on operators; '-' is multiplication only between letters (oz-in), never an
    // exponent sign (those follow '^').
    let chars: Vec<char> = expr.chars().collect();
    let mut i = 0;
    let mut pending: Vec<(String, i8, i8)> = Vec::new(); // (symbol, sign, power)
    let flush = |token: &mut String, sign: i8, power: i8, pending: &mut Vec<(String, i8, i8)>| {
        if !token.is_empty() {
            pending.push((std::mem::take(token), sign, power));
        }
    };
    while i < chars.len() {
        let c = chars[i];
        match c {
            '*' | '·' | '-' | ' ' => {
                if c == '-' && token.is_empty() {
                    return Err(syntax("unexpected '-'"));
                }
                flush(&mut token, sign, 1, &mut pending);
                sign = 1;
                i += 1;
            }
            '/' => {
                flush(&mut token, sign, 1, &mut pending);
                sign = -1;
                i += 1;
            }
            '^' => {
                if token.is_empty() {
                    return Err(syntax("'^' must follow a unit symbol"));
                }
                i += 1;
                let start = i;
                if i < chars.len() && (chars[i] == '-' || chars[i] == '+') {
                    i += 1;
                }
                while i < chars.len() && chars[i].is_ascii_digit() {
                    i += 1;
                }
                let p: String = chars[start..i].iter().collect();
                let p: i8 = p.parse().map_err(|_| syntax("bad exponent after '^'"))?;
                flush(&mut token, sign, p, &mut pending);
                sign = 1;
            }
            '²' | '³' => {
                if token.is_empty() {
                    return Err(syntax("a power must follow a unit symbol"));
                }
                let p = if c == '²' { 2 } else { 3 };
                flush(&mut token, sign, p, &mut pending);
                sign = 1;
                i += 1;
            }
            '(' | ')' => return Err(syntax("parentheses are not supported")),
            _ => {
                token.push(c);
                i += 1;
            }
        }
    }
    flush(&mut token, sign, 1, &mut pending);
    if pending.is_empty() {
        return Err(syntax("empty unit"));
    }
    for (sym, sgn, p) in pending {
        // "r/min" is a single symbol but was split; handle "1/s" style numerals
        let def = match lookup(&sym) {
            Some(d) => d,
            None => {
                if sym == "1" {
                    continue;
                }
                return Err(UnitError::UnknownUnit {
                    input: input.to_string(),
                    unit: sym,
                    quantity: Quantity::Dimensionless,
                    examples: "",
                });
            }
        };
        let pw = sgn * p;
        factor *= def.factor.powi(pw as i32);
        dim = dim.mul(def.dim, pw);
    }
    Ok((factor, dim))
}

/// Parse a quantity such as `"3600 rpm"` or `"50 mm"` to its SI value.
///
/// `q` is the expected kind of quantity; a value with the wrong dimension is an error that
/// names the accepted units. See the module docs for the rules on bare numbers.
pub fn parse(input: &str, q: Quantity) -> Result<f64, UnitError> {
    let s = input.trim();
    let lower = s.to_ascii_lowercase();
    if lower.starts_with("nan") || lower.starts_with("inf") || lower.starts_with("-inf") {
        return Err(UnitError::NotFinite {
            input: input.to_string(),
        });
    }
    let Some((value, unit)) = split_number(s) else {
        return Err(UnitError::NotANumber {
            input: input.to_string(),
            quantity: q,
            example: format!("1 {}", q.examples().split(',').next().unwrap_or("")),
        });
    };
    if !value.is_finite() {
        return Err(UnitError::NotFinite {
            input: input.to_string(),
        });
    }
    if unit.is_empty() {
        if q.needs_unit() {
            return Err(UnitError::MissingUnit {
                input: input.to_string(),
                quantity: q,
                examples: q.examples(),
            });
        }
        return Ok(value);
    }
    if q == Quantity::Temperature {
        return match unit {
            "degC" | "°C" | "C" | "celsius" => Ok(value + 273.15),
            "degF" | "°F" | "F" => Ok((value - 32.0) * 5.0 / 9.0 + 273.15),
            "K" | "kelvin" => Ok(value),
            _ => Err(UnitError::UnknownUnit {
                input: input.to_string(),
                unit: unit.to_string(),
                quantity: q,
                examples: q.examples(),
            }),
        };
    }
    let (factor, dim) = match parse_unit_expr(unit, input) {
        Ok(v) => v,
        Err(UnitError::UnknownUnit { input, unit, .. }) => {
            return Err(UnitError::UnknownUnit {
                input,
                unit,
                quantity: q,
                examples: q.examples(),
            });
        }
        Err(e) => return Err(e),
    };
    let want = q.dim();
    if dim == want {
        return Ok(value * factor);
    }
    // rates: "1/s" lacks the angle
    if want == RATE && dim == Dim::new(0, 0, -1, 0, 0) {
        return Err(UnitError::AmbiguousRate {
            input: input.to_string(),
        });
    }
    // Rotational stiffness/damping written without "/rad" (N*m) is accepted: the radian is
    // dimensionless and "N*m" per unit rotation is what every reader means.
    if matches!(
        q,
        Quantity::RotationalStiffness | Quantity::RotationalDamping
    ) && dim.mul(ANGLE, -1) == want
    {
        return Ok(value * factor);
    }
    Err(UnitError::WrongDimension {
        input: input.to_string(),
        quantity: q,
        examples: q.examples(),
    })
}

/// A value that is either a bare number or a string with a unit.
#[derive(Debug, Clone, PartialEq, serde::Deserialize, serde::Serialize)]
#[serde(untagged)]
pub enum Value {
    /// bare number (SI where unambiguous)
    Number(f64),
    /// number with unit, e.g. "50 mm"
    Text(String),
}

impl Value {
    /// Convert to SI, naming `field` in errors.
    pub fn si(&self, q: Quantity, field: &str) -> crate::Result<f64> {
        match self {
            Value::Number(v) => {
                if !v.is_finite() {
                    return Err(crate::CoreError::invalid(
                        field,
                        format!("{v} is not a finite number"),
                    ));
                }
                if q.needs_unit() {
                    return Err(crate::CoreError::invalid(
                        field,
                        format!(
                            "{v} has no unit; {} needs one of: {} (write e.g. \"{v} {}\")",
                            q.with_article(),
                            q.examples(),
                            q.examples().split(',').next().unwrap_or("").trim()
                        ),
                    ));
                }
                Ok(*v)
            }
            Value::Text(s) => {
                parse(s, q).map_err(|e| crate::CoreError::invalid(field, e.to_string()))
            }
        }
    }
}

impl std::fmt::Display for Value {
    /// As written: the number, or the text with its unit.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Value::Number(v) => write!(f, "{v}"),
            Value::Text(s) => f.write_str(s),
        }
    }
}

impl From<f64> for Value {
    fn from(v: f64) -> Self {
        Value::Number(v)
    }
}

impl From<&str> for Value {
    fn from(s: &str) -> Self {
        Value::Text(s.to_string())
    }
}

/// rad/s per rpm.
pub const RPM: f64 = 2.0 * PI / 60.0;

/// Convert an angular speed in rad/s to rpm.
pub fn rad_s_to_rpm(w: f64) -> f64 {
    w / RPM
}

/// Convert rpm to rad/s.
pub fn rpm_to_rad_s(n: f64) -> f64 {
    n * RPM
}

/// Convert an angular frequency in rad/s to Hz.
pub fn rad_s_to_hz(w: f64) -> f64 {
    w / (2.0 * PI)
}

/// Convert Hz to rad/s.
pub fn hz_to_rad_s(f: f64) -> f64 {
    f * 2.0 * PI
}

/// Why a speed or frequency list could not be read.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ListError {
    /// One value failed to parse.
    #[error("in '{input}': {source}")]
    Value {
        /// the whole list text
        input: String,
        /// the failing value
        #[source]
        source: UnitError,
    },
    /// A range with more points than [`MAX_LIST_POINTS`] (refused before anything is
    /// allocated).
    #[error(
        "'{input}' asks for {count} points; a list may have at most {max} (use fewer points, or split the sweep)"
    )]
    TooMany {
        /// the whole list text
        input: String,
        /// the COUNT asked for
        count: usize,
        /// the limit, [`MAX_LIST_POINTS`]
        max: usize,
    },
    /// A malformed range.
    #[error(
        "'{input}' is not a valid list: {reason} (use START..STOP:COUNT, e.g. 0rpm..10000rpm:51, or comma-separated values, e.g. 100rad/s,300rad/s,2000rpm)"
    )]
    Format {
        /// the whole list text
        input: String,
        /// what is wrong
        reason: String,
    },
}

/// The most points a `START..STOP:COUNT` list may have. Sweeps need tens to a few thousand
/// points; the limit stops a typo (an extra zero or two) from allocating gigabytes or running
/// for hours. Documented in docs/cli.md (speed lists).
pub const MAX_LIST_POINTS: usize = 1_000_000;

/// Parse a list of speeds or frequencies: either `START..STOP:COUNT` (inclusive, evenly spaced;
/// a unit on STOP alone applies to START too, e.g. `0..3000rpm:31`; COUNT at most
/// [`MAX_LIST_POINTS`]) or comma-separated values (`100rad/s,300rad/s,2000rpm`). Returns SI
/// values (rad/s for speeds and frequencies).
pub fn parse_list(input: &str, q: Quantity) -> Result<Vec<f64>, ListError> {
    let s = input.trim();
    let value_err = |source| ListError::Value {
        input: input.to_string(),
        source,
    };
    let fmt_err = |reason: &str| ListError::Format {
        input: input.to_string(),
        reason: reason.to_string(),
    };
    if let Some((a, rest)) = s.split_once("..") {
        let (b, count) = rest
            .rsplit_once(':')
            .ok_or_else(|| fmt_err("a range needs ':COUNT' at the end"))?;
        let count: usize = count
            .trim()
            .parse()
            .map_err(|_| fmt_err("COUNT must be a whole number"))?;
        if count == 0 {
            return Err(fmt_err("COUNT must be at least 1"));
        }
        if count > MAX_LIST_POINTS {
            return Err(ListError::TooMany {
                input: input.to_string(),
                count,
                max: MAX_LIST_POINTS,
            });
        }
        let stop = parse(b, q).map_err(value_err)?;
        // START may omit the unit if STOP has one
        let start = match parse(a, q) {
            Ok(v) => v,
            Err(UnitError::MissingUnit { .. }) => {
                let (_, unit) = split_number(b).ok_or_else(|| fmt_err("bad STOP"))?;
                parse(&format!("{} {}", a.trim(), unit), q).map_err(value_err)?
            }
            Err(e) => return Err(value_err(e)),
        };
        if count == 1 {
            if (start - stop).abs() > 0.0 {
                return Err(fmt_err("COUNT 1 needs START equal to STOP"));
            }
            return Ok(vec![start]);
        }
        if stop < start {
            return Err(fmt_err("STOP is below START"));
        }
        let n = count as f64 - 1.0;
        Ok((0..count)
            .map(|i| start + (stop - start) * (i as f64) / n)
            .collect())
    } else {
        let mut out = Vec::new();
        for part in s.split(',') {
            if part.trim().is_empty() {
                return Err(fmt_err("empty value between commas"));
            }
            out.push(parse(part, q).map_err(value_err)?);
        }
        if out.is_empty() {
            return Err(fmt_err("no values"));
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// "an angle", "an acceleration", "an unbalance", but "a stiffness" (QA: "is not a
    /// acceleration", "expected a angle").
    #[test]
    fn articles() {
        assert_eq!(Quantity::Angle.with_article(), "an angle");
        assert_eq!(Quantity::Acceleration.with_article(), "an acceleration");
        assert_eq!(
            Quantity::Unbalance.with_article(),
            "an unbalance (mass times radius)"
        );
        assert_eq!(Quantity::Stiffness.with_article(), "a stiffness");
        let e = parse("up", Quantity::Angle).unwrap_err().to_string();
        assert!(e.contains("expected an angle"), "{e}");
        let e = parse("9.81 rpm", Quantity::Acceleration)
            .unwrap_err()
            .to_string();
        assert!(e.contains("is not an acceleration"), "{e}");
    }
    use approx::assert_relative_eq;

    #[test]
    fn speeds() {
        assert_relative_eq!(
            parse("3600 rpm", Quantity::AngularSpeed).unwrap(),
            3600.0 * 2.0 * PI / 60.0
        );
        assert_relative_eq!(parse("60Hz", Quantity::Frequency).unwrap(), 120.0 * PI);
        assert_relative_eq!(parse("100 rad/s", Quantity::AngularSpeed).unwrap(), 100.0);
        assert!(matches!(
            parse("3600", Quantity::AngularSpeed),
            Err(UnitError::MissingUnit { .. })
        ));
        assert!(matches!(
            parse("10 1/s", Quantity::Frequency),
            Err(UnitError::AmbiguousRate { .. })
        ));
        assert!(matches!(
            parse("10 s^-1", Quantity::Frequency),
            Err(UnitError::AmbiguousRate { .. })
        ));
    }

    #[test]
    fn mechanical_units() {
        // 1 lbf/in = 175.126835 N/m (NIST SP 811 conversion factors)
        assert_relative_eq!(
            parse("1 lbf/in", Quantity::Stiffness).unwrap(),
            175.126_835_246_476,
            max_relative = 1e-12
        );
        assert_relative_eq!(
            parse("2 lbf*s/in", Quantity::Damping).unwrap(),
            2.0 * 175.126_835_246_476,
            max_relative = 1e-12
        );
        assert_relative_eq!(parse("50 mm", Quantity::Length).unwrap(), 0.05);
        assert_relative_eq!(parse("1 mil", Quantity::Length).unwrap(), 25.4e-6);
        assert_relative_eq!(parse("0.1 Pa*s", Quantity::Viscosity).unwrap(), 0.1);
        assert_relative_eq!(parse("30 cP", Quantity::Viscosity).unwrap(), 0.03);
        assert_relative_eq!(
            parse("32 cSt", Quantity::KinematicViscosity).unwrap(),
            32e-6
        );
        assert_relative_eq!(
            parse("32 mm^2/s", Quantity::KinematicViscosity).unwrap(),
            32e-6
        );
        assert_relative_eq!(parse("1e6 N/m", Quantity::Stiffness).unwrap(), 1e6);
        assert_relative_eq!(parse("2 MN/m", Quantity::Stiffness).unwrap(), 2e6);
        assert_relative_eq!(parse("211 GPa", Quantity::Pressure).unwrap(), 211e9);
        assert_relative_eq!(parse("7810 kg/m^3", Quantity::Density).unwrap(), 7810.0);
        assert_relative_eq!(parse("1 kg*m²", Quantity::Inertia).unwrap(), 1.0);
        assert_relative_eq!(parse("10 g*mm", Quantity::Unbalance).unwrap(), 1e-5);
        // 1 oz*in = 0.028349523125 kg * 0.0254 m = 7.200778 g*mm... (exact product)
        assert_relative_eq!(
            parse("1 oz*in", Quantity::Unbalance).unwrap(),
            0.028_349_523_125 * 0.0254
        );
        assert_relative_eq!(
            parse("1 oz-in", Quantity::Unbalance).unwrap(),
            0.028_349_523_125 * 0.0254
        );
        assert_relative_eq!(parse("25 degC", Quantity::Temperature).unwrap(), 298.15);
        assert_relative_eq!(parse("90 deg", Quantity::Angle).unwrap(), PI / 2.0);
        assert_relative_eq!(parse("0.25", Quantity::Length).unwrap(), 0.25);
        assert_relative_eq!(
            parse("1000 N*m/rad", Quantity::RotationalStiffness).unwrap(),
            1000.0
        );
        assert_relative_eq!(parse("-3.5e-2 m", Quantity::Length).unwrap(), -0.035);
    }

    #[test]
    fn currents() {
        assert_relative_eq!(parse("2.5 A", Quantity::Current).unwrap(), 2.5);
        assert_relative_eq!(parse("500 mA", Quantity::Current).unwrap(), 0.5);
        assert_relative_eq!(parse("0.002 kA", Quantity::Current).unwrap(), 2.0);
        // a bare number is amperes
        assert_relative_eq!(parse("3", Quantity::Current).unwrap(), 3.0);
        assert!(matches!(
            parse("2 N", Quantity::Current),
            Err(UnitError::WrongDimension { .. })
        ));
        assert!(matches!(
            parse("2 A", Quantity::Force),
            Err(UnitError::WrongDimension { .. })
        ));
        // current does not cancel into another dimension
        assert!(parse("2 A*s", Quantity::Time).is_err());
    }

    #[test]
    fn errors_name_the_problem() {
        let e = parse("50 rpm", Quantity::Length).unwrap_err();
        assert!(e.to_string().contains("not a length"), "{e}");
        let e = parse("50 furlong", Quantity::Length).unwrap_err();
        assert!(e.to_string().contains("furlong"), "{e}");
        assert!(matches!(
            parse("NaN mm", Quantity::Length),
            Err(UnitError::NotFinite { .. })
        ));
        assert!(matches!(
            parse("abc", Quantity::Length),
            Err(UnitError::NotANumber { .. })
        ));
        assert!(parse("5 (N/m)", Quantity::Stiffness).is_err());
    }

    #[test]
    fn lists() {
        let v = parse_list("0rpm..10000rpm:51", Quantity::AngularSpeed).unwrap();
        assert_eq!(v.len(), 51);
        assert_relative_eq!(v[50], 10000.0 * RPM);
        assert_relative_eq!(v[1], 200.0 * RPM, max_relative = 1e-12);
        let v = parse_list("0..3000rpm:4", Quantity::AngularSpeed).unwrap();
        assert_relative_eq!(v[1], 1000.0 * RPM, max_relative = 1e-12);
        let v = parse_list("100rad/s,300rad/s,2000rpm", Quantity::AngularSpeed).unwrap();
        assert_eq!(v.len(), 3);
        assert_relative_eq!(v[2], 2000.0 * RPM);
        assert!(parse_list("0..100:5", Quantity::AngularSpeed).is_err());
        assert!(parse_list("0rpm..100rpm", Quantity::AngularSpeed).is_err());
        assert!(parse_list("100rpm..0rpm:3", Quantity::AngularSpeed).is_err());
        assert!(parse_list("100rpm,,200rpm", Quantity::AngularSpeed).is_err());
    }

    /// QA: `1Hz..100Hz:100000000` allocated 0.8 GB here (and 12 GB in the torsion sweep) and
    /// ran for hours; the count is refused before anything is allocated. The limit itself is
    /// still accepted.
    #[test]
    fn list_count_is_capped() {
        let e = parse_list("1Hz..100Hz:100000000", Quantity::Frequency).unwrap_err();
        assert_eq!(
            e,
            ListError::TooMany {
                input: "1Hz..100Hz:100000000".into(),
                count: 100_000_000,
                max: MAX_LIST_POINTS
            }
        );
        let m = e.to_string();
        assert!(
            m.contains("100000000 points") && m.contains("1000000"),
            "{m}"
        );
        let v = parse_list(
            &format!("0rpm..1rpm:{MAX_LIST_POINTS}"),
            Quantity::AngularSpeed,
        );
        assert_eq!(v.unwrap().len(), MAX_LIST_POINTS);
    }

    /// QA: "1e-9 s" was accepted but "1 ns" refused as an unknown unit.
    #[test]
    fn small_time_units() {
        assert_relative_eq!(parse("3 ns", Quantity::Time).unwrap(), 3e-9);
        assert_relative_eq!(parse("3 us", Quantity::Time).unwrap(), 3e-6);
        assert_relative_eq!(parse("3 µs", Quantity::Time).unwrap(), 3e-6);
        assert_relative_eq!(parse("3 μs", Quantity::Time).unwrap(), 3e-6);
        // a damping coefficient with ns would be N*s/m; "ns" is not N*s
        assert!(parse("1 ns/m", Quantity::Damping).is_err());
    }
}

/// `x` rounded to `digits` significant digits, through its decimal representation (so 1000
/// rpm held in rad/s prints 1000, and a value at a zone boundary up to round-off meets it);
/// non-finite values and zero are returned unchanged.
pub fn round_significant(x: f64, digits: usize) -> f64 {
    if !x.is_finite() || x == 0.0 {
        return x;
    }
    format!("{:.*e}", digits.max(1) - 1, x).parse().unwrap_or(x)
}

#[cfg(test)]
mod round_tests {
    use super::round_significant;

    /// Decimal rounding: 999.9999999999999 → 1000 at 12 digits, 4.499999999999994 → 4.5 at 9,
    /// 10239.9999999744 → 10240 at 9; 1.23456789e-300 keeps its exponent; NaN and 0 pass.
    #[test]
    fn rounds_to_significant_digits() {
        assert_eq!(round_significant(999.9999999999999, 12), 1000.0);
        assert_eq!(round_significant(4.499999999999994, 9), 4.5);
        assert_eq!(round_significant(10239.9999999744, 9), 10240.0);
        assert_eq!(round_significant(1.23456789e-300, 3), 1.23e-300);
        assert_eq!(round_significant(-0.000123456, 2), -0.00012);
        assert!(round_significant(f64::NAN, 3).is_nan());
        assert_eq!(round_significant(0.0, 3), 0.0);
    }
}

//! Linearised dynamic coefficients of bearings, seals and supports.
//!
//! This is the contract between the coefficient producers (bearing and seal calculators, test
//! data, vendor tables) and the rotor models that consume them.
//!
//! Convention (docs/conventions.md): the force of the element on the shaft is
//! `F = -K q - C q' - M q''` with `q = [x, y]`; row = force direction, column = motion direction
//! (`k[0][1]` is kxy: force in x per unit displacement in y).

use crate::error::{CoreError, Result};
use crate::interp::{Extrapolation, Interpolant, Method};
use serde::{Deserialize, Serialize};

/// The 12 coefficients at one operating point (SI: N/m, N·s/m, kg).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Coefficients {
    /// stiffness [[kxx, kxy], [kyx, kyy]] in N/m
    pub k: [[f64; 2]; 2],
    /// damping [[cxx, cxy], [cyx, cyy]] in N·s/m
    pub c: [[f64; 2]; 2],
    /// added mass [[mxx, mxy], [myx, myy]] in kg
    pub m: [[f64; 2]; 2],
}

/// Names of the 12 coefficients in storage order.
pub const COEFF_NAMES: [&str; 12] = [
    "kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy", "mxx", "mxy", "myx", "myy",
];

impl Coefficients {
    /// Isotropic stiffness and damping, no cross-coupling.
    pub fn isotropic(k: f64, c: f64) -> Self {
        Coefficients {
            k: [[k, 0.0], [0.0, k]],
            c: [[c, 0.0], [0.0, c]],
            m: [[0.0; 2]; 2],
        }
    }

    /// The coefficients as a flat array in [`COEFF_NAMES`] order.
    pub fn to_array(&self) -> [f64; 12] {
        [
            self.k[0][0],
            self.k[0][1],
            self.k[1][0],
            self.k[1][1],
            self.c[0][0],
            self.c[0][1],
            self.c[1][0],
            self.c[1][1],
            self.m[0][0],
            self.m[0][1],
            self.m[1][0],
            self.m[1][1],
        ]
    }

    /// Build from a flat array in [`COEFF_NAMES`] order.
    pub fn from_array(a: [f64; 12]) -> Self {
        Coefficients {
            k: [[a[0], a[1]], [a[2], a[3]]],
            c: [[a[4], a[5]], [a[6], a[7]]],
            m: [[a[8], a[9]], [a[10], a[11]]],
        }
    }

    /// True when any added-mass term is non-zero.
    pub fn has_mass(&self) -> bool {
        self.m.iter().flatten().any(|v| *v != 0.0)
    }
}

/// Coefficients tabulated against rotor speed (rad/s) and, optionally, against the whirl
/// (vibration) frequency (rad/s).
///
/// - A **speed table** ([`CoefficientTable::new`]) holds one row of 12 coefficients per speed;
///   it is interpolated along speed.
/// - A **whirl table** ([`CoefficientTable::with_frequencies`]) holds the coefficients on a
///   speed × frequency grid, or on frequencies only (speed-independent, e.g. a magnetic
///   bearing). [`CoefficientTable::at_whirl`] interpolates first along frequency at every
///   tabulated speed, then along speed, with the table's one [`Method`] and [`Extrapolation`]
///   on both axes. Only |frequency| is used: the real 2×2 matrices of a linear element at
///   frequency −ω are those at ω (Z(−ω) = conj Z(ω)).
///
/// [`CoefficientTable::at`] is the synchronous evaluation (frequency = speed) in both cases.
#[derive(Debug, Clone, PartialEq)]
pub struct CoefficientTable {
    speeds: Vec<f64>,
    /// speed table: 12 interpolants over the speeds; whirl table: empty
    columns: Vec<Interpolant>,
    /// whirl table: the frequencies (rad/s)
    frequencies: Option<Vec<f64>>,
    /// whirl table: per tabulated speed, 12 interpolants over the frequencies
    grid: Vec<Vec<Interpolant>>,
    /// whirl table without a speed axis (coefficients independent of speed)
    speed_independent: bool,
    method: Method,
    extrapolation: Extrapolation,
}

impl CoefficientTable {
    /// Build a table. `speeds` in rad/s must be strictly increasing; `values[i]` holds the 12
    /// coefficients at `speeds[i]` in [`COEFF_NAMES`] order. `name` labels error messages.
    pub fn new(
        name: &str,
        speeds: Vec<f64>,
        values: &[[f64; 12]],
        method: Method,
        extrapolation: Extrapolation,
    ) -> Result<Self> {
        if speeds.len() != values.len() {
            return Err(CoreError::invalid(
                name,
                format!(
                    "{} speeds but {} rows of coefficients",
                    speeds.len(),
                    values.len()
                ),
            ));
        }
        check_axis(
            &speeds,
            &format!("{name}.speeds"),
            "speed",
            "rpm",
            3,
            crate::units::rad_s_to_rpm,
        )?;
        let mut columns = Vec::with_capacity(12);
        for (j, cname) in COEFF_NAMES.iter().enumerate() {
            let y: Vec<f64> = values.iter().map(|r| r[j]).collect();
            columns.push(Interpolant::new(
                &format!("{name}.{cname}"),
                speeds.clone(),
                y,
                method,
                extrapolation,
            )?);
        }
        Ok(CoefficientTable {
            speeds,
            columns,
            frequencies: None,
            grid: Vec::new(),
            speed_independent: false,
            method,
            extrapolation,
        })
    }

    /// Build a frequency-dependent (whirl) table. `frequencies` (rad/s) must be finite, ≥ 0 and
    /// strictly increasing. With `speeds = Some(s)` (rad/s, as for [`CoefficientTable::new`]),
    /// `values[i][j]` holds the 12 coefficients at speed `s[i]` and frequency
    /// `frequencies[j]`; with `speeds = None` the coefficients do not depend on speed and
    /// `values` has exactly one row (`values[0][j]`). Errors name `{name}.frequencies`,
    /// `{name}.speeds` or the row whose length is wrong.
    pub fn with_frequencies(
        name: &str,
        speeds: Option<Vec<f64>>,
        frequencies: Vec<f64>,
        values: &[Vec<[f64; 12]>],
        method: Method,
        extrapolation: Extrapolation,
    ) -> Result<Self> {
        let hz = |w: f64| w / (2.0 * std::f64::consts::PI);
        if frequencies.is_empty() {
            return Err(CoreError::invalid(
                format!("{name}.frequencies"),
                "the frequency list is empty",
            ));
        }
        check_axis(
            &frequencies,
            &format!("{name}.frequencies"),
            "frequency",
            "Hz",
            4,
            hz,
        )?;
        let speed_independent = speeds.is_none();
        let speeds = match speeds {
            Some(s) => {
                // the speed checks of a speed table (one zero row per speed)
                Self::new(
                    name,
                    s.clone(),
                    &vec![[0.0; 12]; s.len()],
                    method,
                    extrapolation,
                )?;
                s
            }
            None => vec![0.0],
        };
        if values.len() != speeds.len() {
            return Err(CoreError::invalid(
                name,
                if speed_independent {
                    format!(
                        "{} rows of coefficients for a table without speeds; give one row (one value per frequency)",
                        values.len()
                    )
                } else {
                    format!(
                        "{} speeds but {} rows of coefficients; the arrays are shaped [speed][frequency]",
                        speeds.len(),
                        values.len()
                    )
                },
            ));
        }
        let mut grid = Vec::with_capacity(values.len());
        for (i, row) in values.iter().enumerate() {
            if row.len() != frequencies.len() {
                return Err(CoreError::invalid(
                    format!("{name}[{i}]"),
                    format!(
                        "{} values for {} frequencies; every speed row must have one value per frequency",
                        row.len(),
                        frequencies.len()
                    ),
                ));
            }
            let mut cols = Vec::with_capacity(12);
            for (j, cname) in COEFF_NAMES.iter().enumerate() {
                let y: Vec<f64> = row.iter().map(|r| r[j]).collect();
                cols.push(Interpolant::new(
                    &format!("{name}.{cname}[{i}]"),
                    frequencies.clone(),
                    y,
                    method,
                    extrapolation,
                )?);
            }
            grid.push(cols);
        }
        Ok(CoefficientTable {
            speeds,
            columns: Vec::new(),
            frequencies: Some(frequencies),
            grid,
            speed_independent,
            method,
            extrapolation,
        })
    }

    /// True for a whirl table (coefficients tabulated against the whirl frequency).
    pub fn is_frequency_dependent(&self) -> bool {
        self.frequencies.is_some()
    }

    /// The tabulated whirl frequencies in rad/s (`None` for a speed table).
    pub fn frequencies(&self) -> Option<&[f64]> {
        self.frequencies.as_deref()
    }

    /// True for a whirl table without a speed axis (its [`CoefficientTable::speeds`] is
    /// `[0.0]`).
    pub fn is_speed_independent(&self) -> bool {
        self.speed_independent
    }

    /// The grid of a whirl table, `[speed][frequency]`, each entry in [`COEFF_NAMES`] order
    /// (`None` for a speed table).
    pub fn grid(&self) -> Option<Vec<Vec<[f64; 12]>>> {
        let nf = self.frequencies.as_ref()?.len();
        Some(
            self.grid
                .iter()
                .map(|cols| {
                    (0..nf)
                        .map(|k| std::array::from_fn(|j| cols[j].ys()[k]))
                        .collect()
                })
                .collect(),
        )
    }

    /// Coefficients at rotor speed `speed` and whirl frequency `frequency` (rad/s; its
    /// magnitude is used) and whether either lies outside the table. A speed table ignores the
    /// frequency.
    pub fn at_whirl(&self, speed: f64, frequency: f64) -> Result<(Coefficients, bool)> {
        let Some(freqs) = &self.frequencies else {
            return self.at(speed);
        };
        if !frequency.is_finite() {
            return Err(CoreError::invalid(
                "frequency",
                format!("cannot evaluate a coefficient table at whirl frequency {frequency}"),
            ));
        }
        let w = frequency.abs();
        let (flo, fhi) = (freqs[0], freqs[freqs.len() - 1]);
        if self.extrapolation == Extrapolation::Error && freqs.len() > 1 && (w < flo || w > fhi) {
            let hz = |w: f64| w / (2.0 * std::f64::consts::PI);
            return Err(CoreError::invalid(
                "frequency",
                format!(
                    "whirl frequency {:.4} Hz is outside the coefficient table ({:.4} to {:.4} Hz), whose extrapolation is \"error\"",
                    hz(w),
                    hz(flo),
                    hz(fhi)
                ),
            ));
        }
        if !self.speed_independent {
            self.check_speed(speed)?;
        }
        let mut extrapolated = false;
        // along frequency at each tabulated speed
        let mut rows = Vec::with_capacity(self.grid.len());
        for cols in &self.grid {
            let mut r = [0.0; 12];
            for (j, col) in cols.iter().enumerate() {
                let s = col.eval(w)?;
                // a row constant along frequency is exact (no rounding of the basis functions)
                r[j] = if col.is_constant() {
                    col.ys()[0]
                } else {
                    s.value
                };
                extrapolated |= s.extrapolated;
            }
            rows.push(r);
        }
        if rows.len() == 1 {
            return Ok((Coefficients::from_array(rows[0]), extrapolated));
        }
        // then along speed
        let mut a = [0.0; 12];
        for (j, v) in a.iter_mut().enumerate() {
            let y: Vec<f64> = rows.iter().map(|r| r[j]).collect();
            let s = Interpolant::new(
                "speed",
                self.speeds.clone(),
                y,
                self.method,
                self.extrapolation,
            )?
            .eval(speed)?;
            *v = s.value;
            extrapolated |= s.extrapolated;
        }
        Ok((Coefficients::from_array(a), extrapolated))
    }

    fn check_speed(&self, speed: f64) -> Result<()> {
        let (lo, hi) = (self.speeds[0], self.speeds[self.speeds.len() - 1]);
        if self.extrapolation == Extrapolation::Error && (speed < lo || speed > hi) {
            let rpm = crate::units::rad_s_to_rpm;
            return Err(CoreError::invalid(
                "speed",
                format!(
                    "{:.1} rpm is outside the coefficient table ({:.1} to {:.1} rpm), whose extrapolation is \"error\"",
                    rpm(speed),
                    rpm(lo),
                    rpm(hi)
                ),
            ));
        }
        Ok(())
    }

    /// Tabulated speeds in rad/s.
    pub fn speeds(&self) -> &[f64] {
        &self.speeds
    }

    /// Interpolation method.
    pub fn method(&self) -> Method {
        self.method
    }

    /// Extrapolation policy.
    pub fn extrapolation(&self) -> Extrapolation {
        self.extrapolation
    }

    /// Tabulated rows in [`COEFF_NAMES`] order; for a whirl table the synchronous values
    /// (frequency = speed) at the tabulated speeds.
    pub fn rows(&self) -> Vec<[f64; 12]> {
        if self.frequencies.is_some() {
            return self
                .speeds
                .iter()
                .map(|s| {
                    self.at(*s)
                        .map(|(c, _)| c.to_array())
                        .unwrap_or([f64::NAN; 12])
                })
                .collect();
        }
        (0..self.speeds.len())
            .map(|i| std::array::from_fn(|j| self.columns[j].ys()[i]))
            .collect()
    }

    /// Coefficients at `speed` (rad/s) and whether the speed lies outside the table. A whirl
    /// table is evaluated synchronously (frequency = speed).
    pub fn at(&self, speed: f64) -> Result<(Coefficients, bool)> {
        if self.frequencies.is_some() {
            return self.at_whirl(speed, speed);
        }
        let (lo, hi) = (self.speeds[0], self.speeds[self.speeds.len() - 1]);
        if self.extrapolation == Extrapolation::Error && (speed < lo || speed > hi) {
            let rpm = crate::units::rad_s_to_rpm;
            return Err(CoreError::invalid(
                "speed",
                format!(
                    "{:.1} rpm is outside the coefficient table ({:.1} to {:.1} rpm), whose extrapolation is \"error\"",
                    rpm(speed),
                    rpm(lo),
                    rpm(hi)
                ),
            ));
        }
        let mut a = [0.0; 12];
        let mut extrapolated = false;
        for (j, col) in self.columns.iter().enumerate() {
            let s = col.eval(speed)?;
            a[j] = s.value;
            extrapolated |= s.extrapolated;
        }
        Ok((Coefficients::from_array(a), extrapolated))
    }
}

/// What a coefficient producer is to a rotor model's statics, known before its coefficients
/// are computed: whether it supports the rotor (and shares its weight), and whether it needs
/// that share as its load. A rotor model asks this of each bearing definition file, so that a
/// seal or a damper given under `[[bearings]]` takes no part of the rotor's weight.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SupportRole {
    /// a hydrodynamic journal or rolling-element bearing: a support whose coefficients depend
    /// on its share of the static load
    Journal,
    /// a support whose coefficients do not depend on the load (a magnetic bearing, a
    /// squeeze-film damper with a centring spring): it shares the weight
    Support,
    /// a squeeze-film damper without a centring spring (its orbit is given): no static load
    Damper,
    /// an annular or labyrinth seal: not a support, no static load
    Seal,
}

impl SupportRole {
    /// Whether the element carries a share of the rotor's static load (a rigid support in
    /// the load split).
    pub fn carries_load(self) -> bool {
        matches!(self, SupportRole::Journal | SupportRole::Support)
    }
}

/// Coefficients that are either constant or depend on rotor speed.
#[derive(Debug, Clone, PartialEq)]
pub enum CoefficientModel {
    /// Speed-independent.
    Constant(Coefficients),
    /// Tabulated against speed.
    Table(CoefficientTable),
}

impl CoefficientModel {
    /// Coefficients at `speed` (rad/s) and whether they were extrapolated.
    pub fn at(&self, speed: f64) -> Result<(Coefficients, bool)> {
        match self {
            CoefficientModel::Constant(c) => Ok((*c, false)),
            CoefficientModel::Table(t) => t.at(speed),
        }
    }

    /// Coefficients at rotor speed `speed` and whirl frequency `frequency` (rad/s) and whether
    /// they were extrapolated; only whirl tables depend on the frequency.
    pub fn at_whirl(&self, speed: f64, frequency: f64) -> Result<(Coefficients, bool)> {
        match self {
            CoefficientModel::Constant(c) => Ok((*c, false)),
            CoefficientModel::Table(t) => t.at_whirl(speed, frequency),
        }
    }

    /// True if the coefficients change with speed when evaluated synchronously (a whirl table
    /// whose values change along frequency or speed counts).
    pub fn is_speed_dependent(&self) -> bool {
        match self {
            CoefficientModel::Constant(_) => false,
            CoefficientModel::Table(t) => {
                t.columns.iter().any(|c| !c.is_constant())
                    || t.grid.iter().flatten().any(|c| !c.is_constant())
                    || (t.grid.len() > 1
                        && (0..12).any(|j| t.grid.iter().any(|r| r[j].ys() != t.grid[0][j].ys())))
            }
        }
    }

    /// True if the coefficients depend on the whirl frequency: a whirl table whose values
    /// change along frequency.
    pub fn is_frequency_dependent(&self) -> bool {
        match self {
            CoefficientModel::Constant(_) => false,
            CoefficientModel::Table(t) => t.grid.iter().flatten().any(|c| !c.is_constant()),
        }
    }

    /// True if any added mass can be non-zero.
    pub fn has_mass(&self) -> bool {
        match self {
            CoefficientModel::Constant(c) => c.has_mass(),
            CoefficientModel::Table(t) => {
                t.columns
                    .iter()
                    .skip(8)
                    .any(|c| c.ys().iter().any(|v| *v != 0.0))
                    || t.grid
                        .iter()
                        .any(|cols| cols[8..].iter().any(|c| c.ys().iter().any(|v| *v != 0.0)))
            }
        }
    }
}

/// An interpolation axis must hold finite values ≥ 0 in strictly increasing order;
/// `what` names one value, `unit`/`show` convert it for the message (rad/s → rpm or Hz,
/// `digits` decimals).
fn check_axis(
    values: &[f64],
    field: &str,
    what: &str,
    unit: &str,
    digits: usize,
    show: impl Fn(f64) -> f64,
) -> Result<()> {
    if let Some(v) = values.iter().find(|v| !(v.is_finite() && **v >= 0.0)) {
        return Err(CoreError::invalid(
            field,
            format!(
                "{what} {:.digits$} {unit} is not a finite {what} >= 0",
                show(*v)
            ),
        ));
    }
    let plural = if what == "frequency" {
        "frequencies"
    } else {
        "speeds"
    };
    for (i, w) in values.windows(2).enumerate() {
        if w[1] <= w[0] {
            return Err(CoreError::invalid(
                field,
                format!(
                    "{plural} must be strictly increasing, but {what} {} ({:.digits$} {unit}) is not above {what} {} ({:.digits$} {unit})",
                    i + 1,
                    show(w[1]),
                    i,
                    show(w[0])
                ),
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn table_interpolates_each_coefficient() {
        let rows = [
            [
                1e7, 0.0, 0.0, 1.5e7, 2000.0, 0.0, 0.0, 3000.0, 0.0, 0.0, 0.0, 0.0,
            ],
            [
                2e7, 2e6, -2e6, 3e7, 3000.0, 0.0, 0.0, 4000.0, 0.0, 0.0, 0.0, 0.0,
            ],
        ];
        let t = CoefficientTable::new(
            "B0",
            vec![0.0, 1000.0],
            &rows,
            Method::Linear,
            Extrapolation::Hold,
        )
        .unwrap();
        let (c, ex) = t.at(500.0).unwrap();
        assert!(!ex);
        assert_relative_eq!(c.k[0][0], 1.5e7);
        assert_relative_eq!(c.k[0][1], 1e6);
        assert_relative_eq!(c.k[1][0], -1e6);
        assert_relative_eq!(c.c[1][1], 3500.0);
        let (c, ex) = t.at(2000.0).unwrap();
        assert!(ex);
        assert_relative_eq!(c.k[1][1], 3e7);
    }

    #[test]
    fn negative_and_unsorted_speeds_rejected() {
        let rows = [[0.0; 12], [0.0; 12]];
        assert!(
            CoefficientTable::new(
                "B",
                vec![-1.0, 1.0],
                &rows,
                Method::Pchip,
                Extrapolation::Hold
            )
            .is_err()
        );
        let e = CoefficientTable::new(
            "B",
            vec![5.0, 1.0],
            &rows,
            Method::Pchip,
            Extrapolation::Hold,
        )
        .unwrap_err();
        assert!(e.to_string().contains("strictly increasing"));
    }

    /// kxx(Ω, ω) = 1e6 + 2e3 Ω + 5e3 ω and cxx = 100 + 0.1 ω (bilinear data), on a non-uniform
    /// grid.
    fn bilinear(speed: f64, w: f64) -> [f64; 12] {
        let mut r = [0.0; 12];
        r[0] = 1e6 + 2e3 * speed + 5e3 * w;
        r[3] = 2e6 - 1e3 * speed + 4e3 * w;
        r[4] = 100.0 + 0.1 * w;
        r[9] = 0.5 * speed;
        r
    }

    fn whirl_table(method: Method, extrapolation: Extrapolation) -> CoefficientTable {
        let speeds = vec![100.0, 300.0, 400.0, 1000.0];
        let freqs = vec![0.0, 50.0, 200.0, 250.0, 900.0];
        let values: Vec<Vec<[f64; 12]>> = speeds
            .iter()
            .map(|s| freqs.iter().map(|w| bilinear(*s, *w)).collect())
            .collect();
        CoefficientTable::with_frequencies("B", Some(speeds), freqs, &values, method, extrapolation)
            .unwrap()
    }

    /// Exact at the grid points; linear (in each variable) data reproduced between them by
    /// both methods (PCHIP reproduces straight lines: its slopes are the harmonic mean of
    /// equal secants); synchronous `at` = `at_whirl(speed, speed)`.
    #[test]
    fn whirl_table_grid_points_and_linear_data() {
        for method in [Method::Linear, Method::Pchip] {
            let t = whirl_table(method, Extrapolation::Hold);
            assert!(t.is_frequency_dependent());
            let cm = CoefficientModel::Table(t.clone());
            assert!(cm.is_frequency_dependent() && cm.is_speed_dependent() && cm.has_mass());
            for (i, s) in t.speeds().iter().enumerate() {
                for (j, w) in t.frequencies().unwrap().iter().enumerate() {
                    let (c, ex) = t.at_whirl(*s, *w).unwrap();
                    assert!(!ex);
                    assert_eq!(c.to_array(), t.grid().unwrap()[i][j]);
                    assert_eq!(c.to_array(), bilinear(*s, *w));
                }
            }
            for (s, w) in [
                (150.0, 20.0),
                (350.0, 610.0),
                (999.0, 249.0),
                (700.0, -120.0),
            ] {
                let (c, ex) = t.at_whirl(s, w).unwrap();
                assert!(!ex);
                let want = bilinear(s, w.abs());
                for (a, b) in c.to_array().iter().zip(want) {
                    assert!((a - b).abs() <= 1e-12 * b.abs().max(1.0), "{a} vs {b}");
                }
            }
            let (a, _) = t.at(350.0).unwrap();
            let (b, _) = t.at_whirl(350.0, 350.0).unwrap();
            assert_eq!(a, b);
            // outside: held at the ends on both axes, flagged
            let (c, ex) = t.at_whirl(2000.0, 5000.0).unwrap();
            assert!(ex);
            assert_eq!(c.to_array(), bilinear(1000.0, 900.0));
        }
    }

    #[test]
    fn whirl_table_without_speeds() {
        let freqs = vec![0.0, 100.0, 400.0];
        let row: Vec<[f64; 12]> = freqs.iter().map(|w| bilinear(0.0, *w)).collect();
        let t = CoefficientTable::with_frequencies(
            "AMB",
            None,
            freqs,
            &[row],
            Method::Pchip,
            Extrapolation::Error,
        )
        .unwrap();
        assert!(t.is_speed_independent());
        let (a, _) = t.at_whirl(0.0, 250.0).unwrap();
        let (b, _) = t.at_whirl(1e5, 250.0).unwrap();
        assert_eq!(a, b);
        assert!((a.k[0][0] - (1e6 + 5e3 * 250.0)).abs() < 1e-6);
        let e = t.at_whirl(10.0, 500.0).unwrap_err().to_string();
        assert!(
            e.contains("whirl frequency") && e.contains("\"error\""),
            "{e}"
        );
        // synchronous evaluation uses the speed as the frequency
        let (c, _) = t.at(100.0).unwrap();
        assert_eq!(c.to_array(), bilinear(0.0, 100.0));
    }

    #[test]
    fn whirl_table_bad_input() {
        let row = |n: usize| vec![[0.0; 12]; n];
        let e = CoefficientTable::with_frequencies(
            "B",
            None,
            vec![0.0, 200.0, 100.0],
            &[row(3)],
            Method::Pchip,
            Extrapolation::Hold,
        )
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("B.frequencies")
                && e.contains("strictly increasing")
                && e.contains("31.8310 Hz"),
            "{e}"
        );
        let e = CoefficientTable::with_frequencies(
            "B",
            None,
            vec![-1.0, 1.0],
            &[row(2)],
            Method::Pchip,
            Extrapolation::Hold,
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("B.frequencies") && e.contains(">= 0"), "{e}");
        let e = CoefficientTable::with_frequencies(
            "B",
            Some(vec![1.0, 2.0]),
            vec![0.0, 1.0, 2.0],
            &[row(3), row(2)],
            Method::Pchip,
            Extrapolation::Hold,
        )
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("B[1]") && e.contains("2 values for 3 frequencies"),
            "{e}"
        );
        let e = CoefficientTable::with_frequencies(
            "B",
            Some(vec![1.0, 2.0]),
            vec![0.0, 1.0],
            &[row(2)],
            Method::Pchip,
            Extrapolation::Hold,
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("2 speeds but 1 rows"), "{e}");
        let e = CoefficientTable::with_frequencies(
            "B",
            Some(vec![2.0, 1.0]),
            vec![0.0, 1.0],
            &[row(2), row(2)],
            Method::Pchip,
            Extrapolation::Hold,
        )
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("B.speeds") && e.contains("strictly increasing"),
            "{e}"
        );
    }
}

//! Bearings whose coefficients come from a bearing calculator definition file
//! (`[[bearings]] bearing = { file = "brg.toml" }`).
//!
//! The lateral crate does not depend on the calculators (they depend only on the core
//! crate's coefficient table, DESIGN.md): the caller passes the calculator as a function, as
//! `rotorlab::load_model` and the CLI do with `rotorlab-bearings`. The journal load, when the
//! entry gives none, is this bearing's reaction in a static analysis of the rotor on rigid
//! supports under gravity (−y), which does not need the bearing coefficients. Only the
//! entries that carry load ([`SupportRole::carries_load`]) are supports in that analysis: a
//! seal or a damper without a centring spring given under `[[bearings]]` takes no share of
//! the weight, and a seal becomes a seal of the model ([`ConnectionKind::Seal`]).

use crate::analysis::statics::{StaticOptions, Supports, static_analysis};
use crate::error::LateralError;
use crate::model::{ConnectionKind, RotorModel};
use rotorlab_core::coeff::{CoefficientModel, CoefficientTable, SupportRole};

/// A bearing calculator: definition file, load (N), load direction (rad from +x towards +y)
/// and speeds (rad/s) → coefficient table; errors as text.
pub type Calculator<'a> =
    dyn Fn(&std::path::Path, f64, f64, &[f64]) -> Result<CoefficientTable, String> + 'a;

/// A bearing calculator that also takes the whirl frequencies of a frequency-dependent table
/// (rad/s; `None`: the calculator's default): definition file, load (N), load direction (rad),
/// speeds (rad/s), whirl frequencies → coefficient table; errors as text.
pub type WhirlCalculator<'a> = WhirlCalculatorOf<'a, String>;

/// [`WhirlCalculator`] with any error type (displayed in the message).
pub type WhirlCalculatorOf<'a, E> =
    dyn Fn(&std::path::Path, f64, f64, &[f64], Option<&[f64]>) -> Result<CoefficientTable, E> + 'a;

/// What a definition file is to the model ([`SupportRole`]), with any error type.
pub type RoleQuery<'a, E> = dyn Fn(&std::path::Path) -> Result<SupportRole, E> + 'a;

/// Fill in the coefficients of every bearing-file bearing of `model` with `calc`, every file
/// taken as a journal bearing ([`SupportRole::Journal`]; use [`resolve_with_roles`] when the
/// files may hold seals or dampers). An entry's
/// `whirl` frequencies cannot be passed to this calculator: they are ignored with the warning
/// `whirl_ignored` (use [`resolve_whirl`]).
pub fn resolve(model: &mut RotorModel, calc: &Calculator) -> Result<(), LateralError> {
    let ignored: Vec<String> = model
        .bearing_files
        .iter()
        .filter(|b| b.whirl.is_some())
        .map(|b| b.field.clone())
        .collect();
    resolve_whirl(model, &|p, w, a, s, _| calc(p, w, a, s))?;
    for f in ignored {
        model.warnings.push(rotorlab_core::Warning::new(
            "whirl_ignored",
            format!("{f}: the calculator takes no whirl frequencies; `whirl` was ignored"),
        ));
    }
    Ok(())
}

/// Fill in the coefficients of every bearing-file bearing of `model` with `calc`, passing each
/// entry's `whirl` frequencies; every file is taken as a journal bearing
/// ([`SupportRole::Journal`]; use [`resolve_with_roles`] when the files may hold seals or
/// dampers).
pub fn resolve_whirl(model: &mut RotorModel, calc: &WhirlCalculator) -> Result<(), LateralError> {
    resolve_with_roles(model, calc, &|_| Ok::<_, String>(SupportRole::Journal))
}

/// Fill in the coefficients of every bearing-file bearing of `model` with `calc`, passing each
/// entry's `whirl` frequencies, with the role of each file from `role`:
///
/// - [`SupportRole::Journal`]: its load is the entry's `load`, or its reaction on rigid
///   supports;
/// - [`SupportRole::Support`]: a rigid support in that analysis, but the calculator gets no
///   load (0);
/// - [`SupportRole::Damper`], [`SupportRole::Seal`]: no support in that analysis and no load;
///   a `load` in the entry is refused. A seal's connection becomes a
///   [`ConnectionKind::Seal`] (API 617's bearing-only checks and the stability breakdown then
///   treat it as one).
///
/// `calc` is a [`WhirlCalculator`] with any displayable error (e.g.
/// `rotorlab_bearings::table_for_rotor_whirl`); `role` gives what a definition file is to the
/// model (e.g. `rotorlab_bearings::rotor_role`).
pub fn resolve_with_roles<E1: std::fmt::Display, E2: std::fmt::Display>(
    model: &mut RotorModel,
    calc: &WhirlCalculatorOf<E1>,
    role: &RoleQuery<E2>,
) -> Result<(), LateralError> {
    if model.bearing_files.is_empty() {
        return Ok(());
    }
    let roles = model
        .bearing_files
        .iter()
        .map(|bf| {
            role(&bf.file).map_err(|e| {
                LateralError::invalid(&bf.field, format!("{}: {e}", bf.file.display()))
            })
        })
        .collect::<Result<Vec<SupportRole>, LateralError>>()?;
    for (bf, r) in model.bearing_files.iter().zip(&roles) {
        if !r.carries_load()
            && let Some(w) = bf.load_n
        {
            return Err(LateralError::invalid(
                &bf.field,
                format!(
                    "{}: a {} carries no static load, but `load = {w} N` is given; remove it",
                    bf.file.display(),
                    if *r == SupportRole::Seal {
                        "seal"
                    } else {
                        "squeeze-film damper without a centring spring"
                    }
                ),
            ));
        }
    }
    let needs_load = model
        .bearing_files
        .iter()
        .zip(&roles)
        .any(|(b, r)| *r == SupportRole::Journal && b.load_n.is_none());
    let reactions = if needs_load {
        // the coefficients do not enter a rigid-support static analysis; the elements that
        // carry no load are not supports in it
        let mut probe = model.clone();
        for (bf, r) in probe.bearing_files.iter().zip(&roles) {
            if !r.carries_load() {
                probe.connections[bf.connection].kind = ConnectionKind::Seal;
            }
        }
        probe.bearing_files.clear();
        let r = static_analysis(
            &probe,
            &StaticOptions {
                supports: Supports::Rigid,
                ..Default::default()
            },
        )
        .map_err(|e| {
            LateralError::invalid(
                "bearing files",
                format!("the journal loads for the bearing files need a static analysis on rigid supports, which failed: {e}; give `load` in each bearing entry"),
            )
        })?;
        Some(r)
    } else {
        None
    };
    let files = std::mem::take(&mut model.bearing_files);
    for (bf, r) in files.iter().zip(&roles) {
        let conn = &model.connections[bf.connection];
        let speeds = match (&bf.speeds, &model.analysis.speeds) {
            (Some(s), _) | (None, Some(s)) => s.clone(),
            (None, None) => {
                return Err(LateralError::invalid(
                    &bf.field,
                    "give the table speeds (speeds = \"1000rpm..12000rpm:23\") or [analysis] speeds",
                ));
            }
        };
        let (load, angle) = match (bf.load_n, &reactions) {
            _ if *r != SupportRole::Journal => (0.0, -std::f64::consts::FRAC_PI_2),
            (Some(w), _) => (w, -std::f64::consts::FRAC_PI_2),
            (None, Some(r)) => {
                let b = r
                    .bearings
                    .iter()
                    .find(|b| b.name == conn.name && b.node == conn.node)
                    .ok_or_else(|| {
                        LateralError::invalid(&bf.field, "no static reaction for this bearing")
                    })?;
                if b.load_n <= 0.0 {
                    return Err(LateralError::invalid(
                        &bf.field,
                        "the static analysis puts no load on this bearing; give `load`",
                    ));
                }
                (b.load_n, b.load_angle_deg.to_radians())
            }
            (None, None) => unreachable!("reactions computed when a load is missing"),
        };
        // a table needs increasing speeds > 0 for a hydrodynamic bearing
        if let Some(s) = speeds.iter().find(|s| **s <= 0.0) {
            return Err(LateralError::invalid(
                &bf.field,
                format!("speed {s} rad/s: a bearing calculator needs speeds > 0"),
            ));
        }
        let table = calc(&bf.file, load, angle, &speeds, bf.whirl.as_deref())
            .map_err(|e| LateralError::invalid(&bf.field, format!("{}: {e}", bf.file.display())))?;
        let axes = match (table.frequencies(), table.is_speed_independent()) {
            (None, _) => format!("{} speeds", speeds.len()),
            (Some(f), true) => format!(
                "{} whirl frequencies (0 to {:.1} Hz; independent of speed)",
                f.len(),
                f.last().copied().unwrap_or(0.0) / (2.0 * std::f64::consts::PI)
            ),
            (Some(f), false) => format!(
                "{} speeds x {} whirl frequencies (up to {:.1} Hz)",
                speeds.len(),
                f.len(),
                f.last().copied().unwrap_or(0.0) / (2.0 * std::f64::consts::PI)
            ),
        };
        model.connections[bf.connection].coefficients = CoefficientModel::Table(table);
        if *r == SupportRole::Seal {
            model.connections[bf.connection].kind = ConnectionKind::Seal;
        }
        let load_note = match r {
            SupportRole::Journal => {
                format!("load {load:.1} N at {:.1} deg", angle.to_degrees())
            }
            SupportRole::Support => {
                "shares the static load; its coefficients do not depend on it".into()
            }
            SupportRole::Damper => "no static load (a damper without centring spring)".into(),
            SupportRole::Seal => "a seal: no static load".into(),
        };
        model.warnings.push(rotorlab_core::Warning::new(
            "bearing_file",
            format!(
                "'{}': coefficients from {} at {axes}, {load_note}",
                conn_name(model, bf.connection),
                bf.file.display(),
            ),
        ));
    }
    Ok(())
}

fn conn_name(model: &RotorModel, i: usize) -> String {
    model.connections[i].name.clone()
}

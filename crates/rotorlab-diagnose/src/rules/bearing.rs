//! Rolling-element bearing defects (outer race, inner race, ball, cage) from the envelope
//! spectrum (Randall & Antoni 2011, "Rolling element bearing diagnostics — a tutorial", MSSP 25):
//!
//! | defect | line in the envelope spectrum | modulation (sidebands) |
//! |---|---|---|
//! | outer race (fixed) | BPFO and harmonics | none: the defect does not move through the load zone |
//! | inner race | BPFI and harmonics | ±1X: the defect turns with the shaft |
//! | ball | 2×BSF (the ball strikes both races once per spin) | ±FTF: the ball turns with the cage |
//! | cage | FTF | — |
//!
//! Primary: the prominence of the fundamental (within 1 % of the kinematic frequency, for
//! slip) above the local floor of the envelope spectrum (log ramp 3× → 30×). Support: harmonics 2–4 and the expected sidebands present, the line the
//! strongest of the envelope spectrum, an impulsive demodulation band (kurtogram kurtosis ≥ 3).
//! Against: harmonics or the fundamental explained by a stronger defect family (e.g. FTF lines
//! beside a strong BPFO family), a barely impulsive band (kurtosis < 1), a single line without
//! harmonics (capped at 0.3: "possible, low confidence"), a defect frequency within 1 % of a
//! shaft harmonic or of (twice) the line frequency.

use super::{Evidence, Outcome, Rule, Scorer, keep_best, ramp_log};
use crate::features::{DefectLine, EnvelopeFeatures, PRESENT, line_at};

/// Cap of a bearing defect whose demodulation band is not impulsive (kurtogram kurtosis < 1):
/// periodic envelope lines without impacts are a modulation, not shown to be a localised
/// defect ("possible, low confidence").
pub const NOT_IMPULSIVE_CAP: f64 = 0.35;

/// The defect a rule looks for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Defect {
    /// outer race
    OuterRace,
    /// inner race
    InnerRace,
    /// rolling element
    Ball,
    /// cage
    Cage,
}

impl Defect {
    fn line(self) -> &'static str {
        match self {
            Defect::OuterRace => "BPFO",
            Defect::InnerRace => "BPFI",
            Defect::Ball => "2xBSF",
            Defect::Cage => "FTF",
        }
    }

    fn fault(self) -> &'static str {
        match self {
            Defect::OuterRace => "bearing_outer_race",
            Defect::InnerRace => "bearing_inner_race",
            Defect::Ball => "bearing_ball",
            Defect::Cage => "bearing_cage",
        }
    }

    fn next_check(self) -> &'static str {
        match self {
            Defect::OuterRace => {
                "Confirm the BPFO family on a second record (and in a second band); trend its amplitude; inspect the outer race in the load zone at the next opportunity"
            }
            Defect::InnerRace => {
                "Confirm BPFI with 1X sidebands on a second record: the modulation at 1X shows the defect turning with the shaft; trend it and plan the bearing change"
            }
            Defect::Ball => {
                "Ball defects are often weakly expressed: look for 2xBSF with FTF sidebands in other demodulation bands (spectral kurtosis), trend over time, inspect the rolling elements"
            }
            Defect::Cage => {
                "FTF lines also come from modulation by race or ball defects: check FTF sidebands around BPFO/BPFI/2xBSF, lubrication and the cage at the next inspection"
            }
        }
    }
}

/// A bearing-defect rule.
#[derive(Debug, Clone, Copy)]
pub struct BearingDefect(pub Defect);

/// Frequencies of a defect family: k × f0 (k = 1 … 4), for BPFI also ± 1X, 2X, for 2×BSF ± FTF.
fn family(l: &DefectLine, shaft_hz: f64, ftf_hz: f64) -> Vec<f64> {
    let f0 = if l.fundamental.present() {
        l.fundamental.frequency_hz
    } else {
        l.expected_hz
    };
    let mut v = Vec::new();
    // a strong cage line explains its whole comb (BPFO = n × FTF is then ambiguous, rightly)
    let kmax = if l.name == "FTF" { 16 } else { 4 };
    for k in 1..=kmax {
        let f = k as f64 * f0;
        v.push(f);
        match l.name.as_str() {
            "BPFI" => {
                for j in [1.0, 2.0] {
                    v.push(f - j * shaft_hz);
                    v.push(f + j * shaft_hz);
                }
            }
            "2xBSF" => {
                v.push(f - ftf_hz);
                v.push(f + ftf_hz);
            }
            _ => {}
        }
    }
    v
}

/// Whether `f` lies on a family of a stronger defect line than `own` (same bearing).
fn explained_by_other(
    f: f64,
    own: &DefectLine,
    all: &[&DefectLine],
    shaft_hz: f64,
    ftf_hz: f64,
    df: f64,
) -> Option<String> {
    for o in all {
        if o.name == own.name
            || o.name == "BSF"
            || !o.fundamental.present()
            || o.fundamental.prominence <= own.fundamental.prominence
        {
            continue;
        }
        if family(o, shaft_hz, ftf_hz)
            .iter()
            .any(|g| (f - g).abs() <= (1.5 * df).max(0.01 * f))
        {
            return Some(format!(
                "{} ({:.1}× floor)",
                o.name, o.fundamental.prominence
            ));
        }
    }
    None
}

impl Rule for BearingDefect {
    fn fault(&self) -> &'static str {
        self.0.fault()
    }

    fn evaluate(&self, e: &Evidence) -> Outcome {
        let d = self.0;
        if !e.machine.bearing_geometry {
            if !e.machine.bearing_types.is_empty() && !e.machine.any_rolling() {
                return Outcome::NotAssessed("the machine has no rolling-element bearings".into());
            }
            return Outcome::NotAssessed(
                "no rolling-element bearing geometry: give a catalogue bearing (--bearing 6205) or its geometry".into(),
            );
        }
        let mut best: Option<Scorer> = None;
        let mut any = false;
        for p in e.points {
            let f = p.now();
            let Some(env) = &f.envelope else { continue };
            any = true;
            let fr = f.speed_rpm / 60.0;
            let bearings: Vec<&str> = {
                let mut b: Vec<&str> = env.lines.iter().map(|l| l.bearing.as_str()).collect();
                b.dedup();
                b
            };
            for b in bearings {
                let lines: Vec<&DefectLine> = env.lines.iter().filter(|l| l.bearing == b).collect();
                let Some(l) = lines.iter().find(|l| l.name == d.line()) else {
                    continue;
                };
                let ftf_hz = lines
                    .iter()
                    .find(|l| l.name == "FTF")
                    .map(|l| l.expected_hz)
                    .unwrap_or(0.4 * fr);
                let s = score(
                    e.machine.line_frequency_hz,
                    d,
                    l,
                    &lines,
                    env,
                    fr,
                    ftf_hz,
                    &p.name,
                    b,
                );
                keep_best(&mut best, s);
            }
        }
        if !any {
            return Outcome::NotAssessed(
                "no envelope analysis: bearing defects need an acceleration time signal at a point the bearing is assigned to".into(),
            );
        }
        match best {
            Some(s) => s.finish(d.next_check()),
            None => Outcome::NotAssessed(format!(
                "no {} line could be looked for (outside the envelope spectrum)",
                d.line()
            )),
        }
    }
}

#[allow(clippy::too_many_arguments)]
fn score(
    line_hz: Option<f64>,
    d: Defect,
    l: &DefectLine,
    lines: &[&DefectLine],
    env: &EnvelopeFeatures,
    fr: f64,
    ftf_hz: f64,
    point: &str,
    bearing: &str,
) -> Scorer {
    let mut s = Scorer::new(d.fault());
    s.point(point);
    let df = env.spectrum.resolution_hz;
    let fl = &l.fundamental;
    let dev = (fl.frequency_hz - l.expected_hz) / l.expected_hz * 100.0;
    s.primary(
        ramp_log(fl.prominence, 3.0, 30.0),
        format!(
            "{point}, bearing {bearing}: envelope line at {:.2} Hz, {:.1}× the local floor, {:+.2} % from {} = {:.2} Hz ({:.4}X)",
            fl.frequency_hz,
            fl.prominence,
            dev,
            l.name,
            l.expected_hz,
            l.expected_hz / fr
        ),
    );
    // the fundamental itself on a stronger family
    if let Some(o) = explained_by_other(fl.frequency_hz, l, lines, fr, ftf_hz, df) {
        s.oppose(
            0.6,
            format!(
                "the {} line coincides with the family of the stronger {o}",
                l.name
            ),
        );
    }
    // harmonics not explained by another family
    let base = if fl.present() {
        fl.frequency_hz
    } else {
        l.expected_hz
    };
    let mut own = Vec::new();
    let mut shared = Vec::new();
    for (i, p) in l.harmonics.iter().enumerate() {
        if *p < PRESENT {
            continue;
        }
        let h = i + 2;
        match explained_by_other(h as f64 * base, l, lines, fr, ftf_hz, df) {
            Some(o) => shared.push(format!("{h}× ({p:.1}×, also on {o})")),
            None => own.push(format!("{h}× ({p:.1}×)")),
        }
    }
    if !own.is_empty() {
        s.support(
            0.25 * own.len() as f64,
            format!("harmonics of {} present: {}", l.name, own.join(", ")),
        );
    }
    if !shared.is_empty() {
        s.note(format!(
            "harmonics not counted (explained by another defect family): {}",
            shared.join(", ")
        ));
    }
    // sidebands
    match d {
        Defect::InnerRace | Defect::Ball => {
            let what = if d == Defect::InnerRace {
                format!("±1X ({fr:.2} Hz)")
            } else {
                format!("±FTF ({ftf_hz:.2} Hz)")
            };
            let n = l.sidebands_present();
            if n > 0 {
                s.support(
                    0.25 * n as f64,
                    format!(
                        "{n} sideband(s) at {what} around {}: {:.1}×, {:.1}× the floor",
                        l.name,
                        l.sidebands.first().copied().unwrap_or(0.0),
                        l.sidebands.get(1).copied().unwrap_or(0.0)
                    ),
                );
            } else if fl.present() {
                s.note(format!(
                    "no sidebands at {what} around {} (expected for this defect)",
                    l.name
                ));
            }
        }
        Defect::OuterRace | Defect::Cage => {}
    }
    match l.rank {
        Some(1) if fl.present() => {
            s.support(
                0.3,
                format!(
                    "it is the strongest line of the envelope spectrum between 0.3X and 12X (band {:.0}–{:.0} Hz)",
                    env.band_hz.0, env.band_hz.1
                ),
            );
        }
        Some(r) if fl.present() => {
            if let Some((f, m, p)) = env.strongest {
                s.note(format!(
                    "rank {r} among the envelope lines; the strongest is at {f:.2} Hz ({m:.3}X, {p:.1}× floor)"
                ));
            }
        }
        _ => {}
    }
    if env.band_kurtosis >= 3.0 {
        s.support(
            0.2,
            format!(
                "impulsive demodulation band {:.0}–{:.0} Hz (kurtogram kurtosis {:.1})",
                env.band_hz.0, env.band_hz.1, env.band_kurtosis
            ),
        );
    } else if env.band_kurtosis < 1.0 {
        s.oppose(
            0.3,
            format!(
                "the most impulsive band {:.0}–{:.0} Hz has a kurtosis of only {:.2} (impacts of a localised defect raise it)",
                env.band_hz.0, env.band_hz.1, env.band_kurtosis
            ),
        );
        // envelope lines without impacts: a modulation, not shown to be a localised defect
        s.cap(
            NOT_IMPULSIVE_CAP,
            format!(
                "no impulsive band (kurtosis {:.2} < 1): at most possible, low confidence",
                env.band_kurtosis
            ),
        );
    }
    if d == Defect::Cage {
        // FTF sidebands around 2×BSF: the FTF line is the ball defect's modulation
        if let Some(b) = lines
            .iter()
            .find(|o| o.name == "2xBSF" && o.fundamental.present() && o.sidebands_present() > 0)
        {
            s.oppose(
                0.7,
                format!(
                    "2xBSF ({:.1}× floor) carries sidebands at ±FTF: the FTF line is the modulation of a ball defect",
                    b.fundamental.prominence
                ),
            );
        }
        // FTF beside a much stronger race or ball family is a modulation, not a cage fault
        if let Some(o) = lines
            .iter()
            .filter(|o| o.name != "FTF" && o.name != "BSF" && o.fundamental.present())
            .max_by(|a, b| {
                a.fundamental
                    .prominence
                    .total_cmp(&b.fundamental.prominence)
            })
        {
            let r = o.fundamental.prominence / fl.prominence.max(1e-9);
            if r > 2.0 {
                s.oppose(
                    0.95 * ramp_log(r, 2.0, 10.0),
                    format!(
                        "the {} line is {r:.1}× stronger: FTF lines are expected as its modulation",
                        o.name
                    ),
                );
            }
        }
    }
    if own.is_empty() && l.sidebands_present() == 0 && fl.prominence < 10.0 {
        s.cap(
            0.3,
            format!(
                "a single line ({:.1}× floor) without harmonics or sidebands is weak evidence",
                fl.prominence
            ),
        );
    }
    let m = l.expected_hz / fr;
    if (m - m.round()).abs() < 0.01 * m {
        // a shaft harmonic: decisive when the envelope shows the 1X comb more strongly
        let one = line_at(&env.spectrum, "1X", fr, 0.01)
            .map(|x| x.prominence)
            .unwrap_or(0.0);
        let w = if one > fl.prominence { 0.7 } else { 0.3 };
        s.oppose(
            w,
            format!(
                "{} = {m:.3}X lies within 1 % of {}X{}: a shaft harmonic can be mistaken for it",
                l.name,
                m.round(),
                if one > fl.prominence {
                    format!(" and the envelope's 1X line is stronger ({one:.1}× floor)")
                } else {
                    String::new()
                }
            ),
        );
    }
    if let Some(lf) = line_hz {
        for (k, name) in [(1.0, "line frequency"), (2.0, "twice line frequency")] {
            let f = k * lf;
            if (l.expected_hz - f).abs() < 0.01 * f {
                s.oppose(
                    0.5,
                    format!(
                        "{} = {:.2} Hz lies within 1 % of the {name} {f:.1} Hz (electrical)",
                        l.name, l.expected_hz
                    ),
                );
            }
        }
    }
    s
}

//! Induction-motor faults seen in vibration (Adams ch. 9; Taylor, *The Vibration Analysis
//! Handbook*; ISO 18436-2 training practice). Two rules, both needing the line frequency and
//! the number of poles (`machine.line_frequency`, `machine.poles`):
//!
//! - `motor_electrical`: the magnetic pull between stator and rotor pulses at twice the line
//!   frequency (2×LF, 100 Hz on 50 Hz mains). A strong 2×LF points at an uneven air gap
//!   (stator or rotor eccentricity, soft foot), loose stator iron or shorted laminations.
//!   Primary: 2×LF over 1X (log ramp 0.25 → 1) at a radial point, times the significance of the
//!   level. 2×LF lies within a fraction of a hertz of a shaft harmonic for many motors (2X of a
//!   2-pole motor, 4X of a 4-pole one): if the record cannot resolve the two (closer than 3
//!   frequency resolutions) the finding is halved and says so; a resolved line that sits on
//!   2×LF and not on the harmonic supports it.
//! - `rotor_bar`: a broken or cracked rotor bar modulates 1X at the pole-pass frequency
//!   (PPF = poles × slip frequency), giving sidebands at 1X ± PPF (and RBPF ± 2×LF for loose
//!   bars when the bar count is known). Primary: the larger sideband over 1X (log ramp
//!   3 % → 20 %, i.e. −30 dB → −14 dB), times the significance. Support: sidebands on both
//!   sides; rotor-bar-pass sidebands at ± 2×LF. Not assessed where the resolution cannot
//!   separate the sidebands from 1X (PPF < 3 resolutions).
//!
//! The thresholds are engineering judgement (vibration-based practice; motor current
//! signature analysis has its own dB scale), not from a standard.

use super::{Evidence, Outcome, Rule, Scorer, keep_best, ramp_log, significance};
use crate::features::{RESOLVE_LINES, RecordFeatures, record_needed_s};

/// What it takes to reach a resolution of `res` Hz: the record length needed (frames of a
/// power of two of samples, at most half the record), or, for a record already that long, the
/// frame limit; for a given spectrum, the line spacing.
fn longer(f: &RecordFeatures, res: f64) -> String {
    let fs = f.spectrum.fs_hz;
    match f.duration_s {
        Some(d) => {
            let need = record_needed_s(fs, res);
            if d + 1e-9 < need {
                format!(
                    "a record of at least {need:.1} s at {fs:.0} Hz separates them (this one is {d:.1} s)"
                )
            } else {
                format!(
                    "the record ({d:.1} s) is long enough, but the analysis frame is limited to 2^20 samples at {fs:.0} Hz: lower the sample rate (decimate) to separate them"
                )
            }
        }
        None => format!("a spectrum with lines of {res:.3} Hz or finer separates them"),
    }
}

/// The stator/air-gap (2×LF) rule.
#[derive(Debug, Clone, Copy)]
pub struct MotorElectrical;

/// The broken-rotor-bar (pole-pass sideband) rule.
#[derive(Debug, Clone, Copy)]
pub struct RotorBar;

const NO_MOTOR: &str = "no induction-motor frequencies (give machine.line_frequency and machine.poles; when they are given, the warning motor_frequencies_not_computed says why)";

impl Rule for MotorElectrical {
    fn fault(&self) -> &'static str {
        "motor_electrical"
    }

    fn evaluate(&self, e: &Evidence) -> Outcome {
        let mut best: Option<Scorer> = None;
        for p in e.points.iter().filter(|p| p.radial()) {
            let f = p.now();
            let Some(l) = f.component("2xLF") else {
                continue;
            };
            let mut s = Scorer::new("motor_electrical");
            s.point(&p.name);
            let a1 = f.one_x().max(1e-30);
            let r = if l.present() { l.amplitude / a1 } else { 0.0 };
            s.primary(
                ramp_log(r, 0.25, 1.0),
                format!(
                    "{}: 2×LF at {:.2} Hz: {:.4} {} ({:.1}× floor), {:.0} % of 1X",
                    p.name,
                    l.frequency_hz,
                    l.amplitude,
                    f.units,
                    l.prominence,
                    r * 100.0
                ),
            );
            // the shaft harmonic nearest to 2×LF
            let fr = f.speed_rpm / 60.0;
            let n = (l.expected_hz / fr).round().max(1.0);
            let harmonic = n * fr;
            let gap = (l.expected_hz - harmonic).abs();
            let res = f.resolution_hz;
            if gap < RESOLVE_LINES * res {
                s.oppose(
                    0.5,
                    format!(
                        "{}: {n:.0}X at {harmonic:.2} Hz is {gap:.2} Hz from 2×LF {:.2} Hz, under 3 × the resolution {res:.3} Hz: the line may be {n:.0}X (mechanical); {}",
                        p.name,
                        l.expected_hz,
                        longer(f, gap / RESOLVE_LINES)
                    ),
                );
            } else if l.present()
                && (l.frequency_hz - l.expected_hz).abs() < (l.frequency_hz - harmonic).abs()
            {
                s.support(
                    0.2,
                    format!(
                        "{}: the line sits on 2×LF ({:.2} Hz), not on {n:.0}X ({harmonic:.2} Hz)",
                        p.name, l.expected_hz
                    ),
                );
            }
            significance(&mut s, p);
            keep_best(&mut best, s);
        }
        match best {
            Some(s) => s.finish(
                "Cut the power and watch 2×LF: a magnetic cause drops at once, a mechanical one decays with the speed; then check the air gap, soft foot and the phase currents",
            ),
            None => Outcome::NotAssessed(NO_MOTOR.into()),
        }
    }
}

impl Rule for RotorBar {
    fn fault(&self) -> &'static str {
        "rotor_bar"
    }

    fn evaluate(&self, e: &Evidence) -> Outcome {
        let mut best: Option<Scorer> = None;
        let mut unresolved = None;
        for p in e.points.iter().filter(|p| p.radial()) {
            let f = p.now();
            let fr = f.speed_rpm / 60.0;
            let find = |k: &str| {
                f.component(k)
                    .or_else(|| f.components_not_resolved.iter().find(|l| l.label == k))
            };
            let (Some(lo), Some(hi)) = (find("1X -PPF"), find("1X +PPF")) else {
                continue;
            };
            let ppf = hi.expected_hz - fr;
            if ppf < RESOLVE_LINES * f.resolution_hz
                || f.component("1X -PPF").is_none()
                || f.component("1X +PPF").is_none()
            {
                unresolved = Some(format!(
                    "the pole-pass sidebands at ±{ppf:.3} Hz around 1X need a resolution of {:.3} Hz or finer; {} has {:.3} Hz: {}",
                    ppf / RESOLVE_LINES,
                    p.name,
                    f.resolution_hz,
                    longer(f, ppf / RESOLVE_LINES)
                ));
                continue;
            }
            let mut s = Scorer::new("rotor_bar");
            s.point(&p.name);
            let a1 = f.one_x().max(1e-30);
            let side = |l: &crate::features::Line| if l.present() { l.amplitude / a1 } else { 0.0 };
            let (rl, rh) = (side(lo), side(hi));
            let r = rl.max(rh);
            s.primary(
                ramp_log(r, 0.03, 0.2),
                format!(
                    "{}: pole-pass sidebands 1X ± {ppf:.3} Hz at {:.2} / {:.2} Hz: {:.1} % / {:.1} % of 1X ({:.4} {})",
                    p.name,
                    lo.frequency_hz,
                    hi.frequency_hz,
                    rl * 100.0,
                    rh * 100.0,
                    f.one_x(),
                    f.units
                ),
            );
            if rl > 0.0 && rh > 0.0 {
                s.support(
                    0.2,
                    "sidebands on both sides of 1X (amplitude modulation at PPF)".into(),
                );
            }
            if let Some(rb) = f.component("RBPF").filter(|l| l.present()) {
                let sb = ["RBPF -2LF", "RBPF +2LF"]
                    .iter()
                    .filter(|k| f.component(k).is_some_and(|l| l.present()))
                    .count();
                if sb > 0 {
                    s.support(
                        0.2,
                        format!(
                            "rotor bar pass {:.1} Hz with {sb} of 2 sidebands at ± 2×LF",
                            rb.frequency_hz
                        ),
                    );
                }
            }
            significance(&mut s, p);
            keep_best(&mut best, s);
        }
        match (best, unresolved) {
            (Some(s), _) => s.finish(
                "Motor current signature analysis (pole-pass sidebands around the line frequency in the stator current), a 1X trend beating at PPF under load, a thermal image of the rotor",
            ),
            (None, Some(why)) => Outcome::NotAssessed(why),
            (None, None) => Outcome::NotAssessed(NO_MOTOR.into()),
        }
    }
}

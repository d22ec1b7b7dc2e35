//! Gear faults (Randall 1982, "A new method of modeling gear faults", J. Mech. Des.; Adams ch.
//! 9): the gear mesh frequency (GMF = teeth × shaft speed) is always present; wear, eccentricity
//! or a damaged tooth modulate it, giving sidebands spaced by the speed of the faulty gear's
//! shaft, and harmonics of GMF.
//!
//! Primary: sidebands at ± the two shaft speeds (k = 1 … 3) around GMF: their number (ramp 2 →
//! 6) times the largest sideband/GMF ratio (log ramp 0.1 → 0.5); or GMF grown since the
//! baseline (log ramp 1.5 → 3) — times the significance of the level. Support: sidebands on
//! both sides, 2×GMF present. Not assessed without `[[gears]]`.

use super::{Evidence, Outcome, Rule, Scorer, keep_best, ramp, ramp_log, significance};
use crate::features::Line;

/// The gear rule.
#[derive(Debug, Clone, Copy)]
pub struct Gear;

impl Rule for Gear {
    fn fault(&self) -> &'static str {
        "gear"
    }

    fn evaluate(&self, e: &Evidence) -> Outcome {
        if e.machine.gears.is_empty() {
            return Outcome::NotAssessed(
                "no gears in the case ([[gears]] with teeth and mating_teeth)".into(),
            );
        }
        let mut best: Option<Scorer> = None;
        for p in e.points {
            let f = p.now();
            for g in &e.machine.gears {
                let gmf_label = format!("GMF {g}");
                let Some(gmf) = f.component(&gmf_label) else {
                    continue;
                };
                let mut s = Scorer::new("gear");
                s.point(&p.name);
                if !gmf.present() {
                    s.primary(
                        0.0,
                        format!(
                            "{}: no distinct gear-mesh line at {:.1} Hz ({})",
                            p.name, gmf.expected_hz, g
                        ),
                    );
                    continue;
                }
                let sb: Vec<_> = f
                    .components
                    .iter()
                    .filter(|l| l.label.starts_with(&format!("{gmf_label} ")))
                    .collect();
                // one spectral line counts once: with mate/shaft speed ratios near 3 the ±3×mate
                // candidates fall on the ±1X lines (QA: "6 of 12" for 4 sidebands)
                let mut present: Vec<&&Line> = Vec::new();
                for l in sb.iter().filter(|l| l.present()) {
                    if !present
                        .iter()
                        .any(|q| (q.frequency_hz - l.frequency_hz).abs() <= 1e-9 * l.frequency_hz)
                    {
                        present.push(l);
                    }
                }
                let max_ratio = present
                    .iter()
                    .map(|l| l.amplitude / gmf.amplitude)
                    .fold(0.0, f64::max);
                let st = ramp(present.len() as f64, 2.0, 6.0) * ramp_log(max_ratio, 0.1, 0.5);
                s.primary(st, format!(
                    "{}: GMF {} at {:.1} Hz {:.3} {}; {} of {} sidebands present, the largest {:.0} % of GMF",
                    p.name, g, gmf.frequency_hz, gmf.amplitude, f.units, present.len(), sb.len(), max_ratio * 100.0
                ));
                if let Some(b) = p.baseline.map(|k| &p.records[k])
                    && let Some(g0) = b.component(&gmf_label)
                {
                    let r = gmf.amplitude / g0.amplitude.max(1e-30);
                    if r >= 1.5 {
                        let grown = ramp_log(r, 1.5, 3.0);
                        if grown > s.confidence() {
                            s.primary(
                                grown,
                                format!("{}: GMF {} grew ×{r:.1} since the baseline", p.name, g),
                            );
                        } else {
                            s.support(
                                0.3,
                                format!("{}: GMF grew ×{r:.1} since the baseline", p.name),
                            );
                        }
                    }
                }
                let lower = present.iter().any(|l| l.frequency_hz < gmf.frequency_hz);
                let upper = present.iter().any(|l| l.frequency_hz > gmf.frequency_hz);
                if lower && upper {
                    s.support(0.2, "sidebands on both sides of GMF (modulation)".into());
                }
                if let Some(h2) = f.component(&format!("2xGMF {g}")).filter(|l| l.present()) {
                    s.support(0.1, format!("2×GMF present ({:.1}× floor)", h2.prominence));
                }
                significance(&mut s, p);
                keep_best(&mut best, s);
            }
        }
        match best {
            Some(s) => s.finish("Time-synchronous averages of each shaft locate the gear; the cepstrum at the shaft periods confirms the sideband families; oil debris analysis and a tooth-contact inspection"),
            None => Outcome::NotAssessed("no gear-mesh line could be looked for at the points (sample rate too low?)".into()),
        }
    }
}

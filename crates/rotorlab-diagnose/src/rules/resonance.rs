//! Resonance (Adams ch. 9; ch. 1 for the single-degree-of-freedom picture): the running speed
//! (or a harmonic) near a natural frequency of the rotor or its support amplifies a small
//! excitation; the response is strongly directional, horizontal and vertical move in or out of
//! phase, and over a speed change the amplitude peaks while the phase shifts by about 90°.
//!
//! Primary: a known natural frequency within 15 % of 1X or 2X (strength 1 − separation/15 %), or
//! over a speed set a 1X amplitude peak inside the set of at least 1.2× the larger end of the
//! set (graded to 2×: c from 0 to 1; strength 0.6 + 0.4c with a phase shift ≥ 60° across it,
//! 0.4c with less, 0.6c without phases) — times the significance of the level. Support: a directional response
//! (V/H ≥ 3 or ≤ ⅓), H–V phase near 0° or 180°. Not assessed without natural frequencies or a
//! speed set.

use super::{Evidence, Outcome, Rule, Scorer, fold_deg, significance};

/// A 1X peak inside a speed set counts from this multiple of the larger end of the set.
pub const MIN_PEAK_RATIO: f64 = 1.2;
/// … and fully from this one.
pub const FULL_PEAK_RATIO: f64 = 2.0;

/// The resonance rule.
#[derive(Debug, Clone, Copy)]
pub struct Resonance;

impl Rule for Resonance {
    fn fault(&self) -> &'static str {
        "resonance"
    }

    fn evaluate(&self, e: &Evidence) -> Outcome {
        let sets: Vec<_> = e
            .relations
            .speed_sets
            .iter()
            .filter(|s| s.1.len() >= 3)
            .collect();
        if e.machine.natural_frequencies_hz.is_empty() && sets.is_empty() {
            return Outcome::NotAssessed("needs natural frequencies (bump test or model: machine.natural_frequencies) or records over a speed range".into());
        }
        let radial = e.radial_by_1x();
        let Some(p) = radial.first() else {
            return Outcome::NotAssessed("no radial measurement point".into());
        };
        let f = p.now();
        let fr = f.speed_rpm / 60.0;
        let mut s = Scorer::new("resonance");
        s.point(&p.name);
        // known natural frequencies against 1X and 2X
        let mut best = (0.0, String::new());
        for fnat in &e.machine.natural_frequencies_hz {
            for n in [1.0, 2.0] {
                let sep = (n * fr - fnat).abs() / fnat;
                let present = f.order(n).is_some_and(|l| l.present());
                let st = if present {
                    (1.0 - sep / 0.15).max(0.0) * if n == 1.0 { 1.0 } else { 0.7 }
                } else {
                    0.0
                };
                if st > best.0 || best.1.is_empty() {
                    best = (
                        st,
                        format!(
                            "{}: {}X = {:.2} Hz is {:.1} % from the natural frequency {fnat:.2} Hz",
                            p.name,
                            n,
                            n * fr,
                            sep * 100.0
                        ),
                    );
                }
            }
        }
        // a peak over the speed set
        for (pt, v) in &sets {
            let k = v
                .iter()
                .enumerate()
                .max_by(|a, b| a.1.1.total_cmp(&b.1.1))
                .map(|x| x.0)
                .unwrap_or(0);
            if k == 0 || k + 1 == v.len() {
                continue;
            }
            let (lo, hi) = (v[0], v[v.len() - 1]);
            let peak = v[k];
            // how clearly the 1X peaks inside the set: from 1.2× the larger end (above a
            // critical the response levels off rather than falling back, so an API-relevant
            // AF of 2.5–3.5 often leaves only 1.3–1.5×; QA) to 2× (fully)
            let ratio = peak.1 / lo.1.max(hi.1).max(1e-30);
            if ratio < MIN_PEAK_RATIO {
                continue;
            }
            let clear =
                ((ratio - MIN_PEAK_RATIO) / (FULL_PEAK_RATIO - MIN_PEAK_RATIO)).clamp(0.0, 1.0);
            let phase = match (lo.2, hi.2) {
                (Some(a), Some(b)) => Some(fold_deg(b - a)),
                _ => None,
            };
            // the phase shift through the peak is the resonance's signature
            let (st, ph) = match phase {
                Some(d) if d >= 60.0 => (
                    0.6 + 0.4 * clear,
                    format!(", phase lag shifting {d:.0}° across it"),
                ),
                Some(d) => (0.4 * clear, format!(", but the phase shifts only {d:.0}°")),
                None => (0.6 * clear, " (no phase to check the shift)".to_string()),
            };
            if st > best.0 {
                best = (
                    st,
                    format!(
                        "{pt}: 1X peaks at {:.0} rpm ({:.3}, ×{:.1} the ends of the speed set){ph}",
                        peak.0,
                        peak.1,
                        peak.1 / lo.1.max(hi.1).max(1e-30)
                    ),
                );
            }
        }
        s.primary(best.0, best.1);
        significance(&mut s, p);
        if let Some(hv) = e.relations.hv.iter().find(|h| h.location == p.location) {
            let r = hv.ratio_v_over_h;
            if !(1.0 / 3.0..=3.0).contains(&r) {
                s.support(
                    0.3,
                    format!(
                        "1X vertical/horizontal ratio {r:.2} at {}: the response is directional",
                        hv.location
                    ),
                );
            }
            if let Some(d) = hv.phase_difference_deg {
                let d = fold_deg(d);
                if !(30.0..=150.0).contains(&d) {
                    s.support(
                        0.2,
                        format!("H–V 1X phase difference {d:.0}° at {}", hv.location),
                    );
                }
            }
        }
        s.finish("Bump (impact) test at the point, or a run-up/coast-down: a resonance shows an amplitude peak with a 90° phase shift; detune by stiffening/mass change or move the speed (separation margin)")
    }
}

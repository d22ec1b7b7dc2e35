//! The text report of a [`Diagnosis`]: summary, severity table, ranked faults with their
//! evidence for and against and the next check, what was ruled out or not assessed, and the
//! features of every point.

use crate::diagnose::Diagnosis;
use std::fmt::Write as _;

fn opt(v: Option<f64>, prec: usize) -> String {
    match v {
        Some(x) if x.is_finite() => format!("{x:.prec$}"),
        _ => "-".into(),
    }
}

/// The report as text.
pub fn text(d: &Diagnosis) -> String {
    let mut s = String::new();
    let m = &d.machine;
    let _ = writeln!(s, "Diagnosis of {}", d.title);
    let mut mach = vec![format!("{:?}", m.kind).to_lowercase()];
    if let Some(p) = m.power_w {
        mach.push(format!("{:.1} kW", p / 1e3));
    }
    if let Some(n) = m.speed_rpm {
        mach.push(format!("nominal {n:.0} rpm"));
    }
    match (&m.group, &m.support) {
        (Ok(g), Ok(sp)) => mach.push(format!(
            "ISO 20816-3 group {}, {} support",
            g.number(),
            sp.name()
        )),
        _ => mach.push("ISO 20816-3 group/support not defined".into()),
    }
    let _ = writeln!(s, "machine: {}", mach.join(", "));
    for b in &d.bearings {
        let mult = b
            .multiples
            .map(|x| {
                format!(
                    ": FTF {:.4}, BPFO {:.4}, BPFI {:.4}, BSF {:.4}, 2xBSF {:.4} x shaft speed",
                    x.ftf, x.bpfo, x.bpfi, x.bsf, x.bsf2
                )
            })
            .unwrap_or_default();
        let _ = writeln!(
            s,
            "bearing {} ({}{}){mult}",
            b.name,
            format!("{:?}", b.kind).to_lowercase(),
            b.catalogue
                .as_ref()
                .map(|c| format!(", catalogue {c}"))
                .unwrap_or_default()
        );
    }
    let _ = writeln!(s, "\nsummary: {}", d.summary);

    let _ = writeln!(
        s,
        "\nSeverity (a value equal to a boundary belongs to the higher zone)"
    );
    let _ = writeln!(
        s,
        "{:<10} {:<22} {:>10} {:<10} {:<13} criterion",
        "point", "standard", "value", "units", "zone"
    );
    for a in &d.severity {
        let _ = writeln!(
            s,
            "{:<10} {:<22} {:>10} {:<10} {:<13} {}{}",
            a.point,
            a.standard,
            opt(a.value, 3),
            format!("{} {}", a.units, a.convention),
            a.zone,
            a.criterion,
            match &a.reason {
                Some(r) => format!(" — not assessed: {r}"),
                None => format!(
                    " (boundaries {})",
                    a.boundaries
                        .iter()
                        .map(|b| format!("{}", crate::severity::round_significant(*b, 6)))
                        .collect::<Vec<_>>()
                        .join("/")
                ),
            }
        );
    }
    for w in d.warnings.iter().filter(|w| w.code == "point_not_assessed") {
        let _ = writeln!(
            s,
            "{:<10} not assessed: dead channel (see Notes)",
            w.subject.as_deref().unwrap_or("")
        );
    }
    let mut eds: Vec<(&str, &str)> = d
        .severity
        .iter()
        .map(|a| (a.standard.as_str(), a.edition.as_str()))
        .collect();
    eds.sort();
    eds.dedup();
    for (st, ed) in eds {
        let _ = writeln!(s, "  {st}: {ed}");
    }

    let _ = writeln!(s, "\nFaults, by confidence");
    if d.faults.is_empty() {
        let _ = writeln!(s, "  none reported");
    }
    for (i, f) in d.faults.iter().enumerate() {
        let _ = writeln!(
            s,
            "{}. {} — {} ({:.2}){}",
            i + 1,
            f.fault,
            f.verdict,
            f.confidence,
            if f.points.is_empty() {
                String::new()
            } else {
                format!(" at {}", f.points.join(", "))
            }
        );
        for e in &f.evidence {
            let _ = writeln!(s, "   + {e}");
        }
        for e in &f.evidence_against {
            let _ = writeln!(s, "   - {e}");
        }
        let _ = writeln!(s, "   next check: {}", f.next_check);
    }
    if !d.ruled_out.is_empty() {
        let _ = writeln!(s, "\nChecked, not found:");
        for r in &d.ruled_out {
            let _ = writeln!(s, "  {} ({:.2}): {}", r.fault, r.confidence, r.reason);
        }
    }
    if !d.not_assessed.is_empty() {
        let _ = writeln!(s, "\nNot assessed:");
        for r in &d.not_assessed {
            let _ = writeln!(s, "  {}: {}", r.fault, r.reason);
        }
    }

    let _ = writeln!(s, "\nPoints");
    for p in &d.points {
        let _ = writeln!(
            s,
            "{} ({}, {}, {}); significance {}: {}",
            p.name,
            p.location,
            format!("{:?}", p.direction).to_lowercase(),
            format!("{:?}", p.sensor).to_lowercase(),
            opt(p.significance, 2),
            p.significance_note
        );
        for (k, f) in p.records.iter().enumerate() {
            let mark = if k == p.current {
                "current"
            } else if f.baseline {
                "baseline"
            } else {
                "record"
            };
            let lv = &f.levels;
            let mut lev = Vec::new();
            if let (Some(v), Some((lo, hi))) = (lv.velocity_rms_mm_s, lv.velocity_band_hz) {
                lev.push(format!(
                    "{v:.3} mm/s RMS ({}–{} Hz)",
                    crate::severity::round_significant(lo, 6),
                    crate::severity::round_significant(hi, 6)
                ));
            }
            if let Some(v) = lv.displacement_pk_pk_um {
                lev.push(format!("{v:.1} um pk-pk"));
            }
            let _ = writeln!(
                s,
                "  {} [{mark}] {:.1} rpm ({}){}{}",
                f.label,
                f.speed_rpm,
                f.speed_source,
                f.load
                    .as_ref()
                    .map(|l| format!(", load {l}"))
                    .unwrap_or_default(),
                if lev.is_empty() {
                    String::new()
                } else {
                    format!(": {}", lev.join(", "))
                }
            );
            let lines: Vec<String> = f
                .orders
                .iter()
                .filter(|l| l.present())
                .map(|l| format!("{} {:.3}", l.label, l.amplitude))
                .collect();
            let _ = writeln!(
                s,
                "    lines ({} {}): {}",
                f.units,
                f.amplitude_convention,
                if lines.is_empty() {
                    "none above the floor".into()
                } else {
                    lines.join(", ")
                }
            );
            if !f.subsynchronous.is_empty() {
                let sub: Vec<String> = f
                    .subsynchronous
                    .iter()
                    .take(3)
                    .map(|c| {
                        format!(
                            "{:.2} Hz = {:.3}X ({:.3})",
                            c.frequency_hz, c.ratio, c.amplitude
                        )
                    })
                    .collect();
                let _ = writeln!(s, "    subsynchronous: {}", sub.join(", "));
            }
            for v in &f.vectors {
                let _ = writeln!(
                    s,
                    "    {}X vector: {:.3} {} {} at {:.1} deg lag ({}), scatter {:.1} deg",
                    v.order,
                    v.amplitude,
                    f.units,
                    f.amplitude_convention,
                    v.phase_lag_deg,
                    if v.referenced {
                        "keyphasor"
                    } else {
                        "from the record start"
                    },
                    v.scatter_deg
                );
            }
            if let Some(e) = &f.envelope {
                let l: Vec<String> = e
                    .lines
                    .iter()
                    .map(|x| {
                        format!(
                            "{} {:.2} Hz {:.1}x",
                            x.name, x.fundamental.frequency_hz, x.fundamental.prominence
                        )
                    })
                    .collect();
                let _ = writeln!(
                    s,
                    "    envelope ({:.0}–{:.0} Hz, kurtosis {:.2}): {}",
                    e.band_hz.0,
                    e.band_hz.1,
                    e.band_kurtosis,
                    l.join(", ")
                );
            }
        }
    }
    if !d.warnings.is_empty() {
        let _ = writeln!(s, "\nNotes:");
        for w in &d.warnings {
            let _ = writeln!(s, "  {}", w.message);
        }
    }
    s
}

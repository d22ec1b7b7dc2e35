//! The healthy verdict, decided after every fault rule: a machine is called healthy only when
//! no fault reaches [`HEALTHY_MAX`] and no point is in zone C/D or above a limit. Its
//! confidence is 1 − (the strongest fault's confidence), lowered when the severity could not be
//! assessed (× 0.8) or the levels are unknown (× 0.75), and at most 0.5 when a record's 1X was
//! not found near the given speed (`speed_not_confirmed`). When the severity is alarming but no rule
//! explains it, the finding is `unidentified` instead.

use super::{Evidence, Finding, HEALTHY_MAX, verdict};

/// Cap of the healthy confidence when a record's 1X was not found near the given speed
/// (warning `speed_not_confirmed`): "possible, medium confidence".
pub const UNCONFIRMED_CAP: f64 = 0.5;

/// The healthy (or unidentified) finding, if it applies.
pub fn decide(e: &Evidence, faults: &[Finding]) -> Option<Finding> {
    let strongest = faults
        .iter()
        .max_by(|a, b| a.confidence.total_cmp(&b.confidence));
    let m = strongest.map(|f| f.confidence).unwrap_or(0.0);
    if m >= HEALTHY_MAX {
        return None;
    }
    let alarming: Vec<_> = e.severity.iter().filter(|a| a.is_alarming()).collect();
    let assessed: Vec<_> = e.severity.iter().filter(|a| a.rank.is_some()).collect();
    let mut evidence = vec![match strongest {
        Some(f) => format!(
            "no fault rule reaches {HEALTHY_MAX:.2} (strongest: {} at {:.2})",
            f.fault, f.confidence
        ),
        None => format!("no fault rule reaches {HEALTHY_MAX:.2}"),
    }];
    let mut against = Vec::new();
    if !alarming.is_empty() {
        let what: Vec<String> = alarming
            .iter()
            .map(|a| {
                format!(
                    "{}: {} zone {} ({:.3} {})",
                    a.point,
                    a.standard,
                    a.zone,
                    a.value.unwrap_or(f64::NAN),
                    a.units
                )
            })
            .collect();
        return Some(Finding {
            fault: "unidentified".into(),
            confidence: 0.5,
            verdict: verdict(0.5).into(),
            evidence: vec![format!(
                "the vibration is high ({}) but no fault pattern matches",
                what.join("; ")
            )],
            evidence_against: evidence,
            next_check: "Measure more points and directions (axial, both sides of the coupling), a phase reference and a speed change; check for sources the case does not describe (gears, blades, electrical, structure)".into(),
            points: alarming.iter().map(|a| a.point.clone()).collect(),
            primary: String::new(),
        });
    }
    let mut q = 1.0;
    for a in &assessed {
        evidence.push(format!(
            "{}: {} zone {} ({:.3} {} {})",
            a.point,
            a.standard,
            a.zone,
            a.value.unwrap_or(f64::NAN),
            a.units,
            a.convention
        ));
    }
    if assessed.is_empty() {
        q *= 0.8;
        let why: Vec<String> = e.severity.iter().filter_map(|a| a.reason.clone()).collect();
        against.push(format!(
            "the severity could not be assessed against a standard{}",
            if why.is_empty() {
                String::new()
            } else {
                format!(" ({})", why.join("; "))
            }
        ));
    }
    if e.points.iter().any(|p| p.significance.is_none()) {
        q *= 0.75;
        against.push("the vibration levels are not known at every point (channel units)".into());
    }
    let mut c = ((1.0 - m) * q * 1000.0).round() / 1000.0;
    // a record whose 1X was not found near the given speed: the nX lines the rules looked at
    // may not be the shaft's, so "no fault" is not shown
    let unconfirmed: Vec<&str> = e
        .points
        .iter()
        .filter(|p| {
            p.now()
                .warnings
                .iter()
                .any(|w| w.code == "speed_not_confirmed")
        })
        .map(|p| p.name.as_str())
        .collect();
    if !unconfirmed.is_empty() && c > UNCONFIRMED_CAP {
        c = UNCONFIRMED_CAP;
        against.push(format!(
            "no 1X line near the given speed at {} (speed_not_confirmed): the shaft lines may have been looked for at the wrong frequencies; at most {UNCONFIRMED_CAP:.2}",
            unconfirmed.join(", ")
        ));
    }
    Some(Finding {
        fault: "healthy".into(),
        confidence: c,
        verdict: if c >= super::LIKELY {
            "likely".into()
        } else {
            verdict(c).into()
        },
        evidence,
        evidence_against: against,
        next_check: "Keep this record as the baseline for trending (same points, speed and load)"
            .into(),
        points: e.points.iter().map(|p| p.name.clone()).collect(),
        primary: String::new(),
    })
}

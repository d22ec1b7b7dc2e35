//! Issue acceptance: synthetic signatures, one per fault rule and one healthy machine, each built
//! from the textbook description of the fault (Adams, *Rotating Machinery Vibration*, ch. 9,
//! unless stated). Each must rank its own fault first; the healthy machine must report no fault
//! at all. The signals are written as CSV files with a case file and go through the whole
//! library: reading, features, severity, relations, rules.
//!
//! The amplitudes are those of a machine with a clear case of the fault (zone B–D levels); the
//! signals carry white noise, so the lines have a real noise floor.

mod synthetic;
use rotorlab_diagnose::case::Case;
use rotorlab_diagnose::diagnose::{Diagnosis, diagnose_case};
use synthetic::*;

fn run(d: &std::path::Path, case: &str) -> Diagnosis {
    let p = d.join("case.toml");
    std::fs::write(&p, case).unwrap();
    let c = Case::read(&p, None).unwrap_or_else(|e| panic!("{e}"));
    diagnose_case(&c).unwrap_or_else(|e| panic!("{e}"))
}

fn ranks_first(d: &Diagnosis, fault: &str) {
    let list: Vec<String> = d
        .faults
        .iter()
        .map(|f| format!("{} {:.2}", f.fault, f.confidence))
        .collect();
    assert_eq!(
        d.faults.first().map(|f| f.fault.as_str()),
        Some(fault),
        "expected {fault} first, got {list:?}\n{:#?}",
        d.faults
    );
    eprintln!("RANK {fault}: {list:?}");
    let top = &d.faults[0];
    assert!(
        top.confidence >= 0.4,
        "{fault}: confidence {} too low: {list:?}",
        top.confidence
    );
    assert!(
        !top.evidence.is_empty()
            && top
                .evidence
                .iter()
                .any(|e| e.chars().any(|c| c.is_ascii_digit()))
    );
    assert!(!top.next_check.is_empty());
    if d.faults.len() > 1 {
        assert!(
            d.faults[1].confidence < top.confidence,
            "{fault}: a tie with {}: {list:?}",
            d.faults[1].fault
        );
    }
}

const MOTOR: &str = r#"
[machine]
name = "motor-pump set"
type = "pump"
power = "110 kW"
speed = "1480 rpm"
support = "rigid"
"#;

/// Healthy: small 1X (0.6/0.5 mm/s RMS, H–V 90°), 2X 0.1, noise — zone A of ISO 20816-3
/// group 2 rigid (< 1.4 mm/s). No fault may be reported; healthy is first and alone.
#[test]
fn healthy_machine_reports_no_fault() {
    let d = dir("healthy");
    let f = record(
        &d,
        "h.csv",
        5000.0,
        16.0,
        1480.0,
        &[
            ch(
                "H",
                "mm/s",
                vec![ord(1.0, 0.6, 30.0), ord(2.0, 0.1, 10.0)],
                0.15,
            ),
            ch(
                "V",
                "mm/s",
                vec![ord(1.0, 0.5, 120.0), ord(2.0, 0.08, 50.0)],
                0.15,
            ),
            ch("A", "mm/s", vec![ord(1.0, 0.2, 0.0)], 0.15),
        ],
        false,
        1,
    );
    let r = run(
        &d,
        &format!(
            r#"{MOTOR}
[[points]]
name = "DE-H"
location = "pump DE"
direction = "horizontal"
sensor = "velocity"
signal = "{f}:H"
speed = "1480 rpm"
[[points]]
name = "DE-V"
location = "pump DE"
direction = "vertical"
sensor = "velocity"
signal = "{f}:V"
speed = "1480 rpm"
[[points]]
name = "DE-A"
location = "pump DE"
direction = "axial"
sensor = "velocity"
signal = "{f}:A"
speed = "1480 rpm"
"#
        ),
    );
    let names: Vec<&str> = r.faults.iter().map(|f| f.fault.as_str()).collect();
    assert_eq!(names, ["healthy"], "{:#?}", r.faults);
    assert!(r.faults[0].confidence >= 0.7);
    let z: Vec<&str> = r
        .severity
        .iter()
        .filter(|a| a.standard == "ISO 20816-3")
        .map(|a| a.zone.as_str())
        .collect();
    assert_eq!(z, ["A", "A", "A"]);
}

/// QA A6: the healthy machine above with the speed given 6 % high (1569 rpm for 1480): no 1X
/// within ±3 % (`speed_not_confirmed`), so "healthy" is at most 0.5 ("possible, medium
/// confidence") and says why; it read "healthy (likely)" at full weight before.
#[test]
fn healthy_capped_when_the_speed_is_not_confirmed() {
    let d = dir("healthy_unconfirmed");
    let f = record(
        &d,
        "h.csv",
        5000.0,
        16.0,
        1480.0,
        &[ch(
            "H",
            "mm/s",
            vec![ord(1.0, 0.6, 30.0), ord(2.0, 0.1, 10.0)],
            0.15,
        )],
        false,
        1,
    );
    let r = run(
        &d,
        &format!(
            r#"{MOTOR}
[[points]]
name = "DE-H"
location = "pump DE"
direction = "horizontal"
sensor = "velocity"
signal = "{f}:H"
speed = "1569 rpm"
"#
        ),
    );
    let h = &r.faults[0];
    assert_eq!(h.fault, "healthy", "{:#?}", r.faults);
    assert!(h.confidence <= 0.5, "{h:#?}");
    assert!(
        h.evidence_against
            .iter()
            .any(|e| e.contains("speed_not_confirmed")),
        "{h:#?}"
    );
}

/// Unbalance: dominant steady 1X (4.0 mm/s RMS H, 3.4 V, H–V phase difference 90°), 2X 8 %
/// of 1X, axial 1X 15 % of radial.
#[test]
fn unbalance_signature() {
    let d = dir("unbalance");
    let f = record(
        &d,
        "u.csv",
        5000.0,
        16.0,
        1480.0,
        &[
            ch(
                "H",
                "mm/s",
                vec![ord(1.0, 4.0, 30.0), ord(2.0, 0.3, 10.0)],
                0.15,
            ),
            ch(
                "V",
                "mm/s",
                vec![ord(1.0, 3.4, 120.0), ord(2.0, 0.25, 50.0)],
                0.15,
            ),
            ch("A", "mm/s", vec![ord(1.0, 0.6, 0.0)], 0.15),
        ],
        false,
        2,
    );
    let r = run(
        &d,
        &format!(
            r#"{MOTOR}
[[points]]
name = "DE-H"
location = "pump DE"
direction = "horizontal"
sensor = "velocity"
signal = "{f}:H"
speed = "1480 rpm"
[[points]]
name = "DE-V"
location = "pump DE"
direction = "vertical"
sensor = "velocity"
signal = "{f}:V"
speed = "1480 rpm"
[[points]]
name = "DE-A"
location = "pump DE"
direction = "axial"
sensor = "velocity"
signal = "{f}:A"
speed = "1480 rpm"
"#
        ),
    );
    ranks_first(&r, "unbalance");
    let hv = &r.relations.hv[0];
    assert!(
        (hv.phase_difference_deg.unwrap() - 90.0).abs() < 3.0,
        "{hv:?}"
    );
}

/// Misalignment (Adams ch. 9; Piotrowski): radial 2X 90 % of 1X, axial 1X 80 % of radial,
/// axial phases 180° apart across the coupling.
#[test]
fn misalignment_signature() {
    let d = dir("misalignment");
    let f = record(
        &d,
        "m.csv",
        5000.0,
        16.0,
        1480.0,
        &[
            ch(
                "MH",
                "mm/s",
                vec![ord(1.0, 2.0, 20.0), ord(2.0, 1.8, 70.0)],
                0.15,
            ),
            ch(
                "MA",
                "mm/s",
                vec![ord(1.0, 1.6, 40.0), ord(2.0, 0.5, 0.0)],
                0.15,
            ),
            ch(
                "PH",
                "mm/s",
                vec![ord(1.0, 1.8, 60.0), ord(2.0, 1.6, 250.0)],
                0.15,
            ),
            ch(
                "PA",
                "mm/s",
                vec![ord(1.0, 1.5, 220.0), ord(2.0, 0.4, 0.0)],
                0.15,
            ),
        ],
        false,
        3,
    );
    let r = run(
        &d,
        &format!(
            r#"{MOTOR}
[[couplings]]
points = ["M-DE-A", "P-DE-A"]
[[points]]
name = "M-DE-H"
location = "motor DE"
direction = "horizontal"
sensor = "velocity"
signal = "{f}:MH"
speed = "1480 rpm"
[[points]]
name = "M-DE-A"
location = "motor DE"
direction = "axial"
sensor = "velocity"
signal = "{f}:MA"
speed = "1480 rpm"
[[points]]
name = "P-DE-H"
location = "pump DE"
direction = "horizontal"
sensor = "velocity"
signal = "{f}:PH"
speed = "1480 rpm"
[[points]]
name = "P-DE-A"
location = "pump DE"
direction = "axial"
sensor = "velocity"
signal = "{f}:PA"
speed = "1480 rpm"
"#
        ),
    );
    ranks_first(&r, "misalignment");
    let c = &r.relations.couplings[0];
    assert!(
        (c.phase_difference_deg.unwrap() - 180.0).abs() < 3.0,
        "{c:?}"
    );
}

const TURBO_PLAIN: &str = r#"
[machine]
name = "steam turbine driven generator"
type = "generator"
power = "5 MW"
support = "rigid"
[[bearings]]
name = "journal"
type = "plain"
"#;

fn prox_case(head: &str, recs: &[(String, f64, Option<&str>, bool)]) -> String {
    let mut s = head.to_string();
    for (ax, dir) in [("x", "horizontal"), ("y", "vertical")] {
        write_point(&mut s, &format!("B1-{ax}"), "bearing 1", dir, "proximity");
        for (file, rpm, load, kp) in recs {
            s += &format!("[[points.records]]\nsignal = \"{file}:{ax}\"\nspeed = \"{rpm} rpm\"\n");
            if let Some(l) = load {
                s += &format!("load = \"{l}\"\n");
            }
            if *kp {
                s += &format!("keyphasor = \"{file}:kp\"\n");
            }
        }
    }
    s
}

fn write_point(s: &mut String, name: &str, loc: &str, dir: &str, sensor: &str) {
    *s += &format!(
        "[[points]]\nname = \"{name}\"\nlocation = \"{loc}\"\ndirection = \"{dir}\"\nsensor = \"{sensor}\"\n"
    );
}

/// A forward circular whirl: x = A cos(nθ − φ), y = A sin(nθ − φ) as two tones.
fn forward(order: f64, pk: f64, lag: f64) -> (Tone, Tone) {
    (ord_pk(order, pk, lag), ord_pk(order, pk, lag + 90.0))
}

/// Oil whirl (Adams ch. 9): forward subsynchronous whirl at 0.46X, 80 % of 1X, on plain
/// bearings; over 3000, 3300 and 3600 rpm the ratio stays 0.46 (it follows the speed).
#[test]
fn oil_whirl_signature() {
    let d = dir("whirl");
    let mut recs = Vec::new();
    for (k, rpm) in [3000.0, 3300.0, 3600.0].iter().enumerate() {
        let (x1, y1) = forward(1.0, 12.0, 30.0);
        let (xw, yw) = forward(0.46, 10.0, 0.0);
        let f = record(
            &d,
            &format!("w{k}.csv"),
            4000.0,
            12.0,
            *rpm,
            &[
                ch("x", "um", vec![x1, xw], 0.5),
                ch("y", "um", vec![y1, yw], 0.5),
            ],
            false,
            10 + k as u64,
        );
        recs.push((f, *rpm, None, false));
    }
    let r = run(&d, &prox_case(TURBO_PLAIN, &recs));
    ranks_first(&r, "oil_whirl");
    assert_eq!(r.relations.tracking[0].behaviour, "tracks_speed");
}

/// Oil whip (Adams ch. 9): above twice the first critical (25 Hz, known), the whirl locks to
/// 25 Hz at 3600, 4200 and 4800 rpm with 1.3 × the 1X amplitude.
#[test]
fn oil_whip_signature() {
    let d = dir("whip");
    let mut recs = Vec::new();
    for (k, rpm) in [3600.0, 4200.0, 4800.0].iter().enumerate() {
        let (x1, y1) = forward(1.0, 10.0, 30.0);
        let xw = fixed(25.0, 13.0, 0.0);
        let yw = fixed(25.0, 13.0, 90.0);
        let f = record(
            &d,
            &format!("p{k}.csv"),
            4000.0,
            12.0,
            *rpm,
            &[
                ch("x", "um", vec![x1, xw], 0.5),
                ch("y", "um", vec![y1, yw], 0.5),
            ],
            false,
            20 + k as u64,
        );
        recs.push((f, *rpm, None, false));
    }
    let head = TURBO_PLAIN.replace(
        "support = \"rigid\"",
        "support = \"rigid\"\nnatural_frequencies = [\"25 Hz\"]",
    );
    let r = run(&d, &prox_case(&head, &recs));
    ranks_first(&r, "oil_whip");
    assert_eq!(r.relations.tracking[0].behaviour, "fixed_frequency");
}

/// Aerodynamic whirl (Adams ch. 9, steam whirl; API 617): a compressor on tilting pads at
/// 11 000 rpm; a subsynchronous component at the first natural frequency 62 Hz that grows with
/// the load (50 %, 75 %, 100 %: 3, 8, 18 µm 0-pk against a 1X of 20 µm).
#[test]
fn aerodynamic_whirl_signature() {
    let d = dir("aero");
    let mut recs = Vec::new();
    for (k, (load, a)) in [("50 %", 3.0), ("75 %", 8.0), ("100 %", 18.0)]
        .iter()
        .enumerate()
    {
        let (x1, y1) = forward(1.0, 20.0, 30.0);
        let f = record(
            &d,
            &format!("a{k}.csv"),
            8000.0,
            8.0,
            11000.0,
            &[
                ch("x", "um", vec![x1, fixed(62.0, *a, 0.0)], 0.5),
                ch("y", "um", vec![y1, fixed(62.0, *a, 90.0)], 0.5),
            ],
            false,
            30 + k as u64,
        );
        recs.push((f, 11000.0, Some(*load), false));
    }
    let head = r#"
[machine]
name = "process gas compressor"
type = "compressor"
power = "8 MW"
support = "rigid"
natural_frequencies = ["62 Hz"]
[[bearings]]
name = "journal"
type = "tilting_pad"
"#;
    let r = run(&d, &prox_case(head, &recs));
    ranks_first(&r, "aerodynamic_whirl");
}

/// Rub (Muszynska 1989; Adams ch. 9): 1X (100 µm pk-pk, zone B at 3000 rpm) with a subharmonic
/// at exactly ½X (30 % of 1X) and its multiple 1.5X, the orbit cut off on one side (x clipped at half the 1X amplitude).
#[test]
fn rub_signature() {
    let d = dir("rub");
    let (x1, y1) = forward(1.0, 50.0, 0.0);
    let (xh, yh) = forward(0.5, 15.0, 0.0);
    let (x3, y3) = forward(1.5, 5.0, 0.0);
    let mut cx = ch("x", "um", vec![x1, xh, x3], 0.4);
    cx.clip_above = Some(25.0);
    cx.jitter_deg = 8.0;
    let mut cy = ch("y", "um", vec![y1, yh, y3], 0.4);
    cy.jitter_deg = 8.0;
    let f = record(&d, "r.csv", 4000.0, 12.0, 3000.0, &[cx, cy], false, 40);
    let r = run(&d, &prox_case(TURBO_PLAIN, &[(f, 3000.0, None, false)]));
    ranks_first(&r, "rub");
    assert!(
        r.relations.orbits[0].truncation < 0.8,
        "{:?}",
        r.relations.orbits
    );
}

/// Mechanical looseness (Mitchell; Adams ch. 9): vertical 1X 2.0 mm/s RMS with harmonics to 9X
/// (1.2 … 0.4 mm/s) and half-harmonics, horizontal 1X 0.7 (V/H ≈ 3), a wandering phase.
#[test]
fn looseness_signature() {
    let d = dir("looseness");
    let mut v: Vec<Tone> = vec![ord(1.0, 2.0, 0.0), ord(1.5, 0.3, 0.0), ord(2.5, 0.25, 0.0)];
    for (k, a) in [1.2, 1.0, 0.9, 0.8, 0.7, 0.6, 0.5, 0.4].iter().enumerate() {
        v.push(ord((k + 2) as f64, *a, 37.0 * k as f64));
    }
    let mut cv = ch("V", "mm/s", v, 0.15);
    cv.jitter_deg = 40.0;
    let mut chh = ch(
        "H",
        "mm/s",
        vec![ord(1.0, 0.7, 80.0), ord(2.0, 0.2, 0.0)],
        0.15,
    );
    chh.jitter_deg = 40.0;
    let f = record(&d, "l.csv", 5000.0, 16.0, 1480.0, &[chh, cv], false, 50);
    let r = run(
        &d,
        &format!(
            r#"{MOTOR}
[[points]]
name = "DE-H"
location = "pump DE"
direction = "horizontal"
sensor = "velocity"
signal = "{f}:H"
speed = "1480 rpm"
[[points]]
name = "DE-V"
location = "pump DE"
direction = "vertical"
sensor = "velocity"
signal = "{f}:V"
speed = "1480 rpm"
"#
        ),
    );
    ranks_first(&r, "looseness");
}

/// Cracked shaft (Adams ch. 9; Bently & Hatch): against a baseline at the same 3000 rpm the 2X
/// grew ×4.7 (3 → 14 µm 0-pk) and the 1X vector moved (30 µm at 40° → 38 µm at 65°); phases
/// from a keyphasor.
#[test]
fn crack_signature() {
    let d = dir("crack");
    let mk = |name: &str, a1: f64, p1: f64, a2: f64, seed| {
        let (x1, y1) = forward(1.0, a1, p1);
        let (x2, y2) = forward(2.0, a2, 10.0);
        record(
            &d,
            name,
            4000.0,
            10.0,
            3000.0,
            &[
                ch("x", "um", vec![x1, x2], 0.4),
                ch("y", "um", vec![y1, y2], 0.4),
            ],
            true,
            seed,
        )
    };
    let b = mk("base.csv", 30.0, 40.0, 3.0, 60);
    let n = mk("now.csv", 38.0, 65.0, 14.0, 61);
    let mut s = TURBO_PLAIN.to_string();
    for (ax, dirn) in [("x", "horizontal"), ("y", "vertical")] {
        write_point(&mut s, &format!("B1-{ax}"), "bearing 1", dirn, "proximity");
        s += &format!(
            "[[points.records]]\nsignal = \"{b}:{ax}\"\nspeed = \"3000 rpm\"\nkeyphasor = \"{b}:kp\"\nbaseline = true\n"
        );
        s += &format!(
            "[[points.records]]\nsignal = \"{n}:{ax}\"\nspeed = \"3000 rpm\"\nkeyphasor = \"{n}:kp\"\n"
        );
    }
    let r = run(&d, &s);
    ranks_first(&r, "crack");
    let bc = &r.relations.baseline[0];
    assert!((bc.two_x_ratio - 14.0 / 3.0).abs() < 0.2, "{bc:?}");
    assert!(
        (bc.one_x_phase_change_deg.unwrap() - 25.0).abs() < 2.0,
        "{bc:?}"
    );
}

/// Resonance (Adams ch. 1 and 9): running at 1470 rpm (24.5 Hz), 2 % below a known support
/// natural frequency of 25 Hz; the response is directional (H 6.0, V 1.2 mm/s RMS) with H and V
/// in phase.
#[test]
fn resonance_signature() {
    let d = dir("resonance");
    let f = record(
        &d,
        "s.csv",
        5000.0,
        16.0,
        1470.0,
        &[
            ch(
                "H",
                "mm/s",
                vec![ord(1.0, 6.0, 30.0), ord(2.0, 0.2, 0.0)],
                0.15,
            ),
            ch(
                "V",
                "mm/s",
                vec![ord(1.0, 1.2, 35.0), ord(2.0, 0.1, 0.0)],
                0.15,
            ),
        ],
        false,
        70,
    );
    let r = run(
        &d,
        &format!(
            r#"{}
[[points]]
name = "DE-H"
location = "pump DE"
direction = "horizontal"
sensor = "velocity"
signal = "{f}:H"
speed = "1470 rpm"
[[points]]
name = "DE-V"
location = "pump DE"
direction = "vertical"
sensor = "velocity"
signal = "{f}:V"
speed = "1470 rpm"
"#,
            MOTOR.replace(
                "support = \"rigid\"",
                "support = \"flexible\"\nnatural_frequencies = [\"25 Hz\"]"
            )
        ),
    );
    ranks_first(&r, "resonance");
}

fn bearing_case(d: &std::path::Path, f: &str) -> Diagnosis {
    bearing_case_at(d, f, "1797 rpm")
}

fn bearing_case_at(d: &std::path::Path, f: &str, speed: &str) -> Diagnosis {
    run(
        d,
        &format!(
            r#"
[machine]
name = "fan motor"
type = "motor"
power = "22 kW"
support = "rigid"
[[bearings]]
name = "DE"
catalogue = "6205"
[[points]]
name = "DE-V"
direction = "vertical"
sensor = "accelerometer"
signal = "{f}:acc"
speed = "{speed}"
"#
        ),
    )
}

/// Accelerometer record (g) of a 6205 at 1797 rpm with impacts of a localised defect.
fn bearing_record(
    d: &std::path::Path,
    rate_mult: f64,
    mod_depth: f64,
    mod_mult: f64,
    seed: u64,
) -> String {
    let fs = 20_000.0;
    let secs = 8.0;
    let fr = 1797.0 / 60.0;
    let n = (fs * secs) as usize;
    let imp = impacts(
        fs,
        n,
        rate_mult * fr,
        3500.0,
        0.8,
        mod_depth,
        mod_mult * fr,
        seed,
    );
    let mut c = ch(
        "acc",
        "g",
        vec![ord(1.0, 0.02, 0.0), ord(2.0, 0.01, 0.0)],
        0.05,
    );
    c.extra = Some(imp);
    record(d, "b.csv", fs, secs, 1797.0, &[c], false, seed + 1)
}

/// Outer-race defect (Randall & Antoni 2011): impacts at BPFO = 3.5848X exciting a 3.5 kHz
/// resonance, no modulation (the defect is fixed in the load zone).
#[test]
fn bearing_outer_race_signature() {
    let d = dir("outer");
    let f = bearing_record(&d, 3.5848, 0.0, 1.0, 80);
    ranks_first(&bearing_case(&d, &f), "bearing_outer_race");
}

/// The outer-race record of a shaft at 1797 rpm diagnosed with a nameplate speed of 1750 rpm
/// (−2.6 %): at the given speed BPFO would be looked for at 104.6 Hz, 2.7 % below the impacts'
/// 107.4 Hz and outside the 1 % slip tolerance. The record is analysed again at the measured 1X
/// (`speed_source` = `measured_1x`, the warning `speed_mismatch` kept), and the fault is found
/// with BPFO within 1 % of 3.5848 × 29.95 Hz.
#[test]
fn bearing_found_at_the_measured_speed() {
    let d = dir("outer_mismatch");
    let f = bearing_record(&d, 3.5848, 0.0, 1.0, 80);
    let r = bearing_case_at(&d, &f, "1750 rpm");
    ranks_first(&r, "bearing_outer_race");
    let rec = &r.points[0].records[0];
    assert_eq!(rec.speed_source, "measured_1x");
    assert!(
        (rec.speed_rpm / 1797.0 - 1.0).abs() < 2e-3,
        "{}",
        rec.speed_rpm
    );
    assert!(r.warnings.iter().any(|w| w.code == "speed_mismatch"));
    assert!(!r.warnings.iter().any(|w| w.code == "speed_not_confirmed"));
    let env = rec.envelope.as_ref().unwrap();
    let bpfo = env.lines.iter().find(|l| l.name == "BPFO").unwrap();
    assert!(bpfo.fundamental.present());
    assert!(
        (bpfo.fundamental.frequency_hz / (3.5848 * 1797.0 / 60.0) - 1.0).abs() < 0.01,
        "{}",
        bpfo.fundamental.frequency_hz
    );
}

/// The outer-race record with four 40 ms Hann-windowed bursts of an 8.1 kHz tone (0.6 g, an
/// intermittent valve or electrical transient; the QA's case): the burst band is by far the
/// most impulsive (kurtosis 69 in the 625 Hz cell at 7.5–8.1 kHz; `signal kurtogram`) and its
/// envelope holds no defect line. The other impulsive cells and the whole band are demodulated
/// too and the one whose defect lines stand out most is kept (here the whole band, which holds
/// the 3.5 kHz resonance; `band_selection` = `defect_lines`); the fault is found (before:
/// "unbalance 0.59").
#[test]
fn bearing_found_beside_an_impulsive_burst() {
    let d = dir("outer_burst");
    let fs = 20_000.0;
    let secs = 8.0;
    let fr = 1797.0 / 60.0;
    let n = (fs * secs) as usize;
    let mut x = impacts(fs, n, 3.5848 * fr, 3500.0, 0.8, 0.0, fr, 80);
    for t0 in [0.6, 2.9, 5.1, 7.3] {
        let (i0, len) = ((t0 * fs) as usize, (0.04 * fs) as usize);
        for k in 0..len {
            let w = 0.5 - 0.5 * (2.0 * std::f64::consts::PI * k as f64 / len as f64).cos();
            let t = (i0 + k) as f64 / fs;
            x[i0 + k] += 0.6 * w * (2.0 * std::f64::consts::PI * 8100.0 * t).sin();
        }
    }
    let mut c = ch(
        "acc",
        "g",
        vec![ord(1.0, 0.02, 0.0), ord(2.0, 0.01, 0.0)],
        0.05,
    );
    c.extra = Some(x);
    let f = record(&d, "b.csv", fs, secs, 1797.0, &[c], false, 81);
    let r = bearing_case(&d, &f);
    ranks_first(&r, "bearing_outer_race");
    let env = r.points[0].records[0].envelope.as_ref().unwrap();
    assert_eq!(env.band_selection, "defect_lines");
    assert!(
        env.band_hz.0 <= 3500.0 && env.band_hz.1 >= 3500.0,
        "{:?}",
        env.band_hz
    );
}

/// Inner-race defect: impacts at BPFI = 5.4152X, amplitude-modulated at 1X (depth 0.8) as the
/// defect turns through the load zone.
#[test]
fn bearing_inner_race_signature() {
    let d = dir("inner");
    let f = bearing_record(&d, 5.4152, 0.8, 1.0, 90);
    ranks_first(&bearing_case(&d, &f), "bearing_inner_race");
}

/// Ball defect: impacts at 2×BSF = 4.7134X, modulated at FTF = 0.3983X (depth 0.5) as the ball
/// is carried round by the cage.
#[test]
fn bearing_ball_signature() {
    let d = dir("ball");
    let f = bearing_record(&d, 4.7134, 0.5, 0.3983, 100);
    ranks_first(&bearing_case(&d, &f), "bearing_ball");
}

/// Cage defect: one impact per cage revolution, at FTF = 0.3983X.
#[test]
fn bearing_cage_signature() {
    let d = dir("cage");
    let f = bearing_record(&d, 0.3983, 0.0, 1.0, 110);
    ranks_first(&bearing_case(&d, &f), "bearing_cage");
}

/// Gear fault (Randall 1982): pinion of 23 teeth on the 1500 rpm shaft meshing with 67 teeth;
/// GMF 575 Hz at 2.6 mm/s RMS with sidebands at ±1, 2, 3 × 25 Hz (1.0, 0.7, 0.4) and ±1 ×
/// 8.58 Hz (0.5) — a modulated mesh.
#[test]
fn gear_signature() {
    let d = dir("gear");
    let fr = 25.0;
    let gmf = 23.0;
    let mut t = vec![ord(1.0, 1.0, 0.0), ord(gmf, 2.6, 0.0)];
    for (k, a) in [1.0, 0.7, 0.4].iter().enumerate() {
        let kk = (k + 1) as f64;
        t.push(ord(gmf - kk, *a, 10.0));
        t.push(ord(gmf + kk, *a, 20.0));
    }
    let fm = fr * 23.0 / 67.0;
    t.push(fixed(gmf * fr - fm, 0.5 * 2f64.sqrt(), 0.0));
    t.push(fixed(gmf * fr + fm, 0.5 * 2f64.sqrt(), 0.0));
    let f = record(
        &d,
        "g.csv",
        5000.0,
        16.0,
        1500.0,
        &[ch("V", "mm/s", t, 0.15)],
        false,
        120,
    );
    let r = run(
        &d,
        &format!(
            r#"
[machine]
name = "gearbox"
type = "gearbox"
power = "90 kW"
support = "rigid"
[[gears]]
name = "stage 1"
teeth = 23
mating_teeth = 67
[[points]]
name = "IN-V"
direction = "vertical"
sensor = "velocity"
signal = "{f}:V"
speed = "1500 rpm"
"#
        ),
    );
    ranks_first(&r, "gear");
    // eight distinct sideband lines: the ±3×mate candidates (575 ∓ 25.75 Hz) fall on the ±1X
    // lines (550, 600 Hz) and count once (QA: they were counted twice)
    let ev = r.faults[0].evidence.join(" | ");
    assert!(ev.contains("8 of 12 sidebands present"), "{ev}");
}

/// Vane pass (Mitchell; Adams ch. 9): a 7-vane pump at 2980 rpm whose vane-pass line (347.7 Hz,
/// 4.0 mm/s RMS) dominates 1X (1.2), with 2×BPF (1.2) and ±1X sidebands (0.6).
#[test]
fn blade_pass_signature() {
    let d = dir("vane");
    let t = vec![
        ord(1.0, 1.2, 0.0),
        ord(7.0, 4.0, 0.0),
        ord(14.0, 1.2, 0.0),
        ord(6.0, 0.6, 0.0),
        ord(8.0, 0.6, 0.0),
    ];
    let f = record(
        &d,
        "v.csv",
        5000.0,
        16.0,
        2980.0,
        &[ch("H", "mm/s", t, 0.15)],
        false,
        130,
    );
    let r = run(
        &d,
        &format!(
            r#"
[machine]
name = "boiler feed pump"
type = "pump"
power = "250 kW"
support = "rigid"
[[blades]]
name = "impeller"
count = 7
[[points]]
name = "P-H"
direction = "horizontal"
sensor = "velocity"
signal = "{f}:H"
speed = "2980 rpm"
"#
        ),
    );
    ranks_first(&r, "blade_vane_pass");
}

/// The header of a 4-pole, 50 Hz induction motor on rigid supports (group 2: 110 kW).
const INDUCTION_MOTOR: &str = r#"
[machine]
name = "induction motor"
type = "motor"
power = "110 kW"
support = "rigid"
line_frequency = "50 Hz"
poles = 4
"#;

/// Two radial velocity points at the motor drive end reading channels H and V of `f`.
fn motor_points(f: &str, rpm: f64) -> String {
    format!(
        r#"
[[points]]
name = "M-DE-H"
location = "motor DE"
direction = "horizontal"
sensor = "velocity"
signal = "{f}:H"
speed = "{rpm} rpm"
[[points]]
name = "M-DE-V"
location = "motor DE"
direction = "vertical"
sensor = "velocity"
signal = "{f}:V"
speed = "{rpm} rpm"
"#
    )
}

/// Stator/air-gap (magnetic) fault: a 4-pole motor at 1480 rpm whose 2×LF line (100 Hz,
/// 2.5 / 2.0 mm/s RMS) dominates 1X (1.0 / 0.9); 4X would be at 98.67 Hz, 1.33 Hz away, which
/// 16 s resolve.
#[test]
fn motor_electrical_signature() {
    let d = dir("motor_electrical");
    let rms = |a: f64| a * 2f64.sqrt();
    let f = record(
        &d,
        "m.csv",
        2000.0,
        16.0,
        1480.0,
        &[
            ch(
                "H",
                "mm/s",
                vec![ord(1.0, 1.0, 30.0), fixed(100.0, rms(2.5), 0.0)],
                0.15,
            ),
            ch(
                "V",
                "mm/s",
                vec![ord(1.0, 0.9, 120.0), fixed(100.0, rms(2.0), 40.0)],
                0.15,
            ),
        ],
        false,
        140,
    );
    let r = run(
        &d,
        &format!("{INDUCTION_MOTOR}{}", motor_points(&f, 1480.0)),
    );
    ranks_first(&r, "motor_electrical");
    assert!(
        r.faults[0].evidence.iter().any(|e| e.contains("not on 4X")),
        "{:#?}",
        r.faults[0]
    );
}

/// The same 2×LF on a 2-pole motor at 2980 rpm, recorded for 1 s: 2X (99.33 Hz) and 2×LF
/// (100 Hz) are 0.67 Hz apart, under 3 resolutions — the finding must say that it cannot
/// tell them apart and stay below the resolved case, and name the record length that would
/// separate them: 3 lines in 0.667 Hz need 0.2222 Hz lines, fs/0.2222 = 9000 → a frame of
/// 16384 samples (8.19 s) at most half the record → 16.4 s.
#[test]
fn motor_electrical_unresolved_from_2x() {
    let d = dir("motor_electrical_short");
    let f = record(
        &d,
        "m.csv",
        2000.0,
        1.0,
        2980.0,
        &[
            ch(
                "H",
                "mm/s",
                vec![ord(1.0, 1.0, 30.0), fixed(100.0, 2.5 * 2f64.sqrt(), 0.0)],
                0.15,
            ),
            ch("V", "mm/s", vec![ord(1.0, 0.9, 120.0)], 0.15),
        ],
        false,
        141,
    );
    let r = run(
        &d,
        &format!(
            "{}{}",
            INDUCTION_MOTOR.replace("poles = 4", "poles = 2"),
            motor_points(&f, 2980.0)
        ),
    );
    let m = r
        .faults
        .iter()
        .find(|x| x.fault == "motor_electrical")
        .unwrap_or_else(|| panic!("{:#?}", r.faults));
    assert!(
        m.evidence_against
            .iter()
            .any(|e| e.contains("2X") && e.contains("a record of at least 16.4 s")),
        "{m:#?}"
    );
    eprintln!("unresolved 2×LF: {:.2}", m.confidence);
    assert!(m.confidence <= 0.5, "{}", m.confidence);
}

/// Broken rotor bars: 1X (2.5 / 2.2 mm/s RMS) of a 4-pole motor at 1480 rpm (slip 0.333 Hz,
/// pole pass 1.333 Hz) with pole-pass sidebands at 15 % of 1X on both sides.
#[test]
fn rotor_bar_signature() {
    let d = dir("rotor_bar");
    let fr = 1480.0 / 60.0;
    let ppf = 4.0 * (25.0 - fr);
    let pk = |a: f64| a * 2f64.sqrt();
    let tones = |a1: f64, lag: f64| {
        vec![
            ord(1.0, a1, lag),
            fixed(fr - ppf, pk(0.15 * a1), lag + 20.0),
            fixed(fr + ppf, pk(0.15 * a1), lag - 20.0),
            ord(2.0, 0.1, 0.0),
        ]
    };
    let f = record(
        &d,
        "rb.csv",
        2000.0,
        16.0,
        1480.0,
        &[
            ch("H", "mm/s", tones(2.5, 30.0), 0.1),
            ch("V", "mm/s", tones(2.2, 120.0), 0.1),
        ],
        false,
        142,
    );
    let r = run(
        &d,
        &format!("{INDUCTION_MOTOR}{}", motor_points(&f, 1480.0)),
    );
    ranks_first(&r, "rotor_bar");
    let u = r.faults.iter().find(|x| x.fault == "unbalance");
    if let Some(u) = u {
        assert!(
            u.evidence_against.iter().any(|e| e.contains("pole-pass")),
            "{u:#?}"
        );
    }
}

/// QA A2: pole-pass sidebands of a 4-pole 60 Hz motor at 1790 rpm, PPF = 4 (30 − 29.833) =
/// 0.667 Hz, 15 % of 1X. A 10 s record at 2560 Hz cannot resolve them (3 lines in 0.667 Hz
/// need 0.2222 Hz lines: 2560 / 0.2222 = 11520 → frames of 16384 samples, at most half the
/// record → 12.8 s): not assessed, naming 12.8 s (it said "no induction-motor frequencies"
/// before). A 30 s record resolves them (the frame follows the need) and rotor_bar ranks first.
#[test]
fn rotor_bar_needs_the_record_length_it_states() {
    let d = dir("rotor_bar_length");
    let fr = 1790.0 / 60.0;
    let ppf = 4.0 * (30.0 - fr);
    let pk = |a: f64| a * 2f64.sqrt();
    let tones = |a1: f64, lag: f64| {
        vec![
            ord(1.0, a1, lag),
            fixed(fr - ppf, pk(0.15 * a1), lag + 20.0),
            fixed(fr + ppf, pk(0.15 * a1), lag - 20.0),
        ]
    };
    let machine = INDUCTION_MOTOR.replace("50 Hz", "60 Hz");
    for (secs, resolved) in [(10.0, false), (30.0, true)] {
        let f = record(
            &d,
            &format!("rb{secs}.csv"),
            2560.0,
            secs,
            1790.0,
            &[
                ch("H", "mm/s", tones(2.5, 30.0), 0.05),
                ch("V", "mm/s", tones(2.2, 120.0), 0.05),
            ],
            false,
            143,
        );
        let r = run(&d, &format!("{machine}{}", motor_points(&f, 1790.0)));
        if resolved {
            ranks_first(&r, "rotor_bar");
        } else {
            let na = r
                .not_assessed
                .iter()
                .find(|n| n.fault == "rotor_bar")
                .unwrap_or_else(|| panic!("{:#?}", r.not_assessed));
            assert!(
                na.reason.contains("a record of at least 12.8 s"),
                "{}",
                na.reason
            );
        }
    }
}

/// A worn belt (Adams ch. 9): a fan driven at 1780 rpm from a 200 mm sheave onto a 300 mm one
/// by a 2.0 m belt: f_belt = π·0.2·29.67/2 = 9.32 Hz (0.31X); f_belt 1.2 and 2×f_belt
/// 2.0 mm/s RMS against 1X 1.0, driven-shaft 1X 0.5.
#[test]
fn belt_signature() {
    let d = dir("belt");
    let fr = 1780.0 / 60.0;
    let fb = std::f64::consts::PI * 0.2 * fr / 2.0;
    let pk = |a: f64| a * 2f64.sqrt();
    let tones = |lag: f64| {
        vec![
            ord(1.0, 1.0, lag),
            fixed(fb, pk(1.2), 10.0),
            fixed(2.0 * fb, pk(2.0), 70.0),
            fixed(fr * 200.0 / 300.0, pk(0.5), 0.0),
        ]
    };
    let f = record(
        &d,
        "b.csv",
        2000.0,
        16.0,
        1780.0,
        &[
            ch("H", "mm/s", tones(30.0), 0.1),
            ch("V", "mm/s", tones(120.0), 0.1),
        ],
        false,
        143,
    );
    let r = run(
        &d,
        &format!(
            r#"
[machine]
name = "belt-driven fan"
type = "fan"
power = "75 kW"
support = "rigid"
[[belts]]
name = "fan drive"
drive_diameter = "200 mm"
driven_diameter = "300 mm"
length = "2.0 m"
{}"#,
            motor_points(&f, 1780.0)
        ),
    );
    ranks_first(&r, "belt");
}

/// Unbalance above an API limit but in ISO 7919-3 zone A (QA): a compressor (MCS 10 500 rpm,
/// API 617 A_vl = 25.4 µm pk-pk) at 7000 rpm with a pure forward 1X of 30 µm pk-pk (ISO A/B
/// 57.4 µm there). The level's significance now counts the API limit (from half of it, fully
/// at it): unbalance ranks first with the API limit in its evidence; it was ruled out at 0.06
/// on the ISO curve alone.
#[test]
fn unbalance_above_an_api_limit_is_significant() {
    let d = dir("api_unbalance");
    let (x1, y1) = forward(1.0, 15.0, 40.0);
    let f = record(
        &d,
        "u.csv",
        8000.0,
        4.0,
        7000.0,
        &[ch("x", "um", vec![x1], 0.05), ch("y", "um", vec![y1], 0.05)],
        false,
        71,
    );
    let head = r#"
[machine]
name = "K-1"
type = "compressor"
power = "1 MW"
max_continuous_speed = "10500 rpm"
support = "rigid"
[[bearings]]
name = "bearing 1"
type = "tilting_pad"
"#;
    let r = run(&d, &prox_case(head, &[(f, 7000.0, None, false)]));
    assert!(
        r.severity
            .iter()
            .any(|a| a.standard.starts_with("API 617") && a.zone == "above_limit"),
        "{:#?}",
        r.severity
    );
    ranks_first(&r, "unbalance");
    assert!(
        r.faults[0]
            .evidence
            .iter()
            .any(|e| e.contains("API 617 limit")),
        "{:?}",
        r.faults[0].evidence
    );
}

/// A speed set through a critical of amplification factor ≈ 2.6 (QA: a 1X that peaks at 1.4×
/// the larger end of the set, with a 111° phase shift, scored 0.00): nine proximity records at
/// 0.80 … 1.25 × the critical (3000 rpm) with the 1-DOF unbalance response
/// |X| ∝ r²/√((1 − r²)² + (2ζr)²), lag atan2(2ζr, 1 − r²), ζ = 0.19. The peak is 1.4× the
/// 1.25× end and the lag shifts by > 90°; the level at the last record is past ISO 7919-3's
/// B/C (so the significance is 1): resonance is found (≥ 0.6) with the phase shift in its
/// evidence.
#[test]
fn resonance_through_a_speed_set_with_a_moderate_peak() {
    let d = dir("resonance_set");
    let (zeta, nc) = (0.19f64, 3000.0f64);
    let mut recs = Vec::new();
    for (k, &r) in [0.80f64, 0.86, 0.92, 0.97, 1.0, 1.04, 1.10, 1.17, 1.25]
        .iter()
        .enumerate()
    {
        let amp = 90.0 * r * r / ((1.0 - r * r).powi(2) + (2.0 * zeta * r).powi(2)).sqrt();
        let lag = (2.0 * zeta * r).atan2(1.0 - r * r).to_degrees();
        let (x1, y1) = forward(1.0, 0.5 * amp, lag);
        let rpm = r * nc;
        let f = record(
            &d,
            &format!("r{k}.csv"),
            4000.0,
            6.0,
            rpm,
            &[ch("x", "um", vec![x1], 0.2), ch("y", "um", vec![y1], 0.2)],
            true,
            80 + k as u64,
        );
        recs.push((f, rpm, None, true));
    }
    let r = run(&d, &prox_case(TURBO_PLAIN, &recs));
    let res = r
        .faults
        .iter()
        .find(|f| f.fault == "resonance")
        .unwrap_or_else(|| panic!("no resonance: {:#?}", r.faults));
    assert!(res.confidence >= 0.6, "{res:#?}");
    assert!(
        res.evidence
            .iter()
            .any(|e| e.contains("phase lag shifting")),
        "{res:#?}"
    );
}

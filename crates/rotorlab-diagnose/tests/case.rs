//! The case file: schema checks and bad input (clear errors naming the field, or an explicit
//! "not assessed" with the reason), the speed taken from the file's RPM, and the orbit shape of a
//! probe pair against closed forms.

mod synthetic;
use rotorlab_diagnose::case::Case;
use rotorlab_diagnose::diagnose::diagnose_case;
use std::path::{Path, PathBuf};
use synthetic::*;

fn cwru(file: &str) -> PathBuf {
    let local = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../../shared/data/cwru")
        .join(file);
    if local.exists() {
        local
    } else {
        PathBuf::from("/work/shared/data/cwru").join(file)
    }
}

fn parse(text: &str) -> Result<Case, String> {
    Case::parse(text, Path::new("/nonexistent/case.toml"), None).map_err(|e| e.to_string())
}

/// Writes a case file of one horizontal point `p` on a group 2 machine on rigid supports
/// (`machine` adds lines to `[machine]`), and returns its path.
fn one_point_case(path: &Path, machine: &str, sensor: &str, signal: &str, rpm: f64) -> PathBuf {
    std::fs::write(path, format!("[machine]\ngroup = 2\nsupport = \"rigid\"\n{machine}[[points]]\nname = \"p\"\ndirection = \"horizontal\"\nsensor = \"{sensor}\"\nsignal = \"{signal}\"\nspeed = \"{rpm} rpm\"\n")).unwrap();
    path.to_path_buf()
}

const POINT: &str = r#"
[[points]]
name = "p"
direction = "horizontal"
sensor = "velocity"
signal = "x.csv:v"
speed = "1500 rpm"
"#;

/// Bad input is an error naming the field and what was expected.
#[test]
fn schema_errors() {
    let e = parse(&format!(
        "[machine]\n[[bearings]]\nname = \"DE\"\ncatalogue = \"22220\"\n{POINT}"
    ))
    .unwrap_err();
    assert!(
        e.contains("bearings[0] (DE)")
            && e.contains("'22220' is not in the bearing catalogue")
            && e.contains("geometry"),
        "{e}"
    );
    let e = parse(&format!("[machine]\n[[bearings]]\nname = \"DE\"\n{POINT}")).unwrap_err();
    assert!(e.contains("needs catalogue"), "{e}");
    let e = parse(&format!("[machine]\n[[bearings]]\nname = \"DE\"\nelements = 9\nelement_diameter = \"8 mm\"\npitch_diameter = \"5 mm\"\n{POINT}")).unwrap_err();
    assert!(e.contains("larger than the element diameter"), "{e}");
    // a bare power is SI (W, docs/conventions.md): 110 W is below ISO 20816-3, and says so
    let c = parse(&format!("[machine]\npower = \"110\"\n{POINT}")).unwrap();
    assert!(c.machine.group.unwrap_err().contains("0.1 kW"));
    let e = parse(&format!("[machine]\npower = \"110 rpm\"\n{POINT}")).unwrap_err();
    assert!(e.contains("machine.power"), "{e}");
    let e = parse(&format!("[machine]\nspeed = \"1480\"\n{POINT}")).unwrap_err();
    assert!(e.contains("machine.speed") && e.contains("no unit"), "{e}");
    let e = parse("[machine]\nnmae = \"x\"\n").unwrap_err();
    assert!(e.contains("unknown field") && e.contains("nmae"), "{e}");
    let e = parse("[machine]\npoints = []\n").unwrap_err();
    assert!(e.contains("unknown field") || e.contains("points"), "{e}");
    let e = parse(&format!("[machine]\nline_frequency = \"50 Hz\"\n{POINT}")).unwrap_err();
    assert!(e.contains("poles"), "{e}");
    let e = parse(&format!("[machine]\n[[limits]]\nname = \"l\"\nmeasure = \"velocity_rms\"\nunits = \"mm/s\"\nboundaries = [3, 2]\n{POINT}")).unwrap_err();
    assert!(
        e.contains("limits[0].boundaries") && e.contains("ascending"),
        "{e}"
    );
    let e = parse(&format!(
        "[machine]\n[[couplings]]\npoints = [\"p\", \"q\"]\n{POINT}"
    ))
    .unwrap_err();
    assert!(e.contains("point 'q' does not exist"), "{e}");
    let e = parse("[machine]\n[[points]]\nname = \"p\"\ndirection = \"up\"\nsensor = \"velocity\"\nsignal = \"x\"\n").unwrap_err();
    assert!(e.contains("direction") || e.contains("up"), "{e}");
    let e = parse(
        "[machine]\n[[points]]\nname = \"p\"\ndirection = \"axial\"\nsensor = \"velocity\"\n",
    )
    .unwrap_err();
    assert!(e.contains("the point has no data"), "{e}");
    let e = parse(&format!("[machine]\nstandards = [\"iso9999\"]\n{POINT}")).unwrap_err();
    assert!(e.contains("iso9999"), "{e}");
}

/// A machine group the standard does not define (group 3), a missing support and a power outside
/// ISO 20816-3 are graded "not assessed" with the reason, not refused; the level is still
/// reported. A record without any speed (no file RPM, no record speed, no machine speed) is an
/// error naming the record.
#[test]
fn not_assessed_and_missing_speed() {
    let d = dir("not_assessed");
    let f = record(
        &d,
        "v.csv",
        2560.0,
        8.0,
        1500.0,
        &[ch("v", "mm/s", vec![ord(1.0, 1.0, 0.0)], 0.05)],
        false,
        5,
    );
    let write = |name: &str, machine: &str, speed: &str| {
        let p = d.join(name);
        std::fs::write(&p, format!("[machine]\n{machine}\n[[points]]\nname = \"p\"\ndirection = \"horizontal\"\nsensor = \"velocity\"\nsignal = \"{f}:v\"\n{speed}\n")).unwrap();
        p
    };
    for (machine, why) in [
        ("group = 3\nsupport = \"rigid\"", "group 3 is not defined"),
        ("power = \"110 kW\"", "no support flexibility"),
        ("power = \"7.5 kW\"\nsupport = \"rigid\"", "not above 15 kW"),
        ("power = \"80 MW\"\nsupport = \"flexible\"", "above 50 MW"),
    ] {
        let c = Case::read(&write("c.toml", machine, "speed = \"1500 rpm\""), None).unwrap();
        let r = diagnose_case(&c).unwrap();
        let a = &r.severity[0];
        assert_eq!(a.zone, "not_assessed");
        assert!(
            a.reason.as_ref().unwrap().contains(why),
            "{machine}: {:?}",
            a.reason
        );
        // 1 mm/s RMS tone plus 0.05 mm/s RMS white noise (77 % of it in 10–1000 Hz of 0–1280 Hz)
        let want = (1.0f64 + 0.0025 * 990.0 / 1280.0).sqrt();
        assert!(
            (a.value.unwrap() / want - 1.0).abs() < 0.01,
            "{:?}",
            a.value
        );
    }
    let e = diagnose_case(&Case::read(&write("s.toml", "", ""), None).unwrap())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("points[0] (p).records[0].speed") && e.contains("no running speed"),
        "{e}"
    );
    // the nominal speed is used when the record has none, with a warning
    let r = diagnose_case(&Case::read(&write("n.toml", "speed = \"1500 rpm\"", ""), None).unwrap())
        .unwrap();
    assert_eq!(r.points[0].records[0].speed_source, "nominal");
    assert!(r.warnings.iter().any(|w| w.code == "nominal_speed"));
    // speed = "file" on a file without RPM
    let e = diagnose_case(&Case::read(&write("f.toml", "", "speed = \"file\""), None).unwrap())
        .unwrap_err()
        .to_string();
    assert!(e.contains("stores no running speed"), "{e}");
}

/// A real record takes the speed from the file's RPM (1797 rpm in X105RPM), not the machine's
/// nominal 1750 rpm, and its kinematic BPFI (5.4152 × 1797/60 = 162.19 Hz) is where the defect
/// line is found (within 1 %).
#[test]
fn speed_from_the_file_not_the_nominal_one() {
    let d = dir("file_rpm");
    let p = d.join("c.toml");
    std::fs::write(
        &p,
        format!(
            r#"
[machine]
type = "motor"
speed = "1750 rpm"
[[bearings]]
name = "DE"
catalogue = "6205"
[[points]]
name = "DE"
direction = "radial"
sensor = "accelerometer"
signal = "{}:DE"
fs = "12 kHz"
units = "g"
"#,
            cwru("105_inner_race_007_0hp_12k_de.mat").display()
        ),
    )
    .unwrap();
    let r = diagnose_case(&Case::read(&p, None).unwrap()).unwrap();
    let rec = &r.points[0].records[0];
    assert_eq!(rec.speed_rpm, 1797.0);
    assert_eq!(rec.speed_source, "file");
    let l = rec
        .envelope
        .as_ref()
        .unwrap()
        .lines
        .iter()
        .find(|l| l.name == "BPFI")
        .unwrap();
    assert!((l.expected_hz - 5.4152 * 1797.0 / 60.0).abs() < 0.01);
    assert!(((l.fundamental.frequency_hz - l.expected_hz) / l.expected_hz).abs() < 0.01);
    assert_eq!(r.faults[0].fault, "bearing_inner_race");
}

/// Orbit shape from a probe pair (x at 0°, y at 90°): r = e^{iθ} + b e^{i2θ} turns its tangent
/// by 2π(1 + [2b > 1]) per revolution (velocity i e^{iθ}(1 + 2b e^{iθ})), so b = 0.3 has no
/// internal loop and b = 0.7 has one; a circle has ellipticity 1 and no truncation (extent
/// ratio 1 within 3 %).
#[test]
fn orbit_loops_and_ellipticity() {
    let d = dir("orbits");
    let shape = |b: f64, name: &str| {
        let f = record(
            &d,
            &format!("{name}.csv"),
            4000.0,
            6.0,
            3000.0,
            &[
                ch(
                    "x",
                    "um",
                    vec![ord_pk(1.0, 40.0, 0.0), ord_pk(2.0, 40.0 * b, 0.0)],
                    0.2,
                ),
                ch(
                    "y",
                    "um",
                    vec![ord_pk(1.0, 40.0, 90.0), ord_pk(2.0, 40.0 * b, 90.0)],
                    0.2,
                ),
            ],
            false,
            9,
        );
        let p = d.join(format!("{name}.toml"));
        let mut s = "[machine]\n[[bearings]]\nname = \"j\"\ntype = \"plain\"\n".to_string();
        for (ax, dirn) in [("x", "horizontal"), ("y", "vertical")] {
            s += &format!(
                "[[points]]\nname = \"{ax}\"\nlocation = \"b\"\ndirection = \"{dirn}\"\nsensor = \"proximity\"\nsignal = \"{f}:{ax}\"\nspeed = \"3000 rpm\"\n"
            );
        }
        std::fs::write(&p, s).unwrap();
        diagnose_case(&Case::read(&p, None).unwrap())
            .unwrap()
            .relations
            .orbits[0]
            .clone()
    };
    let c = shape(0.0, "circle");
    assert!((c.ellipticity - 1.0).abs() < 0.02, "{c:?}");
    assert!(c.truncation > 0.97 && !c.inner_loops, "{c:?}");
    assert_eq!(c.precession.as_deref(), Some("forward"));
    assert!(!shape(0.3, "b03").inner_loops);
    assert!(shape(0.7, "b07").inner_loops);
}

/// The point's sensor is checked against the record's unit (QA: it was never read). A proximity
/// probe on a velocity record (casing data graded against shaft limits) and a velocity pickup
/// on an acceleration record are refused naming `points[0] (p).sensor`; an accelerometer point
/// whose record is in mm/s (integrated by the collector) is assessed with the warning
/// `sensor_unit_differs`, and a velocity point in mm/s gives none.
#[test]
fn sensor_against_the_record_unit() {
    let d = dir("sensor_check");
    let v = record(
        &d,
        "v.csv",
        2560.0,
        8.0,
        1500.0,
        &[ch("v", "mm/s", vec![ord(1.0, 1.0, 0.0)], 0.05)],
        false,
        5,
    );
    let a = record(
        &d,
        "a.csv",
        2560.0,
        8.0,
        1500.0,
        &[ch("a", "g", vec![ord(1.0, 0.1, 0.0)], 0.001)],
        false,
        5,
    );
    let case = |name: &str, sensor: &str, sig: &str| {
        Case::read(
            &one_point_case(&d.join(name), "", sensor, sig, 1500.0),
            None,
        )
        .unwrap()
    };
    for (sensor, sig) in [
        ("proximity", format!("{v}:v")),
        ("velocity", format!("{a}:a")),
    ] {
        let e = diagnose_case(&case("bad.toml", sensor, &sig))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("points[0] (p).sensor") && e.contains("does not measure"),
            "{sensor}: {e}"
        );
    }
    let r = diagnose_case(&case("acc.toml", "accelerometer", &format!("{v}:v"))).unwrap();
    assert!(r.warnings.iter().any(|w| w.code == "sensor_unit_differs"));
    assert_eq!(r.severity[0].zone, "A");
    let r = diagnose_case(&case("vel.toml", "velocity", &format!("{v}:v"))).unwrap();
    assert!(!r.warnings.iter().any(|w| w.code == "sensor_unit_differs"));
}

/// Motor data that cannot be right is said so (QA: both read "no induction-motor frequencies
/// (give machine.line_frequency and machine.poles)" although both were given): 3 poles is an
/// error naming machine.poles; a shaft at 1520 rpm, above the 1500 rpm synchronous speed of a
/// 4-pole motor on 50 Hz, gives the warning `motor_frequencies_not_computed` with the reason.
#[test]
fn impossible_motor_data_is_named() {
    let d = dir("motor_data");
    let v = record(
        &d,
        "v.csv",
        2560.0,
        8.0,
        1520.0,
        &[ch("v", "mm/s", vec![ord(1.0, 1.0, 0.0)], 0.05)],
        false,
        5,
    );
    let case = |name: &str, poles: u32| {
        let machine = format!("line_frequency = \"50 Hz\"\npoles = {poles}\n");
        let p = one_point_case(
            &d.join(name),
            &machine,
            "velocity",
            &format!("{v}:v"),
            1520.0,
        );
        Case::read(&p, None)
    };
    let e = case("p3.toml", 3).unwrap_err().to_string();
    assert!(
        e.contains("machine.poles") && e.contains("must be even"),
        "{e}"
    );
    let r = diagnose_case(&case("p4.toml", 4).unwrap()).unwrap();
    let w = r
        .warnings
        .iter()
        .find(|w| w.code == "motor_frequencies_not_computed")
        .expect("warning");
    assert!(
        w.message.contains("not below the synchronous speed"),
        "{}",
        w.message
    );
}

/// A record of 1.25 revolutions (0.05 s at 1500 rpm) is refused with the count (QA: its 0.5X,
/// 1X and 1.5X came from one bin and "half-order lines" was evidence); 0.2 s (5 revolutions)
/// is diagnosed.
#[test]
fn records_of_a_few_revolutions_are_refused() {
    let d = dir("short_rev");
    for (secs, ok) in [(0.05, false), (0.2, true)] {
        let v = record(
            &d,
            &format!("v{secs}.csv"),
            2560.0,
            secs,
            1500.0,
            &[ch("v", "mm/s", vec![ord(1.0, 1.0, 0.0)], 0.05)],
            false,
            5,
        );
        let p = one_point_case(&d.join("c.toml"), "", "velocity", &format!("{v}:v"), 1500.0);
        let r = diagnose_case(&Case::read(&p, None).unwrap());
        if ok {
            assert!(r.is_ok(), "{:?}", r.err());
        } else {
            let e = r.unwrap_err().to_string();
            assert!(
                e.contains("1.25 shaft revolutions") && e.contains("at least 4"),
                "{e}"
            );
        }
    }
}

/// A run-up within the record (1500 → 1800 rpm over 16 s, a 1X of 3 mm/s RMS) gives the
/// warning `speed_varies` with the speeds near the start and the end (each quarter's 1X within
/// 2 % of the instantaneous speed at its middle: 1537.5 and 1762.5 rpm); the same tone at a
/// steady 1500 rpm gives none.
#[test]
fn speed_drift_within_a_record_is_warned_about() {
    let d = dir("speed_drift");
    let fs = 2560.0;
    let secs = 16.0;
    let n = (fs * secs) as usize;
    for (name, rpm1) in [("sweep.csv", 1800.0), ("steady.csv", 1500.0)] {
        let (f0, f1) = (25.0, rpm1 / 60.0);
        let mut text = String::from("time (s),v (mm/s)\n");
        for i in 0..n {
            let t = i as f64 / fs;
            // phase of a linear chirp f(t) = f0 + (f1 - f0) t / T
            let ph = 2.0 * std::f64::consts::PI * (f0 * t + 0.5 * (f1 - f0) * t * t / secs);
            text.push_str(&format!("{t},{}\n", 3.0 * 2f64.sqrt() * ph.sin()));
        }
        let f = d.join(name);
        std::fs::write(&f, text).unwrap();
        let sig = format!("{}:v", f.display());
        let p = one_point_case(&d.join("c.toml"), "", "velocity", &sig, 1500.0);
        let r = diagnose_case(&Case::read(&p, None).unwrap()).unwrap();
        let w = r.warnings.iter().find(|w| w.code == "speed_varies");
        if rpm1 > 1500.0 {
            let w = w.expect("speed_varies");
            let nums: Vec<f64> = w
                .message
                .split(|c: char| !(c.is_ascii_digit() || c == '.'))
                .filter_map(|t| t.parse().ok())
                .filter(|v| *v > 1000.0)
                .collect();
            assert!(nums.len() >= 2, "{}", w.message);
            assert!((nums[0] / 1537.5 - 1.0).abs() < 0.02, "{}", w.message);
            assert!((nums[1] / 1762.5 - 1.0).abs() < 0.02, "{}", w.message);
        } else {
            assert!(w.is_none(), "{w:?}");
        }
    }
}

/// A dead channel at one point of several (QA: it stopped the whole case with an error): the
/// point is left out with the warning `point_not_assessed` naming it, and the other point is
/// assessed and diagnosed as if alone (the same severity zone and 1X as its one-point case). A
/// dead baseline record leaves only that record out (`record_not_assessed`). A case whose every
/// point is dead is still an error (`dead_channel`).
#[test]
fn a_dead_channel_leaves_its_point_out() {
    let d = dir("dead_point");
    let f = record(
        &d,
        "r.csv",
        2560.0,
        8.0,
        1500.0,
        &[
            ch("h", "mm/s", vec![ord(1.0, 4.0, 0.0)], 0.05),
            ch("v", "mm/s", vec![], 0.0),
        ],
        false,
        7,
    );
    let head = "[machine]\ngroup = 2\nsupport = \"rigid\"\n";
    let point = |name: &str, dir: &str, c: &str, baseline: Option<&str>| {
        let base = baseline
            .map(|b| format!("[[points.records]]\nlabel = \"before\"\nsignal = \"{f}:{b}\"\nspeed = \"1500 rpm\"\nbaseline = true\n"))
            .unwrap_or_default();
        format!(
            "[[points]]\nname = \"{name}\"\nlocation = \"DE\"\ndirection = \"{dir}\"\nsensor = \"velocity\"\n{base}[[points.records]]\nlabel = \"now\"\nsignal = \"{f}:{c}\"\nspeed = \"1500 rpm\"\n"
        )
    };
    let run = |name: &str, text: String| {
        let p = d.join(name);
        std::fs::write(&p, text).unwrap();
        diagnose_case(&Case::read(&p, None).unwrap())
    };
    let alone = run(
        "alone.toml",
        format!("{head}{}", point("DE-H", "horizontal", "h", None)),
    )
    .unwrap();
    let r = run(
        "two.toml",
        format!(
            "{head}{}{}",
            point("DE-H", "horizontal", "h", Some("v")),
            point("DE-V", "vertical", "v", None)
        ),
    )
    .unwrap();
    let w = r
        .warnings
        .iter()
        .find(|w| w.code == "point_not_assessed")
        .expect("point_not_assessed");
    assert_eq!(w.subject.as_deref(), Some("DE-V"));
    assert!(w.message.contains("dead_channel"), "{}", w.message);
    let w = r
        .warnings
        .iter()
        .find(|w| w.code == "record_not_assessed")
        .expect("record_not_assessed");
    assert_eq!(w.subject.as_deref(), Some("DE-H"));
    assert!(
        rotorlab_diagnose::report::text(&r).contains("DE-V       not assessed: dead channel"),
        "{}",
        rotorlab_diagnose::report::text(&r)
    );
    assert_eq!(r.points.len(), 1);
    assert_eq!(r.points[0].name, "DE-H");
    assert_eq!(r.points[0].records.len(), 1);
    assert_eq!(r.points[0].baseline, None);
    assert_eq!(r.severity.len(), alone.severity.len());
    assert_eq!(r.severity[0].zone, alone.severity[0].zone);
    let one_x = |d: &rotorlab_diagnose::diagnose::Diagnosis| d.points[0].records[0].one_x();
    assert_eq!(one_x(&r), one_x(&alone));
    assert!((one_x(&r) - 4.0).abs() < 0.05, "{}", one_x(&r));
    assert_eq!(
        r.faults.first().map(|f| &f.fault),
        alone.faults.first().map(|f| &f.fault)
    );
    let e = run(
        "dead.toml",
        format!(
            "{head}{}{}",
            point("DE-H", "horizontal", "v", None),
            point("DE-V", "vertical", "v", None)
        ),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("dead_channel"), "{e}");
}

/// A quantity written as a bare TOML number (QA: `orientation = 45` gave TOML's "invalid type:
/// integer `45`, expected a string" at the `[[points]]` line): the error names the field and
/// the units it needs; a bare number where SI is unambiguous (power in W) is accepted.
#[test]
fn bare_numbers_name_their_field() {
    let head = "[machine]\ngroup = 2\nsupport = \"rigid\"\n";
    for (line, field, needs) in [
        ("orientation = 45\n", "points[0] (p).orientation", "deg"),
        ("fs = 2560\n", "points[0] (p).fs", "Hz"),
        ("phase_1x = 30.5\n", "points[0] (p).phase_1x", "deg"),
    ] {
        let e = parse(&format!(
            "{head}[[points]]\nname = \"p\"\ndirection = \"horizontal\"\n{line}sensor = \"velocity\"\nsignal = \"x.csv:v\"\nspeed = \"1500 rpm\"\n"
        ))
        .unwrap_err();
        assert!(
            e.contains(field) && e.contains("has no unit") && e.contains(needs),
            "{e}"
        );
    }
    let e = parse(&format!("{head}{}", POINT.replace("\"1500 rpm\"", "1500"))).unwrap_err();
    assert!(
        e.contains("points[0] (p).speed") && e.contains("rpm"),
        "{e}"
    );
    let c = parse(&format!("{head}power = 110000\n{POINT}")).unwrap();
    assert_eq!(c.machine.power_w, Some(110000.0));
}

//! Design-side CLI messages and flag rules from the QA sweep: errors in the unit the user
//! gave, SI units on bearing values, a/an, exclusive flags, ranges, the damper's whirl column.

mod common;
use common::*;

fn fails(args: &[&str], words: &[&str]) {
    let (code, out, err) = run(args);
    assert_eq!(code, 2, "{args:?}: {out}{err}");
    assert!(
        out.is_empty(),
        "{args:?} printed results before failing: {out}"
    );
    for w in words {
        assert!(err.contains(w), "{args:?}: '{w}' not in: {err}");
    }
}

#[test]
fn messages_name_units_as_given() {
    let m = repo("examples/friswell_5_9_1.toml");
    // -5 rpm, not -0.5235987755982988 rad/s
    fails(
        &["campbell", &m, "--speeds=-5rpm..100rpm:3"],
        &["speed -5 rpm", "'-5rpm..100rpm:3'"],
    );
    fails(
        &[
            "bearing",
            &repo("examples/bearings/plain_two_axial_groove.toml"),
            "--speeds",
            "0rpm",
            "--load",
            "5kN",
        ],
        &["0 rpm"],
    );
    let def = tmp("clearance0.toml");
    std::fs::write(
        &def,
        "name = \"c0\"\ntype = \"short\"\nradius = \"50 mm\"\nlength = \"30 mm\"\nclearance = \"0 mm\"\nviscosity = \"0.1 Pa*s\"\n",
    )
    .unwrap();
    fails(
        &[
            "bearing",
            def.to_str().unwrap(),
            "--speeds",
            "3000rpm",
            "--load",
            "1kN",
        ],
        &["clearance", "0 m must be a finite number > 0"],
    );
    fails(
        &["static", &m, "--gravity", "9.81rpm"],
        &["is not an acceleration"],
    );
    let (_, _, err) = run(&["static", &m, "--gravity-direction", "up"]);
    assert!(
        err.contains("'up' is not a direction") && err.matches("is not").count() == 1,
        "{err}"
    );
    fails(
        &[
            "torsion",
            &repo("examples/torsion/friswell_9_7_1_chain.toml"),
            "--reference-shaft",
            "nonexist",
        ],
        &["the train has: J1, J2"],
    );
}

#[test]
fn conflicting_and_out_of_range_flags() {
    let m = repo("examples/friswell_5_9_1.toml");
    fails(
        &[
            "iso21940", "--grade", "G2.5", "--speed", "3000rpm", "--mass", "10kg", "--model", &m,
        ],
        &["cannot be used with"],
    );
    fails(
        &[
            "iso21940", "--grade", "G2.5", "--speed", "3000rpm", "--model", &m, "--planes", "4,4",
        ],
        &["coincide", "node 4"],
    );
    fails(
        &[
            "frf",
            &m,
            "--input",
            "2x",
            "--output",
            "2x",
            "--frequencies",
            "5Hz",
            "--speed",
            "1000rpm",
            "--synchronous",
        ],
        &["cannot be used with"],
    );
    // the same ±360° rule as `balance`
    fails(
        &[
            "unbalance",
            &m,
            "-u",
            "2:1g*mm@720",
            "--speeds",
            "0rpm..1000rpm:3",
        ],
        &["720", "outside -360..360 deg"],
    );
    let (code, _, err) = run(&[
        "unbalance",
        &m,
        "-u",
        "2:1g*mm@-360",
        "--speeds",
        "0rpm..1000rpm:3",
    ]);
    assert_eq!(code, 0, "{err}");
    let orbit = tmp("o.svg");
    fails(
        &[
            "unbalance",
            &m,
            "-u",
            "2:1g*mm@0",
            "--speeds",
            "0rpm..1000rpm:3",
            "--at",
            "99999rpm",
            "--orbit",
            orbit.to_str().unwrap(),
        ],
        &["--at", "outside the computed speeds (0.0 to 1000.0 rpm)"],
    );
    let (code, out, _) = run(&["ucs", &m, "--whirl", "none"]);
    assert_eq!(code, 0);
    assert!(out.contains("(no gyroscopic effect)"), "{out}");
    assert!(!out.contains("None"), "{out}");
}

/// A squeeze-film damper's points are whirl frequencies: 50 Hz is `whirl_hz` 50 (and, as
/// before, `speed_rpm` 3000 = 50 × 60), and the text column is "whirl Hz", not "rpm".
#[test]
fn damper_points_are_whirl_frequencies() {
    let d = repo("examples/bearings/sfd_short_cavitated.toml");
    let v = json(&["bearing", &d, "--speeds", "50Hz,100Hz", "--json"]);
    let p = v["points"].as_array().unwrap();
    assert_eq!(p[0]["whirl_hz"].as_f64().unwrap(), 50.0);
    assert!((p[1]["whirl_hz"].as_f64().unwrap() - 100.0).abs() < 1e-12);
    assert!((p[0]["speed_rpm"].as_f64().unwrap() - 3000.0).abs() < 1e-9);
    let (code, out, _) = run(&["bearing", &d, "--speeds", "50Hz"]);
    assert_eq!(code, 0);
    assert!(
        out.contains("whirl Hz") && out.contains("     50.0"),
        "{out}"
    );
    // a journal bearing has no whirl_hz
    let j = json(&[
        "bearing",
        &repo("examples/bearings/short_friswell_p181.toml"),
        "--speeds",
        "3000rpm",
        "--load",
        "1kN",
        "--json",
    ]);
    assert!(j["points"][0].get("whirl_hz").is_none());
}

//! The command-line contract of `api617` and `iso21940` (docs/cli.md).

mod common;
use common::*;

/// The example compressor: the edition is named, each case carries AF, margins, A1, Scc and
/// the clearance checks, Level I its Q_A (= the stage formula), Q_0 criteria and CSR; the
/// report plots are written.
#[test]
fn api617_example_report() {
    let model = repo("examples/api617_compressor.toml");
    let dir = std::env::temp_dir().join(format!("rotorlab-api617-{}", std::process::id()));
    let v = json(&[
        "api617",
        &model,
        "--json",
        "-q",
        "--plots",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(v["command"], "api617");
    assert!(
        v["edition"]
            .as_str()
            .unwrap()
            .contains("API 617 8th edition")
    );
    assert_eq!(v["mcs_rpm"].as_f64(), Some(10500.0));
    assert_eq!(v["avl_um"].as_f64(), Some(25.4));
    let cases = v["cases"].as_array().unwrap();
    assert!(!cases.is_empty());
    for c in cases {
        for f in [
            "critical_speed_rpm",
            "a1_um",
            "scale_factor",
            "margin_pass",
            "vibration_pass",
            "clearances",
            "unbalances",
        ] {
            assert!(!c[f].is_null(), "case lacks {f}: {c}");
        }
        assert_eq!(c["clearances"].as_array().unwrap().len(), 3);
        let u = &c["unbalances"][0];
        // U = 2 × 6350 W/N with W in kg
        let w = u["w_kg"].as_f64().unwrap();
        let want = 2.0 * 6350.0 * w / 10500.0;
        assert!((u["magnitude_g_mm"].as_f64().unwrap() - want).abs() < 1e-9 * want);
    }
    // the new case fields; the 5665 rpm backward critical is not excited (no case)
    assert_eq!(cases[0]["whirl"], "forward");
    assert_eq!(cases[0]["peak_curve"], "major_axis");
    let bne = v["backward_not_excited_rpm"].as_array().unwrap();
    assert_eq!(bne.len(), 1, "{bne:?}");
    // both bearing tables end at 12000 rpm and the analysis runs to 125 % of trip: one
    // extrapolation warning per bearing (QA: only 'bearing 1' was named)
    let subjects: Vec<&str> = v["warnings"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|w| w["code"] == "extrapolation")
        .filter_map(|w| w["subject"].as_str())
        .collect();
    assert_eq!(subjects, ["bearing 1", "bearing 2"], "{}", v["warnings"]);
    let l = &v["level1"];
    // the two stages by the Level I formula at N = MCS
    let q = |p: f64, d: f64, h: f64, r: f64| p * 3.0 * 9.55 / (d * h * 10500.0) * r;
    let qa = q(450e3, 0.38, 0.018, 1.35) + q(450e3, 0.38, 0.015, 1.30);
    assert!((l["qa_n_m"].as_f64().unwrap() - qa).abs() < 1e-6 * qa);
    assert!(l["criteria"]["level2_required"].is_boolean());
    assert!(l["csr"].as_f64().unwrap() > 0.0);
    for f in ["api617_case1.svg", "api617_level1.svg", "api617_csr.svg"] {
        let s = std::fs::read_to_string(dir.join(f)).unwrap();
        assert!(s.contains("<svg"), "{f}");
    }
    // --report: Markdown with the tables and the plots, and the JSON
    let rep = std::env::temp_dir().join(format!("rotorlab-api617-rep-{}", std::process::id()));
    let (code, _, err) = run(&["api617", &model, "-q", "--report", rep.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let md = std::fs::read_to_string(rep.join("api617_report.md")).unwrap();
    for s in [
        "API 617 8th edition",
        "## Level I stability screen",
        "](api617_case1.svg)",
        "## Verdict",
    ] {
        assert!(md.contains(s), "missing {s} in the report");
    }
    assert!(rep.join("api617.json").exists() && rep.join("api617_csr.svg").exists());
    // the text report names the edition, the criteria and the verdict
    let (code, out, _) = run(&["api617", &model, "-q"]);
    assert_eq!(code, 0);
    for s in ["API 617 8th edition", "A_vl", "Q_A", "CSR", "overall:"] {
        assert!(out.contains(s), "missing {s} in {out}");
    }
}

/// A model without [design] speeds: a clear error naming the missing field; command-line
/// speeds make it work.
#[test]
fn api617_needs_speeds() {
    let model = repo("examples/friswell_5_9_1.toml");
    let (code, _, err) = run(&["api617", &model]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("design.min_speed") && err.contains("--min-speed"),
        "{err}"
    );
    let (code, _, err) = run(&[
        "api617",
        &model,
        "--min-speed",
        "5000rpm",
        "--mcs",
        "4000rpm",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("min_speed <= MCS"), "{err}");
}

/// ISO 21940-11: G 6.3, 100 kg, 3000 rpm → 2005.4 g·mm; plane allocation by the lever rule.
#[test]
fn iso21940_helper() {
    let v = json(&[
        "iso21940", "--grade", "G6.3", "--mass", "100kg", "--speed", "3000rpm", "--json",
    ]);
    assert!((v["u_per_g_mm"].as_f64().unwrap() - 2005.4).abs() < 0.05);
    assert!(v["edition"].as_str().unwrap().contains("21940-11"));
    let model = repo("examples/friswell_5_9_1.toml");
    let v = json(&[
        "iso21940", "--grade", "2.5", "--speed", "4000rpm", "--model", &model, "--planes", "2,4",
        "--json",
    ]);
    let p = v["planes"].as_array().unwrap();
    let total: f64 = p.iter().map(|x| x["u_per_g_mm"].as_f64().unwrap()).sum();
    assert!((total - v["u_per_g_mm"].as_f64().unwrap()).abs() < 1e-9 * total);
    // centre of mass z_c: plane 1 (z 0.5) carries (1.0 − z_c)/0.5 of U_per
    let zc = v["mass_center_z_m"].as_f64().unwrap();
    let share = p[0]["share"].as_f64().unwrap();
    assert!((share - ((1.0 - zc) / 0.5).clamp(0.3, 0.7)).abs() < 1e-12);
    let (code, _, err) = run(&[
        "iso21940", "--grade", "x", "--mass", "1kg", "--speed", "1rpm",
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("--grade"), "{err}");
    let (code, _, err) = run(&[
        "iso21940", "--grade", "1", "--speed", "1000rpm", "--model", &model, "--planes", "0,1",
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("not between the planes"), "{err}");
}

/// A rotor without `[[design.stages]]`: the Level I screen is skipped, so the analysis cannot
/// assess the rotor: `verdict` is `not_assessed` and `pass` false (it used to read PASS).
#[test]
fn api617_without_stages_is_not_assessed() {
    let path = std::env::temp_dir().join(format!("rotorlab-nostages-{}.toml", std::process::id()));
    let text = std::fs::read_to_string(repo("examples/api617_compressor.toml")).unwrap();
    let cut = text.find("[[design.stages]]").unwrap();
    let end = text.find("[[design.clearances]]").unwrap();
    std::fs::write(&path, format!("{}{}", &text[..cut], &text[end..])).unwrap();
    let v = json(&["api617", path.to_str().unwrap(), "--json", "-q"]);
    assert_eq!(v["verdict"], "not_assessed");
    assert_eq!(v["pass"], false);
    assert!(
        v["not_assessed"][0]
            .as_str()
            .unwrap()
            .contains("Level I stability screen not made")
    );
    let _ = std::fs::remove_file(&path);
}

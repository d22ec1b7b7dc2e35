//! `rotorlab bearing` after the QA of issue 4: warnings in the JSON (top level and per point),
//! `null` for quantities that do not apply, refused inputs (oversized grids, pivots on a pad
//! edge, unordered speeds, loads and load angles for types that take none, plot formats),
//! the long bearing's eccentricity limit, the laminar seal, the seal fit over backward whirl,
//! and the messages.

mod common;
use common::*;

use serde_json::Value;

/// A copy of an example with `from` replaced by `to`.
fn variant(example: &str, name: &str, from: &str, to: &str) -> String {
    let text = std::fs::read_to_string(repo(&format!("examples/bearings/{example}"))).unwrap();
    assert!(text.contains(from), "{example} has no '{from}'");
    let p = tmp(name);
    std::fs::write(&p, text.replace(from, to)).unwrap();
    p.display().to_string()
}

fn codes(ws: &Value) -> Vec<String> {
    ws.as_array()
        .unwrap()
        .iter()
        .map(|w| w["code"].as_str().unwrap().to_string())
        .collect()
}

/// M1: `warnings` at the top level (`{code, message, speeds_rpm}`) and per point
/// (`points[].warnings`, `{code, message}`), for the QA's three examples: a 2 cP oil plain
/// bearing at 20000 rpm (film Reynolds number 870·2094·0.05·75e-6/0.002 = 3416 above the
/// Taylor limit 41.2·√(0.05/75e-6) = 1064: `laminar_doubtful`), the labyrinth example
/// (`seal_frequency_dependent`), a zero-preload tilting pad loaded on a pad
/// (`singular_stiffness`); a clean run has an empty array.
#[test]
fn warnings_in_the_json() {
    let thin = variant(
        "plain_two_axial_groove.toml",
        "plain_2cP.toml",
        "viscosity = \"0.02 Pa*s\"",
        "viscosity = \"2 cP\"",
    );
    let v = json(&[
        "bearing",
        &thin,
        "--speeds",
        "5000rpm,20000rpm",
        "--load",
        "2kN",
        "--json",
        "-q",
    ]);
    let top = &v["warnings"];
    assert_eq!(codes(top), ["laminar_doubtful"], "{top}");
    assert!(
        top[0]["message"].as_str().unwrap().contains("3416"),
        "{top}"
    );
    assert_eq!(top[0]["speeds_rpm"], serde_json::json!([20000.0]));
    assert!(v["points"][0]["warnings"].as_array().unwrap().is_empty());
    assert_eq!(codes(&v["points"][1]["warnings"]), ["laminar_doubtful"]);

    let lab = repo("examples/bearings/labyrinth_ross_rotor_teeth.toml");
    let v = json(&["bearing", &lab, "--speeds", "8000rpm", "--json", "-q"]);
    assert!(codes(&v["warnings"]).contains(&"seal_frequency_dependent".to_string()));
    assert!(codes(&v["points"][0]["warnings"]).contains(&"seal_frequency_dependent".to_string()));

    let tp = tmp("tp_4_lop_no_preload.toml");
    std::fs::write(
        &tp,
        "type = \"tilting-pad\"\ndiameter = \"100 mm\"\nlength = \"50 mm\"\nclearance = \"100 um\"\nviscosity = \"0.02 Pa*s\"\npads = 4\narc = \"80 deg\"\npreload = 0.0\nload_on = \"pad\"\n",
    )
    .unwrap();
    let v = json(&[
        "bearing",
        tp.to_str().unwrap(),
        "--speeds",
        "3000rpm",
        "--load",
        "5kN",
        "--json",
        "-q",
    ]);
    assert_eq!(codes(&v["warnings"]), ["singular_stiffness"]);
    assert_eq!(v["warnings"][0]["speeds_rpm"], serde_json::json!([3000.0]));

    let short = repo("examples/bearings/short_friswell_p181.toml");
    let v = json(&[
        "bearing", &short, "--speeds", "1000rpm", "--load", "525N", "--json",
    ]);
    assert_eq!(v["warnings"], serde_json::json!([]));
    assert_eq!(v["points"][0]["warnings"], serde_json::json!([]));
}

/// M2: the Kanki & Kawakami seal with a 5 Pa·s liquid (axial Reynolds number about 0.7)
/// warns `seal_laminar`; the water seal does not.
#[test]
fn laminar_seal_warns() {
    let thick = variant(
        "seal_kanki_kawakami.toml",
        "seal_5Pas.toml",
        "viscosity = \"0.878 cP\"",
        "viscosity = \"5 Pa*s\"",
    );
    let (code, out, err) = run(&["bearing", &thick, "--speeds", "2000rpm", "--json"]);
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("not turbulent"), "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    assert!(codes(&v["warnings"]).contains(&"seal_laminar".to_string()));
    let water = repo("examples/bearings/seal_kanki_kawakami.toml");
    let v = json(&["bearing", &water, "--speeds", "2000rpm", "--json"]);
    assert!(!codes(&v["warnings"]).contains(&"seal_laminar".to_string()));
}

/// L1, the QA's reproduction: at 2000 rpm the `--whirl 0Hz..66.6667Hz:21` table gives the
/// exact impedance at backward whirl, `H(−ω) = conj(Z_d + i Z_c)` with
/// `Z_d = (K(ω) − ω²M) + iωC(ω)`, `Z_c = (k(ω) − ω²m) + iωc(ω)` (the table's construction,
/// docs/bearings.md). The constant K, k, C, c, M, m of the point missed it by 6.3 % of |H|
/// while `impedance_fit_residual` said 0.18 %; now the fit covers −2Ω…2Ω and the miss at
/// every backward frequency is within the residual (×1.5: the table's frequencies fall
/// between the fit's), which stays below the 2 % warning level (no warning).
#[test]
fn seal_fit_covers_backward_whirl() {
    let seal = repo("examples/bearings/seal_kanki_kawakami.toml");
    let v = json(&[
        "bearing",
        &seal,
        "--speeds",
        "2000rpm",
        "--whirl",
        "0Hz..66.6667Hz:21",
        "--json",
    ]);
    let p = &v["points"][0];
    let g = |m: &str, i: usize, j: usize| p[m][i][j].as_f64().unwrap();
    let res = p["impedance_fit_residual"].as_f64().unwrap();
    // complex numbers as (re, im)
    let fit = |w: f64| {
        (
            g("K", 0, 0) + g("C", 0, 1) * w - g("M", 0, 0) * w * w,
            -g("K", 0, 1) + g("C", 0, 0) * w + g("M", 0, 1) * w * w,
        )
    };
    let (mut hmax, mut miss) = (0.0f64, 0.0f64);
    for q in v["whirl"].as_array().unwrap() {
        let w = q["whirl_hz"].as_f64().unwrap() * 2.0 * std::f64::consts::PI;
        let t = |m: &str, i: usize, j: usize| q[m][i][j].as_f64().unwrap();
        let (a, b) = (t("K", 0, 0) - w * w * t("M", 0, 0), w * t("C", 0, 0));
        let (c, d) = (t("K", 0, 1) - w * w * t("M", 0, 1), w * t("C", 0, 1));
        // H(ω) = Z_d − i Z_c, H(−ω) = conj(Z_d + i Z_c)
        let hf = (a + d, b - c);
        let hb = (a - d, -(b + c));
        hmax = hmax.max(hf.0.hypot(hf.1)).max(hb.0.hypot(hb.1));
        let f = fit(-w);
        miss = miss.max((hb.0 - f.0).hypot(hb.1 - f.1));
    }
    let miss = miss / hmax;
    println!("backward whirl miss {miss:.4e}, fit residual {res:.4e}");
    assert!(miss <= 1.5 * res, "{miss} vs {res}");
    assert!(res < 0.02);
    assert!(!codes(&v["warnings"]).contains(&"seal_frequency_dependent".to_string()));
}

/// H2, H3, M3: refused quickly with the field, the value and the limit — the tilting pad
/// with `offset = 0.0` (hung), a plain bearing's `grid = [100000, 10000]` (OOM-killed) and
/// `[4000, 400]` (over a minute), a tilting pad's oversized grid; the long bearing at
/// 100 MN (ε = 0.9994 before) stops at ε = 0.995 like the short one.
#[test]
fn oversized_and_impossible_inputs_are_refused() {
    let tp = variant(
        "tilting_pad_4_lbp.toml",
        "tp_offset0.toml",
        "offset = 0.5",
        "offset = 0.0",
    );
    let (code, _, err) = run(&["bearing", &tp, "--speeds", "3000rpm", "--load", "5kN"]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("pads[0].offset") && err.contains("leading edge"),
        "{err}"
    );
    for (name, grid, cells) in [
        ("p_huge.toml", "[100000, 10000]", "1000000000 cells"),
        ("p_big.toml", "[4000, 400]", "1600000 cells"),
    ] {
        let p = variant(
            "plain_two_axial_groove.toml",
            name,
            "grid = [72, 12]",
            &format!("grid = {grid}"),
        );
        let (code, _, err) = run(&["bearing", &p, "--speeds", "3000rpm", "--load", "5kN"]);
        assert_eq!(code, 2, "{err}");
        assert!(
            err.contains("grid: ") && err.contains(cells) && err.contains("60000 in all"),
            "{err}"
        );
    }
    let tpg = variant(
        "tilting_pad_4_lbp.toml",
        "tp_grid.toml",
        "offset = 0.5",
        "offset = 0.5\ngrid = [720, 40]",
    );
    let (code, _, err) = run(&["bearing", &tpg, "--speeds", "3000rpm", "--load", "5kN"]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("28800 cells") && err.contains("15000 in all"),
        "{err}"
    );
    let long = repo("examples/bearings/long_plain.toml");
    let (code, _, err) = run(&["bearing", &long, "--speeds", "3000rpm", "--load", "100MN"]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("no equilibrium") && err.contains("eccentricity ratio reached 0.995"),
        "{err}"
    );
}

/// L5: `null` where a quantity does not apply (ball and magnetic bearings: no eccentricity,
/// no film; they were 0.0 and the AMB's air gap); `--load-angle` refused like `--load` for
/// the types that take no load; L7: the AMB's own reason for refusing a load.
#[test]
fn null_quantities_and_loads_refused() {
    let ball = repo("examples/bearings/ball_6205.toml");
    let v = json(&[
        "bearing", &ball, "--speeds", "1800rpm", "--load", "2kN", "--json",
    ]);
    assert!(
        v["points"][0]["min_film_m"].is_null() && v["points"][0]["eccentricity_ratio"].is_null()
    );
    let amb = repo("examples/bearings/amb_pid.toml");
    let v = json(&["bearing", &amb, "--speeds", "1000rpm", "--json"]);
    assert!(
        v["points"][0]["min_film_m"].is_null() && v["points"][0]["eccentricity_ratio"].is_null()
    );
    let (code, _, err) = run(&["bearing", &amb, "--speeds", "1000rpm", "--load", "5kN"]);
    assert_eq!(code, 2);
    assert!(
        err.contains("bias currents") && !err.contains("eccentricity_ratio"),
        "{err}"
    );
    for def in [
        "seal_kanki_kawakami.toml",
        "sfd_short_cavitated.toml",
        "labyrinth_ross_rotor_teeth.toml",
    ] {
        let (code, _, err) = run(&[
            "bearing",
            &repo(&format!("examples/bearings/{def}")),
            "--speeds",
            "2000rpm",
            "--load-angle",
            "0deg",
        ]);
        assert_eq!(code, 2, "{def}: {err}");
        assert!(
            err.contains("--load-angle") && err.contains("takes no load"),
            "{err}"
        );
    }
}

/// L6 and L7: unordered speeds refused in rpm; a negative whirl frequency reported in Hz;
/// `--pressure` for a seal says seals have no pressure field; `--plot x.pdf` refused (it
/// wrote SVG); the points of an rpm range print as exact rpm (999.9999999999999 before); the
/// viscosity from `oil` and `temperature` is reported (ISO VG 32 at 40 °C: 32 mm²/s × 870
/// kg/m³ = 0.02784 Pa·s).
#[test]
fn inputs_and_messages() {
    let plain = repo("examples/bearings/plain_two_axial_groove.toml");
    let (code, _, err) = run(&[
        "bearing",
        &plain,
        "--speeds",
        "3000rpm,1000rpm,6000rpm",
        "--load",
        "5kN",
    ]);
    assert_eq!(code, 2);
    assert!(
        err.contains("speeds must be strictly increasing, but 1000 rpm follows 3000 rpm"),
        "{err}"
    );
    let seal = repo("examples/bearings/seal_kanki_kawakami.toml");
    let (code, _, err) = run(&["bearing", &seal, "--speeds", "2000rpm", "--whirl=-5Hz"]);
    assert_eq!(code, 2);
    assert!(
        err.contains("whirl frequency -5 Hz") && !err.contains("rpm"),
        "{err}"
    );
    let svg = tmp("seal_p.svg");
    let (code, _, err) = run(&[
        "bearing",
        &seal,
        "--speeds",
        "2000rpm",
        "--pressure",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("not available for seals"), "{err}");
    let pdf = tmp("x.pdf");
    let (code, _, err) = run(&[
        "bearing",
        &plain,
        "--speeds",
        "3000rpm",
        "--load",
        "5kN",
        "--plot",
        pdf.to_str().unwrap(),
    ]);
    assert_eq!(code, 2);
    assert!(
        err.contains(".pdf") && err.contains("(.svg) or PNG (.png)"),
        "{err}"
    );
    assert!(!pdf.exists());
    let csv = tmp("range.csv");
    let v = json(&[
        "bearing",
        &plain,
        "--speeds",
        "1000rpm..6000rpm:11",
        "--load",
        "5kN",
        "--json",
        "--csv",
        csv.to_str().unwrap(),
    ]);
    let rpm: Vec<f64> = v["points"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["speed_rpm"].as_f64().unwrap())
        .collect();
    let want: Vec<f64> = (0..11).map(|k| 1000.0 + 500.0 * k as f64).collect();
    assert_eq!(rpm, want);
    let text = std::fs::read_to_string(&csv).unwrap();
    assert!(text.lines().nth(1).unwrap().starts_with("1000,"), "{text}");
    let oil = variant(
        "plain_two_axial_groove.toml",
        "plain_oil.toml",
        "viscosity = \"0.02 Pa*s\"",
        "oil = \"ISO VG 32\"\ntemperature = \"40 degC\"",
    );
    let v = json(&[
        "bearing", &oil, "--speeds", "3000rpm", "--load", "5kN", "--json",
    ]);
    let mu = v["viscosity_pa_s"].as_f64().unwrap();
    assert!((mu / (32e-6 * 870.0) - 1.0).abs() < 1e-12, "{mu}");
    let (code, out, err) = run(&["bearing", &oil, "--speeds", "3000rpm", "--load", "5kN"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("viscosity 0.02784 Pa*s"), "{out}");
}

//! Ill-conditioning, non-independent planes (Darlow) and bad input.

#![allow(clippy::needless_range_loop)]

use num_complex::Complex64 as C64;
use rotorlab_balance::job::Method;
use rotorlab_balance::{BalanceError, BalanceOptions, balance, parse_job};

/// Two planes, three sensors; plane 2's coefficients are plane 1's times (1 + ε e^{iφ}), so
/// the planes are nearly parallel. `extra` goes into [solve].
fn parallel_job(eps: f64, extra: &str) -> String {
    let a1 = ["10@20", "6@140", "3@250"];
    let a2: Vec<String> = a1
        .iter()
        .enumerate()
        .map(|(k, s)| {
            let (m, a) = s.split_once('@').unwrap();
            let m: f64 = m.parse().unwrap();
            let a: f64 = a.parse().unwrap();
            // scale by 0.8 and perturb the angle by eps·(k−1) rad
            format!("{}@{}", 0.8 * m, a + (eps * (k as f64 - 1.0)).to_degrees())
        })
        .collect();
    format!(
        "[machine]\nspeed = \"3000 rpm\"\n[[planes]]\nname = \"A\"\nradius = \"100 mm\"\n[[planes]]\nname = \"B\"\nradius = \"100 mm\"\n\
         [[sensors]]\nname = \"s1\"\nunits = \"um pp\"\n[[sensors]]\nname = \"s2\"\nunits = \"um pp\"\n[[sensors]]\nname = \"s3\"\nunits = \"um pp\"\n\
         [[coefficients]]\nplane = \"A\"\nunits = \"um pp per g\"\nvalues = {{ s1 = \"{}\", s2 = \"{}\", s3 = \"{}\" }}\n\
         [[coefficients]]\nplane = \"B\"\nunits = \"um pp per g\"\nvalues = {{ s1 = \"{}\", s2 = \"{}\", s3 = \"{}\" }}\n\
         [[runs]]\nname = \"as found\"\nreadings = {{ s1 = \"50@30\", s2 = \"40@100\", s3 = \"20@300\" }}\n[solve]\n{extra}",
        a1[0], a1[1], a1[2], a2[0], a2[1], a2[2]
    )
}

/// Issue acceptance: two nearly parallel planes are detected and reported. Darlow's
/// significance of the second plane is |sin| of the angle between the two coefficient
/// vectors: for a perturbation ε of the angles it is of order ε, far below 0.2; the condition
/// number grows like 1/ε. Independent planes (ε large) give no warning.
#[test]
fn nearly_parallel_planes() {
    let r = balance(
        &parse_job(&parallel_job(0.01, ""), None).unwrap(),
        &BalanceOptions::default(),
    )
    .unwrap();
    let codes: Vec<&str> = r.warnings.iter().map(|w| w.code.as_str()).collect();
    assert!(codes.contains(&"non_independent_planes"), "{codes:?}");
    assert!(codes.contains(&"ill_conditioned"), "{codes:?}");
    assert!(r.condition_number.unwrap() > 100.0);
    let dep: Vec<_> = r
        .plane_independence
        .iter()
        .filter(|p| p.dependent)
        .collect();
    assert_eq!(dep.len(), 1);
    assert_eq!(dep[0].plane, "B"); // the smaller column comes second in Darlow's order
    assert!(dep[0].significance < 0.02, "{}", dep[0].significance);
    assert!(r.warnings.iter().any(|w| w.message.contains("drop_planes")));
    // the large, cancelling corrections that ill-conditioning gives
    assert!(r.corrections[0].mass > 10.0 * 50.0 / 10.0);
    // dropping the plane (by hand or automatically) removes the warning
    for extra in ["drop_planes = [\"B\"]\n", "auto_drop = true\n"] {
        let r = balance(
            &parse_job(&parallel_job(0.01, extra), None).unwrap(),
            &BalanceOptions::default(),
        )
        .unwrap();
        assert!(r.planes[1].dropped, "{extra}");
        assert_eq!(r.corrections[1].mass, 0.0);
        assert!(
            !r.warnings
                .iter()
                .any(|w| w.code == "non_independent_planes")
        );
    }
    let ok = balance(
        &parse_job(&parallel_job(1.0, ""), None).unwrap(),
        &BalanceOptions::default(),
    )
    .unwrap();
    assert!(
        !ok.warnings
            .iter()
            .any(|w| w.code == "non_independent_planes" || w.code == "ill_conditioned"),
        "{:?}",
        ok.warnings
    );
    // Darlow significance against the closed form: two columns u, v: sig(v) = sin of the
    // angle between them = sqrt(1 − |u^H v|²/(|u|²|v|²))
    use num_complex::Complex64 as C64;
    let u = [
        C64::from_polar(10.0, 0.3),
        C64::from_polar(6.0, 2.4),
        C64::from_polar(3.0, 4.4),
    ];
    let v = [
        C64::from_polar(8.0, 0.2),
        C64::from_polar(4.8, 2.4),
        C64::from_polar(2.4, 4.6),
    ];
    let m = faer::Mat::from_fn(3, 2, |i, j| if j == 0 { u[i] } else { v[i] });
    let s = rotorlab_balance::solve::darlow(&m);
    let uv: C64 = u.iter().zip(&v).map(|(a, b)| a.conj() * b).sum();
    let nu: f64 = u.iter().map(|a| a.norm_sqr()).sum();
    let nv: f64 = v.iter().map(|a| a.norm_sqr()).sum();
    let want = (1.0 - uv.norm_sqr() / (nu * nv)).sqrt();
    assert_eq!(s[0].column, 0);
    assert!(
        (s[1].significance - want).abs() < 1e-12,
        "{} vs {want}",
        s[1].significance
    );
}

fn err(text: &str) -> BalanceError {
    match parse_job(text, None) {
        Err(e) => e,
        Ok(job) => balance(&job, &BalanceOptions::default()).expect_err("expected an error"),
    }
}

const HEAD: &str = "[machine]\nspeed = \"3000 rpm\"\n[[planes]]\nname = \"P\"\nradius = \"100 mm\"\n[[sensors]]\nname = \"S\"\nunits = \"um pp\"\n";

/// Bad input (issue acceptance): a trial run with no change in the reading, fewer readings
/// than planes (must warn), an angle outside any sane range, inconsistent units. Each error
/// names the field and the value.
#[test]
fn bad_input() {
    // no change: the influence coefficient would be zero
    let e = err(&format!(
        "{HEAD}[[runs]]\nname = \"as found\"\nreadings = {{ S = \"40@120\" }}\n[[runs]]\nname = \"trial\"\nadd = [{{ name = \"T\", plane = \"P\", weight = \"10 g@0\" }}]\nreadings = {{ S = \"40@120\" }}\n"
    ));
    let m = e.to_string();
    assert!(
        m.contains("runs[1]") && m.contains("no reading changed") && m.contains("zero"),
        "{m}"
    );
    assert!(e.is_input());
    // a weak trial is a warning, not an error
    let job = parse_job(&format!(
        "{HEAD}[[runs]]\nname = \"as found\"\nreadings = {{ S = \"40@120\" }}\n[[runs]]\nname = \"trial\"\nadd = [{{ name = \"T\", plane = \"P\", weight = \"10 g@0\" }}]\nreadings = {{ S = \"41@121\" }}\n"
    ), None).unwrap();
    let r = balance(&job, &BalanceOptions::default()).unwrap();
    assert!(r.warnings.iter().any(|w| w.code == "weak_trial"));
    // and its correction is |V0| / |V1 − V0| = 32.66 × the trial weight (single plane, by
    // hand): warned as uncertain
    let ratio = 40.0
        / (C64::from_polar(41.0, 121f64.to_radians()) - C64::from_polar(40.0, 120f64.to_radians()))
            .norm();
    let w = r
        .warnings
        .iter()
        .find(|w| w.code == "correction_much_larger_than_trial")
        .expect("correction warning");
    assert!(
        w.message.contains(&format!("{ratio:.0} ×")),
        "{}",
        w.message
    );
    assert!((r.corrections[0].mass / 10.0 - ratio).abs() < 1e-6 * ratio);
    // an angle outside any sane range
    let m = err(&format!(
        "{HEAD}[[runs]]\nname = \"as found\"\nreadings = {{ S = \"40@1200\" }}\n"
    ))
    .to_string();
    assert!(
        m.contains("runs[0].readings.S") && m.contains("'40@1200'") && m.contains("-360..360"),
        "{m}"
    );
    let m = err(&format!(
        "{HEAD}[[runs]]\nname = \"a\"\nreadings = {{ S = \"40@10\" }}\n[[runs]]\nname = \"t\"\nadd = [{{ plane = \"P\", weight = \"10 g@-400\" }}]\nreadings = {{ S = \"50@10\" }}\n"
    ))
    .to_string();
    assert!(
        m.contains("runs[1].add[0].weight") && m.contains("-400"),
        "{m}"
    );
    // inconsistent units: a velocity reading for a displacement sensor, a weight in mm, mixed
    // sensor quantities in plain least squares, coefficients in other units than the sensor's
    let m = err(&format!(
        "{HEAD}[[runs]]\nname = \"as found\"\nreadings = {{ S = \"4 mm/s@10\" }}\n"
    ))
    .to_string();
    assert!(
        m.contains("inconsistent units") && m.contains("mm/s"),
        "{m}"
    );
    let m = err(&format!(
        "{HEAD}[[runs]]\nname = \"a\"\nreadings = {{ S = \"40@10\" }}\n[[runs]]\nname = \"t\"\nadd = [{{ plane = \"P\", weight = \"10 mm@0\" }}]\nreadings = {{ S = \"50@10\" }}\n"
    ))
    .to_string();
    assert!(
        m.contains("inconsistent units") && m.contains("'mm'"),
        "{m}"
    );
    let m = err(&format!(
        "{HEAD}[[sensors]]\nname = \"V\"\nunits = \"mm/s rms\"\n[[runs]]\nname = \"a\"\nreadings = {{ S = \"40@10\", V = \"3@50\" }}\n[[runs]]\nname = \"t\"\nadd = [{{ plane = \"P\", weight = \"10 g@0\" }}]\nreadings = {{ S = \"50@10\", V = \"4@60\" }}\n"
    ))
    .to_string();
    assert!(
        m.contains("inconsistent units") && m.contains("different quantities"),
        "{m}"
    );
    let m = err(&format!(
        "{HEAD}[[coefficients]]\nplane = \"P\"\nunits = \"mm/s rms per g\"\nvalues = {{ S = \"1@0\" }}\n[[runs]]\nname = \"a\"\nreadings = {{ S = \"40@10\" }}\n"
    ))
    .to_string();
    assert!(m.contains("inconsistent units"), "{m}");
    // a weight without a unit, a sensor without amplitude kind, a bare-number speed
    assert!(err(&format!("{HEAD}[[runs]]\nname = \"a\"\nreadings = {{ S = \"40@10\" }}\n[[runs]]\nname = \"t\"\nadd = [{{ plane = \"P\", weight = \"10@0\" }}]\nreadings = {{ S = \"50@10\" }}\n")).to_string().contains("no unit"));
    assert!(err("[machine]\nspeed = \"3000 rpm\"\n[[planes]]\nname = \"P\"\n[[sensors]]\nname = \"S\"\nunits = \"um\"\n").to_string().contains("amplitude kind"));
    assert!(
        err("[machine]\nspeed = \"3000\"\n[[planes]]\nname = \"P\"\n")
            .to_string()
            .contains("machine.speed")
    );
    // mixed phase and phase-less readings; removing a weight that is not on the rotor
    assert!(err(&format!("{HEAD}[[runs]]\nname = \"a\"\nreadings = {{ S = \"40@10\" }}\n[[runs]]\nname = \"t\"\nadd = [{{ plane = \"P\", weight = \"10 g@0\" }}]\nreadings = {{ S = 50 }}\n")).to_string().contains("have a phase"));
    assert!(
        err(&format!(
            "{HEAD}[[runs]]\nname = \"a\"\nremove = [\"T9\"]\nreadings = {{ S = \"40@10\" }}\n"
        ))
        .to_string()
        .contains("'T9' is not on the rotor")
    );
    // a plane with no trial run and no coefficients
    let m = err(&format!(
        "{HEAD}[[planes]]\nname = \"Q\"\nradius = \"1 mm\"\n[[runs]]\nname = \"a\"\nreadings = {{ S = \"40@10\" }}\n[[runs]]\nname = \"t\"\nadd = [{{ plane = \"P\", weight = \"10 g@0\" }}]\nreadings = {{ S = \"50@10\" }}\n"
    ))
    .to_string();
    assert!(m.contains("'Q' has no trial run"), "{m}");
}

/// Issue acceptance: fewer readings than planes for least squares must not pass silently.
#[test]
fn fewer_readings_than_planes_warns() {
    let t = format!(
        "{HEAD}[[planes]]\nname = \"Q\"\nradius = \"100 mm\"\n[[runs]]\nname = \"a\"\nreadings = {{ S = \"40@10\" }}\n\
         [[runs]]\nname = \"t1\"\nadd = [{{ name = \"T1\", plane = \"P\", weight = \"10 g@0\" }}]\nreadings = {{ S = \"50@10\" }}\n\
         [[runs]]\nname = \"t2\"\nremove = [\"T1\"]\nadd = [{{ name = \"T2\", plane = \"Q\", weight = \"10 g@0\" }}]\nreadings = {{ S = \"30@40\" }}\n"
    );
    let job = parse_job(&t, None).unwrap();
    for m in [Method::LeastSquares, Method::MinMax] {
        let r = balance(
            &job,
            &BalanceOptions {
                method: Some(m),
                ..Default::default()
            },
        )
        .unwrap();
        let w = r
            .warnings
            .iter()
            .find(|w| w.code == "underdetermined")
            .expect("warning");
        assert!(
            w.message.contains("1 reading(s) for 2 unknown(s)"),
            "{}",
            w.message
        );
        assert!(r.condition_number.is_none());
        // the correction still zeroes the one reading
        assert!(
            r.predicted_residual[0].amplitude < 1e-6 * r.predicted_residual[0].as_found_amplitude
        );
    }
}

/// Two planes, two sensors, the Brüel & Kjær trial sequence (T1 added, then T1 removed and T2
/// added) with the second trial's readings replaced.
fn two_plane_job(trial2: &str) -> String {
    format!(
        "[machine]\nspeed = \"1480 rpm\"\n[[planes]]\nname = \"P1\"\nradius = \"150 mm\"\n[[planes]]\nname = \"P2\"\nradius = \"150 mm\"\n\
         [[sensors]]\nname = \"S1\"\nunits = \"um pp\"\n[[sensors]]\nname = \"S2\"\nunits = \"um pp\"\n\
         [[runs]]\nname = \"as found\"\nreadings = {{ S1 = \"170@112\", S2 = \"53@78\" }}\n\
         [[runs]]\nname = \"trial P1\"\nadd = [{{ name = \"T1\", plane = \"P1\", weight = \"1.15 g@0\" }}]\nreadings = {{ S1 = \"235@94\", S2 = \"58@68\" }}\n\
         [[runs]]\nname = \"trial P2\"\nremove = [\"T1\"]\nadd = [{{ name = \"T2\", plane = \"P2\", weight = \"1.15 g@0\" }}]\nreadings = {trial2}\n"
    )
}

/// A trial is judged by its fitted coefficient, not by comparing consecutive runs.
/// (a) The P2 trial's readings equal the as-found ones: α(P2) = (B2 − A)/T2 = 0 exactly, an
/// error naming the run and the plane (it used to pass, with a zero correction, because its
/// readings differ from the run before). (b) The P2 trial's readings equal the P1 trial's:
/// α(P2) = (B1 − A)/T2 = α(P1) ≠ 0 — legitimate data from two planes with the same effect,
/// which must be solved and reported by Darlow's test (significance 0 for parallel columns),
/// not refused as "nothing changed".
#[test]
fn trial_effect_is_judged_by_its_coefficient() {
    let e = err(&two_plane_job("{ S1 = \"170@112\", S2 = \"53@78\" }"));
    let m = e.to_string();
    assert!(
        e.is_input()
            && m.contains("runs[2]")
            && m.contains("'P2'")
            && m.contains("no reading changed"),
        "{m}"
    );
    let job = parse_job(&two_plane_job("{ S1 = \"235@94\", S2 = \"58@68\" }"), None).unwrap();
    let r = balance(&job, &BalanceOptions::default()).unwrap();
    let p2 = r
        .plane_independence
        .iter()
        .find(|s| s.plane == "P2")
        .expect("P2 in the independence table");
    // parallel columns: the remainder is round-off
    assert!(p2.significance < 1e-6 && p2.dependent, "{p2:?}");
    assert!(
        r.warnings
            .iter()
            .any(|w| w.code == "non_independent_planes"),
        "{:?}",
        r.warnings
    );
}

/// A column of round-off (a plane with no effect of its own) has significance 0, not the
/// ratio of two round-off numbers.
#[test]
fn darlow_zero_column_is_dependent() {
    let m = faer::Mat::from_fn(2, 2, |i, j| {
        if j == 0 {
            C64::new(1.0 + i as f64, 0.5)
        } else {
            C64::new(1e-17 * (1.0 + i as f64), -3e-17)
        }
    });
    let s = rotorlab_balance::solve::darlow(&m);
    assert_eq!(s[1].column, 1);
    assert_eq!(s[1].significance, 0.0);
}

/// QA: a trial weight of 0 g gave "plane 'P' has no trial run"; `max_weight = "0 g"` gave 0 g
/// corrections with meaningless angles. Both are refused, naming the field, the run or plane
/// and the value; a negative one was refused before (parse) and still is.
#[test]
fn zero_trial_weight_and_zero_limit() {
    let run = |w: &str| {
        format!(
            "{HEAD}[[runs]]\nname = \"as found\"\nreadings = {{ S = \"80@130\" }}\n[[runs]]\nname = \"trial\"\nadd = [{{ name = \"T\", plane = \"P\", weight = \"{w}\" }}]\nreadings = {{ S = \"83.8@112.6\" }}\n"
        )
    };
    for w in ["0 g@0", "0 g*mm@45", "0.0 oz@10"] {
        let e = err(&run(w));
        let m = e.to_string();
        let mag = w.split('@').next().unwrap();
        assert!(
            m.starts_with(&format!(
                "runs[1].add[0].weight: trial weight {mag} must be > 0 (run 'trial', plane 'P')"
            )),
            "{m}"
        );
        assert!(e.is_input());
    }
    assert!(
        err(&run("-10 g@0"))
            .to_string()
            .contains("runs[1].add[0].weight")
    );
    // the same job with a real trial weight balances
    let job = parse_job(&run("10 g@0"), None).unwrap();
    assert!(balance(&job, &BalanceOptions::default()).is_ok());
    // max_weight
    let limited = |lim: &str| {
        run("10 g@0").replace(
            "radius = \"100 mm\"\n",
            &format!("radius = \"100 mm\"\nmax_weight = \"{lim}\"\n"),
        )
    };
    for lim in ["0 g", "0 g*mm"] {
        let m = err(&limited(lim)).to_string();
        assert!(
            m.starts_with(&format!(
                "planes[0].max_weight: plane 'P': max_weight '{lim}' must be > 0"
            )),
            "{m}"
        );
    }
    assert!(
        err(&limited("-1 g"))
            .to_string()
            .starts_with("planes[0].max_weight")
    );
    let job = parse_job(&limited("5 g"), None).unwrap();
    let r = balance(&job, &BalanceOptions::default()).unwrap();
    assert!(r.corrections[0].at_limit && (r.corrections[0].mass - 5.0).abs() < 1e-6);
}

/// QA: the inconsistent-units errors lowercased the sensor names ('s1' for a sensor named S1);
/// they keep the user's spelling, and the quantity gets its article ("an acceleration unit").
#[test]
fn unit_errors_keep_sensor_names() {
    let four = "[machine]\nspeed = \"3000 rpm\"\n[[planes]]\nname = \"P\"\nradius = \"100 mm\"\n\
                [[sensors]]\nname = \"S1\"\nunits = \"um pp\"\n[[sensors]]\nname = \"Brg-Outboard\"\nunits = \"mm/s pk\"\n\
                [[runs]]\nname = \"as found\"\nreadings = { S1 = \"40@10\", Brg-Outboard = \"3@50\" }\n\
                [[runs]]\nname = \"t\"\nadd = [{ plane = \"P\", weight = \"10 g@0\" }]\nreadings = { S1 = \"50@10\", Brg-Outboard = \"4@60\" }\n";
    let m = err(four).to_string();
    assert!(
        m.contains("('S1' displacement, 'Brg-Outboard' velocity)"),
        "{m}"
    );
    let m = err(&format!(
        "{HEAD}[[runs]]\nname = \"as found\"\nreadings = {{ S = \"4 g@10\" }}\n"
    ))
    .to_string();
    assert!(
        m.contains("'g' is an acceleration unit but the sensor measures displacement in um pk-pk"),
        "{m}"
    );
}

/// The predicted residual of an exact fit (as many readings as planes) is zero up to round-off
/// (a square, nonsingular system solved exactly); its phase is then noise and
/// `phase_is_defined` says so. With more readings than planes (Goodman, least squares) the
/// residual is not zero and its phase is defined.
#[test]
fn residual_phase_of_an_exact_fit() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/balancing");
    let exact = rotorlab_balance::balance_file(
        &dir.join("two_plane_trial_runs.toml"),
        &BalanceOptions::default(),
    )
    .unwrap();
    assert_eq!(exact.predicted_residual.len(), 2);
    for p in &exact.predicted_residual {
        assert!(
            p.amplitude <= 1e-12 * p.as_found_amplitude,
            "{}",
            p.amplitude
        );
        assert!(!p.phase_is_defined());
        assert!(p.angle_deg.is_finite());
    }
    let ls = rotorlab_balance::balance_file(&dir.join("goodman.toml"), &BalanceOptions::default())
        .unwrap();
    assert!(ls.predicted_residual.iter().all(|p| p.phase_is_defined()));
}

/// A balancing speed written as a bare TOML number (QA round four: `speed = 1800` gave TOML's
/// "invalid type: integer `1800`, expected a string"): the error names the field and the
/// units a speed needs, for `speed`, `speeds[k]` and `service_speed`.
#[test]
fn bare_speed_names_its_field() {
    let rest = "[[planes]]\nname = \"P\"\nradius = \"100 mm\"\n[[sensors]]\nname = \"S\"\nunits = \"um pp\"\n[[runs]]\nname = \"as found\"\nreadings = { S = \"40@120\" }\n";
    for (machine, field) in [
        ("speed = 1800", "machine.speed"),
        ("speeds = [\"1500 rpm\", 3000]", "machine.speeds[1]"),
        (
            "speed = \"3000 rpm\"\nservice_speed = 3600",
            "machine.service_speed",
        ),
    ] {
        let m = err(&format!("[machine]\n{machine}\n{rest}")).to_string();
        assert!(
            m.starts_with(&format!("{field}: ")) && m.contains("has no unit") && m.contains("rpm"),
            "{m}"
        );
        assert_eq!(m.matches(field).count(), 1, "{m}");
    }
}

/// Angles written as bare TOML numbers (`first_hole = 22.5`, `positions = [0, 90.5]`) are
/// degrees, as the same text in quotes is ("22.5", documented); they gave TOML's "invalid
/// type: float, expected a string". The hole positions equal those of the quoted form.
#[test]
fn bare_angles_are_degrees() {
    let job = |planes: &str| {
        parse_job(
            &format!("[machine]\nspeed = \"3000 rpm\"\n{planes}[[sensors]]\nname = \"S\"\nunits = \"um pp\"\n[[runs]]\nname = \"as found\"\nreadings = {{ S = \"40@120\" }}\n"),
            None,
        )
        .unwrap_or_else(|e| panic!("{e}"))
    };
    let a = job("[[planes]]\nname = \"P\"\nradius = \"100 mm\"\nholes = 8\nfirst_hole = 22.5\n");
    let b = job(
        "[[planes]]\nname = \"P\"\nradius = \"100 mm\"\nholes = 8\nfirst_hole = \"22.5 deg\"\n",
    );
    assert_eq!(a.planes[0].positions_deg, b.planes[0].positions_deg);
    assert_eq!(a.planes[0].positions_deg.as_ref().unwrap()[1], 67.5);
    let c =
        job("[[planes]]\nname = \"P\"\nradius = \"100 mm\"\npositions = [0, 90.5, \"180 deg\"]\n");
    assert_eq!(c.planes[0].positions_deg, Some(vec![0.0, 90.5, 180.0]));
}

//! Bad input gives a typed error that names the element and field: gear ratio ≤ 0, a branch that
//! closes a loop, an element connected to nothing, a zero inertia on a free end, unknown names,
//! missing units, impossible values and requests the train cannot satisfy.

use rotorlab_torsion::{Options, TorsionError, analyse, parse};

fn err(text: &str) -> TorsionError {
    match parse(text, "bad.toml").and_then(|t| analyse(&t, &Options::default())) {
        Ok(_) => panic!("accepted:\n{text}"),
        Err(e) => e,
    }
}

fn invalid(text: &str, field: &str, words: &[&str]) {
    let e = err(text);
    let TorsionError::Invalid { field: f, message } = &e else {
        panic!("not an Invalid error: {e:?}");
    };
    assert_eq!(f, field, "{e}");
    for w in words {
        assert!(message.contains(w), "'{w}' not in: {message}");
    }
    assert!(e.is_input_error());
}

const PAIR: &str =
    "[[inertia]]\nname = \"a\"\ninertia = 1\n[[inertia]]\nname = \"b\"\ninertia = 2\n";

#[test]
fn gear_ratio_not_positive() {
    for r in ["0", "-2.5"] {
        invalid(
            &format!("{PAIR}[[gear]]\nname = \"g\"\nfrom = \"a\"\nto = \"b\"\nspeed_ratio = {r}\n"),
            "gear 'g'.speed_ratio",
            &["gear ratio", "must be > 0", "speed of `to`"],
        );
    }
    invalid(
        &format!("{PAIR}[[gear]]\nname = \"g\"\nfrom = \"a\"\nto = \"b\"\nteeth = [20, -60]\n"),
        "gear 'g'.teeth",
        &["must be > 0"],
    );
    invalid(
        &format!(
            "{PAIR}[[gear]]\nname = \"g\"\nfrom = \"a\"\nto = \"b\"\nbase_radii = [\"0 mm\", \"50 mm\"]\n"
        ),
        "gear 'g'.base_radii[0]",
        &["must be > 0"],
    );
    invalid(
        &format!(
            "{PAIR}[[gear]]\nname = \"g\"\nfrom = \"a\"\nto = \"b\"\nspeed_ratio = 0.5\nteeth = [20, 30]\n"
        ),
        "gear 'g'.teeth",
        &["0.66666667", "0.50000000"],
    );
}

const TRI: &str = "[[inertia]]\nname = \"a\"\ninertia = 1\n[[inertia]]\nname = \"b\"\ninertia = 2\n[[inertia]]\nname = \"c\"\ninertia = 3\n\
    [[shaft]]\nname = \"ab\"\nfrom = \"a\"\nto = \"b\"\nstiffness = 1e5\n";

/// One gear driving two that mesh with each other: the branch closes a loop. The error names the
/// closing element and the loop; declared (closed_loops = true) the loop must be kinematically
/// consistent.
#[test]
fn branch_forming_a_loop() {
    let looped = format!(
        "{TRI}[[gear]]\nname = \"bc\"\nfrom = \"b\"\nto = \"c\"\nspeed_ratio = 0.5\n\
         [[gear]]\nname = \"ca\"\nfrom = \"c\"\nto = \"a\"\nspeed_ratio = 3\n"
    );
    invalid(
        &looped,
        "gear 'ca'",
        &["closes a loop", "'c' → ", "'a'", "closed_loops = true"],
    );
    invalid(
        &format!("[train]\nclosed_loops = true\n{looped}"),
        "gear 'ca'",
        &["inconsistent speed ratios", "1.5", "lock"],
    );
    // two shafts in parallel between the same inertias are a loop too
    invalid(
        &format!(
            "{TRI}[[shaft]]\nname = \"bc\"\nfrom = \"b\"\nto = \"c\"\nstiffness = 1e5\n[[coupling]]\nname = \"ab2\"\nfrom = \"b\"\nto = \"a\"\nstiffness = 1e5\n"
        ),
        "coupling 'ab2'",
        &["closes a loop"],
    );
}

#[test]
fn element_connected_to_nothing() {
    invalid(TRI, "inertia 'c'", &["connected to nothing"]);
    // a separate sub-train
    let t = format!(
        "{TRI}[[inertia]]\nname = \"d\"\ninertia = 1\n[[shaft]]\nname = \"cd\"\nfrom = \"c\"\nto = \"d\"\nstiffness = 1e5\n"
    );
    invalid(&t, "inertia 'c'", &["not connected to inertia 'a'", "c, d"]);
    // a shaft between two grounds
    invalid(
        &format!(
            "{PAIR}[[shaft]]\nname = \"s\"\nfrom = \"ground\"\nto = \"ground\"\nstiffness = 1\n"
        ),
        "shaft 's'.to",
        &["both ends are ground"],
    );
    invalid(
        &format!("{PAIR}[[shaft]]\nname = \"s\"\nfrom = \"a\"\nto = \"a\"\nstiffness = 1\n"),
        "shaft 's'.to",
        &["both ends"],
    );
}

#[test]
fn zero_inertia_on_a_free_end() {
    let t = "[[inertia]]\nname = \"a\"\ninertia = 1\n[[inertia]]\nname = \"tip\"\ninertia = 0\n\
             [[shaft]]\nname = \"s\"\nfrom = \"a\"\nto = \"tip\"\nstiffness = 1e5\n";
    invalid(
        t,
        "inertia 'tip'.inertia",
        &["zero inertia on a free end", "shaft 's'"],
    );
    // zero inertia between two springs is fine (a massless joint), and so is a free end carried
    // by a distributed-mass shaft
    let mid = "[[inertia]]\nname = \"a\"\ninertia = 1\n[[inertia]]\nname = \"j\"\ninertia = 0\n[[inertia]]\nname = \"b\"\ninertia = 1\n\
               [[shaft]]\nname = \"s1\"\nfrom = \"a\"\nto = \"j\"\nstiffness = 1e5\n[[shaft]]\nname = \"s2\"\nfrom = \"j\"\nto = \"b\"\nstiffness = 1e5\n";
    let r = analyse(&parse(mid, "m.toml").unwrap(), &Options::default()).unwrap();
    // two 1e5 springs in series: ω² = (k/2)(2/J)
    let want = (1e5_f64).sqrt() / (2.0 * std::f64::consts::PI);
    assert!((r.natural_frequencies_hz[1] - want).abs() < 1e-10 * want);
}

#[test]
fn unknown_names_and_duplicates() {
    invalid(
        &format!("{PAIR}[[shaft]]\nname = \"s\"\nfrom = \"a\"\nto = \"bb\"\nstiffness = 1\n"),
        "shaft 's'.to",
        &["'bb' is not an inertia", "a, b"],
    );
    invalid(
        &format!("{PAIR}[[shaft]]\nname = \"a\"\nfrom = \"a\"\nto = \"b\"\nstiffness = 1\n"),
        "shaft 'a'.name",
        &["already used by an inertia"],
    );
    // QA: "already used by a inertia"; every kind gets its article
    invalid(
        &format!(
            "{PAIR}[[shaft]]\nname = \"s\"\nfrom = \"a\"\nto = \"b\"\nstiffness = 1\n[[coupling]]\nname = \"s\"\nfrom = \"a\"\nto = \"b\"\nstiffness = 1\n"
        ),
        "coupling 's'.name",
        &["already used by a shaft"],
    );
    invalid(
        &format!(
            "{PAIR}[[coupling]]\nname = \"c\"\nfrom = \"a\"\nto = \"b\"\nstiffness = 1\n[[gear]]\nname = \"c\"\nfrom = \"a\"\nto = \"b\"\nspeed_ratio = 1\n"
        ),
        "gear 'c'.name",
        &["already used by a coupling"],
    );
    invalid(
        &format!("{PAIR}[[gear]]\nname = \"g\"\nfrom = \"a\"\nto = \"ground\"\nspeed_ratio = 1\n"),
        "gear 'g'.to",
        &["cannot mesh with ground"],
    );
    let t = format!("{PAIR}[[shaft]]\nname = \"s\"\nfrom = \"a\"\nto = \"b\"\nstiffness = 1\n");
    let train = parse(&t, "t.toml").unwrap();
    let e = analyse(
        &train,
        &Options {
            reference: Some("nope".into()),
            ..Default::default()
        },
    )
    .unwrap_err();
    assert!(
        e.to_string()
            .starts_with("--reference-shaft: 'nope' is not"),
        "{e}"
    );
}

#[test]
fn values_and_units() {
    let shaft =
        |extra: &str| format!("{PAIR}[[shaft]]\nname = \"s\"\nfrom = \"a\"\nto = \"b\"\n{extra}\n");
    invalid(
        &shaft("stiffness = \"-3 N*m/rad\""),
        "shaft 's'.stiffness",
        &["must be > 0"],
    );
    invalid(
        &shaft("stiffness = \"3 N/m\""),
        "shaft 's'.stiffness",
        &["rotational stiffness"],
    );
    invalid(
        &shaft("length = \"1 m\"\nod = \"50 mm\"\nid = \"60 mm\"\nshear_modulus = \"80 GPa\""),
        "shaft 's'.id",
        &["smaller than the outer diameter"],
    );
    invalid(
        &shaft("length = \"1 m\"\nod = \"50 mm\""),
        "shaft 's'.shear_modulus",
        &["[defaults] shear_modulus"],
    );
    invalid(
        &shaft(
            "length = \"1 m\"\nod = \"50 mm\"\nshear_modulus = \"80 GPa\"\nmass = \"consistent\"",
        ),
        "shaft 's'.density",
        &["needs a density"],
    );
    invalid(
        &shaft("stiffness = 1\nmass = \"heavy\""),
        "shaft 's'.mass",
        &["not a mass model"],
    );
    invalid(
        &shaft("stiffness = 1\ninertia = 2"),
        "shaft 's'.inertia",
        &["massless shaft has no inertia"],
    );
    invalid(
        &format!(
            "{}[interference]\noperating_speeds = [3000, \"3600 rpm\"]\n",
            shaft("stiffness = 1")
        ),
        "interference.operating_speeds[0]",
        &["no unit"],
    );
    invalid(
        &format!(
            "{}[forced]\nfrequencies = \"1..10:5\"\n[[forced.torque]]\ninertia = \"a\"\namplitude = 1\n",
            shaft("stiffness = 1")
        ),
        "forced.frequencies",
        &["no unit"],
    );
    // unknown fields are refused by the schema, with their name
    let e = err(&format!(
        "{PAIR}[[shaft]]\nname = \"s\"\nfrom = \"a\"\nto = \"b\"\nstifness = 1\n"
    ));
    assert!(
        matches!(e, TorsionError::Parse { .. }) && e.to_string().contains("stifness"),
        "{e}"
    );
    let e = err("[[inertia]]\nname = \"a\"\n");
    assert!(
        e.to_string().contains("inertia 'a'.inertia: missing"),
        "{e}"
    );
}

#[test]
fn requests_the_train_cannot_satisfy() {
    let free =
        format!("{PAIR}[[shaft]]\nname = \"s\"\nfrom = \"a\"\nto = \"b\"\nstiffness = 1e4\n");
    invalid(
        &format!(
            "{free}[forced]\nfrequencies = \"0Hz..10Hz:11\"\n[[forced.torque]]\ninertia = \"a\"\namplitude = 1\n"
        ),
        "forced.frequencies",
        &["rigid-body mode"],
    );
    invalid(
        &format!(
            "{free}[transient]\nduration = \"1 s\"\ninitial = \"static\"\n[[transient.load]]\ntype = \"constant\"\ninertia = \"a\"\ntorque = 5\n"
        ),
        "transient.initial",
        &["balanced torques"],
    );
    let fixed = "[[inertia]]\nname = \"a\"\ninertia = 1\nfixed = true\n[[inertia]]\nname = \"b\"\ninertia = 2\n[[shaft]]\nname = \"s\"\nfrom = \"a\"\nto = \"b\"\nstiffness = 1e4\n";
    invalid(
        &format!(
            "{fixed}[forced]\nfrequencies = \"1Hz\"\n[[forced.torque]]\ninertia = \"a\"\namplitude = 1\n"
        ),
        "forced.torque[0].inertia",
        &["is fixed"],
    );
    invalid(
        &format!(
            "{fixed}[transient]\nduration = \"1 s\"\n[[transient.load]]\ntype = \"motor_start\"\ninertia = \"b\"\nline_frequency = \"50 Hz\"\npoles = 2\naverage_torque = 10\n"
        ),
        "transient.load[0]",
        &["needs a free train"],
    );
    invalid(
        &format!(
            "{free}[interference]\noperating_speeds = [\"3000 rpm\", \"3600 rpm\"]\n[[interference.excitation]]\ntype = \"mesh\"\ngear = \"nope\"\n"
        ),
        "interference.excitation[0].gear",
        &["not a gear pair"],
    );
    invalid(
        &format!(
            "{free}[transient]\nduration = \"1 s\"\nhht_alpha = -0.5\n[[transient.load]]\ntype = \"step\"\ninertia = \"a\"\ntorque = 5\n"
        ),
        "transient.hht_alpha",
        &["outside [-1/3, 0]"],
    );
    // an undamped train forced exactly at its natural frequency: a numerical failure (exit 1)
    let w = (1e4_f64 * 3.0 / 2.0).sqrt();
    let e = err(&format!(
        "{free}[forced]\nfrequencies = [\"{w} rad/s\"]\n[[forced.torque]]\ninertia = \"a\"\namplitude = 1\n"
    ));
    assert!(
        !e.is_input_error() && e.to_string().contains("singular"),
        "{e}"
    );
}

/// A train with an absurd element count is refused before it is assembled (the count is
/// `elements` x sections, docs/torsion.md): 50 000 x 2 sections is exactly the limit of
/// 100 000 and builds; a second shaft of one more element, and `elements = usize::MAX`
/// (which would overflow the count), are refused naming the shaft.
#[test]
fn absurd_element_counts() {
    assert_eq!(rotorlab_torsion::file::MAX_ELEMENTS, 100_000);
    let two = |n: usize| {
        format!(
            "{PAIR}[[shaft]]\nname = \"s\"\nfrom = \"a\"\nto = \"b\"\nshear_modulus = \"80 GPa\"\ndensity = \"7800 kg/m^3\"\nmass = \"lumped\"\nelements = {n}\nsections = [{{ length = \"0.4 m\", od = \"50 mm\" }}, {{ length = \"0.6 m\", od = \"60 mm\" }}]\n"
        )
    };
    let t = parse(&two(50_000), "ok.toml").unwrap();
    assert_eq!(t.shafts[0].elements * t.shafts[0].sections.len(), 100_000);
    invalid(
        &two(usize::MAX),
        "shaft 's'.elements",
        &[&usize::MAX.to_string(), "x 2 sections", "at most 100000"],
    );
    let three = format!(
        "{}[[inertia]]\nname = \"c\"\ninertia = 1\n[[shaft]]\nname = \"t\"\nfrom = \"b\"\nto = \"c\"\nshear_modulus = \"80 GPa\"\ndensity = \"7800 kg/m^3\"\nmass = \"lumped\"\nelements = 1\nlength = \"1 m\"\nod = \"50 mm\"\n",
        two(50_000)
    );
    invalid(
        &three,
        "shaft 't'.elements",
        &["with 100000 in the shafts before"],
    );
}

/// QA: `frequencies = ["42 Hz", "10 Hz", "50 Hz", "20 Hz", "30 Hz"]` ran, printed the range
/// "42.000-30.000 Hz" and reported a peak at 10 Hz (a neighbour in the list, not in frequency)
/// while missing the 42 Hz one. Every list that is read in order must be strictly increasing;
/// the error names the field and the two values (as the lateral crate's speed lists do). The
/// same check guards a train built in code.
#[test]
fn lists_must_increase() {
    let free = format!(
        "{PAIR}[[shaft]]\nname = \"s\"\nfrom = \"a\"\nto = \"b\"\nstiffness = 1e4\ndamping = 1\n"
    );
    let forced = |f: &str| {
        format!(
            "{free}[forced]\nfrequencies = {f}\n[[forced.torque]]\ninertia = \"a\"\namplitude = 1\n"
        )
    };
    invalid(
        &forced(r#"["42 Hz", "10 Hz", "50 Hz", "20 Hz", "30 Hz"]"#),
        "forced.frequencies",
        &["strictly increasing", "10 Hz follows 42 Hz"],
    );
    // a repeated value, in any unit (600 rpm is 10 Hz), and a range with START = STOP
    invalid(
        &forced(r#"["5 Hz", "10 Hz", "600 rpm"]"#),
        "forced.frequencies",
        &["10 Hz follows 10 Hz"],
    );
    invalid(
        &forced(r#""2Hz..2Hz:3""#),
        "forced.frequencies",
        &["2 Hz follows 2 Hz"],
    );
    // increasing lists still run
    let t = parse(&forced(r#"["5 Hz", "10 Hz", "37.5 Hz"]"#), "ok.toml").unwrap();
    assert_eq!(t.forced.as_ref().unwrap().frequencies.len(), 3);
    // a train built in code: the analysis refuses the unsorted list too
    let mut t = t;
    t.forced.as_mut().unwrap().frequencies.reverse();
    let e = analyse(&t, &Options::default()).unwrap_err();
    assert!(
        matches!(&e, TorsionError::Invalid { field, message } if field == "forced.frequencies" && message.contains("10 Hz follows 37.5 Hz")),
        "{e}"
    );
    // transient load tables and motor torque-speed tables
    invalid(
        &format!(
            "{free}[transient]\nduration = \"1 s\"\n[[transient.load]]\ntype = \"table\"\ninertia = \"a\"\ntime = [\"0 s\", \"1 s\", \"0.5 s\"]\ntorque = [0, 1, 2]\n"
        ),
        "transient.load[0].time",
        &["strictly increasing", "0.5 s follows 1 s"],
    );
    invalid(
        &format!(
            "{free}[transient]\nduration = \"1 s\"\n[[transient.load]]\ntype = \"table\"\ninertia = \"a\"\ntime = [\"0 s\", \"100 ms\", \"0.1 s\"]\ntorque = [0, 1, 2]\n"
        ),
        "transient.load[0].time",
        &["0.1 s follows 0.1 s"],
    );
    invalid(
        &format!(
            "{free}[transient]\nduration = \"1 s\"\n[[transient.load]]\ntype = \"motor_start\"\ninertia = \"a\"\nline_frequency = \"50 Hz\"\npoles = 2\naverage_torque = {{ speed_fraction = [0, 0.8, 0.5], torque = [1, 2, 3] }}\n"
        ),
        "transient.load[0].average_torque.speed_fraction",
        &["strictly increasing", "0.5 follows 0.8"],
    );
    // the interference operating range is [minimum, maximum]
    invalid(
        &format!("{free}[interference]\noperating_speeds = [\"3600 rpm\", \"3000 rpm\"]\n"),
        "interference.operating_speeds",
        &["minimum speed 3600 rpm", "maximum speed 3000 rpm"],
    );
    invalid(
        &format!(
            "{free}[interference]\noperating_speeds = [\"3000 rpm\", \"3600 rpm\"]\ndiagram_max_speed = \"50 Hz\"\n"
        ),
        "interference.diagram_max_speed",
        &["3000 rpm must not be below", "3600 rpm"],
    );
}

/// QA: `frequencies = "1Hz..100Hz:100000000"` hung and would have used about 12 GB. A sweep has
/// at most 1 000 000 frequencies (the limit of every `START..STOP:COUNT` list); the range is
/// refused before it is allocated, naming the field and the count, and a list built in code
/// (or written out as an array) is refused by the same limit.
#[test]
fn forced_sweep_is_capped() {
    assert_eq!(rotorlab_torsion::forced::MAX_FREQUENCIES, 1_000_000);
    let free = format!(
        "{PAIR}[[shaft]]\nname = \"s\"\nfrom = \"a\"\nto = \"b\"\nstiffness = 1e4\ndamping = 1\n"
    );
    invalid(
        &format!(
            "{free}[forced]\nfrequencies = \"1Hz..100Hz:100000000\"\n[[forced.torque]]\ninertia = \"a\"\namplitude = 1\n"
        ),
        "forced.frequencies",
        &["100000000 points", "at most 1000000"],
    );
    let ok: Vec<f64> = (1..=1_000_000).map(|i| i as f64).collect();
    rotorlab_torsion::forced::check_frequencies(&ok).unwrap();
    let more: Vec<f64> = (1..=1_000_001).map(|i| i as f64).collect();
    let e = rotorlab_torsion::forced::check_frequencies(&more).unwrap_err();
    assert!(
        e.to_string().starts_with(
            "forced.frequencies: 1000001 frequencies; a sweep may have at most 1000000"
        ),
        "{e}"
    );
}

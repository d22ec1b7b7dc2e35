//! The Campbell diagram's legend: every named entry (excitation orders, whirl styles) must be
//! told apart by its style. QA: "1X" and "backward whirl" were both grey dashed, "2X" and
//! "mixed whirl" both dotted.

use rotorlab_lateral::analysis::campbell::{CampbellOptions, campbell};
use rotorlab_lateral::native::parse;

#[test]
fn legend_entries_have_distinct_styles() {
    let model = parse(
        "[[shaft]]\nlength = \"1 m\"\nod = \"50 mm\"\nmaterial = \"steel\"\nelements = 6\n[[disks]]\nz = \"0.5 m\"\nmass = \"10 kg\"\nip = \"0.1 kg*m^2\"\nit = \"0.05 kg*m^2\"\n[[bearings]]\nz = \"0 m\"\nk = \"10 MN/m\"\nc = \"1 kN*s/m\"\n[[bearings]]\nz = \"1 m\"\nk = \"10 MN/m\"\nc = \"1 kN*s/m\"\n",
        "c.toml",
    )
    .unwrap();
    let speeds: Vec<f64> = (0..5).map(|i| 200.0 * i as f64).collect();
    let r = campbell(
        &model,
        &speeds,
        &CampbellOptions {
            n_modes: 4,
            orders: vec![1.0, 2.0, 3.0],
            ..Default::default()
        },
    )
    .unwrap();
    let chart = rotorlab_report::lateral::campbell_chart(&r);
    let named: Vec<_> = chart
        .series
        .iter()
        .filter_map(|s| s.name.as_ref().map(|n| (n.clone(), s.style)))
        .collect();
    for want in [
        "1X",
        "2X",
        "3X",
        "forward whirl",
        "backward whirl",
        "mixed whirl",
    ] {
        assert!(
            named.iter().any(|(n, _)| n == want),
            "no '{want}' in {named:?}"
        );
    }
    for (i, (na, a)) in named.iter().enumerate() {
        for (nb, b) in &named[i + 1..] {
            assert!(
                (a.color, a.dash, a.width.to_bits()) != (b.color, b.dash, b.width.to_bits()),
                "'{na}' and '{nb}' look alike: {a:?}"
            );
        }
    }
}

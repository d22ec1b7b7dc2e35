//! `rotorlab::load_model` runs the bearing calculator for `bearing = { file = … }` entries:
//! the model's table equals the calculator's own at every tabulated speed for the journal
//! load of the rigid-support static analysis (1e-12), and the analyses accept the model.

use rotorlab::lateral::analysis::statics::{StaticOptions, Supports, static_analysis};

#[test]
fn example_rotor_on_fluid_film_bearings() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let path = root.join("examples/rotor_on_fluid_film_bearings.toml");
    let model = rotorlab::load_model(&path).unwrap();
    assert!(model.bearing_files.is_empty());
    let speeds = model.analysis.speeds.clone().unwrap();
    let st = static_analysis(
        &model,
        &StaticOptions {
            supports: Supports::Rigid,
            ..Default::default()
        },
    )
    .unwrap();
    let brg = root.join("examples/bearings/plain_two_axial_groove.toml");
    for (i, r) in st.bearings.iter().enumerate() {
        let table = rotorlab::bearings::table_for_rotor(
            &brg,
            r.load_n,
            r.load_angle_deg.to_radians(),
            &speeds,
        )
        .unwrap();
        for s in &speeds {
            let (a, _) = model.connections[i].coefficients.at(*s).unwrap();
            let (b, _) = table.at(*s).unwrap();
            for (x, y) in a.to_array().iter().zip(b.to_array()) {
                assert!((x - y).abs() <= 1e-12 * y.abs().max(1.0), "{x} vs {y}");
            }
        }
    }
    let r =
        rotorlab::lateral::analysis::modal::modal(&model, speeds[5], &Default::default()).unwrap();
    assert!(r.modes[0].damped_frequency_hz > 0.0);
}

//! `rotorlab bearing`

use crate::Failure;
use crate::output::{self, Context, opt};
use crate::specs;
use anyhow::{Context as _, anyhow};
use rotorlab_bearings::file::{BearingDef, load};
use rotorlab_bearings::{BearingError, FRAME_NOTE, LoadFrame, OperatingPoint};
use rotorlab_core::units::{self, Quantity};
use serde::Serialize;
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// Bearing or damper definition (TOML or JSON; docs/bearings.md)
    pub def: PathBuf,
    /// Speeds (rotor speeds; whirl frequencies for a damper): START..STOP:COUNT or a comma list
    #[arg(long)]
    pub speeds: String,
    /// Static load on the bearing, with unit (e.g. 5kN); journal bearings only
    #[arg(long, allow_hyphen_values = true)]
    pub load: Option<String>,
    /// Direction of the load from +x towards +y (default -90deg: along -y); journal and
    /// rolling-element bearings only
    #[arg(long, allow_hyphen_values = true)]
    pub load_angle: Option<String>,
    /// Print one JSON object instead of tables
    #[arg(long)]
    pub json: bool,
    /// Write speed and the 8 coefficients (SI) as CSV
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Write the coefficients against speed to this SVG/PNG file (.svg or .png)
    #[arg(long, value_name = "FILE")]
    pub plot: Option<PathBuf>,
    /// Write the mid-plane film pressure at the first speed (plain and tilting-pad bearings)
    /// to this SVG/PNG file (.svg or .png)
    #[arg(long, value_name = "FILE")]
    pub pressure: Option<PathBuf>,
    /// Whirl frequencies (e.g. 0Hz..400Hz:9): also give K(ω), C(ω), M at each speed for the
    /// types whose coefficients depend on the whirl frequency (magnetic bearings, seals,
    /// labyrinths, tilting pads with their pad motion)
    #[arg(long, value_name = "LIST")]
    pub whirl: Option<String>,
}

/// Coefficients at one speed and whirl frequency (JSON `whirl`).
#[derive(Serialize)]
struct WhirlPoint {
    speed_rpm: f64,
    whirl_hz: f64,
    #[serde(rename = "K")]
    k: [[f64; 2]; 2],
    #[serde(rename = "C")]
    c: [[f64; 2]; 2],
    #[serde(rename = "M")]
    m: [[f64; 2]; 2],
}

/// A warning of the run: `{code, message}` as every command's, with the speeds it applies to
/// (`speeds_rpm`, empty for a warning about the definition as a whole); each point also
/// lists its own (`points[].warnings`).
#[derive(Serialize)]
struct RunWarning {
    code: String,
    message: String,
    speeds_rpm: Vec<f64>,
}

#[derive(Serialize)]
struct Output<'a> {
    bearing: &'a str,
    kind: &'static str,
    frame: &'static str,
    dimensionless_frame: &'static str,
    /// the lubricant's dynamic viscosity, Pa·s (given, or from `oil` and `temperature`;
    /// `null` where there is none)
    viscosity_pa_s: Option<f64>,
    load_n: Option<f64>,
    load_direction: [f64; 2],
    points: &'a [OperatingPoint],
    /// K(ω), C(ω), M at each speed and whirl frequency (`--whirl`)
    #[serde(skip_serializing_if = "Option::is_none")]
    whirl: Option<&'a [WhirlPoint]>,
    warnings: &'a [RunWarning],
}

/// The run's warnings: those of the definition, then one per code of the points' warnings,
/// with the message of the first speed it occurs at and the speeds it applies to.
fn run_warnings(def: &BearingDef, pts: &[OperatingPoint]) -> Vec<RunWarning> {
    let mut out: Vec<RunWarning> = def
        .definition_warnings()
        .into_iter()
        .map(|w| RunWarning {
            code: w.code,
            message: w.message,
            speeds_rpm: Vec::new(),
        })
        .collect();
    for p in pts {
        for w in &p.warnings {
            match out.iter_mut().find(|r| r.code == w.code) {
                Some(r) => r.speeds_rpm.push(p.speed_rpm),
                None => out.push(RunWarning {
                    code: w.code.clone(),
                    message: w.message.clone(),
                    speeds_rpm: vec![p.speed_rpm],
                }),
            }
        }
    }
    for r in &mut out {
        let n = r.speeds_rpm.len();
        if n > 1 {
            r.message.push_str(&format!(
                " (and at {} more of the {} speeds, up to {} rpm; points[].warnings has each)",
                n - 1,
                pts.len(),
                output::format_g(r.speeds_rpm[n - 1])
            ));
        }
    }
    out
}

const FRAME: &str = "rotor frame: x horizontal, y vertical, rotation from +x to +y; F = -K q - C q' on the shaft, row = force direction";

fn print_table(def: &BearingDef, load: Option<f64>, frame: &LoadFrame, pts: &[OperatingPoint]) {
    println!("{} ({})", def.name(), def.kind());
    if let Some(mu) = def.viscosity_pa_s() {
        println!(
            "viscosity {} Pa*s",
            output::format_g(rotorlab_bearings::round_significant(mu, 5))
        );
    }
    if let Some(w) = load {
        println!(
            "load {w:.1} N towards ({:.3}, {:.3}); coefficients in the {FRAME}",
            frame.load_direction[0], frame.load_direction[1]
        );
    } else {
        println!("coefficients in the {FRAME}");
    }
    // a damper's points are whirl frequencies, not rotor speeds
    let damper = pts.iter().any(|p| p.whirl_hz.is_some());
    let first = if damper { "whirl Hz" } else { "rpm" };
    println!(
        "{:>9}  {:>7}  {:>8}  {:>9}  {:>9}  {:>10}  {:>10}  {:>10}  {:>10}  {:>10}  {:>10}  {:>10}  {:>10}",
        first,
        "ecc",
        "att deg",
        "Sommerf.",
        "hmin um",
        "kxx MN/m",
        "kxy MN/m",
        "kyx MN/m",
        "kyy MN/m",
        "cxx kNs/m",
        "cxy kNs/m",
        "cyx kNs/m",
        "cyy kNs/m"
    );
    for p in pts {
        println!(
            "{:>9.1}  {:>7}  {:>8}  {:>9}  {:>9}  {:>10.4}  {:>10.4}  {:>10.4}  {:>10.4}  {:>10.4}  {:>10.4}  {:>10.4}  {:>10.4}",
            p.whirl_hz.unwrap_or(p.speed_rpm),
            opt(p.eccentricity_ratio, 4),
            opt(p.attitude_angle_deg, 2),
            opt(p.sommerfeld, 4),
            opt(p.min_film_m.map(|h| h * 1e6), 3),
            p.k[0][0] / 1e6,
            p.k[0][1] / 1e6,
            p.k[1][0] / 1e6,
            p.k[1][1] / 1e6,
            p.c[0][0] / 1e3,
            p.c[0][1] / 1e3,
            p.c[1][0] / 1e3,
            p.c[1][1] / 1e3
        );
    }
    if pts
        .iter()
        .any(|p| p.flow_m3_s.is_some() || p.max_pressure_pa.is_some())
    {
        println!(
            "{:>9}  {:>12}  {:>14}  {:>14}  {:>14}",
            "rpm", "p max (MPa)", "flow (L/min)", "torque (N*m)", "friction (W)"
        );
        for p in pts {
            println!(
                "{:>9.1}  {:>12}  {:>14}  {:>14}  {:>14}",
                p.speed_rpm,
                opt(p.max_pressure_pa.map(|v| v / 1e6), 4),
                opt(p.flow_m3_s.map(|v| v * 6e4), 4),
                opt(p.friction_torque_n_m, 4),
                opt(p.friction_power_w, 2)
            );
        }
    }
    if pts.iter().any(|p| p.leakage_kg_s.is_some()) {
        // gas labyrinth seals: mass leakage and the cavity pressures
        println!(
            "{:>9}  {:>14}  {:>7}  cavity pressures inlet..exit (kPa)",
            "rpm", "leakage (kg/s)", "choked"
        );
        for p in pts {
            let pr: Vec<String> = p
                .cavity_pressures_pa
                .iter()
                .flatten()
                .map(|v| format!("{:.1}", v / 1e3))
                .collect();
            println!(
                "{:>9.1}  {:>14}  {:>7}  {}",
                p.speed_rpm,
                opt(p.leakage_kg_s, 6),
                if p.choked == Some(true) { "yes" } else { "no" },
                pr.join(" ")
            );
        }
    }
    if pts.iter().any(|p| p.m.iter().flatten().any(|v| *v != 0.0)) {
        println!(
            "{:>9}  {:>10}  {:>10}  {:>10}  {:>10}",
            "rpm", "mxx kg", "mxy kg", "myx kg", "myy kg"
        );
        for p in pts {
            println!(
                "{:>9.1}  {:>10.3}  {:>10.3}  {:>10.3}  {:>10.3}",
                p.speed_rpm, p.m[0][0], p.m[0][1], p.m[1][0], p.m[1][1]
            );
        }
    }
    if let Some(first) = pts.iter().find_map(|p| p.pads.as_ref()) {
        // tilting pads: tilt and load of each pad per speed
        let header: Vec<String> = first
            .iter()
            .enumerate()
            .map(|(k, s)| format!("pad {k} @{:.0}deg", s.pivot_angle_deg))
            .collect();
        let flexible = pts
            .iter()
            .flat_map(|p| p.pads.iter().flatten())
            .any(|s| s.pivot_deflection_m != 0.0);
        println!(
            "pads: tilt (mrad) / load (N){} per pad, pivots in deg from +x towards +y",
            if flexible {
                " / pivot deflection (um)"
            } else {
                ""
            }
        );
        println!(
            "{:>9}  {}",
            "rpm",
            header
                .iter()
                .map(|h| format!("{h:>w$}", w = if flexible { 30 } else { 20 }))
                .collect::<Vec<_>>()
                .join("  ")
        );
        for p in pts {
            if let Some(pads) = &p.pads {
                println!(
                    "{:>9.1}  {}",
                    p.speed_rpm,
                    pads.iter()
                        .map(|s| {
                            if flexible {
                                format!(
                                    "{:>9.4} / {:>8.1} / {:>7.3}",
                                    s.tilt_rad * 1e3,
                                    s.load_n,
                                    s.pivot_deflection_m * 1e6
                                )
                            } else {
                                format!("{:>9.4} / {:>8.1}", s.tilt_rad * 1e3, s.load_n)
                            }
                        })
                        .collect::<Vec<_>>()
                        .join("  ")
                );
            }
        }
    }
    if pts.iter().any(|p| p.k_dimensionless.is_some()) {
        println!("dimensionless ({FRAME_NOTE}):");
        println!(
            "{:>9}  {:>8}  {:>8}  {:>8}  {:>8}  {:>8}  {:>8}  {:>8}  {:>8}",
            "rpm", "Kxx", "Kxy", "Kyx", "Kyy", "Cxx", "Cxy", "Cyx", "Cyy"
        );
        for p in pts {
            if let (Some(k), Some(c)) = (p.k_dimensionless, p.c_dimensionless) {
                println!(
                    "{:>9.1}  {:>8.4}  {:>8.4}  {:>8.4}  {:>8.4}  {:>8.4}  {:>8.4}  {:>8.4}  {:>8.4}",
                    p.speed_rpm,
                    k[0][0],
                    k[0][1],
                    k[1][0],
                    k[1][1],
                    c[0][0],
                    c[0][1],
                    c[1][0],
                    c[1][1]
                );
            }
        }
    }
}

pub fn run(a: Args, ctx: &Context) -> Result<(), Failure> {
    let def = load(&a.def).map_err(bearing_err)?;
    for (flag, p) in [("--plot", &a.plot), ("--pressure", &a.pressure)] {
        if let Some(p) = p {
            output::check_plot_path(&format!("{flag}: "), p)?;
        }
    }
    if a.pressure.is_some()
        && !matches!(
            def,
            BearingDef::Plain { .. } | BearingDef::TiltingPad { .. }
        )
    {
        {
            return Err(anyhow!(
                "--pressure: the pressure field is computed for type = \"plain\" and \"tilting-pad\" bearings; {} has none{}",
                rotorlab_bearings::with_article(def.kind()),
                if matches!(def, BearingDef::Seal { .. } | BearingDef::Labyrinth { .. }) {
                    " (pressure fields are not available for seals: a labyrinth lists its cavity pressures)"
                } else {
                    ""
                }
            )
            .into());
        }
    }
    let speeds = output::speeds("--speeds", &a.speeds)?;
    // a table against speed: the points must come in order (a plot joins them)
    for w in speeds.windows(2) {
        if w[1] <= w[0] {
            return Err(anyhow!(
                "--speeds: speeds must be strictly increasing, but {} rpm follows {} rpm",
                output::format_g(rotorlab_bearings::clean_rpm(units::rad_s_to_rpm(w[1]))),
                output::format_g(rotorlab_bearings::clean_rpm(units::rad_s_to_rpm(w[0])))
            )
            .into());
        }
    }
    let whirl_freqs = match &a.whirl {
        None => None,
        Some(list) => {
            let freqs = output::frequencies("--whirl", list)?;
            // each list is capped by the list parser; their product is the table's size
            let points = speeds.len().saturating_mul(freqs.len());
            if points > units::MAX_LIST_POINTS {
                return Err(anyhow!(
                    "--whirl: {} speeds x {} whirl frequencies = {points} points; a table may have at most {} (use fewer points)",
                    speeds.len(),
                    freqs.len(),
                    units::MAX_LIST_POINTS
                )
                .into());
            }
            Some(freqs)
        }
    };
    let load_n = match &a.load {
        Some(s) => Some(units::parse(s, Quantity::Force).map_err(|e| anyhow!("--load: {e}"))?),
        None => None,
    };
    if !def.needs_load() {
        let why = match def {
            BearingDef::Seal { .. } | BearingDef::Labyrinth { .. } => {
                "the seal model is for a centred rotor"
            }
            BearingDef::Magnetic { .. } => {
                "its actuator and controller are linearised about the centred rotor, and the static load, carried by the bias currents and the controller, does not enter the coefficients"
            }
            _ => "its orbit is given by eccentricity_ratio",
        };
        for (flag, given) in [
            ("--load", a.load.is_some()),
            ("--load-angle", a.load_angle.is_some()),
        ] {
            if given {
                return Err(anyhow!(
                    "{flag}: {} takes no load ({why})",
                    rotorlab_bearings::with_article(def.kind())
                )
                .into());
            }
        }
    }
    let frame = LoadFrame::from_angle(specs::angle(
        "--load-angle",
        a.load_angle.as_deref().unwrap_or("-90deg"),
    )?);
    let pts = def
        .operating_points(&speeds, load_n, &frame)
        .map_err(bearing_err)?;
    // what is doubtful (the calculators' per-point warnings and the definition's), once per
    // code on stderr
    let warnings = run_warnings(&def, &pts);
    ctx.warn(
        &warnings
            .iter()
            .map(|w| rotorlab_core::Warning::new(w.code.clone(), w.message.clone()))
            .collect::<Vec<_>>(),
    );
    let whirl = match &whirl_freqs {
        None => None,
        Some(freqs) => Some(whirl_points(&def, freqs, load_n, &frame, &speeds)?),
    };
    if a.json {
        output::print_json(
            "bearing",
            &Output {
                bearing: def.name(),
                kind: def.kind(),
                frame: FRAME,
                dimensionless_frame: FRAME_NOTE,
                viscosity_pa_s: def.viscosity_pa_s(),
                load_n,
                load_direction: frame.load_direction,
                points: &pts,
                whirl: whirl.as_deref(),
                warnings: &warnings,
            },
        )?;
    } else {
        print_table(&def, load_n, &frame, &pts);
        if let Some(w) = &whirl {
            print_whirl(w);
        }
    }
    if let Some(p) = &a.csv {
        let mut s = String::from(
            "speed_rpm,eccentricity_ratio,kxx_n_m,kxy_n_m,kyx_n_m,kyy_n_m,cxx_n_s_m,cxy_n_s_m,cyx_n_s_m,cyy_n_s_m\n",
        );
        for q in &pts {
            s.push_str(&format!(
                "{},{},{},{},{},{},{},{},{},{}\n",
                q.speed_rpm,
                q.eccentricity_ratio
                    .map_or(String::new(), |e| e.to_string()),
                q.k[0][0],
                q.k[0][1],
                q.k[1][0],
                q.k[1][1],
                q.c[0][0],
                q.c[0][1],
                q.c[1][0],
                q.c[1][1]
            ));
        }
        std::fs::write(p, s).with_context(|| format!("writing {}", p.display()))?;
    }
    if let Some(p) = &a.plot {
        output::write_figure(
            p,
            &rotorlab_report::bearings::coefficients_figure(def.name(), &pts),
        )?;
        if !a.json {
            println!("coefficient plot written to {}", p.display());
        }
    }
    if let Some(p) = &a.pressure {
        let w = load_n.ok_or_else(|| anyhow!("--pressure needs --load"))?;
        let field = def
            .mid_plane_pressure(w, speeds[0], &frame)
            .ok_or_else(|| {
                anyhow!("--pressure: the pressure field is computed for type = \"plain\" and \"tilting-pad\" bearings")
            })?
            .map_err(bearing_err)?;
        let angle = frame.load_direction[1]
            .atan2(frame.load_direction[0])
            .to_degrees();
        output::write_chart(
            p,
            &rotorlab_report::bearings::pressure_chart(def.name(), pts[0].speed_rpm, angle, &field),
        )?;
        if !a.json {
            println!("pressure plot written to {}", p.display());
        }
    }
    Ok(())
}

/// K(ω), C(ω), M of a frequency-dependent definition at every speed and whirl frequency.
fn whirl_points(
    def: &BearingDef,
    freqs: &[f64],
    load_n: Option<f64>,
    frame: &LoadFrame,
    speeds: &[f64],
) -> Result<Vec<WhirlPoint>, Failure> {
    if !rotorlab_bearings::is_frequency_dependent(def) {
        return Err(anyhow!(
            "--whirl: the coefficients of {} do not depend on the whirl frequency (they are given at each speed)",
            rotorlab_bearings::with_article(def.kind())
        )
        .into());
    }
    let angle = frame.load_direction[1].atan2(frame.load_direction[0]);
    let table = rotorlab_bearings::whirl_table(def, load_n.unwrap_or(0.0), angle, speeds, freqs)
        .map_err(bearing_err)?;
    let mut v = Vec::with_capacity(speeds.len() * freqs.len());
    for &om in speeds {
        for &w in freqs {
            let (co, _) = table.at_whirl(om, w).map_err(|e| anyhow!("--whirl: {e}"))?;
            v.push(WhirlPoint {
                speed_rpm: rotorlab_bearings::clean_rpm(om * 30.0 / std::f64::consts::PI),
                whirl_hz: rotorlab_bearings::round_significant(
                    w / (2.0 * std::f64::consts::PI),
                    12,
                ),
                k: co.k,
                c: co.c,
                m: co.m,
            });
        }
    }
    Ok(v)
}

fn print_whirl(w: &[WhirlPoint]) {
    println!("whirl-frequency dependence (K MN/m, C kN*s/m, M kg):");
    println!(
        "{:>9} {:>9} {:>10} {:>10} {:>10} {:>10} {:>10} {:>10} {:>10} {:>10} {:>9}",
        "rpm", "whirl Hz", "kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy", "mxx"
    );
    for p in w {
        println!(
            "{:>9.1} {:>9.2} {:>10.4} {:>10.4} {:>10.4} {:>10.4} {:>10.4} {:>10.4} {:>10.4} {:>10.4} {:>9.3}",
            p.speed_rpm,
            p.whirl_hz,
            p.k[0][0] / 1e6,
            p.k[0][1] / 1e6,
            p.k[1][0] / 1e6,
            p.k[1][1] / 1e6,
            p.c[0][0] / 1e3,
            p.c[0][1] / 1e3,
            p.c[1][0] / 1e3,
            p.c[1][1] / 1e3,
            p.m[0][0]
        );
    }
}

/// Bad definitions and loads are input errors (exit code 2); the message names the field.
fn bearing_err(e: BearingError) -> Failure {
    anyhow!("{e}").into()
}

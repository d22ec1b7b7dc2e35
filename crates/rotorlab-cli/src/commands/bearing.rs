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
    /// Direction of the load from +x towards +y (default -90deg: along -y)
    #[arg(long, default_value = "-90deg", allow_hyphen_values = true)]
    pub load_angle: String,
    /// Print one JSON object instead of tables
    #[arg(long)]
    pub json: bool,
    /// Write speed and the 8 coefficients (SI) as CSV
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Write the coefficients against speed to this SVG/PNG file
    #[arg(long, value_name = "FILE")]
    pub plot: Option<PathBuf>,
    /// Write the mid-plane film pressure at the first speed (finite-length bearings) to this
    /// SVG/PNG file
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

#[derive(Serialize)]
struct Output<'a> {
    bearing: &'a str,
    kind: &'static str,
    frame: &'static str,
    dimensionless_frame: &'static str,
    load_n: Option<f64>,
    load_direction: [f64; 2],
    points: &'a [OperatingPoint],
    /// K(ω), C(ω), M at each speed and whirl frequency (`--whirl`)
    #[serde(skip_serializing_if = "Option::is_none")]
    whirl: Option<&'a [WhirlPoint]>,
}

const FRAME: &str = "rotor frame: x horizontal, y vertical, rotation from +x to +y; F = -K q - C q' on the shaft, row = force direction";

fn print_table(def: &BearingDef, load: Option<f64>, frame: &LoadFrame, pts: &[OperatingPoint]) {
    // journals, dampers and seals have an eccentricity and a film; rolling-element and
    // magnetic bearings have neither
    let film = !matches!(
        def,
        BearingDef::Rolling { .. } | BearingDef::Magnetic { .. }
    );
    println!("{} ({})", def.name(), def.kind());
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
            if film {
                format!("{:.4}", p.eccentricity_ratio)
            } else {
                "-".to_string()
            },
            opt(p.attitude_angle_deg, 2),
            opt(p.sommerfeld, 4),
            if film {
                format!("{:.3}", p.min_film_m * 1e6)
            } else {
                "-".to_string()
            },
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
    let speeds = output::speeds("--speeds", &a.speeds)?;
    let whirl_freqs = match &a.whirl {
        None => None,
        Some(list) => {
            let freqs = output::speeds("--whirl", list)?;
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
    if load_n.is_some() && !def.needs_load() {
        let why = match def {
            rotorlab_bearings::file::BearingDef::Seal { .. }
            | rotorlab_bearings::file::BearingDef::Labyrinth { .. } => {
                "the seal model is for a centred rotor"
            }
            _ => "its orbit is given by eccentricity_ratio",
        };
        return Err(anyhow!(
            "--load: {} takes no load ({why})",
            rotorlab_bearings::with_article(def.kind())
        )
        .into());
    }
    let frame = LoadFrame::from_angle(specs::angle("--load-angle", &a.load_angle)?);
    let pts = def
        .operating_points(&speeds, load_n, &frame)
        .map_err(bearing_err)?;
    // a seal's K, C, M are a fit to a frequency-dependent impedance: say how good
    if let Some((res, rpm)) = pts
        .iter()
        .filter_map(|p| p.impedance_fit_residual.map(|r| (r, p.speed_rpm)))
        .max_by(|a, b| a.0.total_cmp(&b.0))
        .filter(|(r, _)| *r > 0.02)
    {
        ctx.warn(&[rotorlab_core::Warning::new(
            "seal_frequency_dependent",
            format!(
                "the seal's impedance departs from K + iwC - w^2 M by up to {:.1} % of its size over whirl 0..2x speed (at {rpm:.0} rpm): use the impedance at the whirl frequency for stability",
                100.0 * res
            ),
        )]);
    }
    // a gas labyrinth: say when the last tooth is choked (Fliegner's formula, which is not
    // continuous with Neumann's) and when an upstream tooth would be sonic (not modelled)
    // Childs' short-seal closed forms assume L/D small (he compares up to about 0.25)
    if let BearingDef::Seal { seal, .. } = &def {
        let ld = seal.length_m / (2.0 * seal.radius_m);
        if seal.model == rotorlab_bearings::seal::SealModel::Short && ld > 0.25 {
            ctx.warn(&[rotorlab_core::Warning::new(
                "short_seal_length",
                format!(
                    "L/D = {ld:.2}: Childs' short-seal forms are derived for short seals (L/D up to about 0.25); model = \"finite\" integrates the full length"
                ),
            )]);
        }
    }
    if let BearingDef::Labyrinth { seal, .. } = &def {
        let flow = seal.flow(speeds[0]).map_err(bearing_err)?;
        if flow.choked {
            ctx.warn(&[rotorlab_core::Warning::new(
                "labyrinth_choked",
                format!(
                    "the last tooth is choked (exit/last-cavity pressure ratio below {:.4}): the leakage is Fliegner's and no longer depends on the exit pressure; near the onset it is about 1.5 % below Neumann's",
                    seal.critical_ratio()
                ),
            )]);
        }
        if !flow.subcritical_teeth.is_empty() {
            ctx.warn(&[rotorlab_core::Warning::new(
                "labyrinth_sonic_tooth",
                format!(
                    "teeth {:?} have a pressure ratio below the critical {:.4}: they would be sonic, which the model (choking checked at the last tooth only) does not represent; the leakage and coefficients are doubtful",
                    flow.subcritical_teeth,
                    seal.critical_ratio()
                ),
            )]);
        }
    }
    // a direction without stiffness (tilting pads loaded on a pad with zero preload: the
    // unloaded pads carry nothing and the loaded one resists only along its pivot line; a
    // lightly loaded rolling bearing with clearance) leaves the position there undetermined
    if let Some(p) = pts.iter().find(|p| {
        let k = p.k;
        let n2: f64 = k.iter().flatten().map(|v| v * v).sum();
        n2 > 0.0 && (k[0][0] * k[1][1] - k[0][1] * k[1][0]).abs() <= 1e-6 * n2
    }) {
        ctx.warn(&[rotorlab_core::Warning::new(
            "singular_stiffness",
            format!(
                "the stiffness matrix is singular at {:.0} rpm: one direction has (almost) no stiffness, so the shaft's position along it is not fixed by the bearing (tilting pads: zero preload with unloaded pads, add preload or load between pads; rolling bearings: a light load on an internal clearance loads one element); a rotor model gets no support stiffness there",
                p.speed_rpm
            ),
        )]);
    }
    // the laminar film theory is doubtful above the Taylor-vortex limit (seals use a
    // turbulent bulk-flow model)
    let laminar = def.laminar();
    if let Some(p) = pts.iter().find(|p| {
        laminar && matches!((p.reynolds_number, p.reynolds_limit), (Some(r), Some(l)) if r > l)
    }) {
        ctx.warn(&[rotorlab_core::Warning::new(
            "laminar_doubtful",
            format!(
                "film Reynolds number {:.0} exceeds the Taylor-vortex limit {:.0} from {:.0} rpm: the laminar theory used is doubtful (turbulence = \"ng-pan\" corrects plain and tilting-pad bearings)",
                p.reynolds_number.unwrap_or(0.0),
                p.reynolds_limit.unwrap_or(0.0),
                p.speed_rpm
            ),
        )]);
    }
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
                load_n,
                load_direction: frame.load_direction,
                points: &pts,
                whirl: whirl.as_deref(),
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
                q.eccentricity_ratio,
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
                speed_rpm: om * 30.0 / std::f64::consts::PI,
                whirl_hz: w / (2.0 * std::f64::consts::PI),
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

//! The drive-train model in SI units, as read from a file ([`crate::file`]) or built in code.
//!
//! Names connect the parts: every inertia, shaft, coupling and gear pair has a unique name, and
//! shafts, couplings and gear pairs name the inertias they join (`from`, `to`). A shaft or
//! coupling end may be `"ground"` (a spring to a fixed frame). The cross-references and the
//! topology are checked by [`crate::validate`].
//!
//! Conventions (docs/torsion.md): every angle is measured positive in the direction of rotation
//! of its own shaft; the speed ratio of a gear pair is the speed of `to` over the speed of
//! `from`; a shaft's torque is positive when its `from` end leads (the shaft drives from `from`
//! to `to`).

use rotorlab_core::Warning;
use std::f64::consts::PI;

/// The reserved end name of a spring to the fixed frame.
pub const GROUND: &str = "ground";

/// A complete drive train and the analyses its file asks for.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Train {
    /// title
    pub name: String,
    /// default reference shaft: the name of an inertia, shaft or coupling whose speed the
    /// results are referred to; `None` = the first inertia
    pub reference: Option<String>,
    /// allow closed loops whose speed ratios are consistent (four-square / back-to-back rigs)
    pub closed_loops: bool,
    /// rigid inertias (disks, hubs, rotors, gears)
    pub inertias: Vec<Inertia>,
    /// shafts and couplings
    pub shafts: Vec<Shaft>,
    /// gear pairs
    pub gears: Vec<Gear>,
    /// modal damping ratios, one per elastic mode in ascending frequency (the last value applies
    /// to the higher modes); empty for none
    pub modal_damping: Vec<f64>,
    /// number of modes whose shapes are reported (`None`: all up to 12)
    pub mode_count: Option<usize>,
    /// interference diagram and margin check
    pub interference: Option<InterferenceSpec>,
    /// steady harmonic response
    pub forced: Option<ForcedSpec>,
    /// transient response
    pub transient: Option<TransientSpec>,
    /// notes from reading the file
    pub warnings: Vec<Warning>,
}

/// A rigid inertia (one angular DOF unless it is fixed).
#[derive(Debug, Clone, PartialEq)]
pub struct Inertia {
    /// unique name
    pub name: String,
    /// polar mass moment of inertia, kg·m² (≥ 0)
    pub inertia_kg_m2: f64,
    /// absolute (to ground) viscous damping, N·m·s/rad (≥ 0)
    pub damping_n_m_s_rad: f64,
    /// held fixed (angle zero): a built-in end
    pub fixed: bool,
}

/// Shaft or coupling.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ShaftKind {
    /// a shaft section (massless spring or distributed-mass elements)
    Shaft,
    /// a coupling (massless spring with damping)
    Coupling,
}

impl ShaftKind {
    /// `"shaft"` or `"coupling"` (as in file tables and JSON).
    pub fn as_str(self) -> &'static str {
        match self {
            ShaftKind::Shaft => "shaft",
            ShaftKind::Coupling => "coupling",
        }
    }
}

/// How a shaft's own inertia enters the model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum MassModel {
    /// a massless spring (its inertia belongs in the end inertias)
    #[default]
    Massless,
    /// finite elements with half of each element's inertia at either node
    Lumped,
    /// finite elements with the consistent mass matrix `(J_e/6)[[2, 1], [1, 2]]`
    Consistent,
}

impl MassModel {
    /// `"massless"`, `"lumped"` or `"consistent"`.
    pub fn as_str(self) -> &'static str {
        match self {
            MassModel::Massless => "massless",
            MassModel::Lumped => "lumped",
            MassModel::Consistent => "consistent",
        }
    }
}

/// One uniform section of a shaft.
#[derive(Debug, Clone, PartialEq)]
pub struct Section {
    /// torsional stiffness of the section, N·m/rad (G J_p / L)
    pub stiffness_n_m_rad: f64,
    /// polar mass moment of inertia of the section, kg·m² (ρ J_p L); 0 if unknown
    pub inertia_kg_m2: f64,
    /// shear stress per unit torque at the outer surface, r_o / J_p in 1/m³ (`None` without a
    /// diameter)
    pub stress_per_torque: Option<f64>,
}

/// A shaft or coupling between two inertias (or an inertia and ground).
#[derive(Debug, Clone, PartialEq)]
pub struct Shaft {
    /// unique name
    pub name: String,
    /// shaft or coupling
    pub kind: ShaftKind,
    /// name of the inertia at the `from` end (or `"ground"`)
    pub from: String,
    /// name of the inertia at the `to` end (or `"ground"`)
    pub to: String,
    /// sections in series from `from` to `to` (a coupling has one)
    pub sections: Vec<Section>,
    /// mass model
    pub mass: MassModel,
    /// finite elements per section (for the lumped and consistent mass models)
    pub elements: usize,
    /// relative viscous damping across the whole shaft, N·m·s/rad
    pub damping_n_m_s_rad: f64,
    /// stress concentration factor applied to the shear stress (1 = none)
    pub stress_concentration: f64,
}

impl Shaft {
    /// Series stiffness of all sections, N·m/rad.
    pub fn stiffness(&self) -> f64 {
        1.0 / self
            .sections
            .iter()
            .map(|s| 1.0 / s.stiffness_n_m_rad)
            .sum::<f64>()
    }

    /// Total polar mass moment of inertia of the shaft, kg·m².
    pub fn inertia(&self) -> f64 {
        self.sections.iter().map(|s| s.inertia_kg_m2).sum()
    }
}

/// A flexible gear mesh, referred to the `from` gear.
#[derive(Debug, Clone, PartialEq)]
pub struct Mesh {
    /// torsional mesh stiffness seen by the `from` gear, N·m/rad (k_mesh r_b,from²)
    pub stiffness_n_m_rad: f64,
    /// torsional mesh damping seen by the `from` gear, N·m·s/rad (c_mesh r_b,from²)
    pub damping_n_m_s_rad: f64,
}

/// A gear pair: inertia `from` meshes with inertia `to`.
#[derive(Debug, Clone, PartialEq)]
pub struct Gear {
    /// unique name
    pub name: String,
    /// name of the driving-side gear inertia
    pub from: String,
    /// name of the driven-side gear inertia
    pub to: String,
    /// speed of `to` over speed of `from` (> 0); 0.25 is a 4:1 reduction
    pub speed_ratio: f64,
    /// tooth numbers (from, to), if given
    pub teeth: Option<[u32; 2]>,
    /// base radii (from, to) in m, if given
    pub base_radii_m: Option<[f64; 2]>,
    /// flexible mesh; `None` is a rigid ratio constraint
    pub mesh: Option<Mesh>,
}

/// Polar second moment of area of a hollow circular section, m⁴: π (d_o⁴ − d_i⁴) / 32.
pub fn polar_moment(od_m: f64, id_m: f64) -> f64 {
    PI * (od_m.powi(4) - id_m.powi(4)) / 32.0
}

/// Polar mass moment of inertia of a solid or hollow disk or cylinder, kg·m²:
/// ρ L π (d_o⁴ − d_i⁴) / 32.
pub fn disk_inertia(od_m: f64, id_m: f64, length_m: f64, density_kg_m3: f64) -> f64 {
    density_kg_m3 * length_m * polar_moment(od_m, id_m)
}

/// A section of a uniform solid or hollow shaft from geometry: stiffness G J_p / L, inertia
/// ρ J_p L (0 without a density), stress per torque r_o / J_p.
pub fn section_from_geometry(
    length_m: f64,
    od_m: f64,
    id_m: f64,
    shear_modulus_pa: f64,
    density_kg_m3: Option<f64>,
) -> Section {
    let jp = polar_moment(od_m, id_m);
    Section {
        stiffness_n_m_rad: shear_modulus_pa * jp / length_m,
        inertia_kg_m2: density_kg_m3.map_or(0.0, |rho| rho * jp * length_m),
        stress_per_torque: Some(0.5 * od_m / jp),
    }
}

// ---------------------------------------------------------------------------------------------
// analysis requests

/// `[interference]`: the interference (Campbell) diagram and the separation margin check.
#[derive(Debug, Clone, PartialEq)]
pub struct InterferenceSpec {
    /// operating speed range (min, max) of the `speed_of` shaft, rad/s
    pub operating_speeds: (f64, f64),
    /// name of the inertia, shaft or coupling whose speed is given (`None` = the reference)
    pub speed_of: Option<String>,
    /// right end of the diagram, rad/s of the `speed_of` shaft (`None` = 1.2 × max speed)
    pub diagram_max_speed: Option<f64>,
    /// required separation margin as a fraction (0.10 = ±10 %)
    pub required_margin: f64,
    /// orders of every shaft speed drawn and checked (default 1×, 2×)
    pub shaft_orders: Vec<f64>,
    /// further excitations
    pub excitations: Vec<ExcitationSpec>,
    /// modes above this frequency (rad/s) are not checked (`None`: 1.5 × the highest excitation
    /// frequency at the right end of the diagram)
    pub max_frequency: Option<f64>,
}

/// One family of excitation lines.
#[derive(Debug, Clone, PartialEq)]
pub enum ExcitationSpec {
    /// multiples of a shaft's speed
    Order {
        /// inertia, shaft or coupling name
        shaft: String,
        /// orders
        orders: Vec<f64>,
    },
    /// gear mesh frequency (teeth × speed of the `from` gear) and its harmonics
    Mesh {
        /// gear pair name (needs `teeth`)
        gear: String,
        /// harmonics of the mesh frequency
        orders: Vec<f64>,
    },
    /// blade (vane) pass frequency, blades × shaft speed, and harmonics
    BladePass {
        /// inertia, shaft or coupling name
        shaft: String,
        /// number of blades
        blades: u32,
        /// harmonics
        orders: Vec<f64>,
    },
    /// constant frequencies: line frequency and its multiples (motors, generators)
    Line {
        /// line frequency, rad/s
        frequency: f64,
        /// multiples (1, 2: line frequency and twice line frequency)
        orders: Vec<f64>,
    },
    /// variable-frequency drive torque harmonics: h × the drive's output frequency
    /// f_out = (poles/2) × shaft speed (rev/s), and interharmonics |p f_line − q f_out|
    Vfd {
        /// motor inertia, shaft or coupling name
        shaft: String,
        /// number of motor poles
        poles: u32,
        /// harmonics of the output frequency (6, 12, …)
        harmonics: Vec<f64>,
        /// supply line frequency, rad/s (needed for interharmonics)
        line_frequency: Option<f64>,
        /// (p, q) pairs of the interharmonics |p f_line − q f_out|
        interharmonics: Vec<(f64, f64)>,
    },
    /// k × slip frequency of a synchronous or induction motor, k (f_line − (poles/2) n)
    Slip {
        /// motor inertia, shaft or coupling name
        shaft: String,
        /// number of poles
        poles: u32,
        /// line frequency, rad/s
        line_frequency: f64,
        /// multiples of the slip frequency (2 for a synchronous motor's start)
        orders: Vec<f64>,
    },
}

/// `[forced]`: harmonic torques at inertias, swept over frequency.
#[derive(Debug, Clone, PartialEq)]
pub struct ForcedSpec {
    /// excitation frequencies, rad/s: strictly increasing, at most
    /// [`crate::forced::MAX_FREQUENCIES`] ([`crate::forced::check_frequencies`])
    pub frequencies: Vec<f64>,
    /// torques, all at the same frequency
    pub torques: Vec<HarmonicTorque>,
}

/// A harmonic torque `Re(T e^{i(ωt + φ)})` on an inertia, in the inertia's rotation direction.
#[derive(Debug, Clone, PartialEq)]
pub struct HarmonicTorque {
    /// inertia name
    pub inertia: String,
    /// 0-peak amplitude, N·m
    pub amplitude_n_m: f64,
    /// phase lead φ, rad
    pub phase_rad: f64,
}

/// Time integration scheme.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Method {
    /// Newmark average acceleration (no numerical damping)
    AverageAcceleration,
    /// HHT-α with α in [−1/3, 0]
    Hht(f64),
}

/// Initial condition of a transient.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    /// at rest, untwisted
    Rest,
    /// in static equilibrium under the loads at the start time (a balanced steady torque)
    Static,
}

/// `[transient]`: time integration of the train under torque time histories.
#[derive(Debug, Clone, PartialEq)]
pub struct TransientSpec {
    /// duration, s
    pub duration: f64,
    /// time step, s (`None`: chosen from the natural frequencies and the loads)
    pub time_step: Option<f64>,
    /// output interval for the time histories, s (`None`: about 2000 samples)
    pub output_step: Option<f64>,
    /// scheme
    pub method: Method,
    /// initial condition
    pub initial: Initial,
    /// torques
    pub loads: Vec<Load>,
}

/// A torque–speed curve for a motor start: a constant or a table against the speed fraction
/// n/n_sync.
#[derive(Debug, Clone, PartialEq)]
pub enum Curve {
    /// the same torque at every speed, N·m
    Constant(f64),
    /// piecewise linear in the speed fraction (0 … 1), N·m
    Table {
        /// speed fractions n/n_sync, increasing
        speed_fraction: Vec<f64>,
        /// torques, N·m
        torque_n_m: Vec<f64>,
    },
}

/// One decaying component `A e^{−t/τ} sin(k ω_line t + φ)` of a short-circuit torque.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Component {
    /// amplitude A, N·m
    pub amplitude_n_m: f64,
    /// decay time constant τ, s (infinite: no decay)
    pub time_constant_s: f64,
    /// phase φ, rad
    pub phase_rad: f64,
}

/// A torque time history on an inertia (positive in its rotation direction).
#[derive(Debug, Clone, PartialEq)]
pub enum Load {
    /// a constant torque for the whole run
    Constant {
        /// inertia name
        inertia: String,
        /// torque, N·m
        torque_n_m: f64,
    },
    /// a step (linear ramp over `rise_time_s`, 0 for a jump) from 0 to `torque_n_m` at `time_s`
    Step {
        /// inertia name
        inertia: String,
        /// torque after the step, N·m
        torque_n_m: f64,
        /// start of the step, s
        time_s: f64,
        /// ramp duration, s
        rise_time_s: f64,
    },
    /// a user time table, linear between points, held constant after the last point and zero
    /// before the first
    Table {
        /// inertia name
        inertia: String,
        /// times, s, increasing
        time_s: Vec<f64>,
        /// torques, N·m
        torque_n_m: Vec<f64>,
    },
    /// a harmonic torque `A sin(ω (t − t₀) + φ)` from `start_s` on
    Harmonic {
        /// inertia name
        inertia: String,
        /// amplitude, N·m
        amplitude_n_m: f64,
        /// frequency, rad/s
        frequency_rad_s: f64,
        /// phase, rad
        phase_rad: f64,
        /// start time, s
        start_s: f64,
    },
    /// a short-circuit air-gap torque from `time_s` on, applied against rotation:
    /// `−[A₀ e^{−t'/τ₀} + A₁ e^{−t'/τ₁} sin(ω t' + φ₁) + A₂ e^{−t'/τ₂} sin(2ω t' + φ₂)]`,
    /// t' = t − time_s, ω = line frequency
    ShortCircuit {
        /// generator (or motor) inertia name
        inertia: String,
        /// fault time, s
        time_s: f64,
        /// line frequency, rad/s
        line_frequency_rad_s: f64,
        /// 2 or 3 (for the report)
        phases: u32,
        /// unidirectional, line-frequency and twice-line-frequency components
        components: [Component; 3],
    },
    /// a motor start from rest: average air-gap torque from a torque–speed curve and a
    /// pulsating torque at `pulsation_order` × slip frequency; the train speed follows the
    /// rigid-body equation `J_ref dΩ/dt = Σ (referred torques)` with the load torque
    /// `T_L (n_L / n_L,sync)^e` against rotation at the load inertia.
    MotorStart {
        /// motor inertia name
        inertia: String,
        /// start time, s
        start_s: f64,
        /// line frequency, rad/s
        line_frequency_rad_s: f64,
        /// synchronous speed of the motor, rad/s
        synchronous_speed_rad_s: f64,
        /// average motor torque against the speed fraction
        average_torque: Curve,
        /// amplitude of the pulsating torque against the speed fraction
        pulsating_torque: Curve,
        /// multiple of the slip frequency s f_line at which the torque pulsates (2 for the
        /// salient-pole synchronous motor)
        pulsation_order: f64,
        /// load inertia, torque at the load's speed when the motor runs synchronously (N·m) and
        /// exponent of the speed law
        load: Option<(String, f64, f64)>,
    },
}

impl Load {
    /// The inertia the load acts on.
    pub fn inertia(&self) -> &str {
        match self {
            Load::Constant { inertia, .. }
            | Load::Step { inertia, .. }
            | Load::Table { inertia, .. }
            | Load::Harmonic { inertia, .. }
            | Load::ShortCircuit { inertia, .. }
            | Load::MotorStart { inertia, .. } => inertia,
        }
    }

    /// `"constant"`, `"step"`, `"table"`, `"harmonic"`, `"short_circuit"`, `"motor_start"`.
    pub fn kind(&self) -> &'static str {
        match self {
            Load::Constant { .. } => "constant",
            Load::Step { .. } => "step",
            Load::Table { .. } => "table",
            Load::Harmonic { .. } => "harmonic",
            Load::ShortCircuit { .. } => "short_circuit",
            Load::MotorStart { .. } => "motor_start",
        }
    }
}

//! The validated lateral rotor model in SI units: what every analysis consumes.
//!
//! Node numbering: shaft nodes `0..n_shaft` from left (z = 0) to right, then extra nodes
//! (support masses / pedestals) `n_shaft..`. Shaft nodes carry 4 DOFs `[x, y, α, β]`, extra
//! nodes 2 DOFs `[x, y]` (docs/conventions.md).

use crate::elements::shaft::ShaftElement;
use rotorlab_core::coeff::CoefficientModel;
use rotorlab_core::units::rad_s_to_rpm;
use serde::Serialize;

/// Kind of a two-node connection element.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ConnectionKind {
    /// a bearing (shaft to ground or to a support)
    Bearing,
    /// an annular seal or other fluid element acting on the shaft
    Seal,
    /// the flexible mounting of a support mass (support to ground or to another support)
    Support,
    /// a destabilising cross-coupled stiffness (aerodynamic cross-coupling of an impeller or
    /// stage: `kxy = Q`, `kyx = −Q`)
    CrossCoupling,
}

/// A rigid disk on a shaft node.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Disk {
    /// name (for output)
    pub name: String,
    /// shaft node
    pub node: usize,
    /// mass, kg
    pub mass: f64,
    /// polar moment of inertia, kg·m²
    pub ip: f64,
    /// transverse (diametral) moment of inertia, kg·m²
    pub it: f64,
}

/// A point mass (translation only) on any node.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PointMass {
    /// name
    pub name: String,
    /// node (shaft or extra)
    pub node: usize,
    /// mass in x and y, kg
    pub mass: (f64, f64),
}

/// A linear two-node connection: bearing, seal or support spring.
#[derive(Debug, Clone, PartialEq)]
pub struct Connection {
    /// name
    pub name: String,
    /// kind
    pub kind: ConnectionKind,
    /// node the force acts on (shaft node for bearings and seals)
    pub node: usize,
    /// the other node (an extra node), or `None` for ground
    pub to: Option<usize>,
    /// coefficients (force on `node` = −K(q_node − q_to) − C(…)' − M(…)'')
    pub coefficients: CoefficientModel,
}

/// An extra (non-shaft) node with 2 translational DOFs, e.g. a pedestal mass.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ExtraNode {
    /// name
    pub name: String,
}

/// Rotor-level damping applied to the shaft and disks.
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct RotorDamping {
    /// proportional damping C = α M_rotor + β K_rotor (α in 1/s, β in s)
    pub rayleigh: Option<(f64, f64)>,
    /// modal damping ratios of the free–free rotor's elastic modes (ascending; last repeats)
    pub modal: Option<Vec<f64>>,
    /// internal (rotating) viscous damping of the shaft, s: the shaft's material damping
    /// `C_i = η K_shaft` acts on the strain rate seen in the rotating frame, which gives the
    /// damping `C_i` and the circulatory stiffness `Ω K_c` (docs/elements.md)
    pub internal: Option<f64>,
}

/// Defaults for analyses, from the model file's `[analysis]` block.
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct AnalysisDefaults {
    /// speed for a single-speed analysis, rad/s
    pub speed: Option<f64>,
    /// speed list for sweeps, rad/s
    pub speeds: Option<Vec<f64>>,
    /// number of modes
    pub modes: Option<usize>,
    /// excitation orders for critical speeds
    pub orders: Option<Vec<f64>>,
}

/// The kind of machine, for the API 617 stage cross-coupling factor `B`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum Machine {
    /// centrifugal compressor (`B = 3`)
    #[default]
    Compressor,
    /// turbine (`B = 1.5`)
    Turbine,
}

impl Machine {
    /// The factor `B` of the API 617 Level I formula.
    pub fn api_b(self) -> f64 {
        match self {
            Machine::Compressor => 3.0,
            Machine::Turbine => 1.5,
        }
    }
}

/// An impeller or turbine stage: the data of the API 617 anticipated cross-coupling.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Stage {
    /// name
    pub name: String,
    /// shaft node
    pub node: usize,
    /// rated stage power, W
    pub power_w: f64,
    /// impeller (or blade pitch) diameter, m
    pub diameter_m: f64,
    /// minimum of diffuser and impeller discharge width (or blade height), m
    pub height_m: f64,
    /// discharge over suction gas density (1 for turbines)
    pub density_ratio: f64,
}

/// A close-clearance location (seal, impeller eye, balance piston).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Clearance {
    /// name
    pub name: String,
    /// shaft node
    pub node: usize,
    /// axial position, m
    pub z_m: f64,
    /// minimum diametral running clearance, m
    pub diametral_m: f64,
}

/// Design data of the machine (`[design]` in the model file).
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct Design {
    /// machine kind
    pub machine: Machine,
    /// minimum operating speed, rad/s
    pub min_speed: Option<f64>,
    /// maximum continuous speed, rad/s
    pub max_continuous_speed: Option<f64>,
    /// trip speed, rad/s
    pub trip_speed: Option<f64>,
    /// average gas density, kg/m³ (for the API 617 CSR screen)
    pub gas_density: Option<f64>,
    /// impeller or turbine stages
    pub stages: Vec<Stage>,
    /// close-clearance locations
    pub clearances: Vec<Clearance>,
}

/// A bearing whose coefficients come from a bearing calculator definition file.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BearingFile {
    /// index into `RotorModel::connections`
    pub connection: usize,
    /// field path for messages, e.g. `model.toml: bearings[0].bearing`
    pub field: String,
    /// the definition file (resolved against the model file's folder)
    pub file: std::path::PathBuf,
    /// static load, N (`None`: from a rigid-support static analysis)
    pub load_n: Option<f64>,
    /// table speeds, rad/s (`None`: the model's `[analysis] speeds`)
    pub speeds: Option<Vec<f64>>,
    /// whirl frequencies of a frequency-dependent table, rad/s (`None`: the calculator's
    /// default)
    pub whirl: Option<Vec<f64>>,
}

/// A lateral rotor–bearing–support model.
#[derive(Debug, Clone, PartialEq)]
pub struct RotorModel {
    /// model name
    pub name: String,
    /// axial positions of the shaft nodes, m (strictly increasing)
    pub nodes_z: Vec<f64>,
    /// shaft elements, element e joins nodes `left` and `left + 1`
    pub elements: Vec<ShaftElement>,
    /// disks
    pub disks: Vec<Disk>,
    /// point masses
    pub point_masses: Vec<PointMass>,
    /// bearings, seals and support springs
    pub connections: Vec<Connection>,
    /// extra nodes (numbered after the shaft nodes)
    pub extra_nodes: Vec<ExtraNode>,
    /// rotor damping
    pub damping: RotorDamping,
    /// analysis defaults
    pub analysis: AnalysisDefaults,
    /// design data: operating speeds, stages and close clearances (for design checks such as
    /// the API 617 analysis)
    pub design: Design,
    /// bearings whose coefficients come from a calculator definition file; until
    /// [`RotorModel::resolve_bearing_files`] has filled them in they have zero coefficients
    /// and analyses refuse the model
    pub bearing_files: Vec<BearingFile>,
    /// notes from reading the model (e.g. how a ROSS feature was mapped)
    pub warnings: Vec<rotorlab_core::Warning>,
}

impl RotorModel {
    /// Number of shaft nodes.
    pub fn n_shaft_nodes(&self) -> usize {
        self.nodes_z.len()
    }

    /// Total number of nodes (shaft + extra).
    pub fn n_nodes(&self) -> usize {
        self.nodes_z.len() + self.extra_nodes.len()
    }

    /// Number of degrees of freedom: 4 per shaft node, 2 per extra node.
    pub fn ndof(&self) -> usize {
        4 * self.nodes_z.len() + 2 * self.extra_nodes.len()
    }

    /// First DOF index of node `n` (x; y is next; for shaft nodes α and β follow).
    pub fn dof(&self, n: usize) -> usize {
        let ns = self.nodes_z.len();
        if n < ns { 4 * n } else { 4 * ns + 2 * (n - ns) }
    }

    /// True for shaft nodes.
    pub fn is_shaft_node(&self, n: usize) -> bool {
        n < self.nodes_z.len()
    }

    /// Human label of a node: "3 (z = 0.750 m)" or "9 (support 'ped')".
    pub fn node_label(&self, n: usize) -> String {
        if self.is_shaft_node(n) {
            format!("{n} (z = {:.4} m)", self.nodes_z[n])
        } else {
            format!("{n} ({})", self.extra_nodes[n - self.nodes_z.len()].name)
        }
    }

    /// Total rotor mass (shaft elements, disks, point masses on shaft nodes), kg.
    pub fn rotor_mass(&self) -> f64 {
        let shaft: f64 = self.elements.iter().map(|e| e.mass()).sum();
        let disks: f64 = self.disks.iter().map(|d| d.mass).sum();
        let pm: f64 = self
            .point_masses
            .iter()
            .filter(|p| self.is_shaft_node(p.node))
            .map(|p| 0.5 * (p.mass.0 + p.mass.1))
            .sum();
        shaft + disks + pm
    }

    /// Axial position of the rotor's centre of mass, m (shaft elements at their centroids —
    /// the mid-length of a uniform element, nearer the thicker end of a tapered one — disks
    /// and shaft point masses).
    pub fn mass_center(&self) -> f64 {
        let mut m = 0.0;
        let mut mz = 0.0;
        for e in &self.elements {
            m += e.mass();
            mz += e.mass() * self.nodes_z[e.left] + e.mass_moment();
        }
        for d in &self.disks {
            m += d.mass;
            mz += d.mass * self.nodes_z[d.node];
        }
        for p in self
            .point_masses
            .iter()
            .filter(|p| self.is_shaft_node(p.node))
        {
            let pm = 0.5 * (p.mass.0 + p.mass.1);
            m += pm;
            mz += pm * self.nodes_z[p.node];
        }
        if m > 0.0 { mz / m } else { 0.5 * self.length() }
    }

    /// Rotor length (first to last shaft node), m.
    pub fn length(&self) -> f64 {
        match (self.nodes_z.first(), self.nodes_z.last()) {
            (Some(a), Some(b)) => b - a,
            _ => 0.0,
        }
    }

    /// Bearings and seals (connections acting on shaft nodes).
    pub fn bearings(&self) -> impl Iterator<Item = &Connection> {
        self.connections
            .iter()
            .filter(|c| c.kind != ConnectionKind::Support)
    }

    /// Add a cross-coupled stiffness `Q` (N/m: `kxy = Q`, `kyx = −Q`, forward-whirl
    /// destabilising for `Q > 0`) acting on shaft node `node`.
    pub fn add_cross_coupling(&mut self, name: impl Into<String>, node: usize, q: f64) {
        self.connections.push(Connection {
            name: name.into(),
            kind: ConnectionKind::CrossCoupling,
            node,
            to: None,
            coefficients: CoefficientModel::Constant(rotorlab_core::coeff::Coefficients {
                k: [[0.0, q], [-q, 0.0]],
                ..Default::default()
            }),
        });
    }

    /// True when any coefficient depends on speed.
    pub fn is_speed_dependent(&self) -> bool {
        self.connections
            .iter()
            .any(|c| c.coefficients.is_speed_dependent())
    }

    /// A one-line summary: nodes, elements, DOFs, mass.
    pub fn summary(&self) -> String {
        format!(
            "{}: {} shaft nodes, {} elements, {} disks, {} bearings/seals, {} extra nodes, {} DOFs, rotor mass {:.3} kg, length {:.4} m",
            self.name,
            self.n_shaft_nodes(),
            self.elements.len(),
            self.disks.len(),
            self.bearings().count(),
            self.extra_nodes.len(),
            self.ndof(),
            self.rotor_mass(),
            self.length()
        )
    }
}

/// Speed in rpm for messages.
pub fn rpm(w: f64) -> f64 {
    rad_s_to_rpm(w)
}

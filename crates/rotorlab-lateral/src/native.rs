//! The native rotor model file (TOML, or JSON with the same schema): the serde schema and its
//! translation into a validated [`RotorModel`]. The format is documented in
//! `docs/model-format.md`.

use crate::elements::disk_from_geometry;
use crate::elements::shaft::{Beam, Formulation, Layer, MassModel, ShaftElement, ShearCoefficient};
use crate::error::LateralError;
use crate::material::{self, Material};
use crate::model::{
    AnalysisDefaults, BearingFile, Clearance, Connection, ConnectionKind, Design, Disk, ExtraNode,
    Machine, PointMass, RotorDamping, RotorModel, Stage,
};
use rotorlab_core::coeff::{COEFF_NAMES, CoefficientModel, CoefficientTable, Coefficients};
use rotorlab_core::interp::{Extrapolation, Method as Interp};
use rotorlab_core::units::{Quantity, Value, parse_list, rad_s_to_rpm};
use serde::{Deserialize, Serialize};
use std::collections::HashMap;

/// The most shaft elements a model may have (the sum over all sections, from `elements`,
/// `max_element_length` or the default one-diameter mesh; component nodes come on top). A
/// converged model needs tens to a few hundred elements; the limit stops a typo such as
/// `max_element_length = "1 nm"` before it allocates gigabytes. Documented in
/// docs/model-format.md § Mesh.
pub const MAX_SHAFT_ELEMENTS: usize = 100_000;

/// Top level of a model file.
#[derive(Debug, Clone, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct RawModel {
    /// model name
    #[serde(skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// free text
    #[serde(skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    /// element formulation defaults
    #[serde(skip_serializing_if = "Option::is_none")]
    pub elements: Option<RawFormulation>,
    /// automatic subdivision
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mesh: Option<RawMesh>,
    /// user materials (the built-in library is always available)
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub materials: Vec<RawMaterial>,
    /// shaft sections, laid end to end from z = 0
    #[serde(default)]
    pub shaft: Vec<RawSection>,
    /// rigid disks
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub disks: Vec<RawDisk>,
    /// point masses
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub point_masses: Vec<RawPointMass>,
    /// bearings
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub bearings: Vec<RawBearing>,
    /// seals
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub seals: Vec<RawBearing>,
    /// supports (pedestals): a mass on its own springs to ground
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub supports: Vec<RawSupport>,
    /// destabilising cross-coupled stiffness (impellers, stages)
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub cross_coupling: Vec<RawCrossCoupling>,
    /// rotor damping
    #[serde(skip_serializing_if = "Option::is_none")]
    pub damping: Option<RawDamping>,
    /// analysis defaults
    #[serde(skip_serializing_if = "Option::is_none")]
    pub analysis: Option<RawAnalysis>,
    /// design data: operating speeds, stages, close clearances
    #[serde(skip_serializing_if = "Option::is_none")]
    pub design: Option<RawDesign>,
}

/// `[design]`: what the machine is and how it runs, for design checks (API 617).
#[derive(Debug, Clone, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct RawDesign {
    /// "compressor" (default) or "turbine"
    #[serde(skip_serializing_if = "Option::is_none")]
    pub machine: Option<String>,
    /// minimum operating speed
    #[serde(skip_serializing_if = "Option::is_none")]
    pub min_speed: Option<Value>,
    /// maximum continuous speed
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_continuous_speed: Option<Value>,
    /// trip speed
    #[serde(skip_serializing_if = "Option::is_none")]
    pub trip_speed: Option<Value>,
    /// average gas density
    #[serde(skip_serializing_if = "Option::is_none")]
    pub gas_density: Option<Value>,
    /// stages
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub stages: Vec<RawStage>,
    /// close clearances
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub clearances: Vec<RawClearance>,
}

/// `[[design.stages]]`
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct RawStage {
    /// name
    #[serde(skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// shaft node
    #[serde(skip_serializing_if = "Option::is_none")]
    pub node: Option<usize>,
    /// axial position
    #[serde(skip_serializing_if = "Option::is_none")]
    pub z: Option<Value>,
    /// rated stage power
    pub power: Value,
    /// impeller diameter
    pub diameter: Value,
    /// discharge width
    pub height: Value,
    /// discharge/suction density ratio (default 1)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub density_ratio: Option<f64>,
}

/// `[[design.clearances]]`
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct RawClearance {
    /// name
    #[serde(skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// shaft node
    #[serde(skip_serializing_if = "Option::is_none")]
    pub node: Option<usize>,
    /// axial position
    #[serde(skip_serializing_if = "Option::is_none")]
    pub z: Option<Value>,
    /// minimum diametral running clearance
    pub clearance: Value,
}

/// `[elements]` and per-section formulation overrides.
#[derive(Debug, Clone, Default, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct RawFormulation {
    /// "timoshenko" or "euler-bernoulli"
    #[serde(skip_serializing_if = "Option::is_none")]
    pub beam: Option<String>,
    /// "consistent", "distributed" or "lumped"
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mass: Option<String>,
    /// "cowper", "hutchinson" or a number
    #[serde(skip_serializing_if = "Option::is_none")]
    pub shear_coefficient: Option<Value>,
    /// include rotary inertia
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rotary_inertia: Option<bool>,
    /// include gyroscopic terms
    #[serde(skip_serializing_if = "Option::is_none")]
    pub gyroscopic: Option<bool>,
}

/// `[mesh]`
#[derive(Debug, Clone, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct RawMesh {
    /// default largest element length (default: the section's largest outer diameter)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_element_length: Option<Value>,
}

/// `[[materials]]`
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct RawMaterial {
    /// name
    pub name: String,
    /// Young's modulus
    #[serde(rename = "E")]
    pub e: Value,
    /// shear modulus (or give `nu`)
    #[serde(rename = "G", skip_serializing_if = "Option::is_none")]
    pub g: Option<Value>,
    /// Poisson's ratio (or give `G`)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub nu: Option<f64>,
    /// density
    pub density: Value,
}

/// `[[shaft]]` section.
#[derive(Debug, Clone, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct RawSection {
    /// optional name
    #[serde(skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// length
    pub length: Option<Value>,
    /// outer diameter (uniform)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub od: Option<Value>,
    /// inner diameter (uniform, default 0)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub id: Option<Value>,
    /// outer diameter at the left end (tapered)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub od_left: Option<Value>,
    /// outer diameter at the right end
    #[serde(skip_serializing_if = "Option::is_none")]
    pub od_right: Option<Value>,
    /// inner diameter at the left end
    #[serde(skip_serializing_if = "Option::is_none")]
    pub id_left: Option<Value>,
    /// inner diameter at the right end
    #[serde(skip_serializing_if = "Option::is_none")]
    pub id_right: Option<Value>,
    /// material name
    pub material: Option<String>,
    /// number of elements
    #[serde(skip_serializing_if = "Option::is_none")]
    pub elements: Option<usize>,
    /// largest element length
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_element_length: Option<Value>,
    /// extra concentric layers
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub layers: Vec<RawLayer>,
    /// formulation overrides for this section
    #[serde(skip_serializing_if = "Option::is_none")]
    pub formulation: Option<RawFormulation>,
    /// element proportional damping C = α M + β K of this section
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rayleigh: Option<RawRayleigh>,
}

/// `[[shaft.layers]]`
#[derive(Debug, Clone, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct RawLayer {
    /// outer diameter (uniform)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub od: Option<Value>,
    /// inner diameter (uniform)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub id: Option<Value>,
    /// outer diameter, left
    #[serde(skip_serializing_if = "Option::is_none")]
    pub od_left: Option<Value>,
    /// outer diameter, right
    #[serde(skip_serializing_if = "Option::is_none")]
    pub od_right: Option<Value>,
    /// inner diameter, left
    #[serde(skip_serializing_if = "Option::is_none")]
    pub id_left: Option<Value>,
    /// inner diameter, right
    #[serde(skip_serializing_if = "Option::is_none")]
    pub id_right: Option<Value>,
    /// material
    pub material: Option<String>,
    /// adds stiffness (default true); false: mass only
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stiffness: Option<bool>,
    /// formulation of this layer if it differs from the section's (the layer then becomes a
    /// parallel element on the same nodes)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub formulation: Option<RawFormulation>,
    /// proportional damping of this layer if it differs from the section's
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rayleigh: Option<RawRayleigh>,
}

/// Rayleigh coefficients, or a damping ratio at two frequencies.
#[derive(Debug, Clone, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct RawRayleigh {
    /// α (1/s)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub alpha: Option<f64>,
    /// β (s)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub beta: Option<f64>,
    /// damping ratio at f1 and f2
    #[serde(skip_serializing_if = "Option::is_none")]
    pub zeta: Option<f64>,
    /// first frequency
    #[serde(skip_serializing_if = "Option::is_none")]
    pub f1: Option<Value>,
    /// second frequency
    #[serde(skip_serializing_if = "Option::is_none")]
    pub f2: Option<Value>,
}

/// Where a component sits: `node = i` or `z = "0.5 m"`.
#[derive(Debug, Clone, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct RawDisk {
    /// name
    #[serde(skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// node index
    #[serde(skip_serializing_if = "Option::is_none")]
    pub node: Option<usize>,
    /// axial position
    #[serde(skip_serializing_if = "Option::is_none")]
    pub z: Option<Value>,
    /// mass
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mass: Option<Value>,
    /// polar inertia
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ip: Option<Value>,
    /// transverse (diametral) inertia
    #[serde(skip_serializing_if = "Option::is_none")]
    pub it: Option<Value>,
    /// geometry: outer diameter
    #[serde(skip_serializing_if = "Option::is_none")]
    pub od: Option<Value>,
    /// geometry: bore
    #[serde(skip_serializing_if = "Option::is_none")]
    pub bore: Option<Value>,
    /// geometry: axial width
    #[serde(skip_serializing_if = "Option::is_none")]
    pub width: Option<Value>,
    /// geometry: material
    #[serde(skip_serializing_if = "Option::is_none")]
    pub material: Option<String>,
}

/// `[[point_masses]]`
#[derive(Debug, Clone, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct RawPointMass {
    /// name
    #[serde(skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// shaft node
    #[serde(skip_serializing_if = "Option::is_none")]
    pub node: Option<usize>,
    /// axial position
    #[serde(skip_serializing_if = "Option::is_none")]
    pub z: Option<Value>,
    /// on a support instead of the shaft
    #[serde(skip_serializing_if = "Option::is_none")]
    pub support: Option<String>,
    /// mass (both directions)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mass: Option<Value>,
    /// mass in x
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mx: Option<Value>,
    /// mass in y
    #[serde(skip_serializing_if = "Option::is_none")]
    pub my: Option<Value>,
}

/// The coefficient fields shared by bearings, seals and supports.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RawCoefficients {
    /// isotropic stiffness shorthand (kxx = kyy)
    pub k: Option<Value>,
    /// isotropic damping shorthand (cxx = cyy)
    pub c: Option<Value>,
    #[allow(missing_docs)]
    pub kxx: Option<Value>,
    #[allow(missing_docs)]
    pub kxy: Option<Value>,
    #[allow(missing_docs)]
    pub kyx: Option<Value>,
    #[allow(missing_docs)]
    pub kyy: Option<Value>,
    #[allow(missing_docs)]
    pub cxx: Option<Value>,
    #[allow(missing_docs)]
    pub cxy: Option<Value>,
    #[allow(missing_docs)]
    pub cyx: Option<Value>,
    #[allow(missing_docs)]
    pub cyy: Option<Value>,
    #[allow(missing_docs)]
    pub mxx: Option<Value>,
    #[allow(missing_docs)]
    pub mxy: Option<Value>,
    #[allow(missing_docs)]
    pub myx: Option<Value>,
    #[allow(missing_docs)]
    pub myy: Option<Value>,
}

/// Table of coefficients: `speeds` and one column per coefficient (numbers in SI or
/// strings with units), same length as `speeds`. `k`/`c` are isotropic shorthands. With
/// `frequencies` (whirl frequencies) the columns are arrays `[speed][frequency]`, or one value
/// per frequency when `speeds` is left out (coefficients independent of speed).
#[derive(Debug, Clone, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
#[allow(missing_docs)]
pub struct RawTable {
    /// rotor speeds (with units), strictly increasing (may be left out with `frequencies`)
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub speeds: Vec<Value>,
    /// whirl (vibration) frequencies (with units), strictly increasing, ≥ 0
    #[serde(skip_serializing_if = "Option::is_none")]
    pub frequencies: Option<Vec<Value>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub k: Option<Column>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub c: Option<Column>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub kxx: Option<Column>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub kxy: Option<Column>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub kyx: Option<Column>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub kyy: Option<Column>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cxx: Option<Column>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cxy: Option<Column>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cyx: Option<Column>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cyy: Option<Column>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mxx: Option<Column>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mxy: Option<Column>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub myx: Option<Column>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub myy: Option<Column>,
    /// "pchip" (default) or "linear"
    #[serde(skip_serializing_if = "Option::is_none")]
    pub interpolation: Option<String>,
    /// "hold" (default), "linear" (end slope), "extend" (end polynomial) or "error"
    #[serde(skip_serializing_if = "Option::is_none")]
    pub extrapolation: Option<String>,
}

/// A table column: one value per speed (or per frequency of a table without speeds), or an
/// array per speed with one value per frequency.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(untagged)]
pub enum Column {
    /// `["1 MN/m", "2 MN/m"]`
    Flat(Vec<Value>),
    /// `[["1 MN/m", "1.1 MN/m"], ["2 MN/m", "2.2 MN/m"]]`: `[speed][frequency]`
    Grid(Vec<Vec<Value>>),
}

impl Column {
    /// Every value of the column.
    pub fn values_mut(&mut self) -> Box<dyn Iterator<Item = &mut Value> + '_> {
        match self {
            Column::Flat(v) => Box::new(v.iter_mut()),
            Column::Grid(g) => Box::new(g.iter_mut().flatten()),
        }
    }
}

impl From<Vec<Value>> for Column {
    fn from(v: Vec<Value>) -> Self {
        Column::Flat(v)
    }
}

macro_rules! with_coefficients {
    ($(#[$meta:meta])* pub struct $name:ident { $($(#[$fm:meta])* pub $f:ident : $t:ty,)* }) => {
        $(#[$meta])*
        #[derive(Debug, Clone, Default, Deserialize, Serialize)]
        #[serde(deny_unknown_fields)]
        #[allow(missing_docs)]
        pub struct $name {
            $($(#[$fm])* pub $f: $t,)*
            #[serde(skip_serializing_if = "Option::is_none")]
            pub k: Option<Value>,
            #[serde(skip_serializing_if = "Option::is_none")]
            pub c: Option<Value>,
            #[serde(skip_serializing_if = "Option::is_none")]
            pub kxx: Option<Value>,
            #[serde(skip_serializing_if = "Option::is_none")]
            pub kxy: Option<Value>,
            #[serde(skip_serializing_if = "Option::is_none")]
            pub kyx: Option<Value>,
            #[serde(skip_serializing_if = "Option::is_none")]
            pub kyy: Option<Value>,
            #[serde(skip_serializing_if = "Option::is_none")]
            pub cxx: Option<Value>,
            #[serde(skip_serializing_if = "Option::is_none")]
            pub cxy: Option<Value>,
            #[serde(skip_serializing_if = "Option::is_none")]
            pub cyx: Option<Value>,
            #[serde(skip_serializing_if = "Option::is_none")]
            pub cyy: Option<Value>,
            #[serde(skip_serializing_if = "Option::is_none")]
            pub mxx: Option<Value>,
            #[serde(skip_serializing_if = "Option::is_none")]
            pub mxy: Option<Value>,
            #[serde(skip_serializing_if = "Option::is_none")]
            pub myx: Option<Value>,
            #[serde(skip_serializing_if = "Option::is_none")]
            pub myy: Option<Value>,
        }
        impl $name {
            /// The constant-coefficient fields.
            pub fn coefficients(&self) -> RawCoefficients {
                RawCoefficients {
                    k: self.k.clone(),
                    c: self.c.clone(),
                    kxx: self.kxx.clone(),
                    kxy: self.kxy.clone(),
                    kyx: self.kyx.clone(),
                    kyy: self.kyy.clone(),
                    cxx: self.cxx.clone(),
                    cxy: self.cxy.clone(),
                    cyx: self.cyx.clone(),
                    cyy: self.cyy.clone(),
                    mxx: self.mxx.clone(),
                    mxy: self.mxy.clone(),
                    myx: self.myx.clone(),
                    myy: self.myy.clone(),
                }
            }
            /// Set the constant-coefficient fields.
            pub fn set_coefficients(&mut self, c: RawCoefficients) {
                self.k = c.k;
                self.c = c.c;
                self.kxx = c.kxx;
                self.kxy = c.kxy;
                self.kyx = c.kyx;
                self.kyy = c.kyy;
                self.cxx = c.cxx;
                self.cxy = c.cxy;
                self.cyx = c.cyx;
                self.cyy = c.cyy;
                self.mxx = c.mxx;
                self.mxy = c.mxy;
                self.myx = c.myx;
                self.myy = c.myy;
            }
        }
    };
}

with_coefficients! {
    /// `[[bearings]]` and `[[seals]]`: constant coefficients (kxx … myy, or the isotropic `k`,
    /// `c`) or a `[table]` vs speed.
    pub struct RawBearing {
        /// name
        #[serde(skip_serializing_if = "Option::is_none")]
        pub name: Option<String>,
        /// shaft node
        #[serde(skip_serializing_if = "Option::is_none")]
        pub node: Option<usize>,
        /// axial position
        #[serde(skip_serializing_if = "Option::is_none")]
        pub z: Option<Value>,
        /// support the bearing sits on (default: ground)
        #[serde(skip_serializing_if = "Option::is_none")]
        pub support: Option<String>,
        /// speed-dependent coefficients
        #[serde(skip_serializing_if = "Option::is_none")]
        pub table: Option<RawTable>,
        /// coefficients from a bearing calculator definition file
        #[serde(skip_serializing_if = "Option::is_none")]
        pub bearing: Option<RawBearingFile>,
    }
}

/// `bearing = { file = "brg.toml", load = "2 kN", speeds = "…" }` in a `[[bearings]]` entry:
/// the coefficients come from the bearing calculator at the given speeds (default: the
/// model's `[analysis] speeds`) and static load (default: this bearing's reaction from a
/// rigid-support static analysis of the rotor under gravity).
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct RawBearingFile {
    /// definition file, relative to the model file
    pub file: String,
    /// static load on the bearing (magnitude; direction from the static analysis, or −y)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub load: Option<Value>,
    /// speeds of the table
    #[serde(skip_serializing_if = "Option::is_none")]
    pub speeds: Option<SpeedsSpec>,
    /// whirl frequencies of a frequency-dependent table (magnetic bearings, seals, tilting
    /// pads), e.g. "0Hz..400Hz:41"
    #[serde(skip_serializing_if = "Option::is_none")]
    pub whirl: Option<SpeedsSpec>,
}

impl RawModel {
    /// Rewrite every file reference of the model (today: the bearing definition files of
    /// `bearing = { file = … }`, which are relative to the model file) so that they still
    /// point at the same files when the model is written to `output_dir` instead of
    /// `model_dir`. A reference becomes a path relative to `output_dir` (with `/`
    /// separators) when the two folders share a root, an absolute path otherwise (e.g. another
    /// drive); an absolute reference is kept. Returns the `(old, new)` pairs that changed.
    pub fn rebase_file_references(
        &mut self,
        model_dir: &std::path::Path,
        output_dir: &std::path::Path,
    ) -> Vec<(String, String)> {
        let mut changed = Vec::new();
        for b in self.bearings.iter_mut().chain(self.seals.iter_mut()) {
            if let Some(bf) = &mut b.bearing {
                let new = rebase_path(&bf.file, model_dir, output_dir);
                if new != bf.file {
                    changed.push((std::mem::replace(&mut bf.file, new.clone()), new));
                }
            }
        }
        changed
    }
}

/// An absolute, normalised form of `p`: the canonical path when it exists, otherwise the
/// absolute path with `.` and `..` removed lexically.
fn absolute(p: &std::path::Path) -> std::path::PathBuf {
    use std::path::Component;
    if let Ok(c) = p.canonicalize() {
        return c;
    }
    let abs = std::path::absolute(p).unwrap_or_else(|_| p.to_path_buf());
    let mut out = std::path::PathBuf::new();
    for c in abs.components() {
        match c {
            Component::CurDir => {}
            Component::ParentDir => {
                out.pop();
            }
            c => out.push(c),
        }
    }
    out
}

/// `reference` (relative to `from_dir`, or absolute) as a path relative to `to_dir`.
fn rebase_path(reference: &str, from_dir: &std::path::Path, to_dir: &std::path::Path) -> String {
    use std::path::{Component, Path};
    let r = Path::new(reference);
    if r.is_absolute() {
        return reference.to_string();
    }
    let target = absolute(&from_dir.join(r));
    let base = absolute(to_dir);
    let t: Vec<Component> = target.components().collect();
    let b: Vec<Component> = base.components().collect();
    let common = t.iter().zip(&b).take_while(|(x, y)| x == y).count();
    // no common root (another drive or UNC share): only an absolute path reaches the file
    let shares_root = t
        .first()
        .zip(b.first())
        .is_some_and(|(x, y)| x == y && matches!(x, Component::RootDir | Component::Prefix(_)));
    if !shares_root || common == 0 {
        return target.display().to_string();
    }
    let mut parts: Vec<String> = vec!["..".to_string(); b.len() - common];
    parts.extend(
        t[common..]
            .iter()
            .map(|c| c.as_os_str().to_string_lossy().into_owned()),
    );
    parts.join("/")
}

with_coefficients! {
    /// `[[supports]]`: a mass (pedestal) on its own springs and dampers to ground (or to
    /// another support).
    pub struct RawSupport {
        /// name (referenced by bearings)
        pub name: String,
        /// mass (both directions)
        #[serde(skip_serializing_if = "Option::is_none")]
        pub mass: Option<Value>,
        /// mass in x
        #[serde(skip_serializing_if = "Option::is_none")]
        pub mx: Option<Value>,
        /// mass in y
        #[serde(skip_serializing_if = "Option::is_none")]
        pub my: Option<Value>,
        /// the support this one sits on (default: ground)
        #[serde(skip_serializing_if = "Option::is_none")]
        pub support: Option<String>,
        /// speed-dependent mounting coefficients
        #[serde(skip_serializing_if = "Option::is_none")]
        pub table: Option<RawTable>,
    }
}

/// `[damping]`
#[derive(Debug, Clone, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct RawDamping {
    /// proportional damping of the rotor
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rayleigh: Option<RawRayleigh>,
    /// modal damping ratio(s) of the free–free rotor
    #[serde(skip_serializing_if = "Option::is_none")]
    pub modal: Option<OneOrMany>,
    /// internal (rotating) damping of the shaft
    #[serde(skip_serializing_if = "Option::is_none")]
    pub internal: Option<RawInternalDamping>,
}

/// `[damping] internal = { viscous = "2e-4 s" }` or `{ loss_factor = 0.01, frequency = "60 Hz" }`:
/// the shaft's material damping acting in the rotating frame. A loss factor (hysteretic
/// damping) is represented by its equivalent viscous coefficient `η/ω` at the stated
/// rotating-frame vibration frequency `ω`.
#[derive(Debug, Clone, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct RawInternalDamping {
    /// viscous coefficient η (C_i = η K_shaft), a time
    #[serde(skip_serializing_if = "Option::is_none")]
    pub viscous: Option<Value>,
    /// hysteretic loss factor (dimensionless)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub loss_factor: Option<f64>,
    /// frequency at which the loss factor is matched
    #[serde(skip_serializing_if = "Option::is_none")]
    pub frequency: Option<Value>,
}

/// `[[cross_coupling]]`: a destabilising cross-coupled stiffness at a shaft position, given
/// directly (`q`), by Alford's formula (`alford`) or by the API 617 stage formula (`api`).
#[derive(Debug, Clone, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct RawCrossCoupling {
    /// name
    #[serde(skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// shaft node
    #[serde(skip_serializing_if = "Option::is_none")]
    pub node: Option<usize>,
    /// axial position
    #[serde(skip_serializing_if = "Option::is_none")]
    pub z: Option<Value>,
    /// cross-coupled stiffness Q (kxy = Q, kyx = −Q)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub q: Option<Value>,
    /// Alford: Q = β T/(D h)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub alford: Option<RawAlford>,
    /// API 617: Q = P B C/(D H N) (ρd/ρs)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub api: Option<RawApiStage>,
}

/// Alford's cross-coupling parameters.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct RawAlford {
    /// Alford factor β (dimensionless)
    pub beta: f64,
    /// stage torque (or give power and speed)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub torque: Option<Value>,
    /// stage power (with speed)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub power: Option<Value>,
    /// speed at which the power is transmitted
    #[serde(skip_serializing_if = "Option::is_none")]
    pub speed: Option<Value>,
    /// pitch diameter
    pub diameter: Value,
    /// blade height
    pub height: Value,
}

/// API 617 Level I stage parameters.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct RawApiStage {
    /// rated power of the stage
    pub power: Value,
    /// maximum continuous speed
    pub speed: Value,
    /// impeller diameter
    pub diameter: Value,
    /// discharge width
    pub height: Value,
    /// discharge/suction density ratio (default 1)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub density_ratio: Option<f64>,
    /// "compressor" (B = 3, default) or "turbine" (B = 1.5)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub machine: Option<String>,
}

/// A number or a list of numbers.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(untagged)]
pub enum OneOrMany {
    /// one value
    One(f64),
    /// several values
    Many(Vec<f64>),
}

/// `[analysis]`
#[derive(Debug, Clone, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct RawAnalysis {
    /// speed of single-speed analyses
    #[serde(skip_serializing_if = "Option::is_none")]
    pub speed: Option<Value>,
    /// speed list of sweeps ("0rpm..10000rpm:51" or a list)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub speeds: Option<SpeedsSpec>,
    /// number of modes
    #[serde(skip_serializing_if = "Option::is_none")]
    pub modes: Option<usize>,
    /// excitation orders for critical speeds
    #[serde(skip_serializing_if = "Option::is_none")]
    pub orders: Option<Vec<f64>>,
}

/// A speed list as text or as an array.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(untagged)]
pub enum SpeedsSpec {
    /// "START..STOP:COUNT" or "a,b,c"
    Text(String),
    /// array of values with units
    List(Vec<Value>),
}

// ---------------------------------------------------------------------------------------------

struct Ctx<'a> {
    file: &'a str,
}

impl Ctx<'_> {
    fn err(&self, field: &str, msg: impl Into<String>) -> LateralError {
        LateralError::invalid(format!("{}: {field}", self.file), msg)
    }
    fn si(&self, v: &Value, q: Quantity, field: &str) -> Result<f64, LateralError> {
        v.si(q, field).map_err(|e| match e {
            rotorlab_core::CoreError::Invalid { field, message } => {
                LateralError::invalid(format!("{}: {field}", self.file), message)
            }
            other => self.err(field, other.to_string()),
        })
    }
    fn opt(
        &self,
        v: &Option<Value>,
        q: Quantity,
        field: &str,
    ) -> Result<Option<f64>, LateralError> {
        v.as_ref().map(|v| self.si(v, q, field)).transpose()
    }
    fn positive(&self, v: f64, field: &str, what: &str) -> Result<f64, LateralError> {
        if v > 0.0 {
            Ok(v)
        } else {
            Err(self.err(field, format!("{what} must be > 0, got {v}")))
        }
    }
    fn nonneg(&self, v: f64, field: &str, what: &str) -> Result<f64, LateralError> {
        if v >= 0.0 {
            Ok(v)
        } else {
            Err(self.err(field, format!("{what} must be >= 0, got {v}")))
        }
    }
}

fn formulation_of(
    ctx: &Ctx,
    base: Formulation,
    raw: &RawFormulation,
    field: &str,
) -> Result<Formulation, LateralError> {
    let mut f = base;
    if let Some(b) = &raw.beam {
        f.beam = match b.to_ascii_lowercase().replace('_', "-").as_str() {
            "timoshenko" => Beam::Timoshenko,
            "euler-bernoulli" | "euler" | "bernoulli" => Beam::EulerBernoulli,
            other => {
                return Err(ctx.err(
                    &format!("{field}.beam"),
                    format!("unknown beam theory '{other}'; expected \"timoshenko\" or \"euler-bernoulli\""),
                ));
            }
        };
    }
    if let Some(m) = &raw.mass {
        f.mass = match m.to_ascii_lowercase().as_str() {
            "consistent" => MassModel::Consistent,
            "distributed" => MassModel::Distributed,
            "lumped" => MassModel::Lumped,
            other => {
                return Err(ctx.err(
                    &format!("{field}.mass"),
                    format!("unknown mass formulation '{other}'; expected \"consistent\", \"distributed\" or \"lumped\""),
                ));
            }
        };
    }
    if let Some(s) = &raw.shear_coefficient {
        f.shear = match s {
            Value::Number(k) if *k > 0.0 && *k <= 1.5 => ShearCoefficient::Value(*k),
            Value::Number(k) => {
                return Err(ctx.err(
                    &format!("{field}.shear_coefficient"),
                    format!("{k} is not a plausible shear coefficient (expected 0 < κ <= 1.5)"),
                ));
            }
            Value::Text(t) => match t.to_ascii_lowercase().as_str() {
                "cowper" => ShearCoefficient::Cowper,
                "hutchinson" => ShearCoefficient::Hutchinson,
                other => {
                    return Err(ctx.err(
                        &format!("{field}.shear_coefficient"),
                        format!("unknown shear coefficient '{other}'; expected \"cowper\", \"hutchinson\" or a number"),
                    ));
                }
            },
        };
    }
    if let Some(r) = raw.rotary_inertia {
        f.rotary_inertia = r;
    }
    if let Some(g) = raw.gyroscopic {
        f.gyroscopic = g;
    }
    Ok(f)
}

/// Diameters (left, right) from uniform or tapered fields.
fn diameters(
    ctx: &Ctx,
    uni: &Option<Value>,
    left: &Option<Value>,
    right: &Option<Value>,
    field: &str,
    name: &str,
    default: Option<f64>,
) -> Result<(f64, f64), LateralError> {
    let u = ctx.opt(uni, Quantity::Length, &format!("{field}.{name}"))?;
    let l = ctx.opt(left, Quantity::Length, &format!("{field}.{name}_left"))?;
    let r = ctx.opt(right, Quantity::Length, &format!("{field}.{name}_right"))?;
    let v = match (u, l, r) {
        (Some(u), None, None) => (u, u),
        (None, Some(l), Some(r)) => (l, r),
        (None, None, None) => match default {
            Some(d) => (d, d),
            None => {
                return Err(ctx.err(
                    field,
                    format!("missing '{name}' (or '{name}_left' and '{name}_right' for a tapered section)"),
                ));
            }
        },
        (Some(_), _, _) => {
            return Err(ctx.err(
                field,
                format!("give either '{name}' or '{name}_left' and '{name}_right', not both"),
            ));
        }
        _ => {
            return Err(ctx.err(
                field,
                format!("a tapered section needs both '{name}_left' and '{name}_right'"),
            ));
        }
    };
    for (x, side) in [(v.0, "left"), (v.1, "right")] {
        if x < 0.0 {
            return Err(ctx.err(
                &format!("{field}.{name}"),
                format!("diameter at the {side} end is {x} m; it must be >= 0"),
            ));
        }
    }
    Ok(v)
}

fn check_od_id(ctx: &Ctx, od: (f64, f64), id: (f64, f64), field: &str) -> Result<(), LateralError> {
    for (o, i, side) in [(od.0, id.0, "left"), (od.1, id.1, "right")] {
        if o <= 0.0 {
            return Err(ctx.err(
                &format!("{field}.od"),
                format!("outer diameter at the {side} end must be > 0, got {o} m"),
            ));
        }
        if o <= i {
            return Err(ctx.err(
                &format!("{field}.od"),
                format!("outer diameter ({o} m) must be larger than the inner diameter ({i} m) at the {side} end"),
            ));
        }
    }
    Ok(())
}

struct LayerSpec {
    layer: Layer,
    formulation: Option<Formulation>,
    rayleigh: Option<(f64, f64)>,
}

struct SectionSpec {
    z0: f64,
    length: f64,
    od: (f64, f64),
    id: (f64, f64),
    material: Material,
    layers: Vec<LayerSpec>,
    formulation: Formulation,
    rayleigh: (f64, f64),
    n_elements: usize,
}

impl SectionSpec {
    fn lerp(v: (f64, f64), t: f64) -> f64 {
        v.0 + (v.1 - v.0) * t
    }
    /// Shaft elements between za and zb: the main layer with the layers that share the
    /// section's formulation and damping, plus one parallel element per layer that overrides
    /// either.
    fn elements_between(&self, left: usize, za: f64, zb: f64) -> Vec<ShaftElement> {
        let ta = (za - self.z0) / self.length;
        let tb = (zb - self.z0) / self.length;
        let cut = |od: (f64, f64), id: (f64, f64), material: &Material, stiffness: bool| Layer {
            od: (Self::lerp(od, ta), Self::lerp(od, tb)),
            id: (Self::lerp(id, ta), Self::lerp(id, tb)),
            material: material.clone(),
            stiffness,
        };
        let mut main = ShaftElement {
            left,
            length: zb - za,
            layers: vec![cut(self.od, self.id, &self.material, true)],
            formulation: self.formulation,
            rayleigh: self.rayleigh,
        };
        let mut parallel = Vec::new();
        for l in &self.layers {
            let ly = cut(l.layer.od, l.layer.id, &l.layer.material, l.layer.stiffness);
            if l.formulation.is_none() && l.rayleigh.is_none() {
                main.layers.push(ly);
            } else {
                parallel.push(ShaftElement {
                    left,
                    length: zb - za,
                    layers: vec![ly],
                    formulation: l.formulation.unwrap_or(self.formulation),
                    rayleigh: l.rayleigh.unwrap_or(self.rayleigh),
                });
            }
        }
        let mut out = vec![main];
        out.extend(parallel);
        out
    }
}

fn coefficient_value(
    ctx: &Ctx,
    v: &Option<Value>,
    name: &str,
    field: &str,
) -> Result<Option<f64>, LateralError> {
    let q = match &name[..1] {
        "k" => Quantity::Stiffness,
        "c" => Quantity::Damping,
        _ => Quantity::Mass,
    };
    ctx.opt(v, q, &format!("{field}.{name}"))
}

fn constant_coefficients(
    ctx: &Ctx,
    c: &RawCoefficients,
    field: &str,
) -> Result<Coefficients, LateralError> {
    let g = |v: &Option<Value>, n: &str| coefficient_value(ctx, v, n, field);
    let k = g(&c.k, "k")?;
    let cc = g(&c.c, "c")?;
    let pick = |iso: Option<f64>, explicit: Option<f64>, name: &str| -> Result<f64, LateralError> {
        match (iso, explicit) {
            (Some(_), Some(_)) => Err(ctx.err(
                field,
                format!("'{}' and '{name}' both given; use the isotropic shorthand or the direct coefficients, not both", &name[..1]),
            )),
            (Some(v), None) | (None, Some(v)) => Ok(v),
            (None, None) => Ok(0.0),
        }
    };
    Ok(Coefficients {
        k: [
            [
                pick(k, g(&c.kxx, "kxx")?, "kxx")?,
                g(&c.kxy, "kxy")?.unwrap_or(0.0),
            ],
            [
                g(&c.kyx, "kyx")?.unwrap_or(0.0),
                pick(k, g(&c.kyy, "kyy")?, "kyy")?,
            ],
        ],
        c: [
            [
                pick(cc, g(&c.cxx, "cxx")?, "cxx")?,
                g(&c.cxy, "cxy")?.unwrap_or(0.0),
            ],
            [
                g(&c.cyx, "cyx")?.unwrap_or(0.0),
                pick(cc, g(&c.cyy, "cyy")?, "cyy")?,
            ],
        ],
        m: [
            [
                g(&c.mxx, "mxx")?.unwrap_or(0.0),
                g(&c.mxy, "mxy")?.unwrap_or(0.0),
            ],
            [
                g(&c.myx, "myx")?.unwrap_or(0.0),
                g(&c.myy, "myy")?.unwrap_or(0.0),
            ],
        ],
    })
}

fn table_coefficients(
    ctx: &Ctx,
    t: &RawTable,
    name: &str,
    field: &str,
) -> Result<CoefficientTable, LateralError> {
    let f = format!("{field}.table");
    let speeds: Vec<f64> = t
        .speeds
        .iter()
        .enumerate()
        .map(|(i, v)| ctx.si(v, Quantity::AngularSpeed, &format!("{f}.speeds[{i}]")))
        .collect::<Result<_, _>>()?;
    let freqs: Option<Vec<f64>> = match &t.frequencies {
        None => None,
        Some(v) => Some(
            v.iter()
                .enumerate()
                .map(|(i, x)| ctx.si(x, Quantity::AngularSpeed, &format!("{f}.frequencies[{i}]")))
                .collect::<Result<_, _>>()?,
        ),
    };
    let n = speeds.len();
    if n == 0 && freqs.is_none() {
        return Err(ctx.err(&format!("{f}.speeds"), "the table has no speeds"));
    }
    if freqs.as_ref().is_some_and(|v| v.is_empty()) {
        return Err(ctx.err(&format!("{f}.frequencies"), "the frequency list is empty"));
    }
    // the shape of every column: rows (speeds, or 1 without speeds) × values per row
    let nf = freqs.as_ref().map(|v| v.len());
    let rows_n = if n == 0 { 1 } else { n };
    let per_row = nf.unwrap_or(1);
    let q_of = |cname: &str| match &cname[..1] {
        "k" => Quantity::Stiffness,
        "c" => Quantity::Damping,
        _ => Quantity::Mass,
    };
    // a column as [row][frequency] (a speed table has one value per row)
    let col = |v: &Option<Column>, cname: &str| -> Result<Option<Vec<Vec<f64>>>, LateralError> {
        let Some(v) = v else { return Ok(None) };
        let q = q_of(cname);
        let field = format!("{f}.{cname}");
        match (v, nf, n) {
            (Column::Flat(v), None, _) | (Column::Flat(v), Some(_), 0) => {
                let (want, what) = match nf {
                    None => (n, "speeds; every column must have one value per speed"),
                    Some(m) => (m, "frequencies; a table without speeds has one value per frequency"),
                };
                if v.len() != want {
                    return Err(ctx.err(
                        &field,
                        format!("{} values for {want} {what}", v.len()),
                    ));
                }
                let vals = v
                    .iter()
                    .enumerate()
                    .map(|(i, x)| ctx.si(x, q, &format!("{field}[{i}]")))
                    .collect::<Result<Vec<_>, _>>()?;
                Ok(Some(match nf {
                    None => vals.into_iter().map(|x| vec![x]).collect(),
                    Some(_) => vec![vals],
                }))
            }
            (Column::Grid(_), None, _) => Err(ctx.err(
                &field,
                "an array of arrays needs `frequencies`; a speed table has one value per speed",
            )),
            (Column::Grid(_), Some(_), 0) => Err(ctx.err(
                &field,
                "an array of arrays needs `speeds`; a table without speeds has one value per frequency",
            )),
            (Column::Flat(_), Some(m), _) => Err(ctx.err(
                &field,
                format!("give an array per speed ({n} arrays of {m} values, shaped [speed][frequency])"),
            )),
            (Column::Grid(g), Some(m), _) => {
                if g.len() != n {
                    return Err(ctx.err(
                        &field,
                        format!("{} arrays for {n} speeds; the arrays are shaped [speed][frequency]", g.len()),
                    ));
                }
                g.iter()
                    .enumerate()
                    .map(|(i, r)| {
                        if r.len() != m {
                            return Err(ctx.err(
                                &format!("{field}[{i}]"),
                                format!("{} values for {m} frequencies; every speed needs one value per frequency", r.len()),
                            ));
                        }
                        r.iter()
                            .enumerate()
                            .map(|(k, x)| ctx.si(x, q, &format!("{field}[{i}][{k}]")))
                            .collect::<Result<Vec<_>, _>>()
                    })
                    .collect::<Result<Vec<_>, _>>()
                    .map(Some)
            }
        }
    };
    let c = t;
    let iso_k = col(&c.k, "k")?;
    let iso_c = col(&c.c, "c")?;
    let explicit = [
        col(&c.kxx, "kxx")?,
        col(&c.kxy, "kxy")?,
        col(&c.kyx, "kyx")?,
        col(&c.kyy, "kyy")?,
        col(&c.cxx, "cxx")?,
        col(&c.cxy, "cxy")?,
        col(&c.cyx, "cyx")?,
        col(&c.cyy, "cyy")?,
        col(&c.mxx, "mxx")?,
        col(&c.mxy, "mxy")?,
        col(&c.myx, "myx")?,
        col(&c.myy, "myy")?,
    ];
    let mut grid = vec![vec![[0.0; 12]; per_row]; rows_n];
    for (j, colv) in explicit.iter().enumerate() {
        let iso = match j {
            0 | 3 => iso_k.as_ref(),
            4 | 7 => iso_c.as_ref(),
            _ => None,
        };
        let v = match (iso, colv) {
            (Some(_), Some(_)) => {
                return Err(ctx.err(
                    &f,
                    format!(
                        "'{}' and '{}' both given",
                        &COEFF_NAMES[j][..1],
                        COEFF_NAMES[j]
                    ),
                ));
            }
            (Some(v), None) => Some(v),
            (None, Some(v)) => Some(v),
            (None, None) => None,
        };
        if let Some(v) = v {
            for i in 0..rows_n {
                for k in 0..per_row {
                    grid[i][k][j] = v[i][k];
                }
            }
        }
    }
    let rows: Vec<[f64; 12]> = grid.iter().map(|r| r[0]).collect();
    let method = match t.interpolation.as_deref().map(|s| s.to_ascii_lowercase()) {
        None => Interp::Pchip,
        Some(s) if s == "pchip" => Interp::Pchip,
        Some(s) if s == "linear" => Interp::Linear,
        Some(s) => {
            return Err(ctx.err(
                &format!("{f}.interpolation"),
                format!("unknown interpolation '{s}'; expected \"pchip\" or \"linear\""),
            ));
        }
    };
    let extrapolation = match t.extrapolation.as_deref().map(|s| s.to_ascii_lowercase()) {
        None => Extrapolation::Hold,
        Some(s) if s == "hold" => Extrapolation::Hold,
        Some(s) if s == "extend" => Extrapolation::Extend,
        Some(s) if s == "error" => Extrapolation::Error,
        Some(s) if s == "linear" => Extrapolation::Linear,
        Some(s) => {
            return Err(ctx.err(
                &format!("{f}.extrapolation"),
                format!("unknown extrapolation '{s}'; expected \"hold\", \"linear\", \"extend\" or \"error\""),
            ));
        }
    };
    let table = match freqs {
        None => CoefficientTable::new(name, speeds, &rows, method, extrapolation),
        Some(fr) => CoefficientTable::with_frequencies(
            name,
            (n > 0).then_some(speeds),
            fr,
            &grid,
            method,
            extrapolation,
        ),
    };
    table.map_err(|e| match e {
        // "B1.speeds: …" from the table → "file: bearings[0].table.speeds: …"
        rotorlab_core::CoreError::Invalid { field, message } => {
            let sub = field
                .strip_prefix(name)
                .unwrap_or(&field)
                .trim_start_matches('.');
            ctx.err(
                &if sub.is_empty() {
                    f.clone()
                } else {
                    format!("{f}.{sub}")
                },
                message,
            )
        }
        other => ctx.err(&f, other.to_string()),
    })
}

fn coefficient_model(
    ctx: &Ctx,
    c: &RawCoefficients,
    table: &Option<RawTable>,
    name: &str,
    field: &str,
) -> Result<CoefficientModel, LateralError> {
    match table {
        Some(t) => {
            let any_const = [
                &c.k, &c.c, &c.kxx, &c.kxy, &c.kyx, &c.kyy, &c.cxx, &c.cxy, &c.cyx, &c.cyy, &c.mxx,
                &c.mxy, &c.myx, &c.myy,
            ]
            .iter()
            .any(|v| v.is_some());
            if any_const {
                return Err(ctx.err(
                    field,
                    "has both constant coefficients and a [table]; put every coefficient in the table",
                ));
            }
            Ok(CoefficientModel::Table(table_coefficients(
                ctx, t, name, field,
            )?))
        }
        None => Ok(CoefficientModel::Constant(constant_coefficients(
            ctx, c, field,
        )?)),
    }
}

/// Parse a native model from TOML or JSON text; `file` names the source in errors.
pub fn parse(text: &str, file: &str) -> Result<RotorModel, LateralError> {
    // serde's "expected usize" (e.g. `node = -1`) in the words of the model
    let counts = |e: &str| {
        if e.contains("expected usize") {
            "\nnode numbers (and element counts) are whole numbers from 0; `rotorlab info MODEL` lists the nodes"
        } else {
            ""
        }
    };
    // a JSON document that is not an object (an array, a number) is not a model; parsed as
    // TOML it gave "unclosed table" (QA)
    if file.to_ascii_lowercase().ends_with(".json")
        && !text.trim_start().starts_with('{')
        && serde_json::from_str::<serde_json::Value>(text).is_ok()
    {
        return Err(LateralError::Parse {
            file: file.to_string(),
            message: "not a valid model file: the file is JSON but not an object; a model in JSON is one object ({ \"shaft\": [...], \"bearings\": [...] }, as `rotorlab convert` writes it)".into(),
        });
    }
    let raw: RawModel = if text.trim_start().starts_with('{') {
        serde_json::from_str(text).map_err(|e| LateralError::Parse {
            file: file.to_string(),
            message: format!("not a valid model file: {e}{}", counts(&e.to_string())),
        })?
    } else {
        toml::from_str(text).map_err(|e| LateralError::Parse {
            file: file.to_string(),
            message: format!(
                "not a valid model file: {e}{}{}",
                counts(&e.to_string()),
                rotorlab_core::input_kind::hint(text, rotorlab_core::input_kind::InputKind::Rotor)
            ),
        })?
    };
    build(&raw, file)
}

/// Translate a parsed native model into a validated [`RotorModel`].
pub fn build(raw: &RawModel, file: &str) -> Result<RotorModel, LateralError> {
    let ctx = Ctx { file };
    // materials
    let mut materials: HashMap<String, Material> = HashMap::new();
    for (i, m) in raw.materials.iter().enumerate() {
        let f = format!("materials[{i}]");
        let e = ctx.positive(
            ctx.si(&m.e, Quantity::Pressure, &format!("{f}.E"))?,
            &format!("{f}.E"),
            "Young's modulus",
        )?;
        // 0 is allowed: a massless shaft (e.g. a Jeffcott rotor), whose massless DOFs the
        // eigen-solvers condense exactly
        let density = ctx.nonneg(
            ctx.si(&m.density, Quantity::Density, &format!("{f}.density"))?,
            &format!("{f}.density"),
            "density",
        )?;
        let g = match (&m.g, m.nu) {
            (Some(g), None) => ctx.positive(
                ctx.si(g, Quantity::Pressure, &format!("{f}.G"))?,
                &format!("{f}.G"),
                "shear modulus",
            )?,
            (None, Some(nu)) => {
                if !(nu > -1.0 && nu < 0.5) {
                    return Err(ctx.err(
                        &format!("{f}.nu"),
                        format!("Poisson's ratio {nu} is outside (-1, 0.5)"),
                    ));
                }
                e / (2.0 * (1.0 + nu))
            }
            (Some(_), Some(_)) => return Err(ctx.err(&f, "give either G or nu, not both")),
            (None, None) => {
                return Err(ctx.err(&f, "missing the shear modulus 'G' or Poisson's ratio 'nu'"));
            }
        };
        // beyond any material by orders of magnitude (diamond: E ~1.2 TPa, a deliberately
        // rigid shaft ~1e15 Pa; osmium 22 590 kg/m^3): a unit slip, and the eigenproblem loses
        // every digit (fuzzing: E = 1e30 GPa)
        for (v, limit, key, what, unit) in [
            (e, MAX_MODULUS, "E", "Young's modulus", "Pa"),
            (g, MAX_MODULUS, "G", "shear modulus", "Pa"),
            (density, MAX_DENSITY, "density", "density", "kg/m^3"),
        ] {
            if v > limit {
                return Err(ctx.err(
                    &format!("{f}.{key}"),
                    format!(
                        "{what} {v:.3e} {unit} is above {limit:e} {unit}: beyond any material, and even a deliberately rigid shaft needs no more than ~1e15 Pa (steel: 211 GPa, 7810 kg/m^3); check the units"
                    ),
                ));
            }
        }
        if materials.contains_key(&m.name.to_ascii_lowercase()) {
            return Err(ctx.err(
                &format!("{f}.name"),
                format!("material '{}' is defined twice", m.name),
            ));
        }
        materials.insert(
            m.name.to_ascii_lowercase(),
            Material {
                name: m.name.clone(),
                e,
                g,
                density,
            },
        );
    }
    let lookup = |name: &Option<String>, field: &str| -> Result<Material, LateralError> {
        let Some(name) = name else {
            return Err(ctx.err(field, "missing 'material'"));
        };
        if let Some(m) = materials.get(&name.to_ascii_lowercase()) {
            return Ok(m.clone());
        }
        material::builtin(name).ok_or_else(|| {
            let mut known: Vec<String> = raw.materials.iter().map(|m| m.name.clone()).collect();
            known.extend(material::BUILTIN.iter().map(|s| s.to_string()));
            ctx.err(
                field,
                format!(
                    "unknown material '{name}'; known materials: {}",
                    known.join(", ")
                ),
            )
        })
    };
    let base = match &raw.elements {
        Some(f) => formulation_of(&ctx, Formulation::default(), f, "elements")?,
        None => Formulation::default(),
    };
    let mesh_max = match &raw.mesh {
        Some(m) => ctx
            .opt(
                &m.max_element_length,
                Quantity::Length,
                "mesh.max_element_length",
            )?
            .map(|v| ctx.positive(v, "mesh.max_element_length", "element length"))
            .transpose()?,
        None => None,
    };
    // sections
    if raw.shaft.is_empty() {
        return Err(ctx.err("shaft", "the model has no shaft sections ([[shaft]])"));
    }
    let mut sections = Vec::new();
    let mut z = 0.0;
    for (i, s) in raw.shaft.iter().enumerate() {
        let f = format!("shaft[{i}]");
        let length = match &s.length {
            Some(v) => ctx.si(v, Quantity::Length, &format!("{f}.length"))?,
            None => return Err(ctx.err(&f, "missing 'length'")),
        };
        ctx.positive(length, &format!("{f}.length"), "section length")?;
        let od = diameters(&ctx, &s.od, &s.od_left, &s.od_right, &f, "od", None)?;
        let id = diameters(&ctx, &s.id, &s.id_left, &s.id_right, &f, "id", Some(0.0))?;
        check_od_id(&ctx, od, id, &f)?;
        let material = lookup(&s.material, &format!("{f}.material"))?;
        let mut layers = Vec::new();
        for (j, l) in s.layers.iter().enumerate() {
            let lf = format!("{f}.layers[{j}]");
            let lod = diameters(&ctx, &l.od, &l.od_left, &l.od_right, &lf, "od", None)?;
            let lid = diameters(&ctx, &l.id, &l.id_left, &l.id_right, &lf, "id", Some(0.0))?;
            check_od_id(&ctx, lod, lid, &lf)?;
            let layer = Layer {
                od: lod,
                id: lid,
                material: lookup(&l.material, &format!("{lf}.material"))?,
                stiffness: l.stiffness.unwrap_or(true),
            };
            layers.push((layer, l.formulation.clone(), l.rayleigh.clone(), lf));
        }
        let formulation = match &s.formulation {
            Some(o) => formulation_of(&ctx, base, o, &format!("{f}.formulation"))?,
            None => base,
        };
        let layers = layers
            .into_iter()
            .map(|(layer, fo, ra, lf)| -> Result<LayerSpec, LateralError> {
                Ok(LayerSpec {
                    layer,
                    formulation: fo
                        .map(|o| {
                            formulation_of(&ctx, formulation, &o, &format!("{lf}.formulation"))
                        })
                        .transpose()?,
                    rayleigh: ra
                        .map(|r| rayleigh_coefficients(&ctx, &r, &format!("{lf}.rayleigh")))
                        .transpose()?,
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        let rayleigh = match &s.rayleigh {
            Some(r) => rayleigh_coefficients(&ctx, r, &format!("{f}.rayleigh"))?,
            None => (0.0, 0.0),
        };
        let max_len = match (&s.elements, &s.max_element_length) {
            (Some(_), Some(_)) => {
                return Err(ctx.err(
                    &f,
                    "give either 'elements' or 'max_element_length', not both",
                ));
            }
            (Some(n), None) => {
                if *n == 0 {
                    return Err(ctx.err(&format!("{f}.elements"), "must be at least 1"));
                }
                None
            }
            (None, Some(v)) => Some(ctx.positive(
                ctx.si(v, Quantity::Length, &format!("{f}.max_element_length"))?,
                &format!("{f}.max_element_length"),
                "element length",
            )?),
            (None, None) => Some(mesh_max.unwrap_or(od.0.max(od.1))),
        };
        // the count is checked as a float before anything is allocated: a "1 nm" element
        // length or `elements = 9223372036854775807` must be an error, not an allocation of
        // tens of gigabytes
        let (n_f, count_field) = match (s.elements, max_len) {
            (Some(n), _) => (n as f64, format!("{f}.elements")),
            (None, Some(m)) => (
                ((length / m) - 1e-9).ceil().max(1.0),
                if s.max_element_length.is_some() {
                    format!("{f}.max_element_length")
                } else if mesh_max.is_some() {
                    "mesh.max_element_length".to_string()
                } else {
                    format!("{f}.od")
                },
            ),
            _ => (1.0, format!("{f}.elements")),
        };
        let so_far = sections
            .iter()
            .map(|s: &SectionSpec| s.n_elements)
            .sum::<usize>();
        if !n_f.is_finite() || n_f + so_far as f64 > MAX_SHAFT_ELEMENTS as f64 {
            let what = match (s.elements, max_len) {
                (Some(n), _) => format!("{n} elements"),
                (None, Some(m)) => format!(
                    "element length {m:e} m on a {length} m section gives {n_f:.3e} elements"
                ),
                _ => "1 element".to_string(),
            };
            return Err(ctx.err(
                &count_field,
                format!(
                    "{what}{}; a model may have at most {MAX_SHAFT_ELEMENTS} shaft elements (use a coarser mesh; a few elements per diameter length is enough)",
                    if so_far > 0 {
                        format!(" (with {so_far} in the sections before)")
                    } else {
                        String::new()
                    }
                ),
            ));
        }
        let n_elements = n_f as usize;
        sections.push(SectionSpec {
            z0: z,
            length,
            od,
            id,
            material,
            layers,
            formulation,
            rayleigh,
            n_elements,
        });
        z += length;
    }
    let total = z;
    // node positions: section subdivision plus component positions
    let mut zs: Vec<f64> = Vec::new();
    for s in &sections {
        for k in 0..s.n_elements {
            zs.push(s.z0 + s.length * k as f64 / s.n_elements as f64);
        }
    }
    zs.push(total);
    let tol = 1e-9 * total.max(1e-3);
    let mut component_z: Vec<(f64, String)> = Vec::new();
    let mut collect_z = |v: &Option<Value>, field: String| -> Result<(), LateralError> {
        if let Some(v) = v {
            let zz = ctx.si(v, Quantity::Length, &format!("{field}.z"))?;
            if zz < -tol || zz > total + tol {
                return Err(ctx.err(
                    &format!("{field}.z"),
                    format!("z = {zz} m is outside the shaft (0 to {total} m)"),
                ));
            }
            component_z.push((zz.clamp(0.0, total), field));
        }
        Ok(())
    };
    for (i, d) in raw.disks.iter().enumerate() {
        collect_z(&d.z, format!("disks[{i}]"))?;
    }
    for (i, p) in raw.point_masses.iter().enumerate() {
        collect_z(&p.z, format!("point_masses[{i}]"))?;
    }
    for (i, b) in raw.bearings.iter().enumerate() {
        collect_z(&b.z, format!("bearings[{i}]"))?;
    }
    for (i, b) in raw.seals.iter().enumerate() {
        collect_z(&b.z, format!("seals[{i}]"))?;
    }
    for (i, b) in raw.cross_coupling.iter().enumerate() {
        collect_z(&b.z, format!("cross_coupling[{i}]"))?;
    }
    if let Some(d) = &raw.design {
        for (i, x) in d.stages.iter().enumerate() {
            collect_z(&x.z, format!("design.stages[{i}]"))?;
        }
        for (i, x) in d.clearances.iter().enumerate() {
            collect_z(&x.z, format!("design.clearances[{i}]"))?;
        }
    }
    for (zz, _) in &component_z {
        zs.push(*zz);
    }
    zs.sort_by(|a, b| a.total_cmp(b));
    let mut nodes_z: Vec<f64> = Vec::new();
    for zz in zs {
        if nodes_z.last().is_none_or(|l| zz - l > tol) {
            nodes_z.push(zz);
        }
    }
    // elements
    let mut elements = Vec::with_capacity(nodes_z.len() - 1);
    for (e, w) in nodes_z.windows(2).enumerate() {
        let mid = 0.5 * (w[0] + w[1]);
        let s = sections
            .iter()
            .find(|s| mid >= s.z0 - tol && mid <= s.z0 + s.length + tol)
            .expect("every element lies in a section");
        elements.extend(s.elements_between(e, w[0], w[1]));
    }
    // (length, largest outer diameter) of each mesh element, for the plausibility warnings
    // (layers with their own formulation are separate elements on the same nodes)
    let mut by_left: std::collections::BTreeMap<usize, (f64, f64)> = Default::default();
    for e in &elements {
        let d = e
            .layers
            .iter()
            .map(|l| l.od.0.max(l.od.1))
            .fold(0.0, f64::max);
        let x = by_left.entry(e.left).or_insert((e.length, 0.0));
        x.1 = x.1.max(d);
    }
    let elements_ref: Vec<(f64, f64)> = by_left.into_values().collect();
    let n_shaft = nodes_z.len();
    let node_at =
        |node: Option<usize>, zv: &Option<Value>, field: &str| -> Result<usize, LateralError> {
            match (node, zv) {
                (Some(_), Some(_)) => Err(ctx.err(field, "give either 'node' or 'z', not both")),
                (Some(n), None) => {
                    if n < n_shaft {
                        Ok(n)
                    } else {
                        Err(ctx.err(
                            &format!("{field}.node"),
                            format!(
                                "node {n} does not exist; the shaft has nodes 0 to {}",
                                n_shaft - 1
                            ),
                        ))
                    }
                }
                (None, Some(v)) => {
                    let zz = ctx
                        .si(v, Quantity::Length, &format!("{field}.z"))?
                        .clamp(0.0, total);
                    Ok(nodes_z
                        .iter()
                        .position(|n| (n - zz).abs() <= tol)
                        .expect("component positions are mesh nodes"))
                }
                (None, None) => Err(ctx.err(field, "missing 'node' or 'z' (where on the shaft)")),
            }
        };
    // disks
    let mut disks = Vec::new();
    for (i, d) in raw.disks.iter().enumerate() {
        let f = format!("disks[{i}]");
        let node = node_at(d.node, &d.z, &f)?;
        let geometry = d.od.is_some() || d.width.is_some() || d.bore.is_some();
        let (mass, ip, it) = if geometry {
            if d.mass.is_some() || d.ip.is_some() || d.it.is_some() {
                return Err(ctx.err(
                    &f,
                    "give either mass/ip/it or geometry (od, bore, width, material), not both",
                ));
            }
            let od = ctx.positive(
                ctx.opt(&d.od, Quantity::Length, &format!("{f}.od"))?
                    .ok_or_else(|| ctx.err(&f, "a disk by geometry needs 'od'"))?,
                &format!("{f}.od"),
                "disk outer diameter",
            )?;
            let bore = ctx.nonneg(
                ctx.opt(&d.bore, Quantity::Length, &format!("{f}.bore"))?
                    .unwrap_or(0.0),
                &format!("{f}.bore"),
                "bore",
            )?;
            let width = ctx.positive(
                ctx.opt(&d.width, Quantity::Length, &format!("{f}.width"))?
                    .ok_or_else(|| ctx.err(&f, "a disk by geometry needs 'width'"))?,
                &format!("{f}.width"),
                "disk width",
            )?;
            if bore >= od {
                return Err(ctx.err(
                    &format!("{f}.bore"),
                    format!("bore ({bore} m) must be smaller than od ({od} m)"),
                ));
            }
            let m = lookup(&d.material, &format!("{f}.material"))?;
            disk_from_geometry(od, bore, width, m.density)
        } else {
            let mass = ctx.nonneg(
                ctx.opt(&d.mass, Quantity::Mass, &format!("{f}.mass"))?
                    .ok_or_else(|| {
                        ctx.err(&f, "missing 'mass' (or geometry od/bore/width/material)")
                    })?,
                &format!("{f}.mass"),
                "disk mass",
            )?;
            let ip = ctx.nonneg(
                ctx.opt(&d.ip, Quantity::Inertia, &format!("{f}.ip"))?
                    .unwrap_or(0.0),
                &format!("{f}.ip"),
                "polar inertia",
            )?;
            let it = ctx.nonneg(
                ctx.opt(&d.it, Quantity::Inertia, &format!("{f}.it"))?
                    .unwrap_or(0.0),
                &format!("{f}.it"),
                "transverse inertia",
            )?;
            (mass, ip, it)
        };
        // beyond any machine by orders of magnitude: a unit slip, and the eigenproblem of a
        // 1e30 kg disk on a 100 kg shaft has no significant digit left (fuzzing: such a model
        // took minutes in dense fallbacks and gave 0 Hz modes)
        for (v, limit, key, what, unit) in [
            (
                mass,
                MAX_DISK_MASS,
                if geometry { "width" } else { "mass" },
                "mass",
                "kg",
            ),
            (
                ip,
                MAX_DISK_INERTIA,
                if geometry { "od" } else { "ip" },
                "polar inertia",
                "kg*m^2",
            ),
            (
                it,
                MAX_DISK_INERTIA,
                if geometry { "od" } else { "it" },
                "transverse inertia",
                "kg*m^2",
            ),
        ] {
            if v > limit {
                return Err(ctx.err(
                    &format!("{f}.{key}"),
                    format!(
                        "the disk's {what} {v:.3e} {unit} is above {limit:e} {unit}: no rotor is that heavy (the largest turbine-generator rotors weigh about 300 t); check the units"
                    ),
                ));
            }
        }
        disks.push(Disk {
            name: d.name.clone().unwrap_or_else(|| format!("disk {i}")),
            node,
            mass,
            ip,
            it,
        });
    }
    // supports → extra nodes
    let mut extra_nodes = Vec::new();
    let mut support_index: HashMap<String, usize> = HashMap::new();
    for (i, s) in raw.supports.iter().enumerate() {
        if support_index.contains_key(&s.name) {
            return Err(ctx.err(
                &format!("supports[{i}].name"),
                format!("support '{}' is defined twice", s.name),
            ));
        }
        support_index.insert(s.name.clone(), n_shaft + i);
        extra_nodes.push(ExtraNode {
            name: s.name.clone(),
        });
    }
    let support_node = |name: &str, field: &str| -> Result<usize, LateralError> {
        support_index.get(name).copied().ok_or_else(|| {
            let known: Vec<&str> = raw.supports.iter().map(|s| s.name.as_str()).collect();
            ctx.err(
                field,
                if known.is_empty() {
                    format!("support '{name}' does not exist (the model has no [[supports]])")
                } else {
                    format!(
                        "support '{name}' does not exist; supports are: {}",
                        known.join(", ")
                    )
                },
            )
        })
    };
    let mut point_masses = Vec::new();
    let mut connections = Vec::new();
    let mut bearing_files: Vec<BearingFile> = Vec::new();
    for (i, s) in raw.supports.iter().enumerate() {
        let f = format!("supports[{i}]");
        let (mx, my) = masses(&ctx, &s.mass, &s.mx, &s.my, &f)?;
        let node = n_shaft + i;
        if mx > 0.0 || my > 0.0 {
            point_masses.push(PointMass {
                name: format!("{} mass", s.name),
                node,
                mass: (mx, my),
            });
        }
        let to = match &s.support {
            Some(p) => {
                let t = support_node(p, &format!("{f}.support"))?;
                if t == node {
                    return Err(ctx.err(&format!("{f}.support"), "a support cannot sit on itself"));
                }
                Some(t)
            }
            None => None,
        };
        connections.push(Connection {
            name: s.name.clone(),
            kind: ConnectionKind::Support,
            node,
            to,
            coefficients: coefficient_model(&ctx, &s.coefficients(), &s.table, &s.name, &f)?,
        });
    }
    for (i, p) in raw.point_masses.iter().enumerate() {
        let f = format!("point_masses[{i}]");
        let node = match &p.support {
            Some(s) => {
                if p.node.is_some() || p.z.is_some() {
                    return Err(ctx.err(&f, "give either 'support' or a shaft position, not both"));
                }
                support_node(s, &format!("{f}.support"))?
            }
            None => node_at(p.node, &p.z, &f)?,
        };
        let (mx, my) = masses(&ctx, &p.mass, &p.mx, &p.my, &f)?;
        point_masses.push(PointMass {
            name: p.name.clone().unwrap_or_else(|| format!("point mass {i}")),
            node,
            mass: (mx, my),
        });
    }
    for (kind, list, key) in [
        (ConnectionKind::Bearing, &raw.bearings, "bearings"),
        (ConnectionKind::Seal, &raw.seals, "seals"),
    ] {
        for (i, b) in list.iter().enumerate() {
            let f = format!("{key}[{i}]");
            let node = node_at(b.node, &b.z, &f)?;
            let to = match &b.support {
                Some(s) => Some(support_node(s, &format!("{f}.support"))?),
                None => None,
            };
            let name = b
                .name
                .clone()
                .unwrap_or_else(|| format!("{} {i}", &key[..key.len() - 1]));
            let coefficients = match (&b.bearing, kind) {
                (Some(bf), ConnectionKind::Bearing) => {
                    let c = b.coefficients();
                    let any = [
                        &c.k, &c.c, &c.kxx, &c.kxy, &c.kyx, &c.kyy, &c.cxx, &c.cxy, &c.cyx, &c.cyy,
                        &c.mxx, &c.mxy, &c.myx, &c.myy,
                    ]
                    .iter()
                    .any(|v| v.is_some());
                    if any || b.table.is_some() {
                        return Err(ctx.err(
                            &format!("{f}.bearing"),
                            "a bearing file gives the coefficients; remove the coefficients or [table] of this bearing",
                        ));
                    }
                    let dir = std::path::Path::new(file)
                        .parent()
                        .unwrap_or(std::path::Path::new(""));
                    let speeds = match &bf.speeds {
                        None => None,
                        Some(SpeedsSpec::Text(t)) => {
                            Some(parse_list(t, Quantity::AngularSpeed).map_err(|e| {
                                ctx.err(&format!("{f}.bearing.speeds"), e.to_string())
                            })?)
                        }
                        Some(SpeedsSpec::List(v)) => Some(
                            v.iter()
                                .enumerate()
                                .map(|(k, x)| {
                                    ctx.si(
                                        x,
                                        Quantity::AngularSpeed,
                                        &format!("{f}.bearing.speeds[{k}]"),
                                    )
                                })
                                .collect::<Result<_, _>>()?,
                        ),
                    };
                    let whirl = match &bf.whirl {
                        None => None,
                        Some(SpeedsSpec::Text(t)) => {
                            Some(parse_list(t, Quantity::AngularSpeed).map_err(|e| {
                                ctx.err(&format!("{f}.bearing.whirl"), e.to_string())
                            })?)
                        }
                        Some(SpeedsSpec::List(v)) => Some(
                            v.iter()
                                .enumerate()
                                .map(|(k, x)| {
                                    ctx.si(
                                        x,
                                        Quantity::AngularSpeed,
                                        &format!("{f}.bearing.whirl[{k}]"),
                                    )
                                })
                                .collect::<Result<_, _>>()?,
                        ),
                    };
                    if let Some(w) = &whirl {
                        let hz = |w: f64| w / (2.0 * std::f64::consts::PI);
                        if let Some(x) = w.iter().find(|x| !(x.is_finite() && **x >= 0.0)) {
                            return Err(ctx.err(
                                &format!("{f}.bearing.whirl"),
                                format!("whirl frequency {:.4} Hz must be finite and >= 0", hz(*x)),
                            ));
                        }
                        if let Some(p) = w.windows(2).position(|p| p[1] <= p[0]) {
                            return Err(ctx.err(
                                &format!("{f}.bearing.whirl"),
                                format!(
                                    "whirl frequencies must be strictly increasing, but frequency {} ({:.4} Hz) is not above frequency {p} ({:.4} Hz)",
                                    p + 1,
                                    hz(w[p + 1]),
                                    hz(w[p])
                                ),
                            ));
                        }
                    }
                    let load_n = match &bf.load {
                        Some(v) => Some(ctx.positive(
                            ctx.si(v, Quantity::Force, &format!("{f}.bearing.load"))?,
                            &format!("{f}.bearing.load"),
                            "bearing load",
                        )?),
                        None => None,
                    };
                    bearing_files.push(BearingFile {
                        connection: connections.len(),
                        field: format!("{file}: {f}.bearing"),
                        file: dir.join(&bf.file),
                        load_n,
                        speeds,
                        whirl,
                    });
                    // placeholder until the calculator fills it in (rotorlab::load_model)
                    CoefficientModel::Constant(Coefficients::default())
                }
                (Some(_), _) => {
                    return Err(ctx.err(
                        &format!("{f}.bearing"),
                        "a bearing calculator file applies to [[bearings]] only",
                    ));
                }
                (None, _) => coefficient_model(&ctx, &b.coefficients(), &b.table, &name, &f)?,
            };
            connections.push(Connection {
                coefficients,
                name,
                kind,
                node,
                to,
            });
        }
    }
    for (i, x) in raw.cross_coupling.iter().enumerate() {
        let f = format!("cross_coupling[{i}]");
        let node = node_at(x.node, &x.z, &f)?;
        let q = cross_coupling_q(&ctx, x, &f)?;
        connections.push(Connection {
            name: x
                .name
                .clone()
                .unwrap_or_else(|| format!("cross coupling {i}")),
            kind: ConnectionKind::CrossCoupling,
            node,
            to: None,
            coefficients: CoefficientModel::Constant(Coefficients {
                k: [[0.0, q], [-q, 0.0]],
                ..Default::default()
            }),
        });
    }
    // extra nodes need mass or they have no dynamics of their own: allowed (massless support),
    // but they must be connected to something stiff
    for (i, s) in raw.supports.iter().enumerate() {
        let node = n_shaft + i;
        let used = connections.iter().any(|c| c.to == Some(node));
        if !used {
            return Err(ctx.err(
                &format!("supports[{i}]"),
                format!("support '{}' carries no bearing or support; connect a bearing with support = \"{}\" or remove it", s.name, s.name),
            ));
        }
    }
    let damping = match &raw.damping {
        None => RotorDamping::default(),
        Some(d) => RotorDamping {
            rayleigh: d
                .rayleigh
                .as_ref()
                .map(|r| rayleigh_coefficients(&ctx, r, "damping.rayleigh"))
                .transpose()?,
            modal: match &d.modal {
                None => None,
                Some(OneOrMany::One(z)) => Some(vec![*z]),
                Some(OneOrMany::Many(v)) => Some(v.clone()),
            },
            internal: d
                .internal
                .as_ref()
                .map(|i| internal_damping(&ctx, i))
                .transpose()?,
        },
    };
    if let Some(z) = &damping.modal
        && (z.is_empty() || z.iter().any(|v| !(v.is_finite() && *v >= 0.0 && *v < 1.0)))
    {
        return Err(ctx.err(
            "damping.modal",
            format!("modal damping ratios must be in [0, 1), got {z:?}"),
        ));
    }
    let analysis = match &raw.analysis {
        None => AnalysisDefaults::default(),
        Some(a) => AnalysisDefaults {
            speed: ctx.opt(&a.speed, Quantity::AngularSpeed, "analysis.speed")?,
            speeds: match &a.speeds {
                None => None,
                Some(SpeedsSpec::Text(t)) => Some(
                    parse_list(t, Quantity::AngularSpeed)
                        .map_err(|e| ctx.err("analysis.speeds", e.to_string()))?,
                ),
                Some(SpeedsSpec::List(v)) => Some(
                    v.iter()
                        .enumerate()
                        .map(|(i, x)| {
                            ctx.si(x, Quantity::AngularSpeed, &format!("analysis.speeds[{i}]"))
                        })
                        .collect::<Result<_, _>>()?,
                ),
            },
            modes: match a.modes {
                Some(0) => return Err(ctx.err("analysis.modes", "must be at least 1")),
                m => m,
            },
            orders: match &a.orders {
                Some(o) => {
                    if let Some(v) = o.iter().find(|v| !(v.is_finite() && **v > 0.0)) {
                        return Err(ctx.err(
                            "analysis.orders",
                            format!("excitation order {v} must be a positive number (1 for 1X, 2 for 2X, 0.5 for half-speed whirl)"),
                        ));
                    }
                    Some(o.clone())
                }
                None => None,
            },
        },
    };
    let design = match &raw.design {
        None => Design::default(),
        Some(d) => design(&ctx, d, &node_at, &nodes_z)?,
    };
    let mut warnings = plausibility(&sections, &elements_ref, total, file);
    warnings.extend(single_support_plane(&connections, &nodes_z, file));
    Ok(RotorModel {
        name: raw.name.clone().unwrap_or_else(|| {
            std::path::Path::new(file)
                .file_stem()
                .map(|s| s.to_string_lossy().to_string())
                .unwrap_or_else(|| "rotor".into())
        }),
        nodes_z,
        elements,
        disks,
        point_masses,
        connections,
        extra_nodes,
        damping,
        analysis,
        design,
        warnings,
        bearing_files,
    })
}

/// Bearings and seals carry forces only (two translational DOFs), so a rotor whose bearings
/// and seals all sit at one axial position can pivot about it: warning `single_support_plane`.
fn single_support_plane(
    connections: &[Connection],
    nodes_z: &[f64],
    file: &str,
) -> Option<rotorlab_core::Warning> {
    let mut at = connections
        .iter()
        .filter(|c| matches!(c.kind, ConnectionKind::Bearing | ConnectionKind::Seal))
        .map(|c| c.node);
    let first = at.next()?;
    let count = 1 + at.clone().count();
    if at.any(|n| n != first) {
        return None;
    }
    let z = nodes_z.get(first).copied().unwrap_or(f64::NAN);
    let what = if count == 1 {
        format!("the only bearing sits at z = {z} m")
    } else {
        format!("all {count} bearings and seals sit at z = {z} m")
    };
    Some(rotorlab_core::Warning::new(
        "single_support_plane",
        format!(
            "{file}: {what}; bearings carry forces, not moments, so the rotor can pivot about that point (a rigid-body tilting mode near 0 Hz): check the bearings' z"
        ),
    ))
}

/// Geometry that is valid but almost certainly a unit slip (a bare number is metres:
/// `od = "50"` is a 50 m shaft) or a mesh that is numerically doubtful: warnings
/// `implausible_geometry` (docs/model-format.md § Plausibility warnings). Never an error.
fn plausibility(
    sections: &[SectionSpec],
    elements: &[(f64, f64)],
    total: f64,
    file: &str,
) -> Vec<rotorlab_core::Warning> {
    let mut w = Vec::new();
    let warn =
        |m: String| rotorlab_core::Warning::new("implausible_geometry", format!("{file}: {m}"));
    let od_max = |s: &SectionSpec| {
        std::iter::once(s.od.0.max(s.od.1))
            .chain(s.layers.iter().map(|l| l.layer.od.0.max(l.layer.od.1)))
            .fold(0.0, f64::max)
    };
    if let Some((i, d)) = sections
        .iter()
        .map(od_max)
        .enumerate()
        .find(|(_, d)| *d > PLAUSIBLE_MAX_DIAMETER)
    {
        w.push(warn(format!(
            "shaft[{i}]: outer diameter {d} m is above {PLAUSIBLE_MAX_DIAMETER} m; a bare number is metres (write e.g. \"50 mm\")"
        )));
    }
    let d_all = sections.iter().map(od_max).fold(0.0, f64::max);
    if d_all > PLAUSIBLE_DIAMETER_OVER_LENGTH * total {
        w.push(warn(format!(
            "the largest outer diameter, {d_all} m, is more than {PLAUSIBLE_DIAMETER_OVER_LENGTH} times the rotor length {total} m: beam elements model slender shafts (check the units of od and length)"
        )));
    }
    let short: Vec<&(f64, f64)> = elements
        .iter()
        .filter(|(len, d)| *d > PLAUSIBLE_ELEMENT_SLENDERNESS * len * (1.0 + 1e-9))
        .collect();
    if let Some(worst) = short
        .iter()
        .max_by(|a, b| (a.1 / a.0).total_cmp(&(b.1 / b.0)))
    {
        w.push(warn(format!(
            "{} of {} elements are shorter than 1/{PLAUSIBLE_ELEMENT_SLENDERNESS} of their diameter (worst: {:.3e} m long, {} m diameter): such elements add no accuracy and lose digits to round-off; use max_element_length of the order of the diameter",
            short.len(),
            elements.len(),
            worst.0,
            worst.1
        )));
    }
    w
}

/// The largest Young's or shear modulus of a material accepted, Pa (1e18: diamond is ~1.2e12;
/// a shaft made rigid on purpose needs ~1e15, and above 1e18 its stiffness matrix loses every
/// digit against the bearings').
pub const MAX_MODULUS: f64 = 1e18;
/// The largest material density accepted, kg/m³ (1e5; osmium, the densest metal, 22 590).
pub const MAX_DENSITY: f64 = 1e5;

/// The largest disk mass accepted, kg (10 000 t: 30 times the heaviest turbine-generator
/// rotor). Above it the model is refused as a unit slip.
pub const MAX_DISK_MASS: f64 = 1e7;
/// The largest disk polar or transverse inertia accepted, kg·m².
pub const MAX_DISK_INERTIA: f64 = 1e8;

/// [`plausibility`]: an outer diameter above this (m) is warned about.
pub const PLAUSIBLE_MAX_DIAMETER: f64 = 10.0;
/// [`plausibility`]: a largest diameter above this many rotor lengths is warned about.
pub const PLAUSIBLE_DIAMETER_OVER_LENGTH: f64 = 2.0;
/// [`plausibility`]: an element whose diameter exceeds this many times its length is warned
/// about.
pub const PLAUSIBLE_ELEMENT_SLENDERNESS: f64 = 20.0;

/// Resolves a component's `node` or `z` to a shaft node.
type NodeAt<'a> = dyn Fn(Option<usize>, &Option<Value>, &str) -> Result<usize, LateralError> + 'a;

fn design(
    ctx: &Ctx,
    d: &RawDesign,
    node_at: &NodeAt,
    nodes_z: &[f64],
) -> Result<Design, LateralError> {
    let machine = match d.machine.as_deref().map(|m| m.to_ascii_lowercase()) {
        None => Machine::Compressor,
        Some(m) if m == "compressor" => Machine::Compressor,
        Some(m) if m == "turbine" => Machine::Turbine,
        Some(m) => {
            return Err(ctx.err(
                "design.machine",
                format!("unknown machine '{m}'; expected \"compressor\" or \"turbine\""),
            ));
        }
    };
    let speed = |v: &Option<Value>, f: &str| -> Result<Option<f64>, LateralError> {
        match ctx.opt(v, Quantity::AngularSpeed, f)? {
            Some(s) => Ok(Some(ctx.positive(s, f, "speed")?)),
            None => Ok(None),
        }
    };
    let min_speed = speed(&d.min_speed, "design.min_speed")?;
    let mcs = speed(&d.max_continuous_speed, "design.max_continuous_speed")?;
    let trip = speed(&d.trip_speed, "design.trip_speed")?;
    if let (Some(lo), Some(hi)) = (min_speed, mcs)
        && hi < lo
    {
        return Err(ctx.err(
            "design.max_continuous_speed",
            format!(
                "{:.1} rpm is below the minimum operating speed {:.1} rpm",
                rad_s_to_rpm(hi),
                rad_s_to_rpm(lo)
            ),
        ));
    }
    if let (Some(t), Some(hi)) = (trip, mcs)
        && t < hi
    {
        return Err(ctx.err(
            "design.trip_speed",
            format!(
                "{:.1} rpm is below the maximum continuous speed {:.1} rpm",
                rad_s_to_rpm(t),
                rad_s_to_rpm(hi)
            ),
        ));
    }
    let gas_density = match ctx.opt(&d.gas_density, Quantity::Density, "design.gas_density")? {
        Some(r) => Some(ctx.nonneg(r, "design.gas_density", "gas density")?),
        None => None,
    };
    let mut stages = Vec::new();
    for (i, x) in d.stages.iter().enumerate() {
        let f = format!("design.stages[{i}]");
        let node = node_at(x.node, &x.z, &f)?;
        let power_w = ctx.si(&x.power, Quantity::Power, &format!("{f}.power"))?;
        let diameter_m = ctx.si(&x.diameter, Quantity::Length, &format!("{f}.diameter"))?;
        let height_m = ctx.si(&x.height, Quantity::Length, &format!("{f}.height"))?;
        let density_ratio = x.density_ratio.unwrap_or(1.0);
        ctx.nonneg(power_w, &format!("{f}.power"), "stage power")?;
        ctx.positive(diameter_m, &format!("{f}.diameter"), "impeller diameter")?;
        ctx.positive(height_m, &format!("{f}.height"), "discharge width")?;
        if !(density_ratio.is_finite() && density_ratio > 0.0) {
            return Err(ctx.err(
                &format!("{f}.density_ratio"),
                format!("density ratio must be > 0, got {density_ratio}"),
            ));
        }
        stages.push(Stage {
            name: x.name.clone().unwrap_or_else(|| format!("stage {}", i + 1)),
            node,
            power_w,
            diameter_m,
            height_m,
            density_ratio,
        });
    }
    let mut clearances = Vec::new();
    for (i, x) in d.clearances.iter().enumerate() {
        let f = format!("design.clearances[{i}]");
        let node = node_at(x.node, &x.z, &f)?;
        let c = ctx.si(&x.clearance, Quantity::Length, &format!("{f}.clearance"))?;
        clearances.push(Clearance {
            name: x
                .name
                .clone()
                .unwrap_or_else(|| format!("clearance {}", i + 1)),
            node,
            z_m: nodes_z[node],
            diametral_m: ctx.positive(c, &format!("{f}.clearance"), "diametral clearance")?,
        });
    }
    Ok(Design {
        machine,
        min_speed,
        max_continuous_speed: mcs,
        trip_speed: trip,
        gas_density,
        stages,
        clearances,
    })
}

fn masses(
    ctx: &Ctx,
    m: &Option<Value>,
    mx: &Option<Value>,
    my: &Option<Value>,
    f: &str,
) -> Result<(f64, f64), LateralError> {
    let m = ctx.opt(m, Quantity::Mass, &format!("{f}.mass"))?;
    let mx = ctx.opt(mx, Quantity::Mass, &format!("{f}.mx"))?;
    let my = ctx.opt(my, Quantity::Mass, &format!("{f}.my"))?;
    let (a, b) = match (m, mx, my) {
        (Some(m), None, None) => (m, m),
        (None, x, y) => (x.unwrap_or(0.0), y.unwrap_or(0.0)),
        _ => return Err(ctx.err(f, "give either 'mass' or 'mx'/'my', not both")),
    };
    ctx.nonneg(a, &format!("{f}.mx"), "mass")?;
    ctx.nonneg(b, &format!("{f}.my"), "mass")?;
    Ok((a, b))
}

fn internal_damping(ctx: &Ctx, r: &RawInternalDamping) -> Result<f64, LateralError> {
    let f = "damping.internal";
    match (&r.viscous, r.loss_factor, &r.frequency) {
        (Some(v), None, None) => {
            let eta = ctx.si(v, Quantity::Time, &format!("{f}.viscous"))?;
            ctx.nonneg(eta, &format!("{f}.viscous"), "internal viscous damping")
        }
        (None, Some(eta), Some(w)) => {
            if !(eta.is_finite() && eta >= 0.0) {
                return Err(ctx.err(
                    &format!("{f}.loss_factor"),
                    format!("loss factor {eta} must be a finite number >= 0"),
                ));
            }
            let w = ctx.si(w, Quantity::Frequency, &format!("{f}.frequency"))?;
            let w = ctx.positive(w, &format!("{f}.frequency"), "frequency")?;
            Ok(eta / w)
        }
        (None, Some(_), None) => Err(ctx.err(
            f,
            "a loss factor needs 'frequency': the rotating-frame vibration frequency at which its equivalent viscous damping is taken",
        )),
        _ => Err(ctx.err(
            f,
            "give either viscous = \"<time>\" or loss_factor with frequency",
        )),
    }
}

fn cross_coupling_q(ctx: &Ctx, x: &RawCrossCoupling, f: &str) -> Result<f64, LateralError> {
    use crate::elements::cross_coupling::{alford, api_stage};
    let wrap = |e: LateralError, sub: &str| match e {
        LateralError::Invalid { message, .. } => ctx.err(&format!("{f}.{sub}"), message),
        e => e,
    };
    match (&x.q, &x.alford, &x.api) {
        (Some(q), None, None) => {
            let q = ctx.si(q, Quantity::Stiffness, &format!("{f}.q"))?;
            if q.is_finite() {
                Ok(q)
            } else {
                Err(ctx.err(&format!("{f}.q"), "Q must be finite"))
            }
        }
        (None, Some(a), None) => {
            let g = format!("{f}.alford");
            let torque = match (&a.torque, &a.power, &a.speed) {
                (Some(t), None, None) => ctx.si(t, Quantity::Moment, &format!("{g}.torque"))?,
                (None, Some(p), Some(n)) => {
                    let p = ctx.si(p, Quantity::Power, &format!("{g}.power"))?;
                    let n = ctx.si(n, Quantity::AngularSpeed, &format!("{g}.speed"))?;
                    p / ctx.positive(n, &format!("{g}.speed"), "speed")?
                }
                _ => return Err(ctx.err(&g, "give 'torque', or 'power' with 'speed'")),
            };
            let d = ctx.si(&a.diameter, Quantity::Length, &format!("{g}.diameter"))?;
            let h = ctx.si(&a.height, Quantity::Length, &format!("{g}.height"))?;
            alford(a.beta, torque, d, h).map_err(|e| wrap(e, "alford"))
        }
        (None, None, Some(a)) => {
            let g = format!("{f}.api");
            let p = ctx.si(&a.power, Quantity::Power, &format!("{g}.power"))?;
            let n = ctx.si(&a.speed, Quantity::AngularSpeed, &format!("{g}.speed"))?;
            let d = ctx.si(&a.diameter, Quantity::Length, &format!("{g}.diameter"))?;
            let h = ctx.si(&a.height, Quantity::Length, &format!("{g}.height"))?;
            let b = match a.machine.as_deref().map(|m| m.to_ascii_lowercase()) {
                None => 3.0,
                Some(m) if m == "compressor" => 3.0,
                Some(m) if m == "turbine" => 1.5,
                Some(m) => {
                    return Err(ctx.err(
                        &format!("{g}.machine"),
                        format!("unknown machine '{m}'; expected \"compressor\" (B = 3) or \"turbine\" (B = 1.5)"),
                    ));
                }
            };
            api_stage(
                p,
                b,
                d,
                h,
                rotorlab_core::units::rad_s_to_rpm(n),
                a.density_ratio.unwrap_or(1.0),
            )
            .map_err(|e| wrap(e, "api"))
        }
        _ => Err(ctx.err(f, "give exactly one of 'q', 'alford' or 'api'")),
    }
}

fn rayleigh_coefficients(ctx: &Ctx, r: &RawRayleigh, f: &str) -> Result<(f64, f64), LateralError> {
    match (r.alpha, r.beta, r.zeta) {
        (a, b, None) if a.is_some() || b.is_some() => {
            let (a, b) = (a.unwrap_or(0.0), b.unwrap_or(0.0));
            if !(a.is_finite() && b.is_finite()) || a < 0.0 || b < 0.0 {
                return Err(ctx.err(
                    f,
                    format!("alpha and beta must be finite and >= 0, got {a}, {b}"),
                ));
            }
            if r.f1.is_some() || r.f2.is_some() {
                return Err(ctx.err(f, "f1/f2 go with 'zeta', not with alpha/beta"));
            }
            Ok((a, b))
        }
        (None, None, Some(z)) => {
            if !(z.is_finite() && (0.0..1.0).contains(&z)) {
                return Err(ctx.err(
                    &format!("{f}.zeta"),
                    format!("damping ratio {z} must be in [0, 1)"),
                ));
            }
            let f1 = ctx
                .opt(&r.f1, Quantity::Frequency, &format!("{f}.f1"))?
                .ok_or_else(|| ctx.err(f, "'zeta' needs 'f1' and 'f2'"))?;
            let f2 = ctx
                .opt(&r.f2, Quantity::Frequency, &format!("{f}.f2"))?
                .ok_or_else(|| ctx.err(f, "'zeta' needs 'f1' and 'f2'"))?;
            rotorlab_core::linear::rayleigh_coefficients(f1, z, f2, z)
                .map_err(|e| ctx.err(f, e.to_string()))
        }
        _ => Err(ctx.err(f, "give alpha/beta, or zeta with f1 and f2")),
    }
}

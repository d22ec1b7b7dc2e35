//! Cross-references and topology of a train: unique names, ends that exist, every inertia
//! connected, no unintended closed loop, speed ratios consistent around intended loops, no
//! free end without inertia. The result, a [`Topology`], gives each inertia its speed relative
//! to the first inertia and its rigid group (inertias joined by rigid gear pairs share one DOF).

use crate::error::{Result, TorsionError};
use crate::model::{GROUND, MassModel, Train};
use std::collections::{HashMap, VecDeque};

/// The resolved topology of a valid train.
#[derive(Debug, Clone, PartialEq)]
pub struct Topology {
    /// inertia index of each shaft's/coupling's (`from`, `to`) ends; `None` is ground
    pub shaft_ends: Vec<(Option<usize>, Option<usize>)>,
    /// inertia index of each gear pair's (`from`, `to`)
    pub gear_ends: Vec<(usize, usize)>,
    /// speed of each inertia relative to inertia 0 (dimensionless, > 0)
    pub speed: Vec<f64>,
    /// rigid group of each inertia (inertias joined by rigid gear pairs), `0..n_groups`
    pub group: Vec<usize>,
    /// number of rigid groups
    pub n_groups: usize,
    /// true if some inertia is fixed or some spring goes to ground (no rigid-body mode)
    pub grounded: bool,
}

struct UnionFind(Vec<usize>);

impl UnionFind {
    fn new(n: usize) -> Self {
        UnionFind((0..n).collect())
    }
    fn find(&mut self, i: usize) -> usize {
        let mut r = i;
        while self.0[r] != r {
            r = self.0[r];
        }
        let mut j = i;
        while self.0[j] != r {
            let next = self.0[j];
            self.0[j] = r;
            j = next;
        }
        r
    }
    fn union(&mut self, a: usize, b: usize) -> bool {
        let (ra, rb) = (self.find(a), self.find(b));
        if ra == rb {
            return false;
        }
        self.0[ra.max(rb)] = ra.min(rb);
        true
    }
}

/// An edge of the train graph: (element label, from inertia, to inertia, speed(to)/speed(from)).
struct Edge {
    label: String,
    a: usize,
    b: usize,
    ratio: f64,
}

fn path(
    adj: &[Vec<(usize, usize)>],
    edges: &[Edge],
    names: &[String],
    a: usize,
    b: usize,
) -> String {
    // BFS in the spanning forest built so far
    let mut prev: Vec<Option<(usize, usize)>> = vec![None; adj.len()];
    let mut seen = vec![false; adj.len()];
    let mut q = VecDeque::from([a]);
    seen[a] = true;
    while let Some(u) = q.pop_front() {
        if u == b {
            break;
        }
        for &(v, e) in &adj[u] {
            if !seen[v] {
                seen[v] = true;
                prev[v] = Some((u, e));
                q.push_back(v);
            }
        }
    }
    // walk back from b to a, then print a → … → b
    let mut steps: Vec<(usize, usize)> = Vec::new();
    let mut v = b;
    while let Some((u, e)) = prev[v] {
        steps.push((e, v));
        v = u;
    }
    steps.reverse();
    let mut out = format!("'{}'", names[a]);
    for (e, v) in steps {
        out += &format!(" → ({}) → '{}'", edges[e].label, names[v]);
    }
    out
}

/// "an inertia", "a shaft", "a coupling", "a gear": the indefinite article for an element
/// kind (by its first letter, which is right for every kind a train has).
fn with_article(kind: &str) -> String {
    let vowel = kind
        .chars()
        .next()
        .is_some_and(|c| "aeiouAEIOU".contains(c));
    format!("{} {kind}", if vowel { "an" } else { "a" })
}

/// Check the train and resolve its topology. Errors name the element and field.
pub fn check(train: &Train) -> Result<Topology> {
    let names: Vec<String> = train.inertias.iter().map(|i| i.name.clone()).collect();
    let n = names.len();
    if n == 0 {
        return Err(TorsionError::invalid("inertia", "the train has no inertia"));
    }
    // unique, non-reserved names across all elements
    let mut seen: HashMap<&str, String> = HashMap::new();
    let all = train
        .inertias
        .iter()
        .map(|i| ("inertia", i.name.as_str()))
        .chain(
            train
                .shafts
                .iter()
                .map(|s| (s.kind.as_str(), s.name.as_str())),
        )
        .chain(train.gears.iter().map(|g| ("gear", g.name.as_str())));
    for (kind, name) in all {
        let field = format!("{kind} '{name}'.name");
        if name.trim().is_empty() {
            return Err(TorsionError::invalid(field, "empty name"));
        }
        if name == GROUND {
            return Err(TorsionError::invalid(
                field,
                "'ground' is reserved for a spring to the fixed frame",
            ));
        }
        if let Some(prev) = seen.insert(name, kind.to_string()) {
            return Err(TorsionError::invalid(
                field,
                format!(
                    "the name '{name}' is already used by {}; every inertia, shaft, coupling and gear needs its own name",
                    with_article(&prev)
                ),
            ));
        }
    }
    let index: HashMap<&str, usize> = names
        .iter()
        .enumerate()
        .map(|(i, s)| (s.as_str(), i))
        .collect();
    let list = || {
        let mut v: Vec<&str> = names.iter().map(|s| s.as_str()).collect();
        v.truncate(12);
        v.join(", ")
    };
    let resolve = |name: &str, field: String, ground_ok: bool| -> Result<Option<usize>> {
        if name == GROUND {
            if ground_ok {
                return Ok(None);
            }
            return Err(TorsionError::invalid(
                field,
                "a gear cannot mesh with ground; fix the gear's inertia instead (fixed = true)",
            ));
        }
        index.get(name).copied().map(Some).ok_or_else(|| {
            TorsionError::invalid(
                field,
                format!(
                    "'{name}' is not an inertia (inertias: {}){}",
                    list(),
                    if ground_ok {
                        "; use \"ground\" for a spring to the fixed frame"
                    } else {
                        ""
                    }
                ),
            )
        })
    };
    let mut shaft_ends = Vec::new();
    let mut edges: Vec<Edge> = Vec::new();
    let mut degree = vec![0usize; n];
    for s in &train.shafts {
        let f = format!("{} '{}'", s.kind.as_str(), s.name);
        let a = resolve(&s.from, format!("{f}.from"), true)?;
        let b = resolve(&s.to, format!("{f}.to"), true)?;
        match (a, b) {
            (None, None) => {
                return Err(TorsionError::invalid(
                    format!("{f}.to"),
                    "both ends are ground: the element connects nothing",
                ));
            }
            (Some(x), Some(y)) if x == y => {
                return Err(TorsionError::invalid(
                    format!("{f}.to"),
                    format!("both ends are inertia '{}'", names[x]),
                ));
            }
            _ => {}
        }
        for i in [a, b].into_iter().flatten() {
            degree[i] += 1;
        }
        if let (Some(x), Some(y)) = (a, b) {
            edges.push(Edge {
                label: format!("{} '{}'", s.kind.as_str(), s.name),
                a: x,
                b: y,
                ratio: 1.0,
            });
        }
        shaft_ends.push((a, b));
    }
    let mut gear_ends = Vec::new();
    for g in &train.gears {
        let f = format!("gear '{}'", g.name);
        let a = resolve(&g.from, format!("{f}.from"), false)?.expect("not ground");
        let b = resolve(&g.to, format!("{f}.to"), false)?.expect("not ground");
        if a == b {
            return Err(TorsionError::invalid(
                format!("{f}.to"),
                format!("a gear cannot mesh with itself ('{}')", names[a]),
            ));
        }
        if !(g.speed_ratio.is_finite() && g.speed_ratio > 0.0) {
            return Err(TorsionError::invalid(
                format!("{f}.speed_ratio"),
                format!(
                    "gear ratio {} must be > 0 (speed of `to` / speed of `from`)",
                    g.speed_ratio
                ),
            ));
        }
        degree[a] += 1;
        degree[b] += 1;
        edges.push(Edge {
            label: format!("gear '{}'", g.name),
            a,
            b,
            ratio: g.speed_ratio,
        });
        gear_ends.push((a, b));
    }
    for (i, d) in degree.iter().enumerate() {
        if *d == 0 {
            return Err(TorsionError::invalid(
                format!("inertia '{}'", names[i]),
                "is connected to nothing: no shaft, coupling or gear names it in `from` or `to`",
            ));
        }
    }
    // loops and connectivity
    let mut uf = UnionFind::new(n);
    let mut adj: Vec<Vec<(usize, usize)>> = vec![Vec::new(); n];
    let mut loop_edges = Vec::new();
    for (e, edge) in edges.iter().enumerate() {
        if uf.union(edge.a, edge.b) {
            adj[edge.a].push((edge.b, e));
            adj[edge.b].push((edge.a, e));
        } else {
            if !train.closed_loops {
                return Err(TorsionError::invalid(
                    edge.label.clone(),
                    format!(
                        "closes a loop: {} → ({}) → '{}'. A drive train is a tree (branches may split at a gear but not join again); if the loop is intended (a four-square or back-to-back gear rig), set closed_loops = true in [train]",
                        path(&adj, &edges, &names, edge.b, edge.a),
                        edge.label,
                        names[edge.b]
                    ),
                ));
            }
            loop_edges.push(e);
        }
    }
    let root = uf.find(0);
    let cut: Vec<&str> = (0..n)
        .filter(|&i| uf.find(i) != root)
        .map(|i| names[i].as_str())
        .collect();
    if !cut.is_empty() {
        return Err(TorsionError::invalid(
            format!("inertia '{}'", cut[0]),
            format!(
                "is not connected to inertia '{}' through shafts, couplings or gears (not connected: {}); a model is one drive train",
                names[0],
                cut.join(", ")
            ),
        ));
    }
    // speed ratios over the spanning tree
    let mut speed = vec![f64::NAN; n];
    speed[0] = 1.0;
    let mut q = VecDeque::from([0usize]);
    while let Some(u) = q.pop_front() {
        for &(v, e) in &adj[u] {
            if speed[v].is_nan() {
                let ed = &edges[e];
                speed[v] = if ed.a == u {
                    speed[u] * ed.ratio
                } else {
                    speed[u] / ed.ratio
                };
                q.push_back(v);
            }
        }
    }
    for &e in &loop_edges {
        let ed = &edges[e];
        let product = speed[ed.a] * ed.ratio / speed[ed.b];
        if (product - 1.0).abs() > 1e-9 {
            return Err(TorsionError::invalid(
                ed.label.clone(),
                format!(
                    "closes the loop {} → ({}) → '{}' with inconsistent speed ratios: going round the loop they multiply to {product:.9}, not 1, so the train would lock",
                    path(&adj, &edges, &names, ed.b, ed.a),
                    ed.label,
                    names[ed.b]
                ),
            ));
        }
    }
    // rigid groups
    let mut rg = UnionFind::new(n);
    for (g, &(a, b)) in train.gears.iter().zip(&gear_ends) {
        if g.mesh.is_none() {
            rg.union(a, b);
        }
    }
    let mut group_of_root: HashMap<usize, usize> = HashMap::new();
    let mut group = vec![0; n];
    for i in 0..n {
        let r = rg.find(i);
        let next = group_of_root.len();
        group[i] = *group_of_root.entry(r).or_insert(next);
    }
    let n_groups = group_of_root.len();
    let grounded = train.inertias.iter().any(|i| i.fixed)
        || shaft_ends.iter().any(|(a, b)| a.is_none() || b.is_none());
    // free ends without inertia
    let mut mass = vec![0.0; n_groups];
    let mut elastic = vec![Vec::<String>::new(); n_groups];
    let mut fixed = vec![false; n_groups];
    for (i, inr) in train.inertias.iter().enumerate() {
        mass[group[i]] += inr.inertia_kg_m2;
        fixed[group[i]] |= inr.fixed;
    }
    for (s, &(a, b)) in train.shafts.iter().zip(&shaft_ends) {
        for i in [a, b].into_iter().flatten() {
            elastic[group[i]].push(format!("{} '{}'", s.kind.as_str(), s.name));
            if s.mass != MassModel::Massless {
                mass[group[i]] += s.inertia();
            }
        }
    }
    for (g, &(a, b)) in train.gears.iter().zip(&gear_ends) {
        if g.mesh.is_some() {
            elastic[group[a]].push(format!("gear '{}'", g.name));
            elastic[group[b]].push(format!("gear '{}'", g.name));
        }
    }
    for k in 0..n_groups {
        if !fixed[k] && mass[k] == 0.0 && elastic[k].len() <= 1 {
            let members: Vec<&str> = (0..n)
                .filter(|&i| group[i] == k)
                .map(|i| names[i].as_str())
                .collect();
            let via = match elastic[k].first() {
                Some(e) => format!("only {e} attaches to it"),
                None => "it has no elastic connection".into(),
            };
            return Err(TorsionError::invalid(
                format!("inertia '{}'.inertia", members[0]),
                format!(
                    "zero inertia on a free end ({via}): a free end needs an inertia (or a distributed-mass shaft), or fix it with fixed = true, or remove it"
                ),
            ));
        }
    }
    if fixed.iter().all(|f| *f) {
        return Err(TorsionError::invalid(
            "inertia",
            "every inertia is fixed: the train has no degree of freedom",
        ));
    }
    Ok(Topology {
        shaft_ends,
        gear_ends,
        speed,
        group,
        n_groups,
        grounded,
    })
}

impl Topology {
    /// Speed (relative to inertia 0) of a named inertia, shaft or coupling; errors name `field`.
    pub fn speed_of(&self, train: &Train, name: &str, field: &str) -> Result<f64> {
        if let Some(i) = train.inertias.iter().position(|x| x.name == name) {
            return Ok(self.speed[i]);
        }
        if let Some(s) = train.shafts.iter().position(|x| x.name == name) {
            let (a, b) = self.shaft_ends[s];
            let i = a.or(b).expect("one end is an inertia");
            return Ok(self.speed[i]);
        }
        if train.gears.iter().any(|g| g.name == name) {
            return Err(TorsionError::invalid(
                field,
                format!(
                    "'{name}' is a gear pair, which turns at two speeds; name one of its gear inertias"
                ),
            ));
        }
        let names: Vec<&str> = train
            .inertias
            .iter()
            .map(|x| x.name.as_str())
            .chain(train.shafts.iter().map(|x| x.name.as_str()))
            .collect();
        Err(TorsionError::invalid(
            field,
            format!(
                "'{name}' is not an inertia, shaft or coupling of the train; the train has: {}",
                names.join(", ")
            ),
        ))
    }
}

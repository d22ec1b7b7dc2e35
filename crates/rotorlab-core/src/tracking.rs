//! Modal assurance criterion and mode tracking across a parameter sweep (rotor speed, support
//! stiffness): lines follow eigenvector continuity, not frequency order, so crossing modes keep
//! their identity.

use faer::c64;

/// Modal assurance criterion `|aᴴb|² / ((aᴴa)(bᴴb))` of two complex vectors: 1 for parallel
/// vectors (any complex scale), 0 for orthogonal ones.
pub fn mac(a: &[c64], b: &[c64]) -> f64 {
    let mut ab = c64::new(0.0, 0.0);
    let (mut aa, mut bb) = (0.0, 0.0);
    for (x, y) in a.iter().zip(b) {
        ab += x.conj() * y;
        aa += x.norm_sqr();
        bb += y.norm_sqr();
    }
    if aa == 0.0 || bb == 0.0 {
        return 0.0;
    }
    ab.norm_sqr() / (aa * bb)
}

/// Minimum-cost assignment of `rows` to distinct columns (rows ≤ columns) for a row-major cost
/// matrix `cost[r][c]` (Hungarian algorithm, O(r²c)). Returns the column of each row.
pub fn assign(cost: &[Vec<f64>]) -> Vec<usize> {
    let n = cost.len();
    if n == 0 {
        return vec![];
    }
    let m = cost[0].len();
    assert!(n <= m, "more rows than columns in assignment");
    // e-maxx formulation with 1-based potentials
    let inf = f64::INFINITY;
    let mut u = vec![0.0; n + 1];
    let mut v = vec![0.0; m + 1];
    let mut p = vec![0usize; m + 1];
    let mut way = vec![0usize; m + 1];
    for i in 1..=n {
        p[0] = i;
        let mut j0 = 0;
        let mut minv = vec![inf; m + 1];
        let mut used = vec![false; m + 1];
        loop {
            used[j0] = true;
            let i0 = p[j0];
            let mut delta = inf;
            let mut j1 = 0;
            for j in 1..=m {
                if !used[j] {
                    let cur = cost[i0 - 1][j - 1] - u[i0] - v[j];
                    if cur < minv[j] {
                        minv[j] = cur;
                        way[j] = j0;
                    }
                    if minv[j] < delta {
                        delta = minv[j];
                        j1 = j;
                    }
                }
            }
            for j in 0..=m {
                if used[j] {
                    u[p[j]] += delta;
                    v[j] -= delta;
                } else {
                    minv[j] -= delta;
                }
            }
            j0 = j1;
            if p[j0] == 0 {
                break;
            }
        }
        loop {
            let j1 = way[j0];
            p[j0] = p[j1];
            j0 = j1;
            if j0 == 0 {
                break;
            }
        }
    }
    let mut out = vec![0; n];
    for j in 1..=m {
        if p[j] != 0 {
            out[p[j] - 1] = j - 1;
        }
    }
    out
}

/// Subspace assurance criterion `‖P b‖² / ‖b‖²`: the share of `b` that lies in the span of
/// the `basis` vectors (`P` the orthogonal projector onto that span). With one basis vector it
/// is [`mac`]. Basis vectors that are (nearly) combinations of the ones before them are
/// skipped.
pub fn subspace_mac(basis: &[&[c64]], b: &[c64]) -> f64 {
    let bb: f64 = b.iter().map(|x| x.norm_sqr()).sum();
    if bb == 0.0 {
        return 0.0;
    }
    // orthonormal basis by modified Gram–Schmidt (twice)
    let mut q: Vec<Vec<c64>> = Vec::with_capacity(basis.len());
    for a in basis {
        let na: f64 = a.iter().map(|x| x.norm_sqr()).sum::<f64>().sqrt();
        if na == 0.0 {
            continue;
        }
        let mut v: Vec<c64> = a.to_vec();
        for _ in 0..2 {
            for e in &q {
                let p: c64 = e.iter().zip(&v).map(|(x, y)| x.conj() * y).sum();
                for (vi, ei) in v.iter_mut().zip(e) {
                    *vi -= p * ei;
                }
            }
        }
        let nv: f64 = v.iter().map(|x| x.norm_sqr()).sum::<f64>().sqrt();
        if nv > 1e-8 * na {
            q.push(v.iter().map(|x| x / nv).collect());
        }
    }
    let proj: f64 = q
        .iter()
        .map(|e| {
            e.iter()
                .zip(b)
                .map(|(x, y)| x.conj() * y)
                .sum::<c64>()
                .norm_sqr()
        })
        .sum();
    (proj / bb).min(1.0)
}

/// Groups of indices whose roots agree to `1e-8·|λ|` (degenerate roots, e.g. the x/y pair of
/// an isotropic rotor without gyroscopic coupling): `group[i]` lists the members of `i`'s
/// group, `i` included.
fn degenerate_groups(roots: &[c64]) -> Vec<Vec<usize>> {
    (0..roots.len())
        .map(|i| {
            (0..roots.len())
                .filter(|&j| (roots[i] - roots[j]).norm() <= 1e-8 * roots[i].norm().max(1e-300))
                .collect()
        })
        .collect()
}

/// One step of mode tracking: match each previous line (eigenvector, root λ) to a distinct
/// candidate. The cost is `(1 − MAC) + 0.05·min(1, |Δω|/ω)` with ω = Im λ: shape continuity
/// decides, and the frequency term only separates candidates of equal shape.
///
/// Degenerate roots (equal λ to 1e-8·|λ|; equal frequencies with different damping, such as
/// the forward and backward modes of a rotor with internal damping, are not degenerate) have
/// no defined eigenvector, only a defined eigenspace, and a solver may return any basis of it:
/// the MAC of a line of a degenerate group is then the [`subspace_mac`] of the candidate in the
/// span of the group's vectors (and a candidate of a degenerate group is compared with the
/// span of its group), so that both members of a pair follow the pair and not a neighbouring
/// mode of similar shape.
///
/// Returns, per line, the chosen candidate index and its MAC.
pub fn match_modes(prev: &[(&[c64], c64)], cand: &[(&[c64], c64)]) -> Vec<(usize, f64)> {
    if prev.is_empty() {
        return vec![];
    }
    let pg = degenerate_groups(&prev.iter().map(|p| p.1).collect::<Vec<_>>());
    let cg = degenerate_groups(&cand.iter().map(|p| p.1).collect::<Vec<_>>());
    let macs: Vec<Vec<f64>> = prev
        .iter()
        .enumerate()
        .map(|(i, (a, _))| {
            cand.iter()
                .enumerate()
                .map(|(j, (b, _))| {
                    if pg[i].len() > 1 {
                        let basis: Vec<&[c64]> = pg[i].iter().map(|&k| prev[k].0).collect();
                        subspace_mac(&basis, b)
                    } else if cg[j].len() > 1 {
                        let basis: Vec<&[c64]> = cg[j].iter().map(|&k| cand[k].0).collect();
                        subspace_mac(&basis, a)
                    } else {
                        mac(a, b)
                    }
                })
                .collect()
        })
        .collect();
    let cost: Vec<Vec<f64>> = prev
        .iter()
        .enumerate()
        .map(|(i, (_, la))| {
            cand.iter()
                .enumerate()
                .map(|(j, (_, lb))| {
                    let (fa, fb) = (la.im, lb.im);
                    let rel = (fa - fb).abs() / fa.abs().max(fb.abs()).max(1e-300);
                    (1.0 - macs[i][j]) + 0.05 * rel.min(1.0)
                })
                .collect()
        })
        .collect();
    let a = assign(&cost);
    a.iter()
        .enumerate()
        .map(|(i, &j)| (j, macs[i][j]))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mac_properties() {
        let a = [c64::new(1.0, 0.0), c64::new(2.0, 1.0)];
        let b: Vec<c64> = a.iter().map(|z| z * c64::new(0.0, -3.0)).collect();
        assert!((mac(&a, &b) - 1.0).abs() < 1e-15);
        let c = [c64::new(-2.0, 1.0), c64::new(1.0, 0.0)];
        // aᴴc = (1)(-2+i) + (2-i)(1) = 0
        assert!(mac(&a, &c).abs() < 1e-15);
    }

    #[test]
    fn assignment_optimal() {
        // greedy would take (0,0)=1 then (1,1)=10; optimal is (0,1)+(1,0) = 2+2
        let cost = vec![vec![1.0, 2.0, 9.0], vec![2.0, 10.0, 9.0]];
        assert_eq!(assign(&cost), vec![1, 0]);
    }

    #[test]
    fn crossing_lines_follow_shape() {
        let e1 = [c64::new(1.0, 0.0), c64::new(0.0, 0.0)];
        let e2 = [c64::new(0.0, 0.0), c64::new(1.0, 0.0)];
        // previous: line 0 = e1 at 10, line 1 = e2 at 12; now the frequencies have crossed
        let w = |f: f64| c64::new(-0.01 * f, f);
        let prev = [(&e1[..], w(10.0)), (&e2[..], w(12.0))];
        let cand = [(&e2[..], w(11.5)), (&e1[..], w(12.5))];
        let m = match_modes(&prev, &cand);
        assert_eq!(m[0].0, 1);
        assert_eq!(m[1].0, 0);
    }

    /// A degenerate pair returned in a rotated basis must still be followed by both of its
    /// lines, even when a neighbouring mode's shape resembles one old member more than either
    /// new member does (the single-vector MAC would pick the neighbour).
    #[test]
    fn degenerate_pair_follows_its_eigenspace() {
        let c = |x: f64| c64::new(x, 0.0);
        // the pair's eigenspace: span{e1, e2}; a third mode m3 close in shape to e1
        let e1 = [c(1.0), c(0.0), c(0.0)];
        let e2 = [c(0.0), c(1.0), c(0.0)];
        let m3 = [c(0.8), c(0.0), c(0.6)];
        // new basis of the pair, rotated by 45 deg: MAC(e1, r±) = 0.5 each, MAC(e1, m3) = 0.64
        let h = std::f64::consts::FRAC_1_SQRT_2;
        let rp = [c(h), c(h), c(0.0)];
        let rm = [c(h), c(-h), c(0.0)];
        assert!((mac(&e1, &rp) - 0.5).abs() < 1e-12 && (mac(&e1, &m3) - 0.64).abs() < 1e-12);
        let w = |f: f64| c64::new(-0.01 * f, f);
        let prev = [(&e1[..], w(10.0)), (&e2[..], w(10.0))];
        let cand = [(&rp[..], w(10.0)), (&m3[..], w(10.5)), (&rm[..], w(10.0))];
        let m = match_modes(&prev, &cand);
        let mut got = [m[0].0, m[1].0];
        got.sort();
        assert_eq!(got, [0, 2]);
        // the subspace MAC is the projection share: 1 inside the span, 0.64 for m3
        assert!((m[0].1 - 1.0).abs() < 1e-12 && (m[1].1 - 1.0).abs() < 1e-12);
        assert!((subspace_mac(&[&e1[..], &e2[..]], &m3) - 0.64).abs() < 1e-12);
        // a dependent basis vector is skipped: span{e1, 2 e1} is the line of e1
        let e1b = [c(2.0), c(0.0), c(0.0)];
        assert!((subspace_mac(&[&e1[..], &e1b[..]], &rp) - 0.5).abs() < 1e-12);
    }
}

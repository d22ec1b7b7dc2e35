//! Parsing of the compact command-line specifications: `NODE:MAGNITUDE@ANGLE` unbalances,
//! `[LABEL=]NODE[:ANGLE]` probes, `NODE:FX,FY` loads and `NODEdir` DOFs.
//!
//! Angles on the command line are degrees when no unit is given (`45` = `45deg`), because
//! every instrument and balancing sheet states them in degrees; `rad` is accepted as a unit.

use anyhow::{Result, anyhow, bail};
use rotorlab_core::units::{self, Quantity};
use rotorlab_lateral::analysis::frf::{Direction, Dof};

/// Parse an angle: degrees without a unit, or any angle unit. Returns radians.
pub fn angle(flag: &str, text: &str) -> Result<f64> {
    let t = text.trim();
    if t.is_empty() {
        bail!("{flag}: the angle is empty; give degrees such as 45 or 45deg");
    }
    let rad = match t.parse::<f64>() {
        Ok(v) if v.is_finite() => v.to_radians(),
        Ok(_) => bail!("{flag}: angle '{t}' is not a finite number"),
        Err(_) => units::parse(t, Quantity::Angle).map_err(|e| {
            anyhow!("{flag}: angle '{t}' is not a number of degrees or an angle with a unit ({e})")
        })?,
    };
    // as `balance` (rotorlab-balance vector.rs): beyond a full turn is a typing error
    let deg = rad.to_degrees();
    if deg.abs() > 360.0 + 1e-9 {
        bail!("{flag}: angle {deg} deg ('{t}') is outside -360..360 deg");
    }
    Ok(rad)
}

/// Parse a node number.
pub fn node(flag: &str, text: &str) -> Result<usize> {
    text.trim().parse::<usize>().map_err(|_| {
        anyhow!(
            "{flag}: node '{}' is not a node number (0, 1, 2, ...; `rotorlab info MODEL` lists them)",
            text.trim()
        )
    })
}

/// `NODE:MAGNITUDE@ANGLE` with the magnitude in `q` (SI when bare). Returns (node, SI value,
/// angle rad). The angle defaults to 0.
pub fn node_magnitude_angle(flag: &str, text: &str, q: Quantity) -> Result<(usize, f64, f64)> {
    let Some((n, rest)) = text.split_once(':') else {
        bail!("{flag}: '{text}' is not NODE:MAGNITUDE@ANGLE (e.g. 3:50g*mm@90deg or 2:1e-4kg*m@0)");
    };
    let node = node(flag, n)?;
    let (mag, ang) = match rest.split_once('@') {
        Some((m, a)) => (m, angle(flag, a)?),
        None => (rest, 0.0),
    };
    let v = units::parse(mag.trim(), q).map_err(|e| anyhow!("{flag}: {e}"))?;
    Ok((node, v, ang))
}

/// A probe: `[LABEL=]NODE[:ANGLE]`. Without an angle, two probes (x at 0°, y at 90°).
pub fn probes(text: &str) -> Result<Vec<(String, usize, f64)>> {
    let flag = "--probe";
    let (label, rest) = match text.split_once('=') {
        Some((l, r)) => (Some(l.trim().to_string()), r),
        None => (None, text),
    };
    let (n, ang) = match rest.split_once(':') {
        Some((n, a)) => (n, Some(angle(flag, a)?)),
        None => (rest, None),
    };
    let node = node(flag, n)?;
    Ok(match ang {
        Some(a) => vec![(
            label.unwrap_or_else(|| format!("{node}@{:.0}deg", a.to_degrees())),
            node,
            a,
        )],
        None => {
            let base = label.unwrap_or_else(|| node.to_string());
            vec![
                (format!("{base}x"), node, 0.0),
                (format!("{base}y"), node, std::f64::consts::FRAC_PI_2),
            ]
        }
    })
}

/// A static load `NODE:FX,FY` (forces with units; bare = N).
pub fn load(text: &str) -> Result<(usize, f64, f64)> {
    let flag = "--load";
    let Some((n, rest)) = text.split_once(':') else {
        bail!("{flag}: '{text}' is not NODE:FX,FY (e.g. 3:0,-2kN)");
    };
    let node = node(flag, n)?;
    let Some((fx, fy)) = rest.split_once(',') else {
        bail!("{flag}: '{text}' needs both components FX,FY (e.g. 3:0,-2kN)");
    };
    let p = |s: &str| units::parse(s.trim(), Quantity::Force).map_err(|e| anyhow!("{flag}: {e}"));
    Ok((node, p(fx)?, p(fy)?))
}

/// A DOF `NODE` + direction: `3x`, `3y`, `5alpha`, `5beta` (also `3:x`).
pub fn dof(flag: &str, text: &str) -> Result<Dof> {
    let t = text.trim().replace(':', "");
    let split = t.find(|c: char| !c.is_ascii_digit()).ok_or_else(|| {
        anyhow!("{flag}: '{text}' has no direction; write e.g. 3x, 3y, 3alpha, 3beta")
    })?;
    let (n, d) = t.split_at(split);
    let node = node(flag, n)?;
    let direction = Direction::parse(d)
        .ok_or_else(|| anyhow!("{flag}: direction '{d}' in '{text}' is not x, y, alpha or beta"))?;
    Ok(Dof { node, direction })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn angles_default_to_degrees() {
        assert!((angle("a", "90").unwrap() - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
        assert!((angle("a", "90deg").unwrap() - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
        assert!((angle("a", "1rad").unwrap() - 1.0).abs() < 1e-15);
        assert!(angle("a", "abc").is_err());
        assert!(angle("a", "NaN").is_err());
        assert!(angle("a", "").is_err());
    }

    #[test]
    fn unbalance_specs() {
        let (n, u, a) = node_magnitude_angle("u", "3:50g*mm@90deg", Quantity::Unbalance).unwrap();
        assert_eq!(n, 3);
        assert!((u - 50e-6).abs() < 1e-18);
        assert!((a - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
        let (_, u, a) = node_magnitude_angle("u", "2:1e-4kg*m@0", Quantity::Unbalance).unwrap();
        assert!((u - 1e-4).abs() < 1e-18 && a == 0.0);
        // 1 oz·in = 0.028349523125 kg × 0.0254 m
        let (_, u, _) = node_magnitude_angle("u", "1:1oz*in", Quantity::Unbalance).unwrap();
        assert!((u - 0.028349523125 * 0.0254).abs() < 1e-15);
        assert!(node_magnitude_angle("u", "x:1kg*m", Quantity::Unbalance).is_err());
        assert!(node_magnitude_angle("u", "1kg*m", Quantity::Unbalance).is_err());
        assert!(node_magnitude_angle("u", "1:1kg@abc", Quantity::Unbalance).is_err());
    }

    #[test]
    fn probe_and_load_specs() {
        let p = probes("3").unwrap();
        assert_eq!(p.len(), 2);
        assert_eq!(p[0].0, "3x");
        let p = probes("DE=3:45").unwrap();
        assert_eq!(p, vec![("DE".to_string(), 3, 45f64.to_radians())]);
        assert!(probes("3:NaN").is_err());
        assert!(probes("3:left").is_err());
        let (n, fx, fy) = load("2:0,-2kN").unwrap();
        assert_eq!((n, fx, fy), (2, 0.0, -2000.0));
        assert!(load("2:5").is_err());
        let d = dof("--input", "5beta").unwrap();
        assert_eq!((d.node, d.direction), (5, Direction::Beta));
        assert!(dof("--input", "5").is_err());
        assert!(dof("--input", "5z").is_err());
    }
}

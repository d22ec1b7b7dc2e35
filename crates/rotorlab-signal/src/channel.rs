//! A sampled channel with its metadata (sample rate, unit, transducer, orientation, keyphasor).

use crate::error::{Result, SignalError};
use crate::units::{EngUnit, Kind, Sensitivity};
use rotorlab_core::Warning;
use serde::Serialize;

/// The kind of transducer that produced a channel.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SensorType {
    /// accelerometer (casing acceleration)
    Accelerometer,
    /// velocity pickup (casing velocity)
    VelocityPickup,
    /// proximity (eddy-current) probe: relative shaft displacement
    ProximityProbe,
    /// once-per-revolution keyphasor or tachometer
    Tachometer,
}

impl SensorType {
    /// Parse `accelerometer` (`accel`), `velocity` (`velocity-pickup`), `proximity`
    /// (`proximity-probe`, `probe`) or `tachometer` (`keyphasor`, `tach`).
    pub fn parse(text: &str) -> Result<SensorType> {
        match text.trim().to_ascii_lowercase().as_str() {
            "accelerometer" | "accel" | "acc" => Ok(SensorType::Accelerometer),
            "velocity" | "velocity-pickup" | "velocity_pickup" | "vel" => {
                Ok(SensorType::VelocityPickup)
            }
            "proximity" | "proximity-probe" | "proximity_probe" | "probe" | "prox" => {
                Ok(SensorType::ProximityProbe)
            }
            "tachometer" | "tach" | "keyphasor" | "kp" => Ok(SensorType::Tachometer),
            _ => Err(SignalError::invalid(
                "sensor",
                format!(
                    "'{text}' is not a sensor type; use accelerometer, velocity, proximity or tachometer"
                ),
            )),
        }
    }

    /// The kind of quantity the transducer measures.
    pub fn kind(self) -> Kind {
        match self {
            SensorType::Accelerometer => Kind::Acceleration,
            SensorType::VelocityPickup => Kind::Velocity,
            SensorType::ProximityProbe => Kind::Displacement,
            SensorType::Tachometer => Kind::Voltage,
        }
    }
}

/// Channel metadata. Everything but the name and the unit is optional.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ChannelMeta {
    /// channel name (CSV column header, MAT variable, UFF id1, WAV channel number)
    pub name: String,
    /// unit of the samples
    pub unit: EngUnit,
    /// transducer type
    pub sensor: Option<SensorType>,
    /// transducer sensitivity used for calibration (volts per engineering unit)
    pub sensitivity: Option<Sensitivity>,
    /// transducer mounting angle, degrees from +x towards +y (the probe reads
    /// x cos θ + y sin θ, docs/conventions.md)
    pub orientation_deg: Option<f64>,
    /// whether this is a once-per-revolution keyphasor/tachometer channel
    pub keyphasor: bool,
    /// shaft speed stored in the file with the record (e.g. the CWRU `X…RPM` variable), rpm
    pub file_rpm: Option<f64>,
}

impl ChannelMeta {
    /// Metadata with only a name and a unit.
    pub fn new(name: impl Into<String>, unit: EngUnit) -> ChannelMeta {
        ChannelMeta {
            name: name.into(),
            unit,
            sensor: None,
            sensitivity: None,
            orientation_deg: None,
            keyphasor: false,
            file_rpm: None,
        }
    }
}

/// A uniformly sampled channel. `samples[i]` is the value at t = t0_s + i / fs_hz, in
/// `meta.unit`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Signal {
    /// the samples, in `meta.unit`
    pub samples: Vec<f64>,
    /// sample rate, Hz
    pub fs_hz: f64,
    /// time of the first sample, s
    pub t0_s: f64,
    /// metadata
    pub meta: ChannelMeta,
    /// notes from reading (e.g. a sample rate rounded from a 6-digit UFF field)
    pub warnings: Vec<Warning>,
}

/// Check a sample rate: finite and positive.
pub fn check_fs(what: &str, fs_hz: f64) -> Result<()> {
    if !(fs_hz.is_finite() && fs_hz > 0.0) {
        return Err(SignalError::SampleRate {
            what: what.to_string(),
            detail: format!("sample rate {fs_hz} Hz is not a positive finite number"),
        });
    }
    if fs_hz > MAX_SAMPLE_RATE_HZ {
        return Err(SignalError::SampleRate {
            what: what.to_string(),
            detail: format!(
                "sample rate {fs_hz:e} Hz is above {MAX_SAMPLE_RATE_HZ:e} Hz (1 GHz): no vibration acquisition samples that fast; check the unit (Hz, kHz)"
            ),
        });
    }
    Ok(())
}

/// The largest sample rate accepted, Hz (1 GHz; vibration acquisition runs up to a few MHz).
/// Larger values are input slips, and their line spacings leave every band empty.
pub const MAX_SAMPLE_RATE_HZ: f64 = 1e9;

/// The first NaN or infinite sample of `x`, as an error naming its index and time.
pub fn check_finite(name: &str, x: &[f64], fs_hz: f64, t0_s: f64) -> Result<()> {
    if let Some((i, v)) = x.iter().enumerate().find(|(_, v)| !v.is_finite()) {
        return Err(SignalError::NonFinite {
            channel: name.to_string(),
            index: i,
            time_s: t0_s + i as f64 / fs_hz,
            value: *v,
        });
    }
    Ok(())
}

impl Signal {
    /// A signal from samples in `unit`; checks the sample rate and that every sample is finite.
    pub fn new(
        name: impl Into<String>,
        samples: Vec<f64>,
        fs_hz: f64,
        unit: EngUnit,
    ) -> Result<Signal> {
        let name = name.into();
        check_fs(&format!("channel '{name}'"), fs_hz)?;
        check_finite(&name, &samples, fs_hz, 0.0)?;
        Ok(Signal {
            samples,
            fs_hz,
            t0_s: 0.0,
            meta: ChannelMeta::new(name, unit),
            warnings: Vec::new(),
        })
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.samples.len()
    }

    /// Whether the signal has no samples.
    pub fn is_empty(&self) -> bool {
        self.samples.is_empty()
    }

    /// Sample interval, s.
    pub fn dt(&self) -> f64 {
        1.0 / self.fs_hz
    }

    /// Record length, s (n / fs).
    pub fn duration_s(&self) -> f64 {
        self.samples.len() as f64 / self.fs_hz
    }

    /// Calibrate a voltage channel (V or mV) with a transducer sensitivity: the samples become
    /// engineering units (value / sensitivity) and the unit that of the sensitivity.
    pub fn calibrate(&mut self, sens: &Sensitivity) -> Result<()> {
        if self.meta.unit.kind != Kind::Voltage {
            return Err(SignalError::invalid(
                "sensitivity",
                format!(
                    "channel '{}' is in {}, not in volts; a sensitivity converts V or mV to engineering units",
                    self.meta.name, self.meta.unit.symbol
                ),
            ));
        }
        let f = self.meta.unit.si_factor / sens.volts_per_unit;
        self.samples.iter_mut().for_each(|v| *v *= f);
        self.meta.unit = sens.unit.clone();
        self.meta.sensitivity = Some(sens.clone());
        Ok(())
    }

    /// Rescale to another unit of the same kind (g → m/s², µm → mil …).
    pub fn rescale(&mut self, to: &EngUnit) -> Result<()> {
        let f = self.meta.unit.factor_to(to)?;
        self.samples.iter_mut().for_each(|v| *v *= f);
        self.meta.unit = to.clone();
        Ok(())
    }

    /// Multiply by `factor` and relabel the unit (e.g. a WAV full-scale channel with a known
    /// full-scale value: `scale(50.0, EngUnit::parse("g"))`).
    pub fn scale(&mut self, factor: f64, unit: EngUnit) -> Result<()> {
        if !factor.is_finite() || factor == 0.0 {
            return Err(SignalError::invalid(
                "scale",
                format!("scale factor {factor} must be finite and non-zero"),
            ));
        }
        self.samples.iter_mut().for_each(|v| *v *= factor);
        self.meta.unit = unit;
        Ok(())
    }

    /// Time of sample i, s.
    pub fn time(&self, i: usize) -> f64 {
        self.t0_s + i as f64 / self.fs_hz
    }
}

/// Channel metadata given by the user where the file does not say it: the unit of the samples,
/// the transducer type, its sensitivity and its mounting angle (CLI `--units`, `--sensor`,
/// `--sensitivity`, `--orientation` of every `rotorlab signal` operation; the same fields of a
/// trend manifest). [`MetaOverride::apply`] applies them in that order.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct MetaOverride {
    /// unit of the samples; refused when the file states another unit
    pub units: Option<EngUnit>,
    /// transducer type; its kind (acceleration, velocity, displacement) must match the
    /// channel's unit after calibration
    pub sensor: Option<SensorType>,
    /// sensitivity of a V or mV channel: the samples become engineering units
    pub sensitivity: Option<Sensitivity>,
    /// mounting angle, degrees from +x towards +y (overrides a UFF direction, with a warning)
    pub orientation_deg: Option<f64>,
}

impl MetaOverride {
    /// Parse the four texts (`"g"`, `"accelerometer"`, `"100mV/g"`, `"45deg"`); the angle needs
    /// a unit (deg or rad). Errors name the field and the value.
    pub fn parse(
        units: Option<&str>,
        sensor: Option<&str>,
        sensitivity: Option<&str>,
        orientation: Option<&str>,
    ) -> Result<MetaOverride> {
        let orientation_deg = match orientation {
            None => None,
            Some(t) => {
                let rad = rotorlab_core::units::parse(t, rotorlab_core::units::Quantity::Angle)
                    .map_err(|e| SignalError::invalid("orientation", e.to_string()))?;
                // "30deg" goes through radians: round away the last-digit noise (1e-9 deg)
                Some((rad.to_degrees() * 1e9).round() / 1e9)
            }
        };
        Ok(MetaOverride {
            units: units.map(EngUnit::parse).transpose()?,
            sensor: sensor.map(SensorType::parse).transpose()?,
            sensitivity: sensitivity.map(Sensitivity::parse).transpose()?,
            orientation_deg,
        })
    }

    /// Whether nothing is given.
    pub fn is_empty(&self) -> bool {
        *self == MetaOverride::default()
    }

    /// Apply to a channel read from a file: set the unit where the file gives none, calibrate
    /// with the sensitivity, record the sensor (checking that its kind matches the unit and the
    /// sensitivity), and the orientation. Notes go to `sig.warnings`.
    pub fn apply(&self, sig: &mut Signal) -> Result<()> {
        if let Some(u) = &self.units {
            let known = sig.meta.unit.kind != Kind::Other;
            if known && sig.meta.unit != *u {
                return Err(SignalError::invalid(
                    "units",
                    format!(
                        "channel '{}' is stored in {} according to the file; the unit ({}) can only be given for files that state none",
                        sig.meta.name, sig.meta.unit.symbol, u.symbol
                    ),
                ));
            }
            sig.meta.unit = u.clone();
        }
        if let Some(s) = &self.sensitivity {
            if let Some(sensor) = self.sensor
                && sensor != SensorType::Tachometer
                && sensor.kind() != s.unit.kind
            {
                return Err(SignalError::invalid(
                    "sensitivity",
                    format!(
                        "{} V/{} measures {:?}, but the sensor ({}) measures {:?}",
                        s.volts_per_unit,
                        s.unit.symbol,
                        s.unit.kind,
                        sensor.label(),
                        sensor.kind()
                    ),
                ));
            }
            sig.calibrate(s)?;
        }
        if let Some(sensor) = self.sensor {
            let k = sig.meta.unit.kind;
            match (sensor, k) {
                (SensorType::Tachometer, _) => sig.meta.keyphasor = true,
                (_, Kind::Acceleration | Kind::Velocity | Kind::Displacement)
                    if k != sensor.kind() =>
                {
                    return Err(SignalError::invalid(
                        "sensor",
                        format!(
                            "channel '{}' is in {} ({:?}), but the sensor ({}) measures {:?}",
                            sig.meta.name,
                            sig.meta.unit.symbol,
                            k,
                            sensor.label(),
                            sensor.kind()
                        ),
                    ));
                }
                (_, Kind::Voltage) => sig.warnings.push(Warning::new(
                    "uncalibrated",
                    format!(
                        "channel '{}' of the {} is in {}: give the sensitivity (e.g. 100mV/g) to read it in engineering units",
                        sig.meta.name,
                        sensor.label(),
                        sig.meta.unit.symbol
                    ),
                )),
                _ => {}
            }
            sig.meta.sensor = Some(sensor);
        }
        if let Some(a) = self.orientation_deg {
            if !a.is_finite() {
                return Err(SignalError::invalid(
                    "orientation",
                    format!("angle {a} deg is not a finite number"),
                ));
            }
            if let Some(f) = sig.meta.orientation_deg
                && (f - a).abs() > 1e-9
            {
                sig.warnings.push(Warning::new(
                    "orientation_override",
                    format!(
                        "channel '{}': the file gives an orientation of {f} deg; using the given {a} deg",
                        sig.meta.name
                    ),
                ));
            }
            sig.meta.orientation_deg = Some(a);
        }
        Ok(())
    }
}

impl SensorType {
    /// The name used in messages: accelerometer, velocity pickup, proximity probe, tachometer.
    pub fn label(self) -> &'static str {
        match self {
            SensorType::Accelerometer => "accelerometer",
            SensorType::VelocityPickup => "velocity pickup",
            SensorType::ProximityProbe => "proximity probe",
            SensorType::Tachometer => "tachometer",
        }
    }
}

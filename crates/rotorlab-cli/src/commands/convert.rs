//! `rotorlab convert`

use crate::Failure;
use crate::output::Context;
use anyhow::{Context as _, anyhow};
use rotorlab_lateral::native::{self, RawModel};
use rotorlab_lateral::{ModelFormat, detect_format, ross};
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// Input model: a ROSS-saved rotor (.toml/.json) or a native model
    pub input: PathBuf,
    /// Output file: native TOML (.toml) or JSON (.json)
    pub output: PathBuf,
}

pub fn run(a: Args, ctx: &Context) -> Result<(), Failure> {
    let file = a.input.display().to_string();
    // writing onto the input would replace it (and drop its comments) without a word
    let same = match (a.input.canonicalize(), a.output.canonicalize()) {
        (Ok(i), Ok(o)) => i == o,
        _ => a.input == a.output,
    };
    if same {
        return Err(anyhow!(
            "the output {} is the input file: give another output path (convert does not overwrite its input)",
            a.output.display()
        )
        .into());
    }
    let text = std::fs::read_to_string(&a.input).with_context(|| format!("reading {file}"))?;
    let mut raw: RawModel = match detect_format(&text) {
        ModelFormat::Ross => {
            let (raw, warnings) = ross::to_native(&text, &file)?;
            ctx.warn(&warnings);
            raw
        }
        ModelFormat::Native => {
            if text.trim_start().starts_with('{') {
                serde_json::from_str(&text).map_err(|e| anyhow!("{file}: {e}"))?
            } else {
                toml::from_str(&text).map_err(|e| anyhow!("{file}: {e}"))?
            }
        }
    };
    // the converted model must build exactly as the original
    let model = native::build(&raw, &file)?;
    ctx.warn(&model.warnings);
    // file references are relative to the model file: rewrite them for the output's folder
    let dir_of = |p: &std::path::Path| match p.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    raw.rebase_file_references(&dir_of(&a.input), &dir_of(&a.output));
    let json = a
        .output
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("json"));
    let out = if json {
        serde_json::to_string_pretty(&raw)?
    } else {
        format!(
            "# Converted by rotorlab {} from {file}\n# Values without units are SI (m, kg, N/m, N*s/m, Pa, kg/m^3, kg*m^2).\n{}",
            env!("CARGO_PKG_VERSION"),
            toml::to_string_pretty(&raw).map_err(|e| anyhow!("writing TOML: {e}"))?
        )
    };
    std::fs::write(&a.output, out).with_context(|| format!("writing {}", a.output.display()))?;
    println!("{}", model.summary());
    println!("written to {}", a.output.display());
    Ok(())
}

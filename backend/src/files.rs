//! Reading scene, domain and problem files for the core, which does no I/O itself.

use anyhow::{Context, Result, bail};
use reconcile_core::scene::{Scene, SceneFile, load_scene};
use std::path::{Path, PathBuf};

/// Files larger than this are refused before they are read: no scene needs more.
pub const MAX_FILE_BYTES: u64 = 64 * 1024 * 1024;

/// Reads a text file, refusing what is not a regular file (a FIFO would block for ever, a device
/// such as `/dev/zero` never ends), what is too large (stopping at the cap while reading, since a
/// size can be reported as 0) or not UTF-8, with the path in the message.
pub fn read_text(path: &Path) -> Result<String> {
    use std::io::Read;
    let metadata = std::fs::metadata(path).with_context(|| format!("cannot read `{}`", path.display()))?;
    if metadata.is_dir() {
        bail!("`{}` is a directory, not a file", path.display());
    }
    if !metadata.is_file() {
        bail!("`{}` is not a regular file (a FIFO, a socket or a device); give a file", path.display());
    }
    if metadata.len() > MAX_FILE_BYTES {
        bail!("`{}` is {} bytes; at most {MAX_FILE_BYTES} are read", path.display(), metadata.len());
    }
    let file = std::fs::File::open(path).with_context(|| format!("cannot read `{}`", path.display()))?;
    // What was opened is what was checked (not something swapped in since).
    if !file.metadata().is_ok_and(|m| m.is_file()) {
        bail!("`{}` is not a regular file; give a file", path.display());
    }
    let mut bytes = Vec::new();
    file.take(MAX_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .with_context(|| format!("cannot read `{}`", path.display()))?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        bail!("`{}` holds more than {MAX_FILE_BYTES} bytes; at most that many are read", path.display());
    }
    String::from_utf8(bytes).map_err(|_| anyhow::anyhow!("`{}` is not UTF-8 text", path.display()))
}

/// Loads a scene file; the files it names are read relative to its folder.
pub fn read_scene(path: &Path) -> Result<Scene> {
    let text = read_text(path)?;
    let folder: PathBuf = path.parent().map(Path::to_path_buf).unwrap_or_default();
    let mut read_relative =
        |name: &str| -> Result<String, String> { read_text(&folder.join(name)).map_err(|e| format!("{e:#}")) };
    Ok(load_scene(&path.display().to_string(), &text, &mut read_relative)?)
}

/// Writes a scene file as JSON. The files it names stay reachable: a domain path relative to the
/// scene it came from is rewritten relative to the new file's folder when that differs.
pub fn write_scene(file: &SceneFile, from: &Path, to: &Path) -> Result<()> {
    let mut file = file.clone();
    let inline = file.domain.to_lowercase().contains("(define");
    if !inline {
        let source_folder = from.parent().map(Path::to_path_buf).unwrap_or_default();
        let target_folder = to.parent().map(Path::to_path_buf).unwrap_or_default();
        let domain = source_folder.join(&file.domain);
        let same = |a: &Path, b: &Path| match (a.canonicalize(), b.canonicalize()) {
            (Ok(a), Ok(b)) => a == b,
            _ => a == b,
        };
        if !same(&source_folder, &target_folder) {
            let absolute = domain.canonicalize().unwrap_or(domain);
            file.domain = absolute.display().to_string();
        }
    }
    let text = serde_json::to_string_pretty(&file)?;
    // Written beside the target and renamed, so a failure never leaves half a scene behind.
    let partial = to.with_extension("json.partial");
    std::fs::write(&partial, format!("{text}\n")).with_context(|| format!("cannot write `{}`", partial.display()))?;
    std::fs::rename(&partial, to).with_context(|| format!("cannot write `{}`", to.display()))?;
    Ok(())
}

//! Records which sources the binary was built from, for every run's
//! provenance: the git commit and whether the tree differed from it
//! (`MVPM_GIT_COMMIT`, `MVPM_GIT_DIRTY`), or "unknown" outside a checkout.

use std::path::Path;
use std::process::Command;

fn git(root: &Path, args: &[&str]) -> Option<String> {
    let out = Command::new("git").arg("-C").arg(root).args(args).output().ok()?;
    out.status.success().then(|| String::from_utf8_lossy(&out.stdout).trim().to_string())
}

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    // A change to any source, the lock file, a commit or the index builds
    // the record again (cargo scans a directory for any change within).
    for watched in
        ["crates", "xtask", "configs", "maps", "Cargo.lock", "Cargo.toml", ".git/HEAD", ".git/index"]
    {
        println!("cargo:rerun-if-changed={}", root.join(watched).display());
    }
    let commit = git(&root, &["rev-parse", "HEAD"]).unwrap_or_else(|| "unknown".into());
    let dirty = match git(&root, &["status", "--porcelain", "--untracked-files=no"]) {
        Some(status) => (!status.is_empty()).to_string(),
        None => "unknown".into(),
    };
    println!("cargo:rustc-env=MVPM_GIT_COMMIT={commit}");
    println!("cargo:rustc-env=MVPM_GIT_DIRTY={dirty}");
}

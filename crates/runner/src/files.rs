//! How the runner writes files so that a killed process, a full disk or two
//! processes at once never leave a half-written one behind.
//!
//! Every file is produced under a temporary name beside it (named after the
//! writing process, so two writers never share one), flushed to the disk,
//! renamed over its final name and its directory flushed: a reader sees the
//! old file or the whole new one. A temporary file whose process is gone is
//! swept away by the next run in that directory. Run directories are held by
//! an advisory lock that the operating system releases when its process
//! dies. Errors name the file.

use std::fs::{self, File, OpenOptions};
use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

use anyhow::{Context, Result, bail};

/// Marks a temporary name: `.<final name>.tmp-<pid>-<n>[.<ext>]`.
const TEMP_MARK: &str = ".tmp-";

/// The temporary sibling of `path` this process writes next. The final
/// name's extension is kept last, for writers that choose a format by it.
pub fn temp_path(path: &Path) -> PathBuf {
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let extension = path.extension().map(|e| format!(".{}", e.to_string_lossy())).unwrap_or_default();
    path.with_file_name(format!(".{name}{TEMP_MARK}{}-{n}{extension}", std::process::id()))
}

/// The process that wrote temporary name `name`, if it is one.
fn temp_owner(name: &str) -> Option<u32> {
    let rest = name.strip_prefix('.')?;
    let at = rest.rfind(TEMP_MARK)?;
    rest[at + TEMP_MARK.len()..].split('-').next()?.parse().ok()
}

/// Whether process `pid` is alive (where that cannot be told, it counts as alive).
fn alive(pid: u32) -> bool {
    if pid == std::process::id() {
        return true;
    }
    let proc = Path::new("/proc");
    !proc.is_dir() || proc.join(pid.to_string()).exists()
}

/// Removes the temporary files and directories in `dir` that processes no
/// longer running left behind (a run killed mid-write, a full disk);
/// returns how many.
pub fn sweep_temps(dir: &Path) -> Result<usize> {
    let Ok(entries) = fs::read_dir(dir) else { return Ok(0) };
    let mut removed = 0;
    for entry in entries {
        let entry = entry.with_context(|| format!("cannot list {}", dir.display()))?;
        let name = entry.file_name().to_string_lossy().into_owned();
        let Some(pid) = temp_owner(&name) else { continue };
        if alive(pid) {
            continue;
        }
        let path = entry.path();
        let outcome = if path.is_dir() { fs::remove_dir_all(&path) } else { fs::remove_file(&path) };
        outcome.with_context(|| format!("cannot remove the leftover {}", path.display()))?;
        removed += 1;
    }
    Ok(removed)
}

/// Creates directory `path` and its parents. Where `path` or one of its
/// parents exists and is not a directory (a regular file, a dangling
/// symbolic link), the error says so and names it, rather than the
/// system's "File exists".
pub fn create_dir(path: &Path) -> Result<()> {
    for ancestor in path.ancestors().filter(|a| !a.as_os_str().is_empty()) {
        if let Ok(meta) = fs::symlink_metadata(ancestor) {
            if !ancestor.is_dir() {
                let what = if meta.file_type().is_symlink() {
                    "a symbolic link to no directory"
                } else {
                    "not a directory"
                };
                bail!("{} exists and is {what}; choose another path", ancestor.display());
            }
            break;
        }
    }
    fs::create_dir_all(path).with_context(|| format!("cannot create {}", path.display()))
}

/// Flushes a file or directory to the disk.
fn sync(path: &Path) -> std::io::Result<()> {
    File::open(path)?.sync_all()
}

/// Produces `path` atomically: `produce` writes a temporary path (it may
/// create a file or a directory there), which is flushed and renamed over
/// `path`. On failure nothing of it is left and the error names `path`.
pub fn write_atomic_with(path: &Path, produce: impl FnOnce(&Path) -> Result<()>) -> Result<()> {
    let tmp = temp_path(path);
    let outcome = produce(&tmp).and_then(|()| {
        if tmp.is_dir() {
            for entry in fs::read_dir(&tmp)? {
                sync(&entry?.path())?;
            }
        }
        sync(&tmp)?;
        if tmp.is_dir() && path.is_dir() {
            fs::remove_dir_all(path)?;
        }
        fs::rename(&tmp, path)?;
        if let Some(parent) = path.parent().filter(|p| !p.as_os_str().is_empty()) {
            sync(parent)?;
        }
        Ok(())
    });
    if outcome.is_err() {
        let _ = if tmp.is_dir() { fs::remove_dir_all(&tmp) } else { fs::remove_file(&tmp) };
    }
    outcome.with_context(|| format!("cannot write {}", path.display()))
}

/// Writes `bytes` to `path` atomically (see [`write_atomic_with`]).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    write_atomic_with(path, |tmp| {
        let mut file = File::create(tmp)?;
        file.write_all(bytes)?;
        Ok(())
    })
}

/// Creates `path` holding `bytes` unless it exists, atomically, so that of
/// processes racing to create it exactly one does and the others read what
/// it wrote: `None` when this call created it, else its contents.
pub fn create_or_read(path: &Path, bytes: &[u8]) -> Result<Option<String>> {
    if !path.exists() {
        let tmp = temp_path(path);
        let linked = (|| -> std::io::Result<bool> {
            let mut file = File::create(&tmp)?;
            file.write_all(bytes)?;
            file.sync_all()?;
            // A hard link fails if the name exists: the atomic create-new.
            match fs::hard_link(&tmp, path) {
                Ok(()) => Ok(true),
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => Ok(false),
                Err(e) => Err(e),
            }
        })();
        let _ = fs::remove_file(&tmp);
        if linked.with_context(|| format!("cannot write {}", path.display()))? {
            return Ok(None);
        }
    }
    fs::read_to_string(path).map(Some).with_context(|| format!("cannot read {}", path.display()))
}

/// An exclusive advisory lock on a run directory, held until dropped (or
/// until the process dies: the operating system releases it then). The
/// lock file holds the holder's process id, for the message a second
/// process gives.
#[derive(Debug)]
pub struct DirLock {
    _file: File,
}

/// Who holds a lock another process asked for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Held {
    pub pid: Option<u32>,
}

impl std::fmt::Display for Held {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.pid {
            Some(pid) => write!(f, "process {pid}"),
            None => f.write_str("another process"),
        }
    }
}

impl DirLock {
    /// Takes the lock file `path` (created if missing), or says who holds it.
    pub fn try_acquire(path: &Path) -> Result<std::result::Result<DirLock, Held>> {
        let context = || format!("cannot open the lock file {}", path.display());
        let mut file = OpenOptions::new()
            .read(true)
            .write(true)
            .create(true)
            .truncate(false)
            .open(path)
            .with_context(context)?;
        match file.try_lock() {
            Ok(()) => {}
            Err(fs::TryLockError::WouldBlock) => {
                let mut text = String::new();
                let _ = file.read_to_string(&mut text);
                return Ok(Err(Held { pid: text.trim().parse().ok() }));
            }
            Err(fs::TryLockError::Error(e)) => {
                return Err(e).with_context(|| format!("cannot lock {}", path.display()));
            }
        }
        file.set_len(0).with_context(context)?;
        write!(file, "{}", std::process::id()).with_context(context)?;
        file.sync_all().with_context(context)?;
        Ok(Ok(DirLock { _file: file }))
    }

    /// Takes the lock of run directory `dir`, or fails saying who holds it.
    pub fn acquire_dir(dir: &Path) -> Result<DirLock> {
        match DirLock::try_acquire(&dir.join(".lock"))? {
            Ok(lock) => Ok(lock),
            Err(held) => bail!("run directory {} is in use by {held}", dir.display()),
        }
    }
}

/// The most bytes read of a map file: a map of `env_grid::MAX_CELLS`
/// cells, its newlines and room for comments.
pub const MAX_MAP_BYTES: u64 = 64 << 20;
/// The most bytes read of a TOML config (a run's, a learner's, an experiment's).
pub const MAX_CONFIG_BYTES: u64 = 4 << 20;
/// The most bytes read of an evaluation file, a summary or a checkpoint's
/// `state.json` or manifest (a million episodes' summaries fit).
pub const MAX_EVAL_BYTES: u64 = 1 << 30;

/// Reads at most `limit` bytes of `path` (`what` names it in errors:
/// "map file "), refusing what no input is: a
/// device (`/dev/zero` never ends), a directory or a socket. A FIFO is
/// read, since a user who names one means it (`--map <(generate)`).
pub fn read_bounded(path: &Path, limit: u64, what: &str) -> Result<Vec<u8>> {
    use std::os::unix::fs::FileTypeExt;
    let context = || format!("cannot read {what}{}", path.display());
    let kind = fs::metadata(path).with_context(context)?.file_type();
    if !(kind.is_file() || kind.is_fifo()) {
        let what = if kind.is_dir() {
            "a directory"
        } else if kind.is_char_device() || kind.is_block_device() {
            "a device"
        } else {
            "not a regular file"
        };
        bail!("{} is {what}, not a file to read", path.display());
    }
    let mut bytes = Vec::new();
    File::open(path).with_context(context)?.take(limit + 1).read_to_end(&mut bytes).with_context(context)?;
    if bytes.len() as u64 > limit {
        bail!("{} is larger than the {} MiB such a file may be", path.display(), limit >> 20);
    }
    Ok(bytes)
}

/// [`read_bounded`] as UTF-8 text.
pub fn read_text(path: &Path, limit: u64, what: &str) -> Result<String> {
    String::from_utf8(read_bounded(path, limit, what)?)
        .with_context(|| format!("{} is not UTF-8 text", path.display()))
}

/// Size and CRC-32 of a file's contents.
pub fn checksum(path: &Path) -> Result<(u64, u32)> {
    let mut file = File::open(path).with_context(|| format!("cannot read {}", path.display()))?;
    let mut hasher = crc32fast::Hasher::new();
    let mut buffer = vec![0u8; 1 << 20];
    let mut bytes = 0u64;
    loop {
        let n = file.read(&mut buffer).with_context(|| format!("cannot read {}", path.display()))?;
        if n == 0 {
            break;
        }
        hasher.update(&buffer[..n]);
        bytes += n as u64;
    }
    Ok((bytes, hasher.finalize()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn temp_names_keep_the_extension_and_name_their_process() {
        let tmp = temp_path(Path::new("runs/x/summary.png"));
        let name = tmp.file_name().unwrap().to_str().unwrap();
        assert!(name.starts_with(".summary.png.tmp-") && name.ends_with(".png"), "{name}");
        assert_eq!(temp_owner(name), Some(std::process::id()));
        assert_eq!(temp_owner("summary.png"), None);
        assert_ne!(temp_path(Path::new("a")), temp_path(Path::new("a")), "two writers never share a name");
    }

    #[test]
    fn atomic_writes_leave_no_temporary_and_replace_whole() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("f.txt");
        write_atomic(&path, b"one").unwrap();
        write_atomic(&path, b"two").unwrap();
        assert_eq!(fs::read_to_string(&path).unwrap(), "two");
        assert_eq!(fs::read_dir(dir.path()).unwrap().count(), 1);
        let failed = write_atomic_with(&path, |tmp| {
            fs::write(tmp, b"half")?;
            bail!("disk full")
        });
        assert!(failed.unwrap_err().to_string().contains("f.txt"));
        assert_eq!(fs::read_to_string(&path).unwrap(), "two");
        assert_eq!(fs::read_dir(dir.path()).unwrap().count(), 1, "the temporary file is gone");
    }

    #[test]
    fn leftovers_of_dead_processes_are_swept_and_live_ones_kept() {
        let dir = tempfile::tempdir().unwrap();
        // No process has id 4,000,000,000 (pids stay below 2^22 on Linux).
        let dead = dir.path().join(".model.safetensors.tmp-4000000000-0.safetensors");
        fs::write(&dead, b"x").unwrap();
        let mine = temp_path(&dir.path().join("mine"));
        fs::write(&mine, b"y").unwrap();
        fs::create_dir(dir.path().join(".000000001000.tmp-4000000000-3")).unwrap();
        assert_eq!(sweep_temps(dir.path()).unwrap(), 2);
        assert!(!dead.exists() && mine.exists());
    }

    #[test]
    fn create_or_read_creates_once() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("experiment.toml");
        assert_eq!(create_or_read(&path, b"a = 1\n").unwrap(), None);
        assert_eq!(create_or_read(&path, b"a = 2\n").unwrap().as_deref(), Some("a = 1\n"));
    }

    #[test]
    fn a_held_lock_names_its_holder() {
        let dir = tempfile::tempdir().unwrap();
        let first = DirLock::acquire_dir(dir.path()).unwrap();
        let err = DirLock::acquire_dir(dir.path()).unwrap_err().to_string();
        assert!(err.contains(&format!("in use by process {}", std::process::id())), "{err}");
        drop(first);
        DirLock::acquire_dir(dir.path()).unwrap();
    }
}

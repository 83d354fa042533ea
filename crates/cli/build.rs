//! Records the git commit the binary is built from, for `--version`.

fn main() {
    let commit = std::process::Command::new("git")
        .args(["rev-parse", "--short=12", "HEAD"])
        .output()
        .ok()
        .filter(|o| o.status.success())
        .and_then(|o| String::from_utf8(o.stdout).ok())
        .map(|s| s.trim().to_string())
        .filter(|s| !s.is_empty());
    // Only the commit: whether the working tree had changes cannot be
    // watched cheaply (an edited file does not make cargo rerun this), so
    // it is not claimed either way.
    let commit = commit.unwrap_or_else(|| "unknown (not built from a git checkout)".into());
    println!("cargo:rustc-env=TRACKABILITY_COMMIT={commit}");
    // Rebuild when HEAD moves: a checkout changes HEAD, a commit the
    // branch it names.
    let mut watch = vec!["../../.git/HEAD".to_string()];
    if let Ok(head) = std::fs::read_to_string("../../.git/HEAD") {
        if let Some(branch) = head.trim().strip_prefix("ref: ") {
            watch.push(format!("../../.git/{branch}"));
            watch.push("../../.git/packed-refs".into());
        }
    }
    for path in watch {
        if std::path::Path::new(&path).exists() {
            println!("cargo:rerun-if-changed={path}");
        }
    }
}

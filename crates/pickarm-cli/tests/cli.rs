//! End-to-end tests of the `pickarm` binary: JSON contracts, exit codes, error messages.
//! One test binary, one module per command family.
mod hostile_cli;
mod kinematics_cli;
mod mbd_cli;
mod pick_cli;
mod post_cli;
mod traj_cli;
mod urdf_cli;
mod workspace_cli;

pub mod run {
    use std::process::{Command, Output};

    /// Runs `pickarm` with `args` in `dir` (default: a fresh temporary folder).
    pub fn pickarm(args: &[&str]) -> Output {
        Command::new(env!("CARGO_BIN_EXE_pickarm"))
            .args(args)
            .output()
            .expect("run pickarm")
    }

    /// stdout as text.
    pub fn stdout(o: &Output) -> String {
        String::from_utf8_lossy(&o.stdout).into_owned()
    }

    /// stderr as text.
    pub fn stderr(o: &Output) -> String {
        String::from_utf8_lossy(&o.stderr).into_owned()
    }

    /// A temporary folder for one test, removed with everything in it when dropped
    /// (at the end of the test, passed or failed): tests leave no `pickarm-test-*`
    /// folders behind. Derefs to its path.
    #[derive(Debug)]
    pub struct TempDir(std::path::PathBuf);

    impl std::ops::Deref for TempDir {
        type Target = std::path::Path;
        fn deref(&self) -> &std::path::Path {
            &self.0
        }
    }

    impl AsRef<std::path::Path> for TempDir {
        fn as_ref(&self) -> &std::path::Path {
            &self.0
        }
    }

    impl Drop for TempDir {
        fn drop(&mut self) {
            let _ = std::fs::remove_dir_all(&self.0);
        }
    }

    /// A fresh empty temporary folder for one test (see [`TempDir`]).
    pub fn temp_dir(name: &str) -> TempDir {
        let dir = std::env::temp_dir().join(format!("pickarm-test-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        TempDir(dir)
    }
}

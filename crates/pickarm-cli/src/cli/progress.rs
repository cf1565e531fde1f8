//! The study's progress bar, shared by `pickarm demo` and `pickarm report`.
use indicatif::{ProgressBar, ProgressStyle};

/// A progress bar over the study's stages (hidden when stderr is not a terminal).
pub fn progress_bar() -> ProgressBar {
    let bar = ProgressBar::new(8);
    bar.set_style(
        ProgressStyle::with_template("{spinner} [{bar:30}] {pos}/{len} {msg} ({elapsed})")
            .unwrap_or_else(|_| ProgressStyle::default_bar())
            .progress_chars("=> "),
    );
    bar
}

/// Moves `bar` to a stage.
pub fn advance(bar: &ProgressBar, stage: &str, done: u64, total: u64) {
    bar.set_length(total);
    bar.set_position(done);
    bar.set_message(stage.to_string());
}

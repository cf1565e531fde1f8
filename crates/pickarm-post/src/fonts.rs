//! An embedded font, so figures render text on machines without system fonts.
use std::sync::Once;

use plotters::style::FontStyle;

static REGISTER: Once = Once::new();

/// Registers DejaVu Sans (embedded) as plotters' `sans-serif`, once per process.
pub fn register() {
    REGISTER.call_once(|| {
        // The embedded font is valid; a failure would only lose text, never data.
        let _ = plotters::style::register_font(
            "sans-serif",
            FontStyle::Normal,
            dejavu::sans::regular(),
        );
        let _ = plotters::style::register_font("sans-serif", FontStyle::Bold, dejavu::sans::bold());
    });
}

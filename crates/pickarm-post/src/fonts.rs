//! An embedded font, so figures render text on machines without system fonts.
//!
//! DejaVu Sans has every symbol the figures write (², ³, ·, °, −, µ).
use std::sync::{Arc, Once, OnceLock};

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

/// The font database of the SVG rasteriser: DejaVu Sans (regular and bold) as every
/// generic family, built once per process.
pub fn database() -> Arc<resvg::usvg::fontdb::Database> {
    static DB: OnceLock<Arc<resvg::usvg::fontdb::Database>> = OnceLock::new();
    DB.get_or_init(|| {
        let mut db = resvg::usvg::fontdb::Database::new();
        db.load_font_data(dejavu::sans::regular().to_vec());
        db.load_font_data(dejavu::sans::bold().to_vec());
        db.set_sans_serif_family("DejaVu Sans");
        db.set_serif_family("DejaVu Sans");
        db.set_monospace_family("DejaVu Sans");
        Arc::new(db)
    })
    .clone()
}

#[cfg(test)]
mod tests {
    /// Every unit symbol the figures use has a glyph in the embedded font.
    #[test]
    fn the_embedded_font_has_the_unit_symbols() {
        use ab_glyph::Font;
        let font = ab_glyph::FontRef::try_from_slice(dejavu::sans::regular()).unwrap();
        for c in ['²', '³', '·', '°', '\u{2212}', 'µ', '×'] {
            assert_ne!(font.glyph_id(c).0, 0, "no glyph for {c}");
        }
    }
}

//! The PNG encoder of the figures and the GIF renderer's stills.
use crate::error::{PostError, Result};

/// Encodes an RGB8 buffer as PNG.
pub fn encode_png(rgb: &[u8], size: (u32, u32)) -> Result<Vec<u8>> {
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, size.0, size.1);
        enc.set_color(png::ColorType::Rgb);
        enc.set_depth(png::BitDepth::Eight);
        let mut w = enc
            .write_header()
            .map_err(|e| PostError::Other(format!("PNG encoding failed: {e}")))?;
        w.write_image_data(rgb)
            .map_err(|e| PostError::Other(format!("PNG encoding failed: {e}")))?;
    }
    Ok(out)
}

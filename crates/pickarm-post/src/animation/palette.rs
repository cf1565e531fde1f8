//! The GIF's palette: fixed indices for the background, grid, ink, joints and the
//! fading trace, then a ramp of shades per body colour.
pub(super) const SHADES: usize = 24;
pub(super) const BACKGROUND: u8 = 0;
pub(super) const GRID: u8 = 1;
pub(super) const INK: u8 = 2;
pub(super) const JOINT: u8 = 3;
pub(super) const TRACE0: u8 = 4; // 8 fading levels: TRACE0 (newest) .. TRACE0 + 7
pub(super) const TRACE_LEVELS: usize = 8;
pub(super) const FIRST_BODY: usize = 16;

pub(super) fn palette(bodies: &[[f32; 3]]) -> Vec<u8> {
    let bg = [250u8, 250, 246];
    let mut p = vec![0u8; 256 * 3];
    let mut set = |i: usize, c: [u8; 3]| p[3 * i..3 * i + 3].copy_from_slice(&c);
    set(BACKGROUND as usize, bg);
    set(GRID as usize, [205, 205, 200]);
    set(INK as usize, [20, 20, 20]);
    set(JOINT as usize, [30, 30, 30]);
    let trace = [200.0f32, 30.0, 30.0];
    for k in 0..TRACE_LEVELS {
        let f = k as f32 / TRACE_LEVELS as f32 * 0.85;
        let c = [0, 1, 2].map(|i| (trace[i] * (1.0 - f) + bg[i] as f32 * f) as u8);
        set(TRACE0 as usize + k, c);
    }
    for (b, color) in bodies.iter().enumerate() {
        for s in 0..SHADES {
            let light = 0.3 + 0.7 * s as f32 / (SHADES - 1) as f32;
            let c = color.map(|x| (x * light * 255.0).clamp(0.0, 255.0) as u8);
            set(FIRST_BODY + b * SHADES + s, c);
        }
    }
    p
}

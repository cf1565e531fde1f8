//! Figures rendered to SVG and PNG, the PNG encoder, and the drawing helpers every
//! figure shares: line styles that never repeat within a figure, tick labels without
//! spurious decimals, legends and colour bars drawn outside the data, equal aspect.
#[cfg(feature = "plots")]
pub(crate) mod axes;
#[cfg(feature = "plots")]
pub(crate) mod colorbar;
#[cfg(feature = "plots")]
pub(crate) mod legend;
#[cfg(feature = "plots")]
pub(crate) mod lines;
pub(crate) mod png_encoder;
#[cfg(feature = "plots")]
pub(crate) mod render;

//! Checked values of a mechanism file: finite, positive, scaled to SI by the file's
//! units, each error located at the value; and the list of known names shown when a
//! reference names none of them.
use nalgebra::Vector3;
use toml::Spanned;

pub(super) use crate::model::Locator as Loc;
use crate::model::ModelError;

type V3 = Vector3<f64>;

/// The file's length and angle scales to SI.
#[derive(Clone, Copy)]
pub(super) struct Units {
    pub(super) ls: f64,
    pub(super) as_: f64,
}

/// The " (known: ...)" tail of an unknown-name error: the names that contain or are
/// contained in `name` (likely typos), else all of them, at most 8 so the message stays
/// one line; empty when there are none to offer.
pub(super) fn suggest<'a>(name: &str, candidates: impl Iterator<Item = &'a str>) -> String {
    let all: Vec<&str> = candidates.collect();
    if all.is_empty() {
        return String::new();
    }
    let near: Vec<&str> = all
        .iter()
        .copied()
        .filter(|c| c.contains(name) || name.contains(*c))
        .collect();
    let shown = if near.is_empty() { &all } else { &near };
    let list: Vec<&str> = shown.iter().copied().take(8).collect();
    format!(" (known: {})", list.join(", "))
}

/// A 3-vector as written, rejected when any part is NaN or infinite (it would poison
/// every pose computed from it).
pub(super) fn finite3(
    loc: &Loc,
    v: &Spanned<[f64; 3]>,
    what: &str,
) -> Result<[f64; 3], ModelError> {
    if v.get_ref().iter().all(|x| x.is_finite()) {
        Ok(*v.get_ref())
    } else {
        Err(loc.at(v.span(), format!("{what} must be three finite numbers")))
    }
}

/// A position in the file's length unit, checked by [`finite3`] and scaled to metres.
pub(super) fn point(
    loc: &Loc,
    v: &Spanned<[f64; 3]>,
    what: &str,
    u: Units,
) -> Result<V3, ModelError> {
    Ok(V3::from(finite3(loc, v, what)?) * u.ls)
}

/// A finite scalar above zero, or at zero too with `allow_zero` where zero is meaningful
/// (a massless part, a solid cylinder's inner radius), times `scale` to SI.
pub(super) fn positive(
    loc: &Loc,
    v: &Spanned<f64>,
    what: &str,
    scale: f64,
    allow_zero: bool,
) -> Result<f64, ModelError> {
    let x = *v.get_ref();
    if x.is_finite() && (x > 0.0 || (allow_zero && x == 0.0)) {
        Ok(x * scale)
    } else {
        let need = if allow_zero {
            "zero or positive"
        } else {
            "positive"
        };
        Err(loc.at(
            v.span(),
            format!("{what} must be a {need} finite number, got {x}"),
        ))
    }
}

//! Strict deserializers for the numbers of TOML spec files (model, mechanism, zone,
//! study): a fixed-length array must have exactly its length, and every number must be
//! finite. Used with `#[serde(deserialize_with = ...)]`, so the spec types keep their
//! plain `Spanned<[f64; N]>` / `Spanned<f64>` fields.
//!
//! serde's own `[f64; N]` reads the first `N` elements of a longer array and ignores the
//! rest (`limits = [-90, 0, 90]` would load as `[-90, 0]`); these count every element.
//! Errors raised here carry the span of the offending value (the toml deserializer
//! attaches it), so the loaders report `file:line:column`.
use std::fmt;

use serde::Deserialize;
use serde::de::{self, Deserializer, SeqAccess, Visitor};
use toml::Spanned;

/// A finite `f64` (integers are accepted and converted).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Finite(pub f64);

impl<'de> Deserialize<'de> for Finite {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_f64(HintedVisitor(""))
    }
}

/// Exactly `N` finite numbers.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Exact<const N: usize>(pub [f64; N]);

struct ExactVisitor<const N: usize> {
    /// A hint appended to the non-finite error (`limits`).
    hint: &'static str,
}

/// One element of an array: a finite number, with the hint in the error when it is not.
struct Element(f64);

struct ElementSeed(&'static str);

impl<'de> de::DeserializeSeed<'de> for ElementSeed {
    type Value = Element;

    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<Element, D::Error> {
        d.deserialize_f64(HintedVisitor(self.0))
            .map(|Finite(v)| Element(v))
    }
}

struct HintedVisitor(&'static str);

impl HintedVisitor {
    fn check<E: de::Error>(&self, v: f64, text: impl fmt::Display) -> Result<Finite, E> {
        if v.is_finite() {
            Ok(Finite(v))
        } else if self.0.is_empty() {
            Err(E::custom(format!(
                "{text} is not a finite number (numbers in these files must be finite)"
            )))
        } else {
            Err(E::custom(format!(
                "{text} is not a finite number ({})",
                self.0
            )))
        }
    }
}

impl Visitor<'_> for HintedVisitor {
    type Value = Finite;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a finite number")
    }

    fn visit_f64<E: de::Error>(self, v: f64) -> Result<Finite, E> {
        self.check(v, v)
    }

    fn visit_i64<E: de::Error>(self, v: i64) -> Result<Finite, E> {
        self.check(v as f64, v)
    }

    fn visit_u64<E: de::Error>(self, v: u64) -> Result<Finite, E> {
        self.check(v as f64, v)
    }

    fn visit_i128<E: de::Error>(self, v: i128) -> Result<Finite, E> {
        self.check(v as f64, v)
    }

    fn visit_u128<E: de::Error>(self, v: u128) -> Result<Finite, E> {
        self.check(v as f64, v)
    }
}

impl<'de, const N: usize> Visitor<'de> for ExactVisitor<N> {
    type Value = Exact<N>;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        write!(f, "an array of {N} numbers")
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Exact<N>, A::Error> {
        let mut out = [0.0; N];
        let mut n = 0usize;
        while let Some(Element(v)) = seq.next_element_seed(ElementSeed(self.hint))? {
            if n < N {
                out[n] = v;
            }
            n += 1;
        }
        if n != N {
            return Err(de::Error::custom(format!(
                "expected an array of {N} numbers, got {n}"
            )));
        }
        Ok(Exact(out))
    }
}

fn exact<'de, D: Deserializer<'de>, const N: usize>(
    d: D,
    hint: &'static str,
) -> Result<Exact<N>, D::Error> {
    d.deserialize_seq(ExactVisitor::<N> { hint })
}

impl<'de, const N: usize> Deserialize<'de> for Exact<N> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        exact(d, "")
    }
}

/// Exactly `N` finite numbers, for joint ranges: the error for an infinite bound says
/// how to write an unlimited joint.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Range<const N: usize>(pub [f64; N]);

impl<'de, const N: usize> Deserialize<'de> for Range<N> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        exact(
            d,
            "an unlimited joint leaves `limits` out; a finite range is two finite numbers",
        )
        .map(|Exact(v)| Range(v))
    }
}

fn respan<T, U>(s: Spanned<T>, f: impl FnOnce(T) -> U) -> Spanned<U> {
    let span = s.span();
    Spanned::new(span, f(s.into_inner()))
}

/// `Spanned<[f64; N]>`: exactly `N` finite numbers.
pub(crate) fn array<'de, D: Deserializer<'de>, const N: usize>(
    d: D,
) -> Result<Spanned<[f64; N]>, D::Error> {
    Spanned::<Exact<N>>::deserialize(d).map(|s| respan(s, |Exact(v)| v))
}

/// `Option<Spanned<[f64; N]>>` (with `#[serde(default)]`): exactly `N` finite numbers.
pub(crate) fn opt_array<'de, D: Deserializer<'de>, const N: usize>(
    d: D,
) -> Result<Option<Spanned<[f64; N]>>, D::Error> {
    array(d).map(Some)
}

/// `Option<Spanned<[f64; 2]>>` joint limits: two finite numbers.
pub(crate) fn opt_limits<'de, D: Deserializer<'de>>(
    d: D,
) -> Result<Option<Spanned<[f64; 2]>>, D::Error> {
    Spanned::<Range<2>>::deserialize(d).map(|s| Some(respan(s, |Range(v)| v)))
}

/// `Option<Spanned<f64>>`: a finite number.
pub(crate) fn opt_number<'de, D: Deserializer<'de>>(
    d: D,
) -> Result<Option<Spanned<f64>>, D::Error> {
    Spanned::<Finite>::deserialize(d).map(|s| Some(respan(s, |Finite(v)| v)))
}

/// `Spanned<f64>`: a finite number.
pub(crate) fn number<'de, D: Deserializer<'de>>(d: D) -> Result<Spanned<f64>, D::Error> {
    Spanned::<Finite>::deserialize(d).map(|s| respan(s, |Finite(v)| v))
}

/// `Option<Spanned<i64>>` simulation steps: 1 to [`MAX_STEPS`](crate::limits::MAX_STEPS).
pub(crate) fn opt_steps<'de, D: Deserializer<'de>>(d: D) -> Result<Option<Spanned<i64>>, D::Error> {
    let s = Spanned::<i64>::deserialize(d)?;
    let n = *s.get_ref();
    let max = crate::limits::MAX_STEPS;
    if n < 1 {
        return Err(de::Error::custom(format!(
            "steps must be positive (1 to {max}), got {n}"
        )));
    }
    if n as u64 > max as u64 {
        return Err(de::Error::custom(crate::limits::exceeded("steps", n, max)));
    }
    Ok(Some(s))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, Deserialize)]
    #[serde(deny_unknown_fields)]
    struct T {
        #[serde(default, deserialize_with = "opt_array")]
        v: Option<Spanned<[f64; 3]>>,
        #[serde(default, deserialize_with = "opt_limits")]
        limits: Option<Spanned<[f64; 2]>>,
        #[serde(default, deserialize_with = "opt_number")]
        x: Option<Spanned<f64>>,
        #[serde(default, deserialize_with = "opt_steps")]
        steps: Option<Spanned<i64>>,
    }

    fn err(text: &str) -> (String, usize) {
        let e = toml::from_str::<T>(text).unwrap_err();
        (e.message().to_string(), e.span().unwrap().start)
    }

    #[test]
    fn arrays_have_exactly_their_length() {
        let t: T = toml::from_str("v = [1, 2.5, -3]\nlimits = [-90, 90]\nx = 2").unwrap();
        assert_eq!(*t.x.unwrap().get_ref(), 2.0);
        assert_eq!(*t.v.unwrap().get_ref(), [1.0, 2.5, -3.0]);
        assert_eq!(*t.limits.unwrap().get_ref(), [-90.0, 90.0]);
        let (m, at) = err("x = 1\nv = [1, 2, 3, 4]");
        assert_eq!(m, "expected an array of 3 numbers, got 4");
        assert_eq!(at, 10);
        let (m, _) = err("v = [1, 2]");
        assert_eq!(m, "expected an array of 3 numbers, got 2");
        let (m, _) = err("limits = [-90, 0, 90]");
        assert_eq!(m, "expected an array of 2 numbers, got 3");
        let (m, _) = err("v = []");
        assert_eq!(m, "expected an array of 3 numbers, got 0");
    }

    #[test]
    fn numbers_are_finite() {
        let (m, at) = err("v = [1, nan, 3]");
        assert!(m.starts_with("NaN is not a finite number"), "{m}");
        assert_eq!(at, 8, "the span is the element's");
        let (m, _) = err("limits = [-inf, inf]");
        assert!(m.contains("-inf is not a finite number"), "{m}");
        assert!(m.contains("leaves `limits` out"), "{m}");
        let (m, _) = err("x = inf");
        assert!(m.starts_with("inf is not a finite number"), "{m}");
        assert!(err("x = \"a\"").0.contains("finite number"));
        assert!(err("v = [1, \"a\", 3]").0.contains("finite number"));
    }

    #[test]
    fn steps_are_bounded() {
        let t: T = toml::from_str("steps = 5").unwrap();
        assert_eq!(*t.steps.unwrap().get_ref(), 5);
        assert!(err("steps = 0").0.contains("must be positive"));
        assert!(err("steps = -1").0.contains("must be positive"));
        assert!(err("steps = 100000000").0.contains("limit of 1000000"));
    }
}

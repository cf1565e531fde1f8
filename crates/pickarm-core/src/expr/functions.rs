//! Numeric meaning of every function and operator, shared by the evaluator and by
//! constant folding.

use super::ast::Func;
use super::error::DomainError;

type R = Result<f64, DomainError>;

/// `a / b`, with division by zero an error.
#[inline]
pub(crate) fn div(a: f64, b: f64) -> R {
    if b == 0.0 {
        Err(DomainError::DivisionByZero)
    } else {
        Ok(a / b)
    }
}

/// `a ** b` (Fortran `**`).
#[inline]
pub(crate) fn pow(a: f64, b: f64) -> R {
    if a == 0.0 && b < 0.0 {
        Err(DomainError::ZeroToNegativePower(b))
    } else if a < 0.0 && b.is_finite() && b.fract() != 0.0 {
        Err(DomainError::NegativeToFractionalPower {
            base: a,
            exponent: b,
        })
    } else {
        Ok(a.powf(b))
    }
}

/// `a ** n` for an integer exponent.
#[inline]
pub(crate) fn powi(a: f64, n: i32) -> R {
    if a == 0.0 && n < 0 {
        Err(DomainError::ZeroToNegativePower(f64::from(n)))
    } else {
        Ok(a.powi(n))
    }
}

/// Fortran 77 SIGN: `|a|` when `b >= 0`, else `-|a|`.
#[inline]
pub(crate) fn sign(a: f64, b: f64) -> f64 {
    if b >= 0.0 { a.abs() } else { -a.abs() }
}

/// A one-argument function.
#[inline]
pub(crate) fn call1(func: Func, x: f64) -> R {
    Ok(match func {
        Func::Abs => x.abs(),
        Func::Acos | Func::Asin if !(-1.0..=1.0).contains(&x) => {
            return Err(DomainError::OutOfUnitRange {
                function: func.name(),
                arg: x,
            });
        }
        Func::Acos => x.acos(),
        Func::Asin => x.asin(),
        Func::Aint => x.trunc(),
        Func::Anint => x.round(),
        Func::Atan => x.atan(),
        Func::Cos => x.cos(),
        Func::Cosh => x.cosh(),
        Func::Exp => x.exp(),
        Func::Log | Func::Log10 if x <= 0.0 => {
            return Err(DomainError::LogOfNonPositive {
                function: func.name(),
                arg: x,
            });
        }
        Func::Log => x.ln(),
        Func::Log10 => x.log10(),
        Func::Sin => x.sin(),
        Func::Sinh => x.sinh(),
        Func::Sqrt if x < 0.0 => return Err(DomainError::SqrtOfNegative(x)),
        Func::Sqrt => x.sqrt(),
        Func::Tan => x.tan(),
        Func::Tanh => x.tanh(),
        _ => f64::NAN,
    })
}

/// A two-argument function.
#[inline]
pub(crate) fn call2(func: Func, a: f64, b: f64) -> R {
    Ok(match func {
        Func::Atan2 if a == 0.0 && b == 0.0 => return Err(DomainError::Atan2AtOrigin),
        Func::Atan2 => a.atan2(b),
        Func::Dim => {
            if a > b {
                a - b
            } else {
                0.0
            }
        }
        Func::Max => {
            if a >= b {
                a
            } else {
                b
            }
        }
        Func::Min => {
            if a <= b {
                a
            } else {
                b
            }
        }
        Func::Mod if b == 0.0 => return Err(DomainError::ModByZero),
        Func::Mod => a % b,
        Func::Sign => sign(a, b),
        _ => f64::NAN,
    })
}

/// The normalized position `D = (x - x0) / (x1 - x0)` of a step-like function, or
/// `Ok(None)` outside `(x0, x1)` with the end value to use.
#[inline]
fn step_position(func: Func, a: &[f64]) -> Result<Result<f64, f64>, DomainError> {
    let (x, x0, h0, x1, h1) = (a[0], a[1], a[2], a[3], a[4]);
    // NaN ends are rejected too.
    if x0 >= x1 || x0.is_nan() || x1.is_nan() {
        return Err(DomainError::EmptyStep {
            function: func.name(),
            x0,
            x1,
        });
    }
    if x <= x0 {
        Ok(Err(h0))
    } else if x >= x1 {
        Ok(Err(h1))
    } else {
        Ok(Ok((x - x0) / (x1 - x0)))
    }
}

/// Any function, with its arguments in order (IF takes `[e1, e2, e3, e4]`).
///
/// The caller guarantees the argument count is within the function's range.
pub(crate) fn call(func: Func, a: &[f64]) -> R {
    if a.len() < func.info().min_args {
        return Ok(f64::NAN);
    }
    match func {
        Func::Step | Func::Step5 | Func::Havsin => {
            let d = match step_position(func, a)? {
                Ok(d) => d,
                Err(end) => return Ok(end),
            };
            let (h0, h1) = (a[2], a[4]);
            Ok(match func {
                Func::Step => h0 + (h1 - h0) * d * d * (3.0 - 2.0 * d),
                Func::Step5 => h0 + (h1 - h0) * d * d * d * (10.0 - 15.0 * d + 6.0 * d * d),
                _ => {
                    (h0 + h1) / 2.0
                        + (h1 - h0) / 2.0
                            * (std::f64::consts::PI * d - std::f64::consts::FRAC_PI_2).sin()
                }
            })
        }
        Func::Shf => Ok(a[2] * (a[3] * (a[0] - a[1]) - a[4]).sin() + a[5]),
        Func::Poly => {
            let u = a[0] - a[1];
            Ok(a[2..].iter().rev().fold(0.0, |acc, &c| acc * u + c))
        }
        Func::Cheby => Ok(chebyshev(a[0] - a[1], &a[2..])),
        Func::Forcos | Func::Forsin => {
            let u = a[0] - a[1];
            let w = a[2];
            let mut sum = a[3];
            for (j, &c) in a[4..].iter().enumerate() {
                let arg = (j + 1) as f64 * w * u;
                sum += c * if func == Func::Forcos {
                    arg.cos()
                } else {
                    arg.sin()
                };
            }
            Ok(sum)
        }
        Func::If => Ok(if a[0] < 0.0 {
            a[1]
        } else if a[0] == 0.0 {
            a[2]
        } else {
            a[3]
        }),
        _ => match a {
            [x] => call1(func, *x),
            [x, y] => call2(func, *x, *y),
            _ => Ok(f64::NAN),
        },
    }
}

/// `sum c[j] * T_j(u)` by Clenshaw's recurrence.
fn chebyshev(u: f64, c: &[f64]) -> f64 {
    let Some((&c0, rest)) = c.split_first() else {
        return 0.0;
    };
    let (mut b1, mut b2) = (0.0, 0.0);
    for &ck in rest.iter().rev() {
        let b0 = ck + 2.0 * u * b1 - b2;
        b2 = b1;
        b1 = b0;
    }
    c0 + u * b1 - b2
}

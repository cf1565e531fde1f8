//! The ADAMS function-expression language (work in progress).

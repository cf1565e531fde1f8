//! Cost of evaluating a compiled drive expression: the paper's waist drive and its
//! first and second time derivatives (target: <= 50 ns per evaluation).
//! Run: `cargo bench -p pickarm-core --bench expr`.
use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use pickarm_core::expr::{DriveFunction, Expr, SplineTable, SplineTables};

const WAIST: &str = "180d*sin(75d*time - 90d) + 180d";

fn waist(c: &mut Criterion) {
    let expr = Expr::parse(WAIST).expect("waist drive parses");
    let drive = DriveFunction::new(&expr, SplineTables::empty()).expect("compiles");
    // Times sweep the 5 s simulation so the argument of sin is not constant.
    let times: Vec<f64> = (0..1024).map(|i| f64::from(i) * 5.0 / 1024.0).collect();
    let mut group = c.benchmark_group("waist drive");
    for (name, f) in [
        ("value", drive.value()),
        ("d1", drive.d1()),
        ("d2", drive.d2()),
    ] {
        group.bench_function(name, |b| {
            let mut i = 0;
            b.iter(|| {
                i = (i + 1) & 1023;
                f.eval(black_box(times[i]))
            })
        });
    }
    group.bench_function("value+d1+d2", |b| {
        let mut i = 0;
        b.iter(|| {
            i = (i + 1) & 1023;
            drive.eval(black_box(times[i]))
        })
    });
    group.bench_function("parse+compile", |b| {
        b.iter(|| {
            let e = Expr::parse(black_box(WAIST)).expect("parses");
            e.compile(SplineTables::empty()).map(|c| c.len())
        })
    });
    group.finish();
}

fn spline(c: &mut Criterion) {
    let x: Vec<f64> = (0..50).map(f64::from).collect();
    let y: Vec<f64> = x.iter().map(|v| (v * 0.3).sin()).collect();
    let mut tables = SplineTables::new();
    tables.insert("cam", SplineTable::new(x, y).expect("valid table"));
    let expr = Expr::parse("80d*akispl(10*time, 0, cam)").expect("parses");
    let f = expr.compile(&tables).expect("compiles");
    c.bench_function("akispl over 50 points", |b| {
        let mut t = 0.0;
        b.iter(|| {
            t = if t > 5.0 { 0.0 } else { t + 0.001 };
            f.eval(black_box(t))
        })
    });
}

criterion_group!(benches, waist, spline);
criterion_main!(benches);

//! Benchmark (not a test): the PI4 inputs of `examples/pi4.toml` (12 DB elements, 5 Lobatto
//! points, displacement control to 50 mm in 100 steps), run several times; prints the median
//! wall time, the total Newton iterations and the time per iteration, and the work counted by
//! the run (assemblies, factorisations, solves).
//!
//! Run: `cargo run --release -p slipbeam-core --example bench_pi4 [MODEL.toml] [REPEATS]`

use slipbeam_core::spec::ModelSpec;
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let path = args
        .get(1)
        .cloned()
        .unwrap_or_else(|| concat!(env!("CARGO_MANIFEST_DIR"), "/../../python/slipbeam/examples/pi4.toml").into());
    let repeats: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(11);
    let text = match std::fs::read_to_string(&path) {
        Ok(t) => t,
        Err(e) => {
            eprintln!("error: cannot read {path}: {e}");
            std::process::exit(4);
        }
    };
    let spec = match ModelSpec::from_toml(&text) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("error: {path}: {e}");
            std::process::exit(3);
        }
    };
    let mut times = Vec::with_capacity(repeats);
    let mut iterations = 0;
    let mut steps = 0;
    let mut peak = 0.0_f64;
    let mut work = slipbeam_core::solver::Work::default();
    let mut uzawa = 0;
    for _ in 0..repeats {
        let t0 = Instant::now();
        let r = match slipbeam_core::run(&spec) {
            Ok(r) => r,
            Err(e) => {
                eprintln!("error: {e}");
                std::process::exit(3);
            }
        };
        times.push(t0.elapsed().as_secs_f64());
        iterations = r.steps.iter().map(|s| s.newton.iterations).sum::<usize>();
        steps = r.steps.len();
        work = r.work;
        uzawa = r.steps.iter().map(|s| s.newton.uzawa).sum::<usize>();
        peak = r.steps.iter().map(|s| s.load_factor).fold(0.0, f64::max);
    }
    times.sort_by(f64::total_cmp);
    let median = times[times.len() / 2];
    println!("model: {path}");
    println!("repeats: {repeats}, steps: {steps}, peak load: {:.1} kN", peak / 1e3);
    println!(
        "median wall time: {:.1} ms (min {:.1}, max {:.1})",
        median * 1e3,
        times[0] * 1e3,
        times[times.len() - 1] * 1e3
    );
    println!(
        "Newton iterations of the stored steps: {iterations}, time per iteration: {:.3} ms",
        median * 1e3 / iterations.max(1) as f64
    );
    println!(
        "work in all (discarded attempts included): {} assemblies, {} factorisations, {} solves; \
         {uzawa} Uzawa updates in the stored steps; {:.1} µs per assembly",
        work.assemblies,
        work.factorisations,
        work.solves,
        median * 1e6 / work.assemblies.max(1) as f64
    );
}

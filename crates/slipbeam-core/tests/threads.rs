//! Goal: the results do not depend on the number of threads.
//! Model: `examples/pi4.toml` on 96 elements (more than `PARALLEL_FROM`, so that 2 and 4 threads
//! evaluate the elements in parallel while 1 thread runs the serial loop), quadratic axial
//! field, displacement control to 25 mm in 25 steps: fibre yielding and cracking, smeared
//! connectors, contact with Uzawa updates.
//! Reference: the run on one thread (the serial assembly).
//! Tolerance: none — every stored number bit for bit.

use slipbeam_core::solver::internals::PARALLEL_FROM;
use slipbeam_core::spec::ModelSpec;
use slipbeam_core::Results;

const ELEMENTS: usize = 96;

fn run_on(threads: usize) -> Results {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../python/slipbeam/examples/pi4.toml"
    ))
    .expect("example")
    .replace("elements_per_span = 12", &format!("elements_per_span = {ELEMENTS}"))
    .replace("axial = \"linear\"", "axial = \"quadratic\"")
    .replace("target = -50.0", "target = -25.0")
    .replace("steps = 100", "steps = 25");
    let spec = ModelSpec::from_toml(&text).expect("valid");
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("a thread pool");
    pool.install(|| slipbeam_core::run(&spec).expect("runs"))
}

/// Every stored number of every step, as bits.
fn bits(r: &Results) -> Vec<u64> {
    let mut out = Vec::new();
    for s in &r.steps {
        out.push(s.load_factor.to_bits());
        out.extend(s.newton.residuals.iter().map(|v| v.to_bits()));
        for n in &s.nodes {
            out.extend([n.u_a, n.v_a, n.theta_a, n.u_b, n.v_b, n.theta_b, n.slip, n.gap].map(f64::to_bits));
        }
        out.extend(s.reactions.iter().map(|v| v.to_bits()));
        for f in [&s.fibers_a, &s.fibers_b] {
            out.extend(f.strain.iter().chain(&f.stress).map(|v| v.to_bits()));
        }
        out.extend(s.contact.iter().flat_map(|c| [c.gap, c.force]).map(f64::to_bits));
        out.extend(s.bubbles.iter().flatten().map(|v| v.to_bits()));
        out.push(s.max_penetration.to_bits());
    }
    out
}

#[test]
#[cfg_attr(debug_assertions, ignore = "a 96-element nonlinear run: use --release")]
fn results_are_bit_identical_on_1_2_and_4_threads() {
    const { assert!(ELEMENTS >= PARALLEL_FROM) };
    let serial = run_on(1);
    assert!(serial.stopped.is_none(), "{:?}", serial.stopped);
    assert!(serial.steps.len() >= 25);
    let reference = bits(&serial);
    for threads in [2, 4] {
        let r = run_on(threads);
        assert_eq!(r.steps.len(), serial.steps.len(), "{threads} threads");
        assert_eq!(r.work, serial.work, "{threads} threads");
        assert!(
            bits(&r) == reference,
            "{threads} threads: the results differ from one thread's"
        );
    }
}

//! Goal: the line search of the Newton solver (Crisfield's, `analysis.newton.line_search = true`;
//! off by default) changes nothing where Newton converges without overshooting, and saves
//! increment cuts and assemblies on a path where concrete crushes (measured: 2155 → 1790
//! assemblies; on other crushing paths it can cost more, docs/model-file.md).
//! Models: `examples/pi4.toml` (DB element, 12 elements: hardening to 50 mm, no correction
//! overshoots) and the same beam with the locking-free quadratic element on 48 elements
//! (crushing at mid-span from about 42 mm; the increments are cut there).
//! References: the same model with `line_search = false` — bit for bit on the hardening path;
//! on the crushing path the same peak and end load (both runs are converged equilibria; the
//! paths differ only in how the increments were cut).
//! Tolerances: none (hardening); 0.1 % on the peak and end loads (crushing).

use slipbeam_core::spec::ModelSpec;
use slipbeam_core::Results;

fn run(text: &str, line_search: bool) -> Results {
    let mut spec = ModelSpec::from_toml(text).expect("valid");
    match &mut spec.analysis {
        slipbeam_core::spec::AnalysisSpec::DisplacementControl(d) => d.newton.line_search = line_search,
        other => panic!("displacement control expected, got {other:?}"),
    }
    slipbeam_core::run(&spec).expect("runs")
}

fn pi4() -> String {
    std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../python/slipbeam/examples/pi4.toml"
    ))
    .expect("examples/pi4.toml")
}

fn peak(r: &Results) -> f64 {
    r.steps.iter().map(|s| s.load_factor).fold(f64::MIN, f64::max)
}

#[test]
fn the_line_search_leaves_a_hardening_path_unchanged() {
    let (on, off) = (run(&pi4(), true), run(&pi4(), false));
    assert!(on.stopped.is_none() && off.stopped.is_none());
    assert_eq!(on.steps.iter().map(|s| s.newton.line_searches).sum::<usize>(), 0);
    assert_eq!(
        on.steps, off.steps,
        "the path with the line search differs from the one without"
    );
    assert_eq!(on.work, off.work);
}

#[test]
fn the_line_search_saves_cuts_where_concrete_crushes() {
    let text = pi4()
        .replace("axial = \"linear\"", "axial = \"quadratic\" #")
        .replace("elements_per_span = 12", "elements_per_span = 48");
    let (on, off) = (run(&text, true), run(&text, false));
    assert!(on.stopped.is_none() && off.stopped.is_none(), "both reach 50 mm");
    let cuts = |r: &Results| r.steps.iter().map(|s| s.newton.cuts).sum::<u32>();
    let searches: usize = on.steps.iter().map(|s| s.newton.line_searches).sum();
    assert!(searches > 0, "no correction was shortened");
    assert!(
        cuts(&on) < cuts(&off),
        "cuts: {} with the line search, {} without",
        cuts(&on),
        cuts(&off)
    );
    assert!(
        (on.work.assemblies as f64) <= 0.9 * off.work.assemblies as f64,
        "assemblies: {} with the line search, {} without",
        on.work.assemblies,
        off.work.assemblies
    );
    let (p_on, p_off) = (peak(&on), peak(&off));
    assert!((p_on - p_off).abs() <= 1e-3 * p_off, "peak {p_on} vs {p_off} N");
    let (e_on, e_off) = (
        on.steps.last().expect("steps").load_factor,
        off.steps.last().expect("steps").load_factor,
    );
    assert!(
        (e_on - e_off).abs() <= 1e-3 * e_off.abs(),
        "end load {e_on} vs {e_off} N"
    );
    // the path really crushes: the load falls from its peak by more than 1 %
    assert!(
        e_on < 0.99 * p_on,
        "end {e_on} against peak {p_on}: no softening to test"
    );
}

//! Goal: a stage's time steps are well formed whatever happens to them. Model:
//! examples/unshored_50_years.toml. (1) When a time step fails and is halved, the stage still
//! ends at its duration, every stored step a later time than the one before, or it stops saying
//! why (reference: the definition of the time steps, not a computed value). (2) A duration of
//! 0.1 day or less is one time step, whatever `time_steps` says: the age-adjusted method then
//! gives the same state with 1 and with 20 steps (bit for bit), and step by step likewise.

use slipbeam_core::spec::ModelSpec;
use slipbeam_core::Results;

fn example() -> String {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../python/slipbeam/examples/unshored_50_years.toml"
    );
    std::fs::read_to_string(path).expect("the example")
}

fn run(text: &str) -> Results {
    let spec = ModelSpec::from_toml(text).expect("valid model");
    slipbeam_core::run(&spec).expect("model builds")
}

#[test]
fn halved_time_steps_still_reach_the_duration() {
    // two Newton iterations per step: the steps with contact or larger changes need halving
    let text = example().replace(
        "time_steps = 30\n",
        "time_steps = 30\nanalysis = { type = \"load_control\", newton = { max_iterations = 2 } }\n",
    );
    let r = run(&text);
    let last = r.stages.len() - 1;
    let steps: Vec<f64> = r.steps[r.stages[last].steps.clone()]
        .iter()
        .map(|s| s.time.expect("a time"))
        .collect();
    let cut = r.steps[r.stages[last].steps.clone()]
        .iter()
        .filter(|s| s.newton.cuts > 0)
        .count();
    println!("{} time steps ({cut} after a cut), ended: {}", steps.len(), r.ended);
    assert!(steps.windows(2).all(|w| w[1] > w[0]), "times not increasing: {steps:?}");
    assert!(steps.len() < 400, "{} steps", steps.len());
    match &r.stopped {
        None => assert!((steps[steps.len() - 1] - (28.0 + 18262.5)).abs() < 1e-9),
        Some(e) => assert!(e.to_string().contains("cut"), "{e}"),
    }
    assert!(cut > 0, "no step was halved: the test does not test halving");
}

#[test]
fn a_stage_of_a_tenth_of_a_day_is_one_time_step() {
    for method in ["", "method = \"age_adjusted\"\n"] {
        let text = example().replace("age = 0.0\n", &format!("age = 0.0\n{method}"));
        let one = run(&text.replace("duration = 18262.5\ntime_steps = 30", "duration = 0.05\ntime_steps = 1"));
        let twenty = run(&text.replace(
            "duration = 18262.5\ntime_steps = 30",
            "duration = 0.05\ntime_steps = 20",
        ));
        assert!(one.stopped.is_none() && twenty.stopped.is_none());
        assert_eq!(one.steps.len(), twenty.steps.len(), "{method}");
        let (a, b) = (one.steps.last().expect("steps"), twenty.steps.last().expect("steps"));
        assert_eq!(format!("{:?}", a.nodes), format!("{:?}", b.nodes), "{method}");
        assert_eq!(a.time, Some(28.05));
    }
}

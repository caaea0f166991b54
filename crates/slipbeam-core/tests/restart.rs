//! Goal: a staged run saved at the end of a stage and continued later gives exactly what the
//! uninterrupted run gives. Model: examples/unshored_50_years.toml (fibre sections, stud
//! connection with contact, the slab joined in stage 3, creep and shrinkage over 50 years in
//! stage 4), checkpoints after stage 1 (the slab absent), 2 (a stage of time) and 3 (the
//! composite beam loaded), each written to bytes, read back and continued.
//! Reference: the uninterrupted run of the same model; bit for bit (every number of every later
//! step compared through its shortest round-trip text, which differs when any bit does).
//! Also: a continued run with other later stages (another duration) equals the uninterrupted
//! run of that model; a model that differs before the checkpoint, whose later stages change what
//! the earlier ones were (a part activated later that was present), or whose later stages change
//! the mesh, is refused naming the field; a damaged, extended or foreign file is refused.

use slipbeam_core::solver::{Checkpoint, Flow};
use slipbeam_core::spec::ModelSpec;
use slipbeam_core::{resume, run_saving, Results};

fn spec(text: &str) -> ModelSpec {
    ModelSpec::from_toml(text).expect("valid model")
}

fn example() -> String {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../python/slipbeam/examples/unshored_50_years.toml"
    );
    std::fs::read_to_string(path).expect("the example")
}

fn go(_: &slipbeam_core::solver::Progress) -> Flow {
    Flow::Continue
}

/// Every step of `part` against the steps of `full` from `offset`, but the stage index (a
/// continued run counts its own stages).
fn same_steps(full: &Results, offset: usize, part: &Results) {
    assert_eq!(full.steps.len(), offset + part.steps.len(), "step counts");
    for (i, p) in part.steps.iter().enumerate() {
        let mut f = full.steps[offset + i].clone();
        f.stage = p.stage;
        assert_eq!(format!("{f:?}"), format!("{p:?}"), "step {} differs", offset + i + 1);
    }
}

#[test]
fn a_continued_run_equals_the_uninterrupted_one_bit_for_bit() {
    let s = spec(&example());
    let full = slipbeam_core::run(&s).expect("runs");
    assert!(full.stopped.is_none());
    for k in 0..3 {
        let (saving, cp) = run_saving(&s, k, &mut go).expect("runs");
        // saving does not change the run
        same_steps(&full, 0, &saving);
        let cp = cp.expect("a checkpoint");
        assert_eq!(cp.stage, k);
        let bytes = cp.to_bytes().expect("encodes");
        let read = Checkpoint::from_bytes(&bytes).expect("reads back");
        let continued = resume(&read, None, &mut go).expect("continues");
        assert!(continued.stopped.is_none(), "{:?}", continued.stopped);
        assert_eq!(continued.stages.len(), 4 - (k + 1));
        same_steps(&full, cp.steps, &continued);
        println!(
            "checkpoint after stage {}: {} bytes, {} steps continued",
            k + 1,
            bytes.len(),
            continued.steps.len()
        );
    }
}

#[test]
fn a_continued_run_may_change_the_later_stages_only() {
    let text = example();
    let s = spec(&text);
    let (_, cp) = run_saving(&s, 2, &mut go).expect("runs");
    let cp = cp.expect("a checkpoint");
    // 10 years instead of 50: as the uninterrupted run of that model
    let ten = spec(&text.replace("duration = 18262.5", "duration = 3652.5"));
    let full = slipbeam_core::run(&ten).expect("runs");
    let continued = resume(&cp, Some(&ten), &mut go).expect("continues");
    same_steps(&full, cp.steps, &continued);
    // a change before the checkpoint
    let other = spec(&text.replace("qy = -8.0", "qy = -9.0"));
    let e = resume(&cp, Some(&other), &mut go).expect_err("refused");
    assert!(
        e.to_string()
            .contains("stages: the model differs from the checkpoint's up to its stage 2"),
        "{e}"
    );
    // a later load off the mesh's nodes
    let off = spec(&format!(
        "{text}\n[[stages]]\nname = \"point\"\nloads = [{{ type = \"point\", x = 1234.5, fy = -1000.0 }}]\n"
    ));
    let e = resume(&cp, Some(&off), &mut go).expect_err("refused");
    assert!(
        e.to_string().contains("stages: the later stages change the mesh"),
        "{e}"
    );
    // the later stages may not change what the first ones were: here the slab and the studs
    // were there from the start, and the example activates them in stage 3
    // (both a day old at the start: the slab present from the start must be)
    let day_old = text.replace("age = 0.0", "age = 1.0");
    let present = spec(&day_old.replace("activate = [\"slab\", \"connection\"]\n", ""));
    let (_, early) = run_saving(&present, 1, &mut go).expect("runs");
    let e = resume(&early.expect("a checkpoint"), Some(&spec(&day_old)), &mut go).expect_err("refused");
    assert!(
        e.to_string()
            .contains("the later stages change what the stages up to the checkpoint's stage 1"),
        "{e}"
    );
    // nothing after the checkpoint's stage
    let (_, last) = run_saving(&s, 3, &mut go).expect("runs");
    let e = resume(&last.expect("a checkpoint"), None, &mut go).expect_err("refused");
    assert!(e.to_string().contains("no stage after the checkpoint's stage 3"), "{e}");
    // save_after beyond the stages
    let e = run_saving(&s, 4, &mut go).expect_err("refused");
    assert!(
        e.to_string()
            .contains("save_after: must name one of the model's 4 stages (0 to 3), got 4"),
        "{e}"
    );
}

#[test]
fn a_damaged_or_foreign_checkpoint_is_refused() {
    let s = spec(&example());
    let (_, cp) = run_saving(&s, 0, &mut go).expect("runs");
    let bytes = cp.expect("a checkpoint").to_bytes().expect("encodes");
    let e = Checkpoint::from_bytes(b"title = \"a model file\"").expect_err("refused");
    assert!(e.to_string().contains("not a slipbeam checkpoint"), "{e}");
    let mut longer = bytes.clone();
    longer.push(0);
    let e = Checkpoint::from_bytes(&longer).expect_err("refused");
    assert!(e.to_string().contains("1 bytes follow the checkpoint"), "{e}");
    let e = Checkpoint::from_bytes(&bytes[..bytes.len() / 2]).expect_err("refused");
    assert!(
        e.to_string().contains("not a slipbeam checkpoint, or a damaged one"),
        "{e}"
    );
    let header = slipbeam_core::solver::checkpoint::MAGIC.len();
    let mut other = bytes[..header].to_vec();
    other.extend(b"0.0.1\n");
    other.extend(&bytes[header + env!("CARGO_PKG_VERSION").len() + 1..]);
    let e = Checkpoint::from_bytes(&other).expect_err("refused");
    assert!(e.to_string().contains("written by slipbeam 0.0.1"), "{e}");
}

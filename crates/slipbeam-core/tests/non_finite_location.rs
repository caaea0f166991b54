//! Issue 9: a NaN in a material state is reported with the fibre, its height, its law and its
//! position. No valid input is known to produce one (the known case, an infinite initial slope,
//! is refused by validation), so the state is driven to NaN by a NaN displacement.

mod common;

use slipbeam_core::element::Transform;
use slipbeam_core::solver::internals::Structure;
use slipbeam_core::spec::ModelSpec;
use slipbeam_core::Model;

#[test]
fn a_nan_fibre_stress_is_located_by_layer_height_law_and_position() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../python/slipbeam/examples/pi4.toml"
    ))
    .expect("examples/pi4.toml");
    let spec = ModelSpec::from_toml(&text).expect("valid model");
    let model = Model::from_spec(&spec).expect("model builds");
    let mut st = Structure::new(&model, Transform::Linear).expect("system");
    let mut u = vec![0.0; model.n_dofs()];
    let mut f = vec![0.0; model.n_dofs()];
    st.assemble(&u, &mut f, true).expect("virgin state");
    assert_eq!(st.locate_non_finite(), None);
    // u_a of node 0 (x = 0) NaN: the steel strain of element 0 becomes NaN (counted from 0)
    u[0] = f64::NAN;
    let _ = st.assemble(&u, &mut f, true);
    let message = st.locate_non_finite().expect("a NaN somewhere");
    assert!(
        message.starts_with("the stress of the steel fibre at y = ")
            && message.contains("bilinear (elastic–plastic) steel law"),
        "{message}"
    );
    assert!(message.contains("(element 0, point 0)"), "{message}");
}

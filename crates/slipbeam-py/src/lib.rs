//! Python binding `slipbeam._core`: conversions between the Rust core and Python (JSON text for
//! specs, numpy arrays for results) and the mapping of errors to exceptions. No physics here.

use numpy::{PyArray1, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray2};
use pyo3::create_exception;
use pyo3::exceptions::{PyException, PyKeyboardInterrupt};
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict, PyList};
use slipbeam_core::element::fields::{FIELDS, N_FIELDS};
use slipbeam_core::element::{ElementGeometry, Transform};
use slipbeam_core::results::{element_fields, NodeResult, POINT_FIELDS};
use slipbeam_core::solver::Flow;
use slipbeam_core::spec::{FieldTable, ModelSpec};
use slipbeam_core::{Model, ModelError as CoreModelError, Results};
use std::panic::{catch_unwind, AssertUnwindSafe};

create_exception!(_core, SlipbeamError, PyException, "Base class of slipbeam errors.");
create_exception!(
    _core,
    ModelError,
    SlipbeamError,
    "The model description is invalid; `issues` lists (path, message) pairs."
);
create_exception!(
    _core,
    InternalError,
    SlipbeamError,
    "A bug in slipbeam (please report it)."
);

fn model_error(py: Python<'_>, e: CoreModelError) -> PyErr {
    let err = ModelError::new_err(e.to_string());
    let issues: Vec<(String, String)> = match &e {
        CoreModelError::Invalid { issues } => issues.iter().map(|i| (i.path.clone(), i.message.clone())).collect(),
        other => vec![(String::new(), other.to_string())],
    };
    if let Ok(list) = PyList::new(py, issues) {
        let _ = err.value(py).setattr("issues", list);
    }
    err
}

thread_local! {
    /// Where the last panic on this thread happened (set by the panic hook of the module).
    static PANIC_AT: std::cell::RefCell<String> = const { std::cell::RefCell::new(String::new()) };
}

/// Replaces the default panic hook (which prints a message and a backtrace to stderr) by one that
/// only records where the panic happened: `guarded` reports it in the `InternalError`.
fn quiet_panics() {
    std::panic::set_hook(Box::new(|info| {
        let at = info
            .location()
            .map(|l| format!(" at {}:{}", l.file(), l.line()))
            .unwrap_or_default();
        PANIC_AT.with(|p| *p.borrow_mut() = at);
    }));
}

/// Runs `f` and turns a panic into `InternalError` so that no Rust panic reaches Python.
fn guarded<T>(what: &str, f: impl FnOnce() -> T) -> PyResult<T> {
    catch_unwind(AssertUnwindSafe(f)).map_err(|p| {
        let detail = p
            .downcast_ref::<String>()
            .cloned()
            .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
            .unwrap_or_default();
        let at = PANIC_AT.with(|p| std::mem::take(&mut *p.borrow_mut()));
        InternalError::new_err(format!("internal error in {what}: {detail}{at}"))
    })
}

fn parse(py: Python<'_>, spec_json: &str) -> PyResult<ModelSpec> {
    guarded("parse", || ModelSpec::from_json(spec_json))?.map_err(|e| model_error(py, e))
}

/// Parses TOML text into the normalised spec as JSON text (defaults filled in).
#[pyfunction]
fn toml_to_json(py: Python<'_>, text: &str) -> PyResult<String> {
    let spec = guarded("parse", || ModelSpec::from_toml(text))?.map_err(|e| model_error(py, e))?;
    Ok(spec.to_json())
}

/// Validates and normalises JSON spec text (defaults filled in).
#[pyfunction]
fn normalize_json(py: Python<'_>, spec_json: &str) -> PyResult<String> {
    Ok(parse(py, spec_json)?.to_json())
}

/// Writes a spec (JSON text) as TOML text.
#[pyfunction]
fn json_to_toml(py: Python<'_>, spec_json: &str) -> PyResult<String> {
    let spec = parse(py, spec_json)?;
    spec.to_toml()
        .map_err(|m| InternalError::new_err(format!("cannot write TOML: {m}")))
}

/// The JSON Schema of the model file.
#[pyfunction]
fn schema() -> String {
    ModelSpec::json_schema()
}

/// Validates and meshes a model; returns a summary dict (nodes, elements, equations).
#[pyfunction]
fn check<'py>(py: Python<'py>, spec_json: &str) -> PyResult<Bound<'py, PyDict>> {
    let spec = parse(py, spec_json)?;
    let model = guarded("model building", || Model::from_spec(&spec))?.map_err(|e| model_error(py, e))?;
    let d = PyDict::new(py);
    d.set_item("nodes", model.mesh.nodes.len())?;
    d.set_item("elements", model.mesh.elements.len())?;
    d.set_item("dofs", model.n_dofs())?;
    d.set_item("restrained", model.restrained.len())?;
    d.set_item("length", model.length())?;
    // an upper bound of the stored results [bytes]: every step the analysis may store
    d.set_item("result_bytes", model.stored_steps() * model.result_bytes_per_step())?;
    d.set_item("notes", PyList::new(py, &model.notes)?)?;
    let stages: Vec<&str> = model
        .staging
        .iter()
        .flat_map(|s| s.stages.iter().map(|p| p.name.as_str()))
        .collect();
    d.set_item("stages", PyList::new(py, stages)?)?;
    Ok(d)
}

/// Positions closer than this are the same point on a beam of `length` [mm]: the tolerance of
/// the core's check that loads, supports and control points lie on the beam, for the lookups of
/// `slipbeam.results` to use the same one.
#[pyfunction]
fn position_tolerance(length: f64) -> f64 {
    slipbeam_core::model::position_tolerance(length)
}

/// Runs a model; returns the results as a dict of numpy arrays (see `slipbeam.results`).
///
/// `progress`, if given, is called after every converged increment as
/// `progress(step, load_factor, iterations, fraction)`. At every step boundary pending signals
/// are checked: a Ctrl-C (KeyboardInterrupt, raised by the handler or by `progress`) stops the
/// analysis there and the converged steps come back with `interrupted = True`. Any other
/// exception raised by `progress` stops the analysis and is re-raised.
#[pyfunction]
#[pyo3(signature = (spec_json, progress = None, save_after = None))]
fn run<'py>(
    py: Python<'py>,
    spec_json: &str,
    progress: Option<Bound<'py, PyAny>>,
    save_after: Option<usize>,
) -> PyResult<Bound<'py, PyDict>> {
    let spec = parse(py, spec_json)?;
    let ((results, checkpoint), interrupted) = observed(py, progress, |observer| match save_after {
        Some(k) => slipbeam_core::run_saving(&spec, k, observer),
        None => slipbeam_core::run_observed(&spec, observer).map(|r| (r, None)),
    })?;
    let d = results_dict(py, &results)?;
    d.set_item("interrupted", interrupted)?;
    let bytes = checkpoint.map(|c| c.to_bytes()).transpose().map_err(|e| {
        model_error(
            py,
            slipbeam_core::ModelError::Invalid {
                issues: vec![slipbeam_core::Issue::new("checkpoint", e.to_string())],
            },
        )
    })?;
    d.set_item("checkpoint", bytes.map(|b| PyBytes::new(py, &b)))?;
    Ok(d)
}

/// Continues the checkpoint `checkpoint` (the bytes of its file) with the stages after its
/// stage: of its own model, or of the model `spec_json` (the same up to that stage, on the same
/// mesh). `progress` as for [`run`].
#[pyfunction]
#[pyo3(signature = (checkpoint, spec_json = None, progress = None))]
fn resume<'py>(
    py: Python<'py>,
    checkpoint: &[u8],
    spec_json: Option<&str>,
    progress: Option<Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let cp = slipbeam_core::solver::Checkpoint::from_bytes(checkpoint).map_err(|e| {
        model_error(
            py,
            slipbeam_core::ModelError::Invalid {
                issues: vec![slipbeam_core::Issue::new("checkpoint", e.to_string())],
            },
        )
    })?;
    let spec = spec_json.map(|s| parse(py, s)).transpose()?;
    let (results, interrupted) = observed(py, progress, |observer| {
        slipbeam_core::resume(&cp, spec.as_ref(), observer)
    })?;
    let d = results_dict(py, &results)?;
    d.set_item("interrupted", interrupted)?;
    d.set_item("spec", &cp.spec)?;
    d.set_item("after_stage", cp.stage)?;
    Ok(d)
}

/// Runs `analysis` without the GIL with an observer that calls `progress(step, load_factor,
/// iterations, fraction)` after every converged increment and stops at a step boundary on
/// Ctrl-C; returns what it returns and whether it was interrupted. Any other exception raised
/// by `progress` stops the analysis and is re-raised.
fn observed<'py, T: Send>(
    py: Python<'py>,
    progress: Option<Bound<'py, PyAny>>,
    analysis: impl FnOnce(&mut dyn FnMut(&slipbeam_core::solver::Progress) -> Flow) -> Result<T, slipbeam_core::ModelError>
        + Send,
) -> PyResult<(T, bool)> {
    let callback: Option<Py<PyAny>> = progress.map(Bound::unbind);
    let mut interrupted = false;
    let mut raised: Option<PyErr> = None;
    let results = py.detach(|| {
        guarded("analysis", || {
            analysis(&mut |p| {
                Python::attach(|py| {
                    let outcome = py.check_signals().and_then(|()| match &callback {
                        Some(cb) if p.converged => cb
                            .call1(py, (p.step, p.load_factor, p.iterations, p.fraction))
                            .map(drop),
                        _ => Ok(()),
                    });
                    match outcome {
                        Ok(()) => Flow::Continue,
                        Err(e) => {
                            if e.is_instance_of::<PyKeyboardInterrupt>(py) {
                                interrupted = true;
                            } else {
                                raised = Some(e);
                            }
                            Flow::Stop
                        }
                    }
                })
            })
        })
    })?;
    // A signal that arrived after the last check is taken now, before anything calls into
    // Python again (building the numpy arrays would otherwise fail inside numpy's import).
    if let Err(e) = py.check_signals() {
        if e.is_instance_of::<PyKeyboardInterrupt>(py) {
            interrupted = true;
        } else {
            raised.get_or_insert(e);
        }
    }
    let results = results.map_err(|e| model_error(py, e))?;
    if let Some(e) = raised {
        return Err(e);
    }
    Ok((results, interrupted))
}

/// Columns of the connector table (statuses as codes of `slipbeam.results.STATUS_NAMES`).
const CONNECTOR_COLUMNS: [&str; 8] = [
    "x",
    "slip",
    "gap",
    "shear",
    "normal",
    "element",
    "shear_status",
    "uplift_status",
];
/// Columns of the contact table.
const CONTACT_COLUMNS: [&str; 5] = ["x", "gap", "force", "weight", "element"];

/// Names of the columns of the results tables: `nodes` (the element fields), `points`,
/// `connectors`, `contact`.
#[pyfunction]
fn columns(py: Python<'_>) -> PyResult<Bound<'_, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("nodes", PyList::new(py, FIELDS)?)?;
    d.set_item("points", PyList::new(py, POINT_FIELDS)?)?;
    d.set_item("connectors", PyList::new(py, CONNECTOR_COLUMNS)?)?;
    d.set_item("contact", PyList::new(py, CONTACT_COLUMNS)?)?;
    Ok(d)
}

/// The element fields (columns `columns()["nodes"]`) at positions ξ ∈ [0, 1] of elements
/// `element`, by the element's own interpolation (`slipbeam_core::element::fields`), for one
/// step: `geometry` (n_el × 4: x_start, length, h_a, h_b [mm]), `elements` (n_el × 2 node
/// indices), `nodes` (n_nodes × 8, the step's nodal table), `bubbles` (n_el × 2).
#[pyfunction]
#[allow(clippy::too_many_arguments)]
fn fields_at<'py>(
    py: Python<'py>,
    kinematics: &str,
    layer_distance: f64,
    geometry: PyReadonlyArray2<'py, f64>,
    elements: PyReadonlyArray2<'py, f64>,
    nodes: PyReadonlyArray2<'py, f64>,
    bubbles: PyReadonlyArray2<'py, f64>,
    element: PyReadonlyArray1<'py, f64>,
    xi: PyReadonlyArray1<'py, f64>,
) -> PyResult<Bound<'py, PyAny>> {
    let transform = match kinematics {
        "linear" => Transform::Linear,
        "corotational" => Transform::Corotational { d: layer_distance },
        other => return Err(InternalError::new_err(format!("unknown kinematics {other:?}"))),
    };
    let (geometry, elements, nodes, bubbles) = (
        geometry.as_array(),
        elements.as_array(),
        nodes.as_array(),
        bubbles.as_array(),
    );
    let (element, xi) = (element.as_array(), xi.as_array());
    let (n_el, n_nodes) = (elements.nrows(), nodes.nrows());
    let shapes_ok = geometry.shape() == [n_el, 4]
        && elements.ncols() == 2
        && nodes.ncols() == N_FIELDS
        && bubbles.shape() == [n_el, 2]
        && element.len() == xi.len();
    if !shapes_ok {
        return Err(InternalError::new_err("fields_at: inconsistent array shapes"));
    }
    let node = |k: f64| -> PyResult<NodeResult> {
        let k = k as usize;
        if k >= n_nodes {
            return Err(InternalError::new_err(format!("fields_at: node {k} out of range")));
        }
        let row: [f64; N_FIELDS] = std::array::from_fn(|c| nodes[[k, c]]);
        Ok(NodeResult::from_values(&row))
    };
    let mut out = Vec::with_capacity(N_FIELDS * xi.len());
    for (&e, &x) in element.iter().zip(xi.iter()) {
        let e = e as usize;
        if e >= n_el {
            return Err(InternalError::new_err(format!("fields_at: element {e} out of range")));
        }
        let g = ElementGeometry {
            x_start: geometry[[e, 0]],
            length: geometry[[e, 1]],
            h_a: geometry[[e, 2]],
            h_b: geometry[[e, 3]],
        };
        let (ni, nj) = (node(elements[[e, 0]])?, node(elements[[e, 1]])?);
        out.extend(element_fields(
            &transform,
            &g,
            [&ni, &nj],
            [bubbles[[e, 0]], bubbles[[e, 1]]],
            x,
        ));
    }
    array2(py, out, xi.len(), N_FIELDS)
}

fn array2<'py>(py: Python<'py>, flat: Vec<f64>, rows: usize, cols: usize) -> PyResult<Bound<'py, PyAny>> {
    Ok(PyArray1::from_vec(py, flat).reshape([rows, cols])?.into_any())
}

fn array3<'py>(py: Python<'py>, flat: Vec<f64>, a: usize, b: usize, c: usize) -> PyResult<Bound<'py, PyAny>> {
    Ok(PyArray1::from_vec(py, flat).reshape([a, b, c])?.into_any())
}

fn results_dict<'py>(py: Python<'py>, r: &Results) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let (ns, nn) = (r.steps.len(), r.node_x.len());
    // the field tables: only the steps that keep them (`[output]`), rows `field_steps`
    let kept: Vec<&slipbeam_core::results::StepResult> = r.steps.iter().filter(|s| s.fields).collect();
    let nk = kept.len();
    let field_steps: Vec<f64> = r.field_steps().into_iter().map(|k| k as f64).collect();
    d.set_item("field_steps", PyArray1::from_vec(py, field_steps))?;
    d.set_item("tables", PyList::new(py, r.output.tables().iter().map(|t| t.name()))?)?;
    d.set_item("every", r.output.every)?;
    let np = r.point_positions.len();
    d.set_item("title", &r.title)?;
    d.set_item("notes", PyList::new(py, &r.notes)?)?;
    d.set_item("node_x", PyArray1::from_vec(py, r.node_x.clone()))?;
    let conn: Vec<f64> = r.elements.iter().flat_map(|e| [e[0] as f64, e[1] as f64]).collect();
    d.set_item("elements", array2(py, conn, r.elements.len(), 2)?)?;
    let restraints = PyList::empty(py);
    for res in &r.restraints {
        let item = PyDict::new(py);
        item.set_item("node", res.node)?;
        item.set_item("x", res.x)?;
        item.set_item("layer", format!("{:?}", res.layer).to_lowercase())?;
        item.set_item("dof", format!("{:?}", res.dof).to_lowercase())?;
        restraints.append(item)?;
    }
    d.set_item("restraints", restraints)?;
    d.set_item(
        "load_factor",
        PyArray1::from_vec(py, r.steps.iter().map(|s| s.load_factor).collect()),
    )?;
    d.set_item(
        "iterations",
        PyArray1::from_vec(py, r.steps.iter().map(|s| s.newton.iterations as f64).collect()),
    )?;
    let residuals = PyList::empty(py);
    for s in &r.steps {
        residuals.append(PyArray1::from_vec(py, s.newton.residuals.clone()))?;
    }
    d.set_item("residuals", residuals)?;
    let nodes: Vec<f64> = r
        .steps
        .iter()
        .flat_map(|s| {
            s.nodes
                .iter()
                .flat_map(|n| [n.u_a, n.v_a, n.theta_a, n.u_b, n.v_b, n.theta_b, n.slip, n.gap])
        })
        .collect();
    d.set_item("nodes", array3(py, nodes, ns, nn, 8)?)?;
    d.set_item(
        "point_x",
        PyArray1::from_vec(py, r.point_positions.iter().map(|p| p.1).collect()),
    )?;
    d.set_item(
        "point_element",
        PyArray1::from_vec(py, r.point_positions.iter().map(|p| p.0 as f64).collect()),
    )?;
    let points: Vec<f64> = kept
        .iter()
        .flat_map(|s| {
            s.points
                .iter()
                .flat_map(|p| p.state.strain.into_iter().chain(p.state.force))
        })
        .collect();
    let npk = kept.first().map_or(0, |s| s.points.len());
    d.set_item("points", array3(py, points, nk, npk, 12)?)?;
    let reactions: Vec<f64> = r.steps.iter().flat_map(|s| s.reactions.iter().copied()).collect();
    d.set_item("reactions", array2(py, reactions, ns, r.restraints.len())?)?;
    d.set_item("stopped", r.stopped.as_ref().map(|e| e.to_string()))?;
    d.set_item("ended", &r.ended)?;
    d.set_item(
        "stage",
        PyArray1::from_vec(py, r.steps.iter().map(|s| s.stage as f64).collect()),
    )?;
    d.set_item(
        "time",
        PyArray1::from_vec(py, r.steps.iter().map(|s| s.time.unwrap_or(f64::NAN)).collect()),
    )?;
    let stages = PyList::empty(py);
    for st in &r.stages {
        let item = PyDict::new(py);
        item.set_item("name", &st.name)?;
        item.set_item("first_step", st.steps.start)?;
        item.set_item("steps", st.steps.len())?;
        item.set_item("ended", &st.ended)?;
        stages.append(item)?;
    }
    d.set_item("stages", stages)?;
    d.set_item("staged", r.staged)?;
    let work = PyDict::new(py);
    work.set_item("assemblies", r.work.assemblies)?;
    work.set_item("factorisations", r.work.factorisations)?;
    work.set_item("solves", r.work.solves)?;
    d.set_item("work", work)?;
    d.set_item(
        "cuts",
        PyArray1::from_vec(py, r.steps.iter().map(|s| s.newton.cuts as f64).collect()),
    )?;
    let nc = kept.first().map_or(0, |s| s.connectors.len());
    let conn: Vec<f64> = kept
        .iter()
        .flat_map(|s| {
            s.connectors.iter().flat_map(|r| {
                let c = &r.state;
                [
                    c.x,
                    c.slip,
                    c.gap,
                    c.shear,
                    c.normal,
                    r.element as f64,
                    c.shear_status as u8 as f64,
                    c.uplift_status as u8 as f64,
                ]
            })
        })
        .collect();
    d.set_item("connectors", array3(py, conn, nk, nc, 8)?)?;
    for (name, layout, field) in [
        ("a", &r.fibers_a, kept.iter().map(|s| &s.fibers_a).collect::<Vec<_>>()),
        ("b", &r.fibers_b, kept.iter().map(|s| &s.fibers_b).collect::<Vec<_>>()),
    ] {
        let nf = layout.len();
        d.set_item(
            format!("fibers_{name}_y"),
            PyArray1::from_vec(py, layout.iter().map(|f| f.y).collect()),
        )?;
        d.set_item(
            format!("fibers_{name}_area"),
            PyArray1::from_vec(py, layout.iter().map(|f| f.area).collect()),
        )?;
        d.set_item(
            format!("fibers_{name}_concrete"),
            PyArray1::from_vec(py, layout.iter().map(|f| f64::from(u8::from(f.concrete))).collect()),
        )?;
        let per_step = if nf == 0 || !r.output.stores(FieldTable::Fibers) {
            0
        } else {
            np
        };
        let strain: Vec<f64> = field.iter().flat_map(|f| f.strain.iter().copied()).collect();
        let stress: Vec<f64> = field.iter().flat_map(|f| f.stress.iter().copied()).collect();
        let status: Vec<f64> = field
            .iter()
            .flat_map(|f| f.status.iter().map(|s| *s as u8 as f64))
            .collect();
        d.set_item(format!("fibers_{name}_strain"), array3(py, strain, nk, per_step, nf)?)?;
        d.set_item(format!("fibers_{name}_stress"), array3(py, stress, nk, per_step, nf)?)?;
        d.set_item(format!("fibers_{name}_status"), array3(py, status, nk, per_step, nf)?)?;
    }
    let nct = kept.first().map_or(0, |s| s.contact.len());
    let contact: Vec<f64> = kept
        .iter()
        .flat_map(|s| {
            s.contact
                .iter()
                .flat_map(|c| [c.x, c.gap, c.force, c.weight, c.element as f64])
        })
        .collect();
    d.set_item("contact", array3(py, contact, nk, nct, 5)?)?;
    d.set_item(
        "max_penetration",
        PyArray1::from_vec(py, r.steps.iter().map(|s| s.max_penetration).collect()),
    )?;
    d.set_item(
        "bridge",
        PyArray1::from_vec(py, r.steps.iter().map(|s| s.bridge).collect()),
    )?;
    d.set_item(
        "snap_back",
        PyArray1::from_vec(py, r.steps.iter().map(|s| s.snap_back).collect()),
    )?;
    d.set_item(
        "uzawa",
        PyArray1::from_vec(py, r.steps.iter().map(|s| s.newton.uzawa as f64).collect()),
    )?;
    let events = PyList::empty(py);
    for e in r.events() {
        let item = PyDict::new(py);
        item.set_item("step", e.step)?;
        item.set_item("load_factor", e.load_factor)?;
        item.set_item("kind", e.kind.name())?;
        item.set_item("layer", e.kind.layer())?;
        item.set_item("x", e.x)?;
        if let Some(slip) = e.slip {
            item.set_item("slip", slip)?;
        }
        if let Some(count) = e.count {
            item.set_item("count", count)?;
        }
        item.set_item("x_start", e.x_start)?;
        item.set_item("x_end", e.x_end)?;
        item.set_item("what", e.what())?;
        events.append(item)?;
    }
    d.set_item("events", events)?;
    let bubbles: Vec<f64> = r
        .steps
        .iter()
        .flat_map(|s| s.bubbles.iter().flatten().copied())
        .collect();
    d.set_item("bubbles", array3(py, bubbles, ns, r.elements.len(), 2)?)?;
    let geometry: Vec<f64> = r
        .geometry
        .iter()
        .flat_map(|g| [g.x_start, g.length, g.h_a, g.h_b])
        .collect();
    d.set_item("element_geometry", array2(py, geometry, r.geometry.len(), 4)?)?;
    let (kinematics, distance) = match r.transform {
        Transform::Linear => ("linear", r.h[0] + r.h[1]),
        Transform::Corotational { d } => ("corotational", d),
    };
    d.set_item("kinematics", kinematics)?;
    d.set_item("layer_distance", distance)?;
    d.set_item("h", (r.h[0], r.h[1]))?;
    d.set_item("connector_strength", (r.connector_strength[0], r.connector_strength[1]))?;
    let derived = PyList::empty(py);
    for v in &r.derived {
        let item = PyDict::new(py);
        item.set_item("field", v.field)?;
        item.set_item("value", v.value)?;
        item.set_item("unit", v.unit)?;
        item.set_item("source", &v.source)?;
        derived.append(item)?;
    }
    d.set_item("derived", derived)?;
    Ok(d)
}

/// EN 1992-1-1 Table 3.1 from the mean compressive strength f_cm [MPa]: f_cm, f_ck, E_cm, f_ctm
/// [MPa], ε_c1, ε_cu1 [-] (the core's one copy, `material::ec2_table_3_1`).
#[pyfunction]
fn ec2_table_3_1(py: Python<'_>, fcm: f64) -> PyResult<Bound<'_, PyDict>> {
    if !(fcm.is_finite() && fcm > 0.0) {
        return Err(ModelError::new_err(format!(
            "fcm must be a finite number > 0 MPa, got {fcm}"
        )));
    }
    let t = slipbeam_core::material::ec2_table_3_1(fcm);
    let d = PyDict::new(py);
    for (k, v) in [
        ("fcm", t.f_cm),
        ("fck", t.f_ck),
        ("Ecm", t.e_cm),
        ("fctm", t.f_ctm),
        ("eps_c1", t.eps_c1),
        ("eps_cu1", t.eps_cu1),
    ] {
        d.set_item(k, v)?;
    }
    Ok(d)
}

/// A catalogue row as a dict: name, family, alias (None but for W shapes), the dimensions h, b,
/// tw, tf, r [mm] and the tabulated A [mm²], Iy, Iz [mm⁴], Wel_y, Wpl_y [mm³], mass [kg/m],
/// and the keys it is found by (`catalogue_keys`).
fn rolled_dict<'py>(
    py: Python<'py>,
    r: &slipbeam_core::section::builders::RolledSection,
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("keys", slipbeam_core::section::builders::catalogue_keys(r))?;
    d.set_item("name", r.name)?;
    d.set_item("family", r.family)?;
    d.set_item("alias", r.alias)?;
    for (k, v) in [
        ("h", r.h),
        ("b", r.b),
        ("tw", r.tw),
        ("tf", r.tf),
        ("r", r.r),
        ("A", r.area),
        ("Iy", r.iy),
        ("Iz", r.iz),
        ("Wel_y", r.wely),
        ("Wpl_y", r.wply),
        ("mass", r.mass),
    ] {
        d.set_item(k, v)?;
    }
    Ok(d)
}

/// The form in which catalogue designations are compared (spaces, case, "×" ignored).
#[pyfunction]
fn catalogue_key(name: &str) -> String {
    slipbeam_core::section::builders::catalogue_key(name)
}

/// Every row of the section catalogue, in the order of its files.
#[pyfunction]
fn catalogue_rows(py: Python<'_>) -> PyResult<Bound<'_, PyList>> {
    let rows = PyList::empty(py);
    for r in slipbeam_core::section::builders::catalogue_rows() {
        rows.append(rolled_dict(py, &r)?)?;
    }
    Ok(rows)
}

/// The catalogue row of a designation (the model's lookup: spaces, case, "×" ignored; a W
/// shape's US name too), or None.
#[pyfunction]
fn catalogue_section<'py>(py: Python<'py>, name: &str) -> PyResult<Option<Bound<'py, PyDict>>> {
    slipbeam_core::section::builders::catalogue(name)
        .map(|r| rolled_dict(py, &r))
        .transpose()
}

fn stud(r: Result<f64, slipbeam_core::analytical::studs::StudError>) -> PyResult<f64> {
    r.map_err(|e| ModelError::new_err(e.to_string()))
}

/// Kim et al. stud shear strength 0.725 A_sc f_u [N].
#[pyfunction]
fn stud_kim(d: f64, fu: f64) -> PyResult<f64> {
    stud(slipbeam_core::analytical::studs::kim(d, fu))
}

/// EN 1994-1-1 §6.6.3.1 stud resistance [N].
#[pyfunction]
#[pyo3(signature = (d, h_sc, fu, fck, ecm, gamma_v = 1.0))]
fn stud_ec4(d: f64, h_sc: f64, fu: f64, fck: f64, ecm: f64, gamma_v: f64) -> PyResult<f64> {
    stud(slipbeam_core::analytical::studs::ec4(d, h_sc, fu, fck, ecm, gamma_v))
}

/// AASHTO LRFD stud shear strength [N].
#[pyfunction]
fn stud_aashto(d: f64, fc: f64, ec: f64, fu: f64) -> PyResult<f64> {
    stud(slipbeam_core::analytical::studs::aashto(d, fc, ec, fu))
}

/// ACI 318 pull-out strength [N].
#[pyfunction]
#[pyo3(signature = (d, dh, fc, psi = 1.4))]
fn stud_aci_pullout(d: f64, dh: f64, fc: f64, psi: f64) -> PyResult<f64> {
    stud(slipbeam_core::analytical::studs::aci_pullout(d, dh, fc, psi))
}

/// Runs one design check (`slipbeam_core::design::request`): JSON in, JSON out; a bad input
/// raises `ValueError(field, message)`.
#[pyfunction]
fn design_check(request: &str) -> PyResult<String> {
    guarded("design check", || slipbeam_core::design::request::run(request))?
        .map_err(|e| pyo3::exceptions::PyValueError::new_err((e.field, e.message)))
}

/// The design checks of a model (`slipbeam_core::model::design`) as JSON: with `region` =
/// (x_from, x_to, x_zero_left, x_zero_right) of the largest sagging moment also the degree of
/// connection there. A model whose section cannot be read gives `{"field", "message"}`.
#[pyfunction]
#[pyo3(signature = (spec_json, region = None))]
fn model_design(py: Python<'_>, spec_json: &str, region: Option<(f64, f64, f64, f64)>) -> PyResult<String> {
    use slipbeam_core::model::design::{model_checks, model_design, SaggingRegion};
    let spec = parse(py, spec_json)?;
    guarded("model building", || Model::from_spec(&spec))?.map_err(|e| model_error(py, e))?;
    let region = region.map(|(a, b, z0, z1)| SaggingRegion {
        span: [a, b],
        zero: [z0, z1],
    });
    let out = guarded("design checks", || {
        model_design(&spec).and_then(|d| model_checks(&d, region))
    })?;
    Ok(match out {
        Ok(checks) => serde_json::to_string(&checks).unwrap_or_default(),
        Err(e) => serde_json::json!({ "field": e.field, "message": e.message }).to_string(),
    })
}

/// The extension module.
#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    quiet_panics();
    // load numpy's C API now, not first while a signal may be pending (results_dict)
    PyArray1::<f64>::zeros(m.py(), 0, false);
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("SlipbeamError", m.py().get_type::<SlipbeamError>())?;
    m.add("ModelError", m.py().get_type::<ModelError>())?;
    m.add("InternalError", m.py().get_type::<InternalError>())?;
    m.add_function(wrap_pyfunction!(toml_to_json, m)?)?;
    m.add_function(wrap_pyfunction!(normalize_json, m)?)?;
    m.add_function(wrap_pyfunction!(json_to_toml, m)?)?;
    m.add_function(wrap_pyfunction!(schema, m)?)?;
    m.add_function(wrap_pyfunction!(check, m)?)?;
    m.add_function(wrap_pyfunction!(run, m)?)?;
    m.add_function(wrap_pyfunction!(resume, m)?)?;
    m.add_function(wrap_pyfunction!(position_tolerance, m)?)?;
    m.add_function(wrap_pyfunction!(columns, m)?)?;
    m.add_function(wrap_pyfunction!(fields_at, m)?)?;
    m.add_function(wrap_pyfunction!(ec2_table_3_1, m)?)?;
    m.add_function(wrap_pyfunction!(catalogue_key, m)?)?;
    m.add_function(wrap_pyfunction!(catalogue_rows, m)?)?;
    m.add_function(wrap_pyfunction!(catalogue_section, m)?)?;
    m.add_function(wrap_pyfunction!(design_check, m)?)?;
    m.add_function(wrap_pyfunction!(model_design, m)?)?;
    m.add_function(wrap_pyfunction!(stud_kim, m)?)?;
    m.add_function(wrap_pyfunction!(stud_ec4, m)?)?;
    m.add_function(wrap_pyfunction!(stud_aashto, m)?)?;
    m.add_function(wrap_pyfunction!(stud_aci_pullout, m)?)?;
    Ok(())
}

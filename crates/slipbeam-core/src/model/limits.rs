//! Size limits that keep a run within memory and time on an ordinary machine.

/// Largest number of elements in a model (200 000 elements over 40 spans solve a linear step in
/// about 20 s on one core).
pub const MAX_ELEMENTS: usize = 200_000;
/// Largest number of elements in one span. The stiffness of a beam line assembled in double
/// precision has a condition number growing as (span / element length)⁴: for Newmark's beam the
/// first solve is off by 2.5e-6 at 1 000 elements per span, 6.5e-4 at 2 000, 5.5e-3 at 4 000 and
/// 6e-2 at 10 000 (Newton refines it in a few iterations: 6 at 5 000), and at 16 000 the factorisation has lost
/// the lowest bending mode (Newton diverges). 5 000 keeps a margin for less favourable supports
/// (a cantilever's lowest mode is ≈ 8 times softer than a simple span's).
pub const MAX_ELEMENTS_PER_SPAN: usize = 5_000;
/// Shortest length of a span or a section dimension [mm] (1 µm).
pub const MIN_LENGTH: f64 = 1e-3;
pub use crate::check::MAX_LENGTH;
/// Shortest span, as a fraction of the beam length (at least 1 mm): positions are matched to
/// 1e-9 of the length, so a span must be many times longer than that.
pub const MIN_SPAN_FRACTION: f64 = 1e-6;
/// Largest number of load steps.
pub const MAX_STEPS: usize = 1_000_000;
/// Largest number of stud rows.
pub const MAX_STUDS: usize = 1_000_000;
/// Most construction stages of a model: each holds a load vector of the model's size, and a
/// construction sequence (with its time stages) has a few to a few dozen.
pub const MAX_STAGES: usize = 100;

/// How many times the stored results are held at the peak of a run from Python: the core's
/// results, the numpy arrays made from them and the tables being written.
pub const COPIES: f64 = 3.0;

/// The environment variable that overrides the memory available to a run [MiB].
pub const MEMORY_LIMIT_VAR: &str = "SLIPBEAM_MEMORY_LIMIT_MB";

/// Memory available to a run [bytes]: [`MEMORY_LIMIT_VAR`] if set, else `MemAvailable` of
/// /proc/meminfo (Linux), else 8 GiB. A value of the variable that is not a positive number of
/// MiB is an error (naming the variable), not silently ignored.
pub fn available_memory() -> Result<f64, String> {
    if let Some(text) = std::env::var_os(MEMORY_LIMIT_VAR) {
        let text = text.to_string_lossy();
        return match text.trim().parse::<f64>() {
            Ok(mb) if mb.is_finite() && mb > 0.0 => Ok(mb * 1024.0 * 1024.0),
            _ => Err(format!(
                "must be a positive number of MiB (e.g. {MEMORY_LIMIT_VAR}=4096), got {text:?}"
            )),
        };
    }
    Ok(std::fs::read_to_string("/proc/meminfo")
        .ok()
        .and_then(|text| {
            text.lines()
                .find(|l| l.starts_with("MemAvailable:"))
                .and_then(|l| l.split_whitespace().nth(1))
                .and_then(|kb| kb.parse::<f64>().ok())
        })
        .map_or(8.0 * 1024.0 * 1024.0 * 1024.0, |kb| kb * 1024.0))
}

/// The largest number of steps whose results can be stored: steps × `bytes_per_step` ×
/// [`COPIES`] must stay within `available` [bytes] ([`available_memory`]). `None` when every
/// step fits.
pub fn result_memory_issue(steps: usize, bytes_per_step: usize, available: f64) -> Option<String> {
    let needed = steps as f64 * bytes_per_step as f64 * COPIES;
    (needed > available).then(|| {
        format!(
            "the results of {steps} steps would need about {} of memory ({} per step, held about {COPIES} \
             times), more than the {} available: use fewer steps (at most about {}), a coarser mesh or fewer \
             field tables (`[output]`: `fields`, `every`; {MEMORY_LIMIT_VAR} overrides the available memory)",
            size(needed),
            size(bytes_per_step as f64),
            size(available),
            (available / (bytes_per_step as f64 * COPIES)).floor() as usize,
        )
    })
}

/// A byte count in kB, MB or GB, three decimals.
fn size(bytes: f64) -> String {
    let (value, unit) = if bytes >= 1024.0_f64.powi(3) {
        (bytes / 1024.0_f64.powi(3), "GB")
    } else if bytes >= 1024.0 * 1024.0 {
        (bytes / (1024.0 * 1024.0), "MB")
    } else {
        (bytes / 1024.0, "kB")
    };
    format!("{value:.3} {unit}")
}

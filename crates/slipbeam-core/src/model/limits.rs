//! Size limits that keep a run within memory and time on an ordinary machine.

/// Largest number of elements in a model.
pub const MAX_ELEMENTS: usize = 200_000;
/// Shortest span, as a fraction of the beam length (at least 1 mm): positions are matched to
/// 1e-9 of the length, so a span must be many times longer than that.
pub const MIN_SPAN_FRACTION: f64 = 1e-6;
/// Largest number of load steps.
pub const MAX_STEPS: usize = 1_000_000;
/// Largest number of stud rows.
pub const MAX_STUDS: usize = 1_000_000;

/// How many times the stored results are held at the peak of a run from Python: the core's
/// results, the numpy arrays made from them and the tables being written.
pub const COPIES: f64 = 3.0;

/// Memory available to a run [bytes]: `SLIPBEAM_MEMORY_LIMIT_MB` if set, else `MemAvailable` of
/// /proc/meminfo (Linux), else 8 GiB.
pub fn available_memory() -> f64 {
    if let Some(mb) = std::env::var("SLIPBEAM_MEMORY_LIMIT_MB")
        .ok()
        .and_then(|v| v.trim().parse::<f64>().ok())
        .filter(|v| v.is_finite() && *v > 0.0)
    {
        return mb * 1024.0 * 1024.0;
    }
    std::fs::read_to_string("/proc/meminfo")
        .ok()
        .and_then(|text| {
            text.lines()
                .find(|l| l.starts_with("MemAvailable:"))
                .and_then(|l| l.split_whitespace().nth(1))
                .and_then(|kb| kb.parse::<f64>().ok())
        })
        .map_or(8.0 * 1024.0 * 1024.0 * 1024.0, |kb| kb * 1024.0)
}

/// The largest number of steps whose results can be stored: steps × `bytes_per_step` ×
/// [`COPIES`] must stay within [`available_memory`]. `None` when every step fits.
pub fn result_memory_issue(steps: usize, bytes_per_step: usize) -> Option<String> {
    let needed = steps as f64 * bytes_per_step as f64 * COPIES;
    let available = available_memory();
    (needed > available).then(|| {
        format!(
            "the results of {steps} steps would need about {} of memory ({} per step, held about {COPIES} \
             times), more than the {} available: use fewer steps (at most about {}) or a coarser mesh \
             (SLIPBEAM_MEMORY_LIMIT_MB overrides the available memory)",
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

//! `make bench`: speed, memory and accuracy–cost figures of the AxleBoxBearing model.
//!
//! Run with `cargo bench --bench bench -- [MODE]`:
//!
//! | mode | what |
//! |---|---|
//! | (none) | machine, real-time factors, ns per RK4 step vs roller count, C-ABI overhead, heap |
//! | `--accuracy` | accuracy–cost study against a 0.25 µs reference and the stability limit |
//! | `--rtf-only` | the machine and the real-time factors per path, nothing else |
//! | `--profile-only [outer\|defects-track\|creep\|flat\|polygon\|flexible-track\|file-track]` | 0.02 s of the healthy Table 1 case (or the outer-defect, the three defects on a track, or the healthy case with one option on), nothing else (for callgrind) |
//! | `--abi-instructions S` | C-ABI vs direct doStep loops alone, for callgrind instruction counts |
//! | `--memory-child` | (internal) RSS of one C-ABI instance in a fresh process |
//!
//! Timings are wall-clock medians of several repetitions (the machine is shared); ratios are
//! taken from one run with the variants interleaved.

use std::alloc::{GlobalAlloc, Layout, System};
use std::ffi::{CString, c_char, c_void};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

#[path = "../tests/common/shim.rs"]
mod shim;

use axle_box_bearing::dispatch_unsafe::{Isa, advance};
use axle_box_bearing::fmi2::exports_unsafe::*;
use axle_box_bearing::fmi2::types::*;
use axle_box_bearing::interface::{GUID, VARIABLES};
use axle_box_bearing::model::{
    InputDerivatives, Inputs, Model, ModelError, Parameters, TrackSource, TrackStructure,
};
use rustfft::FftPlanner;
use rustfft::num_complex::Complex;

// ---------------------------------------------------------------------------------------------
// Heap accounting: a counting global allocator (live bytes, peak live bytes, allocation count).

struct Counting;

static LIVE: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);
static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

fn grow(bytes: usize) {
    let live = LIVE.fetch_add(bytes, Ordering::Relaxed) + bytes;
    PEAK.fetch_max(live, Ordering::Relaxed);
    ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
}

// SAFETY: every call is forwarded to the system allocator unchanged; only counters are added.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        // SAFETY: same contract as the caller's.
        let p = unsafe { System.alloc(layout) };
        if !p.is_null() {
            grow(layout.size());
        }
        p
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        // SAFETY: same contract as the caller's.
        let p = unsafe { System.alloc_zeroed(layout) };
        if !p.is_null() {
            grow(layout.size());
        }
        p
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: same contract as the caller's.
        unsafe { System.dealloc(ptr, layout) };
        LIVE.fetch_sub(layout.size(), Ordering::Relaxed);
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        // SAFETY: same contract as the caller's.
        let p = unsafe { System.realloc(ptr, layout, new_size) };
        if !p.is_null() {
            LIVE.fetch_sub(layout.size(), Ordering::Relaxed);
            grow(new_size);
        }
        p
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// Resets the peak to the current live bytes; returns the live bytes.
fn heap_mark() -> usize {
    let live = LIVE.load(Ordering::Relaxed);
    PEAK.store(live, Ordering::Relaxed);
    live
}

fn heap_peak() -> usize {
    PEAK.load(Ordering::Relaxed)
}

fn heap_live() -> usize {
    LIVE.load(Ordering::Relaxed)
}

// ---------------------------------------------------------------------------------------------
// Small helpers.

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

fn spread(v: &[f64]) -> (f64, f64) {
    let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    (lo, hi)
}

fn command_output(program: &str, args: &[&str]) -> String {
    std::process::Command::new(program)
        .args(args)
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
        .unwrap_or_else(|| "?".into())
}

/// `VmRSS` / `VmHWM` of this process from /proc/self/status [kB].
fn rss_kb(field: &str) -> u64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with(field))
                .and_then(|l| l.split_whitespace().nth(1))
                .and_then(|v| v.parse().ok())
        })
        .unwrap_or(0)
}

/// CPU time of this thread [s] (CLOCK_THREAD_CPUTIME_ID): unlike wall time it does not count
/// the time the thread waits while other users' jobs run on the shared cores.
fn thread_cpu() -> f64 {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `ts` is a valid out-pointer.
    unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    ts.tv_sec as f64 + ts.tv_nsec as f64 * 1e-9
}

fn machine() {
    let cpuinfo = std::fs::read_to_string("/proc/cpuinfo").unwrap_or_default();
    let field = |name: &str| {
        cpuinfo
            .lines()
            .find(|l| l.starts_with(name))
            .and_then(|l| l.split(':').nth(1))
            .map(|v| v.trim().to_string())
            .unwrap_or_else(|| "?".into())
    };
    let logical = cpuinfo
        .lines()
        .filter(|l| l.starts_with("processor"))
        .count();
    let usable = std::thread::available_parallelism().map_or(0, |n| n.get());
    let flags = field("flags");
    let simd: Vec<&str> = ["sse4_2", "avx", "avx2", "fma", "avx512f"]
        .into_iter()
        .filter(|f| flags.split_whitespace().any(|x| x == *f))
        .collect();
    println!("== machine");
    println!(
        "date (UTC)     {}",
        command_output("date", &["-u", "+%Y-%m-%d %H:%M"])
    );
    println!(
        "cpu            {} ({} MHz)",
        field("model name"),
        field("cpu MHz")
    );
    println!(
        "cores          {logical} logical in /proc/cpuinfo, {usable} usable (shared machine: noisy)"
    );
    println!("cpu flags      {}", simd.join(" "));
    println!("rustc          {}", command_output("rustc", &["--version"]));
    println!(
        "profile        {} (Cargo.toml: [profile.bench] = release: opt-level 3, debug \
         line-tables-only, panic unwind); debug_assertions {}; target features used: {}; \
         RUSTFLAGS {:?}",
        if cfg!(debug_assertions) {
            "debug?"
        } else {
            "bench"
        },
        cfg!(debug_assertions),
        [
            ("sse2", cfg!(target_feature = "sse2")),
            ("avx", cfg!(target_feature = "avx")),
            ("avx2", cfg!(target_feature = "avx2")),
            ("fma", cfg!(target_feature = "fma")),
        ]
        .iter()
        .filter(|(_, on)| *on)
        .map(|(n, _)| *n)
        .collect::<Vec<_>>()
        .join(" "),
        std::env::var("RUSTFLAGS").unwrap_or_default()
    );
    println!();
}

// ---------------------------------------------------------------------------------------------
// Cases.

const DEFECT_WIDTH: f64 = 3.132e-3;

/// A named bench case.
type Case = (&'static str, fn() -> Parameters);

fn healthy() -> Parameters {
    Parameters::default()
}

fn healthy_with_creep() -> Parameters {
    Parameters {
        wheel_rail_longitudinal_creep: true,
        ..Parameters::default()
    }
}

fn healthy_with_wheel_flat() -> Parameters {
    Parameters {
        wheel_flat_length: 0.05,
        ..Parameters::default()
    }
}

fn healthy_with_polygonal_wheel() -> Parameters {
    Parameters {
        wheel_polygon_order: 20,
        wheel_polygon_amplitude: 2e-5,
        ..Parameters::default()
    }
}

fn healthy_on_flexible_track() -> Parameters {
    Parameters {
        track_structure: TrackStructure::Flexible,
        ..Parameters::default()
    }
}

/// A measured track: 4096 m of two sines (1 mm over 20 m, 0.05 mm over 2 m) every 0.25 m, 16 385
/// points (a recording car's spacing), written once to cargo's temporary directory.
fn healthy_on_file_track() -> Parameters {
    static FILE: std::sync::OnceLock<String> = std::sync::OnceLock::new();
    let path = FILE.get_or_init(|| {
        let path = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("bench-track.csv");
        let mut text = String::from("distance,irregularity\n");
        for i in 0..=16_384 {
            let x = 0.25 * i as f64;
            let z = 1e-3 * (std::f64::consts::TAU * x / 20.0).sin()
                + 5e-5 * (std::f64::consts::TAU * x / 2.0).sin();
            text.push_str(&format!("{x},{z}\n"));
        }
        std::fs::write(&path, text).expect("the bench's track file");
        path.to_string_lossy().into_owned()
    });
    Parameters {
        track_source: TrackSource::File,
        track_file: path.clone(),
        ..Parameters::default()
    }
}

fn outer_defect() -> Parameters {
    Parameters {
        outer_race_defect_width: DEFECT_WIDTH,
        outer_race_defect_angular_position: std::f64::consts::FRAC_PI_2,
        ..Parameters::default()
    }
}

fn all_defects_track() -> Parameters {
    Parameters {
        outer_race_defect_width: DEFECT_WIDTH,
        outer_race_defect_angular_position: std::f64::consts::FRAC_PI_2,
        inner_race_defect_width: DEFECT_WIDTH,
        inner_race_defect_angular_position: std::f64::consts::FRAC_PI_2,
        roller_defect_width: DEFECT_WIDTH,
        roller_defect_roller: 1,
        track_source: TrackSource::GermanLowDisturbance,
        support_stiffness: 1e6,
        support_damping: 1e4,
        ..Parameters::default()
    }
}

/// Table 1 inner raceway with `n` rollers of diameter `d`: zero clearance (d_ro = d_ri + 2 d),
/// roller mass scaled with d² (same length and density as Table 1).
fn with_rollers(n: usize, d: f64) -> Parameters {
    let base = Parameters::default();
    let scale = (d / base.roller_diameter).powi(2);
    Parameters {
        roller_count: n,
        roller_diameter: d,
        outer_raceway_diameter: base.inner_raceway_diameter + 2.0 * d,
        roller_mass: base.roller_mass * scale,
        ..base
    }
}

fn model(parameters: Parameters) -> Model {
    Model::new(parameters, Inputs::default()).expect("bench case initializes")
}

/// (wall, thread CPU) seconds to advance `model` by `duration` in communication steps of `step`
/// on the process's instruction-set path (the FMU's choice).
fn time_advance(model: &mut Model, duration: f64, step: f64) -> (f64, f64) {
    time_advance_on(Isa::of_process().isa, model, duration, step)
}

/// [`time_advance`] on the path `isa`.
fn time_advance_on(isa: Isa, model: &mut Model, duration: f64, step: f64) -> (f64, f64) {
    let steps = (duration / step).round() as usize;
    let none = InputDerivatives::default();
    let cpu = thread_cpu();
    let start = Instant::now();
    for _ in 0..steps {
        advance(isa, model, step, &none).expect("no divergence");
    }
    (start.elapsed().as_secs_f64(), thread_cpu() - cpu)
}

// ---------------------------------------------------------------------------------------------
// 1a. Real-time factor.

fn real_time_factors() {
    const SIMULATED: f64 = 0.2;
    const REPETITIONS: usize = 5;
    let choice = Isa::of_process();
    let (chosen, warning) = (choice.isa, choice.warning.as_deref());
    let paths = Isa::runnable();
    println!(
        "== real-time factor at h = 1 µs per instruction-set path (wall s per simulated s; \
         {SIMULATED} s simulated per repetition in 1 ms communication steps, {REPETITIONS} \
         repetitions, median [min..max]); paths on this machine: {}; chosen: {}{}",
        paths
            .iter()
            .map(|p| p.name())
            .collect::<Vec<_>>()
            .join(", "),
        chosen.name(),
        warning.map(|w| format!(" ({w})")).unwrap_or_default()
    );
    println!("   chosen because: {}", choice.reason());
    let cases: [Case; 8] = [
        ("healthy Table 1", healthy),
        ("outer-race defect 3.132 mm at π/2", outer_defect),
        (
            "3 defects + GermanLowDisturbance track, k_o 1e6, c_o 1e4",
            all_defects_track,
        ),
        (
            "healthy Table 1 with the longitudinal creep",
            healthy_with_creep,
        ),
        ("healthy Table 1, 50 mm wheel flat", healthy_with_wheel_flat),
        (
            "healthy Table 1, order-20 polygonal wheel",
            healthy_with_polygonal_wheel,
        ),
        (
            "healthy Table 1 on the flexible (ballasted) track",
            healthy_on_flexible_track,
        ),
        (
            "healthy Table 1 on a measured track file",
            healthy_on_file_track,
        ),
    ];
    let mut samples = vec![vec![Vec::new(); cases.len()]; paths.len()];
    let mut cpu_samples = vec![vec![Vec::new(); cases.len()]; paths.len()];
    // Interleaved: each repetition runs every case on every path once, so drift of the shared
    // machine hits all alike.
    for _ in 0..REPETITIONS {
        for (i, &isa) in paths.iter().enumerate() {
            for (k, (_, make)) in cases.iter().enumerate() {
                let mut m = model(make());
                let (wall, cpu) = time_advance_on(isa, &mut m, SIMULATED, 1e-3);
                samples[i][k].push(wall / SIMULATED);
                cpu_samples[i][k].push(cpu / SIMULATED);
            }
        }
    }
    for (k, (name, _)) in cases.iter().enumerate() {
        let baseline = median(cpu_samples[0][k].clone());
        let medians: Vec<f64> = cpu_samples.iter().map(|p| median(p[k].clone())).collect();
        let fastest = (0..paths.len())
            .min_by(|&a, &b| medians[a].total_cmp(&medians[b]))
            .expect("a path");
        let chosen_median = medians[paths
            .iter()
            .position(|&p| p == chosen)
            .expect("chosen runs")];
        for (i, isa) in paths.iter().enumerate() {
            let s = &samples[i][k];
            let (lo, hi) = spread(s);
            let rtf = median(s.clone());
            let cpu = median(cpu_samples[i][k].clone());
            println!(
                "{name:<58} {:<8} RTF wall {rtf:6.3} [{lo:.3}..{hi:.3}], thread CPU {cpu:6.3} \
                 = {:5.0} ns CPU per RK4 step = {:4.0} ns per RHS; {:.2}x the baseline",
                isa.name(),
                cpu * 1e3,
                cpu * 1e3 / 4.0,
                baseline / cpu
            );
        }
        let excess = chosen_median / medians[fastest] - 1.0;
        println!(
            "{name:<58} chosen {} is {:+.1} % against the fastest, {}: {}",
            chosen.name(),
            100.0 * excess,
            paths[fastest].name(),
            if excess <= 0.05 {
                "within 5 %"
            } else {
                "NOT within 5 %"
            }
        );
    }
    println!();
}

/// Two instances stepping on two threads against one (a bogie's axle boxes in a parallel
/// co-simulation master), on the chosen path.
fn two_thread_throughput() {
    const SIMULATED: f64 = 0.1;
    const REPETITIONS: usize = 5;
    let isa = Isa::of_process().isa;
    let (mut one, mut two) = (Vec::new(), Vec::new());
    for _ in 0..REPETITIONS {
        let mut m = model(healthy());
        let start = Instant::now();
        time_advance_on(isa, &mut m, SIMULATED, 1e-3);
        one.push(SIMULATED / start.elapsed().as_secs_f64());
        let start = Instant::now();
        std::thread::scope(|scope| {
            for _ in 0..2 {
                scope.spawn(|| {
                    let mut m = model(healthy());
                    time_advance_on(isa, &mut m, SIMULATED, 1e-3);
                });
            }
        });
        two.push(2.0 * SIMULATED / start.elapsed().as_secs_f64());
    }
    let (one, two) = (median(one), median(two));
    println!(
        "== throughput, healthy Table 1 at 1 µs on {}: one instance {one:.3} simulated s per s; \
         two instances on two threads {two:.3} simulated s per s together ({:.2}x one; \
         median of {REPETITIONS})\n",
        isa.name(),
        two / one
    );
}

// ---------------------------------------------------------------------------------------------
// 1b. ns per RK4 step / RHS vs roller count.

fn roller_scaling() {
    const SIMULATED: f64 = 0.05;
    const REPETITIONS: usize = 5;
    println!(
        "== cost vs roller count (healthy, h = 1 µs, {SIMULATED} s per repetition, \
         {REPETITIONS} repetitions, median thread CPU time; RHS = RK4 step / 4, i.e. including the RK4 vector \
         updates; outputs() = one extra RHS with the probe + output assembly)"
    );
    let cases = [(10usize, 0.026), (17, 0.026), (30, 0.016)];
    let mut step_ns = vec![Vec::new(); cases.len()];
    let mut output_ns = vec![Vec::new(); cases.len()];
    for (n, d) in cases {
        let p = with_rollers(n, d);
        let derived = p.derive(Inputs::default().car_body_load).expect("fits");
        let pitch = derived.pitch_radius * 2.0;
        let chord = pitch * (std::f64::consts::PI / n as f64).sin();
        println!(
            "  N = {n:2}: d_b = {d} m, d_ri = {} m, d_ro = {:.3} m, m_b = {:.4} kg, pitch \
             {pitch:.3} m, neighbour distance {chord:.4} m > d_b, clearance {} m, \
             stable_substep {:.3e} s",
            p.inner_raceway_diameter,
            p.outer_raceway_diameter,
            p.roller_mass,
            derived.radial_clearance + 0.0,
            derived.stable_substep
        );
    }
    for _ in 0..REPETITIONS {
        for (k, (n, d)) in cases.iter().enumerate() {
            let mut m = model(with_rollers(*n, *d));
            let (_, cpu) = time_advance(&mut m, SIMULATED, 1e-3);
            let evaluations = m.rhs_evaluations() as f64;
            step_ns[k].push(cpu / (evaluations / 4.0) * 1e9);
            let calls = 20_000;
            let start = thread_cpu();
            let mut sink = 0.0;
            for _ in 0..calls {
                sink += std::hint::black_box(&m).outputs().outer_ring.acceleration[1];
            }
            std::hint::black_box(sink);
            output_ns[k].push((thread_cpu() - start) / calls as f64 * 1e9);
        }
    }
    let base = median(step_ns[1].clone());
    for (k, (n, _)) in cases.iter().enumerate() {
        let step = median(step_ns[k].clone());
        println!(
            "  N = {n:2}: {step:7.0} ns per RK4 step, {:6.0} ns per RHS, {:5.1} ns per RHS per \
             roller, {:6.0} ns per outputs(); step cost {:.2} × N = 17",
            step / 4.0,
            step / 4.0 / *n as f64,
            median(output_ns[k].clone()),
            step / base
        );
    }
    println!();
}

// ---------------------------------------------------------------------------------------------
// 1c. doStep through the C ABI vs the model directly.

/// Receives the log of the C-variadic shim logger (tests/c/logger_shim.c) and drops it.
extern "C" fn quiet_logger(
    _environment: *mut c_void,
    _instance_name: *const c_char,
    _status: Fmi2Status,
    _category: *const c_char,
    _format: *const c_char,
    _message: *const c_char,
) {
}

fn logger() -> Fmi2CallbackLogger {
    shim::logger_with(quiet_logger)
}

fn vr(name: &str) -> u32 {
    VARIABLES
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("{name} is declared"))
        .value_reference
}

/// An initialized co-simulation instance at t = 0 with no stop time; freed on drop.
struct Fmu {
    c: Fmi2Component,
    time: f64,
}

impl Fmu {
    fn new() -> Fmu {
        let callbacks = Fmi2CallbackFunctions {
            logger: Some(logger()),
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: std::ptr::null_mut(),
        };
        let name = CString::new("bench").unwrap();
        let guid = CString::new(GUID).unwrap();
        // SAFETY: valid NUL-terminated strings and callbacks that outlive the call.
        let c = unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                FMI2_CO_SIMULATION,
                guid.as_ptr(),
                c"file:///tmp/resources".as_ptr(),
                &callbacks,
                FMI2_FALSE,
                FMI2_FALSE,
            )
        };
        assert!(!c.is_null());
        // SAFETY: `c` is a live instance.
        unsafe {
            assert_eq!(
                fmi2SetupExperiment(c, FMI2_FALSE, 0.0, 0.0, FMI2_FALSE, 0.0),
                Fmi2Status::Ok
            );
            assert_eq!(fmi2EnterInitializationMode(c), Fmi2Status::Ok);
            assert_eq!(fmi2ExitInitializationMode(c), Fmi2Status::Ok);
        }
        Fmu { c, time: 0.0 }
    }

    fn step(&mut self, h: f64) {
        // SAFETY: `c` is a live instance.
        let status = unsafe { fmi2DoStep(self.c, self.time, h, FMI2_TRUE) };
        assert_eq!(status, Fmi2Status::Ok);
        self.time += h;
    }

    fn get(&self, vrs: &[u32], out: &mut [f64]) {
        // SAFETY: `vrs` and `out` have the same length; `c` is live.
        let status = unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        assert_eq!(status, Fmi2Status::Ok);
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        // SAFETY: `c` is live and freed once.
        unsafe { fmi2FreeInstance(self.c) };
    }
}

fn c_abi_overhead() {
    const SUBSTEPS_TOTAL: usize = 20_000;
    const REPETITIONS: usize = 7;
    let vrs = [
        vr("outerRing.acceleration.z"),
        vr("outerRing.acceleration.y"),
        vr("wheelRailForce"),
    ];
    println!(
        "== one doStep: fmi2DoStep + fmi2GetReal of 3 outputs (outerRing.acceleration.z/y, \
         wheelRailForce) vs Model::advance + outputs() on the model; healthy, h = 1 µs; \
         {SUBSTEPS_TOTAL} substeps per repetition, {REPETITIONS} interleaved repetitions, \
         median thread-CPU ns per doStep; `make profile-abi` counts the overhead in \
         instructions, which resolves it far better"
    );
    for substeps in [1usize, 10, 100] {
        let step = substeps as f64 * 1e-6;
        let count = SUBSTEPS_TOTAL / substeps;
        let (mut through_c, mut direct) = (Vec::new(), Vec::new());
        for _ in 0..REPETITIONS {
            let mut fmu = Fmu::new();
            let start = thread_cpu();
            let out = abi_loop(&mut fmu, &vrs, step, count);
            through_c.push((thread_cpu() - start) / count as f64 * 1e9);
            std::hint::black_box(out);

            let mut m = model(healthy());
            let start = thread_cpu();
            let sink = direct_loop(&mut m, step, count);
            direct.push((thread_cpu() - start) / count as f64 * 1e9);
            std::hint::black_box(sink);
        }
        let (c, d) = (median(through_c), median(direct));
        println!(
            "  {substeps:3} substeps/doStep: C ABI {c:9.0} ns, direct {d:9.0} ns, overhead \
             {:7.0} ns ({:+5.1} %)",
            c - d,
            (c - d) / d * 100.0
        );
    }
    println!();
}

// ---------------------------------------------------------------------------------------------
// 1d. Memory.

fn heap_of_models() {
    println!(
        "== heap (counting global allocator): bytes live after construction and peak during it"
    );
    let cases: [Case; 3] = [
        ("healthy Table 1", healthy),
        ("outer-race defect", outer_defect),
        ("3 defects + track", all_defects_track),
    ];
    for (name, make) in cases {
        let parameters = make();
        let before = heap_mark();
        let mut m = model(parameters);
        let after_new = heap_live() - before;
        let peak_new = heap_peak() - before;
        heap_mark();
        let allocations = ALLOCATIONS.load(Ordering::Relaxed);
        m.advance(1e-3).expect("no divergence");
        let _ = m.outputs();
        let per_step_allocations = ALLOCATIONS.load(Ordering::Relaxed) - allocations;
        println!(
            "  {name:<20} Model::new: live {:8.1} KiB, peak {:8.1} KiB; 1000 substeps + \
             outputs(): {per_step_allocations} allocations",
            after_new as f64 / 1024.0,
            peak_new as f64 / 1024.0
        );
        drop(m);
    }
    let before = heap_mark();
    let mut fmu = Fmu::new();
    let live_init = heap_live() - before;
    let peak_init = heap_peak() - before;
    let allocations = ALLOCATIONS.load(Ordering::Relaxed);
    let mut out = [0.0; 1];
    for _ in 0..1000 {
        fmu.step(1e-6);
        fmu.get(&[vr("outerRing.acceleration.z")], &mut out);
    }
    let step_allocations = ALLOCATIONS.load(Ordering::Relaxed) - allocations;
    println!(
        "  C ABI instance (healthy): instantiate + initialize live {:.1} KiB, peak {:.1} KiB; \
         1000 × (doStep 1 µs + GetReal): {step_allocations} allocations, live after {:.1} KiB",
        live_init as f64 / 1024.0,
        peak_init as f64 / 1024.0,
        (heap_live() - before) as f64 / 1024.0
    );
    drop(fmu);
    // RSS of a fresh process (this one has run the timing loops already).
    let exe = std::env::current_exe().expect("own path");
    let child = std::process::Command::new(exe)
        .arg("--memory-child")
        .output()
        .expect("memory child runs");
    print!("{}", String::from_utf8_lossy(&child.stdout));
    println!();
}

fn memory_child() {
    let (rss0, hwm0) = (rss_kb("VmRSS:"), rss_kb("VmHWM:"));
    let mut fmu = Fmu::new();
    let mut out = [0.0; 1];
    for _ in 0..1000 {
        fmu.step(1e-6);
        fmu.get(&[vr("outerRing.acceleration.z")], &mut out);
    }
    let (rss1, hwm1) = (rss_kb("VmRSS:"), rss_kb("VmHWM:"));
    println!(
        "  fresh process, C ABI instantiate + initialize + 1000 doSteps: VmRSS {rss0} -> {rss1} \
         kB (+{} kB), VmHWM {hwm0} -> {hwm1} kB (+{} kB)",
        rss1 as i64 - rss0 as i64,
        hwm1 as i64 - hwm0 as i64
    );
    drop(fmu);
}

// ---------------------------------------------------------------------------------------------
// 2. Accuracy–cost study.

const SAMPLE: f64 = 10e-6;
const SIM_END: f64 = 0.2;
const DISCARD: f64 = 0.05;
/// Demodulation band of the squared envelope (examples/demo.py: 0.2–0.8 of Nyquist at 100 kHz).
const BAND: (f64, f64) = (10e3, 40e3);
const SPECTRUM_MAX: f64 = 1000.0;

struct Run {
    samples: Vec<f64>,
    wall: f64,
    outer_race_pass: f64,
}

/// Outer-ring vertical acceleration every 10 µs after the first 0.05 s, at substep `h`.
fn run_sampled(mut parameters: Parameters, h: f64) -> Result<Run, ModelError> {
    parameters.substep_size = h;
    let mut m = Model::new(parameters, Inputs::default())?;
    let count = (SIM_END / SAMPLE).round() as usize;
    let skip = (DISCARD / SAMPLE).round() as usize;
    let mut samples = Vec::with_capacity(count - skip);
    let start = thread_cpu();
    let isa = Isa::of_process().isa;
    for k in 0..count {
        advance(isa, &mut m, SAMPLE, &InputDerivatives::default())?;
        if k + 1 > skip {
            samples.push(m.outputs().outer_ring.acceleration[1]);
        }
    }
    Ok(Run {
        samples,
        wall: thread_cpu() - start,
        outer_race_pass: m.outputs().frequencies.outer_race_pass,
    })
}

fn rms(x: &[f64]) -> f64 {
    let mean = x.iter().sum::<f64>() / x.len() as f64;
    (x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / x.len() as f64).sqrt()
}

/// One-sided amplitude spectrum of the mean-free squared envelope: FFT band-pass (brick wall,
/// `BAND`) → analytic signal → |·|² → minus mean → Hann window → |FFT|, scaled so a sinusoidal
/// modulation of amplitude A gives a line ≈ A. Returns (bin spacing [Hz], spectrum).
fn squared_envelope_spectrum(x: &[f64], fs: f64) -> (f64, Vec<f64>) {
    let n = x.len();
    let mean = x.iter().sum::<f64>() / n as f64;
    let mut planner = FftPlanner::<f64>::new();
    let forward = planner.plan_fft_forward(n);
    let inverse = planner.plan_fft_inverse(n);
    let mut buffer: Vec<Complex<f64>> = x.iter().map(|&v| Complex::new(v - mean, 0.0)).collect();
    forward.process(&mut buffer);
    let df = fs / n as f64;
    for (k, b) in buffer.iter_mut().enumerate() {
        let f = k as f64 * df;
        // Analytic signal: keep positive frequencies in the band, doubled; drop the rest.
        *b = if k < n.div_ceil(2) && f >= BAND.0 && f <= BAND.1 {
            *b * 2.0
        } else {
            Complex::new(0.0, 0.0)
        };
    }
    inverse.process(&mut buffer);
    let envelope: Vec<f64> = buffer.iter().map(|c| (c / n as f64).norm_sqr()).collect();
    let envelope_mean = envelope.iter().sum::<f64>() / n as f64;
    let mut window_sum = 0.0;
    let mut windowed: Vec<Complex<f64>> = envelope
        .iter()
        .enumerate()
        .map(|(k, &e)| {
            let w = 0.5 - 0.5 * (std::f64::consts::TAU * k as f64 / n as f64).cos();
            window_sum += w;
            Complex::new((e - envelope_mean) * w, 0.0)
        })
        .collect();
    forward.process(&mut windowed);
    let spectrum = windowed[..n / 2 + 1]
        .iter()
        .map(|c| 2.0 * c.norm() / window_sum)
        .collect();
    (df, spectrum)
}

/// Largest line in [lo, hi] Hz, refined by a parabola through the three bins around it:
/// (frequency [Hz], height).
fn line_in(df: f64, s: &[f64], lo: f64, hi: f64) -> (f64, f64) {
    let top = ((hi / df) as usize).min(s.len() - 2);
    let first = ((lo / df).ceil() as usize).max(1);
    let k = (first..=top)
        .max_by(|&a, &b| s[a].total_cmp(&s[b]))
        .unwrap();
    let (a, b, c) = (s[k - 1], s[k], s[k + 1]);
    let denominator = a - 2.0 * b + c;
    let offset = if denominator != 0.0 {
        0.5 * (a - c) / denominator
    } else {
        0.0
    };
    ((k as f64 + offset) * df, b - 0.25 * (a - c) * offset)
}

/// Lowest frequency searched for the main line (the Hann window's leakage of the slow
/// envelope trend dominates the first bins).
const LINE_MIN: f64 = 20.0;

fn accuracy() {
    let substeps = [0.5e-6, 1e-6, 2e-6, 5e-6, 10e-6];
    let reference_h = 0.25e-6;
    println!(
        "== accuracy vs cost: outer-ring vertical acceleration, {SIM_END} s simulated, first \
         {DISCARD} s discarded, sampled every 10 µs; reference h = 0.25 µs"
    );
    println!(
        "   RMS error = |RMS_h − RMS_ref| / RMS_ref (mean removed); time error = ‖a_h − a_ref‖₂ / \
         ‖a_ref‖₂ sample by sample; spectrum error = ‖S_h − S_ref‖₂ / ‖S_ref‖₂ of the squared \
         envelope spectra 0–{SPECTRUM_MAX} Hz (band {}–{} kHz, Hann); line = largest line \
         {LINE_MIN}–{SPECTRUM_MAX} Hz, f_o-line = largest line within ±10 % of the outer-race pass \
         frequency f_o (frequency and height error)",
        BAND.0 / 1e3,
        BAND.1 / 1e3
    );
    let cases: [Case; 2] = [("healthy", healthy), ("outer-race defect", outer_defect)];
    for (name, make) in cases {
        let derived = make().derive(Inputs::default().car_body_load).unwrap();
        println!(
            "-- {name}: Parameters::derive stable_substep = {:.3e} s",
            derived.stable_substep
        );
        let reference = run_sampled(make(), reference_h).expect("reference runs");
        let fs = 1.0 / SAMPLE;
        let (df, s_ref) = squared_envelope_spectrum(&reference.samples, fs);
        let top = (SPECTRUM_MAX / df) as usize;
        let (line_ref, _) = line_in(df, &s_ref, LINE_MIN, SPECTRUM_MAX);
        let f_o = reference.outer_race_pass;
        let (fo_ref, fo_height_ref) = line_in(df, &s_ref, 0.9 * f_o, 1.1 * f_o);
        let rms_ref = rms(&reference.samples);
        println!(
            "   h = 0.25 µs (reference): RMS {rms_ref:.4e} m/s², main line {line_ref:.1} Hz \
             (f_o = {f_o:.1} Hz, line near f_o {fo_ref:.1} Hz height {fo_height_ref:.3e}, bin \
             {df:.2} Hz), thread CPU {:.2} s → RTF (CPU) {:.2}",
            reference.wall,
            reference.wall / SIM_END
        );
        println!(
            "   {:>8} {:>10} {:>10} {:>10} {:>10} {:>10} {:>10} {:>11} {:>9}",
            "h [µs]",
            "RMS err %",
            "time err %",
            "spec err %",
            "line [Hz]",
            "Δline Hz",
            "Δf_o-line",
            "f_o-height%",
            "RTF (CPU)"
        );
        for &h in &substeps {
            match run_sampled(make(), h) {
                Ok(run) => {
                    let (_, s) = squared_envelope_spectrum(&run.samples, fs);
                    let spectrum_error = (0..=top)
                        .map(|k| (s[k] - s_ref[k]).powi(2))
                        .sum::<f64>()
                        .sqrt()
                        / (0..=top).map(|k| s_ref[k].powi(2)).sum::<f64>().sqrt();
                    let time_error = run
                        .samples
                        .iter()
                        .zip(&reference.samples)
                        .map(|(a, b)| (a - b).powi(2))
                        .sum::<f64>()
                        .sqrt()
                        / reference.samples.iter().map(|b| b * b).sum::<f64>().sqrt();
                    let (line, _) = line_in(df, &s, LINE_MIN, SPECTRUM_MAX);
                    let (fo, fo_height) = line_in(df, &s, 0.9 * f_o, 1.1 * f_o);
                    println!(
                        "   {:8.2} {:10.4} {:10.4} {:10.4} {:10.1} {:10.2} {:10.2} {:11.3} {:8.3}",
                        h * 1e6,
                        (rms(&run.samples) / rms_ref - 1.0).abs() * 100.0,
                        time_error * 100.0,
                        spectrum_error * 100.0,
                        line,
                        line - line_ref,
                        fo - fo_ref,
                        (fo_height / fo_height_ref - 1.0) * 100.0,
                        run.wall / SIM_END
                    );
                }
                Err(error) => println!("   {:8.2} refused/diverged: {error}", h * 1e6),
            }
        }
        stability_limit(name, make);
    }
    println!();
}

/// Largest substep (bisection to 1 %) for which 20 ms run without `Diverged` and `derive`
/// accepts the substep.
fn stability_limit(name: &str, make: fn() -> Parameters) {
    let runs = |h: f64| -> Result<(), ModelError> {
        let mut p = make();
        p.substep_size = h;
        let mut m = Model::new(p, Inputs::default())?;
        for _ in 0..20 {
            m.advance(1e-3)?;
        }
        Ok(())
    };
    let (mut good, mut bad) = (1e-6_f64, 1e-4_f64);
    let mut last_refusal = String::new();
    while bad / good > 1.01 {
        let mid = (good * bad).sqrt();
        match runs(mid) {
            Ok(()) => good = mid,
            Err(e) => {
                last_refusal = e.to_string();
                bad = mid;
            }
        }
    }
    println!(
        "   stability limit ({name}): largest accepted and non-diverging h ≈ {:.3e} s (next \
         larger refused: {})",
        good,
        last_refusal.chars().take(140).collect::<String>()
    );
}

// ---------------------------------------------------------------------------------------------

fn profile_only(case: Option<&str>, seconds: Option<&str>) {
    let seconds: f64 = seconds.map_or(0.02, |s| s.parse().expect("--profile-only CASE SECONDS"));
    let parameters = match case {
        Some("outer") => outer_defect(),
        Some("defects-track") => all_defects_track(),
        Some("creep") => healthy_with_creep(),
        Some("flat") => healthy_with_wheel_flat(),
        Some("polygon") => healthy_with_polygonal_wheel(),
        Some("flexible-track") => healthy_on_flexible_track(),
        Some("file-track") => healthy_on_file_track(),
        None | Some("healthy") => healthy(),
        Some(other) => panic!(
            "--profile-only {other}: unknown case (healthy, outer, defects-track, creep, flat, \
             polygon, flexible-track, file-track)"
        ),
    };
    let mut m = model(parameters);
    let (wall, cpu) = time_advance(&mut m, seconds, 1e-3);
    println!(
        "profile-only: {seconds} s {} in {wall:.3} s wall, {cpu:.3} s thread CPU, {} RHS \
         evaluations, on the {} instruction-set path",
        case.unwrap_or("healthy"),
        m.rhs_evaluations(),
        Isa::of_process().isa.name()
    );
}

/// The C-ABI loop of `c_abi_overhead`, on its own for callgrind (`--abi-instructions`).
#[inline(never)]
fn abi_loop(fmu: &mut Fmu, vrs: &[u32; 3], step: f64, count: usize) -> [f64; 3] {
    let mut out = [0.0; 3];
    for _ in 0..count {
        fmu.step(step);
        fmu.get(vrs, &mut out);
    }
    out
}

/// The direct loop of `c_abi_overhead`, on its own for callgrind.
#[inline(never)]
fn direct_loop(m: &mut Model, step: f64, count: usize) -> [f64; 3] {
    let mut sink = [0.0; 3];
    for _ in 0..count {
        // The FMU's path, as fmi2DoStep takes it.
        advance(Isa::of_process().isa, m, step, &InputDerivatives::default())
            .expect("no divergence");
        let o = m.outputs();
        sink = [
            o.outer_ring.acceleration[1],
            o.outer_ring.acceleration[0],
            o.wheel_rail_force,
        ];
    }
    sink
}

/// Both loops for 2000 substeps in doSteps of `substeps` substeps (1, 10, 100), for
/// `valgrind --tool=callgrind --collect-atstart=no --toggle-collect='*abi_loop*'
/// --toggle-collect='*direct_loop*'` (instructions per doStep = inclusive Ir / doSteps).
fn abi_instructions(substeps: usize) {
    let vrs = [
        vr("outerRing.acceleration.z"),
        vr("outerRing.acceleration.y"),
        vr("wheelRailForce"),
    ];
    let count = 2000 / substeps;
    let mut fmu = Fmu::new();
    let mut m = model(healthy());
    let a = abi_loop(&mut fmu, &vrs, substeps as f64 * 1e-6, count);
    let b = direct_loop(&mut m, substeps as f64 * 1e-6, count);
    assert_eq!(a, b, "same results through the C ABI and directly");
    println!("abi-instructions: {substeps} substeps per doStep, {count} doSteps each");
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let has = |flag: &str| args.iter().any(|a| a == flag);
    if let Some(k) = args.iter().position(|a| a == "--abi-instructions") {
        let substeps = args.get(k + 1).and_then(|v| v.parse().ok()).unwrap_or(1);
        abi_instructions(substeps);
        return;
    }
    if has("--memory-child") {
        memory_child();
        return;
    }
    if let Some(k) = args.iter().position(|a| a == "--profile-only") {
        profile_only(
            args.get(k + 1).map(String::as_str),
            args.get(k + 2).map(String::as_str),
        );
        return;
    }
    machine();
    if has("--accuracy") {
        accuracy();
        return;
    }
    real_time_factors();
    if has("--rtf-only") {
        return;
    }
    two_thread_throughput();
    roller_scaling();
    c_abi_overhead();
    heap_of_models();
}

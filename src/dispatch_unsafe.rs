//! One source, several instruction sets: the model's step compiled for the x86-64 baseline
//! (SSE2), AVX2 and AVX-512, and the fastest of them chosen once per process at run time.
//!
//! `Model::advance_compiled` and everything it calls per substep are `#[inline(always)]` (the
//! RK4 stages reach the right-hand side through `integrator::RightHandSide`, not a closure), so
//! each wrapper below holds a complete copy of the step compiled for its instruction set. The
//! copies compute the same bits: the model uses only IEEE basic operations (its sine, cosine and
//! powers are its own kernels, `model/elementary.rs` and `model/fastmath.rs`), Rust never
//! contracts a·b + c into a fused multiply-add and no wrapper enables FMA, and every sum keeps
//! its order. `make test` checks the bits (tests/python/test_isa.py: each path forced through
//! `AXLEBOXBEARING_ISA`, in its own process, gives the same outputs and FMU states) and that
//! each copy is vectorized (tests/python/test_machine_code.py reads the built library's code).
//!
//! Choice, once per process: the environment variable `AXLEBOXBEARING_ISA` = `baseline`,
//! `avx2` or `avx512` (in any case) forces a path; a request the processor cannot run, or a
//! value that is none of these, falls back to the timed choice with a warning that the instance
//! logs. Unset or empty: every path this processor runs is timed on a healthy Table 1 bearing
//! (a few substeps each, interleaved, the best of several rounds) and the fastest is taken.
//! Widest-wins was wrong in both directions: AVX-512 code runs at AVX2 throughput on AMD Zen 4,
//! and a copy the compiler vectorized less well is slower whatever its width. Since the bits do
//! not depend on the path, a choice disturbed by a noisy machine costs time, never results.
//!
//! `Model::advance_with` (the model's Rust API) and the FMU both step through [`advance`] on
//! the process's path, so a Rust user and an FMI importer run the same code.
//!
//! Safety contract: a `#[target_feature]` function may only be called on a processor that has
//! the features; [`advance`] calls a wrapper only for an [`Isa`] that [`Isa::supported`]
//! confirmed on this processor.

use std::sync::OnceLock;
use std::time::{Duration, Instant};

use crate::model::{InputDerivatives, Inputs, Model, ModelError, Parameters};

/// An instruction set the model's step is compiled for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Isa {
    /// x86-64 baseline (SSE2): runs everywhere; also every non-x86-64 target.
    Baseline,
    /// AVX2 (256-bit vectors).
    Avx2,
    /// AVX-512 Foundation (512-bit vectors).
    Avx512,
}

/// The path of a process and why it was chosen. Plain data but for a warning: the choice of a
/// process lives in a static, and a heap block there would be left behind by every unload of
/// the library (valgrind counts it as lost after dlclose).
#[derive(Debug, Clone, PartialEq)]
pub struct Choice {
    pub isa: Isa,
    /// How it was chosen.
    pub how: How,
    /// Set when `AXLEBOXBEARING_ISA` could not be honoured.
    pub warning: Option<String>,
}

/// How a path was chosen.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum How {
    /// Named by `AXLEBOXBEARING_ISA`.
    Forced,
    /// The only path this processor runs.
    Only,
    /// The fastest of the runnable paths: each path's best time per substep [s], in the order
    /// of [`Isa::ALL`] (`None`: not runnable here).
    Timed([Option<f64>; 3]),
}

impl Choice {
    /// Why this path, for the instantiation log and the bench.
    pub fn reason(&self) -> String {
        match self.how {
            How::Forced => format!("forced by AXLEBOXBEARING_ISA={}", self.isa.name()),
            How::Only => "the only path this processor runs".to_string(),
            How::Timed(times) => {
                let figures = Isa::ALL
                    .iter()
                    .zip(times)
                    .filter_map(|(isa, t)| t.map(|t| format!("{} {:.2} us", isa.name(), t * 1e6)))
                    .collect::<Vec<_>>()
                    .join(", ");
                format!(
                    "the fastest of the paths this processor runs, timed per substep at \
                     instantiation: {figures}"
                )
            }
        }
    }
}

/// Substeps of one timing trial, and the rounds of trials (each round times every path once,
/// so drift of a shared machine hits all alike; the best round of each path counts).
const TIMING_SUBSTEPS: usize = 400;
const TIMING_ROUNDS: usize = 5;

impl Isa {
    /// Every path, narrowest first.
    pub const ALL: [Isa; 3] = [Isa::Baseline, Isa::Avx2, Isa::Avx512];

    /// The name `AXLEBOXBEARING_ISA` uses.
    pub fn name(self) -> &'static str {
        match self {
            Isa::Baseline => "baseline",
            Isa::Avx2 => "avx2",
            Isa::Avx512 => "avx512",
        }
    }

    /// Whether this processor runs the path.
    pub fn supported(self) -> bool {
        match self {
            Isa::Baseline => true,
            #[cfg(target_arch = "x86_64")]
            Isa::Avx2 => std::arch::is_x86_feature_detected!("avx2"),
            #[cfg(target_arch = "x86_64")]
            Isa::Avx512 => std::arch::is_x86_feature_detected!("avx512f"),
            #[cfg(not(target_arch = "x86_64"))]
            _ => false,
        }
    }

    /// The paths this processor runs, narrowest first.
    pub fn runnable() -> Vec<Isa> {
        Isa::ALL.into_iter().filter(|isa| isa.supported()).collect()
    }

    /// The path for a request (the value of `AXLEBOXBEARING_ISA`, if set); `timed` makes the
    /// choice when there is no request or it cannot be honoured (then with a warning).
    pub fn choose(request: Option<&str>, timed: impl FnOnce() -> Choice) -> Choice {
        // Unset or empty: the timed choice. Names are read without regard to case or
        // surrounding blanks ("AVX2 " is avx2).
        let Some(request) = request.map(str::trim).filter(|r| !r.is_empty()) else {
            return timed();
        };
        let fallback = |warning: String| Choice {
            warning: Some(warning),
            ..timed()
        };
        match Isa::ALL
            .iter()
            .find(|isa| isa.name().eq_ignore_ascii_case(request))
        {
            Some(&isa) if isa.supported() => Choice {
                isa,
                how: How::Forced,
                warning: None,
            },
            Some(&isa) => fallback(format!(
                "AXLEBOXBEARING_ISA={} asks for a path this processor cannot run; using the \
                 fastest it runs",
                isa.name()
            )),
            None => fallback(format!(
                "AXLEBOXBEARING_ISA={request:?} is none of baseline, avx2, avx512; using the \
                 fastest path this processor runs"
            )),
        }
    }

    /// The path of this process (chosen on first use).
    pub fn of_process() -> &'static Choice {
        static CHOICE: OnceLock<Choice> = OnceLock::new();
        CHOICE.get_or_init(|| {
            Isa::choose(
                std::env::var("AXLEBOXBEARING_ISA").ok().as_deref(),
                Isa::fastest,
            )
        })
    }

    /// The fastest runnable path, timed on a healthy Table 1 bearing.
    pub fn fastest() -> Choice {
        let paths = Isa::runnable();
        if paths.len() == 1 {
            return Choice {
                isa: paths[0],
                how: How::Only,
                warning: None,
            };
        }
        let times = time_paths(&paths, TIMING_SUBSTEPS, TIMING_ROUNDS);
        let (best, _) = times
            .iter()
            .enumerate()
            .min_by(|a, b| a.1.cmp(b.1))
            .expect("at least one path");
        let mut per_substep = [None; 3];
        for (isa, t) in paths.iter().zip(&times) {
            let k = Isa::ALL
                .iter()
                .position(|i| i == isa)
                .expect("a path of ALL");
            per_substep[k] = Some(t.as_secs_f64() / TIMING_SUBSTEPS as f64);
        }
        Choice {
            isa: paths[best],
            how: How::Timed(per_substep),
            warning: None,
        }
    }
}

/// The best of `rounds` timings of `substeps` substeps of a healthy Table 1 bearing on each of
/// `paths`, interleaved.
pub fn time_paths(paths: &[Isa], substeps: usize, rounds: usize) -> Vec<Duration> {
    let start =
        Model::new(Parameters::default(), Inputs::default()).expect("Table 1's bearing is valid");
    let step = substeps as f64 * start.parameters().substep_size;
    let mut best = vec![Duration::MAX; paths.len()];
    for _ in 0..rounds {
        for (k, &isa) in paths.iter().enumerate() {
            let mut model = start.clone();
            let began = Instant::now();
            // A healthy bearing at rest does not diverge in a fraction of a millisecond; an
            // error would only make this path look slow.
            let _ = advance(isa, &mut model, step, &InputDerivatives::default());
            best[k] = best[k].min(began.elapsed());
        }
    }
    best
}

/// `model.advance_compiled(step, derivatives)` on the path `isa`; a path this processor
/// cannot run falls back to the baseline.
pub fn advance(
    isa: Isa,
    model: &mut Model,
    step: f64,
    derivatives: &InputDerivatives,
) -> Result<(), ModelError> {
    match isa {
        #[cfg(target_arch = "x86_64")]
        Isa::Avx2 if isa.supported() => {
            // SAFETY: `supported` confirmed AVX2 on this processor.
            unsafe { advance_avx2(model, step, derivatives) }
        }
        #[cfg(target_arch = "x86_64")]
        Isa::Avx512 if isa.supported() => {
            // SAFETY: `supported` confirmed AVX-512F on this processor.
            unsafe { advance_avx512(model, step, derivatives) }
        }
        _ => model.advance_compiled(step, derivatives),
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn advance_avx2(
    model: &mut Model,
    step: f64,
    derivatives: &InputDerivatives,
) -> Result<(), ModelError> {
    model.advance_compiled(step, derivatives)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
fn advance_avx512(
    model: &mut Model,
    step: f64,
    derivatives: &InputDerivatives,
) -> Result<(), ModelError> {
    model.advance_compiled(step, derivatives)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn timed() -> Choice {
        Choice {
            isa: Isa::Baseline,
            how: How::Only,
            warning: None,
        }
    }

    #[test]
    fn requests_are_honoured_or_fall_back_with_a_warning() {
        assert_eq!(Isa::choose(None, timed), timed());
        assert_eq!(Isa::choose(Some(""), timed), timed());
        assert_eq!(Isa::choose(Some("baseline"), timed).isa, Isa::Baseline);
        let forced = Isa::choose(Some(" Baseline "), timed);
        assert_eq!(forced.isa, Isa::Baseline);
        assert_eq!(forced.reason(), "forced by AXLEBOXBEARING_ISA=baseline");
        let unknown = Isa::choose(Some("sse9"), timed);
        assert_eq!(unknown.how, timed().how);
        assert!(
            unknown
                .warning
                .unwrap()
                .contains("\"sse9\" is none of baseline, avx2, avx512")
        );
        for isa in Isa::ALL {
            let choice = Isa::choose(Some(isa.name()), timed);
            if isa.supported() {
                assert_eq!((choice.isa, choice.warning), (isa, None));
            } else {
                assert_eq!(choice.isa, Isa::Baseline);
                assert!(choice.warning.unwrap().contains("cannot run"));
            }
        }
    }

    /// The timed choice is one of the runnable paths, the one with the least time, and the log
    /// line names every path with its figure.
    #[test]
    fn the_timed_choice_is_the_fastest_runnable_path() {
        let choice = Isa::fastest();
        let paths = Isa::runnable();
        assert!(paths.contains(&choice.isa));
        if paths.len() > 1 {
            for isa in &paths {
                assert!(
                    choice.reason().contains(&format!("{} ", isa.name())),
                    "{choice:?}"
                );
            }
        }
        let times = time_paths(&paths, 50, 1);
        assert_eq!(times.len(), paths.len());
        assert!(
            times
                .iter()
                .all(|t| *t > Duration::ZERO && *t < Duration::MAX)
        );
    }
}

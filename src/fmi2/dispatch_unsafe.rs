//! One source, several instruction sets: the model's step compiled for the x86-64 baseline
//! (SSE2), AVX2 and AVX-512, and chosen once per process at run time.
//!
//! `Model::advance_with` and everything it calls per substep are `#[inline(always)]` (the RK4
//! stages reach the right-hand side through `integrator::RightHandSide`, not a closure), so each
//! wrapper below holds a complete copy of the step compiled for its instruction set. The copies
//! compute the same bits: the model uses only IEEE basic operations (its sine, cosine and powers
//! are its own kernels, `model/elementary.rs`), Rust never contracts a·b + c into a fused
//! multiply-add and no wrapper enables FMA, and every sum keeps its order. `make test` checks it
//! (tests/python/test_isa.py: each path forced through `AXLEBOXBEARING_ISA`, in its own process,
//! gives the same outputs and FMU states bit for bit).
//!
//! Choice: the widest path the processor supports (`is_x86_feature_detected!`), unless the
//! environment variable `AXLEBOXBEARING_ISA` = `baseline`, `avx2` or `avx512` (in any case)
//! asks for another; a request the processor cannot run, or a value that is none of these,
//! falls back to the detected path with a warning that the instance logs. The choice is made
//! once per process.
//!
//! Safety contract: a `#[target_feature]` function may only be called on a processor that has
//! the features; [`advance`] calls a wrapper only for an [`Isa`] that [`Isa::supported`]
//! confirmed on this processor.

use std::sync::OnceLock;

use crate::model::{InputDerivatives, Model, ModelError};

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

    /// The widest supported path.
    pub fn detected() -> Isa {
        *Isa::ALL
            .iter()
            .rev()
            .find(|isa| isa.supported())
            .unwrap_or(&Isa::Baseline)
    }

    /// The path for a request (the value of `AXLEBOXBEARING_ISA`, if set), and a warning when
    /// the request cannot be honoured.
    pub fn choose(request: Option<&str>) -> (Isa, Option<String>) {
        let detected = Isa::detected();
        // Unset or empty: the detected path. Names are read without regard to case or
        // surrounding blanks ("AVX2 " is avx2).
        let Some(request) = request.map(str::trim).filter(|r| !r.is_empty()) else {
            return (detected, None);
        };
        match Isa::ALL
            .iter()
            .find(|isa| isa.name().eq_ignore_ascii_case(request))
        {
            Some(&isa) if isa.supported() => (isa, None),
            Some(&isa) => (
                detected,
                Some(format!(
                    "AXLEBOXBEARING_ISA={} asks for a path this processor cannot run; using {}",
                    isa.name(),
                    detected.name()
                )),
            ),
            None => (
                detected,
                Some(format!(
                    "AXLEBOXBEARING_ISA={request:?} is none of baseline, avx2, avx512; using {}",
                    detected.name()
                )),
            ),
        }
    }

    /// The path of this process (chosen on first use), and the warning of that choice, if any.
    pub fn of_process() -> (Isa, Option<&'static str>) {
        static CHOICE: OnceLock<(Isa, Option<String>)> = OnceLock::new();
        let (isa, warning) =
            CHOICE.get_or_init(|| Isa::choose(std::env::var("AXLEBOXBEARING_ISA").ok().as_deref()));
        (*isa, warning.as_deref())
    }
}

/// `model.advance_with(step, derivatives)` on the path `isa`; a path this processor cannot
/// run falls back to the baseline.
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
        _ => model.advance_with(step, derivatives),
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn advance_avx2(
    model: &mut Model,
    step: f64,
    derivatives: &InputDerivatives,
) -> Result<(), ModelError> {
    model.advance_with(step, derivatives)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
fn advance_avx512(
    model: &mut Model,
    step: f64,
    derivatives: &InputDerivatives,
) -> Result<(), ModelError> {
    model.advance_with(step, derivatives)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn requests_are_honoured_or_fall_back_with_a_warning() {
        assert_eq!(Isa::choose(None), (Isa::detected(), None));
        assert_eq!(Isa::choose(Some("baseline")), (Isa::Baseline, None));
        assert_eq!(Isa::choose(Some(" Baseline ")), (Isa::Baseline, None));
        assert_eq!(Isa::choose(Some("")), (Isa::detected(), None));
        let (isa, warning) = Isa::choose(Some("sse9"));
        assert_eq!(isa, Isa::detected());
        assert!(
            warning
                .unwrap()
                .contains("\"sse9\" is none of baseline, avx2, avx512")
        );
        for isa in Isa::ALL {
            let (chosen, warning) = Isa::choose(Some(isa.name()));
            if isa.supported() {
                assert_eq!((chosen, warning), (isa, None));
            } else {
                assert_eq!(chosen, Isa::detected());
                assert!(warning.unwrap().contains("cannot run"));
            }
        }
    }
}

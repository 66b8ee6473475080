//! The instruction-set dispatch: which compiled variant of the kernel runs, chosen once at run
//! time. All the `unsafe` of the dispatch is here: calling a `#[target_feature]` variant is sound
//! only on a CPU that has the features, which [`Isa::available`] checks first.

use super::BatchState;
use super::kernel::{Law, Pass, vector_pass};

/// The compiled variants of the kernel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Isa {
    /// Whatever the crate is compiled for (SSE2 on baseline x86-64).
    Baseline,
    /// AVX2 (and FMA, which the kernel never uses, but which every AVX2 machine has).
    #[cfg(target_arch = "x86_64")]
    Avx2,
    /// AVX-512 F, DQ and VL.
    #[cfg(target_arch = "x86_64")]
    Avx512,
}

impl Isa {
    pub(super) fn name(self) -> &'static str {
        match self {
            #[cfg(target_arch = "x86_64")]
            Isa::Baseline => "x86-64 baseline",
            #[cfg(not(target_arch = "x86_64"))]
            Isa::Baseline => std::env::consts::ARCH,
            #[cfg(target_arch = "x86_64")]
            Isa::Avx2 => "avx2",
            #[cfg(target_arch = "x86_64")]
            Isa::Avx512 => "avx512",
        }
    }

    /// Whether this machine can run the variant.
    pub(super) fn available(self) -> bool {
        match self {
            Isa::Baseline => true,
            #[cfg(target_arch = "x86_64")]
            Isa::Avx2 => is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma"),
            #[cfg(target_arch = "x86_64")]
            Isa::Avx512 => {
                is_x86_feature_detected!("avx512f")
                    && is_x86_feature_detected!("avx512dq")
                    && is_x86_feature_detected!("avx512vl")
            }
        }
    }
}

/// The best variant this machine runs, detected once.
pub(super) fn detected() -> Isa {
    static DETECTED: std::sync::OnceLock<Isa> = std::sync::OnceLock::new();
    *DETECTED.get_or_init(|| {
        #[cfg(target_arch = "x86_64")]
        for isa in [Isa::Avx512, Isa::Avx2] {
            if isa.available() {
                return isa;
            }
        }
        Isa::Baseline
    })
}

/// Runs the vector pass of law `L` with the variant `isa`.
pub(super) fn run<L: Law>(
    isa: Isa,
    pass: &Pass,
    state: &mut BatchState,
    backup: &mut Vec<f64>,
    fallback: &mut Vec<usize>,
) {
    assert!(isa.available(), "{} is not available on this machine", isa.name());
    match isa {
        Isa::Baseline => vector_pass_baseline::<L>(pass, state, backup, fallback),
        // SAFETY: the machine has the variant's target features (checked above).
        #[cfg(target_arch = "x86_64")]
        Isa::Avx2 => unsafe { vector_pass_avx2::<L>(pass, state, backup, fallback) },
        // SAFETY: as above.
        #[cfg(target_arch = "x86_64")]
        Isa::Avx512 => unsafe { vector_pass_avx512::<L>(pass, state, backup, fallback) },
    }
}

/// The variant for whatever the crate is compiled for.
fn vector_pass_baseline<L: Law>(pass: &Pass, state: &mut BatchState, backup: &mut Vec<f64>, fallback: &mut Vec<usize>) {
    vector_pass::<L>(pass, state, backup, fallback);
}

/// # Safety
///
/// The CPU must support AVX2 and FMA.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn vector_pass_avx2<L: Law>(
    pass: &Pass,
    state: &mut BatchState,
    backup: &mut Vec<f64>,
    fallback: &mut Vec<usize>,
) {
    vector_pass::<L>(pass, state, backup, fallback);
}

/// # Safety
///
/// The CPU must support AVX-512 F, DQ and VL.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512dq,avx512vl")]
unsafe fn vector_pass_avx512<L: Law>(
    pass: &Pass,
    state: &mut BatchState,
    backup: &mut Vec<f64>,
    fallback: &mut Vec<usize>,
) {
    vector_pass::<L>(pass, state, backup, fallback);
}

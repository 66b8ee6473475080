//! The instruction-set dispatch: which compiled variant of the kernel runs, chosen once at run
//! time. All the `unsafe` of the dispatch is here: calling a `#[target_feature]` variant is sound
//! only on a CPU that has the features, which [`Isa::available`] checks first.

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

/// A computation compiled once per variant: its `run` is always inlined, so each variant's
/// wrapper below compiles it whole with that variant's target features.
pub(super) trait Kernel {
    /// Does the work.
    fn run(&mut self);
}

/// Runs `kernel` with the variant `isa`.
pub(super) fn run<K: Kernel>(isa: Isa, kernel: &mut K) {
    assert!(isa.available(), "{} is not available on this machine", isa.name());
    match isa {
        Isa::Baseline => kernel.run(),
        // SAFETY: the machine has the variant's target features (checked above).
        #[cfg(target_arch = "x86_64")]
        Isa::Avx2 => unsafe { run_avx2(kernel) },
        // SAFETY: as above.
        #[cfg(target_arch = "x86_64")]
        Isa::Avx512 => unsafe { run_avx512(kernel) },
    }
}

/// Whether [`run_vector_only`] has a variant for `isa`: on x86-64 the AVX2 and AVX-512 ones, not
/// the baseline; elsewhere the baseline (on aarch64 NEON is the baseline).
pub(super) fn has_vector_variant(isa: Isa) -> bool {
    #[cfg(target_arch = "x86_64")]
    return isa != Isa::Baseline;
    #[cfg(not(target_arch = "x86_64"))]
    return isa == Isa::Baseline;
}

/// [`run`] for a kernel so large that three variants would cost more compile time than they
/// gain: the x86-64 baseline variant (SSE2, for CPUs older than AVX2, about 2013) is the one
/// left out, since AVX-512 runs the adaptive kernel 1.5× faster than AVX2 (`cargo bench --bench
/// lanes_adaptive`), and a machine without AVX2 runs the scalar method instead.
///
/// # Panics
///
/// If `isa` is not available here or [`has_vector_variant`] says it has no variant.
pub(super) fn run_vector_only<K: Kernel>(isa: Isa, kernel: &mut K) {
    assert!(isa.available(), "{} is not available on this machine", isa.name());
    assert!(has_vector_variant(isa), "no {} variant of this kernel", isa.name());
    match isa {
        #[cfg(target_arch = "x86_64")]
        Isa::Baseline => unreachable!("checked above"),
        #[cfg(not(target_arch = "x86_64"))]
        Isa::Baseline => kernel.run(),
        // SAFETY: the machine has the variant's target features (checked above).
        #[cfg(target_arch = "x86_64")]
        Isa::Avx2 => unsafe { run_avx2(kernel) },
        // SAFETY: as above.
        #[cfg(target_arch = "x86_64")]
        Isa::Avx512 => unsafe { run_avx512(kernel) },
    }
}

/// # Safety
///
/// The CPU must support AVX2 and FMA.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn run_avx2<K: Kernel>(kernel: &mut K) {
    kernel.run();
}

/// # Safety
///
/// The CPU must support AVX-512 F, DQ and VL.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512dq,avx512vl")]
unsafe fn run_avx512<K: Kernel>(kernel: &mut K) {
    kernel.run();
}

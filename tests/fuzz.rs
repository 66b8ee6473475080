//! Property-based fuzzing of the C ABI: random call sequences with random arguments (NaN, inf,
//! negative and zero steps, unknown value references, NULL arrays, bad FMU states).
//!
//! Invariants, after every call: no fmi2Fatal (a panic), no non-finite Real output with an OK
//! status, and the status agrees with an independent model of the FMI 2.0 life cycle written
//! here from the standard's state diagram.
//!
//! `PROPTEST_CASES` sets the number of sequences: CI runs the default (1000); the full run is
//! `PROPTEST_CASES=100000 cargo test --release --test fuzz`.

mod support;

use std::ptr::{null, null_mut};

use fmi_sys::fmi2::*;
use particle_drag_fmu::fmi2::*;
use particle_drag_fmu::model::VARIABLES;
use proptest::prelude::*;
use support::{ERROR, Fmu, OK};

/// The FMI 2.0 Co-Simulation states, as the reference model sees them.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Life {
    Instantiated,
    Init,
    Stepping,
    Terminated,
    Error,
}

#[derive(Clone, Debug)]
enum Op {
    Setup { start: f64, stop: Option<f64> },
    Enter,
    Exit,
    SetReal { vr: u32, value: f64 },
    SetBoolean { vr: u32, value: bool },
    SetRealNull,
    GetReal { vr: u32 },
    GetRealNull,
    DoStep { offset: f64, h: f64 },
    Terminate,
    Reset,
    GetState,
    SetState { which: usize },
    RoundTrip { which: usize, corrupt: Option<usize> },
    SetForeignState,
    LastTime,
}

fn special() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
        Just(0.0),
        Just(-1.0),
        Just(1e-320),
        Just(1e300),
        -10.0..10.0f64,
        1e-7..1e-3f64,
    ]
}

fn step_size() -> impl Strategy<Value = f64> {
    prop_oneof![Just(0.0), Just(-0.01), Just(f64::NAN), Just(f64::INFINITY), Just(1e-12), 1e-4..0.2f64, Just(1e3)]
}

fn op() -> impl Strategy<Value = Op> {
    let vr = 0u32..(VARIABLES.len() as u32 + 3);
    prop_oneof![
        (-1.0..1.0f64, prop::option::of(0.0..2.0f64)).prop_map(|(start, stop)| Op::Setup { start, stop }),
        Just(Op::Enter),
        Just(Op::Exit),
        (vr.clone(), special()).prop_map(|(vr, value)| Op::SetReal { vr, value }),
        (vr.clone(), any::<bool>()).prop_map(|(vr, value)| Op::SetBoolean { vr, value }),
        Just(Op::SetRealNull),
        vr.prop_map(|vr| Op::GetReal { vr }),
        Just(Op::GetRealNull),
        (prop_oneof![Just(0.0), Just(1e-3), Just(-1.0)], step_size()).prop_map(|(offset, h)| Op::DoStep { offset, h }),
        Just(Op::Terminate),
        Just(Op::Reset),
        Just(Op::GetState),
        (0usize..4).prop_map(|which| Op::SetState { which }),
        (0usize..4, prop::option::of(0usize..200)).prop_map(|(which, corrupt)| Op::RoundTrip { which, corrupt }),
        Just(Op::SetForeignState),
        Just(Op::LastTime),
    ]
}

struct Harness {
    fmu: Fmu,
    life: Life,
    time: f64,
    stop: Option<f64>,
    states: Vec<(fmi2FMUstate, Life, f64, Option<f64>)>,
}

impl Harness {
    /// Applies `op`, checks the invariants and updates the reference model.
    fn apply(&mut self, op: &Op) {
        let c = self.fmu.c;
        let status = unsafe {
            match *op {
                Op::Setup { start, stop } => {
                    let s =
                        fmi2SetupExperiment(c, 0, 0.0, start, stop.is_some() as i32, stop.map_or(0.0, |d| start + d));
                    if s == OK {
                        self.time = start;
                        self.stop = stop.map(|d| start + d);
                    }
                    s
                }
                Op::Enter => fmi2EnterInitializationMode(c),
                Op::Exit => fmi2ExitInitializationMode(c),
                Op::SetReal { vr, value } => fmi2SetReal(c, &vr, 1, &value),
                Op::SetBoolean { vr, value } => fmi2SetBoolean(c, &vr, 1, &(value as fmi2Boolean)),
                Op::SetRealNull => fmi2SetReal(c, null(), 2, null()),
                Op::GetReal { vr } => {
                    let mut v = f64::NAN;
                    let s = fmi2GetReal(c, &vr, 1, &mut v);
                    assert!(s != OK || v.is_finite(), "fmi2GetReal({vr}) returned OK with {v}");
                    s
                }
                Op::GetRealNull => fmi2GetReal(c, null(), 3, null_mut()),
                Op::DoStep { offset, h } => {
                    let s = fmi2DoStep(c, self.time + offset, h, 0);
                    if s == OK {
                        self.time += offset + h;
                    }
                    s
                }
                Op::Terminate => fmi2Terminate(c),
                Op::Reset => {
                    let s = fmi2Reset(c);
                    if s == OK {
                        self.time = 0.0;
                        self.stop = None;
                    }
                    s
                }
                Op::GetState => {
                    let mut st: fmi2FMUstate = null_mut();
                    let s = fmi2GetFMUstate(c, &mut st);
                    if s == OK {
                        self.states.push((st, self.life, self.time, self.stop));
                    }
                    s
                }
                Op::SetState { which } => match self.states.get(which).copied() {
                    Some((st, life, time, stop)) => {
                        let s = fmi2SetFMUstate(c, st);
                        if s == OK {
                            (self.life, self.time, self.stop) = (life, time, stop);
                        }
                        s
                    }
                    None => OK,
                },
                Op::RoundTrip { which, corrupt } => match self.states.get(which).copied() {
                    Some((st, life, time, stop)) => {
                        let mut size = 0usize;
                        let s = fmi2SerializedFMUstateSize(c, st, &mut size);
                        if s != OK {
                            s
                        } else {
                            let mut bytes = vec![0u8; size];
                            assert_eq!(fmi2SerializeFMUstate(c, st, bytes.as_mut_ptr() as *mut fmi2Byte, size), OK);
                            if let Some(i) = corrupt {
                                let i = i % bytes.len();
                                bytes[i] ^= 0x01;
                            }
                            let mut back: fmi2FMUstate = null_mut();
                            let s = fmi2DeSerializeFMUstate(c, bytes.as_ptr() as *const fmi2Byte, size, &mut back);
                            assert_eq!(
                                s == OK,
                                corrupt.is_none(),
                                "deserialize of {} bytes",
                                if corrupt.is_some() { "corrupted" } else { "intact" }
                            );
                            if s == OK {
                                self.states.push((back, life, time, stop));
                            }
                            s
                        }
                    }
                    None => OK,
                },
                Op::SetForeignState => fmi2SetFMUstate(c, 0x1234_5678_usize as fmi2FMUstate),
                Op::LastTime => {
                    let mut t = f64::NAN;
                    let s = fmi2GetRealStatus(c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut t);
                    if s == OK {
                        assert_eq!(t, self.time);
                    }
                    s
                }
            }
        };
        assert_ne!(status, fmi2Status_fmi2Fatal, "{op:?} was fatal (a panic)");
        let allowed = self.allowed(op);
        if !allowed {
            assert_eq!(status, ERROR, "{op:?} in {:?} must be refused", self.life);
        }
        match status {
            OK => {
                self.life = match (op, self.life) {
                    (Op::Enter, _) => Life::Init,
                    (Op::Exit, _) => Life::Stepping,
                    (Op::Terminate, _) => Life::Terminated,
                    (Op::Reset, _) => Life::Instantiated,
                    (_, life) => life,
                }
            }
            ERROR => self.life = Life::Error,
            // GetRealStatus and friends may answer fmi2Discard; nothing changes.
            s => assert_eq!(s, fmi2Status_fmi2Discard, "{op:?}"),
        }
    }

    /// The reference life cycle (FMI 2.0.4 section 4.2.4): may `op` succeed now?
    fn allowed(&self, op: &Op) -> bool {
        use Life::*;
        let l = self.life;
        match op {
            Op::Setup { .. } | Op::Enter => l == Instantiated,
            Op::Exit => l == Init,
            Op::SetReal { .. } | Op::SetBoolean { .. } | Op::SetRealNull => matches!(l, Instantiated | Init | Stepping),
            Op::GetReal { .. } | Op::GetRealNull => matches!(l, Init | Stepping | Terminated | Error),
            Op::DoStep { .. } => l == Stepping,
            Op::Terminate => l == Stepping,
            Op::Reset => true,
            Op::GetState => l != Error,
            Op::SetState { .. } | Op::RoundTrip { .. } | Op::SetForeignState => true,
            Op::LastTime => matches!(l, Stepping | Terminated),
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: std::env::var("PROPTEST_CASES").ok().and_then(|n| n.parse().ok()).unwrap_or(1000),
        ..ProptestConfig::default()
    })]

    #[test]
    fn random_call_sequences_keep_every_invariant(ops in prop::collection::vec(op(), 1..40)) {
        let mut h = Harness { fmu: Fmu::new("fuzz"), life: Life::Instantiated, time: 0.0, stop: None, states: Vec::new() };
        for op in &ops {
            h.apply(op);
        }
    }
}

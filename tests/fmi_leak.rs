//! 1,000 instantiate/initialise/step/state/serialise/free cycles of each FMU model leave no
//! memory behind, counted by a global allocator that tracks the live bytes allocated by each test's
//! own thread (the counters are per thread, so the tests may run in parallel, and the test
//! runner's other threads are not counted).

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use locogear::fmi::ffi::fmi2OK;
use locogear::fmi_testing::harness::Harness;
use locogear::fmus::gear_transmission::{self as gt, GearTransmission};
use locogear::fmus::oscillator::{self as osc, Oscillator};

struct Counting;

thread_local! {
    static COUNTED: Cell<bool> = const { Cell::new(false) };
    static LIVE_BYTES: Cell<i64> = const { Cell::new(0) };
    static ALLOCATIONS: Cell<i64> = const { Cell::new(0) };
}

fn count(delta: i64) {
    if COUNTED.try_with(Cell::get).unwrap_or(false) {
        let _ = LIVE_BYTES.try_with(|b| b.set(b.get() + delta));
        if delta > 0 {
            let _ = ALLOCATIONS.try_with(|n| n.set(n.get() + 1));
        }
    }
}

// SAFETY: forwards to the system allocator and only adds bookkeeping in const-initialised
// thread-locals, which never allocate.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count(layout.size() as i64);
        // SAFETY: same layout contract as the caller's.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        count(-(layout.size() as i64));
        // SAFETY: `ptr` came from `alloc` with this layout.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// One Oscillator life: instantiate, initialise, step, states, serialise, free.
fn oscillator_cycle() {
    let mut h = Harness::<Oscillator>::new().expect("instantiate");
    assert_eq!(h.set_real(&[osc::VR_FORCE], &[1.0]), fmi2OK);
    assert_eq!(h.set_debug_logging(true, &[]), fmi2OK);
    assert_eq!(h.initialize(0.0), fmi2OK);
    assert_eq!(h.do_step(0.0, 0.01), fmi2OK);
    let (_, kept) = h.get_state();
    let (_, freed) = h.get_state();
    let (_, bytes) = h.serialize(&freed);
    assert_eq!(h.free_state(freed), fmi2OK);
    let (_, _restored) = h.deserialize(&bytes);
    assert_eq!(h.set_state(&kept), fmi2OK);
    assert_eq!(h.do_step(0.0, -1.0), locogear::fmi::ffi::fmi2Error);
    // `kept` and `_restored` are left for fmi2FreeInstance to free.
}

/// One GearTransmission life with small TVMS tables (32 points per mesh, 4 strips).
fn gear_transmission_cycle() {
    let mut h = Harness::<GearTransmission>::new().expect("instantiate");
    assert_eq!(
        h.set_integer(&[gt::VR_POINTS_PER_MESH, gt::VR_SLICES], &[64, 4]),
        fmi2OK
    );
    assert_eq!(h.set_real(&[gt::VR_CRACK_DEPTH], &[5e-3]), fmi2OK);
    let inputs = [gt::VR_MOTOR_TORQUE, gt::VR_GEAR_SPEED];
    assert_eq!(h.set_real(&inputs, &[2_000.0, 44.4]), fmi2OK);
    assert_eq!(h.set_debug_logging(true, &[]), fmi2OK);
    assert_eq!(h.initialize(0.0), fmi2OK);
    assert_eq!(h.do_step(0.0, 1e-4), fmi2OK);
    let (_, kept) = h.get_state();
    let (_, freed) = h.get_state();
    let (_, bytes) = h.serialize(&freed);
    assert_eq!(h.free_state(freed), fmi2OK);
    let (_, _restored) = h.deserialize(&bytes);
    assert_eq!(h.set_state(&kept), fmi2OK);
    assert_eq!(h.do_step(1e-4, 1e-4), fmi2OK);
    assert_eq!(h.do_step(0.0, -1.0), locogear::fmi::ffi::fmi2Error);
    // `kept` and `_restored` are left for fmi2FreeInstance to free.
}

/// Live bytes left on this thread after 1,000 `cycle`s (one warm-up cycle first: first use may
/// initialise lazily allocated runtime state); also checks that the counter saw the allocations.
fn leaked_bytes(cycle: fn()) -> i64 {
    COUNTED.with(|c| c.set(true));
    cycle();
    let before = LIVE_BYTES.with(Cell::get);
    let allocations_before = ALLOCATIONS.with(Cell::get);
    for _ in 0..1000 {
        cycle();
    }
    let after = LIVE_BYTES.with(Cell::get);
    COUNTED.with(|c| c.set(false));
    let allocations = ALLOCATIONS.with(Cell::get) - allocations_before;
    assert!(
        allocations > 10_000,
        "the counter sees the instances' allocations ({allocations})"
    );
    after - before
}

#[test]
fn a_thousand_oscillator_cycles_leak_nothing() {
    let leaked = leaked_bytes(oscillator_cycle);
    assert_eq!(leaked, 0, "{leaked} bytes leaked over 1000 cycles");
}

#[test]
fn a_thousand_gear_transmission_cycles_leak_nothing() {
    let leaked = leaked_bytes(gear_transmission_cycle);
    assert_eq!(leaked, 0, "{leaked} bytes leaked over 1000 cycles");
}

//! No allocation inside a step: a counting global allocator watches `advance` once every
//! step size it uses has been prepared.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

use wheelrail::{Inputs, Integrator, Parameters, Simulation};

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations_in_steps(p: &Parameters, integrator: Integrator) -> usize {
    let inputs = Inputs::default();
    let mut sim = Simulation::with_integrator(p, &inputs, integrator).unwrap();
    sim.advance(1e-4, &inputs).unwrap(); // prepares the step size
    let before = ALLOCATIONS.load(Ordering::Relaxed);
    for _ in 0..3000 {
        sim.advance(1e-4, &inputs).unwrap();
        std::hint::black_box(sim.outputs());
    }
    ALLOCATIONS.load(Ordering::Relaxed) - before
}

#[test]
fn steps_do_not_allocate() {
    // One test function: the counter is global, so nothing else may run meanwhile.
    let mut p = Parameters::default();
    assert_eq!(allocations_in_steps(&p, Integrator::Modal), 0, "modal");
    assert_eq!(allocations_in_steps(&p, Integrator::Sparse), 0, "sparse");
    assert_eq!(allocations_in_steps(&p, Integrator::Truncated), 0, "truncated");
    p.contact.moving = true; // 0.3 s: the window shifts 8 times
    assert_eq!(allocations_in_steps(&p, Integrator::Sparse), 0, "moving");
    assert_eq!(allocations_in_steps(&p, Integrator::Truncated), 0, "truncated moving");
    let mut four = Parameters::with_wheels(4);
    assert_eq!(allocations_in_steps(&four, Integrator::Truncated), 0, "four wheels");
    four.contact.moving = true;
    assert_eq!(allocations_in_steps(&four, Integrator::Truncated), 0, "four wheels moving");
    // The counter does see allocations (the check can fail).
    let before = ALLOCATIONS.load(Ordering::Relaxed);
    std::hint::black_box(vec![1u8; 16]);
    assert!(ALLOCATIONS.load(Ordering::Relaxed) > before);
}

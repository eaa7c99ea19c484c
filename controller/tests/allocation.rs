//! The per-sample step allocates nothing: counted with a global allocator that tallies every allocation.

use agv_controller::odometry::EncoderCounts;
use agv_controller::{ControllerParams, SampledController};
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        System.alloc(layout)
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        System.dealloc(ptr, layout)
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn sampling_allocates_nothing() {
    let mut controller = SampledController::new(ControllerParams::default()).unwrap();
    // The first sample may initialise the shared quadrature table; count from the second.
    controller.sample(EncoderCounts::default());
    let before = ALLOCATIONS.load(Ordering::SeqCst);
    for k in 1..600 {
        let out = controller.sample(EncoderCounts { left: 30 * k, right: 31 * k });
        assert!(out.speed.is_finite());
    }
    assert_eq!(ALLOCATIONS.load(Ordering::SeqCst) - before, 0, "the sampled step allocated");
}

//! A global allocator that counts every allocation and hands it to the system allocator, so that a test can
//! hold a step allocation-free. A test binary installs it with
//!
//! ```ignore
//! #[global_allocator]
//! static GLOBAL: agv_alloc_count::Counting = agv_alloc_count::Counting;
//! ```
//!
//! and reads [`allocations`] before and after the code under test.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

/// The counting allocator: the system's, with a tally of allocations (not of bytes).
pub struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

// SAFETY: every call is passed on unchanged to the system allocator, which upholds GlobalAlloc's contract.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        unsafe { System.alloc(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

/// Allocations made so far by the whole process, once [`Counting`] is its global allocator (else always 0).
pub fn allocations() -> usize {
    ALLOCATIONS.load(Ordering::SeqCst)
}

//! A counting global allocator for the tests that a step allocates nothing
//! (`flexhub-beam/tests/allocations.rs`, the plugin's `hook_free_rotor.rs`)
//! and that a long run keeps a constant footprint (`hook_long_run.rs`).
//!
//! The counts are per thread, so the test harness' own threads do not
//! interfere: a test reads [`allocations`] or [`live_bytes`] before and
//! after the code it measures, on the same thread.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

/// The system allocator plus two per-thread counters: allocation calls
/// (`alloc` and `realloc`) and live bytes. Install it in a test binary with
/// `#[global_allocator] static GLOBAL: CountingAllocator = CountingAllocator;`.
#[derive(Debug, Clone, Copy, Default)]
pub struct CountingAllocator;

thread_local! {
    static CALLS: Cell<u64> = const { Cell::new(0) };
    static LIVE: Cell<i64> = const { Cell::new(0) };
}

/// Counts one allocation call of `delta` net bytes on this thread (a
/// thread being torn down counts nothing).
fn count(call: u64, delta: i64) {
    let _ = CALLS.try_with(|c| c.set(c.get() + call));
    let _ = LIVE.try_with(|c| c.set(c.get() + delta));
}

fn size(bytes: usize) -> i64 {
    i64::try_from(bytes).unwrap_or(i64::MAX)
}

// SAFETY: forwards every call to the system allocator unchanged; the only
// addition is a thread-local counter that itself never allocates.
#[allow(unsafe_code)]
unsafe impl GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count(1, size(layout.size()));
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        count(0, -size(layout.size()));
        // SAFETY: same contract as the caller's.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count(1, size(new_size) - size(layout.size()));
        // SAFETY: same contract as the caller's.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

/// Allocation calls (`alloc` and `realloc`) made on this thread so far,
/// when [`CountingAllocator`] is the global allocator (else 0).
#[must_use]
pub fn allocations() -> u64 {
    CALLS.with(Cell::get)
}

/// Bytes allocated and not yet freed on this thread so far, when
/// [`CountingAllocator`] is the global allocator (else 0); negative when
/// the thread frees memory another thread allocated.
#[must_use]
pub fn live_bytes() -> i64 {
    LIVE.with(Cell::get)
}

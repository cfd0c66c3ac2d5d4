//! Bounded memory: the metrics window holds at most its capacity of samples however many are
//! pushed (a ring buffer allocated once: the newest samples replace the oldest), and the
//! window of a batch run never holds more than `MAX_WINDOW_SAMPLES`, however long the run (a
//! 1e6 s run is set up, not allocated in proportion to its length), and it still advances
//! normally.
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

use downhole_model::{
    BatchRun, Integrator, MAX_WINDOW_SAMPLES, MetricsWindow, Params, Sample, State,
};

fn at_speed(phi_dot: f64) -> Sample {
    Sample { state: State { phi_dot, ..State::default() }, ..Sample::default() }
}

#[test]
fn a_window_never_holds_more_than_its_capacity() {
    let mut w = MetricsWindow::new(1000);
    assert_eq!((w.capacity(), w.len()), (1000, 0));
    assert!(w.is_empty());
    for k in 0..250_000u32 {
        w.push(&at_speed(f64::from(k)));
        assert!(w.len() <= 1000);
    }
    assert_eq!((w.capacity(), w.len()), (1000, 1000));
    // What it holds is the newest 1000 samples: φ̇ = 249 000 ... 249 999.
    let m = w.metrics();
    assert_eq!(m.samples, 1000);
    assert_eq!((m.min_phi_dot, m.max_phi_dot), (249_000.0, 249_999.0));
    assert!((m.mean_phi_dot - 249_499.5).abs() < 1e-6);
    // A window asked for no room still keeps one sample.
    let mut tiny = MetricsWindow::new(0);
    tiny.push(&at_speed(1.0));
    tiny.push(&at_speed(2.0));
    assert_eq!((tiny.capacity(), tiny.len(), tiny.metrics().mean_phi_dot), (1, 1, 2.0));
    w.clear();
    assert!(w.is_empty() && w.capacity() == 1000);
}

/// Heap bytes the window of a batch run takes, measured by the counting allocator below:
/// the peak of live heap bytes while the run is set up.
fn setup_heap_bytes(duration_s: f64) -> (BatchRun, usize) {
    let before = LIVE.load(Ordering::SeqCst);
    PEAK.store(before, Ordering::SeqCst);
    let run = BatchRun::new(&Params::default(), duration_s, 1_000_000, Integrator::Rk4).unwrap();
    (run, PEAK.load(Ordering::SeqCst) - before)
}

#[test]
fn the_longest_allowed_run_sets_up_with_a_bounded_window() {
    // A 2 000 s run's second half is 1e6 ms: exactly MAX_WINDOW_SAMPLES samples at 1 ms.
    assert_eq!(MAX_WINDOW_SAMPLES, 1_000_000);
    let (_, at_cap) = setup_heap_bytes(2000.0);
    // 1e6 s would be 5e8 samples at 1 ms: it is sampled more sparsely and takes no more heap.
    let (mut run, longest) = setup_heap_bytes(1e6);
    assert!(at_cap > 16 * MAX_WINDOW_SAMPLES as usize, "the window lives on the heap: {at_cap} B");
    assert!(longest <= at_cap + (1 << 20), "{longest} B for 1e6 s against {at_cap} B for 2000 s");
    assert!(longest < 100 << 20, "{longest} B");
    // And it advances normally.
    assert_eq!(run.advance(10_000, |_| {}).unwrap(), None);
    assert!(run.progress() > 0.0 && run.progress() < 1e-5);
}

// A counting allocator: the only way to see the heap from a test. Unsafe only in forwarding
// to the system allocator.
#[allow(unsafe_code)]
mod counting {
    use std::alloc::{GlobalAlloc, Layout, System};
    use std::sync::atomic::{AtomicUsize, Ordering};

    pub static LIVE: AtomicUsize = AtomicUsize::new(0);
    pub static PEAK: AtomicUsize = AtomicUsize::new(0);

    pub struct Counting;

    // SAFETY: every call is forwarded unchanged to the system allocator.
    unsafe impl GlobalAlloc for Counting {
        unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
            let live = LIVE.fetch_add(layout.size(), Ordering::SeqCst) + layout.size();
            PEAK.fetch_max(live, Ordering::SeqCst);
            // SAFETY: same layout, as the caller guarantees.
            unsafe { System.alloc(layout) }
        }
        unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
            LIVE.fetch_sub(layout.size(), Ordering::SeqCst);
            // SAFETY: ptr came from alloc with this layout.
            unsafe { System.dealloc(ptr, layout) }
        }
    }

    #[global_allocator]
    static ALLOCATOR: Counting = Counting;
}
use counting::{LIVE, PEAK};
use std::sync::atomic::Ordering;

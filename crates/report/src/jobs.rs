//! Independent jobs run on the machine's cores, their results kept in the jobs' order: the
//! result files of a run are written in parallel, each file by one job, so what is written
//! does not depend on the threads (only which thread writes which file does).

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

/// A job of [`run`].
pub type Job<'a, T> = Box<dyn FnOnce() -> T + Send + 'a>;

/// Run `jobs` on up to `threads` threads (at least one: this one), taken in the given order
/// (put the longest first), and return their results in that order. A job that panics
/// gives `on_panic()` in its place.
pub fn run<'a, T: Send>(
    jobs: Vec<Job<'a, T>>,
    threads: usize,
    on_panic: impl Fn() -> T + Sync,
) -> Vec<T> {
    let n = jobs.len();
    let queue: Vec<Mutex<Option<Job<'a, T>>>> =
        jobs.into_iter().map(|j| Mutex::new(Some(j))).collect();
    let done: Vec<Mutex<Option<T>>> = (0..n).map(|_| Mutex::new(None)).collect();
    let next = AtomicUsize::new(0);
    let work = || loop {
        let k = next.fetch_add(1, Ordering::Relaxed);
        let Some(slot) = queue.get(k) else { break };
        let job = slot.lock().ok().and_then(|mut j| j.take());
        if let Some(job) = job {
            let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(job))
                .unwrap_or_else(|_| on_panic());
            if let Ok(mut d) = done[k].lock() {
                *d = Some(r);
            }
        }
    };
    std::thread::scope(|s| {
        for _ in 1..threads.clamp(1, n.max(1)) {
            s.spawn(work);
        }
        work();
    });
    done.into_iter()
        .map(|d| d.into_inner().ok().flatten().unwrap_or_else(&on_panic))
        .collect()
}

/// The threads to write with: the machine's cores.
pub fn threads() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn results_come_in_the_jobs_order_whatever_the_threads() {
        for threads in [1, 2, 5] {
            let jobs: Vec<Job<usize>> = (0..20usize)
                .map(|k| {
                    Box::new(move || {
                        // uneven work, so the threads finish out of order
                        std::thread::sleep(std::time::Duration::from_micros(
                            ((20 - k) * 50) as u64,
                        ));
                        k * k
                    }) as Job<usize>
                })
                .collect();
            let r = run(jobs, threads, || usize::MAX);
            assert_eq!(r, (0..20).map(|k| k * k).collect::<Vec<_>>());
        }
    }

    #[test]
    fn a_panicking_job_gives_the_fallback() {
        let jobs: Vec<Job<i32>> = vec![
            Box::new(|| 1),
            Box::new(|| panic!("job 2 fails")),
            Box::new(|| 3),
        ];
        assert_eq!(run(jobs, 2, || -1), vec![1, -1, 3]);
    }
}

//! An instance's own worker threads, for a cloud's step and sums.
//!
//! Not rayon's global pool: that one is sized only by `RAYON_NUM_THREADS`, shared by every
//! instance in the process (two instances in one Dask worker would each assume all cores), and
//! its threads live until the process ends. Each instance builds its pool the first time a cloud
//! is large enough to run in parallel, sized by the parameter `cloud.threads`, and joins its
//! threads when it is freed.

use std::sync::{Arc, Mutex, PoisonError};
use std::thread::JoinHandle;

use rayon::{ThreadPool, ThreadPoolBuilder};

/// A rayon pool whose threads have all ended once it is dropped.
struct Pool {
    /// Always `Some` until dropped.
    pool: Option<ThreadPool>,
    /// The threads requested (`cloud.threads`; 0: rayon's choice).
    requested: usize,
    /// The pool's threads, spawned by us so that they can be joined.
    handles: Arc<Mutex<Vec<JoinHandle<()>>>>,
}

impl Drop for Pool {
    fn drop(&mut self) {
        // Dropping a rayon pool only tells its threads to stop; joining them makes sure that none
        // outlives fmi2FreeInstance.
        drop(self.pool.take());
        let handles = std::mem::take(&mut *self.handles.lock().unwrap_or_else(PoisonError::into_inner));
        for handle in handles {
            // A worker that panicked has ended all the same.
            let _ = handle.join();
        }
    }
}

/// The worker threads of one instance, started on first use.
#[derive(Default)]
pub struct Workers {
    pool: Mutex<Option<Pool>>,
}

impl Workers {
    /// Runs `work` on a pool of `threads` threads (0: `RAYON_NUM_THREADS` if set, else one per
    /// core), started now if there is none of that size yet; with `None` when the work is not
    /// `parallel` (a small cloud: no pool is started for it), when one thread is asked for, or when
    /// the system refuses to start threads, so that `work` runs on the calling thread.
    pub fn run<R>(&self, threads: usize, parallel: bool, work: impl FnOnce(Option<&ThreadPool>) -> R) -> R {
        if threads == 1 || !parallel {
            return work(None);
        }
        let mut slot = self.pool.lock().unwrap_or_else(PoisonError::into_inner);
        if slot.as_ref().is_some_and(|p| p.requested != threads) {
            *slot = None;
        }
        if slot.is_none() {
            *slot = start(threads);
        }
        work(slot.as_ref().and_then(|p| p.pool.as_ref()))
    }

    /// The threads running now (0 before the first parallel step).
    pub fn started(&self) -> usize {
        let slot = self.pool.lock().unwrap_or_else(PoisonError::into_inner);
        slot.as_ref().map_or(0, |p| p.handles.lock().unwrap_or_else(PoisonError::into_inner).len())
    }
}

/// A pool of `threads` threads, or `None` if the system cannot start them.
fn start(threads: usize) -> Option<Pool> {
    let handles = Arc::new(Mutex::new(Vec::new()));
    let spawned = Arc::clone(&handles);
    let pool = ThreadPoolBuilder::new()
        .num_threads(threads)
        .spawn_handler(move |thread| {
            let handle =
                std::thread::Builder::new().name(format!("particle-drag-{}", thread.index())).spawn(|| thread.run())?;
            spawned.lock().unwrap_or_else(PoisonError::into_inner).push(handle);
            Ok(())
        })
        .build();
    match pool {
        Ok(pool) => Some(Pool { pool: Some(pool), requested: threads, handles }),
        Err(_) => {
            // The threads that did start end when they find no pool; join them.
            drop(Pool { pool: None, requested: threads, handles });
            None
        }
    }
}

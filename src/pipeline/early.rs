//! Shading while the application records: each full run of a batch being recorded
//! (`Batch::seal`, SEALED_RUN vertices) is shaded by the drawing pool while the calling
//! thread goes on recording the next, so that one core records and the other shades.
//!
//! A run's shading is a pure function of its vertices, the draw state and the materials,
//! so where and when it is done changes nothing that is drawn. Whichever thread claims a
//! run first shades it: a worker when it gets to it, or the drawing thread at the batch's
//! draw when none has. No run is waited for unless a thread of this process is shading
//! it: without a pool the drawing thread shades every run itself, and a child made by
//! fork() in the middle of a batch draws that batch unsealed when a thread of the parent
//! had claimed one of its runs.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Condvar, Mutex, MutexGuard};

use super::DrawState;
use super::assembly::{Batch, BatchVertex, MaterialChange, SEALED_RUN};
use super::transform::{ShadeRun, ShadedBuffer, VertexCache, shade_run};
use crate::framebuffer::Framebuffer;
use crate::state::State;
use crate::state::lighting::Material;

/// Whether runs are sealed at all (`set_enabled`).
static ENABLED: AtomicBool = AtomicBool::new(true);

/// Whether every run's shading is to be dropped at the draw (`set_shade_again_at_draw`).
static SHADE_AGAIN: AtomicBool = AtomicBool::new(false);

/// For tests: with `on`, every run's shading is taken as failed (as after a panic in
/// it), so that the draw shades the run again from its vertices; no run gives its
/// vertices back then. What is drawn is the same either way.
pub fn set_shade_again_at_draw(on: bool) {
    SHADE_AGAIN.store(on, Ordering::Relaxed);
}

/// The run whose next shading by the pool panics (`fail_shading_of_run`).
static FAIL_RUN: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(usize::MAX);

/// For tests: the next shading of run `part` of a batch (of any context, by whichever
/// thread claims it) panics at its end, as a bug in it would (once); the draw then
/// shades the run again. None: no run.
#[doc(hidden)]
pub fn fail_shading_of_run(part: Option<usize>) {
    FAIL_RUN.store(part.unwrap_or(usize::MAX), Ordering::Relaxed);
}

/// How many runs were sealed in this process, and drawn so (`runs_sealed`).
static RUNS_SEALED: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
static RUNS_DRAWN: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
/// How many runs gave their vertices back before their batch's draw (`runs_recycled`).
static RUNS_RECYCLED: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

/// Turns shading while recording on (the default, with more than one drawing thread) or
/// off, for the whole process: what is drawn is the same either way. LITGL_EARLY=0 in the
/// environment turns it off from the start, for comparing the two.
pub fn set_enabled(on: bool) {
    ENABLED.store(on, Ordering::Relaxed);
}

/// Whether a context with a full run should seal it: enabled, and more than one drawing
/// thread to shade it meanwhile.
pub fn enabled() -> bool {
    static FROM_ENV: std::sync::Once = std::sync::Once::new();
    FROM_ENV.call_once(|| {
        if std::env::var_os("LITGL_EARLY").is_some_and(|v| v == "0") {
            set_enabled(false);
        }
    });
    ENABLED.load(Ordering::Relaxed) && super::thread_count() > 1
}

/// How many runs were sealed in this process, and how many of those were drawn as
/// shaded while recording (the others were drawn from a batch unsealed again): for tests
/// that must know the mechanism was used.
pub fn runs_sealed() -> (usize, usize) {
    (
        RUNS_SEALED.load(Ordering::Relaxed),
        RUNS_DRAWN.load(Ordering::Relaxed),
    )
}

/// How many runs gave their vertices back before their batch was drawn
/// (`Batch::recycle_next_run`), in this process: for tests.
pub fn runs_recycled() -> usize {
    RUNS_RECYCLED.load(Ordering::Relaxed)
}

/// Counts a run given back (`runs_recycled`).
pub fn note_recycled() {
    RUNS_RECYCLED.fetch_add(1, Ordering::Relaxed);
}

/// A run's shaded vertices: `map[i]` names where the run's vertex i was shaded, its part
/// (this run's or an earlier one's of the batch) << RUN_SHIFT | its slot there; the first
/// `written` slots of `shaded` hold the run's own distinct vertices.
#[derive(Debug, Default)]
pub struct ShadedRun {
    pub(super) shaded: ShadedBuffer,
    /// Beside `shaded`, each slot's snapped position (`Scratch::snapped`).
    pub(super) snapped: Vec<[i32; 2]>,
    pub(super) map: Vec<u32>,
    /// The clip mask of each vertex of the run (`Scratch::masks`).
    pub(super) masks: Vec<u16>,
    pub(super) written: usize,
    /// The generation of the `BatchMaps` that `map` and `masks` were copied into, if
    /// they were.
    pub(super) placed: Option<u64>,
}

impl ShadedRun {
    /// Makes each buffer hold `n` entries, for a run of `n` vertices.
    /// (Entries are written before they are read: a run's shading writes those its map
    /// names; see `super::grow_zeroed`.)
    pub(super) fn fit(&mut self, n: usize) {
        fn fit<T: bytemuck::Zeroable + Clone>(v: &mut Vec<T>, n: usize) {
            v.truncate(n);
            super::grow_zeroed(v, n);
        }
        self.shaded.truncate(n);
        self.shaded.grow(n);
        fit(&mut self.snapped, n);
        fit(&mut self.map, n);
        fit(&mut self.masks, n);
    }
}

/// One map and one set of masks for a whole batch with sealed runs (what its draw looks
/// its vertices up by, `super::RunVertices`), and the snapped positions of all its
/// shaded vertices, by map entry: the thread that shades a run copies the run's in at
/// its place, while they are in its cache. (Copied together at the draw, on the drawing
/// thread, the off-screen API scene's 6 MB took 0.5-1 ms of a 7 ms frame.) Entries past
/// the batch's length, and the snapped positions of slots no entry names, are left from
/// earlier batches (the vectors only grow, so that nothing is written twice), and never
/// read.
#[derive(Debug, Default)]
pub struct BatchMaps {
    pub(super) map: Vec<u32>,
    pub(super) masks: Vec<u16>,
    /// Indexed by map entry (part << RUN_SHIFT | slot, that is part · SEALED_RUN +
    /// slot): one load for the sift, which reads three for every triangle. (Looked up
    /// through each part's own array, the sphere strips' sift took 5% more instructions
    /// than with one array.)
    pub(super) snapped: Vec<[i32; 2]>,
}

impl BatchMaps {
    /// Writes `map` and `masks` from entry `at` on, and the snapped positions of the
    /// part that starts at `at` (the slots its shading wrote, `ShadedRun::written`).
    pub(super) fn place(&mut self, at: usize, map: &[u32], masks: &[u16], snapped: &[[i32; 2]]) {
        fn put<T: Copy + Default>(to: &mut Vec<T>, at: usize, from: &[T]) {
            let end = at + from.len();
            if to.len() < end {
                to.resize(end, T::default());
            }
            to[at..end].copy_from_slice(from);
        }
        put(&mut self.map, at, map);
        put(&mut self.masks, at, masks);
        put(&mut self.snapped, at, snapped);
    }
}

/// A context's `BatchMaps`, with its generation (unique in the process) and the process
/// that made it: after fork() a thread of the parent may have held its lock, so a child
/// makes its own.
#[derive(Debug)]
struct SharedMaps {
    generation: u64,
    process: u32,
    maps: Arc<Mutex<BatchMaps>>,
}

impl Default for SharedMaps {
    fn default() -> SharedMaps {
        static NEXT: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
        SharedMaps {
            generation: NEXT.fetch_add(1, Ordering::Relaxed),
            process: std::process::id(),
            maps: Arc::default(),
        }
    }
}

impl SharedMaps {
    /// The maps of process `process` (new ones in a child made by fork()).
    fn current(&mut self, process: u32) -> &SharedMaps {
        if self.process != process {
            *self = SharedMaps::default();
        }
        self
    }
}

thread_local! {
    /// Each thread's repeated-vertex cache for the runs it shades: one kept table that
    /// stays in the thread's cache (a table per run, cold each time, made shading twice
    /// as slow), with the number of the batch whose run it shaded last (when no material
    /// changed in that batch).
    static CACHE: std::cell::RefCell<(VertexCache, Option<u64>)> =
        std::cell::RefCell::default();
}

/// The number of the next batch that seals a run.
static NEXT_BATCH: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);

/// What shading a run takes, owned, so that any thread can do it.
struct RunInput {
    ds: Arc<DrawState>,
    /// The batch's number (`NEXT_BATCH`), and the run's place among its runs.
    batch: u64,
    part: usize,
    /// No material changed in the batch up to the run's end.
    plain: bool,
    /// Every vertex of the batch so far has the same colour (`ShadeRun::one_color`).
    one_color: bool,
    vertices: Arc<Vec<BatchVertex>>,
    /// The batch index of the run's first vertex.
    first: usize,
    materials_at_start: Option<[Material; 2]>,
    changes: Vec<MaterialChange>,
    /// The buffers to shade into.
    out: ShadedRun,
    /// Where its map and masks are copied to, and that one's generation.
    maps: Arc<Mutex<BatchMaps>>,
    generation: u64,
}

/// Where a run's shading stands.
enum RunState {
    /// Not started: what it takes.
    Waiting(Box<RunInput>),
    /// Shaded (None: the shading panicked, and the run is to be shaded again at the draw).
    Done(Option<ShadedRun>),
    /// Taken by the thread that claimed it, and not done yet.
    Running,
}

/// One sealed run's shading, done by the first thread to claim it.
struct RunJob {
    claimed: AtomicBool,
    state: Mutex<RunState>,
    done: Condvar,
    /// A thread waits on `done` (set and read with `state` locked): only then is it
    /// notified. A notification is a system call each time, waited for or not (the
    /// off-screen API scene made ~64 a frame, one a run of 16384 then, on the shading
    /// thread; with this, 12 calls to futex a frame in all).
    waited: AtomicBool,
    /// The process that made the job: a child made by fork() has none of the parent's
    /// drawing threads, so a run one of them claimed will never be done there.
    process: u32,
}

/// A lock that a panic elsewhere does not spoil (the state is only replaced whole).
fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|e| e.into_inner())
}

/// `lock` if no other thread holds the lock (None if one does: a thread of the parent
/// process, after fork(), may have held it and never let go).
fn try_lock<T>(m: &Mutex<T>) -> Option<MutexGuard<'_, T>> {
    match m.try_lock() {
        Ok(held) => Some(held),
        Err(std::sync::TryLockError::Poisoned(e)) => Some(e.into_inner()),
        Err(std::sync::TryLockError::WouldBlock) => None,
    }
}

impl RunJob {
    /// Shades the run if no thread has claimed it yet; false if one had.
    fn claim_and_run(&self) -> bool {
        if self.claimed.swap(true, Ordering::AcqRel) {
            return false;
        }
        let taken = std::mem::replace(&mut *lock(&self.state), RunState::Running);
        let RunState::Waiting(input) = taken else {
            return true;
        };
        let RunInput {
            ds,
            batch,
            part,
            plain,
            one_color,
            vertices,
            first,
            materials_at_start,
            changes,
            mut out,
            maps,
            generation,
        } = *input;
        // A panic here would end a pool thread's process; caught, the run is shaded
        // again on the drawing thread, inside its C boundary.
        let shaded = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            out.fit(vertices.len());
            out.written = CACHE.with_borrow_mut(|(cache, last)| {
                // The cache keeps the vertices of this batch's earlier runs shaded here
                // when no material changed (a mesh's rows reach across runs; forgetting
                // them at every run shaded a tenth of them again): its map entries
                // name them by part and slot, and every part outlives the draw.
                let run = ShadeRun {
                    vertices: &vertices,
                    first,
                    base: part << RUN_SHIFT,
                    materials_at_start: materials_at_start.as_ref(),
                    changes: &changes,
                    distinct: false,
                    keep_cache: plain && *last == Some(batch),
                    one_color,
                };
                *last = plain.then_some(batch);
                let (shaded, map, masks) = (&mut out.shaded, &mut out.map, &mut out.masks);
                shade_run(&ds, &run, shaded, &mut out.snapped, map, masks, cache)
            });
            // (At its end, where the thread's cache holds the run.)
            // (A load first: the exchange writes the shared line.)
            let fail = FAIL_RUN.load(Ordering::Relaxed) == part
                && FAIL_RUN
                    .compare_exchange(part, usize::MAX, Ordering::Relaxed, Ordering::Relaxed)
                    .is_ok();
            assert!(
                !fail,
                "the shading of run {part} fails (fail_shading_of_run)"
            );
            // (Not in a child made by fork() if the lock is held: a thread of the parent
            // held it, and the draw copies the run's map. The process is asked only
            // then: std::process::id() is a system call each time.)
            let held = try_lock(&maps)
                .or_else(|| (self.process == std::process::id()).then(|| lock(&maps)));
            out.placed = held.map(|mut held| {
                let snapped = out.snapped.get(..out.written).unwrap_or(&[]);
                held.place(part * SEALED_RUN, &out.map, &out.masks, snapped);
                generation
            });
            out
        }))
        .ok();
        if shaded.is_none() {
            // The thread's kept cache may name slots of this run as it numbered them,
            // and the draw shades the run again, numbered from its start: the next run
            // this thread shades must not find them.
            CACHE.with_borrow_mut(|(_, last)| *last = None);
        }
        // The run's vertices are let go before it is done: the batch's share is then the
        // last, and its vector is kept for the next run (`Batch::clear`).
        drop((ds, vertices));
        let mut state = lock(&self.state);
        *state = RunState::Done(shaded);
        let waited = self.waited.load(Ordering::Relaxed);
        drop(state);
        if waited {
            self.done.notify_all();
        }
        true
    }

    /// The shaded run, shading it here if no thread has started it and waiting for the
    /// thread that has otherwise; None if its shading failed or cannot finish (claimed
    /// by a thread of the parent process, after fork()).
    fn finish(&self) -> Option<ShadedRun> {
        if !self.claim_and_run() {
            // Claimed by another thread: mostly done already. Claimed by a thread of the
            // parent process (after fork()) and not done, the run can never be done
            // here, and that thread may even have held the lock at the fork. (The
            // process is asked only then: std::process::id() is a system call.)
            if let Some(mut state) = try_lock(&self.state)
                && let RunState::Done(run) = &mut *state
            {
                return run.take();
            }
            if self.process != std::process::id() {
                return None;
            }
        }
        let mut state = lock(&self.state);
        loop {
            if let RunState::Done(run) = &mut *state {
                return run.take();
            }
            // Claimed by another thread, which is shading it or about to take it.
            self.waited.store(true, Ordering::Relaxed);
            state = self.done.wait(state).unwrap_or_else(|e| e.into_inner());
        }
    }
}

/// The runs of the batch being recorded that were handed out to be shaded.
#[derive(Default)]
pub struct EarlyShading {
    /// The draw state of the batch, made when its first run was sealed (the batch is
    /// drawn before any state it depends on changes), and the batch's number.
    ds: Option<(Arc<DrawState>, u64)>,
    /// One per sealed run, in order.
    jobs: Vec<Arc<RunJob>>,
    /// The materials at the start of the next run (None: the batch's own, no change
    /// yet), and how many of the batch's material changes they take in.
    materials: Option<[Material; 2]>,
    changes_applied: usize,
    /// Buffers of shaded runs, kept for the next ones.
    spare: Vec<ShadedRun>,
    /// The batch-wide map the runs are copied into.
    maps: SharedMaps,
}

impl std::fmt::Debug for EarlyShading {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("EarlyShading")
            .field("runs", &self.jobs.len())
            .field("spare", &self.spare.len())
            .finish()
    }
}

impl EarlyShading {
    /// Hands the run of `batch` sealed from index `first` on (`Batch::seal`) to the
    /// drawing pool. Without a pool it waits for the draw.
    pub fn start(
        &mut self,
        state: &State,
        fb: &Framebuffer,
        batch: &Batch,
        first: usize,
        vertices: Arc<Vec<BatchVertex>>,
    ) {
        let (ds, number) = self
            .ds
            .get_or_insert_with(|| {
                let number = NEXT_BATCH.fetch_add(1, Ordering::Relaxed);
                (Arc::new(DrawState::new(state, fb)), number)
            })
            .clone();
        // The run gets the materials as they stand at its first vertex and the changes
        // within it only (a copy of every change at each run was quadratic in a batch
        // with a glMaterial per vertex).
        let (at_start, changes) = batch.material_changes();
        let end = first + vertices.len();
        // (Asked once: a system call each time.)
        let process = std::process::id();
        let mut next = self.changes_applied;
        while let Some(c) = changes.get(next).filter(|c| c.vertex <= first) {
            let m = self
                .materials
                .get_or_insert(at_start.copied().unwrap_or(ds.materials));
            super::transform::apply_change(m, c);
            next += 1;
        }
        self.changes_applied = next;
        let within = changes[next..].iter().take_while(|c| c.vertex < end);
        let maps = self.maps.current(process);
        let input = RunInput {
            batch: number,
            part: self.jobs.len(),
            plain: changes.is_empty(),
            one_color: !batch.color_varying(),
            vertices,
            first,
            materials_at_start: self.materials.or(at_start.copied()),
            changes: within.copied().collect(),
            out: self.spare.pop().unwrap_or_default(),
            ds,
            maps: maps.maps.clone(),
            generation: maps.generation,
        };
        let job = Arc::new(RunJob {
            claimed: AtomicBool::new(false),
            state: Mutex::new(RunState::Waiting(Box::new(input))),
            done: Condvar::new(),
            waited: AtomicBool::new(false),
            process,
        });
        self.jobs.push(job.clone());
        RUNS_SEALED.fetch_add(1, Ordering::Relaxed);
        if let Some(pool) = super::drawing_pool_of(process) {
            pool.pool.spawn(move || {
                job.claim_and_run();
            });
        }
    }

    /// The shaded runs, in order, once all are done: None for one whose shading failed
    /// or cannot finish here (claimed by a thread of the parent process, after fork()),
    /// which the caller shades again from its vertices (a run is never given back
    /// unless `run_done`). This thread first shades every run not claimed yet, from the
    /// last back, while the pool works forward from the first, and then waits for the
    /// pool's. (Waiting for each run in turn instead, this thread found every next run
    /// claimed by the pool while it woke, and shaded none.)
    pub(super) fn finish(&mut self) -> Vec<Option<ShadedRun>> {
        for job in self.jobs.iter().rev() {
            job.claim_and_run();
        }
        let mut runs: Vec<Option<ShadedRun>> = self.jobs.iter().map(|j| j.finish()).collect();
        self.jobs.clear();
        if SHADE_AGAIN.load(Ordering::Relaxed) {
            self.spare.extend(runs.iter_mut().filter_map(Option::take));
        }
        let shaded = runs.iter().filter(|r| r.is_some()).count();
        RUNS_DRAWN.fetch_add(shaded, Ordering::Relaxed);
        runs
    }

    /// Whether run `k` of the batch is shaded (and its shading did not fail): its
    /// vertices are then needed no more (`Batch::recycle_next_run`). Never waits (a lock
    /// held by another thread, or by a thread of the parent process after fork(), is
    /// taken as not done).
    pub fn run_done(&self, k: usize) -> bool {
        let Some(job) = self.jobs.get(k) else {
            return false;
        };
        !SHADE_AGAIN.load(Ordering::Relaxed)
            && job.claimed.load(Ordering::Acquire)
            && matches!(job.state.try_lock().as_deref(), Ok(RunState::Done(Some(_))))
    }

    /// A buffer for a run's shading (`ShadedRun`), kept from an earlier run if any.
    pub(super) fn spare_run(&mut self) -> ShadedRun {
        self.spare.pop().unwrap_or_default()
    }

    /// The batch-wide map and masks, taken (until `put_maps`) with the generation that
    /// `ShadedRun::placed` names for a run copied into them. Only once the runs are done
    /// (`finish`): no thread copies into them then.
    pub(super) fn take_maps(&mut self) -> (u64, BatchMaps) {
        let current = self.maps.current(std::process::id());
        (
            current.generation,
            std::mem::take(&mut *lock(&current.maps)),
        )
    }

    /// Gives back what `take_maps` took, for the next batch.
    pub(super) fn put_maps(&mut self, maps: BatchMaps) {
        *lock(&self.maps.current(std::process::id()).maps) = maps;
    }

    /// Keeps the buffers of drawn runs for the next ones.
    pub(super) fn recycle(&mut self, runs: Vec<ShadedRun>) {
        self.spare.extend(runs);
    }

    /// Forgets the batch's runs (it was drawn or dropped): those not started are never
    /// shaded, those being shaded are waited for, so that the batch gets its vectors
    /// back.
    pub fn reset(&mut self) {
        self.truncate(0);
    }

    /// Forgets the runs from run `k` on, as `reset` forgets all (the batch took them
    /// back: `Batch::unseal_from`). The next run sealed gets its materials worked out
    /// from the batch's start again.
    pub fn truncate(&mut self, k: usize) {
        let jobs: Vec<Arc<RunJob>> = self.jobs.drain(k.min(self.jobs.len())..).collect();
        for job in jobs {
            if !job.claimed.swap(true, Ordering::AcqRel) {
                if let RunState::Waiting(input) =
                    std::mem::replace(&mut *lock(&job.state), RunState::Done(None))
                {
                    self.spare.push(input.out);
                }
            } else if let Some(run) = job.finish() {
                self.spare.push(run);
            }
        }
        // (A new batch number too: a thread's kept cache may name slots of the runs
        // forgotten, and those runs' places are sealed again with other vertices.)
        self.ds = None;
        self.materials = None;
        self.changes_applied = 0;
    }
}

/// A batch index's run is the index >> RUN_SHIFT, its place in the run the low bits.
pub(super) const RUN_SHIFT: u32 = SEALED_RUN.trailing_zeros();
const _: () = assert!(SEALED_RUN.is_power_of_two());

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn batch_maps_take_each_run_at_its_place_and_only_grow() {
        let mut maps = BatchMaps::default();
        maps.place(4, &[7, 8], &[1, 2], &[[3, 4]]);
        assert_eq!(
            (&maps.map[..], &maps.masks[..]),
            (&[0, 0, 0, 0, 7, 8][..], &[0, 0, 0, 0, 1, 2][..])
        );
        assert_eq!(maps.snapped, [[0, 0], [0, 0], [0, 0], [0, 0], [3, 4]]);
        maps.place(0, &[5, 6], &[3, 4], &[[1, 2], [5, 6]]);
        // A shorter batch later leaves the entries past it as they were.
        assert_eq!(maps.map, [5, 6, 0, 0, 7, 8]);
        assert_eq!(maps.masks, [3, 4, 0, 0, 1, 2]);
        assert_eq!(maps.snapped, [[1, 2], [5, 6], [0, 0], [0, 0], [3, 4]]);
    }

    #[test]
    fn maps_taken_are_the_ones_runs_were_placed_in() {
        let mut early = EarlyShading::default();
        let generation = early.maps.current(std::process::id()).generation;
        lock(&early.maps.current(std::process::id()).maps).place(0, &[9], &[1], &[]);
        let (taken_generation, taken) = early.take_maps();
        assert_eq!((taken_generation, &taken.map[..]), (generation, &[9][..]));
        early.put_maps(taken);
        assert_eq!(lock(&early.maps.current(std::process::id()).maps).map, [9]);
        // Another context's maps are another generation.
        assert_ne!(EarlyShading::default().take_maps().0, generation);
    }
}

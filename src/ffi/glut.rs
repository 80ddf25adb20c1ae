//! The GLUT entry points, headless (see `glut` for the rules of the frame). Every window
//! is an OSMesa context of litgl drawing into memory; its frames are written as PNG.
//!
//! GLUT is process-global state; it lives behind a mutex that is never held while a
//! user callback runs, because callbacks call GLUT and GL again.

#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]

use std::ffi::CStr;
use std::os::raw::{c_char, c_int, c_uchar, c_uint, c_void};
use std::sync::Mutex;

use super::osmesa::{OSMesaContext, OSMesaDestroyContext, OSMesaMakeCurrent};
use super::with_current;
use crate::consts::{GL_RGBA, GL_UNSIGNED_BYTE};
use crate::glut::consts::*;
use crate::glut::{Event, Glut, SCREEN_SIZE, Step, fonts, shapes, teapot};
use crate::types::{GLdouble, GLfloat, GLint};

/// A display, idle or close callback.
pub type GlutVoidFunc = Option<extern "C" fn()>;
/// A reshape or motion callback: two ints.
pub type GlutIntIntFunc = Option<extern "C" fn(c_int, c_int)>;
/// A keyboard callback: key, x, y.
pub type GlutKeyFunc = Option<extern "C" fn(c_uchar, c_int, c_int)>;
/// A special-key callback: key, x, y.
pub type GlutSpecialFunc = Option<extern "C" fn(c_int, c_int, c_int)>;
/// A mouse callback: button, state, x, y.
pub type GlutMouseFunc = Option<extern "C" fn(c_int, c_int, c_int, c_int)>;
/// An entry, visibility, menu-status or timer callback: one int.
pub type GlutIntFunc = Option<extern "C" fn(c_int)>;

#[derive(Default, Clone, Copy)]
struct Callbacks {
    display: GlutVoidFunc,
    reshape: GlutIntIntFunc,
    keyboard: GlutKeyFunc,
    keyboard_up: GlutKeyFunc,
    special: GlutSpecialFunc,
    special_up: GlutSpecialFunc,
    mouse: GlutMouseFunc,
    motion: GlutIntIntFunc,
    passive: GlutIntIntFunc,
    entry: GlutIntFunc,
    visibility: GlutIntFunc,
}

struct WindowGl {
    /// The window's context, as an address (contexts are process-wide objects).
    ctx: usize,
    buffer: Vec<u8>,
    callbacks: Callbacks,
}

struct State {
    glut: Glut,
    windows: Vec<Option<WindowGl>>,
    timers: Vec<(GlutIntFunc, c_int)>,
    idle: GlutVoidFunc,
    output: String,
    mouse: (c_int, c_int),
    swapped: bool,
    menus: i32,
    current_menu: i32,
}

static STATE: Mutex<Option<State>> = Mutex::new(None);

/// Runs `f` on the GLUT state (initialising it on first use), inside the panic
/// boundary; returns R::default() if the state cannot be had.
fn with_state<R: Default>(what: &str, f: impl FnOnce(&mut State) -> R) -> R {
    super::boundary(what, || {
        let Ok(mut guard) = STATE.lock() else {
            return R::default();
        };
        let state = guard.get_or_insert_with(|| {
            let env = |k: &str| std::env::var(k).ok();
            let glut = Glut::new(
                env("LITGL_FRAMES").as_deref(),
                env("LITGL_EVENTS").as_deref(),
                env("LITGL_SIZE").as_deref(),
            )
            .unwrap_or_else(|e| {
                eprintln!("litgl: {e}");
                std::process::exit(2);
            });
            State {
                glut,
                windows: Vec::new(),
                timers: Vec::new(),
                idle: None,
                output: env("LITGL_OUTPUT").unwrap_or_else(default_output),
                mouse: (0, 0),
                swapped: false,
                menus: 0,
                current_menu: 0,
            }
        });
        f(state)
    })
}

/// The program's name with ".png", in the current directory.
fn default_output() -> String {
    let exe = std::env::current_exe().ok();
    let name = exe
        .as_ref()
        .and_then(|p| p.file_stem())
        .map_or("glut".to_string(), |n| n.to_string_lossy().to_string());
    format!("{name}.png")
}

fn callbacks_of(state: &State, id: usize) -> Callbacks {
    state
        .windows
        .get(id.wrapping_sub(1))
        .and_then(|w| w.as_ref())
        .map(|w| w.callbacks)
        .unwrap_or_default()
}

fn set_callback(what: &str, f: impl FnOnce(&mut Callbacks)) {
    with_state(what, |s| {
        let id = s.glut.current;
        if let Some(Some(w)) = s.windows.get_mut(id.wrapping_sub(1)) {
            f(&mut w.callbacks);
        }
    })
}

/// Makes window `id`'s context current.
fn make_current(state: &mut State, id: usize) {
    if let Some(Some(w)) = state.windows.get_mut(id.wrapping_sub(1)) {
        let (width, height) = state.glut.window(id).map_or((1, 1), |w| w.size);
        // SAFETY: `ctx` was made by OSMesaCreateContextExt and is destroyed only with
        // the window; the buffer is the window's and holds width × height pixels.
        unsafe {
            OSMesaMakeCurrent(
                w.ctx as OSMesaContext,
                w.buffer.as_mut_ptr().cast(),
                GL_UNSIGNED_BYTE,
                width,
                height,
            );
        }
        state.glut.current = id;
    }
}

/// Writes the finished frame of the current window.
fn complete_frame() {
    let (path, opaque) = with_state("glutSwapBuffers", |s| {
        let n = s.glut.frame_done();
        let alpha = s
            .glut
            .window(s.glut.current)
            .is_some_and(|w| w.display_mode & GLUT_ALPHA as u32 != 0);
        (Glut::frame_path(&s.output, n, s.glut.frames_wanted), !alpha)
    });
    // A window without GLUT_ALPHA has no alpha channel: it reads back as 255.
    let written = with_current("glutSwapBuffers", |c| {
        let p = std::path::Path::new(&path);
        c.write_png_as(p, opaque).err().or(Some(String::new()))
    });
    match written {
        Some(e) if e.is_empty() => {}
        Some(e) => {
            eprintln!("litgl: cannot write {path}: {e}");
            std::process::exit(1);
        }
        None => {
            eprintln!("litgl: no window to write {path} from");
            std::process::exit(1);
        }
    }
}

// ---- Initialisation ---------------------------------------------------------------

/// Initialises GLUT: reads LITGL_FRAMES, LITGL_EVENTS, LITGL_SIZE and LITGL_OUTPUT, and
/// removes the X options (-display, -geometry, -iconic, -direct, -indirect, -gldebug,
/// -sync) from `argv`; -geometry WxH sets the initial window size.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutInit(pargc: *mut c_int, argv: *mut *mut c_char) {
    with_state("glutInit", |s| {
        if pargc.is_null() || argv.is_null() {
            return;
        }
        // SAFETY: the caller passes main's argc and argv.
        let argc = unsafe { *pargc }.max(0) as usize;
        let mut kept: Vec<*mut c_char> = Vec::with_capacity(argc);
        let mut i = 0;
        while i < argc {
            // SAFETY: argv holds argc pointers.
            let p = unsafe { *argv.add(i) };
            let arg = if p.is_null() {
                ""
            } else {
                // SAFETY: each argument is a NUL-terminated string.
                unsafe { CStr::from_ptr(p) }.to_str().unwrap_or("")
            };
            let takes_value = matches!(arg, "-display" | "-geometry");
            let flag = matches!(
                arg,
                "-iconic" | "-direct" | "-indirect" | "-gldebug" | "-sync"
            );
            if i > 0 && (takes_value || flag) {
                if arg == "-geometry" && i + 1 < argc {
                    // SAFETY: as above.
                    let v = unsafe { *argv.add(i + 1) };
                    if !v.is_null() {
                        // SAFETY: as above.
                        let g = unsafe { CStr::from_ptr(v) }.to_string_lossy();
                        let size = g.split(['+', '-']).next().unwrap_or("");
                        if let Some(size) = crate::glut::parse_size(size) {
                            s.glut.init_size = size;
                        }
                    }
                }
                i += if takes_value { 2 } else { 1 };
                continue;
            }
            kept.push(p);
            i += 1;
        }
        for (k, p) in kept.iter().enumerate() {
            // SAFETY: kept has at most argc entries, all within argv.
            unsafe { *argv.add(k) = *p };
        }
        if kept.len() < argc {
            // SAFETY: argv[argc] exists (the terminating NULL); we end the list early.
            unsafe { *argv.add(kept.len()) = std::ptr::null_mut() };
        }
        // SAFETY: as above.
        unsafe { *pargc = kept.len() as c_int };
    })
}

/// Sets the display mode of windows created later (GLUT_RGB, GLUT_DOUBLE, GLUT_DEPTH...).
#[unsafe(no_mangle)]
pub extern "C" fn glutInitDisplayMode(mode: c_uint) {
    with_state("glutInitDisplayMode", |s| s.glut.init_display_mode = mode)
}

/// Sets the display mode from a string: the words rgb, rgba, single, double, depth,
/// stencil, accum, alpha are understood; others are ignored.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutInitDisplayString(string: *const c_char) {
    if string.is_null() {
        return;
    }
    // SAFETY: the caller passes a NUL-terminated string.
    let text = unsafe { CStr::from_ptr(string) }
        .to_string_lossy()
        .to_lowercase();
    let mut mode = 0u32;
    for word in text.split_whitespace() {
        let name = word.split(['=', '<', '>', '~']).next().unwrap_or("");
        mode |= match name {
            "double" => GLUT_DOUBLE,
            "depth" => GLUT_DEPTH,
            "stencil" => GLUT_STENCIL,
            "accum" => GLUT_ACCUM,
            "alpha" => GLUT_ALPHA,
            "samples" => GLUT_MULTISAMPLE,
            _ => 0,
        } as u32;
    }
    with_state("glutInitDisplayString", |s| s.glut.init_display_mode = mode)
}

/// Sets the size of windows created later (LITGL_SIZE overrides it).
#[unsafe(no_mangle)]
pub extern "C" fn glutInitWindowSize(width: c_int, height: c_int) {
    with_state("glutInitWindowSize", |s| {
        if width > 0 && height > 0 {
            s.glut.init_size = (width.min(16384), height.min(16384));
        }
    })
}

/// Sets the position of windows created later (recorded; there is no screen).
#[unsafe(no_mangle)]
pub extern "C" fn glutInitWindowPosition(x: c_int, y: c_int) {
    with_state("glutInitWindowPosition", |s| s.glut.init_position = (x, y))
}

// ---- Windows ----------------------------------------------------------------------

/// Creates a window (an off-screen context of the window's size) and makes it current.
/// Returns its id, or 0 if it could not be made.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutCreateWindow(title: *const c_char) -> c_int {
    let title = if title.is_null() {
        String::new()
    } else {
        // SAFETY: the caller passes a NUL-terminated string.
        unsafe { CStr::from_ptr(title) }
            .to_string_lossy()
            .to_string()
    };
    with_state("glutCreateWindow", |s| {
        let mode = s.glut.init_display_mode;
        let has = |bit: c_uint| mode & bit != 0;
        let config = crate::context::ContextConfig::window(
            has(GLUT_DEPTH as c_uint),
            has(GLUT_STENCIL as c_uint),
            has(GLUT_ACCUM as c_uint),
        );
        let ctx = super::osmesa::create_context(GL_RGBA, config);
        if ctx.is_null() {
            return 0;
        }
        let id = s.glut.create_window(&title);
        let (w, h) = s.glut.window(id).map_or((1, 1), |w| w.size);
        s.windows.push(Some(WindowGl {
            ctx: ctx as usize,
            buffer: vec![0; w as usize * h as usize * 4],
            callbacks: Callbacks::default(),
        }));
        make_current(s, id);
        id as c_int
    })
}

/// Destroys a window and its context.
#[unsafe(no_mangle)]
pub extern "C" fn glutDestroyWindow(window: c_int) {
    with_state("glutDestroyWindow", |s| {
        let id = window.max(0) as usize;
        if let Some(slot) = s.windows.get_mut(id.wrapping_sub(1))
            && let Some(w) = slot.take()
        {
            OSMesaDestroyContext(w.ctx as OSMesaContext);
        }
        if let Some(slot) = s.glut.windows.get_mut(id.wrapping_sub(1)) {
            *slot = None;
        }
        if s.glut.current == id {
            s.glut.current = 0;
        }
    })
}

/// Makes `window` current.
#[unsafe(no_mangle)]
pub extern "C" fn glutSetWindow(window: c_int) {
    with_state("glutSetWindow", |s| make_current(s, window.max(0) as usize))
}

/// The current window's id (0 if none).
#[unsafe(no_mangle)]
pub extern "C" fn glutGetWindow() -> c_int {
    with_state("glutGetWindow", |s| s.glut.current as c_int)
}

/// Sets the current window's title.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutSetWindowTitle(title: *const c_char) {
    if title.is_null() {
        return;
    }
    // SAFETY: the caller passes a NUL-terminated string.
    let t = unsafe { CStr::from_ptr(title) }
        .to_string_lossy()
        .to_string();
    with_state("glutSetWindowTitle", |s| {
        if let Some(w) = s.glut.current_window() {
            w.title = t;
        }
    })
}

/// Sets the current window's icon title (recorded nowhere: there is no icon).
#[unsafe(no_mangle)]
pub extern "C" fn glutSetIconTitle(_title: *const c_char) {}

/// Resizes the current window: a new framebuffer of that size, and a reshape.
#[unsafe(no_mangle)]
pub extern "C" fn glutReshapeWindow(width: c_int, height: c_int) {
    with_state("glutReshapeWindow", |s| {
        if width <= 0 || height <= 0 || s.glut.size_override.is_some() {
            return;
        }
        let id = s.glut.current;
        let size = (width.min(16384), height.min(16384));
        if let Some(w) = s.glut.current_window() {
            w.size = size;
            w.reshape = true;
            w.redisplay = true;
        }
        if let Some(Some(w)) = s.windows.get_mut(id.wrapping_sub(1)) {
            w.buffer = vec![0; size.0 as usize * size.1 as usize * 4];
        }
        make_current(s, id);
    })
}

/// Moves the current window (recorded for glutGet).
#[unsafe(no_mangle)]
pub extern "C" fn glutPositionWindow(x: c_int, y: c_int) {
    with_state("glutPositionWindow", |s| {
        if let Some(w) = s.glut.current_window() {
            w.position = (x, y);
        }
    })
}

/// Makes the current window the size of the screen (1280 x 1024).
#[unsafe(no_mangle)]
pub extern "C" fn glutFullScreen() {
    glutReshapeWindow(SCREEN_SIZE.0, SCREEN_SIZE.1);
    glutPositionWindow(0, 0);
}

/// Accepted: a headless window is never shown or hidden.
#[unsafe(no_mangle)]
pub extern "C" fn glutShowWindow() {}

/// Accepted: a headless window is never shown or hidden.
#[unsafe(no_mangle)]
pub extern "C" fn glutHideWindow() {}

/// Accepted: a headless window is never shown or hidden.
#[unsafe(no_mangle)]
pub extern "C" fn glutIconifyWindow() {}

/// Asks for the current window to be drawn again at the next frame.
#[unsafe(no_mangle)]
pub extern "C" fn glutPostRedisplay() {
    with_state("glutPostRedisplay", |s| {
        if let Some(w) = s.glut.current_window() {
            w.redisplay = true;
        }
    })
}

/// Asks for `window` to be drawn again at the next frame.
#[unsafe(no_mangle)]
pub extern "C" fn glutPostWindowRedisplay(window: c_int) {
    with_state("glutPostWindowRedisplay", |s| {
        if let Some(w) = s.glut.window_mut(window.max(0) as usize) {
            w.redisplay = true;
        }
    })
}

/// Ends the frame of a double-buffered window: the frame is written.
#[unsafe(no_mangle)]
pub extern "C" fn glutSwapBuffers() {
    let double = with_state("glutSwapBuffers", |s| {
        let id = s.glut.current;
        s.swapped = true;
        s.glut.window(id).is_some_and(|w| w.double_buffered())
    });
    if double {
        complete_frame();
    }
}

// ---- Callbacks ----------------------------------------------------------------------

/// Sets the current window's display callback.
#[unsafe(no_mangle)]
pub extern "C" fn glutDisplayFunc(callback: GlutVoidFunc) {
    set_callback("glutDisplayFunc", |c| c.display = callback)
}

/// Sets the current window's reshape callback (without one, reshape sets the viewport).
#[unsafe(no_mangle)]
pub extern "C" fn glutReshapeFunc(callback: GlutIntIntFunc) {
    set_callback("glutReshapeFunc", |c| c.reshape = callback)
}

/// Sets the current window's keyboard callback.
#[unsafe(no_mangle)]
pub extern "C" fn glutKeyboardFunc(callback: GlutKeyFunc) {
    set_callback("glutKeyboardFunc", |c| c.keyboard = callback)
}

/// Sets the current window's key-release callback.
#[unsafe(no_mangle)]
pub extern "C" fn glutKeyboardUpFunc(callback: GlutKeyFunc) {
    set_callback("glutKeyboardUpFunc", |c| c.keyboard_up = callback)
}

/// Sets the current window's special-key callback.
#[unsafe(no_mangle)]
pub extern "C" fn glutSpecialFunc(callback: GlutSpecialFunc) {
    set_callback("glutSpecialFunc", |c| c.special = callback)
}

/// Sets the current window's special-key-release callback.
#[unsafe(no_mangle)]
pub extern "C" fn glutSpecialUpFunc(callback: GlutSpecialFunc) {
    set_callback("glutSpecialUpFunc", |c| c.special_up = callback)
}

/// Sets the current window's mouse-button callback.
#[unsafe(no_mangle)]
pub extern "C" fn glutMouseFunc(callback: GlutMouseFunc) {
    set_callback("glutMouseFunc", |c| c.mouse = callback)
}

/// Sets the current window's motion (button held) callback.
#[unsafe(no_mangle)]
pub extern "C" fn glutMotionFunc(callback: GlutIntIntFunc) {
    set_callback("glutMotionFunc", |c| c.motion = callback)
}

/// Sets the current window's passive-motion callback.
#[unsafe(no_mangle)]
pub extern "C" fn glutPassiveMotionFunc(callback: GlutIntIntFunc) {
    set_callback("glutPassiveMotionFunc", |c| c.passive = callback)
}

/// Sets the current window's entry callback (never called: the pointer never leaves).
#[unsafe(no_mangle)]
pub extern "C" fn glutEntryFunc(callback: GlutIntFunc) {
    set_callback("glutEntryFunc", |c| c.entry = callback)
}

/// Sets the current window's visibility callback (called once, visible, before the
/// first frame).
#[unsafe(no_mangle)]
pub extern "C" fn glutVisibilityFunc(callback: GlutIntFunc) {
    set_callback("glutVisibilityFunc", |c| c.visibility = callback)
}

/// Sets the idle callback, run once between frames.
#[unsafe(no_mangle)]
pub extern "C" fn glutIdleFunc(callback: GlutVoidFunc) {
    with_state("glutIdleFunc", |s| {
        s.idle = callback;
        s.glut.has_idle = callback.is_some();
    })
}

/// Runs `callback(value)` once, `msecs` later on the virtual clock.
#[unsafe(no_mangle)]
pub extern "C" fn glutTimerFunc(msecs: c_uint, callback: GlutIntFunc, value: c_int) {
    with_state("glutTimerFunc", |s| {
        if callback.is_none() {
            return;
        }
        let index = s
            .timers
            .iter()
            .position(|t| t.0.is_none())
            .unwrap_or(s.timers.len());
        if index == s.timers.len() {
            s.timers.push((callback, value));
        } else {
            s.timers[index] = (callback, value);
        }
        s.glut.add_timer(index, msecs);
    })
}

// ---- The main loop ------------------------------------------------------------------

/// Runs one step of the main loop; returns false when the loop is over.
fn run_step() -> bool {
    let step = with_state("glutMainLoop", |s| Some(s.glut.next_step())).unwrap_or(Step::Exit);
    match step {
        Step::Exit => return false,
        Step::Reshape(id, w, h) => {
            let cb = with_state("glutMainLoop", |s| {
                make_current(s, id);
                callbacks_of(s, id).reshape
            });
            match cb {
                Some(f) => f(w, h),
                None => with_current("glViewport", |c| c.viewport(0, 0, w, h)),
            }
        }
        Step::Display(id) => {
            let (cb, vis) = with_state("glutMainLoop", |s| {
                make_current(s, id);
                s.swapped = false;
                let c = callbacks_of(s, id);
                (
                    c.display,
                    if s.glut.frames_done == 0 {
                        c.visibility
                    } else {
                        None
                    },
                )
            });
            if let Some(v) = vis {
                v(GLUT_VISIBLE);
            }
            if let Some(f) = cb {
                f();
            }
            // Single-buffered windows end their frame when display returns; so does a
            // double-buffered one whose display never swapped.
            let (double, swapped) = with_state("glutMainLoop", |s| {
                (
                    s.glut.window(id).is_some_and(|w| w.double_buffered()),
                    s.swapped,
                )
            });
            if !double || !swapped {
                complete_frame();
            }
        }
        Step::Repeat(id) => {
            with_state("glutMainLoop", |s| make_current(s, id));
            complete_frame();
        }
        Step::Idle => {
            if let Some(f) = with_state("glutMainLoop", |s| s.idle) {
                f();
            }
        }
        Step::Timer(i) => {
            let t = with_state("glutMainLoop", |s| {
                let t = s.timers.get(i).copied().unwrap_or((None, 0));
                if let Some(slot) = s.timers.get_mut(i) {
                    slot.0 = None;
                }
                t
            });
            if let (Some(f), v) = t {
                f(v);
            }
        }
        Step::Deliver(id, event) => deliver(id, event),
    }
    true
}

fn deliver(id: usize, event: Event) {
    let (c, (mx, my)) = with_state("glutMainLoop", |s| {
        make_current(s, id);
        if let Event::Mouse(_, _, x, y) | Event::Motion(x, y, _) = event {
            s.mouse = (x, y);
        }
        (callbacks_of(s, id), s.mouse)
    });
    match event {
        Event::Key(k) => {
            if let Some(f) = c.keyboard {
                f(k, mx, my);
            }
            if let Some(f) = c.keyboard_up {
                f(k, mx, my);
            }
        }
        Event::Special(k) => {
            if let Some(f) = c.special {
                f(k, mx, my);
            }
            if let Some(f) = c.special_up {
                f(k, mx, my);
            }
        }
        Event::Mouse(button, down, x, y) => {
            if let Some(f) = c.mouse {
                f(button, if down { GLUT_DOWN } else { GLUT_UP }, x, y);
            }
        }
        Event::Motion(x, y, held) => {
            if let Some(f) = if held { c.motion } else { c.passive } {
                f(x, y);
            }
        }
        Event::Frame => {}
    }
}

/// Runs the headless main loop: the frames asked for (LITGL_FRAMES, LITGL_EVENTS), each
/// written as PNG, then exits the process with status 0 (or returns after
/// glutLeaveMainLoop).
#[unsafe(no_mangle)]
pub extern "C" fn glutMainLoop() {
    while run_step() {}
    let left = with_state("glutMainLoop", |s| s.glut.leave);
    if !left {
        exit_after_last_frame();
    }
}

/// Processes one step of the main loop (for programs with a loop of their own); exits
/// the process once every frame asked for is written.
#[unsafe(no_mangle)]
pub extern "C" fn glutMainLoopEvent() {
    if !run_step() {
        let left = with_state("glutMainLoopEvent", |s| s.glut.leave);
        if !left {
            exit_after_last_frame();
        }
    }
}

/// Ends the process once every frame asked for is written, with litgl's drawing threads
/// joined first (a program under valgrind then ends with no thread of litgl's alive).
fn exit_after_last_frame() -> ! {
    crate::pipeline::stop_drawing_threads();
    std::process::exit(0)
}

/// Makes glutMainLoop return.
#[unsafe(no_mangle)]
pub extern "C" fn glutLeaveMainLoop() {
    with_state("glutLeaveMainLoop", |s| s.glut.leave = true)
}

// ---- State --------------------------------------------------------------------------

/// GLUT state: window size and position, GLUT_ELAPSED_TIME (the virtual clock),
/// display-mode queries, GLUT_SCREEN_*; -1 for an unknown name.
#[unsafe(no_mangle)]
pub extern "C" fn glutGet(what: GLenumInt) -> c_int {
    with_state("glutGet", |s| {
        let g = &s.glut;
        let w = g.window(g.current);
        let mode = w.map_or(g.init_display_mode, |w| w.display_mode);
        let bit = |b: c_int| (mode & b as u32 != 0) as c_int;
        match what as c_int {
            GLUT_WINDOW_X => w.map_or(0, |w| w.position.0.max(0)),
            GLUT_WINDOW_Y => w.map_or(0, |w| w.position.1.max(0)),
            GLUT_WINDOW_WIDTH => w.map_or(0, |w| w.size.0),
            GLUT_WINDOW_HEIGHT => w.map_or(0, |w| w.size.1),
            GLUT_WINDOW_BUFFER_SIZE => 32,
            GLUT_WINDOW_RED_SIZE
            | GLUT_WINDOW_GREEN_SIZE
            | GLUT_WINDOW_BLUE_SIZE
            | GLUT_WINDOW_ALPHA_SIZE => 8,
            GLUT_WINDOW_DEPTH_SIZE => 24 * bit(GLUT_DEPTH),
            GLUT_WINDOW_STENCIL_SIZE => 8 * bit(GLUT_STENCIL),
            GLUT_WINDOW_ACCUM_RED_SIZE
            | GLUT_WINDOW_ACCUM_GREEN_SIZE
            | GLUT_WINDOW_ACCUM_BLUE_SIZE
            | GLUT_WINDOW_ACCUM_ALPHA_SIZE => 16 * bit(GLUT_ACCUM),
            GLUT_WINDOW_DOUBLEBUFFER => bit(GLUT_DOUBLE),
            GLUT_WINDOW_RGBA => 1,
            GLUT_WINDOW_PARENT
            | GLUT_WINDOW_NUM_CHILDREN
            | GLUT_WINDOW_COLORMAP_SIZE
            | GLUT_WINDOW_NUM_SAMPLES
            | GLUT_WINDOW_STEREO => 0,
            GLUT_WINDOW_CURSOR => GLUT_CURSOR_INHERIT,
            GLUT_SCREEN_WIDTH => SCREEN_SIZE.0,
            GLUT_SCREEN_HEIGHT => SCREEN_SIZE.1,
            GLUT_SCREEN_WIDTH_MM => 338,
            GLUT_SCREEN_HEIGHT_MM => 270,
            GLUT_MENU_NUM_ITEMS => 0,
            GLUT_DISPLAY_MODE_POSSIBLE => 1,
            GLUT_INIT_WINDOW_X => g.init_position.0,
            GLUT_INIT_WINDOW_Y => g.init_position.1,
            GLUT_INIT_WINDOW_WIDTH => g.init_size.0,
            GLUT_INIT_WINDOW_HEIGHT => g.init_size.1,
            GLUT_INIT_DISPLAY_MODE => g.init_display_mode as c_int,
            GLUT_ELAPSED_TIME => g.clock_ms.min(c_int::MAX as i64) as c_int,
            GLUT_INIT_STATE => 1,
            GLUT_VERSION => 30400,
            GLUT_FULL_SCREEN => 0,
            _ => -1,
        }
    })
}

/// The type glutGet takes (a GLenum, as in freeglut's header).
pub type GLenumInt = crate::types::GLenum;

/// The modifier keys held during the current event: none (scripted events carry none).
#[unsafe(no_mangle)]
pub extern "C" fn glutGetModifiers() -> c_int {
    0
}

/// Input devices: a keyboard and a three-button mouse.
#[unsafe(no_mangle)]
pub extern "C" fn glutDeviceGet(what: GLenumInt) -> c_int {
    match what as c_int {
        GLUT_HAS_KEYBOARD | GLUT_HAS_MOUSE => 1,
        GLUT_NUM_MOUSE_BUTTONS => 3,
        GLUT_DEVICE_IGNORE_KEY_REPEAT => 0,
        GLUT_DEVICE_KEY_REPEAT => GLUT_KEY_REPEAT_DEFAULT,
        _ => 0,
    }
}

/// Overlays: none.
#[unsafe(no_mangle)]
pub extern "C" fn glutLayerGet(what: GLenumInt) -> c_int {
    match what as c_int {
        GLUT_LAYER_IN_USE => GLUT_NORMAL,
        GLUT_TRANSPARENT_INDEX | GLUT_OVERLAY_DAMAGED => -1,
        _ => 0,
    }
}

/// Accepted: there is no pointer to draw.
#[unsafe(no_mangle)]
pub extern "C" fn glutSetCursor(_cursor: c_int) {}

/// Accepted: there is no pointer to move.
#[unsafe(no_mangle)]
pub extern "C" fn glutWarpPointer(_x: c_int, _y: c_int) {}

/// Accepted (no key ever repeats).
#[unsafe(no_mangle)]
pub extern "C" fn glutIgnoreKeyRepeat(_ignore: c_int) {}

/// Options (GLUT_ACTION_ON_WINDOW_CLOSE ...): accepted.
#[unsafe(no_mangle)]
pub extern "C" fn glutSetOption(_option: GLenumInt, _value: c_int) {}

// ---- Menus: accepted, never shown -----------------------------------------------------

/// Creates a menu (never shown); returns its id.
#[unsafe(no_mangle)]
pub extern "C" fn glutCreateMenu(_callback: GlutIntFunc) -> c_int {
    with_state("glutCreateMenu", |s| {
        s.menus += 1;
        s.current_menu = s.menus;
        s.menus
    })
}

/// Destroys a menu.
#[unsafe(no_mangle)]
pub extern "C" fn glutDestroyMenu(_menu: c_int) {}

/// The current menu.
#[unsafe(no_mangle)]
pub extern "C" fn glutGetMenu() -> c_int {
    with_state("glutGetMenu", |s| s.current_menu)
}

/// Makes `menu` current.
#[unsafe(no_mangle)]
pub extern "C" fn glutSetMenu(menu: c_int) {
    with_state("glutSetMenu", |s| s.current_menu = menu)
}

/// Adds an entry to the current menu.
#[unsafe(no_mangle)]
pub extern "C" fn glutAddMenuEntry(_label: *const c_char, _value: c_int) {}

/// Adds a submenu to the current menu.
#[unsafe(no_mangle)]
pub extern "C" fn glutAddSubMenu(_label: *const c_char, _submenu: c_int) {}

/// Changes an entry of the current menu.
#[unsafe(no_mangle)]
pub extern "C" fn glutChangeToMenuEntry(_item: c_int, _label: *const c_char, _value: c_int) {}

/// Removes an entry of the current menu.
#[unsafe(no_mangle)]
pub extern "C" fn glutRemoveMenuItem(_item: c_int) {}

/// Attaches the current menu to a mouse button.
#[unsafe(no_mangle)]
pub extern "C" fn glutAttachMenu(_button: c_int) {}

/// Detaches the menu of a mouse button.
#[unsafe(no_mangle)]
pub extern "C" fn glutDetachMenu(_button: c_int) {}

/// The address of a GL or GLUT function litgl exports, by name.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutGetProcAddress(name: *const c_char) -> *const c_void {
    // SAFETY: the caller passes NULL or a NUL-terminated string.
    match unsafe { super::osmesa::OSMesaGetProcAddress(name) } {
        Some(f) => f as *const c_void,
        None => std::ptr::null(),
    }
}

// ---- Shapes (freeglut 3.4's geometry, see `glut::shapes` and `glut::teapot`) ---------

/// glutSolidSphere: a sphere about the z axis.
#[unsafe(no_mangle)]
pub extern "C" fn glutSolidSphere(radius: GLdouble, slices: GLint, stacks: GLint) {
    with_current("glutSolidSphere", |c| {
        shapes::solid_sphere(c, radius, slices, stacks)
    })
}

/// glutWireSphere: a sphere's lines of latitude and longitude.
#[unsafe(no_mangle)]
pub extern "C" fn glutWireSphere(radius: GLdouble, slices: GLint, stacks: GLint) {
    with_current("glutWireSphere", |c| {
        shapes::wire_sphere(c, radius, slices, stacks)
    })
}

/// glutSolidCone: a cone along +z with its base at z = 0.
#[unsafe(no_mangle)]
pub extern "C" fn glutSolidCone(base: GLdouble, height: GLdouble, slices: GLint, stacks: GLint) {
    with_current("glutSolidCone", |c| {
        shapes::solid_cone(c, base, height, slices, stacks)
    })
}

/// glutWireCone: a cone's lines.
#[unsafe(no_mangle)]
pub extern "C" fn glutWireCone(base: GLdouble, height: GLdouble, slices: GLint, stacks: GLint) {
    with_current("glutWireCone", |c| {
        shapes::wire_cone(c, base, height, slices, stacks)
    })
}

/// glutSolidCylinder: a closed cylinder along +z from z = 0.
#[unsafe(no_mangle)]
pub extern "C" fn glutSolidCylinder(
    radius: GLdouble,
    height: GLdouble,
    slices: GLint,
    stacks: GLint,
) {
    with_current("glutSolidCylinder", |c| {
        shapes::solid_cylinder(c, radius, height, slices, stacks)
    })
}

/// glutWireCylinder: a cylinder's lines.
#[unsafe(no_mangle)]
pub extern "C" fn glutWireCylinder(
    radius: GLdouble,
    height: GLdouble,
    slices: GLint,
    stacks: GLint,
) {
    with_current("glutWireCylinder", |c| {
        shapes::wire_cylinder(c, radius, height, slices, stacks)
    })
}

/// glutSolidTorus: a torus about the z axis.
#[unsafe(no_mangle)]
pub extern "C" fn glutSolidTorus(
    innerRadius: GLdouble,
    outerRadius: GLdouble,
    sides: GLint,
    rings: GLint,
) {
    with_current("glutSolidTorus", |c| {
        shapes::solid_torus(c, innerRadius, outerRadius, sides, rings)
    })
}

/// glutWireTorus: a torus's lines.
#[unsafe(no_mangle)]
pub extern "C" fn glutWireTorus(
    innerRadius: GLdouble,
    outerRadius: GLdouble,
    sides: GLint,
    rings: GLint,
) {
    with_current("glutWireTorus", |c| {
        shapes::wire_torus(c, innerRadius, outerRadius, sides, rings)
    })
}

/// glutSolidCube: a cube of side `size` centred on the origin.
#[unsafe(no_mangle)]
pub extern "C" fn glutSolidCube(size: GLdouble) {
    with_current("glutSolidCube", |c| shapes::solid_cube(c, size))
}

/// glutWireCube: a cube's edges.
#[unsafe(no_mangle)]
pub extern "C" fn glutWireCube(size: GLdouble) {
    with_current("glutWireCube", |c| shapes::wire_cube(c, size))
}

/// glutSolidTetrahedron: the regular tetrahedron of radius √3.
#[unsafe(no_mangle)]
pub extern "C" fn glutSolidTetrahedron() {
    with_current("glutSolidTetrahedron", shapes::solid_tetrahedron)
}

/// glutWireTetrahedron: its edges.
#[unsafe(no_mangle)]
pub extern "C" fn glutWireTetrahedron() {
    with_current("glutWireTetrahedron", shapes::wire_tetrahedron)
}

/// glutSolidOctahedron: the regular octahedron of radius 1.
#[unsafe(no_mangle)]
pub extern "C" fn glutSolidOctahedron() {
    with_current("glutSolidOctahedron", shapes::solid_octahedron)
}

/// glutWireOctahedron: its edges.
#[unsafe(no_mangle)]
pub extern "C" fn glutWireOctahedron() {
    with_current("glutWireOctahedron", shapes::wire_octahedron)
}

/// glutSolidDodecahedron: the regular dodecahedron of radius √3.
#[unsafe(no_mangle)]
pub extern "C" fn glutSolidDodecahedron() {
    with_current("glutSolidDodecahedron", shapes::solid_dodecahedron)
}

/// glutWireDodecahedron: its edges.
#[unsafe(no_mangle)]
pub extern "C" fn glutWireDodecahedron() {
    with_current("glutWireDodecahedron", shapes::wire_dodecahedron)
}

/// glutSolidIcosahedron: the regular icosahedron of radius 1.
#[unsafe(no_mangle)]
pub extern "C" fn glutSolidIcosahedron() {
    with_current("glutSolidIcosahedron", shapes::solid_icosahedron)
}

/// glutWireIcosahedron: its edges.
#[unsafe(no_mangle)]
pub extern "C" fn glutWireIcosahedron() {
    with_current("glutWireIcosahedron", shapes::wire_icosahedron)
}

/// glutSolidRhombicDodecahedron: the rhombic dodecahedron of freeglut.
#[unsafe(no_mangle)]
pub extern "C" fn glutSolidRhombicDodecahedron() {
    with_current("glutSolidRhombicDodecahedron", |c| {
        shapes::solid_rhombic_dodecahedron(c)
    })
}

/// glutWireRhombicDodecahedron: its edges.
#[unsafe(no_mangle)]
pub extern "C" fn glutWireRhombicDodecahedron() {
    with_current("glutWireRhombicDodecahedron", |c| {
        shapes::wire_rhombic_dodecahedron(c)
    })
}

/// glutSolidTeapot: the Newell teapot.
#[unsafe(no_mangle)]
pub extern "C" fn glutSolidTeapot(size: GLdouble) {
    with_current("glutSolidTeapot", |c| teapot::solid_teapot(c, size))
}

/// glutWireTeapot: the teapot's patch grid lines.
#[unsafe(no_mangle)]
pub extern "C" fn glutWireTeapot(size: GLdouble) {
    with_current("glutWireTeapot", |c| teapot::wire_teapot(c, size))
}

/// glutSolidTeacup: freeglut's teacup.
#[unsafe(no_mangle)]
pub extern "C" fn glutSolidTeacup(size: GLdouble) {
    with_current("glutSolidTeacup", |c| teapot::solid_teacup(c, size))
}

/// glutWireTeacup: its grid lines.
#[unsafe(no_mangle)]
pub extern "C" fn glutWireTeacup(size: GLdouble) {
    with_current("glutWireTeacup", |c| teapot::wire_teacup(c, size))
}

/// glutSolidTeaspoon: freeglut's teaspoon.
#[unsafe(no_mangle)]
pub extern "C" fn glutSolidTeaspoon(size: GLdouble) {
    with_current("glutSolidTeaspoon", |c| teapot::solid_teaspoon(c, size))
}

/// glutWireTeaspoon: its grid lines.
#[unsafe(no_mangle)]
pub extern "C" fn glutWireTeaspoon(size: GLdouble) {
    with_current("glutWireTeaspoon", |c| teapot::wire_teaspoon(c, size))
}

/// Reads the sponge offset (the origin for NULL, where freeglut would crash).
unsafe fn sponge_offset(offset: *const GLdouble) -> [f64; 3] {
    // SAFETY: the caller passes NULL or 3 readable values.
    unsafe { super::read_array::<GLdouble, 3>(offset) }.unwrap_or([0.0; 3])
}

/// glutSolidSierpinskiSponge: the Sierpinski tetrahedron of `num_levels` levels.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutSolidSierpinskiSponge(
    num_levels: c_int,
    offset: *const GLdouble,
    scale: GLdouble,
) {
    // SAFETY: as sponge_offset.
    let o = unsafe { sponge_offset(offset) };
    with_current("glutSolidSierpinskiSponge", |c| {
        shapes::solid_sierpinski_sponge(c, num_levels, o, scale)
    })
}

/// glutWireSierpinskiSponge: its edges.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutWireSierpinskiSponge(
    num_levels: c_int,
    offset: *const GLdouble,
    scale: GLdouble,
) {
    // SAFETY: as sponge_offset.
    let o = unsafe { sponge_offset(offset) };
    with_current("glutWireSierpinskiSponge", |c| {
        shapes::wire_sierpinski_sponge(c, num_levels, o, scale)
    })
}

// ---- Fonts (freeglut 3.4's glyphs, see `glut::fonts`) ---------------------------------

/// The font index of a GLUT font handle (the GLUT_BITMAP_* / GLUT_STROKE_* values);
/// anything else is no font, and draws nothing.
fn font_index(font: *mut c_void) -> usize {
    font as usize
}

/// The bytes of a C string before its NUL (empty for NULL).
///
/// # Safety
/// `s` is NULL or a NUL-terminated string.
unsafe fn c_bytes<'a>(s: *const c_uchar) -> &'a [u8] {
    if s.is_null() {
        return &[];
    }
    // SAFETY: the caller passes a NUL-terminated string.
    unsafe { CStr::from_ptr(s.cast()) }.to_bytes()
}

/// glutBitmapCharacter: draws one glyph at the raster position with glBitmap and moves
/// the raster position by its width.
#[unsafe(no_mangle)]
pub extern "C" fn glutBitmapCharacter(font: *mut c_void, character: c_int) {
    with_current("glutBitmapCharacter", |c| {
        fonts::bitmap_character(c, font_index(font), character)
    })
}

/// glutBitmapString: draws a string of glyphs; '\n' starts a new line below.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutBitmapString(font: *mut c_void, string: *const c_uchar) {
    // SAFETY: the caller passes NULL or a NUL-terminated string.
    let s = unsafe { c_bytes(string) };
    with_current("glutBitmapString", |c| {
        fonts::bitmap_string(c, font_index(font), s)
    })
}

/// glutBitmapWidth: the advance of one glyph in pixels.
#[unsafe(no_mangle)]
pub extern "C" fn glutBitmapWidth(font: *mut c_void, character: c_int) -> c_int {
    super::boundary("glutBitmapWidth", || {
        fonts::bitmap_width(font_index(font), character)
    })
}

/// glutBitmapLength: the width of the longest line of a string in pixels.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutBitmapLength(font: *mut c_void, string: *const c_uchar) -> c_int {
    // SAFETY: the caller passes NULL or a NUL-terminated string.
    let s = unsafe { c_bytes(string) };
    super::boundary("glutBitmapLength", || {
        fonts::bitmap_length(font_index(font), s)
    })
}

/// glutBitmapHeight: the line height of a bitmap font in pixels.
#[unsafe(no_mangle)]
pub extern "C" fn glutBitmapHeight(font: *mut c_void) -> c_int {
    super::boundary("glutBitmapHeight", || {
        fonts::bitmap_height(font_index(font))
    })
}

/// glutStrokeCharacter: draws one stroke glyph as line strips and translates by its
/// advance.
#[unsafe(no_mangle)]
pub extern "C" fn glutStrokeCharacter(font: *mut c_void, character: c_int) {
    with_current("glutStrokeCharacter", |c| {
        fonts::stroke_character(c, font_index(font), character)
    })
}

/// glutStrokeString: draws a string of stroke glyphs; '\n' starts a new line below.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutStrokeString(font: *mut c_void, string: *const c_uchar) {
    // SAFETY: the caller passes NULL or a NUL-terminated string.
    let s = unsafe { c_bytes(string) };
    with_current("glutStrokeString", |c| {
        fonts::stroke_string(c, font_index(font), s)
    })
}

/// glutStrokeWidth: the advance of one stroke glyph, rounded to an integer.
#[unsafe(no_mangle)]
pub extern "C" fn glutStrokeWidth(font: *mut c_void, character: c_int) -> c_int {
    super::boundary("glutStrokeWidth", || {
        fonts::stroke_width(font_index(font), character)
    })
}

/// glutStrokeWidthf: the advance of one stroke glyph.
#[unsafe(no_mangle)]
pub extern "C" fn glutStrokeWidthf(font: *mut c_void, character: c_int) -> GLfloat {
    super::boundary("glutStrokeWidthf", || {
        fonts::stroke_width_f(font_index(font), character)
    })
}

/// glutStrokeLength: the width of the longest line of a string, rounded.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutStrokeLength(font: *mut c_void, string: *const c_uchar) -> c_int {
    // SAFETY: the caller passes NULL or a NUL-terminated string.
    let s = unsafe { c_bytes(string) };
    super::boundary("glutStrokeLength", || {
        fonts::stroke_length(font_index(font), s)
    })
}

/// glutStrokeLengthf: the width of the longest line of a string.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutStrokeLengthf(font: *mut c_void, string: *const c_uchar) -> GLfloat {
    // SAFETY: the caller passes NULL or a NUL-terminated string.
    let s = unsafe { c_bytes(string) };
    super::boundary("glutStrokeLengthf", || {
        fonts::stroke_length_f(font_index(font), s)
    })
}

/// glutStrokeHeight: the line height of a stroke font.
#[unsafe(no_mangle)]
pub extern "C" fn glutStrokeHeight(font: *mut c_void) -> GLfloat {
    super::boundary("glutStrokeHeight", || {
        fonts::stroke_height(font_index(font))
    })
}

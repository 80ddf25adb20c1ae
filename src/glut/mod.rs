//! Headless GLUT: the window registry, the main loop's sequencing, the virtual clock and
//! the scripted events, as plain Rust with no C types. The `ffi` layer owns the C
//! callbacks and the GL contexts; it asks `Glut` what to do next (`Step`) and calls the
//! matching callback with no borrow held, since callbacks call back into GLUT and GL.
//!
//! The frame, headless:
//! - glutMainLoop first delivers reshape (with the window size) then display; a frame is
//!   complete at glutSwapBuffers for GLUT_DOUBLE windows, or when the display callback
//!   returns otherwise. Idle and timer callbacks never run before the first frame.
//! - LITGL_FRAMES=N renders N frames. Between frames the virtual clock advances by
//!   `FRAME_MS`, due timers run (in due order), the idle callback runs once, and scripted
//!   events are delivered up to the script's next `frame` token; then, if a redisplay is
//!   pending, the next frame is drawn.
//! - LITGL_EVENTS scripts input, e.g. `key:a;special:LEFT;mouse:left,down,120,80;frame`.
//! - LITGL_SIZE=WxH overrides the window size; LITGL_OUTPUT names the PNG (numbered
//!   `NAME-0001.png`, ... when more than one frame is written).

pub mod consts;
pub mod fonts;
pub mod shapes;
pub mod teapot;

use consts::*;

/// Milliseconds the virtual clock (GLUT_ELAPSED_TIME) advances per frame.
pub const FRAME_MS: i64 = 20;
/// The window size freeglut uses when the program sets none.
pub const DEFAULT_SIZE: (i32, i32) = (300, 300);
/// The screen size GLUT_SCREEN_WIDTH/HEIGHT report (Xvfb's default screen).
pub const SCREEN_SIZE: (i32, i32) = (1280, 1024);

/// A scripted input event.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Event {
    /// A key press (and release) of an ASCII key, at the mouse position.
    Key(u8),
    /// A special key (GLUT_KEY_*).
    Special(i32),
    /// A mouse button (GLUT_LEFT_BUTTON ...) going down (true) or up, at (x, y).
    Mouse(i32, bool, i32, i32),
    /// The mouse moving to (x, y) with a button held (motion) or not (passive).
    Motion(i32, i32, bool),
    /// Render a frame here.
    Frame,
}

/// Parses LITGL_EVENTS. Unknown tokens are an error naming them.
pub fn parse_events(script: &str) -> Result<Vec<Event>, String> {
    let mut out = Vec::new();
    for token in script.split(';').map(str::trim).filter(|t| !t.is_empty()) {
        let (kind, arg) = token.split_once(':').unwrap_or((token, ""));
        let bad = || format!("bad LITGL_EVENTS token '{token}'");
        let event = match kind {
            "frame" => Event::Frame,
            "key" => {
                let b = match arg {
                    "space" => b' ',
                    "enter" | "return" => b'\r',
                    "esc" | "escape" => 27,
                    "tab" => b'\t',
                    "backspace" => 8,
                    _ if arg.len() == 1 => arg.as_bytes()[0],
                    _ => return Err(bad()),
                };
                Event::Key(b)
            }
            "special" => Event::Special(special_key(arg).ok_or_else(bad)?),
            "mouse" => {
                let p: Vec<&str> = arg.split(',').map(str::trim).collect();
                let [button, state, x, y] = p[..] else {
                    return Err(bad());
                };
                let button = match button {
                    "left" => GLUT_LEFT_BUTTON,
                    "middle" => GLUT_MIDDLE_BUTTON,
                    "right" => GLUT_RIGHT_BUTTON,
                    _ => return Err(bad()),
                };
                let down = match state {
                    "down" => true,
                    "up" => false,
                    _ => return Err(bad()),
                };
                Event::Mouse(
                    button,
                    down,
                    x.parse().map_err(|_| bad())?,
                    y.parse().map_err(|_| bad())?,
                )
            }
            "motion" | "passive" => {
                let (x, y) = arg.split_once(',').ok_or_else(bad)?;
                Event::Motion(
                    x.trim().parse().map_err(|_| bad())?,
                    y.trim().parse().map_err(|_| bad())?,
                    kind == "motion",
                )
            }
            _ => return Err(bad()),
        };
        out.push(event);
    }
    Ok(out)
}

/// The GLUT_KEY_* code of a special key's name (LEFT, F1, PAGE_UP, ...).
pub fn special_key(name: &str) -> Option<i32> {
    let n = name.to_ascii_uppercase();
    if let Some(f) = n.strip_prefix('F')
        && let Ok(k) = f.parse::<i32>()
    {
        return (1..=12).contains(&k).then_some(GLUT_KEY_F1 + k - 1);
    }
    Some(match n.as_str() {
        "LEFT" => GLUT_KEY_LEFT,
        "UP" => GLUT_KEY_UP,
        "RIGHT" => GLUT_KEY_RIGHT,
        "DOWN" => GLUT_KEY_DOWN,
        "PAGE_UP" | "PAGEUP" => GLUT_KEY_PAGE_UP,
        "PAGE_DOWN" | "PAGEDOWN" => GLUT_KEY_PAGE_DOWN,
        "HOME" => GLUT_KEY_HOME,
        "END" => GLUT_KEY_END,
        "INSERT" => GLUT_KEY_INSERT,
        _ => return None,
    })
}

/// Parses LITGL_SIZE ("WxH").
pub fn parse_size(s: &str) -> Option<(i32, i32)> {
    let (w, h) = s.trim().split_once(['x', 'X'])?;
    let (w, h) = (w.parse().ok()?, h.parse().ok()?);
    (1..=crate::framebuffer::MAX_DIMENSION)
        .contains(&w)
        .then_some(())
        .and(
            (1..=crate::framebuffer::MAX_DIMENSION)
                .contains(&h)
                .then_some((w, h)),
        )
}

/// What the main loop does next.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Step {
    /// Call the reshape callback (or set the viewport) of `window` with the size.
    Reshape(usize, i32, i32),
    /// Call the display callback of `window` (and end the frame after it if the window
    /// is single-buffered).
    Display(usize),
    /// Call the idle callback.
    Idle,
    /// Call timer callback `index` with its value.
    Timer(usize),
    /// Deliver a scripted event to `window`.
    Deliver(usize, Event),
    /// The frame of `window` is the previous one again (no redisplay was posted).
    Repeat(usize),
    /// Everything asked for is done: write nothing more and leave.
    Exit,
}

/// One window.
#[derive(Clone, Debug, PartialEq)]
pub struct Window {
    /// The title (glutSetWindowTitle).
    pub title: String,
    /// GLUT_WINDOW_WIDTH and GLUT_WINDOW_HEIGHT.
    pub size: (i32, i32),
    /// GLUT_WINDOW_X and GLUT_WINDOW_Y.
    pub position: (i32, i32),
    /// The display mode it was created with.
    pub display_mode: u32,
    /// A redisplay is pending (glutPostRedisplay, or the first frame).
    pub redisplay: bool,
    /// A reshape is pending (creation, glutReshapeWindow).
    pub reshape: bool,
}

impl Window {
    /// Whether the window is double-buffered.
    pub fn double_buffered(&self) -> bool {
        self.display_mode & GLUT_DOUBLE as u32 != 0
    }
}

/// A pending glutTimerFunc.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Timer {
    /// When it is due, on the virtual clock.
    pub due_ms: i64,
    /// The order it was set in, which breaks ties.
    pub order: u64,
}

/// The GLUT state of a process.
#[derive(Clone, Debug)]
pub struct Glut {
    /// glutInitDisplayMode.
    pub init_display_mode: u32,
    /// glutInitWindowSize (before LITGL_SIZE).
    pub init_size: (i32, i32),
    /// glutInitWindowPosition.
    pub init_position: (i32, i32),
    /// LITGL_SIZE, which overrides every window's size.
    pub size_override: Option<(i32, i32)>,
    /// Windows by id − 1 (None once destroyed).
    pub windows: Vec<Option<Window>>,
    /// The current window's id (0: none).
    pub current: usize,
    /// The virtual clock (GLUT_ELAPSED_TIME).
    pub clock_ms: i64,
    /// Pending timers, by index into the ffi's callback table.
    pub timers: Vec<Option<Timer>>,
    timer_order: u64,
    /// Frames completed so far.
    pub frames_done: u32,
    /// Frames to render (LITGL_FRAMES, default 1).
    pub frames_wanted: u32,
    /// The scripted events still to deliver.
    pub events: std::collections::VecDeque<Event>,
    /// The main loop was asked to stop (glutLeaveMainLoop).
    pub leave: bool,
    /// The idle callback is set.
    pub has_idle: bool,
    phase: Phase,
}

/// Where the main loop is in its cycle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Phase {
    /// Before the first frame.
    Initial,
    /// A frame was just completed.
    AfterFrame,
    /// Running due timers.
    Timers,
    /// Running the idle callback.
    Idle,
    /// Delivering scripted events.
    Events,
    /// Drawing the next frame.
    Draw,
}

impl Default for Glut {
    fn default() -> Self {
        Glut {
            init_display_mode: (GLUT_RGBA | GLUT_SINGLE) as u32,
            init_size: DEFAULT_SIZE,
            init_position: (-1, -1),
            size_override: None,
            windows: Vec::new(),
            current: 0,
            clock_ms: 0,
            timers: Vec::new(),
            timer_order: 0,
            frames_done: 0,
            frames_wanted: 1,
            events: Default::default(),
            leave: false,
            has_idle: false,
            phase: Phase::Initial,
        }
    }
}

impl Glut {
    /// A GLUT configured from the environment variables' values.
    pub fn new(
        frames: Option<&str>,
        events: Option<&str>,
        size: Option<&str>,
    ) -> Result<Glut, String> {
        let mut g = Glut::default();
        if let Some(f) = frames {
            g.frames_wanted = f
                .trim()
                .parse::<u32>()
                .ok()
                .filter(|&n| n >= 1)
                .ok_or_else(|| format!("bad LITGL_FRAMES '{f}'"))?;
        }
        if let Some(e) = events {
            g.events = parse_events(e)?.into();
            // Every scripted frame is a frame to render, on top of the first.
            let scripted = g.events.iter().filter(|e| **e == Event::Frame).count() as u32;
            if frames.is_none() {
                g.frames_wanted = 1 + scripted;
            }
        }
        if let Some(s) = size {
            g.size_override = Some(parse_size(s).ok_or_else(|| format!("bad LITGL_SIZE '{s}'"))?);
        }
        Ok(g)
    }

    /// glutCreateWindow: returns the new window's id.
    pub fn create_window(&mut self, title: &str) -> usize {
        let w = Window {
            title: title.to_string(),
            size: self.size_override.unwrap_or(self.init_size),
            position: self.init_position,
            display_mode: self.init_display_mode,
            redisplay: true,
            reshape: true,
        };
        self.windows.push(Some(w));
        self.current = self.windows.len();
        self.current
    }

    /// The window with `id`, if it exists.
    pub fn window(&self, id: usize) -> Option<&Window> {
        self.windows.get(id.checked_sub(1)?)?.as_ref()
    }

    /// The window with `id`, to change.
    pub fn window_mut(&mut self, id: usize) -> Option<&mut Window> {
        self.windows.get_mut(id.checked_sub(1)?)?.as_mut()
    }

    /// The current window.
    pub fn current_window(&mut self) -> Option<&mut Window> {
        self.window_mut(self.current)
    }

    /// glutTimerFunc: registers timer `index` due `msecs` from now.
    pub fn add_timer(&mut self, index: usize, msecs: u32) {
        if self.timers.len() <= index {
            self.timers.resize(index + 1, None);
        }
        self.timer_order += 1;
        self.timers[index] = Some(Timer {
            due_ms: self.clock_ms + msecs as i64,
            order: self.timer_order,
        });
    }

    /// The frame of the current window is complete (swap, or display returned for a
    /// single-buffered window). Returns the frame number (1-based).
    pub fn frame_done(&mut self) -> u32 {
        self.frames_done += 1;
        self.frames_done
    }

    /// Whether every frame asked for is done.
    pub fn finished(&self) -> bool {
        self.frames_done >= self.frames_wanted || self.leave
    }

    /// What the main loop does next.
    pub fn next_step(&mut self) -> Step {
        loop {
            match self.phase {
                Phase::Initial | Phase::Draw => {
                    if let Some(step) = self.pending_reshape() {
                        return step;
                    }
                    let first = self.phase == Phase::Initial;
                    self.phase = Phase::AfterFrame;
                    let id = if first {
                        match self.windows.iter().position(Option::is_some) {
                            Some(i) => i + 1,
                            None => return Step::Exit,
                        }
                    } else {
                        self.current
                    };
                    let Some(w) = self.window_mut(id) else {
                        return Step::Exit;
                    };
                    // Without glutPostRedisplay a real GLUT draws nothing new: the frame
                    // is the previous one again.
                    if first || std::mem::take(&mut w.redisplay) {
                        w.redisplay = false;
                        return Step::Display(id);
                    }
                    return Step::Repeat(id);
                }
                Phase::AfterFrame => {
                    if self.finished() {
                        return Step::Exit;
                    }
                    self.clock_ms += FRAME_MS;
                    self.phase = Phase::Timers;
                }
                Phase::Timers => {
                    if let Some(i) = self.due_timer() {
                        self.timers[i] = None;
                        return Step::Timer(i);
                    }
                    self.phase = Phase::Idle;
                }
                Phase::Idle => {
                    self.phase = Phase::Events;
                    if self.has_idle {
                        return Step::Idle;
                    }
                }
                Phase::Events => {
                    if self.leave {
                        return Step::Exit;
                    }
                    if let Some(step) = self.pending_reshape() {
                        return step;
                    }
                    match self.events.pop_front() {
                        Some(Event::Frame) | None => self.phase = Phase::Draw,
                        Some(e) => return Step::Deliver(self.current, e),
                    }
                }
            }
        }
    }

    fn pending_reshape(&mut self) -> Option<Step> {
        for (i, w) in self.windows.iter_mut().enumerate() {
            if let Some(w) = w
                && std::mem::take(&mut w.reshape)
            {
                return Some(Step::Reshape(i + 1, w.size.0, w.size.1));
            }
        }
        None
    }

    fn due_timer(&self) -> Option<usize> {
        self.timers
            .iter()
            .enumerate()
            .filter_map(|(i, t)| t.filter(|t| t.due_ms <= self.clock_ms).map(|t| (i, t)))
            .min_by_key(|(_, t)| (t.due_ms, t.order))
            .map(|(i, _)| i)
    }

    /// The path frame `n` of `count` is written to, for output `path`.
    pub fn frame_path(path: &str, n: u32, count: u32) -> String {
        if count <= 1 {
            return path.to_string();
        }
        match path.rfind('.') {
            Some(dot) if !path[dot..].contains('/') => {
                format!("{}-{n:04}{}", &path[..dot], &path[dot..])
            }
            _ => format!("{path}-{n:04}"),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn events_parse() {
        assert_eq!(
            parse_events("key:a;special:LEFT;mouse:left,down,120,80;frame").unwrap(),
            vec![
                Event::Key(b'a'),
                Event::Special(GLUT_KEY_LEFT),
                Event::Mouse(GLUT_LEFT_BUTTON, true, 120, 80),
                Event::Frame
            ]
        );
        assert!(parse_events("key:ab").is_err());
        assert!(parse_events("jump:1").is_err());
        assert_eq!(special_key("F12"), Some(GLUT_KEY_F12));
    }

    #[test]
    fn first_frame_is_reshape_then_display_with_no_idle_or_timer_before() {
        let mut g = Glut::new(None, None, None).unwrap();
        g.has_idle = true;
        g.add_timer(0, 0);
        let id = g.create_window("t");
        assert_eq!(g.next_step(), Step::Reshape(id, 300, 300));
        assert_eq!(g.next_step(), Step::Display(id));
        g.frame_done();
        assert_eq!(g.next_step(), Step::Exit);
    }

    #[test]
    fn later_frames_run_timers_idle_and_events_in_order() {
        let mut g = Glut::new(Some("3"), Some("key:x;frame;special:UP"), Some("64x32")).unwrap();
        g.has_idle = true;
        let id = g.create_window("t");
        assert_eq!(g.next_step(), Step::Reshape(id, 64, 32));
        assert_eq!(g.next_step(), Step::Display(id));
        g.frame_done();
        g.add_timer(0, 10);
        assert_eq!(g.next_step(), Step::Timer(0));
        assert_eq!(g.clock_ms, FRAME_MS);
        assert_eq!(g.next_step(), Step::Idle);
        assert_eq!(g.next_step(), Step::Deliver(id, Event::Key(b'x')));
        g.window_mut(id).unwrap().redisplay = true;
        assert_eq!(g.next_step(), Step::Display(id));
        g.frame_done();
        assert_eq!(g.next_step(), Step::Idle);
        assert_eq!(
            g.next_step(),
            Step::Deliver(id, Event::Special(GLUT_KEY_UP))
        );
        // No redisplay posted: the third frame repeats the second.
        assert_eq!(g.next_step(), Step::Repeat(id));
        g.frame_done();
        assert_eq!(g.next_step(), Step::Exit);
    }

    #[test]
    fn frame_paths_are_numbered_only_for_several_frames() {
        assert_eq!(Glut::frame_path("out.png", 1, 1), "out.png");
        assert_eq!(Glut::frame_path("dir/out.png", 2, 3), "dir/out-0002.png");
        assert_eq!(Glut::frame_path("out", 7, 9), "out-0007");
    }
}

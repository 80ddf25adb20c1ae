//! An Xvfb server and the check for the reference GLUT toolchain (Xvfb, freeglut, Mesa's
//! GL), shared by tests/glut.rs and the benchmark's GLUT start-up scene.

use std::path::Path;
use std::process::{Child, Command, Stdio};

/// Whether the reference toolchain (Xvfb, freeglut, Mesa's GL) is installed.
pub fn have_freeglut() -> bool {
    Path::new("/usr/bin/Xvfb").exists()
        && Path::new("/usr/include/GL/freeglut.h").exists()
        && Command::new("gcc")
            .args(["-x", "c", "-", "-o", "/dev/null", "-lglut", "-lGLU", "-lGL"])
            .stdin(Stdio::piped())
            .spawn()
            .and_then(|mut c| {
                use std::io::Write;
                c.stdin
                    .take()
                    .unwrap()
                    .write_all(b"int main(void){return 0;}")?;
                c.wait()
            })
            .is_ok_and(|s| s.success())
}

/// An Xvfb server for the duration of the test.
pub struct Xvfb {
    child: Child,
    /// The DISPLAY value of the server.
    pub display: String,
}

impl Xvfb {
    /// Starts a server on a free display.
    pub fn start() -> Xvfb {
        // -displayfd makes Xvfb pick a free display and report it on the pipe.
        let mut child = Command::new("Xvfb")
            .args([
                "-displayfd",
                "1",
                "-screen",
                "0",
                "1280x1024x24",
                "-nolisten",
                "tcp",
            ])
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
            .expect("start Xvfb");
        let mut out = child.stdout.take().unwrap();
        let mut text = String::new();
        let mut buf = [0u8; 16];
        use std::io::Read;
        while !text.contains('\n') {
            let n = out.read(&mut buf).expect("read Xvfb display");
            if n == 0 {
                break;
            }
            text.push_str(&String::from_utf8_lossy(&buf[..n]));
        }
        Xvfb {
            child,
            display: format!(":{}", text.trim()),
        }
    }
}

impl Drop for Xvfb {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

//! Process-wide libmujoco state: the silent warning handler (installed
//! once, before the first model) and the version string.

use std::ffi::{c_char, CStr};
use std::sync::Once;

use mujoco_rs_sys as sys;

/// Silent replacement for MuJoCo's warning printer; see the module docs.
extern "C" fn silent_warning(_msg: *const c_char) {}

pub(super) fn init_once() {
    static INIT: Once = Once::new();
    INIT.call_once(|| {
        // SAFETY: `mju_user_warning` is a plain global function pointer in
        // libmujoco. It is written exactly once, inside `Once`, before any
        // model exists in this process (every `Model` constructor calls this
        // first), so no MuJoCo call can read it concurrently. The handler has
        // the C signature MuJoCo expects and never unwinds.
        unsafe {
            sys::mju_user_warning = Some(silent_warning);
        }
    });
}

/// MuJoCo's version string, e.g. `"2.2.2"`.
pub fn version() -> String {
    // SAFETY: `mj_versionString` returns a pointer to a static,
    // NUL-terminated string inside libmujoco.
    let s = unsafe { CStr::from_ptr(sys::mj_versionString()) };
    s.to_string_lossy().into_owned()
}

//! Compiling MJCF (in memory or from a file) into a [`Model`].

use std::ffi::{c_char, c_int, CStr, CString};
use std::path::Path;
use std::ptr::NonNull;

use mujoco_rs_sys as sys;

use super::library::init_once;
use super::Model;
use crate::MujocoError;

/// Size of the buffer MuJoCo writes load errors into \[bytes\].
const ERROR_BUFFER: usize = 1000;

impl Model {
    /// Compile an MJCF document held in memory (through MuJoCo's virtual
    /// file system, no temporary file).
    ///
    /// # Errors
    /// [`MujocoError::Load`] with MuJoCo's error text.
    pub fn from_xml_str(xml: &str) -> Result<Self, MujocoError> {
        init_once();
        let name = CString::new("flexhub_model.xml").expect("literal has no NUL");
        let bytes = xml.as_bytes();
        let size = c_int::try_from(bytes.len()).map_err(|_| MujocoError::Load {
            message: format!("document of {} bytes is too large", bytes.len()),
        })?;
        let layout = std::alloc::Layout::new::<sys::mjVFS>();
        // SAFETY: `layout` has non-zero size. The allocation is all zero
        // bytes, a valid `mjVFS` (integers, byte arrays and null pointers);
        // it is heap-allocated because it is about 2 MB. `Box::from_raw`
        // takes ownership with the same layout `Box` uses for `mjVFS`.
        // `mj_defaultVFS` then sets the documented initial state.
        let mut vfs = unsafe {
            let raw = std::alloc::alloc_zeroed(layout).cast::<sys::mjVFS>();
            if raw.is_null() {
                std::alloc::handle_alloc_error(layout);
            }
            sys::mj_defaultVFS(raw);
            Box::from_raw(raw)
        };
        let vfs_ptr: *mut sys::mjVFS = &mut *vfs;
        // SAFETY: `vfs_ptr` is a valid initialised VFS and `name` a
        // NUL-terminated string that MuJoCo copies.
        let rc = unsafe { sys::mj_makeEmptyFileVFS(vfs_ptr, name.as_ptr(), size) };
        let result = if rc != 0 {
            Err(MujocoError::Load { message: format!("mj_makeEmptyFileVFS returned {rc}") })
        } else {
            // SAFETY: the file was just created, so `mj_findFileVFS` returns
            // its index `i` in `0..nfile`; `filedata[i]` points to a MuJoCo
            // allocation of exactly `size` bytes, which we fill from `bytes`
            // (same length, non-overlapping). The load reads the VFS only.
            unsafe {
                let i = sys::mj_findFileVFS(vfs_ptr, name.as_ptr());
                let dst = (*vfs_ptr).filedata[i as usize].cast::<u8>();
                std::ptr::copy_nonoverlapping(bytes.as_ptr(), dst, bytes.len());
            }
            Self::load(&name, vfs_ptr)
        };
        // SAFETY: frees the file buffers MuJoCo allocated in this VFS; the
        // compiled model keeps no reference to them.
        unsafe { sys::mj_deleteVFS(vfs_ptr) };
        result
    }

    /// Compile an MJCF file from disk.
    ///
    /// # Errors
    /// [`MujocoError::Io`] if the file cannot be read, [`MujocoError::Load`]
    /// with MuJoCo's error text if it does not compile.
    pub fn from_xml_file(path: impl AsRef<Path>) -> Result<Self, MujocoError> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path)
            .map_err(|source| MujocoError::Io { path: path.display().to_string(), source })?;
        Self::from_xml_str(&text)
    }

    fn load(name: &CStr, vfs: *const sys::mjVFS) -> Result<Self, MujocoError> {
        let mut err = vec![0 as c_char; ERROR_BUFFER];
        // SAFETY: `name` is NUL-terminated, `vfs` valid for the call, and
        // `err` is a writable buffer of the size passed; MuJoCo always
        // NUL-terminates what it writes there.
        let raw = unsafe { sys::mj_loadXML(name.as_ptr(), vfs, err.as_mut_ptr(), ERROR_BUFFER as c_int) };
        match NonNull::new(raw) {
            Some(ptr) => Ok(Self { ptr }),
            None => {
                *err.last_mut().expect("non-empty") = 0;
                // SAFETY: `err` is NUL-terminated (last byte forced to 0).
                let msg = unsafe { CStr::from_ptr(err.as_ptr()) };
                Err(MujocoError::Load { message: msg.to_string_lossy().trim().to_owned() })
            }
        }
    }
}

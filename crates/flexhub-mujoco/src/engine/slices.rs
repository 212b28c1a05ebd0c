//! Slices over MuJoCo's raw arrays: the only way an accessor reads them.

/// Build a slice over a MuJoCo array, tolerating `len == 0` (MuJoCo may
/// then leave the pointer null).
///
/// # Safety
/// For `len > 0`, `ptr` must point to `len` initialised values that stay
/// valid and unaliased by writers for the returned lifetime.
pub(super) unsafe fn slice<'a, T>(ptr: *const T, len: usize) -> &'a [T] {
    if len == 0 {
        &[]
    } else {
        // SAFETY: guaranteed by the caller.
        unsafe { std::slice::from_raw_parts(ptr, len) }
    }
}

/// Mutable counterpart of [`slice`].
///
/// # Safety
/// As [`slice`], and no other reference to the array may exist.
pub(super) unsafe fn slice_mut<'a, T>(ptr: *mut T, len: usize) -> &'a mut [T] {
    if len == 0 {
        &mut []
    } else {
        // SAFETY: guaranteed by the caller.
        unsafe { std::slice::from_raw_parts_mut(ptr, len) }
    }
}

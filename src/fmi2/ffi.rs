//! The panic boundary and the pointer checks: the only code that turns raw pointers from the
//! host into Rust references (after rustls-ffi's `panic.rs` and `ffi.rs`).
//!
//! Every `extern "C"` body runs inside [`with_instance`] (or [`boundary`] where there is no
//! instance yet), which catches any panic, logs it, moves the instance to the error state and
//! returns `fmi2Error`: no panic crosses the C boundary. Pointers are checked by the
//! early-return helpers below, which name the argument in their message.

use std::any::Any;
use std::ffi::CStr;
use std::panic::{AssertUnwindSafe, catch_unwind};

use super::instance::{Category, Failure, INSTANCE_MAGIC, Instance, Phase};
use super::types::{fmi2Component, fmi2Status, fmi2String};

/// Runs `f`, returning `fallback` if it panics. For entry points without an instance
/// (fmi2Instantiate, which logs through the callbacks itself).
pub fn boundary<T>(fallback: T, f: impl FnOnce() -> T) -> T {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or(fallback)
}

/// The text of a panic payload.
pub fn panic_message(payload: &(dyn Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "(no message)".to_string()
    }
}

/// The one cast from the opaque handle to the instance. `None` for a null pointer or one
/// that does not point at a live instance (checked by its magic number: a best effort against
/// handles already freed; the host must not pass anything else).
///
/// # Safety
/// `c` must be null or a pointer returned by fmi2Instantiate and not yet freed.
pub unsafe fn instance_of<'a>(c: fmi2Component) -> Option<&'a mut Instance> {
    if c.is_null() || (c as usize) % std::mem::align_of::<Instance>() != 0 {
        return None;
    }
    // SAFETY: non-null, aligned, and by the contract of this function an Instance made by
    // fmi2Instantiate (Box::into_raw) that the host has not freed.
    let instance = unsafe { &mut *(c as *mut Instance) };
    (instance.magic == INSTANCE_MAGIC).then_some(instance)
}

/// The body of every FMI function that takes an instance: checks the handle, logs the call
/// (category logCalls), checks that the instance is in one of the states of `allowed`
/// (FMI 2.0.4 §4.2.4, the state machine of Co-Simulation), runs `f`, and turns its failure or
/// panic into a logged `fmi2Error` that moves the instance to the error state.
///
/// # Safety
/// `c` as for [`instance_of`].
pub unsafe fn with_instance(
    c: fmi2Component,
    function: &'static str,
    allowed: u32,
    f: impl FnOnce(&mut Instance) -> Result<fmi2Status, Failure>,
) -> fmi2Status {
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: forwarded contract.
        let instance = unsafe { instance_of(c) }?;
        instance.log(fmi2Status::fmi2OK, Category::Calls, function);
        if allowed & instance.phase().bit() == 0 {
            return Some(Err(Failure::error(format!(
                "{function} may not be called in the state {}",
                instance.phase().describe()
            ))));
        }
        Some(f(instance))
    }));
    match outcome {
        Ok(None) => fmi2Status::fmi2Error,
        Ok(Some(Ok(status))) => status,
        Ok(Some(Err(failure))) => {
            // SAFETY: as above; the closure's borrow has ended.
            if let Some(instance) = unsafe { instance_of(c) } {
                instance.log(
                    failure.status,
                    Category::Error,
                    &format!("{function}: {}", failure.message),
                );
                if failure.status >= fmi2Status::fmi2Error {
                    instance.set_phase(Phase::Error);
                }
            }
            failure.status
        }
        Err(payload) => {
            // SAFETY: as above. A panic unwinds without breaking memory safety; the
            // instance's logical state is suspect, so it goes to the error state, from which
            // only fmi2Reset, fmi2SetFMUstate and fmi2FreeInstance lead on.
            if let Some(instance) = unsafe { instance_of(c) } {
                instance.log(
                    fmi2Status::fmi2Error,
                    Category::Error,
                    &format!(
                        "{function}: internal error: {}; the instance is in the error state \
                         (call fmi2Reset, fmi2SetFMUstate or fmi2FreeInstance)",
                        panic_message(payload.as_ref())
                    ),
                );
                instance.set_phase(Phase::Error);
            }
            fmi2Status::fmi2Error
        }
    }
}

/// The largest element count whose slice stays within `isize::MAX` bytes.
fn max_len<T>() -> usize {
    (isize::MAX as usize) / std::mem::size_of::<T>().max(1)
}

/// `n` elements read from the host's array `ptr` (argument `name`); an empty slice when
/// `n == 0`, whatever `ptr` is.
///
/// # Safety
/// If non-null and `n > 0`, `ptr` must point at `n` initialised elements that stay valid and
/// unaliased by writes for `'a`.
pub unsafe fn array<'a, T>(ptr: *const T, n: usize, name: &str) -> Result<&'a [T], Failure> {
    if n == 0 {
        return Ok(&[]);
    }
    check_array(ptr, n, name)?;
    // SAFETY: checked non-null, aligned, size in range; validity by the caller's contract.
    Ok(unsafe { std::slice::from_raw_parts(ptr, n) })
}

/// `n` elements of the host's output array `ptr` (argument `name`).
///
/// # Safety
/// If non-null and `n > 0`, `ptr` must point at `n` writable elements, valid for `'a`, that
/// nothing else reads or writes meanwhile.
pub unsafe fn array_mut<'a, T>(ptr: *mut T, n: usize, name: &str) -> Result<&'a mut [T], Failure> {
    if n == 0 {
        return Ok(&mut []);
    }
    check_array(ptr, n, name)?;
    // SAFETY: as for `array`.
    Ok(unsafe { std::slice::from_raw_parts_mut(ptr, n) })
}

fn check_array<T>(ptr: *const T, n: usize, name: &str) -> Result<(), Failure> {
    if ptr.is_null() {
        return Err(Failure::error(format!(
            "argument `{name}` is a null pointer, but {n} elements were asked for"
        )));
    }
    if (ptr as usize) % std::mem::align_of::<T>() != 0 {
        return Err(Failure::error(format!(
            "argument `{name}` is not aligned for its type"
        )));
    }
    if n > max_len::<T>() {
        return Err(Failure::error(format!(
            "argument `{name}`: {n} elements is not a size"
        )));
    }
    Ok(())
}

/// The host's output argument `ptr` (argument `name`).
///
/// # Safety
/// If non-null, `ptr` must be valid for writes for `'a`.
pub unsafe fn out<'a, T>(ptr: *mut T, name: &str) -> Result<&'a mut T, Failure> {
    if ptr.is_null() {
        return Err(Failure::error(format!(
            "argument `{name}` is a null pointer"
        )));
    }
    if (ptr as usize) % std::mem::align_of::<T>() != 0 {
        return Err(Failure::error(format!(
            "argument `{name}` is not aligned for its type"
        )));
    }
    // SAFETY: checked non-null and aligned; validity by the caller's contract.
    Ok(unsafe { &mut *ptr })
}

/// The host's string argument `ptr` (argument `name`), which must be UTF-8.
///
/// # Safety
/// If non-null, `ptr` must point at a NUL-terminated string valid for `'a`.
pub unsafe fn string<'a>(ptr: fmi2String, name: &str) -> Result<&'a str, Failure> {
    if ptr.is_null() {
        return Err(Failure::error(format!(
            "argument `{name}` is a null pointer"
        )));
    }
    // SAFETY: non-null; NUL-terminated by the caller's contract.
    let text = unsafe { CStr::from_ptr(ptr) };
    text.to_str()
        .map_err(|_| Failure::error(format!("argument `{name}` is not UTF-8")))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi2::instance::{Failure, mask, test_instance};

    fn instance() -> fmi2Component {
        Box::into_raw(Box::new(test_instance())).cast()
    }

    fn free(c: fmi2Component) {
        // SAFETY: made by Box::into_raw above.
        drop(unsafe { Box::from_raw(c as *mut Instance) });
    }

    #[test]
    fn a_panic_becomes_an_error_and_the_error_state() {
        let c = instance();
        // SAFETY: a live instance.
        let status = unsafe { with_instance(c, "test", mask::ANY, |_| panic!("boom at 100%")) };
        assert_eq!(status, fmi2Status::fmi2Error);
        // SAFETY: still live.
        assert_eq!(unsafe { instance_of(c) }.unwrap().phase(), Phase::Error);
        // The error state allows only what the mask says.
        let status =
            unsafe { with_instance(c, "test", mask::STEP_COMPLETE, |_| Ok(fmi2Status::fmi2OK)) };
        assert_eq!(status, fmi2Status::fmi2Error);
        let status = unsafe { with_instance(c, "test", mask::ERROR, |_| Ok(fmi2Status::fmi2OK)) };
        assert_eq!(status, fmi2Status::fmi2OK);
        free(c);
    }

    #[test]
    fn failures_move_to_the_error_state_and_handles_are_checked() {
        let c = instance();
        let status = unsafe {
            with_instance(c, "test", mask::ANY, |_| {
                Err(Failure::error("bad argument"))
            })
        };
        assert_eq!(status, fmi2Status::fmi2Error);
        assert_eq!(unsafe { instance_of(c) }.unwrap().phase(), Phase::Error);
        // A null or misaligned handle is refused without being dereferenced.
        assert!(unsafe { instance_of(std::ptr::null_mut()) }.is_none());
        assert!(unsafe { instance_of((c as usize + 1) as fmi2Component) }.is_none());
        free(c);
        assert_eq!(boundary(7, || panic!("no instance")), 7);
    }

    #[test]
    fn pointer_helpers_name_the_argument() {
        let e = unsafe { array::<u32>(std::ptr::null(), 3, "vr") }.unwrap_err();
        assert!(e.message.contains("`vr`") && e.message.contains("3 elements"));
        assert_eq!(
            unsafe { array::<u32>(std::ptr::null(), 0, "vr") }.unwrap(),
            &[] as &[u32]
        );
        let e = unsafe { array::<u32>(8 as *const u32, usize::MAX, "vr") }.unwrap_err();
        assert!(e.message.contains("not a size"));
        let e = unsafe { out::<f64>(std::ptr::null_mut(), "value") }.unwrap_err();
        assert!(e.message.contains("`value`"));
        let e = unsafe { string(std::ptr::null(), "instanceName") }.unwrap_err();
        assert!(e.message.contains("`instanceName`"));
        let bad = [0xffu8, 0xfe, 0];
        let e = unsafe { string(bad.as_ptr().cast(), "name") }.unwrap_err();
        assert!(e.message.contains("UTF-8"));
    }
}

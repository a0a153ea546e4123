//! Panic isolation: whatever a task still raises becomes that task's failure,
//! so one task cannot take the others (or the run's files) down with it. The
//! panic hook keeps a task's panic off the terminal (it is reported once, as the
//! task's failure); a panic outside a task is printed on one line.

use std::cell::{Cell, RefCell};
use std::panic::{self, AssertUnwindSafe};
use std::sync::Once;

thread_local! {
    static IN_TASK: Cell<bool> = const { Cell::new(false) };
    static LAST: RefCell<Option<String>> = const { RefCell::new(None) };
}

/// Installs the hook (once per process).
pub fn install() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        panic::set_hook(Box::new(|info| {
            let message = match info.payload().downcast_ref::<&str>() {
                Some(s) => (*s).to_string(),
                None => info
                    .payload()
                    .downcast_ref::<String>()
                    .cloned()
                    .unwrap_or_else(|| "unknown panic".into()),
            };
            let place = info
                .location()
                .map(|l| format!(" at {}:{}", l.file(), l.line()))
                .unwrap_or_default();
            let line = format!("{message}{place}");
            if IN_TASK.get() {
                LAST.set(Some(line));
            } else {
                eprintln!("internal error: {line}");
            }
        }));
    });
}

/// Runs `f`; a panic in it becomes `Err` with its message and place.
pub fn catch<T>(f: impl FnOnce() -> T) -> Result<T, String> {
    let outer = IN_TASK.replace(true);
    let result = panic::catch_unwind(AssertUnwindSafe(f));
    IN_TASK.set(outer);
    result.map_err(|payload| {
        LAST.take().unwrap_or_else(|| {
            payload
                .downcast_ref::<&str>()
                .map(|s| (*s).to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown panic".into())
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_panic_becomes_an_error_naming_its_place() {
        install();
        assert_eq!(catch(|| 3), Ok(3));
        let v: Vec<u8> = Vec::new();
        let e = catch(|| v[usize::from(v.is_empty())]).unwrap_err();
        assert!(e.contains("index out of bounds"), "{e}");
        assert!(e.contains("isolate.rs"), "{e}");
    }
}

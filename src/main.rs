//! The `lie` command: check spec files, derive equations of motion, find Casimirs, compute second
//! cohomology, print central extensions, simulate and draw systems, and compute bodies' masses.
//!
//! Exit codes (from [`lie_cli::CliError::exit_code`]): 0 on success, 1 when the input is a valid
//! file describing something invalid (say, the Jacobi identity fails), 2 when the input cannot be
//! read or parsed.

use std::io::Write;
use std::process::ExitCode;

use clap::Parser;
use lie_cli::{run, Cli, CliError};

fn main() -> ExitCode {
    tune_allocator();
    let result = run(Cli::parse()).and_then(|out| {
        let mut stdout = std::io::stdout().lock();
        match stdout
            .write_all(out.as_bytes())
            .and_then(|()| stdout.flush())
        {
            // The reader stopped early (`lie derive … | head`): nothing more to say.
            Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(CliError::Output(e)),
            _ => Ok(()),
        }
    });
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            let _ = std::io::stderr().write_all(e.report().as_bytes());
            ExitCode::from(e.exit_code())
        }
    }
}

/// glibc's allocator returns every block larger than 128 kB to the system when it is freed, and
/// gives the next one fresh pages, each of which costs a page fault when first written: a large
/// spec's tokens, syntax tree and tables are such blocks, one after the other. A `lie` process is
/// short-lived, so it keeps them: blocks up to 32 MB come from the heap and are reused, and up to
/// 64 MB of free heap is kept (`lie check` of a 248-dimensional algebra: 1 480 page faults → 1 250).
#[cfg(all(target_os = "linux", target_env = "gnu"))]
fn tune_allocator() {
    // From glibc's <malloc.h>.
    const M_TRIM_THRESHOLD: i32 = -1;
    const M_MMAP_THRESHOLD: i32 = -3;
    extern "C" {
        fn mallopt(param: i32, value: i32) -> i32;
    }
    // SAFETY: `mallopt` only sets allocator parameters; it is called before any thread starts.
    unsafe {
        mallopt(M_MMAP_THRESHOLD, 32 << 20);
        mallopt(M_TRIM_THRESHOLD, 64 << 20);
    }
}

/// Other platforms keep their allocator's defaults.
#[cfg(not(all(target_os = "linux", target_env = "gnu")))]
fn tune_allocator() {}

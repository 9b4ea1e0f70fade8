//! What the OS can do for a paced thread (Linux): pin it to one CPU, give it a real-time priority,
//! shrink its timer slack. Each call affects the calling thread only and says plainly when the OS
//! refuses (in a container or without `CAP_SYS_NICE` it usually will for priority).

use std::fmt;

/// A request the OS turned down: what was asked, and its answer.
#[derive(Debug)]
pub struct Refused {
    pub request: String,
    pub error: std::io::Error,
    pub hint: &'static str,
}

impl fmt::Display for Refused {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} refused: {}", self.request, self.error)?;
        if !self.hint.is_empty() {
            write!(f, " ({})", self.hint)?;
        }
        Ok(())
    }
}

impl std::error::Error for Refused {}

fn check(result: libc::c_int, request: String, hint: &'static str) -> Result<(), Refused> {
    if result == 0 {
        Ok(())
    } else {
        Err(Refused {
            request,
            error: std::io::Error::last_os_error(),
            hint,
        })
    }
}

/// Pins the calling thread to CPU `cpu` (`sched_setaffinity`).
pub fn pin_to_cpu(cpu: usize) -> Result<(), Refused> {
    let request = format!("pinning the physics thread to CPU {cpu} (sched_setaffinity)");
    if cpu >= libc::CPU_SETSIZE as usize {
        return Err(Refused {
            request,
            error: std::io::Error::from(std::io::ErrorKind::InvalidInput),
            hint: "no such CPU",
        });
    }
    // SAFETY: `cpu_set_t` is plain data, zero is a valid empty set, and CPU_SET stays in bounds
    // (checked above); sched_setaffinity reads `size_of::<cpu_set_t>()` bytes of it.
    let result = unsafe {
        let mut set: libc::cpu_set_t = std::mem::zeroed();
        libc::CPU_SET(cpu, &mut set);
        libc::sched_setaffinity(0, std::mem::size_of::<libc::cpu_set_t>(), &set)
    };
    check(
        result,
        request,
        "the CPU may not exist or not be allowed to this process",
    )
}

/// Gives the calling thread `SCHED_FIFO` at `priority` (1–99; `sched_setscheduler`).
pub fn set_realtime_priority(priority: i32) -> Result<(), Refused> {
    let param = libc::sched_param {
        sched_priority: priority,
    };
    // SAFETY: plain syscall on the calling thread with a valid parameter struct.
    let result = unsafe { libc::sched_setscheduler(0, libc::SCHED_FIFO, &param) };
    check(
        result,
        format!("real-time priority SCHED_FIFO {priority} (sched_setscheduler)"),
        "needs CAP_SYS_NICE or an rtprio limit (`ulimit -r`); the run goes on at normal priority",
    )
}

/// Sets the calling thread's timer slack to `ns` nanoseconds (`prctl(PR_SET_TIMERSLACK)`; Linux
/// defaults to 50 µs, which a 1 kHz sleep would otherwise overshoot by).
pub fn set_timer_slack(ns: u64) -> Result<(), Refused> {
    // SAFETY: plain prctl on the calling thread.
    let result = unsafe { libc::prctl(libc::PR_SET_TIMERSLACK, ns as libc::c_ulong, 0, 0, 0) };
    check(
        result,
        format!("timer slack {ns} ns (prctl PR_SET_TIMERSLACK)"),
        "",
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_cpu_that_cannot_exist_is_refused_with_the_request_named() {
        let e = pin_to_cpu(100_000).unwrap_err().to_string();
        assert!(
            e.starts_with("pinning the physics thread to CPU 100000 (sched_setaffinity) refused"),
            "{e}"
        );
    }

    #[test]
    fn an_invalid_priority_is_refused_with_the_os_answer() {
        // 0 is not a valid SCHED_FIFO priority on Linux: EINVAL whatever the privileges.
        let e = set_realtime_priority(0).unwrap_err();
        assert_eq!(e.error.raw_os_error(), Some(libc::EINVAL), "{e}");
        assert!(e.to_string().contains("SCHED_FIFO 0"), "{e}");
    }
}

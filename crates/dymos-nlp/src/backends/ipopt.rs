//! The system-IPOPT backend (feature `ipopt`): a small hand-written FFI to IPOPT's C
//! interface `IpStdCInterface.h`, linked dynamically (`-lipopt`, see `build.rs`).
//!
//! Written against IPOPT 3.11 (Debian's `coinor-libipopt-dev`), whose C interface uses
//! `Number = double`, `Index = int`, `Bool = int` and has no `max_wall_time` option:
//! [`NlpSettings::max_wall_time_s`] is passed as `max_cpu_time` (IPOPT is single-threaded
//! here, so CPU time tracks wall time). Every callback catches panics, so no unwind
//! crosses the C boundary.
//!
//! IPOPT's linear solver MUMPS (Debian's sequential build) keeps global state and crashes
//! when two solves run at once on different threads, so solves through this backend are
//! serialized by a process-wide lock.

use std::ffi::CString;
use std::os::raw::{c_char, c_int, c_void};

use super::common::{
    Evaluator, RawResult, finish, invalid_setting, panic_text, run_solve, wants_exact_hessian,
};
use crate::settings::OptionValue;
use crate::validate::ProblemData;
use crate::{Nlp, NlpError, NlpSettings, NlpSolution, NlpSolver, Status};

/// Infinite bounds are passed to IPOPT as this magnitude (above its default
/// `nlp_upper_bound_inf = 1e19`).
const BOUND_INF: f64 = 1e20;

/// The system-IPOPT backend (`"ipopt"`), compiled with the `ipopt` feature.
#[derive(Debug, Clone, Copy, Default)]
pub struct IpoptSolver;

impl NlpSolver for IpoptSolver {
    fn name(&self) -> &'static str {
        "ipopt"
    }

    fn solve(&self, nlp: &mut dyn Nlp, settings: &NlpSettings) -> Result<NlpSolution, NlpError> {
        run_solve(self.name(), nlp, settings, solve_with_ipopt)
    }
}

// ---------------------------------------------------------------------------
// The C interface (IpStdCInterface.h, IPOPT 3.11)
// ---------------------------------------------------------------------------

#[allow(non_camel_case_types)]
mod ffi {
    use std::os::raw::{c_char, c_int, c_void};

    pub type Number = f64;
    pub type Index = c_int;
    pub type Int = c_int;
    pub type Bool = c_int;
    pub type UserDataPtr = *mut c_void;

    /// Opaque `struct IpoptProblemInfo`.
    #[repr(C)]
    pub struct IpoptProblemInfo {
        _private: [u8; 0],
    }
    pub type IpoptProblem = *mut IpoptProblemInfo;

    pub type Eval_F_CB =
        unsafe extern "C" fn(Index, *mut Number, Bool, *mut Number, UserDataPtr) -> Bool;
    pub type Eval_Grad_F_CB =
        unsafe extern "C" fn(Index, *mut Number, Bool, *mut Number, UserDataPtr) -> Bool;
    pub type Eval_G_CB =
        unsafe extern "C" fn(Index, *mut Number, Bool, Index, *mut Number, UserDataPtr) -> Bool;
    pub type Eval_Jac_G_CB = unsafe extern "C" fn(
        Index,
        *mut Number,
        Bool,
        Index,
        Index,
        *mut Index,
        *mut Index,
        *mut Number,
        UserDataPtr,
    ) -> Bool;
    pub type Eval_H_CB = unsafe extern "C" fn(
        Index,
        *mut Number,
        Bool,
        Number,
        Index,
        *mut Number,
        Bool,
        Index,
        *mut Index,
        *mut Index,
        *mut Number,
        UserDataPtr,
    ) -> Bool;
    pub type Intermediate_CB = unsafe extern "C" fn(
        Index,
        Index,
        Number,
        Number,
        Number,
        Number,
        Number,
        Number,
        Number,
        Number,
        Index,
        UserDataPtr,
    ) -> Bool;

    unsafe extern "C" {
        pub fn CreateIpoptProblem(
            n: Index,
            x_L: *mut Number,
            x_U: *mut Number,
            m: Index,
            g_L: *mut Number,
            g_U: *mut Number,
            nele_jac: Index,
            nele_hess: Index,
            index_style: Index,
            eval_f: Eval_F_CB,
            eval_g: Eval_G_CB,
            eval_grad_f: Eval_Grad_F_CB,
            eval_jac_g: Eval_Jac_G_CB,
            eval_h: Eval_H_CB,
        ) -> IpoptProblem;
        pub fn FreeIpoptProblem(p: IpoptProblem);
        pub fn AddIpoptStrOption(p: IpoptProblem, keyword: *mut c_char, val: *mut c_char) -> Bool;
        pub fn AddIpoptNumOption(p: IpoptProblem, keyword: *mut c_char, val: Number) -> Bool;
        pub fn AddIpoptIntOption(p: IpoptProblem, keyword: *mut c_char, val: Int) -> Bool;
        pub fn SetIntermediateCallback(p: IpoptProblem, cb: Intermediate_CB) -> Bool;
        /// Returns `enum ApplicationReturnStatus` (an `int`).
        pub fn IpoptSolve(
            p: IpoptProblem,
            x: *mut Number,
            g: *mut Number,
            obj_val: *mut Number,
            mult_g: *mut Number,
            mult_x_L: *mut Number,
            mult_x_U: *mut Number,
            user_data: UserDataPtr,
        ) -> c_int;
    }
}

/// Frees the problem on drop (also on unwind).
struct ProblemHandle(ffi::IpoptProblem);

impl Drop for ProblemHandle {
    fn drop(&mut self) {
        // SAFETY: the handle came from `CreateIpoptProblem` and is freed once.
        unsafe { ffi::FreeIpoptProblem(self.0) }
    }
}

fn set_option(p: &ProblemHandle, name: &str, value: &OptionValue) -> Result<(), NlpError> {
    let key = CString::new(name).map_err(|_| invalid_setting(name, "contains a NUL byte"))?;
    let key_ptr = key.as_ptr() as *mut c_char;
    // SAFETY: `p.0` is a live problem; the strings outlive the calls (IPOPT copies them).
    let ok = unsafe {
        match value {
            OptionValue::Num(v) => ffi::AddIpoptNumOption(p.0, key_ptr, *v),
            OptionValue::Int(v) => {
                let v = i32::try_from(*v).map_err(|_| {
                    invalid_setting(name, format!("integer {v} does not fit in 32 bits"))
                })?;
                ffi::AddIpoptIntOption(p.0, key_ptr, v)
            }
            OptionValue::Str(s) => {
                let val = CString::new(s.as_str())
                    .map_err(|_| invalid_setting(name, "value contains a NUL byte"))?;
                ffi::AddIpoptStrOption(p.0, key_ptr, val.as_ptr() as *mut c_char)
            }
        }
    };
    if ok == 0 {
        Err(invalid_setting(
            name,
            format!("rejected by IPOPT (unknown name, wrong type or out of range): {value:?}"),
        ))
    } else {
        Ok(())
    }
}

fn configure(p: &ProblemHandle, settings: &NlpSettings, exact: bool) -> Result<(), NlpError> {
    if settings.print_level == 0 {
        set_option(p, "sb", &OptionValue::Str("yes".into()))?;
    }
    set_option(
        p,
        "print_level",
        &OptionValue::Int(settings.print_level as i64),
    )?;
    set_option(p, "tol", &OptionValue::Num(settings.tol))?;
    set_option(p, "max_iter", &OptionValue::Int(settings.max_iter as i64))?;
    let hess = if exact { "exact" } else { "limited-memory" };
    set_option(p, "hessian_approximation", &OptionValue::Str(hess.into()))?;
    if let Some(t) = settings.max_wall_time_s {
        set_option(p, "max_cpu_time", &OptionValue::Num(t))?;
    }
    for (name, value) in &settings.options {
        match name.as_str() {
            "hessian_approximation" => continue, // already resolved into `exact`
            // IPOPT 3.11 has no wall-time option; CPU time is the closest.
            "max_wall_time" => set_option(p, "max_cpu_time", value)?,
            _ => set_option(p, name, value)?,
        }
    }
    Ok(())
}

/// Serializes IPOPT solves: MUMPS is not thread-safe.
static IPOPT_LOCK: std::sync::Mutex<()> = std::sync::Mutex::new(());

/// What the callbacks see through `user_data`.
struct CbData<'e, 'a> {
    ev: &'e mut Evaluator<'a>,
    data: &'e ProblemData,
    iterations: usize,
}

fn solve_with_ipopt(
    nlp: &mut dyn Nlp,
    data: ProblemData,
    settings: &NlpSettings,
) -> Result<NlpSolution, NlpError> {
    let exact = wants_exact_hessian(settings) && data.hess.is_some();
    let too_big = |what: &str, v: usize| {
        Ok::<_, NlpError>(super::common::unsolved(
            "ipopt",
            Status::InvalidProblem,
            format!("{what} = {v} does not fit IPOPT's 32-bit Index"),
            (data.n, data.m),
            Some(data.x0.clone()),
            std::time::Instant::now(),
        ))
    };
    let nnz_h = if exact { data.nnz_hess() } else { 0 };
    let (Ok(n), Ok(m), Ok(nnz_j), Ok(nnz_h_i)) = (
        i32::try_from(data.n),
        i32::try_from(data.m),
        i32::try_from(data.nnz_jac()),
        i32::try_from(nnz_h),
    ) else {
        let big = [data.n, data.m, data.nnz_jac(), nnz_h]
            .into_iter()
            .max()
            .unwrap_or(0);
        return too_big("a problem dimension", big);
    };
    let fix =
        |v: &[f64]| -> Vec<f64> { v.iter().map(|&b| b.clamp(-BOUND_INF, BOUND_INF)).collect() };
    let (mut x_l, mut x_u, mut g_l, mut g_u) = (
        fix(&data.x_l),
        fix(&data.x_u),
        fix(&data.g_l),
        fix(&data.g_u),
    );
    // A panic while holding the lock leaves IPOPT itself in a sound state (callbacks catch
    // panics), so a poisoned lock is taken over.
    let _serial = IPOPT_LOCK.lock().unwrap_or_else(|e| e.into_inner());

    // SAFETY: the bound arrays have the stated lengths and are copied by IPOPT.
    let raw_problem = unsafe {
        ffi::CreateIpoptProblem(
            n,
            x_l.as_mut_ptr(),
            x_u.as_mut_ptr(),
            m,
            g_l.as_mut_ptr(),
            g_u.as_mut_ptr(),
            nnz_j,
            nnz_h_i,
            0,
            eval_f,
            eval_g,
            eval_grad_f,
            eval_jac_g,
            eval_h,
        )
    };
    if raw_problem.is_null() {
        return Ok(super::common::unsolved(
            "ipopt",
            Status::InvalidProblem,
            "CreateIpoptProblem refused the problem".into(),
            (data.n, data.m),
            Some(data.x0.clone()),
            std::time::Instant::now(),
        ));
    }
    let problem = ProblemHandle(raw_problem);
    configure(&problem, settings, exact)?;
    // SAFETY: live problem, valid callback.
    unsafe { ffi::SetIntermediateCallback(problem.0, intermediate_cb) };

    let mut ev = Evaluator::new(nlp);
    let mut x = data.x0.clone();
    let mut g = vec![0.0; data.m];
    let mut obj = f64::NAN;
    let mut lambda = vec![0.0; data.m];
    let mut z_l = vec![0.0; data.n];
    let mut z_u = vec![0.0; data.n];
    let (code, iterations) = {
        let mut cb = CbData {
            ev: &mut ev,
            data: &data,
            iterations: 0,
        };
        // SAFETY: every array has the length IPOPT expects; `cb` outlives the call and is
        // only reached through `user_data` while it runs.
        let code = unsafe {
            ffi::IpoptSolve(
                problem.0,
                x.as_mut_ptr(),
                g.as_mut_ptr(),
                &mut obj,
                lambda.as_mut_ptr(),
                z_l.as_mut_ptr(),
                z_u.as_mut_ptr(),
                &mut cb as *mut CbData<'_, '_> as *mut c_void,
            )
        };
        (code, cb.iterations)
    };
    drop(problem);
    if code == -12 {
        return Err(invalid_setting(
            "(options)",
            "IPOPT reported Invalid_Option",
        ));
    }
    let (status, name) = map_status(code);
    let raw = RawResult {
        status: Some(status),
        message: name.to_string(),
        x,
        objective: obj,
        g,
        lambda,
        z_l,
        z_u,
        iterations: Some(iterations),
    };
    Ok(finish("ipopt", &data, ev, raw))
}

/// IPOPT's `ApplicationReturnStatus` in our terms, with its upstream name.
fn map_status(code: c_int) -> (Status, &'static str) {
    match code {
        0 => (Status::Optimal, "Solve_Succeeded"),
        1 => (Status::Acceptable, "Solved_To_Acceptable_Level"),
        2 => (Status::Infeasible, "Infeasible_Problem_Detected"),
        3 => (Status::SolverError, "Search_Direction_Becomes_Too_Small"),
        4 => (Status::Diverging, "Diverging_Iterates"),
        5 => (Status::UserStop, "User_Requested_Stop"),
        6 => (Status::SolverError, "Feasible_Point_Found"),
        -1 => (Status::IterationLimit, "Maximum_Iterations_Exceeded"),
        -2 => (Status::RestorationFailed, "Restoration_Failed"),
        -3 => (Status::SolverError, "Error_In_Step_Computation"),
        -4 => (Status::TimeLimit, "Maximum_CpuTime_Exceeded"),
        -5 => (Status::TimeLimit, "Maximum_WallTime_Exceeded"),
        -10 => (Status::InvalidProblem, "Not_Enough_Degrees_Of_Freedom"),
        -11 => (Status::InvalidProblem, "Invalid_Problem_Definition"),
        -12 => (Status::SolverError, "Invalid_Option"),
        -13 => (Status::EvaluationError, "Invalid_Number_Detected"),
        -100 => (Status::SolverError, "Unrecoverable_Exception"),
        -101 => (Status::SolverError, "NonIpopt_Exception_Thrown"),
        -102 => (Status::SolverError, "Insufficient_Memory"),
        _ => (Status::SolverError, "Internal_Error"),
    }
}

// ---------------------------------------------------------------------------
// Callbacks (extern "C"; each catches panics)
// ---------------------------------------------------------------------------

/// Run `f` on the callback data; a panic or a null pointer reads as failure (0).
///
/// # Safety
/// `user_data` is the `CbData` passed to `IpoptSolve`, alive for the call.
unsafe fn with_cb(
    user_data: *mut c_void,
    f: impl FnOnce(&mut CbData<'_, '_>) -> bool,
) -> ffi::Bool {
    if user_data.is_null() {
        return 0;
    }
    // SAFETY: see the function's safety section; IPOPT calls back on this thread only.
    let cb = unsafe { &mut *(user_data as *mut CbData<'_, '_>) };
    match std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| f(cb))) {
        Ok(ok) => ffi::Bool::from(ok),
        Err(p) => {
            // The evaluator catches the problem's panics itself; this is a last barrier.
            cb.ev.panic_message.get_or_insert_with(|| {
                format!("panic in an IPOPT callback: {}", panic_text(p.as_ref()))
            });
            0
        }
    }
}

/// A `&[f64]` over an IPOPT array (empty for a null pointer or a zero length).
///
/// # Safety
/// A non-null `p` points at `len` valid numbers.
unsafe fn slice<'a>(p: *const f64, len: c_int) -> &'a [f64] {
    if p.is_null() || len <= 0 {
        &[]
    } else {
        // SAFETY: see above.
        unsafe { std::slice::from_raw_parts(p, len as usize) }
    }
}

/// The mutable counterpart of [`slice`].
///
/// # Safety
/// A non-null `p` points at `len` valid, unaliased numbers.
unsafe fn slice_mut<'a, T>(p: *mut T, len: c_int) -> &'a mut [T] {
    if p.is_null() || len <= 0 {
        &mut []
    } else {
        // SAFETY: see above.
        unsafe { std::slice::from_raw_parts_mut(p, len as usize) }
    }
}

unsafe extern "C" fn eval_f(
    n: c_int,
    x: *mut f64,
    _new_x: c_int,
    obj: *mut f64,
    ud: *mut c_void,
) -> c_int {
    // SAFETY: IPOPT passes arrays of the declared sizes and our `user_data`.
    unsafe {
        let x = slice(x, n);
        with_cb(ud, |cb| match cb.ev.objective(x) {
            Some(v) if !obj.is_null() => {
                *obj = v;
                true
            }
            _ => false,
        })
    }
}

unsafe extern "C" fn eval_grad_f(
    n: c_int,
    x: *mut f64,
    _new_x: c_int,
    grad: *mut f64,
    ud: *mut c_void,
) -> c_int {
    // SAFETY: as in `eval_f`.
    unsafe {
        let x = slice(x, n);
        let grad = slice_mut(grad, n);
        with_cb(ud, |cb| cb.ev.gradient(x, grad))
    }
}

unsafe extern "C" fn eval_g(
    n: c_int,
    x: *mut f64,
    _new_x: c_int,
    m: c_int,
    g: *mut f64,
    ud: *mut c_void,
) -> c_int {
    // SAFETY: as in `eval_f`.
    unsafe {
        let x = slice(x, n);
        let g = slice_mut(g, m);
        with_cb(ud, |cb| cb.ev.constraints(x, g))
    }
}

#[allow(clippy::too_many_arguments)]
unsafe extern "C" fn eval_jac_g(
    n: c_int,
    x: *mut f64,
    _new_x: c_int,
    _m: c_int,
    nele: c_int,
    i_row: *mut c_int,
    j_col: *mut c_int,
    values: *mut f64,
    ud: *mut c_void,
) -> c_int {
    // SAFETY: as in `eval_f`; structure and value calls are told apart by `values`.
    unsafe {
        if values.is_null() {
            let rows = slice_mut(i_row, nele);
            let cols = slice_mut(j_col, nele);
            with_cb(ud, |cb| {
                copy_index(&cb.data.jac_rows, rows) && copy_index(&cb.data.jac_cols, cols)
            })
        } else {
            let x = slice(x, n);
            let values = slice_mut(values, nele);
            with_cb(ud, |cb| cb.ev.jacobian(x, values))
        }
    }
}

#[allow(clippy::too_many_arguments)]
unsafe extern "C" fn eval_h(
    n: c_int,
    x: *mut f64,
    _new_x: c_int,
    obj_factor: f64,
    m: c_int,
    lambda: *mut f64,
    _new_lambda: c_int,
    nele: c_int,
    i_row: *mut c_int,
    j_col: *mut c_int,
    values: *mut f64,
    ud: *mut c_void,
) -> c_int {
    // SAFETY: as in `eval_jac_g`.
    unsafe {
        if values.is_null() {
            let rows = slice_mut(i_row, nele);
            let cols = slice_mut(j_col, nele);
            with_cb(ud, |cb| match &cb.data.hess {
                Some((r, c)) => copy_index(r, rows) && copy_index(c, cols),
                None => false,
            })
        } else {
            let x = slice(x, n);
            let lambda = slice(lambda, m);
            let values = slice_mut(values, nele);
            with_cb(ud, |cb| {
                lambda.len() == cb.data.m && cb.ev.hessian(x, obj_factor, lambda, values)
            })
        }
    }
}

#[allow(clippy::too_many_arguments)]
unsafe extern "C" fn intermediate_cb(
    _alg_mod: c_int,
    iter_count: c_int,
    obj_value: f64,
    inf_pr: f64,
    inf_du: f64,
    mu: f64,
    _d_norm: f64,
    _regularization_size: f64,
    _alpha_du: f64,
    alpha_pr: f64,
    _ls_trials: c_int,
    ud: *mut c_void,
) -> c_int {
    // SAFETY: as in `eval_f`.
    unsafe {
        with_cb(ud, |cb| {
            let iter = iter_count.max(0) as usize;
            cb.iterations = cb.iterations.max(iter);
            cb.ev
                .intermediate(iter, obj_value, inf_pr, inf_du, mu, alpha_pr)
        })
    }
}

fn copy_index(src: &[usize], dst: &mut [c_int]) -> bool {
    if src.len() != dst.len() {
        return false;
    }
    for (d, &s) in dst.iter_mut().zip(src) {
        // Checked against i32::MAX in `solve_with_ipopt` (n, m fit).
        *d = s as c_int;
    }
    true
}

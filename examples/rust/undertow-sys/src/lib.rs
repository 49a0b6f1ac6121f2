//! Raw declarations of `include/undertow/env.h`. Frames: world ENU (m),
//! body FLU; SI units. Every struct starts with its size, in bytes.
#![allow(non_camel_case_types)]

use std::os::raw::{c_char, c_void};

pub type env_status = i32;
pub const ENV_OK: env_status = 0;
pub const ENV_WARNING: env_status = 1;
pub const ENV_DISCARD: env_status = 2;
pub const ENV_ERROR: env_status = 3;
pub const ENV_FATAL: env_status = 4;

/// The name of a status, as env.h's inline env_status_string.
pub fn env_status_string(status: env_status) -> &'static str {
    match status {
        ENV_OK => "ENV_OK",
        ENV_WARNING => "ENV_WARNING",
        ENV_DISCARD => "ENV_DISCARD",
        ENV_ERROR => "ENV_ERROR",
        ENV_FATAL => "ENV_FATAL",
        _ => "ENV_UNKNOWN_STATUS",
    }
}

pub const ENV_CAP_CURRENTS: u32 = 0x1;
pub const ENV_CAP_WAVES: u32 = 0x2;
pub const ENV_CAP_CURRENT_GRADIENT: u32 = 0x4;
pub const ENV_CAP_WAVE_KINEMATICS: u32 = 0x8;
pub const ENV_CAP_WAVE_TRANSFER: u32 = 0x10;
pub const ENV_CAP_WAVE_MEAN_LOAD: u32 = 0x20;

/// Terms of `env_wave_transfer`, each reported alone (interface 1.2).
pub const ENV_WAVE_TERM_FROUDE_KRYLOV: usize = 0;
pub const ENV_WAVE_TERM_DIFFRACTION: usize = 1;
pub const ENV_WAVE_TERM_FINS: usize = 2;
pub const ENV_WAVE_TERM_TOTAL: usize = 3;
pub const ENV_WAVE_TERM_COUNT: usize = 4;
pub const ENV_WAVE_MODE_COUNT: usize = 6;

pub const fn env_make_version(major: u32, minor: u32) -> u32 {
    (major << 16) | minor
}
pub const ENV_INTERFACE_VERSION: u32 = env_make_version(1, 3);

#[repr(C)]
pub struct env_model {
    _private: [u8; 0],
}

#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct env_loader_info {
    pub struct_size: u32,
    pub min_version: u32,
    pub max_version: u32,
    pub reserved0: u32,
    pub host_name: *const c_char,
}

#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct env_plugin_info {
    pub struct_size: u32,
    pub version: u32,
    pub capabilities: u32,
    pub reserved0: u32,
    pub plugin_id: *const c_char,
    pub plugin_version: *const c_char,
    pub description: *const c_char,
}

pub type env_log_fn = Option<unsafe extern "C" fn(user: *mut c_void, level: env_status, message: *const c_char)>;

#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct env_host_callbacks {
    pub struct_size: u32,
    pub reserved0: u32,
    pub user: *mut c_void,
    pub log: env_log_fn,
}

#[repr(C)]
#[derive(Debug, Clone, Copy, Default)]
pub struct env_body_state {
    pub struct_size: u32,
    pub reserved0: u32,
    pub position: [f64; 3],
    pub orientation: [f64; 4],
    pub linear_velocity: [f64; 3],
    pub angular_velocity: [f64; 3],
}

/// One regular wave meeting a level body (interface 1.2): omega rad/s,
/// heading rad from body +x, speed m/s along +x, submergence m below the
/// mean surface.
#[repr(C)]
#[derive(Debug, Clone, Copy, Default)]
pub struct env_wave_condition {
    pub struct_size: u32,
    pub reserved0: u32,
    pub omega: f64,
    pub heading: f64,
    pub speed: f64,
    pub submergence: f64,
}

pub type env_get_info_TYPE = unsafe extern "C" fn(*const env_loader_info, *mut env_plugin_info) -> env_status;
pub type env_create_TYPE =
    unsafe extern "C" fn(*const c_char, *const env_host_callbacks, *mut *mut env_model) -> env_status;
pub type env_destroy_TYPE = unsafe extern "C" fn(*mut env_model);
pub type env_last_error_TYPE = unsafe extern "C" fn(*const env_model) -> *const c_char;
pub type env_current_eval_TYPE = unsafe extern "C" fn(*mut env_model, f64, usize, *const f64, *mut f64) -> env_status;
pub type env_current_gradient_TYPE =
    unsafe extern "C" fn(*mut env_model, f64, usize, *const f64, *mut f64) -> env_status;
pub type env_wave_eval_TYPE = unsafe extern "C" fn(*mut env_model, f64, *const env_body_state, *mut f64) -> env_status;
pub type env_wave_kinematics_TYPE =
    unsafe extern "C" fn(*mut env_model, f64, usize, *const f64, *mut f64, *mut f64) -> env_status;
pub type env_wave_transfer_TYPE =
    unsafe extern "C" fn(*mut env_model, *const env_wave_condition, *mut f64) -> env_status;
pub type env_wave_radiation_TYPE =
    unsafe extern "C" fn(*mut env_model, *const env_wave_condition, *mut f64, *mut f64) -> env_status;
pub type env_wave_impulse_response_TYPE =
    unsafe extern "C" fn(*mut env_model, f64, f64, usize, *mut f64, *mut f64) -> env_status;
/// Interface 1.3: the mean second-order load, 6 doubles per m^2 of amplitude.
pub type env_wave_mean_load_TYPE =
    unsafe extern "C" fn(*mut env_model, *const env_wave_condition, *mut f64) -> env_status;

#[cfg(test)]
mod layout {
    use super::*;
    use std::mem::{align_of, size_of};

    // Offsets pinned by tests/abi/handshake_test.cpp on the C side.
    macro_rules! offset_of {
        ($t:ty, $f:ident) => {{
            let v = std::mem::MaybeUninit::<$t>::uninit();
            let base = v.as_ptr() as usize;
            let field = unsafe { std::ptr::addr_of!((*v.as_ptr()).$f) } as usize;
            field - base
        }};
    }

    #[test]
    fn structs_match_env_h() {
        assert_eq!(size_of::<env_loader_info>(), 24);
        assert_eq!(size_of::<env_plugin_info>(), 40);
        assert_eq!(size_of::<env_host_callbacks>(), 24);
        assert_eq!(size_of::<env_body_state>(), 112);
        assert_eq!(align_of::<env_body_state>(), 8);
        assert_eq!(offset_of!(env_loader_info, host_name), 16);
        assert_eq!(offset_of!(env_plugin_info, plugin_id), 16);
        assert_eq!(offset_of!(env_plugin_info, description), 32);
        assert_eq!(offset_of!(env_host_callbacks, user), 8);
        assert_eq!(offset_of!(env_host_callbacks, log), 16);
        assert_eq!(offset_of!(env_body_state, position), 8);
        assert_eq!(offset_of!(env_body_state, orientation), 32);
        assert_eq!(offset_of!(env_body_state, linear_velocity), 64);
        assert_eq!(offset_of!(env_body_state, angular_velocity), 88);
        assert_eq!(size_of::<env_wave_condition>(), 40);
        assert_eq!(offset_of!(env_wave_condition, omega), 8);
        assert_eq!(offset_of!(env_wave_condition, heading), 16);
        assert_eq!(offset_of!(env_wave_condition, speed), 24);
        assert_eq!(offset_of!(env_wave_condition, submergence), 32);
    }

    #[test]
    fn status_names() {
        assert_eq!(env_status_string(ENV_DISCARD), "ENV_DISCARD");
        assert_eq!(env_status_string(17), "ENV_UNKNOWN_STATUS");
    }

    #[test]
    fn versions() {
        assert_eq!(ENV_INTERFACE_VERSION, 0x0001_0003);
    }
}

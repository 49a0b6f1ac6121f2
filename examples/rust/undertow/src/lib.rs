//! Safe access to Undertow environment plugins.
//!
//! A [`Plugin`] owns the loaded library; a [`Model`] frees itself on drop
//! and keeps the plugin loaded while it lives. Statuses map to `Result`,
//! with the plugin's own message. The log callback is a boxed closure that
//! lives as long as the model, and no panic crosses into C.
//! Frames and units are those of `env.h`: world ENU in metres, m/s, body FLU.

use std::ffi::{CStr, CString};
use std::fmt;
use std::os::raw::{c_char, c_void};
use std::path::Path;
use std::sync::Arc;

use undertow_sys as sys;

/// A non-OK status, with the plugin's message.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Error {
    pub status: i32,
    pub message: String,
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} ({})", self.message, sys::env_status_string(self.status))
    }
}

impl std::error::Error for Error {}

/// How an evaluation went when it did not fail.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    Ok,
    /// Valid results; the plugin has a concern (see `Model::last_message`).
    Warning,
    /// Some points are NaN: they had no value.
    Discard,
}

pub type Result<T> = std::result::Result<T, Error>;

struct Api {
    _lib: libloading::Library,
    create: sys::env_create_TYPE,
    destroy: sys::env_destroy_TYPE,
    last_error: sys::env_last_error_TYPE,
    current: sys::env_current_eval_TYPE,
    gradient: Option<sys::env_current_gradient_TYPE>,
    wave: sys::env_wave_eval_TYPE,
    v12: Option<Api12>,
    mean_load: Option<sys::env_wave_mean_load_TYPE>, // interface 1.3
}

// The interface 1.2 entry points, all or none.
struct Api12 {
    kinematics: sys::env_wave_kinematics_TYPE,
    transfer: sys::env_wave_transfer_TYPE,
    radiation: sys::env_wave_radiation_TYPE,
    impulse_response: sys::env_wave_impulse_response_TYPE,
}

/// One regular wave meeting a level body, as `env_wave_condition`: omega the
/// absolute frequency (rad/s), heading from body +x about +z (rad: 0
/// following seas, pi head seas), speed along body +x (m/s), submergence of
/// the body origin below the mean surface (m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WaveCondition {
    pub omega: f64,
    pub heading: f64,
    pub speed: f64,
    pub submergence: f64,
}

impl WaveCondition {
    fn raw(&self) -> sys::env_wave_condition {
        sys::env_wave_condition {
            struct_size: std::mem::size_of::<sys::env_wave_condition>() as u32,
            reserved0: 0,
            omega: self.omega,
            heading: self.heading,
            speed: self.speed,
            submergence: self.submergence,
        }
    }
}

/// Complex transfer functions per metre of wave amplitude, by term
/// (`sys::ENV_WAVE_TERM_*`) and mode (surge .. yaw, body FLU, N and N m):
/// `[term][mode] = (re, im)`; the load is Re{X e^{i w_e t}} for an
/// elevation cos(w_e t) at the body origin.
pub type Transfer = [[(f64, f64); 6]; 4];

/// Radiation coefficients, row-major 6 x 6 over the modes: added mass
/// (kg, kg m, kg m^2) and damping (kg/s, kg m/s, kg m^2/s).
#[derive(Debug, Clone, PartialEq)]
pub struct Radiation {
    pub added_mass: [[f64; 6]; 6],
    pub damping: [[f64; 6]; 6],
}

/// The Cummins form: A(inf) and the kernel K at t = i dt (6 x 6 each).
#[derive(Debug, Clone, PartialEq)]
pub struct ImpulseResponse {
    pub added_mass_inf: [[f64; 6]; 6],
    pub kernel: Vec<[[f64; 6]; 6]>,
}

/// A plugin library, opened and handshaken.
#[derive(Clone)]
pub struct Plugin {
    api: Arc<Api>,
    pub id: String,
    pub version: String,
    pub interface: u32,
    pub capabilities: u32,
}

fn text(p: *const c_char) -> String {
    if p.is_null() {
        String::new()
    } else {
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

impl Plugin {
    /// Opens `libundertow_<name>.so` or a path, checks the symbols and runs the handshake.
    pub fn open(path: impl AsRef<Path>) -> Result<Plugin> {
        let fail = |m: String| Error { status: sys::ENV_ERROR, message: m };
        let path = path.as_ref();
        let lib = unsafe { libloading::Library::new(path) }
            .map_err(|e| fail(format!("cannot load {}: {}", path.display(), e)))?;
        unsafe {
            macro_rules! sym {
                ($name:literal, $t:ty) => {
                    *lib.get::<$t>($name)
                        .map_err(|_| fail(format!("{} is not an Undertow plugin: missing {}", path.display(),
                                                  String::from_utf8_lossy(&$name[..$name.len() - 1]))))?
                };
            }
            let get_info = sym!(b"env_get_info\0", sys::env_get_info_TYPE);
            let create = sym!(b"env_create\0", sys::env_create_TYPE);
            let destroy = sym!(b"env_destroy\0", sys::env_destroy_TYPE);
            let last_error = sym!(b"env_last_error\0", sys::env_last_error_TYPE);
            let current = sym!(b"env_current_eval\0", sys::env_current_eval_TYPE);
            let wave = sym!(b"env_wave_eval\0", sys::env_wave_eval_TYPE);
            let loader = sys::env_loader_info {
                struct_size: std::mem::size_of::<sys::env_loader_info>() as u32,
                min_version: sys::env_make_version(1, 0),
                max_version: sys::ENV_INTERFACE_VERSION,
                reserved0: 0,
                host_name: b"undertow-rust\0".as_ptr() as *const c_char,
            };
            let mut info: sys::env_plugin_info = std::mem::zeroed();
            info.struct_size = std::mem::size_of::<sys::env_plugin_info>() as u32;
            let st = get_info(&loader, &mut info);
            if st != sys::ENV_OK {
                return Err(Error { status: st, message: text(last_error(std::ptr::null())) });
            }
            if info.version < loader.min_version || info.version > loader.max_version {
                return Err(fail(format!("{} answered an interface version out of range", path.display())));
            }
            let gradient = if info.version >= sys::env_make_version(1, 1) {
                Some(sym!(b"env_current_gradient\0", sys::env_current_gradient_TYPE))
            } else {
                None
            };
            let v12 = if info.version >= sys::env_make_version(1, 2) {
                Some(Api12 {
                    kinematics: sym!(b"env_wave_kinematics\0", sys::env_wave_kinematics_TYPE),
                    transfer: sym!(b"env_wave_transfer\0", sys::env_wave_transfer_TYPE),
                    radiation: sym!(b"env_wave_radiation\0", sys::env_wave_radiation_TYPE),
                    impulse_response: sym!(b"env_wave_impulse_response\0", sys::env_wave_impulse_response_TYPE),
                })
            } else {
                None
            };
            let mean_load = if info.version >= sys::env_make_version(1, 3) {
                Some(sym!(b"env_wave_mean_load\0", sys::env_wave_mean_load_TYPE))
            } else {
                None
            };
            Ok(Plugin {
                id: text(info.plugin_id),
                version: text(info.plugin_version),
                interface: info.version,
                capabilities: info.capabilities,
                api: Arc::new(Api { _lib: lib, create, destroy, last_error, current, gradient, wave, v12, mean_load }),
            })
        }
    }

    /// Builds a model from a JSON configuration (`"{}"` for the defaults).
    pub fn create(&self, config: &str) -> Result<Model> {
        self.create_with_log(config, None::<fn(i32, &str)>)
    }

    /// Like `create`, with a log callback that lives as long as the model.
    pub fn create_with_log<F>(&self, config: &str, log: Option<F>) -> Result<Model>
    where
        F: FnMut(i32, &str) + Send + 'static,
    {
        let c = CString::new(config)
            .map_err(|_| Error { status: sys::ENV_ERROR, message: "configuration contains a NUL byte".into() })?;
        let mut sink: Option<Box<LogSink>> = log.map(|f| Box::new(LogSink(Box::new(f))));
        let callbacks = sink.as_mut().map(|s| sys::env_host_callbacks {
            struct_size: std::mem::size_of::<sys::env_host_callbacks>() as u32,
            reserved0: 0,
            user: &mut **s as *mut LogSink as *mut c_void,
            log: Some(log_trampoline),
        });
        let mut model: *mut sys::env_model = std::ptr::null_mut();
        let host = callbacks.as_ref().map_or(std::ptr::null(), |h| h as *const _);
        let st = unsafe { (self.api.create)(c.as_ptr(), host, &mut model) };
        if st >= sys::ENV_ERROR || model.is_null() {
            return Err(Error { status: st, message: text(unsafe { (self.api.last_error)(std::ptr::null()) }) });
        }
        Ok(Model { api: self.api.clone(), raw: model, _log: sink })
    }
}

struct LogSink(Box<dyn FnMut(i32, &str) + Send>);

unsafe extern "C" fn log_trampoline(user: *mut c_void, level: i32, message: *const c_char) {
    // A panic must not unwind into C.
    let _ = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        let sink = &mut *(user as *mut LogSink);
        (sink.0)(level, &text(message));
    }));
}

/// One model of a plugin. Evaluations take `&self` and are safe from many
/// threads at once, as the plugin ABI promises.
pub struct Model {
    api: Arc<Api>,
    raw: *mut sys::env_model,
    _log: Option<Box<LogSink>>,
}

unsafe impl Send for Model {}
unsafe impl Sync for Model {}

impl Drop for Model {
    fn drop(&mut self) {
        unsafe { (self.api.destroy)(self.raw) };
    }
}

impl Model {
    fn check(&self, st: i32) -> Result<Outcome> {
        match st {
            sys::ENV_OK => Ok(Outcome::Ok),
            sys::ENV_WARNING => Ok(Outcome::Warning),
            sys::ENV_DISCARD => Ok(Outcome::Discard),
            _ => Err(Error { status: st, message: self.last_message() }),
        }
    }

    /// The calling thread's latest message on this model.
    pub fn last_message(&self) -> String {
        text(unsafe { (self.api.last_error)(self.raw) })
    }

    /// Current velocity (world ENU, m/s) at points (world ENU, m) at time t (s since the epoch).
    pub fn current(&self, t: f64, points: &[[f64; 3]]) -> Result<(Vec<[f64; 3]>, Outcome)> {
        let mut out = vec![[0.0; 3]; points.len()];
        let st = unsafe {
            (self.api.current)(self.raw, t, points.len(), points.as_ptr() as *const f64, out.as_mut_ptr() as *mut f64)
        };
        self.check(st).map(|o| (out, o))
    }

    /// du/dx, du/dy, dv/dx, dv/dy (1/s) per point, where the plugin offers it.
    pub fn current_gradient(&self, t: f64, points: &[[f64; 3]]) -> Result<Vec<[f64; 4]>> {
        let g = self.api.gradient.ok_or_else(|| Error {
            status: sys::ENV_ERROR,
            message: "the plugin serves interface 1.0, which has no gradient".into(),
        })?;
        let mut out = vec![[0.0; 4]; points.len()];
        let st = unsafe { g(self.raw, t, points.len(), points.as_ptr() as *const f64, out.as_mut_ptr() as *mut f64) };
        self.check(st).map(|_| out)
    }

    /// Wave wrench (Fx Fy Fz Mx My Mz, body FLU, N and N m) on a body.
    pub fn wave(&self, t: f64, body: &sys::env_body_state) -> Result<[f64; 6]> {
        let mut b = *body;
        b.struct_size = std::mem::size_of::<sys::env_body_state>() as u32;
        let mut w = [0.0; 6];
        let st = unsafe { (self.api.wave)(self.raw, t, &b, w.as_mut_ptr()) };
        self.check(st).map(|_| w)
    }
}

impl Model {
    fn v12(&self, what: &str) -> Result<&Api12> {
        self.api.v12.as_ref().ok_or_else(|| Error {
            status: sys::ENV_ERROR,
            message: format!("the plugin serves an interface older than 1.2, which has no {}", what),
        })
    }

    /// Incident wave orbital velocity and acceleration (world ENU, m/s and
    /// m/s^2) at points (world ENU, m).
    pub fn wave_kinematics(&self, t: f64, points: &[[f64; 3]]) -> Result<(Vec<[f64; 3]>, Vec<[f64; 3]>, Outcome)> {
        let f = self.v12("wave kinematics")?.kinematics;
        let mut vel = vec![[0.0; 3]; points.len()];
        let mut acc = vec![[0.0; 3]; points.len()];
        let st = unsafe {
            f(self.raw, t, points.len(), points.as_ptr() as *const f64, vel.as_mut_ptr() as *mut f64,
              acc.as_mut_ptr() as *mut f64)
        };
        self.check(st).map(|o| (vel, acc, o))
    }

    /// Every term's transfer function at one regular wave.
    pub fn wave_transfer(&self, c: &WaveCondition) -> Result<(Transfer, Outcome)> {
        let f = self.v12("wave transfer")?.transfer;
        let mut raw = [0.0f64; 48];
        let st = unsafe { f(self.raw, &c.raw(), raw.as_mut_ptr()) };
        let o = self.check(st)?;
        let mut out: Transfer = [[(0.0, 0.0); 6]; 4];
        for (term, row) in out.iter_mut().enumerate() {
            for (mode, x) in row.iter_mut().enumerate() {
                *x = (raw[(term * 6 + mode) * 2], raw[(term * 6 + mode) * 2 + 1]);
            }
        }
        Ok((out, o))
    }

    /// Added mass and damping at the condition's encounter frequency.
    pub fn wave_radiation(&self, c: &WaveCondition) -> Result<Radiation> {
        let f = self.v12("wave radiation")?.radiation;
        let mut a = [[0.0f64; 6]; 6];
        let mut b = [[0.0f64; 6]; 6];
        let st = unsafe { f(self.raw, &c.raw(), a.as_mut_ptr() as *mut f64, b.as_mut_ptr() as *mut f64) };
        self.check(st).map(|_| Radiation { added_mass: a, damping: b })
    }

    /// The mean second-order load on the body held in the condition's regular
    /// wave, per m^2 of amplitude: force N/m^2 (surge, sway, heave), then
    /// moment N m/m^2, body FLU about its origin; at zero speed (a nonzero
    /// speed warns). Interface 1.3.
    pub fn wave_mean_load(&self, c: &WaveCondition) -> Result<[f64; 6]> {
        let f = self.api.mean_load.ok_or_else(|| Error {
            status: sys::ENV_ERROR,
            message: "the plugin serves an interface older than 1.3, which has no mean wave load".into(),
        })?;
        let mut out = [0.0f64; 6];
        let st = unsafe { f(self.raw, &c.raw(), out.as_mut_ptr()) };
        self.check(st).map(|_| out)
    }

    /// A(inf) and n samples of the Cummins kernel, dt s apart, at zero speed.
    pub fn wave_impulse_response(&self, submergence: f64, dt: f64, n: usize) -> Result<ImpulseResponse> {
        let f = self.v12("wave impulse response")?.impulse_response;
        let mut a = [[0.0f64; 6]; 6];
        let mut k = vec![[[0.0f64; 6]; 6]; n];
        let st = unsafe { f(self.raw, submergence, dt, n, a.as_mut_ptr() as *mut f64, k.as_mut_ptr() as *mut f64) };
        self.check(st).map(|_| ImpulseResponse { added_mass_inf: a, kernel: k })
    }
}

/// Where the build tree keeps the plugins: `UNDERTOW_PLUGIN_DIR`, else
/// `build/lib/plugins` of the repository this crate sits in.
pub fn default_plugin_dir() -> std::path::PathBuf {
    std::env::var_os("UNDERTOW_PLUGIN_DIR")
        .map(Into::into)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../build/lib/plugins"))
}

pub fn plugin_path(name: &str) -> std::path::PathBuf {
    default_plugin_dir().join(format!("libundertow_{}.so", name))
}

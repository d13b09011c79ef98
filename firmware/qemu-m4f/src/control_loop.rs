//! The control loop of the SysTick example (src/bin/systick.rs), shared
//! with the build script, which runs it on the host for the expected values.
//!
//! One call of [`ControlLoop::tick`] is one period of a 1 kHz timer
//! interrupt: read the state, compute `u`, apply it. On a board the first
//! and last steps are the ADC (or encoder) read and the PWM (or DAC) write;
//! here they are a simulated plant, the chain of three integrators stepped
//! exactly over the period under zero-order hold.

use ptc_core::examples::{self, LinearExample};
use ptc_core::{Error, TickController};

/// The tick rate of the control loop (Hz).
pub const HZ: u32 = 1000;
/// Ticks per run: the window of Ex:Linear up to `Tc − 10 h`.
pub const TICKS: u32 = 9_990;
/// The uptimes (s) at which the controller is armed in the uptime test.
pub const UPTIMES: [u64; 3] = [0, 3_600, 30 * 86_400];

/// The controller of the example: Ex:Linear in f32 on the tick clock.
pub type Ctrl = TickController<f32, 3, ptc_core::LinearLaw<f32, 3>, ptc_core::LinearLaw<f32, 3>>;

/// Builds the controller: at start-up, once (the constructors validate and
/// compute `Q⁻¹`, so they are not `const`).
pub fn build() -> Result<Ctrl, Error> {
    let inner: LinearExample<f32> = examples::linear::<f32>()?;
    TickController::new(inner, HZ)
}

/// The loop's state: the controller, the uptime in ticks, the plant, and
/// what the check records.
pub struct ControlLoop {
    /// The controller, armed at some uptime tick.
    pub ctrl: Ctrl,
    /// Ticks since boot (the SysTick count).
    pub uptime: u64,
    /// The simulated plant's state (on a board: measured).
    pub x: [f32; 3],
    /// max |u| so far.
    pub max_u: f32,
    /// Ticks since the arming at which `‖x‖∞ <= 1e-3 ‖x0‖∞` first held
    /// (`u32::MAX` while not yet).
    pub settled_at: u32,
    /// FNV-1a over the bits of every `u`.
    pub sum: u64,
    tol: f32,
}

impl ControlLoop {
    /// The loop at uptime `uptime` ticks, armed now, plant at `x0`.
    pub fn new(mut ctrl: Ctrl, uptime: u64, x0: [f32; 3]) -> Self {
        ctrl.arm(uptime);
        let tol = 1e-3 * x0.iter().fold(0.0f32, |m, v| m.max(v.abs()));
        Self {
            ctrl,
            uptime,
            x: x0,
            max_u: 0.0,
            settled_at: u32::MAX,
            sum: 0xcbf2_9ce4_8422_2325,
            tol,
        }
    }

    /// One period: what the timer interrupt runs.
    #[inline(never)]
    pub fn tick(&mut self) {
        // 1. Read the state (a board: ADC, encoder, observer).
        let x = self.x;
        // 2. The control: ticks since the arming, no float uptime.
        let u = self.ctrl.control(self.uptime, x);
        // 3. Apply it (a board: PWM duty, DAC); here the plant moves.
        self.record(u);
        self.x = zoh_step(x, u, 1.0 / HZ as f32);
        self.uptime += 1;
    }

    fn record(&mut self, u: f32) {
        self.max_u = self.max_u.max(u.abs());
        let k = self.uptime - self.ctrl.armed_at();
        if self.settled_at == u32::MAX && self.x.iter().all(|v| v.abs() <= self.tol) {
            self.settled_at = k as u32;
        }
        for b in u.to_bits().to_le_bytes() {
            self.sum ^= u64::from(b);
            self.sum = self.sum.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
}

/// `x ← e^{A h} x + Γ u` for the chain of 3 integrators under zero-order
/// hold, exactly (Horner's rule).
fn zoh_step([x1, x2, x3]: [f32; 3], u: f32, h: f32) -> [f32; 3] {
    let (h2, h3) = (h / 2.0, h / 3.0);
    [
        x1 + h * (x2 + h2 * (x3 + h3 * u)),
        x2 + h * (x3 + h2 * u),
        x3 + h * u,
    ]
}

/// One run of [`TICKS`] ticks armed at `uptime_s` from Ex:Linear's first
/// initial state: `(checksum, max |u|, settled at)`, driven by `tick`
/// (the host calls it in a loop; the target waits for the interrupt).
pub fn x0() -> [f32; 3] {
    examples::LINEAR_X0[0].map(|v| v as f32)
}

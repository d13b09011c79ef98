//! The size probe: links one controller (feature `size-<law>`) and calls it
//! once on opaque inputs; with `size-construct-only` it constructs the
//! controller but never calls it; with no `size-*` feature it is the baseline.
//! scripts/firmware-report.sh takes the differences of `llvm-size` between
//! these builds: per-call code = full − construct-only, construction =
//! construct-only − baseline.
#![no_std]
#![no_main]

#[allow(dead_code)]
#[path = "../common.rs"]
mod common;
#[path = "../rt.rs"]
mod rt;

use core::hint::black_box;
use cortex_m_rt::entry;
#[allow(unused_imports)]
use ptc_core::{examples, nalgebra::SVector, Controller};

#[allow(unused_macros)]
macro_rules! probe {
    ($ctor:expr, $n:literal) => {{
        match $ctor {
            Ok(c) => {
                #[allow(unused_variables)]
                let c = black_box(c);
                #[cfg(not(feature = "size-construct-only"))]
                {
                    let x = SVector::<f32, $n>::from([black_box(1.0f32); $n]);
                    black_box(c.control(black_box(1.0f32), &x));
                }
                true
            }
            Err(_) => false,
        }
    }};
}

#[entry]
fn main() -> ! {
    #[allow(unused_mut)]
    let mut ok = black_box(true);
    #[cfg(feature = "size-linear3")]
    {
        ok &= probe!(examples::linear::<f32>(), 3);
    }
    #[cfg(feature = "size-linear2")]
    {
        ok &= probe!(common::linear2::<f32>(), 2);
    }
    #[cfg(feature = "size-basin")]
    {
        ok &= probe!(examples::basin::<f32>(), 3);
    }
    #[cfg(feature = "size-aldana")]
    {
        ok &= probe!(examples::polyakov::<f32>(), 2);
    }
    rt::exit(ok)
}

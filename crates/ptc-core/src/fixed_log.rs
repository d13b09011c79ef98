//! `sig(s, a) + sig(s, b)` in `f32` with one shared logarithm carried in
//! fixed point (the Basin law's term `g_i`, docs/method.md §5.2.1).
//!
//! ```text
//! sig(s, a) + sig(s, b) = sign(s) (2^(a L) + 2^(b L)),   L = log2|s|
//! ```
//!
//! `L` is computed once in signed Q48 (`i64`), both products `a L` and
//! `b L` in Q32, both powers of two as a binary exponent and a Q31
//! significand, and their sum is rounded to `f32` once. Only integer
//! operations are used (the `f32` is read and written as bits), so the
//! result is the same on every target, with or without an FPU.
//!
//! * `log2|s| = e + log2(c_j) ... `: `|s| = 2^e f`, `f ∈ [1, 2)`; the top six
//!   bits of `f` pick `c_j ≈ 1/f` (table, Q31), `r = f c_j − 1` is exact in
//!   Q54 (`|r| < 2^−7`), `log2 f = −log2 c_j + ln(1 + r)/ln 2` with
//!   `−log2 c_j` from a table (Q48) and `ln(1 + r)` by its series to `r⁵`.
//! * `2^y`, `y` in Q32: `y = n + j/64 + d` (`d < 2^−6`),
//!   `2^y = 2^n · 2^(j/64) · e^(d ln 2)` with `2^(j/64)` from a table (Q31)
//!   and `e^x` by its series to `x⁴`.
//!
//! Error (docs/method.md §5.2.1 derives it): `L` is within `2^−34` of
//! `log2|s|`, so each power is within relative `2^−28.9` of `|s|^a` for
//! exponents below 8; the significands add with one truncation; the one
//! rounding to `f32` adds half an ulp. The result is within `0.5 + 2^−4`
//! ulp of the exact `|s|^a + |s|^b` of the `f32` arguments, for `a`, `b` in
//! `[2^−8, 8)`. Outside that range of exponents, or for a negative or
//! non-finite exponent, it falls back to two `powf`.

use nalgebra::ComplexField;

/// `sig(s, p) = sign(s) |s|^p` in `f32` by `powf`, as `crate::real::sig`
/// computes it (the fallback outside the covered exponents), written here so
/// that this module, which `Real`'s `f32` implementation calls, does not
/// call back into `real`.
fn sig(s: f32, p: f32) -> f32 {
    if s == 0.0 {
        0.0
    } else {
        let m = <f32 as ComplexField>::powf(<f32 as ComplexField>::abs(s), p);
        if s < 0.0 {
            -m
        } else {
            m
        }
    }
}

/// `c_j = round(2^31 / (1 + (j + 1/2)/64))`: about `1/f` for the `f` whose
/// top six fraction bits are `j`.
const RECIP: [u32; 64] = [
    0x7f01fc08, 0x7d119679, 0x7b301ecc, 0x795ceb24, 0x77975b90, 0x75ded953, 0x7432d63e, 0x7292cc15,
    0x70fe3c07, 0x6f74ae26, 0x6df5b0f7, 0x6c80d902, 0x6b15c06b, 0x69b4069b, 0x685b4fe6, 0x670b453c,
    0x65c393e0, 0x6483ed27, 0x634c0635, 0x621b97c3, 0x60f25deb, 0x5fd017f4, 0x5eb48824, 0x5d9f7391,
    0x5c90a1fd, 0x5b87ddad, 0x5a84f345, 0x5987b1a9, 0x588fe9dc, 0x579d6ee3, 0x56b015ac, 0x55c7b4f1,
    0x54e42524, 0x54054054, 0x532ae21d, 0x5254e78f, 0x51832f20, 0x50b59897, 0x4fec04ff, 0x4f265692,
    0x4e6470b0, 0x4da637cf, 0x4ceb916d, 0x4c346405, 0x4b809701, 0x4ad012b4, 0x4a22c04a, 0x497889c2,
    0x48d159e2, 0x482d1c32, 0x478bbced, 0x46ed2901, 0x46514e02, 0x45b81a25, 0x45217c38, 0x448d639d,
    0x43fbc044, 0x436c82a2, 0x42df9bb1, 0x4254fce4, 0x41cc9829, 0x41465fdf, 0x40c246d4, 0x40404040,
];

/// `round(−log2(c_j / 2^31) · 2^48)`.
const NEG_LOG2_RECIP: [i64; 64] = [
    3160191446966,
    9407738610378,
    15560622251115,
    21621668396807,
    27593578244574,
    33478935649675,
    39280213610253,
    44999780898334,
    50639906935285,
    56202768680534,
    61690454282912,
    67104968381280,
    72448237046725,
    77722110601425,
    82928368412064,
    88068722451367,
    93144820607749,
    98158249154067,
    103110536662867,
    108003156709615,
    112837529939603,
    117615026901906,
    122336970127746,
    127004637148797,
    131619261347454,
    136182034651000,
    140694109506915,
    145156600043079,
    149570584229213,
    153937105429493,
    158257173269278,
    162531765995812,
    166761830713914,
    170948285924256,
    175092021274642,
    179193900180384,
    183254759564748,
    187275411893441,
    191256645108306,
    195199225190584,
    199103895346722,
    202971377493683,
    206802373358871,
    210597564837929,
    214357615473897,
    218083169562867,
    221774854599289,
    225433280680589,
    229059041984253,
    232652716083389,
    236214866708604,
    239746041632841,
    243246775008192,
    246717587134174,
    250158985344483,
    253571463956812,
    256955504648825,
    260311577999845,
    263640141917856,
    266941644429356,
    270216521516845,
    273465199356118,
    276688093726993,
    279885610576556,
];

/// `round(2^(j/64) · 2^31)`.
const EXP2_FRAC: [u32; 64] = [
    0x80000000, 0x8164d1f4, 0x82cd8699, 0x843a28c4, 0x85aac368, 0x871f6197, 0x88980e81, 0x8a14d575,
    0x8b95c1e4, 0x8d1adf5b, 0x8ea4398b, 0x9031dc43, 0x91c3d374, 0x935a2b2f, 0x94f4efa9, 0x96942d37,
    0x9837f052, 0x99e04593, 0x9b8d39ba, 0x9d3ed9a7, 0x9ef53261, 0xa0b05110, 0xa2704303, 0xa43515ae,
    0xa5fed6aa, 0xa7cd93b5, 0xa9a15ab5, 0xab7a39b6, 0xad583eea, 0xaf3b78ad, 0xb123f582, 0xb311c413,
    0xb504f334, 0xb6fd91e3, 0xb8fbaf47, 0xbaff5ab2, 0xbd08a39f, 0xbf1799b6, 0xc12c4cca, 0xc346ccda,
    0xc5672a11, 0xc78d74c9, 0xc9b9bd86, 0xcbec14ff, 0xce248c15, 0xd06333db, 0xd2a81d92, 0xd4f35aac,
    0xd744fccb, 0xd99d15c2, 0xdbfbb798, 0xde60f482, 0xe0ccdeec, 0xe33f8973, 0xe5b906e7, 0xe8396a50,
    0xeac0c6e8, 0xed4f301f, 0xefe4b99c, 0xf281773c, 0xf5257d15, 0xf7d0df73, 0xfa83b2db, 0xfd3e0c0d,
];

/// `round(2^30 / ln 2)`.
const INV_LN2_Q30: i32 = 1_549_082_005;
/// `round(2^32 ln 2)`.
const LN2_Q32: u32 = 2_977_044_472;
/// `1/5, 1/4, 1/3, 1/2` in Q31 (`ln(1 + r)`'s coefficients).
const LN_C5: i32 = 429_496_730;
const LN_C4: i32 = 1 << 29;
const LN_C3: i32 = 715_827_883;
const LN_C2: i32 = 1 << 30;
/// `1/24, 1/6, 1/2` in Q32 (`e^x`'s coefficients).
const EXP_C4: u32 = 178_956_971;
const EXP_C3: u32 = 715_827_883;
const EXP_C2: u32 = 1 << 31;

/// `a b` as `i64` (one 32 × 32 → 64-bit multiply).
#[inline(always)]
fn smul(a: i32, b: i32) -> i64 {
    i64::from(a) * i64::from(b)
}

/// `⌊a b / 2^32⌋` for unsigned Q32 operands (the high word of one multiply).
#[inline(always)]
fn umul_hi(a: u32, b: u32) -> u32 {
    ((u64::from(a) * u64::from(b)) >> 32) as u32
}

/// `log2 m` in Q48 for the bits of a finite `m > 0` (sign bit clear).
#[inline]
fn log2_q48(bits: u32) -> i64 {
    let mut biased = (bits >> 23) as i32;
    let mut frac = bits & 0x007F_FFFF;
    if biased == 0 {
        // Subnormal (`frac != 0`): shift the leading one to bit 23.
        let shift = frac.leading_zeros().saturating_sub(8);
        frac = (frac << shift) & 0x007F_FFFF;
        biased = 1 - shift as i32;
    }
    let e = i64::from(biased - 127);
    let j = (frac >> 17) as usize;
    let c = RECIP.get(j).copied().unwrap_or(1 << 31);
    let neg_log2_c = NEG_LOG2_RECIP.get(j).copied().unwrap_or(0);
    // r = f c − 1 exactly in Q54 (f in Q23, c in Q31), then in Q37:
    // f c 2^37 = 2^37 + r with |r| < 2^30, so r is the low word, signed.
    let f = u64::from(frac | 0x0080_0000);
    let r = ((f * u64::from(c)) >> 17) as u32 as i32;
    // ln(1 + r) = r − r (r (1/2 − r (1/3 − r (1/4 − r/5)))), Q31 inside, Q37 out.
    let mut q = LN_C4 - (smul(r, LN_C5) >> 37) as i32;
    q = LN_C3 - (smul(r, q) >> 37) as i32;
    q = LN_C2 - (smul(r, q) >> 37) as i32;
    let t = (smul(r, q) >> 31) as i32;
    let ln = r - (smul(r, t) >> 37) as i32;
    (e << 48) + neg_log2_c + (smul(ln, INV_LN2_Q30) >> 19)
}

/// `a L` in Q32 for `L` in Q48 (`|L| < 2^8`) and the bits of the exponent
/// `a`, if `a ∈ [2^−8, 8)`; `None` otherwise (negative, zero, small, large,
/// subnormal or non-finite `a`).
#[inline]
fn times_exponent(l: i64, a_bits: u32) -> Option<i64> {
    let biased = a_bits >> 23; // sign bit included: a negative `a` is > 255
    if !(127 - 8..127 + 3).contains(&biased) {
        return None;
    }
    // 7 − ea for a = ma 2^(ea − 23): in 5 ..= 15.
    let sh = (127 + 7 - biased) & 31;
    let ma = (a_bits & 0x007F_FFFF) | 0x0080_0000;
    // floor(L ma / 2^32) exactly from the two halves of L (|L| < 2^56).
    let p = smul((l >> 32) as i32, ma as i32) + i64::from(umul_hi(l as u32, ma));
    // a L 2^32 = L ma 2^(ea − 39) = p 2^(ea − 7) = p / 2^sh.
    Some(p >> sh)
}

/// `2^y` for `y` in Q32: the binary exponent `n` and the significand `m`
/// in Q31 (in `[2^31, 2^32)`), `2^y ≈ 2^n · m / 2^31`.
#[inline]
fn exp2_q32(y: i64) -> (i32, u32) {
    let n = (y >> 32) as i32;
    let frac = y as u32;
    let j = (frac >> 26) as usize;
    let d = frac & 0x03FF_FFFF;
    let t = EXP2_FRAC.get(j).copied().unwrap_or(1 << 31);
    // e^x − 1 = x (1 + x (1/2 + x (1/6 + x/24))), x = d ln 2 < 2^−6 · ln 2.
    let x = umul_hi(d, LN2_Q32);
    let a = EXP_C3 + umul_hi(x, EXP_C4);
    let b = EXP_C2 + umul_hi(x, a);
    let c = umul_hi(x, b);
    let em1 = x + umul_hi(x, c);
    // 2^(j/64 + d) < 2: an approximation above 2^32 − 1 is held there.
    (n, t.saturating_add(umul_hi(t, em1)))
}

/// The `f32` nearest `2^n m / 2^31` for `m` in `[2^31, 2^32)`, rounding
/// half up: `+∞` above the range, subnormal or 0 below it.
#[inline]
fn to_f32(n: i32, m: u32) -> f32 {
    let biased = n + 127;
    if (1..255).contains(&biased) {
        // Keep 24 bits: kept in [2^23, 2^24] (2^24 after a carry, which the
        // addition moves into the exponent field).
        let kept = (m >> 8) + ((m >> 7) & 1);
        return f32::from_bits(((biased as u32 - 1) << 23) + kept);
    }
    if biased >= 255 {
        return f32::INFINITY;
    }
    // Subnormal: k 2^−149 with k = m 2^(n + 118), rounded half up.
    let drop = (-118 - n) as u32; // >= 9
    if drop > 32 {
        return 0.0;
    }
    let m = u64::from(m);
    f32::from_bits(((m + (1u64 << (drop - 1))) >> drop) as u32)
}

/// `sig(s, a) + sig(s, b) = sign(s) (|s|^a + |s|^b)` (see the module docs),
/// within `0.5 + 2^−4` ulp for `a`, `b` in `[2^−8, 8)`; by two `powf`
/// for other exponents. `sig(0) = 0`; NaN gives NaN, `±∞` gives `±∞`.
///
/// ```
/// use ptc_core::fixed_log::sig_pair_f32;
/// assert_eq!(sig_pair_f32(4.0, 0.5, 1.5), 10.0); // 2 + 8
/// assert_eq!(sig_pair_f32(-4.0, 0.5, 1.5), -10.0);
/// assert_eq!(sig_pair_f32(0.0, 0.5, 1.5), 0.0);
/// ```
// The body spells out what `powers_q31` and `signed_sum` do: through
// them (the `Powers` enum in between) the Basin window call takes 12 more
// instructions on the Cortex-M4F.
#[inline]
pub fn sig_pair_f32(s: f32, a: f32, b: f32) -> f32 {
    let bits = s.to_bits() & 0x7FFF_FFFF;
    if bits == 0 {
        return 0.0;
    }
    if bits >= 0x7F80_0000 {
        // ±∞ (|s|^a = ∞ for a > 0) or NaN: what powf gives.
        return sig(s, a) + sig(s, b);
    }
    let l = log2_q48(bits);
    let (Some(ya), Some(yb)) = (
        times_exponent(l, a.to_bits()),
        times_exponent(l, b.to_bits()),
    ) else {
        return sig(s, a) + sig(s, b);
    };
    let (na, ma) = exp2_q32(ya);
    let (nb, mb) = exp2_q32(yb);
    // Align the smaller on the larger and add the significands (the sum is
    // in [2^31, 2^33): renormalise to [2^31, 2^32), dropping one bit).
    let (n, hi, lo, gap) = if na >= nb {
        (na, ma, mb, na - nb)
    } else {
        (nb, mb, ma, nb - na)
    };
    let lo = if gap < 32 { lo >> gap } else { 0 };
    let (sum, carry) = hi.overflowing_add(lo);
    let m = if carry {
        to_f32(n + 1, (sum >> 1) | (1 << 31))
    } else {
        to_f32(n, sum)
    };
    if s < 0.0 {
        -m
    } else {
        m
    }
}

/// `(sig(s, a) + sig(s, b), |s|^a)`: [`sig_pair_f32`]'s value (the same
/// bits) and the first of the two powers it adds, rounded to `f32` once
/// from the same fixed-point significand (within `0.5 + 2^−5` ulp of the
/// exact power for `a`, `b` in `[2^−8, 8)`: the `2^−28.9` relative error of
/// the module docs and one rounding). The second power is the difference
/// `|value| − |s|^a` (for the derivative `g'(s) = (a |s|^a + b |s|^b)/|s|`
/// to within `ε` of `b |g|`), so the derivative costs one rounding more
/// than the value. Other exponents, `±∞` and NaN: [`sig_pair_f32`]'s
/// `powf` fallback, and `powf` for `|s|^a`. `s = 0` gives `(0, 0)`.
///
/// ```
/// use ptc_core::fixed_log::sig_pair_parts_f32;
/// assert_eq!(sig_pair_parts_f32(-4.0, 0.5, 1.5), (-10.0, 2.0));
/// ```
#[inline]
pub fn sig_pair_parts_f32(s: f32, a: f32, b: f32) -> (f32, f32) {
    match powers_q31(s, a, b) {
        Powers::Fixed(pa, pb) => (signed_sum(s, pa, pb), to_f32(pa.0, pa.1)),
        Powers::Zero => (0.0, 0.0),
        Powers::Fallback => (
            sig(s, a) + sig(s, b),
            <f32 as ComplexField>::powf(<f32 as ComplexField>::abs(s), a),
        ),
    }
}

/// The two powers `|s|^a`, `|s|^b` as binary exponent and Q31 significand
/// ([`exp2_q32`]), or why they are not.
enum Powers {
    /// Both powers in fixed point.
    Fixed((i32, u32), (i32, u32)),
    /// `s = ±0`: both powers are `0`.
    Zero,
    /// `s` non-finite, or an exponent outside `[2^−8, 8)`: `powf`.
    Fallback,
}

/// `|s|^a` and `|s|^b` from one fixed-point `log2|s|` (module docs).
#[inline]
fn powers_q31(s: f32, a: f32, b: f32) -> Powers {
    let bits = s.to_bits() & 0x7FFF_FFFF;
    if bits == 0 {
        return Powers::Zero;
    }
    if bits >= 0x7F80_0000 {
        // ±∞ (|s|^a = ∞ for a > 0) or NaN: what powf gives.
        return Powers::Fallback;
    }
    let l = log2_q48(bits);
    let (Some(ya), Some(yb)) = (
        times_exponent(l, a.to_bits()),
        times_exponent(l, b.to_bits()),
    ) else {
        return Powers::Fallback;
    };
    Powers::Fixed(exp2_q32(ya), exp2_q32(yb))
}

/// `sign(s) (2^na ma + 2^nb mb) / 2^31` rounded to `f32` once.
#[inline]
fn signed_sum(s: f32, (na, ma): (i32, u32), (nb, mb): (i32, u32)) -> f32 {
    // Align the smaller on the larger and add the significands (the sum is
    // in [2^31, 2^33): renormalise to [2^31, 2^32), dropping one bit).
    let (n, hi, lo, gap) = if na >= nb {
        (na, ma, mb, na - nb)
    } else {
        (nb, mb, ma, nb - na)
    };
    let lo = if gap < 32 { lo >> gap } else { 0 };
    let (sum, carry) = hi.overflowing_add(lo);
    let m = if carry {
        to_f32(n + 1, (sum >> 1) | (1 << 31))
    } else {
        to_f32(n, sum)
    };
    if s < 0.0 {
        -m
    } else {
        m
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::indexing_slicing)]
mod tests {
    // The crate is no_std unless its `std` feature is on (as it is when the
    // whole workspace is built: feature unification).
    #[cfg(not(feature = "std"))]
    extern crate std;
    use super::*;
    use std::eprintln;

    /// The tables against their definitions, recomputed in f64 (`log2` and
    /// `exp2` of f64 are within 1 ulp, i.e. `2^−52` here: far below one unit
    /// of Q48 or Q31).
    #[test]
    fn tables_match_their_definitions() {
        for j in 0..64 {
            let c = (2f64.powi(31) / (1.0 + (j as f64 + 0.5) / 64.0)).round();
            assert_eq!(u64::from(RECIP[j]), c as u64, "c_{j}");
            let nl = -(c / 2f64.powi(31)).log2() * 2f64.powi(48);
            assert!(
                (NEG_LOG2_RECIP[j] as f64 - nl).abs() <= 0.5 + 1e-3,
                "log c_{j}"
            );
            let e = (j as f64 / 64.0).exp2() * 2f64.powi(31);
            assert!(
                (f64::from(EXP2_FRAC[j]) - e).abs() <= 0.5 + 1e-6,
                "2^({j}/64)"
            );
        }
        assert_eq!(
            INV_LN2_Q30,
            (2f64.powi(30) / core::f64::consts::LN_2).round() as i32
        );
        assert_eq!(
            LN2_Q32,
            (2f64.powi(32) * core::f64::consts::LN_2).round() as u32
        );
    }

    /// `|got − want|` in ulps of `want` rounded to f32 (`want` exact in f64
    /// to about 1e-16 relative, far below the f32 ulp of `2^−24`).
    fn ulp_error(got: f32, want: f64) -> f64 {
        let w = want as f32;
        if !w.is_finite() {
            return if got == w { 0.0 } else { f64::INFINITY };
        }
        let ulp = if w.abs() < f32::MIN_POSITIVE {
            f64::from(f32::from_bits(1))
        } else {
            let b = w.abs().to_bits() & 0x7F80_0000;
            f64::from(f32::from_bits(b)) * f64::from(f32::EPSILON)
        };
        (f64::from(got) - want).abs() / ulp
    }

    /// Every binade of `s` (normal and subnormal, both signs, 64 significands
    /// per binade), exponent pairs over `[2^−8, 8)` and Ex:Basin1's: within
    /// the derived `0.5 + 2^−4` ulp of the f64 value of `|s|^a + |s|^b`.
    #[test]
    fn sig_pair_f32_is_within_half_an_ulp_and_a_bit() {
        let pairs: [(f32, f32); 8] = [
            (0.863_636_4, 1.166_666_7),
            (0.909_090_9, 1.105_263_2),
            (0.95, 1.05),
            (0.05, 2.3),
            (0.5, 1.0),
            (1.0, 1.0),
            (0.003_906_25, 7.99),
            (0.333_333_34, 3.0),
        ];
        let mut worst = 0.0f64;
        for &(a, b) in &pairs {
            for bits in (1u32..0x7F80_0000).step_by(0x1_0000 + 7) {
                let s = f32::from_bits(bits);
                let m = f64::from(s);
                let want = m.powf(f64::from(a)) + m.powf(f64::from(b));
                for sign in [1.0f32, -1.0] {
                    let got = sig_pair_f32(sign * s, a, b);
                    let err = ulp_error(got * sign, want);
                    assert!(
                        err <= 0.5 + 1.0 / 16.0,
                        "s = {:e}, ({a}, {b}): {got:e} vs {want:e}, {err} ulp",
                        sign * s
                    );
                    worst = worst.max(err);
                }
            }
        }
        eprintln!("sig_pair_f32: worst {worst:.4} ulp");
    }

    /// `sig_pair_parts_f32`: its value has the bits of `sig_pair_f32`, and
    /// its power `|s|^a` is within the derived `0.5 + 2^−5` ulp of the f64
    /// `powf` (one rounding of a significand within `2^−28.9` relative), in
    /// every binade of `s`, both signs, for the exponent pairs above; the
    /// edges (zero, ±∞, NaN, exponents outside the range) as `powf`.
    #[test]
    fn sig_pair_parts_f32_matches_its_value_and_powf() {
        let pairs: [(f32, f32); 5] = [
            (0.863_636_4, 1.166_666_7),
            (0.909_090_9, 1.105_263_2),
            (0.95, 1.05),
            (0.05, 2.3),
            (0.003_906_25, 7.99),
        ];
        let mut worst = 0.0f64;
        for &(a, b) in &pairs {
            for bits in (1u32..0x7F80_0000).step_by(0x1_0000 + 7) {
                let s = f32::from_bits(bits);
                for sign in [1.0f32, -1.0] {
                    let (g, pa) = sig_pair_parts_f32(sign * s, a, b);
                    assert_eq!(g.to_bits(), sig_pair_f32(sign * s, a, b).to_bits());
                    let want = f64::from(s).powf(f64::from(a));
                    let err = ulp_error(pa, want);
                    assert!(
                        err <= 0.5 + 1.0 / 32.0,
                        "s = {:e}, a = {a}: {pa:e} vs {want:e}, {err} ulp",
                        sign * s
                    );
                    worst = worst.max(err);
                }
            }
        }
        eprintln!("sig_pair_parts_f32: worst power {worst:.4} ulp");
        assert_eq!(sig_pair_parts_f32(0.0, 0.9, 1.1), (0.0, 0.0));
        assert_eq!(
            sig_pair_parts_f32(f32::INFINITY, 0.9, 1.1),
            (f32::INFINITY, f32::INFINITY)
        );
        let (g, p) = sig_pair_parts_f32(f32::NAN, 0.9, 1.1);
        assert!(g.is_nan() && p.is_nan());
        let (g, p) = sig_pair_parts_f32(3.0, 9.0, 0.5);
        assert_eq!((g, p), (sig(3.0, 9.0) + sig(3.0, 0.5), 3f32.powf(9.0)));
    }

    /// Zero, NaN, ±∞, and exponents outside the fixed-point range (then
    /// `powf`): as `sig(s, a) + sig(s, b)`.
    #[test]
    fn sig_pair_f32_edges_are_those_of_sig() {
        assert_eq!(sig_pair_f32(0.0, 0.9, 1.1).to_bits(), 0.0f32.to_bits());
        assert_eq!(sig_pair_f32(-0.0, 0.9, 1.1).to_bits(), 0.0f32.to_bits());
        assert!(sig_pair_f32(f32::NAN, 0.9, 1.1).is_nan());
        assert_eq!(sig_pair_f32(f32::INFINITY, 0.9, 1.1), f32::INFINITY);
        assert_eq!(sig_pair_f32(f32::NEG_INFINITY, 0.9, 1.1), f32::NEG_INFINITY);
        // MAX + √MAX rounds to MAX; MAX + MAX overflows.
        assert_eq!(sig_pair_f32(f32::MAX, 1.0, 0.5), f32::MAX);
        assert_eq!(sig_pair_f32(f32::MAX, 1.0, 1.0), f32::INFINITY);
        assert_eq!(sig_pair_f32(-f32::MAX, 1.5, 1.0), f32::NEG_INFINITY);
        assert!(sig_pair_f32(1e30, 1.0, 0.5).is_finite());
        for (s, a, b) in [
            (3.0f32, 9.0f32, 0.5f32),
            (0.7, -1.0, 2.0),
            (2.0, 0.0, 1.0),
            (5.0, 1e-3, 1.0),
        ] {
            assert_eq!(
                sig_pair_f32(s, a, b),
                sig(s, a) + sig(s, b),
                "({s}, {a}, {b})"
            );
        }
        // The smallest subnormal and its powers near the bottom of the range.
        let tiny = f32::from_bits(1);
        let want = f64::from(tiny).powf(1.0) + f64::from(tiny).powf(1.0);
        assert!(ulp_error(sig_pair_f32(tiny, 1.0, 1.0), want) <= 0.5);
        assert_eq!(sig_pair_f32(tiny, 2.0, 3.0), 0.0);
    }
}

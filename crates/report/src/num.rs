//! Fast number text for the large CSV tables, byte for byte what `format!("{:e}")` and
//! `format!("{}")` write: a 100,000-node model's 50 mode shapes are 30 million numbers, and
//! `core::fmt` (Grisu with its Dragon fallback, through the formatting machinery) spent most
//! of the writing time on them.
//!
//! The digits come from `zmij` (Schubfach, R. Giulietti, "The Schubfach way to render
//! doubles", 2020): the shortest decimal that reads back to the same `f64`, the closest one
//! when several are as short. Rust's `{:e}` prints the same shortest, closest digits
//! (`core::num::flt2dec::strategy::{grisu, dragon}::format_shortest`, Steele & White /
//! Loitsch "Printing floating-point numbers quickly and accurately", PLDI 2010), so only the
//! layout differs: `{:e}` is `[-]d[.ddd]e<exp>` with a plain exponent (`1.5e-5`, `-2e0`,
//! `0e0`, `-0e0`). The two differ only where two shortest decimals are exactly as close
//! (`1394865425023536.25`: zmij `…536.2`, Rust `…536.3`). The midpoint of two adjacent
//! decimals of n ≤ 17 digits has at most n + 2 significant digits, so such a tie needs a
//! value whose exact decimal expansion is at most 19 digits long ([`short_exact`]); those
//! few (0.5, 1.25, ...) are left to `core::fmt`. The tests compare both on random bit
//! patterns.

/// Append `x` as `format!("{x:e}")` would (`NaN`, `inf` too: the writers refuse them,
/// [`crate::finite`]).
pub fn push_exp(out: &mut Vec<u8>, x: f64) {
    if !x.is_finite() || short_exact(x) {
        use std::io::Write;
        // writing into a Vec cannot fail
        let _ = write!(out, "{x:e}");
        return;
    }
    let mut buf = zmij::Buffer::new();
    let s = buf.format_finite(x).as_bytes();
    // zmij's scientific layout (exponents outside -5..=15) is `{:e}`'s but for the sign of
    // a positive exponent: `1.25e+20` for `1.25e20`; the mantissa is the shortest digits
    // without trailing zeros in both
    if let Some(k) = s.iter().rposition(|&c| c == b'e') {
        out.extend_from_slice(&s[..=k]);
        let exp = &s[k + 1..];
        out.extend_from_slice(exp.strip_prefix(b"+").unwrap_or(exp));
        return;
    }
    let (neg, s) = match s.split_first() {
        Some((b'-', rest)) => (true, rest),
        _ => (false, s),
    };
    // mantissa digits (the point dropped) and the exponent of zmij's text
    let (mant, e10) = match s.iter().position(|&c| c == b'e' || c == b'E') {
        Some(k) => (&s[..k], parse_exp(&s[k + 1..])),
        None => (s, 0),
    };
    let mut digits = [0u8; 40];
    let mut nd = 0;
    let mut point = None;
    for &c in mant {
        if c == b'.' {
            point = Some(nd);
        } else if nd < digits.len() {
            digits[nd] = c;
            nd += 1;
        }
    }
    let point = point.unwrap_or(nd) as i32;
    if neg {
        out.push(b'-');
    }
    let lead = digits[..nd].iter().take_while(|&&c| c == b'0').count();
    if lead == nd {
        out.extend_from_slice(b"0e0");
        return;
    }
    let mut end = nd;
    while digits[end - 1] == b'0' {
        end -= 1;
    }
    let sig = &digits[lead..end];
    // value = 0.d1d2... × 10^(point - lead) × 10^e10 = d1.d2... × 10^(point - lead - 1 + e10)
    let exp = point - lead as i32 - 1 + e10;
    out.push(sig[0]);
    if sig.len() > 1 {
        out.push(b'.');
        out.extend_from_slice(&sig[1..]);
    }
    out.push(b'e');
    push_int(out, exp as i64);
}

/// Whether the exact decimal value of `x` (non-zero) has at most 19 significant digits.
/// `x = ±m·2^e` with `m` odd: for `e < 0` it is `m·5^-e / 10^-e`, whose significant digits
/// are those of `m·5^-e` (odd, so without trailing zeros); for `e ≥ 0` it is the integer
/// `m·2^e` without its `min(e, v5(m))` trailing decimal zeros.
fn short_exact(x: f64) -> bool {
    const LIMIT: u128 = 10_000_000_000_000_000_000; // 10^19
    let bits = x.to_bits();
    let raw_exp = ((bits >> 52) & 0x7ff) as i32;
    let frac = bits & ((1u64 << 52) - 1);
    let (mut m, mut e) = if raw_exp == 0 {
        (frac, -1074)
    } else {
        (frac | (1u64 << 52), raw_exp - 1075)
    };
    if m == 0 {
        return false; // zero: "0e0" either way
    }
    let tz = m.trailing_zeros();
    m >>= tz;
    e += tz as i32;
    if e < -27 {
        return false; // m·5^-e ≥ 5^28 > 10^19
    }
    let mut m = u128::from(m);
    if e < 0 {
        for _ in 0..-e {
            m *= 5;
            if m >= LIMIT {
                return false;
            }
        }
        true
    } else {
        let mut e = e as u32;
        while e > 0 && m % 5 == 0 {
            m /= 5; // a factor 10 = 5·2 of trailing zero dropped
            e -= 1;
        }
        e < 64 && (m << e) < LIMIT
    }
}

fn parse_exp(s: &[u8]) -> i32 {
    let (neg, d) = match s.split_first() {
        Some((b'-', rest)) => (true, rest),
        Some((b'+', rest)) => (false, rest),
        _ => (false, s),
    };
    let v = d
        .iter()
        .fold(0i32, |a, &c| a * 10 + i32::from(c.wrapping_sub(b'0')));
    if neg {
        -v
    } else {
        v
    }
}

/// Append `x` as `format!("{x:.1}")` would (the drawings' coordinates: a mode-shape SVG of a
/// 100,000-node model has two million). `{:.1}` is the exact binary value rounded to one
/// decimal, a tie to the even digit (`core::num::flt2dec::strategy::dragon::format_exact`);
/// for `|x| < 2^52` that is integer arithmetic: `x = m·2^e`, `10x = 10m·2^e`, rounded
/// by its remainder against half of `2^-e`. Larger or non-finite values go to `core::fmt`.
pub fn push_fixed1(out: &mut String, x: f64) {
    use std::fmt::Write;
    if !x.is_finite() || x.abs() >= 4.5e15 {
        let _ = write!(out, "{x:.1}");
        return;
    }
    let bits = x.to_bits();
    let raw_exp = ((bits >> 52) & 0x7ff) as i32;
    let frac = bits & ((1u64 << 52) - 1);
    let (m, e) = if raw_exp == 0 {
        (frac, -1074)
    } else {
        (frac | (1u64 << 52), raw_exp - 1075)
    };
    let ten_m = u128::from(m) * 10;
    let tenths: u128 = if e >= 0 {
        ten_m << e // |x| < 2^52: e ≤ 0 in fact
    } else if -e >= 120 {
        0 // 10m < 2^57: far below half a tenth
    } else {
        let sh = -e as u32;
        let q = ten_m >> sh;
        let r = ten_m & ((1u128 << sh) - 1);
        let half = 1u128 << (sh - 1);
        if r > half || (r == half && q % 2 == 1) {
            q + 1
        } else {
            q
        }
    };
    if x.is_sign_negative() {
        out.push('-');
    }
    let mut b = itoa::Buffer::new();
    out.push_str(b.format(tenths / 10));
    out.push('.');
    out.push(char::from(b'0' + (tenths % 10) as u8));
}

/// Append an integer as `format!("{v}")` would.
pub fn push_int(out: &mut Vec<u8>, v: impl itoa::Integer) {
    let mut b = itoa::Buffer::new();
    out.extend_from_slice(b.format(v).as_bytes());
}

#[cfg(test)]
mod tests {
    use super::*;

    fn exp(x: f64) -> String {
        let mut v = Vec::new();
        push_exp(&mut v, x);
        String::from_utf8(v).unwrap()
    }

    #[test]
    fn special_values_match_core_fmt() {
        for x in [
            0.0,
            -0.0,
            1.0,
            -1.0,
            10.0,
            0.1,
            1.5e-5,
            123456.0,
            1e21,
            1e-7,
            5e-324,
            -5e-324,
            f64::MAX,
            f64::MIN_POSITIVE,
            f64::from_bits(0x000f_ffff_ffff_ffff),
            9007199254740993.0,
            0.3,
            1.0 / 3.0,
            1e15,
            1e16,
            f64::from_bits(0x4313_d27d_a8ac_08c1),
            123e300,
        ] {
            assert_eq!(exp(x), format!("{x:e}"), "{x:?}");
        }
    }

    #[test]
    fn random_bit_patterns_match_core_fmt() {
        // xorshift64* (Vigna 2016): deterministic bit patterns over the whole f64 range
        let mut s = 0x9E37_79B9_7F4A_7C15u64;
        let mut n = 0;
        while n < 300_000 {
            s ^= s >> 12;
            s ^= s << 25;
            s ^= s >> 27;
            let x = f64::from_bits(s.wrapping_mul(0x2545_F491_4F6C_DD1D));
            if !x.is_finite() {
                continue;
            }
            assert_eq!(exp(x), format!("{x:e}"), "{:#x}", x.to_bits());
            // and values of the size the tables hold
            let y = (x.to_bits() % 1_000_000_007) as f64 * 1e-9 - 0.5;
            assert_eq!(exp(y), format!("{y:e}"), "{y:?}");
            // the range of ties, densely
            let z = f64::from_bits(0x4300_0000_0000_0000 | (s & 0x001f_ffff_ffff_ffff));
            assert_eq!(exp(z), format!("{z:e}"), "{z:?}");
            n += 1;
        }
    }

    #[test]
    fn short_expansions_are_found() {
        assert!(short_exact(0.5) && short_exact(1.25) && short_exact(3.0));
        assert!(short_exact(f64::from_bits(0x4313_d27d_a8ac_08c1)) && short_exact(1e18));
        assert!(!short_exact(0.1) && !short_exact(1.0 / 3.0) && !short_exact(1e30));
        assert!(!short_exact(0.0) && !short_exact(5e-324));
    }

    #[test]
    fn one_decimal_matches_core_fmt() {
        let mut s = 0x2545_F491_4F6C_DD1Du64;
        for k in 0..400_000u64 {
            s ^= s >> 12;
            s ^= s << 25;
            s ^= s >> 27;
            let r = s.wrapping_mul(0x9E37_79B9_7F4A_7C15);
            // drawing coordinates, exact ties (k/20), tiny and huge values, random bits
            let xs = [
                (r % 4_000_000) as f64 * 0.013 - 20_000.0,
                (k as f64) / 20.0 - 5000.0,
                f64::from_bits(r),
                (r % 1000) as f64 * 1e-7 - 5e-5,
            ];
            for x in xs {
                let mut o = String::new();
                push_fixed1(&mut o, x);
                assert_eq!(o, format!("{x:.1}"), "{:#x}", x.to_bits());
            }
        }
        for x in [
            0.0,
            -0.0,
            0.05,
            0.15,
            0.25,
            -0.25,
            4.5e15,
            1e300,
            f64::NAN,
            -f64::INFINITY,
        ] {
            let mut o = String::new();
            push_fixed1(&mut o, x);
            assert_eq!(o, format!("{x:.1}"), "{x:?}");
        }
    }

    #[test]
    fn integers_match_core_fmt() {
        let mut v = Vec::new();
        push_int(&mut v, 0u32);
        v.push(b',');
        push_int(&mut v, -17i64);
        v.push(b',');
        push_int(&mut v, usize::MAX);
        assert_eq!(
            String::from_utf8(v).unwrap(),
            format!("0,-17,{}", usize::MAX)
        );
    }
}

//! A short, stable name for a text's contents: what tells two presets or two models apart when
//! shards must prove they ran the same sweep. Not a cryptographic hash (collisions can be
//! forged); it only has to change when the text does, on every platform and build.

/// A 64-bit FNV-1a hash of `text`, as 16 lowercase hex digits.
///
/// ```
/// use anfis_osl::base::fingerprint;
///
/// assert_eq!(fingerprint(""), "cbf29ce484222325");
/// assert_ne!(fingerprint("(noise: (zeta: 1.0))"), fingerprint("(noise: (zeta: 3.0))"));
/// ```
pub fn fingerprint(text: &str) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in text.bytes() {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    format!("{h:016x}")
}

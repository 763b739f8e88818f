//! A panel title cut to its room by rule, not at the border: the title is parts joined by
//! ` · ` (`plume · builtin:default.ron · infotaxis · seed 7`), the last part holds the
//! numbers and is never cut. Names go first: file names lose their folder, `builtin:` and
//! `.ron` (`default`, an edit's `*1` kept), then the middle parts are cut with `…`, longest
//! first, then the first part (the panel's name) goes; only then is the last part cut.

const SEP: &str = " · ";

fn width(parts: &[String]) -> usize {
    let chars: usize = parts.iter().map(|p| p.chars().count()).sum();
    chars + SEP.chars().count() * parts.len().saturating_sub(1)
}

/// A file name's stem: `builtin:default.ron*1` -> `default*1`, `presets/x.ron` -> `x`.
fn stem(part: &str) -> String {
    let (name, edit) = match part.find(".ron*") {
        Some(i) => (&part[..i + 4], &part[i + 4..]),
        None => (part, ""),
    };
    let name = name.strip_prefix("builtin:").unwrap_or(name);
    let name = name.rsplit('/').next().unwrap_or(name);
    let name = name.strip_suffix(".ron").unwrap_or(name);
    if name.is_empty() {
        return part.to_string();
    }
    format!("{name}{edit}")
}

/// `part` cut to `n` characters, the last of them `…` (also the statistics table's cells).
pub(super) fn cut(part: &str, n: usize) -> String {
    if part.chars().count() <= n {
        return part.to_string();
    }
    if n == 0 {
        return String::new();
    }
    let mut s: String = part.chars().take(n.saturating_sub(1)).collect();
    s.push('…');
    s
}

/// Whether a part holds numbers that are never cut: the last part and a `seed N`.
fn kept(part: &str, last: bool) -> bool {
    last || part.starts_with("seed ")
}

/// `title` in at most `room` characters, shortened by the rule above.
pub fn fit(title: &str, room: usize) -> String {
    let mut parts: Vec<String> = title.split(SEP).map(str::to_string).collect();
    if width(&parts) <= room || parts.len() < 2 {
        return cut(title, room);
    }
    let n = parts.len();
    for (i, p) in parts.iter_mut().enumerate().skip(1) {
        let file = p.contains(".ron") || p.starts_with("builtin:") || p.contains('/');
        if file && !kept(p, i + 1 == n) {
            *p = stem(p);
        }
    }
    if width(&parts) <= room {
        return parts.join(SEP);
    }
    parts.remove(0);
    // Then the names, longest first, down to two characters (`d…`).
    let last = parts.len() - 1;
    while width(&parts) > room {
        let longest = (0..parts.len())
            .filter(|&i| !kept(&parts[i], i == last) && parts[i].chars().count() > 2)
            .max_by_key(|&i| (parts[i].chars().count(), std::cmp::Reverse(i)));
        let Some(i) = longest else { break };
        let k = parts[i].chars().count();
        parts[i] = cut(&parts[i], k - 1);
    }
    if width(&parts) > room {
        let l = parts.len() - 1;
        let mut i = 0;
        parts.retain(|p| {
            i += 1;
            kept(p, i - 1 == l)
        });
    }
    cut(&parts.join(SEP), room)
}

#[cfg(test)]
mod tests {
    use super::fit;

    const BIG: &str = "plume · builtin:default.ron · infotaxis · seed 9223372036854775807";

    #[test]
    fn a_title_that_fits_is_kept() {
        let t = "plume · builtin:default.ron · anfis · seed 1";
        assert_eq!(fit(t, 44), t);
    }

    #[test]
    fn the_preset_loses_builtin_and_ron_first() {
        assert_eq!(
            fit("plume · builtin:default.ron · infotaxis · seed 12", 44),
            "plume · default · infotaxis · seed 12"
        );
        assert_eq!(
            fit("plume · presets/default.ron*2 · bayes · seed 3", 34),
            "plume · default*2 · bayes · seed 3"
        );
    }

    #[test]
    fn then_the_panel_name_goes_then_the_names_are_cut() {
        assert_eq!(
            fit(BIG, 50),
            "default · infotaxis · seed 9223372036854775807"
        );
        assert_eq!(fit(BIG, 44), "default · infota… · seed 9223372036854775807");
    }

    #[test]
    fn the_seed_is_kept_whole_at_every_room() {
        for room in 24..70 {
            let t = fit(BIG, room);
            assert!(t.chars().count() <= room, "{room}: {t}");
            assert!(t.ends_with("seed 9223372036854775807"), "{room}: {t}");
        }
        assert_eq!(fit(BIG, 10), "seed 9223…");
    }

    #[test]
    fn a_seed_before_the_last_part_is_kept_too() {
        let t = "plume · builtin:default.ron · seed 12 · t 103.4 s";
        assert_eq!(fit(t, 40), "plume · default · seed 12 · t 103.4 s");
        assert_eq!(fit(t, 30), "default · seed 12 · t 103.4 s");
        assert_eq!(fit(t, 25), "de… · seed 12 · t 103.4 s");
        assert_eq!(fit(t, 24), "d… · seed 12 · t 103.4 s");
        assert_eq!(fit(t, 21), "seed 12 · t 103.4 s");
    }
}

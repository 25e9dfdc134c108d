//! Editing a controller file in place (`evobiped ctl`): a tail key set, the velocity terms
//! rotated between the world and the heading frame, switched-off terms switched on. Each edit
//! changes only the text it concerns (the expression tokens of the nodes it rewrites, the value
//! of the key it sets) and keeps the rest of the file byte for byte: comments, layout, number
//! spellings. The infix comment above an edited network is left as it was (it is for reading
//! only; `tune` rewrites it). Every edit's result is parsed again, so an edit never writes a
//! file that does not read back.

use crate::ctl::{parse_ctl, Controller, CtlError};
use gp_core::sexpr::parse_with;
use gp_core::{Func, NodeKind, Tree};
use std::ops::Range;

/// Why an edit failed.
#[derive(Debug, thiserror::Error)]
pub enum EditError {
    /// The file, before or after the edit, is not a controller file.
    #[error(transparent)]
    Ctl(#[from] CtlError),
    /// The edit itself is malformed.
    #[error("{origin}: {reason}")]
    Bad {
        /// The file.
        origin: String,
        /// What is wrong.
        reason: String,
    },
}

/// A controller file's text, parsed: the unit every edit works on.
#[derive(Clone, Debug)]
pub struct CtlDoc {
    bom: bool,
    text: String,
    ctl: Controller,
    sensor_names: Vec<String>,
}

/// The frame the centre-of-mass velocity terms are written in (`ctl rotate`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Frame {
    /// `dgx`, `dgy` as the sensors give them.
    World,
    /// Rotated into the pelvis heading: forward `dgx cos r1z + dgy sin r1z`, sideways
    /// `dgy cos r1z - dgx sin r1z`.
    Heading,
}

/// The heading-frame forward and sideways velocities, as `tune_reference.sh` writes them.
const FORWARD: &str = "(+ (* dgx (cos r1z)) (* dgy (sin r1z)))";
const SIDEWAYS: &str = "(- (* dgy (cos r1z)) (* dgx (sin r1z)))";

impl CtlDoc {
    /// Parse `text` (from `origin`) against the walker's sensor names.
    pub fn parse(
        text: &str,
        origin: &str,
        sensor_names: &[String],
        oscillators: usize,
    ) -> Result<CtlDoc, EditError> {
        let bom = text.starts_with('\u{feff}');
        let body = text.strip_prefix('\u{feff}').unwrap_or(text);
        if body.contains('\r') && !body.contains('\n') {
            return Err(EditError::Bad {
                origin: origin.into(),
                reason: "carriage-return-only line ends: convert the file to \\n line ends first"
                    .into(),
            });
        }
        let ctl = parse_ctl(body, origin, sensor_names, oscillators)?;
        Ok(CtlDoc {
            bom,
            text: body.to_string(),
            ctl,
            sensor_names: sensor_names.to_vec(),
        })
    }

    /// The file's text (with the edits made).
    pub fn text(&self) -> String {
        let bom = if self.bom { "\u{feff}" } else { "" };
        format!("{bom}{}", self.text)
    }

    /// The parsed controller.
    pub fn controller(&self) -> &Controller {
        &self.ctl
    }

    /// Replace the text and parse it again.
    fn reparse(&mut self, text: String) -> Result<(), EditError> {
        let ctl = parse_ctl(
            &text,
            &self.ctl.origin,
            &self.sensor_names,
            self.ctl.networks.len(),
        )?;
        self.text = text;
        self.ctl = ctl;
        Ok(())
    }

    fn bad(&self, reason: String) -> EditError {
        EditError::Bad {
            origin: self.ctl.origin.clone(),
            reason,
        }
    }

    /// Set the tail key at a dotted path (`initial.forward_speed`,
    /// `neural.oscillators.8.u0`: array elements by index) to `value`, a TOML value as written
    /// (`1.2`, `true`, `{ gain = 1.0 }`). The rest of the tail keeps its text; a missing key
    /// (or table) is added. The result must be a valid tail (known keys, right types).
    pub fn set(&mut self, path: &str, value: &str) -> Result<(), EditError> {
        let new: toml_edit::Value = value
            .trim()
            .parse()
            .map_err(|e| self.bad(format!("{path} = {value}: not a TOML value: {e}")))?;
        let (head, tail) = match &self.ctl.tail {
            Some(_) => {
                let start = self.tail_offset();
                (
                    self.text[..start].to_string(),
                    self.text[start..].to_string(),
                )
            }
            None => {
                let sep = if self.text.ends_with('\n') {
                    "\n"
                } else {
                    "\n\n"
                };
                (format!("{}{sep}", self.text), String::new())
            }
        };
        let mut doc: toml_edit::DocumentMut = tail
            .parse()
            .map_err(|e| self.bad(format!("parameter tail: {e}")))?;
        let parts: Vec<&str> = path.split('.').collect();
        if parts.len() < 2 || parts.iter().any(|p| p.is_empty()) {
            return Err(self.bad(format!(
                "{path}: expected TABLE.KEY (e.g. initial.forward_speed)"
            )));
        }
        place_in_table(doc.as_table_mut(), false, &parts, new)
            .map_err(|reason| self.bad(format!("{path}: {reason}")))?;
        let text = format!("{head}{doc}");
        self.reparse(text)
    }

    /// Byte offset of the tail in the text.
    fn tail_offset(&self) -> usize {
        let first = self.ctl.tail.as_ref().map_or(0, |t| t.first_line());
        self.text
            .split('\n')
            .take(first.saturating_sub(1))
            .map(|l| l.len() + 1)
            .sum()
    }

    /// Rewrite the centre-of-mass velocity terms into `to`: world -> heading replaces each
    /// `(* X dgx)` (`X` a leaf) by `(* X FORWARD)` and `(* X dgy)` by `(* X SIDEWAYS)`;
    /// heading -> world replaces each `FORWARD` by `dgx` and `SIDEWAYS` by `dgy`. The two are
    /// exact inverses on files whose velocity terms all have that shape. Returns how many terms
    /// were rewritten.
    pub fn rotate(&mut self, to: Frame) -> Result<usize, EditError> {
        let var = |name: &str| self.sensor_names.iter().position(|s| s == name);
        let (Some(dgx), Some(dgy)) = (var("dgx"), var("dgy")) else {
            return Err(self.bad("the walker has no sensors dgx, dgy".into()));
        };
        let forward = self.pattern(FORWARD)?;
        let sideways = self.pattern(SIDEWAYS)?;
        self.rewrite(|tree, i| match to {
            Frame::World => {
                let sub = &tree.nodes()[tree.subtree(i)];
                let same = |p: &Tree| {
                    p.len() == sub.len()
                        && p.nodes()
                            .iter()
                            .zip(sub)
                            .all(|(a, b)| a.kind.bit_eq(b.kind))
                };
                if same(&forward) {
                    Some((i, "dgx".to_string()))
                } else if same(&sideways) {
                    Some((i, "dgy".to_string()))
                } else {
                    None
                }
            }
            Frame::Heading => {
                let (a, b) = product(tree, i)?;
                if !tree.nodes()[a].kind.is_leaf() {
                    return None;
                }
                match tree.nodes()[b].kind {
                    NodeKind::Var(v) if v as usize == dgx => Some((b, FORWARD.to_string())),
                    NodeKind::Var(v) if v as usize == dgy => Some((b, SIDEWAYS.to_string())),
                    _ => None,
                }
            }
        })
    }

    /// Switch on the switched-off terms `(* 0 V)` (`V` one of `vars`): their constant becomes
    /// `value` as written, negated where the zero is `-0.0` (a mirror network's opposite
    /// sign, which `tune --tie` keeps). Returns how many terms were switched on.
    pub fn switch_on(&mut self, vars: &[String], value: &str) -> Result<usize, EditError> {
        let v: f64 = value
            .trim()
            .parse()
            .map_err(|_| self.bad(format!("--value {value}: not a number")))?;
        if !(v.is_finite() && v != 0.0) {
            return Err(self.bad(format!("--value {value}: must be finite and non-zero")));
        }
        let mut ids = Vec::new();
        for name in vars {
            match self.sensor_names.iter().position(|s| s == name) {
                Some(i) => ids.push(i),
                None => return Err(self.bad(format!("`{name}` is not a sensor name"))),
            }
        }
        let value = value.trim().to_string();
        self.rewrite(|tree, i| {
            let (a, b) = product(tree, i)?;
            match (tree.nodes()[a].kind, tree.nodes()[b].kind) {
                (NodeKind::Const(c), NodeKind::Var(x))
                    if c == 0.0 && ids.contains(&(x as usize)) =>
                {
                    let minus = if c.is_sign_negative() { "-" } else { "" };
                    Some((a, format!("{minus}{value}")))
                }
                _ => None,
            }
        })
    }

    fn pattern(&self, src: &str) -> Result<Tree, EditError> {
        parse_with(src, &self.ctl.prims, &Default::default())
            .map_err(|e| self.bad(format!("pattern {src}: {e}")))
    }

    /// Visit every node of every network in prefix order; `at(tree, i)` may return a node
    /// (`i` or one below it) and the text to put in place of that node's subtree. The
    /// subtree of a rewritten node is not visited further.
    fn rewrite(
        &mut self,
        at: impl Fn(&Tree, usize) -> Option<(usize, String)>,
    ) -> Result<usize, EditError> {
        let mut edits: Vec<(Range<usize>, String)> = Vec::new();
        for (k, tree) in self.ctl.networks.iter().enumerate() {
            let span = self.ctl.spans[k].clone();
            let ranges = node_ranges(&self.text[span.clone()], span.start);
            if ranges.len() != tree.len() {
                return Err(self.bad(format!("network f{}: cannot map its text", 2 * k)));
            }
            let mut i = 0;
            while i < tree.len() {
                match at(tree, i) {
                    Some((node, text)) => {
                        edits.push((ranges[node].clone(), text));
                        i = tree.subtree(i).end;
                    }
                    None => i += 1,
                }
            }
        }
        let n = edits.len();
        let mut text = self.text.clone();
        for (range, with) in edits.into_iter().rev() {
            text.replace_range(range, &with);
        }
        self.reparse(text)?;
        Ok(n)
    }
}

/// Set the value at `parts` below the table `t` (inline or not), adding missing keys and
/// tables; a replaced value keeps its spacing and comment.
fn place_in_table(
    t: &mut dyn toml_edit::TableLike,
    inline: bool,
    parts: &[&str],
    new: toml_edit::Value,
) -> Result<(), String> {
    let (key, rest) = parts.split_first().expect("a non-empty path");
    if rest.is_empty() {
        let old = t
            .get(key)
            .and_then(|i| i.as_value())
            .map(|v| v.decor().clone());
        let mut new = new;
        if let Some(d) = old {
            *new.decor_mut() = d;
        }
        t.insert(key, toml_edit::Item::Value(new));
        return Ok(());
    }
    if t.get(key).is_none() {
        let empty = match inline {
            true => toml_edit::Item::Value(toml_edit::InlineTable::new().into()),
            false => toml_edit::Item::Table(toml_edit::Table::new()),
        };
        t.insert(key, empty);
    }
    match t.get_mut(key).expect("present") {
        toml_edit::Item::Table(sub) => place_in_table(sub, false, rest, new),
        toml_edit::Item::ArrayOfTables(a) => {
            let i = index(rest[0])?;
            let len = a.len();
            let elem = a.get_mut(i).ok_or(format!("no element {i} (of {len})"))?;
            match rest.len() {
                1 => Err(format!("element {i} is a table, not a value")),
                _ => place_in_table(elem, false, &rest[1..], new),
            }
        }
        toml_edit::Item::Value(v) => place_in_value(v, rest, new),
        toml_edit::Item::None => Err(format!("`{key}` is empty")),
    }
}

/// Set the value at `parts` below the value `v` (an inline table or an array).
fn place_in_value(
    v: &mut toml_edit::Value,
    parts: &[&str],
    new: toml_edit::Value,
) -> Result<(), String> {
    match v {
        toml_edit::Value::InlineTable(t) => place_in_table(t, true, parts, new),
        toml_edit::Value::Array(a) => {
            let i = index(parts[0])?;
            let len = a.len();
            let elem = a.get_mut(i).ok_or(format!("no element {i} (of {len})"))?;
            if parts.len() == 1 {
                let mut new = new;
                *new.decor_mut() = elem.decor().clone();
                *elem = new;
                Ok(())
            } else {
                place_in_value(elem, &parts[1..], new)
            }
        }
        _ => Err(format!("`{}` is inside a {}", parts[0], v.type_name())),
    }
}

fn index(part: &str) -> Result<usize, String> {
    part.parse()
        .map_err(|_| format!("`{part}`: an array element needs an index"))
}

/// The children of node `i` if it is a product `(* a b)`.
fn product(tree: &Tree, i: usize) -> Option<(usize, usize)> {
    if !matches!(tree.nodes()[i].kind, NodeKind::Func(Func::Mul)) {
        return None;
    }
    let mut c = tree.children(i);
    Some((c.next()?, c.next()?))
}

/// The byte range (offset by `base`) of each node of the s-expression `src`, in prefix order:
/// a leaf's token, or a function's text from its `(` to the matching `)`. `#` comments are
/// skipped.
fn node_ranges(src: &str, base: usize) -> Vec<Range<usize>> {
    let mut out: Vec<Range<usize>> = Vec::new();
    let mut open: Vec<(usize, Option<usize>)> = Vec::new(); // `(` offset, its node's index
    let mut after_paren = false;
    let b = src.as_bytes();
    let mut i = 0;
    while i < b.len() {
        match b[i] {
            b'#' => {
                while i < b.len() && b[i] != b'\n' {
                    i += 1;
                }
                continue;
            }
            b'(' => {
                open.push((i, None));
                after_paren = true;
            }
            b')' => {
                if let Some((_, Some(node))) = open.pop() {
                    out[node].end = base + i + 1;
                }
                after_paren = false;
            }
            c if c.is_ascii_whitespace() => {}
            _ => {
                let start = i;
                while i < b.len() && !b"()# \t\r\n".contains(&b[i]) {
                    i += 1;
                }
                if after_paren {
                    let (paren, node) = open.last_mut().expect("after a `(`");
                    *node = Some(out.len());
                    out.push(base + *paren..base + i);
                } else {
                    out.push(base + start..base + i);
                }
                after_paren = false;
                continue;
            }
        }
        i += 1;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names() -> Vec<String> {
        ["dgx", "dgy", "r1z", "dr1z", "a"]
            .iter()
            .map(|s| s.to_string())
            .collect()
    }

    fn doc(src: &str) -> CtlDoc {
        CtlDoc::parse(src, "t.ctl", &names(), 2).unwrap()
    }

    #[test]
    fn rotations_are_exact_inverses_and_keep_the_rest() {
        let world =
            "# head\nf0 = (+ (* 0.5 dgx) (* -2 dgy)) # keep\n\n# c\nf2 = (* (+ a 1e-06) dgx)\n";
        let mut d = doc(world);
        assert_eq!(
            d.rotate(Frame::Heading).unwrap(),
            2,
            "the leaf products only"
        );
        let heading = d.text();
        assert_eq!(
            heading,
            format!("# head\nf0 = (+ (* 0.5 {FORWARD}) (* -2 {SIDEWAYS})) # keep\n\n# c\nf2 = (* (+ a 1e-06) dgx)\n")
        );
        assert_eq!(d.rotate(Frame::World).unwrap(), 2);
        assert_eq!(d.text(), world);
    }

    #[test]
    fn switch_on_keeps_the_zeros_sign_and_the_spelling() {
        let mut d =
            doc("f0 = (+ (* 0.0 r1z) (* 0.0 a))\nf2 = (+ (* -0.0 r1z)\n   (* -0.0 dr1z))\n");
        let n = d
            .switch_on(&["r1z".into(), "dr1z".into()], "1e-06")
            .unwrap();
        assert_eq!(n, 3);
        assert_eq!(
            d.text(),
            "f0 = (+ (* 1e-06 r1z) (* 0.0 a))\nf2 = (+ (* -1e-06 r1z)\n   (* -1e-06 dr1z))\n"
        );
        assert!(d.switch_on(&["nope".into()], "1").is_err());
    }

    #[test]
    fn set_changes_one_value_and_checks_the_key() {
        let src = "f0 = a\nf2 = a\n\n# start\n[initial]\nforward_speed = 1.84 # tuned\nlateral_speed = -0.2\n";
        let mut d = doc(src);
        d.set("initial.forward_speed", "1.2").unwrap();
        assert_eq!(d.text(), src.replace("1.84", "1.2"));
        d.set("walk.seconds", "5.0").unwrap();
        assert!(
            d.text()
                .ends_with("lateral_speed = -0.2\n\n[walk]\nseconds = 5.0\n"),
            "{}",
            d.text()
        );
        assert_eq!(
            d.controller().tail.as_ref().unwrap().number("walk.seconds"),
            Some(5.0)
        );
        let err = d.set("initial.sideways", "1.0").unwrap_err().to_string();
        assert!(err.contains("t.ctl") && err.contains("sideways"), "{err}");
        assert!(d.set("initial.forward_speed", "x y").is_err());
        let mut bare = doc("f0 = a\nf2 = a\n");
        bare.set("initial.forward_speed", "0.5").unwrap();
        assert_eq!(
            bare.text(),
            "f0 = a\nf2 = a\n\n[initial]\nforward_speed = 0.5\n"
        );
    }
}

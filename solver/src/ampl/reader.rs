//! Reader of AMPL `.nl` files, text (`g`) and binary (`b`).
//!
//! The ten header lines are text in both formats; after them a text file holds
//! one item per line (`C3`, `o2`, `v0`, `n1.5`, ...) and a binary file the same
//! items as a one-byte letter followed by 4-byte integers and 8-byte IEEE doubles
//! in the byte order the header's `arith` field names (1 little-endian, 2 big-endian).
//! Every size read from the file is checked against the file length before
//! anything is allocated, and expressions are parsed without recursion, so no
//! input makes the reader panic or exhaust the stack.

use super::error::{Location, NlError};
use super::expr::{opcode, BinOp, ExprArena, ExprId, Node, OpKind, OpcodeError};

/// The two encodings of an `.nl` file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NlFormat {
    /// Text (`g` header).
    Text,
    /// Binary (`b` header).
    Binary,
}

/// The ten header lines of an `.nl` file.
#[derive(Clone, Debug, PartialEq)]
pub struct NlHeader {
    /// Text or binary.
    pub format: NlFormat,
    /// The option words after the format letter (`g3 1 1 0` gives `[1, 1, 0]`);
    /// they are echoed in the `.sol` file.
    pub options: Vec<i64>,
    /// The `vbtol` real that follows the options when `options[1] == 3`.
    pub vbtol: Option<f64>,
    /// Problem name from the first line's comment (`# problem NAME`), if any.
    pub problem_name: Option<String>,
    /// Number of variables (columns).
    pub n_var: usize,
    /// Number of constraints (rows).
    pub n_con: usize,
    /// Number of objectives.
    pub n_obj: usize,
    /// Number of range rows (both bounds finite and different).
    pub n_ranges: usize,
    /// Number of equality rows.
    pub n_eqns: usize,
    /// Number of logical constraints.
    pub n_lcons: usize,
    /// Number of nonlinear constraints (they come first).
    pub nlc: usize,
    /// Number of nonlinear objectives.
    pub nlo: usize,
    /// Number of complementarity conditions.
    pub n_cc: usize,
    /// Number of nonlinear complementarity conditions.
    pub nlcc: usize,
    /// Network constraints: nonlinear, linear.
    pub network: [usize; 2],
    /// Nonlinear variables in constraints.
    pub nlvc: usize,
    /// Nonlinear variables in objectives.
    pub nlvo: usize,
    /// Nonlinear variables in both.
    pub nlvb: usize,
    /// Linear network variables.
    pub nwv: usize,
    /// Number of imported functions.
    pub nfunc: usize,
    /// Arithmetic kind of a binary file (0 unspecified, 1 little-endian IEEE, 2 big-endian IEEE).
    pub arith: i64,
    /// Flags (1: the solver should write suffixes for ranges).
    pub flags: i64,
    /// Discrete variables: binary, integer, nonlinear integer in both, in constraints, in objectives.
    pub discrete: [usize; 5],
    /// Non-zeros in the constraint Jacobian.
    pub nzc: usize,
    /// Non-zeros in the objective gradients.
    pub nzo: usize,
    /// Maximum name lengths: constraints, variables.
    pub max_name_len: [usize; 2],
    /// Common expressions (defined variables): in both, in constraints, in objectives,
    /// in one constraint, in one objective.
    pub common: [usize; 5],
}

impl NlHeader {
    /// Total number of defined variables (`V` segments).
    pub fn n_defined(&self) -> usize {
        self.common.iter().sum()
    }
}

/// A defined variable (`V` segment): `Σ coef · x_var + expr`.
#[derive(Clone, Debug, PartialEq)]
pub struct DefinedVar {
    /// Linear terms `(variable, coefficient)`.
    pub linear: Vec<(u32, f64)>,
    /// Nonlinear part.
    pub expr: ExprId,
}

/// An objective: `Σ gradient + expr`, minimised or maximised.
#[derive(Clone, Debug, PartialEq)]
pub struct Objective {
    /// True for `maximize` (`O i 1`).
    pub maximize: bool,
    /// Nonlinear part (`O` segment).
    pub expr: ExprId,
    /// Linear part `(variable, coefficient)` (`G` segment).
    pub linear: Vec<(u32, f64)>,
}

/// Everything an `.nl` file says about a continuous NLP.
#[derive(Clone, Debug, PartialEq)]
pub struct NlModel {
    /// The header.
    pub header: NlHeader,
    /// All expression nodes.
    pub arena: ExprArena,
    /// Defined variables, indexed by `i - n_var` of their `V i` segment.
    pub defined: Vec<DefinedVar>,
    /// Nonlinear part of each constraint (a constant 0 node when the row is linear).
    pub con_expr: Vec<ExprId>,
    /// Linear part of each constraint row: `(variable, coefficient)` from its `J` segment.
    pub jacobian: Vec<Vec<(u32, f64)>>,
    /// The objectives.
    pub objectives: Vec<Objective>,
    /// Row lower bounds (`-inf` when absent).
    pub con_lower: Vec<f64>,
    /// Row upper bounds (`+inf` when absent).
    pub con_upper: Vec<f64>,
    /// Variable lower bounds.
    pub var_lower: Vec<f64>,
    /// Variable upper bounds.
    pub var_upper: Vec<f64>,
    /// Start point entries `(variable, value)` from the `x` segment (others are 0).
    pub x0: Vec<(u32, f64)>,
    /// Start duals `(row, value)` from the `d` segment, in AMPL's sign convention.
    pub y0: Vec<(u32, f64)>,
    /// Column counts of the `k` segment (cumulative), when present.
    pub column_counts: Option<Vec<usize>>,
}

impl NlModel {
    /// The dense start point (entries missing from the `x` segment are 0, AMPL's default).
    pub fn start_point(&self) -> Vec<f64> {
        let mut x = vec![0.0; self.header.n_var];
        for &(i, v) in &self.x0 {
            x[i as usize] = v;
        }
        x
    }
}

/// Reads an `.nl` file from disk, text or binary, plain or gzip-compressed (`.nl.gz`,
/// recognised by its magic bytes).
pub fn read_nl_file(path: impl AsRef<std::path::Path>) -> Result<NlModel, NlError> {
    let path = path.as_ref();
    let io_error = |source| NlError::Io {
        path: path.display().to_string(),
        source,
    };
    let data = std::fs::read(path).map_err(io_error)?;
    if is_gzip(&data) {
        return parse_nl(&gunzip(&data).map_err(io_error)?);
    }
    parse_nl(&data)
}

/// Largest decompressed size of a gzip-compressed `.nl` file (a guard against a
/// corrupt or hostile stream).
const MAX_GUNZIPPED_BYTES: u64 = 1 << 32;

/// Whether `data` starts with the gzip magic bytes (an `.nl.gz` file).
fn is_gzip(data: &[u8]) -> bool {
    data.starts_with(&[0x1f, 0x8b])
}

/// The decompressed bytes of a gzip stream (all members, as `gunzip` does).
fn gunzip(data: &[u8]) -> std::io::Result<Vec<u8>> {
    use std::io::Read;
    let mut out = Vec::with_capacity(4 * data.len());
    flate2::read::MultiGzDecoder::new(data)
        .take(MAX_GUNZIPPED_BYTES + 1)
        .read_to_end(&mut out)?;
    if out.len() as u64 > MAX_GUNZIPPED_BYTES {
        return Err(std::io::Error::new(
            std::io::ErrorKind::InvalidData,
            format!("gzip stream decompresses to more than {MAX_GUNZIPPED_BYTES} bytes"),
        ));
    }
    Ok(out)
}

/// Parses the bytes of an `.nl` file (text or binary).
pub fn parse_nl(data: &[u8]) -> Result<NlModel, NlError> {
    let (header, body_start, body_line) = parse_header(data)?;
    let mut cur = Cursor {
        data,
        pos: body_start,
        line: body_line,
        binary: header.format == NlFormat::Binary,
        big_endian: header.arith == 2,
        segment: String::new(),
    };
    let mut p = Parser::new(header, data.len());
    p.read_segments(&mut cur)?;
    p.finish(&cur)
}

/// Largest sizes accepted in the header: bounded by the file length, since every
/// variable, row, objective and defined variable needs at least one byte of the file.
fn check_size(n: usize, what: &str, len: usize, loc: &Location) -> Result<(), NlError> {
    if n > len {
        return Err(NlError::Malformed {
            location: loc.clone(),
            message: format!("{what} = {n} is larger than the file ({len} bytes) can hold"),
        });
    }
    Ok(())
}

fn parse_header(data: &[u8]) -> Result<(NlHeader, usize, usize), NlError> {
    let mut pos = 0usize;
    let mut lines: Vec<(&[u8], usize)> = Vec::with_capacity(10);
    for _ in 0..10 {
        if pos >= data.len() {
            return Err(NlError::Malformed {
                location: Location {
                    segment: "header".into(),
                    line: Some(lines.len() + 1),
                    byte: pos,
                },
                message: format!(
                    "file ends inside the 10-line header (after {} lines)",
                    lines.len()
                ),
            });
        }
        let end = data[pos..]
            .iter()
            .position(|&b| b == b'\n')
            .map(|e| pos + e)
            .unwrap_or(data.len());
        lines.push((&data[pos..end], pos));
        pos = (end + 1).min(data.len().max(end + 1));
    }
    let body_start = pos.min(data.len());
    let loc = |i: usize, byte: usize| Location {
        segment: "header".into(),
        line: Some(i + 1),
        byte,
    };
    let malformed = |i: usize, byte: usize, m: String| NlError::Malformed {
        location: loc(i, byte),
        message: m,
    };

    // Line 1: format letter, option count, options, optional vbtol, comment.
    let (l0, b0) = lines[0];
    let format = match l0.first() {
        Some(b'g') => NlFormat::Text,
        Some(b'b') => NlFormat::Binary,
        Some(b'a') => {
            return Err(NlError::Unsupported {
                location: loc(0, b0),
                message:
                    "ASCII-hex ('a') .nl files are not supported; write text (g) or binary (b)"
                        .into(),
            })
        }
        _ => {
            return Err(malformed(
                0,
                b0,
                "an .nl file starts with 'g' (text) or 'b' (binary)".into(),
            ))
        }
    };
    let (body0, comment0) = split_comment(&l0[1..]);
    let words0: Vec<&str> = body0.split_ascii_whitespace().collect();
    let mut ints0 = Vec::new();
    let mut vbtol = None;
    for (k, w) in words0.iter().enumerate() {
        if k == 0 || k <= ints0.first().copied().unwrap_or(0) as usize {
            match w.parse::<i64>() {
                Ok(v) => ints0.push(v),
                Err(_) => {
                    return Err(malformed(
                        0,
                        b0,
                        format!("expected an integer option, found {w:?}"),
                    ))
                }
            }
        } else if vbtol.is_none() {
            vbtol = w.parse::<f64>().ok();
        }
    }
    let n_opts = ints0.first().copied().unwrap_or(0);
    if !(0..=9).contains(&n_opts) {
        return Err(malformed(
            0,
            b0,
            format!("option count {n_opts} is not in 0..=9"),
        ));
    }
    let options: Vec<i64> = ints0.iter().skip(1).copied().collect();
    if options.len() != n_opts as usize {
        return Err(malformed(
            0,
            b0,
            format!("{} options announced, {} found", n_opts, options.len()),
        ));
    }
    let vbtol = if options.len() >= 2 && options[1] == 3 {
        vbtol
    } else {
        None
    };
    let problem_name = comment0.and_then(|c| {
        let c = c.trim();
        c.strip_prefix("problem")
            .map(|s| s.trim().to_string())
            .filter(|s| !s.is_empty())
    });

    let mut rows: Vec<Vec<usize>> = Vec::with_capacity(9);
    let minimum = [5usize, 2, 2, 3, 4, 5, 2, 2, 5];
    for (i, &(line, byte)) in lines.iter().enumerate().skip(1) {
        let (body, _) = split_comment(line);
        let mut v = Vec::new();
        for w in body.split_ascii_whitespace() {
            match w.parse::<i64>() {
                Ok(x) if x >= 0 => v.push(x as usize),
                _ => {
                    return Err(malformed(
                        i,
                        byte,
                        format!("expected a non-negative integer, found {w:?}"),
                    ))
                }
            }
        }
        if v.len() < minimum[i - 1] {
            return Err(malformed(
                i,
                byte,
                format!(
                    "expected at least {} integers, found {}",
                    minimum[i - 1],
                    v.len()
                ),
            ));
        }
        rows.push(v);
    }
    let get = |r: usize, k: usize| rows[r].get(k).copied().unwrap_or(0);
    let h = NlHeader {
        format,
        options,
        vbtol,
        problem_name,
        n_var: get(0, 0),
        n_con: get(0, 1),
        n_obj: get(0, 2),
        n_ranges: get(0, 3),
        n_eqns: get(0, 4),
        n_lcons: get(0, 5),
        nlc: get(1, 0),
        nlo: get(1, 1),
        n_cc: get(1, 2),
        nlcc: get(1, 3),
        network: [get(2, 0), get(2, 1)],
        nlvc: get(3, 0),
        nlvo: get(3, 1),
        nlvb: get(3, 2),
        nwv: get(4, 0),
        nfunc: get(4, 1),
        arith: get(4, 2) as i64,
        flags: get(4, 3) as i64,
        discrete: [get(5, 0), get(5, 1), get(5, 2), get(5, 3), get(5, 4)],
        nzc: get(6, 0),
        nzo: get(6, 1),
        max_name_len: [get(7, 0), get(7, 1)],
        common: [get(8, 0), get(8, 1), get(8, 2), get(8, 3), get(8, 4)],
    };
    let len = data.len();
    let l = |i: usize| loc(i, lines[i].1);
    check_size(h.n_var, "number of variables", len, &l(1))?;
    check_size(h.n_con, "number of constraints", len, &l(1))?;
    check_size(h.n_obj, "number of objectives", len, &l(1))?;
    check_size(h.n_defined(), "number of defined variables", len, &l(9))?;
    check_size(h.nzc, "Jacobian non-zeros", len, &l(7))?;
    check_size(h.nzo, "gradient non-zeros", len, &l(7))?;
    if h.nlc > h.n_con
        || h.nlo > h.n_obj
        || h.nlvc > h.n_var
        || h.nlvo > h.n_var
        || h.nlvb > h.nlvc.min(h.nlvo)
    {
        return Err(malformed(
            2,
            lines[2].1,
            "nonlinear counts exceed the numbers of constraints, objectives or variables".into(),
        ));
    }
    if format == NlFormat::Binary && !(0..=2).contains(&h.arith) {
        return Err(NlError::Unsupported {
            location: l(5),
            message: format!(
                "binary arithmetic kind {} (only IEEE little- or big-endian)",
                h.arith
            ),
        });
    }
    let unsupported = |i: usize, m: &str| NlError::Unsupported {
        location: l(i),
        message: m.to_string(),
    };
    if h.discrete.iter().any(|&d| d > 0) {
        return Err(unsupported(
            6,
            "integer or binary variables: polyfly-nlp solves continuous NLPs only (relax them in the model)",
        ));
    }
    if h.n_cc > 0 || h.nlcc > 0 {
        return Err(unsupported(
            2,
            "complementarity constraints are not supported",
        ));
    }
    if h.n_lcons > 0 {
        return Err(unsupported(1, "logical constraints are not supported"));
    }
    if h.nfunc > 0 {
        return Err(unsupported(
            5,
            "imported (external) functions are not supported",
        ));
    }
    Ok((h, body_start, 11))
}

/// Splits a header line into the part before `#` and the comment after it.
fn split_comment(line: &[u8]) -> (String, Option<String>) {
    let text = String::from_utf8_lossy(line);
    match text.find('#') {
        Some(k) => (text[..k].to_string(), Some(text[k + 1..].to_string())),
        None => (text.to_string(), None),
    }
}

/// A position in the body of the file, reading text or binary items.
struct Cursor<'a> {
    data: &'a [u8],
    pos: usize,
    line: usize,
    binary: bool,
    big_endian: bool,
    segment: String,
}

impl Cursor<'_> {
    fn location(&self) -> Location {
        Location {
            segment: self.segment.clone(),
            line: (!self.binary).then_some(self.line),
            byte: self.pos,
        }
    }

    fn err(&self, message: impl Into<String>) -> NlError {
        NlError::Malformed {
            location: self.location(),
            message: message.into(),
        }
    }

    fn remaining(&self) -> usize {
        self.data.len() - self.pos
    }

    /// Skips blanks, newlines and `#` comments (text only).
    fn skip_ws(&mut self) {
        if self.binary {
            return;
        }
        while let Some(&c) = self.data.get(self.pos) {
            match c {
                b' ' | b'\t' | b'\r' => self.pos += 1,
                b'\n' => {
                    self.pos += 1;
                    self.line += 1;
                }
                b'#' => {
                    while let Some(&c) = self.data.get(self.pos) {
                        if c == b'\n' {
                            break;
                        }
                        self.pos += 1;
                    }
                }
                _ => break,
            }
        }
    }

    /// True when only blanks are left.
    fn at_end(&mut self) -> bool {
        self.skip_ws();
        self.pos >= self.data.len()
    }

    fn bytes<const N: usize>(&mut self, what: &str) -> Result<[u8; N], NlError> {
        if self.remaining() < N {
            return Err(self.err(format!("file ends while reading {what}")));
        }
        let mut b = [0u8; N];
        b.copy_from_slice(&self.data[self.pos..self.pos + N]);
        if self.big_endian {
            b.reverse();
        }
        self.pos += N;
        Ok(b)
    }

    /// A one-character item (segment letter, expression kind).
    fn letter(&mut self) -> Result<u8, NlError> {
        self.skip_ws();
        match self.data.get(self.pos) {
            Some(&c) => {
                self.pos += 1;
                Ok(c)
            }
            None => Err(self.err("unexpected end of file")),
        }
    }

    /// The text token at the cursor (up to a blank or a comment).
    fn token(&mut self) -> &[u8] {
        let start = self.pos;
        while let Some(&c) = self.data.get(self.pos) {
            if c.is_ascii_whitespace() || c == b'#' {
                break;
            }
            self.pos += 1;
        }
        &self.data[start..self.pos]
    }

    /// An integer item.
    fn int(&mut self, what: &str) -> Result<i64, NlError> {
        if self.binary {
            return Ok(i32::from_le_bytes(self.bytes::<4>(what)?) as i64);
        }
        self.skip_ws();
        let at = self.pos;
        let tok = self.token();
        let parsed = std::str::from_utf8(tok)
            .ok()
            .and_then(|s| s.parse::<i64>().ok());
        match parsed {
            Some(v) => Ok(v),
            None => {
                let shown = String::from_utf8_lossy(tok)
                    .chars()
                    .take(20)
                    .collect::<String>();
                self.pos = at;
                Err(self.err(format!("expected an integer ({what}), found {shown:?}")))
            }
        }
    }

    /// A non-negative integer item smaller than `limit`.
    fn index(&mut self, what: &str, limit: usize) -> Result<usize, NlError> {
        let at = self.pos;
        let v = self.int(what)?;
        if v < 0 || v as u64 >= limit as u64 {
            self.pos = at;
            return Err(self.err(format!("{what} {v} is out of range 0..{limit}")));
        }
        Ok(v as usize)
    }

    /// A count item that the rest of the file can hold (at least one byte per entry).
    fn count(&mut self, what: &str) -> Result<usize, NlError> {
        let at = self.pos;
        let v = self.int(what)?;
        if v < 0 || v as u64 > self.remaining() as u64 {
            self.pos = at;
            return Err(self.err(format!(
                "{what} {v} is negative or larger than the rest of the file"
            )));
        }
        Ok(v as usize)
    }

    /// A real item; NaN is refused.
    fn real(&mut self, what: &str) -> Result<f64, NlError> {
        let at = self.pos;
        let v = if self.binary {
            f64::from_le_bytes(self.bytes::<8>(what)?)
        } else {
            self.skip_ws();
            let tok = self.token();
            let parsed = std::str::from_utf8(tok)
                .ok()
                .and_then(|s| s.parse::<f64>().ok());
            match parsed {
                Some(v) => v,
                None => {
                    let shown = String::from_utf8_lossy(tok)
                        .chars()
                        .take(20)
                        .collect::<String>();
                    self.pos = at;
                    return Err(self.err(format!("expected a number ({what}), found {shown:?}")));
                }
            }
        };
        if v.is_nan() {
            self.pos = at;
            return Err(self.err(format!("{what} is NaN")));
        }
        Ok(v)
    }

    /// A finite real item.
    fn finite(&mut self, what: &str) -> Result<f64, NlError> {
        let at = self.pos;
        let v = self.real(what)?;
        if !v.is_finite() {
            self.pos = at;
            return Err(self.err(format!("{what} is not finite ({v})")));
        }
        Ok(v)
    }

    /// A short integer (`s` constants: 2 bytes in binary files).
    fn short(&mut self, what: &str) -> Result<i64, NlError> {
        if self.binary {
            return Ok(i16::from_le_bytes(self.bytes::<2>(what)?) as i64);
        }
        self.int(what)
    }

    /// The kind digit of an `r`/`b` entry (a character in both formats).
    fn bound_kind(&mut self) -> Result<u8, NlError> {
        if self.binary {
            let c = self.bytes::<1>("bound kind")?[0];
            return c
                .checked_sub(b'0')
                .ok_or_else(|| self.err("bad bound kind"));
        }
        let at = self.pos;
        let v = self.int("bound kind")?;
        if !(0..=5).contains(&v) {
            self.pos = at;
            return Err(self.err(format!("bound kind {v} is not in 0..=5")));
        }
        Ok(v as u8)
    }

    /// A name (suffix segments): the rest of a text line, or a length-prefixed binary string.
    fn name(&mut self) -> Result<String, NlError> {
        if self.binary {
            let n = self.count("name length")?;
            let s = String::from_utf8_lossy(&self.data[self.pos..self.pos + n]).to_string();
            self.pos += n;
            return Ok(s);
        }
        self.skip_ws();
        Ok(String::from_utf8_lossy(self.token()).to_string())
    }
}

/// Builds the model while the segments are read.
struct Parser {
    h: NlHeader,
    arena: ExprArena,
    defined: Vec<Option<DefinedVar>>,
    con_expr: Vec<Option<ExprId>>,
    jacobian: Vec<Option<Vec<(u32, f64)>>>,
    obj: Vec<Option<(bool, ExprId)>>,
    grad: Vec<Option<Vec<(u32, f64)>>>,
    bounds_r: Option<(Vec<f64>, Vec<f64>)>,
    bounds_b: Option<(Vec<f64>, Vec<f64>)>,
    x0: Vec<(u32, f64)>,
    y0: Vec<(u32, f64)>,
    column_counts: Option<Vec<usize>>,
    file_len: usize,
}

/// An operator waiting for its operands while an expression is parsed.
struct Pending {
    kind: OpKind,
    needed: usize,
    args_start: usize,
}

impl Parser {
    fn new(h: NlHeader, file_len: usize) -> Self {
        let nd = h.n_defined();
        Parser {
            defined: vec![None; nd],
            con_expr: vec![None; h.n_con],
            jacobian: vec![None; h.n_con],
            obj: vec![None; h.n_obj],
            grad: vec![None; h.n_obj],
            bounds_r: None,
            bounds_b: None,
            x0: Vec::new(),
            y0: Vec::new(),
            column_counts: None,
            arena: ExprArena::default(),
            file_len,
            h,
        }
    }

    fn read_segments(&mut self, cur: &mut Cursor) -> Result<(), NlError> {
        let n_var = self.h.n_var;
        let n_con = self.h.n_con;
        let n_obj = self.h.n_obj;
        let n_def = self.h.n_defined();
        loop {
            if cur.at_end() {
                return Ok(());
            }
            cur.segment.clear();
            let at = cur.pos;
            let letter = cur.letter()?;
            cur.segment.push(letter as char);
            match letter {
                b'C' => {
                    let i = cur.index("constraint index", n_con)?;
                    cur.segment = format!("C{i}");
                    if self.con_expr[i].is_some() {
                        return Err(cur.err(format!("second C segment for constraint {i}")));
                    }
                    let e = self.expr(cur)?;
                    self.con_expr[i] = Some(e);
                }
                b'O' => {
                    let i = cur.index("objective index", n_obj)?;
                    cur.segment = format!("O{i}");
                    let sense = cur.int("objective sense")?;
                    if sense != 0 && sense != 1 {
                        return Err(cur.err(format!(
                            "objective sense {sense} is neither 0 (min) nor 1 (max)"
                        )));
                    }
                    if self.obj[i].is_some() {
                        return Err(cur.err(format!("second O segment for objective {i}")));
                    }
                    let e = self.expr(cur)?;
                    self.obj[i] = Some((sense == 1, e));
                }
                b'V' => {
                    let at_i = cur.pos;
                    let i = cur.int("defined variable index")?;
                    if i < n_var as i64 || i >= (n_var + n_def) as i64 {
                        cur.pos = at_i;
                        return Err(cur.err(format!(
                            "defined variable index {i} is outside {n_var}..{} (header: {n_def} common expressions)",
                            n_var + n_def
                        )));
                    }
                    let j = i as usize - n_var;
                    cur.segment = format!("V{i}");
                    let k = cur.count("number of linear terms")?;
                    let _kind = cur.int("defined variable kind")?;
                    let mut linear = Vec::with_capacity(k);
                    for _ in 0..k {
                        let v = cur.index("variable index", n_var)?;
                        let c = cur.finite("coefficient")?;
                        linear.push((v as u32, c));
                    }
                    if self.defined[j].is_some() {
                        return Err(cur.err(format!("second V segment for defined variable {i}")));
                    }
                    let e = self.expr(cur)?;
                    self.defined[j] = Some(DefinedVar { linear, expr: e });
                }
                b'J' => {
                    let i = cur.index("constraint index", n_con)?;
                    cur.segment = format!("J{i}");
                    let k = cur.count("number of Jacobian entries")?;
                    if k > n_var {
                        return Err(cur.err(format!("{k} Jacobian entries for {n_var} variables")));
                    }
                    let row = self.pairs(cur, k, n_var, "variable index")?;
                    if self.jacobian[i].is_some() {
                        return Err(cur.err(format!("second J segment for constraint {i}")));
                    }
                    self.jacobian[i] = Some(row);
                }
                b'G' => {
                    let i = cur.index("objective index", n_obj)?;
                    cur.segment = format!("G{i}");
                    let k = cur.count("number of gradient entries")?;
                    if k > n_var {
                        return Err(cur.err(format!("{k} gradient entries for {n_var} variables")));
                    }
                    let row = self.pairs(cur, k, n_var, "variable index")?;
                    if self.grad[i].is_some() {
                        return Err(cur.err(format!("second G segment for objective {i}")));
                    }
                    self.grad[i] = Some(row);
                }
                b'x' => {
                    let k = cur.count("number of start values")?;
                    if k > n_var {
                        return Err(cur.err(format!("{k} start values for {n_var} variables")));
                    }
                    let row = self.pairs(cur, k, n_var, "variable index")?;
                    self.x0.extend(row);
                }
                b'd' => {
                    let k = cur.count("number of start duals")?;
                    if k > n_con {
                        return Err(cur.err(format!("{k} start duals for {n_con} constraints")));
                    }
                    let row = self.pairs(cur, k, n_con, "constraint index")?;
                    self.y0.extend(row);
                }
                b'r' => {
                    if self.bounds_r.is_some() {
                        return Err(cur.err("second r segment"));
                    }
                    let b = self.bounds(cur, n_con, true)?;
                    self.bounds_r = Some(b);
                }
                b'b' => {
                    if self.bounds_b.is_some() {
                        return Err(cur.err("second b segment"));
                    }
                    let b = self.bounds(cur, n_var, false)?;
                    self.bounds_b = Some(b);
                }
                b'k' => {
                    let k = cur.count("number of column counts")?;
                    if k + 1 != n_var && !(k == 0 && n_var == 0) {
                        return Err(cur.err(format!(
                            "k segment has {k} entries, expected n_var - 1 = {}",
                            n_var as i64 - 1
                        )));
                    }
                    let mut counts = Vec::with_capacity(k);
                    let mut prev = 0usize;
                    for _ in 0..k {
                        let c = cur.index("cumulative column count", self.h.nzc + 1)?;
                        if c < prev {
                            return Err(cur.err("cumulative column counts decrease"));
                        }
                        prev = c;
                        counts.push(c);
                    }
                    self.column_counts = Some(counts);
                }
                b'S' => {
                    let kind = cur.int("suffix kind")?;
                    let n = cur.count("number of suffix entries")?;
                    let _name = cur.name()?;
                    let limit = match kind & 3 {
                        0 => n_var,
                        1 => n_con,
                        2 => n_obj,
                        _ => 1,
                    };
                    for _ in 0..n {
                        cur.index("suffix entry index", limit.max(1))?;
                        if kind & 4 != 0 {
                            cur.real("suffix value")?;
                        } else {
                            cur.int("suffix value")?;
                        }
                    }
                }
                b'F' => {
                    return Err(NlError::Unsupported {
                        location: Location {
                            byte: at,
                            ..cur.location()
                        },
                        message: "imported (external) functions are not supported".into(),
                    })
                }
                b'L' => {
                    return Err(NlError::Unsupported {
                        location: Location {
                            byte: at,
                            ..cur.location()
                        },
                        message: "logical constraints are not supported".into(),
                    })
                }
                other => {
                    cur.pos = at;
                    return Err(cur.err(format!("unknown segment {:?}", other as char)));
                }
            }
        }
    }

    fn pairs(
        &mut self,
        cur: &mut Cursor,
        k: usize,
        limit: usize,
        what: &str,
    ) -> Result<Vec<(u32, f64)>, NlError> {
        let mut row = Vec::with_capacity(k);
        for _ in 0..k {
            let v = cur.index(what, limit)?;
            let c = cur.finite("value")?;
            row.push((v as u32, c));
        }
        Ok(row)
    }

    fn bounds(
        &mut self,
        cur: &mut Cursor,
        n: usize,
        rows: bool,
    ) -> Result<(Vec<f64>, Vec<f64>), NlError> {
        let mut lo = Vec::with_capacity(n);
        let mut hi = Vec::with_capacity(n);
        for i in 0..n {
            let at = cur.pos;
            let kind = cur.bound_kind()?;
            let (l, u) = match kind {
                0 => {
                    let l = cur.real("lower bound")?;
                    let u = cur.real("upper bound")?;
                    (l, u)
                }
                1 => (f64::NEG_INFINITY, cur.real("upper bound")?),
                2 => (cur.real("lower bound")?, f64::INFINITY),
                3 => (f64::NEG_INFINITY, f64::INFINITY),
                4 => {
                    let c = cur.finite("equality value")?;
                    (c, c)
                }
                5 if rows => {
                    return Err(NlError::Unsupported {
                        location: Location {
                            byte: at,
                            ..cur.location()
                        },
                        message: format!("row {i} is a complementarity condition"),
                    })
                }
                k => {
                    cur.pos = at;
                    return Err(cur.err(format!("bound kind {k} of entry {i} is not in 0..=4")));
                }
            };
            if l > u || l == f64::INFINITY || u == f64::NEG_INFINITY {
                cur.pos = at;
                return Err(cur.err(format!("entry {i} has inconsistent bounds [{l}, {u}]")));
            }
            lo.push(l);
            hi.push(u);
        }
        Ok((lo, hi))
    }

    /// Reads one expression in prefix form, without recursion.
    fn expr(&mut self, cur: &mut Cursor) -> Result<ExprId, NlError> {
        let n_total = self.h.n_var + self.h.n_defined();
        let mut stack: Vec<Pending> = Vec::new();
        let mut operands: Vec<ExprId> = Vec::new();
        loop {
            let at = cur.pos;
            let c = cur.letter()?;
            let leaf: Option<ExprId> = match c {
                b'n' => {
                    let v = cur.finite("numeric constant")?;
                    Some(self.arena.push(Node::Const(v)))
                }
                b's' => {
                    let v = cur.short("short constant")?;
                    Some(self.arena.push(Node::Const(v as f64)))
                }
                b'l' => {
                    let v = cur.int("long constant")?;
                    Some(self.arena.push(Node::Const(v as f64)))
                }
                b'v' => {
                    let i = cur.index("variable index", n_total)?;
                    Some(self.arena.push(Node::Var(i as u32)))
                }
                b'o' => {
                    let code_at = cur.pos;
                    let code = cur.int("opcode")?;
                    let kind = match opcode(code) {
                        Ok(k) => k,
                        Err(OpcodeError::Unknown) => {
                            cur.pos = code_at;
                            return Err(cur.err(format!("unknown opcode o{code}")));
                        }
                        Err(OpcodeError::Unsupported(what)) => {
                            return Err(NlError::Unsupported {
                                location: Location {
                                    byte: at,
                                    ..cur.location()
                                },
                                message: format!("opcode o{code}: {what}"),
                            })
                        }
                    };
                    let needed = match kind {
                        OpKind::Unary(_) => 1,
                        OpKind::Binary(_) | OpKind::PowConstExp | OpKind::PowConstBase => 2,
                        OpKind::If => 3,
                        OpKind::Sum | OpKind::MinList | OpKind::MaxList => {
                            let n = cur.count("number of operands")?;
                            if n == 0 && kind != OpKind::Sum {
                                return Err(cur.err("min/max of an empty list"));
                            }
                            n
                        }
                    };
                    if needed == 0 {
                        let (start, len) = self.arena.push_args(&[]);
                        Some(self.arena.push(Node::Sum { start, len }))
                    } else {
                        stack.push(Pending {
                            kind,
                            needed,
                            args_start: operands.len(),
                        });
                        None
                    }
                }
                b'f' => {
                    return Err(NlError::Unsupported {
                        location: Location {
                            byte: at,
                            ..cur.location()
                        },
                        message: "call of an imported function".into(),
                    })
                }
                b'h' => {
                    return Err(NlError::Unsupported {
                        location: Location {
                            byte: at,
                            ..cur.location()
                        },
                        message: "string operand".into(),
                    })
                }
                other => {
                    cur.pos = at;
                    return Err(cur.err(format!(
                        "expected an expression item (o, n, v, ...), found {:?}",
                        other as char
                    )));
                }
            };
            let Some(mut node) = leaf else { continue };
            // Attach the finished node to the pending operators, closing those that are complete.
            loop {
                let Some(top) = stack.last() else {
                    return Ok(node);
                };
                operands.push(node);
                if operands.len() - top.args_start < top.needed {
                    break;
                }
                let top = stack.pop().expect("non-empty stack");
                let args = operands.split_off(top.args_start);
                node = self.build(top.kind, &args, cur)?;
            }
        }
    }

    fn build(&mut self, kind: OpKind, args: &[ExprId], cur: &Cursor) -> Result<ExprId, NlError> {
        let a = &mut self.arena;
        Ok(match kind {
            OpKind::Unary(op) => a.push(Node::Un(op, args[0])),
            OpKind::Binary(op) => a.push(Node::Bin(op, args[0], args[1])),
            OpKind::PowConstExp => {
                if !matches!(a.node(args[1]), Node::Const(_)) {
                    return Err(cur.err("o74 (x^c) needs a constant exponent"));
                }
                a.push(Node::Bin(BinOp::Pow, args[0], args[1]))
            }
            OpKind::PowConstBase => {
                if !matches!(a.node(args[0]), Node::Const(_)) {
                    return Err(cur.err("o76 (c^x) needs a constant base"));
                }
                a.push(Node::Bin(BinOp::Pow, args[0], args[1]))
            }
            OpKind::If => a.push(Node::If(args[0], args[1], args[2])),
            OpKind::Sum | OpKind::MinList | OpKind::MaxList => {
                let (start, len) = a.push_args(args);
                a.push(match kind {
                    OpKind::Sum => Node::Sum { start, len },
                    OpKind::MinList => Node::MinList { start, len },
                    _ => Node::MaxList { start, len },
                })
            }
        })
    }

    fn finish(mut self, cur: &Cursor) -> Result<NlModel, NlError> {
        let end = Location {
            segment: "end of file".into(),
            line: (!cur.binary).then_some(cur.line),
            byte: cur.pos,
        };
        let missing = |what: String| NlError::Malformed {
            location: end.clone(),
            message: what,
        };
        let n_var = self.h.n_var;
        let n_con = self.h.n_con;
        let (con_lower, con_upper) = match self.bounds_r.take() {
            Some(b) => b,
            None if n_con == 0 => (Vec::new(), Vec::new()),
            None => {
                return Err(missing(format!(
                    "no r segment (bounds of the {n_con} constraints)"
                )))
            }
        };
        let (var_lower, var_upper) = match self.bounds_b.take() {
            Some(b) => b,
            None if n_var == 0 => (Vec::new(), Vec::new()),
            None => {
                return Err(missing(format!(
                    "no b segment (bounds of the {n_var} variables)"
                )))
            }
        };
        let mut defined = Vec::with_capacity(self.defined.len());
        for (j, d) in self.defined.into_iter().enumerate() {
            match d {
                Some(d) => defined.push(d),
                None => {
                    return Err(missing(format!(
                        "no V segment for defined variable {}",
                        n_var + j
                    )))
                }
            }
        }
        let zero = self.arena.push(Node::Const(0.0));
        let con_expr: Vec<ExprId> = self.con_expr.iter().map(|e| e.unwrap_or(zero)).collect();
        let mut objectives = Vec::with_capacity(self.obj.len());
        for (i, o) in self.obj.iter().enumerate() {
            let Some((maximize, expr)) = *o else {
                return Err(missing(format!("no O segment for objective {i}")));
            };
            objectives.push(Objective {
                maximize,
                expr,
                linear: self.grad[i].take().unwrap_or_default(),
            });
        }
        let jacobian: Vec<Vec<(u32, f64)>> = self
            .jacobian
            .into_iter()
            .map(|r| r.unwrap_or_default())
            .collect();
        let nzc: usize = jacobian.iter().map(|r| r.len()).sum();
        if nzc != self.h.nzc {
            return Err(missing(format!(
                "the header announces {} Jacobian entries, the J segments hold {nzc}",
                self.h.nzc
            )));
        }
        let nzo: usize = objectives.iter().map(|o| o.linear.len()).sum();
        if nzo != self.h.nzo {
            return Err(missing(format!(
                "the header announces {} gradient entries, the G segments hold {nzo}",
                self.h.nzo
            )));
        }
        if let Some(counts) = &self.column_counts {
            let mut per_col = vec![0usize; n_var];
            for row in &jacobian {
                for &(v, _) in row {
                    per_col[v as usize] += 1;
                }
            }
            let mut acc = 0usize;
            for (j, &c) in counts.iter().enumerate() {
                acc += per_col[j];
                if acc != c {
                    return Err(missing(format!(
                        "k segment says columns 0..={j} hold {c} Jacobian entries, the J segments hold {acc}"
                    )));
                }
            }
        }
        let _ = self.file_len;
        Ok(NlModel {
            header: self.h,
            arena: self.arena,
            defined,
            con_expr,
            jacobian,
            objectives,
            con_lower,
            con_upper,
            var_lower,
            var_upper,
            x0: self.x0,
            y0: self.y0,
            column_counts: self.column_counts,
        })
    }
}

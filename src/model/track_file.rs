//! A measured track from a file (`track.source` = file, `track.file`; docs/model.md §7): the
//! file's format and its checks, where its name points, and the profile it gives.
//!
//! **Format.** Text (UTF-8), one point per line: distance [m] and vertical irregularity [m]
//! (rail height, positive up), separated by a comma, a semicolon, tabs or spaces (any mix; a
//! run of separators is one). Blank lines and lines whose first non-blank character is `#` are
//! skipped anywhere. The first other line may be a header: it is one when none of its fields is
//! a number ("distance [m], z [m]"); any later line that is not two numbers is refused. Numbers
//! are Rust's (and C's) decimal notation with a decimal point (`12.5`, `-3e-4`); they must be
//! finite. Distances strictly increase; there are at least [`MIN_POINTS`] points (the cubic's
//! four) and at most [`MAX_TRACK_SAMPLES`], the generated table's limit; every
//! |irregularity| ≤ [`MAX_IRREGULARITY`], the range of the input `trackIrregularity`.
//!
//! **Where the name points.** An absolute path, a path relative to the process's current
//! working directory (what the OS does with a relative path: the FMU has no other directory to
//! offer, since its resources folder is the FMU's, not the user's), or a `file:` URI
//! (`file:///abs/path`, `file://localhost/abs/path`, `file:/abs/path`, percent-escapes decoded;
//! on Windows `file:///C:/dir/x.csv`), which FMI tools hand over for file parameters.
//!
//! **The profile.** The natural cubic spline through the points: exact at them, C² (the
//! curvature z'' continuous, 0 at the first and last point), evaluated as a cubic Hermite
//! piece between two points from the spline's slopes there (solved once, at load). Not the
//! generated profile's Catmull–Rom curve, on purpose: the wheel–rail force follows the rail's
//! acceleration V² z'', and a C¹ curve has a z'' that jumps at every point and errs by O(h).
//! Measured (tests/python/test_track_file.py, two sines of 10 m and 2 m on 0.07/0.13 m
//! spacing at 300 km/h, against the same sines fed as the input with derivatives at 10 µs):
//! the Catmull–Rom-like Hermite curve with three-point slopes gave a wheel–rail force 216 N off
//! (4.1 % of the 5.3 kN dynamic force), the spline 5.3 N (0.1 %). The generated profile keeps
//! its Catmull–Rom (periodic, equal spacing, 16 samples per shortest wavelength; its arithmetic
//! is part of the FMU's bits), so no code is shared: the two curves are different curves.
//! Before the first point and beyond the last, the end values hold (slope 0): a measured
//! section is not periodic, and holding is what a rail that continues level does. The curve has
//! a kink there if the file's end slopes are not 0; start and end the run inside the file (or
//! pad it) to avoid the step in the rail's velocity.

use std::io::{BufRead, BufReader, Read};
use std::path::PathBuf;

use super::track::MAX_TRACK_SAMPLES;

/// The fewest points a file may hold: the four of one cubic piece and its neighbours' slopes.
pub const MIN_POINTS: usize = 4;
/// The largest |irregularity| [m] a file may hold: the declared range of `trackIrregularity`.
pub const MAX_IRREGULARITY: f64 = 0.1;

/// Why a file is refused: the 1-based line (none for the file as a whole) and the reason.
#[derive(Debug, Clone, PartialEq)]
pub struct FileError {
    pub line: Option<usize>,
    pub reason: String,
}

fn at_line(line: usize, reason: String) -> FileError {
    FileError {
        line: Some(line),
        reason,
    }
}

fn whole(reason: String) -> FileError {
    FileError { line: None, reason }
}

/// The path a `track.file` value names (module documentation, "Where the name points").
pub fn resolve(name: &str) -> Result<PathBuf, String> {
    let Some(rest) = name.strip_prefix("file:") else {
        return Ok(PathBuf::from(name));
    };
    // file:///p and file://localhost/p (an empty or local host), or file:/p.
    let path = match rest.strip_prefix("//") {
        Some(authority_and_path) => {
            let slash = authority_and_path
                .find('/')
                .unwrap_or(authority_and_path.len());
            let (host, path) = authority_and_path.split_at(slash);
            if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
                return Err(format!(
                    "names the host {host:?}: only local files (file:///path) can be read"
                ));
            }
            path
        }
        None => rest,
    };
    let decoded = percent_decode(path)?;
    // file:///C:/dir on Windows: the drive letter follows the slash.
    let bytes = decoded.as_bytes();
    let drive = bytes.len() >= 3
        && bytes[0] == b'/'
        && bytes[1].is_ascii_alphabetic()
        && bytes[2] == b':'
        && cfg!(windows);
    Ok(PathBuf::from(if drive { &decoded[1..] } else { &decoded }))
}

/// `%20` → ` `, the rest as written; a malformed escape or one that is not UTF-8 is an error.
fn percent_decode(text: &str) -> Result<String, String> {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut k = 0;
    while k < bytes.len() {
        if bytes[k] == b'%' {
            let hex = bytes
                .get(k + 1..k + 3)
                .and_then(|h| std::str::from_utf8(h).ok())
                .and_then(|h| u8::from_str_radix(h, 16).ok())
                .ok_or_else(|| format!("has a malformed percent-escape at byte {}", k + 5))?;
            out.push(hex);
            k += 3;
        } else {
            out.push(bytes[k]);
            k += 1;
        }
    }
    String::from_utf8(out).map_err(|_| "decodes to a path that is not UTF-8".to_string())
}

/// The points of a track file, read from `reader` (module documentation, "Format").
pub fn parse(reader: impl Read) -> Result<(Vec<f64>, Vec<f64>), FileError> {
    let mut reader = BufReader::new(reader);
    let mut distances = Vec::new();
    let mut values = Vec::new();
    let mut previous_text = String::new();
    let mut header_allowed = true;
    let mut bytes = Vec::new();
    let mut number = 0;
    loop {
        bytes.clear();
        let read = reader
            .read_until(b'\n', &mut bytes)
            .map_err(|e| whole(format!("cannot be read: {e}")))?;
        if read == 0 {
            break;
        }
        number += 1;
        let line = std::str::from_utf8(&bytes)
            .map_err(|_| at_line(number, "is not UTF-8 text".into()))?
            .trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let fields: Vec<&str> = line
            .split([',', ';', '\t', ' '])
            .filter(|f| !f.is_empty())
            .collect();
        let parsed: Vec<Option<f64>> = fields.iter().map(|f| f.parse::<f64>().ok()).collect();
        if std::mem::take(&mut header_allowed) && parsed.iter().all(Option::is_none) {
            continue; // the header
        }
        if fields.len() != 2 {
            let decimal_comma = if line.contains(';') && line.contains(',') {
                " (decimal commas? write numbers with a decimal point)"
            } else {
                ""
            };
            return Err(at_line(
                number,
                format!(
                    "holds {} fields; expected 2, distance and irregularity{decimal_comma}",
                    fields.len()
                ),
            ));
        }
        let mut point = [0.0; 2];
        for (k, what) in ["distance", "irregularity"].into_iter().enumerate() {
            point[k] = match parsed[k] {
                None => {
                    return Err(at_line(
                        number,
                        format!("{what} {:?} is not a number", fields[k]),
                    ));
                }
                Some(x) if !x.is_finite() => {
                    return Err(at_line(
                        number,
                        format!("{what} {:?} is not finite", fields[k]),
                    ));
                }
                Some(x) => x,
            };
        }
        let [x, z] = point;
        if let Some(&last) = distances.last()
            && x <= last
        {
            return Err(at_line(
                number,
                format!(
                    "distance {} m is not above the previous {previous_text} m (distances must \
                     increase strictly)",
                    fields[0]
                ),
            ));
        }
        if z.abs() > MAX_IRREGULARITY {
            return Err(at_line(
                number,
                format!(
                    "irregularity {} m exceeds {MAX_IRREGULARITY} m in magnitude (the range of \
                     the input trackIrregularity){}",
                    fields[1],
                    // A profile in millimetres is the likely mistake: say so.
                    if z.abs() <= 1e3 * MAX_IRREGULARITY {
                        "; the file is in metres (millimetres? divide by 1000)"
                    } else {
                        ""
                    }
                ),
            ));
        }
        if distances.len() == MAX_TRACK_SAMPLES {
            return Err(whole(format!(
                "holds more than {MAX_TRACK_SAMPLES} points, the most a track may hold"
            )));
        }
        previous_text = fields[0].to_string();
        distances.push(x);
        values.push(z);
    }
    if distances.len() < MIN_POINTS {
        return Err(whole(format!(
            "holds {} point{}; at least {MIN_POINTS} are needed (the cubic interpolation's four)",
            distances.len(),
            if distances.len() == 1 { "" } else { "s" }
        )));
    }
    Ok((distances, values))
}

/// A measured profile z(x): the file's points and the slope at each (module documentation,
/// "The profile").
#[derive(Debug, Clone, PartialEq)]
pub struct MeasuredTrack {
    distances: Vec<f64>,
    values: Vec<f64>,
    slopes: Vec<f64>,
    /// (n − 1)/(x_(n−1) − x_0): intervals per metre on average, for the first guess of the
    /// interval that holds a distance (`piece`).
    intervals_per_metre: f64,
}

impl MeasuredTrack {
    /// Reads the file `name` names (a path or a `file:` URI).
    pub fn read(name: &str) -> Result<MeasuredTrack, FileError> {
        let path = resolve(name).map_err(whole)?;
        let file = std::fs::File::open(&path).map_err(|e| {
            let shown = if path.is_absolute() {
                String::new()
            } else {
                let cwd = std::env::current_dir()
                    .map(|d| d.display().to_string())
                    .unwrap_or_else(|_| "?".into());
                format!(" (relative to the working directory {cwd})")
            };
            whole(format!("cannot be read{shown}: {}", io_reason(&e)))
        })?;
        let (distances, values) = parse(file)?;
        Ok(MeasuredTrack::new(distances, values))
    }

    /// The profile through the points (`distances` strictly increasing, at least three).
    pub fn new(distances: Vec<f64>, values: Vec<f64>) -> MeasuredTrack {
        let n = distances.len();
        assert!(n >= 3 && values.len() == n, "at least three points");
        let slopes = spline_slopes(&distances, &values);
        MeasuredTrack {
            intervals_per_metre: (n - 1) as f64 / (distances[n - 1] - distances[0]),
            distances,
            values,
            slopes,
        }
    }

    /// The interval [x_i, x_(i+1)] that holds `x`, its length and the fraction t ∈ [0, 1], or
    /// `None` outside the points (the end values hold there).
    #[inline(always)]
    fn piece(&self, x: f64) -> Option<(usize, f64, f64)> {
        let n = self.distances.len();
        // A NaN distance falls outside too (the state check refuses it before it is read).
        if x.is_nan() || x < self.distances[0] || x >= self.distances[n - 1] {
            return None;
        }
        // The interval the mean spacing points to, moved a few intervals to the one that holds
        // x, which a recording car's even spacing finds at once; a binary search otherwise. Either
        // way it is the one interval with x_i ≤ x < x_(i+1), so the result does not depend on
        // the way there (and a lookup touches two or three cache lines, not log₂ n).
        let guess = ((x - self.distances[0]) * self.intervals_per_metre) as usize;
        let mut i = guess.min(n - 2);
        let mut steps = 0;
        while steps < 4 && (x < self.distances[i] || x >= self.distances[i + 1]) {
            i = if x < self.distances[i] { i - 1 } else { i + 1 };
            steps += 1;
        }
        if x < self.distances[i] || x >= self.distances[i + 1] {
            i = self.distances.partition_point(|&d| d <= x) - 1;
        }
        let h = self.distances[i + 1] - self.distances[i];
        Some((i, h, (x - self.distances[i]) / h))
    }

    /// z at distance `x` [m]: the cubic Hermite curve; the end values outside the points. Not
    /// inlined: inlined into the right-hand side, this arm (never taken without a file) cost the
    /// healthy bearing 70 instructions per evaluation.
    #[inline(never)]
    pub fn at(&self, x: f64) -> f64 {
        let Some((i, h, t)) = self.piece(x) else {
            return self.end_value(x);
        };
        let (t2, t3) = (t * t, t * t * t);
        (2.0 * t3 - 3.0 * t2 + 1.0) * self.values[i]
            + (t3 - 2.0 * t2 + t) * h * self.slopes[i]
            + (3.0 * t2 - 2.0 * t3) * self.values[i + 1]
            + (t3 - t2) * h * self.slopes[i + 1]
    }

    /// dz/dx at distance `x` [-]: the derivative of [`MeasuredTrack::at`]; 0 outside.
    #[inline(never)]
    pub fn slope(&self, x: f64) -> f64 {
        let Some((i, h, t)) = self.piece(x) else {
            return 0.0;
        };
        let t2 = t * t;
        6.0 * (t2 - t) * (self.values[i] - self.values[i + 1]) / h
            + (3.0 * t2 - 4.0 * t + 1.0) * self.slopes[i]
            + (3.0 * t2 - 2.0 * t) * self.slopes[i + 1]
    }

    fn end_value(&self, x: f64) -> f64 {
        if x >= self.distances[self.distances.len() - 1] {
            self.values[self.values.len() - 1]
        } else {
            self.values[0]
        }
    }

    /// The points' distances [m] and irregularities [m].
    pub fn points(&self) -> (&[f64], &[f64]) {
        (&self.distances, &self.values)
    }

    /// Standard deviation of z over the file's length [m]: the mean and the mean square
    /// deviation by the trapezoidal rule on the points (unequal spacing weighs each point by
    /// its half-intervals).
    pub fn standard_deviation(&self) -> f64 {
        let (x, z) = (&self.distances, &self.values);
        let length = x[x.len() - 1] - x[0];
        let integral = |f: &dyn Fn(f64) -> f64| -> f64 {
            x.windows(2)
                .zip(z.windows(2))
                .map(|(xs, zs)| 0.5 * (xs[1] - xs[0]) * (f(zs[0]) + f(zs[1])))
                .sum::<f64>()
        };
        let mean = integral(&|v| v) / length;
        (integral(&|v| (v - mean) * (v - mean)) / length).sqrt()
    }
}

/// The slopes z'(x_i) of the natural cubic spline through the points: the curvature z'' is
/// continuous at every point and 0 at the two ends. For each inner point i (h_i = x_(i+1) − x_i,
/// d_i = (z_(i+1) − z_i)/h_i):
/// h_i m_(i−1) + 2 (h_(i−1) + h_i) m_i + h_(i−1) m_(i+1) = 3 (h_i d_(i−1) + h_(i−1) d_i);
/// at the ends 2 m_0 + m_1 = 3 d_0 and m_(n−2) + 2 m_(n−1) = 3 d_(n−2). The system is strictly
/// diagonally dominant: solved by Thomas's algorithm without pivoting, in O(n).
fn spline_slopes(x: &[f64], z: &[f64]) -> Vec<f64> {
    let n = x.len();
    let h = |i: usize| x[i + 1] - x[i];
    let d = |i: usize| (z[i + 1] - z[i]) / h(i);
    // Row i: lower[i] m_(i−1) + diagonal[i] m_i + upper[i] m_(i+1) = right[i].
    let mut lower = vec![0.0; n];
    let mut diagonal = vec![0.0; n];
    let mut upper = vec![0.0; n];
    let mut right = vec![0.0; n];
    (diagonal[0], upper[0], right[0]) = (2.0, 1.0, 3.0 * d(0));
    for i in 1..n - 1 {
        lower[i] = h(i);
        diagonal[i] = 2.0 * (h(i - 1) + h(i));
        upper[i] = h(i - 1);
        right[i] = 3.0 * (h(i) * d(i - 1) + h(i - 1) * d(i));
    }
    (lower[n - 1], diagonal[n - 1], right[n - 1]) = (1.0, 2.0, 3.0 * d(n - 2));
    // Forward elimination, then back substitution.
    for i in 1..n {
        let factor = lower[i] / diagonal[i - 1];
        diagonal[i] -= factor * upper[i - 1];
        right[i] -= factor * right[i - 1];
    }
    let mut slopes = vec![0.0; n];
    slopes[n - 1] = right[n - 1] / diagonal[n - 1];
    for i in (0..n - 1).rev() {
        slopes[i] = (right[i] - upper[i] * slopes[i + 1]) / diagonal[i];
    }
    slopes
}

/// An I/O error in words without Rust's " (os error 2)".
fn io_reason(error: &std::io::Error) -> String {
    let text = error.to_string();
    match text.find(" (os error") {
        Some(end) => text[..end].to_string(),
        None => text,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn refusal(text: &str) -> FileError {
        parse(text.as_bytes()).expect_err("a refusal")
    }

    #[test]
    fn a_file_with_header_comments_and_mixed_separators_parses() {
        let text = "# measured 2026-12-01\n\ndistance [m]; z [m]\n0, 0.001\n1.5;-2e-4\r\n\
                    # a comment between points\n3\t0\n4.5   1e-3\n  6 , 0.0 \n";
        let (x, z) = parse(text.as_bytes()).unwrap();
        assert_eq!(x, [0.0, 1.5, 3.0, 4.5, 6.0]);
        assert_eq!(z, [0.001, -2e-4, 0.0, 1e-3, 0.0]);
    }

    #[test]
    fn each_bad_file_is_refused_with_its_line_and_reason() {
        let cases: [(&str, Option<usize>, &str); 11] = [
            (
                "0,0\n1,0\n2,0\n# c\n12.5,0\n3,0\n12.0,0\n",
                Some(6),
                "distance 3 m is not above the previous 12.5 m",
            ),
            (
                "0,0\n1,0\n1,0\n2,0\n",
                Some(3),
                "distance 1 m is not above the previous 1 m",
            ),
            (
                "x,z\n0,0\nabc,0\n2,0\n3,0\n",
                Some(3),
                "distance \"abc\" is not a number",
            ),
            (
                "0,0\n1,0.1x\n2,0\n3,0\n",
                Some(2),
                "irregularity \"0.1x\" is not a number",
            ),
            (
                "0,0\n1,NaN\n2,0\n3,0\n",
                Some(2),
                "irregularity \"NaN\" is not finite",
            ),
            ("0,0\ninf,0\n", Some(2), "distance \"inf\" is not finite"),
            (
                "0,0\n1,0,7\n2,0\n3,0\n",
                Some(2),
                "holds 3 fields; expected 2",
            ),
            (
                "0;0,5\n",
                Some(1),
                "holds 3 fields; expected 2, distance and irregularity (decimal",
            ),
            (
                "0,0\n1,0.2\n2,0\n3,0\n",
                Some(2),
                "irregularity 0.2 m exceeds 0.1 m in magnitude",
            ),
            (
                "distance,z\n0,0\n1,0\n",
                None,
                "holds 2 points; at least 4 are needed",
            ),
            // A header only as the first line that is not a comment.
            (
                "0,0\ndistance,z\n1,0\n",
                Some(2),
                "distance \"distance\" is not a number",
            ),
        ];
        for (text, line, reason) in cases {
            let error = refusal(text);
            assert_eq!(error.line, line, "{text:?}: {error:?}");
            assert!(error.reason.starts_with(reason), "{text:?}: {error:?}");
        }
        assert_eq!(
            refusal("").reason,
            "holds 0 points; at least 4 are needed (the cubic interpolation's four)"
        );
        let invalid_utf8: &[u8] = b"0,0\n1,\xff\n";
        assert_eq!(parse(invalid_utf8).unwrap_err().line, Some(2));
    }

    #[test]
    fn missing_files_and_foreign_hosts_are_refused_in_words() {
        let error = MeasuredTrack::read("/nonexistent/track.csv").unwrap_err();
        assert_eq!(
            (error.line, error.reason.as_str()),
            (None, "cannot be read: No such file or directory")
        );
        let error = MeasuredTrack::read("no-such-track.csv").unwrap_err();
        assert!(
            error
                .reason
                .starts_with("cannot be read (relative to the working directory "),
            "{error:?}"
        );
        assert!(
            MeasuredTrack::read("file://server/share/x.csv")
                .unwrap_err()
                .reason
                .contains("\"server\"")
        );
    }

    #[test]
    fn file_uris_name_local_paths() {
        for (uri, path) in [
            ("/data/t.csv", "/data/t.csv"),
            ("data/t.csv", "data/t.csv"),
            ("file:///data/t.csv", "/data/t.csv"),
            ("file://localhost/data/my%20track.csv", "/data/my track.csv"),
            ("file:/data/t.csv", "/data/t.csv"),
        ] {
            assert_eq!(resolve(uri).unwrap(), PathBuf::from(path), "{uri}");
        }
        assert!(resolve("file:///data/%zz.csv").is_err());
    }

    /// The curvature is continuous at every point (C²) and 0 at the ends (natural spline).
    #[test]
    fn the_curvature_is_continuous_and_zero_at_the_ends() {
        let x: Vec<f64> = (0..40)
            .map(|k| k as f64 * 0.25 + 0.05 * (k % 3) as f64)
            .collect();
        let z: Vec<f64> = x.iter().map(|&x| 1e-3 * (1.3 * x).sin()).collect();
        let track = MeasuredTrack::new(x.clone(), z);
        let e = 1e-6;
        let curvature = |x: f64| (track.slope(x + e) - track.slope(x - e)) / (2.0 * e);
        for &knot in &x[2..x.len() - 2] {
            let (left, right) = (curvature(knot - 1e-4), curvature(knot + 1e-4));
            assert!((left - right).abs() < 1e-6, "at {knot}: {left} {right}");
        }
        assert!(curvature(x[0] + 2e-6).abs() < 1e-5);
        assert!(curvature(x[x.len() - 1] - 2e-6).abs() < 1e-5);
    }

    /// Exact at the points, C¹, the slope is the derivative, accurate on unequal spacing, and
    /// the end values hold outside.
    /// The interval found from the mean spacing is the binary search's, on even and on very
    /// uneven spacing (clustered points, a long gap).
    #[test]
    fn the_interval_is_the_binary_searchs() {
        let even: Vec<f64> = (0..200).map(|i| 0.25 * i as f64).collect();
        let mut uneven: Vec<f64> = (0..100).map(|i| 0.001 * i as f64).collect();
        uneven.extend((0..100).map(|i| 50.0 + 0.5 * i as f64));
        for distances in [even, uneven] {
            let values = distances.iter().map(|x| 1e-3 * (0.3 * x).sin()).collect();
            let track = MeasuredTrack::new(distances.clone(), values);
            let last = distances[distances.len() - 1];
            for k in 0..5000 {
                let x = last * k as f64 / 5000.0;
                let (i, _, _) = track.piece(x).unwrap();
                assert_eq!(i, distances.partition_point(|&d| d <= x) - 1, "x = {x}");
            }
        }
    }

    #[test]
    fn the_curve_passes_the_points_and_holds_its_ends() {
        let profile = |x: f64| 1e-3 * (0.7 * x).sin() + 2e-4 * (2.3 * x).cos();
        let points = |h: f64| {
            // Spacing alternating between 0.6 h and 1.4 h.
            let mut x = vec![-1.0];
            while *x.last().unwrap() < 12.0 {
                let k = x.len();
                x.push(x[k - 1] + if k % 2 == 0 { 0.6 * h } else { 1.4 * h });
            }
            let z: Vec<f64> = x.iter().map(|&x| profile(x)).collect();
            MeasuredTrack::new(x, z)
        };
        let track = points(0.2);
        let (x, z) = track.points();
        for (xk, zk) in x.iter().zip(z) {
            assert_eq!(track.at(*xk), *zk);
        }
        let (first, last) = (x[0], x[x.len() - 1]);
        assert_eq!(track.at(first - 5.0), z[0]);
        assert_eq!(track.at(last + 5.0), z[z.len() - 1]);
        assert_eq!(
            (track.slope(first - 1.0), track.slope(last + 1.0)),
            (0.0, 0.0)
        );
        for k in 0..500 {
            let x = -0.9 + k as f64 * 0.0251;
            let e = 1e-7;
            let numeric = (track.at(x + e) - track.at(x - e)) / (2.0 * e);
            assert!((track.slope(x) - numeric).abs() < 1e-8, "at {x}");
        }
        // C¹ across a point: the slope from either side.
        let knot = x[10];
        assert!((track.slope(knot - 1e-12) - track.slope(knot)).abs() < 1e-9);
        // The error against the sampled curve falls as h⁴ inside (the natural ends cost some
        // accuracy near them): by more than 8 when h halves.
        let error = |h: f64| {
            let track = points(h);
            (0..2000)
                .map(|k| {
                    let x = k as f64 * 0.005;
                    (track.at(x) - profile(x)).abs()
                })
                .fold(0.0f64, f64::max)
        };
        let (coarse, fine) = (error(0.2), error(0.1));
        assert!(coarse < 2e-6 && fine < coarse / 8.0, "{coarse:e} {fine:e}");
    }

    #[test]
    fn the_standard_deviation_is_that_of_the_curve() {
        // A sine over whole periods: σ = A/√2.
        let x: Vec<f64> = (0..=4000).map(|k| k as f64 * 0.01).collect();
        let z: Vec<f64> = x
            .iter()
            .map(|&x| 2e-3 * (std::f64::consts::TAU * x / 4.0).sin() + 5e-4)
            .collect();
        let sigma = MeasuredTrack::new(x, z).standard_deviation();
        assert!((sigma / (2e-3 / 2f64.sqrt()) - 1.0).abs() < 1e-6, "{sigma}");
    }
}

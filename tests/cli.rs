//! The `wheelrail` command line as a user drives it.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use wheelrail::fmus::wheelrail::{self as variables, VARIABLES};

fn wheelrail(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_wheelrail")).args(args).output().expect("the wheelrail binary runs")
}

fn stdout(output: &Output) -> String {
    String::from_utf8(output.stdout.clone()).expect("UTF-8 stdout")
}

fn stderr(output: &Output) -> String {
    String::from_utf8(output.stderr.clone()).expect("UTF-8 stderr")
}

/// A fresh, empty directory of this test's own.
fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("wheelrail-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn entries(dir: &Path) -> Vec<String> {
    std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect()
}

/// Header and rows of a CSV as numbers.
fn parse_csv(text: &str) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut lines = text.lines();
    let header = lines.next().expect("a header").split(',').map(String::from).collect::<Vec<_>>();
    let rows = lines
        .map(|line| line.split(',').map(|x| x.parse::<f64>().unwrap_or_else(|_| panic!("'{x}' is not a number"))).collect::<Vec<_>>())
        .collect();
    (header, rows)
}

fn column(header: &[String], name: &str) -> usize {
    header.iter().position(|h| h == name).unwrap_or_else(|| panic!("no column {name}"))
}

fn expected_header() -> String {
    let names: Vec<&str> = variables::outputs().map(|v| v.name).collect();
    format!("time,{}", names.join(","))
}

/// A value the command refused: exit 2, one line `wheelrail: error: …` naming `needle`, nothing on stdout.
fn assert_refused(output: &Output, needle: &str) {
    assert_eq!(output.status.code(), Some(2), "exit code; stderr: {}", stderr(output));
    let message = stderr(output);
    assert_eq!(message.trim_end().lines().count(), 1, "one line on stderr: {message}");
    assert!(message.starts_with("wheelrail: error: "), "our own error: {message}");
    assert!(message.contains(needle), "stderr should name '{needle}': {message}");
    assert!(output.stdout.is_empty(), "nothing on stdout: {}", stdout(output));
}

/// A command line clap refused: exit 2, clap's `error: …` (and its hint lines) naming `needle`,
/// nothing on stdout.
fn assert_usage_error(output: &Output, needle: &str) {
    assert_eq!(output.status.code(), Some(2), "exit code; stderr: {}", stderr(output));
    let message = stderr(output);
    assert!(message.starts_with("error: "), "clap's usage error: {message}");
    assert!(message.contains(needle), "stderr should name '{needle}': {message}");
    assert!(output.stdout.is_empty(), "nothing on stdout: {}", stdout(output));
}

#[test]
fn header_is_time_and_every_output_in_table_order() {
    let out = wheelrail(&["simulate", "--stop-time", "0.001"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = stdout(&out);
    assert_eq!(text.lines().next().unwrap(), expected_header());
    assert_eq!(text.lines().next().unwrap().split(',').count(), 1 + variables::outputs().count());
}

#[test]
fn first_row_is_the_static_state() {
    let out = wheelrail(&["simulate", "--stop-time", "0.001"]);
    let (header, rows) = parse_csv(&stdout(&out));
    let first = &rows[0];
    assert_eq!(first[column(&header, "time")], 0.0);
    let load = wheelrail::Inputs::default().static_load;
    let force = first[column(&header, "contactForce")];
    assert!((force - load).abs() <= 1e-9 * load, "static contact force {force} vs load {load}");
    assert!((first[column(&header, "suspensionForce")] - load).abs() <= 1e-9 * load);
    assert_eq!(first[column(&header, "contactLost")], 0.0);
    assert_eq!(first[column(&header, "wheelVelocity")], 0.0);
    assert_eq!(first[column(&header, "distance")], 0.0);
    // 1.285 mm at mid-span (SPEC §4).
    let rail = first[column(&header, "railDisplacement")];
    assert!((rail - 1.285e-3).abs() < 0.005e-3, "static rail deflection {rail}");
}

#[test]
fn default_run_has_a_row_per_interval_ending_at_the_stop_time() {
    let out = wheelrail(&["simulate"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let (header, rows) = parse_csv(&stdout(&out));
    assert_eq!(rows.len(), 201, "t = 0 and 200 intervals of 0.1 ms");
    let t = column(&header, "time");
    for (k, row) in rows.iter().enumerate() {
        assert_eq!(row.len(), header.len());
        assert!((row[t] - k as f64 * 1e-4).abs() < 1e-15, "row {k} at t = {}", row[t]);
    }
    assert!((rows[200][t] - 0.02).abs() < 1e-15);
    // Booleans are 0/1.
    let lost = column(&header, "contactLost");
    assert!(rows.iter().all(|r| r[lost] == 0.0 || r[lost] == 1.0));
    // The flat hits: the peak is the paper case's (SPEC §4: ≈ 147.4 kN at Δt = 0.1 ms).
    let force = column(&header, "contactForce");
    let peak = rows.iter().map(|r| r[force]).fold(f64::MIN, f64::max);
    assert!((peak - 147.4e3).abs() < 0.01 * 147.4e3, "peak {peak}");
}

#[test]
fn a_stop_time_off_the_grid_ends_with_a_shorter_interval() {
    let out = wheelrail(&["simulate", "--stop-time", "0.00125", "--output-interval", "5e-4"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let (header, rows) = parse_csv(&stdout(&out));
    let t = column(&header, "time");
    let times: Vec<f64> = rows.iter().map(|r| r[t]).collect();
    assert_eq!(times.len(), 4);
    assert!((times[3] - 0.00125).abs() < 1e-15, "{times:?}");
}

#[test]
fn static_load_changes_the_first_row() {
    let out = wheelrail(&["simulate", "--stop-time", "0.001", "--set", "staticLoad=50000"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let (header, rows) = parse_csv(&stdout(&out));
    let force = rows[0][column(&header, "contactForce")];
    assert!((force - 50_000.0).abs() <= 1e-9 * 50_000.0, "{force}");
}

#[test]
fn parameters_of_every_type_can_be_set() {
    let out = wheelrail(&[
        "simulate",
        "--stop-time=0.001",
        "--set=track.supportCount=30",
        "--set",
        "contact.moving=false",
        "--set",
        "rail.beam=euler",
        "--set",
        "flat.shape=1",
        "--set",
        "contact.position=0",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let (header, rows) = parse_csv(&stdout(&out));
    // Above a support the static rail deflection is 1.280 mm (SPEC §4).
    let rail = rows[0][column(&header, "railDisplacement")];
    assert!((rail - 1.280e-3).abs() < 0.005e-3, "static rail deflection above a support {rail}");
}

#[test]
fn unknown_name_is_refused_and_no_file_is_written() {
    let dir = scratch("unknown");
    let file = dir.join("out.csv");
    let out = wheelrail(&["simulate", "--set", "wheel.massPerLength=3", "--output", file.to_str().unwrap()]);
    assert_refused(&out, "wheel.massPerLength");
    assert!(entries(&dir).is_empty(), "no file, no temporary: {:?}", entries(&dir));
    // A file in a directory that does not exist yet: the directory is not created either.
    let nested = dir.join("results").join("out.csv");
    let out = wheelrail(&["simulate", "--set", "nonsense=1", "--output", nested.to_str().unwrap()]);
    assert_refused(&out, "nonsense");
    assert!(entries(&dir).is_empty());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn invalid_values_are_refused_with_their_name() {
    let dir = scratch("invalid");
    let file = dir.join("out.csv");
    let path = file.to_str().unwrap();
    let cases: &[(&[&str], &str)] = &[
        (&["--set", "wheel.mass=-1"], "wheel.mass"),
        (&["--set", "wheel.mass=heavy"], "wheel.mass"),
        (&["--set", "speed=nan"], "speed"),
        (&["--set", "speed=200"], "speed"),
        (&["--set", "staticLoad=-5"], "staticLoad"),
        (&["--set", "track.elementsPerBay=3"], "track.elementsPerBay"),
        (&["--set", "track.supportCount=2.5"], "track.supportCount"),
        (&["--set", "contact.moving=maybe"], "contact.moving"),
        (&["--set", "rail.beam=7"], "rail.beam"),
        (&["--set", "contact.position=1.5"], "contact.position"),
        (&["--set", "contactForce=1"], "contactForce"),
    ];
    // Refused by clap, before the model is touched: its own message, exit 2.
    let usage: &[(&[&str], &str)] = &[
        (&["--set", "speed"], "'speed' is not of the form NAME=VALUE"),
        (&["--output-interval", "0"], "--output-interval"),
        (&["--output-interval", "-1e-4"], "--output-interval"),
        (&["--output-interval", "fast"], "--output-interval"),
        (&["--stop-time", "inf"], "--stop-time"),
        (&["--stop-time", "-1"], "--stop-time"),
        (&["--stop-time"], "--stop-time"),
        (&["--frobnicate"], "--frobnicate"),
    ];
    for (extra, needle) in cases {
        let mut args = vec!["simulate", "--output", path];
        args.extend_from_slice(extra);
        let out = wheelrail(&args);
        assert_refused(&out, needle);
        assert!(entries(&dir).is_empty(), "{extra:?} left {:?}", entries(&dir));
    }
    for (extra, needle) in usage {
        let mut args = vec!["simulate", "-o", path];
        args.extend_from_slice(extra);
        assert_usage_error(&wheelrail(&args), needle);
        assert!(entries(&dir).is_empty(), "{extra:?} left {:?}", entries(&dir));
    }
    assert_usage_error(&wheelrail(&["simulate", "--stop-time", "0"]), "finite time > 0 s");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn output_file_holds_what_stdout_would() {
    let dir = scratch("output");
    let file = dir.join("sub").join("run.csv");
    let args = ["simulate", "--stop-time", "0.002", "--set", "speed=20"];
    let out = wheelrail(&[&args[..], &["--output", file.to_str().unwrap()]].concat());
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(out.stdout.is_empty());
    let written = std::fs::read_to_string(&file).unwrap();
    assert_eq!(written, stdout(&wheelrail(&args)));
    assert_eq!(entries(file.parent().unwrap()), vec!["run.csv".to_string()], "no temporary left");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn numbers_are_written_exactly() {
    // Every value the library computes appears bit for bit in the CSV.
    let out = wheelrail(&["simulate", "--stop-time", "0.0161", "--output-interval", "0.0161"]);
    let (header, rows) = parse_csv(&stdout(&out));
    let inputs = wheelrail::Inputs::default();
    let mut sim = wheelrail::Simulation::new(&wheelrail::Parameters::default(), &inputs).unwrap();
    sim.advance(0.0161, &inputs).unwrap();
    let o = sim.outputs();
    assert_eq!(rows[1][column(&header, "contactForce")].to_bits(), o.contact_force.to_bits());
    assert_eq!(rows[1][column(&header, "wheelVelocity")].to_bits(), o.wheel_velocity.to_bits());
    assert_eq!(rows[1][column(&header, "irregularity")].to_bits(), o.irregularity.to_bits());
    assert_eq!(rows[1][column(&header, "time")].to_bits(), sim.time().to_bits());
}

#[test]
fn variables_lists_every_variable() {
    let out = wheelrail(&["variables"]);
    assert!(out.status.success());
    let text = stdout(&out);
    assert_eq!(text.lines().count(), VARIABLES.len() + 1);
    for (line, v) in text.lines().skip(1).zip(VARIABLES) {
        assert!(line.starts_with(&format!("{} ", v.name)), "{line}");
        if let Some(unit) = v.unit {
            assert!(line.contains(&format!(" {unit} ")), "{line}");
        }
        assert!(line.ends_with(v.description), "{line}");
    }
}

#[test]
fn the_car_runs_from_the_command_line_with_its_outputs() {
    let out = wheelrail(&[
        "simulate",
        "--wheels",
        "4",
        "--set",
        "vehicle.model=2",
        "--set",
        "track.elementsPerBay=2",
        "--stop-time",
        "0.001",
        "--output-interval",
        "0.0005",
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = stdout(&out);
    let header: Vec<&str> = text.lines().next().unwrap().split(',').collect();
    for name in ["wheel[1].contactForce", "wheel[4].contactForce", "carBody.displacement", "carBody.acceleration", "bogie[2].pitch"] {
        assert!(header.contains(&name), "{name} in {header:?}");
    }
    assert_eq!(text.lines().count(), 4);
    // The car on one wheel is refused, naming vehicle.model.
    assert_refused(&wheelrail(&["simulate", "--set", "vehicle.model=2"]), "vehicle.model");
}

#[test]
fn help_and_bad_commands() {
    let out = wheelrail(&["--help"]);
    assert!(out.status.success());
    let help = stdout(&out);
    for command in ["simulate", "variables", "receptance", "irregularity", "bands"] {
        assert!(help.contains(&format!("\n  {command} ")), "{command} in {help}");
        let out = wheelrail(&[command, "--help"]);
        assert!(out.status.success(), "{command} --help");
        assert!(stdout(&out).contains(&format!("Usage: wheelrail {command} [OPTIONS]")), "{}", stdout(&out));
        assert_eq!(stdout(&wheelrail(&["help", command])), stdout(&out), "`help {command}` is `{command} --help`");
    }
    assert!(help.contains("Exit codes: 0 success, 1 an I/O error, 2 a bad command line or a refused value."));
    // The defaults are in the help.
    let simulate = stdout(&wheelrail(&["simulate", "--help"]));
    for default in ["[default: 0.02]", "[default: 0.0001]", "[default: 1]"] {
        assert!(simulate.contains(default), "{default} in {simulate}");
    }
    let version = wheelrail(&["--version"]);
    assert!(version.status.success());
    assert_eq!(stdout(&version), format!("wheelrail {}\n", env!("CARGO_PKG_VERSION")));
    assert_usage_error(&wheelrail(&["simulat"]), "simulat");
    let none = wheelrail(&[]);
    assert_eq!(none.status.code(), Some(2));
    assert!(stderr(&none).contains("Usage: wheelrail <COMMAND>"), "{}", stderr(&none));
    assert_usage_error(&wheelrail(&["variables", "--json"]), "--json");
}

#[test]
fn irregularity_writes_the_library_profile_bit_for_bit() {
    use wheelrail::irregularity::{IrregularityParameters, Spectrum, TrackIrregularity};
    let out = wheelrail(&[
        "irregularity",
        "--set",
        "irregularity.spectrum=germanHigh",
        "--set=irregularity.seed=7",
        "--length",
        "100",
        "--step=0.5",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let (header, rows) = parse_csv(&stdout(&out));
    assert_eq!(header, ["distance", "irregularity"]);
    assert_eq!(rows.len(), 201, "0, 0.5, …, 100 m");
    let rail = TrackIrregularity::new(&IrregularityParameters { spectrum: Spectrum::GermanHigh, seed: 7, ..Default::default() }).unwrap();
    for (j, row) in rows.iter().enumerate() {
        assert_eq!(row[0], j as f64 * 0.5);
        assert_eq!(row[1].to_bits(), rail.at(row[0]).to_bits(), "at {} m", row[0]);
    }
    assert!(rows.iter().any(|r| r[1] != 0.0));
    // A length off the step's grid ends with a row at the length itself; the defaults give
    // 1000 m at 0.25 m, and the default spectrum (none) a perfect rail.
    let (_, rows) =
        parse_csv(&stdout(&wheelrail(&["irregularity", "--set", "irregularity.spectrum=fra", "--length", "1.1", "--step", "0.5"])));
    assert_eq!(rows.iter().map(|r| r[0]).collect::<Vec<_>>(), [0.0, 0.5, 1.0, 1.1]);
    let (_, rows) = parse_csv(&stdout(&wheelrail(&["irregularity"])));
    assert_eq!(rows.len(), 4001);
    assert_eq!(rows[4000][0], 1000.0);
    assert!(rows.iter().all(|r| r[1] == 0.0));
}

#[test]
fn irregularity_refusals_name_the_value_and_write_nothing() {
    let dir = scratch("irregularity");
    let file = dir.join("rail.csv");
    let path = file.to_str().unwrap();
    let cases: &[(&[&str], &str)] = &[
        (&["--set", "irregularity.minWavelength=200"], "irregularity.minWavelength"),
        (&["--set", "irregularity.maxWavelength=-1"], "irregularity.maxWavelength"),
        (&["--set", "irregularity.fraClass=7"], "irregularity.fraClass"),
        (&["--set", "irregularity.scale=-2"], "irregularity.scale"),
        (&["--set", "irregularity.spectrum=pink"], "irregularity.spectrum"),
        (&["--set", "irregularity.spectrum=9"], "irregularity.spectrum"),
        (&["--set", "irregularity.seed=1.5"], "irregularity.seed"),
        (&["--set", "wheel.mass=-1"], "wheel.mass"),
        (&["--step", "1e-9"], "--step"),
    ];
    let usage: &[(&[&str], &str)] = &[
        (&["--length", "0"], "--length"),
        (&["--length", "inf"], "--length"),
        (&["--step", "-0.1"], "--step"),
        (&["--step", "small"], "--step"),
        (&["--points", "3"], "--points"),
    ];
    for (extra, needle) in cases {
        let mut args = vec!["irregularity", "--set", "irregularity.spectrum=germanLow", "--output", path];
        args.extend_from_slice(extra);
        assert_refused(&wheelrail(&args), needle);
        assert!(entries(&dir).is_empty(), "{extra:?} left {:?}", entries(&dir));
    }
    for (extra, needle) in usage {
        let mut args = vec!["irregularity", "--set", "irregularity.spectrum=germanLow", "--output", path];
        args.extend_from_slice(extra);
        assert_usage_error(&wheelrail(&args), needle);
        assert!(entries(&dir).is_empty(), "{extra:?} left {:?}", entries(&dir));
    }
    // The file holds what stdout would.
    let args = ["irregularity", "--set", "irregularity.spectrum=3", "--length", "20"];
    let out = wheelrail(&[&args[..], &["--output", path]].concat());
    assert!(out.status.success(), "{}", stderr(&out));
    assert_eq!(std::fs::read_to_string(&file).unwrap(), stdout(&wheelrail(&args)));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn several_wheels_use_the_n_wheel_fmu_names_and_match_the_library() {
    // `--wheels 4`: the columns of WheelRail4.fmu, and the library's four-wheel run to the bit.
    let output = wheelrail(&[
        "simulate",
        "--wheels",
        "4",
        "--set",
        "wheel[3].flat.depth=0.1e-3",
        "--stop-time",
        "0.01",
        "--output-interval",
        "5e-4",
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    let (header, rows) = parse_csv(&stdout(&output));
    let mut p = wheelrail::Parameters::with_wheels(4);
    p.wheels.sites[2].flat_depth = Some(0.1e-3);
    let inputs = wheelrail::Inputs::default();
    let mut sim = wheelrail::Simulation::new(&p, &inputs).unwrap();
    for row in &rows[1..] {
        sim.advance(5e-4, &inputs).unwrap();
        let o = sim.outputs();
        for i in 0..4 {
            let name = format!("wheel[{}].contactForce", i + 1);
            assert_eq!(row[column(&header, &name)].to_bits(), o.wheels[i].contact_force.to_bits(), "{name} at t = {}", row[0]);
        }
    }
    assert!(!header.iter().any(|h| h == "contactForce"), "no single-wheel names with --wheels 4");
    // A name of another wheel count, and a wheel count out of range, are refused.
    assert_refused(&wheelrail(&["simulate", "--wheels", "2", "--set", "wheel[3].offset=19"]), "unknown variable 'wheel[3].offset'");
    assert_usage_error(&wheelrail(&["simulate", "--wheels", "9"]), "invalid value '9' for '--wheels <N>'");
    assert_refused(&wheelrail(&["simulate", "--wheels", "4", "--set", "wheel[2].offset=0"]), "wheel[2].offset");
}

#[test]
fn variables_lists_the_table_of_any_served_fmu() {
    use wheelrail::fmi::docs::{markdown_of, text_of};
    // WheelRail is the default: `--fmu WheelRail` prints what `variables` does, byte for byte.
    assert_eq!(stdout(&wheelrail(&["variables", "--fmu", "WheelRail"])), stdout(&wheelrail(&["variables"])));
    assert_eq!(stdout(&wheelrail(&["variables", "--fmu=WheelRail", "--markdown"])), stdout(&wheelrail(&["variables", "--markdown"])));
    let mut names = Vec::new();
    for fmu in wheelrail::fmus::all() {
        let name = fmu.identity().model_identifier;
        names.push(name);
        let text = wheelrail(&["variables", "--fmu", name]);
        assert!(text.status.success(), "{name}: {}", stderr(&text));
        assert_eq!(stdout(&text), text_of(fmu.variables()), "{name}");
        let markdown = wheelrail(&["variables", "--markdown", "--fmu", name]);
        assert_eq!(stdout(&markdown), markdown_of(fmu.variables()), "{name}");
    }
    for name in ["WheelRail", "WheelRail4", "Vehicle", "WheelRail2", "WheelRail8"] {
        assert!(names.contains(&name), "{name} is served");
    }
    // An unknown name is refused with the list of names.
    let out = wheelrail(&["variables", "--fmu", "WheelRail9"]);
    assert_usage_error(&out, "WheelRail9");
    for name in names {
        assert!(stderr(&out).contains(name), "{name} listed: {}", stderr(&out));
    }
}

#[test]
fn a_closed_pipe_on_stdout_is_success() {
    use std::io::Read;
    use std::process::Stdio;
    // `wheelrail simulate … | head -c 100`: the reader goes away long before the run ends.
    let mut child = Command::new(env!("CARGO_BIN_EXE_wheelrail"))
        .args(["simulate", "--stop-time", "0.5"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the wheelrail binary runs");
    let mut first = [0u8; 100];
    child.stdout.take().unwrap().read_exact(&mut first).unwrap();
    let out = child.wait_with_output().unwrap();
    assert!(out.status.success(), "exit {:?}: {}", out.status.code(), stderr(&out));
    assert!(out.stderr.is_empty(), "{}", stderr(&out));
    assert!(first.starts_with(b"time,"));
}

#[test]
fn docs_cli_md_shows_the_help_the_cli_prints() {
    // Every block of docs/cli.md between `<!-- help:begin wheelrail ARGS -->` and
    // `<!-- help:end -->` is a ```text fence holding what `wheelrail ARGS` prints (trailing
    // spaces dropped).
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/cli.md");
    let page = std::fs::read_to_string(path).expect("docs/cli.md");
    let (begin, end) = ("<!-- help:begin wheelrail ", "<!-- help:end -->");
    let mut rest = page.as_str();
    let mut checked = Vec::new();
    while let Some(found) = rest.find(begin) {
        let after = &rest[found + begin.len()..];
        let close = after.find(" -->").expect("the help:begin marker is closed");
        let args: Vec<&str> = after[..close].split_whitespace().collect();
        let body = &after[close + " -->\n".len()..];
        let stop = body.find(end).unwrap_or_else(|| panic!("the help block of {args:?} has no {end}"));
        let printed = stdout(&wheelrail(&args));
        let printed: Vec<&str> = printed.trim_end().lines().map(str::trim_end).collect();
        let expected = format!("```text\n{}\n```\n", printed.join("\n"));
        assert!(body[..stop] == expected, "docs/cli.md: the help of `wheelrail {}` is stale; it should read:\n{expected}", args.join(" "));
        checked.push(args.join(" "));
        rest = &body[stop..];
    }
    for command in ["--help", "simulate --help", "variables --help", "receptance --help", "irregularity --help", "bands --help"] {
        assert!(checked.iter().any(|c| c == command), "docs/cli.md shows `wheelrail {command}`");
    }
}

// --- bands -------------------------------------------------------------------------------

/// A CSV `time,NAME` of `samples` rows at `time_step` from t = 0, the values `signal(t)`.
fn write_record(path: &Path, name: &str, samples: usize, time_step: f64, signal: impl Fn(f64) -> f64) {
    let mut text = format!("time,{name}\n");
    for j in 0..samples {
        let t = j as f64 * time_step;
        text.push_str(&format!("{t},{}\n", signal(t)));
    }
    std::fs::write(path, text).unwrap();
}

/// (nominal band centre, level) of every row of `wheelrail bands` output.
fn band_rows(text: &str) -> Vec<(f64, f64)> {
    let (header, rows) = parse_csv(text);
    assert_eq!(&header[..4], ["band", "centre", "lower", "upper"]);
    rows.iter().map(|r| (r[0], r[4])).collect()
}

#[test]
fn bands_of_two_sines_on_dft_bins_are_their_mean_squares() {
    // 4 s at 1 ms: bins 0.25 Hz apart, Nyquist 500 Hz above the 400 Hz band's upper edge 446.7 Hz.
    // 1 kN at 10 Hz (bin 40) and 50 N at 100 Hz (bin 400), on a static load the mean removal takes out.
    let dir = scratch("bands");
    let record = dir.join("run.csv");
    let (a1, a2) = (1000.0, 50.0);
    let pi2 = 2.0 * std::f64::consts::PI;
    write_record(&record, "groundForce", 4000, 1e-3, |t| 61128.6 + a1 * (pi2 * 10.0 * t).sin() + a2 * (pi2 * 100.0 * t + 0.3).cos());
    let input = record.to_str().unwrap();
    let out = wheelrail(&["bands", "--input", input, "--column", "groundForce"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = stdout(&out);
    assert_eq!(text.lines().next().unwrap(), "band,centre,lower,upper,groundForce_dB_re_1_N");
    let rows = band_rows(&text);
    assert_eq!(rows.len(), 21, "4 … 400 Hz");
    assert_eq!((rows[0].0, rows[20].0), (4.0, 400.0));
    let level = |band: f64| rows.iter().find(|r| r.0 == band).unwrap().1;
    let expected = |a: f64| 10.0 * (a * a / 2.0).log10();
    assert!((level(10.0) - expected(a1)).abs() < 0.01, "10 Hz: {} dB against {} dB", level(10.0), expected(a1));
    assert!((level(100.0) - expected(a2)).abs() < 0.01, "100 Hz: {} dB against {} dB", level(100.0), expected(a2));
    for (band, l) in &rows {
        if *band != 10.0 && *band != 100.0 {
            assert!(*l < expected(a2) - 100.0, "{band} Hz band reads {l} dB");
        }
    }
    // A window of whole periods gives the same levels; --from/--to choose the bands; -o a file.
    let file = dir.join("out").join("levels.csv");
    let args = ["bands", "--input", input, "--column=groundForce", "--start", "1", "--end=2.999", "--from", "8", "--to", "125"];
    let out = wheelrail(&[&args[..], &["-o", file.to_str().unwrap()]].concat());
    assert!(out.status.success(), "{}", stderr(&out));
    let window = band_rows(&std::fs::read_to_string(&file).unwrap());
    assert_eq!(window.first().unwrap().0, 8.0);
    assert_eq!(window.last().unwrap().0, 125.0);
    let level = |band: f64| window.iter().find(|r| r.0 == band).unwrap().1;
    assert!((level(10.0) - expected(a1)).abs() < 0.01 && (level(100.0) - expected(a2)).abs() < 0.01, "{window:?}");
    assert_eq!(std::fs::read_to_string(&file).unwrap(), stdout(&wheelrail(&args)));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bands_take_the_reference_of_the_quantity_or_the_one_given() {
    let dir = scratch("bands-reference");
    let pi2 = 2.0 * std::f64::consts::PI;
    for (column, header) in [
        ("wheelVelocity", "wheelVelocity_dB_re_1e-9_m/s"),
        ("carBody.acceleration", "carBody.acceleration_dB_re_1e-6_m/s^2"),
        ("wheel[2].contactForce", "wheel[2].contactForce_dB_re_1_N"),
    ] {
        let record = dir.join("r.csv");
        write_record(&record, column, 2000, 1e-3, |t| 1e-3 * (pi2 * 20.0 * t).sin());
        let out = wheelrail(&["bands", "--input", record.to_str().unwrap(), "--column", column]);
        assert!(out.status.success(), "{column}: {}", stderr(&out));
        assert_eq!(stdout(&out).lines().next().unwrap(), format!("band,centre,lower,upper,{header}"));
    }
    // Any other quantity needs --reference; its unit is the table's.
    let record = dir.join("d.csv");
    write_record(&record, "railDisplacement", 2000, 1e-3, |t| 1e-6 * (pi2 * 20.0 * t).sin());
    let path = record.to_str().unwrap();
    assert_refused(&wheelrail(&["bands", "--input", path, "--column", "railDisplacement"]), "--reference");
    let out = wheelrail(&["bands", "--input", path, "--column", "railDisplacement", "--reference", "1e-12"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = stdout(&out);
    assert_eq!(text.lines().next().unwrap(), "band,centre,lower,upper,railDisplacement_dB_re_1e-12_m");
    let level = band_rows(&text).iter().find(|r| r.0 == 20.0).unwrap().1;
    let expected = 10.0 * ((1e-6f64 * 1e-6 / 2.0) / (1e-12 * 1e-12)).log10();
    assert!((level - expected).abs() < 0.01, "{level} dB against {expected} dB");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bands_of_a_simulated_record() {
    // What `simulate` writes is what `bands` reads: 1 s of the paper case, bins 1 Hz apart.
    let dir = scratch("bands-simulated");
    let run = dir.join("run.csv");
    let out = wheelrail(&["simulate", "--stop-time", "1", "--output", run.to_str().unwrap()]);
    assert!(out.status.success(), "{}", stderr(&out));
    for column in ["contactForce", "groundForce"] {
        let out = wheelrail(&["bands", "--input", run.to_str().unwrap(), "--column", column]);
        assert!(out.status.success(), "{column}: {}", stderr(&out));
        let rows = band_rows(&stdout(&out));
        assert_eq!(rows.len(), 21);
        assert!(rows.iter().all(|(_, level)| level.is_finite()), "{column}: {rows:?}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bands_refusals_name_the_problem_and_write_nothing() {
    let dir = scratch("bands-refused");
    let good = dir.join("good.csv");
    write_record(&good, "groundForce", 4000, 1e-3, |t| (2.0 * std::f64::consts::PI * 10.0 * t).sin());
    let write = |name: &str, text: &str| {
        let path = dir.join(name);
        std::fs::write(&path, text).unwrap();
        path.to_str().unwrap().to_string()
    };
    let lines: Vec<String> = std::fs::read_to_string(&good).unwrap().lines().map(String::from).collect();
    let mut uneven = lines.clone();
    uneven[101] = "0.1005,0".into(); // line 102, the 101st sample
    let uneven = write("uneven.csv", &(uneven.join("\n") + "\n"));
    let mut word = lines.clone();
    word[50] = "0.049,heavy".into();
    let word = write("word.csv", &(word.join("\n") + "\n"));
    let no_time = write("no-time.csv", "t,groundForce\n0,1\n0.001,2\n");
    let short = write("short.csv", &(lines[..501].join("\n") + "\n")); // 0.5 s: bins 2 Hz apart
    let good = good.to_str().unwrap().to_string();
    let out_file = dir.join("levels.csv");
    let cases: &[(&[&str], &str)] = &[
        (&["--input", &good, "--column", "contactForce"], "no column `contactForce`"),
        (&["--input", &no_time, "--column", "groundForce"], "no column `time`"),
        (&["--input", &word, "--column", "groundForce"], "line 51: 'heavy' in column groundForce is not a finite number"),
        (&["--input", &uneven, "--column", "groundForce"], "not evenly spaced: line 102 (time 0.1005 s)"),
        (&["--input", &short, "--column", "groundForce"], "5 Hz band"),
        (&["--input", &good, "--column", "groundForce", "--to", "500"], "Nyquist frequency 500 Hz"),
        (&["--input", &good, "--column", "groundForce", "--start", "2", "--end", "1"], "not before"),
        (&["--input", &good, "--column", "groundForce", "--start", "3.9985"], "the record from 3.9985 s on holds 1 sample(s)"),
        (&["--input", &good, "--column", "groundForce", "--from", "4.1", "--to", "4.9"], "no nominal one-third-octave centre"),
    ];
    for (extra, needle) in cases {
        let args = [&["bands", "--output", out_file.to_str().unwrap()][..], extra].concat();
        assert_refused(&wheelrail(&args), needle);
        assert!(!out_file.exists(), "{extra:?} wrote {}", out_file.display());
    }
    // The uneven record is fine up to the row before its uneven step.
    assert!(wheelrail(&["bands", "--input", &uneven, "--column", "groundForce", "--end", "0.1", "--from", "10", "--to", "10"])
        .status
        .success());
    let usage: &[(&[&str], &str)] = &[
        (&["--input", &good], "--column"),
        (&["--column", "groundForce"], "--input"),
        (&["--input", &good, "--column", "groundForce", "--from", "0"], "--from"),
        (&["--input", &good, "--column", "groundForce", "--reference", "-1"], "--reference"),
        (&["--input", &good, "--column", "groundForce", "--start", "soon"], "--start"),
    ];
    for (extra, needle) in usage {
        assert_usage_error(&wheelrail(&[&["bands"][..], extra].concat()), needle);
    }
    // A file that cannot be read is an I/O error.
    let missing = dir.join("missing.csv");
    let out = wheelrail(&["bands", "--input", missing.to_str().unwrap(), "--column", "groundForce"]);
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    assert!(stderr(&out).starts_with("wheelrail: error: cannot read"), "{}", stderr(&out));
    std::fs::remove_dir_all(&dir).unwrap();
}

// --- --track ----------------------------------------------------------------------------

/// The design files of tracks/, sorted.
fn design_files() -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tracks");
    let mut files: Vec<PathBuf> =
        std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().path()).filter(|p| p.extension().is_some_and(|e| e == "toml")).collect();
    files.sort();
    assert!(files.len() >= 7, "{files:?}");
    files
}

/// A discrete design (soft pads, heavy blocks, no ballast mass) as a file's text and as the
/// `--set NAME=VALUE` of each value.
fn soft_design() -> (String, Vec<String>) {
    let values = [
        ("track.support", "1"),
        ("pad.stiffness", "60.0e6"),
        ("pad.damping", "12.5e3"),
        ("block.mass", "150"),
        ("ballast.stiffness", "30.0e6"),
        ("ballast.damping", "9.5e3"),
        ("ballast.mass", "0.0"),
        ("ballast.shearStiffness", "0.0"),
        ("ballast.shearDamping", "0.0"),
        ("subgrade.stiffness", "0.0"),
        ("subgrade.damping", "0.0"),
    ];
    let mut text = String::from("# a test design\n[design]\nname = \"soft\"\ndescription = \"soft pads, heavy blocks\"\n");
    let mut sets = Vec::new();
    let mut table = "";
    for (name, value) in values {
        let (first, rest) = name.split_once('.').unwrap();
        if first != table {
            text.push_str(&format!("\n[{first}]\n"));
            table = first;
        }
        text.push_str(&format!("{rest} = {value}   # [unit] source\n"));
        sets.push(format!("{name}={value}"));
    }
    (text, sets)
}

#[test]
fn a_track_file_is_the_sets_of_its_values() {
    let dir = scratch("track");
    let (text, sets) = soft_design();
    let file = dir.join("soft.toml");
    std::fs::write(&file, text).unwrap();
    let track = file.to_str().unwrap();
    let with_sets = |command: &[&str], extra: &[&str]| -> Output {
        let mut args: Vec<&str> = command.to_vec();
        for set in &sets {
            args.extend(["--set", set.as_str()]);
        }
        args.extend_from_slice(extra);
        wheelrail(&args)
    };
    for command in [
        &["simulate", "--stop-time", "0.002"][..],
        &["receptance", "--points", "41"],
        &["simulate", "--wheels", "2", "--stop-time", "0.001"],
        &["simulate", "--wheelsets", "2", "--stop-time", "0.001"],
    ] {
        let by_file = wheelrail(&[command, &["--track", track]].concat());
        assert!(by_file.status.success(), "{command:?}: {}", stderr(&by_file));
        let by_sets = with_sets(command, &[]);
        assert!(by_sets.status.success(), "{}", stderr(&by_sets));
        assert_eq!(stdout(&by_file), stdout(&by_sets), "{command:?}: --track is its --sets");
        assert_ne!(stdout(&by_file), stdout(&wheelrail(command)), "{command:?}: the design changes the run");
    }
    // A --set overrides the file, wherever it stands on the command line.
    let overridden = wheelrail(&["receptance", "--points", "41", "--set", "pad.stiffness=115.2e6", "--track", track]);
    assert!(overridden.status.success(), "{}", stderr(&overridden));
    assert_eq!(stdout(&overridden), stdout(&with_sets(&["receptance", "--points", "41"], &["--set", "pad.stiffness=115.2e6"])));
    // The paper's design is the default track.
    let paper = Path::new(env!("CARGO_MANIFEST_DIR")).join("tracks/biblock-paper.toml");
    let by_file = wheelrail(&["simulate", "--track", paper.to_str().unwrap()]);
    assert!(by_file.status.success(), "{}", stderr(&by_file));
    assert_eq!(stdout(&by_file), stdout(&wheelrail(&["simulate"])), "biblock-paper.toml is the default track");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn every_design_of_tracks_runs() {
    for file in design_files() {
        let track = file.to_str().unwrap();
        let out = wheelrail(&["receptance", "--points", "3", "--track", track]);
        assert!(out.status.success(), "{track}: {}", stderr(&out));
        assert_eq!(stdout(&out).lines().count(), 4, "{track}");
        let out = wheelrail(&["simulate", "--wheels", "2", "--stop-time", "2e-4", "--track", track]);
        assert!(out.status.success(), "{track}: {}", stderr(&out));
    }
}

#[test]
fn track_file_refusals_name_the_file_the_name_and_the_reason() {
    let dir = scratch("track-refused");
    let (good, _) = soft_design();
    let out_file = dir.join("run.csv");
    let cases: Vec<(String, &str)> = vec![
        (format!("{good}\n[ballast2]\nstiffness = 1.0\n"), "'ballast2.stiffness' is not a track design name"),
        (format!("{good}\n[wheel]\nmass = 300.0\n"), "'wheel.mass' is not a track design name"),
        (good.replace("stiffness = 60.0e6", "stiffness = \"soft\""), "'pad.stiffness' = \"soft\" is not a number"),
        (good.replace("mass = 150", "mass = true"), "'block.mass' = true is not a number"),
        (good.replace("damping = 12.5e3", "damping = 12.5e3 N"), "not valid TOML"),
        (good.replace("damping = 12.5e3   # [unit] source\n", ""), "'pad.damping' is missing"),
        (good.replace("stiffness = 60.0e6", "stiffness = -1.0"), "'pad.stiffness' = -1 is refused"),
        (format!("{good}\n[slab]\nlength = 0.0\n"), "'slab.length' must not be given"),
    ];
    for (k, (text, needle)) in cases.iter().enumerate() {
        let file = dir.join(format!("design{k}.toml"));
        std::fs::write(&file, text).unwrap();
        let shown = file.to_str().unwrap();
        for command in ["simulate", "receptance"] {
            let out = wheelrail(&[command, "--track", shown, "--output", out_file.to_str().unwrap()]);
            assert_refused(&out, needle);
            assert!(stderr(&out).contains(&format!("{shown}: ")), "names the file: {}", stderr(&out));
            assert!(!out_file.exists());
        }
    }
    // A file that cannot be read is an I/O error.
    let out = wheelrail(&["receptance", "--track", dir.join("none.toml").to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    assert!(stderr(&out).starts_with("wheelrail: error: ") && stderr(&out).contains("cannot be read"), "{}", stderr(&out));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn supports_adds_every_rail_seats_ground_force() {
    // SPEC §8.2: `--supports` adds support[k].groundForce for the supports of the track proper
    // (track.supportCount of them); the support under the wheel carries the most, and with the
    // absorbing supports' share they make up groundForce (Σ Q at rest).
    let output = wheelrail(&["simulate", "--supports", "--stop-time", "0.002"]);
    assert!(output.status.success(), "{}", stderr(&output));
    let (header, rows) = parse_csv(&stdout(&output));
    let first = column(&header, "support[1].groundForce");
    assert_eq!(header.len() - first, 16, "one column per support of the track proper");
    assert_eq!(header.last().unwrap(), "support[16].groundForce");
    let rest = &rows[0];
    let supports = &rest[first..];
    let (largest, _) = supports.iter().enumerate().fold((0, f64::MIN), |best, (k, &f)| if f > best.1 { (k, f) } else { best });
    assert!(
        largest == 7 || largest == 8,
        "the wheel sits mid-span of the central bay, between supports 8 and 9: largest at {}",
        largest + 1
    );
    let proper: f64 = supports.iter().sum();
    let ground = rest[column(&header, "groundForce")];
    assert!((ground - 61128.6).abs() < 1e-6 * ground, "groundForce at rest {ground}");
    assert!(proper > 0.9 * ground && proper < 1.1 * ground, "the track proper carries {proper} of {ground} N");
    // Without the flag, no such column.
    let (plain, _) = parse_csv(&stdout(&wheelrail(&["simulate", "--stop-time", "0.001"])));
    assert!(plain.iter().all(|h| !h.starts_with("support[")));
}

#[test]
fn receptance_quantity_ground_is_the_transfer_to_the_ground() {
    // SPEC §8.4: 1 at 0 Hz (all the force reaches the ground), the chain's +13.05 dB at 63 Hz on
    // a long track (within 0.5 dB), and `rail` stays the default quantity.
    let output =
        wheelrail(&["receptance", "--quantity", "ground", "--set", "track.supportCount=200", "--from", "0", "--to", "63", "--points", "2"]);
    assert!(output.status.success(), "{}", stderr(&output));
    let (header, rows) = parse_csv(&stdout(&output));
    assert_eq!(header, ["frequency", "magnitude", "phase"]);
    assert!((rows[0][1] - 1.0).abs() < 1e-9, "static transfer {}", rows[0][1]);
    let level = 20.0 * rows[1][1].log10();
    assert!((level - 13.05).abs() < 0.5, "63 Hz: {level} dB");
    let rail = wheelrail(&["receptance", "--from", "0", "--to", "0", "--points", "1"]);
    let (_, rail_rows) = parse_csv(&stdout(&rail));
    assert!((rail_rows[0][1] - 1.285e-3 / 61128.6).abs() < 0.01 * 1.285e-3 / 61128.6, "rail receptance at 0 Hz {}", rail_rows[0][1]);
    assert_usage_error(&wheelrail(&["receptance", "--quantity", "block"]), "--quantity");
}

/// The lines of stderr that are warnings.
fn warnings(output: &Output) -> Vec<String> {
    stderr(output).lines().filter(|line| line.starts_with("wheelrail: warning: ")).map(String::from).collect()
}

#[test]
fn a_time_step_too_long_for_the_flat_is_warned_of_once() {
    // The paper's flat at 30 m/s spans 8.3 steps of 0.1 ms (SPEC §10).
    let out = wheelrail(&["simulate", "--stop-time", "0.01", "--set", "speed=30"]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert_eq!(
        stderr(&out),
        "wheelrail: warning: wheel flat spans 8.3 time steps at 30 m/s (fewer than 12): set solver.timeStep ≤ 6.94e-5 s\n"
    );
    // The CSV is the one the run writes anyway.
    let (_, rows) = parse_csv(&stdout(&out));
    assert_eq!(rows.len(), 101);
    // The coach side names the wheel.
    let out = wheelrail(&["simulate", "--wheels", "4", "--stop-time", "0.001", "--set", "speed=30"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let found = warnings(&out);
    assert_eq!(found.len(), 1, "{}", stderr(&out));
    assert!(found[0].contains("the flat of wheel[1] spans 8.3 time steps at 30 m/s"), "{}", found[0]);
}

#[test]
fn a_time_step_that_fits_the_flat_is_not_warned_of() {
    let silent: [&[&str]; 5] = [
        // The paper case: 13.9 steps at 18 m/s.
        &[],
        // No flat.
        &["--set", "speed=30", "--set", "flat.depth=0"],
        // The step the warning advises.
        &["--set", "speed=30", "--set", "solver.timeStep=6.94e-5"],
        // An output interval shorter than solver.timeStep is the run's step: 16.7 steps.
        &["--set", "speed=30", "--output-interval", "5e-5"],
        // Standing still.
        &["--set", "speed=0"],
    ];
    for extra in silent {
        let mut args = vec!["simulate", "--stop-time", "0.002"];
        args.extend_from_slice(extra);
        let out = wheelrail(&args);
        assert!(out.status.success(), "{extra:?}: {}", stderr(&out));
        assert!(out.stderr.is_empty(), "{extra:?}: {}", stderr(&out));
    }
}

#[test]
fn wheelsets_on_the_complete_track_with_identical_sides_are_the_one_wheel_run() {
    // The same flat on both wheels and no cross-level: each side's contact force is the half
    // track's (SPEC §9's symmetric reduction), through the command line's names.
    let common = ["--stop-time", "0.02", "--output-interval", "5e-4"];
    let one_wheel = wheelrail(&[&["simulate", "--wheels", "1"][..], &common].concat());
    assert!(one_wheel.status.success(), "{}", stderr(&one_wheel));
    let both_sides = ["--wheelsets", "1", "--set", "wheelset[1].right.flat.depth=0.2e-3", "--set", "irregularity.crossLevel=false"];
    let wheelset = wheelrail(&[&["simulate"][..], &both_sides, &common].concat());
    assert!(wheelset.status.success(), "{}", stderr(&wheelset));
    let (header, rows) = parse_csv(&stdout(&wheelset));
    let (one_header, one_rows) = parse_csv(&stdout(&one_wheel));
    assert_eq!(rows.len(), one_rows.len());
    let force = column(&one_header, "contactForce");
    let mut peak = 0.0f64;
    for (row, one) in rows.iter().zip(&one_rows) {
        let q = one[force];
        peak = peak.max(q);
        for side in ["left", "right"] {
            let x = row[column(&header, &format!("wheelset[1].{side}.contactForce"))];
            assert!((x - q).abs() <= 1e-9 * q.abs(), "{side} at t = {}: {x} N against {q} N", row[0]);
        }
        assert!(row[column(&header, "wheelset[1].roll")].abs() < 1e-12, "no roll at t = {}", row[0]);
    }
    assert!(peak > 1.5 * 61128.6, "the flat's impact is in the run: {peak} N");
}

#[test]
fn wheelsets_use_the_wheelset_track_fmu_names() {
    use wheelrail::fmi::adapter::FmuModel;
    let out = wheelrail(&["simulate", "--wheelsets", "4", "--stop-time", "2e-4"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = stdout(&out);
    let header = text.lines().next().unwrap();
    let table = wheelrail::fmus::wheelset_track::WheelsetTrack { wheelsets: 4 }.variables();
    let names: Vec<&str> = table.outputs().map(|v| v.name).collect();
    assert_eq!(header, format!("time,{}", names.join(",")), "every output of WheelsetTrack.fmu, in table order");
    let columns: Vec<&str> = header.split(',').collect();
    for name in ["wheelset[4].right.contactForce", "wheelset[1].roll", "wheelset[2].left.suspensionForce", "groundForce"] {
        assert!(columns.contains(&name), "{name} in {header}");
    }
    assert!(!columns.contains(&"contactForce") && !columns.contains(&"wheel[1].contactForce"), "no one-rail names");
    assert_eq!(text.lines().count(), 4, "t = 0, 1e-4, 2e-4");
    // Fewer wheelsets, fewer columns.
    let two = wheelrail(&["simulate", "--wheelsets", "2", "--stop-time", "1e-4"]);
    assert!(two.status.success(), "{}", stderr(&two));
    assert!(stdout(&two).lines().next().unwrap().ends_with("wheelset[2].right.contactLost"), "{}", stdout(&two));
}

#[test]
fn wheelset_refusals_name_the_problem() {
    // A name the N-wheelset table lacks, a one-rail name, an output.
    assert_refused(
        &wheelrail(&["simulate", "--wheelsets", "2", "--set", "wheelset[3].offset=19"]),
        "unknown variable 'wheelset[3].offset' in --set (see `wheelrail variables --fmu WheelsetTrack`)",
    );
    assert_refused(&wheelrail(&["simulate", "--wheelsets", "1", "--set", "flat.depth=1e-4"]), "unknown variable 'flat.depth'");
    assert_refused(&wheelrail(&["simulate", "--wheelsets", "1", "--set", "wheelset[1].roll=0"]), "wheelset[1].roll");
    assert_refused(&wheelrail(&["simulate", "--wheelsets", "1", "--set", "sleeper.type=3"]), "sleeper.type");
    // One rail's options and counts out of range are clap's usage errors.
    assert_usage_error(&wheelrail(&["simulate", "--wheelsets", "2", "--wheels", "2"]), "cannot be used with '--wheels <N>'");
    assert_usage_error(&wheelrail(&["simulate", "--wheels", "2", "--wheelsets", "2"]), "cannot be used with");
    assert_usage_error(&wheelrail(&["simulate", "--wheelsets", "2", "--supports"]), "cannot be used with '--supports'");
    assert_usage_error(&wheelrail(&["simulate", "--wheelsets", "5"]), "invalid value '5' for '--wheelsets <N>'");
}

#[test]
fn a_time_step_too_long_for_any_wheelsets_flat_is_warned_of_by_its_name() {
    let out = wheelrail(&["simulate", "--wheelsets", "2", "--stop-time", "2e-4", "--set", "speed=30"]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert_eq!(
        warnings(&out),
        ["wheelrail: warning: the flat of wheelset[1].left spans 8.3 time steps at 30 m/s (fewer than 12): set solver.timeStep ≤ 6.94e-5 s"]
    );
    let right = ["--set", "wheelset[1].left.flat.depth=0", "--set", "wheelset[2].right.flat.depth=0.2e-3"];
    let out = wheelrail(&[&["simulate", "--wheelsets", "2", "--stop-time", "2e-4", "--set", "speed=30"][..], &right].concat());
    assert!(out.status.success(), "{}", stderr(&out));
    let found = warnings(&out);
    assert_eq!(found.len(), 1, "{}", stderr(&out));
    assert!(found[0].contains("the flat of wheelset[2].right spans 8.3 time steps"), "{}", found[0]);
    let out = wheelrail(&["simulate", "--wheelsets", "2", "--stop-time", "2e-4"]);
    assert!(out.status.success() && out.stderr.is_empty(), "18 m/s fits: {}", stderr(&out));
}

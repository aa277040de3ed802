//! The settings table: every option is reachable by name, round-trips through
//! `set_option`/`option_value`, and bad names or values are errors naming the option.

use polyfly_solver::{LinearSolver, Settings, SettingsError};

#[test]
fn every_option_round_trips_through_set_option() {
    let defaults = Settings::default();
    assert!(Settings::OPTIONS.len() >= 97);
    for info in Settings::OPTIONS {
        let text = defaults
            .option_value(info.name)
            .unwrap_or_else(|| panic!("{} has no value", info.name));
        let mut s = Settings::default();
        s.set_option(info.name, &text)
            .unwrap_or_else(|e| panic!("{} = {text}: {e}", info.name));
        assert_eq!(s, defaults, "{} = {text} did not round-trip", info.name);
        assert!(!info.doc.trim().is_empty(), "{} has no doc", info.name);
        assert!(!info.reference.is_empty(), "{} has no reference", info.name);
        assert!(!info.kind.is_empty(), "{} has no kind", info.name);
    }
    // the names are unique
    let mut names: Vec<&str> = Settings::OPTIONS.iter().map(|o| o.name).collect();
    names.sort_unstable();
    names.dedup();
    assert_eq!(names.len(), Settings::OPTIONS.len());
    // the defaults pass validation
    defaults.validate().expect("default settings are valid");
}

/// A value different from the default, valid for the option, for each type.
fn other_value(name: &str, default: &str) -> String {
    match default {
        "yes" => "no".into(),
        "no" => "yes".into(),
        "monotone" => "adaptive".into(),
        "probing" => "loqo".into(),
        "obj-constr-filter" => "kkt-error".into(),
        "gradient-based" => "none".into(),
        "cached-ldl" => "dense".into(),
        _ => {
            let v: f64 = default
                .parse()
                .unwrap_or_else(|_| panic!("{name} = {default}"));
            if !(default.contains('.') || default.contains('e')) {
                // integers
                return format!("{}", v as u64 + 1);
            }
            // stays inside every range of the table: (0, 1), (0, 0.5], > 1, ...
            let other = if v == 0.0 {
                1e-3
            } else if v > 0.0 && v < 1.0 {
                v * 0.5
            } else {
                v * 2.0
            };
            format!("{other:e}")
        }
    }
}

#[test]
fn every_option_takes_a_new_value_by_name() {
    let defaults = Settings::default();
    for info in Settings::OPTIONS {
        let default_text = defaults.option_value(info.name).unwrap();
        let text = other_value(info.name, &default_text);
        let mut s = Settings::default();
        s.set_option(info.name, &text)
            .unwrap_or_else(|e| panic!("{} = {text}: {e}", info.name));
        assert_ne!(
            s, defaults,
            "setting {} = {text} changed nothing",
            info.name
        );
        assert_eq!(
            s.option_value(info.name).as_deref(),
            Some(text.as_str()),
            "{} read back differently",
            info.name
        );
    }
}

#[test]
fn unknown_options_and_bad_values_are_errors_naming_the_option() {
    let mut s = Settings::default();
    let before = s.clone();
    match s.set_option("max_filter_reset", "3") {
        Err(e @ SettingsError::UnknownOption(_)) => {
            assert!(e.to_string().contains("max_filter_reset"), "{e}")
        }
        other => panic!("{other:?}"),
    }
    for (name, value) in [
        ("tol", "-1"),
        ("tau_min", "1.5"),
        ("bound_frac", "0.7"),
        ("s_phi", "1"),
        ("obj_scaling_factor", "0"),
        ("print_level", "13"),
        ("filter_reset_trigger", "0"),
        ("acceptable_obj_change_tol", "-1e-3"),
    ] {
        match s.set_option(name, value) {
            Err(e @ SettingsError::OutOfRange { .. }) => {
                assert!(e.to_string().contains(name), "{name}: {e}");
            }
            other => panic!("{name} = {value}: {other:?}"),
        }
    }
    for (name, value) in [
        ("max_iter", "-3"),
        ("max_iter", "2.5"),
        ("linear_solver", "ma27"),
        ("start_with_resto", "maybe"),
        ("print_level", "300"),
        ("tol", "nan"),
    ] {
        match s.set_option(name, value) {
            Err(e @ SettingsError::BadValue { .. }) => {
                assert!(e.to_string().contains(name), "{name}: {e}");
            }
            other => panic!("{name} = {value}: {other:?}"),
        }
    }
    // nothing was changed by the rejected values
    assert_eq!(s, before);
    // relations between options are checked by validate, naming one of them
    let mut s = Settings::default();
    s.set_option("mu_min", "1").unwrap();
    s.set_option("mu_max", "0.5").unwrap();
    match s.validate() {
        Err(e @ SettingsError::OutOfRange { .. }) => assert!(e.to_string().contains("mu_min")),
        other => panic!("{other:?}"),
    }
    // a field set directly out of range is caught by validate
    let mut s = Settings::default();
    s.kappa_soc = 2.0;
    match s.validate() {
        Err(SettingsError::OutOfRange { name, .. }) => assert_eq!(name, "kappa_soc"),
        other => panic!("{other:?}"),
    }
}

#[test]
fn linear_solver_names_every_backend() {
    let mut s = Settings::default();
    assert_eq!(s.linear_solver, LinearSolver::CachedLdl);
    for (text, backend) in [
        ("cached-ldl", LinearSolver::CachedLdl),
        ("faer-auto", LinearSolver::FaerAuto),
        ("faer-simplicial", LinearSolver::FaerSimplicial),
        ("FAER-SUPERNODAL", LinearSolver::FaerSupernodal),
        ("dense", LinearSolver::Dense),
    ] {
        s.set_option("linear_solver", text).unwrap();
        assert_eq!(s.linear_solver, backend);
        assert!(!backend.description().is_empty());
    }
}

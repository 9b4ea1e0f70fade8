//! The fuzz tests' judge of a refusal ([`super::names_something`]) on the messages it must accept and
//! refuse.

use super::*;

#[test]
fn a_refusal_names_a_given_flag_a_field_a_positional_or_a_location_not_clap_boilerplate() {
    let args: Vec<String> = [
        "run",
        "s.ron",
        "--duration",
        "-1",
        "--push=1,2,3",
        "--push-at",
        "nose",
    ]
    .map(String::from)
    .to_vec();
    let clap = |message: &str| {
        format!("error: {message}\n\nUsage: coresim run [OPTIONS] <SCENARIO>\n\n{CLAP_TRY_HELP}\n")
    };
    let names = |err: &str| names_something(err, &args, "s.ron", None);
    // What clap adds to every usage error names nothing: `--help`, the usage's `<SCENARIO>`.
    assert!(!names(&clap(
        "unexpected argument '-1' found\n\n  tip: to pass '-1' as a value, use '-- -1'"
    )));
    // A flag counts when it was given, `--push` not for `--push-at`, `--record` not when absent.
    assert!(names(&clap(
        "invalid value 'abc' for '--duration <DURATION>': invalid float literal"
    )));
    assert!(names("error: --push \"inf,0,0\": inf is not finite\n"));
    assert!(names(
        "error: --push-at \"nose\": expected tool, chassis or a wheel\n"
    ));
    assert!(!names("error: --record is also the scenario\n"));
    assert!(!names("error: --pushy 1\n"));
    // A backticked field, not a backticked sentence.
    assert!(names(
        "error: s.ron: field `arm.joint_targets_deg[1]` = 1e300: must be in [-180, 180]\n"
    ));
    assert!(!names(
        "error: plot `axial force (1e300 N preload)` has no finite data points\n"
    ));
    // Clap's name for a positional.
    assert!(names(&clap(
        "invalid value 'drill' for '[TOOL]'\n  [possible values: ultrasonic]"
    )));
    // The scenario's line and column, not only its name.
    assert!(names("error: s.ron:4:10: Expected string\n"));
    assert!(!names("error: s.ron: cannot read\n"));
}

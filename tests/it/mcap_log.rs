//! `--mcap`: the run as an MCAP log, read back with the `mcap` crate's reader — channels and their
//! schemas, one message per tick, the chassis transform equal to the CSV's pose, the wheels' ground
//! reaction summing to m·g at rest, and wheel events where the CSV's slip flags change.

use std::collections::BTreeMap;

use crate::common;

/// Messages per topic, each as (log time in ns, JSON).
type Log = BTreeMap<String, Vec<(u64, serde_json::Value)>>;

fn read(path: &std::path::Path) -> (Log, BTreeMap<String, String>) {
    let bytes = std::fs::read(path).expect("the MCAP file was written");
    let (mut log, mut schemas) = (Log::new(), BTreeMap::new());
    for m in mcap::MessageStream::new(&bytes).expect("a valid MCAP file") {
        let m = m.expect("a valid message");
        let schema = m
            .channel
            .schema
            .as_ref()
            .expect("every channel has a schema");
        assert_eq!(schema.encoding, "jsonschema");
        assert_eq!(m.channel.message_encoding, "json");
        schemas.insert(m.channel.topic.clone(), schema.name.clone());
        let value = serde_json::from_slice(&m.data).expect("JSON message");
        log.entry(m.channel.topic.clone())
            .or_default()
            .push((m.log_time, value));
    }
    (log, schemas)
}

fn run(name: &str, args: &[&str]) -> (Log, BTreeMap<String, String>, Vec<Vec<String>>) {
    let dir = common::scratch(name);
    let (mcap, csv) = (dir.join("run.mcap"), dir.join("run.csv"));
    let scenario = common::asset("rocky8_flat.ron");
    let mut all = vec![
        "run",
        scenario.to_str().unwrap(),
        "--mcap",
        mcap.to_str().unwrap(),
        "--record",
        csv.to_str().unwrap(),
    ];
    all.extend_from_slice(args);
    let out = common::coresim(&all);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let rows = std::fs::read_to_string(&csv)
        .unwrap()
        .lines()
        .map(|l| l.split(',').map(str::to_string).collect())
        .collect();
    let (log, schemas) = read(&mcap);
    (log, schemas, rows)
}

#[test]
fn the_log_holds_every_tick_on_its_channels_with_the_csv_s_poses() {
    let (log, schemas, rows) = run("mcap_rest", &["--duration", "0.2"]);
    let expected = [
        ("/tf", "foxglove.FrameTransforms"),
        ("/rover", "foxglove.SceneUpdate"),
        ("/forces", "foxglove.SceneUpdate"),
        ("/wheels", "coresim.WheelForces"),
        ("/tool/wrench", "coresim.Wrench"),
    ];
    for (topic, schema) in expected {
        assert_eq!(
            schemas.get(topic).map(String::as_str),
            Some(schema),
            "{topic}"
        );
    }
    let ticks = rows.len() - 1;
    assert_eq!(ticks, 200);
    for topic in ["/tf", "/forces", "/wheels", "/tool/wrench"] {
        assert_eq!(log[topic].len(), ticks, "{topic}: one message per tick");
    }
    assert_eq!(log["/rover"].len(), 1, "the shapes are sent once");
    let header = &rows[0];
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    for (row, (time_ns, tf)) in rows[1..].iter().zip(&log["/tf"]) {
        let t: f64 = row[col("time_s")].parse().unwrap();
        assert_eq!(*time_ns, (t * 1e9).round() as u64);
        let chassis = &tf["transforms"][0];
        assert_eq!(chassis["parent_frame_id"], "world");
        for (axis, name) in
            ["x", "y", "z"]
                .iter()
                .zip(["chassis_x_m", "chassis_y_m", "chassis_z_m"])
        {
            let csv: f64 = row[col(name)].parse().unwrap();
            assert_eq!(
                chassis["translation"][axis].as_f64().unwrap(),
                csv,
                "{name}"
            );
        }
    }
    let weight_n = common::prepared("rocky8_flat.ron").model.weight_n();
    let (_, last) = log["/wheels"].last().unwrap();
    let wheels = last["wheels"].as_array().unwrap();
    assert_eq!(wheels.len(), 6);
    let grf_z: f64 = wheels
        .iter()
        .map(|w| w["force_n"]["z"].as_f64().unwrap())
        .sum();
    assert!(
        (grf_z - weight_n).abs() < 0.005 * weight_n,
        "at rest the wheels carry m·g: {grf_z} vs {weight_n} N"
    );
    let (_, forces) = &log["/forces"][0];
    assert_eq!(
        forces["entities"][0]["arrows"].as_array().unwrap().len(),
        6,
        "one ground-reaction arrow per wheel, nothing applied"
    );
}

#[test]
fn wheel_events_are_logged_where_the_record_s_slip_flags_change() {
    let (log, schemas, rows) = run(
        "mcap_slip",
        &["--push=-130,0,0", "--ramp", "2", "--duration", "2.5"],
    );
    assert_eq!(schemas["/events"], "coresim.WheelEvent");
    let header = &rows[0];
    let mut expected = 0;
    for w in ["lf", "lm", "lr", "rf", "rm", "rr"] {
        let c = header
            .iter()
            .position(|h| *h == format!("{w}_slipping"))
            .unwrap();
        let mut last = "0";
        for row in &rows[1..] {
            if row[c] != last {
                expected += 1;
                last = &row[c];
            }
        }
    }
    let slips: Vec<_> = log["/events"]
        .iter()
        .filter(|(_, e)| e["kind"] == "slip_start" || e["kind"] == "slip_end")
        .collect();
    assert!(expected > 0, "the push slips the rover");
    assert_eq!(slips.len(), expected);
    let (_, forces) = log["/forces"].last().unwrap();
    assert_eq!(
        forces["entities"][0]["arrows"].as_array().unwrap().len(),
        7,
        "six ground reactions and the push"
    );
}

#[test]
fn record_every_keeps_every_nth_tick_and_the_event_ticks_in_both_logs() {
    let push = ["--push=-130,0,0", "--ramp", "2", "--duration", "2.5"];
    let (full_log, _, full) = run("decimate_full", &push);
    let mut args = push.to_vec();
    args.extend(["--record-every", "100"]);
    let (log, _, rows) = run("decimate_100", &args);
    let tick = |r: &Vec<String>| r[0].parse::<u64>().unwrap();
    let header = &full[0];
    let slipping: Vec<usize> = (0..header.len())
        .filter(|&i| header[i].ends_with("_slipping"))
        .collect();
    // The ticks the full record says something changed at: a slip flag flips.
    let mut changed = vec![false; full.len() - 1];
    for i in 1..full.len() - 1 {
        changed[i] = slipping.iter().any(|&c| full[i + 1][c] != full[i][c]);
    }
    let kept: Vec<u64> = rows[1..].iter().map(tick).collect();
    for (i, row) in full[1..].iter().enumerate() {
        let t = tick(row);
        if t % 100 == 0 || changed[i] || i == full.len() - 2 {
            assert!(kept.contains(&t), "tick {t} must be kept");
        }
    }
    assert!(
        kept.len() < (full.len() - 1) / 10,
        "{} of {} kept",
        kept.len(),
        full.len() - 1
    );
    // Kept rows are the full record's rows, byte for byte; the MCAP log has the same ticks and events.
    for row in &rows[1..] {
        assert_eq!(row, &full[1 + tick(row) as usize]);
    }
    assert_eq!(log["/tf"].len(), kept.len());
    assert_eq!(log["/events"].len(), full_log["/events"].len());
}

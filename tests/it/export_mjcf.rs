//! `coresim export mjcf`: the file's structure against the compiled model, and — where the `mujoco`
//! Python package is installed — the rest loads MuJoCo finds for it against coresim's.

use crate::common;

use std::path::Path;
use std::process::Command;

use coresim::dynamics::Configuration;
use coresim::export::mjcf::mjcf;
use coresim::runtime::Prepared;

/// The MJCF of a bundled scenario's rover at its settled start.
fn export(p: &Prepared) -> String {
    let at = Configuration {
        base: p.start.base,
        q: p.start.q,
    };
    mjcf(&p.model, &at).expect("a plane scenario exports")
}

/// The numbers of attribute `name` on every element `tag` of `xml`.
fn attributes(xml: &str, tag: &str, name: &str) -> Vec<String> {
    xml.split(&format!("<{tag} "))
        .skip(1)
        .filter_map(|el| {
            let el = &el[..el.find('>').expect("element closes")];
            let at = el.find(&format!(" {name}=\""))? + name.len() + 3;
            Some(el[at..at + el[at..].find('"').unwrap()].to_string())
        })
        .collect()
}

/// Bodies, mass, the differential and the wheels of `file`'s export against its compiled model.
fn check_structure(file: &str, wheels: usize) -> (Prepared, String) {
    let p = common::prepared(file);
    let xml = export(&p);
    let m = &p.model;
    assert_eq!(
        xml.matches("<body ").count(),
        m.tree.bodies.len(),
        "{file}: one body per dynamic body (arm and wheels welded)"
    );
    let mass: f64 = attributes(&xml, "inertial", "mass")
        .iter()
        .map(|v| v.parse::<f64>().expect("mass is a number"))
        .sum();
    assert!(
        (mass - m.mass_kg()).abs() <= 1e-9 * m.mass_kg(),
        "{file}: {mass} kg in the file, {} kg in the model",
        m.mass_kg()
    );
    assert_eq!(
        attributes(&xml, "joint", "polycoef"),
        ["0 -1 0 0 0"],
        "{file}: one equality, the differential"
    );
    assert_eq!(xml.matches("<freejoint").count(), 1);
    let spheres = attributes(&xml, "geom", "type")
        .iter()
        .filter(|t| *t == "sphere")
        .count();
    assert_eq!(spheres, wheels, "{file}: one contact sphere per wheel");
    assert_eq!(m.wheels.len(), wheels);
    let hinges = attributes(&xml, "joint", "type")
        .iter()
        .filter(|t| *t == "hinge")
        .count();
    assert_eq!(
        hinges,
        m.layout.arm.first_dof + 1,
        "{file}: the suspension's joints, the differential's two sides apart; no arm joints"
    );
    (p, xml)
}

#[test]
fn rocky8_family_exports_its_bodies_mass_differential_and_six_wheels() {
    check_structure("rocky8_flat.ron", 6);
}

#[test]
fn the_four_wheel_rover_exports_four_wheels() {
    check_structure("rocky8_4wheel_flat.ron", 4);
}

#[test]
fn the_urdf_and_tree_rovers_export_too() {
    let (_, urdf) = check_structure("rocky8_urdf_flat.ron", 6);
    let (_, tree) = check_structure("rocky8_tree_flat.ron", 6);
    assert!(urdf.contains("<mujoco") && tree.contains("<mujoco"));
}

#[test]
fn the_cli_writes_the_file() {
    let dir = common::scratch("export_mjcf_cli");
    let out = dir.join("rover.xml");
    let scenario = common::asset("rocky8_flat.ron");
    let o = common::coresim(&[
        "export",
        "mjcf",
        scenario.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
        "--set",
        "friction.static_mu=0.6",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let xml = std::fs::read_to_string(&out).expect("written");
    assert!(
        xml.contains("friction=\"0.6 "),
        "the --set reaches the file"
    );
}

#[test]
fn a_heightfield_is_refused_by_name() {
    let p = common::prepared("rocky8_heightfield_flat.ron");
    let at = Configuration {
        base: p.start.base,
        q: p.start.q,
    };
    let e = mjcf(&p.model, &at).unwrap_err().to_string();
    assert!(
        e.contains("rocky8_heightfield_flat.ron") && e.contains("plane"),
        "{e}"
    );
}

/// Whether `python3` can import `mujoco`.
fn have_mujoco() -> bool {
    Command::new("python3")
        .args(["-c", "import mujoco"])
        .output()
        .is_ok_and(|o| o.status.success())
}

#[test]
fn mujoco_finds_coresims_rest_loads_within_half_a_percent() {
    if !have_mujoco() {
        eprintln!(
            "SKIP mujoco_finds_coresims_rest_loads_within_half_a_percent: `python3 -c \"import mujoco\"` fails \
             (pip install mujoco to run it)"
        );
        return;
    }
    for file in ["rocky8_flat.ron", "rocky8_4wheel_flat.ron"] {
        let (p, xml) = check_structure(file, if file.contains("4wheel") { 4 } else { 6 });
        let dir = common::scratch(&format!("export_mjcf_{}", file.trim_end_matches(".ron")));
        let path = dir.join("rover.xml");
        std::fs::write(&path, &xml).unwrap();
        let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("scripts/mjcf_rest_loads.py");
        let o = Command::new("python3")
            .arg(&script)
            .arg(&path)
            .output()
            .expect("python3 runs");
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let out: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON");
        let first = common::run(&p, None, p.model.dt_s, |_| {});
        for (w, name) in p.model.layout.wheel_names.iter().enumerate() {
            let coresim = first.snapshot.wheels[w].normal_n;
            let mujoco = out["normal_n"][name].as_f64().expect("a load per wheel");
            let err = (mujoco - coresim).abs() / coresim;
            eprintln!(
                "{file} {name}: coresim {coresim:.3} N, MuJoCo {mujoco:.3} N ({:+.3} %)",
                100.0 * (mujoco - coresim) / coresim
            );
            assert!(err < 0.005, "{file} {name}: {:.3} % apart", 100.0 * err);
        }
    }
}

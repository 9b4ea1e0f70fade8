//! `--mcap FILE.mcap`: the run as an MCAP log that Foxglove opens as it is — the rover's bodies moving
//! (`/tf`, `foxglove.FrameTransforms`), drawn once as boxes and cylinders fixed to their frames
//! (`/rover`, `foxglove.SceneUpdate`), the ground reaction and applied forces as arrows (`/forces`,
//! `foxglove.SceneUpdate`), and on their own channels the per-wheel contact forces (`/wheels`), the
//! tool's force–torque sensor (`/tool/wrench`) and the wheels' contact events (`/events`: a wheel
//! starts or stops slipping, leaves or touches the ground). Messages are JSON (`jsonschema` schemas,
//! Foxglove's for its well-known types), one of each per tick on the record's clock (tick × dt).
//! Written on the recorder's thread like the CSV, to `FILE.mcap.partial` until the run ends.

use std::path::Path;
use std::sync::Arc;

use serde_json::{Value, json};

use crate::math::{DQuat, DVec3, Pose};
use crate::model::{Model, VisualShape};
use crate::output::partial::PartialFile;
use crate::sim::snapshot::Snapshot;

/// Arrow length per newton in `/forces`, m/N (229 N of weight spread over six wheels: arrows of
/// 0.1–0.2 m).
pub const ARROW_M_PER_N: f64 = 0.004;

/// The channels, in the order they are added (their MCAP ids follow).
pub const TOPICS: [&str; 6] = [
    "/tf",
    "/rover",
    "/forces",
    "/wheels",
    "/tool/wrench",
    "/events",
];

/// Streams snapshots to an MCAP file.
pub struct McapRecorder {
    writer: mcap::Writer<PartialFile>,
    model: Arc<Model>,
    channels: [u16; TOPICS.len()],
    /// Each wheel's (slipping, in contact) at the last tick written, for `/events`.
    last: Vec<(bool, bool)>,
    sequence: u32,
}

fn io(e: mcap::McapError) -> std::io::Error {
    std::io::Error::other(e.to_string())
}

impl McapRecorder {
    /// Creates `PATH.partial` with the schemas and channels; `model` names the bodies and wheels.
    pub fn create(path: &Path, model: Arc<Model>) -> std::io::Result<Self> {
        let mut writer = mcap::Writer::new(PartialFile::create(path)?).map_err(io)?;
        let schemas: [(&str, Value); TOPICS.len()] = [
            ("foxglove.FrameTransforms", frame_transforms_schema()),
            ("foxglove.SceneUpdate", scene_update_schema()),
            ("foxglove.SceneUpdate", scene_update_schema()),
            ("coresim.WheelForces", wheel_forces_schema()),
            ("coresim.Wrench", wrench_schema()),
            ("coresim.WheelEvent", wheel_event_schema()),
        ];
        let mut channels = [0; TOPICS.len()];
        for (i, (name, schema)) in schemas.iter().enumerate() {
            let id = writer
                .add_schema(name, "jsonschema", schema.to_string().as_bytes())
                .map_err(io)?;
            channels[i] = writer
                .add_channel(id, TOPICS[i], "json", &Default::default())
                .map_err(io)?;
        }
        let wheels = model.layout.wheel_names.len();
        Ok(Self {
            writer,
            model,
            channels,
            last: vec![(false, true); wheels],
            sequence: 0,
        })
    }

    /// Writes the tick's messages.
    pub fn write(&mut self, s: &Snapshot) -> std::io::Result<()> {
        let stamp = stamp(s.time_s);
        let model = self.model.clone();
        let transforms: Vec<Value> = model
            .bodies
            .iter()
            .zip(s.body_poses.iter())
            .map(|(b, p)| transform(&stamp, &b.name, p))
            .collect();
        self.put(0, s, &json!({ "transforms": transforms }))?;
        if self.sequence == 0 {
            self.put(1, s, &rover_scene(&model, &stamp))?;
        }
        self.put(2, s, &forces_scene(s, &stamp))?;
        let wheels: Vec<Value> = model
            .layout
            .wheel_names
            .iter()
            .zip(s.wheels.iter())
            .map(|(name, w)| {
                json!({
                    "name": name, "force_n": xyz(w.force), "point_m": xyz(w.point),
                    "normal_n": w.normal_n, "in_contact": w.in_contact, "slipping": w.slipping,
                })
            })
            .collect();
        self.put(3, s, &json!({ "timestamp": stamp, "wheels": wheels }))?;
        let m = s.tool_mount_wrench;
        self.put(
            4,
            s,
            &json!({ "timestamp": stamp, "force_n": xyz(m.force), "torque_nm": xyz(m.torque) }),
        )?;
        for (i, w) in s.wheels.iter().enumerate() {
            let (slipping, touching) = self.last[i];
            let kinds = [
                (w.slipping && !slipping, "slip_start"),
                (!w.slipping && slipping, "slip_end"),
                (!w.in_contact && touching, "lift"),
                (w.in_contact && !touching, "touch"),
            ];
            for (_, kind) in kinds.iter().filter(|(happened, _)| *happened) {
                let wheel = &model.layout.wheel_names[i];
                let event =
                    json!({ "timestamp": stamp, "tick": s.tick, "wheel": wheel, "kind": kind });
                self.put(5, s, &event)?;
            }
            self.last[i] = (w.slipping, w.in_contact);
        }
        self.sequence += 1;
        Ok(())
    }

    fn put(&mut self, channel: usize, s: &Snapshot, message: &Value) -> std::io::Result<()> {
        let ns = (s.time_s * 1e9).round() as u64;
        let header = mcap::records::MessageHeader {
            channel_id: self.channels[channel],
            sequence: self.sequence,
            log_time: ns,
            publish_time: ns,
        };
        self.writer
            .write_to_known_channel(&header, message.to_string().as_bytes())
            .map_err(io)
    }

    /// Writes the summary section and gives the file its final name.
    pub fn finish(mut self) -> std::io::Result<()> {
        self.writer.finish().map_err(io)?;
        self.writer.into_inner().finish()
    }
}

fn stamp(time_s: f64) -> Value {
    let ns = (time_s * 1e9).round() as u64;
    json!({ "sec": ns / 1_000_000_000, "nsec": ns % 1_000_000_000 })
}

fn xyz(v: DVec3) -> Value {
    json!({ "x": v.x, "y": v.y, "z": v.z })
}

fn quat(q: DQuat) -> Value {
    json!({ "x": q.x, "y": q.y, "z": q.z, "w": q.w })
}

fn transform(stamp: &Value, child: &str, p: &Pose) -> Value {
    json!({
        "timestamp": stamp, "parent_frame_id": "world", "child_frame_id": child,
        "translation": xyz(p.position), "rotation": quat(p.rotation),
    })
}

fn color(r: f64, g: f64, b: f64) -> Value {
    json!({ "r": r, "g": g, "b": b, "a": 1.0 })
}

fn entity(stamp: &Value, frame: &str, id: &str, frame_locked: bool) -> Value {
    json!({
        "timestamp": stamp, "frame_id": frame, "id": id,
        "lifetime": { "sec": 0, "nsec": 0 }, "frame_locked": frame_locked, "metadata": [],
        "arrows": [], "cubes": [], "spheres": [], "cylinders": [], "lines": [],
        "triangles": [], "texts": [], "models": [],
    })
}

/// Every body's visual shapes as cubes and cylinders fixed to its frame (sent once).
fn rover_scene(model: &Model, stamp: &Value) -> Value {
    let entities: Vec<Value> = model
        .bodies
        .iter()
        .map(|b| {
            let mut e = entity(stamp, &b.name, &b.name, true);
            for shape in &b.shapes {
                let (kind, pose, size) = match *shape {
                    VisualShape::Box {
                        center,
                        half_extents,
                    } => (
                        "cubes",
                        Pose::new(center, DQuat::IDENTITY),
                        half_extents * 2.0,
                    ),
                    VisualShape::Cylinder {
                        center,
                        axis,
                        radius,
                        half_length,
                    } => (
                        "cylinders",
                        Pose::new(center, DQuat::from_rotation_arc(DVec3::Z, axis)),
                        DVec3::new(2.0 * radius, 2.0 * radius, 2.0 * half_length),
                    ),
                    VisualShape::Segment { from, to, radius } => (
                        "cylinders",
                        Pose::new(
                            0.5 * (from + to),
                            DQuat::from_rotation_arc(DVec3::Z, (to - from).normalize_or_zero()),
                        ),
                        DVec3::new(2.0 * radius, 2.0 * radius, (to - from).length()),
                    ),
                };
                let mut primitive = json!({
                    "pose": { "position": xyz(pose.position), "orientation": quat(pose.rotation) },
                    "size": xyz(size), "color": color(0.8, 0.8, 0.78),
                });
                if kind == "cylinders" {
                    primitive["bottom_scale"] = json!(1.0);
                    primitive["top_scale"] = json!(1.0);
                }
                e[kind].as_array_mut().expect("a list").push(primitive);
            }
            e
        })
        .collect();
    json!({ "deletions": [], "entities": entities })
}

fn arrow(from: DVec3, force: DVec3, rgb: (f64, f64, f64)) -> Option<Value> {
    let length = force.length() * ARROW_M_PER_N;
    (length > 1e-4).then(|| {
        json!({
            "pose": {
                "position": xyz(from),
                "orientation": quat(DQuat::from_rotation_arc(DVec3::X, force.normalize())),
            },
            "shaft_length": 0.8 * length, "shaft_diameter": 0.008,
            "head_length": 0.2 * length, "head_diameter": 0.02,
            "color": color(rgb.0, rgb.1, rgb.2),
        })
    })
}

/// The wheels' ground reaction forces (blue) and the applied forces (orange) at this tick.
fn forces_scene(s: &Snapshot, stamp: &Value) -> Value {
    let mut e = entity(stamp, "world", "forces", false);
    let grf = s
        .wheels
        .iter()
        .filter_map(|w| arrow(w.point, w.force, (0.1, 0.3, 1.0)));
    let applied = s.applied[..s.applied_count]
        .iter()
        .filter_map(|a| arrow(a.point, a.wrench.force, (1.0, 0.55, 0.0)));
    e["arrows"] = Value::Array(grf.chain(applied).collect());
    json!({ "deletions": [], "entities": [e] })
}

fn object(properties: Value) -> Value {
    json!({ "type": "object", "properties": properties })
}

fn vector_schema() -> Value {
    object(json!({ "x": {"type": "number"}, "y": {"type": "number"}, "z": {"type": "number"} }))
}

fn time_schema() -> Value {
    object(json!({ "sec": {"type": "integer"}, "nsec": {"type": "integer"} }))
}

fn frame_transforms_schema() -> Value {
    let quaternion = object(json!({
        "x": {"type": "number"}, "y": {"type": "number"}, "z": {"type": "number"}, "w": {"type": "number"},
    }));
    let transform = object(json!({
        "timestamp": time_schema(), "parent_frame_id": {"type": "string"},
        "child_frame_id": {"type": "string"}, "translation": vector_schema(), "rotation": quaternion,
    }));
    object(json!({ "transforms": { "type": "array", "items": transform } }))
}

fn scene_update_schema() -> Value {
    let list = json!({ "type": "array", "items": { "type": "object" } });
    let entity = object(json!({
        "timestamp": time_schema(), "frame_id": {"type": "string"}, "id": {"type": "string"},
        "lifetime": time_schema(), "frame_locked": {"type": "boolean"}, "metadata": list,
        "arrows": list, "cubes": list, "spheres": list, "cylinders": list, "lines": list,
        "triangles": list, "texts": list, "models": list,
    }));
    object(json!({ "deletions": list, "entities": { "type": "array", "items": entity } }))
}

fn wheel_forces_schema() -> Value {
    let wheel = object(json!({
        "name": {"type": "string"}, "force_n": vector_schema(), "point_m": vector_schema(),
        "normal_n": {"type": "number"}, "in_contact": {"type": "boolean"},
        "slipping": {"type": "boolean"},
    }));
    object(json!({ "timestamp": time_schema(), "wheels": { "type": "array", "items": wheel } }))
}

fn wrench_schema() -> Value {
    object(json!({
        "timestamp": time_schema(), "force_n": vector_schema(), "torque_nm": vector_schema(),
    }))
}

fn wheel_event_schema() -> Value {
    object(json!({
        "timestamp": time_schema(), "tick": {"type": "integer"}, "wheel": {"type": "string"},
        "kind": { "type": "string", "enum": ["slip_start", "slip_end", "lift", "touch"] },
    }))
}

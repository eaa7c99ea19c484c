//! The run as an MCAP file that Foxglove opens (`agv simulate --mcap`, `agv matrix case --mcap`).
//!
//! Every message is JSON with a JSON Schema (MCAP's `json` and `jsonschema` encodings), one per controller
//! sample, stamped with the sample's instant (ns). Foxglove draws the poses, the frame transform and the path
//! in its 3D panel by their schema names (`foxglove.PoseInFrame`, `foxglove.FrameTransform`,
//! `foxglove.SceneUpdate`); the other topics plot by field. Their fields are trajectory.csv's columns by name
//! ([`crate::log::columns`]), with the same values: a reader gets the CSV back from them.
//!
//! The `mcap` crate, without its compression features (they build C libraries): chunks are stored uncompressed.

use crate::log::{self, Cell};
use crate::run::Run;
use mcap::records::MessageHeader;
use serde_json::{json, Value};
use std::collections::BTreeMap;

/// The fixed frame the poses are in.
pub const WORLD_FRAME: &str = "world";

/// The robot's frame (at C, the midpoint of the drive axle), which `/tf` places in the world.
pub const ROBOT_FRAME: &str = "base_link";

/// A topic of plain numbers: its name, schema name, and the log columns its messages carry as fields.
struct NumberTopic {
    topic: &'static str,
    schema: &'static str,
    columns: &'static [&'static str],
}

/// The plotted topics, each written when the run's log has its columns: tracking errors (eq. 6) and V (eq. 8),
/// commands after the limits, wheel-speed commands (rad/s), the physics plant's ground truth, the gyro estimator's
/// states and the filter's variances, and the EKF's innovation, NIS and NEES.
const NUMBER_TOPICS: [NumberTopic; 7] = [
    NumberTopic { topic: "/tracking_error", schema: "agv.TrackingError", columns: &["e1", "e2", "e3", "lyapunov"] },
    NumberTopic {
        topic: "/command",
        schema: "agv.Command",
        columns: &["v_ref", "w_ref", "v_cmd", "w_cmd", "limit_active", "finished"],
    },
    NumberTopic { topic: "/wheels", schema: "agv.WheelSpeeds", columns: &["w_right_cmd", "w_left_cmd"] },
    NumberTopic { topic: "/plant", schema: "agv.PlantTruth", columns: &log::PHYSICS_COLUMNS },
    NumberTopic { topic: "/drift", schema: "agv.Drift", columns: &["position_drift", "heading_drift"] },
    NumberTopic { topic: "/estimator", schema: "agv.Estimator", columns: &log::ESTIMATOR_COLUMNS },
    NumberTopic { topic: "/ekf", schema: "agv.EkfInnovation", columns: &log::EKF_COLUMNS },
];

/// The log's columns of the true pose: `/pose/true`, and the robot's frame on `/tf`.
const TRUE_POSE: [&str; 3] = ["x", "y", "theta"];

/// The pose topics: topic, and the log's x, y and heading columns of that pose.
const POSE_TOPICS: [(&str, [&str; 3]); 3] = [
    ("/pose/true", TRUE_POSE),
    ("/pose/estimated", ["x_est", "y_est", "theta_est"]),
    ("/pose/reference", ["x_ref", "y_ref", "theta_ref"]),
];

/// The topic of the reference path: one scene update at t = 0 with the path as a line strip.
pub const PATH_TOPIC: &str = "/path/reference";

/// The topic of the true pose as a frame transform from [`WORLD_FRAME`] to [`ROBOT_FRAME`].
pub const TF_TOPIC: &str = "/tf";

/// Why an MCAP file could not be made.
#[derive(Debug, thiserror::Error)]
pub enum McapLogError {
    /// The MCAP writer refused a record.
    #[error("MCAP: {0}")]
    Mcap(#[from] mcap::McapError),
    /// The file could not be written.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: std::path::PathBuf,
        /// The cause.
        source: std::io::Error,
    },
}

/// Writes `run` as an MCAP file at `path`.
pub fn write(path: &std::path::Path, run: &Run) -> Result<(), McapLogError> {
    let bytes = bytes(run)?;
    std::fs::write(path, bytes).map_err(|source| McapLogError::Io { path: path.to_path_buf(), source })
}

/// The MCAP bytes of `run`: the same run gives the same bytes.
pub fn bytes(run: &Run) -> Result<Vec<u8>, McapLogError> {
    let columns = log::columns(run);
    let rows = log::cells(run);
    let options = mcap::WriteOptions::new().compression(None).profile("").library("agv");
    let mut writer = options.create(std::io::Cursor::new(Vec::new()))?;
    let mut file = File { writer: &mut writer, sequence: 0 };
    let index = |name: &str| columns.iter().position(|c| *c == name);
    let time = index("t").expect("the log has a time column");

    let path = file.channel(PATH_TOPIC, "foxglove.SceneUpdate", scene_update_schema())?;
    let (x_ref, y_ref) = (index("x_ref").expect("x_ref"), index("y_ref").expect("y_ref"));
    let points: Vec<[f64; 2]> = rows.iter().map(|r| [r[x_ref].value(), r[y_ref].value()]).collect();
    file.message(path, 0.0, &path_scene(&points))?;

    let tf = file.channel(TF_TOPIC, "foxglove.FrameTransform", frame_transform_schema())?;
    let truth = TRUE_POSE.map(|c| index(c).expect("a pose column"));
    let mut poses = Vec::new();
    for (topic, [x, y, theta]) in POSE_TOPICS {
        let id = file.channel(topic, "foxglove.PoseInFrame", pose_in_frame_schema())?;
        poses.push((id, [x, y, theta].map(|c| index(c).expect("a pose column"))));
    }
    let mut numbers = Vec::new();
    for topic in &NUMBER_TOPICS {
        let found: Option<Vec<usize>> = topic.columns.iter().map(|c| index(c)).collect();
        if let Some(found) = found {
            let id = file.channel(topic.topic, topic.schema, number_schema(topic))?;
            numbers.push((id, topic, found));
        }
    }
    for row in &rows {
        let t = row[time].value();
        let pose = |[x, y, theta]: [usize; 3]| [row[x].value(), row[y].value(), row[theta].value()];
        file.message(tf, t, &frame_transform(t, pose(truth)))?;
        for (id, at) in &poses {
            file.message(*id, t, &pose_in_frame(t, pose(*at)))?;
        }
        for (id, topic, at) in &numbers {
            let mut fields = serde_json::Map::new();
            fields.insert("timestamp".into(), stamp(t));
            for (name, i) in topic.columns.iter().zip(at) {
                fields.insert((*name).into(), cell_json(row[*i]));
            }
            file.message(*id, t, &Value::Object(fields))?;
        }
    }
    writer.finish()?;
    Ok(writer.into_inner().into_inner())
}

/// The writer and the running message sequence number.
struct File<'a> {
    writer: &'a mut mcap::Writer<std::io::Cursor<Vec<u8>>>,
    sequence: u32,
}

impl File<'_> {
    /// A JSON channel on `topic` with its JSON Schema `schema` named `name`; returns the channel id.
    fn channel(&mut self, topic: &str, name: &str, schema: Value) -> Result<u16, McapLogError> {
        let schema = self.writer.add_schema(name, "jsonschema", schema.to_string().as_bytes())?;
        Ok(self.writer.add_channel(schema, topic, "json", &BTreeMap::new())?)
    }

    /// `message` on channel `id`, logged and published at `t` (s).
    fn message(&mut self, id: u16, t: f64, message: &Value) -> Result<(), McapLogError> {
        let time = nanoseconds(t);
        let header = MessageHeader { channel_id: id, sequence: self.sequence, log_time: time, publish_time: time };
        self.sequence += 1;
        Ok(self.writer.write_to_known_channel(&header, message.to_string().as_bytes())?)
    }
}

/// `t` (s, >= 0) in whole nanoseconds.
fn nanoseconds(t: f64) -> u64 {
    (t * 1e9).round().max(0.0) as u64
}

/// Foxglove's `Time`: whole seconds and nanoseconds.
fn stamp(t: f64) -> Value {
    let ns = nanoseconds(t);
    json!({ "sec": ns / 1_000_000_000, "nsec": ns % 1_000_000_000 })
}

/// A cell as JSON: a number, a flag as 0 or 1, and a non-finite number (a NEES where P is singular) as null.
fn cell_json(cell: Cell) -> Value {
    match cell {
        Cell::Real(v) if v.is_finite() => json!(v),
        Cell::Real(_) => Value::Null,
        Cell::Flag(b) => json!(u8::from(b)),
    }
}

/// The rotation about z by `theta` (rad) as a quaternion.
fn yaw(theta: f64) -> Value {
    let half = 0.5 * theta;
    json!({ "x": 0.0, "y": 0.0, "z": half.sin(), "w": half.cos() })
}

fn pose_in_frame(t: f64, [x, y, theta]: [f64; 3]) -> Value {
    json!({
        "timestamp": stamp(t),
        "frame_id": WORLD_FRAME,
        "pose": { "position": { "x": x, "y": y, "z": 0.0 }, "orientation": yaw(theta) },
    })
}

fn frame_transform(t: f64, [x, y, theta]: [f64; 3]) -> Value {
    json!({
        "timestamp": stamp(t),
        "parent_frame_id": WORLD_FRAME,
        "child_frame_id": ROBOT_FRAME,
        "translation": { "x": x, "y": y, "z": 0.0 },
        "rotation": yaw(theta),
    })
}

/// The reference path as one entity with a line strip (LinePrimitive type 0) through `points` (m).
fn path_scene(points: &[[f64; 2]]) -> Value {
    let points: Vec<Value> = points.iter().map(|[x, y]| json!({ "x": x, "y": y, "z": 0.0 })).collect();
    let identity = json!({ "position": { "x": 0.0, "y": 0.0, "z": 0.0 }, "orientation": yaw(0.0) });
    let line = json!({
        "type": 0,
        "pose": identity,
        "thickness": 0.005,
        "scale_invariant": false,
        "points": points,
        "color": { "r": 0.2, "g": 0.4, "b": 1.0, "a": 1.0 },
        "colors": [],
        "indices": [],
    });
    let entity = json!({
        "timestamp": stamp(0.0),
        "frame_id": WORLD_FRAME,
        "id": "reference_path",
        "lifetime": { "sec": 0, "nsec": 0 },
        "frame_locked": false,
        "metadata": [],
        "arrows": [], "cubes": [], "spheres": [], "cylinders": [],
        "lines": [line],
        "triangles": [], "texts": [], "models": [],
    });
    json!({ "deletions": [], "entities": [entity] })
}

fn object(title: &str, properties: Value) -> Value {
    json!({ "title": title, "type": "object", "properties": properties })
}

fn time_schema() -> Value {
    object("time", json!({ "sec": { "type": "integer" }, "nsec": { "type": "integer" } }))
}

fn vector3_schema() -> Value {
    let number = json!({ "type": "number" });
    object("foxglove.Vector3", json!({ "x": number, "y": number, "z": number }))
}

fn quaternion_schema() -> Value {
    let number = json!({ "type": "number" });
    object("foxglove.Quaternion", json!({ "x": number, "y": number, "z": number, "w": number }))
}

fn pose_schema() -> Value {
    object("foxglove.Pose", json!({ "position": vector3_schema(), "orientation": quaternion_schema() }))
}

fn pose_in_frame_schema() -> Value {
    let properties = json!({ "timestamp": time_schema(), "frame_id": { "type": "string" }, "pose": pose_schema() });
    object("foxglove.PoseInFrame", properties)
}

fn frame_transform_schema() -> Value {
    let properties = json!({
        "timestamp": time_schema(),
        "parent_frame_id": { "type": "string" },
        "child_frame_id": { "type": "string" },
        "translation": vector3_schema(),
        "rotation": quaternion_schema(),
    });
    object("foxglove.FrameTransform", properties)
}

fn scene_update_schema() -> Value {
    let number = json!({ "type": "number" });
    let color = object("foxglove.Color", json!({ "r": number, "g": number, "b": number, "a": number }));
    let line = object(
        "foxglove.LinePrimitive",
        json!({
            "type": { "type": "integer", "description": "0 line strip, 1 line loop, 2 line list" },
            "pose": pose_schema(),
            "thickness": number,
            "scale_invariant": { "type": "boolean" },
            "points": { "type": "array", "items": vector3_schema() },
            "color": color,
            "colors": { "type": "array", "items": color },
            "indices": { "type": "array", "items": { "type": "integer" } },
        }),
    );
    let entity = object(
        "foxglove.SceneEntity",
        json!({
            "timestamp": time_schema(),
            "frame_id": { "type": "string" },
            "id": { "type": "string" },
            "lifetime": object("duration", json!({ "sec": { "type": "integer" }, "nsec": { "type": "integer" } })),
            "frame_locked": { "type": "boolean" },
            "lines": { "type": "array", "items": line },
        }),
    );
    object(
        "foxglove.SceneUpdate",
        json!({ "deletions": { "type": "array" }, "entities": { "type": "array", "items": entity } }),
    )
}

/// The schema of a plotted topic: the timestamp and one number per column (null where not finite).
fn number_schema(topic: &NumberTopic) -> Value {
    let mut properties = serde_json::Map::new();
    properties.insert("timestamp".into(), time_schema());
    for column in topic.columns {
        properties.insert((*column).into(), json!({ "type": ["number", "null"] }));
    }
    object(topic.schema, Value::Object(properties))
}

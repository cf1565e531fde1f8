//! Point-cloud exports of the workspace (the gripper centres).
use nalgebra::Vector3;

/// A point cloud as CSV (`x,y,z` in the given scale).
pub fn cloud_csv(points: &[Vector3<f64>], scale: f64) -> Vec<u8> {
    let mut s = String::from("x,y,z\n");
    for p in points {
        s.push_str(&format!(
            "{:.4},{:.4},{:.4}\n",
            p.x * scale,
            p.y * scale,
            p.z * scale
        ));
    }
    s.into_bytes()
}

/// A point cloud as ASCII PLY.
pub fn cloud_ply(points: &[Vector3<f64>], scale: f64) -> Vec<u8> {
    let mut s = format!(
        "ply\nformat ascii 1.0\ncomment pickarm workspace point cloud (gripper centres)\nelement vertex {}\nproperty float x\nproperty float y\nproperty float z\nend_header\n",
        points.len()
    );
    for p in points {
        s.push_str(&format!(
            "{:.4} {:.4} {:.4}\n",
            p.x * scale,
            p.y * scale,
            p.z * scale
        ));
    }
    s.into_bytes()
}

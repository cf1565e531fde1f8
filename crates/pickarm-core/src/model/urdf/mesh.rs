//! STL meshes (binary and ASCII), read with bounds on size so a hostile file cannot
//! exhaust memory; URDF mesh file names resolved (`package://`, `file://`, relative).
use std::path::{Path, PathBuf};

use nalgebra::Vector3;

use crate::shape::TriangleMesh;

pub use crate::limits::MAX_MESH_BYTES;

/// Where a URDF mesh `filename` points: `package://PKG/REL` is looked up as
/// `DIR/PKG/REL` then `DIR/REL` for every package directory, `file://ABS` is `ABS`, and a
/// relative name is relative to the URDF's folder. `None` when no candidate exists.
///
/// A mesh is only read from inside the folders the user named: a package path, the
/// URDF's folder or the one above it (where `../meshes/` of a description package
/// points). A name that leads elsewhere (`package://pkg/../../x.stl`, `../../x.stl`, an
/// absolute or `file://` path outside them; links followed) is not read: a URDF cannot
/// pull arbitrary files on the disk into the outputs.
pub fn resolve_mesh(
    filename: &str,
    urdf_dir: Option<&Path>,
    package_paths: &[PathBuf],
) -> Option<PathBuf> {
    let here = urdf_dir.unwrap_or(Path::new("."));
    let candidates: Vec<PathBuf> = if let Some(rest) = filename.strip_prefix("package://") {
        let (pkg, rel) = rest.split_once('/').unwrap_or((rest, ""));
        package_paths
            .iter()
            .flat_map(|d| [d.join(pkg).join(rel), d.join(rel)])
            .collect()
    } else if let Some(abs) = filename.strip_prefix("file://") {
        vec![PathBuf::from(abs)]
    } else {
        let p = Path::new(filename);
        if p.is_absolute() {
            vec![p.to_path_buf()]
        } else {
            vec![here.join(p)]
        }
    };
    let mut roots: Vec<PathBuf> = package_paths
        .iter()
        .filter_map(|d| std::fs::canonicalize(d).ok())
        .collect();
    if let Ok(dir) = std::fs::canonicalize(here) {
        roots.push(dir.parent().map_or(dir.clone(), Path::to_path_buf));
    }
    candidates.into_iter().find(|p| {
        p.is_file()
            && std::fs::canonicalize(p).is_ok_and(|c| roots.iter().any(|r| c.starts_with(r)))
    })
}

/// Reads an STL file. `Err` says why it could not be used.
pub fn read_stl(path: &Path) -> Result<TriangleMesh, String> {
    let meta = std::fs::metadata(path).map_err(|e| e.to_string())?;
    if !meta.is_file() {
        return Err("not a regular file".into());
    }
    let len = meta.len();
    if len > MAX_MESH_BYTES {
        return Err(format!(
            "{len} bytes, more than the {MAX_MESH_BYTES}-byte limit"
        ));
    }
    let bytes = std::fs::read(path).map_err(|e| e.to_string())?;
    parse_stl(&bytes)
}

/// Parses STL bytes: binary when the size matches the triangle count in the header,
/// else ASCII (`solid ... facet ... vertex x y z ...`).
pub fn parse_stl(bytes: &[u8]) -> Result<TriangleMesh, String> {
    if bytes.len() >= 84 {
        let n = u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]) as usize;
        if n.checked_mul(50).and_then(|b| b.checked_add(84)) == Some(bytes.len()) {
            let mut triangles = Vec::with_capacity(n);
            for k in 0..n {
                let rec = &bytes[84 + 50 * k..84 + 50 * (k + 1)];
                let f = |i: usize| f32::from_le_bytes([rec[i], rec[i + 1], rec[i + 2], rec[i + 3]]);
                let v = |o: usize| Vector3::new(f(o), f(o + 4), f(o + 8));
                let t = [v(12), v(24), v(36)];
                if t.iter().any(|p| !p.iter().all(|x| x.is_finite())) {
                    return Err(format!("triangle {} has a non-finite vertex", k + 1));
                }
                triangles.push(t);
            }
            if triangles.is_empty() {
                return Err("binary STL without any triangle".into());
            }
            return Ok(TriangleMesh { triangles });
        }
    }
    let text = std::str::from_utf8(bytes).map_err(|_| {
        "neither binary STL (size does not match the triangle count) nor ASCII STL".to_string()
    })?;
    if !text.trim_start().starts_with("solid") {
        return Err("neither binary STL nor ASCII STL (no `solid` header)".into());
    }
    let mut triangles = Vec::new();
    let mut corner: Vec<Vector3<f32>> = Vec::with_capacity(3);
    for (line_no, line) in text.lines().enumerate() {
        let mut it = line.split_whitespace();
        if it.next() != Some("vertex") {
            continue;
        }
        let mut v = [0.0f32; 3];
        for c in &mut v {
            *c = it
                .next()
                .and_then(|s| s.parse::<f32>().ok())
                .filter(|x| x.is_finite())
                .ok_or_else(|| {
                    format!("line {}: a vertex needs three finite numbers", line_no + 1)
                })?;
        }
        corner.push(Vector3::new(v[0], v[1], v[2]));
        if corner.len() == 3 {
            triangles.push([corner[0], corner[1], corner[2]]);
            corner.clear();
        }
    }
    if triangles.is_empty() {
        return Err("ASCII STL without any facet".into());
    }
    Ok(TriangleMesh { triangles })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ascii_and_binary_stl_agree() {
        let ascii = "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n";
        let a = parse_stl(ascii.as_bytes()).unwrap();
        let mut bin = vec![0u8; 80];
        bin.extend_from_slice(&1u32.to_le_bytes());
        for v in [
            0.0f32, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0,
        ] {
            bin.extend_from_slice(&v.to_le_bytes());
        }
        bin.extend_from_slice(&[0, 0]);
        let b = parse_stl(&bin).unwrap();
        assert_eq!(a, b);
        assert_eq!(a.triangles[0][1], Vector3::new(1.0, 0.0, 0.0));
    }

    #[test]
    fn truncated_and_garbage_stl_are_errors() {
        assert!(parse_stl(b"").is_err());
        assert!(parse_stl(&[7u8; 200]).is_err());
        assert!(parse_stl(b"solid x\nvertex 1 2\n").is_err());
    }

    #[test]
    fn package_urls_resolve_against_package_paths() {
        let dir = std::env::temp_dir().join(format!("pickarm-mesh-{}", std::process::id()));
        let mesh = dir.join("pkg/meshes/a.stl");
        std::fs::create_dir_all(mesh.parent().unwrap()).unwrap();
        std::fs::write(&mesh, b"solid\n").unwrap();
        let found = resolve_mesh(
            "package://pkg/meshes/a.stl",
            None,
            std::slice::from_ref(&dir),
        );
        assert_eq!(found.as_deref(), Some(mesh.as_path()));
        assert_eq!(
            resolve_mesh("meshes/a.stl", Some(&dir.join("pkg")), &[]),
            Some(mesh.clone())
        );
        assert_eq!(
            resolve_mesh("package://other/x.stl", None, std::slice::from_ref(&dir)),
            None
        );
        // Names that lead out of the package path and the URDF's folders are not read,
        // whether by `..`, an absolute path or `file://` (issue 19).
        let outside =
            std::env::temp_dir().join(format!("pickarm-mesh-out-{}.stl", std::process::id()));
        std::fs::write(&outside, b"solid\n").unwrap();
        let pkg = dir.join("pkg");
        let deep = dir.join("pkg/urdf/robot");
        std::fs::create_dir_all(&deep).unwrap();
        let name = outside.file_name().unwrap().to_str().unwrap();
        for f in [
            format!("package://pkg/../../../{name}"),
            format!("file://{}", outside.display()),
            outside.display().to_string(),
            format!("../../../../{name}"),
        ] {
            assert_eq!(
                resolve_mesh(&f, Some(&deep), std::slice::from_ref(&pkg)),
                None,
                "{f}"
            );
        }
        // `../meshes/` beside the URDF's folder is a description package's layout.
        assert_eq!(
            resolve_mesh("../meshes/a.stl", Some(&dir.join("pkg/urdf")), &[]),
            Some(dir.join("pkg/urdf/../meshes/a.stl"))
        );
        std::fs::remove_file(&outside).unwrap();
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

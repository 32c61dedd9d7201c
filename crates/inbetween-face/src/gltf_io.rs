//! glTF 2.0 meshes with morph targets (`.gltf` with external buffers, or `.glb`), read
//! through the `gltf` crate: the base mesh (all primitives of one mesh, merged), every
//! morph target's position deltas (sparse accessors expanded), the target names
//! (`mesh.extras.targetNames`, else the accessors' names, else `target N`), the default
//! weights, and the morph-weight animations as one track per target.

use std::path::Path;

use glam::Vec3;
use gltf::animation::{Interpolation as GltfInterpolation, Property, util::ReadOutputs};
use inbetween_anim::{Interpolation, Key, Track};

use crate::error::{Error, Result, io_error};
use crate::mesh::Mesh;

/// A mesh with morph targets, as a glTF file holds it.
#[derive(Clone, Debug)]
pub struct MorphModel {
    /// The base mesh (every primitive of the glTF mesh, merged in order).
    pub mesh: Mesh,
    /// Per target, its name and the displacement of every vertex.
    pub targets: Vec<(String, Vec<Vec3>)>,
    /// `mesh.weights` (zeros when absent).
    pub default_weights: Vec<f32>,
    /// The animations of the mesh's weights.
    pub animations: Vec<WeightAnimation>,
    /// Scalar per-vertex attributes, for painted masks: custom float attributes by
    /// their glTF names (`_MASK`, …) and the red channel of `COLOR_0` as `COLOR_0`
    /// (0 on primitives that lack one).
    pub attributes: std::collections::BTreeMap<String, Vec<f32>>,
}

/// A glTF animation channel of morph-target weights.
#[derive(Clone, Debug)]
pub struct WeightAnimation {
    /// The animation's name (`animation N` when unnamed).
    pub name: String,
    /// One track per target, in target order, with the sampler's interpolation:
    /// `STEP` → constant, `LINEAR` → linear, `CUBICSPLINE` → Hermite (tangents per
    /// second, as glTF defines them).
    pub tracks: Vec<Track<f32>>,
}

impl WeightAnimation {
    /// The weights at time `t`.
    pub fn sample(&self, t: f32) -> Vec<f32> {
        self.tracks.iter().map(|track| track.sample(t)).collect()
    }

    /// The first and last key times.
    pub fn span(&self) -> (f32, f32) {
        self.tracks
            .iter()
            .map(|t| t.span())
            .fold((f32::INFINITY, f32::NEG_INFINITY), |(a, b), (lo, hi)| {
                (a.min(lo), b.max(hi))
            })
    }
}

/// Reads the first mesh of a glTF or GLB file that has morph targets (or the first mesh
/// when none has).
pub fn read_gltf(path: &Path) -> Result<MorphModel> {
    let bytes = std::fs::read(path).map_err(io_error(path))?;
    let stem = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    parse_gltf(&path.display().to_string(), &stem, &bytes, path.parent())
}

/// Parses glTF or GLB bytes (errors name `file`; an unnamed mesh is called `stem`);
/// external buffers are read relative to `base`, and are an error without one.
pub fn parse_gltf(file: &str, stem: &str, bytes: &[u8], base: Option<&Path>) -> Result<MorphModel> {
    let file = file.to_string();
    let fail = |message: String| Error::Gltf {
        file: file.clone(),
        message,
    };
    // The gltf crate's GLB reader subtracts the header size from the declared length
    // unchecked (an overflow for a declared length under 12): reject that here.
    if bytes.len() >= 12 && &bytes[..4] == b"glTF" {
        let declared = u32::from_le_bytes([bytes[8], bytes[9], bytes[10], bytes[11]]);
        if declared < 12 {
            return Err(fail(format!(
                "the GLB header declares {declared} bytes, less than the header itself"
            )));
        }
    }
    let gltf = gltf::Gltf::from_slice(bytes).map_err(|e| fail(e.to_string()))?;
    let mut buffers = Vec::new();
    for buffer in gltf.buffers() {
        let data = match buffer.source() {
            gltf::buffer::Source::Bin => gltf
                .blob
                .clone()
                .ok_or_else(|| fail("the binary chunk is missing".into()))?,
            gltf::buffer::Source::Uri(uri) if uri.starts_with("data:") => {
                return Err(fail(format!(
                    "buffer {}: data URIs are not supported",
                    buffer.index()
                )));
            }
            gltf::buffer::Source::Uri(uri) => {
                let base =
                    base.ok_or_else(|| fail(format!("buffer {} is a separate file, {uri}", buffer.index())))?;
                let p = base.join(uri);
                std::fs::read(&p).map_err(io_error(&p))?
            }
        };
        if data.len() < buffer.length() {
            return Err(fail(format!(
                "buffer {} holds {} bytes, not the {} declared (truncated?)",
                buffer.index(),
                data.len(),
                buffer.length()
            )));
        }
        buffers.push(data);
    }
    let gltf_mesh = gltf
        .meshes()
        .find(|m| m.primitives().any(|p| p.morph_targets().len() > 0))
        .or_else(|| gltf.meshes().next())
        .ok_or_else(|| fail("no mesh".into()))?;
    let name = gltf_mesh
        .name()
        .map(str::to_string)
        .unwrap_or_else(|| stem.to_string());
    let get = |b: gltf::Buffer| buffers.get(b.index()).map(|d| d.as_slice());
    let mut positions: Vec<Vec3> = Vec::new();
    let mut triangles: Vec<[u32; 3]> = Vec::new();
    let mut targets: Vec<Vec<Vec3>> = Vec::new();
    let mut accessor_names: Vec<Option<String>> = Vec::new();
    let mut attributes: std::collections::BTreeMap<String, Vec<f32>> = Default::default();
    for (p, primitive) in gltf_mesh.primitives().enumerate() {
        if primitive.mode() != gltf::mesh::Mode::Triangles {
            return Err(fail(format!("primitive {p}: only triangles are supported")));
        }
        let reader = primitive.reader(get);
        let offset = positions.len() as u32;
        let own: Vec<Vec3> = reader
            .read_positions()
            .ok_or_else(|| fail(format!("primitive {p}: no POSITION")))?
            .map(Vec3::from_array)
            .collect();
        let count = own.len();
        match reader.read_indices() {
            Some(indices) => {
                let flat: Vec<u32> = indices.into_u32().collect();
                if !flat.len().is_multiple_of(3) {
                    return Err(fail(format!(
                        "primitive {p}: {} indices, not a multiple of 3",
                        flat.len()
                    )));
                }
                triangles.extend(
                    flat.chunks(3)
                        .map(|c| [c[0] + offset, c[1] + offset, c[2] + offset]),
                );
            }
            None => triangles.extend(
                (0..count as u32 / 3).map(|t| [3 * t + offset, 3 * t + 1 + offset, 3 * t + 2 + offset]),
            ),
        }
        let before = positions.len();
        for (semantic, accessor) in primitive.attributes() {
            use gltf::mesh::Semantic;
            let (name, values): (String, Option<Vec<f32>>) = match &semantic {
                Semantic::Colors(0) => (
                    "COLOR_0".into(),
                    reader
                        .read_colors(0)
                        .map(|c| c.into_rgb_f32().map(|c| c[0]).collect()),
                ),
                Semantic::Extras(n)
                    if accessor.data_type() == gltf::accessor::DataType::F32
                        && accessor.dimensions() == gltf::accessor::Dimensions::Scalar =>
                {
                    (
                        format!("_{n}"),
                        gltf::accessor::Iter::<f32>::new(accessor.clone(), get).map(|i| i.collect()),
                    )
                }
                _ => continue,
            };
            let values =
                values.ok_or_else(|| fail(format!("primitive {p}: attribute {name} cannot be read")))?;
            if values.len() != count || values.iter().any(|v| !v.is_finite()) {
                return Err(fail(format!(
                    "primitive {p}: attribute {name} needs {count} finite values, has {}",
                    values.len()
                )));
            }
            let column = attributes.entry(name).or_insert_with(|| vec![0.0; before]);
            column.resize(before, 0.0);
            column.extend(values);
        }
        positions.extend(own);
        for column in attributes.values_mut() {
            column.resize(positions.len(), 0.0);
        }
        let morphs: Vec<Vec<Vec3>> = reader
            .read_morph_targets()
            .map(|(pos, _, _)| match pos {
                Some(iter) => iter.map(Vec3::from_array).collect(),
                None => vec![Vec3::ZERO; count],
            })
            .collect();
        if p == 0 {
            targets = vec![Vec::new(); morphs.len()];
            accessor_names = primitive
                .morph_targets()
                .map(|t| t.positions().and_then(|a| a.name().map(str::to_string)))
                .collect();
        } else if morphs.len() != targets.len() {
            return Err(fail(format!(
                "primitive {p} has {} morph targets, primitive 0 has {}",
                morphs.len(),
                targets.len()
            )));
        }
        for (k, delta) in morphs.into_iter().enumerate() {
            if delta.len() != count {
                return Err(fail(format!(
                    "primitive {p}, target {k}: {} deltas for {count} vertices",
                    delta.len()
                )));
            }
            targets[k].extend(delta);
        }
    }
    let mesh = Mesh::new(&name, positions, triangles)?;
    let names = target_names(&gltf_mesh, &accessor_names, targets.len());
    for (k, delta) in targets.iter().enumerate() {
        crate::mesh::check_finite(&names[k], delta)?;
    }
    let default_weights = match gltf_mesh.weights() {
        Some(w) if w.len() == targets.len() => w.to_vec(),
        Some(w) => {
            return Err(fail(format!(
                "mesh.weights has {} entries for {} targets",
                w.len(),
                targets.len()
            )));
        }
        None => vec![0.0; targets.len()],
    };
    let animations = read_animations(&gltf, &buffers, gltf_mesh.index(), targets.len(), &file)?;
    Ok(MorphModel {
        mesh,
        targets: names.into_iter().zip(targets).collect(),
        default_weights,
        animations,
        attributes,
    })
}

/// The target names: `mesh.extras.targetNames` when it names every target, else the
/// position accessors' names, else `target N`.
fn target_names(mesh: &gltf::Mesh, accessors: &[Option<String>], count: usize) -> Vec<String> {
    let from_extras: Option<Vec<String>> = mesh.extras().as_ref().and_then(|raw| {
        let value: serde_json::Value = serde_json::from_str(raw.get()).ok()?;
        let names = value.get("targetNames")?.as_array()?;
        let names: Vec<String> = names
            .iter()
            .filter_map(|n| n.as_str().map(str::to_string))
            .collect();
        (names.len() == count).then_some(names)
    });
    from_extras.unwrap_or_else(|| {
        (0..count)
            .map(|k| {
                accessors
                    .get(k)
                    .cloned()
                    .flatten()
                    .unwrap_or_else(|| format!("target {k}"))
            })
            .collect()
    })
}

fn read_animations(
    gltf: &gltf::Gltf,
    buffers: &[Vec<u8>],
    mesh_index: usize,
    targets: usize,
    file: &str,
) -> Result<Vec<WeightAnimation>> {
    let fail = |message: String| Error::Gltf {
        file: file.to_string(),
        message,
    };
    let mut out = Vec::new();
    for (a, animation) in gltf.animations().enumerate() {
        for channel in animation.channels() {
            let target = channel.target();
            if target.property() != Property::MorphTargetWeights
                || target.node().mesh().map(|m| m.index()) != Some(mesh_index)
            {
                continue;
            }
            let name = animation
                .name()
                .map(str::to_string)
                .unwrap_or_else(|| format!("animation {a}"));
            let reader = channel.reader(|b| buffers.get(b.index()).map(|d| d.as_slice()));
            let times: Vec<f32> = reader
                .read_inputs()
                .ok_or_else(|| fail(format!("{name}: no key times")))?
                .collect();
            let values: Vec<f32> = match reader.read_outputs() {
                Some(ReadOutputs::MorphTargetWeights(w)) => w.into_f32().collect(),
                _ => return Err(fail(format!("{name}: no weight values"))),
            };
            let interpolation = channel.sampler().interpolation();
            let per_key = if interpolation == GltfInterpolation::CubicSpline {
                3 * targets
            } else {
                targets
            };
            if targets == 0 || values.len() != times.len() * per_key {
                return Err(fail(format!(
                    "{name}: {} weight values for {} keys of {targets} targets",
                    values.len(),
                    times.len()
                )));
            }
            let tracks = (0..targets)
                .map(|k| {
                    let keys = times
                        .iter()
                        .enumerate()
                        .map(|(i, &t)| match interpolation {
                            GltfInterpolation::Step => Key::new(t, values[i * targets + k])
                                .with_interpolation(Interpolation::Constant),
                            GltfInterpolation::Linear => Key::new(t, values[i * targets + k]),
                            GltfInterpolation::CubicSpline => {
                                let at = |part: usize| values[i * 3 * targets + part * targets + k];
                                Key::new(t, at(1))
                                    .with_interpolation(Interpolation::Hermite)
                                    .with_tangents(at(0), at(2))
                            }
                        })
                        .collect();
                    Track::named(&format!("{name}, target {k}"), keys)
                        .map_err(|e| fail(format!("{name}: {e}")))
                })
                .collect::<Result<Vec<_>>>()?;
            out.push(WeightAnimation { name, tracks });
        }
    }
    Ok(out)
}

/// A weight animation to write: key times and, per key, one weight per target (LINEAR).
#[derive(Clone, Debug, PartialEq)]
pub struct BakedWeights {
    /// The animation's name.
    pub name: String,
    /// Key times, increasing.
    pub times: Vec<f32>,
    /// Per key, the weights.
    pub weights: Vec<Vec<f32>>,
}

/// The GLB bytes of `mesh` with morph targets `targets` (name and per-vertex deltas;
/// names in `mesh.extras.targetNames`) and an optional weight animation sampled at its
/// keys (LINEAR), for viewers and engines to play back; `attributes` are written as
/// custom scalar float vertex attributes (names start with `_`, for example a painted
/// mask as `_MASK`).
pub fn glb_bytes(
    mesh: &Mesh,
    targets: &[(String, Vec<Vec3>)],
    attributes: &[(String, Vec<f32>)],
    animation: Option<&BakedWeights>,
    copyright: &str,
) -> Result<Vec<u8>> {
    use gltf::json::validation::Checked::Valid;
    use gltf::json::validation::USize64;
    use gltf::json::{self, accessor, animation as anim, buffer, mesh as jmesh};
    let n = mesh.positions().len();
    let invalid = |m: String| Error::Invalid(m);
    for (name, d) in targets {
        if d.len() != n {
            return Err(Error::Mismatch {
                reference: mesh.name().to_string(),
                other: name.clone(),
                what: format!("{} deltas for {n} vertices", d.len()),
            });
        }
    }
    if let Some(a) = animation {
        if a.times.len() != a.weights.len() || a.times.is_empty() {
            return Err(invalid(format!(
                "animation {:?}: {} times for {} weight rows",
                a.name,
                a.times.len(),
                a.weights.len()
            )));
        }
        if a.times.windows(2).any(|w| !(w[1] > w[0])) || a.times.iter().any(|t| !t.is_finite()) {
            return Err(invalid(format!(
                "animation {:?}: key times must increase",
                a.name
            )));
        }
        if let Some(row) = a
            .weights
            .iter()
            .position(|w| w.len() != targets.len() || w.iter().any(|x| !x.is_finite()))
        {
            return Err(invalid(format!(
                "animation {:?}: key {row} needs {} finite weights",
                a.name,
                targets.len()
            )));
        }
    }
    let mut bin: Vec<u8> = Vec::new();
    let mut root = json::Root {
        asset: json::Asset {
            copyright: Some(copyright.to_string()),
            generator: Some("inbetween-face".into()),
            ..Default::default()
        },
        ..Default::default()
    };
    // Appends floats (or u32s) as a buffer view and an accessor; returns the accessor.
    let mut push = |root: &mut json::Root,
                    bytes: Vec<u8>,
                    count: usize,
                    ty: accessor::Type,
                    component: accessor::ComponentType,
                    bounds: Option<(Vec<f32>, Vec<f32>)>,
                    target: Option<buffer::Target>| {
        while !bin.len().is_multiple_of(4) {
            bin.push(0);
        }
        let view = root.push(buffer::View {
            buffer: json::Index::new(0),
            byte_length: USize64(bytes.len() as u64),
            byte_offset: Some(USize64(bin.len() as u64)),
            byte_stride: None,
            name: None,
            target: target.map(Valid),
            extensions: None,
            extras: Default::default(),
        });
        bin.extend_from_slice(&bytes);
        let (min, max) = match bounds {
            Some((lo, hi)) => (Some(json::Value::from(lo)), Some(json::Value::from(hi))),
            None => (None, None),
        };
        root.push(accessor::Accessor {
            buffer_view: Some(view),
            byte_offset: None,
            count: USize64(count as u64),
            component_type: Valid(accessor::GenericComponentType(component)),
            extensions: None,
            extras: Default::default(),
            type_: Valid(ty),
            min,
            max,
            name: None,
            normalized: false,
            sparse: None,
        })
    };
    let vec3_bytes = |v: &[Vec3]| {
        v.iter()
            .flat_map(|p| p.to_array())
            .flat_map(f32::to_le_bytes)
            .collect::<Vec<u8>>()
    };
    let bounds = |v: &[Vec3]| {
        let (lo, hi) = v.iter().fold(
            (Vec3::splat(f32::INFINITY), Vec3::splat(f32::NEG_INFINITY)),
            |(a, b), p| (a.min(*p), b.max(*p)),
        );
        (lo.to_array().to_vec(), hi.to_array().to_vec())
    };
    let positions = push(
        &mut root,
        vec3_bytes(mesh.positions()),
        n,
        accessor::Type::Vec3,
        accessor::ComponentType::F32,
        Some(bounds(mesh.positions())),
        Some(buffer::Target::ArrayBuffer),
    );
    let indices: Vec<u8> = mesh
        .triangles()
        .iter()
        .flatten()
        .flat_map(|i| i.to_le_bytes())
        .collect();
    let indices = push(
        &mut root,
        indices,
        mesh.triangles().len() * 3,
        accessor::Type::Scalar,
        accessor::ComponentType::U32,
        None,
        Some(buffer::Target::ElementArrayBuffer),
    );
    let morphs: Vec<jmesh::MorphTarget> = targets
        .iter()
        .map(|(_, d)| jmesh::MorphTarget {
            positions: Some(push(
                &mut root,
                vec3_bytes(d),
                n,
                accessor::Type::Vec3,
                accessor::ComponentType::F32,
                Some(bounds(d)),
                Some(buffer::Target::ArrayBuffer),
            )),
            normals: None,
            tangents: None,
        })
        .collect();
    let mut vertex_attributes = vec![(Valid(jmesh::Semantic::Positions), positions)];
    for (name, values) in attributes {
        let Some(custom) = name.strip_prefix('_') else {
            return Err(invalid(format!(
                "attribute {name:?}: custom attribute names start with _"
            )));
        };
        if values.len() != n || values.iter().any(|v| !v.is_finite()) {
            return Err(invalid(format!(
                "attribute {name:?}: needs {n} finite values, has {}",
                values.len()
            )));
        }
        let lo = values.iter().copied().fold(f32::INFINITY, f32::min);
        let hi = values.iter().copied().fold(f32::NEG_INFINITY, f32::max);
        let bytes = values.iter().flat_map(|v| v.to_le_bytes()).collect();
        let accessor = push(
            &mut root,
            bytes,
            n,
            accessor::Type::Scalar,
            accessor::ComponentType::F32,
            Some((vec![lo], vec![hi])),
            Some(buffer::Target::ArrayBuffer),
        );
        vertex_attributes.push((Valid(jmesh::Semantic::Extras(custom.to_string())), accessor));
    }
    let names: Vec<&str> = targets.iter().map(|(name, _)| name.as_str()).collect();
    let extras =
        serde_json::value::RawValue::from_string(serde_json::json!({ "targetNames": names }).to_string())
            .map_err(|e| invalid(e.to_string()))?;
    let mesh_index = root.push(jmesh::Mesh {
        extensions: None,
        extras: Some(extras),
        name: Some(mesh.name().to_string()),
        primitives: vec![jmesh::Primitive {
            attributes: vertex_attributes.into_iter().collect(),
            extensions: None,
            extras: Default::default(),
            indices: Some(indices),
            material: None,
            mode: Valid(jmesh::Mode::Triangles),
            targets: if morphs.is_empty() { None } else { Some(morphs) },
        }],
        weights: if targets.is_empty() {
            None
        } else {
            Some(vec![0.0; targets.len()])
        },
    });
    let node = root.push(json::Node {
        mesh: Some(mesh_index),
        name: Some(mesh.name().to_string()),
        ..Default::default()
    });
    let scene = root.push(json::Scene {
        extensions: None,
        extras: Default::default(),
        name: None,
        nodes: vec![node],
    });
    root.scene = Some(scene);
    if let Some(a) = animation {
        let times: Vec<u8> = a.times.iter().flat_map(|t| t.to_le_bytes()).collect();
        let lo = a.times[0];
        let hi = a.times[a.times.len() - 1];
        let input = push(
            &mut root,
            times,
            a.times.len(),
            accessor::Type::Scalar,
            accessor::ComponentType::F32,
            Some((vec![lo], vec![hi])),
            None,
        );
        let values: Vec<u8> = a.weights.iter().flatten().flat_map(|w| w.to_le_bytes()).collect();
        let output = push(
            &mut root,
            values,
            a.times.len() * targets.len(),
            accessor::Type::Scalar,
            accessor::ComponentType::F32,
            None,
            None,
        );
        root.push(anim::Animation {
            extensions: None,
            extras: Default::default(),
            channels: vec![anim::Channel {
                sampler: json::Index::new(0),
                target: anim::Target {
                    extensions: None,
                    extras: Default::default(),
                    node,
                    path: Valid(anim::Property::MorphTargetWeights),
                },
                extensions: None,
                extras: Default::default(),
            }],
            name: Some(a.name.clone()),
            samplers: vec![anim::Sampler {
                extensions: None,
                extras: Default::default(),
                input,
                interpolation: Valid(anim::Interpolation::Linear),
                output,
            }],
        });
    }
    while !bin.len().is_multiple_of(4) {
        bin.push(0);
    }
    root.push(buffer::Buffer {
        byte_length: USize64(bin.len() as u64),
        name: None,
        uri: None,
        extensions: None,
        extras: Default::default(),
    });
    let mut text = json::serialize::to_string(&root).map_err(|e| invalid(e.to_string()))?;
    while !text.len().is_multiple_of(4) {
        text.push(' ');
    }
    let glb = gltf::binary::Glb {
        header: gltf::binary::Header {
            magic: *b"glTF",
            version: 2,
            length: (12 + 8 + text.len() + 8 + bin.len()) as u32,
        },
        json: std::borrow::Cow::Owned(text.into_bytes()),
        bin: Some(std::borrow::Cow::Owned(bin)),
    };
    glb.to_vec().map_err(|e| invalid(e.to_string()))
}

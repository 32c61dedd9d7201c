//! `inbetween face`: blend, analyse and bake facial animation on a blendshape model
//! (a glTF/GLB with morph targets; the embedded ICT head by default).

use std::path::{Path, PathBuf};

use glam::Vec3;
use inbetween_face::gltf_io::{MorphModel, read_gltf};
use inbetween_face::obj::{obj_text, read_obj};
use inbetween_face::render::{Shading, View, ict_overlays, render, save_png};
use inbetween_face::{Blendshapes, Mask, Pca, Rig};

/// Options of `inbetween face`.
#[derive(clap::Args)]
pub struct Args {
    #[command(subcommand)]
    command: FaceCommand,
}

#[derive(clap::Subcommand)]
enum FaceCommand {
    /// Pose the face from shape weights or rig controls (optionally a regional blend)
    /// and write it as OBJ or PNG.
    Blend(BlendArgs),
    /// Principal components of the model's shapes (or of OBJ poses): variance per
    /// component and the counts for 80/90/95/99 %.
    Pca(PcaArgs),
    /// Bake an animation (the model's glTF weight animation, or keyed rig controls) at a
    /// frame rate: an OBJ sequence, or a GLB with the morph targets and the weights.
    Bake(BakeArgs),
}

#[derive(clap::Args)]
struct ModelArg {
    /// Blendshape model (glTF or GLB with morph targets); the embedded ICT head when
    /// omitted.
    #[arg(long)]
    model: Option<PathBuf>,
}

#[derive(clap::Args)]
struct BlendArgs {
    #[command(flatten)]
    model: ModelArg,
    /// Shape weights, `name=value,…` (the others 0).
    #[arg(long, value_delimiter = ',')]
    weights: Vec<String>,
    /// Rig controls instead of weights, `control=value,…` (the ARKit rig; `face blend
    /// --list-controls` names them).
    #[arg(long, value_delimiter = ',', conflicts_with = "weights")]
    controls: Vec<String>,
    /// Print the rig's controls and the model's shapes, then stop.
    #[arg(long)]
    list_controls: bool,
    /// Weights inside a region (regional blend): `name=value,…`; `--weights` apply
    /// outside it.
    #[arg(long, value_delimiter = ',')]
    inside: Vec<String>,
    /// The region as a plane: `px,py,pz,nx,ny,nz,width` (the side the normal points to,
    /// a smooth ramp `width` wide).
    #[arg(long, allow_hyphen_values = true)]
    plane: Option<String>,
    /// The region as a painted mask (JSON: `{"values": […]}` or `{"indices": […]}`).
    #[arg(long, conflicts_with = "plane")]
    mask: Option<PathBuf>,
    /// The region as a mask painted on the model as a vertex attribute (`_MASK`, or
    /// `COLOR_0` for its red channel).
    #[arg(long, conflicts_with_all = ["plane", "mask"])]
    mask_attribute: Option<String>,
    /// Output: `.obj` or `.png` (written atomically).
    #[arg(short, long)]
    output: PathBuf,
    /// PNG shading.
    #[arg(long, value_enum, default_value_t = ShadingArg::Smooth)]
    shading: ShadingArg,
    /// PNG: turn the head about the vertical axis by this many degrees.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    yaw: f32,
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum ShadingArg {
    Smooth,
    Flat,
}

#[derive(clap::Args)]
struct PcaArgs {
    #[command(flatten)]
    model: ModelArg,
    /// OBJ poses of one mesh to analyse instead of the model's shapes.
    #[arg(long, value_delimiter = ',')]
    poses: Vec<PathBuf>,
    /// How many components to list.
    #[arg(long, default_value_t = 12)]
    show: usize,
}

#[derive(clap::Args)]
struct BakeArgs {
    #[command(flatten)]
    model: ModelArg,
    /// The model's glTF weight animation to bake (by name; the first when omitted).
    #[arg(long, conflicts_with = "controls")]
    animation: Option<String>,
    /// Keyed rig controls instead: JSON `{"control name": <track>, …}`, each track in the
    /// `inbetween track` format (scalar values).
    #[arg(long)]
    controls: Option<PathBuf>,
    /// Frames per second.
    #[arg(long, default_value_t = 30.0)]
    rate: f64,
    /// Folder for `frame_0000.obj`, … (created if missing), or a `.glb` file: the mesh,
    /// its morph targets and the baked weights as a LINEAR weight animation.
    #[arg(short, long)]
    out: PathBuf,
}

/// Runs the subcommand.
pub fn run(args: Args) -> Result<(), String> {
    match args.command {
        FaceCommand::Blend(a) => blend(a),
        FaceCommand::Pca(a) => pca(a),
        FaceCommand::Bake(a) => bake(a),
    }
}

fn load(model: &ModelArg) -> Result<(MorphModel, Blendshapes), String> {
    let m = match &model.model {
        Some(path) => read_gltf(path).map_err(|e| e.to_string())?,
        None => crate::ict::model(),
    };
    if m.targets.is_empty() {
        return Err(format!("{}: the mesh has no morph targets", m.mesh.name()));
    }
    let shapes = Blendshapes::from_morph_model(&m).map_err(|e| e.to_string())?;
    Ok((m, shapes))
}

/// `name=value` pairs.
fn pairs(items: &[String], what: &str) -> Result<Vec<(String, f32)>, String> {
    items
        .iter()
        .filter(|s| !s.trim().is_empty())
        .map(|item| {
            let (name, value) = item
                .rsplit_once('=')
                .ok_or_else(|| format!("--{what}: {item:?} is not name=value"))?;
            let v: f32 = value
                .trim()
                .parse()
                .map_err(|_| format!("--{what}: {value:?} is not a number"))?;
            if !v.is_finite() {
                return Err(format!("--{what}: {name} = {v} is not finite"));
            }
            Ok((name.trim().to_string(), v))
        })
        .collect()
}

fn shape_weights(shapes: &Blendshapes, items: &[String], what: &str) -> Result<Vec<f32>, String> {
    let set = pairs(items, what)?;
    let refs: Vec<(&str, f32)> = set.iter().map(|(n, v)| (n.as_str(), *v)).collect();
    shapes.weights_of(&refs).map_err(|e| format!("--{what}: {e}"))
}

fn blend(args: BlendArgs) -> Result<(), String> {
    let (model, shapes) = load(&args.model)?;
    let rig = Rig::arkit(&shapes).map_err(|e| e.to_string())?;
    if args.list_controls {
        for c in rig.controls() {
            println!("control {:?} {}..={}", c.name, c.range.0, c.range.1);
        }
        for name in shapes.names() {
            println!("shape {name}");
        }
        return Ok(());
    }
    let outside = if args.controls.is_empty() {
        shape_weights(&shapes, &args.weights, "weights")?
    } else {
        let values = pairs(&args.controls, "controls")?;
        let refs: Vec<(&str, f32)> = values.iter().map(|(n, v)| (n.as_str(), *v)).collect();
        rig.weights(&refs).map_err(|e| format!("--controls: {e}"))?
    };
    let mesh = shapes.neutral();
    let mask = match (&args.plane, &args.mask) {
        (Some(spec), _) => {
            let v: Vec<f32> = spec
                .split(',')
                .map(|x| {
                    x.trim()
                        .parse::<f32>()
                        .map_err(|_| format!("--plane: {x:?} is not a number"))
                })
                .collect::<Result<_, _>>()?;
            if v.len() != 7 {
                return Err(format!(
                    "--plane: needs px,py,pz,nx,ny,nz,width (7 numbers), got {}",
                    v.len()
                ));
            }
            Some(
                Mask::plane(
                    "--plane",
                    mesh,
                    Vec3::new(v[0], v[1], v[2]),
                    Vec3::new(v[3], v[4], v[5]),
                    v[6],
                )
                .map_err(|e| format!("--plane: {e}"))?,
            )
        }
        (None, Some(path)) => {
            let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
            Some(Mask::from_json(&path.display().to_string(), mesh, &text).map_err(|e| e.to_string())?)
        }
        (None, None) => match &args.mask_attribute {
            Some(name) => {
                Some(Mask::from_attribute(&model, name).map_err(|e| format!("--mask-attribute: {e}"))?)
            }
            None => None,
        },
    };
    let pose = match mask {
        Some(mask) => {
            let inside = shape_weights(&shapes, &args.inside, "inside")?;
            mask.blend_weights(&shapes, &inside, &outside)
                .map_err(|e| e.to_string())?
        }
        None if !args.inside.is_empty() => return Err("--inside needs a region (--plane or --mask)".into()),
        None => shapes.evaluate(&outside).map_err(|e| e.to_string())?,
    };
    write_pose(&model, &shapes, &pose, &args.output, args.shading, args.yaw)?;
    println!("{}", args.output.display());
    Ok(())
}

fn write_pose(
    model: &MorphModel,
    shapes: &Blendshapes,
    pose: &[Vec3],
    output: &Path,
    shading: ShadingArg,
    yaw: f32,
) -> Result<(), String> {
    match output
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .as_deref()
    {
        Some("obj") => {
            let text = obj_text(
                shapes.neutral(),
                pose,
                &["written by inbetween face", crate::ict::CREDIT],
            );
            inbetween_io::atomic::write_atomic(output, text.as_bytes()).map_err(|e| e.to_string())
        }
        Some("png") => {
            let view = View {
                shading: match shading {
                    ShadingArg::Smooth => Shading::Smooth,
                    ShadingArg::Flat => Shading::Flat,
                },
                yaw: yaw.to_radians(),
                hidden: if model.mesh.positions().len() == 26_719 {
                    ict_overlays()
                } else {
                    Vec::new()
                },
                ..View::default()
            };
            let image = render(shapes.neutral(), pose, &view).map_err(|e| e.to_string())?;
            save_png(&image, output).map_err(|e| e.to_string())
        }
        _ => Err(format!(
            "{}: the output must end in .obj or .png",
            output.display()
        )),
    }
}

fn pca(args: PcaArgs) -> Result<(), String> {
    let poses: Vec<Vec<Vec3>> = if args.poses.is_empty() {
        let (_, shapes) = load(&args.model)?;
        let neutral = shapes.neutral().positions();
        shapes
            .deltas()
            .iter()
            .map(|d| neutral.iter().zip(d).map(|(n, d)| *n + *d).collect())
            .collect()
    } else {
        let meshes = args
            .poses
            .iter()
            .map(|p| read_obj(p).map_err(|e| e.to_string()))
            .collect::<Result<Vec<_>, _>>()?;
        for m in &meshes[1..] {
            meshes[0].corresponds(m).map_err(|e| e.to_string())?;
        }
        meshes.iter().map(|m| m.positions().to_vec()).collect()
    };
    let start = std::time::Instant::now();
    let pca = Pca::fit(&poses, None).map_err(|e| e.to_string())?;
    let took = start.elapsed();
    println!(
        "{} poses of {} vertices: {} components in {:.1} ms",
        poses.len(),
        poses[0].len(),
        pca.len(),
        took.as_secs_f64() * 1e3
    );
    println!("component,variance,share,cumulative");
    let mut cumulative = 0.0;
    for (i, (v, s)) in pca
        .variances()
        .iter()
        .zip(pca.variance_explained())
        .enumerate()
        .take(args.show)
    {
        cumulative += s;
        println!("{},{v:.6e},{s:.6},{cumulative:.6}", i + 1);
    }
    for f in [0.8, 0.9, 0.95, 0.99] {
        println!("components for {:.0}%: {}", f * 100.0, pca.components_for(f));
    }
    Ok(())
}

fn bake(args: BakeArgs) -> Result<(), String> {
    if !(args.rate > 0.0 && args.rate <= 1000.0) {
        return Err(format!(
            "--rate: must be in (0, 1000] frames per second, got {}",
            args.rate
        ));
    }
    let (model, shapes) = load(&args.model)?;
    // The weights at time t, and the time span.
    type Sampler<'a> = Box<dyn Fn(f32) -> Result<Vec<f32>, String> + 'a>;
    let (sample, span): (Sampler, (f32, f32)) = match &args.controls {
        Some(path) => {
            let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
            let json: serde_json::Value =
                serde_json::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))?;
            let object = json
                .as_object()
                .ok_or_else(|| format!("{}: expected an object of control tracks", path.display()))?;
            let mut tracks = Vec::new();
            for (name, track) in object {
                let file = format!("{}: {name}", path.display());
                match inbetween_io::track::load(&track.to_string(), &file).map_err(|e| e.to_string())? {
                    inbetween_io::track::LoadedTrack::D1(t) => tracks.push((name.clone(), t)),
                    _ => return Err(format!("{file}: a control track has scalar values")),
                }
            }
            if tracks.is_empty() {
                return Err(format!("{}: no control tracks", path.display()));
            }
            let span = tracks
                .iter()
                .fold((f32::INFINITY, f32::NEG_INFINITY), |(a, b), (_, t)| {
                    let (lo, hi) = t.span();
                    (a.min(lo as f32), b.max(hi as f32))
                });
            let rig = Rig::arkit(&shapes).map_err(|e| e.to_string())?;
            for (name, _) in &tracks {
                rig.index(name).map_err(|e| format!("{}: {e}", path.display()))?;
            }
            (
                Box::new(move |t: f32| {
                    let values: Vec<(&str, f32)> = tracks
                        .iter()
                        .map(|(n, tr)| (n.as_str(), tr.sample(t as f64) as f32))
                        .collect();
                    rig.weights_clamped(&values).map_err(|e| e.to_string())
                }),
                span,
            )
        }
        None => {
            let animation = match &args.animation {
                Some(name) => model.animations.iter().find(|a| &a.name == name).ok_or_else(|| {
                    let names: Vec<&str> = model.animations.iter().map(|a| a.name.as_str()).collect();
                    format!("--animation: no animation named {name:?} (the model has {names:?})")
                })?,
                None => model
                    .animations
                    .first()
                    .ok_or("the model has no weight animation; give --controls")?,
            };
            let span = animation.span();
            (Box::new(move |t: f32| Ok(animation.sample(t))), span)
        }
    };
    let frames = ((span.1 - span.0) as f64 * args.rate).floor() as usize + 1;
    if frames > 100_000 {
        return Err(format!("{frames} frames is more than 100,000; lower --rate"));
    }
    if args
        .out
        .extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("glb"))
    {
        let times: Vec<f32> = (0..frames)
            .map(|f| span.0 + (f as f64 / args.rate) as f32)
            .collect();
        let weights = times.iter().map(|&t| sample(t)).collect::<Result<Vec<_>, _>>()?;
        let baked = inbetween_face::gltf_io::BakedWeights {
            name: args.animation.clone().unwrap_or_else(|| "baked".into()),
            times,
            weights,
        };
        let bytes = inbetween_face::gltf_io::glb_bytes(
            &model.mesh,
            &model.targets,
            &[],
            Some(&baked),
            crate::ict::CREDIT,
        )
        .map_err(|e| e.to_string())?;
        inbetween_io::atomic::write_atomic(&args.out, &bytes).map_err(|e| e.to_string())?;
        println!("{frames} frames of weights in {}", args.out.display());
        return Ok(());
    }
    std::fs::create_dir_all(&args.out).map_err(|e| format!("{}: {e}", args.out.display()))?;
    let bar = indicatif::ProgressBar::new(frames as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} frames {eta}")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    for f in 0..frames {
        let t = span.0 + (f as f64 / args.rate) as f32;
        let w = sample(t)?;
        let pose = shapes
            .evaluate(&w)
            .map_err(|e| format!("frame {f} (t = {t}): {e}"))?;
        let text = obj_text(
            shapes.neutral(),
            &pose,
            &[
                &format!("frame {f}, t = {t} s, written by inbetween face bake"),
                crate::ict::CREDIT,
            ],
        );
        let path = args.out.join(format!("frame_{f:04}.obj"));
        inbetween_io::atomic::write_atomic(&path, text.as_bytes()).map_err(|e| e.to_string())?;
        bar.inc(1);
    }
    bar.finish_and_clear();
    println!("{frames} frames in {}", args.out.display());
    Ok(())
}

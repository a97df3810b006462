//! Pictures: `pathmodes run --svg/--png` and `pathmodes render` on the paper's surfaces
//! and on plane, SE(2) and SE(3) results; the files are checked as SVG (XML) and PNG
//! (decoded), and bad result files give clear errors.

use crate::common;

use pathmodes::ModeSet;
use pathmodes::render::palette::{MODE_COLOURS, hex, mode_colour};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn pathmodes(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_pathmodes"))
        .args(args)
        .current_dir(common::root())
        .output()
        .expect("pathmodes runs")
}

fn scratch() -> PathBuf {
    common::scratch("render")
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// Run a world with `--json --svg --png` in one go; the result and the two files.
fn run_with_pictures(world: &str) -> (ModeSet, PathBuf, PathBuf, PathBuf) {
    let dir = scratch();
    let (json, svg, png) = (
        dir.join(format!("{world}.json")),
        dir.join(format!("{world}.svg")),
        dir.join(format!("{world}.png")),
    );
    let file = format!("worlds/{world}.toml");
    let o = pathmodes(&[
        "run",
        &file,
        "--json",
        s(&json),
        "--svg",
        s(&svg),
        "--png",
        s(&png),
    ]);
    assert!(
        o.status.success(),
        "{world}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    let set: ModeSet = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert!(!set.modes.is_empty(), "{world}: no modes");
    (set, json, svg, png)
}

/// The SVG parses; every mode's colour strokes its legend swatch and at least one piece
/// of curve, and no other palette colour is used; the legend lists every mode's cost.
fn check_svg(world: &str, set: &ModeSet, svg: &Path) {
    let text = std::fs::read_to_string(svg).unwrap();
    let doc = roxmltree::Document::parse(&text).unwrap_or_else(|e| panic!("{world}: {e}"));
    let root = doc.root_element();
    assert_eq!(root.tag_name().name(), "svg");
    assert_eq!(root.attribute("width"), Some("960"));
    assert_eq!(root.attribute("height"), Some("680"));
    let strokes: Vec<String> = doc
        .descendants()
        .filter(|n| n.tag_name().name() == "polyline")
        .filter_map(|n| n.attribute("stroke").map(|c| c.to_uppercase()))
        .collect();
    let count = |c: &str| strokes.iter().filter(|s| s.as_str() == c).count();
    let shown = set.modes.len().min(MODE_COLOURS.len());
    for i in 0..shown {
        let n = count(&hex(mode_colour(i)));
        assert!(
            n >= 2,
            "{world}: mode {i} drawn by {n} polylines (legend + curve)"
        );
    }
    for c in &MODE_COLOURS[shown..] {
        assert_eq!(
            count(&hex(*c)),
            0,
            "{world}: unused colour {} drawn",
            hex(*c)
        );
    }
    let texts: Vec<&str> = doc
        .descendants()
        .filter(|n| n.tag_name().name() == "text")
        .filter_map(|n| n.text().map(str::trim))
        .collect();
    for (i, m) in set.modes.iter().enumerate() {
        let label = format!("{i}: {:.3}", m.cost);
        assert!(
            texts.iter().any(|t| t.starts_with(&label)),
            "{world}: legend lacks {label:?}: {texts:?}"
        );
    }
}

/// The PNG decodes at the picture's size, is not blank, and shows every mode's colour
/// on more pixels than its legend swatch alone covers (30 × 4).
fn check_png(world: &str, set: &ModeSet, png_file: &Path) {
    let decoder = png::Decoder::new(std::io::BufReader::new(
        std::fs::File::open(png_file).unwrap(),
    ));
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!((info.width, info.height), (960, 680), "{world}");
    assert_eq!(info.color_type, png::ColorType::Rgb, "{world}");
    let pixels: Vec<[u8; 3]> = buf[..info.buffer_size()]
        .chunks(3)
        .map(|c| [c[0], c[1], c[2]])
        .collect();
    let white = pixels.iter().filter(|p| **p == [255, 255, 255]).count();
    assert!(
        white < pixels.len() * 9 / 10,
        "{world}: {white} of {} pixels white",
        pixels.len()
    );
    for i in 0..set.modes.len().min(MODE_COLOURS.len()) {
        let c = mode_colour(i);
        let n = pixels.iter().filter(|p| **p == c).count();
        assert!(n > 250, "{world}: mode {i} colour on only {n} pixels");
    }
}

/// `render` of the result file draws the same pictures as `run` did.
fn check_render_matches(world: &str, json: &Path, svg: &Path, png: &Path) {
    let dir = scratch();
    let (svg2, png2) = (
        dir.join(format!("{world}-again.svg")),
        dir.join(format!("{world}-again.png")),
    );
    let o = pathmodes(&["render", s(json), "--svg", s(&svg2), "--png", s(&png2)]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(std::fs::read(svg).unwrap(), std::fs::read(&svg2).unwrap());
    assert_eq!(std::fs::read(png).unwrap(), std::fs::read(&png2).unwrap());
}

fn check_world(world: &str) {
    let (set, json, svg, png) = run_with_pictures(world);
    check_svg(world, &set, &svg);
    check_png(world, &set, &png);
    check_render_matches(world, &json, &svg, &png);
}

#[test]
fn paper_sphere_renders() {
    check_world("sphere");
}

#[test]
fn paper_torus_renders() {
    check_world("torus");
}

#[test]
fn paper_mobius_renders() {
    check_world("mobius");
}

#[test]
fn paper_klein_renders() {
    check_world("klein");
}

#[test]
fn plane_renders_as_a_top_view() {
    check_world("plane-two-discs");
}

#[test]
fn se2_renders_with_body_footprints() {
    check_world("se2-l-pillars");
    // Five footprints of the L (two boxes each) along every mode, in its colour.
    let text = std::fs::read_to_string(scratch().join("se2-l-pillars.svg")).unwrap();
    let doc = roxmltree::Document::parse(&text).unwrap();
    let filled = |c: &str| {
        doc.descendants()
            .filter(|n| n.tag_name().name() == "polygon")
            .filter(|n| n.attribute("fill").map(str::to_uppercase).as_deref() == Some(c))
            .count()
    };
    assert_eq!(filled(&hex(mode_colour(0))), 10);
}

#[test]
fn se3_renders_in_three_dimensions() {
    check_world("se3-bug-trap");
}

#[test]
fn render_needs_a_picture_flag() {
    let o = pathmodes(&["render", "result.json"]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn render_rejects_malformed_json_with_exit_code_3() {
    let dir = scratch();
    let bad = dir.join("bad.json");
    std::fs::write(&bad, "{\"problem\": \"x\",\n  \"modes\": [1, 2,, ]}").unwrap();
    let svg = dir.join("bad.svg");
    let o = pathmodes(&["render", s(&bad), "--svg", s(&svg)]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(3), "{err}");
    assert!(err.starts_with("Error: "), "{err}");
    assert!(err.contains("bad.json"), "{err}");
    assert!(err.contains("not a pathmodes result"), "{err}");
    assert!(err.contains("line 2"), "{err}");
    assert!(!svg.exists());

    // Well-formed JSON that is no result, and a result without its scene.
    std::fs::write(&bad, "[1, 2, 3]").unwrap();
    let o = pathmodes(&["render", s(&bad), "--svg", s(&svg)]);
    assert_eq!(o.status.code(), Some(3));
    let (set, ..) = run_with_pictures("plane-one-disc");
    let mut bare = serde_json::to_value(&set).unwrap();
    bare.as_object_mut().unwrap().remove("scene");
    std::fs::write(&bad, bare.to_string()).unwrap();
    let o = pathmodes(&["render", s(&bad), "--png", s(&dir.join("bare.png"))]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(3), "{err}");
    assert!(err.contains("no \"scene\""), "{err}");

    // A missing file is an I/O error.
    let o = pathmodes(&["render", s(&dir.join("missing.json")), "--svg", s(&svg)]);
    assert_eq!(o.status.code(), Some(4));
}

#[test]
fn results_without_modes_or_with_absurd_coordinates_still_draw() {
    // No path found: the picture has the obstacles and a legend saying so.
    let (set, ..) = run_with_pictures("plane-one-disc");
    let mut empty = set.clone();
    empty.modes.clear();
    let picture = pathmodes::render::render(&empty).unwrap();
    let svg = picture.to_svg().unwrap();
    assert!(svg.contains("no path found"));
    roxmltree::Document::parse(&svg).unwrap();
    assert!(!picture.to_png().unwrap().is_empty());
    // Coordinates far outside the room are drawn (clipped), not a hang or a panic.
    let mut far = set;
    far.modes[0].points[0] = [1e300, -1e300, 0.0];
    let picture = pathmodes::render::render(&far).unwrap();
    assert!(!picture.to_png().unwrap().is_empty());
}

//! The command line, in-process through `run` and as the real binary: `list`, `render` to
//! PNG and GIF with every option, and each error case exiting non-zero with one line.

use image::AnimationDecoder;
use image::codecs::gif::GifDecoder;
use kinetica_sandbox::error::{EXIT_FAILURE, EXIT_USAGE};
use kinetica_sandbox::{Action, CliError, run};
use std::path::PathBuf;
use std::process::Command;

/// A fresh scratch directory for one test.
fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("kinetica-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Runs the CLI in-process; returns stdout or the error.
fn cli(args: &[&str]) -> Result<String, CliError> {
    let mut out = Vec::new();
    let mut argv = vec!["kinetica-sandbox"];
    argv.extend_from_slice(args);
    match run(argv, &mut out)? {
        Action::Done => Ok(String::from_utf8(out).unwrap()),
        Action::OpenApp(o) => panic!("expected a command, got the app with {o:?}"),
    }
}

fn usage_error(args: &[&str]) -> String {
    let e = cli(args).expect_err("should fail");
    assert_eq!(e.code, EXIT_USAGE, "{args:?}: {e}");
    assert!(!e.message.contains('\n'), "one line: {e:?}");
    e.message
}

fn failure(args: &[&str]) -> String {
    let e = cli(args).expect_err("should fail");
    assert_eq!(e.code, EXIT_FAILURE, "{args:?}: {e}");
    assert!(!e.message.contains('\n'), "one line: {e:?}");
    e.message
}

fn png(path: &std::path::Path) -> image::RgbaImage {
    image::open(path).unwrap().to_rgba8()
}

#[test]
fn list_prints_every_demo_with_chapter_name_and_input() {
    let out = cli(&["list"]).unwrap();
    let lines: Vec<&str> = out.lines().collect();
    let catalog = kinetica_demos::catalog();
    assert_eq!(lines.len(), catalog.len());
    for (line, entry) in lines.iter().zip(catalog) {
        let fields: Vec<&str> = line.split_whitespace().collect();
        let i = entry.info;
        assert_eq!(fields, [i.id, &i.chapter.to_string(), i.name, i.input.as_str()]);
    }
    assert!(out.contains("ch05-ship-sim") && out.contains("keyboard"));
    let long = cli(&["list", "--long"]).unwrap();
    let row = long.lines().find(|l| l.starts_with("ch09-point-hit-test-shape\t")).unwrap();
    let fields: Vec<&str> = row.split('\t').collect();
    assert_eq!(fields.len(), 7);
    assert_eq!(fields[4], "hitTestPoint with shapeFlag=true: an exact shape test");
    assert_eq!(fields[6], "ch09-point-hit-test", "a variant names its base");
}

#[test]
fn render_writes_the_stage_at_the_requested_frame() {
    let dir = scratch("frames");
    let (f0, f30, f30b) = (dir.join("f0.png"), dir.join("f30.png"), dir.join("f30b.png"));
    let out = cli(&["render", "ch05-velocity1", "--out", f0.to_str().unwrap()]).unwrap();
    assert_eq!(out.trim(), format!("wrote {} (550x400, frame 0)", f0.display()));
    let out = cli(&["render", "ch05-velocity1", "--frames", "30", "--out", f30.to_str().unwrap()])
        .unwrap();
    assert!(out.contains("frame 30"), "{out}");
    cli(&["render", "ch05-velocity1", "--frames", "30", "--out", f30b.to_str().unwrap()]).unwrap();
    let (a, b, c) = (png(&f0), png(&f30), png(&f30b));
    assert_eq!(a.dimensions(), (550, 400));
    assert_ne!(a, b, "the ball moved in 30 frames");
    assert_eq!(b, c, "same seed, same frames: same pixels");
}

#[test]
fn scale_multiplies_the_output_size() {
    let dir = scratch("scale");
    let half = dir.join("half.png");
    let out = cli(&["render", "ch06-bouncing", "--scale", "0.5", "--out", half.to_str().unwrap()])
        .unwrap();
    assert!(out.contains("(275x200"), "{out}");
    assert_eq!(png(&half).dimensions(), (275, 200));
    let double = dir.join("double.png");
    cli(&["render", "ch06-bouncing", "--scale", "2", "--out", double.to_str().unwrap()]).unwrap();
    assert_eq!(png(&double).dimensions(), (1100, 800));
}

#[test]
fn gif_at_every_frame_holds_the_redraws_update_after_event_asks_for() {
    let dir = scratch("gif-update");
    let frames_of = |id: &str| {
        let gif = dir.join(format!("{id}.gif"));
        let args = ["render", id, "--frames", "2", "--gif", gif.to_str().unwrap()];
        cli(&[&args[..], &["--every", "1", "--scale", "0.25"]].concat()).unwrap();
        let file = std::io::BufReader::new(std::fs::File::open(&gif).unwrap());
        GifDecoder::new(file).unwrap().into_frames().collect_frames().unwrap()
    };
    // Timer2 at 1 fps: 10 ticks a frame (Flash's cap), redrawn only at the frames.
    assert_eq!(frames_of("ch19-timer2").len(), 3);
    // With updateAfterEvent every tick is a frame of its own: 1 + 2 × (10 + 1), each
    // sharing its demo frame's second (1000 / 11 ms, 9 centiseconds as a GIF stores it),
    // and each one a step further.
    let frames = frames_of("ch19-timer2-update-after-event");
    assert_eq!(frames.len(), 23);
    assert_eq!(frames[1].delay().numer_denom_ms(), (90, 1));
    assert_ne!(frames[1].buffer(), frames[2].buffer(), "one tick apart");
    assert_eq!(frames[10].buffer(), frames[11].buffer(), "the 10th tick, then its frame");
}

#[test]
fn audio_track_has_a_boing_at_each_wall_hit_and_silence_elsewhere() {
    let dir = scratch("audio");
    let wav = dir.join("boing.wav");
    let out =
        cli(&["render", "ch19-sound-events", "--frames", "90", "--audio", wav.to_str().unwrap()])
            .unwrap();
    // The frames where the ball hits a wall, from the demo itself (seed 1, as the CLI).
    let mut demo = kinetica_demos::find("ch19-sound-events").unwrap().create(1).unwrap();
    let mut hit_ms = Vec::new();
    for _ in 0..90 {
        demo.advance_frame();
        hit_ms.extend(demo.take_sound_plays().iter().map(|p| p.at_ms));
    }
    assert!(hit_ms.len() >= 2, "{hit_ms:?}");
    assert!(out.contains(&format!("({} sound plays)", hit_ms.len())), "{out}");
    let track =
        kinetica_render::audio::decode_wav("boing.wav", &std::fs::read(&wav).unwrap()).unwrap();
    assert_eq!(track.sample_rate(), 22_050);
    let boing_ms = kinetica_render::audio::decode_wav("b", kinetica_demos::chapters::ch19::BOING)
        .unwrap()
        .length_ms();
    assert!(track.length_ms() >= 3000.0, "the run plus the last boing's tail");
    // In 10 ms windows: loud within the first 100 ms after each hit, silent where no boing
    // is sounding.
    let window = |ms: f64| {
        let r = f64::from(track.sample_rate()) / 1000.0;
        let (a, b) = ((ms * r) as usize, ((ms + 10.0) * r) as usize);
        track
            .samples()
            .get(a..b.min(track.samples().len()))
            .unwrap_or(&[])
            .iter()
            .fold(0f32, |m, s| m.max(s.abs()))
    };
    for &at in &hit_ms {
        assert!((0..10).any(|k| window(at + f64::from(k) * 10.0) > 0.2), "a burst at {at} ms");
    }
    let mut t = 0.0;
    while t + 10.0 < track.length_ms() {
        let sounding = hit_ms.iter().any(|&at| t + 10.0 > at && t < at + boing_ms);
        if !sounding {
            assert_eq!(window(t), 0.0, "silence at {t} ms");
        }
        t += 10.0;
    }
}

#[test]
fn gif_holds_every_kth_frame() {
    let dir = scratch("gif");
    let gif = dir.join("run.gif");
    let out = cli(&[
        "render",
        "ch06-bouncing",
        "--frames",
        "12",
        "--gif",
        gif.to_str().unwrap(),
        "--every",
        "3",
        "--scale",
        "0.25",
    ])
    .unwrap();
    // Frames 0, 3, 6, 9 and 12.
    assert_eq!(out.trim(), format!("wrote {} (5 frames)", gif.display()));
    let decoder =
        GifDecoder::new(std::io::BufReader::new(std::fs::File::open(&gif).unwrap())).unwrap();
    let frames = decoder.into_frames().collect_frames().unwrap();
    assert_eq!(frames.len(), 5);
    assert_eq!(frames[0].buffer().dimensions(), (138, 100));
    // 3 frames at 30 fps = 100 ms per GIF frame.
    assert_eq!(frames[1].delay().numer_denom_ms(), (100, 1));
    assert_ne!(frames[0].buffer(), frames[4].buffer());
}

#[test]
fn input_script_drives_the_demo() {
    let dir = scratch("input");
    let script = dir.join("mouse.txt");
    std::fs::write(&script, "# point at the bottom left\n1 move 20 380\n").unwrap();
    let (still, moved) = (dir.join("still.png"), dir.join("moved.png"));
    let id = "ch03-rotate-to-mouse";
    cli(&["render", id, "--frames", "2", "--out", still.to_str().unwrap()]).unwrap();
    cli(&[
        "render",
        id,
        "--frames",
        "2",
        "--input",
        script.to_str().unwrap(),
        "--out",
        moved.to_str().unwrap(),
    ])
    .unwrap();
    assert_ne!(png(&still), png(&moved), "the arrow turned to the scripted pointer");
}

#[test]
fn set_changes_a_parameter() {
    let dir = scratch("set");
    let (a, b) = (dir.join("a.png"), dir.join("b.png"));
    cli(&["render", "ch05-velocity1", "--frames", "10", "--out", a.to_str().unwrap()]).unwrap();
    cli(&[
        "render",
        "ch05-velocity1",
        "--frames",
        "10",
        "--set",
        "vx=-5",
        "--out",
        b.to_str().unwrap(),
    ])
    .unwrap();
    assert_ne!(png(&a), png(&b));
}

#[test]
fn trace_prints_what_the_demo_traced() {
    let dir = scratch("trace");
    let png = dir.join("h.png");
    let render = |script_text: &str, trace: bool| {
        let script = dir.join("mouse.txt");
        std::fs::write(&script, script_text).unwrap();
        let mut args = vec!["render", "ch09-point-hit-test-shape", "--frames", "3"];
        args.extend(["--input", script.to_str().unwrap(), "--out", png.to_str().unwrap()]);
        if trace {
            args.push("--trace");
        }
        cli(&args).unwrap()
    };
    let summary = format!("wrote {} (550x400, frame 3)\n", png.display());
    // The pointer over the ball's centre: one "hit" per frame, then the summary.
    assert_eq!(render("1 move 275 200\n", true), format!("hit\nhit\nhit\n{summary}"));
    assert_eq!(render("1 move 275 200\n", false), summary, "no --trace, no trace lines");
    // Inside the ball's bounding box but outside its shape: no hit with shapeFlag.
    assert_eq!(render("1 move 312 237\n", true), summary);
}

#[test]
fn unknown_ids_suggest_the_closest() {
    let m = usage_error(&["render", "ch05-shipsim", "--out", "x.png"]);
    assert!(m.contains("ch05-ship-sim"), "{m}");
    let m = usage_error(&["--demo", "ch06-bouncng"]);
    assert!(m.contains("ch06-bouncing"), "{m}");
    let m = usage_error(&["render", "zzzzzzzzzzzzzzzzzz", "--out", "x.png"]);
    assert!(m.contains("unknown demo"), "{m}");
}

#[test]
fn bad_options_are_usage_errors() {
    let dir = scratch("bad");
    let out = dir.join("x.png");
    let out = out.to_str().unwrap();
    let id = "ch06-bouncing";
    assert!(usage_error(&["render", id, "--frobnicate"]).contains("--frobnicate"));
    assert!(usage_error(&["render", id, "--frames", "-3", "--out", out]).contains("-3"));
    assert!(usage_error(&["render", id, "--frames", "many", "--out", out]).contains("many"));
    assert!(usage_error(&["render", id, "--backend", "vulkan", "--out", out]).contains("vulkan"));
    assert!(usage_error(&["render", id]).contains("--out"));
    assert!(usage_error(&["render", id, "--scale", "0", "--out", out]).contains("--scale"));
    assert!(usage_error(&["render", id, "--scale", "NaN", "--out", out]).contains("--scale"));
    assert!(usage_error(&["render", id, "--every", "2", "--out", out]).contains("--gif"));
    let m = usage_error(&["render", id, "--frames", "18446744073709551615", "--out", out]);
    assert!(m.contains("at most 1000000"), "{m}");
    let gif = dir.join("x.gif");
    let gif = gif.to_str().unwrap();
    assert!(usage_error(&["render", id, "--gif", gif, "--every", "0"]).contains("--every"));
    let m = usage_error(&["render", id, "--frames", "5000", "--gif", gif]);
    assert!(m.contains("raise --every"), "{m}");
    assert!(usage_error(&["render", id, "--set", "bounce", "--out", out]).contains("NAME=VALUE"));
    assert!(usage_error(&["render", id, "--set", "bounce=x", "--out", out]).contains("number"));
    let m = usage_error(&["render", id, "--set", "spring=0.1", "--out", out]);
    assert!(m.contains("bounce"), "lists the demo's parameters: {m}");
    let m = usage_error(&["render", id, "--set", "bounce=3", "--out", out]);
    assert!(m.contains("range"), "{m}");
    assert!(usage_error(&["launch"]).contains("launch"));
    assert!(!out.is_empty() && !std::path::Path::new(out).exists(), "nothing written");
}

#[test]
fn scripts_and_files_that_fail_are_runtime_errors() {
    let dir = scratch("io");
    let out = dir.join("x.png");
    let out = out.to_str().unwrap();
    let id = "ch06-bouncing";
    let missing = dir.join("missing.txt");
    let m = failure(&["render", id, "--input", missing.to_str().unwrap(), "--out", out]);
    assert!(m.contains("cannot read input script"), "{m}");
    let bad = dir.join("bad.txt");
    std::fs::write(&bad, "1 move 10 10\n2 jump 5 5\n").unwrap();
    let m = failure(&["render", id, "--input", bad.to_str().unwrap(), "--out", out]);
    assert!(m.contains("line 2"), "{m}");
}

#[test]
fn bad_outputs_and_scales_are_usage_errors_before_any_frame() {
    let dir = scratch("outputs");
    let out = dir.join("x.png");
    let out = out.to_str().unwrap();
    let id = "ch06-bouncing";
    // A million frames would take minutes: each refusal comes before the first one.
    let long = ["render", id, "--frames", "1000000"];
    fn with<'a>(long: &[&'a str], extra: &[&'a str]) -> Vec<&'a str> {
        [long, extra].concat()
    }
    let m = usage_error(&with(&long, &["--scale", "1000", "--out", out]));
    assert!(m.contains("--scale 1000 makes a 550000x400000 image"), "{m}");
    let m = usage_error(&with(&long, &["--out", dir.join("no/such/dir/x.png").to_str().unwrap()]));
    assert!(m.contains("directory does not exist"), "{m}");
    let m = usage_error(&with(&long, &["--gif", dir.join("no/such/x.gif").to_str().unwrap()]));
    assert!(m.contains("directory does not exist"), "{m}");
    let m = usage_error(&with(&long, &["--out", dir.to_str().unwrap()]));
    assert!(m.contains("--out must name a .png"), "{m}");
    let sub = dir.join("d.png");
    std::fs::create_dir(&sub).unwrap();
    assert!(
        usage_error(&with(&long, &["--out", sub.to_str().unwrap()])).contains("is a directory")
    );
    assert!(!dir.join("x.png").exists(), "nothing written");
}

#[test]
fn no_run_destroys_a_file() {
    let dir = scratch("keep");
    let id = "ch06-bouncing";
    let keep = |name: &str, text: &str| {
        let p = dir.join(name);
        std::fs::write(&p, text).unwrap();
        p
    };
    // A format the PNG writer cannot encode used to truncate the file and then fail.
    for name in ["photo.jpg", "photo.bmp", "photo.PNG.txt"] {
        let photo = keep(name, "my photo");
        let m = usage_error(&["render", id, "--out", photo.to_str().unwrap()]);
        assert!(m.contains("--out must name a .png file"), "{m}");
        assert_eq!(std::fs::read_to_string(&photo).unwrap(), "my photo");
    }
    // The script named as the GIF: refused before the script is read or the GIF created.
    let script = keep("s.txt", "1 move 3 3\n");
    let s = script.to_str().unwrap();
    let m = usage_error(&["render", id, "--input", s, "--gif", s, "--scale", "1e6"]);
    assert!(m.contains("--gif must name a .gif"), "{m}");
    let script_gif = keep("s.gif", "1 move 3 3\n");
    let sg = script_gif.to_str().unwrap();
    let m = usage_error(&["render", id, "--input", sg, "--gif", sg]);
    assert!(m.contains("same file as --input"), "{m}");
    // The same file through another spelling of its path.
    let dotted = format!("{}/./s.gif", dir.display());
    let m = usage_error(&["render", id, "--input", sg, "--gif", &dotted]);
    assert!(m.contains("same file as --input"), "{m}");
    assert_eq!(std::fs::read_to_string(&script_gif).unwrap(), "1 move 3 3\n");
    let m = usage_error(&["render", id, "--out", "same.gif", "--gif", "same.gif"]);
    assert!(m.contains("--out must name a .png"), "{m}");
    // A failing run leaves the old GIF whole and no temporary file behind.
    let old = keep("old.gif", "old animation");
    let bad = keep("bad.txt", "1 move 1 1\n2 jump 1 1\n");
    let args = ["render", id, "--input", bad.to_str().unwrap(), "--gif", old.to_str().unwrap()];
    assert!(failure(&args).contains("line 2"));
    assert_eq!(std::fs::read_to_string(&old).unwrap(), "old animation");
    // A successful run replaces it, through a renamed temporary file.
    cli(&["render", id, "--frames", "2", "--gif", old.to_str().unwrap()]).unwrap();
    assert!(std::fs::read(&old).unwrap().starts_with(b"GIF8"));
    let names: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().file_name()).collect();
    assert!(!names.iter().any(|n| n.to_string_lossy().ends_with(".tmp")), "{names:?}");
}

#[test]
fn endless_or_huge_scripts_are_refused_at_the_cap() {
    let dir = scratch("endless");
    let out = dir.join("x.png");
    let m = failure(&[
        "render",
        "ch06-bouncing",
        "--input",
        "/dev/zero",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(m.contains("larger than 128 MiB"), "{m}");
    assert_eq!(kinetica_sandbox::headless::MAX_SCRIPT_BYTES, 128 << 20);
}

#[test]
fn scripts_with_a_byte_order_mark_are_read() {
    let dir = scratch("bom");
    let script = dir.join("bom.txt");
    std::fs::write(&script, "\u{feff}1 move 10 10\n").unwrap();
    let out = dir.join("x.png");
    let args = ["render", "ch06-bouncing", "--frames", "1", "--input", script.to_str().unwrap()];
    cli(&[&args[..], &["--out", out.to_str().unwrap()]].concat()).unwrap();
}

#[test]
fn messages_quote_a_short_prefix_of_huge_values() {
    let huge = "1".repeat(100_000);
    let m = usage_error(&["render", "ch06-bouncing", "--frames", &huge, "--out", "x.png"]);
    assert!(m.len() < 300 && m.contains('…'), "{} bytes", m.len());
    let m = usage_error(&["render", "ch06-bouncing", "--set", &format!("bounce={huge}x")]);
    assert!(m.len() < 300, "{} bytes", m.len());
    let dir = scratch("huge-script");
    let script = dir.join("s.txt");
    std::fs::write(&script, format!("1 move {huge}x 1\n")).unwrap();
    let args = ["render", "ch06-bouncing", "--input", script.to_str().unwrap(), "--out", "x.png"];
    let m = failure(&args);
    assert!(m.len() < 400 && m.contains('…'), "{} bytes", m.len());
}

#[test]
fn whole_number_parameters_refuse_fractions() {
    let m = usage_error(&["render", "ch12-gravity", "--set", "count=2.5", "--out", "x.png"]);
    assert!(m.contains("whole numbers"), "{m}");
}

/// `render --backend gpu`: parity with the CPU render, GIFs, and the no-adapter error.
#[cfg(feature = "gpu")]
mod gpu {
    use super::*;

    /// The GPU/CPU parity check of the root package's parity test
    /// ([`kinetica_test_support::parity`]): a lost shape, cap or fill rule fails its shape check; a
    /// wrong colour, gradient or colour transform fails its interior check.
    fn assert_parity(
        what: &str,
        cpu: &image::RgbaImage,
        gpu: &image::RgbaImage,
        (interior_budget, shape_budget): (usize, usize),
    ) {
        let check = kinetica_test_support::parity(cpu, gpu, interior_budget, shape_budget);
        eprintln!("{what}: {check}");
        assert!(check.passed(), "{what}: GPU differs from CPU: {check}");
    }

    /// Runs `render --backend gpu` in-process; `None` (skipped) only when there is no adapter
    /// and `KINETICA_SKIP_GPU` is set, so a machine without a driver fails loudly otherwise.
    fn gpu_cli(args: &[&str]) -> Option<String> {
        let mut argv = args.to_vec();
        argv.extend(["--backend", "gpu"]);
        match cli(&argv) {
            Ok(out) => Some(out),
            Err(e) if e.message.contains("no GPU adapter") => {
                assert!(
                    std::env::var_os("KINETICA_SKIP_GPU").is_some(),
                    "{e}; install mesa-vulkan-drivers (lavapipe) or set KINETICA_SKIP_GPU=1 to skip"
                );
                eprintln!("SKIPPING the GPU render (KINETICA_SKIP_GPU set): {e}");
                None
            }
            Err(e) => panic!("render --backend gpu failed: {e}"),
        }
    }

    #[test]
    fn gpu_render_matches_the_cpu_render() {
        let dir = scratch("gpu");
        let path = |name: &str| dir.join(name).to_str().unwrap().to_string();
        // (demo, seed, frames, scale, budgets): a radial gradient under a hairline border, the
        // bouncing ball (a solid circle) at 2× scale, and the walking legs (hairline segments,
        // 2-px strokes with caps at 2×). Budgets are the counts
        // measured on llvmpipe/lavapipe (2026-12-13, in the comments) plus about 25%. The
        // gradient's 100 interior outliers are the column x = 0: the border's hairline lies on the
        // stage's left edge, which the CPU backend darkens by half and the GPU leaves outside the
        // stage (64 levels, inside the shape tolerance).
        let cases = [
            ("ch04-gradient-fill-radial", "1", "0", "1", (125, 5)), // 100, 0
            ("ch06-bouncing", "7", "60", "2", (425, 5)),            // 340, 0
            ("ch13-real-walk", "1", "60", "2", (2510, 13)),         // 2003, 10
        ];
        for (id, seed, frames, scale, budgets) in cases {
            let (cpu, gpu) = (path(&format!("{id}.cpu.png")), path(&format!("{id}.gpu.png")));
            let common = ["render", id, "--seed", seed, "--frames", frames, "--scale", scale];
            cli(&[&common[..], &["--out", &cpu]].concat()).unwrap();
            let Some(out) = gpu_cli(&[&common[..], &["--out", &gpu]].concat()) else { return };
            assert!(out.contains(&format!("wrote {gpu}")), "{out}");
            let (cpu, gpu) = (png(cpu.as_ref()), png(gpu.as_ref()));
            let k: u32 = scale.parse().unwrap();
            assert_eq!(gpu.dimensions(), (550 * k, 400 * k), "{id}");
            assert_parity(id, &cpu, &gpu, budgets);
        }
    }

    #[test]
    fn gpu_gif_matches_the_cpu_gif() {
        let dir = scratch("gpu-gif");
        let (cpu, gpu) = (dir.join("c.gif"), dir.join("g.gif"));
        let args = ["render", "ch06-bouncing", "--seed", "7", "--frames", "20", "--every", "10"];
        cli(&[&args[..], &["--gif", cpu.to_str().unwrap()]].concat()).unwrap();
        let Some(out) = gpu_cli(&[&args[..], &["--gif", gpu.to_str().unwrap()]].concat()) else {
            return;
        };
        assert!(out.contains("(3 frames)"), "{out}");
        let frames = |p: &std::path::Path| {
            let d =
                GifDecoder::new(std::io::BufReader::new(std::fs::File::open(p).unwrap())).unwrap();
            d.into_frames().collect_frames().unwrap()
        };
        let (cpu, gpu) = (frames(&cpu), frames(&gpu));
        assert_eq!(gpu.len(), 3);
        for (i, (c, g)) in cpu.iter().zip(&gpu).enumerate() {
            assert_eq!(c.delay(), g.delay());
            // The GIF's palette quantisation adds its own error, so only the shape check applies
            // here: measured 4, 6 and 12 outliers on llvmpipe (2026-12-13); budget 16.
            let shape = kinetica_test_support::compare(
                c.buffer(),
                g.buffer(),
                kinetica_test_support::Tolerance::new(
                    kinetica_test_support::PARITY_SHAPE_CHANNEL,
                    16,
                ),
            );
            eprintln!("GIF frame {i}: shape outliers {}", shape.outliers);
            assert!(shape.passed, "GIF frame {i}: {shape}");
        }
    }

    #[test]
    fn binary_gpu_without_an_adapter_is_one_line_and_non_zero() {
        if cfg!(target_os = "macos") {
            return; // Metal exists there, so asking for it finds an adapter.
        }
        let dir = scratch("gpu-none");
        let out = dir.join("g.png");
        // The backend list comes from the environment: Metal does not exist on this OS.
        let o = Command::new(env!("CARGO_BIN_EXE_kinetica-sandbox"))
            .args(["render", "ch06-bouncing", "--backend", "gpu", "--out", out.to_str().unwrap()])
            .env("WGPU_BACKEND", "metal")
            .output()
            .unwrap();
        let err = String::from_utf8(o.stderr).unwrap();
        assert_eq!(o.status.code(), Some(i32::from(EXIT_FAILURE)), "{err}");
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.starts_with("kinetica-sandbox: --backend gpu: no GPU adapter"), "{err}");
        assert!(!out.exists(), "no PNG without a renderer");
    }
}

#[cfg(not(feature = "gpu"))]
#[test]
fn gpu_backend_is_a_clear_error_without_the_feature() {
    let dir = scratch("gpu-off");
    let out = dir.join("g.png");
    let e = cli(&["render", "ch06-bouncing", "--backend", "gpu", "--out", out.to_str().unwrap()]);
    let e = e.expect_err("no gpu in this build");
    assert!(e.message.contains("built without the `gpu` feature"), "{e}");
    assert_eq!(e.code, EXIT_FAILURE);
}

#[test]
fn help_and_version_succeed() {
    let help = cli(&["--help"]).unwrap();
    assert!(help.contains("render") && help.contains("list"), "{help}");
    let help = cli(&["render", "--help"]).unwrap();
    assert!(help.contains("--gif") && help.contains("--every") && help.contains("--set"));
    assert!(cli(&["--version"]).unwrap().contains(env!("CARGO_PKG_VERSION")));
}

#[test]
fn no_command_opens_the_app_with_its_options() {
    let mut out = Vec::new();
    let argv = ["kinetica-sandbox", "--demo", "ch05-ship-sim", "--seed", "9"];
    match run(argv, &mut out).unwrap() {
        Action::OpenApp(o) => {
            assert_eq!(o.demo.as_deref(), Some("ch05-ship-sim"));
            assert_eq!(o.seed, 9);
            assert_eq!(o.quit_after_frames, None);
        }
        Action::Done => panic!("expected the app"),
    }
}

/// The real binary: exit codes and a single stderr line.
fn binary(args: &[&str], remove_display: bool) -> (i32, String, String) {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_kinetica-sandbox"));
    cmd.args(args);
    if remove_display {
        cmd.env_remove("DISPLAY").env_remove("WAYLAND_DISPLAY");
    }
    let o = cmd.output().unwrap();
    let text = |b: Vec<u8>| String::from_utf8(b).unwrap();
    (o.status.code().unwrap_or(-1), text(o.stdout), text(o.stderr))
}

#[test]
fn binary_without_a_display_points_to_render() {
    let (code, _, err) = binary(&[], true);
    assert_eq!(code, i32::from(EXIT_FAILURE));
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains("no display") && err.contains("kinetica-sandbox render"), "{err}");
    let (code, _, err) = binary(&["--demo", "ch05-ship-sim"], true);
    assert_eq!(code, i32::from(EXIT_FAILURE), "{err}");
}

#[test]
fn binary_errors_are_one_line_with_non_zero_status() {
    let (code, out, err) = binary(&["render", "nope-demo", "--out", "x.png"], true);
    assert_eq!(code, i32::from(EXIT_USAGE));
    assert!(out.is_empty());
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.starts_with("kinetica-sandbox: unknown demo"), "{err}");
    let (code, _, err) = binary(&["--no-such-flag"], true);
    assert_eq!(code, i32::from(EXIT_USAGE));
    assert_eq!(err.lines().count(), 1, "{err}");
    let (code, out, _) = binary(&["list"], true);
    assert_eq!(code, 0);
    assert_eq!(out.lines().count(), kinetica_demos::catalog().len());
}

#[test]
fn binary_with_stderr_closed_exits_with_its_code_not_a_panic() {
    use std::process::Stdio;
    let exe = env!("CARGO_BIN_EXE_kinetica-sandbox");
    // A closed pipe stands for a closed or full stderr: the write fails, the code stands.
    let mut child = Command::new(exe)
        .arg("bogus")
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stderr.take());
    assert_eq!(child.wait().unwrap().code(), Some(i32::from(EXIT_USAGE)));
}

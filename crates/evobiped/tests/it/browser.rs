//! The viewer (`simulate --html`) and the run report (`report`) in a real browser: headless
//! Chromium (Debian's `chromium-headless-shell`, WebGL through SwiftShader) opens each page
//! from disk, the test reads the page's self-check (`<body data-selfcheck>`) from the DOM and
//! checks that the screenshot is not blank. Any JavaScript error fails the test (the page
//! counts them in its self-check).
//!
//! `scripts/test.sh` installs the browser where it is missing; without it these tests fail
//! with a message saying so, unless `EVOBIPED_SKIP_BROWSER=1` is set. `EVOBIPED_CHROMIUM`
//! names another binary.

use crate::common;
use crate::common::{configs, evobiped, ok, read, scratch, smoke_scratch, stdout};
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The browser binary, or `None` when the tests are to be skipped.
fn browser() -> Option<PathBuf> {
    if let Ok(p) = std::env::var("EVOBIPED_CHROMIUM") {
        return Some(PathBuf::from(p));
    }
    for p in [
        "/usr/bin/chromium-headless-shell",
        "/usr/lib/chromium/headless_shell",
    ] {
        if Path::new(p).exists() {
            return Some(PathBuf::from(p));
        }
    }
    if std::env::var("EVOBIPED_SKIP_BROWSER").as_deref() == Ok("1") {
        eprintln!("browser tests skipped (EVOBIPED_SKIP_BROWSER=1)");
        return None;
    }
    panic!(
        "headless Chromium not found (/usr/bin/chromium-headless-shell): install it with \
         `apt-get install -y chromium-headless-shell` (scripts/test.sh does), point \
         EVOBIPED_CHROMIUM at a binary, or set EVOBIPED_SKIP_BROWSER=1 to skip these tests"
    );
}

/// What the browser saw of a page: its self-check and its screenshot's pixels.
struct Seen {
    check: Value,
    /// The screenshot, when taken.
    png: Option<png_image::Image>,
}

mod png_image {
    /// A decoded RGB(A) image.
    pub struct Image {
        pub width: usize,
        pub height: usize,
        pub channels: usize,
        pub data: Vec<u8>,
    }

    pub fn decode(path: &std::path::Path) -> Image {
        let file = std::fs::File::open(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let mut reader = png::Decoder::new(std::io::BufReader::new(file))
            .read_info()
            .expect("the screenshot is a PNG");
        let mut data = vec![0; reader.output_buffer_size()];
        let info = reader.next_frame(&mut data).expect("decode the screenshot");
        data.truncate(info.buffer_size());
        Image {
            width: info.width as usize,
            height: info.height as usize,
            channels: info.color_type.samples(),
            data,
        }
    }

    impl Image {
        /// Distinct RGB colours in the rectangle `[x0, x1) x [y0, y1)` (clipped).
        pub fn colours(&self, x0: usize, y0: usize, x1: usize, y1: usize) -> usize {
            let mut seen = std::collections::HashSet::new();
            for y in y0..y1.min(self.height) {
                for x in x0..x1.min(self.width) {
                    let o = (y * self.width + x) * self.channels;
                    seen.insert((self.data[o], self.data[o + 1], self.data[o + 2]));
                }
            }
            seen.len()
        }
    }
}

/// Open `page` headless: the DOM after the page ran, then its self-check and (with `shoot`)
/// its screenshot.
fn open(browser: &Path, page: &Path, dir: &Path, shoot: bool) -> Seen {
    let shot = dir.join(format!(
        "{}.png",
        page.file_stem().unwrap().to_string_lossy()
    ));
    let _ = std::fs::remove_file(&shot);
    let url = format!("file://{}", page.canonicalize().unwrap().display());
    let mut args = vec![
        "--headless".to_string(),
        "--no-sandbox".into(),
        "--use-angle=swiftshader".into(),
        "--enable-unsafe-swiftshader".into(),
        "--hide-scrollbars".into(),
        "--window-size=1400,1000".into(),
        "--virtual-time-budget=2000".into(),
        "--dump-dom".into(),
    ];
    if shoot {
        args.push(format!("--screenshot={}", shot.display()));
    }
    args.push(url);
    let o = Command::new(browser)
        .args(&args)
        .output()
        .unwrap_or_else(|e| panic!("{}: {e}", browser.display()));
    let dom = stdout(&o);
    let attr = dom
        .split("data-selfcheck=\"")
        .nth(1)
        .and_then(|s| s.split('"').next())
        .unwrap_or_else(|| {
            panic!(
                "{}: no data-selfcheck in the DOM; browser stderr:\n{}",
                page.display(),
                common::stderr(&o)
            )
        });
    let json = attr
        .replace("&quot;", "\"")
        .replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&#39;", "'")
        .replace("&amp;", "&");
    let check: Value = serde_json::from_str(&json).unwrap_or_else(|e| panic!("{e}: {json}"));
    Seen {
        check,
        png: shoot.then(|| png_image::decode(&shot)),
    }
}

/// The page drew without a JavaScript error, and the screenshot is a picture: many colours on
/// the page and in the 3D view's box (the canvas is at the top left, under the title lines).
fn assert_drawn(seen: &Seen, what: &str) {
    assert_eq!(
        seen.check["errors"], 0,
        "{what}: JavaScript errors: {}",
        seen.check
    );
    assert_eq!(
        seen.check["ready"], true,
        "{what}: not ready: {}",
        seen.check
    );
    let png = seen.png.as_ref().expect("a screenshot");
    let all = png.colours(0, 0, png.width, png.height);
    assert!(all > 200, "{what}: a blank screenshot? {all} colours");
}

#[test]
fn the_viewer_draws_a_short_walk_without_errors() {
    let Some(chromium) = browser() else { return };
    let dir = scratch("browser-viewer");
    let page = dir.join("walk.html");
    let ctl = configs().join("reference-3d.ctl");
    let o = evobiped(&[
        "simulate",
        "--controller",
        ctl.to_str().unwrap(),
        "--seconds",
        "2",
        "--json",
        "--html",
        page.to_str().unwrap(),
    ]);
    ok(&o);
    let measures: Value = serde_json::from_slice(&o.stdout).unwrap();
    let seen = open(&chromium, &page, &dir, true);
    assert_drawn(&seen, "viewer");
    let c = &seen.check;
    assert_eq!(c["segments"], 12, "{c}");
    assert!(c["frames"].as_u64().unwrap() >= 1, "{c}");
    let d = c["duration_s"].as_f64().unwrap();
    assert!(
        (d - measures["time"].as_f64().unwrap()).abs() < 1e-9,
        "duration {d} against the walk's {}",
        measures["time"]
    );
    // The 3D view (top left, about 600 x 400 px under two title lines) shows a scene, not a
    // flat background: the body's shaded solids, the grid, the arrows.
    let view = seen.png.as_ref().unwrap().colours(30, 120, 560, 480);
    assert!(view > 100, "the 3D view looks blank: {view} colours");

    // The check can fail: the same page with a script error in it is caught.
    let broken = dir.join("broken.html");
    let text = read(&page).replacen("</body>", "<script>notAFunction();</script></body>", 1);
    std::fs::write(&broken, text).unwrap();
    let seen = open(&chromium, &broken, &dir, false);
    assert_eq!(seen.check["errors"], 1, "{}", seen.check);
    assert!(
        seen.check["messages"][0]
            .as_str()
            .unwrap()
            .contains("notAFunction"),
        "{}",
        seen.check
    );
}

#[test]
fn the_report_of_a_tiny_run_draws_every_plot_and_the_walk() {
    let Some(chromium) = browser() else { return };
    let dir = scratch("browser-report");
    let run = dir.join("run");
    let o = evobiped(&[
        "evolve",
        "--config",
        &smoke_scratch(),
        "--out",
        run.to_str().unwrap(),
    ]);
    ok(&o);
    let page = dir.join("report.html");
    ok(&evobiped(&[
        "report",
        run.to_str().unwrap(),
        "--out",
        page.to_str().unwrap(),
    ]));
    let generations = read(&run.join("stats.jsonl")).lines().count();
    let svgs = std::fs::read_dir(dir.join("report-plots")).unwrap().count();
    let seen = open(&chromium, &page, &dir, true);
    assert_drawn(&seen, "report");
    let c = &seen.check;
    assert_eq!(c["generations"], generations, "{c}");
    assert_eq!(
        c["plots"], svgs,
        "{c}: every plot file is drawn in the page"
    );
    assert!(svgs >= 9, "{svgs} plots");
    assert_eq!(c["viewer"]["segments"], 12, "{c}");
}

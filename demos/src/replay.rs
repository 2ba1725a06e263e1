//! Screenshots that replay: the PNG a window's F12 writes carries, in a
//! text chunk, what made the image (the demo, the knobs the user set, the
//! camera, the size, the frame and the adapter), and `--replay FILE.png`
//! renders the same image headless from it.

use crate::{DemoError, Orbit};
use image::RgbaImage;
use std::path::Path;

/// The PNG text chunk's keyword.
pub(crate) const KEYWORD: &str = "lucent-replay";
/// The first line of the chunk: the format, so that an old file is refused
/// by name rather than misread.
const HEADER: &str = "lucent replay v1";

/// What a screenshot was made from.
#[derive(Clone, Debug, PartialEq)]
pub struct Replay {
    /// The demo binary's name.
    pub demo: String,
    /// The knobs the user set, as `name=value`, in order.
    pub sets: Vec<String>,
    /// The camera.
    pub orbit: Orbit,
    /// The image's size.
    pub size: (u32, u32),
    /// Which frame of the running demo it is, from 1: an animated demo is
    /// replayed by drawing as many.
    pub frame: u32,
    /// The adapter it was drawn on, for the reader (a replay draws on
    /// whatever adapter it is given).
    pub adapter: String,
}

fn bad(path: &Path, why: impl std::fmt::Display) -> DemoError {
    DemoError::Usage(format!(
        "--replay {}: {why}; give a PNG written by a demo window's F12 (Screenshot) key",
        path.display()
    ))
}

impl Replay {
    /// The chunk's text: one `key=value` a line.
    pub fn to_text(&self) -> String {
        let o = &self.orbit;
        let mut s = format!(
            "{HEADER}\ndemo={}\nsize={}x{}\nframe={}\norbit={},{},{} {} {} {} {}\nadapter={}\n",
            self.demo,
            self.size.0,
            self.size.1,
            self.frame,
            o.target.x,
            o.target.y,
            o.target.z,
            o.yaw,
            o.pitch,
            o.distance,
            o.fov_y,
            self.adapter.replace('\n', " "),
        );
        for set in &self.sets {
            s += &format!("set={}\n", set.replace('\n', " "));
        }
        s
    }

    /// Reads the chunk's text back; `path` names the file in errors.
    pub fn parse(text: &str, path: &Path) -> Result<Self, DemoError> {
        let mut lines = text.lines();
        if lines.next() != Some(HEADER) {
            return Err(bad(path, format!("its {KEYWORD} text is not \"{HEADER}\"")));
        }
        let mut r = Replay {
            demo: String::new(),
            sets: Vec::new(),
            orbit: Orbit::default(),
            size: (0, 0),
            frame: 1,
            adapter: String::new(),
        };
        let (mut size, mut orbit) = (None, None);
        for line in lines {
            let (key, value) =
                line.split_once('=').ok_or_else(|| bad(path, format!("line {line:?} is not key=value")))?;
            match key {
                "demo" => r.demo = value.to_string(),
                "size" => size = parse_size(value),
                "frame" => r.frame = value.parse().map_err(|_| bad(path, format!("frame={value} is not a count")))?,
                "orbit" => orbit = parse_orbit(value),
                "adapter" => r.adapter = value.to_string(),
                "set" => r.sets.push(value.to_string()),
                // Later versions may add lines; what this one needs is above.
                _ => {}
            }
        }
        r.size = size.ok_or_else(|| bad(path, "it has no valid size=WxH line"))?;
        r.orbit = orbit.ok_or_else(|| bad(path, "it has no valid orbit line"))?;
        if r.demo.is_empty() {
            return Err(bad(path, "it names no demo"));
        }
        if r.frame == 0 {
            return Err(bad(path, "frame=0; frames count from 1"));
        }
        Ok(r)
    }

    /// Reads the replay of a screenshot: only the PNG's header and the
    /// chunks before its pixels are read.
    pub fn read(path: &Path) -> Result<Self, DemoError> {
        let file = std::fs::File::open(path).map_err(|e| bad(path, format!("cannot open it ({e})")))?;
        let mut decoder = png::Decoder::new(std::io::BufReader::new(file));
        decoder.set_ignore_text_chunk(false);
        let reader = decoder.read_info().map_err(|e| bad(path, format!("it is not a readable PNG ({e})")))?;
        let info = reader.info();
        let text = info
            .utf8_text
            .iter()
            .find(|c| c.keyword == KEYWORD)
            .map(|c| c.get_text().map_err(|e| bad(path, format!("its {KEYWORD} text does not decode ({e})"))))
            .transpose()?
            .or_else(|| info.uncompressed_latin1_text.iter().find(|c| c.keyword == KEYWORD).map(|c| c.text.clone()))
            .ok_or_else(|| bad(path, format!("it has no {KEYWORD} text chunk")))?;
        Self::parse(&text, path)
    }

    /// Writes `image` as a PNG carrying this replay, through a temporary
    /// file in the same folder renamed over `path`, so that a failed write
    /// never leaves a truncated image under the name.
    pub fn write_png(&self, path: &Path, image: &RgbaImage) -> Result<(), DemoError> {
        crate::output::write_atomically(path, |file| {
            let mut encoder = png::Encoder::new(file, image.width(), image.height());
            encoder.set_color(png::ColorType::Rgba);
            encoder.set_depth(png::BitDepth::Eight);
            encoder.set_source_srgb(png::SrgbRenderingIntent::Perceptual);
            encoder.add_itxt_chunk(KEYWORD.into(), self.to_text()).map_err(std::io::Error::other)?;
            let mut writer = encoder.write_header().map_err(std::io::Error::other)?;
            writer.write_image_data(image.as_raw()).map_err(std::io::Error::other)?;
            writer.finish().map_err(std::io::Error::other)?;
            Ok(())
        })
    }
}

fn parse_size(v: &str) -> Option<(u32, u32)> {
    let (w, h) = v.split_once('x')?;
    let (w, h) = (w.parse().ok()?, h.parse().ok()?);
    (w > 0 && h > 0).then_some((w, h))
}

/// `x,y,z yaw pitch distance fov_y`, each finite.
fn parse_orbit(v: &str) -> Option<Orbit> {
    let mut parts = v.split_whitespace();
    let target: Vec<f32> = parts.next()?.split(',').map(|c| c.parse().ok()).collect::<Option<_>>()?;
    let mut next = || parts.next()?.parse::<f32>().ok().filter(|x| x.is_finite());
    let (yaw, pitch, distance, fov_y) = (next()?, next()?, next()?, next()?);
    let [x, y, z] = target[..] else { return None };
    [x, y, z].iter().all(|c| c.is_finite()).then_some(Orbit {
        target: lucent_scene::glam::Vec3::new(x, y, z),
        yaw,
        pitch,
        distance,
        fov_y,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every field survives the text, floats bit for bit (Rust prints the
    /// shortest text that parses back to the same value).
    #[test]
    fn a_replay_reads_back_what_was_written() {
        let r = Replay {
            demo: "hwshadowmap".into(),
            sets: vec!["filter=pcf5".into(), "light_radius=0.15000000000000002".into(), "slide=".into()],
            orbit: Orbit { yaw: 0.1 + 0.2, pitch: -1.234_567_9, distance: 8.5, ..Orbit::default() },
            size: (640, 480),
            frame: 17,
            adapter: "Vulkan: llvmpipe".into(),
        };
        assert_eq!(Replay::parse(&r.to_text(), Path::new("x.png")).unwrap(), r);
    }

    /// The writer of every demo image (`--out` and the window's F12) under
    /// a full device, a file-size limit and a kill part-way.
    #[test]
    fn a_demo_image_is_never_lost() {
        lucent_file::faults::assert_writer_keeps_files(
            "replay::tests::a_demo_image_is_never_lost",
            "shot.png",
            |path, v| {
                let replay = Replay {
                    demo: "diffuse".into(),
                    sets: vec![],
                    orbit: Orbit::default(),
                    size: (64, 64),
                    frame: 1 + v as u32,
                    adapter: "none".into(),
                };
                // Noise-like pixels: the PNG stays large, and the limit cuts its image data.
                let image = RgbaImage::from_fn(64, 64, |x, y| {
                    let h = lucent_file::faults::noise(x + 64 * y);
                    image::Rgba([(h >> 8) as u8, (h >> 16) as u8, (h >> 24) as u8, 255])
                });
                replay.write_png(path, &image)
            },
        );
    }

    #[test]
    fn a_broken_replay_names_the_file_and_what_is_wrong() {
        let p = Path::new("shot.png");
        let e = Replay::parse("lucent replay v1\ndemo=diffuse\norbit=0,0,0 0 0 6 0.7\n", p).unwrap_err().to_string();
        assert!(e.contains("shot.png") && e.contains("size"), "{e}");
        let e = Replay::parse("something else", p).unwrap_err().to_string();
        assert!(e.contains("lucent replay v1"), "{e}");
        let e = Replay::parse("lucent replay v1\ndemo=d\nsize=4x4\norbit=0,0,nan 0 0 6 0.7\n", p).unwrap_err();
        assert!(e.to_string().contains("orbit"), "{e}");
    }
}

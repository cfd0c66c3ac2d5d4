//! `downhole sweep --png`: a decodable PNG with one cell per grid point, coloured by lateral
//! state (x to the right, y upward), written atomically next to the CSV.
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;
use common::{downhole, entries, read_csv, stderr};
use std::collections::HashMap;
use std::path::Path;

/// Okabe–Ito sky blue and reddish purple (the table lives in `src/map_png.rs`).
const PURE_ROTATION: [u8; 3] = [0x56, 0xB4, 0xE9];
const STICK_SLIP: [u8; 3] = [0xCC, 0x79, 0xA7];

struct Decoded {
    width: usize,
    height: usize,
    rgb: Vec<u8>,
    geometry: HashMap<String, String>,
}

fn decode(path: &Path) -> Decoded {
    let file = std::io::BufReader::new(std::fs::File::open(path).unwrap());
    let mut reader = png::Decoder::new(file).read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!(info.color_type, png::ColorType::Rgb);
    assert_eq!(info.bit_depth, png::BitDepth::Eight);
    buf.truncate(info.buffer_size());
    let text = reader
        .info()
        .uncompressed_latin1_text
        .iter()
        .find(|c| c.keyword == "downhole-map")
        .expect("geometry chunk")
        .text
        .clone();
    let geometry = text
        .split(' ')
        .filter_map(|f| f.split_once('='))
        .map(|(k, v)| (k.to_owned(), v.to_owned()))
        .collect();
    Decoded { width: info.width as usize, height: info.height as usize, rgb: buf, geometry }
}

impl Decoded {
    fn get(&self, key: &str) -> usize {
        self.geometry[key].parse().unwrap()
    }

    /// The most frequent colour of grid cell (i, j): its fill, whatever the marker.
    fn fill(&self, i: usize, j: usize) -> [u8; 3] {
        let (left, top, cell, ny) =
            (self.get("left"), self.get("top"), self.get("cell"), self.get("ny"));
        let (x0, y0) = (left + i * cell, top + (ny - 1 - j) * cell);
        let mut counts: HashMap<[u8; 3], usize> = HashMap::new();
        for y in y0..y0 + cell {
            for x in x0..x0 + cell {
                let p = (y * self.width + x) * 3;
                *counts.entry([self.rgb[p], self.rgb[p + 1], self.rgb[p + 2]]).or_default() += 1;
            }
        }
        counts.into_iter().max_by_key(|e| e.1).unwrap().0
    }
}

#[test]
fn png_cells_have_the_state_colours() {
    let dir = tempfile::tempdir().unwrap();
    let o = downhole(
        dir.path(),
        &[
            "sweep",
            "--x",
            "alpha_deg=0:90:90",
            "--y",
            "rpm=60:120:60",
            "--duration",
            "10",
            "--out",
            "map.csv",
            "--png",
            "map.png",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(entries(dir.path()), ["map.csv", "map.png"]);
    let (_, rows) = read_csv(&dir.path().join("map.csv"));
    // Row order: (0, 60), (90, 60), (0, 120), (90, 120).
    assert_eq!(rows[0][9], "pure rotation");
    assert_eq!(rows[1][9], "stick-slip");

    let img = decode(&dir.path().join("map.png"));
    assert_eq!(img.rgb.len(), img.width * img.height * 3);
    assert_eq!((img.get("nx"), img.get("ny")), (2, 2));
    assert_eq!((&img.geometry["x"][..], &img.geometry["y"][..]), ("alpha_deg", "rpm"));
    // 600 / max(nx, ny) clamped to 48 px per cell; the grid and a legend fit in the image.
    let cell = img.get("cell");
    assert_eq!(cell, 48);
    assert!(img.width >= img.get("left") + 2 * cell + 200, "{}", img.width);
    assert!(img.height >= img.get("top") + 2 * cell, "{}", img.height);
    assert!(img.width < 1000 && img.height < 1000, "{}x{}", img.width, img.height);

    // alpha = 0: off the wall; horizontal at 60 rpm: stick-slip (bottom row = 60 rpm).
    assert_eq!(img.fill(0, 0), PURE_ROTATION);
    assert_eq!(img.fill(1, 0), STICK_SLIP);
    assert_eq!(img.fill(0, 1), PURE_ROTATION);
}

#[test]
fn png_errors_leave_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let o = downhole(
        dir.path(),
        &[
            "sweep",
            "--x",
            "alpha_deg=0:90:90",
            "--y",
            "rpm=60:60:10",
            "--duration",
            "0.2",
            "--out",
            "map.csv",
            "--png",
            "no/such/dir/map.png",
        ],
    );
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("--png 'no/such/dir/map.png'"), "{}", stderr(&o));
    assert!(entries(dir.path()).is_empty(), "{:?}", entries(dir.path()));
    let o = downhole(
        dir.path(),
        &[
            "sweep",
            "--x",
            "alpha_deg=0:90:90",
            "--y",
            "rpm=60:60:10",
            "--duration",
            "0.2",
            "--out",
            "map.csv",
            "--png",
            "map.csv",
        ],
    );
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(entries(dir.path()).is_empty(), "{:?}", entries(dir.path()));
}

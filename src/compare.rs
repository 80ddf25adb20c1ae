//! Image comparison, as the Mesa comparison tests and `litgl compare` report it: how many
//! pixels differ, how many by more than one level, and by how much at most.

/// An RGBA image with 8 bits per channel, rows in file order.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Image {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// RGBA bytes, `width * height * 4` of them.
    pub rgba: Vec<u8>,
}

impl Image {
    /// Reads a PNG (or any format the image crate reads) as RGBA.
    pub fn read(path: &std::path::Path) -> Result<Image, String> {
        let img = image::open(path)
            .map_err(|e| format!("{}: {e}", path.display()))?
            .to_rgba8();
        Ok(Image {
            width: img.width(),
            height: img.height(),
            rgba: img.into_raw(),
        })
    }

    /// Writes the image as PNG.
    pub fn write_png(&self, path: &std::path::Path) -> Result<(), String> {
        image::save_buffer(
            path,
            &self.rgba,
            self.width,
            self.height,
            image::ColorType::Rgba8,
        )
        .map_err(|e| format!("{}: {e}", path.display()))
    }
}

/// The outcome of comparing two images pixel by pixel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Diff {
    /// The number of pixels.
    pub pixels: usize,
    /// Pixels whose largest channel difference is at least 1.
    pub differing: usize,
    /// Pixels whose largest channel difference is more than 1.
    pub off_by_more_than_one: usize,
    /// The largest channel difference.
    pub max: u8,
}

fn pixel_difference(p: &[u8], q: &[u8]) -> u8 {
    p.iter()
        .zip(q)
        .map(|(x, y)| x.abs_diff(*y))
        .max()
        .unwrap_or(0)
}

/// Compares two images; None if their sizes differ.
pub fn compare(a: &Image, b: &Image) -> Option<Diff> {
    if a.width != b.width || a.height != b.height {
        return None;
    }
    let mut d = Diff {
        pixels: (a.width * a.height) as usize,
        differing: 0,
        off_by_more_than_one: 0,
        max: 0,
    };
    for (p, q) in a.rgba.chunks_exact(4).zip(b.rgba.chunks_exact(4)) {
        let m = pixel_difference(p, q);
        d.differing += (m > 0) as usize;
        d.off_by_more_than_one += (m > 1) as usize;
        d.max = d.max.max(m);
    }
    Some(d)
}

/// An image of where two same-sized images differ: white where any channel differs by
/// more than 1, grey where by exactly 1, and `b` darkened to a quarter elsewhere.
pub fn diff_image(a: &Image, b: &Image) -> Image {
    let rgba = a
        .rgba
        .chunks_exact(4)
        .zip(b.rgba.chunks_exact(4))
        .flat_map(|(p, q)| match pixel_difference(p, q) {
            0 => [q[0] / 4, q[1] / 4, q[2] / 4, 255],
            1 => [128, 128, 128, 255],
            _ => [255, 255, 255, 255],
        })
        .collect();
    Image {
        width: a.width,
        height: a.height,
        rgba,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_differences_by_size() {
        let a = Image {
            width: 3,
            height: 1,
            rgba: vec![0, 0, 0, 255, 10, 10, 10, 255, 50, 50, 50, 255],
        };
        let mut b = a.clone();
        b.rgba[4] = 11;
        b.rgba[8] = 60;
        let d = compare(&a, &b).unwrap();
        assert_eq!((d.differing, d.off_by_more_than_one, d.max), (2, 1, 10));
        let img = diff_image(&a, &b);
        assert_eq!(&img.rgba[4..12], &[128, 128, 128, 255, 255, 255, 255, 255]);
    }
}

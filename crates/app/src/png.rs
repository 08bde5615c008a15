//! PNG encoding of the screenshot export, with the `png` crate (already in the web build
//! through eframe's image loading): RGBA, adaptive filters, `Compression::Fast` (fdeflate) —
//! a window of flat UI colours and thin traces is a tenth of its raw size or less — and the
//! part of a screenshot the user chose ([`crop`]: the plots, the arm, or the whole window).

/// Encodes `width × height` RGBA pixels (row-major, 4 bytes each, unpremultiplied) as PNG.
pub fn encode_rgba(width: u32, height: u32, rgba: &[u8]) -> Result<Vec<u8>, String> {
    if width == 0 || height == 0 {
        return Err("an empty picture".into());
    }
    if rgba.len() != 4 * width as usize * height as usize {
        return Err(format!(
            "{} bytes for a {width}×{height} RGBA picture",
            rgba.len()
        ));
    }
    let mut out = Vec::new();
    let mut enc = png::Encoder::new(&mut out, width, height);
    enc.set_color(png::ColorType::Rgba);
    enc.set_depth(png::BitDepth::Eight);
    enc.set_compression(png::Compression::Fast);
    let mut w = enc.write_header().map_err(|e| e.to_string())?;
    w.write_image_data(rgba).map_err(|e| e.to_string())?;
    w.finish().map_err(|e| e.to_string())?;
    Ok(out)
}

/// Encodes an egui screenshot, or the part of it inside `rect` (CSS pixels of a page
/// `css_width` wide: the screenshot's pixels are scaled from them).
pub fn encode_image(
    img: &egui::ColorImage,
    rect: Option<[f32; 4]>,
    css_width: f32,
) -> Result<Vec<u8>, String> {
    let [x0, y0, w, h] = match rect {
        Some(r) => crop(img.size, r, css_width),
        None => [0, 0, img.size[0], img.size[1]],
    };
    let mut rgba = Vec::with_capacity(w * h * 4);
    for y in y0..y0 + h {
        for c in &img.pixels[y * img.size[0] + x0..y * img.size[0] + x0 + w] {
            rgba.extend_from_slice(&c.to_srgba_unmultiplied());
        }
    }
    encode_rgba(w as u32, h as u32, &rgba)
}

/// The pixels `[x, y, w, h]` of an image of `size` pixels covering the CSS rectangle `r` of a
/// page `css_width` CSS pixels wide (the device-pixel ratio is `size[0] / css_width`), clamped
/// to the image.
pub fn crop(size: [usize; 2], r: [f32; 4], css_width: f32) -> [usize; 4] {
    let scale = if css_width > 0.0 {
        size[0] as f32 / css_width
    } else {
        1.0
    };
    let px = |v: f32, max: usize| ((v * scale).round().max(0.0) as usize).min(max);
    let (x0, y0) = (px(r[0], size[0]), px(r[1], size[1]));
    let (x1, y1) = (px(r[0] + r[2], size[0]), px(r[1] + r[3], size[1]));
    [x0, y0, x1.saturating_sub(x0), y1.saturating_sub(y0)]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn decode(file: Vec<u8>) -> (u32, u32, Vec<u8>) {
        let decoder = png::Decoder::new(std::io::Cursor::new(file));
        let mut reader = decoder.read_info().expect("PNG header");
        let mut buf = vec![0; reader.output_buffer_size().expect("size")];
        let info = reader.next_frame(&mut buf).expect("PNG data");
        buf.truncate(info.buffer_size());
        (info.width, info.height, buf)
    }

    #[test]
    fn it_reads_back_pixel_for_pixel_and_a_flat_picture_compresses() {
        let (w, h) = (300u32, 250u32);
        let mut rgba = Vec::new();
        for y in 0..h {
            for x in 0..w {
                rgba.extend_from_slice(&[
                    (x % 256) as u8,
                    (y % 256) as u8,
                    ((x + y) % 256) as u8,
                    if x % 7 == 0 { 128 } else { 255 },
                ]);
            }
        }
        let (dw, dh, back) = decode(encode_rgba(w, h, &rgba).expect("encoded"));
        assert_eq!((dw, dh), (w, h));
        assert_eq!(back, rgba);
        // A UI-like picture (flat background, a few lines) is far below its raw size.
        let mut flat = vec![30u8; 4 * 1280 * 720];
        for x in 0..1280 {
            let o = 4 * (360 * 1280 + x);
            flat[o..o + 4].copy_from_slice(&[40, 120, 230, 255]);
        }
        let file = encode_rgba(1280, 720, &flat).expect("encoded");
        assert!(
            file.len() < flat.len() / 50,
            "{} bytes of {}",
            file.len(),
            flat.len()
        );
        assert!(encode_rgba(0, 3, &[]).is_err());
        assert!(encode_rgba(2, 2, &[0; 15]).is_err());
    }

    #[test]
    fn a_part_is_cropped_at_the_device_pixel_ratio() {
        // A 2×-density screenshot of a 4×3 CSS-pixel page: each CSS pixel is 2×2 pixels.
        let (w, h) = (8usize, 6usize);
        let pixels = (0..w * h)
            .map(|i| egui::Color32::from_rgb((i % w) as u8, (i / w) as u8, 0))
            .collect();
        let img = egui::ColorImage::new([w, h], pixels);
        assert_eq!(crop([w, h], [1.0, 1.0, 2.0, 1.0], 4.0), [2, 2, 4, 2]);
        let (cw, ch, px) = decode(encode_image(&img, Some([1.0, 1.0, 2.0, 1.0]), 4.0).unwrap());
        assert_eq!((cw, ch), (4, 2));
        assert_eq!(&px[..4], &[2, 2, 0, 255], "starts at pixel (2, 2)");
        // Beyond the image: clamped; entirely outside: empty, refused.
        assert_eq!(crop([w, h], [3.0, 2.0, 5.0, 5.0], 4.0), [6, 4, 2, 2]);
        assert!(encode_image(&img, Some([9.0, 9.0, 1.0, 1.0]), 4.0).is_err());
        let (fw, fh, _) = decode(encode_image(&img, None, 4.0).unwrap());
        assert_eq!((fw, fh), (8, 6));
    }
}

//! Perceptual image comparison, edge-tolerant: per-pixel CIE 1976 colour difference ΔE*ab in CIELAB (D65),
//! where each pixel is matched against the closest colour in the other image's 3×3 neighbourhood (both
//! ways), so a one-pixel shift of an edge (rasteriser or MSAA differences between adapters) costs nothing
//! while a missing or recoloured object does. Reports the mean ΔE, the maximum and the share of pixels above
//! a visibility threshold, and a difference image.

use super::Image;

/// What a comparison may show and still pass.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tolerance {
    /// A pixel "differs" when its edge-tolerant ΔE*ab exceeds this (ΔE ≈ 2.3 is a just-noticeable
    /// difference; 10 is plainly visible side by side).
    pub delta_e: f32,
    /// Largest allowed share of differing pixels, 0..=1.
    pub max_fraction: f32,
    /// Largest allowed mean ΔE*ab over all pixels.
    pub max_mean: f32,
}

impl Default for Tolerance {
    /// Set on lavapipe (Mesa's Vulkan CPU driver, reported as "llvmpipe (LLVM 15.0.6, 256 bits)"), 640×480,
    /// 4× MSAA, the four scenes of `tests/it/render_snapshots.rs`: repeated renders are byte-identical (0 pixels
    /// over, mean 0); the same scenes through GL llvmpipe against the Vulkan references gave at most 1 pixel
    /// over ΔE 10 and mean ΔE ≤ 0.0002. Removing one GRF arrow gave 655 pixels over (0.21 %, mean 0.16) and
    /// greying one red wheel 2034 pixels, so 0.02 % (61 pixels) leaves a 10× margin each way. The mean
    /// bound catches a change spread too thinly for the per-pixel threshold (e.g. lighting shifted by
    /// ΔE 1 everywhere).
    fn default() -> Self {
        Self {
            delta_e: 10.0,
            max_fraction: 0.0002,
            max_mean: 0.25,
        }
    }
}

/// The outcome of comparing two images of the same size.
#[derive(Clone, Debug)]
pub struct Comparison {
    /// Mean edge-tolerant ΔE*ab over all pixels.
    pub mean_delta_e: f32,
    /// Largest edge-tolerant ΔE*ab of any pixel.
    pub max_delta_e: f32,
    /// Pixels whose ΔE exceeds the tolerance's threshold.
    pub pixels_over: usize,
    /// `pixels_over` / all pixels.
    pub fraction_over: f32,
    /// Reference in grey, differing pixels in red (brighter = larger ΔE).
    pub difference: Image,
}

impl Comparison {
    /// Whether the comparison is within `tol`.
    pub fn passes(&self, tol: &Tolerance) -> bool {
        self.fraction_over <= tol.max_fraction && self.mean_delta_e <= tol.max_mean
    }
}

/// Images of different sizes cannot be compared.
#[derive(Debug, thiserror::Error)]
#[error("image sizes differ: reference {reference:?}, actual {actual:?}")]
pub struct SizeMismatch {
    pub reference: (u32, u32),
    pub actual: (u32, u32),
}

/// sRGB byte → linear, IEC 61966-2-1.
fn linear(c: u8) -> f32 {
    let c = c as f32 / 255.0;
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

/// CIELAB f(t) (CIE 15:2004).
fn lab_f(t: f32) -> f32 {
    const D: f32 = 6.0 / 29.0;
    if t > D * D * D {
        t.cbrt()
    } else {
        t / (3.0 * D * D) + 4.0 / 29.0
    }
}

/// sRGB bytes → CIELAB (D65 white), via linear sRGB → XYZ (IEC 61966-2-1 matrix).
pub fn srgb_to_lab(rgb: [u8; 3]) -> [f32; 3] {
    let [r, g, b] = rgb.map(linear);
    let x = 0.4124 * r + 0.3576 * g + 0.1805 * b;
    let y = 0.2126 * r + 0.7152 * g + 0.0722 * b;
    let z = 0.0193 * r + 0.1192 * g + 0.9505 * b;
    let (fx, fy, fz) = (lab_f(x / 0.95047), lab_f(y), lab_f(z / 1.08883));
    [116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)]
}

/// CIE 1976 ΔE*ab: Euclidean distance in CIELAB.
pub fn delta_e(a: [f32; 3], b: [f32; 3]) -> f32 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

fn to_lab(image: &Image) -> Vec<[f32; 3]> {
    image
        .rgba
        .chunks_exact(4)
        .map(|p| srgb_to_lab([p[0], p[1], p[2]]))
        .collect()
}

/// Smallest ΔE between `lab[i]` and the 3×3 neighbourhood of pixel (`x`, `y`) in `other`.
fn nearest(lab: [f32; 3], other: &[[f32; 3]], x: usize, y: usize, w: usize, h: usize) -> f32 {
    let mut best = f32::INFINITY;
    for ny in y.saturating_sub(1)..=(y + 1).min(h - 1) {
        for nx in x.saturating_sub(1)..=(x + 1).min(w - 1) {
            best = best.min(delta_e(lab, other[ny * w + nx]));
        }
    }
    best
}

/// Compares `actual` with `reference`; `tol.delta_e` sets which pixels count as differing.
pub fn compare(
    reference: &Image,
    actual: &Image,
    tol: &Tolerance,
) -> Result<Comparison, SizeMismatch> {
    if (reference.width, reference.height) != (actual.width, actual.height) {
        return Err(SizeMismatch {
            reference: (reference.width, reference.height),
            actual: (actual.width, actual.height),
        });
    }
    let (w, h) = (reference.width as usize, reference.height as usize);
    let (a, b) = (to_lab(reference), to_lab(actual));
    let mut difference = Image::filled(reference.width, reference.height, [0, 0, 0, 255]);
    let (mut sum, mut max, mut over) = (0.0f64, 0.0f32, 0usize);
    for y in 0..h {
        for x in 0..w {
            let i = y * w + x;
            let d = nearest(a[i], &b, x, y, w, h).max(nearest(b[i], &a, x, y, w, h));
            sum += d as f64;
            max = max.max(d);
            let grey = (a[i][0] * 0.4 * 2.55) as u8;
            let px = &mut difference.rgba[i * 4..i * 4 + 3];
            if d > tol.delta_e {
                over += 1;
                px.copy_from_slice(&[(128.0 + d * 2.0).min(255.0) as u8, 0, 0]);
            } else {
                px.copy_from_slice(&[grey, grey, grey]);
            }
        }
    }
    let n = (w * h).max(1);
    Ok(Comparison {
        mean_delta_e: (sum / n as f64) as f32,
        max_delta_e: max,
        pixels_over: over,
        fraction_over: over as f32 / n as f32,
        difference,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square(x0: u32, color: [u8; 4]) -> Image {
        let mut img = Image::filled(40, 30, [200, 200, 200, 255]);
        for y in 10..20 {
            for x in x0..x0 + 10 {
                let i = ((y * 40 + x) * 4) as usize;
                img.rgba[i..i + 4].copy_from_slice(&color);
            }
        }
        img
    }

    #[test]
    fn white_and_black_are_100_apart_in_lab() {
        // L* of white is 100 and of black 0, a* = b* = 0 for both (D65 neutral).
        let (w, k) = (srgb_to_lab([255, 255, 255]), srgb_to_lab([0, 0, 0]));
        assert!((delta_e(w, k) - 100.0).abs() < 0.05, "{}", delta_e(w, k));
        assert!(w[1].abs() < 0.05 && w[2].abs() < 0.05, "{w:?}");
    }

    #[test]
    fn identical_images_have_zero_difference() {
        let img = square(5, [20, 40, 230, 255]);
        let c = compare(&img, &img, &Tolerance::default()).unwrap();
        assert_eq!((c.mean_delta_e, c.pixels_over), (0.0, 0));
    }

    #[test]
    fn one_pixel_edge_shift_is_tolerated_but_a_recoloured_square_is_not() {
        let tol = Tolerance::default();
        let shifted = compare(
            &square(5, [20, 40, 230, 255]),
            &square(6, [20, 40, 230, 255]),
            &tol,
        )
        .unwrap();
        assert_eq!(shifted.pixels_over, 0);
        let recoloured = compare(
            &square(5, [20, 40, 230, 255]),
            &square(5, [230, 30, 20, 255]),
            &tol,
        )
        .unwrap();
        assert_eq!(
            recoloured.pixels_over, 100,
            "the whole 10×10 square differs"
        );
        assert!(!recoloured.passes(&tol));
        assert!(
            recoloured.max_delta_e > 100.0,
            "blue vs red: {}",
            recoloured.max_delta_e
        );
    }

    #[test]
    fn different_sizes_are_an_error_naming_both() {
        let e = compare(
            &Image::filled(2, 2, [0; 4]),
            &Image::filled(3, 2, [0; 4]),
            &Tolerance::default(),
        );
        assert_eq!(
            e.unwrap_err().to_string(),
            "image sizes differ: reference (2, 2), actual (3, 2)"
        );
    }
}

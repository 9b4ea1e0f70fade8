//! Reading a digital elevation model: a 16-bit greyscale PNG or a CSV of heights. Row 0 of a file is
//! the north edge (largest y), column 0 the west edge (smallest x), as on a map.

use std::io::Read;
use std::path::Path;

use super::heightmap::Grid;

/// Most samples along either side of a DEM (a 2049 × 2049 grid of f64 is 34 MB).
pub const MAX_SAMPLES: usize = 2049;
/// Largest CSV DEM read, bytes (2049² heights of up to 15 characters): reading stops here, so a device
/// such as `/dev/zero` or a wrong file is refused instead of filling memory.
pub const MAX_CSV_BYTES: u64 = 64 << 20;

/// Why a DEM could not be used.
#[derive(Debug, thiserror::Error)]
pub enum DemError {
    #[error("cannot read {file}: {message}")]
    Read { file: String, message: String },
    #[error("{file}: {message}")]
    Shape { file: String, message: String },
    #[error("{file}: row {row}, column {column}: height {value} is not a finite number")]
    NotFinite {
        file: String,
        row: usize,
        column: usize,
        value: String,
    },
}

/// Checks the size of a `width × height` DEM (columns × rows).
fn check_size(file: &str, width: usize, height: usize) -> Result<(), DemError> {
    if width < 2 || height < 2 || width > MAX_SAMPLES || height > MAX_SAMPLES {
        return Err(DemError::Shape {
            file: file.into(),
            message: format!(
                "{width} × {height} samples: a DEM needs 2 to {MAX_SAMPLES} samples along each side"
            ),
        });
    }
    Ok(())
}

/// Map rows (north first) to the grid's order (ix along +x, iy along +y).
fn grid_of_rows(rows: &[Vec<f64>]) -> Grid {
    let (nx, ny) = (rows[0].len(), rows.len());
    let mut heights_m = vec![0.0; nx * ny];
    for (r, row) in rows.iter().enumerate() {
        let iy = ny - 1 - r;
        heights_m[iy * nx..(iy + 1) * nx].copy_from_slice(row);
    }
    Grid { nx, ny, heights_m }
}

/// A 16-bit greyscale PNG: height = `offset_m + scale_m · value / 65535`, m.
pub fn read_png(path: &Path, scale_m: f64, offset_m: f64) -> Result<Grid, DemError> {
    let file = path.display().to_string();
    let fail = |message: String| DemError::Read {
        file: file.clone(),
        message,
    };
    let f = std::fs::File::open(path).map_err(|e| fail(e.to_string()))?;
    let mut decoder = png::Decoder::new(std::io::BufReader::new(f));
    decoder.set_transformations(png::Transformations::IDENTITY);
    let mut reader = decoder.read_info().map_err(|e| fail(e.to_string()))?;
    let info = reader.info();
    let (width, height) = (info.width as usize, info.height as usize);
    if info.color_type != png::ColorType::Grayscale || info.bit_depth != png::BitDepth::Sixteen {
        return Err(DemError::Shape {
            file,
            message: format!(
                "is {:?} {:?}-bit: a DEM PNG must be 16-bit greyscale",
                info.color_type, info.bit_depth as u8
            ),
        });
    }
    check_size(&file, width, height)?;
    let mut buf = vec![0; 2 * width * height];
    reader
        .next_frame(&mut buf)
        .map_err(|e| fail(e.to_string()))?;
    let rows: Vec<Vec<f64>> = buf
        .chunks_exact(2 * width)
        .map(|row| {
            row.chunks_exact(2)
                .map(|b| offset_m + scale_m * f64::from(u16::from_be_bytes([b[0], b[1]])) / 65535.0)
                .collect()
        })
        .collect();
    Ok(grid_of_rows(&rows))
}

/// A CSV of heights, one grid row a line, `scale` metres per unit.
pub fn read_csv(path: &Path, scale: f64) -> Result<Grid, DemError> {
    let file = path.display().to_string();
    let fail = |message: String| DemError::Read {
        file: file.clone(),
        message,
    };
    if crate::scenario::would_block(path) {
        return Err(fail("a folder, FIFO or socket, not a file".into()));
    }
    let mut bytes = Vec::new();
    std::fs::File::open(path)
        .and_then(|f| f.take(MAX_CSV_BYTES + 1).read_to_end(&mut bytes))
        .map_err(|e| fail(e.to_string()))?;
    if bytes.len() as u64 > MAX_CSV_BYTES {
        return Err(fail(format!("larger than {MAX_CSV_BYTES} bytes")));
    }
    let text = String::from_utf8(bytes).map_err(|e| fail(format!("not UTF-8 text: {e}")))?;
    let mut rows: Vec<Vec<f64>> = Vec::new();
    for (r, line) in text.lines().filter(|l| !l.trim().is_empty()).enumerate() {
        let mut row = Vec::new();
        for (c, cell) in line.split(',').enumerate() {
            let cell = cell.trim();
            let value = cell.parse::<f64>().ok().filter(|v| v.is_finite());
            let Some(value) = value else {
                return Err(DemError::NotFinite {
                    file,
                    row: r + 1,
                    column: c + 1,
                    value: format!("{cell:?}"),
                });
            };
            row.push(scale * value);
        }
        if let Some(first) = rows.first().filter(|f| f.len() != row.len()) {
            return Err(DemError::Shape {
                file,
                message: format!(
                    "row {} has {} heights, row 1 has {}: every row needs the same count",
                    r + 1,
                    row.len(),
                    first.len()
                ),
            });
        }
        rows.push(row);
        if rows.len() > MAX_SAMPLES {
            break;
        }
    }
    check_size(&file, rows.first().map_or(0, Vec::len), rows.len())?;
    Ok(grid_of_rows(&rows))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_rows_run_north_to_south() {
        let dir = std::env::temp_dir().join("coresim-dem-test");
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("two_by_three.csv");
        std::fs::write(&path, "1, 2\n3, 4\n5, 6\n").unwrap();
        let g = read_csv(&path, 0.5).unwrap();
        assert_eq!((g.nx, g.ny), (2, 3));
        // South-west sample first: the last row's first value.
        assert_eq!(g.heights_m, vec![2.5, 3.0, 1.5, 2.0, 0.5, 1.0]);
        std::fs::write(&path, "1, 2\n3, nan\n").unwrap();
        let e = read_csv(&path, 1.0).unwrap_err().to_string();
        assert!(e.contains("row 2, column 2") && e.contains("nan"), "{e}");
        std::fs::write(&path, "1, 2\n3\n").unwrap();
        let e = read_csv(&path, 1.0).unwrap_err().to_string();
        assert!(e.contains("row 2 has 1 heights, row 1 has 2"), "{e}");
    }
}

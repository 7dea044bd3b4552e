//! Differences against a reference team, cell by cell: one panel per
//! profile, the cells along x, each algorithm a marker with its 95 % CI as
//! an error bar, and the zero line (level with the reference).

use std::path::Path;

use anyhow::Result;
use plotters::prelude::*;

use super::{color, err, register_font, slot_label};
use crate::files::write_atomic_with;

/// One algorithm's series: its name, palette index, and on each cell the
/// difference and its CI half-width (none where the cell lacks it).
pub type DeltaSeries = (String, usize, Vec<Option<(f64, f64)>>);

/// One panel: its title, the cells' labels, and a series per algorithm.
pub struct DeltaPanel {
    pub title: String,
    pub cells: Vec<String>,
    pub series: Vec<DeltaSeries>,
}

/// Writes the panels, stacked, into a PNG.
pub fn deltas(path: &Path, panels: &[DeltaPanel], title: &str, y_label: &str) -> Result<()> {
    write_atomic_with(path, |tmp| deltas_at(tmp, panels, title, y_label))
}

fn deltas_at(path: &Path, panels: &[DeltaPanel], title: &str, y_label: &str) -> Result<()> {
    register_font();
    let height = 60 + 330 * panels.len().max(1) as u32;
    let root = BitMapBackend::new(path, (1000, height)).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let root = root.titled(title, ("sans-serif", 20)).map_err(err)?;
    let areas = root.split_evenly((panels.len().max(1), 1));
    for (full, panel) in areas.iter().zip(panels) {
        // The legend in a strip of its own, clear of every marker.
        let (area, legend) = full.split_horizontally(full.dim_in_pixel().0 - 120);
        let values = panel.series.iter().flat_map(|(_, _, v)| v.iter().flatten());
        let (mut lo, mut hi) = (0f64, 0f64);
        for &(d, ci) in values {
            lo = lo.min(d - ci);
            hi = hi.max(d + ci);
        }
        let pad = ((hi - lo) * 0.08).max(1.0);
        let n = panel.cells.len().max(1);
        let mut chart = ChartBuilder::on(&area)
            .caption(&panel.title, ("sans-serif", 16))
            .margin(12)
            .x_label_area_size(30)
            .y_label_area_size(60)
            .build_cartesian_2d(0f64..n as f64, (lo - pad)..(hi + pad))
            .map_err(err)?;
        let cells = panel.cells.clone();
        chart
            .configure_mesh()
            .disable_x_mesh()
            .y_desc(y_label)
            .x_labels(2 * n + 1)
            .x_label_formatter(&move |x| slot_label(&cells, *x))
            .y_label_formatter(&|y| format!("{y:.0}"))
            .draw()
            .map_err(err)?;
        chart
            .draw_series(DashedLineSeries::new([(0.0, 0.0), (n as f64, 0.0)], 6, 4, BLACK.stroke_width(1)))
            .map_err(err)?;
        let m = panel.series.len().max(1);
        for (k, (name, palette, values)) in panel.series.iter().enumerate() {
            let c = color(*palette);
            let offset = 0.2 + 0.6 * (k as f64 + 0.5) / m as f64;
            let points: Vec<(f64, f64, f64)> = values
                .iter()
                .enumerate()
                .filter_map(|(i, v)| v.map(|(d, ci)| (i as f64 + offset, d, ci)))
                .collect();
            let cap = 0.02 * n as f64 / m as f64;
            for &(x, d, ci) in &points {
                let bar = [
                    vec![(x, d - ci), (x, d + ci)],
                    vec![(x - cap, d - ci), (x + cap, d - ci)],
                    vec![(x - cap, d + ci), (x + cap, d + ci)],
                ];
                chart
                    .draw_series(bar.into_iter().map(|p| PathElement::new(p, c.stroke_width(2))))
                    .map_err(err)?;
            }
            chart
                .draw_series(points.iter().map(|&(x, d, _)| Circle::new((x, d), 4, c.filled())))
                .map_err(err)?;
            let y = 50 + 22 * k as i32;
            legend.draw(&Circle::new((14, y), 4, c.filled())).map_err(err)?;
            legend
                .draw(&Text::new(name.clone(), (26, y - 7), ("sans-serif", 13).into_font()))
                .map_err(err)?;
        }
    }
    root.present().map_err(err)?;
    Ok(())
}
